//! Everything that makes up one instance's simulation: the state-machine state, the
//! parameters, the flight and the experiment's times. Plain data (`Copy`): an FMU state is
//! a copy of it. Shared by both interfaces: `Sim` is FMI 2.0's, `Sim<fmi3::sim::State>`
//! FMI 3.0's; only the set of state-machine states differs ([`Machine`]).

use std::fmt::Debug;

use rocket3dof_model::{Flight, Params};

/// The states of one interface's state machine, as a [`Sim`] holds them and a serialized FMU
/// state stores them.
pub trait Machine: Copy + Debug + PartialEq + Eq + 'static {
    /// The state after instantiation (and fmi2Reset / fmi3Reset).
    const INITIAL: Self;
    /// The first bytes of a serialized FMU state of this interface, so that one interface
    /// refuses the other's bytes.
    const MAGIC: &'static [u8; 8];
    /// "FMI 2.0" or "FMI 3.0", for messages.
    const INTERFACE: &'static str;
    fn code(self) -> u8;
    fn from_code(code: u8) -> Option<Self>;
}

/// The states of the FMI 2.0 state machines that an instance can be in: co-simulation
/// (section 4.2.4; stepInProgress and stepCanceled never occur: doStep is synchronous) and
/// model exchange (section 3.2.3). The first four and the last two belong to both.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
    StepFailed = 3,
    Terminated = 4,
    Error = 5,
    EventMode = 6,
    ContinuousTimeMode = 7,
}

impl State {
    pub const ALL: [State; 8] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
        State::EventMode,
        State::ContinuousTimeMode,
    ];

    /// The states of co-simulation.
    pub const CO_SIMULATION: [State; 6] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
    ];

    /// The states of model exchange.
    pub const MODEL_EXCHANGE: [State; 6] = [
        State::Instantiated,
        State::InitializationMode,
        State::EventMode,
        State::ContinuousTimeMode,
        State::Terminated,
        State::Error,
    ];

    /// The state's bit in a set of states.
    pub const fn bit(self) -> u8 {
        1 << self as u8
    }

    pub fn from_u8(v: u8) -> Option<Self> {
        Self::ALL.into_iter().find(|s| *s as u8 == v)
    }
}

impl Machine for State {
    const INITIAL: Self = State::Instantiated;
    const MAGIC: &'static [u8; 8] = b"R3DOFSTA";
    const INTERFACE: &'static str = "FMI 2.0";
    fn code(self) -> u8 {
        self as u8
    }
    fn from_code(code: u8) -> Option<Self> {
        Self::from_u8(code)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sim<S: Machine = State> {
    pub state: S,
    pub params: Params,
    pub flight: Flight,
    pub start_time: f64,
    /// `f64::INFINITY` when the host defines none.
    pub stop_time: f64,
    /// Tolerance from fmi2SetupExperiment; 0 when the host defines none (then `rel_tol`).
    pub tolerance: f64,
    /// Current communication point.
    pub time: f64,
    /// The end of the last successful step (after a Discard: the impact time).
    pub last_successful_time: f64,
    /// The flight has ended (ground impact): fmi2GetBooleanStatus(fmi2Terminated); FMI 3.0's
    /// fmi3DoStep said terminateSimulation.
    pub ended: bool,
}

impl<S: Machine> Default for Sim<S> {
    fn default() -> Self {
        let params = Params::default();
        Self {
            state: S::INITIAL,
            params,
            flight: Flight::new(&params),
            start_time: 0.0,
            stop_time: f64::INFINITY,
            tolerance: 0.0,
            time: 0.0,
            last_successful_time: 0.0,
            ended: false,
        }
    }
}

//! Everything that makes up one instance's simulation: the state-machine state, the
//! parameters, the flight and the experiment's times. Plain data (`Copy`): an FMU state is
//! a copy of it.

use rocket3dof_model::{Flight, Params};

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

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sim {
    pub state: State,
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
    /// The flight has ended (ground impact): fmi2GetBooleanStatus(fmi2Terminated).
    pub ended: bool,
}

impl Default for Sim {
    fn default() -> Self {
        let params = Params::default();
        Self {
            state: State::Instantiated,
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

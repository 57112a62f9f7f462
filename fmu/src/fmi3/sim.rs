//! The states of the FMI 3.0 state machines that an instance of this FMU can be in:
//! co-simulation (Instantiated, Initialization Mode, Step Mode, Terminated) and Model
//! Exchange (Instantiated, Initialization Mode, Event Mode, Continuous-Time Mode,
//! Terminated). Co-simulation declares no Event Mode, and the FMU has no structural
//! parameters, intermediate update or clocks, so Configuration and Reconfiguration Mode,
//! Intermediate Update Mode and Clock Activation Mode are never entered. The instance data is
//! the shared `Sim`.

use crate::fmi2::sim::Machine;

pub use crate::fmi2::sim::Sim as SharedSim;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated = 0,
    InitializationMode = 1,
    StepMode = 2,
    /// After fmi3Terminate, and after any call that returned fmi3Error.
    Terminated = 3,
    /// Model Exchange only.
    EventMode = 4,
    /// Model Exchange only.
    ContinuousTimeMode = 5,
}

impl State {
    pub const ALL: [State; 6] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepMode,
        State::Terminated,
        State::EventMode,
        State::ContinuousTimeMode,
    ];

    /// The states of co-simulation.
    pub const CO_SIMULATION: [State; 4] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepMode,
        State::Terminated,
    ];

    /// The states of Model Exchange.
    pub const MODEL_EXCHANGE: [State; 5] = [
        State::Instantiated,
        State::InitializationMode,
        State::EventMode,
        State::ContinuousTimeMode,
        State::Terminated,
    ];

    pub const fn bit(self) -> u8 {
        1 << self as u8
    }
}

impl Machine for State {
    const INITIAL: Self = State::Instantiated;
    const MAGIC: &'static [u8; 8] = b"R3DOF3ST";
    const INTERFACE: &'static str = "FMI 3.0";
    fn code(self) -> u8 {
        self as u8
    }
    fn from_code(code: u8) -> Option<Self> {
        Self::ALL.into_iter().find(|s| *s as u8 == code)
    }
}

/// One FMI 3.0 instance's simulation.
pub type Sim = SharedSim<State>;

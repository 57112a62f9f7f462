//! The FMI functions that act on an instance, each declared once with its C name and the
//! states in which the standard allows it (FMI 2.0.4: the co-simulation table in 4.2.4 and
//! the model-exchange table in 3.2.3; the two share the common functions, and their states
//! other than Instantiated, InitializationMode, Terminated and Error are disjoint, so one
//! set of states per function serves both): the one token a call carries for its state check
//! and its messages.

use super::instance::Interface;
use super::sim::State;

const INST: u8 = State::Instantiated.bit();
const INIT: u8 = State::InitializationMode.bit();
const STEP: u8 = State::StepComplete.bit();
const FAIL: u8 = State::StepFailed.bit();
const TERM: u8 = State::Terminated.bit();
const ERR: u8 = State::Error.bit();
const EVENT: u8 = State::EventMode.bit();
const CONT: u8 = State::ContinuousTimeMode.bit();
const ANY: u8 = INST | INIT | STEP | FAIL | TERM | ERR | EVENT | CONT;
const GET: u8 = INIT | STEP | FAIL | TERM | ERR | EVENT | CONT;
/// In continuous-time mode only inputs (fmi2SetReal: continuous ones) may be set; the
/// instance checks which variable (`Instance::settable`).
const SET_REAL: u8 = INST | INIT | STEP | EVENT | CONT;
const SET: u8 = INST | INIT | STEP | EVENT;
const STATUS: u8 = STEP | FAIL | TERM;
/// Where a model-exchange instance can give its states, derivatives and indicators.
const ME_GET: u8 = INIT | EVENT | CONT | TERM | ERR;

macro_rules! functions {
    ($($variant:ident $name:literal $allowed:expr;)*) => {
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Function {
            $($variant),*
        }

        impl Function {
            pub const ALL: &'static [Function] = &[$(Function::$variant),*];

            /// The C name, e.g. `fmi2DoStep`.
            pub const fn name(self) -> &'static str {
                match self {
                    $(Function::$variant => $name),*
                }
            }

            /// The states that allow the call, as a set of `State::bit`s.
            pub const fn allowed(self) -> u8 {
                match self {
                    $(Function::$variant => $allowed),*
                }
            }
        }
    };
}

functions! {
    SetDebugLogging "fmi2SetDebugLogging" ANY;
    SetupExperiment "fmi2SetupExperiment" INST;
    EnterInitializationMode "fmi2EnterInitializationMode" INST;
    ExitInitializationMode "fmi2ExitInitializationMode" INIT;
    Terminate "fmi2Terminate" STEP | FAIL | EVENT | CONT;
    Reset "fmi2Reset" ANY;
    GetReal "fmi2GetReal" GET;
    GetInteger "fmi2GetInteger" GET;
    GetBoolean "fmi2GetBoolean" GET;
    GetString "fmi2GetString" GET;
    SetReal "fmi2SetReal" SET_REAL;
    SetInteger "fmi2SetInteger" SET;
    SetBoolean "fmi2SetBoolean" SET;
    SetString "fmi2SetString" SET;
    GetFmuState "fmi2GetFMUstate" ANY;
    SetFmuState "fmi2SetFMUstate" ANY;
    FreeFmuState "fmi2FreeFMUstate" ANY;
    SerializedFmuStateSize "fmi2SerializedFMUstateSize" ANY;
    SerializeFmuState "fmi2SerializeFMUstate" ANY;
    DeSerializeFmuState "fmi2DeSerializeFMUstate" ANY;
    GetDirectionalDerivative "fmi2GetDirectionalDerivative" GET;
    // Co-simulation.
    SetRealInputDerivatives "fmi2SetRealInputDerivatives" INST | INIT | STEP;
    GetRealOutputDerivatives "fmi2GetRealOutputDerivatives" STEP | FAIL | TERM | ERR;
    DoStep "fmi2DoStep" STEP;
    // Only in stepInProgress, which never happens: doStep is synchronous.
    CancelStep "fmi2CancelStep" 0;
    GetStatus "fmi2GetStatus" STATUS;
    GetRealStatus "fmi2GetRealStatus" STATUS;
    GetIntegerStatus "fmi2GetIntegerStatus" STATUS;
    GetBooleanStatus "fmi2GetBooleanStatus" STATUS;
    GetStringStatus "fmi2GetStringStatus" STATUS;
    // Model exchange.
    EnterEventMode "fmi2EnterEventMode" EVENT | CONT;
    NewDiscreteStates "fmi2NewDiscreteStates" EVENT;
    EnterContinuousTimeMode "fmi2EnterContinuousTimeMode" EVENT;
    CompletedIntegratorStep "fmi2CompletedIntegratorStep" CONT;
    // FMI 2.0.4, 3.2.3, note 8: in event mode only for a pure discrete-time FMU, which this
    // one (six continuous states) is not; time moves in continuous-time mode only.
    SetTime "fmi2SetTime" CONT;
    SetContinuousStates "fmi2SetContinuousStates" CONT;
    // Allowed in initialization mode since FMI 2.0.1 (the bugfix note of 3.2.3).
    GetDerivatives "fmi2GetDerivatives" ME_GET;
    GetEventIndicators "fmi2GetEventIndicators" ME_GET;
    GetContinuousStates "fmi2GetContinuousStates" ME_GET;
    GetNominalsOfContinuousStates "fmi2GetNominalsOfContinuousStates" INST | ME_GET;
}

impl Function {
    pub fn allows(self, state: State) -> bool {
        self.allowed() & state.bit() != 0
    }

    /// The interface type a function belongs to; None for the common functions.
    pub fn interface(self) -> Option<Interface> {
        use Function::*;
        match self {
            SetRealInputDerivatives
            | GetRealOutputDerivatives
            | DoStep
            | CancelStep
            | GetStatus
            | GetRealStatus
            | GetIntegerStatus
            | GetBooleanStatus
            | GetStringStatus => Some(Interface::CoSimulation),
            EnterEventMode
            | NewDiscreteStates
            | EnterContinuousTimeMode
            | CompletedIntegratorStep
            | SetTime
            | SetContinuousStates
            | GetDerivatives
            | GetEventIndicators
            | GetContinuousStates
            | GetNominalsOfContinuousStates => Some(Interface::ModelExchange),
            _ => None,
        }
    }
}

//! The FMI functions that act on an instance, each declared once with its C name and the
//! states in which the standard allows it (FMI 2.0.4, the co-simulation table in 4.2.4):
//! the one token a call carries for its state check and its messages.

use super::sim::State;

const INST: u8 = State::Instantiated.bit();
const INIT: u8 = State::InitializationMode.bit();
const STEP: u8 = State::StepComplete.bit();
const FAIL: u8 = State::StepFailed.bit();
const TERM: u8 = State::Terminated.bit();
const ERR: u8 = State::Error.bit();
const ANY: u8 = INST | INIT | STEP | FAIL | TERM | ERR;
const GET: u8 = INIT | STEP | FAIL | TERM | ERR;
const SET: u8 = INST | INIT | STEP;
const STATUS: u8 = STEP | FAIL | TERM;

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
    Terminate "fmi2Terminate" STEP | FAIL;
    Reset "fmi2Reset" ANY;
    GetReal "fmi2GetReal" GET;
    GetInteger "fmi2GetInteger" GET;
    GetBoolean "fmi2GetBoolean" GET;
    GetString "fmi2GetString" GET;
    SetReal "fmi2SetReal" SET;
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
    SetRealInputDerivatives "fmi2SetRealInputDerivatives" SET;
    GetRealOutputDerivatives "fmi2GetRealOutputDerivatives" STEP | FAIL | TERM | ERR;
    DoStep "fmi2DoStep" STEP;
    // Only in stepInProgress, which never happens: doStep is synchronous.
    CancelStep "fmi2CancelStep" 0;
    GetStatus "fmi2GetStatus" STATUS;
    GetRealStatus "fmi2GetRealStatus" STATUS;
    GetIntegerStatus "fmi2GetIntegerStatus" STATUS;
    GetBooleanStatus "fmi2GetBooleanStatus" STATUS;
    GetStringStatus "fmi2GetStringStatus" STATUS;
}

impl Function {
    pub fn allows(self, state: State) -> bool {
        self.allowed() & state.bit() != 0
    }
}

//! Every function of fmi3Functions.h (FMI 3.0.2) that takes an instance, declared once: its C
//! name, and either the states of the co-simulation state machine that allow it (FMI 3.0,
//! sections 2.3 and 4.2) or why this FMU does not provide it. The one token a call carries
//! for its state check and its messages.

use super::sim::State;

const INST: u8 = State::Instantiated.bit();
const INIT: u8 = State::InitializationMode.bit();
const STEP: u8 = State::StepMode.bit();
const TERM: u8 = State::Terminated.bit();
/// The super state FMU State Settable: every state between instantiation and free.
const ANY: u8 = INST | INIT | STEP | TERM;
/// fmi3Get{VariableType}: start values in Instantiated, values in every later state.
const GET: u8 = ANY;
/// fmi3Set{VariableType}: Instantiated and Initialization Mode (the variables with initial
/// exact or approx), Step Mode (inputs and tunable parameters); never Terminated.
const SET: u8 = INST | INIT | STEP;

const MODEL_EXCHANGE: &str = "Model Exchange for FMI 3.0 is not yet provided by this FMU \
    (the model description declares CoSimulation only)";
const SCHEDULED: &str = "Scheduled Execution is not provided by this FMU (the model \
    description declares CoSimulation only)";
const NO_EVENT_MODE: &str = "this FMU has no Event Mode (hasEventMode is false; instantiate \
    with eventModeUsed = false)";
const NO_CLOCKS: &str = "this FMU has no clocks";
const NO_STRUCTURAL: &str = "this FMU has no structural parameters, so there is no \
    Configuration Mode";
const NO_DERIVATIVES: &str = "providesDirectionalDerivatives and providesAdjointDerivatives \
    are false (the apogee's gradient is published as the dh_max_d* outputs instead)";
const NO_DEPENDENCIES: &str = "the model description declares no variable dependencies \
    (providesPerElementDependencies is false)";
const NO_OUTPUT_DERIVATIVES: &str = "maxOutputDerivativeOrder is 0";

/// Whether a function is provided, and when.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Use {
    /// Allowed in these states (a set of `State::bit`s).
    In(u8),
    /// Not provided, for this reason: fmi3Error in every state.
    No(&'static str),
}

macro_rules! functions {
    ($($variant:ident $name:literal $use:expr;)*) => {
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Function {
            $($variant),*
        }

        impl Function {
            pub const ALL: &'static [Function] = &[$(Function::$variant),*];

            /// The C name, e.g. `fmi3DoStep`.
            pub const fn name(self) -> &'static str {
                match self {
                    $(Function::$variant => $name),*
                }
            }

            pub const fn usage(self) -> Use {
                match self {
                    $(Function::$variant => $use),*
                }
            }
        }
    };
}

use Use::{In, No};

functions! {
    SetDebugLogging "fmi3SetDebugLogging" In(ANY);
    EnterInitializationMode "fmi3EnterInitializationMode" In(INST);
    ExitInitializationMode "fmi3ExitInitializationMode" In(INIT);
    EnterEventMode "fmi3EnterEventMode" No(NO_EVENT_MODE);
    Terminate "fmi3Terminate" In(STEP);
    Reset "fmi3Reset" In(ANY);
    GetFloat32 "fmi3GetFloat32" In(GET);
    GetFloat64 "fmi3GetFloat64" In(GET);
    GetInt8 "fmi3GetInt8" In(GET);
    GetUInt8 "fmi3GetUInt8" In(GET);
    GetInt16 "fmi3GetInt16" In(GET);
    GetUInt16 "fmi3GetUInt16" In(GET);
    GetInt32 "fmi3GetInt32" In(GET);
    GetUInt32 "fmi3GetUInt32" In(GET);
    GetInt64 "fmi3GetInt64" In(GET);
    GetUInt64 "fmi3GetUInt64" In(GET);
    GetBoolean "fmi3GetBoolean" In(GET);
    GetString "fmi3GetString" In(GET);
    GetBinary "fmi3GetBinary" In(GET);
    GetClock "fmi3GetClock" No(NO_CLOCKS);
    SetFloat32 "fmi3SetFloat32" In(SET);
    SetFloat64 "fmi3SetFloat64" In(SET);
    SetInt8 "fmi3SetInt8" In(SET);
    SetUInt8 "fmi3SetUInt8" In(SET);
    SetInt16 "fmi3SetInt16" In(SET);
    SetUInt16 "fmi3SetUInt16" In(SET);
    SetInt32 "fmi3SetInt32" In(SET);
    SetUInt32 "fmi3SetUInt32" In(SET);
    SetInt64 "fmi3SetInt64" In(SET);
    SetUInt64 "fmi3SetUInt64" In(SET);
    SetBoolean "fmi3SetBoolean" In(SET);
    SetString "fmi3SetString" In(SET);
    SetBinary "fmi3SetBinary" In(SET);
    SetClock "fmi3SetClock" No(NO_CLOCKS);
    GetNumberOfVariableDependencies "fmi3GetNumberOfVariableDependencies" No(NO_DEPENDENCIES);
    GetVariableDependencies "fmi3GetVariableDependencies" No(NO_DEPENDENCIES);
    GetFmuState "fmi3GetFMUState" In(ANY);
    SetFmuState "fmi3SetFMUState" In(ANY);
    FreeFmuState "fmi3FreeFMUState" In(ANY);
    SerializedFmuStateSize "fmi3SerializedFMUStateSize" In(ANY);
    SerializeFmuState "fmi3SerializeFMUState" In(ANY);
    DeserializeFmuState "fmi3DeserializeFMUState" In(ANY);
    GetDirectionalDerivative "fmi3GetDirectionalDerivative" No(NO_DERIVATIVES);
    GetAdjointDerivative "fmi3GetAdjointDerivative" No(NO_DERIVATIVES);
    EnterConfigurationMode "fmi3EnterConfigurationMode" No(NO_STRUCTURAL);
    ExitConfigurationMode "fmi3ExitConfigurationMode" No(NO_STRUCTURAL);
    GetIntervalDecimal "fmi3GetIntervalDecimal" No(NO_CLOCKS);
    GetIntervalFraction "fmi3GetIntervalFraction" No(NO_CLOCKS);
    GetShiftDecimal "fmi3GetShiftDecimal" No(NO_CLOCKS);
    GetShiftFraction "fmi3GetShiftFraction" No(NO_CLOCKS);
    SetIntervalDecimal "fmi3SetIntervalDecimal" No(NO_CLOCKS);
    SetIntervalFraction "fmi3SetIntervalFraction" No(NO_CLOCKS);
    SetShiftDecimal "fmi3SetShiftDecimal" No(NO_CLOCKS);
    SetShiftFraction "fmi3SetShiftFraction" No(NO_CLOCKS);
    EvaluateDiscreteStates "fmi3EvaluateDiscreteStates" No(NO_EVENT_MODE);
    UpdateDiscreteStates "fmi3UpdateDiscreteStates" No(NO_EVENT_MODE);
    EnterContinuousTimeMode "fmi3EnterContinuousTimeMode" No(MODEL_EXCHANGE);
    CompletedIntegratorStep "fmi3CompletedIntegratorStep" No(MODEL_EXCHANGE);
    SetTime "fmi3SetTime" No(MODEL_EXCHANGE);
    SetContinuousStates "fmi3SetContinuousStates" No(MODEL_EXCHANGE);
    GetContinuousStateDerivatives "fmi3GetContinuousStateDerivatives" No(MODEL_EXCHANGE);
    GetEventIndicators "fmi3GetEventIndicators" No(MODEL_EXCHANGE);
    GetContinuousStates "fmi3GetContinuousStates" No(MODEL_EXCHANGE);
    GetNominalsOfContinuousStates "fmi3GetNominalsOfContinuousStates" No(MODEL_EXCHANGE);
    GetNumberOfEventIndicators "fmi3GetNumberOfEventIndicators" No(MODEL_EXCHANGE);
    GetNumberOfContinuousStates "fmi3GetNumberOfContinuousStates" No(MODEL_EXCHANGE);
    EnterStepMode "fmi3EnterStepMode" No(NO_EVENT_MODE);
    GetOutputDerivatives "fmi3GetOutputDerivatives" No(NO_OUTPUT_DERIVATIVES);
    DoStep "fmi3DoStep" In(STEP);
    ActivateModelPartition "fmi3ActivateModelPartition" No(SCHEDULED);
}

impl Function {
    pub fn allows(self, state: State) -> bool {
        matches!(self.usage(), In(states) if states & state.bit() != 0)
    }
}

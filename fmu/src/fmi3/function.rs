//! Every function of fmi3Functions.h (FMI 3.0.2) that takes an instance, declared once: its C
//! name, and for each interface type (co-simulation, Model Exchange) either the states of its
//! state machine that allow it (FMI 3.0, sections 2.3, 3.2 and 4.2) or why this FMU does not
//! provide it there. The one token a call carries for its state check and its messages.

use super::sim::State;

const INST: u8 = State::Instantiated.bit();
const INIT: u8 = State::InitializationMode.bit();
const STEP: u8 = State::StepMode.bit();
const TERM: u8 = State::Terminated.bit();
const EVENT: u8 = State::EventMode.bit();
const CONT: u8 = State::ContinuousTimeMode.bit();
/// The super state FMU State Settable: every state between instantiation and free (of
/// either interface: an instance is only ever in the states of its own).
const ANY: u8 = INST | INIT | STEP | TERM | EVENT | CONT;
/// fmi3Get{VariableType}: start values in Instantiated, values in every later state.
const GET: u8 = ANY;
/// fmi3Set{VariableType}: Instantiated and Initialization Mode (the variables with initial
/// exact or approx), Step Mode and Event Mode (inputs and tunable parameters),
/// Continuous-Time Mode (continuous inputs); never Terminated. The instance checks which
/// variable (`Instance::settable`).
const SET: u8 = INST | INIT | STEP | EVENT | CONT;
/// Model Exchange: where the states, derivatives, event indicators and nominals can be read
/// (2.3.3 Initialization Mode, 2.3.4 Initialized, 2.3.5 Event Mode, 3.2.1 Continuous-Time
/// Mode, 2.3.8 Terminated).
const ME_GET: u8 = INIT | EVENT | CONT | TERM;

const CO_SIMULATION_ONLY: &str = "it is a co-simulation function, and this instance was \
    instantiated for Model Exchange (fmi3InstantiateModelExchange)";
const MODEL_EXCHANGE_ONLY: &str = "it is a Model Exchange function, and this instance was \
    instantiated for co-simulation (fmi3InstantiateCoSimulation)";
const SCHEDULED: &str = "Scheduled Execution is not provided by this FMU (the model \
    description declares ModelExchange and CoSimulation only)";
const NO_EVENT_MODE: &str = "this FMU has no Event Mode in co-simulation (hasEventMode is \
    false; instantiate with eventModeUsed = false)";
const NO_CLOCKS: &str = "this FMU has no clocks";
const NO_STRUCTURAL: &str = "this FMU has no structural parameters, so there is no \
    Configuration Mode";
const NO_DERIVATIVES: &str = "providesDirectionalDerivatives and providesAdjointDerivatives \
    are false (the apogee's gradient is published as the dh_max_d* outputs instead)";
const NO_DEPENDENCIES: &str = "the model description declares no variable dependencies \
    (providesPerElementDependencies is false)";
const NO_OUTPUT_DERIVATIVES: &str = "maxOutputDerivativeOrder is 0";
const NO_EVALUATE: &str = "providesEvaluateDiscreteStates is false (fmi3UpdateDiscreteStates \
    evaluates the discrete states)";

/// The interface an instance was created for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

impl Interface {
    /// The states of its state machine.
    pub fn states(self) -> &'static [State] {
        match self {
            Interface::CoSimulation => &State::CO_SIMULATION,
            Interface::ModelExchange => &State::MODEL_EXCHANGE,
        }
    }
}

/// Whether a function is provided, and when.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Use {
    /// Allowed in these states (a set of `State::bit`s).
    In(u8),
    /// Not provided, for this reason: fmi3Error in every state.
    No(&'static str),
}

macro_rules! functions {
    ($($variant:ident $name:literal $cs:expr, $me:expr;)*) => {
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

            /// Where a co-simulation (`cs`) or Model Exchange instance allows it.
            pub const fn usage(self, interface: Interface) -> Use {
                match (self, interface) {
                    $(
                        (Function::$variant, Interface::CoSimulation) => $cs,
                        (Function::$variant, Interface::ModelExchange) => $me,
                    )*
                }
            }
        }
    };
}

use Use::{In, No};

functions! {
    SetDebugLogging "fmi3SetDebugLogging" In(ANY), In(ANY);
    EnterInitializationMode "fmi3EnterInitializationMode" In(INST), In(INST);
    ExitInitializationMode "fmi3ExitInitializationMode" In(INIT), In(INIT);
    EnterEventMode "fmi3EnterEventMode" No(NO_EVENT_MODE), In(CONT);
    Terminate "fmi3Terminate" In(STEP), In(EVENT | CONT);
    Reset "fmi3Reset" In(ANY), In(ANY);
    GetFloat32 "fmi3GetFloat32" In(GET), In(GET);
    GetFloat64 "fmi3GetFloat64" In(GET), In(GET);
    GetInt8 "fmi3GetInt8" In(GET), In(GET);
    GetUInt8 "fmi3GetUInt8" In(GET), In(GET);
    GetInt16 "fmi3GetInt16" In(GET), In(GET);
    GetUInt16 "fmi3GetUInt16" In(GET), In(GET);
    GetInt32 "fmi3GetInt32" In(GET), In(GET);
    GetUInt32 "fmi3GetUInt32" In(GET), In(GET);
    GetInt64 "fmi3GetInt64" In(GET), In(GET);
    GetUInt64 "fmi3GetUInt64" In(GET), In(GET);
    GetBoolean "fmi3GetBoolean" In(GET), In(GET);
    GetString "fmi3GetString" In(GET), In(GET);
    GetBinary "fmi3GetBinary" In(GET), In(GET);
    GetClock "fmi3GetClock" No(NO_CLOCKS), No(NO_CLOCKS);
    SetFloat32 "fmi3SetFloat32" In(SET), In(SET);
    SetFloat64 "fmi3SetFloat64" In(SET), In(SET);
    SetInt8 "fmi3SetInt8" In(SET), In(SET);
    SetUInt8 "fmi3SetUInt8" In(SET), In(SET);
    SetInt16 "fmi3SetInt16" In(SET), In(SET);
    SetUInt16 "fmi3SetUInt16" In(SET), In(SET);
    SetInt32 "fmi3SetInt32" In(SET), In(SET);
    SetUInt32 "fmi3SetUInt32" In(SET), In(SET);
    SetInt64 "fmi3SetInt64" In(SET), In(SET);
    SetUInt64 "fmi3SetUInt64" In(SET), In(SET);
    SetBoolean "fmi3SetBoolean" In(SET), In(SET);
    SetString "fmi3SetString" In(SET), In(SET);
    SetBinary "fmi3SetBinary" In(SET), In(SET);
    SetClock "fmi3SetClock" No(NO_CLOCKS), No(NO_CLOCKS);
    GetNumberOfVariableDependencies "fmi3GetNumberOfVariableDependencies" No(NO_DEPENDENCIES), No(NO_DEPENDENCIES);
    GetVariableDependencies "fmi3GetVariableDependencies" No(NO_DEPENDENCIES), No(NO_DEPENDENCIES);
    GetFmuState "fmi3GetFMUState" In(ANY), In(ANY);
    SetFmuState "fmi3SetFMUState" In(ANY), In(ANY);
    FreeFmuState "fmi3FreeFMUState" In(ANY), In(ANY);
    SerializedFmuStateSize "fmi3SerializedFMUStateSize" In(ANY), In(ANY);
    SerializeFmuState "fmi3SerializeFMUState" In(ANY), In(ANY);
    DeserializeFmuState "fmi3DeserializeFMUState" In(ANY), In(ANY);
    GetDirectionalDerivative "fmi3GetDirectionalDerivative" No(NO_DERIVATIVES), No(NO_DERIVATIVES);
    GetAdjointDerivative "fmi3GetAdjointDerivative" No(NO_DERIVATIVES), No(NO_DERIVATIVES);
    EnterConfigurationMode "fmi3EnterConfigurationMode" No(NO_STRUCTURAL), No(NO_STRUCTURAL);
    ExitConfigurationMode "fmi3ExitConfigurationMode" No(NO_STRUCTURAL), No(NO_STRUCTURAL);
    GetIntervalDecimal "fmi3GetIntervalDecimal" No(NO_CLOCKS), No(NO_CLOCKS);
    GetIntervalFraction "fmi3GetIntervalFraction" No(NO_CLOCKS), No(NO_CLOCKS);
    GetShiftDecimal "fmi3GetShiftDecimal" No(NO_CLOCKS), No(NO_CLOCKS);
    GetShiftFraction "fmi3GetShiftFraction" No(NO_CLOCKS), No(NO_CLOCKS);
    SetIntervalDecimal "fmi3SetIntervalDecimal" No(NO_CLOCKS), No(NO_CLOCKS);
    SetIntervalFraction "fmi3SetIntervalFraction" No(NO_CLOCKS), No(NO_CLOCKS);
    SetShiftDecimal "fmi3SetShiftDecimal" No(NO_CLOCKS), No(NO_CLOCKS);
    SetShiftFraction "fmi3SetShiftFraction" No(NO_CLOCKS), No(NO_CLOCKS);
    EvaluateDiscreteStates "fmi3EvaluateDiscreteStates" No(NO_EVENT_MODE), No(NO_EVALUATE);
    UpdateDiscreteStates "fmi3UpdateDiscreteStates" No(NO_EVENT_MODE), In(EVENT);
    EnterContinuousTimeMode "fmi3EnterContinuousTimeMode" No(MODEL_EXCHANGE_ONLY), In(EVENT);
    CompletedIntegratorStep "fmi3CompletedIntegratorStep" No(MODEL_EXCHANGE_ONLY), In(CONT);
    SetTime "fmi3SetTime" No(MODEL_EXCHANGE_ONLY), In(CONT);
    SetContinuousStates "fmi3SetContinuousStates" No(MODEL_EXCHANGE_ONLY), In(CONT);
    GetContinuousStateDerivatives "fmi3GetContinuousStateDerivatives" No(MODEL_EXCHANGE_ONLY), In(ME_GET);
    GetEventIndicators "fmi3GetEventIndicators" No(MODEL_EXCHANGE_ONLY), In(ME_GET);
    GetContinuousStates "fmi3GetContinuousStates" No(MODEL_EXCHANGE_ONLY), In(ME_GET);
    GetNominalsOfContinuousStates "fmi3GetNominalsOfContinuousStates" No(MODEL_EXCHANGE_ONLY), In(ME_GET);
    GetNumberOfEventIndicators "fmi3GetNumberOfEventIndicators" No(MODEL_EXCHANGE_ONLY), In(INST | EVENT);
    GetNumberOfContinuousStates "fmi3GetNumberOfContinuousStates" No(MODEL_EXCHANGE_ONLY), In(INST | EVENT);
    EnterStepMode "fmi3EnterStepMode" No(NO_EVENT_MODE), No(CO_SIMULATION_ONLY);
    GetOutputDerivatives "fmi3GetOutputDerivatives" No(NO_OUTPUT_DERIVATIVES), No(CO_SIMULATION_ONLY);
    DoStep "fmi3DoStep" In(STEP), No(CO_SIMULATION_ONLY);
    ActivateModelPartition "fmi3ActivateModelPartition" No(SCHEDULED), No(SCHEDULED);
}

impl Function {
    pub fn allows(self, interface: Interface, state: State) -> bool {
        matches!(self.usage(interface), In(states) if states & state.bit() != 0)
    }
}

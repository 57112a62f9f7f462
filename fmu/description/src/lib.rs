//! What the Rocket3DOF FMU declares about itself: its identifier, capability flags, log
//! categories and default experiment. The FMU library uses these constants at run time.
//!
//! With the `xml` feature, [`xml`] writes the whole modelDescription.xml from them and from
//! the model's table of variables (`rocket3dof_model::vars`), and [`guid`] hashes it. Build
//! scripts use that (fmu/build.rs embeds the GUID in the library; the root build.rs packages
//! the XML); the library itself carries no XML writer.

#[cfg(feature = "xml")]
mod xml;
#[cfg(feature = "xml")]
pub use xml::{guid, xml};
#[cfg(feature = "xml")]
mod xml3;
#[cfg(feature = "xml")]
pub use xml3::{instantiation_token, xml3};

/// The FMI model identifier: the name of the shared library in `binaries/linux64/`.
pub const MODEL_IDENTIFIER: &str = "Rocket3DOF";

/// Log categories (fmi2SetDebugLogging), in the order of the FMU's `Category` enum.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "errors: refused calls and values, with the reason",
    ),
    ("logStatusWarning", "warnings"),
    (
        "logEvents",
        "flight events: lift-off, rail exit, flame-out, apogee, impact",
    ),
    ("logCalls", "every FMI call (verbose)"),
];

/// Default experiment: the default rocket lands after about 110 s.
pub const DEFAULT_STOP_TIME: f64 = 150.0;
pub const DEFAULT_STEP_SIZE: f64 = 0.05;

/// The model-exchange capability flags, as declared.
pub const MODEL_EXCHANGE_CAPABILITIES: &[(&str, bool)] = &[
    ("needsExecutionTool", false),
    ("completedIntegratorStepNotNeeded", false),
    ("canBeInstantiatedOnlyOncePerProcess", false),
    ("canNotUseMemoryManagementFunctions", true),
    ("canGetAndSetFMUstate", true),
    ("canSerializeFMUstate", true),
    ("providesDirectionalDerivative", false),
];

/// The co-simulation capability flags, as declared.
pub const CAPABILITIES: &[(&str, bool)] = &[
    ("needsExecutionTool", false),
    ("canHandleVariableCommunicationStepSize", true),
    ("canInterpolateInputs", false),
    ("canRunAsynchronuously", false),
    ("canBeInstantiatedOnlyOncePerProcess", false),
    ("canNotUseMemoryManagementFunctions", true),
    ("canGetAndSetFMUstate", true),
    ("canSerializeFMUstate", true),
    ("providesDirectionalDerivative", false),
];

/// FMI 3.0: the value reference of the independent variable `time`. Not a row of the model's
/// table (it is no parameter or output of the flight); chosen far above the table's value
/// references so that no future variable takes it: rows take numbers below 100000.
pub const TIME_VR: u32 = 100_000;

const _: () = assert!(
    TIME_VR as usize >= rocket3dof_model::vars::VR_END,
    "TIME_VR collides with the table of variables"
);

/// FMI 3.0: the value reference of the first event indicator (`event_indicator.liftoff`);
/// the others follow in the order of `hybrid::Indicator::ALL`. Like [`TIME_VR`], variables of
/// the FMI 3.0 model description only (FMI 2.0 has no event-indicator variables), above the
/// table's value references.
pub const EVENT_INDICATOR_VR: u32 = TIME_VR + 1;

/// The FMI 3.0 event-indicator variable of value reference `vr`, if it is one.
pub fn event_indicator(vr: u32) -> Option<rocket3dof_model::hybrid::Indicator> {
    let k = vr.checked_sub(EVENT_INDICATOR_VR)?;
    rocket3dof_model::hybrid::Indicator::ALL
        .get(k as usize)
        .copied()
}

/// FMI 3.0 Model Exchange capability attributes, as declared.
pub const MODEL_EXCHANGE_CAPABILITIES_FMI3: &[(&str, &str)] = &[
    ("needsExecutionTool", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canGetAndSetFMUState", "true"),
    ("canSerializeFMUState", "true"),
    ("providesDirectionalDerivatives", "false"),
    ("providesAdjointDerivatives", "false"),
    ("needsCompletedIntegratorStep", "true"),
    ("providesEvaluateDiscreteStates", "false"),
];

/// FMI 3.0 co-simulation capability attributes, as declared (hasEventMode is left out: it
/// defaults to false, so hosts must not use Event Mode).
pub const CAPABILITIES_FMI3: &[(&str, &str)] = &[
    ("needsExecutionTool", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canGetAndSetFMUState", "true"),
    ("canSerializeFMUState", "true"),
    ("providesDirectionalDerivatives", "false"),
    ("providesAdjointDerivatives", "false"),
    ("canHandleVariableCommunicationStepSize", "true"),
    ("maxOutputDerivativeOrder", "0"),
    ("providesIntermediateUpdate", "false"),
    ("mightReturnEarlyFromDoStep", "false"),
];

//! Model-exchange conformance matrix: every exported FMI 2.0 function that takes an
//! instance (the common ones, the model-exchange ones, and the co-simulation ones, which an
//! instance made for model exchange must refuse) called in every state of the model-exchange
//! state machine, with valid and invalid arguments. The expected table is written here from
//! the standard (FMI 2.0.4, section 3.2.3, the table of "allowed function calls"),
//! independently of the FMU's `fmu/src/fmi2/function.rs`:
//!
//! - a call the standard allows gives its documented result (OK for valid arguments,
//!   fmi2Error with a logged reason for invalid ones or for a capability this FMU does not
//!   have);
//! - a call it does not allow returns fmi2Error with a logged reason and leaves the instance
//!   in the state it was in;
//! - nothing panics inside the FMU (an "internal error" log fails the test).
//!
//! How each state is entered: `common::Fmu::drive_me`; how it is recognized afterwards:
//! `common::probe_me`. Where the FMU deliberately allows more than the standard, the row
//! says so.

mod common;

use std::ffi::c_char;
use std::ptr::{null, null_mut};

use common::*;

const I: u8 = 1 << 0; // Instantiated
const N: u8 = 1 << 1; // Initialization Mode
const V: u8 = 1 << 2; // Event Mode
const C: u8 = 1 << 3; // Continuous-Time Mode
const T: u8 = 1 << 4; // terminated
const E: u8 = 1 << 5; // error
const ALL: u8 = I | N | V | C | T | E;

fn bit(st: MeSt) -> u8 {
    match st {
        MeSt::Instantiated => I,
        MeSt::InitializationMode => N,
        MeSt::EventMode => V,
        MeSt::ContinuousTimeMode => C,
        MeSt::Terminated => T,
        MeSt::Error => E,
    }
}

/// FMI 2.0.4, section 3.2.3, "FMI 2.0 for Model Exchange", column by column (fatal is
/// never entered). The numbered conditions that depend on the variable are the `OkIn` of
/// the cases. Deliberate differences of this FMU, all more permissive:
///
/// - condition 2 allows fmi2Get* in initialization mode for outputs and initial unknowns;
///   the FMU answers for every variable there (their values are defined), as in
///   co-simulation;
/// - condition 1 excludes inputs in the instantiated state (they have no `initial`); the
///   FMU accepts an input's start value there (hosts such as fmpy set start values of all
///   variables that have one before fmi2EnterInitializationMode).
///
/// Condition 8 (fmi2SetTime in event mode) is for pure discrete-time FMUs only, which this
/// one, with continuous states, is not: not allowed.
fn allowed(function: &str) -> u8 {
    match function {
        "fmi2SetDebugLogging" | "fmi2Reset" => ALL,
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => I,
        "fmi2ExitInitializationMode" => N,
        "fmi2Terminate" => V | C,
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => N | V | C | T | E,
        "fmi2SetReal" => I | N | V | C,
        "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => I | N | V,
        "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => ALL,
        "fmi2GetDirectionalDerivative" => N | V | C | T | E,
        "fmi2EnterEventMode" => V | C,
        "fmi2NewDiscreteStates" | "fmi2EnterContinuousTimeMode" => V,
        "fmi2CompletedIntegratorStep" | "fmi2SetContinuousStates" => C,
        "fmi2SetTime" => C,
        "fmi2GetEventIndicators" | "fmi2GetContinuousStates" | "fmi2GetDerivatives" => {
            N | V | C | T | E
        }
        "fmi2GetNominalsOfContinuousStates" => ALL,
        // Co-simulation only (section 4): never in a model-exchange instance.
        "fmi2SetRealInputDerivatives"
        | "fmi2GetRealOutputDerivatives"
        | "fmi2DoStep"
        | "fmi2CancelStep"
        | "fmi2GetStatus"
        | "fmi2GetRealStatus"
        | "fmi2GetIntegerStatus"
        | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => 0,
        other => panic!("no row for {other}"),
    }
}

fn co_simulation_only(function: &str) -> bool {
    matches!(
        function,
        "fmi2SetRealInputDerivatives"
            | "fmi2GetRealOutputDerivatives"
            | "fmi2DoStep"
            | "fmi2CancelStep"
            | "fmi2GetStatus"
            | "fmi2GetRealStatus"
            | "fmi2GetIntegerStatus"
            | "fmi2GetBooleanStatus"
            | "fmi2GetStringStatus"
    )
}

#[derive(Clone, Copy, Debug)]
enum Want {
    Ok,
    Error,
    /// OK in these of the allowed states, fmi2Error (with a reason) in the others.
    OkIn(u8),
}

#[derive(Clone, Copy, Debug)]
enum Next {
    Same,
    To(MeSt),
}

/// What a case works on: a fresh instance in the state under test; FMU states of the same
/// instance taken in event mode (`pe`) and in continuous-time mode (`pc`); the serialized
/// bytes of `pe`; and serialized states of a co-simulation instance, taken in a state both
/// interfaces have (instantiated) and in one only co-simulation has (step complete).
struct Ctx {
    fmu: Fmu,
    st: MeSt,
    pe: FmuStatePtr,
    pc: FmuStatePtr,
    bytes: Vec<u8>,
    cs_instantiated: Vec<u8>,
    cs_step_complete: Vec<u8>,
    /// A live FMU state of a co-simulation instance (freed with it at the end of the case).
    _cs: Fmu,
    cs_state: FmuStatePtr,
}

struct Case {
    function: &'static str,
    variant: String,
    want: Want,
    next: Next,
    run: fn(&mut Ctx) -> Status,
}

fn foreign() -> FmuStatePtr {
    static mut NOT_A_STATE: [u64; 64] = [0; 64];
    std::ptr::addr_of_mut!(NOT_A_STATE) as FmuStatePtr
}

fn serialize(fmu: &Fmu, p: FmuStatePtr) -> Vec<u8> {
    let mut n = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(fmu.c, p, &mut n) }, OK);
    let mut buf = vec![0u8; n];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(fmu.c, p, buf.as_mut_ptr() as *mut c_char, n) },
        OK
    );
    buf
}

fn deserialize(c: &Ctx, bytes: &[u8]) -> (Status, FmuStatePtr) {
    let mut p: FmuStatePtr = null_mut();
    let s = unsafe {
        fmi2DeSerializeFMUstate(
            c.fmu.c,
            bytes.as_ptr() as *const c_char,
            bytes.len(),
            &mut p,
        )
    };
    (s, p)
}

fn reals() -> Vec<u32> {
    model_variables()
        .iter()
        .filter(|v| v.ty == Ty::Real)
        .map(|v| v.vr)
        .collect()
}

/// The states as the instance gives them (NaN where the call is refused).
fn states_now(c: &Ctx) -> [f64; NX] {
    c.fmu.states().1
}

fn cases() -> Vec<Case> {
    use Next::*;
    use Want::*;
    let case = |function, variant: &str, want, next, run| Case {
        function,
        variant: variant.to_string(),
        want,
        next,
        run,
    };
    vec![
        // Common functions ------------------------------------------------------------
        case(
            "fmi2SetDebugLogging",
            "on, all categories",
            Ok,
            Same,
            |c| unsafe { fmi2SetDebugLogging(c.fmu.c, 1, 0, null()) },
        ),
        case("fmi2SetDebugLogging", "logEvents", Ok, Same, |c| {
            let name = cstr("logEvents");
            unsafe { fmi2SetDebugLogging(c.fmu.c, 1, 1, &name.as_ptr()) }
        }),
        case(
            "fmi2SetDebugLogging",
            "unknown category",
            Error,
            Same,
            |c| {
                let name = cstr("logEverything");
                unsafe { fmi2SetDebugLogging(c.fmu.c, 1, 1, &name.as_ptr()) }
            },
        ),
        case(
            "fmi2SetDebugLogging",
            "categories NULL, n = 2",
            Error,
            Same,
            |c| unsafe { fmi2SetDebugLogging(c.fmu.c, 1, 2, null()) },
        ),
        case(
            "fmi2SetupExperiment",
            "tolerance 1e-8, stop 100",
            Ok,
            Same,
            |c| unsafe { fmi2SetupExperiment(c.fmu.c, 1, 1e-8, 0.0, 1, 100.0) },
        ),
        case(
            "fmi2SetupExperiment",
            "startTime NaN",
            Error,
            Same,
            |c| unsafe { fmi2SetupExperiment(c.fmu.c, 0, 0.0, f64::NAN, 0, 0.0) },
        ),
        case(
            "fmi2SetupExperiment",
            "stop before start",
            Error,
            Same,
            |c| unsafe { fmi2SetupExperiment(c.fmu.c, 0, 0.0, 5.0, 1, 1.0) },
        ),
        case(
            "fmi2EnterInitializationMode",
            "",
            Ok,
            To(MeSt::InitializationMode),
            |c| c.fmu.enter(),
        ),
        case(
            "fmi2ExitInitializationMode",
            "",
            Ok,
            To(MeSt::EventMode),
            |c| c.fmu.exit(),
        ),
        case(
            "fmi2ExitInitializationMode",
            "sensitivities = true (co-simulation only)",
            Error,
            Same,
            |c| {
                let _ = c.fmu.set("sensitivities", 1.0);
                let n = c.fmu.log.len();
                let s = c.fmu.exit();
                if c.st == MeSt::InitializationMode {
                    let why = c.fmu.errors_since(n).join(" ");
                    assert!(why.contains("co-simulation only"), "{why}");
                }
                s
            },
        ),
        case("fmi2Terminate", "", Ok, To(MeSt::Terminated), |c| {
            c.fmu.terminate()
        }),
        case("fmi2Reset", "", Ok, To(MeSt::Instantiated), |c| {
            c.fmu.reset()
        }),
        case("fmi2GetReal", "every Real variable", Ok, Same, |c| {
            let vrs = reals();
            let mut out = vec![f64::NAN; vrs.len()];
            let s = unsafe { fmi2GetReal(c.fmu.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
            if s == OK && c.st != MeSt::Error {
                for (vr, x) in vrs.iter().zip(&out) {
                    assert!(x.is_finite(), "{:?}: vr {vr} = {x}", c.st);
                }
            }
            s
        }),
        case(
            "fmi2GetReal",
            "the states equal fmi2GetContinuousStates",
            Ok,
            Same,
            |c| {
                let vrs: Vec<u32> = state_names().iter().map(|n| vr(n)).collect();
                assert_eq!(vrs.len(), NX);
                let mut out = [f64::NAN; NX];
                let s = unsafe { fmi2GetReal(c.fmu.c, vrs.as_ptr(), NX, out.as_mut_ptr()) };
                if s == OK {
                    assert_eq!(out, states_now(c), "{:?}", c.st);
                }
                s
            },
        ),
        case(
            "fmi2GetReal",
            "der(h) equals fmi2GetDerivatives",
            OkIn(N | V | C | T | E),
            Same,
            |c| {
                let (s, x) = c.fmu.get_real(vr("der(h)"));
                if s == OK && c.st != MeSt::Error {
                    assert_eq!(x, c.fmu.derivatives().1[1], "{:?}", c.st);
                }
                s
            },
        ),
        case("fmi2GetReal", "n = 0, NULL arrays", Ok, Same, |c| unsafe {
            fmi2GetReal(c.fmu.c, null(), 0, null_mut())
        }),
        case("fmi2GetReal", "value NULL", Error, Same, |c| unsafe {
            fmi2GetReal(c.fmu.c, &0, 1, null_mut())
        }),
        case("fmi2GetReal", "value reference 9999", Error, Same, |c| {
            c.fmu.get_real(9999).0
        }),
        case("fmi2GetReal", "a Boolean variable", Error, Same, |c| {
            c.fmu.get_real(vr("skin_friction")).0
        }),
        case("fmi2GetInteger", "table_n", Ok, Same, |c| {
            c.fmu.get_integer(vr("table_n")).0
        }),
        case("fmi2GetInteger", "a Real variable", Error, Same, |c| {
            c.fmu.get_integer(vr("m0")).0
        }),
        case("fmi2GetBoolean", "apogee_reached", Ok, Same, |c| {
            c.fmu.get_boolean(vr("apogee_reached")).0
        }),
        case("fmi2GetBoolean", "vr NULL, n = 1", Error, Same, |c| {
            let mut b = 0;
            unsafe { fmi2GetBoolean(c.fmu.c, null(), 1, &mut b) }
        }),
        case("fmi2GetString", "n = 0", Ok, Same, |c| unsafe {
            fmi2GetString(c.fmu.c, null(), 0, null_mut())
        }),
        case(
            "fmi2GetString",
            "vr 0 (no String variables)",
            Error,
            Same,
            |c| {
                let mut s: *const c_char = null();
                unsafe { fmi2GetString(c.fmu.c, &0, 1, &mut s) }
            },
        ),
        // fmi2SetReal: conditions 1, 3, 4, 5 of the table.
        case(
            "fmi2SetReal",
            "tunable parameter CD = 0.3 (condition 4; not 5)",
            OkIn(I | N | V),
            Same,
            |c| {
                let n = c.fmu.log.len();
                let s = c.fmu.set_real(vr("CD"), 0.3);
                if s == OK && c.st != MeSt::Instantiated {
                    assert_eq!(c.fmu.get_real(vr("CD")), (OK, 0.3));
                }
                if c.st == MeSt::ContinuousTimeMode {
                    let why = c.fmu.errors_since(n).join(" ");
                    assert!(why.contains("continuous-time mode"), "{why}");
                }
                s
            },
        ),
        case(
            "fmi2SetReal",
            "input F_in = 100 (conditions 3, 4, 5)",
            OkIn(I | N | V | C),
            Same,
            |c| c.fmu.set_real(vr("F_in"), 100.0),
        ),
        case(
            "fmi2SetReal",
            "fixed parameter m0 = 30 (conditions 1, 3)",
            OkIn(I | N),
            Same,
            |c| c.fmu.set_real(vr("m0"), 30.0),
        ),
        case(
            "fmi2SetReal",
            "the state h (condition 5: a continuous-time state)",
            OkIn(C),
            Same,
            |c| {
                let before = states_now(c);
                let s = c.fmu.set_real(vr("h"), before[1] + 0.5);
                if s == OK {
                    let after = states_now(c);
                    assert_eq!(after[1], before[1] + 0.5);
                    assert_eq!(after[0], before[0]);
                }
                s
            },
        ),
        case("fmi2SetReal", "the state h = NaN", Error, Same, |c| {
            let before = states_now(c);
            let s = c.fmu.set_real(vr("h"), f64::NAN);
            assert_eq!(
                states_now(c).map(f64::to_bits),
                before.map(f64::to_bits),
                "a refused state changed"
            );
            s
        }),
        case(
            "fmi2SetReal",
            "an output that is no state (h_max)",
            Error,
            Same,
            |c| c.fmu.set_real(vr("h_max"), 1.0),
        ),
        case("fmi2SetReal", "der(h), a local", Error, Same, |c| {
            c.fmu.set_real(vr("der(h)"), 1.0)
        }),
        case("fmi2SetReal", "F_in = NaN", Error, Same, |c| {
            c.fmu.set_real(vr("F_in"), f64::NAN)
        }),
        case(
            "fmi2SetReal",
            "n = 0, NULL arrays",
            OkIn(I | N | V | C),
            Same,
            |c| unsafe { fmi2SetReal(c.fmu.c, null(), 0, null()) },
        ),
        case(
            "fmi2SetReal",
            "value NULL, n = 1",
            Error,
            Same,
            |c| unsafe { fmi2SetReal(c.fmu.c, &vr("F_in"), 1, null()) },
        ),
        case("fmi2SetReal", "value reference 9999", Error, Same, |c| {
            c.fmu.set_real(9999, 1.0)
        }),
        case(
            "fmi2SetInteger",
            "tunable table_n = 3",
            OkIn(I | N | V),
            Same,
            |c| c.fmu.set_integer(vr("table_n"), 3),
        ),
        case(
            "fmi2SetInteger",
            "fixed thrust_model = 2",
            OkIn(I | N),
            Same,
            |c| c.fmu.set_integer(vr("thrust_model"), 2),
        ),
        case("fmi2SetInteger", "table_n = 65", Error, Same, |c| {
            c.fmu.set_integer(vr("table_n"), 65)
        }),
        case(
            "fmi2SetBoolean",
            "tunable skin_friction",
            OkIn(I | N | V),
            Same,
            |c| c.fmu.set_boolean(vr("skin_friction"), true),
        ),
        case(
            "fmi2SetBoolean",
            "fixed sensitivities",
            OkIn(I | N),
            Same,
            |c| c.fmu.set_boolean(vr("sensitivities"), false),
        ),
        case("fmi2SetBoolean", "an output (landed)", Error, Same, |c| {
            c.fmu.set_boolean(vr("landed"), true)
        }),
        case(
            "fmi2SetString",
            "n = 0",
            OkIn(I | N | V),
            Same,
            |c| unsafe { fmi2SetString(c.fmu.c, null(), 0, null()) },
        ),
        case("fmi2SetString", "vr 0", Error, Same, |c| {
            let s = cstr("x");
            unsafe { fmi2SetString(c.fmu.c, &0, 1, &s.as_ptr()) }
        }),
        // FMU states ------------------------------------------------------------------
        case("fmi2GetFMUstate", "a new state", Ok, Same, |c| {
            let mut p: FmuStatePtr = null_mut();
            let s = unsafe { fmi2GetFMUstate(c.fmu.c, &mut p) };
            assert_eq!(s == OK, !p.is_null());
            s
        }),
        case(
            "fmi2GetFMUstate",
            "FMUstate NULL",
            Error,
            Same,
            |c| unsafe { fmi2GetFMUstate(c.fmu.c, null_mut()) },
        ),
        case(
            "fmi2GetFMUstate",
            "overwrite a co-simulation instance's state",
            Error,
            Same,
            |c| unsafe { fmi2GetFMUstate(c.fmu.c, &mut c.cs_state) },
        ),
        case(
            "fmi2SetFMUstate",
            "a state from event mode",
            Ok,
            To(MeSt::EventMode),
            |c| unsafe { fmi2SetFMUstate(c.fmu.c, c.pe) },
        ),
        case(
            "fmi2SetFMUstate",
            "a state from continuous-time mode",
            Ok,
            To(MeSt::ContinuousTimeMode),
            |c| unsafe { fmi2SetFMUstate(c.fmu.c, c.pc) },
        ),
        case("fmi2SetFMUstate", "NULL", Error, Same, |c| unsafe {
            fmi2SetFMUstate(c.fmu.c, null_mut())
        }),
        case(
            "fmi2SetFMUstate",
            "a foreign pointer",
            Error,
            Same,
            |c| unsafe { fmi2SetFMUstate(c.fmu.c, foreign()) },
        ),
        case(
            "fmi2SetFMUstate",
            "a co-simulation instance's state",
            Error,
            Same,
            |c| unsafe { fmi2SetFMUstate(c.fmu.c, c.cs_state) },
        ),
        case("fmi2FreeFMUstate", "an own state", Ok, Same, |c| {
            let s = unsafe { fmi2FreeFMUstate(c.fmu.c, &mut c.pe) };
            assert!(s != OK || c.pe.is_null());
            s
        }),
        case(
            "fmi2FreeFMUstate",
            "a co-simulation instance's state",
            Error,
            Same,
            |c| unsafe { fmi2FreeFMUstate(c.fmu.c, &mut c.cs_state) },
        ),
        case(
            "fmi2SerializedFMUstateSize",
            "an own state",
            Ok,
            Same,
            |c| {
                let mut n = 0usize;
                let s = unsafe { fmi2SerializedFMUstateSize(c.fmu.c, c.pc, &mut n) };
                assert!(s != OK || n == c.bytes.len());
                s
            },
        ),
        case(
            "fmi2SerializedFMUstateSize",
            "size NULL",
            Error,
            Same,
            |c| unsafe { fmi2SerializedFMUstateSize(c.fmu.c, c.pc, null_mut()) },
        ),
        case(
            "fmi2SerializeFMUstate",
            "the event-mode state, same bytes",
            Ok,
            Same,
            |c| {
                let mut buf = vec![0u8; c.bytes.len()];
                let s = unsafe {
                    fmi2SerializeFMUstate(c.fmu.c, c.pe, buf.as_mut_ptr() as *mut c_char, buf.len())
                };
                assert!(s != OK || buf == c.bytes);
                s
            },
        ),
        case(
            "fmi2SerializeFMUstate",
            "one byte short",
            Error,
            Same,
            |c| {
                let mut buf = vec![0u8; c.bytes.len() - 1];
                unsafe {
                    fmi2SerializeFMUstate(c.fmu.c, c.pe, buf.as_mut_ptr() as *mut c_char, buf.len())
                }
            },
        ),
        case(
            "fmi2DeSerializeFMUstate",
            "the event-mode state, then set",
            Ok,
            To(MeSt::EventMode),
            |c| {
                let bytes = c.bytes.clone();
                let (s, p) = deserialize(c, &bytes);
                if s != OK {
                    return s;
                }
                unsafe { fmi2SetFMUstate(c.fmu.c, p) }
            },
        ),
        case(
            "fmi2DeSerializeFMUstate",
            "a co-simulation state saved in instantiated",
            Error,
            Same,
            |c| {
                let bytes = c.cs_instantiated.clone();
                let n = c.fmu.log.len();
                let (s, p) = deserialize(c, &bytes);
                assert!(p.is_null());
                let why = c.fmu.errors_since(n).join(" ");
                assert!(why.contains("CoSimulation"), "{why}");
                s
            },
        ),
        case(
            "fmi2DeSerializeFMUstate",
            "a co-simulation state saved in step complete",
            Error,
            Same,
            |c| {
                let bytes = c.cs_step_complete.clone();
                let (s, p) = deserialize(c, &bytes);
                assert!(p.is_null());
                s
            },
        ),
        case("fmi2DeSerializeFMUstate", "truncated", Error, Same, |c| {
            let bytes = c.bytes[..c.bytes.len() - 1].to_vec();
            deserialize(c, &bytes).0
        }),
        case(
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative = false",
            Error,
            Same,
            |c| {
                let (u, k, dk) = (vr("der(h)"), vr("h"), 1.0);
                let mut du = 0.0;
                unsafe { fmi2GetDirectionalDerivative(c.fmu.c, &u, 1, &k, 1, &dk, &mut du) }
            },
        ),
        // Model exchange ----------------------------------------------------------------
        case("fmi2EnterEventMode", "", Ok, To(MeSt::EventMode), |c| {
            c.fmu.enter_event_mode()
        }),
        case("fmi2NewDiscreteStates", "event info", Ok, Same, |c| {
            let (s, info) = c.fmu.new_discrete_states();
            if s == OK {
                assert_eq!(info.new_discrete_states_needed, 0);
                assert_eq!(info.terminate_simulation, 0);
                assert_eq!(info.nominals_of_continuous_states_changed, 0);
                assert_eq!(info.values_of_continuous_states_changed, 0);
                // The paper's motor burns to t_burn: a time event ahead.
                assert_eq!(info.next_event_time_defined, 1);
                assert!(info.next_event_time > 0.0, "{info:?}");
            }
            s
        }),
        case(
            "fmi2NewDiscreteStates",
            "fmi2EventInfo NULL",
            Error,
            Same,
            |c| unsafe { fmi2NewDiscreteStates(c.fmu.c, null_mut()) },
        ),
        case(
            "fmi2EnterContinuousTimeMode",
            "",
            Ok,
            To(MeSt::ContinuousTimeMode),
            |c| c.fmu.enter_continuous_time_mode(),
        ),
        case("fmi2CompletedIntegratorStep", "", Ok, Same, |c| {
            let (s, enter, terminate) = c.fmu.completed_step();
            if s == OK {
                assert_eq!((enter, terminate), (0, 0));
            }
            s
        }),
        case(
            "fmi2CompletedIntegratorStep",
            "enterEventMode NULL",
            Error,
            Same,
            |c| {
                let mut t = 0;
                unsafe { fmi2CompletedIntegratorStep(c.fmu.c, 1, null_mut(), &mut t) }
            },
        ),
        case(
            "fmi2CompletedIntegratorStep",
            "terminateSimulation NULL",
            Error,
            Same,
            |c| {
                let mut e = 0;
                unsafe { fmi2CompletedIntegratorStep(c.fmu.c, 0, &mut e, null_mut()) }
            },
        ),
        case("fmi2SetTime", "0.2 s", Ok, Same, |c| {
            let s = c.fmu.set_time(0.2);
            if s == OK {
                // fmi2GetReal of the derivatives follows the time: the thrust is a function
                // of it.
                assert!(c.fmu.derivatives().1.iter().all(|d| d.is_finite()));
            }
            s
        }),
        case("fmi2SetTime", "NaN", Error, Same, |c| {
            c.fmu.set_time(f64::NAN)
        }),
        case("fmi2SetTime", "+inf", Error, Same, |c| {
            c.fmu.set_time(f64::INFINITY)
        }),
        case("fmi2SetTime", "-inf", Error, Same, |c| {
            c.fmu.set_time(f64::NEG_INFINITY)
        }),
        case(
            "fmi2SetContinuousStates",
            "the states as they are",
            Ok,
            Same,
            |c| {
                let x = states_now(c);
                c.fmu.set_states(&x)
            },
        ),
        case("fmi2SetContinuousStates", "moved states", Ok, Same, |c| {
            let mut x = states_now(c);
            x[1] += 1.0;
            x[3] += 2.0;
            let s = c.fmu.set_states(&x);
            if s == OK {
                assert_eq!(states_now(c), x);
                assert_eq!(c.fmu.real("h"), x[1]);
            }
            s
        }),
        case(
            "fmi2SetContinuousStates",
            &format!("nx = {} (one too few)", NX - 1),
            Error,
            Same,
            |c| {
                let x = states_now(c);
                c.fmu.set_states(&x[..NX - 1])
            },
        ),
        case(
            "fmi2SetContinuousStates",
            &format!("nx = {} (one too many)", NX + 1),
            Error,
            Same,
            |c| {
                let mut x = states_now(c).to_vec();
                x.push(0.0);
                c.fmu.set_states(&x)
            },
        ),
        case(
            "fmi2SetContinuousStates",
            &format!("x NULL, nx = {NX}"),
            Error,
            Same,
            |c| unsafe { fmi2SetContinuousStates(c.fmu.c, null(), NX) },
        ),
        case(
            "fmi2SetContinuousStates",
            "x NULL, nx = 0",
            Error,
            Same,
            |c| unsafe { fmi2SetContinuousStates(c.fmu.c, null(), 0) },
        ),
        case(
            "fmi2SetContinuousStates",
            "m = NaN: refused, nothing changed",
            Error,
            Same,
            |c| {
                let before = states_now(c);
                let mut x = before;
                x[0] += 1.0;
                x[4] = f64::NAN;
                let s = c.fmu.set_states(&x);
                assert_eq!(
                    states_now(c).map(f64::to_bits),
                    before.map(f64::to_bits),
                    "a refused fmi2SetContinuousStates changed the states"
                );
                s
            },
        ),
        case("fmi2SetContinuousStates", "vz = -inf", Error, Same, |c| {
            let mut x = states_now(c);
            x[3] = f64::NEG_INFINITY;
            c.fmu.set_states(&x)
        }),
        case(
            "fmi2GetContinuousStates",
            &format!("nx = {NX}"),
            Ok,
            Same,
            |c| {
                let (s, x) = c.fmu.states();
                if s == OK {
                    assert!(x.iter().all(|v| v.is_finite()), "{x:?}");
                    assert_eq!(x[4], c.fmu.real("m"));
                }
                s
            },
        ),
        case(
            "fmi2GetContinuousStates",
            &format!("nx = {} (one too few)", NX - 1),
            Error,
            Same,
            |c| {
                let mut x = [f64::NAN; NX - 1];
                let s = unsafe { fmi2GetContinuousStates(c.fmu.c, x.as_mut_ptr(), NX - 1) };
                assert!(x.iter().all(|v| v.is_nan()), "a refused call wrote {x:?}");
                s
            },
        ),
        case(
            "fmi2GetContinuousStates",
            "x NULL",
            Error,
            Same,
            |c| unsafe { fmi2GetContinuousStates(c.fmu.c, null_mut(), NX) },
        ),
        case(
            "fmi2GetDerivatives",
            &format!("nx = {NX} (not finite in Error: vx = 1e200)"),
            OkIn(N | V | C | T),
            Same,
            |c| {
                let (s, dx) = c.fmu.derivatives();
                if s == OK {
                    assert!(dx.iter().all(|v| v.is_finite()), "{dx:?}");
                    assert!(dx[4] <= 0.0, "the mass grows: {dx:?}");
                } else {
                    assert!(dx.iter().all(|v| v.is_nan()), "a refused call wrote {dx:?}");
                }
                s
            },
        ),
        case(
            "fmi2GetDerivatives",
            &format!("nx = {} (one too many)", NX + 1),
            Error,
            Same,
            |c| {
                let mut dx = [0.0; NX + 1];
                unsafe { fmi2GetDerivatives(c.fmu.c, dx.as_mut_ptr(), NX + 1) }
            },
        ),
        case("fmi2GetDerivatives", "dx NULL", Error, Same, |c| unsafe {
            fmi2GetDerivatives(c.fmu.c, null_mut(), NX)
        }),
        case(
            "fmi2GetEventIndicators",
            &format!("ni = {NI}"),
            Ok,
            Same,
            |c| {
                let (s, z) = c.fmu.indicators();
                if s == OK {
                    assert!(z.iter().all(|v| v.is_finite()), "{z:?}");
                }
                s
            },
        ),
        case(
            "fmi2GetEventIndicators",
            &format!("ni = {} (one too few)", NI - 1),
            Error,
            Same,
            |c| {
                let mut z = [0.0; NI - 1];
                unsafe { fmi2GetEventIndicators(c.fmu.c, z.as_mut_ptr(), NI - 1) }
            },
        ),
        case(
            "fmi2GetEventIndicators",
            "ni = 0, NULL",
            Error,
            Same,
            |c| unsafe { fmi2GetEventIndicators(c.fmu.c, null_mut(), 0) },
        ),
        case(
            "fmi2GetNominalsOfContinuousStates",
            &format!("nx = {NX}"),
            Ok,
            Same,
            |c| {
                let mut x = [f64::NAN; NX];
                let s = unsafe { fmi2GetNominalsOfContinuousStates(c.fmu.c, x.as_mut_ptr(), NX) };
                if s == OK {
                    assert_eq!(x, [1.0; NX]); // no nominal values declared
                }
                s
            },
        ),
        case(
            "fmi2GetNominalsOfContinuousStates",
            "nx = 1",
            Error,
            Same,
            |c| {
                let mut x = [0.0; 1];
                unsafe { fmi2GetNominalsOfContinuousStates(c.fmu.c, x.as_mut_ptr(), 1) }
            },
        ),
        case(
            "fmi2GetNominalsOfContinuousStates",
            "x NULL",
            Error,
            Same,
            |c| unsafe { fmi2GetNominalsOfContinuousStates(c.fmu.c, null_mut(), NX) },
        ),
        // Co-simulation functions: refused in every state, with a message that says so.
        case("fmi2SetRealInputDerivatives", "", Error, Same, |c| {
            let (v, order, x) = (vr("F_in"), 1, 10.0);
            unsafe { fmi2SetRealInputDerivatives(c.fmu.c, &v, 1, &order, &x) }
        }),
        case("fmi2GetRealOutputDerivatives", "", Error, Same, |c| {
            let (v, order) = (vr("h"), 1);
            let mut x = 0.0;
            unsafe { fmi2GetRealOutputDerivatives(c.fmu.c, &v, 1, &order, &mut x) }
        }),
        case("fmi2DoStep", "0.1 s", Error, Same, |c| {
            c.fmu.do_step(0.0, 0.1)
        }),
        case("fmi2CancelStep", "", Error, Same, |c| unsafe {
            fmi2CancelStep(c.fmu.c)
        }),
        case("fmi2GetStatus", "", Error, Same, |c| {
            let mut s = Status::Fatal;
            unsafe { fmi2GetStatus(c.fmu.c, DO_STEP_STATUS, &mut s) }
        }),
        case("fmi2GetRealStatus", "", Error, Same, |c| {
            c.fmu.last_successful_time().0
        }),
        case("fmi2GetIntegerStatus", "", Error, Same, |c| {
            let mut i = 0;
            unsafe { fmi2GetIntegerStatus(c.fmu.c, DO_STEP_STATUS, &mut i) }
        }),
        case("fmi2GetBooleanStatus", "", Error, Same, |c| {
            c.fmu.terminated().0
        }),
        case("fmi2GetStringStatus", "", Error, Same, |c| {
            let mut s: *const c_char = null();
            unsafe { fmi2GetStringStatus(c.fmu.c, PENDING_STATUS, &mut s) }
        }),
    ]
}

/// A fresh model-exchange instance in state `st`, holding FMU states taken in event mode
/// and in continuous-time mode.
fn prepare(st: MeSt) -> Ctx {
    let fmu = Fmu::model_exchange("me", false);
    fmu.drive_me(MeSt::EventMode);
    let mut pe: FmuStatePtr = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut pe) }, OK);
    let bytes = serialize(&fmu, pe);
    assert_eq!(fmu.reset(), OK);
    fmu.drive_me(MeSt::ContinuousTimeMode);
    let mut pc: FmuStatePtr = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut pc) }, OK);
    assert_eq!(fmu.reset(), OK);
    fmu.drive_me(st);
    let cs = Fmu::new();
    let mut p: FmuStatePtr = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(cs.c, &mut p) }, OK);
    let cs_instantiated = serialize(&cs, p);
    cs.drive(St::StepComplete);
    assert_eq!(unsafe { fmi2GetFMUstate(cs.c, &mut p) }, OK);
    let cs_step_complete = serialize(&cs, p);
    Ctx {
        fmu,
        st,
        pe,
        pc,
        bytes,
        cs_instantiated,
        cs_step_complete,
        _cs: cs,
        cs_state: p,
    }
}

#[test]
fn the_model_description_declares_these_sizes() {
    assert_eq!(unknowns_in("Derivatives"), NX);
    assert_eq!(event_indicators_declared(), NI);
    // The states it declares, in the order of the state vector, are the model's.
    assert_eq!(state_names(), rocket3dof_model::hybrid::STATE_NAMES);
}

#[test]
fn every_function_in_every_model_exchange_state() {
    let cases = cases();
    let mut table = Vec::new();
    let mut calls = 0;
    for case in &cases {
        let mut line = format!("{:<34} {:<50}", case.function, case.variant);
        for st in ME_STATES {
            let mut ctx = prepare(st);
            assert_eq!(probe_me(&ctx.fmu), st, "could not drive into {st:?}");
            let here = allowed(case.function) & bit(st) != 0;
            let want = match (here, case.want) {
                (false, _) => ERROR,
                (true, Want::Ok) => OK,
                (true, Want::Error) => ERROR,
                (true, Want::OkIn(s)) if s & bit(st) != 0 => OK,
                (true, Want::OkIn(_)) => ERROR,
            };
            let what = format!("{} ({}) in {st:?}", case.function, case.variant);
            let n = ctx.fmu.log.len();
            let status = (case.run)(&mut ctx);
            ctx.fmu.check_log_since(n, &what, status);
            calls += 1;
            assert_eq!(status, want, "{what}: {:?}", ctx.fmu.log.since(n));
            let errors = ctx.fmu.errors_since(n);
            if co_simulation_only(case.function) {
                assert!(
                    errors.iter().any(|e| e.contains(case.function)
                        && e.contains("is a function of CoSimulation")
                        && e.contains("instantiated for ModelExchange")),
                    "{what}: refused without saying it belongs to co-simulation: {errors:?}"
                );
            } else if !here {
                assert!(
                    errors
                        .iter()
                        .any(|e| e.contains(case.function) && e.contains("not allowed")),
                    "{what}: refused without saying why: {errors:?}"
                );
            }
            let after = match (status, case.next) {
                (OK, Next::To(next)) => next,
                _ => st,
            };
            assert_eq!(probe_me(&ctx.fmu), after, "{what}: wrong state afterwards");
            line.push_str(if status == OK { "  ok " } else { "  err" });
        }
        table.push(line);
    }
    println!(
        "{:<34} {:<50}  inst init evnt cont term err",
        "function", "arguments"
    );
    for line in &table {
        println!("{line}");
    }
    println!(
        "{} cases x {} states = {calls} calls",
        cases.len(),
        ME_STATES.len()
    );
    for f in EXPORTED_WITH_INSTANCE {
        assert!(cases.iter().any(|c| c.function == *f), "no case for {f}");
        allowed(f); // every function has a row
    }
}

/// Every exported function that takes an instance.
const EXPORTED_WITH_INSTANCE: &[&str] = &[
    "fmi2SetDebugLogging",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetNominalsOfContinuousStates",
];

type Call = fn(&Fmu) -> Status;

/// The model-exchange functions in a co-simulation instance: refused in every state of
/// co-simulation, with a message that says they belong to model exchange.
#[test]
fn model_exchange_functions_are_refused_by_a_co_simulation_instance() {
    for st in STATES {
        let fmu = Fmu::new();
        fmu.drive(st);
        let calls: [(&str, Call); 10] = [
            ("fmi2EnterEventMode", |f| f.enter_event_mode()),
            ("fmi2NewDiscreteStates", |f| f.new_discrete_states().0),
            ("fmi2EnterContinuousTimeMode", |f| {
                f.enter_continuous_time_mode()
            }),
            ("fmi2CompletedIntegratorStep", |f| f.completed_step().0),
            ("fmi2SetTime", |f| f.set_time(1.0)),
            ("fmi2SetContinuousStates", |f| f.set_states(&[0.0; NX])),
            ("fmi2GetEventIndicators", |f| f.indicators().0),
            ("fmi2GetContinuousStates", |f| f.states().0),
            ("fmi2GetDerivatives", |f| f.derivatives().0),
            ("fmi2GetNominalsOfContinuousStates", |f| {
                let mut x = [0.0; NX];
                unsafe { fmi2GetNominalsOfContinuousStates(f.c, x.as_mut_ptr(), NX) }
            }),
        ];
        for (name, call) in calls {
            let n = fmu.log.len();
            let s = call(&fmu);
            fmu.check_log_since(n, name, s);
            assert_eq!(s, ERROR, "{name} in co-simulation {st:?}");
            let why = fmu.errors_since(n).join(" ");
            assert!(
                why.contains(name) && why.contains("is a function of ModelExchange"),
                "{name} in {st:?}: {why}"
            );
            assert_eq!(probe(&fmu), st, "{name} changed the state");
        }
        // A model-exchange state's bytes are refused too.
        let me = Fmu::model_exchange("me", false);
        me.drive_me(MeSt::ContinuousTimeMode);
        let mut p: FmuStatePtr = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(me.c, &mut p) }, OK);
        let bytes = serialize(&me, p);
        let mut q: FmuStatePtr = null_mut();
        let n = fmu.log.len();
        let s = unsafe {
            fmi2DeSerializeFMUstate(fmu.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut q)
        };
        assert_eq!(s, ERROR);
        assert!(q.is_null());
        assert!(fmu.errors_since(n).join(" ").contains("ModelExchange"));
        assert_eq!(
            unsafe { fmi2SetFMUstate(fmu.c, p) },
            ERROR,
            "another instance's state"
        );
    }
}

/// fmi2FreeInstance in every model-exchange state, with FMU states the host never freed.
#[test]
fn free_instance_in_every_state_with_states_left_over() {
    for st in ME_STATES {
        let fmu = Fmu::model_exchange("me", true);
        fmu.drive_me(st);
        for _ in 0..3 {
            let mut q: FmuStatePtr = null_mut();
            assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut q) }, OK);
        }
        drop(fmu); // the leak check is memory.rs and scripts/valgrind
    }
}

/// A NULL component is refused by every model-exchange function (there is no instance to
/// log through), and a model-exchange instance is made without callbacks or a logger too.
#[test]
fn null_component_and_instantiation_variants() {
    let c: Component = null_mut();
    let mut x = [0.0; NX];
    let mut z = [0.0; NI];
    let mut info = EventInfo::default();
    let (mut enter, mut terminate) = (0, 0);
    let statuses = unsafe {
        [
            fmi2EnterEventMode(c),
            fmi2NewDiscreteStates(c, &mut info),
            fmi2EnterContinuousTimeMode(c),
            fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut terminate),
            fmi2SetTime(c, 0.0),
            fmi2SetContinuousStates(c, x.as_ptr(), NX),
            fmi2GetEventIndicators(c, z.as_mut_ptr(), NI),
            fmi2GetContinuousStates(c, x.as_mut_ptr(), NX),
            fmi2GetDerivatives(c, x.as_mut_ptr(), NX),
            fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), NX),
        ]
    };
    assert_eq!(statuses, [ERROR; 10]);
    let guid = cstr(rocket3dof::GUID);
    let name = cstr("me");
    for functions in [
        None,
        Some(CallbackFunctions {
            logger: None,
            ..callbacks(&Log::default())
        }),
    ] {
        let cb = functions
            .as_ref()
            .map_or(std::ptr::null(), |f| f as *const _);
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                MODEL_EXCHANGE,
                guid.as_ptr(),
                std::ptr::null(),
                cb,
                0,
                1,
            )
        };
        assert!(!c.is_null());
        unsafe {
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            assert_eq!(fmi2ExitInitializationMode(c), OK);
            assert_eq!(fmi2NewDiscreteStates(c, &mut info), OK);
            assert_eq!(fmi2SetTime(c, 1.0), ERROR); // nowhere to log, still refused
            assert_eq!(fmi2DoStep(c, 0.0, 1.0, 0), ERROR);
            fmi2FreeInstance(c);
        }
    }
}

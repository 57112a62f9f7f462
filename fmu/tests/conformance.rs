//! Conformance matrix: every exported FMI 2.0 function, called in every state of the
//! co-simulation state machine that this (synchronous) slave can reach, with valid and
//! invalid arguments. The expected table is written here from the standard (FMI 2.0.4,
//! section 4.2.4, "State Machine of Calling Sequence from Master to Slave"), independently
//! of the FMU's own `Call::allowed`:
//!
//! - a call the standard allows must give its documented result (OK for valid arguments;
//!   fmi2Error with a logged reason for invalid ones; fmi2Discard for a status the slave
//!   cannot give, section 2.1.3; fmi2Error with a reason for functions whose capability flag
//!   is false);
//! - a call it does not allow must return fmi2Error with a logged reason, and leave the
//!   instance in the state it was in;
//! - nothing crashes, nothing panics inside the FMU (an "internal error" log fails the test).
//!
//! The states stepInProgress and stepCanceled never occur (doStep is synchronous), fatal is
//! never entered. How each reachable state is entered: see `common::Fmu::drive`.

mod common;

use std::ffi::c_char;
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

use common::*;

const I: u8 = 1 << 0;
const N: u8 = 1 << 1;
const C: u8 = 1 << 2;
const F: u8 = 1 << 3;
const T: u8 = 1 << 4;
const E: u8 = 1 << 5;
const ALL: u8 = I | N | C | F | T | E;

fn bit(st: St) -> u8 {
    match st {
        St::Instantiated => I,
        St::InitializationMode => N,
        St::StepComplete => C,
        St::StepFailed => F,
        St::Terminated => T,
        St::Error => E,
    }
}

/// FMI 2.0.4, table of section 4.2.4 (co-simulation), restricted to the states above.
/// Footnotes that depend on the variable (which variables may be set where) are the
/// `Want::OkIn` of the individual cases. The standard's notes 2 and 8 allow Get* of outputs
/// in initializationMode and stepFailed; this FMU also answers for parameters there (their
/// values are defined), which the standard does not forbid.
fn allowed(function: &str) -> u8 {
    match function {
        "fmi2SetDebugLogging" | "fmi2Reset" => ALL,
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => I,
        "fmi2ExitInitializationMode" => N,
        "fmi2Terminate" => C | F,
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => N | C | F | T | E,
        "fmi2SetReal" | "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => I | N | C,
        "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => ALL,
        "fmi2GetDirectionalDerivative" => N | C | F | T | E,
        "fmi2SetRealInputDerivatives" => I | N | C,
        "fmi2GetRealOutputDerivatives" => C | F | T | E,
        "fmi2DoStep" => C,
        "fmi2CancelStep" => 0, // stepInProgress only
        "fmi2GetStatus"
        | "fmi2GetRealStatus"
        | "fmi2GetIntegerStatus"
        | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => C | F | T,
        other => panic!("no row for {other}"),
    }
}

/// What a call must return where the table allows it.
#[derive(Clone, Copy, Debug)]
enum Want {
    Ok,
    Error,
    Discard,
    /// OK in these of the allowed states, fmi2Error (with a reason) in the others.
    OkIn(u8),
}

/// The state after a successful call.
#[derive(Clone, Copy, Debug)]
enum Next {
    Same,
    To(St),
}

/// What a case works on: a fresh instance in the state under test, an FMU state `pc` taken
/// from the same instance in StepComplete, and that state's serialized bytes.
struct Ctx {
    fmu: Fmu,
    st: St,
    pc: FmuStatePtr,
    bytes: Vec<u8>,
    /// The FMU's current time (for doStep).
    time: f64,
}

struct Case {
    function: &'static str,
    variant: &'static str,
    want: Want,
    next: Next,
    run: fn(&mut Ctx) -> Status,
}

static CALLS: AtomicUsize = AtomicUsize::new(0);

fn vrs_of(pred: impl Fn(&ModelVariable) -> bool) -> Vec<u32> {
    model_variables()
        .iter()
        .filter(|v| pred(v))
        .map(|v| v.vr)
        .collect()
}

fn reals() -> Vec<u32> {
    vrs_of(|v| v.ty == Ty::Real)
}

/// A pointer that this instance never made.
fn foreign() -> FmuStatePtr {
    static mut NOT_A_STATE: [u64; 64] = [0; 64];
    std::ptr::addr_of_mut!(NOT_A_STATE) as FmuStatePtr
}

fn get_reals(c: &Ctx, vrs: &[u32]) -> (Status, Vec<f64>) {
    let mut out = vec![f64::NAN; vrs.len()];
    let s = unsafe { fmi2GetReal(c.fmu.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
    (s, out)
}

fn set_reals(c: &Ctx, vrs: &[u32], values: &[f64]) -> Status {
    assert_eq!(vrs.len(), values.len());
    unsafe { fmi2SetReal(c.fmu.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
}

fn cases() -> Vec<Case> {
    use Next::*;
    use Want::*;
    let case = |function, variant, want, next, run| Case {
        function,
        variant,
        want,
        next,
        run,
    };
    vec![
        // fmi2SetDebugLogging ---------------------------------------------------------------
        case(
            "fmi2SetDebugLogging",
            "on, all categories (n = 0)",
            Ok,
            Same,
            |c| unsafe { fmi2SetDebugLogging(c.fmu.c, 1, 0, null()) },
        ),
        case(
            "fmi2SetDebugLogging",
            "off, all categories",
            Ok,
            Same,
            |c| unsafe { fmi2SetDebugLogging(c.fmu.c, 0, 0, null()) },
        ),
        case(
            "fmi2SetDebugLogging",
            "every known category",
            Ok,
            Same,
            |c| {
                let names: Vec<_> = [
                    "logStatusError",
                    "logStatusWarning",
                    "logEvents",
                    "logCalls",
                ]
                .iter()
                .map(|s| cstr(s))
                .collect();
                let ptrs: Vec<*const c_char> = names.iter().map(|s| s.as_ptr()).collect();
                unsafe { fmi2SetDebugLogging(c.fmu.c, 1, ptrs.len(), ptrs.as_ptr()) }
            },
        ),
        case(
            "fmi2SetDebugLogging",
            "10,000 category names",
            Ok,
            Same,
            |c| {
                let name = cstr("logCalls");
                let ptrs = vec![name.as_ptr(); 10_000];
                unsafe { fmi2SetDebugLogging(c.fmu.c, 1, ptrs.len(), ptrs.as_ptr()) }
            },
        ),
        case(
            "fmi2SetDebugLogging",
            "unknown category",
            Error,
            Same,
            |c| {
                let name = cstr("logEverything");
                let ptrs = [name.as_ptr()];
                unsafe { fmi2SetDebugLogging(c.fmu.c, 1, 1, ptrs.as_ptr()) }
            },
        ),
        case(
            "fmi2SetDebugLogging",
            "categories NULL, n = 1",
            Error,
            Same,
            |c| unsafe { fmi2SetDebugLogging(c.fmu.c, 1, 1, null()) },
        ),
        case(
            "fmi2SetDebugLogging",
            "a NULL category name",
            Error,
            Same,
            |c| {
                let ptrs = [null::<c_char>()];
                unsafe { fmi2SetDebugLogging(c.fmu.c, 1, 1, ptrs.as_ptr()) }
            },
        ),
        // fmi2SetupExperiment ---------------------------------------------------------------
        case(
            "fmi2SetupExperiment",
            "tolerance 1e-8, start 0, stop 100",
            Ok,
            Same,
            |c| unsafe { fmi2SetupExperiment(c.fmu.c, 1, 1e-8, 0.0, 1, 100.0) },
        ),
        case(
            "fmi2SetupExperiment",
            "undefined tolerance NaN, no stop",
            Ok,
            Same,
            |c| unsafe { fmi2SetupExperiment(c.fmu.c, 0, f64::NAN, 0.0, 0, f64::NAN) },
        ),
        case(
            "fmi2SetupExperiment",
            "tolerance NaN",
            Error,
            Same,
            |c| unsafe { fmi2SetupExperiment(c.fmu.c, 1, f64::NAN, 0.0, 0, 0.0) },
        ),
        case(
            "fmi2SetupExperiment",
            "tolerance 0.5",
            Error,
            Same,
            |c| unsafe { fmi2SetupExperiment(c.fmu.c, 1, 0.5, 0.0, 0, 0.0) },
        ),
        case(
            "fmi2SetupExperiment",
            "tolerance -1e-8",
            Error,
            Same,
            |c| unsafe { fmi2SetupExperiment(c.fmu.c, 1, -1e-8, 0.0, 0, 0.0) },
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
            "startTime -inf",
            Error,
            Same,
            |c| unsafe { fmi2SetupExperiment(c.fmu.c, 0, 0.0, f64::NEG_INFINITY, 0, 0.0) },
        ),
        case(
            "fmi2SetupExperiment",
            "stopTime before startTime",
            Error,
            Same,
            |c| unsafe { fmi2SetupExperiment(c.fmu.c, 0, 0.0, 10.0, 1, 5.0) },
        ),
        case(
            "fmi2SetupExperiment",
            "stopTime NaN",
            Error,
            Same,
            |c| unsafe { fmi2SetupExperiment(c.fmu.c, 0, 0.0, 0.0, 1, f64::NAN) },
        ),
        // Mode changes --------------------------------------------------------------------
        case(
            "fmi2EnterInitializationMode",
            "",
            Ok,
            To(St::InitializationMode),
            |c| unsafe { fmi2EnterInitializationMode(c.fmu.c) },
        ),
        case(
            "fmi2ExitInitializationMode",
            "",
            Ok,
            To(St::StepComplete),
            |c| unsafe { fmi2ExitInitializationMode(c.fmu.c) },
        ),
        case("fmi2Terminate", "", Ok, To(St::Terminated), |c| unsafe {
            fmi2Terminate(c.fmu.c)
        }),
        case("fmi2Reset", "", Ok, To(St::Instantiated), |c| unsafe {
            fmi2Reset(c.fmu.c)
        }),
        // fmi2GetReal -----------------------------------------------------------------------
        case(
            "fmi2GetReal",
            "every Real variable, all finite",
            Ok,
            Same,
            |c| {
                let vrs = reals();
                let (s, out) = get_reals(c, &vrs);
                if s == OK {
                    for (vr, x) in vrs.iter().zip(&out) {
                        assert!(x.is_finite(), "{:?}: vr {vr} = {x}", c.st);
                    }
                }
                s
            },
        ),
        case(
            "fmi2GetReal",
            "n = 0 with NULL arrays",
            Ok,
            Same,
            |c| unsafe { fmi2GetReal(c.fmu.c, null(), 0, null_mut()) },
        ),
        case("fmi2GetReal", "vr NULL, n = 1", Error, Same, |c| {
            let mut x = 0.0;
            unsafe { fmi2GetReal(c.fmu.c, null(), 1, &mut x) }
        }),
        case(
            "fmi2GetReal",
            "value NULL, n = 1",
            Error,
            Same,
            |c| unsafe { fmi2GetReal(c.fmu.c, &0, 1, null_mut()) },
        ),
        case("fmi2GetReal", "value reference 9999", Error, Same, |c| {
            get_reals(c, &[9999]).0
        }),
        case(
            "fmi2GetReal",
            "value reference u32::MAX",
            Error,
            Same,
            |c| get_reals(c, &[u32::MAX]).0,
        ),
        case(
            "fmi2GetReal",
            "valid then invalid: array untouched",
            Error,
            Same,
            |c| {
                let (s, out) = get_reals(c, &[0, 9999]);
                assert!(
                    out[0].is_nan(),
                    "a refused fmi2GetReal wrote value[0] = {}",
                    out[0]
                );
                s
            },
        ),
        case("fmi2GetReal", "a Boolean variable", Error, Same, |c| {
            get_reals(c, &[vr("skin_friction")]).0
        }),
        case("fmi2GetReal", "an Integer variable", Error, Same, |c| {
            get_reals(c, &[vr("table_n")]).0
        }),
        case(
            "fmi2GetReal",
            "a switch (thrust_model, an Integer)",
            Error,
            Same,
            |c| get_reals(c, &[vr("thrust_model")]).0,
        ),
        case("fmi2GetReal", "100,000 values", Ok, Same, |c| {
            let vrs: Vec<u32> = reals().into_iter().cycle().take(100_000).collect();
            let (s, out) = get_reals(c, &vrs);
            if s == OK {
                assert!(out.iter().all(|x| !x.is_nan()));
            }
            s
        }),
        // fmi2GetInteger / fmi2GetBoolean / fmi2GetString -------------------------------------
        case(
            "fmi2GetInteger",
            "every Integer variable, the switches among them",
            Ok,
            Same,
            |c| {
                let vrs = vrs_of(|v| v.ty == Ty::Integer);
                assert!(
                    vrs.contains(&vr("after_impact")),
                    "the switches are Integers"
                );
                let mut out = vec![i32::MIN; vrs.len()];
                let s =
                    unsafe { fmi2GetInteger(c.fmu.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
                if s == OK {
                    assert!(out.iter().all(|&x| x != i32::MIN));
                }
                s
            },
        ),
        case("fmi2GetInteger", "a Real variable", Error, Same, |c| {
            c.fmu.get_integer(vr("m0")).0
        }),
        case("fmi2GetInteger", "value reference 9999", Error, Same, |c| {
            c.fmu.get_integer(9999).0
        }),
        case(
            "fmi2GetInteger",
            "value NULL, n = 1",
            Error,
            Same,
            |c| unsafe { fmi2GetInteger(c.fmu.c, &vr("table_n"), 1, null_mut()) },
        ),
        case("fmi2GetInteger", "n = 0", Ok, Same, |c| unsafe {
            fmi2GetInteger(c.fmu.c, null(), 0, null_mut())
        }),
        case("fmi2GetBoolean", "every Boolean variable", Ok, Same, |c| {
            let vrs = vrs_of(|v| v.ty == Ty::Boolean);
            let mut out = vec![-1; vrs.len()];
            let s = unsafe { fmi2GetBoolean(c.fmu.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
            if s == OK {
                assert!(out.iter().all(|&x| x == 0 || x == 1), "{out:?}");
            }
            s
        }),
        case("fmi2GetBoolean", "a Real variable", Error, Same, |c| {
            c.fmu.get_boolean(vr("h")).0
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
            "vr 0 (there are no String variables)",
            Error,
            Same,
            |c| {
                let mut s: *const c_char = null();
                unsafe { fmi2GetString(c.fmu.c, &0, 1, &mut s) }
            },
        ),
        case(
            "fmi2GetString",
            "value NULL, n = 1",
            Error,
            Same,
            |c| unsafe { fmi2GetString(c.fmu.c, &0, 1, null_mut()) },
        ),
        // fmi2SetReal -----------------------------------------------------------------------
        case(
            "fmi2SetReal",
            "tunable parameter CD = 0.3",
            OkIn(I | N | C),
            Same,
            |c| {
                let s = c.fmu.set_real(vr("CD"), 0.3);
                if s == OK && c.st != St::Instantiated {
                    assert_eq!(c.fmu.get_real(vr("CD")), (OK, 0.3));
                }
                s
            },
        ),
        case(
            "fmi2SetReal",
            "input F_in = 100",
            OkIn(I | N | C),
            Same,
            |c| c.fmu.set_real(vr("F_in"), 100.0),
        ),
        case(
            "fmi2SetReal",
            "fixed parameter m0 = 30 (note 6)",
            OkIn(I | N),
            Same,
            |c| c.fmu.set_real(vr("m0"), 30.0),
        ),
        case("fmi2SetReal", "an output (h)", Error, Same, |c| {
            c.fmu.set_real(vr("h"), 1.0)
        }),
        case("fmi2SetReal", "CD = NaN", Error, Same, |c| {
            c.fmu.set_real(vr("CD"), f64::NAN)
        }),
        case("fmi2SetReal", "CD = +inf", Error, Same, |c| {
            c.fmu.set_real(vr("CD"), f64::INFINITY)
        }),
        case("fmi2SetReal", "Isp = -1", Error, Same, |c| {
            c.fmu.set_real(vr("Isp"), -1.0)
        }),
        case(
            "fmi2SetReal",
            "one bad value refuses all",
            Error,
            Same,
            |c| {
                let s = set_reals(c, &[vr("CD"), vr("Isp")], &[0.5, f64::NAN]);
                if c.st != St::Instantiated {
                    let cd = c.fmu.get_real(vr("CD")).1;
                    assert_ne!(cd, 0.5, "a refused fmi2SetReal changed CD");
                }
                s
            },
        ),
        case(
            "fmi2SetReal",
            "n = 0 with NULL arrays",
            OkIn(I | N | C),
            Same,
            |c| unsafe { fmi2SetReal(c.fmu.c, null(), 0, null()) },
        ),
        case(
            "fmi2SetReal",
            "value NULL, n = 1",
            Error,
            Same,
            |c| unsafe { fmi2SetReal(c.fmu.c, &vr("CD"), 1, null()) },
        ),
        case("fmi2SetReal", "value reference 9999", Error, Same, |c| {
            c.fmu.set_real(9999, 1.0)
        }),
        case("fmi2SetReal", "a Boolean variable", Error, Same, |c| {
            c.fmu.set_real(vr("skin_friction"), 1.0)
        }),
        case("fmi2SetReal", "an Integer variable", Error, Same, |c| {
            c.fmu.set_real(vr("table_n"), 3.0)
        }),
        case("fmi2SetReal", "10,000 values", OkIn(I | N | C), Same, |c| {
            let vrs = vec![vr("CD"); 10_000];
            let values: Vec<f64> = (0..10_000).map(|i| 0.2 + i as f64 * 1e-6).collect();
            set_reals(c, &vrs, &values)
        }),
        // fmi2SetInteger / fmi2SetBoolean / fmi2SetString -------------------------------------
        case(
            "fmi2SetInteger",
            "table_n = 3",
            OkIn(I | N | C),
            Same,
            |c| c.fmu.set_integer(vr("table_n"), 3),
        ),
        case("fmi2SetInteger", "table_n = 65", Error, Same, |c| {
            c.fmu.set_integer(vr("table_n"), 65)
        }),
        case(
            "fmi2SetInteger",
            "fixed switch thrust_model = 2 (table)",
            OkIn(I | N),
            Same,
            |c| c.fmu.set_integer(vr("thrust_model"), 2),
        ),
        case("fmi2SetInteger", "thrust_model = 7", Error, Same, |c| {
            c.fmu.set_integer(vr("thrust_model"), 7)
        }),
        case("fmi2SetInteger", "a Real variable", Error, Same, |c| {
            c.fmu.set_integer(vr("CD"), 1)
        }),
        case(
            "fmi2SetInteger",
            "n = 0",
            OkIn(I | N | C),
            Same,
            |c| unsafe { fmi2SetInteger(c.fmu.c, null(), 0, null()) },
        ),
        case(
            "fmi2SetBoolean",
            "skin_friction = 7 (nonzero: true)",
            OkIn(I | N | C),
            Same,
            |c| {
                let s = unsafe { fmi2SetBoolean(c.fmu.c, &vr("skin_friction"), 1, &7) };
                if s == OK && c.st != St::Instantiated {
                    assert_eq!(c.fmu.get_boolean(vr("skin_friction")), (OK, 1));
                }
                s
            },
        ),
        case(
            "fmi2SetBoolean",
            "an output (apogee_reached)",
            Error,
            Same,
            |c| c.fmu.set_boolean(vr("apogee_reached"), true),
        ),
        case("fmi2SetBoolean", "a Real variable", Error, Same, |c| {
            c.fmu.set_boolean(vr("CD"), true)
        }),
        case(
            "fmi2SetString",
            "n = 0",
            OkIn(I | N | C),
            Same,
            |c| unsafe { fmi2SetString(c.fmu.c, null(), 0, null()) },
        ),
        case("fmi2SetString", "vr 0", Error, Same, |c| {
            let s = cstr("x");
            unsafe { fmi2SetString(c.fmu.c, &0, 1, &s.as_ptr()) }
        }),
        // FMU states ------------------------------------------------------------------------
        case("fmi2GetFMUstate", "a new state", Ok, Same, |c| {
            let mut p: FmuStatePtr = null_mut();
            let s = unsafe { fmi2GetFMUstate(c.fmu.c, &mut p) };
            assert_eq!(s == OK, !p.is_null());
            s
        }),
        case("fmi2GetFMUstate", "overwrite an own state", Ok, Same, |c| {
            let before = c.pc;
            let s = unsafe { fmi2GetFMUstate(c.fmu.c, &mut c.pc) };
            assert_eq!(c.pc, before);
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
            "overwrite a foreign pointer",
            Error,
            Same,
            |c| {
                let mut p = foreign();
                unsafe { fmi2GetFMUstate(c.fmu.c, &mut p) }
            },
        ),
        case(
            "fmi2SetFMUstate",
            "a state from StepComplete",
            Ok,
            To(St::StepComplete),
            |c| unsafe { fmi2SetFMUstate(c.fmu.c, c.pc) },
        ),
        case("fmi2SetFMUstate", "its own current state", Ok, Same, |c| {
            let mut p: FmuStatePtr = null_mut();
            assert_eq!(unsafe { fmi2GetFMUstate(c.fmu.c, &mut p) }, OK);
            unsafe { fmi2SetFMUstate(c.fmu.c, p) }
        }),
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
        case("fmi2SetFMUstate", "a freed state", Error, Same, |c| {
            let stale = c.pc;
            assert_eq!(unsafe { fmi2FreeFMUstate(c.fmu.c, &mut c.pc) }, OK);
            unsafe { fmi2SetFMUstate(c.fmu.c, stale) }
        }),
        case("fmi2FreeFMUstate", "an own state", Ok, Same, |c| {
            let s = unsafe { fmi2FreeFMUstate(c.fmu.c, &mut c.pc) };
            if s == OK {
                assert!(c.pc.is_null(), "fmi2FreeFMUstate must set *FMUstate = NULL");
            }
            s
        }),
        case(
            "fmi2FreeFMUstate",
            "*FMUstate is NULL (no-op)",
            Ok,
            Same,
            |c| {
                let mut p: FmuStatePtr = null_mut();
                unsafe { fmi2FreeFMUstate(c.fmu.c, &mut p) }
            },
        ),
        case(
            "fmi2FreeFMUstate",
            "FMUstate NULL",
            Error,
            Same,
            |c| unsafe { fmi2FreeFMUstate(c.fmu.c, null_mut()) },
        ),
        case("fmi2FreeFMUstate", "a foreign pointer", Error, Same, |c| {
            let mut p = foreign();
            unsafe { fmi2FreeFMUstate(c.fmu.c, &mut p) }
        }),
        case(
            "fmi2FreeFMUstate",
            "twice, through a copy",
            Error,
            Same,
            |c| {
                let mut copy = c.pc;
                assert_eq!(unsafe { fmi2FreeFMUstate(c.fmu.c, &mut c.pc) }, OK);
                unsafe { fmi2FreeFMUstate(c.fmu.c, &mut copy) }
            },
        ),
        case(
            "fmi2SerializedFMUstateSize",
            "an own state",
            Ok,
            Same,
            |c| {
                let mut n = 0usize;
                let s = unsafe { fmi2SerializedFMUstateSize(c.fmu.c, c.pc, &mut n) };
                if s == OK {
                    assert_eq!(n, c.bytes.len());
                }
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
            "fmi2SerializedFMUstateSize",
            "a foreign pointer",
            Error,
            Same,
            |c| {
                let mut n = 0usize;
                unsafe { fmi2SerializedFMUstateSize(c.fmu.c, foreign(), &mut n) }
            },
        ),
        case(
            "fmi2SerializedFMUstateSize",
            "NULL state",
            Error,
            Same,
            |c| {
                let mut n = 0usize;
                unsafe { fmi2SerializedFMUstateSize(c.fmu.c, null_mut(), &mut n) }
            },
        ),
        case(
            "fmi2SerializeFMUstate",
            "exact size, same bytes",
            Ok,
            Same,
            |c| {
                let mut buf = vec![0u8; c.bytes.len()];
                let s = unsafe {
                    fmi2SerializeFMUstate(c.fmu.c, c.pc, buf.as_mut_ptr() as *mut c_char, buf.len())
                };
                if s == OK {
                    assert_eq!(buf, c.bytes, "serializing the same state twice differs");
                }
                s
            },
        ),
        case("fmi2SerializeFMUstate", "a larger buffer", Ok, Same, |c| {
            let mut buf = vec![0u8; c.bytes.len() + 1000];
            unsafe {
                fmi2SerializeFMUstate(c.fmu.c, c.pc, buf.as_mut_ptr() as *mut c_char, buf.len())
            }
        }),
        case(
            "fmi2SerializeFMUstate",
            "a buffer one byte short",
            Error,
            Same,
            |c| {
                let mut buf = vec![0u8; c.bytes.len() - 1];
                unsafe {
                    fmi2SerializeFMUstate(c.fmu.c, c.pc, buf.as_mut_ptr() as *mut c_char, buf.len())
                }
            },
        ),
        case(
            "fmi2SerializeFMUstate",
            "size 0, buffer NULL",
            Error,
            Same,
            |c| unsafe { fmi2SerializeFMUstate(c.fmu.c, c.pc, null_mut(), 0) },
        ),
        case(
            "fmi2SerializeFMUstate",
            "buffer NULL with a size",
            Error,
            Same,
            |c| unsafe { fmi2SerializeFMUstate(c.fmu.c, c.pc, null_mut(), c.bytes.len()) },
        ),
        case(
            "fmi2SerializeFMUstate",
            "a foreign state",
            Error,
            Same,
            |c| {
                let mut buf = vec![0u8; c.bytes.len()];
                unsafe {
                    fmi2SerializeFMUstate(
                        c.fmu.c,
                        foreign(),
                        buf.as_mut_ptr() as *mut c_char,
                        buf.len(),
                    )
                }
            },
        ),
        case(
            "fmi2DeSerializeFMUstate",
            "valid bytes into a new state",
            Ok,
            Same,
            |c| {
                let mut p: FmuStatePtr = null_mut();
                let s = unsafe {
                    fmi2DeSerializeFMUstate(
                        c.fmu.c,
                        c.bytes.as_ptr() as *const c_char,
                        c.bytes.len(),
                        &mut p,
                    )
                };
                assert_eq!(s == OK, !p.is_null());
                s
            },
        ),
        case(
            "fmi2DeSerializeFMUstate",
            "valid bytes into an own state",
            Ok,
            Same,
            |c| unsafe {
                fmi2DeSerializeFMUstate(
                    c.fmu.c,
                    c.bytes.as_ptr() as *const c_char,
                    c.bytes.len(),
                    &mut c.pc,
                )
            },
        ),
        case(
            "fmi2DeSerializeFMUstate",
            "300 bytes of garbage",
            Error,
            Same,
            |c| {
                let junk: Vec<u8> = (0..300u32)
                    .map(|i| (i.wrapping_mul(2654435761) >> 13) as u8)
                    .collect();
                let mut p: FmuStatePtr = null_mut();
                let s = unsafe {
                    fmi2DeSerializeFMUstate(
                        c.fmu.c,
                        junk.as_ptr() as *const c_char,
                        junk.len(),
                        &mut p,
                    )
                };
                assert!(p.is_null());
                s
            },
        ),
        case(
            "fmi2DeSerializeFMUstate",
            "size 0, bytes NULL",
            Error,
            Same,
            |c| {
                let mut p: FmuStatePtr = null_mut();
                unsafe { fmi2DeSerializeFMUstate(c.fmu.c, null(), 0, &mut p) }
            },
        ),
        case(
            "fmi2DeSerializeFMUstate",
            "bytes NULL with a size",
            Error,
            Same,
            |c| {
                let mut p: FmuStatePtr = null_mut();
                unsafe { fmi2DeSerializeFMUstate(c.fmu.c, null(), 100, &mut p) }
            },
        ),
        case(
            "fmi2DeSerializeFMUstate",
            "FMUstate NULL",
            Error,
            Same,
            |c| unsafe {
                fmi2DeSerializeFMUstate(
                    c.fmu.c,
                    c.bytes.as_ptr() as *const c_char,
                    c.bytes.len(),
                    null_mut(),
                )
            },
        ),
        case(
            "fmi2DeSerializeFMUstate",
            "truncated by one byte",
            Error,
            Same,
            |c| {
                let mut p: FmuStatePtr = null_mut();
                unsafe {
                    fmi2DeSerializeFMUstate(
                        c.fmu.c,
                        c.bytes.as_ptr() as *const c_char,
                        c.bytes.len() - 1,
                        &mut p,
                    )
                }
            },
        ),
        case(
            "fmi2DeSerializeFMUstate",
            "one flipped bit",
            Error,
            Same,
            |c| {
                let mut b = c.bytes.clone();
                b[100] ^= 4;
                let mut p: FmuStatePtr = null_mut();
                unsafe {
                    fmi2DeSerializeFMUstate(c.fmu.c, b.as_ptr() as *const c_char, b.len(), &mut p)
                }
            },
        ),
        case(
            "fmi2DeSerializeFMUstate",
            "into a foreign pointer",
            Error,
            Same,
            |c| {
                let mut p = foreign();
                unsafe {
                    fmi2DeSerializeFMUstate(
                        c.fmu.c,
                        c.bytes.as_ptr() as *const c_char,
                        c.bytes.len(),
                        &mut p,
                    )
                }
            },
        ),
        // Capabilities this FMU does not have -----------------------------------------------
        case(
            "fmi2GetDirectionalDerivative",
            "h by m0 (providesDirectionalDerivative = false)",
            Error,
            Same,
            |c| {
                let (u, k, dk) = (vr("h"), vr("m0"), 1.0);
                let mut du = 0.0;
                unsafe { fmi2GetDirectionalDerivative(c.fmu.c, &u, 1, &k, 1, &dk, &mut du) }
            },
        ),
        case(
            "fmi2GetDirectionalDerivative",
            "NULL arrays",
            Error,
            Same,
            |c| unsafe {
                fmi2GetDirectionalDerivative(c.fmu.c, null(), 5, null(), 5, null(), null_mut())
            },
        ),
        case(
            "fmi2SetRealInputDerivatives",
            "F_in, order 1 (canInterpolateInputs = false)",
            Error,
            Same,
            |c| {
                let (v, order, x) = (vr("F_in"), 1, 10.0);
                unsafe { fmi2SetRealInputDerivatives(c.fmu.c, &v, 1, &order, &x) }
            },
        ),
        case(
            "fmi2GetRealOutputDerivatives",
            "h, order 1 (maxOutputDerivativeOrder = 0)",
            Error,
            Same,
            |c| {
                let (v, order) = (vr("h"), 1);
                let mut x = 0.0;
                unsafe { fmi2GetRealOutputDerivatives(c.fmu.c, &v, 1, &order, &mut x) }
            },
        ),
        // fmi2DoStep ------------------------------------------------------------------------
        case("fmi2DoStep", "0.1 s from the current time", Ok, Same, |c| {
            c.fmu.do_step(c.time, 0.1)
        }),
        case("fmi2DoStep", "step size 0", Ok, Same, |c| {
            c.fmu.do_step(c.time, 0.0)
        }),
        case("fmi2DoStep", "step size -0.1", Error, Same, |c| {
            c.fmu.do_step(c.time, -0.1)
        }),
        case("fmi2DoStep", "step size NaN", Error, Same, |c| {
            c.fmu.do_step(c.time, f64::NAN)
        }),
        case("fmi2DoStep", "step size +inf", Error, Same, |c| {
            c.fmu.do_step(c.time, f64::INFINITY)
        }),
        case(
            "fmi2DoStep",
            "a communication point that is not the FMU's time",
            Error,
            Same,
            |c| c.fmu.do_step(c.time + 5.0, 0.1),
        ),
        case("fmi2DoStep", "communication point NaN", Error, Same, |c| {
            c.fmu.do_step(f64::NAN, 0.1)
        }),
        case("fmi2CancelStep", "", Error, Same, |c| unsafe {
            fmi2CancelStep(c.fmu.c)
        }),
        // Status functions ------------------------------------------------------------------
        case(
            "fmi2GetStatus",
            "fmi2DoStepStatus (nothing pending)",
            Discard,
            Same,
            |c| {
                let mut s = Status::Fatal;
                unsafe { fmi2GetStatus(c.fmu.c, DO_STEP_STATUS, &mut s) }
            },
        ),
        case("fmi2GetStatus", "kind 99", Discard, Same, |c| {
            let mut s = Status::Fatal;
            unsafe { fmi2GetStatus(c.fmu.c, 99, &mut s) }
        }),
        case(
            "fmi2GetRealStatus",
            "fmi2LastSuccessfulTime",
            Ok,
            Same,
            |c| {
                let (s, t) = c.fmu.last_successful_time();
                if s == OK {
                    assert!(t.is_finite() && t >= 0.0);
                }
                s
            },
        ),
        case(
            "fmi2GetRealStatus",
            "fmi2DoStepStatus (not a Real status)",
            Discard,
            Same,
            |c| {
                let mut t = 0.0;
                unsafe { fmi2GetRealStatus(c.fmu.c, DO_STEP_STATUS, &mut t) }
            },
        ),
        case("fmi2GetRealStatus", "kind -1", Discard, Same, |c| {
            let mut t = 0.0;
            unsafe { fmi2GetRealStatus(c.fmu.c, -1, &mut t) }
        }),
        case("fmi2GetRealStatus", "value NULL", Error, Same, |c| unsafe {
            fmi2GetRealStatus(c.fmu.c, LAST_SUCCESSFUL_TIME, null_mut())
        }),
        case(
            "fmi2GetIntegerStatus",
            "fmi2DoStepStatus",
            Discard,
            Same,
            |c| {
                let mut i = 0;
                unsafe { fmi2GetIntegerStatus(c.fmu.c, DO_STEP_STATUS, &mut i) }
            },
        ),
        case("fmi2GetBooleanStatus", "fmi2Terminated", Ok, Same, |c| {
            let (s, b) = c.fmu.terminated();
            if s == OK {
                assert_eq!(b, (c.st == St::StepFailed) as i32, "{:?}", c.st);
            }
            s
        }),
        case(
            "fmi2GetBooleanStatus",
            "fmi2LastSuccessfulTime (not a Boolean status)",
            Discard,
            Same,
            |c| {
                let mut b = 0;
                unsafe { fmi2GetBooleanStatus(c.fmu.c, LAST_SUCCESSFUL_TIME, &mut b) }
            },
        ),
        case(
            "fmi2GetBooleanStatus",
            "value NULL",
            Error,
            Same,
            |c| unsafe { fmi2GetBooleanStatus(c.fmu.c, TERMINATED, null_mut()) },
        ),
        case(
            "fmi2GetStringStatus",
            "fmi2PendingStatus (nothing pending)",
            Discard,
            Same,
            |c| {
                let mut s: *const c_char = null();
                unsafe { fmi2GetStringStatus(c.fmu.c, PENDING_STATUS, &mut s) }
            },
        ),
    ]
}

/// A fresh instance in state `st`, with an FMU state `pc` taken in StepComplete.
fn prepare(st: St) -> Ctx {
    let fmu = Fmu::new();
    fmu.initialize();
    let mut pc: FmuStatePtr = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut pc) }, OK);
    let mut n = 0;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(fmu.c, pc, &mut n) }, OK);
    let mut bytes = vec![0u8; n];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(fmu.c, pc, bytes.as_mut_ptr() as *mut c_char, n) },
        OK
    );
    assert_eq!(fmu.reset(), OK);
    fmu.drive(st);
    let time = match st {
        St::StepComplete => fmu.last_successful_time().1,
        _ => 0.0,
    };
    Ctx {
        fmu,
        st,
        pc,
        bytes,
        time,
    }
}

#[test]
fn every_function_in_every_state() {
    let cases = cases();
    let mut rows = 0;
    let mut table: Vec<String> = Vec::new();
    for case in &cases {
        let mut line = format!("{:<30} {:<52}", case.function, case.variant);
        for st in STATES {
            let mut ctx = prepare(st);
            assert_eq!(probe(&ctx.fmu), st, "could not drive into {st:?}");
            let allowed_here = allowed(case.function) & bit(st) != 0;
            let want = match (allowed_here, case.want) {
                (false, _) => ERROR,
                (true, Want::Ok) => OK,
                (true, Want::Error) => ERROR,
                (true, Want::Discard) => DISCARD,
                (true, Want::OkIn(states)) if states & bit(st) != 0 => OK,
                (true, Want::OkIn(_)) => ERROR,
            };
            let what = format!("{} ({}) in {st:?}", case.function, case.variant);
            let fmu_log_start = ctx.fmu.log.len();
            let status = (case.run)(&mut ctx);
            ctx.fmu.check_log_since(fmu_log_start, &what, status);
            CALLS.fetch_add(1, Relaxed);
            assert_eq!(
                status,
                want,
                "{what}: {:?}",
                ctx.fmu.log.since(fmu_log_start)
            );
            if !allowed_here {
                let errors = ctx.fmu.errors_since(fmu_log_start);
                assert!(
                    errors
                        .iter()
                        .any(|e| e.contains("not allowed") || e.contains("NULL")),
                    "{what}: refused without saying why: {errors:?}"
                );
            }
            if status == DISCARD {
                assert!(
                    ctx.fmu
                        .log
                        .since(fmu_log_start)
                        .iter()
                        .any(|m| m.status == DISCARD as i32),
                    "{what}: fmi2Discard without a log message"
                );
            }
            let after = match (status, case.next) {
                (OK, Next::To(next)) => next,
                _ => st,
            };
            assert_eq!(probe(&ctx.fmu), after, "{what}: wrong state afterwards");
            line.push_str(match status {
                OK => "  ok ",
                DISCARD => "  dis",
                _ => "  err",
            });
            rows += 1;
        }
        table.push(line);
    }
    println!(
        "{:<30} {:<52}  inst init step fail term err",
        "function", "arguments"
    );
    for line in &table {
        println!("{line}");
    }
    println!(
        "{} cases x {} states = {rows} calls under test",
        cases.len(),
        STATES.len()
    );
    // Every exported instance function has at least one row.
    for f in EXPORTED_WITH_INSTANCE {
        assert!(cases.iter().any(|c| c.function == *f), "no case for {f}");
    }
}

/// Every exported function that takes an instance (fmi2Instantiate, fmi2FreeInstance,
/// fmi2GetTypesPlatform and fmi2GetVersion have tests of their own below).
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
];

#[test]
fn platform_and_version() {
    let s = |p: *const c_char| {
        unsafe { std::ffi::CStr::from_ptr(p) }
            .to_str()
            .unwrap()
            .to_owned()
    };
    assert_eq!(s(fmi2GetTypesPlatform()), "default");
    assert_eq!(s(fmi2GetVersion()), "2.0");
}

/// A NULL component is refused by every function (there is no instance to log through).
#[test]
fn null_component_everywhere() {
    let c: Component = null_mut();
    let mut x = 0.0;
    let mut i = 0;
    let mut p: FmuStatePtr = null_mut();
    let mut n = 0usize;
    let mut st = Status::Ok;
    let mut sp: *const c_char = null();
    let vr = 0u32;
    let statuses = unsafe {
        [
            fmi2SetDebugLogging(c, 1, 0, null()),
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2EnterInitializationMode(c),
            fmi2ExitInitializationMode(c),
            fmi2Terminate(c),
            fmi2Reset(c),
            fmi2GetReal(c, &vr, 1, &mut x),
            fmi2GetInteger(c, &vr, 1, &mut i),
            fmi2GetBoolean(c, &vr, 1, &mut i),
            fmi2GetString(c, &vr, 1, &mut sp),
            fmi2SetReal(c, &vr, 1, &x),
            fmi2SetInteger(c, &vr, 1, &i),
            fmi2SetBoolean(c, &vr, 1, &i),
            fmi2SetString(c, &vr, 1, &sp),
            fmi2GetFMUstate(c, &mut p),
            fmi2SetFMUstate(c, p),
            fmi2FreeFMUstate(c, &mut p),
            fmi2SerializedFMUstateSize(c, p, &mut n),
            fmi2SerializeFMUstate(c, p, null_mut(), 0),
            fmi2DeSerializeFMUstate(c, null(), 0, &mut p),
            fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()),
            fmi2SetRealInputDerivatives(c, null(), 0, null(), null()),
            fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut()),
            fmi2DoStep(c, 0.0, 1.0, 0),
            fmi2CancelStep(c),
            fmi2GetStatus(c, 0, &mut st),
            fmi2GetRealStatus(c, LAST_SUCCESSFUL_TIME, &mut x),
            fmi2GetIntegerStatus(c, 0, &mut i),
            fmi2GetBooleanStatus(c, TERMINATED, &mut i),
            fmi2GetStringStatus(c, PENDING_STATUS, &mut sp),
        ]
    };
    assert_eq!(statuses.len(), EXPORTED_WITH_INSTANCE.len());
    for (f, s) in EXPORTED_WITH_INSTANCE.iter().zip(statuses) {
        assert_eq!(s, ERROR, "{f}(NULL)");
    }
    unsafe { fmi2FreeInstance(null_mut()) }; // a no-op
}

/// fmi2Instantiate refuses what it cannot serve with NULL and a logged reason, and accepts
/// what real hosts pass (docs/fmi-hosts.md: fmusim's NULL memory functions and resource location).
#[test]
fn instantiate_variants() {
    let log = Log::default();
    let cb = callbacks(&log);
    let guid = cstr(rocket3dof::GUID);
    let name = cstr("inst");
    let res = cstr("file:///tmp");
    let inst = |name: *const c_char,
                ty: i32,
                guid: *const c_char,
                res: *const c_char,
                cb: *const CallbackFunctions| unsafe {
        fmi2Instantiate(name, ty, guid, res, cb, 0, 0)
    };
    let refused = |c: Component, why: &str| assert!(c.is_null(), "{why}: an instance was made");
    let n0 = log.len();
    refused(
        inst(null(), CO_SIMULATION, guid.as_ptr(), res.as_ptr(), &cb),
        "NULL instanceName",
    );
    refused(
        inst(name.as_ptr(), 7, guid.as_ptr(), res.as_ptr(), &cb),
        "fmuType 7",
    );
    let wrong = cstr("{00000000-0000-0000-0000-000000000000}");
    refused(
        inst(
            name.as_ptr(),
            CO_SIMULATION,
            wrong.as_ptr(),
            res.as_ptr(),
            &cb,
        ),
        "wrong GUID",
    );
    refused(
        inst(name.as_ptr(), CO_SIMULATION, null(), res.as_ptr(), &cb),
        "NULL GUID",
    );
    let messages = log.since(n0);
    assert_eq!(
        messages.len(),
        4,
        "one logged reason per refusal: {messages:?}"
    );
    assert!(messages
        .iter()
        .all(|m| m.status == ERROR as i32 && m.text.contains("fmi2Instantiate")));
    assert!(messages[2].text.contains("GUID"));
    // Accepted: model exchange (fmuType 0), NULL resource location, no callbacks at all, a NULL logger, an empty name,
    // visible = true, and 1,000 instances alive at once.
    let ok = |c: Component, what: &str| {
        assert!(!c.is_null(), "{what}: refused");
        unsafe { fmi2FreeInstance(c) };
    };
    ok(
        inst(name.as_ptr(), 0, guid.as_ptr(), res.as_ptr(), &cb),
        "model exchange",
    );
    ok(
        inst(name.as_ptr(), CO_SIMULATION, guid.as_ptr(), null(), &cb),
        "NULL resources",
    );
    ok(
        inst(
            name.as_ptr(),
            CO_SIMULATION,
            guid.as_ptr(),
            res.as_ptr(),
            null(),
        ),
        "NULL functions",
    );
    let no_logger = CallbackFunctions { logger: None, ..cb };
    ok(
        inst(
            name.as_ptr(),
            CO_SIMULATION,
            guid.as_ptr(),
            res.as_ptr(),
            &no_logger,
        ),
        "NULL logger",
    );
    let empty = cstr("");
    ok(
        inst(
            empty.as_ptr(),
            CO_SIMULATION,
            guid.as_ptr(),
            res.as_ptr(),
            &cb,
        ),
        "empty name",
    );
    let visible = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            CO_SIMULATION,
            guid.as_ptr(),
            res.as_ptr(),
            &cb,
            1,
            1,
        )
    };
    ok(visible, "visible, logging on");
    let many: Vec<Component> = (0..1000)
        .map(|_| {
            inst(
                name.as_ptr(),
                CO_SIMULATION,
                guid.as_ptr(),
                res.as_ptr(),
                &cb,
            )
        })
        .collect();
    assert!(many.iter().all(|c| !c.is_null()));
    for c in many {
        unsafe { fmi2FreeInstance(c) };
    }
    // Without a logger an error has nowhere to go, but is still an error.
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            CO_SIMULATION,
            guid.as_ptr(),
            res.as_ptr(),
            &no_logger,
            0,
            1,
        )
    };
    assert_eq!(unsafe { fmi2DoStep(c, 0.0, 1.0, 0) }, ERROR);
    assert_eq!(unsafe { fmi2SetReal(c, &0, 1, &f64::NAN) }, ERROR);
    unsafe { fmi2FreeInstance(c) };
}

/// fmi2FreeInstance is allowed in every state and frees the FMU states the host kept.
#[test]
fn free_instance_in_every_state_with_states_left_over() {
    for st in STATES {
        let fmu = Fmu::new();
        let mut p: FmuStatePtr = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut p) }, OK);
        fmu.drive(st);
        for _ in 0..3 {
            let mut q: FmuStatePtr = null_mut();
            assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut q) }, OK);
        }
        drop(fmu); // fmi2FreeInstance; the leak check is scripts/valgrind and memory.rs
    }
}

/// Calls refused for their arguments do not change what a later flight computes.
#[test]
fn refused_calls_leave_no_trace() {
    let clean = Fmu::new();
    clean.initialize();
    let abused = Fmu::new();
    for (name, x) in [
        ("CD", f64::NAN),
        ("Isp", -1.0),
        ("m0", f64::INFINITY),
        ("table_n", 65.0),
    ] {
        assert_eq!(abused.set(name, x), ERROR);
    }
    assert_eq!(unsafe { fmi2SetReal(abused.c, &9999, 1, &1.0) }, ERROR);
    abused.initialize();
    for (name, x) in [("CD", -1.0), ("m_fuel", 1e9), ("m0", 1.0)] {
        assert_eq!(abused.set(name, x), ERROR);
    }
    assert_eq!(abused.do_step(3.0, 1.0), ERROR);
    assert_eq!(abused.do_step(0.0, -1.0), ERROR);
    let (a, b) = (clean.fly(0.5, 1000.0), abused.fly(0.5, 1000.0));
    assert_eq!(a.0, DISCARD);
    assert_eq!(a.0, b.0);
    assert_eq!(a.1.to_bits(), b.1.to_bits());
    let bits = |o: Vec<(String, f64)>| o.into_iter().map(|(_, x)| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(clean.outputs()), bits(abused.outputs()));
}

//! The FMI 3.0 co-simulation and Model Exchange interfaces, called in process through their
//! exports (the same code as the packaged .so). The expected tables are written here from the
//! standard (FMI 3.0.2, sections 2.3 "State Machine and Semantics", 3.2 "State Machine for
//! Model Exchange" and 4.2.1 "State Machine for Co-Simulation"),
//! independently of the FMU's own `fmi3::function` table:
//!
//! - a provided function that the standard allows in the state, called with valid
//!   arguments, returns fmi3OK and takes the documented transition;
//! - any other call returns fmi3Error with a logged reason and leaves the instance
//!   Terminated ("If any function called in super state FMU State Settable returns
//!   fmi3Error, the FMU enters state Terminated");
//! - in a co-simulation instance, functions of Model Exchange, Scheduled Execution, Event
//!   Mode, clocks, configuration and derivatives are not provided: fmi3Error in every
//!   state, with the reason.
//!
//! Then bad values through the setters, the end of the flight, parallel instances and FMU
//! states. The co-simulation states: Instantiated, Initialization Mode, Step Mode,
//! Terminated (it declares no Event Mode, clocks, structural parameters or intermediate
//! update). Model Exchange (at the end of the file, from sections 2.3 and 3.2.1): the
//! same with Event Mode and Continuous-Time Mode instead of Step Mode, and a flight
//! integrated here (RK4, events located by bisection) against the co-simulation one.

use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use rocket3dof::fmi3::api::*;
use rocket3dof::fmi3::types::{FmuStatePtr, Instance, Status};
use rocket3dof::INSTANTIATION_TOKEN;

const OK: Status = Status::Ok;
const ERROR: Status = Status::Error;

// Value references of the FMI 3.0 model description (modelDescription-fmi3.xml).
const M0: u32 = 0;
const ISP: u32 = 2;
const CD: u32 = 7;
const SKIN_FRICTION: u32 = 14;
const END_AT_APOGEE: u32 = 16;
const THRUST_MODEL: u32 = 18;
const A0: u32 = 19;
const A: u32 = 20;
const B: u32 = 32;
const TABLE_N: u32 = 45;
const TABLE_T: u32 = 46;
const TABLE_F: u32 = 110;
const WIND_N: u32 = 241;
const H: u32 = 277;
const H_MAX: u32 = 290;
const T_APOGEE: u32 = 291;
const LANDED: u32 = 302;
const TIME: u32 = 100_000;

#[derive(Default)]
struct Log(Mutex<Vec<(Status, String, String)>>);

unsafe extern "C" fn record(
    env: *mut c_void,
    status: Status,
    category: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            "<NULL>".to_string()
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    if let Some(log) = (env as *const Log).as_ref() {
        log.0
            .lock()
            .unwrap()
            .push((status, text(category), text(message)));
    }
}

/// The states, as the standard names them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum St {
    Instantiated,
    InitializationMode,
    StepMode,
    Terminated,
}

const STATES: [St; 4] = [
    St::Instantiated,
    St::InitializationMode,
    St::StepMode,
    St::Terminated,
];

struct Fmu {
    c: Instance,
    log: Box<Log>,
}

unsafe impl Send for Fmu {}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

fn token() -> CString {
    CString::new(INSTANTIATION_TOKEN).unwrap()
}

fn instantiate(log: &Log, event_mode_used: bool, token: &CStr) -> Instance {
    let name = CString::new("rocket").unwrap();
    unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            false,
            true,
            event_mode_used,
            false,
            null(),
            0,
            log as *const Log as *mut c_void,
            Some(record),
            None,
        )
    }
}

impl Fmu {
    fn new() -> Self {
        let log = Box::<Log>::default();
        let c = instantiate(&log, false, &token());
        assert!(!c.is_null());
        Fmu { c, log }
    }

    fn messages(&self) -> Vec<String> {
        self.log
            .0
            .lock()
            .unwrap()
            .iter()
            .map(|m| m.2.clone())
            .collect()
    }

    fn last_error(&self) -> String {
        let log = self.log.0.lock().unwrap();
        log.iter()
            .rev()
            .find(|m| m.0 == ERROR)
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }

    fn errors(&self) -> usize {
        self.log
            .0
            .lock()
            .unwrap()
            .iter()
            .filter(|m| m.0 == ERROR)
            .count()
    }

    fn set_f64(&self, vrs: &[u32], values: &[f64]) -> Status {
        unsafe {
            fmi3SetFloat64(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    fn get_f64(&self, vrs: &[u32], n: usize) -> (Status, Vec<f64>) {
        let mut out = vec![f64::NAN; n];
        let s = unsafe { fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) };
        (s, out)
    }

    fn f64(&self, vr: u32) -> f64 {
        let (s, v) = self.get_f64(&[vr], 1);
        assert_eq!(s, OK, "{}", self.last_error());
        v[0]
    }

    fn set_i32(&self, vr: u32, v: i32) -> Status {
        unsafe { fmi3SetInt32(self.c, &vr, 1, &v, 1) }
    }

    fn set_i64(&self, vr: u32, v: i64) -> Status {
        unsafe { fmi3SetInt64(self.c, &vr, 1, &v, 1) }
    }

    fn set_bool(&self, vr: u32, v: bool) -> Status {
        unsafe { fmi3SetBoolean(self.c, &vr, 1, &v, 1) }
    }

    fn get_bool(&self, vr: u32) -> bool {
        let mut v = false;
        let s = unsafe { fmi3GetBoolean(self.c, &vr, 1, &mut v, 1) };
        assert_eq!(s, OK, "{}", self.last_error());
        v
    }

    fn enter(&self) -> Status {
        unsafe { fmi3EnterInitializationMode(self.c, false, 0.0, 0.0, false, 0.0) }
    }

    fn exit(&self) -> Status {
        unsafe { fmi3ExitInitializationMode(self.c) }
    }

    fn initialize(&self) {
        assert_eq!(self.enter(), OK, "{}", self.last_error());
        assert_eq!(self.exit(), OK, "{}", self.last_error());
    }

    /// doStep: (status, terminateSimulation, lastSuccessfulTime).
    fn step(&self, t: f64, h: f64) -> (Status, bool, f64) {
        let (mut event, mut terminate, mut early, mut last) = (true, false, true, f64::NAN);
        let s = unsafe {
            fmi3DoStep(
                self.c,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        if s == OK {
            assert!(!event, "no event handling without Event Mode");
            assert!(!early, "no early return: earlyReturnAllowed was false");
        }
        (s, terminate, last)
    }

    /// Fly with communication step `h` until terminateSimulation; the end time.
    fn fly(&self, h: f64) -> f64 {
        let mut t = 0.0;
        for _ in 0..100_000 {
            let (s, end, last) = self.step(t, h);
            assert_eq!(s, OK, "{}", self.last_error());
            if end {
                assert!(last < t + h && last > t, "{last} within ({t}, {}]", t + h);
                return last;
            }
            assert_eq!(last, t + h);
            t += h;
        }
        panic!("the flight never ended");
    }

    fn drive(&self, st: St) {
        match st {
            St::Instantiated => {}
            St::InitializationMode => assert_eq!(self.enter(), OK),
            St::StepMode => {
                self.initialize();
                assert_eq!(self.step(0.0, 1.0).0, OK, "{}", self.last_error());
            }
            St::Terminated => {
                self.drive(St::StepMode);
                assert_eq!(unsafe { fmi3Terminate(self.c) }, OK);
            }
        }
    }

    /// The state, read from the instance (observation only: the expectations are the
    /// table below).
    fn state(&self) -> St {
        use rocket3dof::fmi3::sim::State;
        let h = unsafe { rocket3dof::fmi3::call::handle(self.c) }.expect("a live instance");
        match h.instance.sim.state {
            State::Instantiated => St::Instantiated,
            State::InitializationMode => St::InitializationMode,
            State::StepMode => St::StepMode,
            State::Terminated => St::Terminated,
            other => panic!("a co-simulation instance in the Model Exchange state {other:?}"),
        }
    }
}

/// Where the standard allows each provided function (FMI 3.0.2; co-simulation without Event
/// Mode): sections 2.3.1 (FMU State Settable: SetDebugLogging, Reset, the FMU-state
/// functions in every state), 2.3.2 (Instantiated: Set, start values through Get,
/// EnterInitializationMode), 2.3.3 (Initialization Mode: Get, Set, ExitInitializationMode),
/// 2.3.4 (Initialized: Terminate), 4.2.1 (Step Mode: Get, Set of inputs and tunable
/// parameters, DoStep), 2.3.8 (Terminated: Get).
fn allowed(function: &str) -> &'static [St] {
    use St::*;
    match function {
        "fmi3SetDebugLogging"
        | "fmi3Reset"
        | "fmi3GetFMUState"
        | "fmi3SetFMUState"
        | "fmi3FreeFMUState"
        | "fmi3SerializedFMUStateSize"
        | "fmi3SerializeFMUState"
        | "fmi3DeserializeFMUState" => &STATES,
        "fmi3EnterInitializationMode" => &[Instantiated],
        "fmi3ExitInitializationMode" => &[InitializationMode],
        "fmi3Terminate" | "fmi3DoStep" => &[StepMode],
        f if f.starts_with("fmi3Get") => &STATES,
        // Fixed parameters (every enumeration of this FMU is one) not in Step Mode.
        "fmi3SetInt64" => &[Instantiated, InitializationMode],
        f if f.starts_with("fmi3Set") => &[Instantiated, InitializationMode, StepMode],
        _ => &[],
    }
}

/// The state after a successful call.
fn after(function: &str, before: St) -> St {
    match function {
        "fmi3EnterInitializationMode" => St::InitializationMode,
        "fmi3ExitInitializationMode" => St::StepMode,
        "fmi3Terminate" => St::Terminated,
        "fmi3Reset" => St::Instantiated,
        _ => before,
    }
}

type Call = fn(&Fmu) -> Status;

/// One call with valid arguments for each provided function.
fn provided() -> Vec<(&'static str, Call)> {
    fn state(f: &Fmu) -> FmuStatePtr {
        let mut s: FmuStatePtr = null_mut();
        assert_eq!(unsafe { fmi3GetFMUState(f.c, &mut s) }, OK);
        s
    }
    vec![
        ("fmi3SetDebugLogging", |f| unsafe {
            fmi3SetDebugLogging(f.c, true, 0, null())
        }),
        ("fmi3EnterInitializationMode", |f| f.enter()),
        ("fmi3ExitInitializationMode", |f| f.exit()),
        ("fmi3Terminate", |f| unsafe { fmi3Terminate(f.c) }),
        ("fmi3Reset", |f| unsafe { fmi3Reset(f.c) }),
        ("fmi3GetFloat64", |f| f.get_f64(&[H, A, TIME], 14).0),
        ("fmi3GetInt32", |f| unsafe {
            let mut v = 0;
            fmi3GetInt32(f.c, &TABLE_N, 1, &mut v, 1)
        }),
        ("fmi3GetInt64", |f| unsafe {
            let mut v = 0;
            fmi3GetInt64(f.c, &THRUST_MODEL, 1, &mut v, 1)
        }),
        ("fmi3GetBoolean", |f| unsafe {
            let mut v = true;
            fmi3GetBoolean(f.c, &SKIN_FRICTION, 1, &mut v, 1)
        }),
        ("fmi3GetFloat32", |f| unsafe {
            fmi3GetFloat32(f.c, null(), 0, null_mut(), 0)
        }),
        ("fmi3GetString", |f| unsafe {
            fmi3GetString(f.c, null(), 0, null_mut(), 0)
        }),
        ("fmi3GetBinary", |f| unsafe {
            fmi3GetBinary(f.c, null(), 0, null_mut(), null_mut(), 0)
        }),
        ("fmi3SetFloat64", |f| f.set_f64(&[CD, A], &[0.3; 13])),
        ("fmi3SetInt32", |f| f.set_i32(WIND_N, 0)),
        ("fmi3SetInt64", |f| f.set_i64(THRUST_MODEL, 1)),
        ("fmi3SetBoolean", |f| f.set_bool(SKIN_FRICTION, false)),
        ("fmi3SetUInt8", |f| unsafe {
            fmi3SetUInt8(f.c, null(), 0, null(), 0)
        }),
        ("fmi3SetString", |f| unsafe {
            fmi3SetString(f.c, null(), 0, null(), 0)
        }),
        ("fmi3GetInt8", |f| unsafe {
            fmi3GetInt8(f.c, null(), 0, null_mut(), 0)
        }),
        ("fmi3GetUInt8", |f| unsafe {
            fmi3GetUInt8(f.c, null(), 0, null_mut(), 0)
        }),
        ("fmi3GetInt16", |f| unsafe {
            fmi3GetInt16(f.c, null(), 0, null_mut(), 0)
        }),
        ("fmi3GetUInt16", |f| unsafe {
            fmi3GetUInt16(f.c, null(), 0, null_mut(), 0)
        }),
        ("fmi3GetUInt32", |f| unsafe {
            fmi3GetUInt32(f.c, null(), 0, null_mut(), 0)
        }),
        ("fmi3GetUInt64", |f| unsafe {
            fmi3GetUInt64(f.c, null(), 0, null_mut(), 0)
        }),
        ("fmi3SetFloat32", |f| unsafe {
            fmi3SetFloat32(f.c, null(), 0, null(), 0)
        }),
        ("fmi3SetInt8", |f| unsafe {
            fmi3SetInt8(f.c, null(), 0, null(), 0)
        }),
        ("fmi3SetInt16", |f| unsafe {
            fmi3SetInt16(f.c, null(), 0, null(), 0)
        }),
        ("fmi3SetUInt16", |f| unsafe {
            fmi3SetUInt16(f.c, null(), 0, null(), 0)
        }),
        ("fmi3SetUInt32", |f| unsafe {
            fmi3SetUInt32(f.c, null(), 0, null(), 0)
        }),
        ("fmi3SetUInt64", |f| unsafe {
            fmi3SetUInt64(f.c, null(), 0, null(), 0)
        }),
        ("fmi3SetBinary", |f| unsafe {
            fmi3SetBinary(f.c, null(), 0, null(), null(), 0)
        }),
        ("fmi3GetFMUState", |f| {
            state(f);
            OK
        }),
        ("fmi3SetFMUState", |f| {
            let s = state(f);
            unsafe { fmi3SetFMUState(f.c, s) }
        }),
        ("fmi3FreeFMUState", |f| {
            let mut s = state(f);
            let r = unsafe { fmi3FreeFMUState(f.c, &mut s) };
            assert!(s.is_null() || r != OK);
            r
        }),
        ("fmi3SerializedFMUStateSize", |f| {
            let s = state(f);
            let mut n = 0;
            unsafe { fmi3SerializedFMUStateSize(f.c, s, &mut n) }
        }),
        ("fmi3SerializeFMUState", |f| {
            let s = state(f);
            let mut buf = vec![0u8; 1 << 16];
            unsafe { fmi3SerializeFMUState(f.c, s, buf.as_mut_ptr(), buf.len()) }
        }),
        ("fmi3DeserializeFMUState", |f| {
            let s = state(f);
            let mut n = 0;
            unsafe { fmi3SerializedFMUStateSize(f.c, s, &mut n) };
            let mut buf = vec![0u8; n];
            unsafe { fmi3SerializeFMUState(f.c, s, buf.as_mut_ptr(), n) };
            let mut s2: FmuStatePtr = null_mut();
            unsafe { fmi3DeserializeFMUState(f.c, buf.as_ptr(), n, &mut s2) }
        }),
        ("fmi3DoStep", |f| {
            let t = f.f64(TIME);
            f.step(t, 0.5).0
        }),
    ]
}

/// The functions this FMU does not provide, each with a word its message must contain.
fn not_provided() -> Vec<(&'static str, &'static str, Call)> {
    vec![
        ("fmi3EnterEventMode", "Event Mode", |f| unsafe {
            fmi3EnterEventMode(f.c)
        }),
        ("fmi3EnterStepMode", "Event Mode", |f| unsafe {
            fmi3EnterStepMode(f.c)
        }),
        ("fmi3EvaluateDiscreteStates", "Event Mode", |f| unsafe {
            fmi3EvaluateDiscreteStates(f.c)
        }),
        ("fmi3UpdateDiscreteStates", "Event Mode", |f| unsafe {
            let mut b = [false; 5];
            let mut t = 0.0;
            let [a, b2, c, d, e] = &mut b;
            fmi3UpdateDiscreteStates(f.c, a, b2, c, d, e, &mut t)
        }),
        (
            "fmi3EnterContinuousTimeMode",
            "Model Exchange",
            |f| unsafe { fmi3EnterContinuousTimeMode(f.c) },
        ),
        (
            "fmi3CompletedIntegratorStep",
            "Model Exchange",
            |f| unsafe {
                let (mut a, mut b) = (false, false);
                fmi3CompletedIntegratorStep(f.c, true, &mut a, &mut b)
            },
        ),
        ("fmi3SetTime", "Model Exchange", |f| unsafe {
            fmi3SetTime(f.c, 1.0)
        }),
        ("fmi3SetContinuousStates", "Model Exchange", |f| unsafe {
            let x = [0.0; 4];
            fmi3SetContinuousStates(f.c, x.as_ptr(), 4)
        }),
        (
            "fmi3GetContinuousStateDerivatives",
            "Model Exchange",
            |f| unsafe {
                let mut x = [0.0; 4];
                fmi3GetContinuousStateDerivatives(f.c, x.as_mut_ptr(), 4)
            },
        ),
        ("fmi3GetEventIndicators", "Model Exchange", |f| unsafe {
            let mut x = [0.0; 4];
            fmi3GetEventIndicators(f.c, x.as_mut_ptr(), 4)
        }),
        ("fmi3GetContinuousStates", "Model Exchange", |f| unsafe {
            let mut x = [0.0; 4];
            fmi3GetContinuousStates(f.c, x.as_mut_ptr(), 4)
        }),
        (
            "fmi3GetNominalsOfContinuousStates",
            "Model Exchange",
            |f| unsafe {
                let mut x = [0.0; 4];
                fmi3GetNominalsOfContinuousStates(f.c, x.as_mut_ptr(), 4)
            },
        ),
        (
            "fmi3GetNumberOfEventIndicators",
            "Model Exchange",
            |f| unsafe {
                let mut n = 0;
                fmi3GetNumberOfEventIndicators(f.c, &mut n)
            },
        ),
        (
            "fmi3GetNumberOfContinuousStates",
            "Model Exchange",
            |f| unsafe {
                let mut n = 0;
                fmi3GetNumberOfContinuousStates(f.c, &mut n)
            },
        ),
        (
            "fmi3ActivateModelPartition",
            "Scheduled Execution",
            |f| unsafe { fmi3ActivateModelPartition(f.c, 0, 0.0) },
        ),
        ("fmi3GetClock", "clocks", |f| unsafe {
            let mut v = false;
            fmi3GetClock(f.c, &H, 1, &mut v)
        }),
        ("fmi3SetClock", "clocks", |f| unsafe {
            let v = false;
            fmi3SetClock(f.c, &H, 1, &v)
        }),
        ("fmi3GetIntervalDecimal", "clocks", |f| unsafe {
            let (mut x, mut q) = (0.0, 0);
            fmi3GetIntervalDecimal(f.c, &H, 1, &mut x, &mut q)
        }),
        ("fmi3GetIntervalFraction", "clocks", |f| unsafe {
            let (mut a, mut b, mut q) = (0, 0, 0);
            fmi3GetIntervalFraction(f.c, &H, 1, &mut a, &mut b, &mut q)
        }),
        ("fmi3GetShiftDecimal", "clocks", |f| unsafe {
            let mut x = 0.0;
            fmi3GetShiftDecimal(f.c, &H, 1, &mut x)
        }),
        ("fmi3GetShiftFraction", "clocks", |f| unsafe {
            let (mut a, mut b) = (0, 0);
            fmi3GetShiftFraction(f.c, &H, 1, &mut a, &mut b)
        }),
        ("fmi3SetIntervalDecimal", "clocks", |f| unsafe {
            fmi3SetIntervalDecimal(f.c, &H, 1, &1.0)
        }),
        ("fmi3SetIntervalFraction", "clocks", |f| unsafe {
            fmi3SetIntervalFraction(f.c, &H, 1, &1, &1)
        }),
        ("fmi3SetShiftDecimal", "clocks", |f| unsafe {
            fmi3SetShiftDecimal(f.c, &H, 1, &1.0)
        }),
        ("fmi3SetShiftFraction", "clocks", |f| unsafe {
            fmi3SetShiftFraction(f.c, &H, 1, &1, &1)
        }),
        (
            "fmi3EnterConfigurationMode",
            "structural parameters",
            |f| unsafe { fmi3EnterConfigurationMode(f.c) },
        ),
        (
            "fmi3ExitConfigurationMode",
            "structural parameters",
            |f| unsafe { fmi3ExitConfigurationMode(f.c) },
        ),
        (
            "fmi3GetDirectionalDerivative",
            "providesDirectionalDerivatives",
            |f| unsafe {
                let (seed, mut out) = (1.0, 0.0);
                fmi3GetDirectionalDerivative(f.c, &H, 1, &CD, 1, &seed, 1, &mut out, 1)
            },
        ),
        (
            "fmi3GetAdjointDerivative",
            "providesAdjointDerivatives",
            |f| unsafe {
                let (seed, mut out) = (1.0, 0.0);
                fmi3GetAdjointDerivative(f.c, &H, 1, &CD, 1, &seed, 1, &mut out, 1)
            },
        ),
        (
            "fmi3GetOutputDerivatives",
            "maxOutputDerivativeOrder",
            |f| unsafe {
                let (order, mut out) = (1, 0.0);
                fmi3GetOutputDerivatives(f.c, &H, 1, &order, &mut out, 1)
            },
        ),
        (
            "fmi3GetNumberOfVariableDependencies",
            "dependencies",
            |f| unsafe {
                let mut n = 0;
                fmi3GetNumberOfVariableDependencies(f.c, H, &mut n)
            },
        ),
        ("fmi3GetVariableDependencies", "dependencies", |f| unsafe {
            fmi3GetVariableDependencies(f.c, H, null_mut(), null_mut(), null_mut(), null_mut(), 0)
        }),
    ]
}

#[test]
fn every_provided_function_in_every_state() {
    let mut calls = 0;
    for (name, call) in provided() {
        for st in STATES {
            let f = Fmu::new();
            f.drive(st);
            assert_eq!(f.errors(), 0, "driving to {st:?}: {}", f.last_error());
            let status = call(&f);
            calls += 1;
            if allowed(name).contains(&st) {
                assert_eq!(status, OK, "{name} in {st:?}: {}", f.last_error());
                assert_eq!(f.state(), after(name, st), "{name} in {st:?}");
            } else {
                assert_eq!(status, ERROR, "{name} in {st:?} must be refused");
                let e = f.last_error();
                assert!(e.contains(name), "{name} in {st:?}: {e}");
                assert_eq!(f.state(), St::Terminated, "{name} in {st:?}: {e}");
            }
            assert!(
                !f.messages().iter().any(|m| m.contains("internal error")),
                "{name} in {st:?}: {:?}",
                f.messages()
            );
        }
    }
    assert_eq!(calls, 4 * provided().len());
}

#[test]
fn functions_not_provided_are_refused_in_every_state_with_the_reason() {
    for (name, why, call) in not_provided() {
        for st in STATES {
            let f = Fmu::new();
            f.drive(st);
            assert_eq!(call(&f), ERROR, "{name} in {st:?}");
            let e = f.last_error();
            assert!(e.contains(name) && e.contains(why), "{name}: {e}");
            assert_eq!(f.state(), St::Terminated, "{name} in {st:?}");
        }
    }
    // The 32 functions not provided and the 38 of provided(): the 70 functions of
    // fmi3Functions.h that take an instance (the other five are fmi3GetVersion, the three
    // instantiate functions and fmi3FreeInstance).
    assert_eq!(not_provided().len(), 32);
    assert_eq!(provided().len(), 38);
}

#[test]
fn scheduled_execution_and_event_mode_cannot_be_instantiated() {
    let log = Log::default();
    let env = &log as *const Log as *mut c_void;
    let name = CString::new("x").unwrap();
    let t = token();
    let me = unsafe {
        fmi3InstantiateModelExchange(
            name.as_ptr(),
            t.as_ptr(),
            null(),
            false,
            true,
            env,
            Some(record),
        )
    };
    // Model Exchange can (its own tests are below).
    assert!(!me.is_null());
    unsafe { fmi3FreeInstance(me) };
    let se = unsafe {
        fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            t.as_ptr(),
            null(),
            false,
            true,
            env,
            Some(record),
            None,
            None,
            None,
        )
    };
    assert!(se.is_null());
    assert!(instantiate(&log, true, &t).is_null());
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    assert!(instantiate(&log, false, &wrong).is_null());
    let text: Vec<String> = log.0.lock().unwrap().iter().map(|m| m.2.clone()).collect();
    assert_eq!(text.len(), 3, "{text:?}");
    assert!(text[0].contains("Scheduled Execution"), "{text:?}");
    assert!(text[1].contains("eventModeUsed"), "{text:?}");
    assert!(text[2].contains("instantiationToken"), "{text:?}");
    // An FMI 2.0 instance is not an FMI 3.0 one.
    assert_eq!(unsafe { fmi3Reset(null_mut()) }, ERROR);
}

/// Each bad value is refused with fmi3Error, a message naming the variable and the rule,
/// and no change to the values.
#[test]
fn bad_values_are_refused_with_the_variable_and_the_rule() {
    type Case = (&'static str, fn(&Fmu) -> Status, &'static [&'static str]);
    let cases: &[Case] = &[
        ("NaN", |f| f.set_f64(&[M0], &[f64::NAN]), &["m0", "finite"]),
        (
            "infinite",
            |f| f.set_f64(&[CD], &[f64::INFINITY]),
            &["CD", "finite"],
        ),
        (
            "out of range",
            |f| f.set_f64(&[ISP], &[0.0]),
            &["Isp", "0 < Isp"],
        ),
        (
            "one element out of range",
            |f| {
                let mut a = [0.0; 12];
                a[4] = 2e9;
                f.set_f64(&[A], &a)
            },
            &["a[5]", "<= 1000000000"],
        ),
        (
            "short array",
            |f| f.set_f64(&[A], &[1.0; 11]),
            &["nValues = 11", "a 12"],
        ),
        (
            "long array",
            |f| f.set_f64(&[A, B], &[1.0; 25]),
            &["nValues = 25", "a 12", "b 12"],
        ),
        (
            "scalar with an array's count",
            |f| f.set_f64(&[M0], &[30.0; 12]),
            &["nValues = 12", "m0 1"],
        ),
        (
            "get with a wrong count",
            |f| f.get_f64(&[A], 1).0,
            &["nValues = 1", "a 12"],
        ),
        (
            "Int32 for a Float64",
            |f| f.set_i32(M0, 3),
            &["m0", "Float64"],
        ),
        (
            "Float64 for an Int32",
            |f| f.set_f64(&[TABLE_N], &[3.0]),
            &["table_n", "Int32"],
        ),
        (
            "Int32 for an enumeration",
            |f| f.set_i32(THRUST_MODEL, 2),
            &["thrust_model", "fmi3Get/SetInt64"],
        ),
        (
            "Boolean for a Float64",
            |f| f.set_bool(CD, true),
            &["CD", "Float64"],
        ),
        (
            "Float32 on a Float64",
            |f| unsafe { fmi3SetFloat32(f.c, &CD, 1, &0.3, 1) },
            &["CD", "no Float32 variables"],
        ),
        (
            "an enumeration value that is no item",
            |f| f.set_i64(THRUST_MODEL, 4),
            &["thrust_model", "3 (input)"],
        ),
        (
            "an enumeration value beyond Int32",
            |f| f.set_i64(THRUST_MODEL, 1 << 40),
            &["thrust_model", "not one of"],
        ),
        (
            "Int32 out of range",
            |f| f.set_i32(TABLE_N, 65),
            &["table_n", "64"],
        ),
        (
            "unknown value reference",
            |f| f.set_f64(&[99_999], &[1.0]),
            &["99999", "does not exist"],
        ),
        (
            "an FMI 2.0 element's value reference",
            |f| f.set_f64(&[A + 3], &[1.0]),
            &["element 4 of the array a"],
        ),
        (
            "time",
            |f| f.set_f64(&[TIME], &[1.0]),
            &["time", "independent"],
        ),
        (
            "an output",
            |f| f.set_f64(&[H_MAX], &[1.0]),
            &["h_max", "output"],
        ),
        (
            "NULL values",
            |f| unsafe { fmi3SetFloat64(f.c, &CD, 1, null(), 1) },
            &["fmi3SetFloat64", "NULL"],
        ),
    ];
    for (what, call, words) in cases {
        let f = Fmu::new();
        let (_, before) = f.get_f64(&[M0, CD, ISP, A], 15);
        assert_eq!(call(&f), ERROR, "{what}");
        let e = f.last_error();
        for w in *words {
            assert!(e.contains(w), "{what}: {w:?} not in {e:?}");
        }
        assert_eq!(f.state(), St::Terminated, "{what}");
        let (s, now) = f.get_f64(&[M0, CD, ISP, A], 15);
        assert_eq!(s, OK);
        assert_eq!(now, before, "{what}: a refused call changes nothing");
    }
    // A fixed parameter in Step Mode; an inconsistent set (m_fuel >= m0) at initialization.
    let f = Fmu::new();
    f.initialize();
    assert_eq!(f.set_f64(&[M0], &[40.0]), ERROR);
    assert!(f.last_error().contains("m0") && f.last_error().contains("fixed parameter"));
    let f = Fmu::new();
    assert_eq!(f.set_f64(&[1], &[50.0]), OK, "m_fuel alone obeys its rule");
    assert_eq!(f.enter(), OK);
    assert_eq!(f.exit(), ERROR);
    assert!(f.last_error().contains("m_fuel"), "{}", f.last_error());
}

#[test]
fn arrays_round_trip_and_enumerations_go_through_int64() {
    let f = Fmu::new();
    let a: Vec<f64> = (1..=12).map(|k| 10.0 * k as f64).collect();
    let b: Vec<f64> = (1..=12).map(|k| -(k as f64)).collect();
    let values: Vec<f64> = [vec![3000.0], a.clone(), b.clone()].concat();
    assert_eq!(f.set_f64(&[A0, A, B], &values), OK, "{}", f.last_error());
    let (s, back) = f.get_f64(&[B, A0, A], 25);
    assert_eq!(s, OK);
    assert_eq!(back, [b, vec![3000.0], a].concat());
    assert_eq!(f.set_i64(THRUST_MODEL, 2), OK);
    let mut m = 0i64;
    assert_eq!(
        unsafe { fmi3GetInt64(f.c, &THRUST_MODEL, 1, &mut m, 1) },
        OK
    );
    assert_eq!(m, 2);
    // A host's bool that is neither 0 nor 1 is read as true.
    let byte = 7u8;
    let v = unsafe { fmi3SetBoolean(f.c, &SKIN_FRICTION, 1, &byte as *const u8 as *const bool, 1) };
    assert_eq!(v, OK);
    assert!(f.get_bool(SKIN_FRICTION));
}

/// The default rocket's flight through FMI 3.0 and through FMI 2.0 in the same process:
/// the same model, so the same apogee to the bit; the end is signalled by
/// terminateSimulation with lastSuccessfulTime at ground impact.
#[test]
fn the_flight_ends_with_terminate_simulation_at_impact_and_matches_fmi2() {
    let f = Fmu::new();
    f.initialize();
    let t_end = f.fly(0.1);
    assert!(f.get_bool(LANDED));
    assert_eq!(f.f64(H), 0.0);
    assert_eq!(f.f64(TIME), t_end);
    let h_max = f.f64(H_MAX);
    // The README's neutral apogee, 12694.372 m.
    assert!((h_max - 12694.372).abs() < 5e-3, "{h_max}");
    assert!(f
        .messages()
        .iter()
        .any(|m| m.contains("terminateSimulation = true")));
    // Stepping on after the end is refused, with the reason.
    assert_eq!(f.step(t_end, 0.1).0, ERROR);
    assert!(f.last_error().contains("the flight ended"));

    let (h2, t2) = fmi2_flight(&[]);
    assert_eq!(h_max.to_bits(), h2.to_bits(), "{h_max} {h2}");
    assert_eq!(t_end.to_bits(), t2.to_bits());
}

/// h_max and the end time of the FMI 2.0 interface's flight with communication step 0.1 s.
fn fmi2_flight(reals: &[(u32, f64)]) -> (f64, f64) {
    use rocket3dof::fmi2::api as f2;
    use rocket3dof::fmi2::types as t2;
    let guid = CString::new(rocket3dof::GUID).unwrap();
    let name = CString::new("fmi2").unwrap();
    let c = unsafe {
        f2::fmi2Instantiate(
            name.as_ptr(),
            t2::CO_SIMULATION,
            guid.as_ptr(),
            null(),
            null(),
            0,
            0,
        )
    };
    assert!(!c.is_null());
    unsafe {
        for (vr, v) in reals {
            assert_eq!(f2::fmi2SetReal(c, vr, 1, v), t2::Status::Ok);
        }
        assert_eq!(
            f2::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            t2::Status::Ok
        );
        assert_eq!(f2::fmi2EnterInitializationMode(c), t2::Status::Ok);
        assert_eq!(f2::fmi2ExitInitializationMode(c), t2::Status::Ok);
        let mut t = 0.0;
        while f2::fmi2DoStep(c, t, 0.1, 1) == t2::Status::Ok {
            t += 0.1;
        }
        let (mut h, mut last) = (0.0, 0.0);
        f2::fmi2GetReal(c, &H_MAX, 1, &mut h);
        f2::fmi2GetRealStatus(c, t2::LAST_SUCCESSFUL_TIME, &mut last);
        f2::fmi2FreeInstance(c);
        (h, last)
    }
}

#[test]
fn end_at_apogee_ends_at_the_apogee() {
    let f = Fmu::new();
    assert_eq!(f.set_bool(END_AT_APOGEE, true), OK);
    f.initialize();
    let t_end = f.fly(1.0);
    assert_eq!(t_end, f.f64(T_APOGEE));
    assert!(
        f.messages()
            .iter()
            .any(|m| m.contains("apogee (end_at_apogee) at t =")),
        "{:?}",
        f.messages()
    );
}

#[test]
fn a_table_thrust_set_through_arrays_flies_like_fmi2() {
    // A regressive 4-point table: the FMI 2.0 flight sets the same numbers element by
    // element (a[k] is vr + k - 1 there).
    let t = [0.0, 1.0, 3.0, 6.0];
    let thrust = [6000.0, 4000.0, 2500.0, 1500.0];
    let f = Fmu::new();
    assert_eq!(f.set_i64(THRUST_MODEL, 2), OK);
    assert_eq!(f.set_i32(TABLE_N, 4), OK);
    let mut tt = vec![0.0; 64];
    let mut ff = vec![0.0; 64];
    tt[..4].copy_from_slice(&t);
    ff[..4].copy_from_slice(&thrust);
    assert_eq!(
        f.set_f64(&[TABLE_T, TABLE_F], &[tt, ff].concat()),
        OK,
        "{}",
        f.last_error()
    );
    f.initialize();
    let t_end = f.fly(0.1);
    let h3 = f.f64(H_MAX);

    use rocket3dof::fmi2::api as f2;
    use rocket3dof::fmi2::types as t2;
    let guid = CString::new(rocket3dof::GUID).unwrap();
    let name = CString::new("fmi2").unwrap();
    let c = unsafe {
        f2::fmi2Instantiate(
            name.as_ptr(),
            t2::CO_SIMULATION,
            guid.as_ptr(),
            null(),
            null(),
            0,
            0,
        )
    };
    unsafe {
        assert_eq!(f2::fmi2SetInteger(c, &THRUST_MODEL, 1, &2), t2::Status::Ok);
        assert_eq!(f2::fmi2SetInteger(c, &TABLE_N, 1, &4), t2::Status::Ok);
        for k in 0..4 {
            assert_eq!(
                f2::fmi2SetReal(c, &(TABLE_T + k as u32), 1, &t[k]),
                t2::Status::Ok
            );
            assert_eq!(
                f2::fmi2SetReal(c, &(TABLE_F + k as u32), 1, &thrust[k]),
                t2::Status::Ok
            );
        }
        assert_eq!(
            f2::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            t2::Status::Ok
        );
        assert_eq!(f2::fmi2EnterInitializationMode(c), t2::Status::Ok);
        assert_eq!(f2::fmi2ExitInitializationMode(c), t2::Status::Ok);
        let mut time = 0.0;
        while f2::fmi2DoStep(c, time, 0.1, 1) == t2::Status::Ok {
            time += 0.1;
        }
        let (mut h2, mut last) = (0.0, 0.0);
        f2::fmi2GetReal(c, &H_MAX, 1, &mut h2);
        f2::fmi2GetRealStatus(c, t2::LAST_SUCCESSFUL_TIME, &mut last);
        f2::fmi2FreeInstance(c);
        assert_eq!(h3.to_bits(), h2.to_bits(), "{h3} {h2}");
        assert_eq!(t_end.to_bits(), last.to_bits());
    }
    // Not the default flight: the table did take effect.
    assert!((h3 - 12694.372).abs() > 10.0, "{h3}");
}

#[test]
fn parallel_instances_give_identical_results() {
    let fly = |k: usize| {
        let f = Fmu::new();
        assert_eq!(f.set_f64(&[A], &[100.0 * k as f64; 12]), OK);
        f.initialize();
        let t = f.fly(0.25);
        (f.f64(H_MAX).to_bits(), t.to_bits())
    };
    let alone: Vec<_> = (0..8).map(fly).collect();
    let threads: Vec<_> = (0..8).map(|k| std::thread::spawn(move || fly(k))).collect();
    let together: Vec<_> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    assert_eq!(alone, together);
    assert!(
        alone.windows(2).all(|w| w[0] != w[1]),
        "the vehicles differ"
    );
}

#[test]
fn fmu_state_round_trip_continues_bit_identically() {
    let f = Fmu::new();
    f.initialize();
    for k in 0..20 {
        assert_eq!(f.step(k as f64, 1.0).0, OK);
    }
    let mut s: FmuStatePtr = null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(f.c, &mut s) }, OK);
    let mut n = 0;
    assert_eq!(unsafe { fmi3SerializedFMUStateSize(f.c, s, &mut n) }, OK);
    let mut bytes = vec![0u8; n];
    assert_eq!(
        unsafe { fmi3SerializeFMUState(f.c, s, bytes.as_mut_ptr(), n) },
        OK
    );
    let flown = |f: &Fmu| {
        let t = f.f64(TIME);
        let mut now = t;
        loop {
            let (st, end, last) = f.step(now, 0.5);
            assert_eq!(st, OK, "{}", f.last_error());
            if end {
                return (f.f64(H_MAX).to_bits(), last.to_bits());
            }
            now += 0.5;
        }
    };
    let first = flown(&f);
    // Back to 20 s through the saved state.
    assert_eq!(unsafe { fmi3SetFMUState(f.c, s) }, OK);
    assert_eq!(f.f64(TIME), 20.0);
    assert_eq!(flown(&f), first);
    // Through the bytes, in another instance.
    let g = Fmu::new();
    let mut s2: FmuStatePtr = null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(g.c, bytes.as_ptr(), n, &mut s2) },
        OK
    );
    assert_eq!(unsafe { fmi3SetFMUState(g.c, s2) }, OK);
    assert_eq!(flown(&g), first);
    assert_eq!(unsafe { fmi3FreeFMUState(g.c, &mut s2) }, OK);
    assert!(s2.is_null());
    // Damaged bytes and FMI 2.0 bytes are refused with a reason.
    let h = Fmu::new();
    let mut bad = bytes.clone();
    bad[100] ^= 1;
    let mut s3: FmuStatePtr = null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(h.c, bad.as_ptr(), n, &mut s3) },
        ERROR
    );
    assert!(h.last_error().contains("checksum"), "{}", h.last_error());
    let mut fmi2_bytes = bytes.clone();
    fmi2_bytes[..8].copy_from_slice(b"R3DOFSTA");
    let h = Fmu::new();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(h.c, fmi2_bytes.as_ptr(), n, &mut s3) },
        ERROR
    );
    assert!(h.last_error().contains("FMI 3.0"), "{}", h.last_error());
    // A state of another instance is refused.
    let h = Fmu::new();
    assert_eq!(unsafe { fmi3SetFMUState(h.c, s) }, ERROR);
    assert!(h.last_error().contains("not made by this instance"));
}

#[test]
fn errors_are_logged_whatever_logging_on_says_until_switched_off() {
    let log = Log::default();
    let name = CString::new("quiet").unwrap();
    let t = token();
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            t.as_ptr(),
            null(),
            false,
            false,
            false,
            true,
            null(),
            0,
            &log as *const Log as *mut c_void,
            Some(record),
            None,
        )
    };
    assert!(!c.is_null());
    let taken = || std::mem::take(&mut *log.0.lock().unwrap());
    let nan = f64::NAN;
    assert_eq!(unsafe { fmi3SetFloat64(c, &M0, 1, &nan, 1) }, ERROR);
    let got = taken();
    assert_eq!(got.len(), 1, "loggingOn = false: the error only, {got:?}");
    assert_eq!(got[0].0, ERROR);
    assert_eq!(got[0].1, "logStatusError");
    assert!(got[0].2.contains("m0") && got[0].2.contains("finite"));
    // No events with loggingOn = false: a whole flight logs nothing.
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(c), OK);
        let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
        assert_eq!(
            fmi3DoStep(c, 0.0, 200.0, true, &mut e, &mut term, &mut early, &mut last),
            OK
        );
        assert!(term);
    }
    assert!(taken().is_empty());
    // Errors switched off explicitly.
    let cat = CString::new("logStatusError").unwrap();
    let cats = [cat.as_ptr()];
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    assert_eq!(
        unsafe { fmi3SetDebugLogging(c, false, 1, cats.as_ptr()) },
        OK
    );
    assert_eq!(unsafe { fmi3SetFloat64(c, &M0, 1, &nan, 1) }, ERROR);
    assert!(taken().is_empty());
    // Events switched on: the end of the flight is logged.
    let events = CString::new("logEvents").unwrap();
    let cats = [events.as_ptr()];
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    assert_eq!(
        unsafe { fmi3SetDebugLogging(c, true, 1, cats.as_ptr()) },
        OK
    );
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(c), OK);
        let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
        fmi3DoStep(
            c, 0.0, 200.0, true, &mut e, &mut term, &mut early, &mut last,
        );
    }
    let got = taken();
    assert!(got.iter().all(|m| m.1 == "logEvents"), "{got:?}");
    assert!(
        got.iter().any(|m| m.2.starts_with("ground impact at t =")),
        "{got:?}"
    );
    unsafe { fmi3FreeInstance(c) };
}

/// A NULL instance, and an instance of the other interface of the same library, are refused
/// by every function that takes one (the two interfaces mark their instances differently).
#[test]
fn null_and_fmi2_instances_are_refused() {
    use rocket3dof::fmi2::api as f2;
    use rocket3dof::fmi2::types as t2;
    let guid = CString::new(rocket3dof::GUID).unwrap();
    let name = CString::new("fmi2").unwrap();
    let c2 = unsafe {
        f2::fmi2Instantiate(
            name.as_ptr(),
            t2::CO_SIMULATION,
            guid.as_ptr(),
            null(),
            null(),
            0,
            0,
        )
    };
    assert!(!c2.is_null());
    for c in [null_mut(), c2] {
        let f = Fmu {
            c,
            log: Box::default(),
        };
        for (name, call) in provided() {
            if name == "fmi3GetFMUState" || name.contains("FMUState") {
                // These take a state from fmi3GetFMUState first, which is refused here.
                let mut s: FmuStatePtr = null_mut();
                assert_eq!(unsafe { fmi3GetFMUState(c, &mut s) }, ERROR);
                assert!(s.is_null());
                continue;
            }
            if name == "fmi3DoStep" {
                assert_eq!(f.step(0.0, 1.0).0, ERROR);
                continue;
            }
            assert_eq!(call(&f), ERROR, "{name} on {c:?}");
        }
        for (name, _, call) in not_provided() {
            assert_eq!(call(&f), ERROR, "{name} on {c:?}");
        }
        // Dropping `f` calls fmi3FreeInstance, which ignores what is no FMI 3.0 instance.
        drop(f);
    }
    // The FMI 2.0 instance is intact, and an FMI 3.0 instance is no FMI 2.0 one.
    assert_eq!(unsafe { f2::fmi2Reset(c2) }, t2::Status::Ok);
    let f3 = Fmu::new();
    assert_eq!(unsafe { f2::fmi2Reset(f3.c) }, t2::Status::Error);
    assert_eq!(unsafe { fmi3Reset(f3.c) }, OK);
    unsafe { f2::fmi2FreeInstance(c2) };
}

// Model Exchange ------------------------------------------------------------------------------

const R: u32 = 278;
const VZ_: u32 = 282;
const DER_H: u32 = 395;
const SENSITIVITIES: u32 = 275;
const INDICATOR_0: u32 = 100_001;
const DOWNRANGE: u32 = 445;
const CROSSRANGE: u32 = 446;
/// The model's numbers of continuous states and event indicators (the FMI 3.0 model
/// description's ContinuousStateDerivative and EventIndicator counts:
/// `model_exchange_sizes_are_the_models_everywhere`).
const NX: usize = rocket3dof_model::hybrid::STATES;
const NZ: usize = rocket3dof_model::hybrid::INDICATORS;

/// A state vector with the given states (`rocket3dof_model::dynamics::X` ..) and zeros
/// elsewhere.
fn state_vector(states: &[(usize, f64)]) -> [f64; NX] {
    let mut x = [0.0; NX];
    for &(i, v) in states {
        x[i] = v;
    }
    x
}

/// The `valueReference`s of the elements `<tag .../>` of the FMI 3.0 model description, in
/// their order, with the value of their attribute `attribute` when they have one.
fn fmi3_elements(tag: &str, attribute: &str) -> Vec<(u32, Option<String>)> {
    let xml = std::fs::read_to_string(rocket3dof::MODEL_DESCRIPTION_FMI3_PATH).unwrap();
    let value = |element: &str, key: &str| {
        let key = format!(" {key}=\"");
        element.find(&key).map(|at| {
            let rest = &element[at + key.len()..];
            rest[..rest.find('"').unwrap()].to_string()
        })
    };
    xml.split(&format!("<{tag} "))
        .skip(1)
        .map(|e| {
            let e = format!(" {}", &e[..e.find('>').unwrap()]);
            let vr = value(&e, "valueReference").expect("a valueReference");
            (vr.parse().unwrap(), value(&e, attribute))
        })
        .collect()
}

/// The instance, the FMI 3.0 model description and the model agree on the numbers of
/// continuous states and event indicators; the states the description declares, in the
/// order of its ContinuousStateDerivatives, are the model's; the indicators are the variables
/// from INDICATOR_0 on.
#[test]
fn model_exchange_sizes_are_the_models_everywhere() {
    let f = Fmu::new_me();
    let (mut nx, mut nz) = (0, 0);
    unsafe {
        assert_eq!(fmi3GetNumberOfContinuousStates(f.c, &mut nx), OK);
        assert_eq!(fmi3GetNumberOfEventIndicators(f.c, &mut nz), OK);
    }
    assert_eq!((nx, nz), (NX, NZ));
    let derivatives = fmi3_elements("ContinuousStateDerivative", "");
    assert_eq!(derivatives.len(), NX);
    assert_eq!(derivatives[1].0, DER_H);
    let floats = fmi3_elements("Float64", "name");
    let name = |vr: u32| {
        floats
            .iter()
            .find(|(v, _)| *v == vr)
            .and_then(|(_, n)| n.clone())
            .unwrap_or_else(|| panic!("no Float64 with valueReference {vr}"))
    };
    let derivative_of: Vec<(u32, Option<String>)> = fmi3_elements("Float64", "derivative");
    let states: Vec<String> = derivatives
        .iter()
        .map(|(der, _)| {
            let (_, of) = derivative_of.iter().find(|(v, _)| v == der).unwrap();
            name(
                of.as_ref()
                    .expect("a derivative attribute")
                    .parse()
                    .unwrap(),
            )
        })
        .collect();
    assert_eq!(states, rocket3dof_model::hybrid::STATE_NAMES);
    assert_eq!(name(DOWNRANGE), "downrange");
    assert_eq!(name(CROSSRANGE), "crossrange");
    assert_eq!(name(R), "r");
    let indicators: Vec<u32> = fmi3_elements("EventIndicator", "")
        .into_iter()
        .map(|(vr, _)| vr)
        .collect();
    assert_eq!(
        indicators,
        (0..NZ as u32).map(|k| INDICATOR_0 + k).collect::<Vec<_>>()
    );
}

/// The Model Exchange states, as the standard names them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Me {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
}

const ME_STATES: [Me; 5] = [
    Me::Instantiated,
    Me::InitializationMode,
    Me::EventMode,
    Me::ContinuousTimeMode,
    Me::Terminated,
];

/// What fmi3UpdateDiscreteStates returned.
#[derive(Debug, Default)]
struct Update {
    need: bool,
    terminate: bool,
    values_changed: bool,
    next: Option<f64>,
}

impl Fmu {
    fn new_me() -> Self {
        let log = Box::<Log>::default();
        let name = CString::new("rocket-me").unwrap();
        let t = token();
        let env = &*log as *const Log as *mut c_void;
        let c = unsafe {
            fmi3InstantiateModelExchange(
                name.as_ptr(),
                t.as_ptr(),
                null(),
                false,
                true,
                env,
                Some(record),
            )
        };
        assert!(!c.is_null());
        Fmu { c, log }
    }

    fn update(&self) -> (Status, Update) {
        let mut b = [true; 5];
        let mut next = f64::NAN;
        let [need, terminate, nominals, values, defined] = &mut b;
        let s = unsafe {
            fmi3UpdateDiscreteStates(
                self.c, need, terminate, nominals, values, defined, &mut next,
            )
        };
        let u = Update {
            need: b[0],
            terminate: b[1],
            values_changed: b[3],
            next: b[4].then_some(next),
        };
        if s == OK {
            assert!(!b[2], "the nominals never change");
        }
        (s, u)
    }

    fn enter_ct(&self) -> Status {
        unsafe { fmi3EnterContinuousTimeMode(self.c) }
    }

    fn states(&self) -> Vec<f64> {
        let mut x = vec![f64::NAN; NX];
        let s = unsafe { fmi3GetContinuousStates(self.c, x.as_mut_ptr(), NX) };
        assert_eq!(s, OK, "{}", self.last_error());
        x
    }

    fn indicators(&self) -> Vec<f64> {
        let mut z = vec![f64::NAN; NZ];
        let s = unsafe { fmi3GetEventIndicators(self.c, z.as_mut_ptr(), NZ) };
        assert_eq!(s, OK, "{}", self.last_error());
        z
    }

    /// dx/dt at (t, x).
    fn rhs(&self, t: f64, x: &[f64]) -> Vec<f64> {
        let mut dx = vec![f64::NAN; NX];
        unsafe {
            assert_eq!(fmi3SetTime(self.c, t), OK);
            assert_eq!(fmi3SetContinuousStates(self.c, x.as_ptr(), NX), OK);
            assert_eq!(
                fmi3GetContinuousStateDerivatives(self.c, dx.as_mut_ptr(), NX),
                OK
            );
        }
        dx
    }

    /// Set time and states.
    fn put(&self, t: f64, x: &[f64]) {
        unsafe {
            assert_eq!(fmi3SetTime(self.c, t), OK);
            assert_eq!(fmi3SetContinuousStates(self.c, x.as_ptr(), NX), OK);
        }
    }

    /// One classical Runge-Kutta step.
    fn rk4(&self, t: f64, x: &[f64], h: f64) -> Vec<f64> {
        let add = |a: &[f64], k: &[f64], c: f64| -> Vec<f64> {
            a.iter().zip(k).map(|(a, k)| a + c * k).collect()
        };
        let k1 = self.rhs(t, x);
        let k2 = self.rhs(t + h / 2.0, &add(x, &k1, h / 2.0));
        let k3 = self.rhs(t + h / 2.0, &add(x, &k2, h / 2.0));
        let k4 = self.rhs(t + h, &add(x, &k3, h));
        (0..NX)
            .map(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
            .collect()
    }

    /// Event iteration in Event Mode: the last update.
    fn event_iteration(&self) -> Update {
        loop {
            let (s, u) = self.update();
            assert_eq!(s, OK, "{}", self.last_error());
            if !u.need || u.terminate {
                return u;
            }
        }
    }

    /// Fly in Model Exchange as a host does (FMI 3.0, 3.1 and 3.2): RK4 with step `dt`
    /// (graded after each event, 1 % of the time since it, where the flight starts from
    /// rest and the direction of its velocity is not smooth), time events from
    /// nextEventTime, state events where an indicator changes sign, located by bisection;
    /// until terminateSimulation. The end time.
    fn fly_me(&self, dt: f64) -> f64 {
        self.initialize();
        let mut u = self.event_iteration();
        assert!(!u.terminate);
        assert_eq!(self.enter_ct(), OK);
        let mut t: f64 = 0.0;
        let mut x = self.states();
        let mut z = self.indicators();
        let mut t_event: f64 = 0.0;
        let crossed = |a: &[f64], b: &[f64]| {
            a.iter()
                .zip(b)
                .any(|(a, b)| (*a > 0.0 && *b <= 0.0) || (*a < 0.0 && *b >= 0.0))
        };
        for _ in 0..1_000_000 {
            let mut h = dt.min((0.01 * (t - t_event)).max(1e-7));
            let mut time_event = false;
            if let Some(te) = u.next {
                if te - t <= h {
                    h = te - t;
                    time_event = true;
                }
            }
            let mut x1 = self.rk4(t, &x, h);
            self.put(t + h, &x1);
            let z1 = self.indicators();
            let state_event = crossed(&z, &z1);
            if state_event {
                // The smallest step after which an indicator has crossed.
                let (mut lo, mut hi) = (0.0, h);
                while hi - lo > 1e-13 * (1.0 + t) {
                    let mid = 0.5 * (lo + hi);
                    let xm = self.rk4(t, &x, mid);
                    self.put(t + mid, &xm);
                    if crossed(&z, &self.indicators()) {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                h = hi;
                x1 = self.rk4(t, &x, h);
                self.put(t + h, &x1);
                time_event = false;
            }
            t += h;
            x = x1;
            let (mut enter, mut terminate) = (true, true);
            let s =
                unsafe { fmi3CompletedIntegratorStep(self.c, true, &mut enter, &mut terminate) };
            assert_eq!(s, OK);
            assert!(!enter && !terminate);
            if state_event || time_event {
                assert_eq!(unsafe { fmi3EnterEventMode(self.c) }, OK);
                t_event = t;
                u = self.event_iteration();
                if u.terminate {
                    return t;
                }
                assert_eq!(self.enter_ct(), OK);
                if u.values_changed {
                    x = self.states();
                }
            }
            z = self.indicators();
        }
        panic!("the flight never ended");
    }

    fn drive_me(&self, st: Me) {
        match st {
            Me::Instantiated => {}
            Me::InitializationMode => assert_eq!(self.enter(), OK),
            Me::EventMode => {
                self.initialize();
                assert_eq!(self.state_me(), Me::EventMode);
            }
            Me::ContinuousTimeMode => {
                self.drive_me(Me::EventMode);
                assert_eq!(self.update().0, OK, "{}", self.last_error());
                assert_eq!(self.enter_ct(), OK, "{}", self.last_error());
            }
            Me::Terminated => {
                self.drive_me(Me::ContinuousTimeMode);
                assert_eq!(unsafe { fmi3Terminate(self.c) }, OK);
            }
        }
    }

    /// The state, read from the instance (observation only).
    fn state_me(&self) -> Me {
        use rocket3dof::fmi3::sim::State;
        let h = unsafe { rocket3dof::fmi3::call::handle(self.c) }.expect("a live instance");
        match h.instance.sim.state {
            State::Instantiated => Me::Instantiated,
            State::InitializationMode => Me::InitializationMode,
            State::EventMode => Me::EventMode,
            State::ContinuousTimeMode => Me::ContinuousTimeMode,
            State::Terminated => Me::Terminated,
            State::StepMode => panic!("a Model Exchange instance in Step Mode"),
        }
    }
}

/// Where the standard allows each function in Model Exchange (FMI 3.0.2): 2.3.1 (FMU State
/// Settable: SetDebugLogging, Reset, the FMU-state functions in every state), 2.3.2
/// (Instantiated: Set, Get of start values, GetNumberOfContinuousStates,
/// GetNumberOfEventIndicators, EnterInitializationMode), 2.3.3 (Initialization Mode: Get,
/// Set, GetContinuousStateDerivatives, GetContinuousStates, GetNominalsOfContinuousStates,
/// GetEventIndicators, ExitInitializationMode), 2.3.4 (Initialized: GetNominals, Terminate),
/// 2.3.5 (Event Mode: Set of inputs and tunable parameters, Get, GetContinuousStates,
/// GetContinuousStateDerivatives, GetEventIndicators, GetNumberOf*, UpdateDiscreteStates,
/// EnterContinuousTimeMode), 3.2.1 (Continuous-Time Mode: SetTime, Set of continuous inputs
/// and states only, Get, SetContinuousStates, GetContinuousStates, derivatives, indicators,
/// CompletedIntegratorStep, EnterEventMode), 2.3.8 (Terminated: Get, GetContinuousStates,
/// derivatives, nominals, indicators).
fn allowed_me(function: &str) -> &'static [Me] {
    use Me::*;
    match function {
        "fmi3SetDebugLogging"
        | "fmi3Reset"
        | "fmi3GetFMUState"
        | "fmi3SetFMUState"
        | "fmi3FreeFMUState"
        | "fmi3SerializedFMUStateSize"
        | "fmi3SerializeFMUState"
        | "fmi3DeserializeFMUState" => &ME_STATES,
        "fmi3EnterInitializationMode" => &[Instantiated],
        "fmi3ExitInitializationMode" => &[InitializationMode],
        "fmi3Terminate" => &[EventMode, ContinuousTimeMode],
        "fmi3GetNumberOfContinuousStates" | "fmi3GetNumberOfEventIndicators" => {
            &[Instantiated, EventMode]
        }
        "fmi3GetContinuousStates"
        | "fmi3GetContinuousStateDerivatives"
        | "fmi3GetEventIndicators"
        | "fmi3GetNominalsOfContinuousStates" => &[
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
        ],
        "fmi3UpdateDiscreteStates" | "fmi3EnterContinuousTimeMode" => &[EventMode],
        "fmi3EnterEventMode"
        | "fmi3CompletedIntegratorStep"
        | "fmi3SetTime"
        | "fmi3SetContinuousStates" => &[ContinuousTimeMode],
        f if f.starts_with("fmi3Get") => &ME_STATES,
        // Fixed parameters (every enumeration of this FMU is one).
        "fmi3SetInt64" => &[Instantiated, InitializationMode],
        // Tunable parameters: not in Continuous-Time Mode (only continuous inputs and
        // states).
        "fmi3SetFloat64" | "fmi3SetInt32" | "fmi3SetBoolean" => {
            &[Instantiated, InitializationMode, EventMode]
        }
        // The empty calls of the types without variables.
        f if f.starts_with("fmi3Set") => &[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
        ],
        _ => &[],
    }
}

fn after_me(function: &str, before: Me) -> Me {
    match function {
        "fmi3EnterInitializationMode" => Me::InitializationMode,
        "fmi3ExitInitializationMode" | "fmi3EnterEventMode" => Me::EventMode,
        "fmi3EnterContinuousTimeMode" => Me::ContinuousTimeMode,
        "fmi3Terminate" => Me::Terminated,
        "fmi3Reset" => Me::Instantiated,
        _ => before,
    }
}

/// One call with valid arguments for each function a Model Exchange instance provides: the
/// common ones of `provided()` and those of Model Exchange.
fn provided_me() -> Vec<(&'static str, Call)> {
    let mut calls: Vec<(&'static str, Call)> = provided()
        .into_iter()
        .filter(|(name, _)| *name != "fmi3DoStep")
        .collect();
    calls.extend([
        (
            "fmi3EnterEventMode",
            (|f| unsafe { fmi3EnterEventMode(f.c) }) as Call,
        ),
        ("fmi3UpdateDiscreteStates", |f| f.update().0),
        ("fmi3EnterContinuousTimeMode", |f| f.enter_ct()),
        ("fmi3CompletedIntegratorStep", |f| unsafe {
            let (mut a, mut b) = (true, true);
            fmi3CompletedIntegratorStep(f.c, true, &mut a, &mut b)
        }),
        ("fmi3SetTime", |f| unsafe { fmi3SetTime(f.c, 0.25) }),
        ("fmi3SetContinuousStates", |f| unsafe {
            let x = state_vector(&[(rocket3dof_model::dynamics::M, 30.0)]);
            fmi3SetContinuousStates(f.c, x.as_ptr(), NX)
        }),
        ("fmi3GetContinuousStateDerivatives", |f| unsafe {
            let mut x = [0.0; NX];
            fmi3GetContinuousStateDerivatives(f.c, x.as_mut_ptr(), NX)
        }),
        ("fmi3GetEventIndicators", |f| unsafe {
            let mut z = [0.0; NZ];
            fmi3GetEventIndicators(f.c, z.as_mut_ptr(), NZ)
        }),
        ("fmi3GetContinuousStates", |f| unsafe {
            let mut x = [0.0; NX];
            fmi3GetContinuousStates(f.c, x.as_mut_ptr(), NX)
        }),
        ("fmi3GetNominalsOfContinuousStates", |f| unsafe {
            let mut x = [0.0; NX];
            fmi3GetNominalsOfContinuousStates(f.c, x.as_mut_ptr(), NX)
        }),
        ("fmi3GetNumberOfEventIndicators", |f| unsafe {
            let mut n = 0;
            fmi3GetNumberOfEventIndicators(f.c, &mut n)
        }),
        ("fmi3GetNumberOfContinuousStates", |f| unsafe {
            let mut n = 0;
            fmi3GetNumberOfContinuousStates(f.c, &mut n)
        }),
    ]);
    calls
}

#[test]
fn model_exchange_every_function_in_every_state() {
    for (name, call) in provided_me() {
        for st in ME_STATES {
            let f = Fmu::new_me();
            f.drive_me(st);
            assert_eq!(f.errors(), 0, "driving to {st:?}: {}", f.last_error());
            let status = call(&f);
            if allowed_me(name).contains(&st) {
                assert_eq!(status, OK, "{name} in {st:?}: {}", f.last_error());
                assert_eq!(f.state_me(), after_me(name, st), "{name} in {st:?}");
            } else {
                assert_eq!(status, ERROR, "{name} in {st:?} must be refused");
                let e = f.last_error();
                assert!(e.contains(name), "{name} in {st:?}: {e}");
                assert_eq!(f.state_me(), Me::Terminated, "{name} in {st:?}: {e}");
            }
            assert!(
                !f.messages().iter().any(|m| m.contains("internal error")),
                "{name} in {st:?}: {:?}",
                f.messages()
            );
        }
    }
    // 37 common functions and 12 of Model Exchange.
    assert_eq!(provided_me().len(), 49);
}

/// In a Model Exchange instance the co-simulation functions and the rest not provided are
/// refused in every state, with the reason.
#[test]
fn model_exchange_refuses_co_simulation_and_what_is_not_provided() {
    let calls: Vec<(&str, &str, Call)> = vec![
        ("fmi3DoStep", "co-simulation", |f| f.step(0.0, 1.0).0),
        ("fmi3EnterStepMode", "co-simulation", |f| unsafe {
            fmi3EnterStepMode(f.c)
        }),
        ("fmi3GetOutputDerivatives", "co-simulation", |f| unsafe {
            let (order, mut out) = (1, 0.0);
            fmi3GetOutputDerivatives(f.c, &H, 1, &order, &mut out, 1)
        }),
        (
            "fmi3EvaluateDiscreteStates",
            "providesEvaluateDiscreteStates",
            |f| unsafe { fmi3EvaluateDiscreteStates(f.c) },
        ),
        ("fmi3GetClock", "clocks", |f| unsafe {
            let mut c = false;
            fmi3GetClock(f.c, &H, 1, &mut c)
        }),
        (
            "fmi3EnterConfigurationMode",
            "structural parameters",
            |f| unsafe { fmi3EnterConfigurationMode(f.c) },
        ),
    ];
    for (name, why, call) in calls {
        for st in ME_STATES {
            let f = Fmu::new_me();
            f.drive_me(st);
            assert_eq!(call(&f), ERROR, "{name} in {st:?}");
            let e = f.last_error();
            assert!(e.contains(name) && e.contains(why), "{name}: {e}");
            assert_eq!(f.state_me(), Me::Terminated, "{name} in {st:?}");
        }
    }
}

/// The flight integrated by a host (here: RK4 with 10 ms steps, events by bisection) ends
/// with terminateSimulation from fmi3UpdateDiscreteStates at ground impact, at the apogee
/// and impact time of the co-simulation flight.
#[test]
fn model_exchange_flight_ends_with_terminate_simulation_at_the_co_simulation_apogee() {
    let f = Fmu::new_me();
    let t_end = f.fly_me(0.01);
    let h_max = f.f64(H_MAX);
    let (h_cs, t_cs) = fmi2_flight(&[]);
    println!("ME h_max {h_max} m at end {t_end} s; CS {h_cs} m, {t_cs} s");
    assert!((h_max - h_cs).abs() < 1e-3, "{h_max} vs {h_cs}");
    assert!((t_end - t_cs).abs() < 1e-6, "{t_end} vs {t_cs}");
    assert!(f.get_bool(LANDED));
    assert_eq!(f.f64(H), 0.0);
    // The flight's events were located, each logged once (the end of the burn as the burn
    // end or, as the integrated mass reaches the dry mass a hair earlier, as flame-out).
    let m: Vec<String> = f
        .messages()
        .into_iter()
        .filter(|l| !l.contains(" in state "))
        .collect();
    let once = |words: &[&str]| {
        let n = m
            .iter()
            .filter(|l| words.iter().any(|w| l.contains(w)))
            .count();
        assert_eq!(n, 1, "{words:?}: {m:?}");
    };
    once(&["lift-off at"]);
    once(&["burn end", "flame-out"]);
    once(&["apogee h_max"]);
    once(&["m/s: the flight has ended"]);
    once(&["terminateSimulation = true"]);
    // The host then terminates, from Event Mode.
    assert_eq!(f.state_me(), Me::EventMode);
    assert_eq!(unsafe { fmi3Terminate(f.c) }, OK);
}

/// With end_at_apogee the flight ends at the apogee.
#[test]
fn model_exchange_end_at_apogee() {
    let f = Fmu::new_me();
    assert_eq!(f.set_bool(END_AT_APOGEE, true), OK);
    let t_end = f.fly_me(0.01);
    assert!((t_end - f.f64(T_APOGEE)).abs() < 1e-9);
    assert!(f.f64(VZ_).abs() < 1e-6, "{}", f.f64(VZ_));
}

/// The event indicators and derivatives are also variables (FMI 3.0 declares them so): the
/// same values through fmi3GetFloat64; they cannot be set.
#[test]
fn model_exchange_indicators_and_derivatives_as_variables() {
    let f = Fmu::new_me();
    f.drive_me(Me::ContinuousTimeMode);
    use rocket3dof_model::dynamics::{M, VX, VY, VZ, X, Y, Z};
    let x = state_vector(&[
        (X, 10.0),
        (Z, 500.0),
        (VX, 20.0),
        (VZ, 150.0),
        (M, 25.0),
        (Y, 24.0),
        (VY, 3.0),
    ]);
    f.put(2.0, &x);
    let z = f.indicators();
    let vrs: Vec<u32> = (0..NZ as u32).map(|k| INDICATOR_0 + k).collect();
    let (s, by_vr) = f.get_f64(&vrs, NZ);
    assert_eq!(s, OK, "{}", f.last_error());
    assert_eq!(by_vr, z);
    let dx = f.rhs(2.0, &x);
    assert_eq!(f.f64(DER_H), dx[Z]);
    // The states are the variables; r is the horizontal distance, sqrt(10^2 + 24^2).
    assert_eq!(f.f64(DOWNRANGE), 10.0);
    assert_eq!(f.f64(CROSSRANGE), 24.0);
    assert_eq!(f.f64(R), 26.0);
    assert_eq!(f.set_f64(&[INDICATOR_0], &[0.0]), ERROR);
    assert!(
        f.last_error().contains("event_indicator.liftoff"),
        "{}",
        f.last_error()
    );
}

#[test]
fn model_exchange_refuses_sensitivities_and_co_simulation_states() {
    let f = Fmu::new_me();
    assert_eq!(f.set_bool(SENSITIVITIES, true), OK);
    assert_eq!(f.enter(), OK);
    assert_eq!(f.exit(), ERROR);
    let e = f.last_error();
    assert!(
        e.contains("sensitivities") && e.contains("co-simulation only"),
        "{e}"
    );
    // A co-simulation state is not a Model Exchange one, and the other way round.
    let cs = Fmu::new();
    cs.initialize();
    let mut s: FmuStatePtr = null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(cs.c, &mut s) }, OK);
    let mut n = 0;
    assert_eq!(unsafe { fmi3SerializedFMUStateSize(cs.c, s, &mut n) }, OK);
    let mut bytes = vec![0u8; n];
    assert_eq!(
        unsafe { fmi3SerializeFMUState(cs.c, s, bytes.as_mut_ptr(), n) },
        OK
    );
    let me = Fmu::new_me();
    let mut s2: FmuStatePtr = null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(me.c, bytes.as_ptr(), n, &mut s2) },
        ERROR
    );
    assert!(
        me.last_error().contains("other interface type"),
        "{}",
        me.last_error()
    );
}

/// An FMU state saved in Continuous-Time Mode in the middle of the flight, set again (and
/// through its bytes, in another instance), flies on to the same end bit for bit.
#[test]
fn model_exchange_fmu_state_round_trip() {
    let f = Fmu::new_me();
    f.drive_me(Me::ContinuousTimeMode);
    // Leave the pad: a few steps by hand to 1 s is enough for a state with a flight in it.
    let mut x = f.states();
    let mut t = 0.0;
    while t < 1.0 {
        x = f.rk4(t, &x, 0.001);
        t += 0.001;
    }
    f.put(t, &x);
    let mut s: FmuStatePtr = null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(f.c, &mut s) }, OK);
    let mut n = 0;
    assert_eq!(unsafe { fmi3SerializedFMUStateSize(f.c, s, &mut n) }, OK);
    let mut bytes = vec![0u8; n];
    assert_eq!(
        unsafe { fmi3SerializeFMUState(f.c, s, bytes.as_mut_ptr(), n) },
        OK
    );
    let ahead = |f: &Fmu| {
        let x1 = f.rk4(t, &x, 0.5);
        f.put(t + 0.5, &x1);
        (f.indicators(), x1)
    };
    let first = ahead(&f);
    assert_eq!(unsafe { fmi3SetFMUState(f.c, s) }, OK);
    assert_eq!(f.state_me(), Me::ContinuousTimeMode);
    assert_eq!(f.states(), x);
    assert_eq!(ahead(&f), first);
    let g = Fmu::new_me();
    let mut s2: FmuStatePtr = null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(g.c, bytes.as_ptr(), n, &mut s2) },
        OK
    );
    assert_eq!(unsafe { fmi3SetFMUState(g.c, s2) }, OK);
    assert_eq!(g.state_me(), Me::ContinuousTimeMode);
    assert_eq!(ahead(&g), first);
}

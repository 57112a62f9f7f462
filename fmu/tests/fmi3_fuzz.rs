//! Property-based fuzzing of the FMI 3.0 interface (proptest, as fmu/tests/fuzz.rs does for
//! FMI 2.0): random call sequences with random arguments (value references of every kind,
//! wrong counts, hostile numbers, FMU states taken, restored, freed, serialized and damaged,
//! steps of any size, functions not provided) against a model of the co-simulation state
//! machine written here from the standard: every call returns fmi3OK or fmi3Error; a call
//! the state does not allow is fmi3Error; any fmi3Error leaves the instance Terminated; a
//! successful call takes the standard's transition; nothing panics inside the FMU and no
//! value read is NaN. `PROPTEST_CASES` sets the number of sequences (default 256).

use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use proptest::prelude::*;
use rocket3dof::fmi3::api::*;
use rocket3dof::fmi3::types::{FmuStatePtr, Instance, Status};

const OK: Status = Status::Ok;
const ERROR: Status = Status::Error;
const TIME: u32 = 100_000;

#[derive(Default)]
struct Log(Mutex<Vec<String>>);

unsafe extern "C" fn record(env: *mut c_void, _: Status, _: *const c_char, m: *const c_char) {
    if let Some(log) = (env as *const Log).as_ref() {
        log.0
            .lock()
            .unwrap()
            .push(CStr::from_ptr(m).to_string_lossy().into_owned());
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum St {
    Instantiated,
    InitializationMode,
    StepMode,
    Terminated,
}

#[derive(Clone, Debug)]
enum Op {
    Enter {
        tol: Option<f64>,
        stop: Option<f64>,
    },
    Exit,
    Terminate,
    Reset,
    SetF64 {
        vrs: Vec<u32>,
        n: usize,
        x: f64,
    },
    GetF64 {
        vrs: Vec<u32>,
        n: usize,
    },
    SetI32 {
        vr: u32,
        x: i32,
    },
    SetI64 {
        vr: u32,
        x: i64,
    },
    SetBool {
        vr: u32,
        b: u8,
    },
    GetState(usize),
    SetState(usize),
    FreeState(usize),
    RoundTrip {
        slot: usize,
        damage: Option<(usize, u8)>,
    },
    DoStep {
        h: f64,
    },
    NotProvided(u8),
}

/// Value references of every kind: scalars and arrays of each type, an output, an FMI 2.0
/// element that FMI 3.0 does not have, time, unknown ones.
fn value_reference() -> impl Strategy<Value = u32> {
    prop_oneof![
        Just(0u32), // m0, fixed
        Just(1),    // m_fuel
        Just(2),    // Isp
        Just(7),    // CD
        Just(14),   // skin_friction
        Just(16),   // end_at_apogee
        Just(17),   // rel_tol
        Just(18),   // thrust_model
        Just(19),   // a0
        Just(20),   // a[12]
        Just(21),   // a[2] in FMI 2.0 only
        Just(45),   // table_n
        Just(46),   // table_t[64]
        Just(241),  // wind_n
        Just(276),  // F_in
        Just(277),  // h
        Just(290),  // h_max
        Just(304),  // dh_max_da[12]
        Just(393),  // g0
        Just(TIME),
        Just(99_999),
        any::<u32>(),
    ]
}

fn real() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -10.0..100.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(-1e300),
        1 => Just(1e-300),
        1 => Just(0.0),
        1 => any::<f64>(),
    ]
}

fn op() -> impl Strategy<Value = Op> {
    let vrs = || proptest::collection::vec(value_reference(), 0..4);
    let n = || prop_oneof![4 => 0..3usize, 1 => 11..14usize, 1 => 60..70usize];
    prop_oneof![
        2 => (proptest::option::of(prop_oneof![Just(1e-8), real()]), proptest::option::of(real()))
            .prop_map(|(tol, stop)| Op::Enter { tol, stop }),
        3 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        5 => (vrs(), n(), real()).prop_map(|(vrs, n, x)| Op::SetF64 { vrs, n, x }),
        3 => (vrs(), n()).prop_map(|(vrs, n)| Op::GetF64 { vrs, n }),
        1 => (value_reference(), prop_oneof![0..70i32, any::<i32>()]).prop_map(|(vr, x)| Op::SetI32 { vr, x }),
        1 => (value_reference(), prop_oneof![0..4i64, any::<i64>()]).prop_map(|(vr, x)| Op::SetI64 { vr, x }),
        1 => (value_reference(), any::<u8>()).prop_map(|(vr, b)| Op::SetBool { vr, b }),
        2 => (0..3usize).prop_map(Op::GetState),
        2 => (0..3usize).prop_map(Op::SetState),
        1 => (0..3usize).prop_map(Op::FreeState),
        2 => (0..3usize, proptest::option::of((0..3000usize, 1..=255u8)))
            .prop_map(|(slot, damage)| Op::RoundTrip { slot, damage }),
        6 => prop_oneof![4 => 0.0..5.0f64, 1 => 0.0..300.0f64, 1 => real()].prop_map(|h| Op::DoStep { h }),
        1 => (0..4u8).prop_map(Op::NotProvided),
    ]
}

/// The standard's table (FMI 3.0.2, 2.3 and 4.2.1) for the calls of `Op`.
fn allowed(op: &Op, st: St) -> bool {
    use St::*;
    match op {
        Op::Enter { .. } => st == Instantiated,
        Op::Exit => st == InitializationMode,
        Op::Terminate | Op::DoStep { .. } => st == StepMode,
        Op::Reset
        | Op::GetF64 { .. }
        | Op::GetState(_)
        | Op::SetState(_)
        | Op::FreeState(_)
        | Op::RoundTrip { .. } => true,
        Op::SetF64 { .. } | Op::SetI32 { .. } | Op::SetI64 { .. } | Op::SetBool { .. } => {
            st != Terminated
        }
        Op::NotProvided(_) => false,
    }
}

struct Host {
    c: Instance,
    log: Box<Log>,
    st: St,
    /// FMU states by slot, with the model state each holds.
    slots: [(FmuStatePtr, St); 3],
}

impl Drop for Host {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

impl Host {
    fn new() -> Self {
        let log = Box::<Log>::default();
        let name = CString::new("fuzz").unwrap();
        let token = CString::new(rocket3dof::INSTANTIATION_TOKEN).unwrap();
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                false,
                true,
                false,
                false,
                null(),
                0,
                &*log as *const Log as *mut c_void,
                Some(record),
                None,
            )
        };
        assert!(!c.is_null());
        Host {
            c,
            log,
            st: St::Instantiated,
            slots: [(null_mut(), St::Instantiated); 3],
        }
    }

    fn observed(&self) -> St {
        use rocket3dof::fmi3::sim::State;
        let h = unsafe { rocket3dof::fmi3::call::handle(self.c) }.unwrap();
        match h.instance.sim.state {
            State::Instantiated => St::Instantiated,
            State::InitializationMode => St::InitializationMode,
            State::StepMode => St::StepMode,
            State::Terminated => St::Terminated,
            other => panic!("a co-simulation instance in the Model Exchange state {other:?}"),
        }
    }

    fn time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(unsafe { fmi3GetFloat64(self.c, &TIME, 1, &mut t, 1) }, OK);
        t
    }

    fn run(&mut self, op: &Op) {
        let c = self.c;
        let may = allowed(op, self.st);
        let mut next = self.st;
        let status = unsafe {
            match op {
                Op::Enter { tol, stop } => {
                    let s = fmi3EnterInitializationMode(
                        c,
                        tol.is_some(),
                        tol.unwrap_or(0.0),
                        0.0,
                        stop.is_some(),
                        stop.unwrap_or(0.0),
                    );
                    next = St::InitializationMode;
                    s
                }
                Op::Exit => {
                    next = St::StepMode;
                    fmi3ExitInitializationMode(c)
                }
                Op::Terminate => {
                    next = St::Terminated;
                    fmi3Terminate(c)
                }
                Op::Reset => {
                    next = St::Instantiated;
                    let s = fmi3Reset(c);
                    assert_eq!(s, OK, "fmi3Reset is allowed in every state");
                    s
                }
                Op::SetF64 { vrs, n, x } => {
                    let v = vec![*x; *n];
                    fmi3SetFloat64(c, vrs.as_ptr(), vrs.len(), v.as_ptr(), *n)
                }
                Op::GetF64 { vrs, n } => {
                    let mut v = vec![f64::NAN; *n];
                    let s = fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), *n);
                    if s == OK {
                        assert!(v.iter().all(|x| !x.is_nan()), "NaN read: {vrs:?} {v:?}");
                    }
                    s
                }
                Op::SetI32 { vr, x } => fmi3SetInt32(c, vr, 1, x, 1),
                Op::SetI64 { vr, x } => fmi3SetInt64(c, vr, 1, x, 1),
                Op::SetBool { vr, b } => fmi3SetBoolean(c, vr, 1, b as *const u8 as *const bool, 1),
                Op::GetState(k) => {
                    let s = fmi3GetFMUState(c, &mut self.slots[*k].0);
                    assert_eq!(s, OK);
                    self.slots[*k].1 = self.st;
                    s
                }
                Op::SetState(k) => {
                    let (p, saved) = self.slots[*k];
                    let s = fmi3SetFMUState(c, p);
                    if p.is_null() {
                        assert_eq!(s, ERROR, "a NULL state");
                    } else {
                        assert_eq!(s, OK);
                        next = saved;
                    }
                    s
                }
                Op::FreeState(k) => {
                    let s = fmi3FreeFMUState(c, &mut self.slots[*k].0);
                    assert_eq!(s, OK);
                    assert!(self.slots[*k].0.is_null());
                    s
                }
                Op::RoundTrip { slot, damage } => {
                    let (p, saved) = self.slots[*slot];
                    let mut n = 0;
                    let s = fmi3SerializedFMUStateSize(c, p, &mut n);
                    if p.is_null() {
                        assert_eq!(s, ERROR);
                        s
                    } else {
                        assert_eq!(s, OK);
                        let mut bytes = vec![0u8; n];
                        assert_eq!(fmi3SerializeFMUState(c, p, bytes.as_mut_ptr(), n), OK);
                        if let Some((at, x)) = damage {
                            let at = at % n;
                            bytes[at] ^= x;
                        }
                        let mut q: FmuStatePtr = null_mut();
                        let s = fmi3DeserializeFMUState(c, bytes.as_ptr(), n, &mut q);
                        if damage.is_none() {
                            assert_eq!(s, OK, "{:?}", self.log.0.lock().unwrap().last());
                        }
                        if s == OK {
                            assert_eq!(fmi3SetFMUState(c, q), OK);
                            assert_eq!(fmi3FreeFMUState(c, &mut q), OK);
                            next = saved;
                        }
                        s
                    }
                }
                Op::DoStep { h } => {
                    let t = self.time();
                    let (mut e, mut term, mut early, mut last) = (true, true, true, f64::NAN);
                    let s = fmi3DoStep(c, t, *h, true, &mut e, &mut term, &mut early, &mut last);
                    if s == OK {
                        assert!(!e && !early);
                        assert!(last > t && last <= t + h, "{t} {h} {last}");
                    }
                    s
                }
                Op::NotProvided(k) => match k {
                    0 => fmi3EnterEventMode(c),
                    1 => fmi3EnterStepMode(c),
                    2 => fmi3SetTime(c, 1.0),
                    _ => fmi3EnterConfigurationMode(c),
                },
            }
        };
        assert!(status == OK || status == ERROR, "{op:?}: {status:?}");
        if !may {
            assert_eq!(status, ERROR, "{op:?} in {:?} must be refused", self.st);
        }
        // Allowed calls whose arguments are certainly valid succeed.
        let valid = match op {
            Op::Terminate => true,
            Op::Enter { tol, stop } => {
                matches!(tol, None | Some(1e-8)) && stop.is_none_or(|s| s.is_finite() && s >= 0.0)
            }
            _ => false,
        };
        if may && valid {
            assert_eq!(
                status,
                OK,
                "{op:?} in {:?}: {:?}",
                self.st,
                self.log.0.lock().unwrap().last()
            );
        }
        self.st = if status == OK { next } else { St::Terminated };
        assert_eq!(self.observed(), self.st, "after {op:?}");
        let log = self.log.0.lock().unwrap();
        assert!(
            !log.iter().any(|m| m.contains("internal error")),
            "{op:?}: {log:?}"
        );
    }
}

proptest! {
    #[test]
    fn random_call_sequences(ops in proptest::collection::vec(op(), 1..40)) {
        let mut host = Host::new();
        for op in &ops {
            host.run(op);
        }
    }
}

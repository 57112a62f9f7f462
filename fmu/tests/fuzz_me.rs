//! Property-based fuzzing of the model-exchange C ABI with proptest (see fuzz.rs for why
//! proptest): random call sequences with random arguments on two model-exchange instances
//! that interfere (one's FMU-state bytes and pointers are handed to the other, and the other
//! calls in between), checked against a model of the FMI 2.0 model-exchange state machine
//! written here from FMI 2.0.4, section 3.2.3 (independently of fmu/src/fmi2/function.rs):
//!
//! - a call the current state does not allow returns fmi2Error, and the instance stays in
//!   its state; after every call the instance is in the state the model predicts (found by
//!   `common::probe_me`, by calls that change nothing);
//! - every fmi2Error is logged; no panic reaches the FMU's catch_unwind ("internal error");
//!   statuses are only OK or Error;
//! - valid calls succeed: fmi2SetTime of a finite time, fmi2SetContinuousStates of nx
//!   finite values, the Get* of nx / ni values (the model's numbers of continuous states and
//!   event indicators) with arrays;
//! - nothing the FMU hands out is NaN while the instance is not in the Error state: the
//!   derivatives, event indicators, states and every Real variable read (a computation
//!   that overflows must be fmi2Error and the Error state, never a NaN).
//!
//! PROPTEST_CASES=N for a longer run.

mod common;

use std::ffi::c_char;
use std::ptr::null_mut;
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};

use common::*;
use rocket3dof_model::dynamics::{M, VX};
use rocket3dof_model::hybrid::STATE_NAMES;

static CALLS: [AtomicUsize; 2] = [AtomicUsize::new(0), AtomicUsize::new(0)];
static IN_STATE: [AtomicUsize; 6] = [const { AtomicUsize::new(0) }; 6];
static CASES: AtomicUsize = AtomicUsize::new(0);

fn config(cases: u32) -> Config {
    Config {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(cases),
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        ..Config::default()
    }
}

fn real() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => prop_oneof![
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
            Just(0.0),
            Just(-0.0),
            Just(1e300),
            Just(-1e300),
            Just(5e-324),
            Just(1e9),
            Just(-1e6),
        ],
        4 => -10.0..10.0f64,
        4 => 0.0..1e4f64,
        1 => any::<f64>(),
    ]
}

/// A time: mostly forward of the flight's start, sometimes anything.
fn time() -> impl Strategy<Value = f64> {
    prop_oneof![6 => 0.0..200.0f64, 1 => real()]
}

/// Where a flight's state `name` mostly is.
fn near_range(name: &str) -> std::ops::Range<f64> {
    match name {
        "downrange" => 0.0..5e3,
        "h" => -10.0..2e4,
        "vx" => -50.0..50.0,
        "vz" => -400.0..400.0,
        "m" => 1.0..40.0,
        "negative_impulse" => 0.0..100.0,
        "crossrange" => -2e3..2e3,
        "vy" => -50.0..50.0,
        other => panic!("no range for the state {other}: add one"),
    }
}

/// A state vector: mostly near a flight's (each state in its `near_range`, in the order of
/// the model's state vector), sometimes wild, sometimes of the wrong length.
fn state_vector() -> impl Strategy<Value = Vec<f64>> {
    let near: Vec<_> = STATE_NAMES.iter().map(|n| near_range(n)).collect();
    prop_oneof![
        6 => near,
        3 => proptest::collection::vec(real(), NX),
        1 => proptest::collection::vec(real(), 0..NX + 3),
    ]
}

/// Every Real variable the model computes (outputs and the derivatives' locals).
fn computed_reals() -> Vec<u32> {
    model_variables()
        .iter()
        .filter(|v| v.ty == Ty::Real && matches!(v.causality.as_str(), "output" | "local"))
        .map(|v| v.vr)
        .collect()
}

fn vr_end() -> u32 {
    model_variables()
        .iter()
        .map(|v| v.vr + 1)
        .max()
        .unwrap_or(0)
}

fn value_reference() -> impl Strategy<Value = u32> {
    prop_oneof![
        12 => 0..vr_end(),
        1 => Just(9999u32),
    ]
}

#[derive(Clone, Copy, Debug)]
enum Slot {
    New,
    Pool(usize),
    Other(usize),
    Null,
}

fn slot() -> impl Strategy<Value = Slot> {
    prop_oneof![
        3 => Just(Slot::New),
        6 => (0..8usize).prop_map(Slot::Pool),
        1 => (0..8usize).prop_map(Slot::Other),
        1 => Just(Slot::Null),
    ]
}

#[derive(Clone, Debug)]
enum Op {
    Setup(f64),
    Enter,
    Exit,
    Terminate,
    Reset,
    SetTime(f64),
    SetStates {
        x: Vec<f64>,
        null: bool,
    },
    /// 0 derivatives, 1 event indicators, 2 states, 3 nominals; the array's length.
    GetArray {
        which: u8,
        n: usize,
        null: bool,
    },
    EnterEventMode,
    NewDiscreteStates {
        null: bool,
    },
    EnterContinuousTimeMode,
    CompletedStep {
        null: bool,
    },
    SetReal {
        vrs: Vec<u32>,
        values: Vec<f64>,
    },
    SetInteger {
        vrs: Vec<u32>,
        values: Vec<i32>,
    },
    GetReal {
        vrs: Vec<u32>,
    },
    GetState(Slot),
    SetState(Slot),
    FreeState(Slot),
    /// Serialize a pool state, then deserialize the k-th blob (own or the other's).
    Serialize(Slot),
    Deserialize {
        blob: usize,
        other: bool,
        damage: Option<(usize, u8)>,
    },
    /// A co-simulation function: refused in a model-exchange instance.
    CoSimulation(u8),
    /// The other instance takes an Euler step of its own in between.
    Other(f64),
}

fn op() -> impl Strategy<Value = Op> {
    let vrs = || proptest::collection::vec(value_reference(), 0..5);
    let rare = || prop_oneof![9 => Just(false), 1 => Just(true)];
    prop_oneof![
        1 => prop_oneof![4 => Just(0.0), 1 => real()].prop_map(Op::Setup),
        2 => Just(Op::Enter),
        3 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        6 => time().prop_map(Op::SetTime),
        6 => (state_vector(), rare()).prop_map(|(x, null)| Op::SetStates { x, null }),
        8 => (0..4u8, prop_oneof![8 => Just(NX), 8 => Just(NI), 2 => 0..NI + 2], rare())
            .prop_map(|(which, n, null)| Op::GetArray { which, n, null }),
        4 => Just(Op::EnterEventMode),
        4 => rare().prop_map(|null| Op::NewDiscreteStates { null }),
        4 => Just(Op::EnterContinuousTimeMode),
        4 => rare().prop_map(|null| Op::CompletedStep { null }),
        4 => (vrs(), proptest::collection::vec(real(), 5))
            .prop_map(|(vrs, values)| Op::SetReal { vrs, values }),
        1 => (vrs(), proptest::collection::vec(-2..70i32, 5))
            .prop_map(|(vrs, values)| Op::SetInteger { vrs, values }),
        3 => vrs().prop_map(|vrs| Op::GetReal { vrs }),
        3 => Just(Op::GetReal { vrs: computed_reals() }),
        2 => slot().prop_map(Op::GetState),
        2 => slot().prop_map(Op::SetState),
        1 => slot().prop_map(Op::FreeState),
        1 => slot().prop_map(Op::Serialize),
        1 => (0..4usize, any::<bool>(), proptest::option::of((0..5000usize, 1..=255u8)))
            .prop_map(|(blob, other, damage)| Op::Deserialize { blob, other, damage }),
        1 => (0..5u8).prop_map(Op::CoSimulation),
        1 => (0.0..0.5f64).prop_map(Op::Other),
    ]
}

/// FMI 2.0.4, section 3.2.3: may `op` be called in `st`? (The variable conditions of
/// fmi2Set* are not modelled: those calls may fail where allowed, never succeed where not.)
fn allowed(op: &Op, st: MeSt) -> bool {
    use MeSt::*;
    match op {
        Op::Setup(_) | Op::Enter => st == Instantiated,
        Op::Exit => st == InitializationMode,
        Op::Terminate => matches!(st, EventMode | ContinuousTimeMode),
        Op::Reset => true,
        Op::SetTime(_) | Op::SetStates { .. } | Op::CompletedStep { .. } => {
            st == ContinuousTimeMode
        }
        Op::GetArray { which: 3, .. } => true, // nominals
        Op::GetArray { .. } | Op::GetReal { .. } => st != Instantiated,
        Op::EnterEventMode => matches!(st, EventMode | ContinuousTimeMode),
        Op::NewDiscreteStates { .. } | Op::EnterContinuousTimeMode => st == EventMode,
        Op::SetReal { .. } => matches!(
            st,
            Instantiated | InitializationMode | EventMode | ContinuousTimeMode
        ),
        Op::SetInteger { .. } => matches!(st, Instantiated | InitializationMode | EventMode),
        Op::GetState(_)
        | Op::SetState(_)
        | Op::FreeState(_)
        | Op::Serialize(_)
        | Op::Deserialize { .. } => true,
        Op::CoSimulation(_) => false,
        Op::Other(_) => true,
    }
}

struct Host {
    fmu: Fmu,
    st: MeSt,
    /// FMU states: pointer, the state it was taken in, alive.
    pool: Vec<(FmuStatePtr, MeSt, bool)>,
    blobs: Vec<(Vec<u8>, MeSt)>,
    t: f64,
}

fn no_nan(what: &str, values: &[f64]) {
    assert!(
        values.iter().all(|v| !v.is_nan()),
        "{what}: a NaN: {values:?}"
    );
}

impl Host {
    fn new(name: &str) -> Self {
        Self {
            fmu: Fmu::model_exchange(name, false),
            st: MeSt::Instantiated,
            pool: Vec::new(),
            blobs: Vec::new(),
            t: 0.0,
        }
    }

    fn resolve(&self, slot: Slot, other: &Host) -> FmuStatePtr {
        match slot {
            Slot::New | Slot::Null => null_mut(),
            Slot::Pool(k) if !self.pool.is_empty() => self.pool[k % self.pool.len()].0,
            Slot::Other(k) if !other.pool.is_empty() => other.pool[k % other.pool.len()].0,
            _ => null_mut(),
        }
    }

    fn live(&self, p: FmuStatePtr) -> Option<usize> {
        self.pool.iter().position(|e| e.0 == p && e.2)
    }

    fn remember(&mut self, p: FmuStatePtr, st: MeSt) {
        for e in self.pool.iter_mut().filter(|e| e.0 == p) {
            e.2 = false;
        }
        self.pool.push((p, st, true));
    }

    fn serialize(&self, p: FmuStatePtr) -> Option<Vec<u8>> {
        let c = self.fmu.c;
        let mut n = 0usize;
        if unsafe { fmi2SerializedFMUstateSize(c, p, &mut n) } != OK {
            return None;
        }
        let mut buf = vec![0u8; n];
        let s = unsafe { fmi2SerializeFMUstate(c, p, buf.as_mut_ptr() as *mut c_char, n) };
        (s == OK).then_some(buf)
    }

    /// A call whose valid arguments may still fail because the computation overflows: it
    /// must then say so, and the instance is in the Error state.
    fn overflow_or(&self, status: Status, n: usize, next: &mut MeSt) {
        if status == ERROR {
            let why = self.fmu.errors_since(n).join(" ");
            assert!(why.contains("is not finite"), "refused a valid call: {why}");
            *next = MeSt::Error;
        }
    }

    fn run(&mut self, op: &Op, other: &mut Host) -> Status {
        let c = self.fmu.c;
        let may = allowed(op, self.st);
        let n = self.fmu.log.len();
        let mut next = self.st;
        let status = match op {
            Op::Setup(start) => unsafe { fmi2SetupExperiment(c, 0, 0.0, *start, 0, 0.0) },
            Op::Enter => {
                let s = self.fmu.enter();
                if s == OK {
                    next = MeSt::InitializationMode;
                }
                s
            }
            Op::Exit => {
                let s = self.fmu.exit();
                if s == OK {
                    next = MeSt::EventMode;
                    self.t = 0.0;
                }
                s
            }
            Op::Terminate => {
                let s = self.fmu.terminate();
                if may {
                    assert_eq!(s, OK);
                    next = MeSt::Terminated;
                }
                s
            }
            Op::Reset => {
                assert_eq!(self.fmu.reset(), OK);
                next = MeSt::Instantiated;
                OK
            }
            Op::SetTime(t) => {
                let s = self.fmu.set_time(*t);
                if may {
                    assert_eq!(s == OK, t.is_finite(), "fmi2SetTime({t})");
                }
                if s == OK {
                    self.t = *t;
                }
                s
            }
            Op::SetStates { x, null } => {
                let s = if *null {
                    unsafe { fmi2SetContinuousStates(c, std::ptr::null(), x.len()) }
                } else {
                    self.fmu.set_states(x)
                };
                if may {
                    let valid = !null && x.len() == NX && x.iter().all(|v| v.is_finite());
                    assert_eq!(s == OK, valid, "fmi2SetContinuousStates({x:?})");
                }
                s
            }
            Op::GetArray {
                which,
                n: len,
                null,
            } => {
                let mut out = vec![f64::NAN; *len];
                let p = if *null { null_mut() } else { out.as_mut_ptr() };
                let s = unsafe {
                    match which {
                        0 => fmi2GetDerivatives(c, p, *len),
                        1 => fmi2GetEventIndicators(c, p, *len),
                        2 => fmi2GetContinuousStates(c, p, *len),
                        _ => fmi2GetNominalsOfContinuousStates(c, p, *len),
                    }
                };
                let want = if *which == 1 { NI } else { NX };
                let valid = !null && *len == want;
                if may && valid {
                    if *which <= 1 {
                        // In the Error state too: no values, and the reason again.
                        self.overflow_or(s, n, &mut next);
                    } else {
                        assert_eq!(s, OK, "{}", self.fmu.last_error());
                    }
                } else if may {
                    assert_eq!(s, ERROR);
                }
                if s == OK && self.st != MeSt::Error {
                    no_nan(&format!("array {which}"), &out);
                }
                if s != OK && !*null {
                    assert!(
                        out.iter().all(|v| v.is_nan()),
                        "a refused call wrote {out:?}"
                    );
                }
                s
            }
            Op::EnterEventMode => {
                let s = self.fmu.enter_event_mode();
                if may {
                    assert_eq!(s, OK);
                    next = MeSt::EventMode;
                }
                s
            }
            Op::NewDiscreteStates { null } => {
                let s = if *null {
                    unsafe { fmi2NewDiscreteStates(c, null_mut()) }
                } else {
                    let (s, info) = self.fmu.new_discrete_states();
                    if s == OK {
                        assert_eq!(info.new_discrete_states_needed, 0);
                        assert!(matches!(info.terminate_simulation, 0 | 1));
                        if info.next_event_time_defined != 0 {
                            assert!(info.next_event_time.is_finite(), "{info:?}");
                        }
                    } else if may {
                        // Overflowing derivatives (Error state) or parameters made
                        // inconsistent in event mode (the state stays).
                        let why = self.fmu.errors_since(n).join(" ");
                        if why.contains("is not finite") {
                            next = MeSt::Error;
                        }
                    }
                    s
                };
                if may && *null {
                    assert_eq!(s, ERROR);
                }
                s
            }
            Op::EnterContinuousTimeMode => {
                let s = self.fmu.enter_continuous_time_mode();
                if may {
                    assert_eq!(s, OK);
                    next = MeSt::ContinuousTimeMode;
                }
                s
            }
            Op::CompletedStep { null } => {
                let s = if *null {
                    let mut t = 0;
                    unsafe { fmi2CompletedIntegratorStep(c, 1, null_mut(), &mut t) }
                } else {
                    let (s, enter, terminate) = self.fmu.completed_step();
                    if s == OK {
                        assert_eq!((enter, terminate), (0, 0));
                    }
                    s
                };
                if may {
                    assert_eq!(s == OK, !null);
                }
                s
            }
            Op::SetReal { vrs, values } => unsafe {
                fmi2SetReal(c, vrs.as_ptr(), vrs.len(), values.as_ptr())
            },
            Op::SetInteger { vrs, values } => unsafe {
                fmi2SetInteger(c, vrs.as_ptr(), vrs.len(), values.as_ptr())
            },
            Op::GetReal { vrs } => {
                let mut out = vec![f64::NAN; vrs.len()];
                let s = unsafe { fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
                let reals = vrs.iter().all(|vr| {
                    model_variables()
                        .iter()
                        .any(|v| v.vr == *vr && v.ty == Ty::Real)
                });
                if may && reals {
                    if self.st == MeSt::Error {
                        assert_eq!(s, OK);
                    } else {
                        self.overflow_or(s, n, &mut next);
                    }
                }
                if s == OK && self.st != MeSt::Error {
                    no_nan(&format!("fmi2GetReal({vrs:?})"), &out);
                }
                s
            }
            Op::GetState(slot) => {
                let mut p = self.resolve(*slot, other);
                let valid = !matches!(slot, Slot::Null) && (p.is_null() || self.live(p).is_some());
                let s = if matches!(slot, Slot::Null) {
                    unsafe { fmi2GetFMUstate(c, null_mut()) }
                } else {
                    unsafe { fmi2GetFMUstate(c, &mut p) }
                };
                assert_eq!(s == OK, valid, "{slot:?}");
                if s == OK {
                    self.remember(p, self.st);
                }
                s
            }
            Op::SetState(slot) => {
                let p = self.resolve(*slot, other);
                let i = self.live(p);
                let s = unsafe { fmi2SetFMUstate(c, p) };
                assert_eq!(s == OK, i.is_some(), "{slot:?}");
                if s == OK {
                    next = self.pool[i.unwrap()].1;
                    self.t = f64::NAN; // unknown to the host until it sets one
                }
                s
            }
            Op::FreeState(slot) => {
                let mut p = self.resolve(*slot, other);
                let i = self.live(p);
                let valid = !matches!(slot, Slot::Null) && (p.is_null() || i.is_some());
                let s = if matches!(slot, Slot::Null) {
                    unsafe { fmi2FreeFMUstate(c, null_mut()) }
                } else {
                    unsafe { fmi2FreeFMUstate(c, &mut p) }
                };
                assert_eq!(s == OK, valid, "{slot:?}");
                if let (OK, Some(i)) = (s, i) {
                    self.pool[i].2 = false;
                }
                s
            }
            Op::Serialize(slot) => {
                let p = self.resolve(*slot, other);
                match (self.live(p), self.serialize(p)) {
                    (Some(i), Some(bytes)) => {
                        self.blobs.push((bytes, self.pool[i].1));
                        OK
                    }
                    (None, None) => ERROR,
                    (i, b) => panic!("serialize: live {i:?}, bytes {}", b.is_some()),
                }
            }
            Op::Deserialize {
                blob,
                other: from_other,
                damage,
            } => {
                let source = if *from_other {
                    &other.blobs
                } else {
                    &self.blobs
                };
                let Some((bytes, st)) =
                    (!source.is_empty()).then(|| source[blob % source.len()].clone())
                else {
                    return self.finish(op, OK, n, self.st);
                };
                let mut bytes = bytes;
                if let Some((at, x)) = damage {
                    let at = at % bytes.len();
                    bytes[at] ^= x;
                }
                let mut p: FmuStatePtr = null_mut();
                let s = unsafe {
                    fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const c_char, bytes.len(), &mut p)
                };
                // Both instances are for model exchange: the other's bytes are as good.
                assert_eq!(s == OK, damage.is_none(), "{}", self.fmu.last_error());
                if s == OK {
                    self.remember(p, st);
                }
                s
            }
            Op::CoSimulation(k) => {
                let mut x = 0.0;
                let mut b = 0;
                let s = unsafe {
                    match k {
                        0 => fmi2DoStep(c, 0.0, 0.1, 0),
                        1 => fmi2GetRealStatus(c, LAST_SUCCESSFUL_TIME, &mut x),
                        2 => fmi2GetBooleanStatus(c, TERMINATED, &mut b),
                        3 => fmi2CancelStep(c),
                        _ => fmi2SetRealInputDerivatives(c, &0, 1, &1, &x),
                    }
                };
                let why = self.fmu.errors_since(n).join(" ");
                assert!(why.contains("is a function of CoSimulation"), "{why}");
                s
            }
            Op::Other(h) => {
                // The other instance moves on (if it can) while this one waits.
                if other.st == MeSt::ContinuousTimeMode && other.t.is_finite() {
                    let (s, x) = other.fmu.states();
                    let (sd, dx) = other.fmu.derivatives();
                    if s == OK && sd == OK {
                        let y: Vec<f64> = x.iter().zip(dx).map(|(x, d)| x + h * d).collect();
                        if y.iter().all(|v| v.is_finite()) {
                            assert_eq!(other.fmu.set_time(other.t + h), OK);
                            other.t += h;
                            assert_eq!(other.fmu.set_states(&y), OK);
                        }
                    }
                    other.st = probe_me(&other.fmu);
                }
                OK
            }
        };
        self.finish(op, status, n, next)
    }

    fn finish(&mut self, op: &Op, status: Status, n: usize, next: MeSt) -> Status {
        let may = allowed(op, self.st);
        if !may {
            assert_eq!(status, ERROR, "{op:?} is not allowed in {:?}", self.st);
            let why = self.fmu.errors_since(n).join(" ");
            assert!(
                why.contains("not allowed") || why.contains("is a function of CoSimulation"),
                "{op:?} in {:?}: {why}",
                self.st
            );
        }
        assert!(matches!(status, OK | ERROR), "{op:?}: {status:?}");
        self.st = next;
        status
    }
}

fn prefix(k: usize) -> Vec<Op> {
    let init = vec![
        Op::Setup(0.0),
        Op::Enter,
        Op::Exit,
        Op::NewDiscreteStates { null: false },
    ];
    match k {
        0 => vec![],
        1 => vec![Op::Setup(0.0), Op::Enter],
        2 => init,
        3 => [
            init,
            vec![
                Op::EnterContinuousTimeMode,
                Op::SetTime(0.5),
                Op::CompletedStep { null: false },
            ],
        ]
        .concat(),
        // The Error state: a speed whose square overflows, then the derivatives.
        _ => [
            init,
            vec![
                Op::EnterContinuousTimeMode,
                Op::SetStates {
                    x: {
                        let mut x = vec![0.0; NX];
                        (x[VX], x[M]) = (1e200, 30.0);
                        x
                    },
                    null: false,
                },
                Op::GetArray {
                    which: 0,
                    n: NX,
                    null: false,
                },
            ],
        ]
        .concat(),
    }
}

proptest! {
    #![proptest_config(config(3000))]

    #[test]
    fn random_model_exchange_call_sequences(
        prefix_a in 0..5usize,
        prefix_b in 0..5usize,
        ops in proptest::collection::vec((op(), any::<bool>()), 1..60),
    ) {
        let mut a = Host::new("a");
        let mut b = Host::new("b");
        CASES.fetch_add(1, Relaxed);
        let start = prefix(prefix_a).into_iter().map(|o| (o, false));
        let start = start.chain(prefix(prefix_b).into_iter().map(|o| (o, true)));
        for (op, on_b) in start.chain(ops.iter().cloned()).collect::<Vec<_>>().iter() {
            let (this, other) = if *on_b { (&mut b, &mut a) } else { (&mut a, &mut b) };
            let n = this.fmu.log.len();
            IN_STATE[ME_STATES.iter().position(|s| *s == this.st).unwrap()].fetch_add(1, Relaxed);
            let s = this.run(op, other);
            CALLS[(s != OK) as usize].fetch_add(1, Relaxed);
            this.fmu.check_log_since(n, &format!("{op:?}"), s);
            prop_assert_eq!(probe_me(&this.fmu), this.st, "after {:?} -> {:?}", op, s);
        }
    }
}

/// Totals (run alone to see them: `cargo test --release -p rocket3dof --test fuzz_me --
/// --nocapture --test-threads 1`).
#[test]
fn zz_report() {
    let n = |a: &AtomicUsize| a.load(Relaxed);
    println!(
        "random_model_exchange_call_sequences: {} cases, {} calls: {} OK, {} Error; calls \
         made in {}",
        n(&CASES),
        n(&CALLS[0]) + n(&CALLS[1]),
        n(&CALLS[0]),
        n(&CALLS[1]),
        ME_STATES
            .iter()
            .zip(&IN_STATE)
            .map(|(s, c)| format!("{s:?} {}", n(c)))
            .collect::<Vec<_>>()
            .join(", ")
    );
}

//! Property-based fuzzing of the C ABI with proptest (cargo-fuzz needs a nightly toolchain,
//! which this project does not use; proptest runs on stable, shrinks a failure to a small
//! case and keeps its seed in `tests/fuzz.proptest-regressions`, which is re-run first).
//!
//! 1. Random call sequences with random arguments on two instances, checked against a
//!    model of the FMI 2.0 state machine written here: a call the current state does not
//!    allow must return fmi2Error; after every call the instance must be in the state the
//!    model predicts (found by calls that change nothing); every fmi2Error is logged; no
//!    panic ever reaches the FMU's catch_unwind ("internal error"); statuses are only OK,
//!    Discard or Error; after an OK or Discard doStep every output is readable.
//! 2. fmi2DeSerializeFMUstate on arbitrary bytes, on a valid header with random contents,
//!    and on valid states with random mutations and a recomputed checksum (the layout is
//!    documented in `src/fmi2/snapshot.rs`); an accepted state is then flown, read and
//!    serialized again.
//!
//! Case counts keep the whole file at a few seconds in release mode; raise them with
//! PROPTEST_CASES=N for a longer run.

mod common;

use std::ffi::c_char;
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};

use common::*;
use rocket3dof_model::tangent::{LANES, ROWS};
use rocket3dof_model::Flight;

/// Calls made and how they ended, over all cases (printed with --nocapture).
static CALLS: [AtomicUsize; 3] = [
    AtomicUsize::new(0),
    AtomicUsize::new(0),
    AtomicUsize::new(0),
];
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

// Values ------------------------------------------------------------------------------------

fn real() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => prop_oneof![
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
            Just(0.0),
            Just(-0.0),
            Just(1e300),
            Just(-1e300),
            Just(5e-324),
            Just(1e-300),
            Just(1e9),
            Just(1e6),
        ],
        4 => -10.0..10.0f64,
        4 => 0.0..1e4f64,
        1 => any::<f64>(),
    ]
}

/// One past the largest value reference.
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
        1 => any::<u32>(),
    ]
}

/// Where an FMU-state argument comes from.
#[derive(Clone, Copy, Debug)]
enum Slot {
    /// A fresh NULL slot (get/deserialize make a new state).
    New,
    /// The k-th state this instance made (modulo the pool), alive or freed.
    Pool(usize),
    /// A state made by the other instance.
    Other(usize),
    /// A pointer no instance made.
    Foreign,
    /// NULL where a pointer to a slot is expected.
    Null,
}

fn slot() -> impl Strategy<Value = Slot> {
    prop_oneof![
        3 => Just(Slot::New),
        6 => (0..8usize).prop_map(Slot::Pool),
        1 => (0..8usize).prop_map(Slot::Other),
        1 => Just(Slot::Foreign),
        1 => Just(Slot::Null),
    ]
}

#[derive(Clone, Debug)]
enum Op {
    DebugLogging {
        on: bool,
        categories: Vec<u8>,
        null_array: bool,
    },
    Setup {
        tol: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    Enter,
    Exit,
    Terminate,
    Reset,
    GetReal {
        vrs: Vec<u32>,
        null: u8,
    },
    GetInteger {
        vrs: Vec<u32>,
        null: u8,
    },
    GetBoolean {
        vrs: Vec<u32>,
        null: u8,
    },
    GetString {
        n: usize,
    },
    SetReal {
        vrs: Vec<u32>,
        values: Vec<f64>,
        null: u8,
    },
    SetInteger {
        vrs: Vec<u32>,
        values: Vec<i32>,
    },
    SetBoolean {
        vrs: Vec<u32>,
        values: Vec<i32>,
    },
    SetString {
        n: usize,
    },
    GetState(Slot),
    SetState(Slot),
    FreeState(Slot),
    StateSize(Slot, bool),
    Serialize(Slot, i8),
    /// Deserialize the k-th stored byte string (possibly damaged) into a slot.
    Deserialize {
        blob: usize,
        damage: Option<(usize, u8)>,
        into: Slot,
    },
    DoStep {
        offset: f64,
        h: f64,
    },
    CancelStep,
    Unsupported(u8),
    Status {
        function: u8,
        kind: i32,
        null: bool,
    },
    /// The other instance does something in between (interference between instances).
    OtherSteps(f64),
}

fn op() -> impl Strategy<Value = Op> {
    let vrs = || proptest::collection::vec(value_reference(), 0..6);
    let null = || prop_oneof![10 => Just(0u8), 1 => Just(1u8), 1 => Just(2u8)];
    let step = prop_oneof![
        4 => 0.0..2.0f64,
        2 => 0.0..200.0f64,
        1 => Just(0.0),
        1 => Just(1000.0),
        1 => real(),
    ];
    let offset = prop_oneof![8 => Just(0.0), 1 => real()];
    prop_oneof![
        1 => (any::<bool>(), proptest::collection::vec(0..6u8, 0..4), any::<bool>()).prop_map(
            |(on, categories, null_array)| Op::DebugLogging { on, categories, null_array }
        ),
        2 => (proptest::option::of(prop_oneof![Just(1e-8), real()]), prop_oneof![4 => Just(0.0), 1 => real()], proptest::option::of(real()))
            .prop_map(|(tol, start, stop)| Op::Setup { tol, start, stop }),
        3 => Just(Op::Enter),
        3 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        2 => (vrs(), null()).prop_map(|(vrs, null)| Op::GetReal { vrs, null }),
        1 => (vrs(), null()).prop_map(|(vrs, null)| Op::GetInteger { vrs, null }),
        1 => (vrs(), null()).prop_map(|(vrs, null)| Op::GetBoolean { vrs, null }),
        1 => (0..3usize).prop_map(|n| Op::GetString { n }),
        6 => (vrs(), proptest::collection::vec(real(), 6), null())
            .prop_map(|(vrs, values, null)| Op::SetReal { vrs, values, null }),
        2 => (vrs(), proptest::collection::vec(prop_oneof![-2..70i32, any::<i32>()], 6))
            .prop_map(|(vrs, values)| Op::SetInteger { vrs, values }),
        1 => (vrs(), proptest::collection::vec(-2..3i32, 6))
            .prop_map(|(vrs, values)| Op::SetBoolean { vrs, values }),
        1 => (0..3usize).prop_map(|n| Op::SetString { n }),
        3 => slot().prop_map(Op::GetState),
        3 => slot().prop_map(Op::SetState),
        2 => slot().prop_map(Op::FreeState),
        1 => (slot(), any::<bool>()).prop_map(|(s, null)| Op::StateSize(s, null)),
        2 => (slot(), -2..3i8).prop_map(|(s, d)| Op::Serialize(s, d)),
        2 => (0..4usize, proptest::option::of((0..2000usize, 1..=255u8)), slot())
            .prop_map(|(blob, damage, into)| Op::Deserialize { blob, damage, into }),
        8 => (offset, step).prop_map(|(offset, h)| Op::DoStep { offset, h }),
        1 => Just(Op::CancelStep),
        1 => (0..3u8).prop_map(Op::Unsupported),
        2 => (0..5u8, prop_oneof![0..4i32, any::<i32>()], prop_oneof![8 => Just(false), 1 => Just(true)])
            .prop_map(|(function, kind, null)| Op::Status { function, kind, null }),
        1 => (0.0..5.0f64).prop_map(Op::OtherSteps),
    ]
}

// The state-machine model ------------------------------------------------------------------

fn allowed(op: &Op, st: St) -> bool {
    use St::*;
    let any = true;
    match op {
        Op::DebugLogging { .. } | Op::Reset => any,
        Op::Setup { .. } | Op::Enter => st == Instantiated,
        Op::Exit => st == InitializationMode,
        Op::Terminate => matches!(st, StepComplete | StepFailed),
        Op::GetReal { .. }
        | Op::GetInteger { .. }
        | Op::GetBoolean { .. }
        | Op::GetString { .. } => st != Instantiated,
        Op::SetReal { .. }
        | Op::SetInteger { .. }
        | Op::SetBoolean { .. }
        | Op::SetString { .. } => {
            matches!(st, Instantiated | InitializationMode | StepComplete)
        }
        Op::GetState(_)
        | Op::SetState(_)
        | Op::FreeState(_)
        | Op::StateSize(..)
        | Op::Serialize(..)
        | Op::Deserialize { .. } => any,
        Op::DoStep { .. } => st == StepComplete,
        Op::CancelStep => false,
        Op::Unsupported(0) => st != Instantiated, // fmi2GetDirectionalDerivative
        Op::Unsupported(1) => matches!(st, Instantiated | InitializationMode | StepComplete),
        Op::Unsupported(_) => matches!(st, StepComplete | StepFailed | Terminated | Error),
        Op::Status { .. } => matches!(st, StepComplete | StepFailed | Terminated),
        Op::OtherSteps(_) => any,
    }
}

/// One instance under test, with the host's view: the model state, and the FMU states it
/// holds (pointer, the state they were taken in, alive).
struct Host {
    fmu: Fmu,
    st: St,
    pool: Vec<(FmuStatePtr, St, bool)>,
    blobs: Vec<(Vec<u8>, St)>,
}

static mut FOREIGN: [u64; 128] = [0; 128];

fn foreign() -> FmuStatePtr {
    std::ptr::addr_of_mut!(FOREIGN) as FmuStatePtr
}

impl Host {
    fn new() -> Self {
        Self {
            fmu: Fmu::new(),
            st: St::Instantiated,
            pool: Vec::new(),
            blobs: Vec::new(),
        }
    }

    fn time(&self) -> f64 {
        let (s, t) = self.fmu.last_successful_time();
        if s == OK {
            t
        } else {
            0.0
        }
    }

    /// The pointer a slot names, and (for pool slots) its index.
    fn resolve(&self, slot: Slot, other: &Host) -> (FmuStatePtr, Option<usize>) {
        match slot {
            Slot::New | Slot::Null => (null_mut(), None),
            Slot::Pool(k) if !self.pool.is_empty() => {
                let i = k % self.pool.len();
                (self.pool[i].0, Some(i))
            }
            Slot::Pool(_) => (null_mut(), None),
            Slot::Other(k) if !other.pool.is_empty() => (other.pool[k % other.pool.len()].0, None),
            Slot::Other(_) | Slot::Foreign => (foreign(), None),
        }
    }

    /// The live entry of the pool that holds pointer `p` (an address the allocator reuses
    /// may appear in several entries, and in the other instance's pool: what counts is
    /// whether this instance holds it now).
    fn live(&self, p: FmuStatePtr) -> Option<usize> {
        self.pool.iter().position(|e| e.0 == p && e.2)
    }

    fn remember(&mut self, p: FmuStatePtr, st: St) {
        for e in self.pool.iter_mut().filter(|e| e.0 == p) {
            e.2 = false; // the same address, reused
        }
        match self.pool.iter().position(|e| e.0 == p) {
            Some(j) => self.pool[j] = (p, st, true),
            None => self.pool.push((p, st, true)),
        }
    }

    fn run(&mut self, op: &Op, other: &mut Host) -> Status {
        let c = self.fmu.c;
        let may = allowed(op, self.st);
        let vr_ok = |vrs: &[u32], ty: &[Ty]| {
            vrs.iter().all(|vr| {
                // By value reference: since 3641144 a variable's is no longer its position.
                model_variables()
                    .iter()
                    .find(|v| v.vr == *vr)
                    .is_some_and(|v| ty.contains(&v.ty))
            })
        };
        // (status, the model state after it, whether the call was certainly valid)
        let status: Status;
        let mut next = self.st;
        match op {
            Op::DebugLogging {
                on,
                categories,
                null_array,
            } => {
                let names = [
                    "logStatusError",
                    "logStatusWarning",
                    "logEvents",
                    "logCalls",
                    "bogus",
                ];
                let owned: Vec<_> = names.iter().map(|s| cstr(s)).collect();
                let ptrs: Vec<*const c_char> = categories
                    .iter()
                    .map(|&k| {
                        if (k as usize) < owned.len() {
                            owned[k as usize].as_ptr()
                        } else {
                            null()
                        }
                    })
                    .collect();
                let array = if *null_array && !ptrs.is_empty() {
                    null()
                } else {
                    ptrs.as_ptr()
                };
                status = unsafe { fmi2SetDebugLogging(c, *on as i32, ptrs.len(), array) };
                let valid = (ptrs.is_empty() || !*null_array) && categories.iter().all(|&k| k < 4);
                if may && valid {
                    assert_eq!(status, OK);
                }
            }
            Op::Setup { tol, start, stop } => {
                status = unsafe {
                    fmi2SetupExperiment(
                        c,
                        tol.is_some() as i32,
                        tol.unwrap_or(0.0),
                        *start,
                        stop.is_some() as i32,
                        stop.unwrap_or(0.0),
                    )
                };
            }
            Op::Enter => {
                status = unsafe { fmi2EnterInitializationMode(c) };
                if may {
                    assert_eq!(status, OK);
                    next = St::InitializationMode;
                }
            }
            Op::Exit => {
                status = unsafe { fmi2ExitInitializationMode(c) };
                if status == OK {
                    next = St::StepComplete;
                }
            }
            Op::Terminate => {
                status = unsafe { fmi2Terminate(c) };
                if may {
                    assert_eq!(status, OK);
                    next = St::Terminated;
                }
            }
            Op::Reset => {
                status = unsafe { fmi2Reset(c) };
                assert_eq!(status, OK);
                next = St::Instantiated;
            }
            Op::GetReal { vrs, null } => {
                let mut out = vec![f64::NAN; vrs.len()];
                let (v, o) = pointers(vrs, &mut out, *null);
                status = unsafe { fmi2GetReal(c, v, vrs.len(), o) };
                if may && *null == 0 && vr_ok(vrs, &[Ty::Real]) {
                    assert_eq!(status, OK, "{:?}", self.fmu.log.all().last());
                    assert!(
                        out.iter().all(|x| !x.is_nan()),
                        "NaN read: {vrs:?} -> {out:?}"
                    );
                }
            }
            Op::GetInteger { vrs, null } => {
                let mut out = vec![0i32; vrs.len()];
                let (v, o) = pointers(vrs, &mut out, *null);
                status = unsafe { fmi2GetInteger(c, v, vrs.len(), o) };
                if may && *null == 0 && vr_ok(vrs, &[Ty::Integer]) {
                    assert_eq!(status, OK);
                }
            }
            Op::GetBoolean { vrs, null } => {
                let mut out = vec![0i32; vrs.len()];
                let (v, o) = pointers(vrs, &mut out, *null);
                status = unsafe { fmi2GetBoolean(c, v, vrs.len(), o) };
                if may && *null == 0 && vr_ok(vrs, &[Ty::Boolean]) {
                    assert_eq!(status, OK);
                }
            }
            Op::GetString { n } => {
                let vrs = vec![0u32; *n];
                let mut out = vec![null::<c_char>(); *n];
                status = unsafe { fmi2GetString(c, vrs.as_ptr(), *n, out.as_mut_ptr()) };
                if may {
                    assert_eq!(status, if *n == 0 { OK } else { ERROR });
                }
            }
            Op::SetReal { vrs, values, null } => {
                let mut vals = values[..vrs.len()].to_vec();
                let (v, x) = pointers(vrs, &mut vals, *null);
                status = unsafe { fmi2SetReal(c, v, vrs.len(), x) };
            }
            Op::SetInteger { vrs, values } => {
                status = unsafe { fmi2SetInteger(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
            }
            Op::SetBoolean { vrs, values } => {
                status = unsafe { fmi2SetBoolean(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
            }
            Op::SetString { n } => {
                let vrs = vec![0u32; *n];
                let s = cstr("x");
                let vals = vec![s.as_ptr(); *n];
                status = unsafe { fmi2SetString(c, vrs.as_ptr(), *n, vals.as_ptr()) };
                if may {
                    assert_eq!(status, if *n == 0 { OK } else { ERROR });
                }
            }
            Op::GetState(slot) => {
                let (mut p, _) = self.resolve(*slot, other);
                let valid = !matches!(slot, Slot::Null) && (p.is_null() || self.live(p).is_some());
                status = if matches!(slot, Slot::Null) {
                    unsafe { fmi2GetFMUstate(c, null_mut()) }
                } else {
                    unsafe { fmi2GetFMUstate(c, &mut p) }
                };
                if may {
                    assert_eq!(status, if valid { OK } else { ERROR }, "{slot:?}");
                }
                if status == OK {
                    self.remember(p, self.st);
                }
            }
            Op::SetState(slot) => {
                let (p, _) = self.resolve(*slot, other);
                let i = self.live(p);
                status = unsafe { fmi2SetFMUstate(c, p) };
                assert_eq!(status, if i.is_some() { OK } else { ERROR }, "{slot:?}");
                if status == OK {
                    next = self.pool[i.unwrap()].1;
                }
            }
            Op::FreeState(slot) => {
                let (mut p, _) = self.resolve(*slot, other);
                let i = self.live(p);
                // *FMUstate == NULL: nothing to free, OK.
                let valid = !matches!(slot, Slot::Null) && (p.is_null() || i.is_some());
                status = if matches!(slot, Slot::Null) {
                    unsafe { fmi2FreeFMUstate(c, null_mut()) }
                } else {
                    unsafe { fmi2FreeFMUstate(c, &mut p) }
                };
                assert_eq!(status, if valid { OK } else { ERROR }, "{slot:?}");
                if status == OK {
                    assert!(p.is_null());
                    if let Some(i) = i {
                        self.pool[i].2 = false;
                    }
                }
            }
            Op::StateSize(slot, null_size) => {
                let (p, _) = self.resolve(*slot, other);
                let mut n = 0usize;
                let size = if *null_size {
                    null_mut()
                } else {
                    &mut n as *mut usize
                };
                status = unsafe { fmi2SerializedFMUstateSize(c, p, size) };
                let valid = self.live(p).is_some() && !null_size;
                assert_eq!(status, if valid { OK } else { ERROR });
            }
            Op::Serialize(slot, delta) => {
                let (p, _) = self.resolve(*slot, other);
                let i = self.live(p);
                let mut n = 0usize;
                let _ = unsafe { fmi2SerializedFMUstateSize(c, p, &mut n) };
                let len = (n as isize + *delta as isize).max(0) as usize;
                let mut buf = vec![0u8; len.max(1)];
                status =
                    unsafe { fmi2SerializeFMUstate(c, p, buf.as_mut_ptr() as *mut c_char, len) };
                let valid = i.is_some() && *delta >= 0;
                assert_eq!(status, if valid { OK } else { ERROR });
                if status == OK {
                    buf.truncate(n);
                    let st = self.pool[i.unwrap()].1;
                    self.blobs.push((buf, st));
                }
            }
            Op::Deserialize { blob, damage, into } => {
                let (mut bytes, st) = if self.blobs.is_empty() {
                    ([HEADER.as_slice(), b" not a state"].concat(), St::Error)
                } else {
                    self.blobs[blob % self.blobs.len()].clone()
                };
                let damaged = match damage {
                    Some((at, x)) if !bytes.is_empty() => {
                        let at = at % bytes.len();
                        bytes[at] ^= x;
                        true
                    }
                    _ => false,
                };
                let real_blob = !self.blobs.is_empty() && !damaged;
                let (mut p, _) = self.resolve(*into, other);
                let slot_ok =
                    !matches!(into, Slot::Null) && (p.is_null() || self.live(p).is_some());
                status = if matches!(into, Slot::Null) {
                    unsafe {
                        fmi2DeSerializeFMUstate(
                            c,
                            bytes.as_ptr() as *const c_char,
                            bytes.len(),
                            null_mut(),
                        )
                    }
                } else {
                    unsafe {
                        fmi2DeSerializeFMUstate(
                            c,
                            bytes.as_ptr() as *const c_char,
                            bytes.len(),
                            &mut p,
                        )
                    }
                };
                assert_eq!(
                    status,
                    if real_blob && slot_ok { OK } else { ERROR },
                    "{into:?}, damaged {damaged}"
                );
                if status == OK {
                    self.remember(p, st);
                }
            }
            Op::DoStep { offset, h } => {
                let t = self.time() + offset;
                status = unsafe { fmi2DoStep(c, t, *h, 0) };
                match status {
                    OK => next = St::StepComplete,
                    DISCARD => {
                        next = St::StepFailed;
                        assert_eq!(self.fmu.terminated(), (OK, 1));
                    }
                    _ if may => {
                        // Refused arguments keep the state; a failed integration is Error.
                        next = probe(&self.fmu);
                        assert!(matches!(next, St::StepComplete | St::Error), "{next:?}");
                    }
                    _ => {}
                }
                if matches!(status, OK | DISCARD) {
                    for (name, x) in self.fmu.outputs() {
                        assert!(!x.is_nan(), "after doStep: {name} is NaN");
                    }
                }
            }
            Op::CancelStep => status = unsafe { fmi2CancelStep(c) },
            Op::Unsupported(k) => {
                let (v, order) = (0u32, 1i32);
                let mut x = 0.0;
                status = unsafe {
                    match k {
                        0 => fmi2GetDirectionalDerivative(c, &v, 1, &v, 1, &x, &mut x),
                        1 => fmi2SetRealInputDerivatives(c, &v, 1, &order, &x),
                        _ => fmi2GetRealOutputDerivatives(c, &v, 1, &order, &mut x),
                    }
                };
                assert_eq!(status, ERROR);
            }
            Op::Status {
                function,
                kind,
                null,
            } => {
                let (mut r, mut i, mut b, mut s) = (0.0, 0, 0, Status::Ok);
                let mut sp: *const c_char = std::ptr::null();
                status = unsafe {
                    match function {
                        0 => fmi2GetStatus(c, *kind, if *null { null_mut() } else { &mut s }),
                        1 => fmi2GetRealStatus(c, *kind, if *null { null_mut() } else { &mut r }),
                        2 => {
                            fmi2GetIntegerStatus(c, *kind, if *null { null_mut() } else { &mut i })
                        }
                        3 => {
                            fmi2GetBooleanStatus(c, *kind, if *null { null_mut() } else { &mut b })
                        }
                        _ => {
                            fmi2GetStringStatus(c, *kind, if *null { null_mut() } else { &mut sp })
                        }
                    }
                };
                if may && !null {
                    let supported = (*function == 1 && *kind == LAST_SUCCESSFUL_TIME)
                        || (*function == 3 && *kind == TERMINATED);
                    assert_eq!(
                        status,
                        if supported { OK } else { DISCARD },
                        "fn {function} kind {kind}"
                    );
                }
            }
            Op::OtherSteps(h) => {
                // The other instance steps (or fails to) while this one waits.
                let t = other.time();
                let s = unsafe { fmi2DoStep(other.fmu.c, t, *h, 0) };
                other.st = probe(&other.fmu);
                let _ = s;
                status = OK;
            }
        }
        if !may {
            assert_eq!(status, ERROR, "{op:?} is not allowed in {:?}", self.st);
        }
        assert!(
            matches!(status, OK | DISCARD | ERROR),
            "{op:?}: status {status:?}"
        );
        self.st = if status == ERROR && !matches!(op, Op::DoStep { .. }) {
            self.st
        } else {
            next
        };
        status
    }
}

/// Pointers for a get/set: 0 = both valid, 1 = vr NULL, 2 = values NULL (when n > 0).
fn pointers<T>(vrs: &[u32], values: &mut [T], which: u8) -> (*const u32, *mut T) {
    let n = !vrs.is_empty();
    (
        if which == 1 && n {
            null()
        } else {
            vrs.as_ptr()
        },
        if which == 2 && n {
            null_mut()
        } else {
            values.as_mut_ptr()
        },
    )
}

/// Ordinary calls that bring an instance into each state before the random ones, so that
/// all states get their share of random calls.
fn prefix(k: usize) -> Vec<Op> {
    let setup = Op::Setup {
        tol: None,
        start: 0.0,
        stop: None,
    };
    let set = |name: &str, x: f64| Op::SetReal {
        vrs: vec![vr(name)],
        values: vec![x; 6],
        null: 0,
    };
    let step = |h| Op::DoStep { offset: 0.0, h };
    match k {
        0 => vec![],
        1 => vec![setup, Op::Enter],
        2 => vec![setup, Op::Enter, Op::Exit],
        3 => vec![setup, Op::Enter, Op::Exit, step(5.0)],
        4 => vec![set("g0", 1e-300), setup, Op::Enter, Op::Exit, step(1.0)], // Error
        _ => vec![
            Op::SetBoolean {
                vrs: vec![vr("end_at_apogee")],
                values: vec![1; 6],
            },
            setup,
            Op::Enter,
            Op::Exit,
            step(1000.0), // StepFailed
        ],
    }
}

proptest! {
    #![proptest_config(config(4000))]

    #[test]
    fn random_call_sequences(
        prefix_a in 0..6usize,
        prefix_b in 0..6usize,
        ops in proptest::collection::vec((op(), any::<bool>()), 1..60),
    ) {
        let mut a = Host::new();
        let mut b = Host::new();
        CASES.fetch_add(1, Relaxed);
        let start = prefix(prefix_a).into_iter().map(|o| (o, false));
        let start = start.chain(prefix(prefix_b).into_iter().map(|o| (o, true)));
        for (op, on_b) in start.chain(ops.iter().cloned()).collect::<Vec<_>>().iter() {
            let (this, other) = if *on_b { (&mut b, &mut a) } else { (&mut a, &mut b) };
            let n = this.fmu.log.len();
            IN_STATE[STATES.iter().position(|s| *s == this.st).unwrap()].fetch_add(1, Relaxed);
            let s = this.run(op, other);
            CALLS[match s { OK => 0, DISCARD => 1, _ => 2 }].fetch_add(1, Relaxed);
            this.fmu.check_log_since(n, &format!("{op:?}"), s);
            let actual = probe(&this.fmu);
            prop_assert_eq!(actual, this.st, "after {:?} -> {:?}", op, s);
        }
        // Both instances are freed here, with whatever states they still hold.
    }
}

// fmi2DeSerializeFMUstate -------------------------------------------------------------------

fn deserialize(fmu: &Fmu, bytes: &[u8]) -> (Status, FmuStatePtr) {
    let mut p: FmuStatePtr = null_mut();
    let s = unsafe {
        fmi2DeSerializeFMUstate(fmu.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut p)
    };
    (s, p)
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

/// FNV-1a 64 over everything but the last 8 bytes, stored little-endian in them (the
/// checksum of snapshot.rs, written again here).
fn fix_checksum(bytes: &mut [u8]) {
    let n = bytes.len() - 8;
    let h = bytes[..n].iter().fold(0xcbf29ce484222325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x100000001b3)
    });
    bytes[n..].copy_from_slice(&h.to_le_bytes());
}

/// The header of a serialized state (fmu/src/fmi2/snapshot.rs): the magic number and the
/// layout's version, the FMU's (this said 6 while the FMU wrote 7, and later 8 while it
/// wrote 9, so every "valid header" here was refused for its version;
/// `the_header_is_the_one_the_fmu_writes` checks it now).
const HEADER: [u8; 12] = {
    let (m, v) = (
        *b"R3DOFSTA",
        rocket3dof::fmi2::snapshot::VERSION.to_le_bytes(),
    );
    [
        m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], v[0], v[1], v[2], v[3],
    ]
};

/// Recovery devices of the model (the flight's words hold each one's trigger and deployment
/// times, after the state vector's `NX` words and the flight's scalars).
const CHUTES: usize = rocket3dof_model::params::CHUTES;

/// Byte offset of word `k` of a serialized state: after the 12-byte header, every field is
/// a little-endian f64.
fn word(k: usize) -> usize {
    12 + 8 * k
}

/// Number of parameters and inputs (the words a state holds for them).
fn parameter_count() -> usize {
    model_variables()
        .iter()
        .filter(|v| matches!(v.causality.as_str(), "parameter" | "input"))
        .count()
}

/// Offsets of the fields of a serialized state (snapshot.rs, `Flight::to_words`): real-valued
/// words and words that hold a flag, a count or an enumeration.
fn layout(n: usize) -> (Vec<usize>, Vec<usize>) {
    let params = parameter_count();
    let flight = 8 + params; // state, 5 times, ended, interface; the parameters
    let rest = flight + 1 + NX; // after t and the state vector
    let chutes = rest + 24; // after the flight's scalars
    let tangent = chutes + 2 * CHUTES;
    assert_eq!(
        word(flight + Flight::WORDS) + 8,
        n,
        "the serialized layout changed"
    );
    // The flight's words end with the sensitivities: rows of `LANES` lanes, the rows of S
    // (fmu/model/src/tangent.rs) and at least dh_max/dp. A field added before them, or a
    // state, and they are not.
    let tangent_words = flight + Flight::WORDS - tangent;
    assert!(
        tangent_words % LANES == 0 && tangent_words / LANES > ROWS,
        "the serialized layout changed: {tangent_words} words of sensitivities, not rows of \
         {LANES} (at least {} of them)",
        ROWS + 1
    );
    let mut reals: Vec<usize> = (1..6).map(word).collect();
    reals.extend((8..flight).map(word));
    reals.extend((flight..rest).map(word)); // t, y
    reals.extend((rest + 4..rest + 7).map(word)); // h_next, h_max, t_h_max
    let mut flags = vec![word(0), word(6), word(7)]; // state, ended, interface
    flags.extend((rest..rest + 4).map(word)); // phase, flamed_out, layer, apogee
    flags.extend((rest + 7..rest + 10).map(word)); // the work counters
    reals.extend((rest + 10..rest + 14).map(word)); // q_max, mach_max, g_load_max, v_rail
    flags.extend((rest + 14..rest + 17).map(word)); // landed, wind and CD segments

    // The step-size controller's last step and error (both 0, or both positive).
    reals.extend((rest + 17..rest + 19).map(word));
    reals.extend((rest + 19..rest + 22).map(word)); // t_event, t_impact, v_impact
    reals.extend((rest + 22..chutes).map(word)); // the apogee's downrange and crossrange
    reals.extend((chutes..tangent).map(word)); // the devices' trigger and deployment times
    reals.extend((tangent..flight + Flight::WORDS).map(word)); // sensitivities
    (reals, flags)
}

/// The header written here is the one the FMU writes, and the layout has its size, in
/// every seed state.
#[test]
fn the_header_is_the_one_the_fmu_writes() {
    let fmu = Fmu::new();
    for seed in seed_states(&fmu) {
        assert_eq!(seed[..12], HEADER, "the header changed");
        layout(seed.len());
    }
}

/// States worth mutating: mid-burn, coasting, landed, on the pad, from a table and from an
/// Error state.
fn seed_states(fmu: &Fmu) -> Vec<Vec<u8>> {
    let mut out = Vec::new();
    let mut take = |f: &Fmu| {
        let mut p: FmuStatePtr = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut p) }, OK);
        out.push(serialize(f, p));
    };
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 3.0), OK);
    take(fmu);
    assert_eq!(fmu.do_step(3.0, 40.0), OK);
    take(fmu);
    assert_eq!(fmu.do_step(43.0, 1000.0), DISCARD);
    take(fmu);
    let pad = Fmu::new();
    pad.put("a0", 100.0);
    pad.initialize();
    assert_eq!(pad.do_step(0.0, 10.0), OK);
    take(&pad);
    let table = Fmu::new();
    table.put("thrust_model", 2.0);
    table.put("table_n", 3.0);
    table.put("table_t[3]", 8.0);
    table.put("table_F[3]", 500.0);
    table.initialize();
    assert_eq!(table.do_step(0.0, 7.0), OK);
    take(&table);
    let failed = Fmu::new();
    into_error(&failed);
    take(&failed);
    out
}

/// An accepted state must be usable: set, read, stepped, serialized again (then stable).
fn exercise(fmu: &Fmu, p: FmuStatePtr) -> Result<(), TestCaseError> {
    let n = fmu.log.len();
    prop_assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, p) }, OK);
    let st = probe(fmu);
    if st != St::Instantiated {
        let _ = fmu.outputs(); // every Get succeeds (values of a hostile state may be odd)
    }
    if st == St::StepComplete {
        let t = fmu.last_successful_time().1;
        let s = fmu.do_step(t, 1.0);
        prop_assert!(matches!(s, OK | DISCARD | ERROR));
        if matches!(s, OK | DISCARD) {
            let _ = fmu.outputs();
        }
    }
    let mut q: FmuStatePtr = null_mut();
    prop_assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut q) }, OK);
    let once = serialize(fmu, q);
    let (s, r) = deserialize(fmu, &once);
    prop_assert_eq!(s, OK, "re-serialized state refused: {}", fmu.last_error());
    prop_assert_eq!(serialize(fmu, r), once, "serialization is not stable");
    fmu.check_log_since(n, "exercise", OK);
    Ok(())
}

fn any_f64_field_value() -> impl Strategy<Value = f64> {
    prop_oneof![real(), any::<f64>()]
}

#[derive(Clone, Debug)]
enum Mutation {
    Byte(usize, u8),
    Real(usize, f64),
    Flag(usize, u8),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        1 => (any::<usize>(), 1..=255u8).prop_map(|(i, x)| Mutation::Byte(i, x)),
        3 => (any::<usize>(), any_f64_field_value()).prop_map(|(i, x)| Mutation::Real(i, x)),
        1 => (any::<usize>(), any::<u8>()).prop_map(|(i, x)| Mutation::Flag(i, x)),
    ]
}

proptest! {
    #![proptest_config(config(4000))]

    #[test]
    fn deserialize_arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..1700)) {
        let fmu = Fmu::new();
        let n = fmu.log.len();
        let (s, p) = deserialize(&fmu, &bytes);
        prop_assert_eq!(s, ERROR);
        prop_assert!(p.is_null());
        fmu.check_log_since(n, "deserialize", s);
    }

    #[test]
    fn deserialize_a_valid_header_with_random_contents(body in proptest::collection::vec(any::<u8>(), 0..2000)) {
        let fmu = Fmu::new();
        let size = seed_states(&fmu)[0].len();
        let mut bytes = HEADER.to_vec();
        bytes.extend(body.iter().cycle().take(size - 12));
        bytes.resize(size, 0);
        let (s, _) = deserialize(&fmu, &bytes);
        prop_assert_eq!(s, ERROR); // the checksum
        fix_checksum(&mut bytes);
        let n = fmu.log.len();
        let (s, p) = deserialize(&fmu, &bytes);
        fmu.check_log_since(n, "deserialize", s);
        if s == OK {
            exercise(&fmu, p)?;
        }
    }
}

proptest! {
    #![proptest_config(config(4000))]

    #[test]
    fn deserialize_mutated_valid_states(which in 0..6usize, mutations in proptest::collection::vec(mutation(), 1..5), fix in prop_oneof![4 => Just(true), 1 => Just(false)]) {
        let fmu = Fmu::new();
        let seeds = seed_states(&fmu);
        let mut bytes = seeds[which].clone();
        let (reals, flags) = layout(bytes.len());
        for m in &mutations {
            match *m {
                Mutation::Byte(i, x) => {
                    let i = 12 + i % (bytes.len() - 20);
                    bytes[i] ^= x;
                }
                Mutation::Real(i, x) => {
                    let at = reals[i % reals.len()];
                    bytes[at..at + 8].copy_from_slice(&x.to_le_bytes());
                }
                Mutation::Flag(i, x) => {
                    let at = flags[i % flags.len()];
                    bytes[at..at + 8].copy_from_slice(&(x as f64).to_le_bytes());
                }
            }
        }
        let changed = bytes != seeds[which];
        if fix {
            fix_checksum(&mut bytes);
        }
        let n = fmu.log.len();
        let (s, p) = deserialize(&fmu, &bytes);
        fmu.check_log_since(n, "deserialize", s);
        if !fix && changed {
            prop_assert_eq!(s, ERROR, "a damaged state without its checksum was accepted");
        }
        if s == OK {
            exercise(&fmu, p)?;
        } else {
            prop_assert!(p.is_null());
        }
    }
}

/// Runs after the others in the same process only by chance; run it alone to see totals:
/// `cargo test --release -p rocket3dof --test fuzz -- --nocapture --test-threads 1`.
#[test]
fn zz_report() {
    let n = |a: &AtomicUsize| a.load(Relaxed);
    println!(
        "random_call_sequences: {} cases, {} calls: {} OK, {} Discard, {} Error; calls made in {}",
        n(&CASES),
        CALLS.iter().map(n).sum::<usize>(),
        n(&CALLS[0]),
        n(&CALLS[1]),
        n(&CALLS[2]),
        STATES
            .iter()
            .zip(&IN_STATE)
            .map(|(s, c)| format!("{s:?} {}", n(c)))
            .collect::<Vec<_>>()
            .join(", ")
    );
}

/// Regression cases found while writing these tests (each hung or misbehaved before).
#[test]
fn regression_a_restored_state_at_a_huge_time_does_not_hang() {
    // A state whose flight time is 1e18 s: t + 10 s rounds back to t, the integrator made
    // no progress and doStep never returned. Now fmi2Error (step size) at once.
    let fmu = Fmu::new();
    let mut bytes = seed_states(&fmu)[1].clone();
    layout(bytes.len());
    let t_flight = word(8 + parameter_count());
    for at in [word(4), word(5), t_flight] {
        bytes[at..at + 8].copy_from_slice(&1e18f64.to_le_bytes()); // time, last, flight t
    }
    fix_checksum(&mut bytes);
    let (s, p) = deserialize(&fmu, &bytes);
    assert_eq!(s, OK, "{}", fmu.last_error());
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, p) }, OK);
    let start = std::time::Instant::now();
    let (s, why) = fmu.checked("doStep at 1e18 s", || fmu.do_step(1e18, 1e9));
    assert!(start.elapsed().as_secs_f64() < 5.0);
    assert_eq!(s, ERROR);
    assert!(why.contains("step size"), "{why}");
}

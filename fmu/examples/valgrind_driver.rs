//! A host for valgrind memcheck (scripts/valgrind): exercises the FMU's C ABI (the same
//! code as the packaged .so, linked from the rlib) so that every allocation the FMU makes
//! is freed and no byte it reads is invalid or uninitialized.
//!
//! `valgrind_driver flight | instances N | states N | unfreed | me-flight | me-instances N |
//! me-states N | all`
//!
//! - flight: full flights with logging of every call and event (default rocket to impact
//!   at 0.05 s steps, reading every output each step; an end_at_apogee flight; a flight into
//!   the Error state, reset, flown again; a 64-point table; a rewind with fmi2SetFMUstate).
//! - instances N: N instantiate/free cycles (each logs one refused call).
//! - states N: N cycles of get/set/size/serialize/deserialize/free of FMU states on an
//!   instance in flight, plus deserialization of damaged bytes.
//! - unfreed: instances in every state freed while holding states the host never freed
//!   (fmi2FreeInstance must free them).
//! - me-flight: model-exchange flights with logging of every call and event, integrated here
//!   (explicit Euler, events at indicator sign changes, time events, terminateSimulation at
//!   impact), reading every output at every step; refused calls on the way; an instance
//!   driven into the Error state by states whose derivatives overflow, reset, flown again.
//! - me-instances N: N model-exchange instantiate/free cycles (each logs one refused call)
//!   and instances freed in every model-exchange state with FMU states never freed.
//! - me-states N: N FMU-state cycles in event mode and N in continuous-time mode, and a
//!   co-simulation state's bytes refused by a model-exchange instance.

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::{null, null_mut};

use rocket3dof::fmi2::api::*;
use rocket3dof::fmi2::types::{
    CallbackFunctions, Component, EventInfo, FmuStatePtr, Status, CO_SIMULATION, MODEL_EXCHANGE,
};
use rocket3dof_model::vars::{self, Kind, Type};

static mut MESSAGES: usize = 0;

/// The FMU calls its (C-variadic) logger with "%s" and one string; on x86-64 and AArch64
/// Linux that is passed like this fixed-argument function (see fmu/tests/common).
unsafe extern "C" fn logger(
    _env: *mut c_void,
    _name: *const c_char,
    _status: c_int,
    category: *const c_char,
    _format: *const c_char,
    message: *const c_char,
) {
    // Read every byte, so memcheck checks the strings the FMU hands over.
    let n = CStr::from_ptr(category).to_bytes().len() + CStr::from_ptr(message).to_bytes().len();
    MESSAGES += (n > 0) as usize;
}

type Fixed = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const c_char,
);

type Variadic =
    unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char, ...);

fn callbacks() -> CallbackFunctions {
    CallbackFunctions {
        // SAFETY: see `logger`.
        logger: Some(unsafe { std::mem::transmute::<Fixed, Variadic>(logger as Fixed) }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: null_mut(),
    }
}

fn instantiate(cb: &CallbackFunctions, logging: bool) -> Component {
    instantiate_as(cb, logging, CO_SIMULATION)
}

fn instantiate_as(cb: &CallbackFunctions, logging: bool, fmu_type: c_int) -> Component {
    let name = CString::new("memcheck").unwrap();
    let guid = CString::new(rocket3dof::GUID).unwrap();
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmu_type,
            guid.as_ptr(),
            null(),
            cb,
            0,
            logging as i32,
        )
    };
    assert!(!c.is_null());
    c
}

fn vr(name: &str) -> u32 {
    vars::by_name(name).unwrap().vr()
}

fn check(s: Status, want: Status, what: &str) {
    assert_eq!(s, want, "{what}");
}

fn init(c: Component) {
    unsafe {
        check(
            fmi2SetupExperiment(c, 1, 1e-10, 0.0, 0, 0.0),
            Status::Ok,
            "setup",
        );
        check(fmi2EnterInitializationMode(c), Status::Ok, "enter");
        check(fmi2ExitInitializationMode(c), Status::Ok, "exit");
    }
}

fn set(c: Component, name: &str, x: f64) {
    let v = vars::by_name(name).unwrap();
    let r = v.vr();
    let s = unsafe {
        match v.var.ty {
            Type::Real => fmi2SetReal(c, &r, 1, &x),
            Type::Integer | Type::Enumeration(_) => fmi2SetInteger(c, &r, 1, &(x as i32)),
            Type::Boolean => fmi2SetBoolean(c, &r, 1, &((x != 0.0) as i32)),
        }
    };
    check(s, Status::Ok, name);
}

/// Every output, read one call per type.
fn read_outputs(c: Component) -> f64 {
    let reals: Vec<u32> = vars::scalars()
        .filter(|s| s.var.kind == Kind::Output && s.var.ty == Type::Real)
        .map(|s| s.vr())
        .collect();
    let mut x = vec![0.0; reals.len()];
    unsafe {
        check(
            fmi2GetReal(c, reals.as_ptr(), reals.len(), x.as_mut_ptr()),
            Status::Ok,
            "get",
        )
    };
    let mut b = 0;
    unsafe {
        check(
            fmi2GetBoolean(c, &vr("apogee_reached"), 1, &mut b),
            Status::Ok,
            "get b",
        )
    };
    x.iter().sum::<f64>() + b as f64
}

fn fly(c: Component, h: f64) -> f64 {
    let mut t = 0.0;
    let mut sum = 0.0;
    loop {
        match unsafe { fmi2DoStep(c, t, h, 1) } {
            Status::Ok => t += h,
            Status::Discard => break,
            s => panic!("doStep: {s:?}"),
        }
        sum += read_outputs(c);
    }
    let mut last = 0.0;
    unsafe { check(fmi2GetRealStatus(c, 2, &mut last), Status::Ok, "last time") };
    sum + last
}

fn flight() {
    let cb = callbacks();
    let c = instantiate(&cb, true);
    let cats = [c"logEvents".as_ptr(), c"logCalls".as_ptr()];
    unsafe {
        check(
            fmi2SetDebugLogging(c, 1, 2, cats.as_ptr()),
            Status::Ok,
            "logging",
        )
    };
    init(c);
    let mut checksum = fly(c, 0.05);
    unsafe {
        check(fmi2Terminate(c), Status::Ok, "terminate");
        check(fmi2Reset(c), Status::Ok, "reset");
    }
    set(c, "end_at_apogee", 1.0);
    init(c);
    checksum += fly(c, 1.0);
    // Into the Error state (g0 = 1e-300: the mass flow overflows), refused calls, reset.
    unsafe { check(fmi2Reset(c), Status::Ok, "reset") };
    set(c, "g0", 1e-300);
    init(c);
    unsafe {
        check(fmi2DoStep(c, 0.0, 1.0, 1), Status::Error, "into Error");
        check(fmi2DoStep(c, 0.0, 1.0, 1), Status::Error, "not allowed");
        check(
            fmi2SetReal(c, &vr("CD"), 1, &f64::NAN),
            Status::Error,
            "refused",
        );
        checksum += read_outputs(c);
        check(fmi2Reset(c), Status::Ok, "reset");
    }
    // A 64-point table on a rail, rewound at 10 s and flown again.
    set(c, "thrust_model", 2.0);
    set(c, "table_n", 64.0);
    set(c, "rail_length", 3.0);
    for i in 0..64 {
        set(c, &format!("table_t[{}]", i + 1), i as f64 * 0.1);
        set(c, &format!("table_F[{}]", i + 1), 1000.0 + 10.0 * i as f64);
    }
    init(c);
    let mut p: FmuStatePtr = null_mut();
    unsafe {
        check(fmi2DoStep(c, 0.0, 10.0, 1), Status::Ok, "10 s");
        check(fmi2GetFMUstate(c, &mut p), Status::Ok, "get state");
        check(fmi2DoStep(c, 10.0, 1000.0, 1), Status::Discard, "to impact");
        check(fmi2SetFMUstate(c, p), Status::Ok, "rewind");
        check(fmi2DoStep(c, 10.0, 1000.0, 1), Status::Discard, "again");
        check(fmi2FreeFMUstate(c, &mut p), Status::Ok, "free state");
        fmi2FreeInstance(c);
    }
    println!(
        "flight: OK ({} log messages, checksum {checksum:.3})",
        unsafe { MESSAGES }
    );
}

fn instances(n: usize) {
    let cb = callbacks();
    for i in 0..n {
        let c = instantiate(&cb, i % 2 == 0);
        unsafe {
            check(
                fmi2SetReal(c, &vr("CD"), 1, &f64::NAN),
                Status::Error,
                "refused",
            );
            fmi2FreeInstance(c);
        }
    }
    // Refused instantiations allocate nothing that stays.
    let name = CString::new("x").unwrap();
    for _ in 0..100 {
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                CO_SIMULATION,
                c"wrong".as_ptr(),
                null(),
                &cb,
                0,
                0,
            )
        };
        assert!(c.is_null());
    }
    println!("instances: {n} instantiate/free cycles OK");
}

fn serialize(c: Component, p: FmuStatePtr) -> Vec<u8> {
    let mut n = 0usize;
    unsafe { check(fmi2SerializedFMUstateSize(c, p, &mut n), Status::Ok, "size") };
    let mut buf = vec![0u8; n];
    unsafe {
        check(
            fmi2SerializeFMUstate(c, p, buf.as_mut_ptr() as *mut c_char, n),
            Status::Ok,
            "serialize",
        )
    };
    buf
}

fn states(n: usize) {
    let cb = callbacks();
    let c = instantiate(&cb, false);
    init(c);
    unsafe { check(fmi2DoStep(c, 0.0, 5.0, 1), Status::Ok, "5 s") };
    for _ in 0..n {
        let mut p: FmuStatePtr = null_mut();
        let mut q: FmuStatePtr = null_mut();
        unsafe {
            check(fmi2GetFMUstate(c, &mut p), Status::Ok, "get");
            check(fmi2SetFMUstate(c, p), Status::Ok, "set");
            let bytes = serialize(c, p);
            check(
                fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const c_char, bytes.len(), &mut q),
                Status::Ok,
                "deserialize",
            );
            check(fmi2GetFMUstate(c, &mut q), Status::Ok, "overwrite");
            check(fmi2FreeFMUstate(c, &mut p), Status::Ok, "free p");
            check(fmi2FreeFMUstate(c, &mut q), Status::Ok, "free q");
        }
    }
    // Damaged and arbitrary bytes.
    let mut p: FmuStatePtr = null_mut();
    unsafe { check(fmi2GetFMUstate(c, &mut p), Status::Ok, "get") };
    let good = serialize(c, p);
    for i in 0..good.len() {
        let mut bad = good.clone();
        bad[i] ^= 0x5a;
        let mut q: FmuStatePtr = null_mut();
        let s =
            unsafe { fmi2DeSerializeFMUstate(c, bad.as_ptr() as *const c_char, bad.len(), &mut q) };
        check(s, Status::Error, "damaged");
        let s = unsafe { fmi2DeSerializeFMUstate(c, bad.as_ptr() as *const c_char, i, &mut q) };
        check(s, Status::Error, "truncated");
    }
    unsafe { fmi2FreeInstance(c) };
    println!(
        "states: {n} get/set/serialize/deserialize/free cycles, {} damaged inputs OK",
        2 * good.len()
    );
}

fn unfreed() {
    let cb = callbacks();
    let mut held = 0;
    for k in 0..6 {
        let c = instantiate(&cb, true);
        if k >= 1 {
            unsafe {
                check(
                    fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                    Status::Ok,
                    "setup",
                );
                check(fmi2EnterInitializationMode(c), Status::Ok, "enter");
            }
        }
        // k: 0 Instantiated, 1 InitializationMode, 2 StepComplete, 3 StepFailed,
        // 4 Terminated, 5 Error.
        if k >= 2 {
            if k == 3 {
                set(c, "end_at_apogee", 1.0);
            }
            if k == 5 {
                set(c, "g0", 1e-300); // the mass flow overflows: Error
            }
            unsafe { check(fmi2ExitInitializationMode(c), Status::Ok, "exit") };
            let (h, want) = match k {
                3 => (1000.0, Status::Discard),
                5 => (1.0, Status::Error),
                _ => (1.0, Status::Ok),
            };
            unsafe { check(fmi2DoStep(c, 0.0, h, 1), want, "step") };
        }
        if k == 4 {
            unsafe { check(fmi2Terminate(c), Status::Ok, "terminate") };
        }
        for _ in 0..50 {
            let mut p: FmuStatePtr = null_mut();
            unsafe { check(fmi2GetFMUstate(c, &mut p), Status::Ok, "get") };
            held += 1;
        }
        let mut p: FmuStatePtr = null_mut();
        unsafe { check(fmi2GetFMUstate(c, &mut p), Status::Ok, "get") };
        let bytes = serialize(c, p);
        for _ in 0..20 {
            let mut q: FmuStatePtr = null_mut();
            unsafe {
                check(
                    fmi2DeSerializeFMUstate(
                        c,
                        bytes.as_ptr() as *const c_char,
                        bytes.len(),
                        &mut q,
                    ),
                    Status::Ok,
                    "de",
                )
            };
            held += 1;
        }
        unsafe { fmi2FreeInstance(c) }; // frees the 71 states this host never freed
    }
    println!("unfreed: {held} states left to fmi2FreeInstance in 6 states OK");
}

// Model exchange ---------------------------------------------------------------------------

const NX: usize = rocket3dof_model::hybrid::STATES;
const NI: usize = rocket3dof_model::hybrid::INDICATORS;

fn event_iteration(c: Component) -> EventInfo {
    let mut info = EventInfo::default();
    loop {
        unsafe {
            check(
                fmi2NewDiscreteStates(c, &mut info),
                Status::Ok,
                "new discrete",
            )
        };
        if info.new_discrete_states_needed == 0 || info.terminate_simulation != 0 {
            return info;
        }
    }
}

/// Setup, initialization, the initial event iteration: event mode. The next time event.
fn me_init(c: Component) -> Option<f64> {
    init(c);
    let info = event_iteration(c);
    (info.next_event_time_defined != 0).then_some(info.next_event_time)
}

/// Explicit Euler at `dt` from event mode to terminateSimulation (or `t_stop`), reading
/// every output after every step. Returns a checksum of what it read.
fn me_fly(c: Component, mut next: Option<f64>, dt: f64, t_stop: f64) -> f64 {
    let (mut x, mut dx, mut z0, mut z) = ([0.0; NX], [0.0; NX], [0.0; NI], [0.0; NI]);
    let mut t = 0.0;
    let mut sum = 0.0;
    unsafe {
        check(fmi2EnterContinuousTimeMode(c), Status::Ok, "enter CT");
        while t < t_stop {
            check(
                fmi2GetContinuousStates(c, x.as_mut_ptr(), NX),
                Status::Ok,
                "x",
            );
            check(fmi2GetDerivatives(c, dx.as_mut_ptr(), NX), Status::Ok, "dx");
            check(
                fmi2GetEventIndicators(c, z0.as_mut_ptr(), NI),
                Status::Ok,
                "z0",
            );
            let time_event = next.is_some_and(|te| te - t <= dt);
            let t_end = if time_event { next.unwrap() } else { t + dt };
            for i in 0..NX {
                x[i] += (t_end - t) * dx[i];
            }
            t = t_end;
            check(fmi2SetTime(c, t), Status::Ok, "time");
            check(
                fmi2SetContinuousStates(c, x.as_ptr(), NX),
                Status::Ok,
                "set x",
            );
            check(
                fmi2GetEventIndicators(c, z.as_mut_ptr(), NI),
                Status::Ok,
                "z",
            );
            let (mut enter, mut terminate) = (0, 0);
            check(
                fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut terminate),
                Status::Ok,
                "completed",
            );
            sum += read_outputs(c);
            let crossed = z0.iter().zip(&z).any(|(a, b)| (*a > 0.0) != (*b > 0.0));
            if crossed || time_event || enter != 0 {
                check(fmi2EnterEventMode(c), Status::Ok, "event mode");
                let info = event_iteration(c);
                if info.terminate_simulation != 0 {
                    return sum + t;
                }
                next = (info.next_event_time_defined != 0).then_some(info.next_event_time);
                check(fmi2EnterContinuousTimeMode(c), Status::Ok, "enter CT");
            }
        }
    }
    sum + t
}

fn me_flight() {
    let cb = callbacks();
    let c = instantiate_as(&cb, true, MODEL_EXCHANGE);
    let cats = [c"logEvents".as_ptr(), c"logCalls".as_ptr()];
    unsafe {
        check(
            fmi2SetDebugLogging(c, 1, 2, cats.as_ptr()),
            Status::Ok,
            "logging",
        )
    };
    let next = me_init(c);
    let mut checksum = me_fly(c, next, 0.01, 1000.0);
    unsafe {
        // Refused on the way: a co-simulation call, a wrong nx, NaN states, time in event
        // mode.
        check(fmi2DoStep(c, 0.0, 1.0, 1), Status::Error, "doStep in ME");
        let mut x = [0.0; NX];
        check(
            fmi2GetContinuousStates(c, x.as_mut_ptr(), NX - 1),
            Status::Error,
            "nx one too few",
        );
        check(fmi2SetTime(c, 1.0), Status::Error, "time in event mode");
        check(fmi2Terminate(c), Status::Ok, "terminate");
        check(fmi2Reset(c), Status::Ok, "reset");
    }
    // A table motor with a rail (time events at its points, a rail exit), to impact.
    set(c, "thrust_model", 2.0);
    set(c, "table_n", 4.0);
    set(c, "rail_length", 3.0);
    for (i, (t, f)) in [(0.3, 4500.0), (2.0, 3600.0), (4.0, 3000.0), (6.0, 2500.0)]
        .iter()
        .enumerate()
    {
        set(c, &format!("table_t[{}]", i + 1), *t);
        set(c, &format!("table_F[{}]", i + 1), *f);
    }
    let next = me_init(c);
    checksum += me_fly(c, next, 0.01, 1000.0);
    // Into the Error state: a speed whose square overflows.
    unsafe {
        check(fmi2Reset(c), Status::Ok, "reset");
        me_init(c);
        check(fmi2EnterContinuousTimeMode(c), Status::Ok, "enter CT");
        let mut x = [0.0; NX];
        check(
            fmi2GetContinuousStates(c, x.as_mut_ptr(), NX),
            Status::Ok,
            "x",
        );
        x[2] = 1e200;
        check(
            fmi2SetContinuousStates(c, x.as_ptr(), NX),
            Status::Ok,
            "set x",
        );
        let mut dx = [0.0; NX];
        check(
            fmi2GetDerivatives(c, dx.as_mut_ptr(), NX),
            Status::Error,
            "overflow",
        );
        check(fmi2SetTime(c, 1.0), Status::Error, "not in Error");
        // Debugging values there (der(vx) is NaN): read, not summed.
        read_outputs(c);
        check(fmi2Reset(c), Status::Ok, "reset");
    }
    let next = me_init(c);
    checksum += me_fly(c, next, 0.05, 1000.0);
    unsafe { fmi2FreeInstance(c) };
    println!(
        "me-flight: OK ({} log messages, checksum {checksum:.3})",
        unsafe { MESSAGES }
    );
}

fn me_instances(n: usize) {
    let cb = callbacks();
    for i in 0..n {
        let c = instantiate_as(&cb, i % 2 == 0, MODEL_EXCHANGE);
        let x = [0.0; NX];
        unsafe {
            check(
                fmi2SetContinuousStates(c, x.as_ptr(), NX),
                Status::Error,
                "refused in Instantiated",
            );
            fmi2FreeInstance(c);
        }
    }
    // Freed in each state (Instantiated, InitializationMode, EventMode,
    // ContinuousTimeMode, Terminated) holding 30 states never freed.
    let mut held = 0;
    for k in 0..5 {
        let c = instantiate_as(&cb, true, MODEL_EXCHANGE);
        unsafe {
            if k >= 1 {
                check(
                    fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                    Status::Ok,
                    "setup",
                );
                check(fmi2EnterInitializationMode(c), Status::Ok, "enter");
            }
            if k >= 2 {
                check(fmi2ExitInitializationMode(c), Status::Ok, "exit");
                event_iteration(c);
            }
            if k >= 3 {
                check(fmi2EnterContinuousTimeMode(c), Status::Ok, "CT");
                check(fmi2SetTime(c, 0.5), Status::Ok, "time");
            }
            if k == 4 {
                check(fmi2Terminate(c), Status::Ok, "terminate");
            }
            for _ in 0..30 {
                let mut p: FmuStatePtr = null_mut();
                check(fmi2GetFMUstate(c, &mut p), Status::Ok, "get");
                held += 1;
            }
            fmi2FreeInstance(c);
        }
    }
    println!(
        "me-instances: {n} instantiate/free cycles, {held} states left to fmi2FreeInstance OK"
    );
}

fn me_states(n: usize) {
    let cb = callbacks();
    let c = instantiate_as(&cb, false, MODEL_EXCHANGE);
    me_init(c);
    for mode in ["event", "continuous-time"] {
        if mode == "continuous-time" {
            unsafe {
                check(fmi2EnterContinuousTimeMode(c), Status::Ok, "CT");
                check(fmi2SetTime(c, 0.5), Status::Ok, "time");
            }
        }
        for _ in 0..n {
            let mut p: FmuStatePtr = null_mut();
            let mut q: FmuStatePtr = null_mut();
            unsafe {
                check(fmi2GetFMUstate(c, &mut p), Status::Ok, "get");
                check(fmi2SetFMUstate(c, p), Status::Ok, "set");
                let bytes = serialize(c, p);
                check(
                    fmi2DeSerializeFMUstate(
                        c,
                        bytes.as_ptr() as *const c_char,
                        bytes.len(),
                        &mut q,
                    ),
                    Status::Ok,
                    "deserialize",
                );
                check(fmi2SetFMUstate(c, q), Status::Ok, "set q");
                check(fmi2FreeFMUstate(c, &mut p), Status::Ok, "free p");
                check(fmi2FreeFMUstate(c, &mut q), Status::Ok, "free q");
            }
        }
    }
    // A co-simulation state's bytes are refused by the model-exchange instance.
    let cs = instantiate(&cb, false);
    let mut p: FmuStatePtr = null_mut();
    unsafe { check(fmi2GetFMUstate(cs, &mut p), Status::Ok, "cs get") };
    let bytes = serialize(cs, p);
    let mut q: FmuStatePtr = null_mut();
    unsafe {
        check(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const c_char, bytes.len(), &mut q),
            Status::Error,
            "a co-simulation state",
        );
        check(fmi2SetFMUstate(c, p), Status::Error, "another instance's");
        fmi2FreeInstance(cs);
        fmi2FreeInstance(c);
    }
    println!("me-states: {n} cycles in event mode and {n} in continuous-time mode OK");
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n = |i: usize| args.get(i).and_then(|s| s.parse().ok()).unwrap_or(10_000);
    match args.first().map(String::as_str) {
        Some("flight") => flight(),
        Some("instances") => instances(n(1)),
        Some("states") => states(n(1)),
        Some("unfreed") => unfreed(),
        Some("me-flight") => me_flight(),
        Some("me-instances") => me_instances(n(1)),
        Some("me-states") => me_states(n(1)),
        Some("all") | None => {
            flight();
            instances(n(1));
            states(n(1));
            unfreed();
            me_flight();
            me_instances(n(1));
            me_states(n(1));
        }
        Some(other) => {
            eprintln!(
                "unknown mode {other}: flight | instances N | states N | unfreed | me-flight | \
                 me-instances N | me-states N | all"
            );
            std::process::exit(2);
        }
    }
}

//! Leaks without valgrind: a counting allocator (bytes allocated minus bytes freed, per
//! thread) around 10,000 instantiate/free cycles, 10,000 FMU-state get/set/serialize/
//! deserialize/free cycles, and instances freed while holding states the host never freed
//! (fmi2FreeInstance must free them; the Reference FMUs leak them); the same for instances
//! made for model exchange (FMU states in event and continuous-time mode), and a logged
//! model-exchange flight. scripts/valgrind runs
//! the same cycles under memcheck (fmu/examples/valgrind_driver.rs).

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::c_char;
use std::ptr::null_mut;

use common::*;

struct Counting;

thread_local! {
    static LIVE: Cell<isize> = const { Cell::new(0) };
}

fn add(n: isize) {
    let _ = LIVE.try_with(|c| c.set(c.get() + n));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        add(l.size() as isize);
        System.alloc(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        add(-(l.size() as isize));
        System.dealloc(p, l)
    }
    unsafe fn alloc_zeroed(&self, l: Layout) -> *mut u8 {
        add(l.size() as isize);
        System.alloc_zeroed(l)
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, new: usize) -> *mut u8 {
        add(new as isize - l.size() as isize);
        System.realloc(p, l, new)
    }
}

#[global_allocator]
static A: Counting = Counting;

fn live() -> isize {
    LIVE.with(|c| c.get())
}

/// Bytes still allocated after `f` (run once before, so that one-time statics such as the
/// variable table and the GUID are not counted).
fn leaked(mut f: impl FnMut()) -> isize {
    f();
    let before = live();
    f();
    live() - before
}

fn states_cycle(fmu: &Fmu) {
    let mut p: FmuStatePtr = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut p) }, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, p) }, OK);
    let mut n = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(fmu.c, p, &mut n) }, OK);
    let mut buf = vec![0u8; n];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(fmu.c, p, buf.as_mut_ptr() as *mut c_char, n) },
        OK
    );
    let mut q: FmuStatePtr = null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(fmu.c, buf.as_ptr() as *const c_char, n, &mut q) },
        OK
    );
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut p) }, OK);
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut q) }, OK);
}

#[test]
fn no_leaks() {
    // 10,000 instantiate/free cycles (with a logger, so messages are made and dropped).
    let n = leaked(|| {
        for _ in 0..10_000 {
            let fmu = Fmu::new();
            assert_eq!(fmu.set("CD", f64::NAN), ERROR); // one logged error each
        }
    });
    assert_eq!(n, 0, "10,000 instantiate/free cycles leaked {n} bytes");

    // 10,000 FMU-state cycles on one flying instance.
    let fmu = Fmu::new();
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 5.0), OK);
    let n = leaked(|| {
        for _ in 0..10_000 {
            states_cycle(&fmu);
        }
    });
    assert_eq!(n, 0, "10,000 FMU-state cycles leaked {n} bytes");
    drop(fmu);

    // States the host never freed: fmi2FreeInstance frees them, in every state.
    let n = leaked(|| {
        for st in STATES {
            let fmu = Fmu::new();
            fmu.drive(st);
            for _ in 0..50 {
                let mut p: FmuStatePtr = null_mut();
                assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut p) }, OK);
            }
            let mut n = 0usize;
            let mut p: FmuStatePtr = null_mut();
            assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut p) }, OK);
            assert_eq!(unsafe { fmi2SerializedFMUstateSize(fmu.c, p, &mut n) }, OK);
            let mut buf = vec![0u8; n];
            assert_eq!(
                unsafe { fmi2SerializeFMUstate(fmu.c, p, buf.as_mut_ptr() as *mut c_char, n) },
                OK
            );
            for _ in 0..20 {
                let mut q: FmuStatePtr = null_mut();
                assert_eq!(
                    unsafe {
                        fmi2DeSerializeFMUstate(fmu.c, buf.as_ptr() as *const c_char, n, &mut q)
                    },
                    OK
                );
            }
        } // dropped: fmi2FreeInstance with 71 states outstanding
    });
    assert_eq!(n, 0, "states left to fmi2FreeInstance leaked {n} bytes");

    // A full flight with logging of every call and event, then free.
    let n = leaked(|| {
        let fmu = Fmu::named("logged", true);
        fmu.initialize();
        assert_eq!(fmu.fly(0.05, 1000.0).0, DISCARD);
        assert!(fmu.log.len() > 1000);
    });
    assert_eq!(n, 0, "a logged flight leaked {n} bytes");

    // The counter works: a state the test keeps alive is seen.
    let fmu = Fmu::new();
    let before = live();
    let mut p: FmuStatePtr = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut p) }, OK);
    assert!(
        live() - before > 1000,
        "the counting allocator sees nothing"
    );
}

#[test]
fn no_leaks_in_model_exchange() {
    // 10,000 instantiate/free cycles, each with a refused call that logs.
    let n = leaked(|| {
        for _ in 0..10_000 {
            let fmu = Fmu::model_exchange("me", false);
            assert_eq!(fmu.set_states(&[0.0; NX]), ERROR); // not in Instantiated
        }
    });
    assert_eq!(n, 0, "10,000 ME instantiate/free cycles leaked {n} bytes");

    // 10,000 FMU-state cycles in event mode and 10,000 in continuous-time mode.
    for st in [MeSt::EventMode, MeSt::ContinuousTimeMode] {
        let fmu = Fmu::model_exchange("me", false);
        fmu.drive_me(st);
        let n = leaked(|| {
            for _ in 0..10_000 {
                states_cycle(&fmu);
            }
        });
        assert_eq!(
            n, 0,
            "10,000 ME FMU-state cycles in {st:?} leaked {n} bytes"
        );
        assert_eq!(probe_me(&fmu), st);
    }

    // States the host never freed, in every model-exchange state.
    let n = leaked(|| {
        for st in ME_STATES {
            let fmu = Fmu::model_exchange("me", true);
            fmu.drive_me(st);
            for _ in 0..50 {
                let mut p: FmuStatePtr = null_mut();
                assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut p) }, OK);
            }
        }
    });
    assert_eq!(n, 0, "ME states left to fmi2FreeInstance leaked {n} bytes");

    // A model-exchange flight to impact with every call and event logged, then free.
    let n = leaked(|| {
        let fmu = Fmu::model_exchange("logged", true);
        let info = fmu.me_initialize();
        let next = (info.next_event_time_defined != 0).then_some(info.next_event_time);
        let (terminated, _) = fmu.fly_me_euler(next, 0.01, 1000.0);
        assert!(terminated);
        assert!(fmu.log.len() > 10_000);
    });
    assert_eq!(n, 0, "a logged ME flight leaked {n} bytes");
}

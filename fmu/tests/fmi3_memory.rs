//! Leaks of the FMI 3.0 interface without valgrind: a counting allocator (bytes allocated
//! minus bytes freed, per thread) around instantiate/free cycles, FMU-state get/set/
//! serialize/deserialize/free cycles, refused calls and instances freed while holding states
//! the host never freed (fmi3FreeInstance must free them).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::{c_char, c_void, CString};
use std::ptr::{null, null_mut};

use rocket3dof::fmi3::api::*;
use rocket3dof::fmi3::types::{FmuStatePtr, Instance, Status};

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

/// Bytes still allocated after `f` (run once before, for one-time statics).
fn leaked(mut f: impl FnMut()) -> isize {
    f();
    let before = live();
    f();
    live() - before
}

unsafe extern "C" fn quiet(_: *mut c_void, _: Status, _: *const c_char, _: *const c_char) {}

fn instantiate() -> Instance {
    let name = CString::new("leak").unwrap();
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
            null_mut(),
            Some(quiet),
            None,
        )
    };
    assert!(!c.is_null());
    c
}

#[test]
fn no_byte_leaks_over_instances_states_and_refused_calls() {
    let cycles = || unsafe {
        for _ in 0..1000 {
            let c = instantiate();
            fmi3FreeInstance(c);
        }
        let c = instantiate();
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            Status::Ok
        );
        assert_eq!(fmi3ExitInitializationMode(c), Status::Ok);
        let (mut e, mut t, mut r, mut l) = (false, false, false, 0.0);
        assert_eq!(
            fmi3DoStep(c, 0.0, 20.0, true, &mut e, &mut t, &mut r, &mut l),
            Status::Ok
        );
        for _ in 0..1000 {
            let mut s: FmuStatePtr = null_mut();
            assert_eq!(fmi3GetFMUState(c, &mut s), Status::Ok);
            assert_eq!(fmi3SetFMUState(c, s), Status::Ok);
            let mut n = 0;
            assert_eq!(fmi3SerializedFMUStateSize(c, s, &mut n), Status::Ok);
            let mut bytes = vec![0u8; n];
            assert_eq!(
                fmi3SerializeFMUState(c, s, bytes.as_mut_ptr(), n),
                Status::Ok
            );
            let mut s2: FmuStatePtr = null_mut();
            assert_eq!(
                fmi3DeserializeFMUState(c, bytes.as_ptr(), n, &mut s2),
                Status::Ok
            );
            assert_eq!(fmi3FreeFMUState(c, &mut s), Status::Ok);
            assert_eq!(fmi3FreeFMUState(c, &mut s2), Status::Ok);
        }
        // Refused calls (their messages are formatted and sent) and states left to
        // fmi3FreeInstance.
        for _ in 0..100 {
            let vr = 20u32;
            let v = [0.0; 3];
            assert_eq!(fmi3SetFloat64(c, &vr, 1, v.as_ptr(), 3), Status::Error);
            assert_eq!(fmi3EnterEventMode(c), Status::Error);
            assert_eq!(fmi3Reset(c), Status::Ok);
            let mut s: FmuStatePtr = null_mut();
            assert_eq!(fmi3GetFMUState(c, &mut s), Status::Ok);
        }
        fmi3FreeInstance(c);
    };
    assert_eq!(leaked(cycles), 0);
}

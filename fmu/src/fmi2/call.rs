//! The one guarded call every export goes through: find the instance behind the component
//! pointer, check that the state allows the function, run it inside `catch_unwind` (no
//! panic crosses the C ABI), and turn its `Fmi2Result` into a C status.

use std::panic::{catch_unwind, AssertUnwindSafe};

use super::function::Function;
use super::instance::Instance;
use super::logger::Category;
use super::sim::State;
use super::status::Fmi2Result;
use super::types::{Component, Status};

/// Marks a live instance; cleared when it is freed, so a stale pointer is refused.
const MAGIC: u64 = 0x5233_444f_465f_4649; // "R3DOF_FI"

/// What a component pointer points to.
///
/// `repr(C)` with the magic number first: the first 8 bytes of any handle of either FMI
/// version are its magic number, so a pointer to the other version's handle is read within
/// its allocation and refused (a Rust layout may put the field anywhere).
#[repr(C)]
pub struct Handle {
    magic: u64,
    pub instance: Instance,
}

impl Handle {
    pub fn new(instance: Instance) -> Self {
        Self {
            magic: MAGIC,
            instance,
        }
    }

    /// Mark as freed (a later call with the same pointer is refused, as far as the memory
    /// still reads the same).
    pub fn retire(&mut self) {
        self.magic = 0;
    }
}

/// The instance behind a component pointer, or None for NULL or a freed instance.
///
/// # Safety
/// `c` is NULL or a pointer from fmi2Instantiate (or, refused here, from fmi3Instantiate*).
pub unsafe fn handle<'a>(c: Component) -> Option<&'a mut Handle> {
    if c.is_null() {
        return None;
    }
    // Only the magic number is read before the handle is known to be one of ours.
    let magic = std::ptr::read(c as *const u64);
    (magic == MAGIC).then(|| &mut *(c as *mut Handle))
}

/// Run `body` for function `f` on the instance behind `c`. A NULL or freed instance is
/// fmi2Error; a state that does not allow `f` is fmi2Error with a message that says which
/// states do; a panic becomes fmi2Error, a log message and the Error state.
///
/// # Safety
/// `c` is NULL or a pointer from fmi2Instantiate (or, refused here, from fmi3Instantiate*).
pub unsafe fn guarded(
    c: Component,
    f: Function,
    body: impl FnOnce(&mut Instance) -> Fmi2Result,
) -> Status {
    let Some(h) = handle(c) else {
        return Status::Error;
    };
    let instance = &mut h.instance;
    match catch_unwind(AssertUnwindSafe(|| {
        instance.permit(f)?;
        body(instance)
    })) {
        Ok(r) => r.into(),
        Err(_) => {
            instance.sim.state = State::Error;
            instance.log.log(
                Status::Error,
                Category::Error,
                &format!(
                    "{}: internal error (a bug in the FMU); call fmi2Reset",
                    f.name()
                ),
            );
            Status::Error
        }
    }
}

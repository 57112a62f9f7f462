//! The one guarded call every FMI 3.0 export goes through: find the instance behind the
//! pointer, refuse a function this FMU does not provide or a state that does not allow it,
//! run the body inside `catch_unwind` (no panic crosses the C ABI), and turn its
//! `Fmi3Result` into a C status. Any fmi3Error leaves the instance Terminated (FMI 3.0,
//! 2.3.1: "If any function called in super state FMU State Settable returns fmi3Error, the
//! FMU enters state Terminated"); fmi3Reset or fmi3SetFMUState bring it back.

use std::panic::{catch_unwind, AssertUnwindSafe};

use super::function::Function;
use super::instance::Instance;
use super::sim::State;
use super::status::Fmi3Result;
use super::types::{Instance as CInstance, Status};
use crate::fmi2::logger::Category;

/// Marks a live FMI 3.0 instance: not the FMI 2.0 one's, so a pointer from fmi2Instantiate is
/// refused by the fmi3 functions of the same library (and the other way round).
const MAGIC: u64 = 0x5233_444f_465f_4633; // "R3DOF_F3"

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

    pub fn retire(&mut self) {
        self.magic = 0;
    }
}

/// The instance behind a pointer, or None for NULL, a freed instance or an FMI 2.0 one.
///
/// # Safety
/// `c` is NULL or a pointer from an instantiate function of this library.
pub unsafe fn handle<'a>(c: CInstance) -> Option<&'a mut Handle> {
    if c.is_null() {
        return None;
    }
    // Only the magic number is read before the handle is known to be one of ours.
    let magic = std::ptr::read(c as *const u64);
    (magic == MAGIC).then(|| &mut *(c as *mut Handle))
}

/// Run `body` for `f` on the instance behind `c`.
///
/// # Safety
/// `c` is NULL or a pointer from an instantiate function of this library.
pub unsafe fn guarded(
    c: CInstance,
    f: Function,
    body: impl FnOnce(&mut Instance) -> Fmi3Result,
) -> Status {
    let Some(h) = handle(c) else {
        return Status::Error;
    };
    let instance = &mut h.instance;
    let status = match catch_unwind(AssertUnwindSafe(|| {
        instance.permit(f)?;
        body(instance)
    })) {
        Ok(r) => r.into(),
        Err(_) => {
            instance.log.log(
                Status::Error,
                Category::Error,
                &format!(
                    "{}: internal error (a bug in the FMU); call fmi3Reset",
                    f.name()
                ),
            );
            Status::Error
        }
    };
    if status == Status::Error {
        instance.sim.state = State::Terminated;
    }
    status
}

//! The FMU states an instance has handed to its host: boxed copies of its `Sim`, owned by the
//! instance, so that a pointer the host passes back is used only if it is one of these, and
//! the states a host never frees are freed with the instance.

use crate::fmi2::sim::{Machine, Sim};

/// A pointer the host passed that is not one of this instance's live states.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Foreign;

pub struct FmuStates<S: Machine> {
    list: Vec<*mut Sim<S>>,
}

impl<S: Machine> Default for FmuStates<S> {
    fn default() -> Self {
        Self { list: Vec::new() }
    }
}

impl<S: Machine> Drop for FmuStates<S> {
    fn drop(&mut self) {
        for p in self.list.drain(..) {
            // SAFETY: every pointer in the list came from Box::into_raw and is freed once.
            drop(unsafe { Box::from_raw(p) });
        }
    }
}

impl<S: Machine> FmuStates<S> {
    /// Store `sim` as a new state when `*slot` is NULL, else overwrite that state.
    pub fn store(&mut self, slot: &mut *mut Sim<S>, sim: Sim<S>) -> Result<(), Foreign> {
        if slot.is_null() {
            let p = Box::into_raw(Box::new(sim));
            self.list.push(p);
            *slot = p;
        } else if self.list.contains(slot) {
            // SAFETY: the pointer is one of ours and still alive.
            unsafe { **slot = sim };
        } else {
            return Err(Foreign);
        }
        Ok(())
    }

    /// One of the live states.
    pub fn get(&self, p: *mut Sim<S>) -> Result<&Sim<S>, Foreign> {
        if !self.list.contains(&p) {
            return Err(Foreign);
        }
        // SAFETY: one of ours, alive until `free` or the drop.
        Ok(unsafe { &*p })
    }

    /// Free `*slot` (NULL is nothing to free) and set it to NULL.
    pub fn free(&mut self, slot: &mut *mut Sim<S>) -> Result<(), Foreign> {
        if slot.is_null() {
            return Ok(());
        }
        let i = self.list.iter().position(|q| *q == *slot).ok_or(Foreign)?;
        // SAFETY: removed from the list, freed once.
        drop(unsafe { Box::from_raw(self.list.swap_remove(i)) });
        *slot = std::ptr::null_mut();
        Ok(())
    }
}

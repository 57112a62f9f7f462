//! Messages to the host's fmi3LogMessageCallback. FMI 3.0 (2.3.1) says both that with
//! `loggingOn = false` logging is disabled and that a function that does not return fmi3OK
//! must give its reason through the callback. As the standard's Reference-FMUs do, errors
//! and warnings are on from instantiation whatever `loggingOn` says (a host needs the
//! reason for an fmi3Error); the other categories start as `loggingOn` says; and
//! fmi3SetDebugLogging switches any category, errors included, on or off. The categories
//! are the FMI 2.0 ones.

use super::types::{InstanceEnvironment, LogMessageCallback, Status};
use crate::fmi2::logger::{c_string, Category};
use rocket3dof_description::LOG_CATEGORIES;

pub struct Logger {
    callback: LogMessageCallback,
    environment: InstanceEnvironment,
    on: [bool; 4],
}

impl Logger {
    pub fn new(
        callback: LogMessageCallback,
        environment: InstanceEnvironment,
        logging_on: bool,
    ) -> Self {
        let mut on = [logging_on; 4];
        on[Category::Error as usize] = true;
        on[Category::Warning as usize] = true;
        Self {
            callback,
            environment,
            on,
        }
    }

    /// fmi3SetDebugLogging: no categories means all of them.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[Category]) {
        for (i, slot) in self.on.iter_mut().enumerate() {
            if categories.is_empty() || categories.iter().any(|c| *c as usize == i) {
                *slot = on;
            }
        }
    }

    pub fn enabled(&self, category: Category) -> bool {
        self.callback.is_some() && self.on[category as usize]
    }

    pub fn log(&self, status: Status, category: Category, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let Some(callback) = self.callback else {
            return;
        };
        let name = c_string(LOG_CATEGORIES[category as usize].0);
        // FMI 3.0: '#' starts a value reference in a message (#20#); a literal one is "##".
        let message = c_string(&message.replace('#', "##"));
        // SAFETY: the host's callback with NUL-terminated strings that live across the call.
        unsafe { callback(self.environment, status, name.as_ptr(), message.as_ptr()) };
    }
}

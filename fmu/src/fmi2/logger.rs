//! Messages to the host's logger callback. Errors and warnings are always sent (they are
//! not debug logging, and a host needs the reason for an fmi2Error); the other categories
//! only when the host switched debug logging on for them.

use std::ffi::CString;

use super::types::{CallbackLogger, ComponentEnvironment, Status};
use rocket3dof_description::LOG_CATEGORIES;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Error = 0,
    Warning = 1,
    Events = 2,
    Calls = 3,
}

/// In the order of `rocket3dof_description::LOG_CATEGORIES`, which names and describes them.
const CATEGORIES: [Category; 4] = [
    Category::Error,
    Category::Warning,
    Category::Events,
    Category::Calls,
];

impl Category {
    pub fn from_name(name: &str) -> Option<Self> {
        LOG_CATEGORIES
            .iter()
            .position(|(n, _)| *n == name)
            .map(|i| CATEGORIES[i])
    }

    /// The categories a host named in fmi2SetDebugLogging / fmi3SetDebugLogging (`f`), or a
    /// message naming the unknown one and the known ones.
    pub fn parse_all(f: &str, categories: &[&std::ffi::CStr]) -> Result<Vec<Self>, String> {
        categories
            .iter()
            .map(|c| {
                c.to_str()
                    .ok()
                    .and_then(Category::from_name)
                    .ok_or_else(|| {
                        format!(
                            "{f}: unknown log category {c:?} (known: {})",
                            Category::names().join(", ")
                        )
                    })
            })
            .collect()
    }

    pub fn names() -> Vec<&'static str> {
        LOG_CATEGORIES.iter().map(|(n, _)| *n).collect()
    }

    fn name(self) -> &'static str {
        LOG_CATEGORIES[self as usize].0
    }
}

pub struct Logger {
    callback: CallbackLogger,
    environment: ComponentEnvironment,
    instance_name: CString,
    debug: [bool; 4],
}

/// Strings for C: interior NUL bytes would cut the message, so they are replaced.
pub fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).expect("no interior NUL")
}

impl Logger {
    pub fn new(
        callback: CallbackLogger,
        environment: ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let mut log = Self {
            callback,
            environment,
            instance_name: c_string(instance_name),
            debug: [false; 4],
        };
        log.set_debug_logging(logging_on, &[]);
        log
    }

    /// fmi2SetDebugLogging: no categories means all of them.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[Category]) {
        for (i, cat) in CATEGORIES.iter().enumerate() {
            if categories.is_empty() || categories.contains(cat) {
                self.debug[i] = on;
            }
        }
    }

    pub fn enabled(&self, category: Category) -> bool {
        self.callback.is_some()
            && (matches!(category, Category::Error | Category::Warning)
                || self.debug[category as usize])
    }

    pub fn log(&self, status: Status, category: Category, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let Some(callback) = self.callback else {
            return;
        };
        let category = c_string(category.name());
        let message = c_string(message);
        // SAFETY: the host's logger, with a "%s" format and one NUL-terminated argument,
        // so no '%' in the message is read as a conversion.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            )
        };
    }
}

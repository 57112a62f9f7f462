//! The FMU's log messages, kept for the errors the host reports. The `fmi` crate forwards
//! every fmi2CallbackLogger message to the `log` crate with the instance name as the record's
//! target (fmi-sys's `callback_log`); this logger keeps the last few messages of every
//! instance so that a failed FMI call can say what the FMU said about it.

use std::collections::{HashMap, VecDeque};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, OnceLock};

/// Messages kept per instance.
const KEPT: usize = 8;

#[derive(Default)]
struct Keeper {
    messages: Mutex<HashMap<String, VecDeque<(log::Level, String)>>>,
}

impl log::Log for Keeper {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.level() <= log::Level::Warn
    }

    fn log(&self, record: &log::Record) {
        if !self.enabled(record.metadata()) {
            return;
        }
        let mut map = self.messages.lock().unwrap_or_else(|e| e.into_inner());
        // Only instances this host named (`instance_name`) are kept.
        if let Some(queue) = map.get_mut(record.target()) {
            if queue.len() == KEPT {
                queue.pop_front();
            }
            queue.push_back((record.level(), record.args().to_string()));
        }
    }

    fn flush(&self) {}
}

fn keeper() -> &'static Keeper {
    static KEEPER: OnceLock<&'static Keeper> = OnceLock::new();
    KEEPER.get_or_init(|| {
        let keeper: &'static Keeper = Box::leak(Box::default());
        // Another logger installed first (a test harness) wins; messages are then not kept.
        if log::set_logger(keeper).is_ok() {
            log::set_max_level(log::LevelFilter::Warn);
        }
        keeper
    })
}

/// A new instance name whose messages are kept until `forget`.
pub fn instance_name() -> String {
    static NEXT: AtomicU64 = AtomicU64::new(0);
    let name = format!("apogee-{}", NEXT.fetch_add(1, Ordering::Relaxed));
    let mut map = keeper().messages.lock().unwrap_or_else(|e| e.into_inner());
    map.insert(name.clone(), VecDeque::new());
    name
}

/// The last error message of the instance (or its last warning), taken out of the log.
pub fn take_last(name: &str) -> Option<String> {
    let mut map = keeper().messages.lock().unwrap_or_else(|e| e.into_inner());
    let queue = map.get_mut(name)?;
    let last = queue
        .iter()
        .rev()
        .find(|(level, _)| *level == log::Level::Error)
        .or_else(|| queue.back())
        .map(|(_, m)| m.clone());
    queue.clear();
    last
}

/// Stop keeping the messages of an instance that is gone.
pub fn forget(name: &str) {
    let mut map = keeper().messages.lock().unwrap_or_else(|e| e.into_inner());
    map.remove(name);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_last_error_of_an_instance_is_kept_and_others_are_not() {
        let name = instance_name();
        log::warn!(target: name.as_str(), "a warning");
        log::error!(target: name.as_str(), "m0 must exceed m_fuel");
        log::warn!(target: name.as_str(), "a later warning");
        log::error!(target: "someone-else", "not ours");
        assert_eq!(take_last(&name).as_deref(), Some("m0 must exceed m_fuel"));
        // Taken: the next failure does not repeat it.
        assert_eq!(take_last(&name), None);
        log::warn!(target: name.as_str(), "only a warning");
        assert_eq!(take_last(&name).as_deref(), Some("only a warning"));
        forget(&name);
        assert_eq!(take_last(&name), None);
        assert_eq!(take_last("someone-else"), None);
    }
}

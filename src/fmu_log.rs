//! The FMU's log messages, kept for the errors the host reports. The `fmi` crate forwards
//! every fmi2CallbackLogger message to the `log` crate with the instance name as the record's
//! target (fmi-sys's `callback_log`); this logger keeps the last few messages of every
//! instance so that a failed FMI call can say what the FMU said about it. For an instance
//! that asks (`keep_events`), its informational messages (the flight events the FMU logs
//! under `logEvents`) are kept too, all of them, until taken.

use std::collections::{HashMap, VecDeque};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, OnceLock};

/// Messages kept per instance.
const KEPT: usize = 8;

#[derive(Default)]
struct Keeper {
    messages: Mutex<HashMap<String, VecDeque<(log::Level, String)>>>,
    /// The informational messages of the instances that keep them.
    events: Mutex<HashMap<String, Vec<String>>>,
}

impl log::Log for Keeper {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.level() <= log::Level::Info
    }

    fn log(&self, record: &log::Record) {
        if record.level() == log::Level::Info {
            let mut map = self.events.lock().unwrap_or_else(|e| e.into_inner());
            if let Some(kept) = map.get_mut(record.target()) {
                kept.push(record.args().to_string());
            }
            return;
        }
        if record.level() > log::Level::Warn {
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

/// Keep every informational message of the instance `name` (an fmi2OK log call: the
/// events of `logEvents`) until `take_events`.
pub fn keep_events(name: &str) {
    let mut map = keeper().events.lock().unwrap_or_else(|e| e.into_inner());
    map.entry(name.to_string()).or_default();
}

/// The informational messages of the instance since the last call, in order (none unless
/// it keeps them).
pub fn take_events(name: &str) -> Vec<String> {
    let mut map = keeper().events.lock().unwrap_or_else(|e| e.into_inner());
    map.get_mut(name).map(std::mem::take).unwrap_or_default()
}

/// Stop keeping the messages of an instance that is gone.
pub fn forget(name: &str) {
    let mut map = keeper().messages.lock().unwrap_or_else(|e| e.into_inner());
    map.remove(name);
    drop(map);
    let mut map = keeper().events.lock().unwrap_or_else(|e| e.into_inner());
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

    #[test]
    fn informational_messages_are_kept_only_for_an_instance_that_asks() {
        let (quiet, keen) = (instance_name(), instance_name());
        keep_events(&keen);
        // As fmi-sys forwards an fmi2OK message: level Info, the instance as the target.
        for name in [&quiet, &keen] {
            let record = |m| {
                log::logger().log(
                    &log::Record::builder()
                        .args(format_args!("{m}"))
                        .level(log::Level::Info)
                        .target(name)
                        .build(),
                )
            };
            record("apogee h_max = 1 m at t = 2 s");
            record("ground impact at t = 3 s");
        }
        log::warn!(target: keen.as_str(), "a warning");
        assert_eq!(
            take_events(&keen),
            ["apogee h_max = 1 m at t = 2 s", "ground impact at t = 3 s"]
        );
        assert!(take_events(&keen).is_empty(), "taken");
        assert!(take_events(&quiet).is_empty());
        // The warning still goes where a failure looks.
        assert_eq!(take_last(&keen).as_deref(), Some("a warning"));
        assert_eq!(take_last(&quiet), None);
        forget(&keen);
        forget(&quiet);
    }
}

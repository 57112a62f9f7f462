//! Flying a campaign: one FMU instance per worker thread, every sample a fresh flight from
//! fmi2Reset to ground impact.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::channel;
use std::sync::{Arc, Condvar, Mutex};

use crate::flight::{Flyer, TOUCHDOWN};
use crate::fmu::Fmu;
use crate::variables::Value;

use super::outcome::{Flown, Outcome};
use super::samples::Source;

/// A flyer of the campaign's vehicle, `base`, to ground impact, each flight from fmi2Reset
/// (a sample may disperse a fixed parameter: `m0`, `gamma0`, `rail_length`, `V0`).
pub fn flyer(fmu: &Fmu, base: &[(String, Value)]) -> Result<Flyer, String> {
    let needed = [&TOUCHDOWN[..], &["g_load_max", "q_max"]].concat();
    fmu.vrs(&needed)
        .map_err(|e| format!("dispersion needs the FMU output: {e}"))?;
    let mut setup = base.to_vec();
    // The flight goes to the ground, and ends there.
    setup.push(("end_at_apogee".into(), Value::Boolean(false)));
    if fmu.variables().get("after_impact").is_ok() {
        setup.push(("after_impact".into(), Value::item("end")));
    }
    Flyer::resetting(fmu, &setup).map_err(|e| e.to_string())
}

/// Fly one sample, the Real parameters `vrs` set to `values`. A refusal carries the FMU's
/// own message.
pub fn fly(flyer: &mut Flyer, vrs: &[u32], values: &[f64]) -> Result<Outcome, String> {
    let summary = flyer.fly(vrs, values).map_err(|e| e.to_string())?;
    Outcome::of(&summary)
}

/// Samples per job a worker takes at a time.
const CHUNK: usize = 64;
/// How far past the first sample not yet handed on a worker may fly: the reorder buffer
/// never holds more than this many flights, however unevenly the workers go.
const WINDOW: usize = 64 * CHUNK;

/// Fly the samples `range` of `source` on `workers` threads (one instance each) and hand
/// every flight to `sink` in the samples' order, as soon as it and all before it are flown:
/// workers may finish out of order, and a small reorder buffer keyed by the sample's index
/// (at most [`WINDOW`] flights) puts them back in order. `progress` is told of each flight.
///
/// When `stop` is set (Ctrl-C), the workers end after the flight in progress, and the
/// flights handed on are those of an unbroken run of samples from `range.start`: the
/// return value is how many. An error of `sink` stops the campaign too, and is returned.
#[allow(clippy::too_many_arguments)]
pub fn fly_in_order(
    fmu: &Arc<Fmu>,
    base: &[(String, Value)],
    source: &Source,
    range: std::ops::Range<usize>,
    workers: usize,
    stop: &AtomicBool,
    progress: &indicatif::ProgressBar,
    mut sink: impl FnMut(Flown) -> Result<(), String>,
) -> Result<usize, String> {
    let (first, end) = (range.start, range.end.min(source.len()));
    if first >= end {
        return Ok(0);
    }
    let next = AtomicUsize::new(first);
    // The first sample not yet handed to `sink`, for the workers to wait on.
    let handed = (Mutex::new(first), Condvar::new());
    let halt = AtomicBool::new(false);
    let stopped = || stop.load(Ordering::Relaxed) || halt.load(Ordering::Relaxed);
    let (tx, rx) = channel::<(usize, Flown)>();
    std::thread::scope(|s| -> Result<usize, String> {
        let mut handles = Vec::new();
        for _ in 0..workers.max(1).min(end - first) {
            let tx = tx.clone();
            let (next, handed, stopped) = (&next, &handed, &stopped);
            handles.push(s.spawn(move || -> Result<(), String> {
                let mut flyer = flyer(fmu, base)?;
                let vrs = fmu.vrs(source.names()).map_err(|e| e.to_string())?;
                loop {
                    let start = next.fetch_add(CHUNK, Ordering::Relaxed);
                    if start >= end {
                        return Ok(());
                    }
                    // Chunks are taken in order, so the worker with the lowest one never
                    // waits here: the others wait for it.
                    let mut h = handed.0.lock().expect("no panic holds the lock");
                    while start + CHUNK > *h + WINDOW {
                        if stopped() {
                            return Ok(());
                        }
                        h = handed
                            .1
                            .wait_timeout(h, std::time::Duration::from_millis(50))
                            .expect("no panic holds the lock")
                            .0;
                    }
                    drop(h);
                    for i in start..(start + CHUNK).min(end) {
                        if stopped() {
                            return Ok(());
                        }
                        let (sample, values) = source.row(i);
                        let result = fly(&mut flyer, &vrs, &values);
                        let flown = Flown {
                            sample,
                            values,
                            result,
                        };
                        if tx.send((i, flown)).is_err() {
                            return Ok(());
                        }
                    }
                }
            }));
        }
        drop(tx);
        let mut pending = BTreeMap::new();
        let mut at = first;
        let mut failure = None;
        for (i, flown) in rx {
            progress.inc(1);
            if failure.is_some() {
                continue;
            }
            pending.insert(i, flown);
            let before = at;
            while let Some(flown) = pending.remove(&at) {
                if let Err(e) = sink(flown) {
                    failure = Some(e);
                    halt.store(true, Ordering::Relaxed);
                    break;
                }
                at += 1;
            }
            if at != before {
                *handed.0.lock().expect("no panic holds the lock") = at;
                handed.1.notify_all();
            }
        }
        for h in handles {
            h.join().map_err(|_| "a worker panicked".to_string())??;
        }
        match failure {
            Some(e) => Err(e),
            None => Ok(at - first),
        }
    })
}

//! Flying a campaign: the samples in chunks on the worker pool (`pool.rs`), one flyer per
//! worker, every sample a fresh flight from fmi2Reset to ground impact, and the flights
//! handed on in the samples' order.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use crate::flight::{Flyer, TOUCHDOWN};
use crate::fmu::Fmu;
use crate::pool::Workers;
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
    if fmu.has(&["after_impact"]) {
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
/// Chunks given to the workers and not yet handed on, at most: the flights held, in the
/// workers' hands and waiting for an earlier chunk, are never more than this many chunks,
/// however unevenly the workers go.
const WINDOW: usize = 64;

/// A chunk's samples: their index in the source, number and values.
type Chunk = Vec<(u64, Vec<f64>)>;

/// Fly the samples `range` of `source` on `workers` threads (one instance each) and hand
/// every flight to `sink` in the samples' order, as soon as it and all before it are flown:
/// the pool answers chunks in the order they were given, however the workers go. `progress`
/// is told of each flight handed on.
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
    stop: &'static AtomicBool,
    progress: &indicatif::ProgressBar,
    mut sink: impl FnMut(Flown) -> Result<(), String>,
) -> Result<usize, String> {
    let (first, end) = (range.start, range.end.min(source.len()));
    if first >= end {
        return Ok(0);
    }
    // Set when the campaign ends early: the workers' chunks still going end at once.
    let halt = Arc::new(AtomicBool::new(false));
    let make = {
        let (fmu, base, names) = (fmu.clone(), base.to_vec(), source.names().to_vec());
        move || {
            let flyer = flyer(&fmu, &base)?;
            Ok((flyer, fmu.vrs(&names).map_err(|e| e.to_string())?))
        }
    };
    let work = {
        let halt = halt.clone();
        move |(flyer, vrs): &mut (Flyer, Vec<u32>), chunk: Chunk| {
            let mut flown = Vec::with_capacity(chunk.len());
            for (sample, values) in chunk {
                if stop.load(Ordering::Relaxed) || halt.load(Ordering::Relaxed) {
                    break;
                }
                let result = fly(flyer, vrs, &values);
                flown.push(Flown {
                    sample,
                    values,
                    result,
                });
            }
            flown
        }
    };
    let chunks = (end - first).div_ceil(CHUNK);
    let mut pool = Workers::start(workers.max(1).min(chunks), make, work)?;
    let ended_early = |e: String| {
        halt.store(true, Ordering::Relaxed);
        Err(e)
    };
    // Give the next chunk from the sample `given` on (the first not yet given).
    let give = |pool: &mut Workers<Chunk, Vec<Flown>>, given: &mut usize| {
        let to = (*given + CHUNK).min(end);
        pool.give((*given..to).map(|i| source.row(i)).collect());
        *given = to;
    };
    let mut given = first;
    while pool.owed() < WINDOW && given < end {
        give(&mut pool, &mut given);
    }
    let mut handed = 0;
    while let Some(answer) = pool.take() {
        let flown = match answer {
            Ok(flown) => flown,
            Err(e) => return ended_early(e),
        };
        // The chunk's samples, unless a stop cut it short.
        let whole = flown.len() == CHUNK.min(end - first - handed);
        for f in flown {
            if let Err(e) = sink(f) {
                return ended_early(e);
            }
            handed += 1;
            progress.inc(1);
        }
        if !whole {
            break; // stopped: the later chunks' flights would leave a gap
        }
        if given < end {
            give(&mut pool, &mut given);
        }
    }
    Ok(handed)
}

//! Flying a campaign: one FMU instance per worker thread, every sample a fresh flight from
//! fmi2Reset to ground impact.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::channel;
use std::sync::{Arc, Condvar, Mutex};

use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::Fmi2Error;

use crate::fmu::{self, Fmu};
use crate::variables::Value;

use super::outcome::{Flown, Outcome};
use super::samples::Source;

/// The outputs read after the impact (t_impact is the flight's end).
const OUTPUTS: [&str; 10] = [
    "h_max",
    "t_apogee",
    "r",
    "g_load_max",
    "q_max",
    "v_impact",
    "east",
    "north",
    "apogee_east",
    "apogee_north",
];
/// The longest flight a campaign asks for, s: the FMU ends it at ground impact long before.
const FLIGHT_LIMIT_S: f64 = 1.0e5;

/// One worker's instance: every sample is a fresh flight from fmi2Reset.
pub struct ImpactFlyer<'a> {
    fmu: &'a Fmu,
    /// The instance's name, under which `fmu_log` keeps what the FMU says.
    id: String,
    instance: InstanceCS,
    base: Vec<(String, Value)>,
    names: Vec<String>,
    vrs: Vec<u32>,
    /// [`OUTPUTS`].
    outputs: [u32; OUTPUTS.len()],
}

impl<'a> ImpactFlyer<'a> {
    /// An instance that flies `base` with the Real parameters `names` set per sample.
    pub fn new(fmu: &'a Fmu, base: &[(String, Value)], names: &[String]) -> Result<Self, String> {
        let (id, instance) = fmu.instance().map_err(|e| e.to_string())?;
        let mut base = base.to_vec();
        // The flight goes to the ground, and ends there.
        base.push(("end_at_apogee".into(), Value::Boolean(false)));
        if fmu.variables().get("after_impact").is_ok() {
            base.push(("after_impact".into(), Value::item("end")));
        }
        let outputs = fmu
            .vrs(&OUTPUTS)
            .map_err(|e| format!("dispersion needs the FMU output: {e}"))?
            .try_into()
            .expect("the names of OUTPUTS");
        Ok(Self {
            fmu,
            id,
            instance,
            base,
            names: names.to_vec(),
            vrs: fmu.vrs(names).map_err(|e| e.to_string())?,
            outputs,
        })
    }

    /// Reset and set up a flight of `values`, and initialize.
    fn start(&mut self, values: &[f64]) -> fmu::Result<()> {
        let (id, inst) = (self.id.as_str(), &mut self.instance);
        fmu::call(id, || "fmi2Reset".into(), Common::reset(inst))?;
        for (name, value) in &self.base {
            fmu::set(self.fmu, inst, id, name, value)?;
        }
        for ((vr, x), name) in self.vrs.iter().zip(values).zip(&self.names) {
            let what = || format!("setting {name} = {x}");
            fmu::call(id, what, inst.set_real(&[*vr], &[*x]))?;
        }
        fmu::initialize(inst, id)
    }

    /// Fly until the FMU ends the flight at ground impact: its time.
    fn fly_to_the_end(&mut self) -> fmu::Result<f64> {
        let (id, inst) = (self.id.as_str(), &mut self.instance);
        match inst.do_step(0.0, FLIGHT_LIMIT_S, true) {
            Err(Fmi2Error::Discard) => fmu::call(
                id,
                || "fmi2GetRealStatus".into(),
                inst.last_successful_time(),
            ),
            Ok(_) => Err(fmu::Error::Value(format!(
                "no ground impact within {FLIGHT_LIMIT_S} s of flight"
            ))),
            Err(error) => fmu::call(id, || "fmi2DoStep".into(), Err(error)),
        }
    }

    /// Fly one sample to ground impact. A refusal carries the FMU's own message.
    pub fn fly(&mut self, values: &[f64]) -> Result<Outcome, String> {
        self.try_fly(values).map_err(|e| e.to_string())
    }

    fn try_fly(&mut self, values: &[f64]) -> fmu::Result<Outcome> {
        self.start(values)?;
        let t_impact = self.fly_to_the_end()?;
        let mut out = [0.0; OUTPUTS.len()];
        let (id, inst) = (self.id.as_str(), &mut self.instance);
        fmu::call(
            id,
            || "fmi2GetReal".into(),
            inst.get_real(&self.outputs, &mut out),
        )?;
        Ok(Outcome {
            h_max: out[0],
            t_apogee: out[1],
            r_impact: out[2],
            t_impact,
            g_load_max: out[3],
            q_max: out[4],
            v_impact: out[5],
            east: out[6],
            north: out[7],
            apogee_east: out[8],
            apogee_north: out[9],
        })
    }
}

impl Drop for ImpactFlyer<'_> {
    fn drop(&mut self) {
        crate::fmu_log::forget(&self.id);
    }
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
                let mut flyer = ImpactFlyer::new(fmu, base, source.names())?;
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
                        let result = flyer.fly(&values);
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

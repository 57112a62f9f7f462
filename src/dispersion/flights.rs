//! Flying a campaign: one FMU instance per worker thread, every sample a fresh flight from
//! fmi2Reset to ground impact.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::channel;
use std::sync::Arc;

use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::Fmi2Error;

use crate::fmu::{self, Fmu};
use crate::variables::Value;

use super::samples::Samples;

/// What one flight to ground impact gives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    pub h_max: f64,
    pub t_apogee: f64,
    /// Downrange distance at ground impact, m.
    pub r_impact: f64,
    pub t_impact: f64,
    pub g_load_max: f64,
    pub q_max: f64,
}

/// The outputs read after the impact, in `Outcome`'s order (t_impact is the flight's end).
const OUTPUTS: [&str; 5] = ["h_max", "t_apogee", "r", "g_load_max", "q_max"];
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
    outputs: [u32; 5],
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
        Ok(Self {
            fmu,
            id,
            instance,
            base,
            names: names.to_vec(),
            vrs: fmu.vrs(names).map_err(|e| e.to_string())?,
            outputs: fmu
                .vrs(&OUTPUTS)
                .map_err(|e| e.to_string())?
                .try_into()
                .expect("5 names"),
        })
    }

    /// Fly one sample to ground impact. A refusal carries the FMU's own message.
    pub fn fly(&mut self, values: &[f64]) -> Result<Outcome, String> {
        self.try_fly(values).map_err(|e| e.to_string())
    }

    fn try_fly(&mut self, values: &[f64]) -> fmu::Result<Outcome> {
        let (id, inst) = (self.id.as_str(), &mut self.instance);
        fmu::call(id, || "fmi2Reset".into(), Common::reset(inst))?;
        for (name, value) in &self.base {
            fmu::set(self.fmu, inst, id, name, value)?;
        }
        for ((vr, x), name) in self.vrs.iter().zip(values).zip(&self.names) {
            let what = || format!("setting {name} = {x}");
            fmu::call(id, what, inst.set_real(&[*vr], &[*x]))?;
        }
        fmu::initialize(inst, id)?;
        let t_impact = match inst.do_step(0.0, FLIGHT_LIMIT_S, true) {
            Err(Fmi2Error::Discard) => fmu::call(
                id,
                || "fmi2GetRealStatus".into(),
                inst.last_successful_time(),
            )?,
            Ok(_) => {
                return Err(fmu::Error::Value(format!(
                    "no ground impact within {FLIGHT_LIMIT_S} s of flight"
                )))
            }
            Err(error) => fmu::call(id, || "fmi2DoStep".into(), Err(error))?,
        };
        let mut out = [0.0; 5];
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
        })
    }
}

impl Drop for ImpactFlyer<'_> {
    fn drop(&mut self) {
        crate::fmu_log::forget(&self.id);
    }
}

/// One flown sample.
#[derive(Clone, Debug, PartialEq)]
pub struct Flown {
    pub sample: u64,
    pub values: Vec<f64>,
    pub result: Result<Outcome, String>,
}

/// Samples per job a worker takes at a time.
const CHUNK: usize = 64;

/// Fly every sample on `workers` threads (one instance each); the results in the samples'
/// order. `progress` is told of each finished flight.
pub fn fly_all(
    fmu: &Arc<Fmu>,
    base: &[(String, Value)],
    samples: &Samples,
    workers: usize,
    progress: &indicatif::ProgressBar,
) -> Result<Vec<Flown>, String> {
    let n = samples.rows.len();
    let next = AtomicUsize::new(0);
    let (tx, rx) = channel::<(usize, Result<Outcome, String>)>();
    let mut results: Vec<Option<Result<Outcome, String>>> = vec![None; n];
    std::thread::scope(|s| -> Result<(), String> {
        let mut handles = Vec::new();
        for _ in 0..workers.max(1).min(n.max(1)) {
            let tx = tx.clone();
            let next = &next;
            handles.push(s.spawn(move || -> Result<(), String> {
                let mut flyer = ImpactFlyer::new(fmu, base, &samples.names)?;
                loop {
                    let start = next.fetch_add(CHUNK, Ordering::Relaxed);
                    if start >= n {
                        return Ok(());
                    }
                    for i in start..(start + CHUNK).min(n) {
                        let r = flyer.fly(&samples.rows[i].1);
                        if tx.send((i, r)).is_err() {
                            return Ok(());
                        }
                    }
                }
            }));
        }
        drop(tx);
        for (i, r) in rx {
            results[i] = Some(r);
            progress.inc(1);
        }
        for h in handles {
            h.join().map_err(|_| "a worker panicked".to_string())??;
        }
        Ok(())
    })?;
    Ok(samples
        .rows
        .iter()
        .zip(results)
        .map(|((sample, values), r)| Flown {
            sample: *sample,
            values: values.clone(),
            result: r.unwrap_or_else(|| Err("not flown".into())),
        })
        .collect())
}

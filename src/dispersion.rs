//! Dispersion campaigns: the vehicle flown many times with some Real parameters drawn from
//! their uncertainties (a normal one-sigma or a uniform range) or given row by row in a
//! CSV, each flight to ground impact, on every core.
//!
//! - Sampling is deterministic per sample: sample k's values come from a generator seeded
//!   by (seed, k) alone, so a campaign gives the same rows whatever the number of workers.
//! - Every flight starts from fmi2Reset: the base set-up, the sample's values, then
//!   initialization. That is what a fixed parameter (`m0`, `gamma0`, `rail_length`, `V0`)
//!   needs, and it costs a few microseconds against the tens of a flight.
//! - A sample the FMU refuses (a dispersed `m_fuel` at or above `m0`, a value out of its
//!   range) is recorded with the reason and the campaign goes on.

use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::channel;
use std::sync::Arc;

use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::Fmi2Error;

use crate::fmu::{self, Fmu};
use crate::stats::{summarize, Summary};
use crate::variables::{Kind, Value};

/// How a parameter is dispersed around its nominal value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Spread {
    /// Normal, with this standard deviation (in the parameter's unit).
    Normal(f64),
    /// Uniform on [lo, hi].
    Uniform(f64, f64),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Dispersed {
    pub name: String,
    pub spread: Spread,
}

/// `NAME=VALUE`: a normal one-sigma.
pub fn parse_sigma(arg: &str) -> Result<Dispersed, String> {
    let (name, value) = arg
        .split_once('=')
        .ok_or_else(|| format!("--sigma {arg}: expected NAME=VALUE"))?;
    let sigma: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("--sigma {arg}: {value:?} is not a number"))?;
    if !(sigma.is_finite() && sigma >= 0.0) {
        return Err(format!("--sigma {arg}: a standard deviation must be >= 0"));
    }
    Ok(Dispersed {
        name: name.trim().to_string(),
        spread: Spread::Normal(sigma),
    })
}

/// `NAME=LO,HI`: uniform on [LO, HI].
pub fn parse_uniform(arg: &str) -> Result<Dispersed, String> {
    let bad = || format!("--uniform {arg}: expected NAME=LO,HI with LO <= HI");
    let (name, range) = arg.split_once('=').ok_or_else(bad)?;
    let (lo, hi) = range.split_once(',').ok_or_else(bad)?;
    let (lo, hi): (f64, f64) = (
        lo.trim().parse().map_err(|_| bad())?,
        hi.trim().parse().map_err(|_| bad())?,
    );
    if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
        return Err(bad());
    }
    Ok(Dispersed {
        name: name.trim().to_string(),
        spread: Spread::Uniform(lo, hi),
    })
}

/// The samples to fly: the varied Real parameters and, per sample, its number and values.
#[derive(Clone, Debug, PartialEq)]
pub struct Samples {
    pub names: Vec<String>,
    pub rows: Vec<(u64, Vec<f64>)>,
}

/// SplitMix64: the generator of one sample's stream (seeded by the campaign's seed and the
/// sample's number, so no sample depends on another).
struct SplitMix(u64);

impl SplitMix {
    fn new(seed: u64, sample: u64) -> Self {
        let mut g = Self(seed ^ 0x6a09_e667_f3bc_c908);
        let s = g.next_u64() ^ sample.wrapping_mul(0x9e37_79b9_7f4a_7c15);
        Self(s)
    }

    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in (0, 1): never 0, so that ln(u) is finite.
    fn unit(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// Standard normal (Box-Muller, one of the pair).
    fn normal(&mut self) -> f64 {
        let (u, v) = (self.unit(), self.unit());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
}

/// `n` samples, numbered 1..=n, of the dispersed parameters around `nominal` (one value per
/// dispersed parameter, in order).
pub fn draw(dispersed: &[Dispersed], nominal: &[f64], n: usize, seed: u64) -> Samples {
    let rows = (1..=n as u64)
        .map(|k| {
            let mut g = SplitMix::new(seed, k);
            let values = dispersed
                .iter()
                .zip(nominal)
                .map(|(d, &x0)| match d.spread {
                    Spread::Normal(sigma) => x0 + sigma * g.normal(),
                    Spread::Uniform(lo, hi) => lo + (hi - lo) * g.unit(),
                })
                .collect();
            (k, values)
        })
        .collect();
    Samples {
        names: dispersed.iter().map(|d| d.name.clone()).collect(),
        rows,
    }
}

/// The columns a campaign's CSV holds besides `sample` and the parameters: re-flying a
/// campaign's own CSV ignores them.
pub const RESULT_COLUMNS: [&str; 7] = [
    "h_max",
    "t_apogee",
    "r_impact",
    "t_impact",
    "g_load_max",
    "q_max",
    "error",
];

/// Samples given in a CSV: a header naming Real FMU parameters (and optionally `sample`, the
/// sample's number; rows are numbered 1.. otherwise), one sample per line. The result
/// columns of a campaign's own CSV are ignored, so a campaign can be flown again.
pub fn from_csv(text: &str, fmu: &Fmu) -> Result<Samples, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (_, header) = lines
        .next()
        .ok_or("the CSV is empty: it needs a header line")?;
    let columns: Vec<&str> = header.split(',').map(str::trim).collect();
    let mut names = Vec::new();
    let mut used = Vec::new(); // (column, is the sample number)
    for (c, name) in columns.iter().enumerate() {
        if *name == "sample" {
            used.push((c, true));
        } else if RESULT_COLUMNS.contains(name) {
            continue;
        } else {
            real_parameter(fmu, name)?;
            names.push(name.to_string());
            used.push((c, false));
        }
    }
    let mut rows = Vec::new();
    for (i, line) in lines {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != columns.len() {
            return Err(format!(
                "line {}: {} fields, the header has {}",
                i + 1,
                fields.len(),
                columns.len()
            ));
        }
        let mut id = rows.len() as u64 + 1;
        let mut values = Vec::with_capacity(names.len());
        for &(c, is_id) in &used {
            let field = fields[c];
            if is_id {
                id = field
                    .parse()
                    .map_err(|_| format!("line {}: sample {field:?} is not a number", i + 1))?;
            } else {
                values.push(field.parse::<f64>().map_err(|_| {
                    format!("line {}: {} = {field:?} is not a number", i + 1, columns[c])
                })?);
            }
        }
        rows.push((id, values));
    }
    Ok(Samples { names, rows })
}

/// A Real parameter of the FMU, or an error that says what the name is instead.
fn real_parameter(fmu: &Fmu, name: &str) -> Result<(), String> {
    let v = fmu.variables().get(name)?;
    if v.kind != Kind::Real {
        return Err(format!(
            "{name} is not a Real parameter: only Real parameters are dispersed"
        ));
    }
    Ok(())
}

/// The nominal value of each dispersed parameter: the base set-up's, else the FMU's start.
pub fn nominal(fmu: &Fmu, base: &[(String, Value)], names: &[String]) -> Result<Vec<f64>, String> {
    names
        .iter()
        .map(|name| {
            real_parameter(fmu, name)?;
            match base.iter().rev().find(|(n, _)| n == name) {
                Some((_, Value::Real(x))) => Ok(*x),
                Some((_, other)) => Err(format!("{name} = {other} is not a Real value")),
                None => fmu.variables().start_real(name),
            }
        })
        .collect()
}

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
        fmu::call(
            id,
            || "fmi2SetupExperiment".into(),
            inst.setup_experiment(None, 0.0, None),
        )?;
        fmu::call(
            id,
            || "fmi2EnterInitializationMode".into(),
            Common::enter_initialization_mode(inst),
        )?;
        fmu::call(
            id,
            || "fmi2ExitInitializationMode".into(),
            Common::exit_initialization_mode(inst),
        )?;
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

/// The campaign's CSV: `sample`, the parameters by name, then [`RESULT_COLUMNS`]; a failed
/// sample has empty results and the FMU's reason in `error`. Numbers are written in Rust's
/// shortest form that reads back to the same f64.
pub fn csv(names: &[String], flown: &[Flown]) -> String {
    let mut out = String::from("sample");
    for n in names.iter().map(String::as_str).chain(RESULT_COLUMNS) {
        out.push(',');
        out.push_str(n);
    }
    out.push('\n');
    for f in flown {
        out.push_str(&f.sample.to_string());
        for v in &f.values {
            out.push(',');
            out.push_str(&v.to_string());
        }
        match &f.result {
            Ok(o) => {
                for v in [
                    o.h_max,
                    o.t_apogee,
                    o.r_impact,
                    o.t_impact,
                    o.g_load_max,
                    o.q_max,
                ] {
                    out.push(',');
                    out.push_str(&v.to_string());
                }
                out.push(',');
            }
            Err(e) => {
                out.push_str(",,,,,,,");
                out.push_str(&crate::output::csv_field(&e.replace('\n', " ")));
            }
        }
        out.push('\n');
    }
    out
}

/// The campaign's statistics.
pub struct Report {
    pub samples: usize,
    pub failed: usize,
    pub h_max: Option<Summary>,
    pub r_impact: Option<Summary>,
}

pub fn report(flown: &[Flown]) -> Report {
    let ok: Vec<&Outcome> = flown
        .iter()
        .filter_map(|f| f.result.as_ref().ok())
        .collect();
    Report {
        samples: flown.len(),
        failed: flown.len() - ok.len(),
        h_max: summarize(ok.iter().map(|o| o.h_max)),
        r_impact: summarize(ok.iter().map(|o| o.r_impact)),
    }
}

/// The JSON of a campaign: `samples`, `seed`, `wall_s`, `flights_per_s`, `failed`, the
/// statistics of `h_max` and `r_impact`, the nominal flight, and the first failures'
/// reasons.
pub fn json(
    r: &Report,
    seed: Option<u64>,
    wall_s: f64,
    nominal: &Outcome,
    dispersed: &[Dispersed],
    flown: &[Flown],
) -> serde_json::Value {
    let summary = |s: &Option<Summary>| s.map_or(serde_json::Value::Null, |s| s.json());
    let failures: Vec<serde_json::Value> = flown
        .iter()
        .filter_map(|f| f.result.as_ref().err().map(|e| (f.sample, e)))
        .take(20)
        .map(|(k, e)| serde_json::json!({"sample": k, "error": e}))
        .collect();
    let parameters: Vec<serde_json::Value> = dispersed
        .iter()
        .map(|d| match d.spread {
            Spread::Normal(sigma) => serde_json::json!({"name": d.name, "sigma": sigma}),
            Spread::Uniform(lo, hi) => serde_json::json!({"name": d.name, "uniform": [lo, hi]}),
        })
        .collect();
    serde_json::json!({
        "samples": r.samples,
        "seed": seed,
        "wall_s": wall_s,
        "flights_per_s": r.samples as f64 / wall_s,
        "failed": r.failed,
        "h_max": summary(&r.h_max),
        "r_impact": summary(&r.r_impact),
        "nominal": {
            "h_max": nominal.h_max, "r_impact": nominal.r_impact, "t_impact": nominal.t_impact,
            "g_load_max": nominal.g_load_max, "q_max": nominal.q_max,
        },
        "parameters": parameters,
        "failures": failures,
    })
}

/// The apogee histogram and the impact points (downrange against apogee), the nominal
/// flight marked, as SVG in `dir`.
pub fn plots(dir: &Path, flown: &[Flown], nominal: &Outcome) -> Result<(), String> {
    let ok: Vec<&Outcome> = flown
        .iter()
        .filter_map(|f| f.result.as_ref().ok())
        .collect();
    let apogees: Vec<f64> = ok.iter().map(|o| o.h_max).collect();
    crate::plot::histogram(
        &dir.join("apogee_histogram.svg"),
        &format!("apogee, {} flights", ok.len()),
        "apogee h_max, m",
        &apogees,
        nominal.h_max,
    )?;
    let points: Vec<(f64, f64)> = ok.iter().map(|o| (o.r_impact, o.h_max)).collect();
    crate::plot::scatter(
        &dir.join("impact_points.svg"),
        &format!("impact points, {} flights", ok.len()),
        ("downrange at impact r_impact, m", "apogee h_max, m"),
        &points,
        (nominal.r_impact, nominal.h_max),
    )
}

/// What a campaign flies: the base set-up (vehicle file, `--set`), and either draws of the
/// dispersed parameters or the rows of a CSV.
pub struct Plan {
    pub base: Vec<(String, Value)>,
    /// `NAME=VALUE` one-sigmas and `NAME=LO,HI` ranges, as given on the command line.
    pub sigma: Vec<String>,
    pub uniform: Vec<String>,
    pub samples: usize,
    pub seed: u64,
    pub from_csv: Option<std::path::PathBuf>,
}

/// Where a campaign writes.
pub struct Files {
    pub csv: std::path::PathBuf,
    pub json: std::path::PathBuf,
    pub plots: std::path::PathBuf,
}

/// Run a campaign: check the plan, fly the nominal flight and every sample, write the CSV,
/// the JSON and the plots; the summary for standard output.
pub fn campaign(
    fmu: &Arc<Fmu>,
    plan: &Plan,
    workers: usize,
    quiet: bool,
    files: &Files,
) -> Result<String, String> {
    let mut dispersed = Vec::new();
    for arg in &plan.sigma {
        dispersed.push(parse_sigma(arg)?);
    }
    for arg in &plan.uniform {
        dispersed.push(parse_uniform(arg)?);
    }
    let (samples, seed) = match &plan.from_csv {
        Some(path) => {
            let text =
                std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
            let samples = from_csv(&text, fmu).map_err(|e| format!("{}: {e}", path.display()))?;
            (samples, None)
        }
        None => {
            if dispersed.is_empty() {
                return Err(
                    "nothing is dispersed: give --sigma NAME=VALUE or --uniform \
                            NAME=LO,HI (or --from-csv FILE)"
                        .into(),
                );
            }
            if plan.samples == 0 {
                return Err("--samples must be at least 1".into());
            }
            let names: Vec<String> = dispersed.iter().map(|d| d.name.clone()).collect();
            let x0 = nominal(fmu, &plan.base, &names)?;
            (
                draw(&dispersed, &x0, plan.samples, plan.seed),
                Some(plan.seed),
            )
        }
    };
    let nominal_flight = ImpactFlyer::new(fmu, &plan.base, &[])?
        .fly(&[])
        .map_err(|e| format!("the nominal vehicle does not fly: {e}"))?;
    let bar = progress(samples.rows.len() as u64, quiet);
    let started = std::time::Instant::now();
    let flown = fly_all(fmu, &plan.base, &samples, workers, &bar)?;
    let wall_s = started.elapsed().as_secs_f64();
    bar.finish_and_clear();
    let r = report(&flown);
    for dir in [
        files.csv.parent(),
        files.json.parent(),
        Some(files.plots.as_path()),
    ]
    .into_iter()
    .flatten()
    .filter(|d| !d.as_os_str().is_empty())
    {
        crate::output::create_dir(dir)?;
    }
    crate::output::write(&files.csv, &csv(&samples.names, &flown))?;
    let json = json(&r, seed, wall_s, &nominal_flight, &dispersed, &flown);
    crate::output::write_json(&files.json, &json)?;
    plots(&files.plots, &flown, &nominal_flight)?;
    Ok(summary_text(&r, wall_s, workers, &nominal_flight, files))
}

fn progress(total: u64, quiet: bool) -> indicatif::ProgressBar {
    if quiet {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(total);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{spinner} [{bar:40}] {human_pos}/{human_len} flights, {rate} flights/s, {elapsed} (eta {eta})",
        )
        .expect("template")
        .with_key(
            "rate",
            |state: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
                let _ = write!(w, "{:.0}", state.per_sec());
            },
        )
        .progress_chars("=> "),
    );
    bar
}

fn summary_text(
    r: &Report,
    wall_s: f64,
    workers: usize,
    nominal: &Outcome,
    files: &Files,
) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{} flights ({} failed) in {wall_s:.2} s on {workers} workers: {:.0} flights/s",
        r.samples,
        r.failed,
        r.samples as f64 / wall_s
    );
    let _ = writeln!(
        s,
        "nominal: apogee {:.3} m, impact at {:.3} m downrange",
        nominal.h_max, nominal.r_impact
    );
    for (what, stats) in [
        ("apogee h_max, m", &r.h_max),
        ("impact r_impact, m", &r.r_impact),
    ] {
        if let Some(x) = stats {
            let _ = writeln!(
                s,
                "{what:<20} mean {:.3}  std {:.3}  p01 {:.3}  p50 {:.3}  p99 {:.3}  [{:.3}, {:.3}]",
                x.mean, x.std, x.p01, x.p50, x.p99, x.min, x.max
            );
        }
    }
    let _ = writeln!(
        s,
        "wrote {}, {} and the plots in {}",
        files.csv.display(),
        files.json.display(),
        files.plots.display()
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_depend_on_the_seed_and_the_sample_only() {
        let d = [
            parse_sigma("CD=0.012").unwrap(),
            parse_uniform("Isp=190,200").unwrap(),
        ];
        let a = draw(&d, &[0.24, 196.5], 1000, 7);
        let b = draw(&d, &[0.24, 196.5], 10, 7);
        assert_eq!(a.rows[..10], b.rows[..]);
        assert_ne!(draw(&d, &[0.24, 196.5], 10, 8).rows, b.rows);
        assert_eq!(a.names, ["CD", "Isp"]);
    }

    #[test]
    fn normal_and_uniform_draws_have_their_moments() {
        let d = [
            parse_sigma("CD=0.5").unwrap(),
            parse_uniform("Isp=10,20").unwrap(),
        ];
        let s = draw(&d, &[3.0, 0.0], 200_000, 1);
        let col = |j: usize| s.rows.iter().map(move |r| r.1[j]);
        let normal = summarize(col(0)).unwrap();
        assert!((normal.mean - 3.0).abs() < 0.01, "{normal:?}");
        assert!((normal.std - 0.5).abs() < 0.01, "{normal:?}");
        // 1.96 sigma holds 95 % of a normal.
        assert!(
            (normal.p95 - (3.0 + 1.6449 * 0.5)).abs() < 0.01,
            "{normal:?}"
        );
        let uniform = summarize(col(1)).unwrap();
        assert!(uniform.min >= 10.0 && uniform.max <= 20.0);
        assert!((uniform.mean - 15.0).abs() < 0.05);
        assert!((uniform.std - 10.0 / 12f64.sqrt()).abs() < 0.02);
    }

    #[test]
    fn bad_spreads_are_refused_with_the_rule() {
        assert!(parse_sigma("CD").unwrap_err().contains("NAME=VALUE"));
        assert!(parse_sigma("CD=x").unwrap_err().contains("not a number"));
        assert!(parse_sigma("CD=-1").unwrap_err().contains(">= 0"));
        assert!(parse_uniform("CD=2,1").unwrap_err().contains("LO <= HI"));
    }

    #[test]
    fn the_csv_lists_failures_with_their_reason() {
        let flown = [
            Flown {
                sample: 1,
                values: vec![0.25],
                result: Ok(Outcome {
                    h_max: 1.0,
                    t_apogee: 2.0,
                    r_impact: 3.0,
                    t_impact: 4.0,
                    g_load_max: 5.0,
                    q_max: 6.0,
                }),
            },
            Flown {
                sample: 2,
                values: vec![0.1],
                result: Err("m_fuel = 40 kg must be less than m0, really".into()),
            },
        ];
        let text = csv(&["CD".to_string()], &flown);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(
            lines[0],
            "sample,CD,h_max,t_apogee,r_impact,t_impact,g_load_max,q_max,error"
        );
        assert_eq!(lines[1], "1,0.25,1,2,3,4,5,6,");
        assert_eq!(
            lines[2],
            "2,0.1,,,,,,,\"m_fuel = 40 kg must be less than m0, really\""
        );
        let r = report(&flown);
        assert_eq!((r.samples, r.failed), (2, 1));
    }
}

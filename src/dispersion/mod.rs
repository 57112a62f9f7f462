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

//!
//! - `samples`: the dispersed parameters and the draws, or the rows of a CSV;
//! - `flights`: the flights, on every core;
//! - `results`: the CSV, the statistics, the JSON, the plots.

mod flights;
mod results;
mod samples;

use std::sync::Arc;

use crate::fmu::Fmu;
use crate::variables::Value;

pub use flights::{fly_all, Flown, ImpactFlyer, Outcome};
pub use results::{csv, json, plots, report, Report, RESULT_COLUMNS};
pub use samples::{
    draw, from_csv, nominal, parse_sigma, parse_uniform, Dispersed, Samples, Spread,
};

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
            unused_by_the_vehicle(&plan.base, &names)?;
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

/// A dispersed parameter that the vehicle does not use would change nothing, silently: the
/// constant `CD` of a vehicle that flies a CD(Mach) table.
fn unused_by_the_vehicle(base: &[(String, Value)], names: &[String]) -> Result<(), String> {
    let table = base
        .iter()
        .rev()
        .find(|(n, _)| n == "drag_model")
        .is_some_and(|(_, v)| *v == Value::item("mach_table"));
    if table && names.iter().any(|n| n == "CD") {
        return Err(
            "CD is not used by this vehicle: it flies drag_model = mach_table; \
                    disperse the table's points cd_table_cd[k] instead"
                .into(),
        );
    }
    Ok(())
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

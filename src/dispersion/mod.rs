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
//! - Rows go to the CSV as they are flown, in the samples' order, and memory stays flat
//!   (seven f64 a sample for the statistics, not the rows): Ctrl-C leaves the header and
//!   complete rows, and `--resume` flies only the samples missing, to the same rows as a
//!   campaign flown at once.
//! - Every sample gives its landing point and its apogee's point east and north of the pad
//!   (the FMU outputs east, north, apogee_east, apogee_north), and the campaign
//!   their zones: mean point, 1/2/3 sigma ellipses, R50/R90/R95.

//!
//! - `outcome`: what a flown sample gives, and the CSV's columns of it;
//! - `samples`: the dispersed parameters and the draws, or the rows of a CSV;
//! - `flights`: the flights, on every core;
//! - `landing`: the zone of a cloud of (east, north) points;
//! - `maps`: the landing zone as KML and GeoJSON, for a site with coordinates;
//! - `results`: the CSV's rows, the statistics, the JSON, the plots;
//! - `stream`: the CSV written as it is flown, and read back to resume.

mod flights;
pub mod landing;
pub mod maps;
mod outcome;
mod results;
mod samples;
mod stream;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use crate::fmu::Fmu;
use crate::variables::Value;

pub use flights::fly_in_order;
pub use outcome::{Flown, Outcome, RESULT_COLUMNS};
pub use results::{csv, csv_header, csv_row, json, plots, report, Report, Run, Tally};
pub use samples::{
    draw, from_csv, nominal, parse_sigma, parse_uniform, Dispersed, Draws, Samples, Source, Spread,
};
pub use stream::resume_command;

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
    /// Go on with the campaign whose (interrupted) CSV is at `Files::csv`: check it is this
    /// campaign's, keep its complete rows and fly only the samples missing.
    pub resume: bool,
    /// The pad on the Earth (the vehicle file's `[site]`): the maps of the landing zone.
    pub site: Option<crate::vehicle::GeoSite>,
}

/// Where a campaign writes; None writes nothing of that kind (`--no-out`).
pub struct Files {
    pub csv: Option<PathBuf>,
    pub json: Option<PathBuf>,
    /// The folder of the plots and, with a site, the maps.
    pub plots: Option<PathBuf>,
}

impl Files {
    /// The files of a campaign writing to the folder `dir`: the CSV and the JSON there unless
    /// given elsewhere, the plots and maps; with no folder (`--no-out`) only a JSON given.
    pub fn new(dir: Option<&Path>, csv: Option<PathBuf>, json: Option<PathBuf>) -> Self {
        match dir {
            None => Self {
                csv: None,
                json,
                plots: None,
            },
            Some(dir) => Self {
                csv: Some(csv.unwrap_or_else(|| dir.join("dispersion.csv"))),
                json: Some(json.unwrap_or_else(|| dir.join("dispersion.json"))),
                plots: Some(dir.to_path_buf()),
            },
        }
    }
}

/// How a campaign ended.
pub enum Ended {
    /// Every sample flown: the summary for standard output.
    Done(String),
    /// Stopped (Ctrl-C) with the first `written` of `total` samples in the CSV (None with
    /// `--no-out`), which holds the header and complete rows only.
    Interrupted {
        written: usize,
        total: usize,
        csv: Option<PathBuf>,
    },
}

/// Set by Ctrl-C (SIGINT; SIGTERM too): a campaign then stops after the flights in progress.
pub static STOP: AtomicBool = AtomicBool::new(false);

/// Make Ctrl-C stop a campaign cleanly (it sets [`STOP`]); a second Ctrl-C exits at once,
/// which may leave a piece of a row at the CSV's end (`--resume` drops it).
pub fn stop_on_ctrl_c() -> Result<(), String> {
    ctrlc::set_handler(|| {
        if STOP.swap(true, Ordering::SeqCst) {
            eprintln!("\ninterrupted again: exiting at once");
            std::process::exit(130);
        }
        eprintln!(
            "\ninterrupted: stopping after the flights in progress (Ctrl-C again to exit at once)"
        );
    })
    .map_err(|e| format!("cannot handle Ctrl-C: {e}"))
}

/// Run a campaign: check the plan, fly the nominal flight and every sample (or, resuming,
/// the samples the CSV lacks), write the CSV as the samples are flown, then the JSON and
/// the plots. `stop` ends it early ([`Ended::Interrupted`]), with no JSON or plots.
pub fn campaign(
    fmu: &Arc<Fmu>,
    plan: &Plan,
    workers: usize,
    quiet: bool,
    files: &Files,
    stop: &'static AtomicBool,
) -> Result<Ended, String> {
    let mut dispersed = Vec::new();
    for arg in &plan.sigma {
        dispersed.push(parse_sigma(arg)?);
    }
    for arg in &plan.uniform {
        dispersed.push(parse_uniform(arg)?);
    }
    let (source, seed) = match &plan.from_csv {
        Some(path) => {
            let text =
                std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
            let samples = from_csv(&text, fmu).map_err(|e| format!("{}: {e}", path.display()))?;
            (Source::Given(samples), None)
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
            let draws = Draws::new(&dispersed, &x0, plan.seed);
            let n = plan.samples;
            (Source::Drawn { names, draws, n }, Some(plan.seed))
        }
    };
    let nominal_flight = flights::flyer(fmu, &plan.base)
        .and_then(|mut flyer| flights::fly(&mut flyer, &[], &[]))
        .map_err(|e| format!("the nominal vehicle does not fly: {e}"))?;
    for dir in [
        files.csv.as_deref().and_then(|p| p.parent()),
        files.json.as_deref().and_then(|p| p.parent()),
        files.plots.as_deref(),
    ]
    .into_iter()
    .flatten()
    .filter(|d| !d.as_os_str().is_empty())
    {
        crate::output::create_dir(dir)?;
    }
    let header = csv_header(source.names());
    let mut tally = Tally::for_samples(source.len());
    let (resumed, mut writer) = match &files.csv {
        None if plan.resume => return Err("--resume needs the CSV: not with --no-out".into()),
        None => (0, None),
        Some(csv) if plan.resume && csv.exists() => {
            let prefix = stream::read_prefix(csv, &header, &source, seed, &mut tally)?;
            if let Some(last) = &prefix.last {
                same_flight(fmu, &plan.base, &source, prefix.rows - 1, last, csv)?;
            }
            if !quiet && prefix.dropped > 0 {
                eprintln!(
                    "{}: dropped an incomplete last line ({} bytes)",
                    csv.display(),
                    prefix.dropped
                );
            }
            let writer = stream::RowWriter::append(csv, prefix.len)?;
            (prefix.rows, Some(writer))
        }
        Some(csv) => {
            if plan.resume {
                eprintln!(
                    "nothing to resume at {}: the campaign starts at sample 1",
                    csv.display()
                );
            }
            (0, Some(stream::RowWriter::create(csv, &header)?))
        }
    };
    let total = source.len();
    let bar = progress(total as u64, quiet);
    bar.set_position(resumed as u64);
    let started = std::time::Instant::now();
    let flown = fly_in_order(
        fmu,
        &plan.base,
        &source,
        resumed..total,
        workers,
        stop,
        &bar,
        |f| {
            tally.add(&f);
            writer.as_mut().map_or(Ok(()), |w| w.push(&f))
        },
    );
    // Whatever happened, the rows handed on go to the file.
    let flushed = writer.as_mut().map_or(Ok(()), |w| w.flush());
    let wall_s = started.elapsed().as_secs_f64();
    bar.finish_and_clear();
    let flown = flown?;
    flushed?;
    if resumed + flown < total {
        return Ok(Ended::Interrupted {
            written: resumed + flown,
            total,
            csv: files.csv.clone(),
        });
    }
    let run = Run {
        wall_s,
        flown,
        resumed,
    };
    let r = report(&tally);
    if let Some(path) = &files.json {
        let json = json(&r, seed, &run, &nominal_flight, &dispersed, &tally);
        crate::output::write_json(path, &json)?;
    }
    let mut wrote = Vec::new();
    if let Some(dir) = &files.plots {
        plots(dir, &tally, &r, &nominal_flight)?;
        wrote.push("apogee_histogram.svg, impact_points.svg".to_string());
        if let Some(site) = plan.site {
            let map = maps::Map {
                site,
                zone: r.landing.as_ref(),
                points: &tally.landing,
                nominal: (nominal_flight.east, nominal_flight.north),
            };
            let title = format!("landing zone, {} flights", tally.landing.len());
            crate::output::write(&dir.join("landing.kml"), &map.kml(&title))?;
            let geojson = serde_json::to_string(&map.geojson()).expect("JSON serializes");
            crate::output::write(&dir.join("landing.geojson"), &geojson)?;
            wrote.push("landing.kml, landing.geojson".into());
        }
    }
    Ok(Ended::Done(summary_text(
        &r,
        &run,
        workers,
        &nominal_flight,
        files,
        &wrote,
    )))
}

/// Fly the last row an interrupted run wrote again: the same results to the digit, or the
/// vehicle, its `--set` or the FMU are not those of that run and the rows would mix two
/// campaigns.
fn same_flight(
    fmu: &Arc<Fmu>,
    base: &[(String, Value)],
    source: &Source,
    i: usize,
    line: &str,
    path: &std::path::Path,
) -> Result<(), String> {
    let (sample, values) = source.row(i);
    let vrs = fmu.vrs(source.names()).map_err(|e| e.to_string())?;
    let result = flights::fly(&mut flights::flyer(fmu, base)?, &vrs, &values);
    let mut again = String::new();
    csv_row(
        &Flown {
            sample,
            values,
            result,
        },
        &mut again,
    );
    if again.trim_end_matches('\n') != line {
        return Err(format!(
            "cannot resume from {}: its sample {sample} flies again to other results:\n  in the \
             CSV: {line}\n  now:    {}\nthe vehicle, its --set or the FMU differ from the \
             interrupted run's",
            path.display(),
            again.trim_end()
        ));
    }
    Ok(())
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
    run: &Run,
    workers: usize,
    nominal: &Outcome,
    files: &Files,
    plots: &[String],
) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    let _ = write!(s, "{} flights ({} failed)", r.samples, r.failed);
    if run.resumed > 0 {
        let _ = write!(s, ", {} of them from the interrupted run,", run.resumed);
    }
    let _ = writeln!(
        s,
        " in {:.2} s on {workers} workers: {:.0} flights/s",
        run.wall_s,
        run.flights_per_s()
    );
    let _ = writeln!(
        s,
        "nominal: apogee {:.3} m, impact at {:.3} m downrange, landing {:.1} m east {:.1} m \
         north at {:.1} m/s",
        nominal.h_max, nominal.r_impact, nominal.east, nominal.north, nominal.v_impact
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
    for (what, zone) in [("landing", &r.landing), ("apogee point", &r.apogee_point)] {
        if let Some(z) = zone {
            let _ = writeln!(
                s,
                "{what:<20} mean {:.1} m east, {:.1} m north; R50 {:.1} m, R90 {:.1} m, R95 {:.1} m",
                z.mean_east, z.mean_north, z.r50_m, z.r90_m, z.r95_m
            );
            let ellipses: Vec<String> = z
                .ellipses
                .iter()
                .map(|e| {
                    format!(
                        "{} sigma {:.1} x {:.1} m at {:.1} deg ({:.1} % inside)",
                        e.sigma,
                        e.semi_major_m,
                        e.semi_minor_m,
                        e.bearing_deg,
                        100.0 * e.inside
                    )
                })
                .collect();
            let _ = writeln!(s, "{:<20} {}", "", ellipses.join("; "));
        }
    }
    let mut wrote: Vec<String> = [&files.csv, &files.json]
        .into_iter()
        .flatten()
        .map(|p| p.display().to_string())
        .collect();
    if let Some(dir) = &files.plots {
        wrote.push(format!("{} in {}", plots.join(", "), dir.display()));
    }
    if wrote.is_empty() {
        s.push_str("wrote no files (--no-out)\n");
    } else {
        let _ = writeln!(s, "wrote {}", wrote.join("; "));
    }
    s
}

//! `apogee`: optimize (and fly) the thrust profile of the paper's sounding rocket through
//! the Rocket3DOF FMU.

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use apogee::curves::{self, Curve, FourierSeries, FMU_HARMONICS, TABLE_POINTS};
use apogee::fmu::{default_path, FlightSummary, Flyer, Fmu, Sample};
use apogee::formulation::{
    DualThrust, Formulation, Fourier, FreeTable, Vehicle, COEFFICIENT_BOUND,
};
use apogee::optimize::{self, Options, Report};
use apogee::plot::{self, Run, Series};
use apogee::report;
use clap::{Args, Parser, Subcommand, ValueEnum};

#[derive(Parser)]
#[command(version, about)]
struct Cli {
    /// The FMU to drive (default: the one this build packaged).
    #[arg(long, global = true)]
    fmu: Option<PathBuf>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum Form {
    Fourier,
    Free,
    DualThrust,
}

#[derive(Subcommand)]
enum Command {
    /// Maximize apogee with the fuel mass fixed (the paper's section 2.4, and beyond).
    Optimize(OptimizeArgs),
    /// Fly one thrust curve: Fourier coefficients, a table (CSV) or a RASP .eng motor.
    Simulate(SimulateArgs),
    /// Fit a Fourier series to a tabulated curve by nonlinear least squares (the paper's Fig. 5).
    Fit(FitArgs),
}

#[derive(Args)]
struct OptimizeArgs {
    #[arg(long, value_enum, default_value = "fourier")]
    formulation: Form,
    /// Harmonics of the Fourier series.
    #[arg(long, default_value_t = 6)]
    harmonics: usize,
    /// Fourier fundamental pi / t_burn instead of 2 pi / t_burn.
    #[arg(long)]
    half_period: bool,
    /// Peak thrust bound as a multiple of the neutral thrust (the paper's case: 2).
    #[arg(long, default_value_t = 2.0, conflicts_with_all = ["peak_thrust", "no_peak"])]
    peak_ratio: f64,
    /// Peak thrust bound, N.
    #[arg(long)]
    peak_thrust: Option<f64>,
    /// No peak bound beyond the coefficient bounds (+-1e5 N).
    #[arg(long)]
    no_peak: bool,
    /// Nodes of the free thrust table.
    #[arg(long, default_value_t = 61)]
    nodes: usize,
    /// Window of the free thrust table, as a multiple of t_burn.
    #[arg(long, default_value_t = 5.0)]
    window: f64,
    /// Starting points of the global stage.
    #[arg(long, default_value_t = 6)]
    starts: usize,
    /// The original thrust curve (CSV table or RASP .eng), fitted by the Fourier series at
    /// the formulation's omega; stage 1 starts from it (default: the neutral curve).
    #[arg(long)]
    original: Option<PathBuf>,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Worker threads, each with its own FMU instance (default: all cores).
    #[arg(long)]
    workers: Option<usize>,
    /// Write the results as JSON.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Write CSV and SVG plots of the thrust curves and trajectories here.
    #[arg(long, default_value = "target/optimize", conflicts_with = "no_out")]
    out: PathBuf,
    /// Write no CSV or plots.
    #[arg(long)]
    no_out: bool,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

#[derive(Args)]
struct SimulateArgs {
    /// Thrust curve file: a table (`t, F` per line, header optional) or a RASP `.eng` motor
    /// (by its extension). Without it the Fourier series of --a0, --a, --b is flown.
    #[arg(conflicts_with_all = ["a0", "a", "b", "omega"])]
    curve: Option<PathBuf>,
    /// Fourier constant term, N (default: the neutral thrust m_fuel g Isp / t_burn).
    #[arg(long, allow_hyphen_values = true)]
    a0: Option<f64>,
    /// Fourier cosine coefficients a[1], a[2], ..., N (comma separated).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    a: Vec<f64>,
    /// Fourier sine coefficients b[1], b[2], ..., N (comma separated).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    b: Vec<f64>,
    /// Fourier fundamental, rad/s (default 2 pi / t_burn).
    #[arg(long)]
    omega: Option<f64>,
    /// Burn window, s: thrust acts for t < t_burn (default: the paper's 6.16 s for a series,
    /// the last time of a table).
    #[arg(long)]
    t_burn: Option<f64>,
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Trajectory sampling interval for the CSV and plot, s.
    #[arg(long, default_value_t = 0.05)]
    dt: f64,
    /// Write the flight summary as JSON.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Write CSV and SVG plots of the thrust curve and trajectory here.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// Overrides of the paper's vehicle (Table 1).
#[derive(Args)]
struct VehicleArgs {
    /// Propellant mass, kg (default 10.84).
    #[arg(long)]
    m_fuel: Option<f64>,
    /// Lift-off mass, kg (default 34.68).
    #[arg(long)]
    m0: Option<f64>,
    /// Specific impulse, s (default 196.5).
    #[arg(long)]
    isp: Option<f64>,
    /// Launch rail length, m (default: none, or 1 m when the thrust at ignition does not
    /// exceed the weight: such a curve lifts off at thrust = weight at the tiny launch speed
    /// and, without a rail, tips over at once).
    #[arg(long)]
    rail_length: Option<f64>,
}

#[derive(Args)]
struct FitArgs {
    /// The curve: a table (`t, F` per line, header optional) or a RASP `.eng` motor.
    file: PathBuf,
    /// Harmonics (7 gives the paper's 15 coefficients).
    #[arg(long, default_value_t = 7)]
    harmonics: usize,
    /// Fix omega, rad/s, instead of fitting it.
    #[arg(long, conflicts_with_all = ["omega_min", "omega_max"])]
    omega: Option<f64>,
    /// Lower end of the omega search, rad/s (default pi / T, T the curve's last time).
    #[arg(long)]
    omega_min: Option<f64>,
    /// Upper end of the omega search, rad/s (default 4 pi / T).
    #[arg(long)]
    omega_max: Option<f64>,
    /// Bound on every coefficient, N (the paper's). As omega falls the residual keeps
    /// falling while the coefficients grow and cancel; the bound stops that.
    #[arg(long, default_value_t = COEFFICIENT_BOUND)]
    max_coefficient: f64,
    /// Fit to this many evenly spaced samples of the interpolated curve instead of the
    /// file's points (which may be unevenly spaced).
    #[arg(long)]
    uniform: Option<usize>,
    /// Write a plot of the data and the fit (fit.svg) and fit.csv here.
    #[arg(long)]
    out: Option<PathBuf>,
}

fn main() {
    if let Err(e) = run(Cli::parse()) {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn run(cli: Cli) -> Result<(), String> {
    if let Command::Fit(args) = &cli.command {
        return fit(args); // no FMU needed
    }
    let path = cli.fmu.unwrap_or_else(default_path);
    let fmu = Arc::new(Fmu::load(&path).map_err(|e| e.to_string())?);
    match cli.command {
        Command::Optimize(args) => optimize(fmu, args),
        Command::Simulate(args) => simulate(&fmu, &args),
        Command::Fit(_) => unreachable!("handled above"),
    }
}

fn io_error(path: &Path, e: impl std::fmt::Display) -> String {
    format!("{}: {e}", path.display())
}

fn create_dir(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| io_error(dir, e))
}

fn write(path: &Path, text: &str) -> Result<(), String> {
    std::fs::write(path, text).map_err(|e| io_error(path, e))
}

// optimize -------------------------------------------------------------------------------------

fn optimize(fmu: Arc<Fmu>, args: OptimizeArgs) -> Result<(), String> {
    let vehicle = Vehicle::PAPER;
    let peak = if args.no_peak {
        None
    } else {
        Some(
            args.peak_thrust
                .unwrap_or(args.peak_ratio * vehicle.neutral_thrust()),
        )
    };
    let bounded = peak.unwrap_or(COEFFICIENT_BOUND);
    let form: Box<dyn Formulation> = match args.formulation {
        Form::Fourier => Box::new(Fourier::new(
            vehicle,
            args.harmonics,
            args.half_period,
            peak,
        )),
        Form::Free => Box::new(FreeTable {
            vehicle,
            nodes: args.nodes.clamp(3, TABLE_POINTS),
            window: args.window * vehicle.t_burn,
            peak: bounded,
        }),
        Form::DualThrust => Box::new(DualThrust {
            vehicle,
            peak: bounded,
        }),
    };
    let workers = args
        .workers
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let original = match (&args.original, args.formulation) {
        (None, _) => None,
        (Some(path), Form::Fourier) => Some(original_coefficients(path, &args, vehicle)?),
        (Some(_), _) => return Err("--original applies to --formulation fourier".into()),
    };
    let opts = Options {
        workers,
        starts: args.starts,
        seed: args.seed,
        original,
        quiet: args.quiet || !std::io::IsTerminal::is_terminal(&std::io::stderr()),
    };
    let r = optimize::run(fmu.clone(), form.as_ref(), vehicle, &opts)?;
    print!("{}", report::table(&r));
    if let Some(p) = &args.json {
        write(
            p,
            &serde_json::to_string_pretty(&report::json(&r)).expect("JSON"),
        )?;
    }
    if !args.no_out {
        write_optimize_outputs(&fmu, form.as_ref(), &r, &args.out)?;
        println!(
            "wrote thrust_curves.{{csv,svg}} and trajectories.{{csv,svg}} to {}",
            args.out.display()
        );
    }
    Ok(())
}

/// The original curve as the Fourier formulation's scaled coefficients: a linear
/// least-squares fit at the formulation's own omega (the paper's Fig. 5 step).
fn original_coefficients(
    path: &Path,
    args: &OptimizeArgs,
    vehicle: Vehicle,
) -> Result<Vec<f64>, String> {
    let curve = curves::load(path)?;
    let period = if args.half_period { 2.0 } else { 1.0 } * vehicle.t_burn;
    let omega = 2.0 * std::f64::consts::PI / period;
    let fit = curves::fit_fourier(&curve.points, args.harmonics, (omega, omega), f64::INFINITY)?;
    eprintln!(
        "original curve {}: {} points fitted by {} harmonics, RMS residual {:.1} N",
        path.display(),
        curve.points.len(),
        args.harmonics,
        fit.rms
    );
    let s = vehicle.neutral_thrust();
    let n = args.harmonics;
    let coefficient = |c: &[f64], i: usize| c.get(i).copied().unwrap_or(0.0) / s;
    let mut z = vec![fit.series.a0 / s];
    z.extend((0..n).map(|i| coefficient(&fit.series.a, i)));
    z.extend((0..n).map(|i| coefficient(&fit.series.b, i)));
    Ok(z)
}

/// thrust_curves.csv, trajectories.csv and their plots (the paper's Fig. 7 and 8).
fn write_optimize_outputs(
    fmu: &Fmu,
    form: &dyn Formulation,
    r: &Report,
    dir: &Path,
) -> Result<(), String> {
    create_dir(dir)?;
    report::write_curves_csv(r, dir).map_err(|e| io_error(dir, e))?;
    // The first stage (optimize::run's neutral curve) is a one-term Fourier series; the
    // others are in the formulation's variables.
    let neutral = Fourier::new(r.vehicle, 1, false, None);
    let mut runs = Vec::new();
    for (k, st) in r.stages.iter().enumerate() {
        let f: &dyn Formulation = if k == 0 { &neutral } else { form };
        let z = if k == 0 {
            neutral.neutral()
        } else {
            st.z.clone()
        };
        let setup = f.setup();
        runs.push(trajectory(
            fmu,
            &setup,
            &f.parameter_names(),
            &f.parameters(&z),
            0.05,
        )?);
    }
    let labeled: Vec<Run> = r
        .stages
        .iter()
        .zip(&runs)
        .map(|(st, s)| Run {
            label: &st.name,
            samples: s,
        })
        .collect();
    write(&dir.join("trajectories.csv"), &trajectories_csv(&labeled))?;
    let curves: Vec<Series> = r
        .stages
        .iter()
        .map(|st| Series {
            label: &st.name,
            points: with_cutoff(&st.curve),
        })
        .collect();
    let what = format!("{} formulation", r.formulation);
    plot::thrust_curves(
        &dir.join("thrust_curves.svg"),
        &format!("thrust curves, {what}"),
        &curves,
    )?;
    plot::trajectories(
        &dir.join("trajectories.svg"),
        &format!("trajectories, {what}"),
        &labeled,
    )
}

/// A curve for plotting: with the drop to zero at its end drawn, if it ends above zero.
fn with_cutoff(curve: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut c = curve.to_vec();
    if let Some(&(t, f)) = c.last() {
        if f != 0.0 {
            c.push((t, 0.0));
        }
    }
    c
}

/// Fly one candidate (FMU parameters by name) to apogee, sampled every `dt`.
fn trajectory(
    fmu: &Fmu,
    setup: &[(String, f64)],
    names: &[String],
    values: &[f64],
    dt: f64,
) -> Result<Vec<Sample>, String> {
    let mut flyer = Flyer::new(fmu, setup).map_err(|e| e.to_string())?;
    let vrs = fmu.vrs(names).map_err(|e| e.to_string())?;
    flyer
        .trajectory(&vrs, values, dt, false)
        .map_err(|e| e.to_string())
}

/// trajectories.csv: one block of samples per run.
fn trajectories_csv(runs: &[Run]) -> String {
    let mut csv = String::from("stage,t_s,h_m,r_m,V_mps,m_kg,F_N\n");
    for run in runs {
        let label = csv_field(run.label);
        for s in run.samples {
            let _ = writeln!(
                csv,
                "{label},{},{},{},{},{},{}",
                s.t, s.h, s.r, s.v, s.m, s.f
            );
        }
    }
    csv
}

/// A CSV field, quoted if it holds a comma or a quote.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// thrust_curves.csv for curves that are not optimizer stages.
fn curves_csv(curves: &[Series]) -> String {
    let mut csv = String::from("stage,t_s,F_N\n");
    for c in curves {
        let label = csv_field(c.label);
        for (t, f) in &c.points {
            let _ = writeln!(csv, "{label},{t},{f}");
        }
    }
    csv
}

// simulate -------------------------------------------------------------------------------------

/// A curve ready to fly: its FMU setup and what to report and plot about it.
struct Flight {
    label: String,
    /// FMU parameters of the thrust model (thrust_model, table or series, t_burn).
    setup: Vec<(String, f64)>,
    /// The commanded thrust, finely sampled over the burn window.
    thrust: Vec<(f64, f64)>,
    /// Delivered impulse over the burn window and the negative part not delivered, N s.
    impulse: (f64, f64),
    /// The curve as thrust_curves.csv gives it: the table flown, or the series sampled.
    listed: Vec<(f64, f64)>,
    /// The original of a resampled table, with its label.
    original: Option<(String, Vec<(f64, f64)>)>,
    t_burn: f64,
}

fn simulate(fmu: &Fmu, args: &SimulateArgs) -> Result<(), String> {
    if args.dt.is_nan() || args.dt <= 0.0 {
        return Err(format!("--dt {} must be positive", args.dt));
    }
    let v = &args.vehicle;
    let vehicle = Vehicle {
        m_fuel: v.m_fuel.unwrap_or(Vehicle::PAPER.m_fuel),
        isp: v.isp.unwrap_or(Vehicle::PAPER.isp),
        ..Vehicle::PAPER
    };
    let flight = match &args.curve {
        Some(path) => table_flight(curves::load(path)?, args.t_burn, &vehicle)?,
        None => fourier_flight(args, &vehicle)?,
    };
    let mut setup = flight.setup.clone();
    setup.push(("m_fuel".into(), vehicle.m_fuel));
    setup.push(("Isp".into(), vehicle.isp));
    if let Some(m0) = v.m0 {
        setup.push(("m0".into(), m0));
    }
    if let Some(rail) = rail_length(&flight, v) {
        setup.push(("rail_length".into(), rail));
    }
    let summary = fly(fmu, &setup)?;
    print!("{}", flight_report(&flight, &vehicle, &summary));
    if let Some(p) = &args.json {
        write(
            p,
            &serde_json::to_string_pretty(&flight_json(&flight, &vehicle, &summary)).expect("JSON"),
        )?;
    }
    if let Some(dir) = &args.out {
        let samples = trajectory(fmu, &setup, &[], &[], args.dt)?;
        write_simulate_outputs(&flight, &samples, dir)?;
    }
    Ok(())
}

/// The paper's lift-off mass (Table 1; the FMU's default m0), kg.
const PAPER_M0: f64 = 34.68;
/// The launch rail simulate uses when the thrust at ignition cannot lift the vehicle, m.
const DEFAULT_RAIL: f64 = 1.0;

/// The rail length to set: the user's, or DEFAULT_RAIL (said on standard output) when the
/// curve starts below the weight. Without a rail such a curve lifts off at thrust = weight,
/// with the tiny launch speed V0, and the 3-DOF gravity turn tips it over at once.
fn rail_length(flight: &Flight, v: &VehicleArgs) -> Option<f64> {
    if v.rail_length.is_some() {
        return v.rail_length;
    }
    let weight = v.m0.unwrap_or(PAPER_M0) * Vehicle::PAPER.g;
    let f0 = flight.thrust.first().map_or(0.0, |p| p.1);
    (f0 <= weight).then(|| {
        println!(
            "note: the thrust at ignition ({f0:.1} N) does not exceed the weight ({weight:.1} N): \
             flying from a {DEFAULT_RAIL} m launch rail (--rail-length to change, 0 for none)"
        );
        DEFAULT_RAIL
    })
}

/// The summary of one flight with everything set up front.
fn fly(fmu: &Fmu, setup: &[(String, f64)]) -> Result<FlightSummary, String> {
    let mut flyer = Flyer::new(fmu, setup).map_err(|e| e.to_string())?;
    flyer.fly(&[], &[]).map_err(|e| e.to_string())
}

/// A table curve, resampled to the FMU's 64 points if longer, with t_burn its last time.
fn table_flight(curve: Curve, t_burn: Option<f64>, vehicle: &Vehicle) -> Result<Flight, String> {
    let n = curve.points.len();
    if let Some(h) = &curve.eng {
        println!(
            "motor {} ({}), {n} points, propellant {} kg in the file; flying the vehicle's \
             m_fuel = {} kg (--m-fuel to change)",
            h.name, h.manufacturer, h.prop_mass_kg, vehicle.m_fuel
        );
    }
    let points = curves::fit_table(&curve.points, TABLE_POINTS);
    let mut original = None;
    if points.len() < n {
        let (i0, i1) = (curves::impulse(&curve.points), curves::impulse(&points));
        println!(
            "note: the curve has {n} points and the FMU's table holds {TABLE_POINTS}: resampled \
             to {TABLE_POINTS} points, least-squares values at {TABLE_POINTS} of its times \
             (impulse {i0:.3} -> {i1:.3} N s, {:+.5} %)",
            100.0 * (i1 / i0 - 1.0)
        );
        original = Some((
            format!("{} (file: {n} points)", curve.name),
            curve.points.clone(),
        ));
    }
    let t_burn = t_burn.unwrap_or(points[points.len() - 1].0);
    let mut setup = vec![
        ("thrust_model".to_string(), 2.0),
        ("table_n".to_string(), points.len() as f64),
        ("t_burn".to_string(), t_burn),
    ];
    for (k, (t, f)) in points.iter().enumerate() {
        setup.push((format!("table_t[{}]", k + 1), *t));
        setup.push((format!("table_F[{}]", k + 1), *f));
    }
    let thrust = table_samples(&points, t_burn);
    Ok(Flight {
        label: curve.name,
        setup,
        impulse: delivered_impulse(&thrust),
        thrust,
        listed: points,
        original,
        t_burn,
    })
}

/// The Fourier series of the command line (default: the neutral curve).
fn fourier_flight(args: &SimulateArgs, vehicle: &Vehicle) -> Result<Flight, String> {
    let t_burn = args.t_burn.unwrap_or(vehicle.t_burn);
    let series = FourierSeries {
        a0: args.a0.unwrap_or(vehicle.impulse() / t_burn),
        a: args.a.clone(),
        b: args.b.clone(),
        omega: args.omega.unwrap_or(2.0 * PI / t_burn),
    };
    if series.harmonics() > FMU_HARMONICS {
        return Err(format!(
            "{} harmonics given; the FMU's series holds {FMU_HARMONICS}",
            series.harmonics()
        ));
    }
    let mut setup = vec![
        ("thrust_model".to_string(), 1.0),
        ("t_burn".to_string(), t_burn),
    ];
    setup.extend(series.parameters());
    // Harmonics not given are zero (the FMU's defaults are too, but say so).
    for i in series.a.len()..FMU_HARMONICS {
        setup.push((format!("a[{}]", i + 1), 0.0));
    }
    for i in series.b.len()..FMU_HARMONICS {
        setup.push((format!("b[{}]", i + 1), 0.0));
    }
    let label = match (series.harmonics(), args.a0) {
        (0, None) => "neutral".to_string(),
        (0, Some(a0)) => format!("constant {a0} N"),
        (n, _) => format!("Fourier series ({n} harmonics)"),
    };
    Ok(Flight {
        label,
        setup,
        thrust: sample(|t| series.eval(t), t_burn),
        impulse: series_impulse(&series, t_burn),
        listed: sample(|t| series.eval(t), t_burn)
            .into_iter()
            .step_by(10)
            .collect(),
        original: None,
        t_burn,
    })
}

/// Points at which a commanded curve is sampled over its burn window.
const CURVE_SAMPLES: usize = 20_000;

fn sample(f: impl Fn(f64) -> f64, t_burn: f64) -> Vec<(f64, f64)> {
    (0..=CURVE_SAMPLES)
        .map(|k| {
            let t = t_burn * k as f64 / CURVE_SAMPLES as f64;
            (t, f(t))
        })
        .collect()
}

/// A table sampled as `sample` does, with its own points added: trapezoids are then exact.
fn table_samples(points: &[(f64, f64)], t_burn: f64) -> Vec<(f64, f64)> {
    let mut s = sample(|t| curves::interpolate(points, t), t_burn);
    s.extend(points.iter().filter(|p| p.0 <= t_burn));
    s.sort_by(|a, b| a.0.total_cmp(&b.0));
    s.dedup_by(|a, b| a.0 == b.0);
    s
}

/// The impulse the curve delivers over the burn window (its positive part) and the
/// negative part that a motor cannot deliver, N s.
fn delivered_impulse(thrust: &[(f64, f64)]) -> (f64, f64) {
    let pos: Vec<(f64, f64)> = thrust.iter().map(|&(t, f)| (t, f.max(0.0))).collect();
    let neg: Vec<(f64, f64)> = thrust.iter().map(|&(t, f)| (t, f.min(0.0))).collect();
    (curves::impulse(&pos), -curves::impulse(&neg))
}

/// The delivered and the negative impulse of a series over [0, t_burn], N s (composite
/// Simpson: the trapezoids of `delivered_impulse` would be off by ~1e-6 for many harmonics).
fn series_impulse(series: &FourierSeries, t_burn: f64) -> (f64, f64) {
    let n = 2 * CURVE_SAMPLES;
    let h = t_burn / n as f64;
    let (mut pos, mut neg) = (0.0, 0.0);
    for k in 0..=n {
        let w = if k == 0 || k == n {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let f = series.eval(k as f64 * h);
        pos += w * f.max(0.0);
        neg -= w * f.min(0.0);
    }
    (pos * h / 3.0, neg * h / 3.0)
}

/// Propellant mismatch beyond which simulate warns, kg (the optimizer's fuel tolerance).
const FUEL_TOLERANCE_KG: f64 = 1e-6;

fn flight_report(flight: &Flight, vehicle: &Vehicle, s: &FlightSummary) -> String {
    let (impulse, negative) = flight.impulse;
    let fuel = vehicle.impulse();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "curve      {}; burn window {:.3} s",
        flight.label, flight.t_burn
    );
    let _ = writeln!(
        out,
        "impulse    {impulse:.3} N s (m_fuel g Isp = {fuel:.3} N s)"
    );
    let _ = writeln!(out, "apogee     {:.3} m", s.apogee_m);
    let _ = writeln!(out, "t_apogee   {:.3} s", s.t_apogee_s);
    let _ = writeln!(
        out,
        "fuel used  {:.6} kg of {} kg",
        s.fuel_used_kg, vehicle.m_fuel
    );
    let excess = impulse - fuel;
    let (kg, pct) = (excess / (vehicle.g * vehicle.isp), 100.0 * excess / fuel);
    if kg > FUEL_TOLERANCE_KG {
        let _ = writeln!(
            out,
            "warning: the curve's impulse exceeds m_fuel g Isp by {excess:.3} N s ({kg:.6} kg of \
             propellant, {pct:.4} %): the propellant runs out at t = {:.3} s, before the curve ends",
            burnout(&flight.thrust, fuel)
        );
    } else if kg < -FUEL_TOLERANCE_KG {
        let _ = writeln!(
            out,
            "warning: the curve's impulse falls short of m_fuel g Isp by {:.3} N s ({:.4} %): \
             {:.6} kg of propellant is carried unburned",
            -excess,
            -pct,
            vehicle.m_fuel - s.fuel_used_kg
        );
    }
    if s.apogee_m < 1.0 {
        let _ = writeln!(
            out,
            "warning: the rocket never climbed: the flight ended at t = {:.3} s (a curve that \
             starts at the weight needs a launch rail: --rail-length)",
            s.t_end_s
        );
    }
    if negative > 1e-6 {
        let _ = writeln!(
            out,
            "warning: the curve is negative in places: {negative:.3} N s not delivered"
        );
    }
    out
}

/// The time at which the delivered impulse reaches `total`, s.
fn burnout(thrust: &[(f64, f64)], total: f64) -> f64 {
    let mut acc = 0.0;
    for w in thrust.windows(2) {
        let (a, b) = (w[0], w[1]);
        let step = 0.5 * (a.1.max(0.0) + b.1.max(0.0)) * (b.0 - a.0);
        if acc + step >= total {
            return a.0 + (b.0 - a.0) * (total - acc) / step;
        }
        acc += step;
    }
    thrust.last().map_or(0.0, |p| p.0)
}

fn flight_json(flight: &Flight, vehicle: &Vehicle, s: &FlightSummary) -> serde_json::Value {
    let (impulse, negative) = flight.impulse;
    serde_json::json!({
        "curve": flight.label,
        "t_burn_s": flight.t_burn,
        "impulse_ns": impulse,
        "negative_impulse_ns": negative,
        "fuel_impulse_ns": vehicle.impulse(),
        "m_fuel_kg": vehicle.m_fuel,
        "apogee_m": s.apogee_m,
        "t_apogee_s": s.t_apogee_s,
        "fuel_kg": s.fuel_used_kg,
    })
}

/// The same files as optimize --out, for one curve.
fn write_simulate_outputs(flight: &Flight, samples: &[Sample], dir: &Path) -> Result<(), String> {
    create_dir(dir)?;
    // A resampled table: the file's curve, then the flown one over it.
    let flown = match &flight.original {
        Some(_) => format!("{} (flown: {TABLE_POINTS} points)", flight.label),
        None => flight.label.clone(),
    };
    let original = flight
        .original
        .iter()
        .map(|(label, points)| (label, points.clone()));
    let listed: Vec<Series> = original
        .clone()
        .chain([(&flown, flight.listed.clone())])
        .map(|(label, points)| Series { label, points })
        .collect();
    write(&dir.join("thrust_curves.csv"), &curves_csv(&listed))?;
    let curves: Vec<Series> = original
        .chain([(&flown, with_cutoff(&flight.thrust))])
        .map(|(label, points)| Series { label, points })
        .collect();
    let runs = [Run {
        label: &flight.label,
        samples,
    }];
    write(&dir.join("trajectories.csv"), &trajectories_csv(&runs))?;
    let title = format!("thrust curve, {}", flight.label);
    plot::thrust_curves(&dir.join("thrust_curves.svg"), &title, &curves)?;
    plot::trajectories(
        &dir.join("trajectories.svg"),
        &format!("trajectory, {}", flight.label),
        &runs,
    )
}

// fit ------------------------------------------------------------------------------------------

fn fit(args: &FitArgs) -> Result<(), String> {
    let curve = curves::load(&args.file)?;
    let t_end = curve.points[curve.points.len() - 1].0;
    let range = match args.omega {
        Some(w) => (w, w),
        None => (
            args.omega_min.unwrap_or(PI / t_end),
            args.omega_max.unwrap_or(4.0 * PI / t_end),
        ),
    };
    let data = match args.uniform {
        Some(n) => uniform(&curve.points, n.max(2)),
        None => curve.points.clone(),
    };
    let fit = curves::fit_fourier(&data, args.harmonics, range, args.max_coefficient)?;
    print!("{}", fit_report(&curve, &data, &fit, range));
    let free = curves::fit_fourier(&data, args.harmonics, range, f64::INFINITY)?;
    if free.rms < fit.rms * (1.0 - 1e-9) {
        println!(
            "note: the coefficient bound +-{} N is active: without it omega {:.6} rad/s gives \
             RMS {:.4} N with coefficients up to {:.4e} N (--max-coefficient)",
            args.max_coefficient,
            free.series.omega,
            free.rms,
            free.series.largest_coefficient()
        );
    }
    if args.harmonics > FMU_HARMONICS {
        eprintln!(
            "warning: the FMU's series holds {FMU_HARMONICS} harmonics; this fit cannot be flown"
        );
    }
    if let Some(dir) = &args.out {
        write_fit_outputs(&curve, &data, &fit.series, dir)?;
    }
    Ok(())
}

/// n evenly spaced samples of the linearly interpolated curve.
fn uniform(points: &[(f64, f64)], n: usize) -> Vec<(f64, f64)> {
    let (t0, t1) = (points[0].0, points[points.len() - 1].0);
    (0..n)
        .map(|k| {
            let t = t0 + (t1 - t0) * k as f64 / (n - 1) as f64;
            (t, curves::interpolate(points, t))
        })
        .collect()
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:.6}"))
        .collect::<Vec<_>>()
        .join(",")
}

fn fit_report(curve: &Curve, data: &[(f64, f64)], fit: &curves::Fit, range: (f64, f64)) -> String {
    let s = &fit.series;
    let t_end = data[data.len() - 1].0;
    let peak = data.iter().map(|p| p.1).fold(0.0, f64::max);
    let max_residual = data
        .iter()
        .map(|&(t, f)| (s.eval(t) - f).abs())
        .fold(0.0, f64::max);
    let fitted = sample(|t| s.eval(t), t_end);
    let mut out = String::new();
    let search = if range.0 == range.1 {
        "fixed".to_string()
    } else {
        format!("fitted in [{:.6}, {:.6}] rad/s", range.0, range.1)
    };
    let _ = writeln!(
        out,
        "fit of {}: {} points, {} harmonics ({} coefficients), omega {search}",
        curve.name,
        data.len(),
        s.harmonics(),
        2 * s.harmonics() + 1
    );
    let _ = writeln!(
        out,
        "omega  {:.9} rad/s (period {:.6} s)",
        s.omega,
        2.0 * PI / s.omega
    );
    let _ = writeln!(out, "a0     {:.6}", s.a0);
    for i in 0..s.harmonics() {
        let _ = writeln!(
            out,
            "a[{}]   {:>14.6}   b[{}]   {:>14.6}",
            i + 1,
            s.a[i],
            i + 1,
            s.b[i]
        );
    }
    let _ = writeln!(
        out,
        "RMS residual {:.4} N ({:.3} % of the peak {:.1} N), largest {:.4} N",
        fit.rms,
        100.0 * fit.rms / peak,
        peak,
        max_residual
    );
    let _ = writeln!(
        out,
        "impulse: data {:.3} N s, series over [0, {t_end}] s {:.3} N s",
        curves::impulse(&curve.points),
        curves::impulse(&fitted)
    );
    let _ = writeln!(
        out,
        "fly it: apogee simulate --t-burn {t_end} --omega {:.9} --a0={:.6} --a={} --b={}",
        s.omega,
        s.a0,
        list(&s.a),
        list(&s.b)
    );
    out
}

/// fit.svg (the paper's Fig. 5) and fit.csv: the data and the series at the data's times.
fn write_fit_outputs(
    curve: &Curve,
    data: &[(f64, f64)],
    s: &FourierSeries,
    dir: &Path,
) -> Result<(), String> {
    create_dir(dir)?;
    let mut csv = String::from("t_s,F_N,fit_N\n");
    for &(t, f) in data {
        let _ = writeln!(csv, "{t},{f},{}", s.eval(t));
    }
    write(&dir.join("fit.csv"), &csv)?;
    let t_end = data[data.len() - 1].0;
    let label = format!("Fourier fit, {} terms", 2 * s.harmonics() + 1);
    let fitted = Series {
        label: &label,
        points: sample(|t| s.eval(t), t_end),
    };
    plot::fit(
        &dir.join("fit.svg"),
        &format!("Fourier fit of {}", curve.name),
        data,
        fitted,
    )
}

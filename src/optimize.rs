//! The optimizer's stages: fly the neutral curve, a local SQP from the original curve (the
//! paper's first stage), a global multi-start stage with a final polish, and re-fly every
//! result through the FMU for the report.

use std::sync::Arc;
use std::time::Instant;

use crate::fmu::{FlightSummary, Fmu};
use crate::formulation::{Formulation, Fourier, Vehicle};
use crate::pool::Pool;
use crate::sqp::{self, Problem, Settings};

/// The objective the SQP minimizes: -apogee in units of 10 km.
struct Objective<'a> {
    form: &'a dyn Formulation,
    pool: &'a mut Pool,
}

const APOGEE_UNIT: f64 = 1e4;

/// Integrator tolerance of every flight the optimizer makes: the apogee is then within 3 um
/// of the converged value (`cargo run --release -p rocket3dof --example flight_cost`), far
/// below what the finite-difference steps resolve, at 2/3 of the default's cost.
pub const FLIGHT_RTOL: f64 = 1e-9;

impl Problem for Objective<'_> {
    fn values(&mut self, zs: &[Vec<f64>]) -> Vec<f64> {
        let batch: Vec<Vec<f64>> = zs.iter().map(|z| self.form.parameters(z)).collect();
        self.pool
            .fly(&batch)
            .into_iter()
            .map(|r| r.map_or(f64::INFINITY, |s| -s.apogee_m / APOGEE_UNIT))
            .collect()
    }

    fn constraints(&self, z: &[f64]) -> sqp::Constraints {
        self.form.constraints(z)
    }
}

#[derive(Clone, Debug)]
pub struct Options {
    pub workers: usize,
    /// Multi-start points of the global stage.
    pub starts: usize,
    pub seed: u64,
    /// The original curve in the formulation's variables (stage 1 starts there).
    pub original: Option<Vec<f64>>,
    pub quiet: bool,
}

/// One row of the report: a curve, re-flown through the FMU.
#[derive(Clone, Debug)]
pub struct Stage {
    pub name: String,
    pub z: Vec<f64>,
    pub flight: FlightSummary,
    pub peak_thrust_n: f64,
    pub min_thrust_n: f64,
    pub burnout_s: f64,
    /// FMU flights this stage used (its optimization, not counting earlier stages).
    pub flights: usize,
    pub wall_s: f64,
    /// Thrust curve sampled for tables and plots: (t, F).
    pub curve: Vec<(f64, f64)>,
}

pub struct Report {
    pub formulation: &'static str,
    pub vehicle: Vehicle,
    pub neutral_apogee_m: f64,
    pub stages: Vec<Stage>,
    pub total_flights: usize,
    pub wall_s: f64,
}

impl Report {
    /// The best stage (highest apogee).
    pub fn best(&self) -> &Stage {
        self.stages
            .iter()
            .max_by(|a, b| a.flight.apogee_m.total_cmp(&b.flight.apogee_m))
            .expect("at least the neutral stage")
    }

    pub fn gain_pct(&self, s: &Stage) -> f64 {
        100.0 * (s.flight.apogee_m / self.neutral_apogee_m - 1.0)
    }
}

/// Points of the fine grid on which the reported peak and minimum thrust are measured.
const FINE_GRID: usize = 20_001;

fn describe(
    form: &dyn Formulation,
    pool: &mut Pool,
    name: &str,
    z: Vec<f64>,
    flights: usize,
    wall_s: f64,
) -> Result<Stage, String> {
    let flight = pool.fly(&[form.parameters(&z)]).remove(0)?;
    let w = form.window(&z);
    let curve: Vec<(f64, f64)> = (0..FINE_GRID)
        .map(|k| {
            let t = w * k as f64 / (FINE_GRID - 1) as f64;
            (t, form.thrust(&z, t))
        })
        .collect();
    let peak = curve.iter().map(|c| c.1).fold(f64::MIN, f64::max);
    let min = curve.iter().map(|c| c.1).fold(f64::MAX, f64::min);
    let burnout = curve
        .iter()
        .rev()
        .find(|c| c.1 > 1e-6 * peak.max(1.0))
        .map_or(0.0, |c| c.0);
    Ok(Stage {
        name: name.to_string(),
        z,
        flight,
        peak_thrust_n: peak,
        min_thrust_n: min,
        burnout_s: burnout,
        flights,
        wall_s,
        curve,
    })
}

fn progress(total: u64, quiet: bool, label: &str) -> indicatif::ProgressBar {
    if quiet {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(total);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{msg:>24} [{bar:30}] {pos}/{len} starts, {elapsed}",
        )
        .expect("template")
        .progress_chars("=> "),
    );
    bar.set_message(label.to_string());
    bar
}

/// Run the formulation's stages.
pub fn run(
    fmu: Arc<Fmu>,
    form: &dyn Formulation,
    vehicle: Vehicle,
    opts: &Options,
) -> Result<Report, String> {
    let started = Instant::now();
    let mut setup = form.setup();
    setup.push(("rel_tol".into(), FLIGHT_RTOL.into()));
    let mut pool = Pool::new(fmu.clone(), setup, form.parameter_names(), opts.workers)?;
    let mut stages = Vec::new();

    // The neutral curve, always flown as the one-term Fourier series.
    let neutral_form = Fourier::new(vehicle, 1, false, None);
    let mut neutral_setup = neutral_form.setup();
    neutral_setup.push(("rel_tol".into(), FLIGHT_RTOL.into()));
    let mut neutral_pool = Pool::new(fmu, neutral_setup, neutral_form.parameter_names(), 1)?;
    let t = Instant::now();
    let neutral = describe(
        &neutral_form,
        &mut neutral_pool,
        "neutral",
        neutral_form.neutral(),
        0,
        0.0,
    )?;
    let neutral_apogee = neutral.flight.apogee_m;
    stages.push(Stage {
        wall_s: t.elapsed().as_secs_f64(),
        ..neutral
    });

    let settings = Settings::default();
    let mut objective = Objective {
        form,
        pool: &mut pool,
    };

    // Stage 1: local SQP from the original curve (the neutral one unless given).
    let original = opts.original.clone().unwrap_or_else(|| form.neutral());
    let cons = form.constraints(&original);
    let z0 = sqp::project(&original, &cons).ok_or("the original curve cannot be made feasible")?;
    if opts.original.is_some() {
        stages.push(describe(
            form,
            objective.pool,
            "original",
            original.clone(),
            0,
            0.0,
        )?);
    }
    let (t, f0) = (Instant::now(), objective.pool.flights());
    let local = sqp::minimize(&mut objective, z0, &settings);
    let flights = objective.pool.flights() - f0;
    stages.push(describe(
        form,
        objective.pool,
        "stage 1: local SQP",
        local.z.clone(),
        flights,
        t.elapsed().as_secs_f64(),
    )?);

    // Stage 2: multi-start, short SQP runs, then the best polished to convergence.
    let (t, f0) = (Instant::now(), objective.pool.flights());
    let bar = progress(opts.starts as u64, opts.quiet, form.name());
    let quick = Settings {
        max_iterations: 40,
        ..Settings::default()
    };
    let mut best = local;
    for start in form.starts(opts.starts, opts.seed) {
        let cons = form.constraints(&start);
        if let Some(z0) = sqp::project(&start, &cons) {
            let out = sqp::minimize(&mut objective, z0, &quick);
            if out.f < best.f {
                best = out;
            }
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    let polished = sqp::minimize(&mut objective, best.z.clone(), &settings);
    let best = if polished.f <= best.f { polished } else { best };
    let flights = objective.pool.flights() - f0;
    stages.push(describe(
        form,
        objective.pool,
        "stage 2: global + polish",
        best.z,
        flights,
        t.elapsed().as_secs_f64(),
    )?);

    Ok(Report {
        formulation: form.name(),
        vehicle,
        neutral_apogee_m: neutral_apogee,
        total_flights: pool.flights() + neutral_pool.flights(),
        stages,
        wall_s: started.elapsed().as_secs_f64(),
    })
}

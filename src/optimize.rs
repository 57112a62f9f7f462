//! The optimizer's stages: fly the neutral curve, a local SQP from the original curve (the
//! paper's first stage), a global multi-start stage with a final polish, and re-fly every
//! result through the FMU for the report.

use std::sync::Arc;
use std::time::Instant;

use crate::fmu::{FlightSummary, Fmu};
use crate::formulation::{Formulation, Fourier, Vehicle};
use crate::pool::Pool;
use crate::sqp::{self, Problem, Settings};
use crate::variables::Value;

/// The objective the SQP minimizes: -apogee in units of 10 km, plus the path limits'
/// penalty.
struct Objective<'a> {
    form: &'a dyn Formulation,
    pool: &'a mut Pool,
    limits: PathLimits,
}

/// Path constraints on the flight: the largest g-load and dynamic pressure (the FMU's
/// outputs `g_load_max` and `q_max`). The SQP's constraints are linear, so these enter the
/// objective as a quadratic penalty on the relative violation, steep enough that the
/// optimum exceeds a limit by a few 1e-4 of it (tests/optimize.rs measures it).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PathLimits {
    pub max_g_load: Option<f64>,
    pub max_q_pa: Option<f64>,
}

/// Weight of the squared relative violation, in objective units (10 km of apogee).
const PENALTY: f64 = 100.0;
/// Relative excess over a limit that the report still counts as meeting it.
pub const LIMIT_TOLERANCE: f64 = 5e-3;

impl PathLimits {
    pub fn any(&self) -> bool {
        self.max_g_load.is_some() || self.max_q_pa.is_some()
    }

    /// (limit, the flight's value) pairs of the limits set; a value the FMU does not
    /// report is infinite.
    fn pairs(&self, s: &FlightSummary) -> Vec<(f64, f64)> {
        let inf = f64::INFINITY;
        let mut v = Vec::new();
        if let Some(g) = self.max_g_load {
            v.push((g, s.g_load_max.unwrap_or(inf)));
        }
        if let Some(q) = self.max_q_pa {
            v.push((q, s.q_max_pa.unwrap_or(inf)));
        }
        v
    }

    /// The penalty of a flight, objective units.
    pub fn penalty(&self, s: &FlightSummary) -> f64 {
        self.pairs(s)
            .into_iter()
            .map(|(limit, x)| PENALTY * (x / limit - 1.0).max(0.0).powi(2))
            .sum()
    }

    /// Whether the flight stays within every limit (to LIMIT_TOLERANCE).
    pub fn met(&self, s: &FlightSummary) -> bool {
        self.pairs(s)
            .into_iter()
            .all(|(limit, x)| x <= limit * (1.0 + LIMIT_TOLERANCE))
    }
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
            .map(|r| {
                r.map_or(f64::INFINITY, |s| {
                    -s.apogee_m / APOGEE_UNIT + self.limits.penalty(&s)
                })
            })
            .collect()
    }

    fn constraints(&self, z: &[f64]) -> sqp::Constraints {
        self.form.constraints(z)
    }
}

#[derive(Clone, Debug, Default)]
pub struct Options {
    pub workers: usize,
    /// Multi-start points of the global stage.
    pub starts: usize,
    pub seed: u64,
    /// The original curve in the formulation's variables (stage 1 starts there).
    pub original: Option<Vec<f64>>,
    pub quiet: bool,
    /// FMU set-up before the formulation's (the vehicle) and after it (`--set`).
    pub before: Vec<(String, Value)>,
    pub after: Vec<(String, Value)>,
    pub limits: PathLimits,
}

impl Options {
    /// A formulation's set-up with the vehicle's around it.
    pub fn setup(&self, inner: Vec<(String, Value)>) -> Vec<(String, Value)> {
        crate::vehicle::around(&self.before, &inner, &self.after)
    }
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
    /// The curve's exact breakpoints (`Formulation::breakpoints`): the JSON's thrust_curve.
    pub breakpoints: Vec<(f64, f64)>,
}

pub struct Report {
    pub formulation: &'static str,
    pub vehicle: Vehicle,
    pub neutral_apogee_m: f64,
    pub stages: Vec<Stage>,
    pub total_flights: usize,
    pub wall_s: f64,
    pub limits: PathLimits,
    /// The FMU set-up around the formulation's (Options::before, Options::after).
    pub before: Vec<(String, Value)>,
    pub after: Vec<(String, Value)>,
}

impl Report {
    /// The best stage: highest apogee less the path limits' penalty.
    pub fn best(&self) -> &Stage {
        let score = |s: &Stage| s.flight.apogee_m - APOGEE_UNIT * self.limits.penalty(&s.flight);
        self.stages
            .iter()
            .max_by(|a, b| score(a).total_cmp(&score(b)))
            .expect("at least the neutral stage")
    }

    /// A formulation's set-up with the vehicle's around it, as the stages flew.
    pub fn setup(&self, inner: Vec<(String, Value)>) -> Vec<(String, Value)> {
        crate::vehicle::around(&self.before, &inner, &self.after)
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
        breakpoints: form.breakpoints(&z),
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
    let setup = opts.setup(setup);
    let mut pool = Pool::new(fmu.clone(), setup, form.parameter_names(), opts.workers)?;
    let mut stages = Vec::new();

    // The neutral curve, always flown as the one-term Fourier series.
    let neutral_form = Fourier::new(vehicle, 1, false, None);
    let mut neutral_setup = neutral_form.setup();
    neutral_setup.push(("rel_tol".into(), FLIGHT_RTOL.into()));
    let neutral_setup = opts.setup(neutral_setup);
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
        limits: opts.limits,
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
        limits: opts.limits,
        before: opts.before.clone(),
        after: opts.after.clone(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flight(g: f64, q: f64) -> FlightSummary {
        FlightSummary {
            g_load_max: Some(g),
            q_max_pa: Some(q),
            ..FlightSummary::default()
        }
    }

    #[test]
    fn the_penalty_is_zero_within_the_limits_and_grows_with_the_violation() {
        let l = PathLimits {
            max_g_load: Some(10.0),
            max_q_pa: Some(1e5),
        };
        assert_eq!(l.penalty(&flight(10.0, 1e5)), 0.0);
        assert!(l.met(&flight(10.04, 1e5)));
        assert!(!l.met(&flight(10.1, 1e5)));
        let small = l.penalty(&flight(10.1, 1e5));
        assert!((small - PENALTY * 1e-4).abs() < 1e-12, "{small}");
        assert!(l.penalty(&flight(10.0, 1.2e5)) > small);
        // An FMU that does not report the output cannot meet the limit.
        let unknown = FlightSummary::default();
        assert!(!l.met(&unknown) && l.penalty(&unknown).is_infinite());
        assert_eq!(PathLimits::default().penalty(&unknown), 0.0);
    }

    /// The penalty under the SQP on a model problem shaped like the optimizer's: the
    /// objective wants x large, the "g-load" x^2 is limited to 4. The optimum lands within
    /// LIMIT_TOLERANCE of the limit.
    #[test]
    fn the_sqp_with_the_penalty_stops_at_the_limit() {
        struct Model(PathLimits);
        impl Problem for Model {
            fn values(&mut self, zs: &[Vec<f64>]) -> Vec<f64> {
                zs.iter()
                    .map(|z| {
                        let s = flight(z[0] * z[0], 0.0);
                        -0.05 * z[0] + self.0.penalty(&s)
                    })
                    .collect()
            }
            fn constraints(&self, _z: &[f64]) -> sqp::Constraints {
                sqp::Constraints {
                    lower: vec![0.0],
                    upper: vec![10.0],
                    ..Default::default()
                }
            }
        }
        let limits = PathLimits {
            max_g_load: Some(4.0),
            max_q_pa: None,
        };
        let out = sqp::minimize(&mut Model(limits), vec![0.5], &Settings::default());
        let g = out.z[0] * out.z[0];
        assert!(g > 4.0 * (1.0 - LIMIT_TOLERANCE), "{g}");
        assert!(limits.met(&flight(g, 0.0)), "{g}");
    }
}

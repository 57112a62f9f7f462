//! The optimizer's stages: fly the neutral curve, a local SQP from the original curve (the
//! paper's first stage), a global multi-start stage with a final polish, and re-fly every
//! result through the FMU for the report.

use std::sync::Arc;
use std::time::Instant;

use crate::fmu::{self, FlightSummary, Fmu};
use crate::formulation::{Formulation, Fourier, Vehicle};
use crate::pool::Pool;
use crate::sqp::{self, Evaluation, Problem, Settings};
use crate::variables::Value;

/// The objective the SQP minimizes: -apogee in units of 10 km, plus the path limits'
/// penalty.
struct Objective<'a> {
    form: &'a dyn Formulation,
    pool: &'a mut Pool,
    limits: PathLimits,
    /// d parameters / d z (`Formulation::jacobian`) when the SQP takes the FMU's gradients.
    jacobian: Option<Vec<Vec<f64>>>,
}

/// Where the SQP's gradient comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum Gradients {
    /// The FMU's sensitivities of h_max (`dh_max_d<parameter>`, one flight with
    /// `sensitivities` on per gradient) through the formulation's Jacobian.
    Fmu,
    /// Central differences, 2n flights per gradient, and why.
    CentralDifferences(String),
}

impl Gradients {
    /// How a run of `form` under `limits` with this FMU gets its gradients.
    pub fn choose(fmu: &Fmu, form: &dyn Formulation, limits: &PathLimits) -> Self {
        Self::choose_by(|name| fmu.has(&[name]), form, limits)
    }

    /// `choose` with `has` saying whether the FMU declares a variable.
    fn choose_by(has: impl Fn(&str) -> bool, form: &dyn Formulation, limits: &PathLimits) -> Self {
        // The penalty of the path limits is a function of g_load_max and q_max, for which
        // the FMU publishes no sensitivities: the whole objective's gradient is then taken
        // by central differences (mixing an exact apogee term with a differenced penalty
        // would cost the same 2n flights as differencing both).
        if limits.any() {
            return Self::CentralDifferences(
                "the path limits' penalty (--max-g-load, --max-q) depends on g_load_max and \
                 q_max, which have no gradient outputs"
                    .into(),
            );
        }
        if let Err(why) = form.jacobian() {
            return Self::CentralDifferences(why);
        }
        let mut needed = vec![fmu::SENSITIVITIES.to_string()];
        needed.extend(
            form.parameter_names()
                .iter()
                .map(|n| fmu::sensitivity_of(n)),
        );
        let missing: Vec<&str> = needed
            .iter()
            .map(String::as_str)
            .filter(|n| !has(n))
            .collect();
        match missing.as_slice() {
            [] => Self::Fmu,
            [one] => Self::CentralDifferences(format!("the FMU has no variable {one}")),
            [first, .., last] => Self::CentralDifferences(format!(
                "the FMU has no variables {first} .. {last} ({} of {})",
                missing.len(),
                needed.len()
            )),
        }
    }

    /// The JSON's name of the method.
    pub fn method(&self) -> &'static str {
        match self {
            Self::Fmu => "fmu sensitivities",
            Self::CentralDifferences(_) => "central differences",
        }
    }

    /// Why not the FMU's, for central differences.
    pub fn reason(&self) -> Option<&str> {
        match self {
            Self::Fmu => None,
            Self::CentralDifferences(why) => Some(why),
        }
    }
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

    /// One flight with sensitivities per point: the objective's gradient is -(d h_max / d
    /// parameters) J / APOGEE_UNIT, J the formulation's Jacobian (the path limits' penalty
    /// is not part of it: with limits set there are no FMU gradients, `Gradients::choose`).
    fn gradients(&mut self, zs: &[Vec<f64>]) -> Option<Vec<Evaluation>> {
        let jacobian = self.jacobian.as_ref()?;
        let batch: Vec<Vec<f64>> = zs.iter().map(|z| self.form.parameters(z)).collect();
        let flown = self.pool.fly_with_gradients(&batch);
        let evaluations = flown
            .into_iter()
            .zip(zs)
            .map(|(r, z)| match r {
                Ok((s, dh_dp)) => Evaluation {
                    f: -s.apogee_m / APOGEE_UNIT + self.limits.penalty(&s),
                    g: objective_gradient(&dh_dp, jacobian, z.len()),
                },
                Err(_) => Evaluation::failed(),
            })
            .collect();
        Some(evaluations)
    }

    fn constraints(&self, z: &[f64]) -> sqp::Constraints {
        self.form.constraints(z)
    }
}

/// The chain rule: d(-h_max / APOGEE_UNIT) / d z_j = -sum_i (d h_max / d p_i) J_ij /
/// APOGEE_UNIT, with J = d p / d z (`Formulation::jacobian`, one row per parameter) and
/// `dh_dp` in the parameters' order.
fn objective_gradient(dh_dp: &[f64], jacobian: &[Vec<f64>], n: usize) -> Vec<f64> {
    (0..n)
        .map(|j| {
            let dh_dz: f64 = dh_dp.iter().zip(jacobian).map(|(d, row)| d * row[j]).sum();
            -dh_dz / APOGEE_UNIT
        })
        .collect()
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
    /// Of `flights`, those flown with the FMU's sensitivities.
    pub gradient_flights: usize,
    pub wall_s: f64,
    /// Of `wall_s`, the time in FMU flights and in the QP solver.
    pub flight_s: f64,
    pub qp_s: f64,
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
    /// Every FMU flight of the run, the report's re-flights included.
    pub total_flights: usize,
    /// Of `total_flights`, those flown with the FMU's sensitivities.
    pub gradient_flights: usize,
    /// Where the SQP's gradients came from.
    pub gradients: Gradients,
    pub wall_s: f64,
    /// Of `wall_s`, the time in FMU flights (every pool's) and in the QP solver.
    pub flight_s: f64,
    pub qp_s: f64,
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
    spent: Spent,
    wall_s: f64,
) -> Result<Stage, String> {
    let flight = pool.fly(&[form.parameters(&z)]).remove(0)?;
    let curve = form.sampled(&z, FINE_GRID);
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
        flights: spent.flights,
        gradient_flights: spent.gradient_flights,
        wall_s,
        flight_s: spent.flight_s,
        qp_s: spent.qp_s,
        curve,
    })
}

/// What a stage spent: flights (and of them with sensitivities), time in flights and in the
/// QP solver.
#[derive(Clone, Copy, Debug, Default)]
struct Spent {
    flights: usize,
    gradient_flights: usize,
    flight_s: f64,
    qp_s: f64,
}

impl Spent {
    /// The pool's and the QP solver's totals now.
    fn now(pool: &Pool) -> Self {
        Self {
            flights: pool.flights(),
            gradient_flights: pool.gradient_flights(),
            flight_s: pool.flight_seconds(),
            qp_s: sqp::qp_seconds(),
        }
    }

    /// What was spent since `before`.
    fn since(pool: &Pool, before: Spent) -> Self {
        let now = Self::now(pool);
        Self {
            flights: now.flights - before.flights,
            gradient_flights: now.gradient_flights - before.gradient_flights,
            flight_s: now.flight_s - before.flight_s,
            qp_s: now.qp_s - before.qp_s,
        }
    }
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
    let qp_at_start = sqp::qp_seconds();
    let mut setup = form.setup();
    setup.push(("rel_tol".into(), FLIGHT_RTOL.into()));
    let setup = opts.setup(setup);
    let gradients = Gradients::choose(&fmu, form, &opts.limits);
    let (names, jacobian) = (form.parameter_names(), form.jacobian().ok());
    let (mut pool, jacobian) = match gradients {
        Gradients::Fmu => {
            let outputs = names.iter().map(|n| fmu::sensitivity_of(n)).collect();
            let pool = Pool::with_gradients(fmu.clone(), setup, names, outputs, opts.workers)?;
            (pool, jacobian)
        }
        Gradients::CentralDifferences(_) => {
            (Pool::new(fmu.clone(), setup, names, opts.workers)?, None)
        }
    };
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
        Spent::default(),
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
        jacobian,
    };

    // Stage 1: local SQP from the original curve (the neutral one unless given).
    let original = opts.original.clone().unwrap_or_else(|| form.neutral());
    let cons = form.constraints(&original);
    let z0 = sqp::project(&original, &cons)
        .map_err(|e| format!("the original curve cannot be made feasible: {e}"))?;
    if opts.original.is_some() {
        stages.push(describe(
            form,
            objective.pool,
            "original",
            original.clone(),
            Spent::default(),
            0.0,
        )?);
    }
    let (t, f0) = (Instant::now(), Spent::now(objective.pool));
    let local = sqp::minimize(&mut objective, z0, &settings);
    let flights = Spent::since(objective.pool, f0);
    stages.push(describe(
        form,
        objective.pool,
        "stage 1: local SQP",
        local.z.clone(),
        flights,
        t.elapsed().as_secs_f64(),
    )?);

    // Stage 2: multi-start, short SQP runs, then the best polished to convergence.
    let (t, f0) = (Instant::now(), Spent::now(objective.pool));
    let bar = progress(opts.starts as u64, opts.quiet, form.name());
    let quick = Settings {
        max_iterations: 40,
        ..Settings::default()
    };
    let mut best = local;
    for start in form.starts(opts.starts, opts.seed) {
        let cons = form.constraints(&start);
        if let Ok(z0) = sqp::project(&start, &cons) {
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
    let flights = Spent::since(objective.pool, f0);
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
        gradient_flights: pool.gradient_flights() + neutral_pool.gradient_flights(),
        gradients,
        stages,
        wall_s: started.elapsed().as_secs_f64(),
        flight_s: pool.flight_seconds() + neutral_pool.flight_seconds(),
        qp_s: sqp::qp_seconds() - qp_at_start,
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

    /// The gradient in z of -h_max / 1e4 from the FMU's d h_max / d parameters, against
    /// central differences of a made-up apogee through the formulation's `parameters`.
    #[test]
    fn the_chain_rule_takes_the_fmus_gradient_to_the_formulations_variables() {
        use crate::formulation::FreeTable;
        let v = Vehicle::PAPER;
        let fourier = Fourier::new(v, 2, false, None);
        let free = FreeTable {
            vehicle: v,
            nodes: 4,
            window: 12.0,
            peak: 7000.0,
        };
        // A smooth "apogee" of the parameters, and its gradient.
        let h = |p: &[f64]| -> f64 {
            p.iter()
                .enumerate()
                .map(|(i, x)| (i as f64 + 1.0) * 1e-3 * x + 1e-7 * x * x)
                .sum()
        };
        let dh = |p: &[f64]| -> Vec<f64> {
            p.iter()
                .enumerate()
                .map(|(i, x)| (i as f64 + 1.0) * 1e-3 + 2e-7 * x)
                .collect()
        };
        let cases: [(&dyn Formulation, Vec<f64>); 2] = [
            (&fourier, vec![1.0, 0.2, -0.1, 0.3, 0.05]),
            (&free, vec![1.2, 0.8, 0.3, 0.1]),
        ];
        for (form, z) in cases {
            let jac = form.jacobian().unwrap();
            let g = objective_gradient(&dh(&form.parameters(&z)), &jac, z.len());
            let f = |z: &[f64]| -h(&form.parameters(z)) / APOGEE_UNIT;
            for j in 0..z.len() {
                let (mut up, mut down) = (z.clone(), z.clone());
                up[j] += 1e-5;
                down[j] -= 1e-5;
                let fd = (f(&up) - f(&down)) / 2e-5;
                assert!(
                    (fd - g[j]).abs() < 1e-6 * fd.abs(),
                    "{}: {fd} vs {}",
                    form.name(),
                    g[j]
                );
            }
        }
    }

    /// The FMU's gradients where the formulation is linear in z, the FMU has the outputs and
    /// no path limit is set; central differences otherwise, with the reason.
    #[test]
    fn gradients_come_from_the_fmu_only_where_they_can() {
        use crate::formulation::DualThrust;
        let v = Vehicle::PAPER;
        let fourier = Fourier::new(v, 2, false, None);
        let all = |_: &str| true;
        let none = PathLimits::default();
        assert_eq!(Gradients::choose_by(all, &fourier, &none), Gradients::Fmu);
        let limited = PathLimits {
            max_g_load: Some(10.0),
            max_q_pa: None,
        };
        let why = Gradients::choose_by(all, &fourier, &limited);
        assert!(why.reason().unwrap().contains("--max-g-load"), "{why:?}");
        let dual = DualThrust {
            vehicle: v,
            peak: 7000.0,
        };
        let why = Gradients::choose_by(all, &dual, &none);
        assert!(why.reason().unwrap().contains("table_t"), "{why:?}");
        // An FMU without the outputs (or without the parameter that turns them on).
        let old = |n: &str| !n.starts_with("dh_max_d");
        let why = Gradients::choose_by(old, &fourier, &none);
        assert_eq!(
            why.reason(),
            Some("the FMU has no variables dh_max_da0 .. dh_max_db[2] (5 of 6)")
        );
        let why = Gradients::choose_by(|n| n != "sensitivities", &fourier, &none);
        assert_eq!(why.reason(), Some("the FMU has no variable sensitivities"));
        assert_eq!(why.method(), "central differences");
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

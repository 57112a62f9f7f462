//! The optimizer's stages: fly the neutral curve, a local SQP from the original curve (the
//! paper's first stage), a global multi-start stage with a final polish, and re-fly every
//! result through the FMU for the report.

use std::sync::Arc;
use std::time::Instant;

use crate::flight::FlightSummary;
use crate::fmu::{self, Fmu};
use crate::formulation::{Formulation, Fourier, Vehicle};
use crate::pool::Pool;
use crate::sqp::{self, Evaluation, Point, Problem, Settings};
use crate::variables::Value;

/// The problem the SQP solves: minimize -apogee in units of 10 km subject to the path
/// limits as nonlinear constraints c = value / limit - 1 <= 0.
struct Objective<'a> {
    form: &'a dyn Formulation,
    pool: &'a mut Pool,
    limits: PathLimits,
    /// d parameters / d z (`Formulation::jacobian`) when the SQP takes the FMU's gradients.
    jacobian: Option<Vec<Vec<f64>>>,
    /// Whether the flights with gradients also read the limits' sensitivities (else the SQP
    /// takes central differences of the limits at the points it accepts).
    limit_outputs: bool,
}

/// Where the SQP's gradients come from.
#[derive(Clone, Debug, PartialEq)]
pub enum Gradients {
    /// The FMU's sensitivities (`d<output>_d<parameter>`, one flight with `sensitivities` on
    /// per gradient) through the formulation's Jacobian.
    Fmu,
    /// Central differences, 2n flights per gradient, and why.
    CentralDifferences(String),
}

/// The FMU's output d `output` / d `parameter`: `dh_max_da0`, `dg_load_max_da[k]`,
/// `dq_max_dtable_F[k]`, ... (`fmu::sensitivity_of` for h_max).
pub fn sensitivity(output: &str, parameter: &str) -> String {
    format!("d{output}_d{parameter}")
}

/// The variables of `needed` that `has` lacks, said in a few words; None if none.
fn missing(has: &impl Fn(&str) -> bool, needed: &[String]) -> Option<String> {
    let missing: Vec<&str> = needed
        .iter()
        .map(String::as_str)
        .filter(|n| !has(n))
        .collect();
    match missing.as_slice() {
        [] => None,
        [one] => Some(format!("the FMU has no variable {one}")),
        [first, .., last] => Some(format!(
            "the FMU has no variables {first} .. {last} ({} of {})",
            missing.len(),
            needed.len()
        )),
    }
}

impl Gradients {
    /// How a run of `form` with this FMU gets the apogee's gradients.
    pub fn choose(fmu: &Fmu, form: &dyn Formulation) -> Self {
        Self::choose_by(|name| fmu.has(&[name]), form)
    }

    /// `choose` with `has` saying whether the FMU declares a variable.
    fn choose_by(has: impl Fn(&str) -> bool, form: &dyn Formulation) -> Self {
        if let Err(why) = form.jacobian() {
            return Self::CentralDifferences(why);
        }
        let mut needed = vec![fmu::SENSITIVITIES.to_string()];
        needed.extend(
            form.parameter_names()
                .iter()
                .map(|n| fmu::sensitivity_of(n)),
        );
        match missing(&has, &needed) {
            None => Self::Fmu,
            Some(why) => Self::CentralDifferences(why),
        }
    }

    /// How the path limits' gradients are had, given the apogee's (`objective`); None
    /// without limits. With the apogee's from the FMU, the limits' are the FMU's too where it
    /// has every output `d<output>_d<parameter>` of the limits set, else central
    /// differences of the limits at the points the SQP accepts; with the apogee's by central
    /// differences, the limits' come from the same flights.
    pub fn choose_limits(
        fmu: &Fmu,
        form: &dyn Formulation,
        limits: &PathLimits,
        objective: &Gradients,
    ) -> Option<Self> {
        Self::choose_limits_by(|name| fmu.has(&[name]), form, limits, objective)
    }

    fn choose_limits_by(
        has: impl Fn(&str) -> bool,
        form: &dyn Formulation,
        limits: &PathLimits,
        objective: &Gradients,
    ) -> Option<Self> {
        if !limits.any() {
            return None;
        }
        if let Self::CentralDifferences(_) = objective {
            return Some(Self::CentralDifferences(
                "from the same flights as the apogee's".into(),
            ));
        }
        let names = form.parameter_names();
        let needed: Vec<String> = limits
            .outputs()
            .iter()
            .flat_map(|(output, _)| names.iter().map(|p| sensitivity(output, p)))
            .collect();
        Some(match missing(&has, &needed) {
            None => Self::Fmu,
            Some(why) => Self::CentralDifferences(why),
        })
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
/// outputs `g_load_max` and `q_max`). The SQP takes each as the nonlinear constraint
/// value / limit - 1 <= 0, linearized at every iteration.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PathLimits {
    pub max_g_load: Option<f64>,
    pub max_q_pa: Option<f64>,
}

/// Relative excess over a limit that the report still counts as meeting it (0.1 %).
pub const LIMIT_TOLERANCE: f64 = 1e-3;
/// Relative excess under which the global stage counts an SQP run's end as meeting the
/// limits when it ranks the runs (a tenth of LIMIT_TOLERANCE: the runs end within a few
/// 1e-6 of an active limit, not always within the SQP's own 1e-6).
const RANK_TOLERANCE: f64 = 1e-4;

impl PathLimits {
    pub fn any(&self) -> bool {
        self.max_g_load.is_some() || self.max_q_pa.is_some()
    }

    /// (FMU output, limit) of the limits set, in the order of the SQP's constraints.
    pub fn outputs(&self) -> Vec<(&'static str, f64)> {
        let mut v = Vec::new();
        if let Some(g) = self.max_g_load {
            v.push(("g_load_max", g));
        }
        if let Some(q) = self.max_q_pa {
            v.push(("q_max", q));
        }
        v
    }

    /// The constraints value / limit - 1 of a flight, in `outputs`' order; None if the FMU
    /// does not report one of the values.
    pub fn constraints(&self, s: &FlightSummary) -> Option<Vec<f64>> {
        self.outputs()
            .into_iter()
            .map(|(output, limit)| {
                let value = match output {
                    "g_load_max" => s.g_load_max,
                    _ => s.q_max_pa,
                };
                value.map(|x| x / limit - 1.0)
            })
            .collect()
    }

    /// The largest relative excess of the flight over a limit (0 within them all; infinite
    /// when a value is not reported).
    pub fn excess(&self, s: &FlightSummary) -> f64 {
        match self.constraints(s) {
            Some(c) => c.into_iter().fold(0.0, f64::max),
            None => f64::INFINITY,
        }
    }

    /// Whether the flight stays within every limit (to LIMIT_TOLERANCE).
    pub fn met(&self, s: &FlightSummary) -> bool {
        self.excess(s) <= LIMIT_TOLERANCE
    }
}

const APOGEE_UNIT: f64 = 1e4;

/// Integrator tolerance of every flight the optimizer makes: the FMU's default. The free
/// formulation's optimum's apogee is then 17 um from its value at 1e-12 (the default rocket's
/// 1.4 um, `rel_tol`'s doc), and the sensitivities' own tolerance is 3e-3
/// (`tangent::tolerance`: the thrust derivatives within 5.4e-5 of the largest). It was 1e-9
/// until the flights' cost was most of the run's: at 1e-8 a flight with sensitivities takes
/// about 0.6 of its time at 1e-9, and the whole runs of issue 19's cases took 0.58 to 0.84 of
/// theirs, to the same optima within 3 mm; with two path limits active the multi-start can
/// end on another local optimum (`--max-g-load 20 --max-q 170000`: 12943.408 m against
/// 12944.371 m), docs/optimizer.md.
pub const FLIGHT_RTOL: f64 = 1e-8;

/// A flight whose apogee is below this did not leave the pad, m: a curve whose thrust at
/// ignition is below the weight ends at once (the FMU's apogee of its first instants, a
/// micrometre). Such a curve is no candidate: it has no gradient to climb out along, and
/// under path limits it would count as meeting them all.
pub const LIFT_OFF_M: f64 = 1.0;

impl Objective<'_> {
    fn point(&self, s: &FlightSummary) -> Point {
        match self.limits.constraints(s) {
            Some(c) if s.apogee_m >= LIFT_OFF_M => Point {
                f: -s.apogee_m / APOGEE_UNIT,
                c,
            },
            _ => Point::failed(),
        }
    }
}

impl Problem for Objective<'_> {
    fn nonlinear(&self) -> usize {
        self.limits.outputs().len()
    }

    fn values(&mut self, zs: &[Vec<f64>]) -> Vec<Point> {
        let batch: Vec<Vec<f64>> = zs.iter().map(|z| self.form.parameters(z)).collect();
        let flown = self.pool.fly(&batch);
        flown
            .into_iter()
            .map(|r| r.map_or_else(|_| Point::failed(), |s| self.point(&s)))
            .collect()
    }

    /// One flight with sensitivities per point: the objective's gradient is -(d h_max / d
    /// parameters) J / APOGEE_UNIT, J the formulation's Jacobian, and each limit's (d value
    /// / d parameters) J / limit where the flight reads the limits' sensitivities (else
    /// `dc` is left to the SQP's central differences).
    fn gradients(&mut self, zs: &[Vec<f64>]) -> Option<Vec<Evaluation>> {
        let jacobian = self.jacobian.as_ref()?;
        let batch: Vec<Vec<f64>> = zs.iter().map(|z| self.form.parameters(z)).collect();
        let flown = self.pool.fly_with_gradients(&batch);
        let p = self.form.parameter_names().len();
        let limits = self.limits.outputs();
        let evaluations = flown
            .into_iter()
            .zip(zs)
            .map(|(r, z)| match r {
                Ok((s, read)) => {
                    let point = self.point(&s);
                    if point.c.len() != limits.len() {
                        return Evaluation::failed();
                    }
                    let (dh, dlimits) = split_gradients(&read, p, limits.len());
                    let dc = if self.limit_outputs {
                        limits
                            .iter()
                            .zip(dlimits)
                            .map(|((_, limit), d)| chain_rule(d, jacobian, z.len(), 1.0 / limit))
                            .collect()
                    } else {
                        Vec::new()
                    };
                    Evaluation {
                        f: point.f,
                        g: chain_rule(dh, jacobian, z.len(), -1.0 / APOGEE_UNIT),
                        c: point.c,
                        dc,
                    }
                }
                Err(_) => Evaluation::failed(),
            })
            .collect();
        Some(evaluations)
    }

    fn constraints(&self, z: &[f64]) -> sqp::Constraints {
        self.form.constraints(z)
    }
}

/// The outputs a flight with sensitivities reads, in the order `split_gradients` takes them
/// apart: d h_max / d p for every parameter p, then for each limit set (in
/// `PathLimits::outputs`' order) d value / d p for every p.
fn gradient_outputs(names: &[String], limits: &PathLimits) -> Vec<String> {
    let mut outputs: Vec<String> = names.iter().map(|n| fmu::sensitivity_of(n)).collect();
    for (output, _) in limits.outputs() {
        outputs.extend(names.iter().map(|p| sensitivity(output, p)));
    }
    outputs
}

/// The values read for `gradient_outputs` of `p` parameters: the apogee's gradient and those
/// of the first `limits` limits (none where the flight read only the apogee's).
fn split_gradients(read: &[f64], p: usize, limits: usize) -> (&[f64], Vec<&[f64]>) {
    let (dh, rest) = read.split_at(p.min(read.len()));
    let dlimits = rest.chunks_exact(p.max(1)).take(limits).collect();
    (dh, dlimits)
}

/// The chain rule: d(scale y) / d z_j = scale sum_i (d y / d p_i) J_ij, with J = d p / d z
/// (`Formulation::jacobian`, one row per parameter) and `dy_dp` in the parameters' order
/// (the objective: y = h_max, scale -1 / APOGEE_UNIT; a limit: scale 1 / limit).
fn chain_rule(dy_dp: &[f64], jacobian: &[Vec<f64>], n: usize, scale: f64) -> Vec<f64> {
    (0..n)
        .map(|j| {
            let dy_dz: f64 = dy_dp.iter().zip(jacobian).map(|(d, row)| d * row[j]).sum();
            scale * dy_dz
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
    /// Where the SQP's gradients of the apogee came from...
    pub gradients: Gradients,
    /// ...and those of the path limits (None without limits).
    pub limit_gradients: Option<Gradients>,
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
    /// The best stage: of those that meet the path limits the highest apogee; if none
    /// does, the one that exceeds them least.
    pub fn best(&self) -> &Stage {
        let key = |s: &Stage| {
            let excess = self.limits.excess(&s.flight);
            let met = excess <= LIMIT_TOLERANCE;
            (met, if met { s.flight.apogee_m } else { -excess })
        };
        self.stages
            .iter()
            .max_by(|a, b| {
                let (a, b) = (key(a), key(b));
                a.0.cmp(&b.0).then(a.1.total_cmp(&b.1))
            })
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

    fn plus(self, other: Spent) -> Self {
        Self {
            flights: self.flights + other.flights,
            gradient_flights: self.gradient_flights + other.gradient_flights,
            flight_s: self.flight_s + other.flight_s,
            qp_s: self.qp_s + other.qp_s,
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

/// The multi-start's short SQP runs from `starts`, one after the other on `problem`, each
/// trying to beat the best of `first` and of the runs before it (`Settings::beat`, with the
/// quasi-Newton matrix started from `hessian`); the outcomes in the starts' order.
fn run_starts(
    problem: &mut dyn Problem,
    starts: &[&Vec<f64>],
    first: &sqp::Outcome,
    quick: &Settings,
    hessian: &nalgebra::DMatrix<f64>,
    bar: &indicatif::ProgressBar,
) -> Vec<sqp::Outcome> {
    let mut best = first.clone();
    let mut outcomes = Vec::with_capacity(starts.len());
    for z0 in starts {
        let run = Settings {
            beat: (best.violation() <= RANK_TOLERANCE).then_some(best.f),
            ..quick.clone()
        };
        let out = sqp::minimize_from(problem, (*z0).clone(), &run, Some(hessian));
        if out.better_than(&best, RANK_TOLERANCE) {
            best = out.clone();
        }
        outcomes.push(out);
        bar.inc(1);
    }
    outcomes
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
    let gradients = Gradients::choose(&fmu, form);
    let limit_gradients = Gradients::choose_limits(&fmu, form, &opts.limits, &gradients);
    let limit_outputs = limit_gradients == Some(Gradients::Fmu);
    let (names, jacobian) = (form.parameter_names(), form.jacobian().ok());
    let jacobian = jacobian.filter(|_| gradients == Gradients::Fmu);
    let outputs = (gradients == Gradients::Fmu).then(|| {
        let limits = if limit_outputs {
            opts.limits
        } else {
            PathLimits::default()
        };
        gradient_outputs(&names, &limits)
    });
    // A pool of `workers` workers (one on this thread), each with an instance (and one with
    // sensitivities when the SQP takes the FMU's gradients).
    let new_pool = |workers: usize| match &outputs {
        Some(outputs) => Pool::with_gradients(
            fmu.clone(),
            setup.clone(),
            names.clone(),
            outputs.clone(),
            workers,
        ),
        None => Pool::new(fmu.clone(), setup.clone(), names.clone(), workers),
    };
    let mut pool = new_pool(opts.workers)?;
    let mut stages = Vec::new();

    // The neutral curve, always flown as the one-term Fourier series.
    let neutral_form = Fourier::new(vehicle, 1, false, None);
    let mut neutral_setup = neutral_form.setup();
    neutral_setup.push(("rel_tol".into(), FLIGHT_RTOL.into()));
    let neutral_setup = opts.setup(neutral_setup);
    let mut neutral_pool = Pool::new(
        fmu.clone(),
        neutral_setup,
        neutral_form.parameter_names(),
        1,
    )?;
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
        limit_outputs,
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
        stall_tol: 1e-5,
        ..Settings::default()
    };
    let starts: Vec<Vec<f64>> = form
        .starts(opts.starts, opts.seed)
        .into_iter()
        .filter_map(|start| sqp::project(&start, &form.constraints(&start)).ok())
        .collect();
    // One lane of runs per worker, each lane on a pool of its own, taking every lanes-th start
    // and each run trying to beat the best of stage 1 and of its own lane's runs before it:
    // no lane waits for another, and the result does not depend on which finishes first.
    let lanes = opts.workers.clamp(1, starts.len().max(1));
    let local_hessian = local.hessian.clone();
    let mut best = local;
    // What the lanes' pools flew and their threads' QPs took (the main thread's own runs
    // count in its pool and clock).
    let mut spent_in_lanes = Spent::default();
    let outcomes: Vec<sqp::Outcome> = if lanes == 1 {
        let all: Vec<&Vec<f64>> = starts.iter().collect();
        run_starts(&mut objective, &all, &best, &quick, &local_hessian, &bar)
    } else {
        let (limits, limit_outputs) = (opts.limits, objective.limit_outputs);
        let (jacobian, first, quick, hessian, bar) =
            (&objective.jacobian, &best, &quick, &local_hessian, &bar);
        let new_pool = &new_pool;
        // Each lane makes its pool (a worker on its own thread: `Workers::start_on_caller`).
        type Lane = (Vec<sqp::Outcome>, Spent);
        let by_lane: Result<Vec<Lane>, String> = std::thread::scope(|scope| {
            let runs: Vec<_> = (0..lanes)
                .map(|i| {
                    let mine: Vec<&Vec<f64>> = starts.iter().skip(i).step_by(lanes).collect();
                    scope.spawn(move || -> Result<Lane, String> {
                        let mut pool = new_pool(1)?;
                        let mut lane = Objective {
                            form,
                            pool: &mut pool,
                            limits,
                            jacobian: jacobian.clone(),
                            limit_outputs,
                        };
                        let outs = run_starts(&mut lane, &mine, first, quick, hessian, bar);
                        // The pool is the lane's, and so is the thread's QP clock.
                        Ok((outs, Spent::now(&pool)))
                    })
                })
                .collect();
            runs.into_iter()
                .map(|h| {
                    h.join()
                        .map_err(|_| "a run of the multi-start stage panicked".to_string())?
                })
                .collect()
        });
        let by_lane = by_lane?;
        // Back into the starts' order: start k is lane k % lanes's (k / lanes)-th run.
        let mut by_lane: Vec<_> = by_lane
            .into_iter()
            .map(|(outs, spent)| {
                spent_in_lanes = spent_in_lanes.plus(spent);
                outs.into_iter()
            })
            .collect();
        (0..starts.len())
            .filter_map(|k| by_lane[k % lanes].next())
            .collect()
    };
    for out in outcomes {
        if out.better_than(&best, RANK_TOLERANCE) {
            best = out;
        }
    }
    bar.finish_and_clear();
    let polished = sqp::minimize(&mut objective, best.z.clone(), &settings);
    let best = if best.better_than(&polished, RANK_TOLERANCE) {
        best
    } else {
        polished
    };
    let flights = Spent::since(objective.pool, f0).plus(spent_in_lanes);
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
        total_flights: pool.flights() + neutral_pool.flights() + spent_in_lanes.flights,
        gradient_flights: pool.gradient_flights()
            + neutral_pool.gradient_flights()
            + spent_in_lanes.gradient_flights,
        gradients,
        limit_gradients,
        stages,
        wall_s: started.elapsed().as_secs_f64(),
        flight_s: pool.flight_seconds() + neutral_pool.flight_seconds() + spent_in_lanes.flight_s,
        qp_s: sqp::qp_seconds() - qp_at_start + spent_in_lanes.qp_s,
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
    fn the_limits_are_constraints_value_over_limit_less_one() {
        let l = PathLimits {
            max_g_load: Some(10.0),
            max_q_pa: Some(1e5),
        };
        assert_eq!(l.outputs(), vec![("g_load_max", 10.0), ("q_max", 1e5)]);
        let c = l.constraints(&flight(12.0, 0.5e5)).unwrap();
        assert!(
            (c[0] - 0.2).abs() < 1e-15 && (c[1] + 0.5).abs() < 1e-15,
            "{c:?}"
        );
        // Met within 0.1 %: 10.009 g is, 10.011 g is not.
        assert!(l.met(&flight(10.009, 1e5)));
        assert!(!l.met(&flight(10.011, 1e5)));
        assert!(!l.met(&flight(10.0, 1.002e5)));
        assert!((l.excess(&flight(10.0, 1.25e5)) - 0.25).abs() < 1e-15);
        assert_eq!(l.excess(&flight(5.0, 0.5e5)), 0.0);
        // An FMU that does not report the output cannot meet the limit.
        let unknown = FlightSummary::default();
        assert!(l.constraints(&unknown).is_none() && !l.met(&unknown));
        assert!(l.excess(&unknown).is_infinite());
        assert!(PathLimits::default().met(&unknown));
        // Only the limits set are constraints.
        let g_only = PathLimits {
            max_g_load: Some(20.0),
            max_q_pa: None,
        };
        assert_eq!(g_only.constraints(&flight(30.0, 1e9)), Some(vec![0.5]));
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
            let g = chain_rule(&dh(&form.parameters(&z)), &jac, z.len(), -1.0 / APOGEE_UNIT);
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
        assert_eq!(Gradients::choose_by(all, &fourier), Gradients::Fmu);
        let dual = DualThrust {
            vehicle: v,
            peak: 7000.0,
        };
        let why = Gradients::choose_by(all, &dual);
        assert!(why.reason().unwrap().contains("table_t"), "{why:?}");
        // An FMU without the outputs (or without the parameter that turns them on).
        let old = |n: &str| !n.starts_with("dh_max_d");
        let why = Gradients::choose_by(old, &fourier);
        assert_eq!(
            why.reason(),
            Some("the FMU has no variables dh_max_da0 .. dh_max_db[2] (5 of 6)")
        );
        let why = Gradients::choose_by(|n| n != "sensitivities", &fourier);
        assert_eq!(why.reason(), Some("the FMU has no variable sensitivities"));
        assert_eq!(why.method(), "central differences");
    }

    /// The limits' gradients: none without limits; the FMU's where it has every
    /// d<output>_d<parameter> of the limits set (`dg_load_max_da0`, `dq_max_db[2]`, ...),
    /// else central differences saying which it lacks; with the apogee's by central
    /// differences, from the same flights.
    #[test]
    fn the_limits_gradients_come_from_the_fmu_where_it_has_them() {
        let fourier = Fourier::new(Vehicle::PAPER, 2, false, None);
        let (g, q, both) = (
            PathLimits {
                max_g_load: Some(20.0),
                max_q_pa: None,
            },
            PathLimits {
                max_g_load: None,
                max_q_pa: Some(1.5e5),
            },
            PathLimits {
                max_g_load: Some(20.0),
                max_q_pa: Some(1.5e5),
            },
        );
        let fmu = Gradients::Fmu;
        let all = |_: &str| true;
        let choose = |has: &dyn Fn(&str) -> bool, l: &PathLimits| {
            Gradients::choose_limits_by(has, &fourier, l, &fmu)
        };
        assert_eq!(choose(&all, &PathLimits::default()), None);
        assert_eq!(choose(&all, &both), Some(Gradients::Fmu));
        // An FMU with the apogee's sensitivities only (the names the FMU will have).
        let apogee_only = |n: &str| !n.starts_with("dg_load_max_d") && !n.starts_with("dq_max_d");
        let why = choose(&apogee_only, &g).unwrap();
        assert_eq!(
            why.reason(),
            Some("the FMU has no variables dg_load_max_da0 .. dg_load_max_db[2] (5 of 5)")
        );
        // With g-load sensitivities but not q's: a g limit takes the FMU's, a q limit not.
        let no_q = |n: &str| !n.starts_with("dq_max_d");
        assert_eq!(choose(&no_q, &g), Some(Gradients::Fmu));
        let why = choose(&no_q, &both).unwrap();
        assert_eq!(
            why.reason(),
            Some("the FMU has no variables dq_max_da0 .. dq_max_db[2] (5 of 10)")
        );
        assert_eq!(
            choose(&no_q, &q).unwrap().reason(),
            Some("the FMU has no variables dq_max_da0 .. dq_max_db[2] (5 of 5)")
        );
        let cd = Gradients::CentralDifferences("no".into());
        let same = Gradients::choose_limits_by(all, &fourier, &g, &cd).unwrap();
        assert_eq!(same.reason(), Some("from the same flights as the apogee's"));
        assert_eq!(sensitivity("q_max", "table_F[3]"), "dq_max_dtable_F[3]");
        assert_eq!(sensitivity("h_max", "a0"), fmu::sensitivity_of("a0"));
    }

    /// What a flight with sensitivities reads and how it is taken apart: each output's value
    /// lands with its own parameter and quantity, for the apogee and each limit set.
    #[test]
    fn the_gradient_outputs_are_read_back_by_name() {
        let names: Vec<String> = ["a0", "a[1]", "b[1]"].map(String::from).to_vec();
        let both = PathLimits {
            max_g_load: Some(20.0),
            max_q_pa: Some(1.5e5),
        };
        let outputs = gradient_outputs(&names, &both);
        assert_eq!(outputs.len(), 9);
        // A made-up flight whose every output reads its own position in the list.
        let read: Vec<f64> = (0..outputs.len()).map(|k| k as f64).collect();
        let (dh, dlimits) = split_gradients(&read, names.len(), 2);
        let name_of = |x: f64| outputs[x as usize].as_str();
        assert_eq!(
            dh.iter().map(|x| name_of(*x)).collect::<Vec<_>>(),
            ["dh_max_da0", "dh_max_da[1]", "dh_max_db[1]"]
        );
        assert_eq!(dlimits.len(), 2);
        assert_eq!(name_of(dlimits[0][2]), "dg_load_max_db[1]");
        assert_eq!(name_of(dlimits[1][0]), "dq_max_da0");
        // Only q set: its family right after the apogee's.
        let q_only = PathLimits {
            max_g_load: None,
            max_q_pa: Some(1.5e5),
        };
        assert_eq!(gradient_outputs(&names, &q_only)[3], "dq_max_da0");
        // Without limits (or without their outputs) only the apogee's.
        let plain = gradient_outputs(&names, &PathLimits::default());
        assert_eq!(plain.len(), 3);
        let (dh, dlimits) = split_gradients(&read[..3], 3, 2);
        assert_eq!((dh.len(), dlimits.len()), (3, 0));
    }

    /// The limit as the SQP's constraint on a model problem shaped like the optimizer's:
    /// the objective wants x large, the "g-load" 5 x^2 is limited to 20: the optimum is
    /// x = 2 exactly, whether the "FMU" gives the limit's gradient or the SQP differences it.
    #[test]
    fn the_sqp_with_the_limit_as_a_constraint_stops_on_it() {
        struct Model {
            limits: PathLimits,
            exact: bool,
        }
        fn point(l: &PathLimits, x: f64) -> Point {
            Point {
                f: -0.05 * x,
                c: l.constraints(&flight(5.0 * x * x, 0.0)).unwrap(),
            }
        }
        impl Problem for Model {
            fn nonlinear(&self) -> usize {
                self.limits.outputs().len()
            }
            fn values(&mut self, zs: &[Vec<f64>]) -> Vec<Point> {
                zs.iter().map(|z| point(&self.limits, z[0])).collect()
            }
            fn gradients(&mut self, zs: &[Vec<f64>]) -> Option<Vec<Evaluation>> {
                let (l, exact) = (self.limits, self.exact);
                Some(
                    zs.iter()
                        .map(|z| {
                            let p = point(&l, z[0]);
                            // d(5 x^2 / 20 - 1) / dx
                            let dc = if exact {
                                vec![vec![0.5 * z[0]]]
                            } else {
                                vec![]
                            };
                            Evaluation {
                                f: p.f,
                                g: vec![-0.05],
                                c: p.c,
                                dc,
                            }
                        })
                        .collect(),
                )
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
            max_g_load: Some(20.0),
            max_q_pa: None,
        };
        for exact in [true, false] {
            for start in [0.5, 9.0] {
                let mut model = Model { limits, exact };
                let out = sqp::minimize(&mut model, vec![start], &Settings::default());
                assert!((out.z[0] - 2.0).abs() < 1e-7, "exact {exact}: {out:?}");
                assert!(limits.met(&flight(5.0 * out.z[0].powi(2), 0.0)));
            }
        }
    }
}

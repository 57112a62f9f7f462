//! Sequential quadratic programming for a smooth objective under linear constraints and a
//! few nonlinear inequalities, the shape of every formulation here: the fuel equality,
//! thrust bounds on a time grid and coefficient bounds are linear in the design variables;
//! the payload limits on the flight's largest g-load and dynamic pressure are not.
//!
//! Each iteration solves the QP  min 1/2 d'Bd + g'd  s.t. the linear constraints at z + d,
//! the nonlinear ones linearized at z (c_i(z) + dc_i(z) d <= 0) and a trust box
//! |d_i| <= delta, by the dense dual active-set method of `qp.rs` warm-started from the
//! previous iteration's active set; B is a damped BFGS approximation (Powell) of the
//! Hessian of the Lagrangian f + sum lambda_i c_i, lambda the QP's multipliers of the
//! linearized rows. Iterates stay feasible for the linear constraints, so the fuel equality
//! holds at every iterate to the QP's precision; the nonlinear ones are met in the limit.
//! Where their linearization cannot be met inside the trust box, the QP is solved in its
//! elastic form: each linearized row may be exceeded by t_i >= 0 at the price mu t_i. A
//! nonlinear constraint that is a maximum over the flight has kinks; each QP also carries
//! the linearizations of the peaks met near the iterate (`Bundle`).
//!
//! The line search is on the exact l1 merit function f + mu sum max(0, c_i) (just f without
//! nonlinear constraints), mu kept at least twice the largest multiplier so that the QP's
//! step descends it: the first of the steps 1, 1/2, 1/4 that passes the Armijo test.
//!
//! The gradients are the problem's own where it has them (`Problem::gradients`: the FMU's
//! sensitivities, one evaluation giving values and gradients), else central finite
//! differences evaluated as one parallel batch of 2n points. Without gradients the three
//! trials go out as one parallel batch (their cost is small beside the 2n of the gradient);
//! with them each trial is evaluated with its gradient, one after the other, stopping at the
//! first accepted: the same step is accepted, and the gradient the next iteration needs comes
//! with it, so an iteration that takes the full step costs one evaluation. A problem with
//! the objective's gradient but not the constraints' (an FMU without the limits'
//! sensitivities) leaves `Evaluation::dc` empty; the solver then differences the constraints
//! at the accepted point only.

use nalgebra::{DMatrix, DVector};

use crate::qp;

/// Linear constraints in the (scaled) design variables z.
#[derive(Clone, Debug, Default)]
pub struct Constraints {
    /// Rows a with a . z >= b.
    pub ineq: Vec<(Vec<f64>, f64)>,
    /// Rows c with c . z = d.
    pub eq: Vec<(Vec<f64>, f64)>,
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
}

impl Constraints {
    /// Largest violation at z (0 when feasible).
    pub fn violation(&self, z: &[f64]) -> f64 {
        let dot = |a: &[f64]| a.iter().zip(z).map(|(a, z)| a * z).sum::<f64>();
        let ineq = self.ineq.iter().map(|(a, b)| (b - dot(a)).max(0.0));
        let eq = self.eq.iter().map(|(c, d)| (dot(c) - d).abs());
        let bounds = z
            .iter()
            .zip(self.lower.iter().zip(&self.upper))
            .map(|(z, (lo, hi))| (lo - z).max(z - hi).max(0.0));
        ineq.chain(eq).chain(bounds).fold(0.0, f64::max)
    }
}

/// The objective and the nonlinear constraints c_i (met where c_i <= 0) at one point.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// `f64::INFINITY` when the evaluation failed.
    pub f: f64,
    /// One value per nonlinear constraint (`Problem::nonlinear`); empty when failed.
    pub c: Vec<f64>,
}

impl Point {
    /// A point of a problem without nonlinear constraints.
    pub fn objective(f: f64) -> Self {
        Self { f, c: Vec::new() }
    }

    pub fn failed() -> Self {
        Self::objective(f64::INFINITY)
    }
}

/// The objective, the nonlinear constraints and their gradients at one point.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// `f64::INFINITY` when the evaluation failed.
    pub f: f64,
    /// d f / d z; empty when the evaluation failed.
    pub g: Vec<f64>,
    /// The nonlinear constraints' values, as `Point::c`.
    pub c: Vec<f64>,
    /// Their gradients d c_i / d z, one row per constraint; empty when the problem leaves
    /// them to the solver's central differences.
    pub dc: Vec<Vec<f64>>,
}

impl Evaluation {
    pub fn failed() -> Self {
        Self {
            f: f64::INFINITY,
            g: Vec::new(),
            c: Vec::new(),
            dc: Vec::new(),
        }
    }
}

/// What the solver needs from a formulation.
pub trait Problem {
    /// How many nonlinear inequality constraints c_i(z) <= 0 the problem has.
    fn nonlinear(&self) -> usize {
        0
    }
    /// Objective values (to minimize) and nonlinear constraints of a batch of points,
    /// evaluated in parallel; a failed evaluation is `Point::failed`.
    fn values(&mut self, zs: &[Vec<f64>]) -> Vec<Point>;
    /// Values and exact gradients of a batch of points, or None when the problem has no
    /// gradients of its own (the solver then takes central differences of `values`). A
    /// problem answers None for every call or for none: the solver asks once, at the start.
    fn gradients(&mut self, _zs: &[Vec<f64>]) -> Option<Vec<Evaluation>> {
        None
    }
    /// The linear constraints to impose around z (a formulation may add points of its
    /// time grid where the current curve has its extremes).
    fn constraints(&self, z: &[f64]) -> Constraints;
}

#[derive(Clone, Debug)]
pub struct Settings {
    pub max_iterations: usize,
    /// Central-difference step in the scaled variables.
    pub fd_step: f64,
    /// The same for the nonlinear constraints where the problem gives only the objective's
    /// gradient (`Evaluation::dc` empty). Small: a constraint that is a maximum over time
    /// (the g-load's) has a kink where two of its peaks are equal, which a constrained
    /// optimum seeks out; a difference across the kink sees the average of the peaks'
    /// slopes, and steps shorter than the difference step cannot then tell which peak they
    /// raise (the iteration stalls on that scale). The FMU's g_load_max at the optimizer's
    /// tolerance is smooth enough for it: its differences over steps of 1e-7 in z are
    /// linear to four digits (the paper's case under `--max-g-load 20`).
    pub constraint_fd_step: f64,
    /// A nonlinear constraint at least this far below its bound (c_i < -inactive) is not
    /// differenced (see `constraint_gradients`).
    pub inactive: f64,
    /// Stop when the merit function improves by less than this over an iteration...
    pub f_tol: f64,
    /// ...and the step is shorter than this (infinity norm, scaled variables); or when the
    /// merit function improves by less than `stall_tol` over three iterations, whatever the
    /// steps (a Fourier curve's points of extremes move with it, and near the optimum its
    /// steps keep reshaping the low plateau for improvements far below the flights' own
    /// accuracy).
    pub step_tol: f64,
    pub stall_tol: f64,
    pub trust_initial: f64,
    pub trust_max: f64,
    /// The merit function's weight of the nonlinear constraints' violation at the start (it
    /// grows to twice the largest multiplier where that is more).
    pub penalty: f64,
    /// Largest c_i at which a point counts as meeting the nonlinear constraints.
    pub c_tol: f64,
    /// An objective value to beat (the best of the multi-start's runs so far): a run that
    /// meets the constraints and, at the pace of its last three iterations, could not reach
    /// it within `max_iterations` stops there.
    pub beat: Option<f64>,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            max_iterations: 200,
            fd_step: 1e-4,
            constraint_fd_step: 1e-7,
            inactive: 0.1,
            f_tol: 1e-9,
            step_tol: 1e-6,
            stall_tol: 1e-7,
            trust_initial: 0.1,
            trust_max: 1.0,
            penalty: 0.1,
            c_tol: 1e-6,
            beat: None,
        }
    }
}

#[derive(Clone, Debug)]
pub struct Outcome {
    pub z: Vec<f64>,
    pub f: f64,
    /// The nonlinear constraints at z.
    pub c: Vec<f64>,
    pub iterations: usize,
    /// The quasi-Newton matrix at the end (of the Lagrangian's Hessian, scaled variables).
    pub hessian: DMatrix<f64>,
}

impl Outcome {
    /// The largest violation of the nonlinear constraints (0 when met; infinite when the
    /// point could not be evaluated).
    pub fn violation(&self) -> f64 {
        if !self.f.is_finite() {
            return f64::INFINITY;
        }
        self.c.iter().fold(0.0, |m, c| m.max(*c))
    }

    /// Whether this is a better answer than `other`: meeting the nonlinear constraints (to
    /// `c_tol`) first, then the lower objective, and between two that do not meet them the
    /// smaller violation.
    pub fn better_than(&self, other: &Outcome, c_tol: f64) -> bool {
        let (a, b) = (self.violation(), other.violation());
        match (a <= c_tol, b <= c_tol) {
            (true, false) => true,
            (false, true) => false,
            (true, true) => self.f < other.f,
            (false, false) => a < b || (a == b && self.f < other.f),
        }
    }
}

thread_local! {
    /// Time this thread has spent in the QP solver, s.
    static QP_SECONDS: std::cell::Cell<f64> = const { std::cell::Cell::new(0.0) };
}

/// Time this thread has spent in the QP solver so far, s (the reports' `qp_s`).
pub fn qp_seconds() -> f64 {
    QP_SECONDS.with(|c| c.get())
}

/// The box on the step d: the bounds at z, within the trust radius; with `keep_zero` it
/// always contains 0 (a variable outside its bounds is not pulled back: the SQP's iterates
/// are feasible, and a bound that moved is the formulation's concern); without it the box
/// is the bounds' own (for [`project`]).
fn step_box(cons: &Constraints, z: &[f64], trust: f64, keep_zero: bool) -> (Vec<f64>, Vec<f64>) {
    let (mut lower, mut upper) = (Vec::with_capacity(z.len()), Vec::with_capacity(z.len()));
    for (i, z) in z.iter().enumerate() {
        let (up, down) = (
            (cons.upper[i] - z).min(trust),
            (z - cons.lower[i]).min(trust),
        );
        if keep_zero {
            upper.push(up.max(0.0));
            lower.push(-down.max(0.0));
        } else {
            upper.push(up);
            lower.push(-down);
        }
    }
    (lower, upper)
}

/// The step QP: min 1/2 d'Pd + q'd subject to the linear constraints at z + d, the rows
/// `extra` (a . d >= b, the linearized nonlinear constraints) and the box of [`step_box`],
/// warm-started from `warm`; its time is added to [`qp_seconds`]. The multipliers of
/// `extra` are the solution's `ineq[cons.ineq.len()..]`.
#[allow(clippy::too_many_arguments)]
fn solve_qp(
    p: &DMatrix<f64>,
    q: &[f64],
    cons: &Constraints,
    z: &[f64],
    trust: f64,
    keep_zero: bool,
    extra: &[(Vec<f64>, f64)],
    warm: &[qp::Constraint],
) -> Result<qp::Solution, qp::QpError> {
    let started = std::time::Instant::now();
    let dot = |a: &[f64]| a.iter().zip(z).map(|(a, z)| a * z).sum::<f64>();
    let eq: Vec<qp::Row> = cons
        .eq
        .iter()
        .map(|(c, d)| qp::Row {
            a: c,
            b: d - dot(c),
        })
        .collect();
    let ineq: Vec<qp::Row> = cons
        .ineq
        .iter()
        .map(|(a, b)| qp::Row { a, b: b - dot(a) })
        .chain(extra.iter().map(|(a, b)| qp::Row { a, b: *b }))
        .collect();
    let (lower, upper) = step_box(cons, z, trust, keep_zero);
    let solution = qp::solve(
        &qp::Qp {
            hessian: p,
            linear: q,
            eq: &eq,
            ineq: &ineq,
            lower: &lower,
            upper: &upper,
        },
        warm,
    );
    QP_SECONDS.with(|c| c.set(c.get() + started.elapsed().as_secs_f64()));
    solution
}

/// The step QP in its elastic form, for linearized rows that cannot all be met: variables
/// (d, t), t_i >= 0 the excess allowed over the rows of nonlinear constraint i (each row
/// a . d >= b of `extra` whose `owner` is i becomes a . d + t_i >= b), at the cost mu t_i
/// (and a small 1/2 eps t_i^2, which keeps the Hessian positive definite). Returns d and
/// the multipliers of `extra`.
#[allow(clippy::too_many_arguments)]
fn solve_elastic_qp(
    p: &DMatrix<f64>,
    q: &[f64],
    cons: &Constraints,
    z: &[f64],
    trust: f64,
    extra: &[(Vec<f64>, f64)],
    owner: &[usize],
    m: usize,
    mu: f64,
    warm: &[qp::Constraint],
) -> Result<(Vec<f64>, Vec<f64>), qp::QpError> {
    let started = std::time::Instant::now();
    let n = z.len();
    let dot = |a: &[f64]| a.iter().zip(z).map(|(a, z)| a * z).sum::<f64>();
    let padded = |a: &[f64], tail: Option<usize>| -> Vec<f64> {
        let mut row = a.to_vec();
        row.extend((0..m).map(|i| if Some(i) == tail { 1.0 } else { 0.0 }));
        row
    };
    let eq_rows: Vec<(Vec<f64>, f64)> = cons
        .eq
        .iter()
        .map(|(c, d)| (padded(c, None), d - dot(c)))
        .collect();
    let ineq_rows: Vec<(Vec<f64>, f64)> = cons
        .ineq
        .iter()
        .map(|(a, b)| (padded(a, None), b - dot(a)))
        .chain(
            extra
                .iter()
                .zip(owner)
                .map(|((a, b), i)| (padded(a, Some(*i)), *b)),
        )
        .collect();
    let mean_diagonal = (0..n).map(|i| p[(i, i)]).sum::<f64>() / n as f64;
    let eps = 1e-6 * mean_diagonal;
    let hessian = DMatrix::from_fn(n + m, n + m, |i, j| match (i < n, j < n) {
        (true, true) => p[(i, j)],
        _ if i == j => eps,
        _ => 0.0,
    });
    let mut linear = q.to_vec();
    linear.extend(std::iter::repeat_n(mu, m));
    let (mut lower, mut upper) = step_box(cons, z, trust, true);
    lower.extend(std::iter::repeat_n(0.0, m));
    upper.extend(std::iter::repeat_n(f64::INFINITY, m));
    let eq: Vec<qp::Row> = eq_rows.iter().map(|(a, b)| qp::Row { a, b: *b }).collect();
    let ineq: Vec<qp::Row> = ineq_rows
        .iter()
        .map(|(a, b)| qp::Row { a, b: *b })
        .collect();
    let solution = qp::solve(
        &qp::Qp {
            hessian: &hessian,
            linear: &linear,
            eq: &eq,
            ineq: &ineq,
            lower: &lower,
            upper: &upper,
        },
        warm,
    );
    QP_SECONDS.with(|c| c.set(c.get() + started.elapsed().as_secs_f64()));
    let s = solution?;
    let lambda = s.ineq[cons.ineq.len()..].to_vec();
    Ok((s.x[..n].to_vec(), lambda))
}

/// The feasible point nearest to z (used to start from an arbitrary guess).
pub fn project(z: &[f64], cons: &Constraints) -> Result<Vec<f64>, qp::QpError> {
    let n = z.len();
    let d = solve_qp(
        &DMatrix::identity(n, n),
        &vec![0.0; n],
        cons,
        z,
        f64::INFINITY,
        false,
        &[],
        &[],
    )?
    .x;
    Ok(z.iter().zip(&d).map(|(z, d)| z + d).collect())
}

/// Central differences of `values` at z, 2n points in one batch: the objective's gradient
/// and the nonlinear constraints' (m rows).
fn fd_gradients(
    problem: &mut dyn Problem,
    z: &[f64],
    h: f64,
    m: usize,
) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = z.len();
    let mut points = Vec::with_capacity(2 * n);
    for i in 0..n {
        for sign in [1.0, -1.0] {
            let mut p = z.to_vec();
            p[i] += sign * h;
            points.push(p);
        }
    }
    let v = problem.values(&points);
    let g = (0..n)
        .map(|i| (v[2 * i].f - v[2 * i + 1].f) / (2.0 * h))
        .collect();
    // A failed point has no constraint values: its quotients are not numbers, which the QP
    // refuses (and the solver stops).
    let c = |k: usize, j: usize| v[k].c.get(j).copied().unwrap_or(f64::NAN);
    let dc = (0..m)
        .map(|j| {
            (0..n)
                .map(|i| (c(2 * i, j) - c(2 * i + 1, j)) / (2.0 * h))
                .collect()
        })
        .collect();
    (g, dc)
}

/// A linearization of one nonlinear constraint at a point where its gradient is known.
///
/// The payload limits are maxima over the flight (`g_load_max`): at a constrained optimum
/// several peaks of the g-load touch the limit, and the maximum has a kink there, its
/// gradient that of whichever peak is the highest. One linearization then models only one
/// peak, and the step it allows raises another: steps are rejected and shrink. So the QP
/// also keeps, for each constraint, linearizations taken at earlier points near the
/// iterate (a bundle, as in the bundle methods of nonsmooth optimization), one per peak
/// seen: a linearization whose gradient is (nearly) parallel to a kept one's is of the same
/// peak and replaces it. Together they model the maximum of the peaks.
#[derive(Clone, Debug)]
struct Piece {
    z: Vec<f64>,
    c: f64,
    dc: Vec<f64>,
}

/// Pieces kept per constraint besides the iterate's own.
const BUNDLE: usize = 16;
/// Those within this many trust radii of the iterate enter its QP.
const BUNDLE_RADIUS: f64 = 10.0;
/// Two gradients whose cosine exceeds this are of the same peak.
const SAME_PIECE: f64 = 0.999;

impl Piece {
    /// The row of the QP at z, where the constraint is `c_here`: c + dc (z - z_piece) +
    /// dc d <= 0 as -dc d >= c + dc (z - z_piece). A piece above c_here at z itself (a
    /// piece cannot exceed the maximum: its curvature since it was taken) is lowered to
    /// it, so that the model at z is the constraint's value there and the QP's step
    /// descends the merit function.
    fn row(&self, z: &[f64], c_here: f64) -> (Vec<f64>, f64) {
        let moved: f64 = self
            .dc
            .iter()
            .zip(z.iter().zip(&self.z))
            .map(|(d, (a, b))| d * (a - b))
            .sum();
        (
            self.dc.iter().map(|x| -x).collect(),
            (self.c + moved).min(c_here),
        )
    }

    fn distance(&self, z: &[f64]) -> f64 {
        z.iter()
            .zip(&self.z)
            .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()))
    }
}

/// The pieces of each nonlinear constraint.
struct Bundle(Vec<std::collections::VecDeque<Piece>>);

impl Bundle {
    fn new(m: usize) -> Self {
        Self(vec![std::collections::VecDeque::new(); m])
    }

    /// Keep the linearizations at z (c and dc of every constraint), each replacing a kept
    /// piece of the same peak, else the oldest once BUNDLE are kept.
    fn remember(&mut self, z: &[f64], c: &[f64], dc: &[Vec<f64>]) {
        if c.len() != self.0.len() || dc.len() != self.0.len() {
            return;
        }
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        for ((pieces, c), dc) in self.0.iter_mut().zip(c).zip(dc) {
            if !c.is_finite() || dc.iter().any(|x| !x.is_finite()) || norm(dc) == 0.0 {
                continue;
            }
            let same = pieces.iter().position(|p| {
                let dot: f64 = p.dc.iter().zip(dc).map(|(a, b)| a * b).sum();
                dot > SAME_PIECE * norm(&p.dc) * norm(dc)
            });
            if let Some(k) = same {
                pieces.remove(k);
            } else if pieces.len() == BUNDLE {
                pieces.pop_front();
            }
            pieces.push_back(Piece {
                z: z.to_vec(),
                c: *c,
                dc: dc.clone(),
            });
        }
    }

    /// The QP's rows at z (constraint values `c`, gradients `dc` there): each constraint's
    /// own linearization, then its pieces within `radius`; with the constraint of each row.
    fn rows(
        &self,
        z: &[f64],
        c: &[f64],
        dc: &[Vec<f64>],
        radius: f64,
    ) -> (Vec<(Vec<f64>, f64)>, Vec<usize>) {
        let (mut rows, mut owner) = (Vec::new(), Vec::new());
        for (i, pieces) in self.0.iter().enumerate() {
            rows.push((dc[i].iter().map(|x| -x).collect(), c[i]));
            owner.push(i);
            for p in pieces.iter().filter(|p| p.distance(z) <= radius) {
                rows.push(p.row(z, c[i]));
                owner.push(i);
            }
        }
        (rows, owner)
    }
}

/// The nonlinear constraints' gradients at z, where the problem leaves them to the solver:
/// central differences with `Settings::constraint_fd_step`, or none (zero rows, which the
/// QP passes over) while every constraint is at least `Settings::inactive` below its bound.
/// A step that then breaks one is seen at its trial point, which is differenced then.
fn constraint_gradients(
    problem: &mut dyn Problem,
    z: &[f64],
    c: &[f64],
    s: &Settings,
) -> Vec<Vec<f64>> {
    if c.iter().all(|c| *c < -s.inactive) {
        return vec![vec![0.0; z.len()]; c.len()];
    }
    fd_gradients(problem, z, s.constraint_fd_step, c.len()).1
}

/// The l1 merit function: f + mu sum max(0, c_i).
fn merit(f: f64, c: &[f64], mu: f64) -> f64 {
    f + mu * c.iter().map(|c| c.max(0.0)).sum::<f64>()
}

/// The gradient of the Lagrangian f + sum lambda_i c_i.
fn lagrangian_gradient(g: &[f64], dc: &[Vec<f64>], lambda: &[f64]) -> Vec<f64> {
    let mut out = g.to_vec();
    for (row, l) in dc.iter().zip(lambda) {
        for (o, d) in out.iter_mut().zip(row) {
            *o += l * d;
        }
    }
    out
}

/// f, c and their gradients at z: the problem's own (`exact`; the constraints' differenced
/// where it leaves them), else central differences.
fn evaluate(
    problem: &mut dyn Problem,
    z: &[f64],
    exact: bool,
    s: &Settings,
    m: usize,
) -> Evaluation {
    let point = [z.to_vec()];
    if exact {
        let mut e = match problem.gradients(&point) {
            Some(mut e) => e.remove(0),
            None => Evaluation::failed(),
        };
        if e.g.len() == z.len() && e.c.len() == m && e.dc.len() != m {
            e.dc = constraint_gradients(problem, z, &e.c, s);
        }
        return e;
    }
    let p = problem.values(&point).remove(0);
    if !p.f.is_finite() {
        return Evaluation::failed();
    }
    let (g, dc) = fd_gradients(problem, z, s.fd_step, m);
    Evaluation {
        f: p.f,
        g,
        c: p.c,
        dc,
    }
}

/// Iterations over which `Settings::stall_tol` is judged.
const STALL: usize = 3;

/// The largest violation of the linear constraints that counts as meeting them.
const LINEAR_TOL: f64 = 1e-9;
/// The largest weight the elastic QP gives the nonlinear constraints' excess.
const PENALTY_MAX: f64 = 1e4;

/// Minimize from a z0 feasible for the linear constraints.
pub fn minimize(problem: &mut dyn Problem, z0: Vec<f64>, s: &Settings) -> Outcome {
    minimize_from(problem, z0, s, None)
}

/// `minimize` with the quasi-Newton matrix started from `hessian` (another run's final
/// `Outcome::hessian` on the same problem: the multi-start stage's runs begin with what the
/// first run learnt of the curvature) instead of the identity.
pub fn minimize_from(
    problem: &mut dyn Problem,
    z0: Vec<f64>,
    s: &Settings,
    hessian: Option<&DMatrix<f64>>,
) -> Outcome {
    let n = z0.len();
    let m = problem.nonlinear();
    let mut z = z0;
    // Exact gradients if the problem has them (one evaluation gives f, c and their
    // gradients), else f and c and central differences.
    let (exact, mut at) = match problem.gradients(std::slice::from_ref(&z)) {
        Some(mut e) => (true, e.remove(0)),
        None => (false, Evaluation::failed()),
    };
    if !exact {
        at = evaluate(problem, &z, false, s, m);
    } else if at.g.len() == n && at.c.len() == m && at.dc.len() != m {
        at.dc = constraint_gradients(problem, &z, &at.c, s);
    }
    let mut b = match hessian {
        Some(h) if h.nrows() == n && h.ncols() == n => h.clone(),
        _ => DMatrix::<f64>::identity(n, n),
    };
    let mut trust = s.trust_initial;
    let mut mu = s.penalty;
    let mut iterations = 0;
    let mut active: Vec<qp::Constraint> = Vec::new();
    let mut restored = 0;
    // The merit's improvements over the last STALL iterations.
    let mut recent = [f64::INFINITY; STALL];
    let mut bundle = Bundle::new(m);
    // A failed evaluation at the start has no gradient: nothing to descend along.
    while iterations < s.max_iterations && at.g.len() == n && at.c.len() == m {
        iterations += 1;
        let cons = problem.constraints(&z);
        // The linearized constraints, c_i + dc_i d <= 0 as rows -dc_i d >= c_i, at z and at
        // the bundle's pieces near it; `owner` says whose constraint each row is.
        let (rows, owner) = bundle.rows(&z, &at.c, &at.dc, BUNDLE_RADIUS * trust);
        // The linearized constraints' value at a step: the largest row of each.
        let model = |d: &[f64]| -> Vec<f64> {
            let mut model = vec![f64::NEG_INFINITY; m];
            for ((a, rhs), i) in rows.iter().zip(&owner) {
                let a_d: f64 = a.iter().zip(d).map(|(a, b)| a * b).sum();
                model[*i] = model[*i].max(rhs - a_d);
            }
            model
        };
        let excess = |c: &[f64]| c.iter().map(|c| c.max(0.0)).sum::<f64>();
        let mut solved = solve_qp(&b, &at.g, &cons, &z, trust, true, &rows, &active);
        if solved == Err(qp::QpError::NotConvex) {
            // The quasi-Newton matrix has lost its conditioning: start it afresh.
            b = DMatrix::identity(n, n);
            solved = solve_qp(&b, &at.g, &cons, &z, trust, true, &rows, &active);
        }
        let step = match solved {
            Ok(step) => {
                active = step.active;
                Ok((step.x, step.ineq[cons.ineq.len()..].to_vec(), false))
            }
            Err(qp::QpError::Infeasible(_)) if m > 0 => {
                // Elastic, its weight raised tenfold until the step removes at least a
                // tenth of the linearized excess (or there is none to remove).
                let now = excess(&at.c);
                let mut weight = mu;
                loop {
                    let e = solve_elastic_qp(
                        &b, &at.g, &cons, &z, trust, &rows, &owner, m, weight, &active,
                    );
                    match e {
                        Ok((d, _)) if excess(&model(&d)) > 0.9 * now && weight < PENALTY_MAX => {
                            weight *= 10.0;
                        }
                        Ok((d, lambda)) => {
                            mu = weight;
                            break Ok((d, lambda, true));
                        }
                        Err(e) => break Err(e),
                    }
                }
            }
            Err(e) => Err(e),
        };
        let (d, lambda, elastic) = match step {
            Ok(step) => step,
            // The linear constraints may move with z (a formulation's points at the
            // curve's extremes) and leave z outside them, by more than a short step can
            // mend: back onto them, and on from there.
            Err(qp::QpError::Infeasible(_)) if cons.violation(&z) > LINEAR_TOL && restored < 5 => {
                restored += 1;
                let Ok(p) = project(&z, &cons) else { break };
                let e = evaluate(problem, &p, exact, s, m);
                if e.g.len() != n || e.c.len() != m {
                    break;
                }
                (z, at) = (p, e);
                continue;
            }
            Err(_) => break,
        };
        restored = 0;
        let d_norm = d.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        // A short step ends the iteration where the point meets the nonlinear constraints;
        // where it does not, the short step is what closes the gap (to far below step_tol).
        let met = at.c.iter().all(|c| *c <= s.c_tol);
        if d_norm < s.step_tol && (met || d_norm < 1e-3 * s.step_tol) {
            break;
        }
        // Each constraint's multiplier: the sum over its rows.
        let mut lambda_of = vec![0.0; m];
        for (l, i) in lambda.iter().zip(&owner) {
            lambda_of[*i] += l;
        }
        // (The elastic QP's multipliers are at most its weight, which mu already is.)
        if !elastic {
            mu = lambda_of.iter().fold(mu, |mu, l| mu.max(2.0 * l));
        }
        // The merit function's derivative along d: the objective's, and the violation of
        // the linearized constraints (their largest row each) at the step against that at z.
        let linearized = excess(&model(&d)) - excess(&at.c);
        let slope: f64 = at.g.iter().zip(&d).map(|(g, d)| g * d).sum::<f64>() + mu * linearized;
        let phi = merit(at.f, &at.c, mu);
        // The full step and two shorter ones; the first that decreases the merit enough is
        // taken.
        let alphas = [1.0, 0.5, 0.25];
        let trial =
            |k: usize| -> Vec<f64> { z.iter().zip(&d).map(|(z, d)| z + alphas[k] * d).collect() };
        // Where z is outside its own linear constraints (points of a formulation that move
        // with z: the extremes of its curve), the step also brings it back onto them, which
        // may cost merit: the cost the QP's model predicts (its slope) is then allowed, twice
        // over for the curvature.
        let restoring = if cons.violation(&z) > LINEAR_TOL {
            2.0 * slope.max(0.0)
        } else {
            0.0
        };
        let passes = |k: usize, f: f64, c: &[f64]| {
            f.is_finite()
                && c.len() == m
                && merit(f, c, mu) <= phi + restoring + 1e-4 * alphas[k] * slope.min(0.0)
        };
        let mut rejected = Vec::new();
        let accepted = if exact {
            // One at a time, each with its gradient: the first accepted is the batch's.
            let mut found = None;
            for k in 0..alphas.len() {
                let z_k = trial(k);
                let e = match problem.gradients(std::slice::from_ref(&z_k)) {
                    Some(mut e) => e.remove(0),
                    None => Evaluation::failed(),
                };
                if passes(k, e.f, &e.c) && e.g.len() == n {
                    found = Some((k, z_k, e));
                    break;
                }
                // A rejected trial's linearization still models the constraints there: where
                // a constraint rose above its value at z (another peak of a maximum took
                // over), the bundle takes it, differenced if the problem left that to us.
                let rose = (0..m).any(|i| e.c.get(i).is_some_and(|c| *c > at.c[i].max(0.0)));
                if e.f.is_finite() && e.c.len() == m && rose {
                    let dc = if e.dc.len() == m {
                        e.dc
                    } else {
                        constraint_gradients(problem, &z_k, &e.c, s)
                    };
                    rejected.push((z_k, e.c, dc));
                }
            }
            found.map(|(k, z_k, mut e)| {
                if e.dc.len() != m {
                    e.dc = constraint_gradients(problem, &z_k, &e.c, s);
                }
                (k, z_k, e)
            })
        } else {
            // As one parallel batch; the gradients at the accepted point afterwards.
            let trials: Vec<Vec<f64>> = (0..alphas.len()).map(trial).collect();
            let values = problem.values(&trials);
            (0..alphas.len())
                .find(|&k| passes(k, values[k].f, &values[k].c))
                .map(|k| {
                    let (g, dc) = fd_gradients(problem, &trials[k], s.fd_step, m);
                    let p = values[k].clone();
                    (
                        k,
                        trials[k].clone(),
                        Evaluation {
                            f: p.f,
                            g,
                            c: p.c,
                            dc,
                        },
                    )
                })
        };
        for (z_k, c, dc) in rejected {
            bundle.remember(&z_k, &c, &dc);
        }
        let Some((k, z_new, new)) = accepted else {
            trust *= 0.25;
            if trust < s.step_tol {
                break;
            }
            continue;
        };
        let alpha = alphas[k];
        let (gl, gl_new) = (
            lagrangian_gradient(&at.g, &at.dc, &lambda_of),
            lagrangian_gradient(&new.g, &new.dc, &lambda_of),
        );
        if iterations == 1 && hessian.is_none() {
            scale_to_curvature(&mut b, &z, &z_new, &gl, &gl_new);
        }
        bfgs_update(&mut b, &z, &z_new, &gl, &gl_new);
        trust = if alpha == 1.0 && d_norm >= 0.99 * trust {
            (2.0 * trust).min(s.trust_max)
        } else {
            (alpha * d_norm).max(trust * 0.5).max(s.step_tol)
        };
        let improvement = phi - merit(new.f, &new.c, mu);
        recent.rotate_left(1);
        recent[STALL - 1] = improvement;
        bundle.remember(&z, &at.c, &at.dc);
        z = z_new;
        at = new;
        let met = at.c.iter().all(|c| *c <= s.c_tol);
        let stalled = recent.iter().sum::<f64>() < s.stall_tol;
        if met && (stalled || improvement.abs() < s.f_tol && alpha * d_norm < 1e3 * s.step_tol) {
            break;
        }
        // A run that cannot reach `Settings::beat` in the iterations left, at the pace of its
        // last few (which slows as it converges), would lose to it anyway.
        if let (Some(beat), true, true) = (s.beat, met, iterations >= 2 * STALL) {
            let pace = recent.iter().sum::<f64>() / STALL as f64;
            let left = s.max_iterations.saturating_sub(iterations) as f64;
            if at.f - beat > pace * left {
                break;
            }
        }
    }
    let (mut f, mut c) = (at.f, at.c);
    // The constraints of a formulation may move with z (points where the curve has its
    // extremes): make sure the final point satisfies those of its own.
    for _ in 0..5 {
        let cons = problem.constraints(&z);
        if cons.violation(&z) <= 1e-9 {
            break;
        }
        match project(&z, &cons) {
            Ok(p) => {
                z = p;
                let v = problem.values(std::slice::from_ref(&z)).remove(0);
                (f, c) = (v.f, v.c);
            }
            Err(_) => break,
        }
    }
    Outcome {
        z,
        f,
        c,
        iterations,
        hessian: b,
    }
}

/// The identity the quasi-Newton matrix starts from, scaled before its first update to the
/// curvature the first step met, y'y / s'y (Nocedal & Wright, "Numerical Optimization",
/// eq. 6.20): the identity in the scaled variables is no measure of the apogee's curvature,
/// and the first steps of an unscaled start are held by the trust radius instead. Measured
/// on the paper's case: stage 1 in 28 flights instead of 47; `--max-g-load 20` in 256
/// instead of 378 (docs/optimizer.md).
fn scale_to_curvature(b: &mut DMatrix<f64>, z: &[f64], z_new: &[f64], g: &[f64], g_new: &[f64]) {
    let (mut sy, mut yy) = (0.0, 0.0);
    for ((z, z_new), (g, g_new)) in z.iter().zip(z_new).zip(g.iter().zip(g_new)) {
        let (s, y) = (z_new - z, g_new - g);
        sy += s * y;
        yy += y * y;
    }
    if sy > 0.0 && yy > 0.0 {
        *b = DMatrix::identity(z.len(), z.len()) * (yy / sy);
    }
}

/// Powell-damped BFGS update: B stays positive definite even where the curvature along the
/// step is negative (the apogee is not concave everywhere).
fn bfgs_update(b: &mut DMatrix<f64>, z: &[f64], z_new: &[f64], g: &[f64], g_new: &[f64]) {
    let s = DVector::from_iterator(z.len(), z_new.iter().zip(z).map(|(a, b)| a - b));
    let y = DVector::from_iterator(g.len(), g_new.iter().zip(g).map(|(a, b)| a - b));
    let bs = &*b * &s;
    let sbs = s.dot(&bs);
    if sbs <= 1e-300 {
        return;
    }
    let sy = s.dot(&y);
    let theta = if sy >= 0.2 * sbs {
        1.0
    } else {
        0.8 * sbs / (sbs - sy)
    };
    let r = &y * theta + &bs * (1.0 - theta);
    let sr = s.dot(&r);
    if sr <= 1e-300 {
        return;
    }
    *b += &r * r.transpose() / sr - &bs * bs.transpose() / sbs;
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rosenbrock in 2-D on the half-plane x + y >= 1.5, x = free; the constrained optimum
    /// is the unconstrained one (1, 1), which satisfies x + y = 2 >= 1.5.
    struct Rosen {
        evaluations: usize,
        cut: f64,
        /// Whether the problem gives its gradient (else the solver's central differences).
        exact: bool,
    }

    impl Rosen {
        fn new(cut: f64, exact: bool) -> Self {
            Self {
                evaluations: 0,
                cut,
                exact,
            }
        }
    }

    fn rosenbrock(z: &[f64]) -> f64 {
        (1.0 - z[0]).powi(2) + 100.0 * (z[1] - z[0] * z[0]).powi(2)
    }

    impl Problem for Rosen {
        fn values(&mut self, zs: &[Vec<f64>]) -> Vec<Point> {
            self.evaluations += zs.len();
            zs.iter().map(|z| Point::objective(rosenbrock(z))).collect()
        }
        fn gradients(&mut self, zs: &[Vec<f64>]) -> Option<Vec<Evaluation>> {
            if !self.exact {
                return None;
            }
            self.evaluations += zs.len();
            let g = |z: &[f64]| {
                let r = z[1] - z[0] * z[0];
                vec![-2.0 * (1.0 - z[0]) - 400.0 * z[0] * r, 200.0 * r]
            };
            Some(
                zs.iter()
                    .map(|z| Evaluation {
                        f: rosenbrock(z),
                        g: g(z),
                        c: vec![],
                        dc: vec![],
                    })
                    .collect(),
            )
        }
        fn constraints(&self, _z: &[f64]) -> Constraints {
            Constraints {
                ineq: vec![(vec![-1.0, 0.0], -self.cut)], // x <= cut
                eq: vec![],
                lower: vec![-5.0; 2],
                upper: vec![5.0; 2],
            }
        }
    }

    #[test]
    fn finds_the_rosenbrock_minimum() {
        for exact in [false, true] {
            let mut p = Rosen::new(10.0, exact);
            let out = minimize(&mut p, vec![-1.2, 1.0], &Settings::default());
            assert!(
                (out.z[0] - 1.0).abs() < 1e-4 && (out.z[1] - 1.0).abs() < 1e-4,
                "exact {exact}: {:?}",
                out
            );
        }
    }

    /// With its gradient an iteration that takes the full step costs one evaluation, against
    /// 2n + 3 with central differences.
    #[test]
    fn exact_gradients_take_far_fewer_evaluations() {
        let mut count = [0; 2];
        for (i, exact) in [false, true].into_iter().enumerate() {
            let mut p = Rosen::new(10.0, exact);
            let out = minimize(&mut p, vec![-1.2, 1.0], &Settings::default());
            count[i] = p.evaluations;
            // At most the three trials per iteration, and the start.
            if exact {
                assert!(p.evaluations <= 3 * out.iterations + 1, "{out:?}");
            }
        }
        assert!(3 * count[1] < count[0], "evaluations {count:?}");
    }

    #[test]
    fn stops_on_an_active_constraint_with_the_kkt_point() {
        // With x <= 0.5 the minimum is on the boundary: x = 0.5, y = 0.25.
        for exact in [false, true] {
            let mut p = Rosen::new(0.5, exact);
            let out = minimize(&mut p, vec![-1.2, 1.0], &Settings::default());
            assert!((out.z[0] - 0.5).abs() < 1e-6, "exact {exact}: {:?}", out);
            assert!((out.z[1] - 0.25).abs() < 1e-4, "exact {exact}: {:?}", out);
        }
    }

    /// On a quadratic central differences are exact to rounding: both ways take the same
    /// steps (the line search accepts the same trial) to the same point.
    #[test]
    fn exact_and_central_difference_gradients_take_the_same_steps_on_a_quadratic() {
        struct Quadratic {
            exact: bool,
        }
        // f = sum_i (i + 1) (z_i - 3)^2 + z_0 z_1, with z_0 + z_1 + z_2 = 2, 0 <= z <= 1.5.
        fn f(z: &[f64]) -> f64 {
            let s: f64 = z
                .iter()
                .enumerate()
                .map(|(i, x)| (i + 1) as f64 * (x - 3.0).powi(2))
                .sum();
            s + z[0] * z[1]
        }
        impl Problem for Quadratic {
            fn values(&mut self, zs: &[Vec<f64>]) -> Vec<Point> {
                zs.iter().map(|z| Point::objective(f(z))).collect()
            }
            fn gradients(&mut self, zs: &[Vec<f64>]) -> Option<Vec<Evaluation>> {
                self.exact.then(|| {
                    zs.iter()
                        .map(|z| {
                            let mut g: Vec<f64> = z
                                .iter()
                                .enumerate()
                                .map(|(i, x)| 2.0 * (i + 1) as f64 * (x - 3.0))
                                .collect();
                            g[0] += z[1];
                            g[1] += z[0];
                            Evaluation {
                                f: f(z),
                                g,
                                c: vec![],
                                dc: vec![],
                            }
                        })
                        .collect()
                })
            }
            fn constraints(&self, _z: &[f64]) -> Constraints {
                Constraints {
                    ineq: vec![],
                    eq: vec![(vec![1.0; 3], 2.0)],
                    lower: vec![0.0; 3],
                    upper: vec![1.5; 3],
                }
            }
        }
        let z0 = vec![1.0, 0.5, 0.5];
        let fd = minimize(
            &mut Quadratic { exact: false },
            z0.clone(),
            &Settings::default(),
        );
        let ex = minimize(&mut Quadratic { exact: true }, z0, &Settings::default());
        assert_eq!(fd.iterations, ex.iterations, "{fd:?} {ex:?}");
        for (a, b) in fd.z.iter().zip(&ex.z) {
            assert!((a - b).abs() < 1e-7, "{fd:?} {ex:?}");
        }
        assert!((fd.f - ex.f).abs() < 1e-10, "{fd:?} {ex:?}");
    }

    /// A run told to beat a value it cannot reach at its pace stops early; one told to beat
    /// a value it has already beaten runs as without it.
    #[test]
    fn a_run_that_cannot_beat_the_best_so_far_stops() {
        let full = minimize(
            &mut Rosen::new(10.0, true),
            vec![-1.2, 1.0],
            &Settings::default(),
        );
        let hopeless = Settings {
            beat: Some(-1.0), // below the minimum, 0
            ..Settings::default()
        };
        let cut = minimize(&mut Rosen::new(10.0, true), vec![-1.2, 1.0], &hopeless);
        assert!(cut.iterations < full.iterations, "{cut:?} vs {full:?}");
        let beaten = Settings {
            beat: Some(10.0),
            ..Settings::default()
        };
        let same = minimize(&mut Rosen::new(10.0, true), vec![-1.2, 1.0], &beaten);
        assert_eq!((same.iterations, same.z), (full.iterations, full.z));
    }

    /// A problem whose start cannot be evaluated stops there.
    #[test]
    fn a_failed_start_with_exact_gradients_stops_at_once() {
        struct Failing;
        impl Problem for Failing {
            fn values(&mut self, zs: &[Vec<f64>]) -> Vec<Point> {
                vec![Point::failed(); zs.len()]
            }
            fn gradients(&mut self, zs: &[Vec<f64>]) -> Option<Vec<Evaluation>> {
                Some(vec![Evaluation::failed(); zs.len()])
            }
            fn constraints(&self, _z: &[f64]) -> Constraints {
                Constraints {
                    lower: vec![-1.0],
                    upper: vec![1.0],
                    ..Default::default()
                }
            }
        }
        let out = minimize(&mut Failing, vec![0.5], &Settings::default());
        assert_eq!((out.z, out.iterations), (vec![0.5], 0));
        assert!(out.f.is_infinite());
    }

    #[test]
    fn keeps_an_equality_exactly() {
        // min (x-2)^2 + (y-2)^2 + (w-2)^2 with x + y + w = 3: the answer is (1, 1, 1).
        struct Sphere;
        impl Problem for Sphere {
            fn values(&mut self, zs: &[Vec<f64>]) -> Vec<Point> {
                zs.iter()
                    .map(|z| Point::objective(z.iter().map(|x| (x - 2.0).powi(2)).sum()))
                    .collect()
            }
            fn constraints(&self, _z: &[f64]) -> Constraints {
                Constraints {
                    ineq: vec![],
                    eq: vec![(vec![1.0; 3], 3.0)],
                    lower: vec![-10.0; 3],
                    upper: vec![10.0; 3],
                }
            }
        }
        let cons = Sphere.constraints(&[]);
        let z0 = project(&[5.0, -1.0, 0.0], &cons).unwrap();
        assert!(cons.violation(&z0) < 1e-9);
        let out = minimize(&mut Sphere, z0, &Settings::default());
        for x in &out.z {
            assert!((x - 1.0).abs() < 1e-6, "{:?}", out);
        }
        assert!(cons.violation(&out.z) < 1e-9);
    }
}

#[cfg(test)]
mod constrained {
    use super::*;

    /// min -x - 2y subject to c(x, y) = max(x^2 + y^2 - 1, 2y - 1) <= 0, -2 <= x, y <= 2: the
    /// optimum (sqrt(3)/2, 1/2) sits on the kink of the maximum, where both pieces are
    /// active (multipliers 1/sqrt(3) and (2 - 1/sqrt(3)) / 2, both positive). `exact`: the
    /// problem gives the gradient of the piece that is the larger (as the FMU gives that of
    /// the peak that is the maximum); else it leaves dc to the solver's differences.
    struct Kinked {
        exact: bool,
        evaluations: usize,
    }

    fn pieces(z: &[f64]) -> [(f64, [f64; 2]); 2] {
        [
            (z[0] * z[0] + z[1] * z[1] - 1.0, [2.0 * z[0], 2.0 * z[1]]),
            (2.0 * z[1] - 1.0, [0.0, 2.0]),
        ]
    }

    fn max_piece(z: &[f64]) -> (f64, [f64; 2]) {
        let [a, b] = pieces(z);
        if a.0 >= b.0 {
            a
        } else {
            b
        }
    }

    impl Problem for Kinked {
        fn nonlinear(&self) -> usize {
            1
        }
        fn values(&mut self, zs: &[Vec<f64>]) -> Vec<Point> {
            self.evaluations += zs.len();
            zs.iter()
                .map(|z| Point {
                    f: -z[0] - 2.0 * z[1],
                    c: vec![max_piece(z).0],
                })
                .collect()
        }
        fn gradients(&mut self, zs: &[Vec<f64>]) -> Option<Vec<Evaluation>> {
            self.evaluations += zs.len();
            Some(
                zs.iter()
                    .map(|z| {
                        let (c, dc) = max_piece(z);
                        Evaluation {
                            f: -z[0] - 2.0 * z[1],
                            g: vec![-1.0, -2.0],
                            c: vec![c],
                            dc: if self.exact {
                                vec![dc.to_vec()]
                            } else {
                                vec![]
                            },
                        }
                    })
                    .collect(),
            )
        }
        fn constraints(&self, _z: &[f64]) -> Constraints {
            Constraints {
                lower: vec![-2.0; 2],
                upper: vec![2.0; 2],
                ..Default::default()
            }
        }
    }

    #[test]
    fn a_nonlinear_constraint_on_its_kink_is_met_at_the_known_optimum() {
        let (x, y) = (0.75_f64.sqrt(), 0.5);
        for exact in [true, false] {
            for start in [vec![0.0, 0.0], vec![1.5, -1.0], vec![-1.0, 1.8]] {
                let mut p = Kinked {
                    exact,
                    evaluations: 0,
                };
                let out = minimize(&mut p, start.clone(), &Settings::default());
                assert!(
                    (out.z[0] - x).abs() < 1e-6 && (out.z[1] - y).abs() < 1e-6,
                    "exact {exact} from {start:?}: {out:?}"
                );
                assert!(out.violation() <= Settings::default().c_tol, "{out:?}");
            }
        }
    }
}

#[cfg(test)]
mod outcomes {
    use super::*;

    fn outcome(f: f64, c: Vec<f64>) -> Outcome {
        Outcome {
            z: vec![0.0],
            f,
            c,
            iterations: 1,
            hessian: DMatrix::identity(1, 1),
        }
    }

    /// Meeting the constraints comes first, then the objective; two that do not meet them
    /// are ranked by their violation; a failed point is never better.
    #[test]
    fn feasibility_comes_before_the_objective() {
        let tol = 1e-6;
        let (met_low, met_high) = (outcome(-2.0, vec![-0.1]), outcome(-1.0, vec![0.0]));
        let (near, far) = (outcome(-5.0, vec![0.01]), outcome(-9.0, vec![0.5]));
        assert!(met_low.better_than(&met_high, tol) && !met_high.better_than(&met_low, tol));
        assert!(met_high.better_than(&near, tol) && !near.better_than(&met_high, tol));
        assert!(near.better_than(&far, tol) && !far.better_than(&near, tol));
        let failed = outcome(f64::INFINITY, vec![]);
        assert!(failed.violation().is_infinite());
        assert!(far.better_than(&failed, tol) && !failed.better_than(&far, tol));
        // Without nonlinear constraints, the objective alone.
        assert!(outcome(-1.0, vec![]).better_than(&outcome(0.0, vec![]), tol));
    }
}

//! Sequential quadratic programming for a smooth objective under linear constraints, the
//! shape of every formulation here: the fuel equality, thrust bounds on a time grid and
//! coefficient bounds are all linear in the design variables.
//!
//! Each iteration solves the QP  min 1/2 d'Bd + g'd  s.t. the constraints at z + d and a
//! trust box |d_i| <= delta, by the dense dual active-set method of `qp.rs` warm-started from
//! the previous iteration's active set; B is a damped BFGS approximation (Powell). Iterates stay feasible, so the line search needs only the
//! objective and the fuel equality holds at every iterate to the QP's precision.
//!
//! The gradient g is the problem's own where it has one (`Problem::gradients`: the FMU's
//! sensitivities, one evaluation giving value and gradient), else central finite differences
//! evaluated as one parallel batch of 2n points. The line search is the same either way: the
//! first of the steps 1, 1/2, 1/4 that passes the Armijo test. Without gradients the three
//! trials go out as one parallel batch (their cost is small beside the 2n of the gradient);
//! with them each trial is evaluated with its gradient, one after the other, stopping at the
//! first accepted: the same step is accepted, and the gradient the next iteration needs comes
//! with it, so an iteration that takes the full step costs one evaluation.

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

/// The objective and its gradient at one point.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// `f64::INFINITY` when the evaluation failed.
    pub f: f64,
    /// d f / d z; empty when the evaluation failed.
    pub g: Vec<f64>,
}

impl Evaluation {
    pub fn failed() -> Self {
        Self {
            f: f64::INFINITY,
            g: Vec::new(),
        }
    }
}

/// What the solver needs from a formulation.
pub trait Problem {
    /// Objective values (to minimize) of a batch of points, evaluated in parallel; a failed
    /// evaluation is `f64::INFINITY`.
    fn values(&mut self, zs: &[Vec<f64>]) -> Vec<f64>;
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
    /// Stop when the objective improves by less than this over an iteration...
    pub f_tol: f64,
    /// ...and the step is shorter than this (infinity norm, scaled variables).
    pub step_tol: f64,
    pub trust_initial: f64,
    pub trust_max: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            max_iterations: 200,
            fd_step: 1e-4,
            f_tol: 1e-9,
            step_tol: 1e-6,
            trust_initial: 0.1,
            trust_max: 1.0,
        }
    }
}

#[derive(Clone, Debug)]
pub struct Outcome {
    pub z: Vec<f64>,
    pub f: f64,
    pub iterations: usize,
}

thread_local! {
    /// Time this thread has spent in the QP solver, s.
    static QP_SECONDS: std::cell::Cell<f64> = const { std::cell::Cell::new(0.0) };
}

/// Time this thread has spent in the QP solver so far, s (the reports' `qp_s`).
pub fn qp_seconds() -> f64 {
    QP_SECONDS.with(|c| c.get())
}

/// The step d of min 1/2 d'Pd + q'd subject to the constraints at z + d and |d_i| <= trust,
/// by the dual active-set method of `qp.rs` warm-started from `warm` (the last iteration's
/// active set); its time is added to [`qp_seconds`]. With `keep_zero` the box on d always
/// contains 0 (a variable outside its bounds is not pulled back: the SQP's iterates are
/// feasible, and a bound that moved is the formulation's concern); without it the box is
/// the bounds' own (for [`project`]).
fn solve_qp(
    p: &DMatrix<f64>,
    q: &[f64],
    cons: &Constraints,
    z: &[f64],
    trust: f64,
    keep_zero: bool,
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
        .collect();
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
    )?
    .x;
    Ok(z.iter().zip(&d).map(|(z, d)| z + d).collect())
}

/// Central differences of `values` at z: 2n points in one batch.
fn fd_gradient(problem: &mut dyn Problem, z: &[f64], h: f64) -> Vec<f64> {
    let n = z.len();
    let mut points = Vec::with_capacity(2 * n);
    for i in 0..n {
        for sign in [1.0, -1.0] {
            let mut p = z.to_vec();
            p[i] += sign * h;
            points.push(p);
        }
    }
    let f = problem.values(&points);
    (0..n)
        .map(|i| (f[2 * i] - f[2 * i + 1]) / (2.0 * h))
        .collect()
}

/// Minimize from a feasible z0.
pub fn minimize(problem: &mut dyn Problem, z0: Vec<f64>, s: &Settings) -> Outcome {
    let n = z0.len();
    let mut z = z0;
    // Exact gradients if the problem has them (one evaluation gives f and g), else f and a
    // central-difference g.
    let (exact, mut f, mut g) = match problem.gradients(std::slice::from_ref(&z)) {
        Some(mut e) => {
            let e = e.remove(0);
            (true, e.f, e.g)
        }
        None => {
            let f = problem.values(std::slice::from_ref(&z))[0];
            (false, f, fd_gradient(problem, &z, s.fd_step))
        }
    };
    let mut b = DMatrix::<f64>::identity(n, n);
    let mut trust = s.trust_initial;
    let mut iterations = 0;
    let mut active: Vec<qp::Constraint> = Vec::new();
    // A failed evaluation at the start has no gradient: nothing to descend along.
    while iterations < s.max_iterations && g.len() == n {
        iterations += 1;
        let cons = problem.constraints(&z);
        let Ok(step) = solve_qp(&b, &g, &cons, &z, trust, true, &active) else {
            break;
        };
        active = step.active;
        let d = step.x;
        let d_norm = d.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        if d_norm < s.step_tol {
            break;
        }
        let slope: f64 = g.iter().zip(&d).map(|(g, d)| g * d).sum();
        // The full step and two shorter ones; the first that decreases f enough is taken.
        let alphas = [1.0, 0.5, 0.25];
        let trial =
            |k: usize| -> Vec<f64> { z.iter().zip(&d).map(|(z, d)| z + alphas[k] * d).collect() };
        let passes =
            |k: usize, f_k: f64| f_k.is_finite() && f_k <= f + 1e-4 * alphas[k] * slope.min(0.0);
        let accepted = if exact {
            // One at a time, each with its gradient: the first accepted is the batch's.
            let mut found = None;
            for k in 0..alphas.len() {
                let z_k = trial(k);
                let e = match problem.gradients(std::slice::from_ref(&z_k)) {
                    Some(mut e) => e.remove(0),
                    None => Evaluation::failed(),
                };
                if passes(k, e.f) && e.g.len() == n {
                    found = Some((k, z_k, e.f, e.g));
                    break;
                }
            }
            found
        } else {
            // As one parallel batch; the gradient at the accepted point afterwards.
            let trials: Vec<Vec<f64>> = (0..alphas.len()).map(trial).collect();
            let values = problem.values(&trials);
            (0..alphas.len()).find(|&k| passes(k, values[k])).map(|k| {
                let g_k = fd_gradient(problem, &trials[k], s.fd_step);
                (k, trials[k].clone(), values[k], g_k)
            })
        };
        let Some((k, z_new, f_new, g_new)) = accepted else {
            trust *= 0.25;
            if trust < s.step_tol {
                break;
            }
            continue;
        };
        let alpha = alphas[k];
        bfgs_update(&mut b, &z, &z_new, &g, &g_new);
        trust = if alpha == 1.0 && d_norm >= 0.99 * trust {
            (2.0 * trust).min(s.trust_max)
        } else {
            (alpha * d_norm).max(trust * 0.5).max(s.step_tol)
        };
        let improvement = f - f_new;
        z = z_new;
        f = f_new;
        g = g_new;
        if improvement.abs() < s.f_tol && alpha * d_norm < 1e3 * s.step_tol {
            break;
        }
    }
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
                f = problem.values(std::slice::from_ref(&z))[0];
            }
            Err(_) => break,
        }
    }
    Outcome { z, f, iterations }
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
        fn values(&mut self, zs: &[Vec<f64>]) -> Vec<f64> {
            self.evaluations += zs.len();
            zs.iter().map(|z| rosenbrock(z)).collect()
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
            fn values(&mut self, zs: &[Vec<f64>]) -> Vec<f64> {
                zs.iter().map(|z| f(z)).collect()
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
                            Evaluation { f: f(z), g }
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

    /// A problem whose start cannot be evaluated stops there.
    #[test]
    fn a_failed_start_with_exact_gradients_stops_at_once() {
        struct Failing;
        impl Problem for Failing {
            fn values(&mut self, zs: &[Vec<f64>]) -> Vec<f64> {
                vec![f64::INFINITY; zs.len()]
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
            fn values(&mut self, zs: &[Vec<f64>]) -> Vec<f64> {
                zs.iter()
                    .map(|z| z.iter().map(|x| (x - 2.0).powi(2)).sum())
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

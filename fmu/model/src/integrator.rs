//! The Dormand-Prince 5(4) embedded Runge-Kutta pair (Hairer, Norsett & Wanner, "Solving
//! Ordinary Differential Equations I", section II.4 and II.6) with its 4th-order continuous
//! extension for event location, on fixed-size arrays.
//!
//! Hand-written rather than taken from a crate because the hot path of the optimizer is one
//! flight per candidate: docs/integrator.md records `ode_solvers`' Dop853 at 26-33 us per
//! flight and `differential-equations` at 38-49 us, both allocating per call and neither
//! stopping a step at a state event, against 14-17 us for an allocation-free hand-written
//! pair (measured on this project's machine). This file is
//! the whole integrator: one step with error estimate and dense output, and the step-size
//! controller. The flight (`flight.rs`) decides where steps must end.

/// Butcher tableau of DOPRI5 (FSAL: the 7th stage is the derivative at the new point).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
/// Error coefficients: 5th-order weights minus the embedded 4th-order ones.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
/// Continuous extension (Hairer's dense output of DOPRI5).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Stages of the pair (the last is the derivative at the new point).
pub const STAGES: usize = 7;

/// Where in the step each stage is evaluated, as a fraction of the step.
pub const STAGE_TIMES: [f64; STAGES] = [0.0, C2, C3, C4, C5, 1.0, 1.0];

/// The tableau's rows a_ij (j < i) for the stages after the first, zero-padded; the last
/// row is the solution's weights b_j (the pair is FSAL). For a linear system taken through a
/// step's stages (`tangent.rs`).
pub const TABLEAU: [[f64; STAGES - 1]; STAGES - 1] = [
    [A21, 0.0, 0.0, 0.0, 0.0, 0.0],
    [A31, A32, 0.0, 0.0, 0.0, 0.0],
    [A41, A42, A43, 0.0, 0.0, 0.0],
    [A51, A52, A53, A54, 0.0, 0.0],
    [A61, A62, A63, A64, A65, 0.0],
    [A71, 0.0, A73, A74, A75, A76],
];

/// The error estimate's weights per stage: the estimate is h sum over stages i of `ERROR_WEIGHTS[i] k_i`.
pub const ERROR_WEIGHTS: [f64; STAGES] = [E1, 0.0, E3, E4, E5, E6, E7];

/// The continuous extension's last coefficient's weights per stage (see [`Step::at`]).
pub const DENSE_WEIGHTS: [f64; STAGES] = [D1, 0.0, D3, D4, D5, D6, D7];

/// Where DOPRI5's region of absolute stability meets the negative real axis: its stability
/// function R(z) = sum over k <= 5 of z^k / k! + z^6 / 600 has |R(-3.3066)| = 1. A mode
/// decaying at rate r is damped by a step h only while h r stays below this.
pub const REAL_STABILITY: f64 = 3.3066;

/// Error weights: |e_i| / (atol_i + rtol max(|y_i|, |y_new_i|)).
#[derive(Clone, Copy, Debug)]
pub struct Tolerance<const N: usize> {
    pub rtol: f64,
    pub atol: [f64; N],
    /// Components with the same group number share one magnitude in the relative part of
    /// the error weight: the Euclidean norm of the group (a vector's components are then
    /// weighted by the vector's length, not each by its own size). Distinct numbers: the
    /// classical per-component weights.
    pub group: [u8; N],
    /// What the root-mean-square error norm divides the sum of squares by: N, or fewer when
    /// some components are zero in the flights the tolerance was tuned for (the flight's
    /// crossrange pair: appended to the planar state, they leave its steps as they were).
    pub count: f64,
}

impl<const N: usize> Tolerance<N> {
    /// Per-component weights (every component its own group).
    pub fn componentwise(rtol: f64, atol: [f64; N]) -> Self {
        Self {
            rtol,
            atol,
            group: std::array::from_fn(|i| i as u8),
            count: N as f64,
        }
    }

    /// The magnitude each component's relative tolerance applies to: the Euclidean norm
    /// of its group (groups are numbered below N), summed once per group.
    #[inline(always)]
    fn magnitudes(&self, y: &[f64; N]) -> [f64; N] {
        let mut squares = [0.0; N];
        for i in 0..N {
            squares[self.group[i] as usize] += y[i] * y[i];
        }
        let mut out = [0.0; N];
        for i in 0..N {
            out[i] = squares[self.group[i] as usize].sqrt();
        }
        out
    }
}

/// One attempted step from `t` to `t + h`.
#[derive(Clone, Copy, Debug)]
pub struct Step<const N: usize> {
    pub t: f64,
    pub h: f64,
    pub y_new: [f64; N],
    /// Derivative at the new point (the first stage of the next step).
    pub k_new: [f64; N],
    /// Scaled RMS error estimate; the step is acceptable when it is <= 1.
    pub error: f64,
    /// Coefficients of the continuous extension.
    dense: [[f64; N]; 5],
    /// The points the right-hand side was evaluated at, stage by stage (the first is the
    /// start, the last the end): the sensitivities are taken through the same stages
    /// (`tangent.rs`).
    pub stages: [[f64; N]; STAGES],
}

impl<const N: usize> Step<N> {
    /// The solution at `t + theta h`, theta in [0, 1], accurate to 4th order.
    #[inline]
    pub fn at(&self, theta: f64) -> [f64; N] {
        // The ends, exactly and without the polynomial: the event search asks for them at
        // every step (for each event function, both ends).
        if theta == 0.0 {
            return self.dense[0];
        }
        if theta == 1.0 {
            return self.y_new;
        }
        let [r1, r2, r3, r4, r5] = &self.dense;
        let t1 = 1.0 - theta;
        // (Loops rather than `array::from_fn` here and below: with the state's 8 components
        // the FMU's build stopped inlining `from_fn`, 2 % of a flight's instructions.)
        let mut out = [0.0; N];
        for i in 0..N {
            out[i] = r1[i] + theta * (r2[i] + t1 * (r3[i] + theta * (r4[i] + t1 * r5[i])));
        }
        out
    }
}

#[inline(always)]
fn combine<const N: usize, const J: usize>(
    y: &[f64; N],
    h: f64,
    terms: [(f64, &[f64; N]); J],
) -> [f64; N] {
    let mut out = [0.0; N];
    for i in 0..N {
        let mut sum = 0.0;
        for (a, k) in &terms {
            sum += a * k[i];
        }
        out[i] = y[i] + h * sum;
    }
    out
}

/// One DOPRI5 step. `k1` is f(t, y); the right-hand side is called six times.
///
/// Always inlined: returned from a call, the 700-byte `Step` was copied out (callgrind: 1.2 %
/// of the default flight's instructions; criterion: the FMU in process 20.4 to 20.6 us median
/// before, 19.5 after).
#[inline(always)]
pub fn step<const N: usize, F>(
    f: &mut F,
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
    tol: &Tolerance<N>,
) -> Step<N>
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]),
{
    let mut k2 = [0.0; N];
    let mut k3 = [0.0; N];
    let mut k4 = [0.0; N];
    let mut k5 = [0.0; N];
    let mut k6 = [0.0; N];
    let mut k7 = [0.0; N];
    let y2 = combine(y, h, [(A21, k1)]);
    f(t + C2 * h, &y2, &mut k2);
    let y3 = combine(y, h, [(A31, k1), (A32, &k2)]);
    f(t + C3 * h, &y3, &mut k3);
    let y4 = combine(y, h, [(A41, k1), (A42, &k2), (A43, &k3)]);
    f(t + C4 * h, &y4, &mut k4);
    let y5 = combine(y, h, [(A51, k1), (A52, &k2), (A53, &k3), (A54, &k4)]);
    f(t + C5 * h, &y5, &mut k5);
    let y6 = combine(
        y,
        h,
        [(A61, k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
    );
    f(t + h, &y6, &mut k6);
    let y_new = combine(
        y,
        h,
        [(A71, k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)],
    );
    f(t + h, &y_new, &mut k7);

    let mut sum = 0.0;
    let (size, size_new) = (tol.magnitudes(y), tol.magnitudes(&y_new));
    for i in 0..N {
        let e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
        let scale = tol.atol[i] + tol.rtol * size[i].max(size_new[i]);
        sum += (e / scale) * (e / scale);
    }
    let error = (sum / tol.count).sqrt();

    let dense = {
        let (mut dy, mut bspl, mut r4, mut r5) = ([0.0; N], [0.0; N], [0.0; N], [0.0; N]);
        for i in 0..N {
            dy[i] = y_new[i] - y[i];
            bspl[i] = h * k1[i] - dy[i];
            r4[i] = dy[i] - h * k7[i] - bspl[i];
            r5[i] =
                h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
        }
        [*y, dy, bspl, r4, r5]
    };
    Step {
        t,
        h,
        y_new,
        k_new: k7,
        stages: [*y, y2, y3, y4, y5, y6, y_new],
        error: if error.is_nan() { f64::INFINITY } else { error },
        dense,
    }
}

/// The next step size after a step with scaled error `error` (Hairer's controller without
/// the PI term: safety 0.9, growth limited to [0.2, 10], no growth right after a rejection).
#[inline]
pub fn next_step_size(h: f64, error: f64, after_rejection: bool) -> f64 {
    elementary_step_size(0.9, h, error, after_rejection)
}

/// The elementary rule h (safety / error)^(1/5) with the limits of [`next_step_size`].
#[inline]
pub fn elementary_step_size(safety: f64, h: f64, error: f64, after_rejection: bool) -> f64 {
    let fac = if error == 0.0 {
        10.0
    } else {
        // error^-0.2 as exp(-0.2 ln(error)): a third of pow's instructions, once a step.
        (safety * (-0.2 * error.ln()).exp()).clamp(0.2, 10.0)
    };
    if after_rejection {
        h * fac.min(1.0)
    } else {
        h * fac
    }
}

/// The step-size controller of a run of accepted steps: Gustafsson's predictive controller
/// (K. Gustafsson, ACM TOMS 20, 1994; the form of Hairer & Wanner's RADAU5) once two steps
/// in a row were accepted, [`next_step_size`] otherwise.
///
/// The predictive rule h_new = 0.9 h (h / h_prev) (err_prev / err)^(1/5) (1 / err)^(1/5)
/// keeps growing the step while the error stays below 1. The standard rule sees only the
/// last error, and where the solution's time scale grows with t (the launch transient: the
/// flight direction turns relative to a speed that grows a thousandfold in 0.1 s) it settles
/// at steps of 0.65 t with the error at 0.05 of the tolerance: the default flight took 18
/// steps to t = 0.1 s with it, 11 to t = 0.15 s with this one, 305 right-hand sides in all
/// against 358 (rel_tol 1e-8; apogee error 0.9 um against 3.9 um). docs/integrator.md has the
/// other vehicles (`fmu/model/examples/accuracy_sweep.rs`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Controller {
    /// Size and scaled error of the last accepted step, while the next step continues it.
    last: Option<(f64, f64)>,
}

impl Controller {
    /// The step size after an accepted step of size `h` and scaled error `error`;
    /// `after_rejection`: a step of the same start was rejected before it.
    #[inline]
    pub fn accepted(&mut self, h: f64, error: f64, after_rejection: bool) -> f64 {
        // The error floor keeps the ratio finite when a step is exact to rounding.
        let floored = error.max(1e-4);
        let h_new = match self.last {
            Some((h_prev, err_prev)) if !after_rejection => {
                // (err_prev / err^2)^(1/5) as one exp and one ln, as in `next_step_size`.
                let ratio = err_prev / (floored * floored);
                h * (0.9 * (h / h_prev) * (0.2 * ratio.ln()).exp()).clamp(0.2, 10.0)
            }
            _ => next_step_size(h, error, after_rejection),
        };
        self.last = Some((h, floored));
        h_new
    }

    /// The step size to retry with after a rejected step of size `h` and error `error`.
    #[inline]
    pub fn rejected(&self, h: f64, error: f64) -> f64 {
        next_step_size(h, error, true)
    }

    /// The next step does not continue the last one (it starts at an event or where the
    /// right-hand side changes): the history says nothing about it.
    #[inline]
    pub fn forget(&mut self) {
        self.last = None;
    }

    /// The history as two numbers for a saved state: (0, 0) when there is none.
    pub fn to_words(&self) -> [f64; 2] {
        self.last.map_or([0.0; 2], |(h, e)| [h, e])
    }

    /// The controller of [`Controller::to_words`].
    pub fn from_words([h, e]: [f64; 2]) -> Result<Self, String> {
        match (h, e) {
            (0.0, 0.0) => Ok(Self { last: None }),
            (h, e) if h > 0.0 && e > 0.0 => Ok(Self { last: Some((h, e)) }),
            _ => Err(format!(
                "the step-size controller's last step {h} s with error {e} is not possible"
            )),
        }
    }
}

/// Starting step size (Hairer's `hinit`): makes the first explicit Euler step's estimated
/// error about the tolerance, from f at the start and at one trial point.
pub fn initial_step<const N: usize, F>(
    f: &mut F,
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    tol: &Tolerance<N>,
    h_max: f64,
) -> f64
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]),
{
    let scale: [f64; N] = std::array::from_fn(|i| tol.atol[i] + tol.rtol * y[i].abs());
    let norm = |v: &[f64; N]| {
        (v.iter()
            .zip(&scale)
            .map(|(x, s)| (x / s) * (x / s))
            .sum::<f64>()
            / tol.count)
            .sqrt()
    };
    let (d0, d1) = (norm(y), norm(k1));
    let mut h0 = if d0 < 1e-10 || d1 < 1e-10 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    h0 = h0.min(h_max);
    let y1 = combine(y, h0, [(1.0, k1)]);
    let mut k2 = [0.0; N];
    f(t + h0, &y1, &mut k2);
    let diff: [f64; N] = std::array::from_fn(|i| k2[i] - k1[i]);
    let d2 = norm(&diff) / h0;
    let h1 = if d1.max(d2) <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(0.2)
    };
    (100.0 * h0).min(h1).min(h_max)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// y'' = -y as a first-order system: y = (cos t, -sin t).
    fn oscillator(_t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        dy[0] = y[1];
        dy[1] = -y[0];
    }

    fn integrate_fixed(h: f64, t_end: f64) -> [f64; 2] {
        let tol = Tolerance::componentwise(1.0, [1.0; 2]);
        let (mut t, mut y) = (0.0, [1.0, 0.0]);
        let mut k = [0.0; 2];
        oscillator(t, &y, &mut k);
        while t < t_end - 1e-12 {
            let s = step(&mut oscillator, t, &y, &k, h, &tol);
            (t, y, k) = (t + h, s.y_new, s.k_new);
        }
        y
    }

    #[test]
    fn global_error_is_fifth_order() {
        let err = |h: f64| {
            let y = integrate_fixed(h, 2.0);
            ((y[0] - 2.0_f64.cos()).powi(2) + (y[1] + 2.0_f64.sin()).powi(2)).sqrt()
        };
        let (e1, e2) = (err(0.1), err(0.05));
        let order = (e1 / e2).log2();
        assert!((order - 5.0).abs() < 0.3, "observed order {order}");
    }

    #[test]
    fn embedded_error_estimate_is_fourth_order_local() {
        let tol = Tolerance::componentwise(0.0, [1.0; 2]);
        let est = |h: f64| {
            let mut k = [0.0; 2];
            oscillator(0.0, &[1.0, 0.0], &mut k);
            step(&mut oscillator, 0.0, &[1.0, 0.0], &k, h, &tol).error
        };
        // The local error of the 4th-order solution scales as h^5.
        let order = (est(0.2) / est(0.1)).log2();
        assert!((order - 5.0).abs() < 0.3, "observed order {order}");
    }

    #[test]
    fn dense_output_is_fourth_order_inside_the_step() {
        let tol = Tolerance::componentwise(1.0, [1.0; 2]);
        let err = |h: f64| {
            let mut k = [0.0; 2];
            oscillator(0.0, &[1.0, 0.0], &mut k);
            let s = step(&mut oscillator, 0.0, &[1.0, 0.0], &k, h, &tol);
            (0..=10)
                .map(|j| {
                    let th = j as f64 / 10.0;
                    (s.at(th)[0] - (th * h).cos()).abs()
                })
                .fold(0.0, f64::max)
        };
        // Local error of a 4th-order interpolant: h^5.
        let order = (err(0.4) / err(0.2)).log2();
        assert!(order > 4.7, "observed order {order}");
        // It reproduces both ends exactly.
        let mut k = [0.0; 2];
        oscillator(0.0, &[1.0, 0.0], &mut k);
        let s = step(&mut oscillator, 0.0, &[1.0, 0.0], &k, 0.3, &tol);
        assert_eq!(s.at(0.0), [1.0, 0.0]);
        assert!((s.at(1.0)[0] - s.y_new[0]).abs() < 1e-15);
    }

    /// Adaptive integration from 0 to `t_end` with `controller` (or, without it, the
    /// standard rule alone): the end state and the number of accepted steps.
    fn integrate_adaptive<F>(
        f: &mut F,
        y0: [f64; 2],
        t_end: f64,
        tol: &Tolerance<2>,
        mut controller: Option<Controller>,
    ) -> ([f64; 2], usize)
    where
        F: FnMut(f64, &[f64; 2], &mut [f64; 2]),
    {
        let (mut t, mut y) = (0.0, y0);
        let mut k = [0.0; 2];
        f(t, &y, &mut k);
        let mut h = initial_step(f, t, &y, &k, tol, 1.0);
        let (mut rejected, mut steps) = (false, 0);
        while t < t_end {
            let hs = h.min(t_end - t);
            let s = step(f, t, &y, &k, hs, tol);
            if s.error <= 1.0 {
                (t, y, k) = (t + hs, s.y_new, s.k_new);
                h = match controller.as_mut() {
                    Some(c) => c.accepted(hs, s.error, rejected),
                    None => next_step_size(hs, s.error, rejected),
                };
                (rejected, steps) = (false, steps + 1);
            } else {
                h = next_step_size(hs, s.error, true);
                rejected = true;
            }
        }
        (y, steps)
    }

    /// An angle turning at 1e-3 / (tau + t), 1e-3 ln(1 + t / tau): a time scale that grows
    /// with t (the launch transient's kind). The predictive controller gets there in fewer
    /// steps than the standard rule, within the tolerance.
    #[test]
    fn predictive_controller_follows_a_growing_time_scale() {
        let tau = 1e-5;
        // A speed v = tau + t and an angle turning at 1e-3 / v, weighted together as the
        // flight's velocity is.
        let mut f = |_t: f64, y: &[f64; 2], dy: &mut [f64; 2]| {
            dy[0] = 1.0;
            dy[1] = 1e-3 / y[0];
        };
        let tol = Tolerance {
            rtol: 1e-8,
            atol: [1e-8 * tau; 2],
            group: [0, 0],
            count: 2.0,
        };
        let exact = 1e-3 * (1.0 + 1.0 / tau).ln();
        let (y_std, n_std) = integrate_adaptive(&mut f, [tau, 0.0], 1.0, &tol, None);
        let (y_pred, n_pred) =
            integrate_adaptive(&mut f, [tau, 0.0], 1.0, &tol, Some(Controller::default()));
        assert!(
            // 61 against 73 when written.
            (n_pred as f64) < 0.9 * n_std as f64,
            "{n_pred} steps against {n_std}"
        );
        for y in [y_std, y_pred] {
            assert!((y[1] - exact).abs() < 100.0 * 1e-8, "{} vs {exact}", y[1]);
        }
    }

    /// On a problem of constant time scale (the oscillator over 10 periods) the predictive
    /// controller meets the tolerance as the standard one does, in about as many steps.
    #[test]
    fn predictive_controller_meets_the_tolerance() {
        for rtol in [1e-6, 1e-8, 1e-10] {
            let tol = Tolerance::componentwise(rtol, [rtol; 2]);
            let t_end = 20.0 * std::f64::consts::PI;
            let (y, n) = integrate_adaptive(
                &mut oscillator,
                [1.0, 0.0],
                t_end,
                &tol,
                Some(Controller::default()),
            );
            let (_, n_std) = integrate_adaptive(&mut oscillator, [1.0, 0.0], t_end, &tol, None);
            let e = (y[0] - 1.0).abs().max(y[1].abs());
            assert!(e < 200.0 * rtol, "rtol {rtol}: error {e}");
            assert!((n as f64) < 1.2 * n_std as f64, "{n} steps against {n_std}");
        }
    }

    #[test]
    fn error_control_meets_the_tolerance() {
        // Adaptive integration of the oscillator over 10 periods at several tolerances: the
        // global error follows the tolerance (within a factor set by the error growth).
        for rtol in [1e-6, 1e-8, 1e-10] {
            let tol = Tolerance::componentwise(rtol, [rtol; 2]);
            let t_end = 20.0 * std::f64::consts::PI;
            let (y, _) = integrate_adaptive(&mut oscillator, [1.0, 0.0], t_end, &tol, None);
            let e = (y[0] - 1.0).abs().max(y[1].abs());
            assert!(
                e < 200.0 * rtol && e > 1e-3 * rtol,
                "rtol {rtol}: error {e}"
            );
        }
    }
}

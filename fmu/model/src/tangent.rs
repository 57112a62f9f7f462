//! Forward sensitivities of the flight: S = dy/dp for the thrust parameters and CD, carried
//! beside the state when the parameter `sensitivities` is on.
//!
//! Between events S follows the variational equations dS/dt = J S + df/dp, with J and df/dp
//! from `linearization.rs`; every thrust parameter acts through the delivered thrust alone,
//! so df/dp = (df/dF) (dF/dp) with dF/dp from `thrust::gradient`. They are taken through the
//! very Runge-Kutta stages of each state step ([`step`], with the tableau of
//! `integrator.rs`): S is then the derivative of the computed flight for the step sizes the
//! controller chose. Their own error estimate ([`error`], [`tolerance`]) joins the state's in
//! the step-size control, so the steps (and h_max, within the integrator's accuracy) differ
//! from a flight without sensitivities. At an event whose time
//! tau moves with the parameters (lift-off from the pad, rail exit, flame-out, the apogee
//! stop) the right-hand side jumps from f- to f+ and S jumps by (f- - f+) dtau/dp (see
//! `Flight::jump`); an event at a fixed time (burn end, a table point) moves nothing. At the
//! apogee vz = 0, so dh_max/dp is S's height row there.
//!
//! Lanes: lane 0 is CD, lanes 1.. the thrust parameters in the order of
//! `thrust::gradient` (a0, a[1..12], b[1..12] for the series; table_F[1..table_n] for the
//! table). The rows are the state components x, z, vx, vz, m.

use crate::dynamics::{self, Forces, Mode, Phase, State, M, VX, VZ, X, Z};
use crate::integrator::{Step, DENSE_WEIGHTS, ERROR_WEIGHTS, STAGES, STAGE_TIMES, TABLEAU};
use crate::linearization;
use crate::params::{Params, ThrustModel, HARMONICS, TABLE_POINTS};
use crate::thrust;

/// Rows of S: the state components that the parameters move (the negative-impulse
/// integral is not among them).
pub const ROWS: usize = 5;
/// The state component of each row.
pub const ROW_OF: [usize; ROWS] = [X, Z, VX, VZ, M];
/// The most lanes: CD and the 64 table values (the series needs 25), padded to a multiple
/// of 4 so that the lane loops run whole AVX2 vectors (lanes beyond those in use stay 0).
pub const LANES: usize = (1 + TABLE_POINTS).next_multiple_of(4);
/// The lane of CD.
pub const CD_LANE: usize = 0;

/// The forces at each stage of a state step, where the flight recorded them.
pub type StageForces = [Option<Forces>; STAGES];

/// S, rows by lanes (of which the first `lanes(p)` are in use).
pub type Lanes = [[f64; LANES]; ROWS];

/// Scratch space of [`step`]: the stage derivatives and the stage values. Kept across steps
/// by the caller: it is large (22 kB), and zeroing it per step would cost more than the step.
pub struct Work {
    k: [Lanes; STAGES],
    stage: Lanes,
    /// dF/dp at the current stage (lanes beyond those in use stay 0).
    thrust: [f64; LANES],
    /// `k[0]` holds dS/dt at the start of the step about to be taken: after an accepted step
    /// it is that step's last stage (FSAL, [`Work::next_step`]); after a rejected one it is
    /// still right. [`Work::restart`] says it is not (a new start: an event, a jump).
    start_valid: bool,
}

impl Work {
    pub fn new() -> Self {
        Self {
            k: [[[0.0; LANES]; ROWS]; STAGES],
            stage: [[0.0; LANES]; ROWS],
            thrust: [0.0; LANES],
            start_valid: false,
        }
    }

    /// The next step starts where the last one taken by [`step`] ended, in the same mode:
    /// its first stage is that step's last (FSAL), as for the state.
    pub fn next_step(&mut self) {
        self.k[0] = self.k[STAGES - 1];
        self.start_valid = true;
    }

    /// The next step starts afresh (its first stage is evaluated).
    pub fn restart(&mut self) {
        self.start_valid = false;
    }

    /// S at the end of the last [`step`] (FSAL: its last stage).
    pub fn end(&self) -> &Lanes {
        &self.stage
    }
}

impl Default for Work {
    fn default() -> Self {
        Self::new()
    }
}

/// The sensitivities of a flight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tangent {
    /// S: d(state row) / d(lane), now.
    pub s: Lanes,
    /// d(h_max) / d(lane).
    pub h_max: [f64; LANES],
}

impl Default for Tangent {
    fn default() -> Self {
        Self {
            s: [[0.0; LANES]; ROWS],
            h_max: [0.0; LANES],
        }
    }
}

/// Lanes in use for the parameters `p`: CD and the thrust model's parameters.
pub fn lanes(p: &Params) -> usize {
    1 + thrust::parameter_count(p)
}

/// The sensitivity outputs by parameter, from `h_max` in lanes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gradient {
    pub a0: f64,
    pub a: [f64; HARMONICS],
    pub b: [f64; HARMONICS],
    pub table_f: [f64; TABLE_POINTS],
    pub cd: f64,
}

impl Gradient {
    /// dh_max/dp by parameter; zero for the parameters the thrust model does not use.
    pub fn of(p: &Params, t: &Tangent) -> Self {
        let mut g = Gradient {
            a0: 0.0,
            a: [0.0; HARMONICS],
            b: [0.0; HARMONICS],
            table_f: [0.0; TABLE_POINTS],
            cd: t.h_max[CD_LANE],
        };
        let thrust = &t.h_max[1..lanes(p)];
        match p.thrust_model {
            ThrustModel::Fourier => {
                g.a0 = thrust[0];
                g.a.copy_from_slice(&thrust[1..1 + HARMONICS]);
                g.b.copy_from_slice(&thrust[1 + HARMONICS..]);
            }
            ThrustModel::Table => g.table_f[..thrust.len()].copy_from_slice(thrust),
            ThrustModel::Input => {}
        }
        g
    }
}

/// dF/dp (delivered thrust) per thrust lane at time `t` into `out` (lanes 1..`lanes(p)`):
/// the command's gradient where the thrust follows the command (`delivers`, from the
/// linearization), else 0. Lane 0 (CD) is not written.
#[inline]
pub fn thrust_gradient(p: &Params, t: f64, delivers: bool, out: &mut [f64; LANES]) {
    let n = lanes(p);
    if delivers {
        thrust::gradient(p, t, &mut out[1..n]);
    } else {
        out[1..n].fill(0.0);
    }
}

/// What the variational equations need at one stage: the partial derivatives, and dF/dp
/// (written into `thrust`, the lanes in use).
struct Stage {
    lin: linearization::Linearization,
}

impl Stage {
    fn at(
        p: &Params,
        mode: &Mode,
        t: f64,
        y: &State,
        forces: &Forces,
        thrust: &mut [f64; LANES],
    ) -> Self {
        let lin = linearization::linearize(p, mode, forces, y);
        thrust_gradient(p, t, lin.delivers, thrust);
        Self { lin }
    }

    /// dS/dt = J S + (df/dF) dF/dp (+ df/dCD in the CD lane) for the sensitivities `s`,
    /// over `n` lanes (a multiple of 4: the padding lanes are 0 and stay 0).
    #[inline(always)]
    /// The x row (needed only on the rail, for the rail exit's jump) with `x_row`.
    fn derivative(&self, thrust: &[f64; LANES], s: &Lanes, n: usize, x_row: bool, k: &mut Lanes) {
        let lin = &self.lin;
        let [kx, kz, kvx, kvz, km] = k;
        let [_, sz, svx, svz, sm] = s;
        if x_row {
            for (kx, svx) in kx[..n].iter_mut().zip(&svx[..n]) {
                *kx = lin.moves * svx;
            }
        }
        let (j, b, g) = (&lin.accel, &lin.thrust, &thrust[..n]);
        let (sz, svx, svz, sm) = (&sz[..n], &svx[..n], &svz[..n], &sm[..n]);
        for l in 0..n {
            kz[l] = lin.moves * svz[l];
            kvx[l] = j[0][0] * sz[l]
                + j[0][1] * svx[l]
                + j[0][2] * svz[l]
                + j[0][3] * sm[l]
                + b[0] * g[l];
            kvz[l] = j[1][0] * sz[l]
                + j[1][1] * svx[l]
                + j[1][2] * svz[l]
                + j[1][3] * sm[l]
                + b[1] * g[l];
            km[l] = lin.mass_thrust * g[l];
        }
        kvx[CD_LANE] += lin.cd[0];
        kvz[CD_LANE] += lin.cd[1];
    }
}

/// out = s + h sum_j row[j] k[j], row by row over the lanes in use: the stage values of the
/// tableau row `row` (`J` its nonzero coefficients).
#[inline(always)]
fn combine<const J: usize>(
    s: &Lanes,
    k: &[Lanes; STAGES],
    row: &[f64],
    h: f64,
    n: usize,
    first_row: usize,
    out: &mut Lanes,
) {
    let c: [f64; J] = std::array::from_fn(|j| h * row[j]);
    for r in first_row..ROWS {
        let ks: [&[f64]; J] = std::array::from_fn(|j| &k[j][r][..n]);
        let (o, s) = (&mut out[r][..n], &s[r][..n]);
        for l in 0..n {
            let mut acc = s[l];
            for j in 0..J {
                acc += c[j] * ks[j][l];
            }
            o[l] = acc;
        }
    }
}

/// Take the sensitivities `s` through the state step `step` (taken in mode `mode`): the
/// result is `work.end()`.
///
/// The lane loops are most of a flight with sensitivities: on a CPU with AVX2 they run in a
/// copy of this function compiled for it (4 lanes per instruction instead of SSE2's 2; the
/// FMU is built for baseline x86-64, so the choice is made at run time).
pub fn step(
    p: &Params,
    mode: &Mode,
    step: &Step<{ dynamics::N }>,
    forces: &StageForces,
    s: &Lanes,
    work: &mut Work,
) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above.
        unsafe { step_avx2(p, mode, step, forces, s, work) };
        return;
    }
    step_body(p, mode, step, forces, s, work);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn step_avx2(
    p: &Params,
    mode: &Mode,
    step: &Step<{ dynamics::N }>,
    forces: &StageForces,
    s: &Lanes,
    work: &mut Work,
) {
    step_body(p, mode, step, forces, s, work);
}

/// The same Runge-Kutta stages as the state's step, for the linear system of S: the stage
/// values S_i = S + h sum_j a_ij K_j and derivatives K_i at the state's stage points; the
/// result is the derivative of the step's result (for its step size).
#[inline(always)]
fn step_body(
    p: &Params,
    mode: &Mode,
    step: &Step<{ dynamics::N }>,
    forces: &StageForces,
    s: &Lanes,
    work: &mut Work,
) {
    let n = lanes(p).next_multiple_of(4);
    let Work {
        k,
        stage: si,
        thrust,
        start_valid,
    } = work;
    let stage = |i: usize, thrust: &mut [f64; LANES]| {
        let t = step.t + STAGE_TIMES[i] * step.h;
        let y = &step.stages[i];
        // The forces the state's step computed there (recomputed if it did not say).
        let f = forces[i].unwrap_or_else(|| dynamics::forces(p, *mode, t, y));
        Stage::at(p, mode, t, y, &f, thrust)
    };
    let h = step.h;
    // S's x row matters only on the rail (its exit's time depends on it); elsewhere it is
    // left as it was, and four rows are taken through the stages.
    let x_row = mode.phase == Phase::Rail;
    let first_row = if x_row { ROW_X } else { ROW_Z };
    if !x_row {
        si[ROW_X] = s[ROW_X];
    }
    if !*start_valid {
        stage(0, thrust).derivative(thrust, s, n, x_row, &mut k[0]);
        *start_valid = true;
    }
    for i in 1..STAGES {
        let row = &TABLEAU[i - 1];
        match i {
            1 => combine::<1>(s, k, row, h, n, first_row, si),
            2 => combine::<2>(s, k, row, h, n, first_row, si),
            3 => combine::<3>(s, k, row, h, n, first_row, si),
            4 => combine::<4>(s, k, row, h, n, first_row, si),
            5 => combine::<5>(s, k, row, h, n, first_row, si),
            _ => combine::<6>(s, k, row, h, n, first_row, si),
        }
        let (before, rest) = k.split_at_mut(i);
        let _ = before;
        stage(i, thrust).derivative(thrust, si, n, x_row, &mut rest[0]);
    }
}

/// The relative tolerance of the sensitivities' error control for the state's `rtol`:
/// 1e6 rtol, at most 1e-2. Looser than the state's because only h_max's derivatives are
/// published and an optimizer needs them to a few digits: at the default rel_tol 1e-8 the
/// thrust derivatives are within 7.9e-5 of the largest (the paper's rocket at 0.99 of the
/// neutral a0, against rel_tol 1e-13; `examples/accuracy_sweep.rs --sensitivities`) and the
/// default flight takes 57 steps (40 without sensitivities); 3e6 rtol gave 2e-4 for 5 % fewer
/// right-hand sides, 1e7 8e-3 for 8 %. At 1e-13 the tolerance is 1e-7, and the
/// central-difference tests agree to 1e-6 (tests/sensitivities.rs, docs/sensitivities.md).
pub fn tolerance(rtol: f64) -> f64 {
    (1e6 * rtol).min(1e-2)
}

/// The error estimate of the sensitivities' step from `s` (after [`step`]), on the scale
/// of `rtol`, for the rows of height and vertical velocity (the apogee's sensitivity is the
/// height row; the other rows feed it through the vertical velocity): relative to each
/// lane's own size, per group of rows (position, velocity, mass: a vector's rows weighted by
/// its length, as the state's), with a floor of 1e-3 of the largest lane of its kind (thrust
/// parameters, CD) so that a sensitivity a thousand times smaller than the others is not
/// resolved to rtol of itself.
pub fn error(p: &Params, h: f64, s: &Lanes, rtol: f64, work: &Work) -> f64 {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above.
        return unsafe { error_avx2(p, h, s, rtol, work) };
    }
    error_body(p, h, s, rtol, work)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn error_avx2(p: &Params, h: f64, s: &Lanes, rtol: f64, work: &Work) -> f64 {
    error_body(p, h, s, rtol, work)
}

#[inline(always)]
fn error_body(p: &Params, h: f64, s: &Lanes, rtol: f64, work: &Work) -> f64 {
    let n = lanes(p).next_multiple_of(4);
    let s_new = work.end();
    // The size of each lane's position and velocity vectors (rows x, z and vx, vz), the
    // larger of the step's two ends.
    let size = |a: usize, b: usize| -> [f64; LANES] {
        let mut out = [0.0; LANES];
        for l in 0..n {
            let start = s[a][l] * s[a][l] + s[b][l] * s[b][l];
            let end = s_new[a][l] * s_new[a][l] + s_new[b][l] * s_new[b][l];
            out[l] = start.max(end).sqrt();
        }
        out
    };
    let sizes = [size(ROW_X, ROW_Z), size(ROW_VX, ROW_VZ)];
    let mut sum = [0.0; LANES];
    for (row, size) in [ROW_Z, ROW_VZ].into_iter().zip(&sizes) {
        // Floors: 1e-3 of the largest lane of each kind (CD, thrust parameters). With 1e-2
        // the default flight took 144 steps instead of 156 at rel_tol 1e-10, but a clipped
        // curve that flames out had derivatives 1e-3 of the largest 2.5e-5 of it off
        // (tests/python/test_sensitivities.py).
        let thrust_floor = 1e-3 * size[1..n].iter().fold(0.0, |a: f64, &b| a.max(b));
        let floors = [1e-3 * size[CD_LANE], thrust_floor];
        let w: [f64; STAGES] = ERROR_WEIGHTS.map(|e| h * e);
        let ks: [&[f64]; STAGES] = std::array::from_fn(|j| &work.k[j][row][..n]);
        for l in 0..n {
            let mut e = 0.0;
            for j in 0..STAGES {
                e += w[j] * ks[j][l];
            }
            let scale = rtol * (size[l] + floors[(l != CD_LANE) as usize]) + f64::MIN_POSITIVE;
            sum[l] += (e / scale) * (e / scale);
        }
    }
    let worst = sum[..n].iter().fold(0.0, |a: f64, &b| a.max(b));
    let error = (worst / 2.0).sqrt();
    if error.is_nan() {
        f64::INFINITY
    } else {
        error
    }
}

/// d(height)/dp at `t + theta h` inside the step just taken from `s` by [`step`] (the
/// continuous extension of `Step::at`, lane by lane).
pub fn height_at(
    p: &Params,
    step: &Step<{ dynamics::N }>,
    s: &Lanes,
    theta: f64,
    work: &Work,
) -> [f64; LANES] {
    let (k, h, t1) = (&work.k, step.h, 1.0 - theta);
    let mut out = [0.0; LANES];
    for (l, out) in out.iter_mut().enumerate().take(lanes(p)) {
        let (y0, y1) = (s[ROW_Z][l], work.end()[ROW_Z][l]);
        let dy = y1 - y0;
        let bspl = h * k[0][ROW_Z][l] - dy;
        let r4 = dy - h * k[STAGES - 1][ROW_Z][l] - bspl;
        let r5 = h
            * (0..STAGES)
                .map(|j| DENSE_WEIGHTS[j] * k[j][ROW_Z][l])
                .sum::<f64>();
        *out = y0 + theta * (dy + t1 * (bspl + theta * (r4 + t1 * r5)));
    }
    out
}

/// S += (f- - f+) dtau/dp, the jump at an event at time tau(p), lane by lane.
pub fn jump(s: &mut Lanes, before: &State, after: &State, dtau: &[f64; LANES]) {
    for (row, &i) in s.iter_mut().zip(&ROW_OF) {
        let df = before[i] - after[i];
        for (x, d) in row.iter_mut().zip(dtau) {
            *x += df * d;
        }
    }
}

/// Rows used by the event functions.
pub const ROW_X: usize = 0;
pub const ROW_Z: usize = 1;
pub const ROW_VX: usize = 2;
pub const ROW_VZ: usize = 3;
pub const ROW_M: usize = 4;

const _: () = assert!(ROW_OF[ROW_X] == X && ROW_OF[ROW_Z] == Z && ROW_OF[ROW_M] == M);
const _: () = assert!(ROW_OF[ROW_VX] == VX && ROW_OF[ROW_VZ] == VZ);

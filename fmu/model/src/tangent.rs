//! Forward sensitivities of the flight: S = dy/dp for the thrust parameters and CD, carried
//! beside the state when the parameter `sensitivities` is on.
//!
//! Between events S follows the variational equations dS/dt = J S + df/dp, with J and df/dp
//! from `linearization.rs`; every thrust parameter acts through the delivered thrust alone,
//! so df/dp = (df/dF) (dF/dp) with dF/dp from `thrust::gradient`. They are taken through the
//! very Runge-Kutta stages of each accepted state step (`integrator::tangent_step`): S is then
//! the derivative of the computed flight for the step sizes the controller chose, and the
//! state's integration is the same with sensitivities on or off. At an event whose time
//! tau moves with the parameters (lift-off from the pad, rail exit, flame-out, the apogee
//! stop) the right-hand side jumps from f- to f+ and S jumps by (f- - f+) dtau/dp (see
//! `Flight::jump`); an event at a fixed time (burn end, a table point) moves nothing. At the
//! apogee vz = 0, so dh_max/dp is S's height row there.
//!
//! Lanes: lane 0 is CD, lanes 1.. the thrust parameters in the order of
//! `thrust::gradient` (a0, a[1..12], b[1..12] for the series; table_F[1..table_n] for the
//! table). The rows are the state components x, z, vx, vz, m.

use crate::dynamics::{self, Mode, State, M, VX, VZ, X, Z};
use crate::integrator::{self, Lanes, Step, TangentWork, STAGE_TIMES};
use crate::linearization;
use crate::params::{Params, ThrustModel, HARMONICS, TABLE_POINTS};
use crate::thrust;

/// Rows of S: the state components that the parameters move (the negative-impulse
/// integral is not among them).
pub const ROWS: usize = 5;
/// The state component of each row.
pub const ROW_OF: [usize; ROWS] = [X, Z, VX, VZ, M];
/// The most lanes: CD and the 64 table values (the series needs 25).
pub const LANES: usize = 1 + TABLE_POINTS;
/// The lane of CD.
pub const CD_LANE: usize = 0;

/// S, rows by lanes.
pub type TangentLanes = Lanes<ROWS, LANES>;

/// Scratch space for one `advance` with sensitivities.
pub type Work = TangentWork<ROWS, LANES>;

/// The sensitivities of a flight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tangent {
    /// S: d(state row) / d(lane), now.
    pub s: Lanes<ROWS, LANES>,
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

/// dF/dp (delivered thrust) per lane at time `t` where the linearization says whether the
/// thrust follows the command; lane 0 (CD) is 0.
#[inline]
pub fn thrust_gradient(p: &Params, t: f64, delivers: bool, lanes: usize) -> [f64; LANES] {
    let mut g = [0.0; LANES];
    if delivers {
        thrust::gradient(p, t, &mut g[1..lanes]);
    }
    g
}

/// dS/dt at time `t` and state `y` (mode `mode`) for the sensitivities `s`, into `k`.
#[inline]
fn derivative(
    p: &Params,
    mode: &Mode,
    t: f64,
    y: &State,
    s: &Lanes<ROWS, LANES>,
    lanes: usize,
    k: &mut Lanes<ROWS, LANES>,
) {
    let forces = dynamics::forces(p, *mode, t, y);
    let lin = linearization::linearize(p, mode, &forces, y);
    let g = thrust_gradient(p, t, lin.delivers, lanes);
    let [kx, kz, kvx, kvz, km] = k;
    let [_, sz, svx, svz, sm] = s;
    let (j, b) = (&lin.accel, &lin.thrust);
    for l in 0..lanes {
        kx[l] = lin.moves * svx[l];
        kz[l] = lin.moves * svz[l];
        kvx[l] =
            j[0][0] * sz[l] + j[0][1] * svx[l] + j[0][2] * svz[l] + j[0][3] * sm[l] + b[0] * g[l];
        kvz[l] =
            j[1][0] * sz[l] + j[1][1] * svx[l] + j[1][2] * svz[l] + j[1][3] * sm[l] + b[1] * g[l];
        km[l] = lin.mass_thrust * g[l];
    }
    kvx[CD_LANE] += lin.cd[0];
    kvz[CD_LANE] += lin.cd[1];
}

/// Take the sensitivities `s` through the state step `step` (taken in mode `mode`): the
/// result is `work.end()`.
pub fn step(
    p: &Params,
    mode: &Mode,
    step: &Step<{ dynamics::N }>,
    s: &Lanes<ROWS, LANES>,
    work: &mut Work,
) {
    let n = lanes(p);
    integrator::tangent_step(s, n, step.h, work, |i, si, ki| {
        let t = step.t + STAGE_TIMES[i] * step.h;
        derivative(p, mode, t, &step.stages[i], si, n, ki);
    })
}

/// The error estimate of the sensitivities' step from `s` (after [`step`]), on the scale
/// of `rtol`, for the rows of height and vertical velocity (the apogee's sensitivity is the
/// height row; the other rows feed it through the vertical velocity): relative to each
/// lane's own size, per group of rows (position, velocity, mass: a vector's rows weighted by
/// its length, as the state's), with a floor of 1e-3 of the largest lane of its kind (thrust
/// parameters, CD) so that a sensitivity a thousand times smaller than the others is not
/// resolved to rtol of itself.
#[allow(clippy::needless_range_loop)] // lanes index size and floor together
pub fn error(p: &Params, h: f64, s: &Lanes<ROWS, LANES>, rtol: f64, work: &Work) -> f64 {
    let s_new = work.end();
    const GROUPS: [usize; ROWS] = [0, 0, 1, 1, 2];
    let n = lanes(p);
    let mut size = [[0.0; LANES]; 3];
    for (row, &g) in GROUPS.iter().enumerate() {
        for l in 0..n {
            let m = s[row][l].abs().max(s_new[row][l].abs());
            size[g][l] += m * m;
        }
    }
    let mut floor = [[0.0; 2]; 3];
    for g in 0..3 {
        for l in 0..n {
            size[g][l] = size[g][l].sqrt();
            let kind = (l != CD_LANE) as usize;
            floor[g][kind] = f64::max(floor[g][kind], 1e-3 * size[g][l]);
        }
    }
    integrator::tangent_error(n, &[ROW_Z, ROW_VZ], h, work, |row, l| {
        let g = GROUPS[row];
        rtol * (size[g][l] + floor[g][(l != CD_LANE) as usize]) + f64::MIN_POSITIVE
    })
}

/// d(height)/dp at `t + theta h` inside the step just taken from `s` by [`step`].
pub fn height_at(
    p: &Params,
    step: &Step<{ dynamics::N }>,
    s: &Lanes<ROWS, LANES>,
    theta: f64,
    work: &Work,
) -> [f64; LANES] {
    integrator::tangent_at(s, work.end(), lanes(p), step.h, theta, ROW_Z, work)
}

/// S += (f- - f+) dtau/dp, the jump at an event at time tau(p), lane by lane.
pub fn jump(s: &mut Lanes<ROWS, LANES>, before: &State, after: &State, dtau: &[f64; LANES]) {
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

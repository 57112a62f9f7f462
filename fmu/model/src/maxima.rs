//! The sensitivities of the path maxima `q_max` and `g_load_max`: the derivative of a
//! maximum over time is the derivative of the quantity at the time of the maximum, taken from
//! the state's sensitivities S there (`tangent.rs`) and the quantity's partial derivatives.
//!
//! Where the maximum sits at an event whose time tau moves with the parameters (the
//! g-load's at a flame-out, which ends the thrust), the quantity there is its value just
//! before tau, and its derivative gains the term dQ/dt(tau-) dtau/dp (`Flight::jump`).
//! Where it sits at the burn end (a fixed time) no such term arises. Where two peaks
//! exchange the lead the maximum has a kink in the parameters and the output is the
//! derivative of the peak that is highest at the parameters given. docs/sensitivities.md.

use crate::atmosphere::G0;
use crate::dynamics::{self, Forces, Mode, Phase, State, M, VX, VY, VZ, Z};
use crate::linearization::{self, AirForceSlopes};
use crate::params::{DragModel, Params};
use crate::tangent::{self, Lanes, CD_LANE, LANES, ROW_M, ROW_VX, ROW_VY, ROW_VZ, ROW_Z};

/// The rows of S the maxima depend on.
pub(crate) const ROWS: [usize; 5] = [ROW_Z, ROW_VX, ROW_VZ, ROW_VY, ROW_M];

/// A point of the flight, with what the partial derivatives of q and the g-load need.
pub(crate) struct Point<'a> {
    p: &'a Params,
    mode: &'a Mode,
    y: &'a State,
    f: &'a Forces,
    slopes: AirForceSlopes,
    /// The air-relative velocity's direction (x, z, y); the launch direction when it is 0.
    u: [f64; 3],
}

/// A small change of the flight: of the height, the velocity (x, z, y), the mass, the
/// delivered thrust and CD.
#[derive(Clone, Copy, Default)]
pub(crate) struct Change {
    pub dz: f64,
    pub dv: [f64; 3],
    pub dm: f64,
    pub df: f64,
    pub dcd: f64,
}

impl<'a> Point<'a> {
    pub(crate) fn new(p: &'a Params, mode: &'a Mode, y: &'a State, f: &'a Forces) -> Self {
        let a = &mode.angles;
        let (ux, uz, uy) = f.air_direction((a.cos_gamma0, a.sin_gamma0));
        let u = [ux, uz, uy];
        Self {
            p,
            mode,
            y,
            f,
            slopes: linearization::air_force_slopes(p, mode, f, y[Z]),
            u,
        }
    }

    /// The change of the air-relative velocity (x, z, y) and of its size.
    fn air(&self, c: &Change) -> ([f64; 3], f64) {
        let s = &self.slopes;
        let da = [c.dv[0] - s.wind * c.dz, c.dv[1], c.dv[2] - s.wind_y * c.dz];
        let u = self.u;
        (da, u[0] * da[0] + u[1] * da[1] + u[2] * da[2])
    }

    /// The change of q = rho V^2 / 2.
    pub(crate) fn q(&self, c: &Change) -> f64 {
        if self.mode.phase == Phase::Ended {
            return 0.0;
        }
        let (_, dv) = self.air(c);
        let f = self.f;
        f.q * self.slopes.dln_rho * c.dz + f.air.density * f.airspeed * dv
    }

    /// The change of the g-load |thrust + air force| / (m g0) (`dynamics::specific_force`).
    pub(crate) fn g_load(&self, c: &Change) -> f64 {
        let (f, a, s) = (self.f, &self.mode.angles, &self.slopes);
        let m = self.y[M];
        let (da, dv) = self.air(c);
        let d_drag = s.d_v * dv + s.d_z * c.dz + s.d_cd * c.dcd;
        let d_lift = s.l_v * dv + s.l_z * c.dz;
        let (size, d_size) = match self.mode.phase {
            Phase::Ended => return 0.0,
            Phase::Free => {
                // Along and normal to the air-relative velocity.
                let along = f.thrust * a.cos_alpha - f.drag;
                let normal = f.thrust * a.sin_alpha + f.lift;
                let size = along.hypot(normal);
                let d_along = a.cos_alpha * c.df - d_drag;
                let d_normal = a.sin_alpha * c.df + d_lift;
                let d = if size > 0.0 {
                    (along * d_along + normal * d_normal) / size
                } else {
                    0.0
                };
                (size, d)
            }
            Phase::Pad | Phase::Rail => {
                // Thrust along the launch direction turned by alpha_T, drag along -u, lift
                // along the pitch normal n (lift is 0 out of the launch plane, where
                // sensitivities require CL = 0).
                let u = self.u;
                let (nx, nz, ny) = dynamics::pitch_normal(u[0], u[1], u[2]);
                let n = [nx, nz, ny];
                let t = [
                    a.cos_alpha * a.cos_gamma0 - a.sin_alpha * a.sin_gamma0,
                    a.cos_alpha * a.sin_gamma0 + a.sin_alpha * a.cos_gamma0,
                    0.0,
                ];
                let force: [f64; 3] =
                    std::array::from_fn(|i| f.thrust * t[i] - f.drag * u[i] + f.lift * n[i]);
                let size = (force[0] * force[0] + force[1] * force[1] + force[2] * force[2]).sqrt();
                // du = (da - u (u . da)) / V; in the launch plane n = (-uz, ux), dn likewise.
                let v = f.airspeed;
                let du: [f64; 3] = if v > 0.0 {
                    std::array::from_fn(|i| (da[i] - u[i] * dv) / v)
                } else {
                    [0.0; 3]
                };
                let dn = [-du[1], du[0], 0.0];
                let d_force: [f64; 3] = std::array::from_fn(|i| {
                    c.df * t[i] - d_drag * u[i] - f.drag * du[i] + d_lift * n[i] + f.lift * dn[i]
                });
                let d = if size > 0.0 {
                    (force[0] * d_force[0] + force[1] * d_force[1] + force[2] * d_force[2]) / size
                } else {
                    0.0
                };
                (size, d)
            }
        };
        (d_size - size * c.dm / m) / (m * G0)
    }

    /// The thrust's sensitivity lanes dF/dp here (delivered thrust, `thrust_scale` in it).
    fn thrust_lanes(&self, t: f64) -> [f64; LANES] {
        let delivers = self.mode.thrust_on && self.f.command >= 0.0;
        let mut g = [0.0; LANES];
        tangent::thrust_gradient(self.p, t, delivers, &mut g);
        if self.p.thrust_scale != 1.0 {
            g = g.map(|x| x * self.p.thrust_scale);
        }
        g
    }

    /// The derivatives of (q, g-load) by lane at time `t`, the state's sensitivities there
    /// being `s` (the rows of [`ROWS`]).
    pub(crate) fn gradients(&self, t: f64, s: &Lanes) -> ([f64; LANES], [f64; LANES]) {
        let thrust = self.thrust_lanes(t);
        let cd_applies = self.p.drag_model == DragModel::Constant;
        let (mut q, mut g) = ([0.0; LANES], [0.0; LANES]);
        for l in 0..tangent::lanes(self.p) {
            let c = Change {
                dz: s[ROW_Z][l],
                dv: [s[ROW_VX][l], s[ROW_VZ][l], s[ROW_VY][l]],
                dm: s[ROW_M][l],
                df: thrust[l],
                dcd: if l == CD_LANE && cd_applies { 1.0 } else { 0.0 },
            };
            (q[l], g[l]) = (self.q(&c), self.g_load(&c));
        }
        (q, g)
    }

    /// The rates of change (dq/dt, dg/dt) along the flight, whose state changes at `dy` and
    /// thrust at `df` (N/s, delivered).
    pub(crate) fn rates(&self, dy: &State, df: f64) -> (f64, f64) {
        let c = Change {
            dz: dy[Z],
            dv: [dy[VX], dy[VZ], dy[VY]],
            dm: dy[M],
            df,
            dcd: 0.0,
        };
        (self.q(&c), self.g_load(&c))
    }
}

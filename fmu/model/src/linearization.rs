//! The partial derivatives of the equations of motion (`dynamics.rs`) at one point: what the
//! variational equations of the sensitivities (`tangent.rs`) multiply.
//!
//! Only the accelerations depend on the state in a way that needs work: dx/dt = vx and
//! dz/dt = vz are linear, and dm/dt = -F / (g Isp) depends on the thrust alone. The
//! accelerations depend on the height z (through the air: density, speed of sound,
//! viscosity, and the wind), on the velocity (through the air-relative velocity), on the mass,
//! on the delivered thrust F and on CD. Written out by the chain rule below, and checked
//! against central differences of `dynamics::rhs` in the tests at the end.
//!
//! In free flight, with the air-relative velocity v_a = v - w(z), its speed V, direction
//! u = v_a / V and normal n = (-u_z, u_x), the acceleration is alpha u + beta n - g e_z with
//! alpha = (F cos(alpha_T) - D) / m and beta = (F sin(alpha_T) + L) / m. Since du/dv_a =
//! n n' / V and dn/dv_a = -u n' / V,
//!
//!   d(accel)/dv_a = -(dD/dV / m) u u' + (alpha / V) n n' + (dL/dV / m) n u' - (beta / V) u n'.
//!
//! Out of the launch plane (`Mode::cross`: a crosswind) the same holds in three dimensions
//! with n n' replaced by I - u u', for beta = 0: without lift and thrust angle (`CL` = 0,
//! `alpha_T` = 0, which `Params::check_consistency` requires of sensitivities in a
//! crosswind), so the normal's own derivative does not enter. In the launch plane the
//! crossrange rows and column are zero and left out (the crossrange velocity then neither
//! moves nor feeds the other rows).

use crate::atmosphere;
use crate::dynamics::{Forces, Mode, Phase, State, M, VX, VY, VZ, X, Z};
use crate::params::{DragModel, Params};
use crate::{aero, piecewise};

/// The columns of [`Linearization::accel`]: the state components the accelerations depend on.
pub const COLUMNS: [usize; 5] = [Z, VX, VZ, M, VY];

/// Partial derivatives of the right-hand side at one point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Linearization {
    /// d(dvx/dt, dvz/dt, dvy/dt) / d(z, vx, vz, m, vy) (the crossrange row and column zero in
    /// the launch plane).
    pub accel: [[f64; 5]; 3],
    /// d(dvx/dt, dvz/dt, dvy/dt) / d(thrust command): per newton of the command, which
    /// `thrust_scale` times delivers.
    pub thrust: [f64; 3],
    /// d(dvx/dt, dvz/dt, dvy/dt) / dCD (zero unless the drag model is the constant CD).
    pub cd: [f64; 3],
    /// d(dm/dt) / d(thrust command).
    pub mass_thrust: f64,
    /// The delivered thrust follows the command here (the motor burns and the command is
    /// not negative): dF/dcommand is 1, else 0.
    pub delivers: bool,
    /// The position moves with the velocity (rail and free flight): 1, else 0 (pad, ended).
    pub moves: f64,
}

/// Derivatives of the drag and lift magnitudes.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct AirForceSlopes {
    /// dD/dV, dD/dz (at fixed air-relative velocity), dD/dCD.
    pub d_v: f64,
    pub d_z: f64,
    pub d_cd: f64,
    pub l_v: f64,
    pub l_z: f64,
    /// The wind's slope dw/dz, along and across the launch plane.
    pub wind: f64,
    pub wind_y: f64,
    /// d ln(rho) / dz.
    pub dln_rho: f64,
}

pub(crate) fn air_force_slopes(p: &Params, mode: &Mode, f: &Forces, z: f64) -> AirForceSlopes {
    let v = f.airspeed;
    let (dln_t_dh, dln_rho_dh) = atmosphere::log_slopes_in_layer(&f.air, mode.layer);
    let dh_dz = if p.geopotential {
        atmosphere::geopotential_slope(p.h0 + z)
    } else {
        1.0
    };
    let (dln_t, dln_rho) = (dln_t_dh * dh_dz, dln_rho_dh * dh_dz);
    // Pressure drag q S CD(M): q = rho V^2 / 2, M = V / a(z), d ln a / dz = d ln T / dz / 2.
    let (cd, d_cd, mut d_v, mut d_z) = match p.drag_model {
        DragModel::Constant => (
            p.cd,
            f.q * p.s_ref,
            p.s_ref * p.cd * f.air.density * v,
            p.s_ref * f.q * p.cd * dln_rho,
        ),
        DragModel::MachTable => {
            let (ms, cds) = aero::table(p);
            let k = mode.cd_segment;
            let a = f.air.speed_of_sound();
            let mach = v / a;
            let cd = piecewise::in_segment(ms, cds, mach, k);
            let slope = piecewise::slope_in_segment(ms, cds, k);
            (
                cd,
                0.0,
                p.s_ref * (cd * f.air.density * v + f.q * slope / a),
                p.s_ref * f.q * (cd * dln_rho - slope * mach * 0.5 * dln_t),
            )
        }
    };
    let pressure = f.q * p.s_ref * cd;
    if p.skin_friction && v > 0.0 {
        // D_f = Cf(Re) q pi d L with Cf = c Re^-k and Re = rho V L / mu(T):
        // d ln D_f = (2 - k) d ln V + (1 - k) d ln rho + k d ln mu.
        let friction = f.drag - pressure;
        let re = f.air.density * v * p.l / f.air.viscosity();
        let k = if re < 5e5 { 0.5 } else { 1.0 / 7.0 };
        let t = f.air.temperature;
        let dln_mu = (1.5 - t / (t + 110.4)) * dln_t;
        let friction = friction - f.q * f.chute_area;
        d_v += friction * (2.0 - k) / v;
        d_z += friction * ((1.0 - k) * dln_rho + k * dln_mu);
    }
    if f.chute_area != 0.0 {
        // The recovery devices' q CD S.
        d_v += f.chute_area * f.air.density * v;
        d_z += f.chute_area * f.q * dln_rho;
    }
    let (wind, wind_y) = mode.wind.slope();
    AirForceSlopes {
        d_v,
        d_z,
        d_cd,
        l_v: if v > 0.0 { 2.0 * f.lift / v } else { 0.0 },
        l_z: f.lift * dln_rho,
        wind,
        wind_y,
        dln_rho,
    }
}

/// The partial derivatives at the point `y` whose forces are `f`.
pub fn linearize(p: &Params, mode: &Mode, f: &Forces, y: &State) -> Linearization {
    let mut lin = Linearization {
        mass_thrust: -1.0 / p.exhaust_velocity(),
        // At a command of exactly zero, the side where it is rising (a table that starts
        // from zero at ignition): taking dF/dcommand = 0 there would make the first stage's
        // derivative disagree with every other stage's.
        delivers: mode.thrust_on && f.command >= 0.0,
        ..Linearization::default()
    };
    let a = &mode.angles;
    let (cg0, sg0, ca, sa) = (a.cos_gamma0, a.sin_gamma0, a.cos_alpha, a.sin_alpha);
    let m = y[M];
    let v = f.airspeed;
    let slopes = air_force_slopes(p, mode, f, y[Z]);
    if mode.cross {
        linearize_across(p, mode, f, y, &slopes, &mut lin);
        return scaled(p, lin);
    }
    let (u, n) = if v > 0.0 {
        let u = [f.air_vx / v, f.air_vz / v];
        (u, [-u[1], u[0]])
    } else {
        ([cg0, sg0], [-sg0, cg0])
    };
    match mode.phase {
        Phase::Pad | Phase::Ended => {}
        Phase::Free => {
            lin.moves = 1.0;
            // Reciprocals once: a dozen divisions were most of this function's time.
            let inv_m = 1.0 / m;
            let alpha = (f.thrust * ca - f.drag) * inv_m;
            let beta = (f.thrust * sa + f.lift) * inv_m;
            // The coefficients of u u', n n', n u', u n' in d(accel)/d(v_a).
            let (cuu, cnn, cnu, cun) = if v > 0.0 {
                let inv_v = 1.0 / v;
                (
                    -slopes.d_v * inv_m,
                    alpha * inv_v,
                    slopes.l_v * inv_m,
                    -beta * inv_v,
                )
            } else {
                (0.0, 0.0, 0.0, 0.0)
            };
            for r in 0..2 {
                // d(accel_r)/d(v_a), columns vx and vz.
                let dv: [f64; 2] = std::array::from_fn(|c| {
                    cuu * u[r] * u[c] + cnn * n[r] * n[c] + cnu * n[r] * u[c] + cun * u[r] * n[c]
                });
                let dz = (-slopes.d_z * u[r] + slopes.l_z * n[r]) * inv_m - dv[0] * slopes.wind;
                lin.accel[r] = [dz, dv[0], dv[1], -(alpha * u[r] + beta * n[r]) * inv_m, 0.0];
                lin.thrust[r] = (ca * u[r] + sa * n[r]) * inv_m;
                lin.cd[r] = -slopes.d_cd * inv_m * u[r];
            }
        }
        Phase::Rail => {
            lin.moves = 1.0;
            // The component along the rail e = (cos gamma0, sin gamma0) of the air forces:
            // -D (u . e) + L (u . e'), e' = (sin gamma0, -cos gamma0).
            let (e, e2) = ([cg0, sg0], [sg0, -cg0]);
            let dot = |x: [f64; 2], y: [f64; 2]| x[0] * y[0] + x[1] * y[1];
            let (ue, ue2) = (dot(u, e), dot(u, e2));
            let aero = -f.drag * ue + f.lift * ue2;
            let along = (f.thrust * ca + aero) / m - p.g * sg0;
            let s = y[X] * cg0 + y[Z] * sg0;
            let speed = y[VX] * cg0 + y[VZ] * sg0;
            if s <= 0.0 && speed <= 0.0 && along < 0.0 {
                return lin; // resting against the rail's foot: nothing moves
            }
            let dv: [f64; 2] = std::array::from_fn(|c| {
                if v > 0.0 {
                    -slopes.d_v * ue * u[c] - f.drag / v * dot(e, n) * n[c]
                        + slopes.l_v * ue2 * u[c]
                        + f.lift / v * dot(e2, n) * n[c]
                } else {
                    0.0
                }
            });
            let dz = -slopes.d_z * ue + slopes.l_z * ue2 - dv[0] * slopes.wind;
            let row = [
                dz / m,
                dv[0] / m,
                dv[1] / m,
                -(f.thrust * ca + aero) / (m * m),
                0.0,
            ];
            for (r, dir) in [cg0, sg0].into_iter().enumerate() {
                lin.accel[r] = row.map(|x| x * dir);
                lin.thrust[r] = ca / m * dir;
                lin.cd[r] = -slopes.d_cd * ue / m * dir;
            }
        }
    }
    scaled(p, lin)
}

/// The thrust partials per newton of the command: `thrust_scale` times those per newton
/// delivered.
#[inline(always)]
fn scaled(p: &Params, mut lin: Linearization) -> Linearization {
    let k = p.thrust_scale;
    if k != 1.0 {
        lin.thrust = lin.thrust.map(|x| x * k);
        lin.mass_thrust *= k;
    }
    lin
}

/// [`linearize`] out of the launch plane, for beta = 0 (no lift, no thrust angle): the
/// components in the order (x, z, y); rows vx, vz, vy; columns z, vx, vz, m, vy.
fn linearize_across(
    p: &Params,
    mode: &Mode,
    f: &Forces,
    y: &State,
    slopes: &AirForceSlopes,
    lin: &mut Linearization,
) {
    let a = &mode.angles;
    let (cg0, sg0, ca) = (a.cos_gamma0, a.sin_gamma0, a.cos_alpha);
    let (m, v) = (y[M], f.airspeed);
    let inv_m = 1.0 / m;
    let (ux, uz, uy) = f.air_direction((cg0, sg0));
    let u = [ux, uz, uy];
    let dot = |x: [f64; 3], y: [f64; 3]| x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
    // -(d accel / d v_a) dw/dz, the wind's share of d accel / dz (w has no z component).
    let wind = |dv: &[f64; 3]| -(dv[0] * slopes.wind + dv[2] * slopes.wind_y);
    match mode.phase {
        Phase::Pad | Phase::Ended => {}
        Phase::Free => {
            lin.moves = 1.0;
            let alpha = (f.thrust * ca - f.drag) * inv_m;
            let (cuu, cii) = if v > 0.0 {
                (-slopes.d_v * inv_m, alpha / v)
            } else {
                (0.0, 0.0)
            };
            for r in 0..3 {
                let dv: [f64; 3] = std::array::from_fn(|c| {
                    let identity = if r == c { 1.0 } else { 0.0 };
                    cuu * u[r] * u[c] + cii * (identity - u[r] * u[c])
                });
                let dz = -slopes.d_z * u[r] * inv_m + wind(&dv);
                lin.accel[r] = [dz, dv[0], dv[1], -alpha * u[r] * inv_m, dv[2]];
                lin.thrust[r] = ca * u[r] * inv_m;
                lin.cd[r] = -slopes.d_cd * inv_m * u[r];
            }
        }
        Phase::Rail => {
            lin.moves = 1.0;
            // The drag's component along the rail e: -D (u . e).
            let e = [cg0, sg0, 0.0];
            let ue = dot(u, e);
            let aero = -f.drag * ue;
            let along = (f.thrust * ca + aero) * inv_m - p.g * sg0;
            let s = y[X] * cg0 + y[Z] * sg0;
            let speed = y[VX] * cg0 + y[VZ] * sg0;
            if s <= 0.0 && speed <= 0.0 && along < 0.0 {
                return; // resting against the rail's foot: nothing moves
            }
            let dv: [f64; 3] = std::array::from_fn(|c| {
                if v > 0.0 {
                    -slopes.d_v * ue * u[c] - f.drag / v * (e[c] - ue * u[c])
                } else {
                    0.0
                }
            });
            let dz = -slopes.d_z * ue + wind(&dv);
            let row = [
                dz * inv_m,
                dv[0] * inv_m,
                dv[1] * inv_m,
                -(f.thrust * ca + aero) * inv_m * inv_m,
                dv[2] * inv_m,
            ];
            for (r, dir) in [cg0, sg0].into_iter().enumerate() {
                lin.accel[r] = row.map(|x| x * dir);
                lin.thrust[r] = ca * inv_m * dir;
                lin.cd[r] = -slopes.d_cd * ue * inv_m * dir;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{self, Angles, N};
    use crate::params::{DragModel, CD_TABLE_POINTS};
    use crate::{thrust, wind};

    fn mode(p: &Params, phase: Phase, y: &State) -> Mode {
        let h = dynamics::isa_altitude(p, y[Z]);
        let mut m = Mode {
            phase,
            thrust_on: true,
            layer: atmosphere::layer_of(h),
            angles: Angles::of(p),
            harmonics: thrust::harmonics_in_use(p),
            wind_segment: wind::segment_of(p, y[Z]),
            wind: wind::Frame::of(p).segment(wind::segment_of(p, y[Z])),
            chute_area: (0.0, 0.0),
            cross: wind::Frame::of(p).crosses() || y[VY] != 0.0,
            cd_segment: 0,
        };
        m.cd_segment = aero::segment_of(p, dynamics::forces(p, m, 1.0, y).mach());
        m
    }

    /// Every partial derivative against a central difference of the right-hand side, for
    /// vehicles that switch on each term: lift and thrust angle, a sheared wind, a CD(Mach)
    /// table, skin friction (laminar and turbulent), geopotential altitude, and the rail.
    #[test]
    #[allow(clippy::needless_range_loop)] // rows of the analytic and the difference side by side
    fn partials_match_central_differences_of_the_right_hand_side() {
        let mut vehicles = vec![];
        let mut p = Params {
            cl: 0.2,
            alpha_t: 0.03,
            ..Params::default()
        };
        vehicles.push((
            p,
            Phase::Free,
            [10.0, 2500.0, 40.0, 300.0, 30.0, 0.0, 0.0, 0.0],
        ));
        p.wind_n = 3;
        p.wind_h[..3].copy_from_slice(&[0.0, 1000.0, 5000.0]);
        p.wind_speed[..3].copy_from_slice(&[3.0, 12.0, -4.0]);
        p.skin_friction = true;
        p.geopotential = true;
        p.h0 = 1400.0;
        vehicles.push((
            p,
            Phase::Free,
            [10.0, 2500.0, 40.0, 300.0, 30.0, 0.0, 0.0, 0.0],
        ));
        vehicles.push((
            p,
            Phase::Free,
            [10.0, 12500.0, 40.0, 80.0, 25.0, 0.0, 0.0, 0.0],
        ));
        // Laminar skin friction: a slow, short body high up.
        let mut slow = p;
        slow.l = 0.05;
        vehicles.push((
            slow,
            Phase::Free,
            [10.0, 9000.0, 2.0, 6.0, 30.0, 0.0, 0.0, 0.0],
        ));
        p.drag_model = DragModel::MachTable;
        p.cd_table_n = 4;
        p.cd_table_mach[..4].copy_from_slice(&[0.3, 0.8, 1.2, 2.0]);
        p.cd_table_cd[..4].copy_from_slice(&[0.3, 0.35, 0.6, 0.4]);
        assert!(p.cd_table_n as usize <= CD_TABLE_POINTS);
        vehicles.push((
            p,
            Phase::Free,
            [10.0, 2500.0, 40.0, 300.0, 30.0, 0.0, 0.0, 0.0],
        ));
        p.rail_length = 5.0;
        p.gamma0 = 80_f64.to_radians();
        let (c, s) = (p.gamma0.cos(), p.gamma0.sin());
        vehicles.push((
            p,
            Phase::Rail,
            [2.0 * c, 2.0 * s, 30.0 * c, 30.0 * s, 34.0, 0.0, 0.0, 0.0],
        ));
        // Out of the launch plane: a sheared crosswind turning with height, on the rail and
        // in free flight (no lift, no thrust angle), and under a parachute.
        let mut q = p;
        (q.cl, q.alpha_t, q.drag_model) = (0.0, 0.0, DragModel::Constant);
        q.wind_from[..3].copy_from_slice(&[4.0, 4.5, 5.5]);
        q.wind_scale = 1.3;
        q.thrust_scale = 1.2;
        vehicles.push((
            q,
            Phase::Rail,
            [2.0 * c, 2.0 * s, 30.0 * c, 30.0 * s, 34.0, 0.0, 0.0, 0.0],
        ));
        vehicles.push((
            q,
            Phase::Free,
            [10.0, 2500.0, 40.0, 300.0, 30.0, 0.0, 3.0, -7.0],
        ));
        q.skin_friction = false;
        vehicles.push((
            q,
            Phase::Free,
            [10.0, 800.0, 20.0, -30.0, 24.0, 0.0, 3.0, -7.0],
        ));
        for (p, phase, y) in vehicles {
            let mut md = mode(&p, phase, &y);
            if y[Z] == 800.0 {
                md.chute_area = (3.0, 0.25); // a device filling
            }
            let rows = if md.cross { 3 } else { 2 };
            let columns = if md.cross { 5 } else { 4 };
            let f = dynamics::forces(&p, md, 1.0, &y);
            let lin = linearize(&p, &md, &f, &y);
            let accel = |p: &Params, y: &State| {
                let mut dy = [0.0; N];
                dynamics::rhs(p, md, 1.0, y, &mut dy);
                [dy[VX], dy[VZ], dy[VY]]
            };
            let central = |g: &dyn Fn(f64) -> [f64; 3], d: f64| {
                let (hi, lo) = (g(d), g(-d));
                std::array::from_fn::<f64, 3, _>(|r| (hi[r] - lo[r]) / (2.0 * d))
            };
            let close = |a: f64, b: f64, what: &str| {
                assert!(
                    (a - b).abs() <= 1e-6 * b.abs().max(1e-3),
                    "{what} in {phase:?}: analytic {a}, central difference {b}"
                )
            };
            assert!(md.cross || lin.accel[2] == [0.0; 5]);
            for (col, &i) in COLUMNS.iter().enumerate().take(columns) {
                let d = 1e-4 * y[i].abs().max(1.0);
                let fd = central(
                    &|e| {
                        let mut z = y;
                        z[i] += e;
                        accel(&p, &z)
                    },
                    d,
                );
                for r in 0..rows {
                    close(
                        lin.accel[r][col],
                        fd[r],
                        &format!("d accel[{r}] / d y[{i}]"),
                    );
                }
            }
            // Thrust: a constant series a0 is the delivered thrust itself.
            let fd = central(
                &|e| {
                    let mut q = p;
                    q.a0 += e;
                    accel(&q, &y)
                },
                1.0,
            );
            for r in 0..rows {
                close(lin.thrust[r], fd[r], "d accel / dF");
            }
            let fd = central(
                &|e| {
                    let mut q = p;
                    q.cd += e;
                    accel(&q, &y)
                },
                1e-3,
            );
            for r in 0..rows {
                close(lin.cd[r], fd[r], "d accel / dCD");
            }
            assert!(lin.delivers);
            close(
                lin.mass_thrust,
                -p.thrust_scale / p.exhaust_velocity(),
                "d mdot / dF",
            );
        }
    }
}

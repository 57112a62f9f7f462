//! Equations of motion: the paper's eq. 2.4 to 2.7 for a point mass over a flat,
//! non-rotating Earth with constant gravity, written in Cartesian velocity and in three
//! dimensions.
//!
//! The paper integrates (V, gamma, h, r); its gamma-dot = (... - g cos gamma) / V is singular
//! at V = 0, which is why it starts at V0 = 1e-3 m/s. In Cartesian velocity the same
//! equations are regular everywhere: V = |v| and gamma are reported as outputs. The frame is
//! the launch frame: x along the launch azimuth (`azimuth`, downrange), y to its right
//! (crossrange), z up; east and north are outputs. The forces are the same as the paper's:
//! thrust at alpha_T to the velocity, drag along -v, lift normal to v (towards the upper side
//! of the path), weight. Lift and alpha_T act in the pitch plane: the plane of the velocity
//! and the launch plane's normal (the y axis), so a flight without crosswind stays in the
//! launch plane and is the paper's, bit for bit (its y components are exact zeros).
//!
//! With wind (`wind.rs`) the aerodynamic forces, q and the Mach number follow the
//! air-relative velocity v - w, and in free flight so does the thrust (a stable rocket
//! weathercocks into the wind, a crosswind too); on the rail the thrust acts along the rail
//! and only the force components along the rail move the vehicle. In calm air v - w is v, bit
//! for bit. Deployed recovery devices add their drag area to the body's (`Mode::chute_area`).

use crate::atmosphere::{self, Air};
use crate::params::{DragModel, Params};
use crate::{aero, thrust, wind};

/// Length of the state vector.
pub const N: usize = 8;
/// The integrated state: position, velocity, mass, the integral of the negative part of
/// the thrust command, then the crossrange position and velocity (appended, so that the
/// planar components keep their places).
pub type State = [f64; N];
/// Downrange distance, along the launch azimuth, m.
pub const X: usize = 0;
/// Altitude h, m.
pub const Z: usize = 1;
/// Horizontal velocity, m/s.
pub const VX: usize = 2;
/// Vertical velocity, m/s.
pub const VZ: usize = 3;
/// Mass, kg.
pub const M: usize = 4;
/// Integral of max(0, -command) over the burn, N s.
pub const NEG_IMPULSE: usize = 5;
/// Crossrange distance, to the right of the launch azimuth, m.
pub const Y: usize = 6;
/// Crossrange velocity, m/s.
pub const VY: usize = 7;

/// Where the vehicle is in its flight; the equations differ between phases.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Resting on the pad: thrust does not yet exceed the weight component along the launch
    /// direction. Nothing moves; propellant burns.
    Pad = 0,
    /// Constrained to the launch rail (only with `rail_length > 0`).
    Rail = 1,
    /// Free flight, boost and coast.
    Free = 2,
    /// The flight is over: ground impact, or apogee when `end_at_apogee` is set. The state
    /// is frozen.
    Ended = 3,
}

impl Phase {
    pub fn from_u8(v: u8) -> Option<Self> {
        [Self::Pad, Self::Rail, Self::Free, Self::Ended]
            .into_iter()
            .find(|p| *p as u8 == v)
    }
}

/// Sines and cosines of the launch and thrust angles, computed once per step rather than
/// in every right-hand-side evaluation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Angles {
    pub sin_gamma0: f64,
    pub cos_gamma0: f64,
    pub sin_alpha: f64,
    pub cos_alpha: f64,
}

impl Angles {
    pub fn of(p: &Params) -> Self {
        let (sin_gamma0, cos_gamma0) = p.gamma0.sin_cos();
        let (sin_alpha, cos_alpha) = p.alpha_t.sin_cos();
        Self {
            sin_gamma0,
            cos_gamma0,
            sin_alpha,
            cos_alpha,
        }
    }
}

/// What is switched on between two events. The integrator never steps across a change.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    pub phase: Phase,
    /// Inside the burn window with propellant left.
    pub thrust_on: bool,
    /// The ISA layer whose formula gives the air (see `atmosphere::isa_in_layer`).
    pub layer: usize,
    pub angles: Angles,
    /// Highest Fourier harmonic with a nonzero coefficient (the series stops there).
    pub harmonics: usize,
    /// The wind profile's segment whose line gives the wind, and that line in the launch
    /// frame.
    pub wind_segment: usize,
    pub wind: wind::Segment,
    /// The deployed recovery devices' drag area, m2: `chute_area.0 + chute_area.1 * t`
    /// (each device's area grows linearly while it fills, then stays).
    pub chute_area: (f64, f64),
    /// The flight leaves the launch plane: the wind crosses it, or the vehicle moves across
    /// it. Otherwise the crossrange components stay exact zeros, and the sensitivities skip
    /// them (`linearization.rs`, `tangent.rs`).
    pub cross: bool,
    /// The CD table's segment whose line gives CD (see `aero::drag_coefficient_in_segment`).
    pub cd_segment: usize,
}

/// Forces and air data at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Forces {
    /// Delivered thrust, N (never negative).
    pub thrust: f64,
    /// Thrust command of the model, N (the Fourier series may be negative).
    pub command: f64,
    /// Drag, pressure plus (when on) skin friction plus the recovery devices', N.
    pub drag: f64,
    /// The deployed recovery devices' drag area, m2.
    pub chute_area: f64,
    pub lift: f64,
    /// Dynamic pressure of the air-relative speed, Pa.
    pub q: f64,
    /// Horizontal wind in the launch frame, m/s.
    pub wind: (f64, f64),
    /// Air-relative velocity v - w, m/s.
    pub air_vx: f64,
    pub air_vz: f64,
    pub air_vy: f64,
    /// Air-relative speed |v - w|, m/s.
    pub airspeed: f64,
    pub air: Air,
}

impl Forces {
    /// Mach number of the air-relative speed.
    pub fn mach(&self) -> f64 {
        self.airspeed / self.air.speed_of_sound()
    }

    /// Unit vector (x, z, y) of the air-relative velocity; `fallback` when the vehicle
    /// moves with the air.
    #[inline]
    pub(crate) fn air_direction(&self, fallback: (f64, f64)) -> (f64, f64, f64) {
        if self.airspeed > 0.0 {
            let inv = 1.0 / self.airspeed;
            if self.air_vy == 0.0 {
                // (Divisions, as the planar flight always took them: bit for bit.)
                (
                    self.air_vx / self.airspeed,
                    self.air_vz / self.airspeed,
                    0.0,
                )
            } else {
                (self.air_vx * inv, self.air_vz * inv, self.air_vy * inv)
            }
        } else {
            (fallback.0, fallback.1, 0.0)
        }
    }

    /// Whether the vehicle moves through still air (no wind where it is).
    #[inline]
    fn calm(&self) -> bool {
        self.wind.0 == 0.0 && self.wind.1 == 0.0
    }
}

/// Altitude as it enters the ISA: the launch-site elevation h0 plus the height `z` above
/// the pad, converted to geopotential when `geopotential` is set.
#[inline]
pub fn isa_altitude(p: &Params, z: f64) -> f64 {
    if p.geopotential {
        atmosphere::geopotential(p.h0 + z)
    } else {
        p.h0 + z
    }
}

/// Forces at time `t` (since ignition) in state `y`.
#[inline(always)]
pub fn forces(p: &Params, mode: Mode, t: f64, y: &State) -> Forces {
    let command = if mode.thrust_on {
        thrust::command(p, t, mode.harmonics) * p.thrust_scale
    } else {
        0.0
    };
    let wind = mode.wind.at(y[Z]);
    let (air_vx, air_vz, air_vy) = (y[VX] - wind.0, y[VZ], y[VY] - wind.1);
    let airspeed = (air_vx * air_vx + air_vz * air_vz + air_vy * air_vy).sqrt();
    let air = atmosphere::isa_in_layer(isa_altitude(p, y[Z]), mode.layer);
    let q = 0.5 * air.density * airspeed * airspeed;
    let cd = match p.drag_model {
        DragModel::Constant => p.cd,
        DragModel::MachTable => {
            aero::drag_coefficient_in_segment(p, airspeed / air.speed_of_sound(), mode.cd_segment)
        }
    };
    let mut drag = q * p.s_ref * cd;
    if p.skin_friction {
        drag += aero::skin_friction_drag(p, &air, airspeed, q);
    }
    let mut chute_area = 0.0;
    if mode.chute_area != (0.0, 0.0) {
        chute_area = mode.chute_area.0 + mode.chute_area.1 * t;
        drag += q * chute_area;
    }
    Forces {
        thrust: command.max(0.0),
        command,
        drag,
        chute_area,
        lift: q * p.s_ref * p.cl,
        q,
        wind,
        air_vx,
        air_vz,
        air_vy,
        airspeed,
        air,
    }
}

/// The magnitude of thrust plus aerodynamic force per unit mass, m/s2: what an
/// accelerometer in the payload reads, without the rail's and the pad's reactions. Zero once
/// the flight has ended.
pub fn specific_force(mode: &Mode, f: &Forces, m: f64) -> f64 {
    let a = &mode.angles;
    match mode.phase {
        Phase::Ended => 0.0,
        // Thrust, drag and lift along and normal to the air-relative velocity.
        Phase::Free => {
            let (along, normal) = (
                f.thrust * a.cos_alpha - f.drag,
                f.thrust * a.sin_alpha + f.lift,
            );
            (along * along + normal * normal).sqrt() / m
        }
        Phase::Pad | Phase::Rail => {
            // Thrust along the launch direction (rotated by alpha_T), drag and lift along
            // and normal to the air-relative velocity.
            let (ux, uz, uy) = f.air_direction((a.cos_gamma0, a.sin_gamma0));
            let (nx, nz, ny) = pitch_normal(ux, uz, uy);
            let tx = a.cos_alpha * a.cos_gamma0 - a.sin_alpha * a.sin_gamma0;
            let tz = a.cos_alpha * a.sin_gamma0 + a.sin_alpha * a.cos_gamma0;
            let ax = f.thrust * tx - f.drag * ux + f.lift * nx;
            let az = f.thrust * tz - f.drag * uz + f.lift * nz;
            let ay = -f.drag * uy + f.lift * ny;
            (ax * ax + az * az + ay * ay).sqrt() / m
        }
    }
}

/// How fast the velocity relaxes under drag, 1/s: for a drag D along -(v - w) growing as
/// |v - w|^2, the largest magnitude among the eigenvalues of d(dv/dt)/dv, 2 D / (m |v - w|)
/// (along the air-relative velocity; D / (m |v - w|) across it). Under a canopy it is large,
/// 2 g / v_t at the terminal speed v_t (3.2/s under the recovery example's main), and it is
/// what an explicit method's step must stay inside. Zero at rest in the air.
#[inline]
pub fn drag_relaxation_rate(f: &Forces, m: f64) -> f64 {
    if f.airspeed > 0.0 {
        2.0 * f.drag / (m * f.airspeed)
    } else {
        0.0
    }
}

/// Net acceleration along the launch direction while the vehicle rests on the pad; lift-off
/// when it becomes positive.
#[inline]
pub fn liftoff_margin(p: &Params, mode: &Mode, f: &Forces, m: f64) -> f64 {
    f.thrust * mode.angles.cos_alpha / m - p.g * mode.angles.sin_gamma0
}

/// The right-hand side dy/dt, and the rate of change of speed dV/dt (the `accel` output).
#[inline]
pub fn rhs(p: &Params, mode: Mode, t: f64, y: &State, dy: &mut State) -> f64 {
    rhs_and_forces(p, mode, t, y, dy).0
}

/// [`rhs`], with the forces it used.
#[inline(always)]
pub fn rhs_and_forces(p: &Params, mode: Mode, t: f64, y: &State, dy: &mut State) -> (f64, Forces) {
    let f = forces(p, mode, t, y);
    (motion(p, mode, &f, y, dy), f)
}

/// dy/dt from the forces; returns dV/dt.
#[inline(always)]
fn motion(p: &Params, mode: Mode, f: &Forces, y: &State, dy: &mut State) -> f64 {
    let m = y[M];
    dy[M] = -f.thrust / p.exhaust_velocity();
    dy[NEG_IMPULSE] = (-f.command).max(0.0);
    let Angles {
        sin_gamma0: sg0,
        cos_gamma0: cg0,
        sin_alpha: sa,
        cos_alpha: ca,
    } = mode.angles;
    match mode.phase {
        Phase::Pad | Phase::Ended => {
            dy[X] = 0.0;
            dy[Z] = 0.0;
            dy[VX] = 0.0;
            dy[VZ] = 0.0;
            dy[Y] = 0.0;
            dy[VY] = 0.0;
            0.0
        }
        Phase::Rail => {
            // One-dimensional motion along the rail; the rail takes the normal forces. The
            // air forces' components along the rail: drag along -(v - w), lift normal to it.
            let s = y[X] * cg0 + y[Z] * sg0;
            let v = y[VX] * cg0 + y[VZ] * sg0;
            let aero = if f.airspeed > 0.0 && f.air_vy == 0.0 {
                (-f.drag * (f.air_vx * cg0 + f.air_vz * sg0)
                    + f.lift * (f.air_vx * sg0 - f.air_vz * cg0))
                    / f.airspeed
            } else if f.airspeed > 0.0 {
                // A crosswind: the lift's direction is the pitch normal.
                let (ux, uz, uy) = f.air_direction((cg0, sg0));
                let (nx, nz, _) = pitch_normal(ux, uz, uy);
                -f.drag * (ux * cg0 + uz * sg0) + f.lift * (nx * cg0 + nz * sg0)
            } else {
                0.0
            };
            let mut a = (f.thrust * ca + aero) / m - p.g * sg0;
            if s <= 0.0 && v <= 0.0 && a < 0.0 {
                a = 0.0; // resting against the rail's foot
            }
            dy[X] = y[VX];
            dy[Z] = y[VZ];
            dy[VX] = a * cg0;
            dy[VZ] = a * sg0;
            dy[Y] = 0.0;
            dy[VY] = 0.0;
            a
        }
        Phase::Free => {
            // Along and normal to the air-relative velocity; at rest in the air: the launch
            // direction.
            let (ux, uz, uy) = f.air_direction((cg0, sg0));
            let (nx, nz, ny) = pitch_normal(ux, uz, uy);
            let along = (f.thrust * ca - f.drag) / m;
            let normal = (f.thrust * sa + f.lift) / m;
            dy[X] = y[VX];
            dy[Z] = y[VZ];
            dy[Y] = y[VY];
            dy[VX] = along * ux + normal * nx;
            dy[VZ] = along * uz + normal * nz - p.g;
            dy[VY] = along * uy + normal * ny;
            if f.calm() {
                along - p.g * uz
            } else {
                // The ground speed's rate of change.
                let speed = (y[VX] * y[VX] + y[VZ] * y[VZ] + y[VY] * y[VY]).sqrt();
                if speed > 0.0 {
                    (dy[VX] * y[VX] + dy[VZ] * y[VZ] + dy[VY] * y[VY]) / speed
                } else {
                    0.0
                }
            }
        }
    }
}

/// The unit normal (x, z, y) to the direction `u` in the pitch plane (the plane of `u` and
/// the y axis), on the upper side of the path: `u` turned by +90 degrees about -y. In the
/// launch plane (uy = 0) it is (-uz, ux, 0), the planar flight's normal, exactly.
#[inline(always)]
pub fn pitch_normal(ux: f64, uz: f64, uy: f64) -> (f64, f64, f64) {
    if uy == 0.0 {
        return (-uz, ux, 0.0);
    }
    let planar = (ux * ux + uz * uz).sqrt();
    if planar > 0.0 {
        (-uz / planar, ux / planar, 0.0)
    } else {
        (0.0, 1.0, 0.0) // moving straight across the launch plane: up
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn free(p: &Params) -> Mode {
        Mode {
            phase: Phase::Free,
            thrust_on: true,
            layer: 0,
            angles: Angles::of(p),
            harmonics: thrust::harmonics_in_use(p),
            wind_segment: 0,
            wind: wind::Segment::CALM,
            chute_area: (0.0, 0.0),
            cross: false,
            cd_segment: 0,
        }
    }

    /// The Cartesian form reproduces the paper's polar eq. 2.11 wherever V > 0.
    #[test]
    fn cartesian_form_equals_the_paper_polar_form() {
        let p = Params {
            cl: 0.3,
            alpha_t: 0.05,
            ..Params::default()
        };
        let (v, gamma, h, m, t) = (250.0_f64, 1.2_f64, 3000.0, 30.0, 2.0);
        let y = [10.0, h, v * gamma.cos(), v * gamma.sin(), m, 0.0, 0.0, 0.0];
        let mut dy = [0.0; N];
        let dvdt_out = rhs(&p, free(&p), t, &y, &mut dy);
        let f = forces(&p, free(&p), t, &y);
        // eq. 2.11
        let dv = f.thrust / m * p.alpha_t.cos() - f.drag / m - p.g * gamma.sin();
        let dgamma = (f.lift / m - p.g * gamma.cos() + f.thrust / m * p.alpha_t.sin()) / v;
        let (dvx, dvz) = (
            dv * gamma.cos() - v * gamma.sin() * dgamma,
            dv * gamma.sin() + v * gamma.cos() * dgamma,
        );
        assert!((dy[VX] - dvx).abs() < 1e-10 && (dy[VZ] - dvz).abs() < 1e-10);
        assert!((dvdt_out - dv).abs() < 1e-12);
        assert!((dy[Z] - v * gamma.sin()).abs() < 1e-12); // eq. 2.6
        assert!((dy[X] - v * gamma.cos()).abs() < 1e-12); // eq. 2.7
        assert!((dy[M] + f.thrust / (p.g * p.isp)).abs() < 1e-15); // eq. 2.2
    }

    #[test]
    fn negative_command_delivers_no_thrust_but_is_counted() {
        let p = Params {
            a0: -500.0,
            ..Params::default()
        };
        let y = [0.0, 100.0, 0.0, 50.0, 30.0, 0.0, 0.0, 0.0];
        let mut dy = [0.0; N];
        rhs(&p, free(&p), 1.0, &y, &mut dy);
        assert_eq!(dy[M], 0.0);
        assert_eq!(dy[NEG_IMPULSE], 500.0);
    }

    #[test]
    fn skin_friction_adds_drag_of_the_expected_size() {
        let p = Params {
            skin_friction: true,
            ..Params::default()
        };
        let y = [0.0, 0.0, 0.0, 200.0, 30.0, 0.0, 0.0, 0.0];
        let with = forces(&p, free(&p), 0.0, &y);
        let without = forces(&Params::default(), free(&p), 0.0, &y);
        assert_eq!(with.airspeed, 200.0);
        // Re = 1.225 * 200 * 3 / 1.79e-5 = 4.1e7, turbulent: Cf = 0.027 / Re^(1/7) = 2.2e-3.
        let re: f64 = 1.225 * 200.0 * 3.0 / 1.7894e-5;
        let expect = 0.027 / re.powf(1.0 / 7.0) * with.q * std::f64::consts::PI * 0.131 * 3.0;
        assert!(((with.drag - without.drag) - expect).abs() < 1e-3 * expect);
    }
}

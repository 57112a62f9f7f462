//! The vehicle, launch, thrust and solver data of one flight, with the paper's Table 1 as the
//! default. Plain data: a saved state of a flight is a copy of it. Each parameter is declared
//! once, in [`parameters!`]: its field, default and row of the table of variables.

use std::f64::consts::PI;

use crate::enumerated;
use crate::enumeration::Enumerated;
use crate::vars::units::{BIG, KG, M, MPS, N, RAD, S};
use crate::vars::{positive, range, Access, Kind, Rule, Slot, Type, Variable};
use Type::{Boolean, Integer, Real};

/// Highest harmonic of the Fourier thrust series.
pub const HARMONICS: usize = 12;
/// Most points of the thrust table (the paper's original curve had 63).
pub const TABLE_POINTS: usize = 64;
/// Most points of the drag-coefficient table CD(Mach).
pub const CD_TABLE_POINTS: usize = 32;
/// Most points of the wind profile.
pub const WIND_POINTS: usize = 16;
/// Most recovery devices (parachutes).
pub const CHUTES: usize = 4;

enumerated! {
    /// How the thrust is given.
    ThrustModel as "ThrustModel" {
        /// The paper's eq. 2.1: a0 + sum a_i cos(i omega t) + b_i sin(i omega t).
        Fourier = 1, "fourier",
            "Fourier series a0 + sum a[i] cos(i omega t) + b[i] sin(i omega t) (paper eq. 2.1)";
        /// Linear interpolation of (t, F) points, zero outside the table.
        Table = 2, "table", "linear interpolation of table_t, table_F; zero outside the table";
        /// The input `F_in`, for example from another model.
        Input = 3, "input", "the input F_in";
    }
}

enumerated! {
    /// How the drag coefficient is given.
    DragModel as "DragModel" {
        /// The constant `CD` (the paper's).
        Constant = 1, "constant", "the constant CD";
        /// Linear interpolation of `cd_table_cd` over `cd_table_mach` in the Mach number of
        /// the air-relative speed, constant beyond the table's ends.
        MachTable = 2, "mach_table",
            "CD interpolated linearly in the Mach number over cd_table_mach, cd_table_cd; constant beyond the ends";
    }
}

enumerated! {
    /// What happens at ground impact.
    AfterImpact as "AfterImpact" {
        /// The flight ends at ground impact.
        End = 1, "end", "the flight ends at ground impact";
        /// The vehicle rests at its impact point: the flight goes on in time, the outputs
        /// stay those of the impact, `landed` is true.
        Rest = 2, "rest",
            "the vehicle rests at its impact point: time goes on, the outputs stay those of the impact, landed is true (end_at_apogee still ends the flight at apogee)";
    }
}

enumerated! {
    /// What starts a recovery device's delay (`chute_delay`), after which it deploys.
    ChuteTrigger as "ChuteTrigger" {
        /// The apogee (the vertical velocity crosses zero downwards in free flight).
        Apogee = 1, "apogee", "the apogee";
        /// Descending through `chute_altitude` above the pad.
        Altitude = 2, "altitude", "descending through chute_altitude above the pad";
        /// The motor's end: flame-out or the burn end, whichever comes first (plus a delay,
        /// a motor's ejection charge).
        Burnout = 3, "burnout", "the end of the burn (flame-out or t_burn, whichever is first); with chute_delay, the ejection charge of a motor";
    }
}

/// Table 1 of the paper.
pub const PAPER_M0: f64 = 34.68;
pub const PAPER_M_FUEL: f64 = 10.84;
pub const PAPER_ISP: f64 = 196.5;
pub const PAPER_T_BURN: f64 = 6.16;
pub const PAPER_G: f64 = 9.81;

/// The constant thrust that burns `m_fuel` in `t_burn`: m_fuel g0 Isp / t_burn.
pub const fn neutral_thrust(m_fuel: f64, g0: f64, isp: f64, t_burn: f64) -> f64 {
    m_fuel * g0 * isp / t_burn
}

/// Without a rail, how far the wind at the pad may turn the air-relative flight path from
/// the launch angle at lift-off (`Params::check_launch`), degrees.
pub const MAX_LIFTOFF_TURN_DEG: f64 = 5.0;

/// The neutral thrust of Table 1, N.
const NEUTRAL: f64 = neutral_thrust(PAPER_M_FUEL, PAPER_G, PAPER_ISP, PAPER_T_BURN);
/// The drag coefficient of Table 1.
const PAPER_CD: f64 = 0.24059;

/// A table whose first two points are `a` and `b`, the rest zero.
fn two_points<const N: usize>(a: f64, b: f64) -> [f64; N] {
    let mut out = [0.0; N];
    (out[0], out[1]) = (a, b);
    out
}

/// Declares each parameter and the input once: the field of [`Params`] with its
/// documentation and its default (the paper's Table 1), then its row of the model's table of
/// variables (`vars.rs`): value reference, name, length, type, kind, unit, rule, the
/// description a host shows (`{}` stands for an array element's 1-based index). Adding a
/// parameter the physics reads is a declaration here and the physics that reads it:
/// the model description, get/set, its rule, FMU states and the GUID follow.
macro_rules! parameters {
    ($(
        $(#[$meta:meta])*
        $field:ident: $ty:ty = $default:expr,
            $vr:literal, $name:literal, $len:expr, $vty:expr, $kind:ident, $unit:expr, $rule:expr, $desc:literal;
    )*) => {
        /// Everything a flight depends on.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Params {
            $($(#[$meta])* pub $field: $ty,)*
        }

        impl Default for Params {
            /// Table 1 of the paper.
            fn default() -> Self {
                Self { $($field: $default,)* }
            }
        }

        /// The rows of the parameters and the input, in declaration order.
        pub const PARAMETERS: &[Variable] = &[$(
            Variable {
                vr: $vr,
                name: $name,
                len: $len,
                ty: $vty,
                kind: Kind::$kind,
                unit: $unit,
                rule: $rule,
                description: $desc,
                access: Access::Param {
                    get: |p, i| Slot::get_slot(&p.$field, i),
                    set: |p, i, v| Slot::set_slot(&mut p.$field, i, v),
                },
            },
        )*];
    };
}

#[rustfmt::skip]
parameters! {
    /// Lift-off mass, kg.
    m0: f64 = PAPER_M0,
        0, "m0", 1, Real, FixedParameter, KG, positive(1e7), "lift-off mass (with propellant)";
    /// Propellant mass, kg.
    m_fuel: f64 = PAPER_M_FUEL,
        1, "m_fuel", 1, Real, TunableParameter, KG, range(0.0, 1e7), "propellant mass; must be less than m0";
    /// Specific impulse, s.
    isp: f64 = PAPER_ISP,
        2, "Isp", 1, Real, TunableParameter, S, positive(1e5), "specific impulse; mdot = F / (g0 Isp)";
    /// Burn window: thrust acts only for 0 <= t < t_burn, s.
    t_burn: f64 = PAPER_T_BURN,
        3, "t_burn", 1, Real, TunableParameter, S, positive(1e5), "burn window: thrust acts for 0 <= t < t_burn while propellant remains";
    /// Aerodynamic reference area, m2.
    s_ref: f64 = 0.01348,
        4, "S_ref", 1, Real, TunableParameter, Some("m2"), range(0.0, 1e3), "aerodynamic reference area";
    /// Body diameter, m (skin-friction wetted area).
    d: f64 = 0.131,
        5, "d", 1, Real, TunableParameter, M, positive(1e3), "body diameter (skin-friction wetted area pi d L)";
    /// Body length, m (skin-friction Reynolds number and wetted area).
    l: f64 = 3.0,
        6, "L", 1, Real, TunableParameter, M, positive(1e3), "body length (skin-friction Reynolds number)";
    cd: f64 = PAPER_CD,
        7, "CD", 1, Real, TunableParameter, None, range(0.0, 1e3), "drag coefficient, D = q S_ref CD";
    cl: f64 = 0.0,
        8, "CL", 1, Real, TunableParameter, None, range(-1e3, 1e3), "lift coefficient, L = q S_ref CL";
    /// Thrust angle to the velocity vector, rad.
    alpha_t: f64 = 0.0,
        9, "alpha_T", 1, Real, TunableParameter, RAD, range(-PI / 2.0, PI / 2.0), "thrust angle to the velocity vector";
    /// Gravity, m/s2.
    g: f64 = PAPER_G,
        10, "g", 1, Real, TunableParameter, Some("m/s2"), positive(1e3), "gravity (constant)";
    /// Standard gravity of the specific impulse, m/s2: the exhaust velocity is g0 Isp and
    /// mdot = F / (g0 Isp). Its own parameter, so that varying the flight's `g` leaves the
    /// motor alone.
    g0: f64 = PAPER_G,
        393, "g0", 1, Real, TunableParameter, Some("m/s2"), positive(1e3), "standard gravity of the specific impulse: exhaust velocity g0 Isp, mdot = F / (g0 Isp) (the paper's 9.81; not the flight's g)";
    /// Launch flight-path angle, rad.
    gamma0: f64 = 89.99_f64.to_radians(),
        11, "gamma0", 1, Real, FixedParameter, RAD, range(0.0, PI), "launch flight-path angle";
    /// Launch speed, m/s (the paper's small start value that avoids the 1/V singularity).
    v0: f64 = 1e-3,
        12, "V0", 1, Real, FixedParameter, MPS, range(0.0, 1e4), "speed at lift-off (the paper's small start value)";
    /// Launch rail length, m; 0 for none.
    rail_length: f64 = 0.0,
        13, "rail_length", 1, Real, FixedParameter, M, range(0.0, 1e4), "launch rail length; 0 for none";
    /// Add eq. 2.8-2.10 skin friction to the drag.
    skin_friction: bool = false,
        14, "skin_friction", 1, Boolean, TunableParameter, None, Rule::None, "add skin-friction drag (paper eq. 2.8 to 2.10)";
    /// Convert geometric altitude to geopotential before the ISA (as JSBSim does); off: the
    /// altitude enters the ISA as geopotential, as the paper's MATLAB `atmosisa(h)`.
    geopotential: bool = false,
        15, "geopotential", 1, Boolean, TunableParameter, None, Rule::None, "convert geometric altitude to geopotential before the ISA (as JSBSim); false: altitude enters the ISA as geopotential (as MATLAB atmosisa)";
    /// End the flight at apogee, as at ground impact: an
    /// optimizer that only needs the apogee skips the descent.
    end_at_apogee: bool = false,
        16, "end_at_apogee", 1, Boolean, TunableParameter, None, Rule::None, "end the flight at apogee, as at ground impact";
    /// Relative tolerance of the integrator when the host does not set one. The default
    /// rocket's apogee is then 1.4 um from the converged one (rel_tol 1e-13), and within
    /// 15 um for a series with harmonics, skin friction, and wind with a CD(Mach) table on a
    /// rail at a 1400 m site; 2.3 times fewer right-hand sides than 1e-10 (0.5 um).
    /// docs/integrator.md.
    rel_tol: f64 = 1e-8,
        17, "rel_tol", 1, Real, TunableParameter, None, range(1e-14, 1e-2), "integrator relative tolerance when the host's experiment defines none";
    thrust_model: ThrustModel = ThrustModel::Fourier,
        18, "thrust_model", 1, Type::Enumeration(ThrustModel::TYPE), FixedParameter, None, Rule::None, "how the thrust is given";
    a0: f64 = NEUTRAL,
        19, "a0", 1, Real, TunableParameter, N, range(-BIG, BIG), "Fourier constant term (default: the neutral thrust m_fuel g0 Isp / t_burn of Table 1)";
    a: [f64; HARMONICS] = [0.0; HARMONICS],
        20, "a", HARMONICS, Real, TunableParameter, N, range(-BIG, BIG), "Fourier cosine coefficient of harmonic {}";
    b: [f64; HARMONICS] = [0.0; HARMONICS],
        32, "b", HARMONICS, Real, TunableParameter, N, range(-BIG, BIG), "Fourier sine coefficient of harmonic {}";
    /// Fundamental angular frequency of the series, rad/s.
    omega: f64 = 2.0 * std::f64::consts::PI / PAPER_T_BURN,
        44, "omega", 1, Real, TunableParameter, Some("rad/s"), range(0.0, 1e6), "Fourier fundamental frequency (default 2 pi / t_burn of Table 1)";
    /// Points in use in the thrust table.
    table_n: i32 = 2,
        45, "table_n", 1, Integer, TunableParameter, None, range(2.0, TABLE_POINTS as f64), "number of thrust table points in use";
    table_t: [f64; TABLE_POINTS] = two_points(0.0, PAPER_T_BURN),
        46, "table_t", TABLE_POINTS, Real, TunableParameter, S, range(0.0, 1e5), "thrust table time {}; increasing over the first table_n points";
    table_f: [f64; TABLE_POINTS] = two_points(NEUTRAL, NEUTRAL),
        110, "table_F", TABLE_POINTS, Real, TunableParameter, N, range(0.0, BIG), "thrust table value {}";
    drag_model: DragModel = DragModel::Constant,
        174, "drag_model", 1, Type::Enumeration(DragModel::TYPE), FixedParameter, None, Rule::None, "how the drag coefficient is given";
    /// Points in use in the CD(Mach) table.
    cd_table_n: i32 = 2,
        175, "cd_table_n", 1, Integer, TunableParameter, None, range(2.0, CD_TABLE_POINTS as f64), "number of CD(Mach) table points in use for drag_model = mach_table";
    cd_table_mach: [f64; CD_TABLE_POINTS] = two_points(0.0, 1.0),
        176, "cd_table_mach", CD_TABLE_POINTS, Real, TunableParameter, None, range(0.0, 100.0), "CD table Mach number {} (of the air-relative speed); strictly increasing over the first cd_table_n points";
    cd_table_cd: [f64; CD_TABLE_POINTS] = two_points(PAPER_CD, PAPER_CD),
        208, "cd_table_cd", CD_TABLE_POINTS, Real, TunableParameter, None, range(0.0, 1e3), "CD table drag coefficient {}; linear between points, constant beyond the ends";
    /// Launch-site elevation above sea level, m: the ISA is evaluated at h0 + h.
    h0: f64 = 0.0,
        240, "h0", 1, Real, FixedParameter, M, range(-5e3, 3e4), "launch-site elevation above sea level; the ISA is evaluated at h0 + h (within the ISA 1976 range from -5 km; at most 30 km, a balloon launch)";
    /// Points in use in the wind profile; 0 for calm air.
    wind_n: i32 = 0,
        241, "wind_n", 1, Integer, TunableParameter, None, range(0.0, WIND_POINTS as f64), "number of wind profile points in use; 0: calm air";
    /// Heights above the pad of the wind profile's points, m.
    wind_h: [f64; WIND_POINTS] = std::array::from_fn(|k| 1000.0 * k as f64),
        242, "wind_h", WIND_POINTS, Real, TunableParameter, M, range(0.0, 1e5), "wind profile height {} above the pad; strictly increasing over the first wind_n points";
    /// Horizontal wind speed at each point, m/s, blowing from `wind_from` (negative: towards
    /// it).
    wind_speed: [f64; WIND_POINTS] = [0.0; WIND_POINTS],
        258, "wind_speed", WIND_POINTS, Real, TunableParameter, MPS, range(-200.0, 200.0), "horizontal wind speed at profile point {}, blowing from wind_from[{}] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends";
    after_impact: AfterImpact = AfterImpact::End,
        274, "after_impact", 1, Type::Enumeration(AfterImpact::TYPE), FixedParameter, None, Rule::None, "what happens at ground impact";
    /// Integrate the forward sensitivities of the flight beside it (`tangent.rs`) and
    /// publish dh_max/dp for the thrust parameters and CD.
    sensitivities: bool = false,
        275, "sensitivities", 1, Boolean, FixedParameter, None, Rule::None, "integrate the forward sensitivities beside the flight and publish dh_max_da0, dh_max_da, dh_max_db, dh_max_dtable_F, dh_max_dCD";
    /// Thrust input for the `Input` model, N.
    f_in: f64 = 0.0,
        276, "F_in", 1, Real, Input, N, range(-BIG, BIG), "thrust input for thrust_model = input; negative values deliver no thrust";
    /// Launch azimuth, rad clockwise from north: the direction of the launch plane (the
    /// flight's frame: x along it, y to its right, z up).
    azimuth: f64 = 0.0,
        402, "azimuth", 1, Real, FixedParameter, RAD, range(-2.0 * PI, 2.0 * PI), "launch azimuth, clockwise from north";
    /// Direction each wind profile point blows from, rad clockwise from north (pi: from
    /// the south, so that with azimuth 0 a positive wind_speed is a tailwind).
    wind_from: [f64; WIND_POINTS] = [PI; WIND_POINTS],
        403, "wind_from", WIND_POINTS, Real, TunableParameter, RAD, range(-2.0 * PI, 2.0 * PI), "direction the wind at profile point {} blows from, clockwise from north (default pi: from the south)";
    /// Factor on every wind profile speed (a campaign's wind dispersion).
    wind_scale: f64 = 1.0,
        419, "wind_scale", 1, Real, TunableParameter, None, range(0.0, 100.0), "factor on every wind profile speed";
    /// Angle added to every `wind_from`, rad (a campaign's wind-direction dispersion).
    wind_turn: f64 = 0.0,
        420, "wind_turn", 1, Real, TunableParameter, RAD, range(-2.0 * PI, 2.0 * PI), "angle added to every wind_from (clockwise)";
    /// Factor on the thrust of every thrust model, the propellant flow following it (a
    /// campaign's motor-to-motor impulse spread).
    thrust_scale: f64 = 1.0,
        421, "thrust_scale", 1, Real, TunableParameter, None, positive(100.0), "factor on the thrust of every thrust model; the propellant flow follows it";
    /// Recovery devices in use (the first `chute_n` of the chute arrays).
    chute_n: i32 = 0,
        422, "chute_n", 1, Integer, FixedParameter, None, range(0.0, CHUTES as f64), "number of recovery devices (parachutes) in use";
    /// Each device's drag area CD * S, m2; deployed areas add to each other and to the body.
    chute_cds: [f64; CHUTES] = [1.0; CHUTES],
        423, "chute_cds", CHUTES, Real, FixedParameter, Some("m2"), range(0.0, 1e4), "drag area CD * S of recovery device {} when fully open";
    chute_trigger: [ChuteTrigger; CHUTES] = [ChuteTrigger::Apogee; CHUTES],
        427, "chute_trigger", CHUTES, Type::Enumeration(ChuteTrigger::TYPE), FixedParameter, None, Rule::None, "what starts the delay of recovery device {}";
    /// Height above the pad at which an `altitude` device's delay starts, descending, m.
    chute_altitude: [f64; CHUTES] = [300.0; CHUTES],
        431, "chute_altitude", CHUTES, Real, FixedParameter, M, range(0.0, 1e5), "height above the pad, descending through which recovery device {} is triggered (chute_trigger = altitude)";
    /// Time from the trigger to deployment, s.
    chute_delay: [f64; CHUTES] = [0.0; CHUTES],
        435, "chute_delay", CHUTES, Real, FixedParameter, S, range(0.0, 1e5), "time from the trigger to the deployment of recovery device {}";
    /// Time from deployment to the full drag area (linear), s.
    chute_fill: [f64; CHUTES] = [0.0; CHUTES],
        439, "chute_fill", CHUTES, Real, FixedParameter, S, range(0.0, 1e3), "time from deployment to the full drag area of recovery device {} (linear growth)";
    /// Factor on the integrator's relative tolerance once a recovery device has deployed
    /// (`flight::descent_rtol`): under a canopy the velocity relaxes to the terminal one
    /// within v_t / (2 g), so its errors do not accumulate, and the landing needs millimetres
    /// at most. The default was chosen by measurement (docs/benchmarks.md, "The descent under
    /// canopies"). 1: one tolerance for the whole flight.
    descent_tol_factor: f64 = 100.0,
        637, "descent_tol_factor", 1, Real, TunableParameter, None, range(1.0, 1e6), "factor on the integrator's relative tolerance once a recovery device has deployed (the product at most 1e-2); 1: the same tolerance for the whole flight";
}

impl Params {
    /// Dry mass: what is left when all propellant is burned, kg.
    pub fn dry_mass(&self) -> f64 {
        self.m0 - self.m_fuel
    }

    /// Effective exhaust velocity g0 Isp, m/s.
    pub fn exhaust_velocity(&self) -> f64 {
        self.g0 * self.isp
    }

    /// The rule for the start of a flight: without a rail, the thrust follows the
    /// air-relative velocity from lift-off on, and at lift-off that is V0 along gamma0 minus
    /// the wind at the pad. A wind comparable to V0 (the paper's 1e-3 m/s) would point the
    /// thrust along the ground and end the flight at once; rather than fly that, the start
    /// is refused unless the air-relative flight path at lift-off is within
    /// `MAX_LIFTOFF_TURN_DEG` of gamma0. A rail (`rail_length`) holds the launch angle until
    /// the vehicle is fast, as real launchers do.
    pub fn check_launch(&self) -> Result<(), String> {
        let (wx, wy) = crate::wind::at(self, 0.0);
        if self.rail_length > 0.0 || (wx == 0.0 && wy == 0.0) {
            return Ok(());
        }
        let w = wx.hypot(wy);
        let (s, c) = self.gamma0.sin_cos();
        // The angle between the air-relative velocity (V0 along the launch direction minus
        // the wind) and the launch direction (c, 0, s).
        let (ax, ay, az) = (self.v0 * c - wx, -wy, self.v0 * s);
        let along = ax * c + az * s;
        let across = ((ax * s - az * c).powi(2) + ay * ay).sqrt();
        let turn = across.atan2(along).to_degrees();
        if turn.is_finite() && turn <= MAX_LIFTOFF_TURN_DEG {
            return Ok(());
        }
        Err(format!(
            "the wind at the pad (wind_speed at h = 0: {} m/s) with V0 = {} m/s and \
             rail_length = 0 turns the air-relative flight path {turn:.1} deg from gamma0 at \
             lift-off (at most {MAX_LIFTOFF_TURN_DEG} deg): the thrust follows the \
             air-relative velocity, so the rocket would be flown into the ground at once; \
             set rail_length > 0 (the rail holds the launch angle until the vehicle is fast)",
            crate::text::num(w),
            crate::text::num(self.v0)
        ))
    }

    /// The rules that tie several parameters together (single values are checked when set).
    /// The message names the variables and the rule.
    pub fn check_consistency(&self) -> Result<(), String> {
        if self.m_fuel >= self.m0 {
            return Err(format!(
                "m_fuel = {} kg must be less than m0 = {} kg (the dry mass must be positive)",
                crate::text::num(self.m_fuel),
                crate::text::num(self.m0)
            ));
        }
        if self.thrust_model == ThrustModel::Table {
            increasing("table_t", "s", &self.table_t, "table_n", self.table_n)?;
        }
        if self.drag_model == DragModel::MachTable {
            increasing(
                "cd_table_mach",
                "",
                &self.cd_table_mach,
                "cd_table_n",
                self.cd_table_n,
            )?;
        }
        increasing("wind_h", "m", &self.wind_h, "wind_n", self.wind_n)?;
        if self.sensitivities
            && crate::wind::Frame::of(self).crosses()
            && (self.cl != 0.0 || self.alpha_t != 0.0)
        {
            return Err(format!(
                "sensitivities in a crosswind (wind_from + wind_turn not along azimuth) need \
                 CL = 0 and alpha_T = 0, not CL = {} and alpha_T = {} rad (the lift's and the \
                 thrust angle's plane then turns with the flight, and its derivative is not \
                 modelled)",
                crate::text::num(self.cl),
                crate::text::num(self.alpha_t)
            ));
        }
        Ok(())
    }

    /// The recovery devices in use.
    pub fn chutes(&self) -> std::ops::Range<usize> {
        0..(self.chute_n.clamp(0, CHUTES as i32) as usize)
    }
}

/// The first `n` values of table `name` must increase strictly; the message names the
/// points and the rule.
fn increasing(name: &str, unit: &str, xs: &[f64], count: &str, n: i32) -> Result<(), String> {
    let n = (n.max(0) as usize).min(xs.len());
    for k in 1..n {
        if xs[k] <= xs[k - 1] {
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(" {unit}")
            };
            return Err(format!(
                "{name}[{}] = {}{unit} must be greater than {name}[{}] = {}{unit} \
                 ({name} must increase over the first {count} = {n} points)",
                k + 1,
                xs[k],
                k,
                xs[k - 1],
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_paper_table_1() {
        let p = Params::default();
        assert_eq!(
            (p.m0, p.m_fuel, p.isp, p.t_burn),
            (34.68, 10.84, 196.5, 6.16)
        );
        // a0 burns exactly m_fuel in t_burn.
        assert!((p.a0 * p.t_burn / p.exhaust_velocity() - p.m_fuel).abs() < 1e-12);
        assert!(p.check_consistency().is_ok());
    }

    #[test]
    fn consistency_names_the_variables() {
        let mut p = Params {
            m_fuel: 40.0,
            ..Params::default()
        };
        assert!(p.check_consistency().unwrap_err().contains("m_fuel"));
        p.m_fuel = 10.0;
        p.thrust_model = ThrustModel::Table;
        p.table_t[1] = 0.0;
        let err = p.check_consistency().unwrap_err();
        assert!(err.contains("table_t[2]"), "{err}");
        p.table_t[1] = 6.0;
        p.drag_model = DragModel::MachTable;
        p.cd_table_n = 3; // the default third point, Mach 0, is below the second
        let err = p.check_consistency().unwrap_err();
        assert!(
            err.contains("cd_table_mach[3]") && err.contains("cd_table_n = 3"),
            "{err}"
        );
        p.cd_table_n = 2;
        p.wind_n = 3;
        p.wind_h[2] = 500.0;
        let err = p.check_consistency().unwrap_err();
        assert!(
            err.contains("wind_h[3] = 500 m") && err.contains("wind_n = 3"),
            "{err}"
        );
        p.wind_h[2] = 2500.0;
        assert!(p.check_consistency().is_ok());
    }
}

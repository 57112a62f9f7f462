//! The vehicle, launch, thrust and solver data of one flight, with the paper's Table 1 as the
//! default. Plain data: a saved state of a flight is a copy of it.

use crate::enumerated;

/// Highest harmonic of the Fourier thrust series.
pub const HARMONICS: usize = 12;
/// Most points of the thrust table (the paper's original curve had 63).
pub const TABLE_POINTS: usize = 64;
/// Most points of the drag-coefficient table CD(Mach).
pub const CD_TABLE_POINTS: usize = 32;
/// Most points of the wind profile.
pub const WIND_POINTS: usize = 16;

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

/// Everything a flight depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Lift-off mass, kg.
    pub m0: f64,
    /// Propellant mass, kg.
    pub m_fuel: f64,
    /// Specific impulse, s.
    pub isp: f64,
    /// Burn window: thrust acts only for 0 <= t < t_burn, s.
    pub t_burn: f64,
    /// Aerodynamic reference area, m2.
    pub s_ref: f64,
    /// Body diameter, m (skin-friction wetted area).
    pub d: f64,
    /// Body length, m (skin-friction Reynolds number and wetted area).
    pub l: f64,
    pub cd: f64,
    pub cl: f64,
    /// Thrust angle to the velocity vector, rad.
    pub alpha_t: f64,
    /// Gravity, m/s2.
    pub g: f64,
    /// Standard gravity of the specific impulse, m/s2: the exhaust velocity is g0 Isp and
    /// mdot = F / (g0 Isp). Its own parameter, so that varying the flight's `g` leaves the
    /// motor alone.
    pub g0: f64,
    /// Launch flight-path angle, rad.
    pub gamma0: f64,
    /// Launch speed, m/s (the paper's small start value that avoids the 1/V singularity).
    pub v0: f64,
    /// Launch rail length, m; 0 for none.
    pub rail_length: f64,
    /// Add eq. 2.8-2.10 skin friction to the drag.
    pub skin_friction: bool,
    /// Convert geometric altitude to geopotential before the ISA (as JSBSim does); off: the
    /// altitude enters the ISA as geopotential, as the paper's MATLAB `atmosisa(h)`.
    pub geopotential: bool,
    /// End the flight at apogee, as at ground impact: an
    /// optimizer that only needs the apogee skips the descent.
    pub end_at_apogee: bool,
    /// Relative tolerance of the integrator when the host does not set one.
    pub rel_tol: f64,
    pub thrust_model: ThrustModel,
    pub a0: f64,
    pub a: [f64; HARMONICS],
    pub b: [f64; HARMONICS],
    /// Fundamental angular frequency of the series, rad/s.
    pub omega: f64,
    /// Points in use in the thrust table.
    pub table_n: i32,
    pub table_t: [f64; TABLE_POINTS],
    pub table_f: [f64; TABLE_POINTS],
    /// Thrust input for the `Input` model, N.
    pub f_in: f64,
    pub drag_model: DragModel,
    /// Points in use in the CD(Mach) table.
    pub cd_table_n: i32,
    pub cd_table_mach: [f64; CD_TABLE_POINTS],
    pub cd_table_cd: [f64; CD_TABLE_POINTS],
    /// Launch-site elevation above sea level, m: the ISA is evaluated at h0 + h.
    pub h0: f64,
    /// Points in use in the wind profile; 0 for calm air.
    pub wind_n: i32,
    /// Heights above the pad of the wind profile's points, m.
    pub wind_h: [f64; WIND_POINTS],
    /// Horizontal wind speed at each point, m/s, positive blowing towards +r.
    pub wind_speed: [f64; WIND_POINTS],
    pub after_impact: AfterImpact,
    /// Integrate the forward sensitivities of the flight beside it (`tangent.rs`) and
    /// publish dh_max/dp for the thrust parameters and CD.
    pub sensitivities: bool,
}

/// Table 1 of the paper.
pub const PAPER_M0: f64 = 34.68;
pub const PAPER_M_FUEL: f64 = 10.84;
pub const PAPER_ISP: f64 = 196.5;
pub const PAPER_T_BURN: f64 = 6.16;
pub const PAPER_G: f64 = 9.81;

/// The constant thrust that burns `m_fuel` in `t_burn`: m_fuel g0 Isp / t_burn.
pub fn neutral_thrust(m_fuel: f64, g0: f64, isp: f64, t_burn: f64) -> f64 {
    m_fuel * g0 * isp / t_burn
}

impl Default for Params {
    fn default() -> Self {
        let neutral = neutral_thrust(PAPER_M_FUEL, PAPER_G, PAPER_ISP, PAPER_T_BURN);
        let mut table_t = [0.0; TABLE_POINTS];
        let mut table_f = [0.0; TABLE_POINTS];
        table_t[1] = PAPER_T_BURN;
        table_f[0] = neutral;
        table_f[1] = neutral;
        let cd = 0.24059;
        let mut cd_table_mach = [0.0; CD_TABLE_POINTS];
        let mut cd_table_cd = [0.0; CD_TABLE_POINTS];
        cd_table_mach[1] = 1.0;
        cd_table_cd[0] = cd;
        cd_table_cd[1] = cd;
        Self {
            m0: PAPER_M0,
            m_fuel: PAPER_M_FUEL,
            isp: PAPER_ISP,
            t_burn: PAPER_T_BURN,
            s_ref: 0.01348,
            d: 0.131,
            l: 3.0,
            cd,
            cl: 0.0,
            alpha_t: 0.0,
            g: PAPER_G,
            g0: PAPER_G,
            gamma0: 89.99_f64.to_radians(),
            v0: 1e-3,
            rail_length: 0.0,
            skin_friction: false,
            geopotential: false,
            end_at_apogee: false,
            // The default rocket's apogee is then 1.4 um from the converged one (rel_tol 1e-13),
            // and within 15 um for a series with harmonics, skin friction, and wind with a
            // CD(Mach) table on a rail at a 1400 m site; 2.3 times fewer right-hand sides than
            // 1e-10 (0.5 um). docs/integrator.md.
            rel_tol: 1e-8,
            thrust_model: ThrustModel::Fourier,
            a0: neutral,
            a: [0.0; HARMONICS],
            b: [0.0; HARMONICS],
            omega: 2.0 * std::f64::consts::PI / PAPER_T_BURN,
            table_n: 2,
            table_t,
            table_f,
            f_in: 0.0,
            drag_model: DragModel::Constant,
            cd_table_n: 2,
            cd_table_mach,
            cd_table_cd,
            h0: 0.0,
            wind_n: 0,
            wind_h: std::array::from_fn(|k| 1000.0 * k as f64),
            wind_speed: [0.0; WIND_POINTS],
            after_impact: AfterImpact::End,
            sensitivities: false,
        }
    }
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
        Ok(())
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

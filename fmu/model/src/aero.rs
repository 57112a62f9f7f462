//! The aerodynamic coefficients: the drag coefficient (constant, or a CD(Mach) table) and the
//! skin friction of the paper's eq. 2.8 to 2.10.

use crate::atmosphere::Air;
use crate::params::{DragModel, Params};
use crate::piecewise;

/// The drag coefficient at Mach number `mach`: `CD`, or the first `cd_table_n` points of the
/// table interpolated linearly, constant beyond the table's ends.
#[inline]
pub fn drag_coefficient(p: &Params, mach: f64) -> f64 {
    drag_coefficient_in_segment(p, mach, segment_of(p, mach))
}

/// The table's Mach numbers and drag coefficients in use.
#[inline]
pub fn table(p: &Params) -> (&[f64], &[f64]) {
    let n = (p.cd_table_n.max(1) as usize).min(p.cd_table_mach.len());
    (&p.cd_table_mach[..n], &p.cd_table_cd[..n])
}

/// The drag coefficient by the formula of table segment `k` (`piecewise::in_segment`).
#[inline]
pub fn drag_coefficient_in_segment(p: &Params, mach: f64, k: usize) -> f64 {
    match p.drag_model {
        DragModel::Constant => p.cd,
        DragModel::MachTable => {
            let (ms, cds) = table(p);
            piecewise::in_segment(ms, cds, mach, k)
        }
    }
}

/// Index of the table segment that holds Mach number `mach` (`piecewise::segment_of`).
#[inline]
pub fn segment_of(p: &Params, mach: f64) -> usize {
    piecewise::segment_of(table(p).0, mach)
}

/// Skin-friction drag of eq. 2.8 to 2.10 on the wetted body pi d L at air-relative speed
/// `speed`: Blasius below the transition Reynolds number 5e5, Prandtl's one-seventh-power
/// law above it.
pub fn skin_friction_drag(p: &Params, air: &Air, speed: f64, q: f64) -> f64 {
    let re = air.density * speed * p.l / air.viscosity();
    if re <= 0.0 {
        return 0.0;
    }
    let cf = if re < 5e5 {
        0.664 / re.sqrt()
    } else {
        0.027 / re.powf(1.0 / 7.0)
    };
    cf * q * std::f64::consts::PI * p.d * p.l
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_interpolates_and_holds_its_ends() {
        let mut p = Params {
            drag_model: DragModel::MachTable,
            cd_table_n: 3,
            ..Params::default()
        };
        p.cd_table_mach[..3].copy_from_slice(&[0.5, 1.0, 2.0]);
        p.cd_table_cd[..3].copy_from_slice(&[0.2, 0.5, 0.3]);
        assert_eq!(drag_coefficient(&p, 0.0), 0.2);
        assert!((drag_coefficient(&p, 0.75) - 0.35).abs() < 1e-15);
        assert!((drag_coefficient(&p, 1.5) - 0.4).abs() < 1e-15);
        assert_eq!(drag_coefficient(&p, 3.0), 0.3);
        assert_eq!(
            [0.0, 0.5, 0.75, 2.0].map(|m| segment_of(&p, m)),
            [0, 1, 1, 3]
        );
        assert!((drag_coefficient_in_segment(&p, 0.0, 1) - -0.1).abs() < 1e-15);
        p.drag_model = DragModel::Constant;
        assert_eq!(drag_coefficient(&p, 1.5), p.cd);
    }
}

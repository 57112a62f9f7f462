//! The aerodynamic coefficients: the drag coefficient (constant, or a CD(Mach) table) and the
//! skin friction of the paper's eq. 2.8 to 2.10.

use crate::atmosphere::Air;
use crate::params::{DragModel, Params};

/// The drag coefficient at Mach number `mach`: `CD`, or the first `cd_table_n` points of the
/// table interpolated linearly, constant beyond the table's ends.
#[inline]
pub fn drag_coefficient(p: &Params, mach: f64) -> f64 {
    drag_coefficient_in_segment(p, mach, segment_of(p, mach))
}

/// Number of table points in use.
#[inline]
pub fn points(p: &Params) -> usize {
    (p.cd_table_n.max(1) as usize).min(p.cd_table_mach.len())
}

/// The drag coefficient by the formula of table segment `k` (see [`segment_of`]), continued
/// past the segment's ends: the flight holds the segment fixed between two crossings of a
/// table Mach number (a state event), so the drag it sees is smooth within every step.
#[inline]
pub fn drag_coefficient_in_segment(p: &Params, mach: f64, k: usize) -> f64 {
    match p.drag_model {
        DragModel::Constant => p.cd,
        DragModel::MachTable => {
            let n = points(p);
            let (ms, cds) = (&p.cd_table_mach[..n], &p.cd_table_cd[..n]);
            match k.min(n) {
                0 => cds[0],
                k if k == n => cds[n - 1],
                k => {
                    let w = (mach - ms[k - 1]) / (ms[k] - ms[k - 1]);
                    cds[k - 1] + w * (cds[k] - cds[k - 1])
                }
            }
        }
    }
}

/// Index of the table segment that holds Mach number `mach`: 0 below the first point,
/// `cd_table_n` at or above the last, k from point k to point k + 1 (1-based).
#[inline]
pub fn segment_of(p: &Params, mach: f64) -> usize {
    p.cd_table_mach[..points(p)]
        .iter()
        .take_while(|&&mk| mach >= mk)
        .count()
}

/// Mach number of the lower end of segment `k` >= 1.
#[inline]
pub fn segment_base(p: &Params, k: usize) -> f64 {
    p.cd_table_mach[k - 1]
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

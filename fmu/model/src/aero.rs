//! The aerodynamic coefficients: the drag coefficient (constant, or a CD(Mach) table) and the
//! skin friction of the paper's eq. 2.8 to 2.10.

use crate::atmosphere::Air;
use crate::params::{DragModel, Params};

/// The drag coefficient at Mach number `mach`: `CD`, or the first `cd_table_n` points of the
/// table interpolated linearly, constant beyond the table's ends.
#[inline]
pub fn drag_coefficient(p: &Params, mach: f64) -> f64 {
    match p.drag_model {
        DragModel::Constant => p.cd,
        DragModel::MachTable => {
            let n = (p.cd_table_n.max(1) as usize).min(p.cd_table_mach.len());
            let (ms, cds) = (&p.cd_table_mach[..n], &p.cd_table_cd[..n]);
            if mach <= ms[0] {
                return cds[0];
            }
            if mach >= ms[n - 1] {
                return cds[n - 1];
            }
            let k = ms.iter().position(|&mk| mk > mach).unwrap_or(n - 1);
            let w = (mach - ms[k - 1]) / (ms[k] - ms[k - 1]);
            cds[k - 1] + w * (cds[k] - cds[k - 1])
        }
    }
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
        p.drag_model = DragModel::Constant;
        assert_eq!(drag_coefficient(&p, 1.5), p.cd);
    }
}

//! The wind profile: a horizontal wind, positive blowing towards +r, linear in the height
//! above the pad between the first `wind_n` points (`wind_h`, `wind_speed`) and constant
//! beyond the ends; calm air when `wind_n` is 0.

use crate::params::Params;
use crate::piecewise;

/// The profile's heights and speeds in use.
#[inline]
pub fn table(p: &Params) -> (&[f64], &[f64]) {
    let n = (p.wind_n.max(0) as usize).min(p.wind_h.len());
    (&p.wind_h[..n], &p.wind_speed[..n])
}

/// Wind speed at height `z` above the pad, m/s.
#[inline]
pub fn speed_at(p: &Params, z: f64) -> f64 {
    speed_in_segment(p, z, segment_of(p, z))
}

/// Wind speed at height `z` by the formula of segment `k` (`piecewise::in_segment`).
#[inline]
pub fn speed_in_segment(p: &Params, z: f64, k: usize) -> f64 {
    if p.wind_n <= 0 {
        return 0.0;
    }
    let (hs, ws) = table(p);
    piecewise::in_segment(hs, ws, z, k)
}

/// Index of the profile segment that holds height `z` (`piecewise::segment_of`).
#[inline]
pub fn segment_of(p: &Params, z: f64) -> usize {
    piecewise::segment_of(table(p).0, z)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn profile(points: &[(f64, f64)]) -> Params {
        let mut p = Params {
            wind_n: points.len() as i32,
            ..Params::default()
        };
        for (k, &(h, w)) in points.iter().enumerate() {
            p.wind_h[k] = h;
            p.wind_speed[k] = w;
        }
        p
    }

    #[test]
    fn calm_by_default() {
        let p = Params::default();
        for z in [-10.0, 0.0, 5e3, 1e5] {
            assert_eq!(speed_at(&p, z), 0.0);
        }
    }

    #[test]
    fn the_first_wind_n_points_make_the_profile() {
        let mut p = profile(&[(100.0, 2.0), (1100.0, 12.0), (3100.0, -8.0)]);
        assert_eq!(
            [0.0, 600.0, 5000.0].map(|z| speed_at(&p, z)),
            [2.0, 7.0, -8.0]
        );
        p.wind_n = 2;
        assert_eq!(speed_at(&p, 5000.0), 12.0);
        // One point: a uniform wind.
        let p = profile(&[(500.0, 7.5)]);
        assert_eq!([0.0, 500.0, 9e4].map(|z| speed_at(&p, z)), [7.5; 3]);
    }
}

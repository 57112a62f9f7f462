//! The wind profile: a horizontal wind, positive blowing towards +r, linear in the height
//! above the pad between the first `wind_n` points (`wind_h`, `wind_speed`) and constant
//! beyond the ends; calm air when `wind_n` is 0.

use crate::params::Params;

/// Number of profile points in use.
#[inline]
pub fn points(p: &Params) -> usize {
    (p.wind_n.max(0) as usize).min(p.wind_h.len())
}

/// Wind speed at height `z` above the pad, m/s.
#[inline]
pub fn speed_at(p: &Params, z: f64) -> f64 {
    speed_in_segment(p, z, segment_of(p, z))
}

/// Wind speed at height `z` by the formula of segment `k` (see [`segment_of`]), continued
/// past the segment's ends: the flight holds the segment fixed between two crossings of a
/// profile point (a state event), so the wind it sees is smooth within every step.
#[inline]
pub fn speed_in_segment(p: &Params, z: f64, k: usize) -> f64 {
    let n = points(p);
    if n == 0 {
        return 0.0;
    }
    let (hs, ws) = (&p.wind_h[..n], &p.wind_speed[..n]);
    match k.min(n) {
        0 => ws[0],
        k if k == n => ws[n - 1],
        k => {
            let w = (z - hs[k - 1]) / (hs[k] - hs[k - 1]);
            ws[k - 1] + w * (ws[k] - ws[k - 1])
        }
    }
}

/// Index of the profile segment that holds height `z`: 0 below the first point, `wind_n`
/// at or above the last, k from point k to point k + 1 (1-based).
#[inline]
pub fn segment_of(p: &Params, z: f64) -> usize {
    p.wind_h[..points(p)]
        .iter()
        .take_while(|&&hk| z >= hk)
        .count()
}

/// Height of the lower end of segment `k` >= 1, m.
#[inline]
pub fn segment_base(p: &Params, k: usize) -> f64 {
    p.wind_h[k - 1]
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
    fn linear_between_points_constant_beyond() {
        let p = profile(&[(100.0, 2.0), (1100.0, 12.0), (3100.0, -8.0)]);
        assert_eq!(speed_at(&p, 0.0), 2.0);
        assert_eq!(speed_at(&p, 100.0), 2.0);
        assert!((speed_at(&p, 600.0) - 7.0).abs() < 1e-12);
        assert_eq!(speed_at(&p, 1100.0), 12.0);
        assert!((speed_at(&p, 2100.0) - 2.0).abs() < 1e-12);
        assert_eq!(speed_at(&p, 5000.0), -8.0);
        assert_eq!(
            [0.0, 100.0, 600.0, 1100.0, 4000.0].map(|z| segment_of(&p, z)),
            [0, 1, 1, 2, 3]
        );
        // Held to a segment, its line continues past the segment's ends.
        assert!((speed_in_segment(&p, 0.0, 1) - 1.0).abs() < 1e-12);
        assert_eq!(speed_in_segment(&p, 0.0, 3), -8.0);
        // One point: a uniform wind.
        let p = profile(&[(500.0, 7.5)]);
        assert_eq!([0.0, 500.0, 9e4].map(|z| speed_at(&p, z)), [7.5; 3]);
    }
}

//! How close a thrust profile is to the optimal-control answer of Goddard's problem: on a
//! singular (sustain) arc of a vertical flight with drag D(V, h), the optimal thrust holds
//! D (1 + V / c) = m g, c = g Isp (the exhaust velocity). The residual of that condition along
//! the part of the burn where the thrust is strictly between its bounds measures how far the
//! sustain arc is from singular.

use crate::flight::Sample;

/// Relative residual (D (1 + V/c) - m g) / (m g) at the samples of the sustain arc: thrust
/// between `lo` and `hi` (N). Empty when the profile has no such arc.
pub fn singular_arc_residuals(samples: &[Sample], c: f64, g: f64, lo: f64, hi: f64) -> Vec<f64> {
    samples
        .iter()
        .filter(|s| s.f > lo && s.f < hi)
        .map(|s| (s.d * (1.0 + s.v / c) - s.m * g) / (s.m * g))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn residual_is_zero_on_the_singular_surface() {
        let (c, g) = (1928.0, 9.81);
        let (m, v) = (25.0, 300.0);
        let d = m * g / (1.0 + v / c);
        let s = Sample {
            v,
            m,
            d,
            f: 500.0,
            ..Sample::default()
        };
        let r = singular_arc_residuals(&[s, Sample { f: 0.0, ..s }], c, g, 10.0, 6000.0);
        assert_eq!(r.len(), 1);
        assert!(r[0].abs() < 1e-12);
    }
}

//! Piecewise-linear tables held to one segment: the wind profile over height (`wind.rs`) and
//! the drag coefficient over Mach number (`aero.rs`). Linear between points, constant beyond
//! the ends. The flight holds the segment fixed between two crossings of a point (a state
//! event, flight.rs), so the value it sees is smooth within every step.

/// Index of the segment that holds `x`: 0 below the first point, `xs.len()` at or above the
/// last, k from point k to point k + 1 (1-based).
#[inline]
pub fn segment_of(xs: &[f64], x: f64) -> usize {
    xs.iter().take_while(|&&xk| x >= xk).count()
}

/// The value at `x` by the formula of segment `k`, continued past the segment's ends.
/// `xs` and `ys` have the same, nonzero length.
#[inline]
pub fn in_segment(xs: &[f64], ys: &[f64], x: f64, k: usize) -> f64 {
    let n = xs.len();
    match k.min(n) {
        0 => ys[0],
        k if k == n => ys[n - 1],
        k => {
            let w = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
            ys[k - 1] + w * (ys[k] - ys[k - 1])
        }
    }
}

/// The slope dy/dx of segment `k` (see [`in_segment`]): zero beyond the ends.
#[inline]
pub fn slope_in_segment(xs: &[f64], ys: &[f64], k: usize) -> f64 {
    let n = xs.len();
    match k.min(n) {
        0 => 0.0,
        k if k == n => 0.0,
        k => (ys[k] - ys[k - 1]) / (xs[k] - xs[k - 1]),
    }
}

/// The value at `x`, linear between points and constant beyond the ends.
#[inline]
pub fn at(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    in_segment(xs, ys, x, segment_of(xs, x))
}

/// The segment to hold from now on, when it is not `held`. An event leaves `x` within
/// rounding of a point, on either side; should `x` then turn back there, the directional
/// crossing would never be seen: take the segment of `x` once it is clearly (`margin`)
/// inside another one, or at once when the table has become shorter than `held`.
pub fn resync(xs: &[f64], x: f64, held: usize, margin: f64) -> Option<usize> {
    let actual = segment_of(xs, x);
    (actual != held && (held > xs.len() || (x - xs[actual.max(held) - 1]).abs() > margin))
        .then_some(actual)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segments_interpolate_and_continue() {
        let (xs, ys) = ([100.0, 1100.0, 3100.0], [2.0, 12.0, -8.0]);
        assert_eq!(
            [0.0, 100.0, 600.0, 1100.0, 4000.0].map(|x| segment_of(&xs, x)),
            [0, 1, 1, 2, 3]
        );
        assert_eq!(at(&xs, &ys, 0.0), 2.0);
        assert!((at(&xs, &ys, 600.0) - 7.0).abs() < 1e-12);
        assert!((at(&xs, &ys, 2100.0) - 2.0).abs() < 1e-12);
        assert_eq!(at(&xs, &ys, 5000.0), -8.0);
        // Held to segment 1, its line continues below the first point.
        assert!((in_segment(&xs, &ys, 0.0, 1) - 1.0).abs() < 1e-12);
        assert_eq!(resync(&xs, 1100.0 + 1e-9, 1, 1e-3), None);
        assert_eq!(resync(&xs, 1100.1, 1, 1e-3), Some(2));
        assert_eq!(resync(&xs[..1], 50.0, 3, 1e-3), Some(0));
    }
}

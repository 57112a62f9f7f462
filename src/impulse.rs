//! What a commanded thrust curve delivers over its burn window: the curve sampled finely,
//! its delivered (positive) and undelivered (negative) impulse, and the time at which the
//! delivered impulse uses up the propellant.

use crate::curves::{self, FourierSeries};

/// Points at which a commanded curve is sampled over its burn window.
pub const CURVE_SAMPLES: usize = 20_000;

/// `f` at CURVE_SAMPLES + 1 evenly spaced times from 0 to `t_end`.
pub fn sample(f: impl Fn(f64) -> f64, t_end: f64) -> Vec<(f64, f64)> {
    (0..=CURVE_SAMPLES)
        .map(|k| {
            let t = t_end * k as f64 / CURVE_SAMPLES as f64;
            (t, f(t))
        })
        .collect()
}

/// A table sampled as `sample` does, with its own points up to `t_burn` added: trapezoids
/// over the samples are then exact.
pub fn table_samples(points: &[(f64, f64)], t_burn: f64) -> Vec<(f64, f64)> {
    let mut s = sample(|t| curves::interpolate(points, t), t_burn);
    s.extend(points.iter().filter(|p| p.0 <= t_burn));
    s.sort_by(|a, b| a.0.total_cmp(&b.0));
    s.dedup_by(|a, b| a.0 == b.0);
    s
}

/// The impulse of sampled thrust (trapezoids): its positive part, which a motor delivers, and
/// the negative part, which it cannot, N s.
pub fn delivered(thrust: &[(f64, f64)]) -> (f64, f64) {
    let pos: Vec<(f64, f64)> = thrust.iter().map(|&(t, f)| (t, f.max(0.0))).collect();
    let neg: Vec<(f64, f64)> = thrust.iter().map(|&(t, f)| (t, f.min(0.0))).collect();
    (curves::impulse(&pos), -curves::impulse(&neg))
}

/// The delivered and the negative impulse of a series over [0, t_burn], N s (composite
/// Simpson: the trapezoids of `delivered` would be off by ~1e-6 for many harmonics).
pub fn series(series: &FourierSeries, t_burn: f64) -> (f64, f64) {
    let n = 2 * CURVE_SAMPLES;
    let h = t_burn / n as f64;
    let (mut pos, mut neg) = (0.0, 0.0);
    for k in 0..=n {
        let w = if k == 0 || k == n {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let f = series.eval(k as f64 * h);
        pos += w * f.max(0.0);
        neg -= w * f.min(0.0);
    }
    (pos * h / 3.0, neg * h / 3.0)
}

/// The time at which the delivered impulse of sampled thrust reaches `total`, s (the last
/// time if it never does).
pub fn burnout(thrust: &[(f64, f64)], total: f64) -> f64 {
    let mut acc = 0.0;
    for w in thrust.windows(2) {
        let (a, b) = (w[0], w[1]);
        let step = 0.5 * (a.1.max(0.0) + b.1.max(0.0)) * (b.0 - a.0);
        if acc + step >= total {
            return a.0 + (b.0 - a.0) * (total - acc) / step;
        }
        acc += step;
    }
    thrust.last().map_or(0.0, |p| p.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(1.0)
    }

    #[test]
    fn samples_span_the_window() {
        let s = sample(|t| 2.0 * t, 4.0);
        assert_eq!(s.len(), CURVE_SAMPLES + 1);
        assert_eq!((s[0], s[CURVE_SAMPLES]), ((0.0, 0.0), (4.0, 8.0)));
        assert!(s.windows(2).all(|w| w[1].0 > w[0].0));
    }

    #[test]
    fn table_samples_keep_the_corners_off_the_grid() {
        // A corner at 0.1234567 s, between grid times: without it the trapezoids cut it off.
        let table = [(0.0, 0.0), (0.1234567, 1000.0), (3.0, 1000.0), (5.0, 0.0)];
        let exact = 0.5 * 0.1234567 * 1000.0 + (3.0 - 0.1234567) * 1000.0 + 0.5 * 2.0 * 1000.0;
        let (pos, neg) = delivered(&table_samples(&table, 5.0));
        assert!(close(pos, exact, 1e-12), "{pos} vs {exact}");
        assert_eq!(neg, 0.0);
        // A burn window ending inside the table: the impulse up to 4 s only.
        let (pos, _) = delivered(&table_samples(&table, 4.0));
        let to_four = exact - 0.5 * 1.0 * 500.0;
        assert!(close(pos, to_four, 1e-12), "{pos} vs {to_four}");
    }

    #[test]
    fn a_sine_delivers_its_positive_half_only() {
        // 1000 sin(w t) over one period: 2000 / w above zero and as much below.
        let w = 2.0 * PI / 3.0;
        let thrust = sample(|t| 1000.0 * (w * t).sin(), 3.0);
        let (pos, neg) = delivered(&thrust);
        assert!(close(pos, 2000.0 / w, 1e-7), "{pos}");
        assert!(close(neg, 2000.0 / w, 1e-7), "{neg}");
        let s = FourierSeries {
            a0: 0.0,
            a: vec![0.0],
            b: vec![1000.0],
            omega: w,
        };
        let (pos, neg) = series(&s, 3.0);
        assert!(close(pos, 2000.0 / w, 1e-10) && close(neg, 2000.0 / w, 1e-10));
    }

    #[test]
    fn simpson_integrates_many_harmonics_to_round_off() {
        // Positive everywhere: the integral is a0 T plus each term's own integral.
        let (a, b) = (vec![100.0; 12], vec![-80.0; 12]);
        let (w, t_burn) = (2.0 * PI / 6.16, 6.0);
        let s = FourierSeries {
            a0: 3000.0,
            a: a.clone(),
            b: b.clone(),
            omega: w,
        };
        let exact: f64 = 3000.0 * t_burn
            + (1..=12)
                .map(|i| {
                    let iw = i as f64 * w;
                    a[i - 1] * (iw * t_burn).sin() / iw
                        + b[i - 1] * (1.0 - (iw * t_burn).cos()) / iw
                })
                .sum::<f64>();
        let (pos, neg) = series(&s, t_burn);
        assert!(close(pos, exact, 1e-12), "{pos} vs {exact}");
        assert_eq!(neg, 0.0);
    }

    #[test]
    fn burnout_is_where_the_propellant_runs_out() {
        let thrust = sample(|_| 1000.0, 6.0);
        assert!(close(burnout(&thrust, 2500.0), 2.5, 1e-12));
        // Negative thrust burns nothing: 1000 N from 1 s on.
        let late = sample(|t| if t < 1.0 { -500.0 } else { 1000.0 }, 6.0);
        assert!(close(burnout(&late, 2500.0), 3.5, 1e-3));
        // More than the curve carries: its end.
        assert_eq!(burnout(&thrust, 1e6), 6.0);
    }
}

//! The thrust command F(t) of each thrust model, before the burn window and the fuel
//! supply are applied (that happens in the dynamics).

use crate::params::{Params, ThrustModel, HARMONICS, TABLE_POINTS};

/// The commanded thrust at time `t` since ignition, N. The Fourier series may be negative;
/// a motor cannot push backwards, so the flight uses `max(0, command)` and integrates the
/// negative part separately (`negative_impulse`) so an optimizer can see it.
/// `harmonics` is where the series may stop (see [`harmonics_in_use`]).
#[inline]
pub fn command(p: &Params, t: f64, harmonics: usize) -> f64 {
    match p.thrust_model {
        ThrustModel::Fourier => fourier(p, t, harmonics),
        ThrustModel::Table => table(p, t),
        ThrustModel::Input => p.f_in,
    }
}

/// The angle-addition step from (cos(i x), sin(i x)) to harmonic i + 1, given (cos x, sin x):
/// one sin_cos serves all the harmonics. (An iterator over the harmonics cost 23 % more
/// instructions in command + gradient + rate, callgrind.)
#[inline(always)]
fn next_harmonic((c, s): (f64, f64), (c1, s1): (f64, f64)) -> (f64, f64) {
    (c * c1 - s * s1, s * c1 + c * s1)
}

/// The table's segment holding `t`: the index k of the point at or after it and the weight
/// of that point, t = (1 - w) t[k-1] + w t[k]; `None` outside the table.
#[inline]
fn table_segment(p: &Params, t: f64) -> Option<(usize, f64)> {
    let n = parameter_count_of_table(p);
    let ts = &p.table_t[..n];
    if n < 2 || t < ts[0] || t > ts[n - 1] {
        return None;
    }
    // First point at or beyond t; the table is short, a linear scan is as fast as bisection.
    let k = ts.iter().position(|&tk| tk >= t).unwrap_or(n - 1).max(1);
    Some((k, (t - ts[k - 1]) / (ts[k] - ts[k - 1])))
}

/// Points in use in the thrust table.
#[inline]
fn parameter_count_of_table(p: &Params) -> usize {
    p.table_n.clamp(0, TABLE_POINTS as i32) as usize
}

/// Eq. 2.1 with up to 12 harmonics.
#[inline]
pub fn fourier(p: &Params, t: f64, harmonics: usize) -> f64 {
    if harmonics == 0 {
        return p.a0; // a constant: no sin_cos (the neutral curve; 10 % of its flight)
    }
    let (s1, c1) = (p.omega * t).sin_cos();
    let (mut c, mut s) = (c1, s1);
    let mut f = p.a0;
    for i in 0..harmonics.min(HARMONICS) {
        f += p.a[i] * c + p.b[i] * s;
        (c, s) = next_harmonic((c, s), (c1, s1));
    }
    f
}

/// The highest harmonic with a nonzero coefficient: the terms above it are all zero.
pub fn harmonics_in_use(p: &Params) -> usize {
    (0..HARMONICS)
        .rev()
        .find(|&i| p.a[i] != 0.0 || p.b[i] != 0.0)
        .map_or(0, |i| i + 1)
}

/// Linear interpolation of the first `table_n` points; zero outside them.
#[inline]
pub fn table(p: &Params, t: f64) -> f64 {
    let fs = &p.table_f;
    table_segment(p, t).map_or(0.0, |(k, w)| fs[k - 1] + w * (fs[k] - fs[k - 1]))
}

/// The times the motor can push, s: the table's span (outside it the command is zero, and
/// its ends are jumps: a step must not see both sides); any time for the other models.
pub fn window(p: &Params) -> std::ops::Range<f64> {
    let n = p.table_n.clamp(0, TABLE_POINTS as i32) as usize;
    match p.thrust_model {
        ThrustModel::Table if n > 0 => p.table_t[0]..p.table_t[n - 1],
        ThrustModel::Table => 0.0..0.0,
        _ => 0.0..f64::INFINITY,
    }
}

/// Number of thrust parameters the command depends on, in the order of [`gradient`]: a0,
/// a[1..12], b[1..12] for the series; the first `table_n` values of table_F for the table;
/// none for the input.
pub fn parameter_count(p: &Params) -> usize {
    match p.thrust_model {
        ThrustModel::Fourier => 1 + 2 * HARMONICS,
        ThrustModel::Table => parameter_count_of_table(p),
        ThrustModel::Input => 0,
    }
}

/// The partial derivatives of the command at `t` with respect to its parameters (in the
/// order of [`parameter_count`]) into `out`: 1, cos(i omega t), sin(i omega t) for the
/// series (every harmonic, used or not); the interpolation weights of the two points around
/// `t` for the table.
#[inline]
pub fn gradient(p: &Params, t: f64, out: &mut [f64]) {
    match p.thrust_model {
        ThrustModel::Fourier => {
            let (s1, c1) = (p.omega * t).sin_cos();
            let (mut c, mut s) = (c1, s1);
            out[0] = 1.0;
            for i in 0..HARMONICS {
                out[1 + i] = c;
                out[1 + HARMONICS + i] = s;
                (c, s) = next_harmonic((c, s), (c1, s1));
            }
        }
        ThrustModel::Table => {
            out[..parameter_count_of_table(p)].fill(0.0);
            if let Some((k, w)) = table_segment(p, t) {
                out[k - 1] = 1.0 - w;
                out[k] = w;
            }
        }
        ThrustModel::Input => {}
    }
}

/// How many of the thrust parameters (in the order of [`parameter_count`]) have a nonzero
/// [`gradient`] anywhere before `t_end`: all of the series'; for the table, the points up
/// to the end of the segment holding `t_end` (a point's weight is zero before the segment
/// that ends at it begins). The sensitivities of the others are still zero at `t_end`.
pub fn parameters_begun(p: &Params, t_end: f64) -> usize {
    match p.thrust_model {
        ThrustModel::Table => {
            let n = parameter_count_of_table(p);
            let ts = &p.table_t[..n];
            let k = ts
                .iter()
                .position(|&tk| tk >= t_end)
                .unwrap_or(n.saturating_sub(1));
            (k.max(1) + 1).min(n)
        }
        _ => parameter_count(p),
    }
}

/// The series' basis integrated once and twice from `t0` to `t0 + tau`, in the order of
/// [`gradient`]: `dphi` = int_t0^t phi and `dpsi` = int_t0^t dphi, in closed form from the
/// basis at the two ends (`start` at t0, `now` at t, both from [`gradient`]) and
/// `inverse_frequency[i]` = 1 / ((i + 1) omega). What `tangent.rs` takes out of the
/// sensitivities' forcing so that the steps need not resolve the harmonics.
#[inline(always)]
pub fn basis_integrals(
    start: &[f64],
    now: &[f64],
    inverse_frequency: &[f64; HARMONICS],
    tau: f64,
    dphi: &mut [f64],
    dpsi: &mut [f64],
) {
    const H: usize = HARMONICS;
    dphi[0] = tau;
    dpsi[0] = 0.5 * tau * tau;
    // The cos and the sin halves as fixed-size arrays, so that the loop runs in vectors.
    fn half(x: &[f64], k: usize) -> &[f64; HARMONICS] {
        x[1 + k * HARMONICS..1 + (k + 1) * HARMONICS]
            .try_into()
            .expect("12 harmonics")
    }
    let (c0, s0, c1, s1) = (half(start, 0), half(start, 1), half(now, 0), half(now, 1));
    let mut out = [[0.0; H]; 4];
    for i in 0..H {
        let r = inverse_frequency[i];
        let (dc, ds) = (c1[i] - c0[i], s1[i] - s0[i]);
        // cos: int = sin / (k omega); sin: int = -cos / (k omega).
        out[0][i] = r * ds;
        out[1][i] = -r * (r * dc + tau * s0[i]);
        out[2][i] = -r * dc;
        out[3][i] = r * (tau * c0[i] - r * ds);
    }
    dphi[1..1 + H].copy_from_slice(&out[0]);
    dpsi[1..1 + H].copy_from_slice(&out[1]);
    dphi[1 + H..1 + 2 * H].copy_from_slice(&out[2]);
    dpsi[1 + H..1 + 2 * H].copy_from_slice(&out[3]);
}

/// dF/dt of the command at `t`, N/s (the table's slope on the segment holding `t`).
pub fn rate(p: &Params, t: f64, harmonics: usize) -> f64 {
    match p.thrust_model {
        ThrustModel::Fourier => {
            let (s1, c1) = (p.omega * t).sin_cos();
            let (mut c, mut s) = (c1, s1);
            let mut r = 0.0;
            for i in 0..harmonics.min(HARMONICS) {
                r += (i + 1) as f64 * p.omega * (p.b[i] * c - p.a[i] * s);
                (c, s) = next_harmonic((c, s), (c1, s1));
            }
            r
        }
        ThrustModel::Table => {
            let (ts, fs) = (&p.table_t, &p.table_f);
            table_segment(p, t).map_or(0.0, |(k, _)| (fs[k] - fs[k - 1]) / (ts[k] - ts[k - 1]))
        }
        ThrustModel::Input => 0.0,
    }
}

/// The next time after `t` at which the thrust command has a kink or a jump that the
/// integrator must not step across: the table's points (and its ends, where it drops to
/// zero). The burn end is handled by the flight. `f64::INFINITY` when there is none.
pub fn next_breakpoint(p: &Params, t: f64) -> f64 {
    if p.thrust_model != ThrustModel::Table {
        return f64::INFINITY;
    }
    let n = p.table_n as usize;
    p.table_t[..n]
        .iter()
        .copied()
        .find(|&tk| tk > t)
        .unwrap_or(f64::INFINITY)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fourier_matches_the_direct_sum() {
        let mut p = Params::default();
        for i in 0..HARMONICS {
            p.a[i] = 100.0 / (i + 1) as f64;
            p.b[i] = -70.0 * (i as f64 - 5.5);
        }
        for k in 0..50 {
            let t = 0.13 * k as f64;
            let direct: f64 = p.a0
                + (0..HARMONICS)
                    .map(|i| {
                        let x = (i + 1) as f64 * p.omega * t;
                        p.a[i] * x.cos() + p.b[i] * x.sin()
                    })
                    .sum::<f64>();
            assert!((fourier(&p, t, HARMONICS) - direct).abs() < 1e-9 * direct.abs().max(1.0));
        }
    }

    /// The gradient and the rate against central differences of the command.
    #[test]
    fn gradient_and_rate_match_central_differences() {
        let mut p = Params::default();
        for i in 0..HARMONICS {
            p.a[i] = 37.0 * (i as f64 - 3.2);
            p.b[i] = 11.0 * (i as f64 + 1.0);
        }
        let mut tab = Params {
            thrust_model: ThrustModel::Table,
            table_n: 4,
            ..Params::default()
        };
        tab.table_t[..4].copy_from_slice(&[0.0, 1.0, 2.5, 6.0]);
        tab.table_f[..4].copy_from_slice(&[100.0, 900.0, 400.0, 50.0]);
        for q in [p, tab] {
            let n = parameter_count(&q);
            for t in [0.3, 1.7, 4.1] {
                let mut g = [0.0; 1 + 2 * HARMONICS];
                gradient(&q, t, &mut g);
                for (k, &gk) in g.iter().enumerate().take(n) {
                    let bump = |d: f64| {
                        let mut r = q;
                        match k {
                            _ if q.thrust_model == ThrustModel::Table => r.table_f[k] += d,
                            0 => r.a0 += d,
                            k if k <= HARMONICS => r.a[k - 1] += d,
                            k => r.b[k - 1 - HARMONICS] += d,
                        }
                        command(&r, t, HARMONICS)
                    };
                    let fd = (bump(1.0) - bump(-1.0)) / 2.0;
                    assert!((gk - fd).abs() < 1e-9, "t {t} parameter {k}");
                }
                let dt = 1e-6;
                let fd =
                    (command(&q, t + dt, HARMONICS) - command(&q, t - dt, HARMONICS)) / (2.0 * dt);
                let r = rate(&q, t, HARMONICS);
                assert!(
                    (r - fd).abs() < 1e-5 * r.abs().max(1.0),
                    "rate at {t}: {r} vs {fd}"
                );
            }
        }
    }

    /// The closed-form integrals of the basis against Simpson's rule on the basis itself
    /// (the once-integrated one by Simpson on the closed form of the first integral).
    #[test]
    fn basis_integrals_match_quadrature() {
        let p = Params::default();
        let n = parameter_count(&p);
        let inverse: [f64; HARMONICS] = std::array::from_fn(|i| 1.0 / ((i + 1) as f64 * p.omega));
        let basis = |t: f64| {
            let mut b = [0.0; 1 + 2 * HARMONICS];
            gradient(&p, t, &mut b);
            b
        };
        let integrals = |t0: f64, tau: f64| {
            let (mut dphi, mut dpsi) = ([0.0; 1 + 2 * HARMONICS], [0.0; 1 + 2 * HARMONICS]);
            basis_integrals(
                &basis(t0),
                &basis(t0 + tau),
                &inverse,
                tau,
                &mut dphi,
                &mut dpsi,
            );
            (dphi, dpsi)
        };
        let simpson = |f: &dyn Fn(f64) -> f64, a: f64, b: f64| {
            let m = 2000;
            let h = (b - a) / m as f64;
            (0..=m)
                .map(|i| {
                    let w = if i == 0 || i == m {
                        1.0
                    } else {
                        [2.0, 4.0][i % 2]
                    };
                    w * f(a + i as f64 * h)
                })
                .sum::<f64>()
                * h
                / 3.0
        };
        for (t0, tau) in [(0.0, 0.4), (1.3, 0.05), (4.9, 1.2), (2.2, 1e-4)] {
            let (dphi, dpsi) = integrals(t0, tau);
            for k in 0..n {
                let phi = simpson(&|t| basis(t)[k], t0, t0 + tau);
                let psi = simpson(&|t| integrals(t0, t - t0).0[k], t0, t0 + tau);
                assert!(
                    (dphi[k] - phi).abs() < 1e-10,
                    "Phi {k} {t0} {tau}: {} vs {phi}",
                    dphi[k]
                );
                assert!(
                    (dpsi[k] - psi).abs() < 1e-10,
                    "Psi {k} {t0} {tau}: {} vs {psi}",
                    dpsi[k]
                );
            }
        }
    }

    #[test]
    fn table_interpolates_and_is_zero_outside() {
        let mut p = Params {
            thrust_model: ThrustModel::Table,
            table_n: 3,
            ..Params::default()
        };
        p.table_t[..3].copy_from_slice(&[0.5, 1.5, 3.5]);
        p.table_f[..3].copy_from_slice(&[100.0, 300.0, 100.0]);
        assert_eq!(command(&p, 0.4, 0), 0.0);
        assert_eq!(command(&p, 0.5, 0), 100.0);
        assert_eq!(command(&p, 1.0, 0), 200.0);
        assert_eq!(command(&p, 1.5, 0), 300.0);
        assert_eq!(command(&p, 2.5, 0), 200.0);
        assert_eq!(command(&p, 3.5, 0), 100.0);
        assert_eq!(command(&p, 3.6, 0), 0.0);
        assert_eq!(next_breakpoint(&p, 0.0), 0.5);
        assert_eq!(next_breakpoint(&p, 1.5), 3.5);
        assert_eq!(next_breakpoint(&p, 3.5), f64::INFINITY);
    }
}

//! `apogee fit`: a Fourier series fitted to a tabulated curve by nonlinear least squares (the
//! paper's Fig. 5), its report, the command that flies it, and fit.csv and fit.svg.

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::Path;

use crate::curves::{self, Curve, Fit, FourierSeries};
use crate::impulse;
use crate::output::{self, create_dir};
use crate::plot::{self, Series};

/// How to fit: harmonics, the omega search, the coefficient bound, the data.
#[derive(Clone, Debug)]
pub struct Options {
    pub harmonics: usize,
    /// Fixed omega, rad/s, instead of a search.
    pub omega: Option<f64>,
    /// Ends of the omega search, rad/s (default pi / T and 4 pi / T, T the curve's last time).
    pub omega_min: Option<f64>,
    pub omega_max: Option<f64>,
    /// Bound on every coefficient, N.
    pub max_coefficient: f64,
    /// Fit to this many evenly spaced samples of the interpolated curve.
    pub uniform: Option<usize>,
}

/// A fit and what it was fitted to.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The points fitted: the file's, or uniform samples of it.
    pub data: Vec<(f64, f64)>,
    /// The omega range searched (equal ends: fixed).
    pub range: (f64, f64),
    pub fit: Fit,
    /// The fit without the coefficient bound, when that is better: the bound is active.
    pub unbounded: Option<Fit>,
}

pub fn run(curve: &Curve, opts: &Options) -> Result<Outcome, String> {
    let t_end = curve.points[curve.points.len() - 1].0;
    let range = match opts.omega {
        Some(w) => (w, w),
        None => (
            opts.omega_min.unwrap_or(PI / t_end),
            opts.omega_max.unwrap_or(4.0 * PI / t_end),
        ),
    };
    let data = match opts.uniform {
        Some(n) => uniform(&curve.points, n.max(2)),
        None => curve.points.clone(),
    };
    let fit = curves::fit_fourier(&data, opts.harmonics, range, opts.max_coefficient)?;
    let free = curves::fit_fourier(&data, opts.harmonics, range, f64::INFINITY)?;
    let unbounded = (free.rms < fit.rms * (1.0 - 1e-9)).then_some(free);
    Ok(Outcome {
        data,
        range,
        fit,
        unbounded,
    })
}

/// n evenly spaced samples of the linearly interpolated curve.
pub fn uniform(points: &[(f64, f64)], n: usize) -> Vec<(f64, f64)> {
    let (t0, t1) = (points[0].0, points[points.len() - 1].0);
    (0..n)
        .map(|k| {
            let t = t0 + (t1 - t0) * k as f64 / (n - 1) as f64;
            (t, curves::interpolate(points, t))
        })
        .collect()
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:.6}"))
        .collect::<Vec<_>>()
        .join(",")
}

/// The report on standard output: the coefficients, the residual, the impulse, the command
/// that flies the series, and a note when the coefficient bound is active.
pub fn report(curve: &Curve, outcome: &Outcome, max_coefficient: f64) -> String {
    let Outcome {
        data, range, fit, ..
    } = outcome;
    let s = &fit.series;
    let t_end = data[data.len() - 1].0;
    let peak = data.iter().map(|p| p.1).fold(0.0, f64::max);
    let max_residual = data
        .iter()
        .map(|&(t, f)| (s.eval(t) - f).abs())
        .fold(0.0, f64::max);
    let fitted = impulse::sample(|t| s.eval(t), t_end);
    let mut out = String::new();
    let search = if range.0 == range.1 {
        "fixed".to_string()
    } else {
        format!("fitted in [{:.6}, {:.6}] rad/s", range.0, range.1)
    };
    let _ = writeln!(
        out,
        "fit of {}: {} points, {} harmonics ({} coefficients), omega {search}",
        curve.name,
        data.len(),
        s.harmonics(),
        2 * s.harmonics() + 1
    );
    let _ = writeln!(
        out,
        "omega  {:.9} rad/s (period {:.6} s)",
        s.omega,
        2.0 * PI / s.omega
    );
    let _ = writeln!(out, "a0     {:.6}", s.a0);
    for i in 0..s.harmonics() {
        let _ = writeln!(
            out,
            "a[{}]   {:>14.6}   b[{}]   {:>14.6}",
            i + 1,
            s.a[i],
            i + 1,
            s.b[i]
        );
    }
    let _ = writeln!(
        out,
        "RMS residual {:.4} N ({:.3} % of the peak {:.1} N), largest {:.4} N",
        fit.rms,
        100.0 * fit.rms / peak,
        peak,
        max_residual
    );
    let _ = writeln!(
        out,
        "impulse: data {:.3} N s, series over [0, {t_end}] s {:.3} N s",
        curves::impulse(&curve.points),
        curves::impulse(&fitted)
    );
    let _ = writeln!(
        out,
        "fly it: apogee simulate --t-burn {t_end} --omega {:.9} --a0={:.6} --a={} --b={}",
        s.omega,
        s.a0,
        list(&s.a),
        list(&s.b)
    );
    if let Some(free) = &outcome.unbounded {
        let _ = writeln!(
            out,
            "note: the coefficient bound +-{max_coefficient} N is active: without it omega \
             {:.6} rad/s gives RMS {:.4} N with coefficients up to {:.4e} N (--max-coefficient)",
            free.series.omega,
            free.rms,
            free.series.largest_coefficient()
        );
    }
    out
}

/// fit.csv (the data and the series at the data's times) and fit.svg (the paper's Fig. 5).
pub fn write_outputs(curve: &Curve, outcome: &Outcome, dir: &Path) -> Result<(), String> {
    create_dir(dir)?;
    output::write(
        &dir.join("fit.csv"),
        &fit_csv(&outcome.data, &outcome.fit.series),
    )?;
    let (data, s) = (&outcome.data, &outcome.fit.series);
    let t_end = data[data.len() - 1].0;
    let label = format!("Fourier fit, {} terms", 2 * s.harmonics() + 1);
    let fitted = Series {
        label: &label,
        points: impulse::sample(|t| s.eval(t), t_end),
    };
    plot::fit(
        &dir.join("fit.svg"),
        &format!("Fourier fit of {}", curve.name),
        data,
        fitted,
    )
}

fn fit_csv(data: &[(f64, f64)], s: &FourierSeries) -> String {
    let mut csv = String::from("t_s,F_N,fit_N\n");
    for &(t, f) in data {
        let _ = writeln!(csv, "{t},{f},{}", s.eval(t));
    }
    csv
}

#[cfg(test)]
mod tests {
    use super::*;

    fn options(harmonics: usize) -> Options {
        Options {
            harmonics,
            omega: None,
            omega_min: None,
            omega_max: None,
            max_coefficient: 1e5,
            uniform: None,
        }
    }

    /// 80 points of 2000 + 300 cos(0.8 t) - 500 sin(1.6 t) over [0, 6].
    fn known() -> (FourierSeries, Curve) {
        let s = FourierSeries {
            a0: 2000.0,
            a: vec![300.0, 0.0],
            b: vec![0.0, -500.0],
            omega: 0.8,
        };
        let points = (0..80)
            .map(|k| {
                let t = 6.0 * k as f64 / 79.0;
                (t, s.eval(t))
            })
            .collect();
        let curve = Curve {
            name: "known".into(),
            points,
            eng: None,
        };
        (s, curve)
    }

    #[test]
    fn the_default_search_finds_the_omega_and_coefficients() {
        let (truth, curve) = known();
        let out = run(&curve, &options(2)).unwrap();
        assert_eq!(out.range, (PI / 6.0, 4.0 * PI / 6.0));
        let s = &out.fit.series;
        assert!((s.omega - 0.8).abs() < 1e-8, "{}", s.omega);
        for (got, want) in [
            (s.a0, truth.a0),
            (s.a[0], 300.0),
            (s.b[1], -500.0),
            (s.a[1], 0.0),
        ] {
            assert!((got - want).abs() < 1e-5, "{got} vs {want}");
        }
        assert!(out.unbounded.is_none());
        let text = report(&curve, &out, 1e5);
        assert!(text.starts_with("fit of known: 80 points, 2 harmonics (5 coefficients), omega fitted in [0.523599, 2.094395] rad/s\n"), "{text}");
        assert!(
            text.contains("\nomega  0.800000000 rad/s (period 7.853982 s)\n"),
            "{text}"
        );
        // The command it prints flies the same series.
        let fly = text.lines().find(|l| l.starts_with("fly it:")).unwrap();
        let arg = |flag: &str| -> Vec<f64> {
            let v = fly.split(' ').find_map(|w| w.strip_prefix(flag)).unwrap();
            v.split(',').map(|x| x.parse().unwrap()).collect()
        };
        assert_eq!(arg("--a0="), [2000.0]);
        assert_eq!(arg("--a="), [300.0, 0.0]);
        assert_eq!(arg("--b="), [0.0, -500.0]);
        assert!(fly.starts_with("fly it: apogee simulate --t-burn 6 --omega 0.800000000 "));
    }

    #[test]
    fn a_fixed_omega_and_uniform_samples() {
        let (_, curve) = known();
        let opts = Options {
            omega: Some(0.8),
            uniform: Some(30),
            ..options(2)
        };
        let out = run(&curve, &opts).unwrap();
        assert_eq!((out.range, out.data.len()), ((0.8, 0.8), 30));
        assert_eq!((out.data[0].0, out.data[29].0), (0.0, 6.0));
        assert!(report(&curve, &out, 1e5).contains("omega fixed"));
        // Uniform samples interpolate the file's points.
        let u = uniform(&[(0.0, 0.0), (2.0, 10.0)], 5);
        assert_eq!(
            u,
            [(0.0, 0.0), (0.5, 2.5), (1.0, 5.0), (1.5, 7.5), (2.0, 10.0)]
        );
    }

    #[test]
    fn an_active_bound_is_reported_with_the_unbounded_fit() {
        // A trapezoid wants large cancelling coefficients at low omega.
        let points = (0..=200)
            .map(|k| {
                let t = 6.0 * k as f64 / 200.0;
                (t, 3000.0 * (t / 0.2).min(1.0).min((6.0 - t) / 0.5))
            })
            .collect();
        let curve = Curve {
            name: "trapezoid".into(),
            points,
            eng: None,
        };
        let opts = Options {
            max_coefficient: 5000.0,
            ..options(7)
        };
        let out = run(&curve, &opts).unwrap();
        let free = out.unbounded.as_ref().expect("the bound is active");
        assert!(free.rms < out.fit.rms && out.fit.series.largest_coefficient() <= 5000.0);
        let text = report(&curve, &out, 5000.0);
        assert!(
            text.contains("note: the coefficient bound +-5000 N is active"),
            "{text}"
        );
    }

    #[test]
    fn fit_csv_lists_data_and_series_at_the_same_times() {
        let (truth, curve) = known();
        let csv = fit_csv(&curve.points[..3], &truth);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 4);
        let row: Vec<f64> = lines[2].split(',').map(|x| x.parse().unwrap()).collect();
        let (t, f) = curve.points[1];
        assert_eq!(row, [t, f, truth.eval(t)]);
    }
}

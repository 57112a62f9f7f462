//! `apogee fit` end to end through the built binary: a curve made here from a series with
//! chosen coefficients must give them back, the Fig. 5-like files must hold the data and
//! the series, the printed command must fly that series, and the error paths.

mod common;

use common::{apogee, array_len, json, num, number_after, ok, packaged_xml, scratch, write_table};

/// The chosen series: a0, a[1..3], b[1..3], omega.
const A0: f64 = 2500.0;
const A: [f64; 3] = [600.0, -200.0, 80.0];
const B: [f64; 3] = [-300.0, 150.0, -40.0];
const OMEGA: f64 = 0.9;

fn series(t: f64) -> f64 {
    (0..3).fold(A0, |f, i| {
        let x = (i + 1) as f64 * OMEGA * t;
        f + A[i] * x.cos() + B[i] * x.sin()
    })
}

/// 120 samples of the series over [0, 6.5] s, written as a table.
fn known_curve(dir: &std::path::Path) -> (std::path::PathBuf, Vec<(f64, f64)>) {
    let points: Vec<(f64, f64)> = (0..120)
        .map(|k| {
            let t = 6.5 * k as f64 / 119.0;
            (t, series(t))
        })
        .collect();
    let file = dir.join("known.csv");
    write_table(&file, &points);
    (file, points)
}

/// The coefficients as the report prints them: a0, then `a[i]  x  b[i]  y` rows.
fn coefficients(out: &str) -> (f64, Vec<f64>, Vec<f64>) {
    let (mut a, mut b) = (vec![], vec![]);
    for line in out.lines().filter(|l| l.starts_with("a[")) {
        let w: Vec<&str> = line.split_whitespace().collect();
        a.push(w[1].parse().unwrap());
        b.push(w[3].parse().unwrap());
    }
    (number_after(out, "a0     "), a, b)
}

#[test]
fn the_fit_recovers_the_chosen_coefficients_and_omega() {
    let dir = scratch("fit-known");
    let (file, _) = known_curve(&dir);
    let out = ok(&["fit", file.to_str().unwrap(), "--harmonics", "3"]);
    assert!(
        out.starts_with("fit of known: 120 points, 3 harmonics (7 coefficients), omega fitted in"),
        "{out}"
    );
    let omega = number_after(&out, "omega  ");
    assert!((omega - OMEGA).abs() < 1e-8, "{out}");
    let (a0, a, b) = coefficients(&out);
    assert!((a0 - A0).abs() < 1e-5, "{out}");
    for i in 0..3 {
        assert!(
            (a[i] - A[i]).abs() < 1e-5 && (b[i] - B[i]).abs() < 1e-5,
            "{out}"
        );
    }
    assert!(number_after(&out, "RMS residual ") < 1e-4, "{out}");
}

#[test]
fn fit_out_writes_the_data_and_the_series_at_its_times() {
    let dir = scratch("fit-out");
    let (file, points) = known_curve(&dir);
    let out_dir = dir.join("out");
    ok(&[
        "fit",
        file.to_str().unwrap(),
        "--harmonics",
        "3",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    let csv = std::fs::read_to_string(out_dir.join("fit.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("t_s,F_N,fit_N"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), points.len());
    for (row, &(t, f)) in rows.iter().zip(&points) {
        assert_eq!((row[0], row[1]), (t, f));
        assert!((row[2] - series(t)).abs() < 1e-4, "{row:?}");
    }
    let svg = std::fs::read_to_string(out_dir.join("fit.svg")).unwrap();
    assert!(
        svg.starts_with("<svg") && svg.contains("Fourier fit of known"),
        "a Fig. 5 plot"
    );
}

#[test]
fn the_printed_command_flies_the_fitted_series() {
    let dir = scratch("fit-fly");
    let (file, _) = known_curve(&dir);
    let out = ok(&[
        "fit",
        file.to_str().unwrap(),
        "--harmonics",
        "3",
        "--omega",
        "0.9",
    ]);
    assert!(out.contains("omega fixed"), "{out}");
    let command = out
        .lines()
        .find_map(|l| l.strip_prefix("fly it: apogee "))
        .unwrap();
    let j = dir.join("fly.json");
    let mut args: Vec<String> = command.split_whitespace().map(String::from).collect();
    args.extend(["--json".into(), j.to_str().unwrap().into()]);
    ok(&args);
    let j = json(&j);
    // The series' integral over [0, 6.5] s in closed form (it stays positive).
    let t = 6.5;
    let exact = A0 * t
        + (0..3)
            .map(|i| {
                let iw = (i + 1) as f64 * OMEGA;
                A[i] * (iw * t).sin() / iw + B[i] * (1.0 - (iw * t).cos()) / iw
            })
            .sum::<f64>();
    let impulse = num(&j, "impulse_ns");
    assert!((impulse - exact).abs() < 1e-3, "{impulse} vs {exact}");
    assert_eq!(j["t_burn_s"].as_f64(), Some(6.5));
}

#[test]
fn more_harmonics_than_the_fmu_holds_are_fitted_with_a_warning() {
    let dir = scratch("fit-many");
    let (file, _) = known_curve(&dir);
    let n = array_len(&packaged_xml(), "a");
    let h = (n + 1).to_string();
    let r = apogee(&[
        "fit",
        file.to_str().unwrap(),
        "--harmonics",
        &h,
        "--omega",
        "0.3",
    ]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    assert!(r.stdout.contains(&format!("{h} harmonics")), "{}", r.stdout);
    assert!(
        r.stderr.contains(&format!(
            "warning: the FMU's series holds {n} harmonics; this fit cannot be flown"
        )),
        "{}",
        r.stderr
    );
}

#[test]
fn fit_errors_exit_non_zero_with_a_message() {
    let dir = scratch("fit-errors");
    let file = dir.join("few.csv");
    write_table(&file, &[(0.0, 1.0), (1.0, 2.0), (2.0, 1.0)]);
    let r = apogee(&["fit", file.to_str().unwrap(), "--harmonics", "2"]);
    assert_eq!(r.status, 1);
    assert!(
        r.stderr
            .contains("2 harmonics with omega free need at least 6 points, the curve has 3"),
        "{}",
        r.stderr
    );
    let r = apogee(&["fit", "/nonexistent/curve.eng"]);
    assert_eq!(r.status, 1);
    assert!(
        r.stderr.contains("/nonexistent/curve.eng: No such file"),
        "{}",
        r.stderr
    );
}

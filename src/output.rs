//! The files the subcommands write: thrust_curves.csv and trajectories.csv (shared by
//! optimize and simulate), JSON, and the folder they go in; every error names its path.

use std::fmt::Write as _;
use std::path::Path;

use crate::plot::{Run, Series};

fn io_error(path: &Path, e: impl std::fmt::Display) -> String {
    format!("{}: {e}", path.display())
}

pub fn create_dir(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| io_error(dir, e))
}

pub fn write(path: &Path, text: &str) -> Result<(), String> {
    std::fs::write(path, text).map_err(|e| io_error(path, e))
}

/// Pretty JSON.
pub fn write_json(path: &Path, value: &serde_json::Value) -> Result<(), String> {
    write(
        path,
        &serde_json::to_string_pretty(value).expect("a JSON value serializes"),
    )
}

/// A CSV field, quoted if it holds a comma or a quote.
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// thrust_curves.csv: the points of every curve, labelled.
pub fn curves_csv(curves: &[Series]) -> String {
    let mut csv = String::from("stage,t_s,F_N\n");
    for c in curves {
        let label = csv_field(c.label);
        for (t, f) in &c.points {
            let _ = writeln!(csv, "{label},{t},{f}");
        }
    }
    csv
}

/// trajectories.csv: one block of samples per run.
pub fn trajectories_csv(runs: &[Run]) -> String {
    let mut csv = String::from("stage,t_s,h_m,r_m,V_mps,m_kg,F_N\n");
    for run in runs {
        let label = csv_field(run.label);
        for s in run.samples {
            let _ = writeln!(
                csv,
                "{label},{},{},{},{},{},{}",
                s.t, s.h, s.r, s.v, s.m, s.f
            );
        }
    }
    csv
}

/// A curve for plotting: with the drop to zero at its end drawn, if it ends above zero.
pub fn with_cutoff(curve: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut c = curve.to_vec();
    if let Some(&(t, f)) = c.last() {
        if f != 0.0 {
            c.push((t, 0.0));
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flight::Sample;

    /// A minimal CSV reader for the tests: fields of each line, quotes undone.
    fn fields(line: &str) -> Vec<String> {
        let (mut out, mut cur, mut quoted) = (vec![], String::new(), false);
        let mut chars = line.chars().peekable();
        while let Some(c) = chars.next() {
            match (c, quoted) {
                ('"', true) if chars.peek() == Some(&'"') => {
                    cur.push('"');
                    chars.next();
                }
                ('"', _) => quoted = !quoted,
                (',', false) => out.push(std::mem::take(&mut cur)),
                _ => cur.push(c),
            }
        }
        out.push(cur);
        out
    }

    #[test]
    fn labels_with_commas_and_quotes_survive_a_csv_reader() {
        let label = "motor \"X\", resampled";
        let curves = [Series {
            label,
            points: vec![(0.0, 1.5), (2.0, 0.0)],
        }];
        let csv = curves_csv(&curves);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], "stage,t_s,F_N");
        assert_eq!(fields(lines[1]), [label, "0", "1.5"]);
        assert_eq!(fields(lines[2]), [label, "2", "0"]);
        assert_eq!(csv_field("plain"), "plain");
    }

    #[test]
    fn trajectories_have_one_row_per_sample_and_run() {
        let s = |t: f64| Sample {
            t,
            h: 10.0 * t,
            r: 0.5,
            v: 3.0,
            m: 30.0,
            f: 100.0,
            ..Sample::default()
        };
        let (a, b) = ([s(0.0), s(1.0)], [s(0.5)]);
        let runs = [
            Run {
                label: "a",
                samples: &a,
            },
            Run {
                label: "b",
                samples: &b,
            },
        ];
        let csv = trajectories_csv(&runs);
        let rows: Vec<Vec<String>> = csv.lines().skip(1).map(fields).collect();
        assert_eq!(rows.len(), 3);
        assert_eq!(rows[1], ["a", "1", "10", "0.5", "3", "30", "100"]);
        assert_eq!(rows[2][0], "b");
    }

    #[test]
    fn a_curve_ending_above_zero_gets_its_cutoff() {
        assert_eq!(
            with_cutoff(&[(0.0, 5.0), (2.0, 4.0)]),
            [(0.0, 5.0), (2.0, 4.0), (2.0, 0.0)]
        );
        assert_eq!(with_cutoff(&[(0.0, 5.0), (2.0, 0.0)]).len(), 2);
        assert!(with_cutoff(&[]).is_empty());
    }

    #[test]
    fn write_errors_name_the_path() {
        let e = write(Path::new("/nonexistent-dir/x.csv"), "").unwrap_err();
        assert!(e.starts_with("/nonexistent-dir/x.csv: "), "{e}");
    }
}

//! A campaign's results: the CSV of every sample, the statistics and the JSON, the plots.

use std::path::Path;

use crate::stats::{summarize, Summary};

use super::landing::{zone, Zone};
use super::outcome::{Flown, Outcome, ERROR_COLUMN, RESULT_COLUMNS};
use super::samples::{Dispersed, Spread};

/// The campaign's CSV: `sample`, the parameters by name, then [`RESULT_COLUMNS`]; a failed
/// sample has empty results and the FMU's reason in `error`. Numbers are written in Rust's
/// shortest form that reads back to the same f64.
pub fn csv(names: &[String], flown: &[Flown]) -> String {
    let mut out = csv_header(names);
    for f in flown {
        csv_row(f, &mut out);
    }
    out
}

/// The CSV's header line, with its newline.
pub fn csv_header(names: &[String]) -> String {
    let mut out = String::from("sample");
    for n in names.iter().map(String::as_str).chain(RESULT_COLUMNS) {
        out.push(',');
        out.push_str(n);
    }
    out.push('\n');
    out
}

/// The start of a sample's row: its number and its values, each followed by a comma (what
/// resuming a campaign checks against the draws).
pub fn csv_sample(sample: u64, values: &[f64], out: &mut String) {
    out.push_str(&sample.to_string());
    for v in values {
        out.push(',');
        out.push_str(&v.to_string());
    }
    out.push(',');
}

/// A failure's reason as the CSV and the JSON hold it: on one line.
fn reason(e: &str) -> String {
    e.replace('\n', " ")
}

/// One sample's row, with its newline, appended to `out`.
pub fn csv_row(f: &Flown, out: &mut String) {
    csv_sample(f.sample, &f.values, out);
    match &f.result {
        Ok(o) => {
            let x = o.numbers();
            for (k, v) in x.iter().enumerate() {
                if k == ERROR_COLUMN {
                    out.push(','); // no error
                }
                if k > 0 {
                    out.push(',');
                }
                out.push_str(&v.to_string());
            }
        }
        Err(e) => {
            out.push_str(&",".repeat(ERROR_COLUMN));
            out.push_str(&crate::output::csv_field(&reason(e)));
            out.push_str(&",".repeat(RESULT_COLUMNS.len() - 1 - ERROR_COLUMN));
        }
    }
    out.push('\n');
}

/// What the statistics, the JSON and the plots need of a campaign, gathered row by row as
/// the rows are written: the counts, the first failures, and seven f64 columns of the
/// samples that flew: `h_max`, `r_impact`, `v_impact`, the landing point and the apogee's.
///
/// The percentiles, the radii and the shares inside the ellipses need every value, and
/// these columns are all they need: 56 bytes a sample (112 MB for two million, reserved
/// once: [`Tally::for_samples`]), against the 250 bytes of a row. Keeping them rather than
/// reading them back from the CSV at the end costs no second pass over a file of hundreds
/// of MB, and the values are the very f64 written (Rust's shortest form reads back to the
/// same f64, which is also why a resumed campaign, whose first rows are read from its CSV,
/// has the same statistics as one flown at once).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Tally {
    pub samples: usize,
    pub failed: usize,
    pub h_max: Vec<f64>,
    pub r_impact: Vec<f64>,
    pub v_impact: Vec<f64>,
    /// Landing points (east, north), m.
    pub landing: Vec<(f64, f64)>,
    /// The apogees' points (east, north), m.
    pub apogee: Vec<(f64, f64)>,
    /// The first [`FAILURES_KEPT`] failures: sample and reason.
    pub failures: Vec<(u64, String)>,
}

/// How many failures the JSON lists.
pub const FAILURES_KEPT: usize = 20;

impl Tally {
    /// An empty tally with room for `n` flights: the columns never grow by doubling (which
    /// would hold up to twice their size, and both copies while one grows).
    pub fn for_samples(n: usize) -> Self {
        Self {
            h_max: Vec::with_capacity(n),
            r_impact: Vec::with_capacity(n),
            v_impact: Vec::with_capacity(n),
            landing: Vec::with_capacity(n),
            apogee: Vec::with_capacity(n),
            ..Self::default()
        }
    }

    pub fn add(&mut self, f: &Flown) {
        match &f.result {
            Ok(o) => self.add_flight(o),
            Err(e) => self.add_failure(f.sample, &reason(e)),
        }
    }

    pub fn add_flight(&mut self, o: &Outcome) {
        self.samples += 1;
        self.h_max.push(o.h_max);
        self.r_impact.push(o.r_impact);
        self.v_impact.push(o.v_impact);
        self.landing.push((o.east, o.north));
        self.apogee.push((o.apogee_east, o.apogee_north));
    }

    pub fn add_failure(&mut self, sample: u64, reason: &str) {
        self.samples += 1;
        self.failed += 1;
        if self.failures.len() < FAILURES_KEPT {
            self.failures.push((sample, reason.to_string()));
        }
    }
}

/// The campaign's statistics.
pub struct Report {
    pub samples: usize,
    pub failed: usize,
    pub h_max: Option<Summary>,
    pub r_impact: Option<Summary>,
    pub v_impact: Option<Summary>,
    /// Where the samples land, and where their apogees are.
    pub landing: Option<Zone>,
    pub apogee_point: Option<Zone>,
}

pub fn report(tally: &Tally) -> Report {
    Report {
        samples: tally.samples,
        failed: tally.failed,
        h_max: summarize(tally.h_max.iter().copied()),
        r_impact: summarize(tally.r_impact.iter().copied()),
        v_impact: summarize(tally.v_impact.iter().copied()),
        landing: zone(&tally.landing),
        apogee_point: zone(&tally.apogee),
    }
}

/// What one run of a campaign did: its wall time, the samples it flew, and those it took
/// from the CSV of an interrupted run (`--resume`).
#[derive(Clone, Copy, Debug)]
pub struct Run {
    pub wall_s: f64,
    pub flown: usize,
    pub resumed: usize,
}

impl Run {
    pub fn flights_per_s(&self) -> f64 {
        if self.wall_s > 0.0 {
            self.flown as f64 / self.wall_s
        } else {
            0.0
        }
    }
}

/// The JSON of a campaign: `samples`, `seed`, `wall_s`, `flights_per_s`, `failed`, the
/// statistics of `h_max`, `r_impact` and `v_impact`, the `landing` zone and the
/// `apogee_point` zone, the nominal flight, the first failures' reasons, and `resumed`, the
/// samples read back from an interrupted run's CSV (`wall_s` and `flights_per_s` are this
/// run's).
pub fn json(
    r: &Report,
    seed: Option<u64>,
    run: &Run,
    nominal: &Outcome,
    dispersed: &[Dispersed],
    tally: &Tally,
) -> serde_json::Value {
    let summary = |s: &Option<Summary>| s.map_or(serde_json::Value::Null, |s| s.json());
    let zone = |z: &Option<Zone>| z.as_ref().map_or(serde_json::Value::Null, Zone::json);
    let failures: Vec<serde_json::Value> = tally
        .failures
        .iter()
        .map(|(k, e)| serde_json::json!({"sample": k, "error": e}))
        .collect();
    let parameters: Vec<serde_json::Value> = dispersed
        .iter()
        .map(|d| match d.spread {
            Spread::Normal(sigma) => serde_json::json!({"name": d.name, "sigma": sigma}),
            Spread::Uniform(lo, hi) => serde_json::json!({"name": d.name, "uniform": [lo, hi]}),
        })
        .collect();
    serde_json::json!({
        "samples": r.samples,
        "seed": seed,
        "wall_s": run.wall_s,
        "flights_per_s": run.flights_per_s(),
        "resumed": run.resumed,
        "failed": r.failed,
        "h_max": summary(&r.h_max),
        "r_impact": summary(&r.r_impact),
        "v_impact": summary(&r.v_impact),
        "landing": zone(&r.landing),
        "apogee_point": zone(&r.apogee_point),
        "nominal": {
            "h_max": nominal.h_max, "r_impact": nominal.r_impact, "t_impact": nominal.t_impact,
            "g_load_max": nominal.g_load_max, "q_max": nominal.q_max,
            "east": nominal.east, "north": nominal.north, "v_impact": nominal.v_impact,
            "apogee_east": nominal.apogee_east, "apogee_north": nominal.apogee_north,
        },
        "parameters": parameters,
        "failures": failures,
    })
}

/// Points of an ellipse's ring in the plots and maps.
pub const RING_POINTS: usize = 144;

/// The apogee histogram and the landing zone (`impact_points.svg`: the landing points, the
/// 1, 2, 3 sigma ellipses, the pad, the nominal flight's landing point), as SVG in `dir`.
pub fn plots(dir: &Path, tally: &Tally, r: &Report, nominal: &Outcome) -> Result<(), String> {
    let flew = tally.h_max.len();
    crate::plot::histogram(
        &dir.join("apogee_histogram.svg"),
        &format!("apogee, {flew} flights"),
        "apogee h_max, m",
        &tally.h_max,
        nominal.h_max,
    )?;
    let (rings, mean) = match &r.landing {
        Some(z) => (
            z.ellipses
                .iter()
                .map(|e| {
                    let name = format!(
                        "{} sigma ellipse ({:.1} % inside)",
                        e.sigma,
                        100.0 * e.inside
                    );
                    (name, e.ring(z.mean_east, z.mean_north, RING_POINTS))
                })
                .collect(),
            Some((z.mean_east, z.mean_north)),
        ),
        None => (Vec::new(), None),
    };
    crate::plot::landing_map(
        &dir.join("impact_points.svg"),
        &format!("landing points, {flew} flights"),
        &tally.landing,
        &rings,
        mean,
        (nominal.east, nominal.north),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_csv_lists_failures_with_their_reason() {
        let flown = [
            Flown {
                sample: 1,
                values: vec![0.25],
                result: Ok(Outcome {
                    h_max: 1.0,
                    t_apogee: 2.0,
                    r_impact: 3.0,
                    t_impact: 4.0,
                    g_load_max: 5.0,
                    q_max: 6.0,
                    east: -7.5,
                    north: 8.0,
                    v_impact: 9.0,
                    apogee_east: -1.0,
                    apogee_north: 2.5,
                }),
            },
            Flown {
                sample: 2,
                values: vec![0.1],
                result: Err("m_fuel = 40 kg must be less than m0, really".into()),
            },
        ];
        let text = csv(&["CD".to_string()], &flown);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(
            lines[0],
            "sample,CD,h_max,t_apogee,r_impact,t_impact,g_load_max,q_max,error,east,north,\
             v_impact,apogee_east,apogee_north"
        );
        assert_eq!(lines[1], "1,0.25,1,2,3,4,5,6,,-7.5,8,9,-1,2.5");
        assert_eq!(
            lines[2],
            "2,0.1,,,,,,,\"m_fuel = 40 kg must be less than m0, really\",,,,,"
        );
        let mut tally = Tally::default();
        flown.iter().for_each(|f| tally.add(f));
        let r = report(&tally);
        assert_eq!((r.samples, r.failed), (2, 1));
        assert_eq!(tally.failures[0].0, 2);
    }

    #[test]
    fn the_landing_map_has_its_layers() {
        // A cloud along bearing 60 (north-east), 2 km east and 1 km north of the pad.
        let mut tally = Tally::default();
        for k in 0..2000 {
            let t = k as f64 * 0.7;
            let (x, y) = (300.0 * t.sin(), 80.0 * (1.3 * t).cos());
            let b = 60f64.to_radians();
            tally.add_flight(&Outcome {
                east: 2000.0 + x * b.sin() + y * b.cos(),
                north: 1000.0 + x * b.cos() - y * b.sin(),
                ..Outcome::from_numbers([1.0; 11])
            });
        }
        let r = report(&tally);
        let bearing = r.landing.as_ref().unwrap().ellipses[0].bearing_deg;
        assert!((bearing - 60.0).abs() < 1.0, "{bearing}");
        let dir = std::env::temp_dir().join(format!("apogee-map-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let nominal = Outcome {
            east: 1900.0,
            north: 1100.0,
            ..Outcome::from_numbers([1.0; 11])
        };
        plots(&dir, &tally, &r, &nominal).unwrap();
        let svg = std::fs::read_to_string(dir.join("impact_points.svg")).unwrap();
        for label in [
            "landing points",
            "1 sigma ellipse",
            "3 sigma ellipse",
            "pad",
            "mean landing point",
            "nominal landing",
        ] {
            assert!(svg.contains(label), "{label}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}

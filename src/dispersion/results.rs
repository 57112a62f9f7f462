//! A campaign's results: the CSV of every sample, the statistics and the JSON, the plots.

use std::path::Path;

use crate::stats::{summarize, Summary};

use super::flights::{Flown, Outcome};
use super::samples::{Dispersed, Spread};

/// The columns a campaign's CSV holds besides `sample` and the parameters: re-flying a
/// campaign's own CSV ignores them.
pub const RESULT_COLUMNS: [&str; 7] = [
    "h_max",
    "t_apogee",
    "r_impact",
    "t_impact",
    "g_load_max",
    "q_max",
    "error",
];

/// The campaign's CSV: `sample`, the parameters by name, then [`RESULT_COLUMNS`]; a failed
/// sample has empty results and the FMU's reason in `error`. Numbers are written in Rust's
/// shortest form that reads back to the same f64.
pub fn csv(names: &[String], flown: &[Flown]) -> String {
    let mut out = String::from("sample");
    for n in names.iter().map(String::as_str).chain(RESULT_COLUMNS) {
        out.push(',');
        out.push_str(n);
    }
    out.push('\n');
    for f in flown {
        out.push_str(&f.sample.to_string());
        for v in &f.values {
            out.push(',');
            out.push_str(&v.to_string());
        }
        match &f.result {
            Ok(o) => {
                for v in [
                    o.h_max,
                    o.t_apogee,
                    o.r_impact,
                    o.t_impact,
                    o.g_load_max,
                    o.q_max,
                ] {
                    out.push(',');
                    out.push_str(&v.to_string());
                }
                out.push(',');
            }
            Err(e) => {
                out.push_str(",,,,,,,");
                out.push_str(&crate::output::csv_field(&e.replace('\n', " ")));
            }
        }
        out.push('\n');
    }
    out
}

/// The campaign's statistics.
pub struct Report {
    pub samples: usize,
    pub failed: usize,
    pub h_max: Option<Summary>,
    pub r_impact: Option<Summary>,
}

pub fn report(flown: &[Flown]) -> Report {
    let ok: Vec<&Outcome> = flown
        .iter()
        .filter_map(|f| f.result.as_ref().ok())
        .collect();
    Report {
        samples: flown.len(),
        failed: flown.len() - ok.len(),
        h_max: summarize(ok.iter().map(|o| o.h_max)),
        r_impact: summarize(ok.iter().map(|o| o.r_impact)),
    }
}

/// The JSON of a campaign: `samples`, `seed`, `wall_s`, `flights_per_s`, `failed`, the
/// statistics of `h_max` and `r_impact`, the nominal flight, and the first failures'
/// reasons.
pub fn json(
    r: &Report,
    seed: Option<u64>,
    wall_s: f64,
    nominal: &Outcome,
    dispersed: &[Dispersed],
    flown: &[Flown],
) -> serde_json::Value {
    let summary = |s: &Option<Summary>| s.map_or(serde_json::Value::Null, |s| s.json());
    let failures: Vec<serde_json::Value> = flown
        .iter()
        .filter_map(|f| f.result.as_ref().err().map(|e| (f.sample, e)))
        .take(20)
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
        "wall_s": wall_s,
        "flights_per_s": r.samples as f64 / wall_s,
        "failed": r.failed,
        "h_max": summary(&r.h_max),
        "r_impact": summary(&r.r_impact),
        "nominal": {
            "h_max": nominal.h_max, "r_impact": nominal.r_impact, "t_impact": nominal.t_impact,
            "g_load_max": nominal.g_load_max, "q_max": nominal.q_max,
        },
        "parameters": parameters,
        "failures": failures,
    })
}

/// The apogee histogram and the impact points (downrange against apogee), the nominal
/// flight marked, as SVG in `dir`.
pub fn plots(dir: &Path, flown: &[Flown], nominal: &Outcome) -> Result<(), String> {
    let ok: Vec<&Outcome> = flown
        .iter()
        .filter_map(|f| f.result.as_ref().ok())
        .collect();
    let apogees: Vec<f64> = ok.iter().map(|o| o.h_max).collect();
    crate::plot::histogram(
        &dir.join("apogee_histogram.svg"),
        &format!("apogee, {} flights", ok.len()),
        "apogee h_max, m",
        &apogees,
        nominal.h_max,
    )?;
    let points: Vec<(f64, f64)> = ok.iter().map(|o| (o.r_impact, o.h_max)).collect();
    crate::plot::scatter(
        &dir.join("impact_points.svg"),
        &format!("impact points, {} flights", ok.len()),
        ("downrange at impact r_impact, m", "apogee h_max, m"),
        &points,
        (nominal.r_impact, nominal.h_max),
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
            "sample,CD,h_max,t_apogee,r_impact,t_impact,g_load_max,q_max,error"
        );
        assert_eq!(lines[1], "1,0.25,1,2,3,4,5,6,");
        assert_eq!(
            lines[2],
            "2,0.1,,,,,,,\"m_fuel = 40 kg must be less than m0, really\""
        );
        let r = report(&flown);
        assert_eq!((r.samples, r.failed), (2, 1));
    }
}

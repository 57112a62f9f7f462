//! The optimizer's outputs: the table on standard output, JSON, and with `--out` the CSV and
//! plots of the stages' thrust curves and trajectories (the paper's Fig. 7 and 8).

use std::fmt::Write as _;
use std::path::Path;

use crate::flight;
use crate::fmu::Fmu;
use crate::formulation::{Formulation, Fourier};
use crate::optimize::{Gradients, Report};
use crate::output::{self, create_dir, curves_csv, trajectories_csv, with_cutoff};
use crate::plot::{self, Run, Series};

/// The stage table.
pub fn table(r: &Report) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "formulation {} | neutral apogee {:.3} m | {} FMU flights | {:.2} s",
        r.formulation, r.neutral_apogee_m, r.total_flights, r.wall_s
    );
    let limits = match &r.limit_gradients {
        None => String::new(),
        Some(Gradients::Fmu) => "; path limits: the FMU's sensitivities".into(),
        Some(Gradients::CentralDifferences(why)) => {
            format!("; path limits: central differences ({why})")
        }
    };
    let _ = match &r.gradients {
        Gradients::Fmu => writeln!(
            s,
            "gradients: the FMU's sensitivities ({} of the flights){limits}",
            r.gradient_flights
        ),
        Gradients::CentralDifferences(why) => {
            writeln!(s, "gradients: central differences ({why}){limits}")
        }
    };
    let _ = writeln!(
        s,
        "{:<26} {:>12} {:>8} {:>10} {:>10} {:>10} {:>9} {:>9} {:>8} {:>8}",
        "stage",
        "apogee_m",
        "gain_%",
        "fuel_kg",
        "peak_N",
        "min_N",
        "burnout_s",
        "apogee_s",
        "flights",
        "wall_s"
    );
    if r.limits.any() {
        let best = r.best();
        let shown = |x: Option<f64>| x.map_or("not reported".into(), |x| format!("{x:.1}"));
        let _ = writeln!(
            s,
            "path limits: g-load {} (max {}), q {} Pa (max {}): {}",
            shown(best.flight.g_load_max),
            shown(r.limits.max_g_load),
            shown(best.flight.q_max_pa),
            shown(r.limits.max_q_pa),
            if r.limits.met(&best.flight) {
                "met by the best stage"
            } else {
                "NOT met by the best stage"
            }
        );
    }
    for st in &r.stages {
        let _ = writeln!(
            s,
            "{:<26} {:>12.3} {:>+8.3} {:>10.6} {:>10.1} {:>10.4} {:>9.3} {:>9.3} {:>8} {:>8.3}",
            st.name,
            st.flight.apogee_m,
            r.gain_pct(st),
            st.flight.fuel_used_kg,
            st.peak_thrust_n,
            st.min_thrust_n,
            st.burnout_s,
            st.flight.t_apogee_s,
            st.flights,
            st.wall_s
        );
    }
    s
}

/// Every `stride`-th point of the best curve, and the last: fine enough to re-fly as a table.
fn sampled(curve: &[(f64, f64)], stride: usize) -> Vec<[f64; 2]> {
    let mut v: Vec<[f64; 2]> = curve.iter().step_by(stride).map(|&(t, f)| [t, f]).collect();
    if let Some(&(t, f)) = curve.last() {
        if v.last().map(|p| p[0]) != Some(t) {
            v.push([t, f]);
        }
    }
    v
}

pub fn json(r: &Report) -> serde_json::Value {
    let best = r.best();
    let stages: Vec<serde_json::Value> = r
        .stages
        .iter()
        .map(|st| {
            serde_json::json!({
                "name": st.name,
                "apogee_m": st.flight.apogee_m,
                "improvement_pct": r.gain_pct(st),
                "fuel_kg": st.flight.fuel_used_kg,
                "peak_thrust_n": st.peak_thrust_n,
                "min_thrust_n": st.min_thrust_n,
                "burnout_s": st.burnout_s,
                "t_apogee_s": st.flight.t_apogee_s,
                "flights": st.flights,
                "gradient_flights": st.gradient_flights,
                "wall_s": st.wall_s,
                "flight_s": st.flight_s,
                "qp_s": st.qp_s,
                "z": st.z,
            })
        })
        .collect();
    serde_json::json!({
        "formulation": r.formulation,
        "apogee_m": best.flight.apogee_m,
        "neutral_apogee_m": r.neutral_apogee_m,
        "improvement_pct": r.gain_pct(best),
        "fuel_kg": best.flight.fuel_used_kg,
        "m_fuel_kg": r.vehicle.m_fuel,
        "peak_thrust_n": best.peak_thrust_n,
        "min_thrust_n": best.min_thrust_n,
        "burnout_s": best.burnout_s,
        "t_apogee_s": best.flight.t_apogee_s,
        "flights": r.total_flights,
        "gradient_flights": r.gradient_flights,
        "gradients": {
            "method": r.gradients.method(),
            "reason": r.gradients.reason(),
            "limits": r.limit_gradients.as_ref().map(|g| serde_json::json!({
                "method": g.method(),
                "reason": g.reason(),
            })),
        },
        "wall_s": r.wall_s,
        "flight_s": r.flight_s,
        "qp_s": r.qp_s,
        "stages": stages,
        "g_load_max": best.flight.g_load_max,
        "q_max_pa": best.flight.q_max_pa,
        "limits": {
            "max_g_load": r.limits.max_g_load,
            "max_q_pa": r.limits.max_q_pa,
            "met": r.limits.met(&best.flight),
        },
        "thrust_curve": best.breakpoints.iter().map(|&(t, f)| [t, f]).collect::<Vec<_>>(),
    })
}

/// thrust_curves.csv: t and F of every stage on the common fine grid of each.
fn stage_curves_csv(r: &Report) -> String {
    let curves: Vec<Series> = r
        .stages
        .iter()
        .map(|st| Series {
            label: &st.name,
            points: sampled(&st.curve, 10)
                .into_iter()
                .map(|[t, f]| (t, f))
                .collect(),
        })
        .collect();
    curves_csv(&curves)
}

/// Sampling interval of the trajectories written, s.
const TRAJECTORY_DT: f64 = 0.05;

/// thrust_curves.{csv,svg} and trajectories.{csv,svg} of every stage in `dir`.
pub fn write_outputs(
    fmu: &Fmu,
    form: &dyn Formulation,
    r: &Report,
    dir: &Path,
) -> Result<(), String> {
    create_dir(dir)?;
    output::write(&dir.join("thrust_curves.csv"), &stage_curves_csv(r))?;
    // The first stage (optimize::run's neutral curve) is a one-term Fourier series; the
    // others are in the formulation's variables.
    let neutral = Fourier::new(r.vehicle, 1, false, None);
    let mut runs = Vec::new();
    for (k, st) in r.stages.iter().enumerate() {
        let (f, z): (&dyn Formulation, _) = if k == 0 {
            (&neutral, neutral.neutral())
        } else {
            (form, st.z.clone())
        };
        let samples = flight::trajectory(
            fmu,
            &r.setup(f.setup()),
            &f.parameter_names(),
            &f.parameters(&z),
            TRAJECTORY_DT,
        );
        runs.push(samples.map_err(|e| e.to_string())?);
    }
    let labeled: Vec<Run> = r
        .stages
        .iter()
        .zip(&runs)
        .map(|(st, s)| Run {
            label: &st.name,
            samples: s,
        })
        .collect();
    output::write(&dir.join("trajectories.csv"), &trajectories_csv(&labeled))?;
    let curves: Vec<Series> = r
        .stages
        .iter()
        .map(|st| Series {
            label: &st.name,
            points: with_cutoff(&st.curve),
        })
        .collect();
    let what = format!("{} formulation", r.formulation);
    plot::thrust_curves(
        &dir.join("thrust_curves.svg"),
        &format!("thrust curves, {what}"),
        &curves,
    )?;
    plot::trajectories(
        &dir.join("trajectories.svg"),
        &format!("trajectories, {what}"),
        &labeled,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flight::FlightSummary;
    use crate::formulation::Vehicle;
    use crate::optimize::Stage;

    fn stage(name: &str, apogee_m: f64, points: usize) -> Stage {
        Stage {
            name: name.into(),
            z: vec![1.0],
            flight: FlightSummary {
                apogee_m,
                ..FlightSummary::default()
            },
            peak_thrust_n: 0.0,
            min_thrust_n: 0.0,
            burnout_s: 0.0,
            flights: 0,
            gradient_flights: 0,
            wall_s: 0.0,
            flight_s: 0.0,
            qp_s: 0.0,
            curve: (0..points).map(|k| (k as f64, 100.0 * k as f64)).collect(),
            breakpoints: vec![(0.0, 5.0), (1.0, 5.0), (1.0, 2.0), (2.0, 0.0)],
        }
    }

    fn report() -> Report {
        Report {
            formulation: "fourier",
            vehicle: Vehicle::PAPER,
            neutral_apogee_m: 10_000.0,
            stages: vec![
                stage("neutral", 10_000.0, 25),
                stage("stage 1", 10_250.0, 21),
            ],
            total_flights: 7,
            gradient_flights: 5,
            gradients: Gradients::Fmu,
            limit_gradients: None,
            wall_s: 1.0,
            flight_s: 0.5,
            qp_s: 0.25,
            limits: Default::default(),
            before: vec![],
            after: vec![],
        }
    }

    #[test]
    fn curves_are_thinned_but_keep_their_last_point() {
        let csv = stage_curves_csv(&report());
        let rows: Vec<&str> = csv.lines().skip(1).collect();
        // Every 10th of 25 points and the last; every 10th of 21 ends on the last already.
        let neutral: Vec<&str> = rows
            .iter()
            .filter(|r| r.starts_with("neutral,"))
            .copied()
            .collect();
        assert_eq!(
            neutral,
            [
                "neutral,0,0",
                "neutral,10,1000",
                "neutral,20,2000",
                "neutral,24,2400"
            ]
        );
        assert_eq!(rows.iter().filter(|r| r.starts_with("stage 1,")).count(), 3);
    }

    #[test]
    fn json_reports_the_best_stage_against_the_neutral_one() {
        let j = json(&report());
        assert_eq!(j["apogee_m"], 10_250.0);
        assert!((j["improvement_pct"].as_f64().unwrap() - 2.5).abs() < 1e-12);
        assert_eq!(j["stages"].as_array().unwrap().len(), 2);
        // The best stage's breakpoints, exactly: its step is two points at one time.
        assert_eq!(
            j["thrust_curve"],
            serde_json::json!([[0.0, 5.0], [1.0, 5.0], [1.0, 2.0], [2.0, 0.0]])
        );
        assert_eq!(j["flights"], 7);
        assert_eq!(j["gradient_flights"], 5);
        assert_eq!(j["gradients"]["method"], "fmu sensitivities");
        assert_eq!(j["gradients"]["reason"], serde_json::Value::Null);
        let shown = table(&report());
        assert!(shown.contains("| 7 FMU flights |"), "{shown}");
        assert!(
            shown.contains("sensitivities (5 of the flights)"),
            "{shown}"
        );
        // Central differences say why.
        let why = "no outputs".to_string();
        let r = Report {
            gradients: Gradients::CentralDifferences(why.clone()),
            gradient_flights: 0,
            ..report()
        };
        assert_eq!(json(&r)["gradients"]["reason"], why.as_str());
        assert!(table(&r).contains("central differences (no outputs)"));
    }
}

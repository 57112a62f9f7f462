//! The optimizer's outputs: the table on standard output, JSON, CSV.

use std::fmt::Write as _;
use std::path::Path;

use crate::optimize::Report;

/// The stage table.
pub fn table(r: &Report) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "formulation {} | neutral apogee {:.3} m | {} FMU flights | {:.2} s",
        r.formulation, r.neutral_apogee_m, r.total_flights, r.wall_s
    );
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
                "wall_s": st.wall_s,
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
        "wall_s": r.wall_s,
        "stages": stages,
        "thrust_curve": sampled(&best.curve, 20),
    })
}

/// thrust_curves.csv: t and F of every stage on the common fine grid of each.
pub fn write_curves_csv(r: &Report, dir: &Path) -> std::io::Result<()> {
    let mut s = String::from("stage,t_s,F_N\n");
    for st in &r.stages {
        for [t, f] in sampled(&st.curve, 10) {
            let _ = writeln!(s, "{},{t},{f}", st.name);
        }
    }
    std::fs::write(dir.join("thrust_curves.csv"), s)
}

//! The checks and messages around a flight that both interfaces give in the same words: the
//! experiment's times and tolerance, a communication step, the flight events for the
//! logEvents category, and why the integrator failed.

use rocket3dof_model::hybrid::Milestone;
use rocket3dof_model::text::num;
use rocket3dof_model::vars::{self, Value};
use rocket3dof_model::{FlightError, Outcome, Params};

use crate::fmi2::sim::{Machine, Sim};

/// Check an experiment (`f`: the function, for the message).
pub fn check_experiment(
    f: &str,
    tolerance: Option<f64>,
    start_time: f64,
    stop_time: Option<f64>,
) -> Result<(), String> {
    if let Some(tol) = tolerance {
        let rule = vars::by_name("rel_tol").expect("rel_tol is in the table");
        vars::check(rule, Value::Real(tol)).map_err(|e| format!("{f}: tolerance refused: {e}"))?;
    }
    if !start_time.is_finite() {
        return Err(format!("{f}: startTime = {start_time} must be finite"));
    }
    if let Some(stop) = stop_time {
        if stop.is_nan() || stop < start_time {
            return Err(format!(
                "{f}: stopTime = {stop} must not be before startTime = {start_time}"
            ));
        }
    }
    Ok(())
}

/// Set up an experiment already checked by [`check_experiment`].
pub fn set_experiment<S: Machine>(
    sim: &mut Sim<S>,
    tolerance: Option<f64>,
    start_time: f64,
    stop_time: Option<f64>,
) {
    sim.tolerance = tolerance.unwrap_or(0.0);
    sim.start_time = start_time;
    sim.stop_time = stop_time.unwrap_or(f64::INFINITY);
    sim.time = start_time;
}

/// Check a communication step from `t` of size `h` (`f`: the function; `zero_ok`: whether
/// a step of 0 is allowed, as in FMI 2.0, not in FMI 3.0); the end of the step.
pub fn check_step<S: Machine>(
    sim: &Sim<S>,
    f: &str,
    t: f64,
    h: f64,
    zero_ok: bool,
) -> Result<f64, String> {
    let now = sim.time;
    if !t.is_finite() || (t - now).abs() > 1e-9 * now.abs().max(1.0) {
        return Err(format!(
            "{f}: currentCommunicationPoint = {t} s is not the FMU's time {now} s"
        ));
    }
    if !h.is_finite() || h < 0.0 || (h == 0.0 && !zero_ok) {
        let rule = if zero_ok { ">= 0" } else { "> 0" };
        return Err(format!(
            "{f}: communicationStepSize = {h} s must be finite and {rule}"
        ));
    }
    let t_end = now + h;
    let stop = sim.stop_time;
    if t_end > stop + 1e-9 * stop.abs().max(1.0) {
        return Err(format!(
            "{f}: the step ends at {t_end} s, after stopTime = {stop} s"
        ));
    }
    sim.params
        .check_consistency()
        .map_err(|e| format!("{f}: {e}"))?;
    Ok(t_end)
}

/// The integrator tolerance of a step: the experiment's, else `rel_tol`.
pub fn tolerance<S: Machine>(sim: &Sim<S>) -> f64 {
    if sim.tolerance > 0.0 {
        sim.tolerance
    } else {
        sim.params.rel_tol
    }
}

/// Fly the instance's flight to the host time `t_end`, each flight event to `log` (when the
/// host asked for logEvents) once, in time order, at the host's times.
pub fn advance<S: Machine>(
    sim: &mut Sim<S>,
    rtol: f64,
    t_end: f64,
    log: Option<&mut dyn FnMut(&str)>,
) -> Result<Outcome, FlightError> {
    let (p, t0) = (sim.params, sim.start_time);
    match log {
        Some(log) => sim
            .flight
            .advance_logged(&p, rtol, t_end - t0, &mut |m: Milestone| {
                log(&m.after(t0).to_string())
            }),
        None => sim.flight.advance(&p, rtol, t_end - t0),
    }
}

/// What to say after the integrator error `e`: values at the far ends of their ranges (g0
/// or Isp near 1e-300, m0 near 1e-300 kg) overflow the mass flow F / (g0 Isp) or the
/// acceleration F / m, so name those quantities, since the integrator cannot.
pub fn overflow_hint(e: &FlightError, p: &Params) -> String {
    match e {
        FlightError::TooManySteps { .. } => String::new(),
        _ => format!(
            "; the equations overflow double precision for these parameters (exhaust \
             velocity g0 * Isp = {} m/s, m0 = {} kg, m_fuel = {} kg)",
            num(p.exhaust_velocity()),
            num(p.m0),
            num(p.m_fuel)
        ),
    }
}

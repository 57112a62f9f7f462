//! The bad-value battery: every parameter and input of modelDescription.xml (iterated from
//! the XML the host sees) is set to NaN, infinities, zero, negative, huge, tiny, its bounds
//! and just beyond them, in Instantiated and (for tunable ones) between steps. Each value
//! is either refused with fmi2Error and a message naming the variable and the rule (and
//! changes nothing), or accepted; an accepted value is flown to ground impact or 1,000 s,
//! and then every output must be finite. Integrator failures (fmi2Error from doStep, the
//! Error state) are allowed only with a logged reason and are listed.
//!
//! Then the inconsistent combinations: m_fuel >= m0, t_burn <= 0, repeated and decreasing
//! table times, table_n 1 and 65, a Fourier series that would burn more propellant than
//! there is (flame-out), a negative series (no thrust), m_fuel lowered below what has
//! already burned.
//!
//! `cargo test --release --test bad_values -- --nocapture` prints the outcome of every value.

mod common;

use std::collections::BTreeMap;

use common::*;

const T_END: f64 = 1000.0;
const STEP: f64 = 1.0;

/// How one value ended (printed with --nocapture).
#[derive(Debug)]
#[allow(dead_code)]
enum Outcome {
    Refused(String),
    RefusedAtExit(String),
    /// Flown to impact (fmi2Discard) or to T_END; all outputs finite.
    Flew(Status, f64),
    /// doStep failed (integration), with the logged reason.
    FlightFailed(f64, String),
}

fn values_for(v: &ModelVariable) -> Vec<f64> {
    match v.ty {
        Ty::Real => {
            let (min, max) = (v.min.unwrap_or(-1e300), v.max.unwrap_or(1e300));
            let beyond = |x: f64, dir: f64| x + dir * x.abs().max(1.0) * 1e-9;
            let mut xs = vec![
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                0.0,
                -0.0,
                -1.0,
                -1e300,
                1e300,
                5e-324,
                1e-300,
                f64::MAX,
                min,
                max,
                beyond(min, -1.0),
                beyond(max, 1.0),
            ];
            if let Some(s) = v.start {
                xs.extend([s * 2.0, s * 0.5, -s]);
            }
            xs
        }
        Ty::Integer => {
            let (min, max) = (v.min.unwrap() as i64, v.max.unwrap() as i64);
            [
                0,
                -1,
                i32::MIN as i64,
                i32::MAX as i64,
                min - 1,
                min,
                max,
                max + 1,
                65,
                3,
            ]
            .iter()
            .filter(|x| **x >= i32::MIN as i64 && **x <= i32::MAX as i64)
            .map(|x| *x as f64)
            .collect()
        }
        Ty::Boolean => vec![0.0, 1.0],
    }
}

/// Whether the XML's declared range admits the value (an FMU may be stricter at a bound:
/// m0 > 0 where the XML says min="0"; then the refusal must say so).
fn declared_ok(v: &ModelVariable, x: f64) -> Option<bool> {
    if !x.is_finite() {
        return Some(false);
    }
    let (min, max) = (
        v.min.unwrap_or(f64::NEG_INFINITY),
        v.max.unwrap_or(f64::INFINITY),
    );
    if x == min && x != 0.0 || x == 0.0 && min == 0.0 {
        return None; // a bound: an exclusive rule may refuse it
    }
    Some(x >= min && x <= max)
}

fn set_value(fmu: &Fmu, v: &ModelVariable, x: f64) -> Status {
    match v.ty {
        Ty::Real => fmu.set_real(v.vr, x),
        Ty::Integer => fmu.set_integer(v.vr, x as i32),
        Ty::Boolean => fmu.set_boolean(v.vr, x != 0.0),
    }
}

fn get_value(fmu: &Fmu, v: &ModelVariable) -> f64 {
    match v.ty {
        Ty::Real => fmu.get_real(v.vr).1,
        Ty::Integer => fmu.get_integer(v.vr).1 as f64,
        Ty::Boolean => fmu.get_boolean(v.vr).1 as f64,
    }
}

/// The message of a refusal must name the variable and say what the rule is.
fn assert_names_rule(v: &ModelVariable, x: f64, msg: &str) {
    assert!(
        msg.contains(&v.name),
        "{} = {x}: message does not name it: {msg}",
        v.name
    );
    let says_rule = if x.is_finite() {
        msg.contains("must satisfy") || msg.contains("is not one of")
    } else {
        msg.contains("finite")
    };
    assert!(
        says_rule,
        "{} = {x}: message does not state the rule: {msg}",
        v.name
    );
}

/// Fly from the current state until impact, failure or T_END; outputs checked on the way.
fn fly_and_check(fmu: &Fmu, t0: f64, what: &str) -> Outcome {
    let mut t = t0;
    let mut k = 0;
    while t < T_END {
        let n = fmu.log.len();
        let s = fmu.do_step(t, STEP.min(T_END - t));
        fmu.check_log_since(n, what, s);
        match s {
            OK => t += STEP.min(T_END - t),
            DISCARD => {
                let (st, tl) = fmu.last_successful_time();
                assert_eq!(st, OK);
                assert_eq!(
                    fmu.terminated(),
                    (OK, 1),
                    "{what}: Discard without fmi2Terminated"
                );
                assert_finite(what, &fmu.outputs());
                return Outcome::Flew(DISCARD, tl);
            }
            _ => {
                let why = fmu.errors_since(n).join(" | ");
                // The state is Error; the outputs there are for debugging, but never NaN.
                for (name, x) in fmu.outputs() {
                    assert!(!x.is_nan(), "{what}: after the failure, {name} is NaN");
                }
                return Outcome::FlightFailed(t, why);
            }
        }
        k += 1;
        if k % 50 == 0 {
            assert_finite(what, &fmu.outputs());
        }
    }
    assert_finite(what, &fmu.outputs());
    Outcome::Flew(OK, t)
}

fn try_before_initialization(v: &ModelVariable, x: f64) -> Outcome {
    let fmu = Fmu::new();
    let what = format!("{} = {x:e} before initialization", v.name);
    let (s, msg) = fmu.checked(&what, || set_value(&fmu, v, x));
    match declared_ok(v, x) {
        Some(false) => assert_eq!(s, ERROR, "{what}: accepted outside its declared range"),
        Some(true) => {
            assert_eq!(s, OK, "{what}: refused inside its declared range: {msg}")
        }
        _ => {}
    }
    assert_eq!(fmu.setup(None), OK);
    assert_eq!(fmu.enter(), OK);
    if s != OK {
        assert_names_rule(v, x, &msg);
        let start = v.start.unwrap();
        assert_eq!(
            get_value(&fmu, v),
            start,
            "{what}: a refused value changed the variable"
        );
        return Outcome::Refused(msg);
    }
    // Accepted: exit may still refuse an inconsistent combination.
    let (s, msg) = fmu.checked(&what, || fmu.exit());
    if s != OK {
        assert_eq!(s, ERROR);
        assert!(
            msg.contains(&v.name) || msg.contains("m_fuel"),
            "{what}: {msg}"
        );
        return Outcome::RefusedAtExit(msg);
    }
    fly_and_check(&fmu, 0.0, &what)
}

/// For tunable parameters and inputs: the value set at t = 3 s, during the burn.
fn try_between_steps(v: &ModelVariable, x: f64) -> Outcome {
    let fmu = Fmu::new();
    fmu.initialize();
    for k in 0..3 {
        assert_eq!(fmu.do_step(k as f64, 1.0), OK);
    }
    let what = format!("{} = {x:e} at t = 3 s", v.name);
    let before = get_value(&fmu, v);
    let (s, msg) = fmu.checked(&what, || set_value(&fmu, v, x));
    if declared_ok(v, x) == Some(false) {
        assert_eq!(s, ERROR, "{what}: accepted outside its declared range");
    }
    if s != OK {
        assert!(
            msg.contains(&v.name) || msg.contains("m_fuel"),
            "{what}: {msg}"
        );
        let after = get_value(&fmu, v);
        assert!(
            after == before || after.is_nan() && before.is_nan(),
            "{what}: changed"
        );
        return Outcome::Refused(msg);
    }
    fly_and_check(&fmu, 3.0, &what)
}

#[test]
fn every_parameter_and_input_with_hostile_values() {
    let mut tried = 0;
    let mut tally: BTreeMap<&str, usize> = BTreeMap::new();
    let mut failures = Vec::new();
    let mut lines = Vec::new();
    for v in model_variables()
        .iter()
        .filter(|v| matches!(v.causality.as_str(), "parameter" | "input"))
    {
        let tunable = v.variability == "tunable" || v.causality == "input";
        for x in values_for(v) {
            let mut outcomes = vec![("before init", try_before_initialization(v, x))];
            if tunable {
                outcomes.push(("at t = 3 s", try_between_steps(v, x)));
            }
            for (when, outcome) in outcomes {
                tried += 1;
                let kind = match &outcome {
                    Outcome::Refused(_) => "refused when set",
                    Outcome::RefusedAtExit(_) => "refused at fmi2ExitInitializationMode",
                    Outcome::Flew(OK, _) => "flew to 1000 s",
                    Outcome::Flew(_, _) => "flew to impact (fmi2Discard)",
                    Outcome::FlightFailed(..) => "doStep failed (fmi2Error, Error state)",
                };
                *tally.entry(kind).or_default() += 1;
                if let Outcome::FlightFailed(t, why) = &outcome {
                    failures.push(format!("{} = {x:e} ({when}): at t = {t} s: {why}", v.name));
                }
                lines.push(format!(
                    "{:<14} {:<12e} {:<12} {outcome:?}",
                    v.name, x, when
                ));
            }
        }
    }
    for line in &lines {
        println!("{line}");
    }
    println!("\n{tried} values tried:");
    for (kind, n) in &tally {
        println!("  {n:>5}  {kind}");
    }
    println!("\nflights that failed (each with its logged reason):");
    for f in &failures {
        println!("  {f}");
    }
    // The integrator can only fail for values at the extremes of their ranges: name them
    // here so that a new one is noticed (each has a logged reason; see docs/robustness.md).
    for f in &failures {
        let known = ["g = ", "g0 = ", "Isp = ", "m0 = ", "rel_tol = "];
        assert!(
            known.iter().any(|k| f.starts_with(k)),
            "unexpected integrator failure: {f}"
        );
    }
}

// Inconsistent combinations ---------------------------------------------------------------

fn neutral() -> f64 {
    var("a0").start.unwrap()
}

#[test]
fn m_fuel_not_less_than_m0_is_refused_with_both_names() {
    for m_fuel in [34.68, 40.0, 1e7] {
        let fmu = Fmu::new();
        fmu.put("m_fuel", m_fuel);
        assert_eq!(fmu.setup(None), OK);
        assert_eq!(fmu.enter(), OK);
        let (s, msg) = fmu.checked("exit", || fmu.exit());
        assert_eq!(s, ERROR);
        assert!(
            msg.contains("m_fuel") && msg.contains("m0") && msg.contains("less than"),
            "{msg}"
        );
        // The instance stays in initialization mode and can be corrected.
        fmu.put("m_fuel", 10.0);
        assert_eq!(fmu.exit(), OK, "{}", fmu.last_error());
    }
    // Between steps: refused as a whole, nothing changed.
    let fmu = Fmu::new();
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1.0), OK);
    let (s, msg) = fmu.checked("m_fuel 40", || fmu.set("m_fuel", 40.0));
    assert_eq!(s, ERROR);
    assert!(msg.contains("nothing was changed"), "{msg}");
    assert_eq!(fmu.real("m_fuel"), 10.84);
}

#[test]
fn t_burn_zero_or_negative_is_refused() {
    for x in [0.0, -0.0, -1.0, -6.16] {
        let fmu = Fmu::new();
        let (s, msg) = fmu.checked("t_burn", || fmu.set("t_burn", x));
        assert_eq!(s, ERROR);
        assert!(
            msg.contains("t_burn") && msg.contains("0 < t_burn"),
            "{msg}"
        );
    }
}

fn table_fmu(times: &[f64], thrust: f64) -> Fmu {
    let fmu = Fmu::new();
    fmu.put("thrust_model", 2.0);
    fmu.put("table_n", times.len() as f64);
    for (i, t) in times.iter().enumerate() {
        fmu.put(&format!("table_t[{}]", i + 1), *t);
        fmu.put(&format!("table_F[{}]", i + 1), thrust);
    }
    fmu
}

#[test]
fn table_times_must_increase() {
    for (times, culprit) in [
        (&[0.0, 1.0, 1.0][..], "table_t[3]"),
        (&[0.0, 3.0, 2.0, 6.0][..], "table_t[3]"),
        (&[0.0, 0.0][..], "table_t[2]"),
    ] {
        let fmu = table_fmu(times, 1000.0);
        assert_eq!(fmu.setup(None), OK);
        assert_eq!(fmu.enter(), OK);
        let (s, msg) = fmu.checked("exit", || fmu.exit());
        assert_eq!(s, ERROR, "{times:?}");
        assert!(
            msg.contains(culprit) && msg.contains("must be greater"),
            "{msg}"
        );
    }
    // Between steps the same rule refuses a change, which then changes nothing.
    let fmu = table_fmu(&[0.0, 3.0, 6.0], 1000.0);
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1.0), OK);
    let (s, msg) = fmu.checked("table_t[2] = 6", || fmu.set("table_t[2]", 6.0));
    assert_eq!(s, ERROR);
    assert!(
        msg.contains("table_t[3]") && msg.contains("nothing was changed"),
        "{msg}"
    );
    assert_eq!(fmu.real("table_t[2]"), 3.0);
    // The whole table of 64 strictly increasing points is fine and flies.
    let times: Vec<f64> = (0..64).map(|i| i as f64 * 0.1).collect();
    let fmu = table_fmu(&times, 1000.0);
    fmu.put("rail_length", 3.0);
    fmu.initialize();
    let (s, _) = fmu.fly(1.0, T_END);
    assert_eq!(s, DISCARD, "{}", fmu.last_error());
    assert_finite("64-point table", &fmu.outputs());
}

#[test]
fn table_n_outside_2_to_64_is_refused() {
    for n in [65, 1, 0, -1, i32::MAX] {
        let fmu = Fmu::new();
        let (s, msg) = fmu.checked("table_n", || fmu.set_integer(vr("table_n"), n));
        assert_eq!(s, ERROR);
        assert!(msg.contains("table_n") && msg.contains("64"), "{msg}");
    }
}

/// A series that would burn three times the propellant: the motor flames out when the tank
/// is empty (the mass stops at the dry mass, the thrust drops to zero), the flight goes on.
#[test]
fn too_much_thrust_flames_out() {
    let fmu = Fmu::named("flame-out", true);
    fmu.put("a0", 3.0 * neutral());
    fmu.initialize();
    let (s, t) = fmu.fly(0.1, T_END);
    assert_eq!(s, DISCARD);
    let out = fmu.outputs();
    assert_finite("flame-out", &out);
    let dry = 34.68 - 10.84;
    assert!(
        (output(&out, "m") - dry).abs() < 1e-9,
        "m = {}",
        output(&out, "m")
    );
    assert!(output(&out, "fuel_remaining").abs() < 1e-9);
    assert_eq!(output(&out, "F"), 0.0);
    assert!(output(&out, "h_max") > 10_000.0 && t > 50.0);
    assert!(
        fmu.log.all().iter().any(|m| m.text.contains("flame-out")),
        "the flame-out is logged (logEvents)"
    );
}

/// A negative series delivers no thrust (the motor cannot pull), so the vehicle stays on the
/// pad; what was commanded below zero is reported as negative_impulse.
#[test]
fn negative_series_never_lifts_off() {
    let fmu = Fmu::new();
    fmu.put("a0", -1000.0);
    fmu.initialize();
    let (s, t) = fmu.fly(10.0, T_END);
    assert_eq!((s, t), (OK, T_END));
    let out = fmu.outputs();
    assert_finite("negative series", &out);
    assert_eq!(output(&out, "h"), 0.0);
    assert_eq!(output(&out, "m"), 34.68);
    assert!((output(&out, "negative_impulse") - 1000.0 * 6.16).abs() < 1e-6);
    assert_eq!(output(&out, "apogee_reached"), 0.0);
}

/// Found by this battery: lowering m_fuel between steps below what has already burned put
/// the mass below the new dry mass and the motor kept burning (fuel_remaining -31.5 kg, the
/// mass down to 2.2 kg for a 33.7 kg dry vehicle). Now refused, naming m_fuel and the
/// amount burned; raising it, or lowering it to no less than what has burned, is accepted.
#[test]
fn m_fuel_cannot_drop_below_what_has_burned() {
    let fmu = Fmu::new();
    fmu.put("a0", 3.0 * neutral());
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1.0), OK);
    let burned = fmu.real("fuel_used");
    assert!(burned > 5.0);
    let (s, msg) = fmu.checked("m_fuel = 1", || fmu.set("m_fuel", 1.0));
    assert_eq!(s, ERROR);
    assert!(
        msg.contains("m_fuel") && msg.contains("already burned"),
        "{msg}"
    );
    assert_eq!(fmu.real("m_fuel"), 10.84);
    fmu.put("m_fuel", burned + 0.5); // lower, but more than has burned
    let (s, _) = fmu.fly(1.0, T_END);
    assert_eq!(s, DISCARD);
    let out = fmu.outputs();
    assert_finite("m_fuel lowered", &out);
    assert!(
        output(&out, "fuel_remaining").abs() < 1e-9,
        "{}",
        output(&out, "fuel_remaining")
    );
    assert!((output(&out, "fuel_used") - (burned + 0.5)).abs() < 1e-9);
}

/// No propellant: no thrust, the vehicle stays on the pad (before the fix it hopped 0.1 um
/// and "landed" after 0.3 ms: the flame-out event fired only after a first step with thrust).
#[test]
fn no_propellant_stays_on_the_pad() {
    let fmu = Fmu::new();
    fmu.put("m_fuel", 0.0);
    fmu.initialize();
    let (s, t) = fmu.fly(100.0, T_END);
    assert_eq!((s, t), (OK, T_END), "{}", fmu.last_error());
    let out = fmu.outputs();
    assert_finite("m_fuel = 0", &out);
    assert_eq!(output(&out, "h"), 0.0);
    assert_eq!(output(&out, "F"), 0.0);
    assert_eq!(output(&out, "m"), 34.68);
    assert_eq!(output(&out, "fuel_remaining"), 0.0);
}

//! Long and extreme flights through the C ABI. Each ends in a documented, finite state:
//!
//! | flight | how it ends |
//! |---|---|
//! | default rocket, one doStep of 1,000 s | fmi2Discard at ground impact (t = 105.6 s), fmi2Terminated, h = 0 |
//! | a vehicle still climbing at 1,000 s (30,000 km up) | OK at 1,000 s; rho = 0 beyond the atmosphere |
//! | a space shot flown to its landing at about 7,300 s | fmi2Discard; apogee 66,000 km (flat Earth, constant g) |
//! | never lifts off (thrust below weight) | OK at 1,000 s on the pad: h = r = 0, V = V0 (the pad holds the launch velocity), F = 0 after t_burn |
//! | the same for one doStep of 1e12 s | OK at once: on the pad with the motor off nothing changes, so the FMU jumps |
//! | above 86 km (small CD, high Isp) | fmi2Discard; the ISA's isothermal continuation above 84,852 m gp keeps rho > 0 and finite |
//! | zero-thrust table | OK at 1,000 s on the pad, m = m0, F = 0 |
//! | a thrust oscillating faster than any step can follow | fmi2Error within one to two seconds: the 2,000,000-step budget of one doStep (message names it), Error state; fmi2Reset recovers |
//! | a vacuum coast of 2e7 s asked for in one doStep | the same budget: fmi2Error, "use shorter communication steps"; in steps of 1e5 s the space shot flies to its landing |
//! | a doStep past stopTime | fmi2Error, the state unchanged |

mod common;

use std::time::Instant;

use common::*;

fn neutral() -> f64 {
    var("a0").start.unwrap()
}

#[test]
fn default_rocket_in_one_step_of_1000_s() {
    let fmu = Fmu::new();
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1000.0), DISCARD);
    let (s, t) = fmu.last_successful_time();
    assert_eq!(s, OK);
    assert!((t - 105.59).abs() < 0.1, "landed at {t}");
    assert_eq!(fmu.terminated(), (OK, 1));
    let out = fmu.outputs();
    assert_finite("1000 s", &out);
    assert_eq!(output(&out, "h"), 0.0);
    assert!((output(&out, "h_max") - 12_694.4).abs() < 1.0);
    // After the Discard: only Terminate, Reset, Get and the state functions.
    assert_eq!(fmu.do_step(t, 1.0), ERROR);
    assert_eq!(fmu.terminate(), OK);
}

#[test]
fn still_climbing_at_1000_s() {
    let fmu = Fmu::new();
    fmu.put("CD", 0.0);
    fmu.put("Isp", 1e4);
    fmu.put("a0", 50.0 * neutral());
    fmu.initialize();
    let (s, t) = fmu.fly(1.0, 1000.0);
    assert_eq!((s, t), (OK, 1000.0), "{}", fmu.last_error());
    let out = fmu.outputs();
    assert_finite("at 1000 s", &out);
    assert!(output(&out, "h") > 2e7 && output(&out, "vz") > 0.0);
    assert_eq!(output(&out, "rho"), 0.0);
    assert_eq!(output(&out, "q"), 0.0);
    assert_eq!(output(&out, "apogee_reached"), 0.0);
    // ... and on to its landing, in steps of 1,000 s.
    let (s, t) = fmu.fly(1000.0, 1e5);
    assert_eq!(s, DISCARD, "{}", fmu.last_error());
    assert!(t > 7000.0 && t < 8000.0, "landed at {t}");
    let out = fmu.outputs();
    assert_finite("landed", &out);
    assert!(
        output(&out, "h_max") > 6.5e7,
        "apogee {}",
        output(&out, "h_max")
    );
}

#[test]
fn never_lifts_off() {
    let fmu = Fmu::new();
    fmu.put("a0", 100.0); // 100 N against a weight of 340 N
    fmu.initialize();
    let (s, t) = fmu.fly(1.0, 1000.0);
    assert_eq!((s, t), (OK, 1000.0));
    let out = fmu.outputs();
    assert_finite("on the pad", &out);
    for name in ["h", "r", "h_max", "F", "accel", "t_apogee"] {
        assert_eq!(output(&out, name), 0.0, "{name}");
    }
    assert!((output(&out, "V") - 1e-3).abs() < 1e-12); // V0, held on the pad
    let burned = 100.0 * 6.16 / (9.81 * 196.5);
    assert!((output(&out, "fuel_used") - burned).abs() < 1e-9);
    assert_eq!(output(&out, "apogee_reached"), 0.0);
    // One enormous step: nothing changes on the pad with the motor off, so it is instant.
    let start = Instant::now();
    assert_eq!(fmu.do_step(1000.0, 1e12), OK, "{}", fmu.last_error());
    assert!(start.elapsed().as_secs_f64() < 0.1);
    assert_eq!(fmu.last_successful_time(), (OK, 1000.0 + 1e12));
    let after = fmu.outputs();
    assert_finite("after 1e12 s", &after);
    assert_eq!(after[..], out[..]);
}

#[test]
fn above_86_km_and_back() {
    let fmu = Fmu::named("space", true);
    fmu.put("CD", 0.02);
    fmu.put("Isp", 500.0);
    fmu.put("a0", 2.5 * neutral());
    fmu.initialize();
    let mut t = 0.0;
    let mut rho_top = f64::NAN;
    loop {
        match fmu.do_step(t, 1.0) {
            OK => t += 1.0,
            DISCARD => break,
            s => panic!("{s:?}: {}", fmu.last_error()),
        }
        let out = fmu.outputs();
        assert_finite(&format!("t = {t}"), &out);
        let rho = output(&out, "rho");
        assert!(rho >= 0.0);
        if output(&out, "h") > 140_000.0 {
            rho_top = rho;
        }
    }
    let out = fmu.outputs();
    assert!(
        output(&out, "h_max") > 140_000.0,
        "apogee {}",
        output(&out, "h_max")
    );
    assert!(rho_top > 0.0 && rho_top < 1e-6, "rho near apogee {rho_top}");
    assert!(fmu.last_successful_time().1 < 400.0);
    let layers = fmu
        .log
        .all()
        .iter()
        .filter(|m| m.text.contains("phase") || m.text.contains("apogee"))
        .count();
    assert!(layers > 0, "events are logged");
}

#[test]
fn zero_thrust_table() {
    let fmu = Fmu::new();
    fmu.put("thrust_model", 2.0);
    fmu.put("table_F[1]", 0.0);
    fmu.put("table_F[2]", 0.0);
    fmu.initialize();
    let (s, t) = fmu.fly(10.0, 1000.0);
    assert_eq!((s, t), (OK, 1000.0));
    let out = fmu.outputs();
    assert_finite("zero table", &out);
    assert_eq!(output(&out, "F"), 0.0);
    assert_eq!(output(&out, "m"), 34.68);
    assert_eq!(output(&out, "h"), 0.0);
    assert_eq!(output(&out, "negative_impulse"), 0.0);
}

/// Found while writing these tests: a single doStep had no bound on its work, so a thrust
/// series at omega = 1e6 rad/s over a long burn (or a vacuum coast of 1e12 s in steps of at
/// most 10 s) ran for hours. Now one doStep takes at most 2,000,000 integrator steps.
#[test]
fn a_step_that_would_take_hours_fails_within_seconds() {
    let fmu = Fmu::new();
    for (name, x) in [
        ("m0", 1e4),
        ("m_fuel", 9e3),
        ("Isp", 1e4),
        ("omega", 1e6),
        ("b[1]", 1e6),
        ("a0", 1e6),
        ("t_burn", 1e4),
    ] {
        fmu.put(name, x);
    }
    fmu.initialize();
    let start = Instant::now();
    let (s, why) = fmu.checked("doStep", || fmu.do_step(0.0, 1e4));
    let secs = start.elapsed().as_secs_f64();
    assert_eq!(s, ERROR);
    assert!(
        why.contains("integrator steps") && why.contains("omega"),
        "{why}"
    );
    assert!(secs < 10.0, "took {secs} s");
    println!("the step budget ran out after {secs:.2} s: {why}");
    assert_eq!(fmu.do_step(0.0, 1.0), ERROR); // Error state
    assert_eq!(fmu.reset(), OK);
    fmu.initialize();
    assert_eq!(fmu.fly(1.0, 1000.0).0, DISCARD);
}

#[test]
fn a_vacuum_coast_in_one_huge_step_is_refused_in_chunks_it_flies() {
    // Launched at 10 km/s without drag under g = 1e-3 m/s2: back after 2e7 s, that is
    // 2e6 steps of at most 10 s: more than one doStep may take.
    let fmu = Fmu::new();
    fmu.put("CD", 0.0);
    fmu.put("V0", 1e4);
    fmu.put("g", 1e-3);
    fmu.initialize();
    let start = Instant::now();
    let (s, why) = fmu.checked("doStep 1e9 s", || fmu.do_step(0.0, 1e9));
    println!(
        "a coast of 1e9 s refused after {:.2} s",
        start.elapsed().as_secs_f64()
    );
    assert_eq!(s, ERROR);
    assert!(why.contains("shorter communication steps"), "{why}");
    let fmu = Fmu::new();
    fmu.put("CD", 0.0);
    fmu.put("Isp", 1e4);
    fmu.put("a0", 50.0 * neutral());
    fmu.initialize();
    let (s, t) = fmu.fly(1e5, 1e9);
    assert_eq!(s, DISCARD);
    assert!(t > 7000.0);
    assert_finite("coast", &fmu.outputs());
}

#[test]
fn no_step_past_stop_time() {
    let fmu = Fmu::new();
    assert_eq!(fmu.setup(Some(10.0)), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.exit(), OK);
    let (s, why) = fmu.checked("past stop", || fmu.do_step(0.0, 10.5));
    assert_eq!(s, ERROR);
    assert!(why.contains("stopTime"), "{why}");
    assert_eq!(fmu.do_step(0.0, 10.0), OK);
    assert_eq!(fmu.do_step(10.0, 1e-3), ERROR);
    assert_eq!(fmu.do_step(10.0, 0.0), OK);
}

/// Found by the bad-value battery: with g0 (or Isp) near 1e-300, each within its rule, the
/// mass flow F / (g0 Isp) overflows, the integrator's first step came out as 0 s, was
/// accepted with zero error, and doStep never returned. Now fmi2Error at once, naming the
/// exhaust velocity.
#[test]
fn a_tiny_exhaust_velocity_fails_at_once_instead_of_hanging() {
    for (name, x) in [
        ("g0", 1e-300),
        ("Isp", 1e-300),
        ("g0", 5e-324),
        ("Isp", 5e-324),
    ] {
        let fmu = Fmu::new();
        fmu.put(name, x);
        fmu.initialize();
        let start = Instant::now();
        let (s, why) = fmu.checked("doStep", || fmu.do_step(0.0, 1.0));
        assert!(start.elapsed().as_secs_f64() < 1.0);
        assert_eq!(s, ERROR, "{name} = {x}");
        assert!(
            why.contains("g * Isp") && why.contains("Error state"),
            "{why}"
        );
        assert_eq!(fmu.do_step(0.0, 1.0), ERROR); // the Error state: doStep not allowed
        assert_eq!(fmu.reset(), OK);
    }
}

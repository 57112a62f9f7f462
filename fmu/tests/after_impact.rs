//! after_impact through the C ABI: `end` is the fmi2Discard of a landing with fmi2Terminated;
//! `rest` returns fmi2OK from every doStep after the impact, advances the time, keeps the
//! outputs of the impact and sets `landed` (a co-simulation master such as libcosim stops
//! the whole system at any fmi2Discard).

mod common;

use common::*;

fn flown(after_impact: f64) -> Fmu {
    let fmu = Fmu::new();
    fmu.put("after_impact", after_impact);
    fmu.initialize();
    fmu
}

#[test]
fn end_discards_at_impact_as_before() {
    let fmu = flown(1.0);
    let (s, t) = fmu.fly(1.0, 1000.0);
    assert_eq!(s, DISCARD);
    assert!((t - 105.6).abs() < 0.1, "impact at {t} s");
    assert_eq!(fmu.terminated(), (OK, 1));
    assert_eq!(fmu.get_boolean(vr("landed")), (OK, 1));
}

#[test]
fn rest_keeps_ok_statuses_and_the_impact_point() {
    let fmu = flown(2.0);
    assert_eq!(fmu.get_boolean(vr("landed")), (OK, 0));
    let mut t = 0.0;
    let mut at_impact: Option<Vec<(String, f64)>> = None;
    while t < 300.0 {
        assert_eq!(
            fmu.do_step(t, 1.0),
            OK,
            "doStep at {t} s: {}",
            fmu.last_error()
        );
        t += 1.0;
        assert_eq!(fmu.last_successful_time(), (OK, t));
        assert_eq!(fmu.terminated(), (OK, 0));
        let out = fmu.outputs();
        if output(&out, "landed") == 1.0 {
            match &at_impact {
                None => at_impact = Some(out),
                Some(first) => assert_eq!(&out, first, "the outputs move after impact"),
            }
        }
    }
    let out = at_impact.expect("landed within 300 s");
    assert_eq!(output(&out, "h"), 0.0);
    assert_eq!(output(&out, "altitude"), 0.0);
    // The converged apogee (rel_tol 1e-13), within 0.05 mm at the default rel_tol.
    assert!((output(&out, "h_max") - 12694.372296).abs() < 5e-5);
    // A saved state after the landing rests too.
    let mut saved = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut saved) }, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, OK);
    assert_eq!(fmu.do_step(t, 50.0), OK);
    assert_eq!(fmu.outputs(), out);
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut saved) }, OK);
}

/// At rest on the ground nothing moves and no force acts (issue 18: fmusim showed V 359 m/s,
/// q 79 kPa and Mach 1.055 on the ground); the contact's time and speed are those of the
/// flight that ends at the impact.
#[test]
fn at_rest_the_speeds_and_forces_are_zero_and_the_contact_is_kept() {
    let end = flown(1.0);
    let (s, t_end) = end.fly(1.0, 1000.0);
    assert_eq!(s, DISCARD);
    let speed_at_contact = output(&end.outputs(), "V");
    assert!(speed_at_contact > 300.0, "{speed_at_contact}");
    assert_eq!(output(&end.outputs(), "v_impact"), speed_at_contact);
    assert_eq!(output(&end.outputs(), "t_impact"), t_end);
    let rest = flown(2.0);
    let (s, _) = rest.fly(1.0, 200.0);
    assert_eq!(s, OK);
    let out = rest.outputs();
    for name in ["V", "vx", "vz", "q", "mach", "D", "F", "accel"] {
        assert_eq!(output(&out, name), 0.0, "{name} at rest");
    }
    assert_eq!(output(&out, "t_impact"), t_end);
    assert_eq!(output(&out, "v_impact"), speed_at_contact);
    assert_eq!(output(&out, "r"), output(&end.outputs(), "r"));
    let before = flown(1.0);
    assert_eq!(output(&before.outputs(), "t_impact"), 0.0);
}

/// Wind at the pad without a rail: refused at the start of the flight with a message that
/// says why and what to set (issue 18: the flight used to end at lift-off, h_max 5e-8 m).
#[test]
fn wind_at_the_pad_without_a_rail_is_refused_with_the_remedy() {
    let fmu = Fmu::new();
    fmu.put("wind_n", 1.0);
    fmu.put("wind_speed[1]", 0.5);
    assert_eq!(fmu.setup(None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, ERROR);
    let why = fmu.last_error();
    for needed in ["wind_speed", "rail_length", "V0"] {
        assert!(why.contains(needed), "{why}");
    }
    // With a rail the same wind flies.
    let railed = Fmu::new();
    railed.put("wind_n", 1.0);
    railed.put("wind_speed[1]", 0.5);
    railed.put("rail_length", 3.0);
    railed.initialize();
    let (s, _) = railed.fly(1.0, 1000.0);
    assert_eq!(s, DISCARD);
    assert!(output(&railed.outputs(), "h_max") > 12_000.0);
}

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

//! The descent under canopies: the looser tolerance there (`descent_tol_factor`), the steps
//! held inside DOPRI5's stability interval, and the deployments at their heights
//! (flight.rs). The flights: the paper's rocket with a drogue 1 s after the apogee and a
//! main at 500 m, in a wind that turns and strengthens with height (its points end steps).
use rocket3dof_model::hybrid::Milestone;
use rocket3dof_model::params::ChuteTrigger;
use rocket3dof_model::{Flight, Outputs, Params};

fn two_chutes(descent_tol_factor: f64) -> Params {
    let mut p = Params {
        chute_n: 2,
        wind_n: 3,
        descent_tol_factor,
        rail_length: 5.0,
        gamma0: 85f64.to_radians(),
        ..Params::default()
    };
    p.chute_cds[..2].copy_from_slice(&[2.0, 12.0]);
    p.chute_trigger[..2].copy_from_slice(&[ChuteTrigger::Apogee, ChuteTrigger::Altitude]);
    p.chute_delay[0] = 1.0;
    p.chute_altitude[1] = 500.0;
    p.chute_fill[..2].copy_from_slice(&[0.5, 2.0]);
    p.wind_h[..3].copy_from_slice(&[0.0, 1000.0, 5000.0]);
    p.wind_speed[..3].copy_from_slice(&[3.0, 8.0, 15.0]);
    p.wind_from[..3].copy_from_slice(&[4.0, 4.4, 4.9]);
    p
}

/// The whole flight at `rtol`, with the deployments' heights from the log.
fn fly(p: &Params, rtol: f64) -> (Flight, Outputs, Vec<f64>) {
    let mut f = Flight::new(p);
    let mut heights = Vec::new();
    let mut log = |m: Milestone| {
        if let Milestone::Deploy { h, .. } = m {
            heights.push(h);
        }
    };
    f.advance_logged(p, rtol, 1e5, &mut log).unwrap();
    let out = f.outputs(p);
    (f, out, heights)
}

fn landing_distance(a: &Outputs, b: &Outputs) -> f64 {
    (a.east - b.east).hypot(a.north - b.north)
}

/// Up to the first deployment the flight is the one at the flight's own tolerance, bit for
/// bit: the apogee and its point, the maxima, every step.
#[test]
fn nothing_changes_before_the_first_deployment() {
    let (one, loose) = (two_chutes(1.0), two_chutes(100.0));
    let t_apogee = fly(&one, 1e-8).1.t_apogee;
    let mut a = Flight::new(&one);
    let mut b = Flight::new(&loose);
    a.advance(&one, 1e-8, t_apogee + 0.9).unwrap();
    b.advance(&loose, 1e-8, t_apogee + 0.9).unwrap();
    assert!(a.apogee_reached && a.chutes.count() == 0);
    assert_eq!(a, b);
}

/// The default factor (100: the descent at rel_tol 1e-6) lands within a centimetre of the
/// flight at one tolerance and of a converged one (rel_tol 1e-11), at the same impact time
/// and speed, for about two thirds of the right-hand sides. (Measured when written: 0.12 mm
/// and 0.17 mm, t_impact 2.2e-6 s earlier; 2,739 against 4,323 right-hand sides.)
#[test]
fn the_descent_tolerance_moves_the_landing_by_millimetres() {
    let (_, converged, _) = fly(&two_chutes(1.0), 1e-11);
    let (one_f, one, _) = fly(&two_chutes(1.0), 1e-8);
    let (loose_f, loose, _) = fly(&two_chutes(100.0), 1e-8);
    assert_eq!(loose.chutes_deployed, 2);
    assert!(loose.landed && loose.t_impact > loose.t_deploy[1] + 30.0);
    for (what, o) in [("one tolerance", &one), ("converged", &converged)] {
        let d = landing_distance(&loose, o);
        assert!(d < 1e-2, "{d} m from the flight at {what}");
        assert!((loose.t_impact - o.t_impact).abs() < 1e-4, "{what}");
        assert!((loose.v_impact / o.v_impact - 1.0).abs() < 1e-6, "{what}");
    }
    let (r_one, r_loose) = (one_f.stats.rhs_evaluations, loose_f.stats.rhs_evaluations);
    assert!(
        (r_loose as f64) < 0.75 * r_one as f64,
        "{r_loose} against {r_one}"
    );
}

/// Under the full main the steps stay inside DOPRI5's real stability interval over the
/// velocity's relaxation (`dynamics::drag_relaxation_rate`): the controller alone cycled
/// through steps beyond it that the error estimate then rejected.
#[test]
fn steps_under_a_steady_canopy_are_not_rejected() {
    let p = two_chutes(100.0);
    let (_, out, _) = fly(&p, 1e-8);
    let mut f = Flight::new(&p);
    // From 10 s after the main is full (its transient has decayed) to the ground.
    f.advance(&p, 1e-8, out.t_deploy[1] + p.chute_fill[1] + 10.0)
        .unwrap();
    let before = f.stats;
    f.advance(&p, 1e-8, 1e5).unwrap();
    let (steps, rejected) = (
        f.stats.accepted_steps - before.accepted_steps,
        f.stats.rejected_steps - before.rejected_steps,
    );
    assert!(steps > 20, "{steps} steps");
    assert!(rejected <= 1, "{rejected} of {steps} steps rejected");
}

/// A device triggered by a height opens at that height, at the descent's tolerance too: the
/// step to the crossing is taken again to where its own end crosses.
#[test]
fn an_altitude_deployment_opens_at_its_height() {
    for factor in [1.0, 100.0, 1e4] {
        let p = two_chutes(factor);
        let (_, _, heights) = fly(&p, 1e-8);
        assert_eq!(heights.len(), 2);
        let miss = heights[1] - p.chute_altitude[1];
        assert!(miss.abs() < 1e-9, "factor {factor}: {miss} m");
    }
}

/// A maximum under a canopy is still searched inside the steps: a drogue opened 25 s into
/// the fall from the apogee decelerates the rocket at 17 g while it fills, above the boost's
/// 11.8 g, and the flight in one call finds the same g_load_max as one cut into 1 ms pieces
/// around the opening (whose steps sample the peak wherever it lies).
#[test]
fn a_maximum_under_a_canopy_is_searched() {
    let mut p = Params {
        chute_n: 1,
        rail_length: 5.0,
        gamma0: 85f64.to_radians(),
        ..Params::default()
    };
    (p.chute_cds[0], p.chute_delay[0], p.chute_fill[0]) = (3.0, 25.0, 3.0);
    let (_, whole, _) = fly(&p, 1e-8);
    let t0 = whole.t_deploy[0];
    let mut cut = Flight::new(&p);
    cut.advance(&p, 1e-8, t0).unwrap();
    let boost = cut.outputs(&p).g_load_max;
    let mut t = t0;
    while t < t0 + 2.0 * p.chute_fill[0] {
        t += 1e-3;
        cut.advance(&p, 1e-8, t).unwrap();
    }
    let sampled = cut.outputs(&p).g_load_max;
    assert!(
        sampled > 1.3 * boost,
        "{sampled} g against the boost's {boost}"
    );
    // (3.8e-7 when written, the descent's tolerance 1e-6; the step ends alone gave the
    // boost's 11.8 g.)
    let relative = whole.g_load_max / sampled - 1.0;
    assert!(
        relative.abs() < 1e-5,
        "{} against {sampled}: {relative:e}",
        whole.g_load_max
    );
}

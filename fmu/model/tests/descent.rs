//! The descent under canopies: the steps held inside DOPRI5's stability interval
//! (flight.rs). The flight: the paper's rocket with a drogue 1 s after the apogee and a main
//! at 500 m, in a wind that turns and strengthens with height (its points end steps).
use rocket3dof_model::params::ChuteTrigger;
use rocket3dof_model::{Flight, Params};

fn two_chutes() -> Params {
    let mut p = Params {
        chute_n: 2,
        wind_n: 3,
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

/// Under the full main the steps stay inside DOPRI5's real stability interval over the
/// velocity's relaxation (`dynamics::drag_relaxation_rate`): the controller alone cycled
/// through steps beyond it that the error estimate then rejected.
#[test]
fn steps_under_a_steady_canopy_are_not_rejected() {
    let p = two_chutes();
    let mut whole = Flight::new(&p);
    whole.advance(&p, 1e-8, 1e5).unwrap();
    let out = whole.outputs(&p);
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

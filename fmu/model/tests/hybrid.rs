//! The flight as a hybrid system (`hybrid.rs`), driven the way a Model Exchange host drives
//! it, by a solver written here: classical fixed-step RK4 (not the model's integrator), with
//! the state events located by bisection on the event indicators and the time events met
//! exactly. The apogee it finds must be the co-simulation flight's, and every event must be
//! reported once, in time order.

use rocket3dof_model::dynamics::N;
use rocket3dof_model::hybrid::{Milestone, INDICATORS};
use rocket3dof_model::params::ThrustModel;
use rocket3dof_model::{AfterImpact, DragModel, Flight, Params};

/// A Model Exchange host in a few lines: RK4 at `dt`, events by bisection to 1e-12 s.
fn fly_as_model_exchange(p: &Params, dt: f64, t_stop: f64) -> (Flight, Vec<Milestone>) {
    let mut log = Vec::new();
    let mut f = Flight::new(p);
    let mut next_time = f.event_update(p, &mut |m| log.push(m)).next_time;
    let rk4 = |f: &Flight, h: f64| -> Flight {
        let stage = |g: &Flight, t: f64, y: &[f64; N]| {
            let mut g = *g;
            g.t = t;
            g.set_states(y);
            g.derivatives(p)
        };
        let (t, y) = (f.t, f.y);
        let add = |k: &[f64; N], c: f64| std::array::from_fn(|i| y[i] + c * k[i]);
        let k1 = stage(f, t, &y);
        let k2 = stage(f, t + h / 2.0, &add(&k1, h / 2.0));
        let k3 = stage(f, t + h / 2.0, &add(&k2, h / 2.0));
        let k4 = stage(f, t + h, &add(&k3, h));
        let y_new: [f64; N] =
            std::array::from_fn(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        let mut g = *f;
        g.t = t + h;
        g.set_states(&y_new);
        g
    };
    let crossed = |a: &[f64; INDICATORS], b: &[f64; INDICATORS]| {
        a.iter().zip(b).any(|(x, y)| (*x > 0.0) != (*y > 0.0))
    };
    while f.t < t_stop {
        let h = next_time
            .map_or(dt, |t| (t - f.t).min(dt))
            .min(t_stop - f.t);
        let z0 = f.event_indicators(p);
        let mut g = rk4(&f, h);
        let time_event = next_time.is_some_and(|t| (g.t - t).abs() < 1e-12);
        if crossed(&z0, &g.event_indicators(p)) {
            let (mut lo, mut hi) = (0.0, h);
            while hi - lo > 1e-12 {
                let mid = 0.5 * (lo + hi);
                if crossed(&z0, &rk4(&f, mid).event_indicators(p)) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            g = rk4(&f, hi);
        } else if !time_event {
            f = g;
            f.completed_step(p);
            continue;
        }
        f = g;
        let update = f.event_update(p, &mut |m| log.push(m));
        next_time = update.next_time;
        if update.terminate {
            break;
        }
    }
    (f, log)
}

fn co_simulation(p: &Params) -> (Flight, Vec<Milestone>) {
    let mut log = Vec::new();
    let mut f = Flight::new(p);
    f.advance_logged(p, 1e-13, 2000.0, &mut |m| log.push(m))
        .expect("the flight is computed");
    (f, log)
}

fn vehicles() -> Vec<(&'static str, Params)> {
    let paper = Params::default();
    let mut table = paper;
    table.thrust_model = ThrustModel::Table;
    table.table_n = 4;
    table.table_t[..4].copy_from_slice(&[0.3, 2.0, 4.0, 6.0]);
    table.table_f[..4].copy_from_slice(&[4500.0, 3600.0, 3000.0, 2500.0]);
    let mut rail_wind = paper;
    rail_wind.rail_length = 5.0;
    rail_wind.gamma0 = 84f64.to_radians();
    rail_wind.wind_n = 3;
    rail_wind.wind_h[..3].copy_from_slice(&[0.0, 500.0, 4000.0]);
    rail_wind.wind_speed[..3].copy_from_slice(&[2.0, 9.0, 20.0]);
    rail_wind.drag_model = DragModel::MachTable;
    rail_wind.cd_table_n = 4;
    rail_wind.cd_table_mach[..4].copy_from_slice(&[0.0, 0.9, 1.1, 3.0]);
    rail_wind.cd_table_cd[..4].copy_from_slice(&[0.4, 0.45, 0.6, 0.4]);
    let mut fourier = paper;
    fourier.b[1] = -600.0;
    fourier.a[0] = 400.0;
    vec![
        ("paper", paper),
        ("table from 0.3 s", table),
        ("rail, wind, CD(Mach)", rail_wind),
        ("fourier", fourier),
    ]
}

#[test]
fn model_exchange_reaches_the_co_simulation_apogee_and_impact() {
    for (name, p) in vehicles() {
        let (me, me_log) = fly_as_model_exchange(&p, 1e-3, 2000.0);
        let (cs, cs_log) = co_simulation(&p);
        // RK4 at 1 ms: a few millimetres (the paper's setting gave 2.5 mm on the default).
        assert!(
            (me.h_max - cs.h_max).abs() < 0.02,
            "{name}: h_max {} vs {}",
            me.h_max,
            cs.h_max
        );
        assert!((me.t_h_max - cs.t_h_max).abs() < 1e-3, "{name}");
        assert!((me.v_rail - cs.v_rail).abs() < 1e-3 * cs.v_rail, "{name}");
        assert!(me.landed && cs.landed, "{name}");
        assert!(
            (me.t - cs.t).abs() < 1e-3,
            "{name}: impact {} vs {}",
            me.t,
            cs.t
        );
        // The same events, in the same order. (A neutral curve burns its last propellant
        // within rounding of t_burn: a flame-out or the burn's end, whichever the
        // integrator meets first; both stop the motor.)
        let kinds = |log: &[Milestone]| -> Vec<&str> {
            log.iter()
                .map(|m| match m {
                    Milestone::Liftoff { .. } => "lift-off",
                    Milestone::RailExit { .. } => "rail exit",
                    Milestone::FlameOut { .. } | Milestone::BurnEnd { .. } => "motor stops",
                    Milestone::Apogee { .. } => "apogee",
                    Milestone::Impact { .. } => "impact",
                    Milestone::Deploy { .. } => "deploy",
                })
                .collect()
        };
        assert_eq!(
            kinds(&me_log),
            kinds(&cs_log),
            "{name}: {me_log:?} vs {cs_log:?}"
        );
    }
}

#[test]
fn every_event_is_logged_once_in_time_order() {
    for (name, p) in vehicles() {
        let (_, log) = co_simulation(&p);
        let times: Vec<f64> = log.iter().map(Milestone::t).collect();
        assert!(times.windows(2).all(|w| w[0] <= w[1]), "{name}: {log:?}");
        let count = |k: fn(&Milestone) -> bool| log.iter().filter(|m| k(m)).count();
        assert_eq!(
            count(|m| matches!(m, Milestone::Liftoff { .. })),
            1,
            "{name}"
        );
        assert_eq!(
            count(|m| matches!(m, Milestone::Apogee { .. })),
            1,
            "{name}"
        );
        assert_eq!(
            count(|m| matches!(m, Milestone::Impact { .. })),
            1,
            "{name}"
        );
        let rail = count(|m| matches!(m, Milestone::RailExit { .. }));
        assert_eq!(rail, (p.rail_length > 0.0) as usize, "{name}");
    }
}

#[test]
fn resting_after_impact_freezes_the_state_in_model_exchange() {
    let p = Params {
        after_impact: AfterImpact::Rest,
        ..Params::default()
    };
    let (f, _) = fly_as_model_exchange(&p, 1e-2, 200.0);
    assert!(f.landed);
    assert_eq!(f.y[1], 0.0);
    assert_eq!(f.derivatives(&p), [0.0; N]);
    assert!((f.t - 200.0).abs() < 1e-9, "time goes on: {}", f.t);
}

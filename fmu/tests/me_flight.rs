//! Whole flights through the model-exchange C exports, integrated by a host written here
//! (not the FMU's integrator): classical RK4 with its step size chosen by step doubling (the
//! error of a step h estimated from two steps h/2, the fifth-root rule for the next step),
//! a state event located by bisection on the event indicators' signs, the time events met
//! where fmi2NewDiscreteStates' nextEventTime puts them, fmi2CompletedIntegratorStep after
//! every step, and the flight's end where the FMU says terminateSimulation (ground impact).
//!
//! Why not a fixed step: the paper's rocket leaves the pad at 1 mm/s without a rail, and
//! its flight-path angle turns at g cos(gamma) / V, a time scale of 1e-4 s over the first
//! milliseconds. Fixed-step RK4 cannot resolve that: measured on the model (the RK4 host of
//! fmu/model/tests/hybrid.rs), vx at 1 s is 18, 15 and 12 mm/s off the co-simulation flight
//! at dt = 4, 2 and 1 ms (order 0.3, not 4), which becomes 3 mm of h_max. The adaptive host
//! takes steps of microseconds there and converges at the method's order.
//!
//! 1. The apogee (the FMU's h_max output) and the impact time are those of the co-simulation
//!    flight of the same archive at rel_tol 1e-13 (converged: 1e-9 to 1e-14 give the same
//!    h_max to the micrometre). The tolerance is the host's own error, estimated from two
//!    flights at local tolerances tol and tol/100: the global error of a controlled
//!    fourth-order method goes as tol^(4/5), so the flight at tol/100 has about 1/40 of the
//!    error of the one at tol, and |h(tol) - h(tol/100)| bounds it about 40 times over. The
//!    test allows that difference, plus a micrometre for the co-simulation flight, and
//!    checks that the difference is itself small (a wrong host cannot pass with a large
//!    one).
//! 2. FMU states: taken in continuous-time mode and in event mode during the flight (and
//!    serialized, then deserialized into a new instance), the rest of the flight repeats to
//!    the bit from either.

mod common;

use std::ffi::c_char;
use std::ptr::null_mut;

use common::*;

/// What the host knows between its calls: the time, the next time event, and whether the
/// instance is still in event mode.
#[derive(Clone, Copy, Debug)]
struct Host {
    /// Local error tolerance (relative to 1 + |x|).
    tol: f64,
    /// The next step to try.
    h: f64,
    t: f64,
    next_time: Option<f64>,
    in_event: bool,
    steps: usize,
    events: usize,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Point {
    /// After fmi2CompletedIntegratorStep.
    Step,
    /// After an event iteration, still in event mode.
    Event,
}

fn ok(fmu: &Fmu, s: Status, what: &str) {
    assert_eq!(s, OK, "{what}: {}", fmu.last_error());
}

fn states(fmu: &Fmu) -> [f64; NX] {
    let (s, x) = fmu.states();
    ok(fmu, s, "fmi2GetContinuousStates");
    x
}

/// The derivatives at (t, x): fmi2SetTime, fmi2SetContinuousStates, fmi2GetDerivatives.
fn f(fmu: &Fmu, t: f64, x: &[f64; NX]) -> [f64; NX] {
    ok(fmu, fmu.set_time(t), "fmi2SetTime");
    ok(fmu, fmu.set_states(x), "fmi2SetContinuousStates");
    let (s, dx) = fmu.derivatives();
    ok(fmu, s, "fmi2GetDerivatives");
    dx
}

/// One RK4 step of size h from (t, x); the instance is left at the step's end, whose time
/// is `t_end` (given, so that a step to a time event ends exactly on it).
fn rk4(fmu: &Fmu, t: f64, x: &[f64; NX], h: f64, t_end: f64) -> [f64; NX] {
    let add = |k: &[f64; NX], c: f64| -> [f64; NX] { std::array::from_fn(|i| x[i] + c * k[i]) };
    let k1 = f(fmu, t, x);
    let k2 = f(fmu, t + h / 2.0, &add(&k1, h / 2.0));
    let k3 = f(fmu, t + h / 2.0, &add(&k2, h / 2.0));
    let k4 = f(fmu, t + h, &add(&k3, h));
    let y = std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
    ok(fmu, fmu.set_time(t_end), "fmi2SetTime");
    ok(fmu, fmu.set_states(&y), "fmi2SetContinuousStates");
    y
}

fn indicators(fmu: &Fmu) -> [f64; NI] {
    let (s, z) = fmu.indicators();
    ok(fmu, s, "fmi2GetEventIndicators");
    z
}

fn crossed(a: &[f64; NI], b: &[f64; NI]) -> bool {
    a.iter().zip(b).any(|(x, y)| (*x > 0.0) != (*y > 0.0))
}

/// The event iteration; records the event info in the trace.
fn event(fmu: &Fmu, host: &mut Host, trace: &mut Vec<u64>) -> EventInfo {
    let info = fmu.event_iteration();
    host.next_time = (info.next_event_time_defined != 0).then_some(info.next_event_time);
    host.in_event = true;
    host.events += 1;
    trace.extend([
        host.t.to_bits(),
        info.terminate_simulation as u64,
        info.values_of_continuous_states_changed as u64,
        host.next_time.unwrap_or(-1.0).to_bits(),
    ]);
    info
}

/// The largest step the host takes (s).
const H_MAX: f64 = 0.05;

/// One step from (t, x) whose error is within the tolerance: RK4 at h against two RK4
/// steps of h/2, retried with a smaller h until accepted; the step ends at a time event if
/// one comes first. The instance is left at the accepted end (the two half steps). Returns
/// (h, t_end, whether it ended at the time event).
fn controlled_step(fmu: &Fmu, host: &mut Host, t: f64, x: &[f64; NX]) -> (f64, f64, bool) {
    loop {
        let mut h = host.h;
        let mut t_end = t + h;
        let mut time_event = false;
        if let Some(te) = host.next_time {
            if te - t <= h {
                (h, t_end, time_event) = (te - t, te, true);
            }
        }
        let y1 = rk4(fmu, t, x, h, t_end);
        let half = rk4(fmu, t, x, h / 2.0, t + h / 2.0);
        let y2 = rk4(fmu, t + h / 2.0, &half, h / 2.0, t_end);
        let err = (0..NX)
            .map(|i| (y2[i] - y1[i]).abs() / 15.0 / (host.tol * (1.0 + y2[i].abs())))
            .fold(0.0, f64::max);
        let grow = if err == 0.0 {
            4.0
        } else {
            (0.9 * err.powf(-0.2)).clamp(0.2, 4.0)
        };
        if err <= 1.0 {
            host.h = (h * grow).min(H_MAX);
            return (h, t_end, time_event);
        }
        host.h = h * grow;
    }
}

/// Fly from where `host` says until terminateSimulation or `t_stop`; every step's time and
/// states go into `trace`; `at` is called after every step and every event. Returns whether
/// the FMU asked to terminate.
fn fly(
    fmu: &Fmu,
    host: &mut Host,
    t_stop: f64,
    trace: &mut Vec<u64>,
    at: &mut impl FnMut(Point, &Fmu, &Host, usize),
) -> bool {
    loop {
        if host.in_event {
            ok(fmu, fmu.enter_continuous_time_mode(), "enter CT");
            host.in_event = false;
        }
        if host.t >= t_stop {
            return false;
        }
        let (t, x) = (host.t, states(fmu));
        let z0 = indicators(fmu);
        let (h, t_end, time_event) = controlled_step(fmu, host, t, &x);
        let mut state_event = false;
        if crossed(&z0, &indicators(fmu)) {
            // Bisect the step's size to 1e-12 s; end just after the first crossing.
            let (mut lo, mut hi) = (0.0, h);
            while hi - lo > 1e-12 {
                let mid = 0.5 * (lo + hi);
                rk4(fmu, t, &x, mid, t + mid);
                if crossed(&z0, &indicators(fmu)) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            rk4(fmu, t, &x, hi, t + hi);
            host.t = t + hi;
            state_event = true;
        } else {
            host.t = t_end;
        }
        let (s, enter, terminate) = fmu.completed_step();
        ok(fmu, s, "fmi2CompletedIntegratorStep");
        assert_eq!(terminate, 0);
        host.steps += 1;
        trace.push(host.t.to_bits());
        trace.extend(states(fmu).map(f64::to_bits));
        at(Point::Step, fmu, host, trace.len());
        if state_event || time_event || enter != 0 {
            ok(fmu, fmu.enter_event_mode(), "fmi2EnterEventMode");
            let info = event(fmu, host, trace);
            if info.terminate_simulation != 0 {
                return true;
            }
            // Restart small after an event (the motion may change abruptly there).
            host.h = host.h.min(1e-6);
            at(Point::Event, fmu, host, trace.len());
        }
    }
}

fn set_all(fmu: &Fmu, vehicle: &[(&str, f64)]) {
    for (name, x) in vehicle {
        fmu.put(name, *x);
    }
}

/// A model-exchange flight of `vehicle` at local tolerance `tol` to impact: (h_max, impact
/// time, host).
fn model_exchange(vehicle: &[(&str, f64)], tol: f64) -> (f64, f64, Host) {
    let fmu = Fmu::model_exchange("me flight", false);
    set_all(&fmu, vehicle);
    fmu.initialize();
    let mut host = Host {
        tol,
        h: 1e-6,
        t: 0.0,
        next_time: None,
        in_event: true,
        steps: 0,
        events: 0,
    };
    let mut trace = Vec::new();
    event(&fmu, &mut host, &mut trace);
    let ended = fly(&fmu, &mut host, 2000.0, &mut trace, &mut |_, _, _, _| {});
    assert!(ended, "no impact by 2000 s");
    assert_eq!(fmu.get_boolean(vr("landed")), (OK, 1));
    assert_eq!(fmu.get_boolean(vr("apogee_reached")), (OK, 1));
    (fmu.real("h_max"), host.t, host)
}

/// The co-simulation flight of the same vehicle: (h_max, impact time).
fn co_simulation(vehicle: &[(&str, f64)]) -> (f64, f64) {
    let fmu = Fmu::new();
    set_all(&fmu, vehicle);
    fmu.put("rel_tol", 1e-13);
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 2000.0), DISCARD, "{}", fmu.last_error());
    (fmu.real("h_max"), fmu.last_successful_time().1)
}

fn vehicles() -> Vec<(&'static str, Vec<(&'static str, f64)>)> {
    vec![
        ("paper", vec![]),
        (
            "table from 0.3 s (time events)",
            vec![
                ("thrust_model", 2.0),
                ("table_n", 4.0),
                ("table_t[1]", 0.3),
                ("table_t[2]", 2.0),
                ("table_t[3]", 4.0),
                ("table_t[4]", 6.0),
                ("table_F[1]", 4500.0),
                ("table_F[2]", 3600.0),
                ("table_F[3]", 3000.0),
                ("table_F[4]", 2500.0),
            ],
        ),
        (
            "rail, wind, CD(Mach) (state events)",
            vec![
                ("rail_length", 5.0),
                ("gamma0", 84f64.to_radians()),
                ("wind_n", 3.0),
                ("wind_h[1]", 0.0),
                ("wind_h[2]", 500.0),
                ("wind_h[3]", 4000.0),
                ("wind_speed[1]", 2.0),
                ("wind_speed[2]", 9.0),
                ("wind_speed[3]", 20.0),
                ("drag_model", 2.0),
                ("cd_table_n", 4.0),
                ("cd_table_mach[1]", 0.0),
                ("cd_table_mach[2]", 0.9),
                ("cd_table_mach[3]", 1.1),
                ("cd_table_mach[4]", 3.0),
                ("cd_table_cd[1]", 0.4),
                ("cd_table_cd[2]", 0.45),
                ("cd_table_cd[3]", 0.6),
                ("cd_table_cd[4]", 0.4),
            ],
        ),
    ]
}

#[test]
fn a_model_exchange_flight_reaches_the_co_simulation_apogee() {
    for (name, vehicle) in vehicles() {
        let (h_cs, t_cs) = co_simulation(&vehicle);
        let tol = 1e-8;
        let (h_coarse, t_coarse, _) = model_exchange(&vehicle, tol);
        let (h_me, t_me, host) = model_exchange(&vehicle, tol / 100.0);
        let bound = (h_coarse - h_me).abs();
        println!(
            "{name}: h_max ME {h_me:.6} m (local tolerance {:e}: {} steps, {} events) vs CS \
             {h_cs:.6} m: {:+.3e} m; at tolerance {tol:e}: {h_coarse:.6} m ({:+.3e} m); \
             impact {t_me:.9} s vs {t_cs:.9} s",
            tol / 100.0,
            host.steps,
            host.events,
            h_me - h_cs,
            h_coarse - h_cs,
        );
        assert!(bound < 1e-3, "{name}: the host's error bound {bound} m");
        assert!(
            (h_me - h_cs).abs() <= bound + 1e-6,
            "{name}: h_max {h_me} vs {h_cs}: {} m, tolerance {} m",
            h_me - h_cs,
            bound + 1e-6
        );
        let t_bound = (t_coarse - t_me).abs();
        assert!(
            (t_me - t_cs).abs() <= t_bound + 1e-8,
            "{name}: impact {t_me} vs {t_cs} (bound {t_bound} s)"
        );
    }
}

fn serialize(fmu: &Fmu, p: FmuStatePtr) -> Vec<u8> {
    let mut n = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(fmu.c, p, &mut n) }, OK);
    let mut buf = vec![0u8; n];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(fmu.c, p, buf.as_mut_ptr() as *mut c_char, n) },
        OK
    );
    buf
}

/// A saved point of the flight: the FMU state, its bytes, the host, the trace's length.
struct Saved {
    p: FmuStatePtr,
    bytes: Vec<u8>,
    host: Host,
    at: usize,
}

#[test]
fn fmu_states_in_event_and_continuous_time_mode_continue_bit_identically() {
    let (_, vehicle) = vehicles().swap_remove(2);
    let fmu = Fmu::model_exchange("first", false);
    set_all(&fmu, &vehicle);
    fmu.initialize();
    let mut host = Host {
        tol: 1e-9,
        h: 1e-6,
        t: 0.0,
        next_time: None,
        in_event: true,
        steps: 0,
        events: 0,
    };
    let mut trace = Vec::new();
    event(&fmu, &mut host, &mut trace);
    let mut saved: Vec<(Point, Saved)> = Vec::new();
    let mut keep = |point: Point, fmu: &Fmu, host: &Host, at: usize| {
        // The first step after 10 s, and the event at the burn's end or later (flame-out,
        // apogee): one state in each mode.
        let wanted = match point {
            Point::Step => host.t > 10.0,
            Point::Event => host.t >= 6.0,
        };
        if wanted && !saved.iter().any(|(p, _)| *p == point) {
            let mut p: FmuStatePtr = null_mut();
            assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut p) }, OK);
            let bytes = serialize(fmu, p);
            saved.push((
                point,
                Saved {
                    p,
                    bytes,
                    host: *host,
                    at,
                },
            ));
        }
    };
    assert!(fly(&fmu, &mut host, 2000.0, &mut trace, &mut keep));
    let outputs = |f: &Fmu| {
        f.outputs()
            .into_iter()
            .map(|(_, x)| x.to_bits())
            .collect::<Vec<_>>()
    };
    let end = outputs(&fmu);
    assert_eq!(saved.len(), 2, "a state in each mode");
    for (point, s) in &saved {
        let mode = match point {
            Point::Step => MeSt::ContinuousTimeMode,
            Point::Event => MeSt::EventMode,
        };
        // The same instance, rewound.
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s.p) }, OK);
        assert_eq!(probe_me(&fmu), mode);
        let mut host = s.host;
        let mut again = Vec::new();
        assert!(fly(
            &fmu,
            &mut host,
            2000.0,
            &mut again,
            &mut |_, _, _, _| {}
        ));
        assert!(
            again == trace[s.at..],
            "{point:?}: the rewound flight differs from step {}",
            again
                .iter()
                .zip(&trace[s.at..])
                .position(|(a, b)| a != b)
                .unwrap_or(again.len().min(trace.len() - s.at))
        );
        assert_eq!(
            outputs(&fmu),
            end,
            "{point:?}: the outputs at impact differ"
        );
        // A new instance, from the bytes.
        let other = Fmu::model_exchange("second", false);
        let mut q: FmuStatePtr = null_mut();
        let st = unsafe {
            fmi2DeSerializeFMUstate(
                other.c,
                s.bytes.as_ptr() as *const c_char,
                s.bytes.len(),
                &mut q,
            )
        };
        assert_eq!(st, OK, "{}", other.last_error());
        assert_eq!(unsafe { fmi2SetFMUstate(other.c, q) }, OK);
        assert_eq!(probe_me(&other), mode);
        let mut host = s.host;
        let mut again = Vec::new();
        assert!(fly(
            &other,
            &mut host,
            2000.0,
            &mut again,
            &mut |_, _, _, _| {}
        ));
        assert!(
            again == trace[s.at..],
            "{point:?}: the deserialized flight differs"
        );
        assert_eq!(outputs(&other), end);
        println!(
            "{point:?} at t = {} s: {} trace words after it repeated to the bit, rewound and \
             deserialized",
            s.host.t,
            trace.len() - s.at
        );
    }
}

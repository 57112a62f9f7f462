//! Parallel load: 16 instances flying different vehicles on 16 threads at once give
//! bit-identical trajectories (every output after every communication step) to the same
//! flights flown one by one, while a 17th instance is driven into the Error state and kept
//! busy there with refused calls, resets and new failures. Instances share nothing mutable
//! (docs/fmi-hosts.md: no global mutable state), so nothing one does can show in another.
//! The same for 16 model-exchange instances flown by a host loop of their own (every step's
//! time and states and the final outputs), beside one kept failing in the Error state.

mod common;

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Barrier};
use std::thread;

use common::*;

const FLIGHTS: usize = 16;
const STEP: f64 = 0.05;

/// Parameters of flight k: each flight differs in several of them.
fn vehicle(k: usize) -> Vec<(&'static str, f64)> {
    let neutral = var("a0").start.unwrap();
    let kf = k as f64;
    let mut p = vec![
        ("CD", 0.2 + 0.01 * kf),
        ("a[1]", 40.0 * kf - 300.0),
        ("b[2]", 25.0 * (kf % 5.0)),
        ("a0", neutral * (0.9 + 0.02 * kf)),
    ];
    if k % 3 == 0 {
        p.push(("skin_friction", 1.0));
    }
    if k % 4 == 1 {
        p.push(("geopotential", 1.0));
    }
    if k % 5 == 2 {
        p.push(("rail_length", 2.0 + kf));
        p.push(("gamma0", (85.0 - kf).to_radians()));
    }
    if k == 7 {
        // a table motor
        p.retain(|(n, _)| !n.starts_with('a') && !n.starts_with('b'));
        p.extend([
            ("thrust_model", 2.0),
            ("table_n", 4.0),
            ("table_t[2]", 1.0),
            ("table_t[3]", 4.0),
            ("table_t[4]", 6.0),
            ("table_F[1]", 5000.0),
            ("table_F[2]", 4000.0),
            ("table_F[3]", 3000.0),
            ("table_F[4]", 0.0),
            ("rail_length", 3.0),
        ]);
    }
    if k == 11 {
        p.push(("end_at_apogee", 1.0));
    }
    p
}

/// Fly vehicle k with steps of STEP from `t` until impact: every output's bits after every
/// step, then the landing time.
fn fly_from(fmu: &Fmu, k: usize, mut t: f64, mut saved: Option<&mut FmuStatePtr>) -> Vec<u64> {
    let mut bits = Vec::new();
    loop {
        let s = fmu.do_step(t, STEP);
        if s != OK {
            assert_eq!(s, DISCARD, "flight {k}: {}", fmu.last_error());
            break;
        }
        t += STEP;
        bits.extend(fmu.outputs().iter().map(|(_, x)| x.to_bits()));
        if let Some(p) = saved.as_deref_mut() {
            if (t - 20.0).abs() < 1e-9 {
                assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, p) }, OK);
                bits.clear(); // what comes after is what a rewind must repeat
            }
        }
    }
    bits.push(fmu.last_successful_time().1.to_bits());
    bits
}

/// Fly vehicle k; then rewind to t = 20 s (fmi2SetFMUstate) and fly the rest again, which
/// must repeat to the bit. Returns the bits of the first flight after t = 20 s.
fn fly(k: usize) -> Vec<u64> {
    let fmu = Fmu::named(&format!("flight {k}"), false);
    for (name, x) in vehicle(k) {
        fmu.put(name, x);
    }
    fmu.initialize();
    let mut saved: FmuStatePtr = std::ptr::null_mut();
    let first = fly_from(&fmu, k, 0.0, Some(&mut saved));
    assert!(!saved.is_null(), "flight {k} ended before 20 s");
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, OK);
    let again = fly_from(&fmu, k, 20.0, None);
    assert!(again == first, "flight {k}: the rewound flight differs");
    first
}

/// An instance that fails, is refused, resets and fails again until told to stop.
fn troublemaker(stop: &AtomicBool) -> usize {
    let fmu = Fmu::named("trouble", true);
    let mut rounds = 0;
    while !stop.load(Ordering::Relaxed) || rounds == 0 {
        into_error(&fmu);
        assert_eq!(fmu.do_step(1.0, 1.0), ERROR); // not allowed in Error
        assert_eq!(fmu.set("CD", 0.5), ERROR);
        assert_eq!(fmu.terminate(), ERROR);
        let _ = fmu.outputs(); // allowed (debug values)
        let mut p: FmuStatePtr = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut p) }, OK);
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, p) }, OK);
        assert_eq!(fmu.reset(), OK);
        assert_eq!(fmu.set("CD", f64::NAN), ERROR);
        rounds += 1;
    }
    rounds
}

#[test]
fn sixteen_parallel_flights_equal_the_same_flights_one_by_one() {
    let sequential: Vec<Vec<u64>> = (0..FLIGHTS).map(fly).collect();
    // The flights do differ from each other.
    for k in 1..FLIGHTS {
        assert_ne!(sequential[k], sequential[0], "flight {k} equals flight 0");
    }
    for round in 0..2 {
        let start = Arc::new(Barrier::new(FLIGHTS + 2));
        let stop = Arc::new(AtomicBool::new(false));
        let trouble = {
            let (start, stop) = (start.clone(), stop.clone());
            thread::spawn(move || {
                start.wait();
                troublemaker(&stop)
            })
        };
        let flyers: Vec<_> = (0..FLIGHTS)
            .map(|k| {
                let start = start.clone();
                thread::spawn(move || {
                    start.wait();
                    fly(k)
                })
            })
            .collect();
        start.wait(); // all 17 threads go at once
        let parallel: Vec<Vec<u64>> = flyers.into_iter().map(|h| h.join().unwrap()).collect();
        stop.store(true, Ordering::Relaxed);
        let rounds = trouble.join().unwrap();
        for k in 0..FLIGHTS {
            assert!(
                parallel[k] == sequential[k],
                "round {round}: flight {k} differs between parallel and sequential runs"
            );
        }
        println!(
            "round {round}: {FLIGHTS} parallel flights bit-identical ({} values each on \
             average); the Error-state instance went through {rounds} fail/reset rounds",
            sequential.iter().map(|b| b.len()).sum::<usize>() / FLIGHTS
        );
    }
}

/// Vehicle k flown for model exchange by the plain Euler host of `common`: every step's
/// time and states, then every output at the end, as bits.
fn fly_me(k: usize) -> Vec<u64> {
    let fmu = Fmu::model_exchange(&format!("me flight {k}"), false);
    for (name, x) in vehicle(k) {
        fmu.put(name, x);
    }
    let info = fmu.me_initialize();
    let next = (info.next_event_time_defined != 0).then_some(info.next_event_time);
    let (terminated, mut bits) = fmu.fly_me_euler(next, 0.005, 2000.0);
    assert!(terminated, "ME flight {k} did not end");
    bits.extend(fmu.outputs().iter().map(|(_, x)| x.to_bits()));
    bits
}

/// A model-exchange instance that goes into the Error state, is refused, resets and fails
/// again until told to stop.
fn me_troublemaker(stop: &AtomicBool) -> usize {
    let fmu = Fmu::model_exchange("me trouble", true);
    let mut rounds = 0;
    while !stop.load(Ordering::Relaxed) || rounds == 0 {
        me_into_error(&fmu);
        assert_eq!(fmu.set_time(1.0), ERROR); // not allowed in Error
        assert_eq!(fmu.enter_event_mode(), ERROR);
        assert_eq!(fmu.set_states(&[0.0; NX]), ERROR);
        let _ = fmu.outputs();
        assert_eq!(fmu.reset(), OK);
        rounds += 1;
    }
    rounds
}

#[test]
fn sixteen_parallel_model_exchange_flights_equal_the_same_flights_one_by_one() {
    let sequential: Vec<Vec<u64>> = (0..FLIGHTS).map(fly_me).collect();
    for k in 1..FLIGHTS {
        assert_ne!(
            sequential[k], sequential[0],
            "ME flight {k} equals flight 0"
        );
    }
    let start = Arc::new(Barrier::new(FLIGHTS + 2));
    let stop = Arc::new(AtomicBool::new(false));
    let trouble = {
        let (start, stop) = (start.clone(), stop.clone());
        thread::spawn(move || {
            start.wait();
            me_troublemaker(&stop)
        })
    };
    let flyers: Vec<_> = (0..FLIGHTS)
        .map(|k| {
            let start = start.clone();
            thread::spawn(move || {
                start.wait();
                fly_me(k)
            })
        })
        .collect();
    start.wait();
    let parallel: Vec<Vec<u64>> = flyers.into_iter().map(|h| h.join().unwrap()).collect();
    stop.store(true, Ordering::Relaxed);
    let rounds = trouble.join().unwrap();
    for k in 0..FLIGHTS {
        assert!(
            parallel[k] == sequential[k],
            "ME flight {k} differs between parallel and sequential runs"
        );
    }
    println!(
        "{FLIGHTS} parallel ME flights bit-identical ({} values each on average); the \
         Error-state ME instance went through {rounds} fail/reset rounds",
        sequential.iter().map(|b| b.len()).sum::<usize>() / FLIGHTS
    );
}

//! Flights per second through the packaged FMU with 1, 2 and all cores: one worker thread
//! per core, each with its own FMU instance (`apogee::flight::Flyer`: restore the snapshot,
//! set the 25 Fourier coefficients, one doStep to apogee, read the summary), all flying the
//! same candidate for a fixed wall time.
//!
//! `cargo run --release --example throughput -- [--seconds S] [--repeats N] [--json PATH]`
//!
//! Cases: the default rocket (t_burn 6.16 s), and a burn 10x as long (t_burn 61.6 s)
//! - with the same propellant (a0 = m_fuel g Isp / t_burn, omega = 2 pi / t_burn): the
//!   thrust is then 339 N against a 340 N lift-off weight, so the rocket barely leaves the
//!   pad (it lifts off at 0.57 s and tips over at V0);
//! - with 10x the propellant at the default thrust (m_fuel 108.4 kg, m0 132.24 kg, same
//!   dry mass): a real 61.6 s burn, apogee about 281 km.
//!
//! Each (case, workers) point is repeated; the median and the best run are printed.

use std::sync::{Arc, Barrier};
use std::time::{Duration, Instant};

use apogee::flight::Flyer;
use apogee::fmu::{default_path, Fmu};
use apogee::formulation::{Formulation, Fourier, Vehicle};

struct Case {
    name: String,
    setup: Vec<(&'static str, f64)>,
    a0: f64,
}

/// The cases for the FMU's default vehicle `v` (the paper's).
fn cases(rtol: f64, v: &Vehicle) -> Vec<Case> {
    let two_pi = 2.0 * std::f64::consts::PI;
    let neutral = |m_fuel: f64, t_burn: f64| m_fuel * v.g * v.isp / t_burn;
    let case = |name: String, m0: f64, m_fuel: f64, t_burn: f64| {
        let a0 = neutral(m_fuel, t_burn);
        Case {
            name,
            setup: vec![
                ("rel_tol", rtol),
                ("m0", m0),
                ("m_fuel", m_fuel),
                ("t_burn", t_burn),
                ("a0", a0),
                ("omega", two_pi / t_burn),
            ],
            a0,
        }
    };
    let long = 10.0 * v.t_burn;
    vec![
        case(
            format!("default (t_burn {} s)", v.t_burn),
            v.m0,
            v.m_fuel,
            v.t_burn,
        ),
        case(
            format!("t_burn {long} s, same propellant"),
            v.m0,
            v.m_fuel,
            long,
        ),
        // Same dry mass, 10x the propellant.
        case(
            format!("t_burn {long} s, 10x propellant"),
            v.m0 + 9.0 * v.m_fuel,
            10.0 * v.m_fuel,
            long,
        ),
    ]
}

/// The Fourier coefficients an optimizer sets per candidate: a0 and every a[i], b[i] the
/// FMU holds.
fn fourier(fmu: &Fmu, a0: f64) -> (Vec<u32>, Vec<f64>) {
    let vehicle = Vehicle::from_defaults(fmu.variables()).expect("the FMU's default vehicle");
    let names = Fourier::new(vehicle, fmu.sizes().harmonics, false, None).parameter_names();
    let vrs = fmu.vrs(&names).expect("Fourier variables");
    let mut values = vec![0.0; names.len()];
    values[0] = a0;
    (vrs, values)
}

/// One timed run: `workers` threads fly for `seconds`; returns (flights, wall seconds).
fn run(fmu: &Arc<Fmu>, case: &Case, workers: usize, seconds: f64) -> (u64, f64) {
    let barrier = Arc::new(Barrier::new(workers + 1));
    let (vrs, values) = fourier(fmu, case.a0);
    let handles: Vec<_> = (0..workers)
        .map(|_| {
            let (fmu, barrier) = (fmu.clone(), barrier.clone());
            let (vrs, values, setup) = (vrs.clone(), values.clone(), case.setup.clone());
            std::thread::spawn(move || {
                let mut flyer = Flyer::new(&fmu, &setup).expect("FMU flyer");
                flyer.fly(&vrs, &values).expect("flight"); // warm caches
                barrier.wait();
                let start = Instant::now();
                let limit = Duration::from_secs_f64(seconds);
                let mut n = 0u64;
                loop {
                    for _ in 0..16 {
                        std::hint::black_box(flyer.fly(&vrs, &values).expect("flight"));
                    }
                    n += 16;
                    if start.elapsed() >= limit {
                        return (n, start.elapsed().as_secs_f64());
                    }
                }
            })
        })
        .collect();
    barrier.wait();
    let results: Vec<(u64, f64)> = handles
        .into_iter()
        .map(|h| h.join().expect("worker"))
        .collect();
    let flights = results.iter().map(|r| r.0).sum();
    let wall = results.iter().map(|r| r.1).fold(0.0, f64::max);
    (flights, wall)
}

fn main() {
    let mut seconds = 1.0;
    let mut repeats = 5;
    let mut json: Option<String> = None;
    let mut rtol = 1e-10;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().unwrap_or_else(|| panic!("{a} needs a value"));
        match a.as_str() {
            "--seconds" => seconds = value().parse().expect("--seconds S"),
            "--repeats" => repeats = value().parse().expect("--repeats N"),
            "--rel-tol" => rtol = value().parse().expect("--rel-tol X"),
            "--json" => json = Some(value()),
            _ => {
                panic!("usage: throughput [--seconds S] [--repeats N] [--rel-tol X] [--json PATH]")
            }
        }
    }
    let fmu = Arc::new(Fmu::load(&default_path()).expect("load target/fmu/Rocket3DOF.fmu"));
    let cores = apogee::pool::default_workers();
    let mut worker_counts = vec![1, 2, cores];
    worker_counts.sort_unstable();
    worker_counts.dedup();

    // Parallel speed-up needs idle cores: say how busy the machine was.
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    let load: Vec<&str> = load.split_whitespace().take(3).collect();
    println!(
        "rel_tol {rtol:e}, {cores} cores, {repeats} runs of {seconds} s per point, \
         load average {}",
        load.join(" ")
    );
    println!(
        "{:<32} {:>7} {:>12} {:>16} {:>16} {:>14} {:>10}",
        "case",
        "workers",
        "apogee_m",
        "flights/s median",
        "flights/s best",
        "us/flight/worker",
        "speedup"
    );
    let mut rows = Vec::new();
    let vehicle = Vehicle::from_defaults(fmu.variables()).expect("the FMU's default vehicle");
    for case in cases(rtol, &vehicle) {
        let (vrs, values) = fourier(&fmu, case.a0);
        let summary = Flyer::new(&fmu, &case.setup)
            .and_then(|mut f| f.fly(&vrs, &values))
            .expect("flight");
        let mut single = 0.0;
        for &workers in &worker_counts {
            let mut rates: Vec<f64> = (0..repeats)
                .map(|_| {
                    let (n, wall) = run(&fmu, &case, workers, seconds);
                    n as f64 / wall
                })
                .collect();
            rates.sort_by(f64::total_cmp);
            let median = rates[rates.len() / 2];
            let best = *rates.last().expect("repeats >= 1");
            if workers == 1 {
                single = median;
            }
            let us = 1e6 * workers as f64 / median;
            println!(
                "{:<32} {:>7} {:>12.3} {:>16.0} {:>16.0} {:>14.2} {:>10.2}",
                case.name,
                workers,
                summary.apogee_m,
                median,
                best,
                us,
                median / single
            );
            rows.push(format!(
                "{{\"case\": {:?}, \"workers\": {workers}, \"cores\": {cores}, \"rel_tol\": {rtol:e}, \
                 \"apogee_m\": {}, \"t_apogee_s\": {}, \"flights_per_s_median\": {median}, \
                 \"flights_per_s_best\": {best}, \"runs\": {rates:?}, \"seconds\": {seconds}, \
                 \"load_average\": {:?}}}",
                case.name,
                summary.apogee_m,
                summary.t_apogee_s,
                load.join(" ")
            ));
        }
    }
    if let Some(path) = json {
        if let Some(dir) = std::path::Path::new(&path).parent() {
            std::fs::create_dir_all(dir).expect("create the JSON folder");
        }
        std::fs::write(&path, format!("[\n  {}\n]\n", rows.join(",\n  "))).expect("write JSON");
        println!("wrote {path}");
    }
}

//! One flight of the default rocket to apogee, timed with criterion:
//!
//! - `single_flight/fmu_in_process/<rtol>`: the packaged FMU (target/fmu/Rocket3DOF.fmu) in
//!   process through the `fmi` crate, as the optimizer drives it (`apogee::flight::Flyer`:
//!   fmi2SetFMUstate to the snapshot taken after initialization, fmi2SetReal of the 25
//!   Fourier coefficients, one fmi2DoStep to apogee, fmi2GetReal of the summary), for the
//!   FMU's `rel_tol` from 1e-4 to 1e-12;
//! - `single_flight/rust_model/<rtol>`: the same physics without FMI (the `rocket3dof-model`
//!   crate, compiled into the bench);
//! - `single_flight/fmu_in_process_sensitivities/<rtol>`: the in-process flight with
//!   `sensitivities = true`, reading the 25 gradient outputs of the Fourier coefficients in
//!   the same fmi2GetReal (the optimizer's gradient flight), at 1e-8 (the default) and 1e-10;
//! - `single_flight/rust_model_sensitivities/<rtol>`: the same without FMI;
//! - `long_burn/.../same_fuel`: the same for a burn 10x as long (t_burn 61.6 s) with the same
//!   propellant (a0 = m_fuel g Isp / t_burn, omega = 2 pi / t_burn), rel_tol 1e-10. The
//!   thrust (339 N) is then below the lift-off weight (340 N) until 0.57 s of propellant is
//!   burned, and the rocket tips over at V0 right after lift-off: almost no flight;
//! - `long_burn/.../fuel_x10`: t_burn 61.6 s with 10x the propellant (same dry mass) at the
//!   default neutral thrust: a real 61.6 s burn, apogee about 281 km.
//!
//! Run: `cargo bench --bench flight` (after `cargo build --release`, which packages the
//! FMU). Before timing it prints each case's apogee and its error against rel_tol 1e-13.
//! scripts/bench.py reads criterion's estimates from target/criterion/ for the combined
//! tables in docs/benchmarks.md. Parallel throughput: examples/throughput.rs.

use std::hint::black_box;
use std::time::Duration;

use apogee::flight::Flyer;
use apogee::fmu::{default_path, sensitivity_of, Fmu};
use apogee::formulation::{Formulation, Fourier, Vehicle};
use apogee::variables::Value;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

use rocket3dof_model::{Flight, Params};

/// Tolerances of the accuracy-versus-cost curve; 1e-8 is the FMU's default.
const RTOLS: [f64; 9] = [1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12];
/// The converged reference.
const RTOL_REF: f64 = 1e-13;
/// Longest flight asked for, s (each flight ends at apogee long before).
const T_END: f64 = 1e4;

/// Paper Table 1 with the burn stretched to `t_burn` and `fuel_factor` times the propellant
/// (same dry mass), at the neutral thrust that burns it in `t_burn`.
fn burn(t_burn: f64, fuel_factor: f64) -> Params {
    let p = Params::default();
    let m_fuel = fuel_factor * p.m_fuel;
    Params {
        m0: p.m0 + (fuel_factor - 1.0) * p.m_fuel,
        m_fuel,
        t_burn,
        a0: m_fuel * p.g * p.isp / t_burn,
        omega: 2.0 * std::f64::consts::PI / t_burn,
        end_at_apogee: true,
        ..p
    }
}

fn model_flight(p: &Params, rtol: f64) -> Flight {
    let mut f = Flight::new(p);
    f.advance(p, rtol, T_END).expect("flight");
    f
}

/// The FMU parameters an optimizer sets per candidate (a0, a[1..12], b[1..12]) and their
/// neutral values (a0 only).
fn fourier(fmu: &Fmu, a0: f64) -> (Vec<u32>, Vec<f64>) {
    let vehicle = Vehicle::from_defaults(fmu.variables()).expect("the FMU's defaults");
    let names = Fourier::new(vehicle, 12, false, None).parameter_names();
    let vrs = fmu.vrs(&names).expect("Fourier variables");
    let mut values = vec![0.0; names.len()];
    values[0] = a0;
    (vrs, values)
}

fn flyer(fmu: &Fmu, p: &Params, rtol: f64) -> Flyer {
    Flyer::new(
        fmu,
        &[
            ("rel_tol", rtol),
            ("m0", p.m0),
            ("m_fuel", p.m_fuel),
            ("t_burn", p.t_burn),
            ("a0", p.a0),
            ("omega", p.omega),
        ],
    )
    .expect("FMU flyer")
}

/// Print the apogee and the error against RTOL_REF of every case, through the FMU and the
/// pure model (they must agree: same code).
fn report_accuracy(fmu: &Fmu) {
    for (case, p, rtols) in [
        ("default", burn(6.16, 1.0), &RTOLS[..]),
        ("long_burn/same_fuel", burn(61.6, 1.0), &[1e-10][..]),
        ("long_burn/fuel_x10", burn(61.6, 10.0), &[1e-10][..]),
    ] {
        let (vrs, values) = fourier(fmu, p.a0);
        let reference = flyer(fmu, &p, RTOL_REF).fly(&vrs, &values).expect("flight");
        eprintln!(
            "{case}: reference (rel_tol {RTOL_REF:e}) apogee {:.6} m at {:.6} s",
            reference.apogee_m, reference.t_apogee_s
        );
        eprintln!("  rel_tol  fmu_apogee_m      fmu_error_m  model_error_m  rhs_evaluations");
        for &rtol in rtols {
            let s = flyer(fmu, &p, rtol).fly(&vrs, &values).expect("flight");
            let m = model_flight(&p, rtol);
            eprintln!(
                "  {rtol:<7e}  {:<16.6}  {:>10.3e}  {:>13.3e}  {:>15}",
                s.apogee_m,
                s.apogee_m - reference.apogee_m,
                m.h_max - reference.apogee_m,
                m.stats.rhs_evaluations
            );
        }
    }
}

fn benches(c: &mut Criterion) {
    let fmu = Fmu::load(&default_path()).expect("load target/fmu/Rocket3DOF.fmu");
    report_accuracy(&fmu);

    let p = burn(6.16, 1.0);
    let (vrs, values) = fourier(&fmu, p.a0);
    let mut group = c.benchmark_group("single_flight");
    for &rtol in &RTOLS {
        let id = format!("{rtol:e}");
        let mut fl = flyer(&fmu, &p, rtol);
        group.bench_function(BenchmarkId::new("fmu_in_process", &id), |b| {
            b.iter(|| fl.fly(black_box(&vrs), black_box(&values)).expect("flight"))
        });
        group.bench_function(BenchmarkId::new("rust_model", &id), |b| {
            b.iter(|| model_flight(black_box(&p), black_box(rtol)).h_max)
        });
    }
    let names: Vec<String> = Fourier::new(
        Vehicle::from_defaults(fmu.variables()).unwrap(),
        12,
        false,
        None,
    )
    .parameter_names()
    .iter()
    .map(|n| sensitivity_of(n))
    .collect();
    let gradient = fmu.vrs(&names).expect("the gradient outputs");
    for rtol in [1e-8, 1e-10] {
        let mut fl = Flyer::new(
            &fmu,
            &[
                ("rel_tol", Value::Real(rtol)),
                ("sensitivities", Value::Boolean(true)),
            ],
        )
        .expect("FMU flyer with sensitivities");
        group.bench_function(
            BenchmarkId::new("fmu_in_process_sensitivities", format!("{rtol:e}")),
            |b| {
                b.iter(|| {
                    fl.fly_reading(black_box(&vrs), black_box(&values), &gradient)
                        .expect("flight")
                })
            },
        );
        let with = Params {
            sensitivities: true,
            ..p
        };
        group.bench_function(
            BenchmarkId::new("rust_model_sensitivities", format!("{rtol:e}")),
            |b| {
                b.iter(|| {
                    let f = model_flight(black_box(&with), black_box(rtol));
                    f.outputs(&with).dh_max
                })
            },
        );
    }
    group.finish();

    let mut group = c.benchmark_group("long_burn");
    for (case, fuel_factor) in [("same_fuel", 1.0), ("fuel_x10", 10.0)] {
        let p = burn(61.6, fuel_factor);
        let (vrs, values) = fourier(&fmu, p.a0);
        let mut fl = flyer(&fmu, &p, 1e-10);
        group.bench_function(
            BenchmarkId::new(format!("fmu_in_process/{case}"), "1e-10"),
            |b| b.iter(|| fl.fly(black_box(&vrs), black_box(&values)).expect("flight")),
        );
        group.bench_function(
            BenchmarkId::new(format!("rust_model/{case}"), "1e-10"),
            |b| b.iter(|| model_flight(black_box(&p), 1e-10).h_max),
        );
    }
    group.finish();
}

criterion_group! {
    name = flight;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(50);
    targets = benches
}
criterion_main!(flight);

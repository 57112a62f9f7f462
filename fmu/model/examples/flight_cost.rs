//! Work and time of one flight of the default rocket at several tolerances (pure Rust, no
//! FMI): `cargo run --release -p rocket3dof-model --example flight_cost [-- --to-apogee]
//! [--sensitivities]` (the latter also flies every case with the forward sensitivities and
//! gives the ratio of its time to the plain flight's).
use rocket3dof_model::{Flight, Params};
use std::time::Instant;

fn main() {
    let p = Params::default();
    let end = std::env::args().any(|a| a == "--to-apogee");
    let p = Params {
        end_at_apogee: end,
        ..p
    };
    let sens = std::env::args().any(|a| a == "--sensitivities");
    let with = Params {
        sensitivities: true,
        ..p
    };
    let fly_with = |p: &Params, rtol: f64| {
        let mut f = Flight::new(p);
        f.advance(p, rtol, 1e4).unwrap();
        f
    };
    let fly = |rtol: f64| fly_with(&p, rtol);
    let time = |p: &Params, rtol: f64| {
        let n = 2000;
        let start = Instant::now();
        for _ in 0..n {
            std::hint::black_box(fly_with(p, std::hint::black_box(rtol)));
        }
        start.elapsed().as_secs_f64() / n as f64 * 1e6
    };
    let reference = fly(1e-13).h_max;
    print!("rtol    rhs_evals  steps  rejected  apogee_m          error_m    us_per_flight");
    println!(
        "{}",
        if sens {
            "  sens_steps  sens_us  ratio"
        } else {
            ""
        }
    );
    for rtol in [1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12] {
        let f = fly(rtol);
        let us = time(&p, rtol);
        print!(
            "{rtol:<7e} {:>9} {:>6} {:>9}  {:<16.6} {:>9.2e} {us:>10.1}",
            f.stats.rhs_evaluations,
            f.stats.accepted_steps,
            f.stats.rejected_steps,
            f.h_max,
            (f.h_max - reference).abs()
        );
        if sens {
            let steps = fly_with(&with, rtol).stats.accepted_steps;
            let us_with = time(&with, rtol);
            print!("  {steps:>10} {us_with:>8.1} {:>6.2}", us_with / us);
        }
        println!();
    }
}

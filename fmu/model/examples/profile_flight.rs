//! Many flights of the default rocket to apogee, for profilers:
//! `cargo run --release -p rocket3dof-model --example profile_flight -- [FLIGHTS] [RTOL]`
//! (default 20000 flights at 1e-10), for example under `perf record` or
//! `valgrind --tool=callgrind` (instruction counts, repeatable on a busy machine). With
//! `SENSITIVITIES=1` in the environment the flights carry the forward sensitivities.
use rocket3dof_model::{Flight, Params};

fn main() {
    let mut args = std::env::args().skip(1);
    let flights: usize = args.next().map_or(20_000, |a| a.parse().expect("FLIGHTS"));
    let rtol: f64 = args.next().map_or(1e-10, |a| a.parse().expect("RTOL"));
    let p = Params {
        end_at_apogee: true,
        sensitivities: std::env::var("SENSITIVITIES").is_ok_and(|v| !v.is_empty()),
        ..Params::default()
    };
    let mut total = 0.0;
    let mut rhs = 0;
    for _ in 0..flights {
        let mut f = Flight::new(&p);
        f.advance(&p, rtol, 1e4).unwrap();
        total += f.h_max;
        rhs = f.stats.rhs_evaluations;
    }
    println!(
        "{flights} flights at rel_tol {rtol:e}: mean apogee {} m, {rhs} RHS evaluations each",
        total / flights as f64
    );
}

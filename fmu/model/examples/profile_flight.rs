//! Many flights of the default rocket to apogee, for profilers:
//! `perf record cargo run --release -p rocket3dof-model --example profile_flight`.
use rocket3dof_model::{Flight, Params};

fn main() {
    let p = Params {
        end_at_apogee: true,
        ..Params::default()
    };
    let mut total = 0.0;
    for _ in 0..20_000 {
        let mut f = Flight::new(&p);
        f.advance(&p, 1e-8, 1e4).unwrap();
        total += f.h_max;
    }
    println!("{total}");
}

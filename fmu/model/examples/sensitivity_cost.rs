//! What the forward sensitivities cost per flight to apogee, for the two curves the
//! optimizer flies most: the paper's neutral series (26 lanes) and a free-formulation table
//! (61 points over 5 t_burn, as `apogee optimize --formulation free`: a boost at the peak
//! bound, a sustain until the fuel runs out near 17.5 s, zeros after; 62 lanes). For each:
//! the steps, and microseconds per flight without and with sensitivities.
//! `cargo run --release -p rocket3dof-model --example sensitivity_cost [-- FLIGHTS]`
//! (default 2000). docs/benchmarks.md gives its figures.
use rocket3dof_model::{Flight, Params, ThrustModel};
use std::time::Instant;

fn free_table() -> Params {
    let mut p = Params {
        thrust_model: ThrustModel::Table,
        table_n: 61,
        ..Params::default()
    };
    let neutral = p.a0;
    p.t_burn *= 5.0;
    for k in 0..61 {
        let t = p.t_burn * k as f64 / 60.0;
        p.table_t[k] = t;
        p.table_f[k] = match k {
            0..=3 => 2.0 * neutral,
            4 => 0.0,
            _ => 0.175 * neutral,
        };
    }
    p
}

fn main() {
    let flights: usize = std::env::args()
        .nth(1)
        .map_or(2000, |a| a.parse().expect("FLIGHTS"));
    let cases = [
        ("paper neutral series", Params::default()),
        ("free table", free_table()),
    ];
    println!("case                  steps  plain_us  sensitivities_us  ratio");
    for (name, p) in cases {
        let p = Params {
            end_at_apogee: true,
            ..p
        };
        let with = Params {
            sensitivities: true,
            ..p
        };
        let time = |p: &Params| {
            let start = Instant::now();
            for _ in 0..flights {
                let mut f = Flight::new(p);
                f.advance(p, 1e-8, 1e4).unwrap();
                std::hint::black_box(f.h_max);
            }
            start.elapsed().as_secs_f64() / flights as f64 * 1e6
        };
        let mut f = Flight::new(&with);
        f.advance(&with, 1e-8, 1e4).unwrap();
        let (plain, sens) = (time(&p), time(&with));
        println!(
            "{name:<21} {:>5}  {plain:>8.1}  {sens:>16.1}  {:>5.2}",
            f.stats.accepted_steps,
            sens / plain
        );
    }
}

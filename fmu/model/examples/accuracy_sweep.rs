//! The integrator's work and apogee error over five vehicles at several tolerances (pure
//! Rust, no FMI): `cargo run --release -p rocket3dof-model --example accuracy_sweep [--
//! RTOL ...]` (default 1e-8 1e-9 1e-10). The error is against the same vehicle at rel_tol
//! 1e-13; docs/integrator.md keeps the table this prints.
use rocket3dof_model::params::{neutral_thrust, DragModel};
use rocket3dof_model::{Flight, Params};

/// The vehicles of docs/integrator.md's accuracy table.
fn vehicles() -> Vec<(&'static str, Params)> {
    let paper = Params::default();
    let skin = Params {
        skin_friction: true,
        ..paper
    };
    let mut site = Params {
        h0: 1400.0,
        rail_length: 5.0,
        gamma0: 84f64.to_radians(),
        skin_friction: true,
        geopotential: true,
        drag_model: DragModel::MachTable,
        cd_table_n: 5,
        wind_n: 3,
        ..paper
    };
    site.cd_table_mach[..5].copy_from_slice(&[0.0, 0.8, 1.0, 1.2, 2.0]);
    site.cd_table_cd[..5].copy_from_slice(&[0.40, 0.42, 0.55, 0.50, 0.40]);
    site.wind_h[..3].copy_from_slice(&[0.0, 1000.0, 3000.0]);
    site.wind_speed[..3].copy_from_slice(&[2.0, 6.0, 15.0]);
    let mut series = paper;
    for k in 0..6 {
        let n = (k + 1) as f64;
        series.a[k] = 0.15 * paper.a0 / n;
        series.b[k] = -0.1 * paper.a0 / (n * n);
    }
    // Ten times the propellant at the same thrust: a 61.6 s burn.
    let (m_fuel, t_burn) = (10.0 * paper.m_fuel, 10.0 * paper.t_burn);
    let long = Params {
        m0: paper.dry_mass() + m_fuel,
        m_fuel,
        t_burn,
        omega: 2.0 * std::f64::consts::PI / t_burn,
        a0: neutral_thrust(m_fuel, paper.g, paper.isp, t_burn),
        ..paper
    };
    vec![
        ("the paper's rocket (neutral thrust)", paper),
        ("with skin friction", skin),
        (
            "1400 m site, 5 m rail at 84 deg, wind, CD(Mach), skin friction",
            site,
        ),
        ("a six-harmonic series", series),
        ("a 61.6 s burn of 10x the propellant", long),
    ]
}

/// One flight to apogee, with the sensitivities when `sens`.
fn fly(p: &Params, rtol: f64, sens: bool) -> Flight {
    let p = Params {
        end_at_apogee: true,
        sensitivities: sens,
        ..*p
    };
    let mut f = Flight::new(&p);
    f.advance(&p, rtol, 1e4)
        .expect("the flight reaches its apogee");
    f
}

/// The published derivatives of h_max, in one list.
fn gradient(f: &Flight, p: &Params) -> Vec<f64> {
    let g = f.outputs(p).dh_max;
    let n = if p.thrust_model == rocket3dof_model::ThrustModel::Table {
        p.table_n as usize
    } else {
        0
    };
    // a0, CD, then the rest of the thrust parameters.
    [g.a0, g.cd]
        .into_iter()
        .chain(g.a)
        .chain(g.b)
        .chain(g.table_f[..n].iter().copied())
        .collect()
}

fn main() {
    let rtols: Vec<f64> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .map(|a| a.parse().expect("RTOL"))
        .collect();
    let rtols = if rtols.is_empty() {
        vec![1e-8, 1e-9, 1e-10]
    } else {
        rtols
    };
    // `--sensitivities`: fly with them, and give the gradient's error too.
    let sens = std::env::args().any(|a| a == "--sensitivities");
    print!("vehicle | rel_tol | RHS evaluations | accepted | rejected | apogee m | error m");
    println!(
        "{}",
        if sens {
            " | thrust gradient error / largest | CD's relative error"
        } else {
            ""
        }
    );
    for (name, mut p) in vehicles() {
        if sens {
            // Off the kink: every vehicle above burns exactly its propellant by t_burn, where
            // dh_max/da0 is one-sided and which side a flight takes is rounding
            // (docs/sensitivities.md).
            p.a0 *= 0.99;
        }
        let reference = fly(&p, 1e-13, sens);
        let g_ref = gradient(&reference, &p);
        // CD's derivative on its own scale, the thrust parameters' on their largest.
        let largest = g_ref[2..]
            .iter()
            .fold(g_ref[0].abs(), |a: f64, b| a.max(b.abs()));
        for &rtol in &rtols {
            let f = fly(&p, rtol, sens);
            print!(
                "{name} | {rtol:e} | {} | {} | {} | {:.6} | {:.2e}",
                f.stats.rhs_evaluations,
                f.stats.accepted_steps,
                f.stats.rejected_steps,
                f.h_max,
                (f.h_max - reference.h_max).abs()
            );
            if sens {
                let g = gradient(&f, &p);
                let off = |i: usize| (g[i] - g_ref[i]).abs();
                let thrust = (0..g.len())
                    .filter(|&i| i != 1)
                    .fold(0.0, |a: f64, i| a.max(off(i)));
                print!(
                    " | {:.1e} | CD {:.1e}",
                    thrust / largest,
                    off(1) / g_ref[1].abs()
                );
            }
            println!();
        }
    }
}

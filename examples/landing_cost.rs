//! What a dispersion sample flown to the landing costs the model, by phase of the flight:
//! the vehicle file resolved as `apogee dispersion` resolves it, its samples drawn as
//! `--sigma thrust_scale=0.02 --sigma wind_scale=0.2 --seed 1` draws them, each flown by the
//! model itself (no FMI) from ignition to the ground.
//!
//!   cargo run --release --example landing_cost -- [VEHICLE] [SAMPLES] [NAME=VALUE ...]
//!
//! (default `examples/vehicles/kestrel-recovery.toml`, 100 samples; `NAME=VALUE` sets an FMU
//! parameter, as `--set` does). It prints the steps, rejected steps and right-hand-side
//! evaluations per sample from ignition to the apogee, from there to the last deployment and
//! from there to the ground, and the landing point of the last sample. Under `valgrind
//! --tool=callgrind` (instruction counts are repeatable on a busy machine), `PHASES=0` flies
//! each sample in one `advance`, as the FMU's doStep does.
use std::path::PathBuf;

use apogee::curves::SeriesRequest;
use apogee::dispersion::{parse_sigma, Draws};
use apogee::fmu::{default_path, Fmu};
use apogee::simulate::flight_of;
use apogee::variables::Value as HostValue;
use apogee::vehicle::{self, Overrides};
use rocket3dof_model::vars::{self, Value};
use rocket3dof_model::{AfterImpact, Flight, Params, Stats};

fn params_of(fmu: &Fmu, setup: &[(String, HostValue)]) -> Result<Params, String> {
    let mut p = Params::default();
    for (name, value) in setup {
        let scalar = vars::by_name(name).ok_or_else(|| format!("no variable {name}"))?;
        let value = match value {
            HostValue::Real(x) => Value::Real(*x),
            HostValue::Integer(x) => Value::Integer(*x),
            HostValue::Boolean(x) => Value::Boolean(*x),
            HostValue::Item(_) => {
                let (_, typed) = fmu.variables().resolve(name, value)?;
                match typed {
                    apogee::variables::Typed::Integer(x) => Value::Integer(x),
                    other => return Err(format!("{name}: {other:?}")),
                }
            }
        };
        vars::set(scalar, &mut p, value)?;
    }
    p.end_at_apogee = false;
    p.after_impact = AfterImpact::End;
    Ok(p)
}

fn minus(a: Stats, b: Stats) -> [u64; 3] {
    [
        a.accepted_steps - b.accepted_steps,
        a.rejected_steps - b.rejected_steps,
        a.rhs_evaluations - b.rhs_evaluations,
    ]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = PathBuf::from(
        args.next()
            .unwrap_or("examples/vehicles/kestrel-recovery.toml".into()),
    );
    let samples: u64 = args.next().map_or(Ok(100), |a| a.parse())?;
    let sets: Vec<String> = args.collect();
    let phases = std::env::var("PHASES").map_or(true, |v| v != "0");
    let fmu = Fmu::load(&default_path())?;
    let cli = Overrides {
        sets,
        ..Overrides::default()
    };
    let resolved = vehicle::from_args(&fmu, Some(&path), &cli, None)?;
    let (_, setup) = flight_of(&fmu, &resolved, &SeriesRequest::default(), None)?;
    let base = params_of(&fmu, &setup)?;
    let dispersed = [
        parse_sigma("thrust_scale=0.02")?,
        parse_sigma("wind_scale=0.2")?,
    ];
    let draws = Draws::new(&dispersed, &[base.thrust_scale, base.wind_scale], 1);
    let mut totals = [[0u64; 3]; 3];
    let mut last = None;
    for k in 1..=samples {
        let v = draws.values(k);
        let p = Params {
            thrust_scale: v[0],
            wind_scale: v[1],
            ..base
        };
        let mut f = Flight::new(&p);
        if phases {
            // The whole flight first, for its apogee and last deployment; then again,
            // stopped at each (a stop shortens one step).
            let mut whole = Flight::new(&p);
            whole
                .advance(&p, p.rel_tol, 1e5)
                .map_err(|e| e.to_string())?;
            let out = whole.outputs(&p);
            let last_deploy = out.t_deploy.iter().cloned().fold(out.t_apogee, f64::max);
            let mut before = f.stats;
            for (i, t) in [out.t_apogee, last_deploy, 1e5].into_iter().enumerate() {
                f.advance(&p, p.rel_tol, t).map_err(|e| e.to_string())?;
                let d = minus(f.stats, before);
                (0..3).for_each(|j| totals[i][j] += d[j]);
                before = f.stats;
            }
        } else {
            f.advance(&p, p.rel_tol, 1e5).map_err(|e| e.to_string())?;
            let d = minus(f.stats, Stats::default());
            (0..3).for_each(|j| totals[2][j] += d[j]);
        }
        last = Some(f.outputs(&p));
    }
    let n = samples.max(1) as f64;
    for (name, t) in ["to apogee", "to the last deployment", "to the ground"]
        .iter()
        .zip(totals)
    {
        println!(
            "{name:>24}: {:8.1} steps, {:6.1} rejected, {:8.1} RHS per sample",
            t[0] as f64 / n,
            t[1] as f64 / n,
            t[2] as f64 / n
        );
    }
    if let Some(o) = last {
        println!(
            "last sample: landing {:.4} m east, {:.4} m north, t_impact {:.4} s, v_impact {:.4} m/s",
            o.east, o.north, o.t_impact, o.v_impact
        );
    }
    Ok(())
}

//! `apogee`: optimize (and fly) the thrust profile of the paper's sounding rocket through
//! the Rocket3DOF FMU. This file only parses, calls the library and prints.

mod cli;

use std::sync::Arc;

use apogee::curves::SeriesRequest;
use apogee::fmu::Fmu;
use apogee::optimize::{self, Options};
use apogee::pool::default_workers;
use apogee::problem::{Offer, Problem, Request};
use apogee::{checks, curves, dispersion, fit, output::write_json, report, simulate, vehicle};
use clap::Parser;
use cli::{Cli, Command, DispersionArgs, FitArgs, OptimizeArgs, SimulateArgs, VehicleArgs};

fn main() {
    if let Err(e) = run(Cli::parse()) {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn run(cli: Cli) -> Result<(), String> {
    // Without --fmu, the FMU built into the binary: an installed apogee has no build tree.
    let fmu = match &cli.fmu {
        Some(path) => Fmu::load(path),
        None => Fmu::embedded(),
    };
    let fmu = Arc::new(fmu.map_err(|e| e.to_string())?);
    match cli.command {
        Command::Optimize(args) => optimize(fmu, args),
        Command::Simulate(args) => simulate(&fmu, &args),
        Command::Fit(args) => fit(&fmu, &args),
        Command::Dispersion(args) => dispersion(&fmu, args),
    }
}

/// The vehicle of `--vehicle`, its options and `--set`, its notes printed by `say`.
fn resolve(
    fmu: &Fmu,
    v: &VehicleArgs,
    motor: Option<vehicle::Motor>,
    say: fn(&str),
) -> Result<vehicle::Resolved, String> {
    let resolved = vehicle::from_args(fmu, v.vehicle.as_deref(), &v.overrides(), motor)?;
    resolved.notes.iter().for_each(|n| say(n));
    Ok(resolved)
}

fn to_stdout(line: &str) {
    println!("{line}");
}

fn to_stderr(line: &str) {
    eprintln!("{line}");
}

fn optimize(fmu: Arc<Fmu>, args: OptimizeArgs) -> Result<(), String> {
    let resolved = resolve(&fmu, &args.vehicle, None, to_stderr)?;
    let request = Request {
        formulation: args.formulation,
        harmonics: args.harmonics,
        half_period: args.half_period,
        peak: args.peak(),
        nodes: args.nodes,
        window: args.window,
        max_g_load: args.max_g_load,
        max_q: args.max_q,
        original: args.original.as_deref(),
    };
    let offer = Offer {
        sizes: fmu.sizes(),
        has: &|output| fmu.has(&[output]),
    };
    let problem = Problem::new(&request, resolved.vehicle, &resolved.limits, &offer)?;
    problem.notes.iter().for_each(|n| to_stderr(n));
    let opts = Options {
        workers: args.workers.unwrap_or_else(default_workers),
        starts: args.starts,
        seed: args.seed,
        original: problem.original,
        quiet: args.progress.quiet(),
        before: resolved.before,
        after: resolved.after,
        limits: problem.limits,
    };
    let form = problem.form.as_ref();
    let r = optimize::run(fmu.clone(), form, resolved.vehicle, &opts)?;
    print!("{}", report::table(&r));
    if let Some(p) = &args.output.json {
        write_json(p, &report::json(&r))?;
    }
    if let Some(dir) = args.output.dir() {
        report::write_outputs(&fmu, form, &r, dir)?;
        println!(
            "wrote thrust_curves.{{csv,svg}} and trajectories.{{csv,svg}} to {}",
            dir.display()
        );
    }
    Ok(())
}

fn simulate(fmu: &Fmu, args: &SimulateArgs) -> Result<(), String> {
    checks::interval("--dt", args.dt)?;
    let series = SeriesRequest {
        a0: args.a0,
        a: args.a.clone(),
        b: args.b.clone(),
        omega: args.omega,
        t_burn: args.t_burn,
    };
    let motor = simulate::motor(args.curve.as_deref(), &series)?;
    let resolved = resolve(fmu, &args.vehicle, motor, to_stdout)?;
    let (flight, setup) = simulate::flight_of(fmu, &resolved, &series, args.t_burn)?;
    flight.notes.iter().for_each(|n| to_stdout(n));
    let names: Vec<String> = resolved.recovery.iter().map(|r| r.name.clone()).collect();
    let (summary, landing) = simulate::fly(fmu, &setup, &names)?;
    print!("{}", simulate::report(&flight, &resolved.vehicle, &summary));
    if let Some(l) = &landing {
        print!("{}", simulate::landing_report(l));
    }
    if let Some(p) = &args.output.json {
        let j = simulate::json(&flight, &resolved.vehicle, &summary, landing.as_ref());
        write_json(p, &j)?;
    }
    if let Some(dir) = args.output.dir() {
        let samples = simulate::trajectory(fmu, &setup, args.dt)?;
        simulate::write_outputs(&flight, &samples, dir)?;
    }
    Ok(())
}

fn fit(fmu: &Fmu, args: &FitArgs) -> Result<(), String> {
    let curve = curves::load(&args.file)?;
    let opts = fit::Options {
        harmonics: args.harmonics,
        omega: args.omega,
        omega_min: args.omega_min,
        omega_max: args.omega_max,
        max_coefficient: args.max_coefficient,
        uniform: args.uniform,
    };
    let outcome = fit::run(&curve, &opts)?;
    print!("{}", fit::report(&curve, &outcome, args.max_coefficient));
    let max = fmu.sizes().harmonics;
    if args.harmonics > max {
        eprintln!("warning: the FMU's series holds {max} harmonics; this fit cannot be flown");
    }
    if let Some(dir) = &args.out {
        fit::write_outputs(&curve, &outcome, dir)?;
    }
    Ok(())
}

fn dispersion(fmu: &Arc<Fmu>, args: DispersionArgs) -> Result<(), String> {
    let resolved = resolve(fmu, &args.vehicle, None, to_stdout)?;
    let (flight, base) = simulate::flight_of(fmu, &resolved, &SeriesRequest::default(), None)?;
    flight.notes.iter().for_each(|n| to_stdout(n));
    let plan = dispersion::Plan {
        base,
        sigma: args.sigma,
        uniform: args.uniform,
        samples: args.samples,
        seed: args.seed,
        from_csv: args.from_csv,
        resume: args.resume,
        site: resolved.site,
    };
    let json = args.output.json.clone();
    let files = dispersion::Files::new(args.output.dir(), args.csv, json);
    let quiet = args.progress.quiet();
    dispersion::stop_on_ctrl_c()?;
    let workers = args.workers.unwrap_or_else(default_workers);
    match dispersion::campaign(fmu, &plan, workers, quiet, &files, &dispersion::STOP)? {
        dispersion::Ended::Done(summary) => print!("{summary}"),
        dispersion::Ended::Interrupted {
            written,
            total,
            csv,
        } => {
            match csv {
                Some(csv) => eprintln!(
                    "interrupted: {written} of {total} samples written to {} (the header and \
                     complete rows; no JSON or plots yet). To fly the other {}, run the same \
                     command with --resume:\n  {}",
                    csv.display(),
                    total - written,
                    dispersion::resume_command(std::env::args())
                ),
                None => eprintln!(
                    "interrupted: {written} of {total} samples flown, nothing written \
                     (--no-out)"
                ),
            }
            std::process::exit(130);
        }
    }
    Ok(())
}

//! `apogee`: optimize (and fly) the thrust profile of the paper's sounding rocket through
//! the Rocket3DOF FMU.

mod cli;

use std::sync::Arc;

use apogee::curves::SeriesRequest;
use apogee::fmu::Fmu;
use apogee::formulation::{DualThrust, Formulation, Fourier, FreeTable, COEFFICIENT_BOUND};
use apogee::optimize::{self, Options, PathLimits};
use apogee::simulate;
use apogee::vehicle::{self, Motor};
use apogee::{checks, curves, dispersion, fit, output::write_json, report};
use clap::Parser;
use cli::{Cli, Command, DispersionArgs, FitArgs, Form, OptimizeArgs, SimulateArgs};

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

fn optimize(fmu: Arc<Fmu>, args: OptimizeArgs) -> Result<(), String> {
    let v = &args.vehicle;
    let resolved = vehicle::from_args(&fmu, v.vehicle.as_deref(), &v.overrides(), None)?;
    resolved.notes.iter().for_each(|n| eprintln!("{n}"));
    let vehicle = resolved.vehicle;
    let neutral = vehicle.neutral_thrust();
    let file_peak = resolved.limits.peak_thrust;
    let (peak, what) = match (args.no_peak, args.peak_thrust, args.peak_ratio, file_peak) {
        (true, ..) => (None, String::new()),
        (_, Some(p), ..) => (Some(p), format!("--peak-thrust {p}")),
        (_, _, Some(r), _) => (Some(r * neutral), format!("--peak-ratio {r}")),
        (_, _, _, Some(p)) => (Some(p), "the vehicle file's [limits] peak_thrust".into()),
        _ => (Some(2.0 * neutral), "the default peak ratio 2".into()),
    };
    checks::harmonics(args.harmonics, fmu.sizes())?;
    checks::within("--nodes", args.nodes, 3, fmu.sizes().table_points)?;
    checks::positive("--window", Some(args.window))?;
    let window = match args.formulation {
        Form::Fourier => Some(vehicle.t_burn),
        Form::Free => Some(args.window * vehicle.t_burn),
        Form::DualThrust => None, // its sustain lasts as long as it needs
    };
    if let (Some(p), Some(w)) = (peak, window) {
        checks::peak(&what, p, vehicle.impulse(), w)?;
    }
    let limits = PathLimits {
        max_g_load: args.max_g_load.or(resolved.limits.max_g_load),
        max_q_pa: args.max_q.or(resolved.limits.max_q),
    };
    for (what, x, output) in [
        ("--max-g-load", limits.max_g_load, "g_load_max"),
        ("--max-q", limits.max_q_pa, "q_max"),
    ] {
        checks::positive(what, x)?;
        if x.is_some() && !fmu.has(&[output]) {
            return Err(format!(
                "{what} needs the FMU output {output}, which this FMU lacks"
            ));
        }
    }
    let bounded = peak.unwrap_or(COEFFICIENT_BOUND);
    let fourier = Fourier::new(vehicle, args.harmonics, args.half_period, peak);
    // The vehicle's motor gives the propellant, Isp and burn; stage 1 starts from the
    // neutral curve unless --original says otherwise.
    let original = match (&args.original, args.formulation) {
        (Some(_), Form::Free | Form::DualThrust) => {
            return Err("--original applies to --formulation fourier".into())
        }
        (Some(path), _) => Some(fit_original(&fourier, &curves::load(path)?)?),
        (None, _) => None,
    };
    let form: Box<dyn Formulation> = match args.formulation {
        Form::Fourier => Box::new(fourier),
        Form::Free => Box::new(FreeTable {
            vehicle,
            nodes: args.nodes,
            window: args.window * vehicle.t_burn,
            peak: bounded,
        }),
        Form::DualThrust => Box::new(DualThrust {
            vehicle,
            peak: bounded,
        }),
    };
    let cores = || std::thread::available_parallelism().map_or(1, |n| n.get());
    let opts = Options {
        workers: args.workers.unwrap_or_else(cores),
        starts: args.starts,
        seed: args.seed,
        original,
        quiet: args.quiet || !std::io::IsTerminal::is_terminal(&std::io::stderr()),
        before: resolved.before.clone(),
        after: resolved.after.clone(),
        limits,
    };
    let r = optimize::run(fmu.clone(), form.as_ref(), vehicle, &opts)?;
    print!("{}", report::table(&r));
    if let Some(p) = &args.json {
        write_json(p, &report::json(&r))?;
    }
    if !args.no_out {
        report::write_outputs(&fmu, form.as_ref(), &r, &args.out)?;
        println!(
            "wrote thrust_curves.{{csv,svg}} and trajectories.{{csv,svg}} to {}",
            args.out.display()
        );
    }
    Ok(())
}

/// The original curve's Fourier fit, said on standard error.
fn fit_original(fourier: &Fourier, curve: &curves::Curve) -> Result<Vec<f64>, String> {
    let (z, fit) = fourier.fit(&curve.points)?;
    eprintln!(
        "original curve {}: {} points fitted by {} harmonics, RMS residual {:.1} N",
        curve.name,
        curve.points.len(),
        fourier.harmonics,
        fit.rms
    );
    Ok(z)
}

fn simulate(fmu: &Fmu, args: &SimulateArgs) -> Result<(), String> {
    if args.dt.is_nan() || args.dt <= 0.0 {
        return Err(format!("--dt {} must be positive", args.dt));
    }
    let series = SeriesRequest {
        a0: args.a0,
        a: args.a.clone(),
        b: args.b.clone(),
        omega: args.omega,
        t_burn: args.t_burn,
    };
    let given = args.a0.is_some() || !args.a.is_empty() || !args.b.is_empty();
    let motor = match &args.curve {
        Some(path) => Some(Motor::Table(curves::load(path)?)),
        None if given || args.omega.is_some() => Some(Motor::Series(series.clone())),
        None => None,
    };
    let v = &args.vehicle;
    let resolved = vehicle::from_args(fmu, v.vehicle.as_deref(), &v.overrides(), motor)?;
    resolved.notes.iter().for_each(|n| println!("{n}"));
    let vehicle = resolved.vehicle;
    let (flight, setup) = simulate::flight_of(fmu, &resolved, &series, args.t_burn)?;
    flight.notes.iter().for_each(|note| println!("{note}"));
    let names: Vec<String> = resolved.recovery.iter().map(|r| r.name.clone()).collect();
    let (summary, landing) = simulate::fly(fmu, &setup, &names)?;
    print!("{}", simulate::report(&flight, &vehicle, &summary));
    if let Some(l) = &landing {
        print!("{}", simulate::landing_report(l));
    }
    if let Some(p) = &args.json {
        let mut j = simulate::json(&flight, &vehicle, &summary);
        if let Some(map) = j.as_object_mut() {
            map.extend(simulate::landing_json(landing.as_ref()));
        }
        write_json(p, &j)?;
    }
    if let Some(dir) = &args.out {
        // With recovery devices the trajectory goes on to the landing.
        let to_ground = simulate::has_recovery(&setup);
        let mut flyer = apogee::flight::Flyer::new(fmu, &setup).map_err(|e| e.to_string())?;
        let samples = flyer
            .trajectory(&[], &[], args.dt, to_ground)
            .map_err(|e| e.to_string())?;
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
    let cores = || std::thread::available_parallelism().map_or(1, |n| n.get());
    let v = &args.vehicle;
    let resolved = vehicle::from_args(fmu, v.vehicle.as_deref(), &v.overrides(), None)?;
    resolved.notes.iter().for_each(|n| println!("{n}"));
    let (flight, base) = simulate::flight_of(fmu, &resolved, &SeriesRequest::default(), None)?;
    flight.notes.iter().for_each(|note| println!("{note}"));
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
    let out = if args.no_out {
        dispersion::Files {
            csv: None,
            json: args.json,
            plots: None,
        }
    } else {
        dispersion::Files {
            csv: Some(args.csv.unwrap_or_else(|| args.out.join("dispersion.csv"))),
            json: Some(
                args.json
                    .unwrap_or_else(|| args.out.join("dispersion.json")),
            ),
            plots: Some(args.out),
        }
    };
    let quiet = args.quiet || !std::io::IsTerminal::is_terminal(&std::io::stderr());
    dispersion::stop_on_ctrl_c()?;
    let workers = args.workers.unwrap_or_else(cores);
    match dispersion::campaign(fmu, &plan, workers, quiet, &out, &dispersion::STOP)? {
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
                    resume_command()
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

/// This command line with `--resume` (shell-quoted where needed).
fn resume_command() -> String {
    let quote = |a: String| {
        let plain = |c: char| c.is_ascii_alphanumeric() || "-_./=,:+@%".contains(c);
        if !a.is_empty() && a.chars().all(plain) {
            a
        } else {
            format!("'{}'", a.replace('\'', "'\\''"))
        }
    };
    let mut words: Vec<String> = std::env::args().map(quote).collect();
    if !words.iter().any(|w| w == "--resume") {
        words.push("--resume".into());
    }
    words.join(" ")
}

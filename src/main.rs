//! `apogee`: optimize (and fly) the thrust profile of the paper's sounding rocket through
//! the Rocket3DOF FMU.

mod cli;

use std::sync::Arc;

use apogee::fmu::{self, default_path, Fmu};
use apogee::formulation::{
    DualThrust, Formulation, Fourier, FreeTable, Vehicle, COEFFICIENT_BOUND,
};
use apogee::optimize::{self, Options};
use apogee::simulate::{self, SeriesRequest};
use apogee::{curves, dispersion, fit, output::write_json, report};
use clap::Parser;
use cli::{Cli, Command, DispersionArgs, FitArgs, Form, OptimizeArgs, SimulateArgs};

fn main() {
    if let Err(e) = run(Cli::parse()) {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn run(cli: Cli) -> Result<(), String> {
    let path = cli.fmu.unwrap_or_else(default_path);
    let fmu = Arc::new(Fmu::load(&path).map_err(|e| e.to_string())?);
    let defaults = Vehicle::from_defaults(fmu.variables())?;
    match cli.command {
        Command::Optimize(args) => optimize(fmu, defaults, args),
        Command::Simulate(args) => simulate(&fmu, defaults, &args),
        Command::Fit(args) => fit(&fmu, &args),
        Command::Dispersion(args) => dispersion(&fmu, args),
    }
}

fn optimize(fmu: Arc<Fmu>, vehicle: Vehicle, args: OptimizeArgs) -> Result<(), String> {
    let neutral = vehicle.neutral_thrust();
    let peak = (!args.no_peak).then(|| args.peak_thrust.unwrap_or(args.peak_ratio * neutral));
    let bounded = peak.unwrap_or(COEFFICIENT_BOUND);
    let fourier = Fourier::new(vehicle, args.harmonics, args.half_period, peak);
    let mut original = None;
    if let Some(path) = &args.original {
        if !matches!(args.formulation, Form::Fourier) {
            return Err("--original applies to --formulation fourier".into());
        }
        let curve = curves::load(path)?;
        let (z, fit) = fourier.fit(&curve.points)?;
        eprintln!(
            "original curve {}: {} points fitted by {} harmonics, RMS residual {:.1} N",
            path.display(),
            curve.points.len(),
            args.harmonics,
            fit.rms
        );
        original = Some(z);
    }
    let form: Box<dyn Formulation> = match args.formulation {
        Form::Fourier => Box::new(fourier),
        Form::Free => Box::new(FreeTable {
            vehicle,
            nodes: args.nodes.clamp(3, fmu.sizes().table_points),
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

fn simulate(fmu: &Fmu, defaults: Vehicle, args: &SimulateArgs) -> Result<(), String> {
    if args.dt.is_nan() || args.dt <= 0.0 {
        return Err(format!("--dt {} must be positive", args.dt));
    }
    let v = &args.vehicle;
    let vehicle = Vehicle {
        m0: v.m0.unwrap_or(defaults.m0),
        m_fuel: v.m_fuel.unwrap_or(defaults.m_fuel),
        isp: v.isp.unwrap_or(defaults.isp),
        ..defaults
    };
    let flight = match &args.curve {
        Some(path) => {
            simulate::table_flight(curves::load(path)?, args.t_burn, &vehicle, fmu.sizes())?
        }
        None => {
            let request = SeriesRequest {
                a0: args.a0,
                a: args.a.clone(),
                b: args.b.clone(),
                omega: args.omega,
                t_burn: args.t_burn,
            };
            simulate::series_flight(&request, &vehicle, fmu.sizes())?
        }
    };
    flight.notes.iter().for_each(|note| println!("{note}"));
    let rail = v.rail_length.or_else(|| {
        let (rail, note) = simulate::launch_rail(&flight, &vehicle)?;
        println!("{note}");
        Some(rail)
    });
    let setup = flight.fmu_setup(&vehicle, rail);
    let summary = fmu::fly(fmu, &setup).map_err(|e| e.to_string())?;
    print!("{}", simulate::report(&flight, &vehicle, &summary));
    if let Some(p) = &args.json {
        write_json(p, &simulate::json(&flight, &vehicle, &summary))?;
    }
    if let Some(dir) = &args.out {
        let samples = fmu::trajectory(fmu, &setup, &[], &[], args.dt).map_err(|e| e.to_string())?;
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
    let plan = dispersion::Plan {
        base: Vec::new(),
        sigma: args.sigma,
        uniform: args.uniform,
        samples: args.samples,
        seed: args.seed,
        from_csv: args.from_csv,
    };
    let out = dispersion::Files {
        csv: args.csv.unwrap_or_else(|| args.out.join("dispersion.csv")),
        json: args
            .json
            .unwrap_or_else(|| args.out.join("dispersion.json")),
        plots: args.out,
    };
    let quiet = args.quiet || !std::io::IsTerminal::is_terminal(&std::io::stderr());
    let summary =
        dispersion::campaign(fmu, &plan, args.workers.unwrap_or_else(cores), quiet, &out)?;
    print!("{summary}");
    Ok(())
}

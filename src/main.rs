//! `apogee`: optimize (and fly) the thrust profile of the paper's sounding rocket through
//! the Rocket3DOF FMU.

use std::path::PathBuf;
use std::sync::Arc;

use apogee::fmu::{default_path, Flyer, Fmu};
use apogee::formulation::{DualThrust, Formulation, FreeTable, Fourier, Vehicle, COEFFICIENT_BOUND};
use apogee::optimize::{self, Options};
use apogee::report;
use clap::{Parser, Subcommand, ValueEnum};

#[derive(Parser)]
#[command(version, about)]
struct Cli {
    /// The FMU to drive (default: the one this build packaged).
    #[arg(long, global = true)]
    fmu: Option<PathBuf>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum Form {
    Fourier,
    Free,
    DualThrust,
}

#[derive(Subcommand)]
enum Command {
    /// Maximize apogee with the fuel mass fixed (the paper's section 2.4, and beyond).
    Optimize {
        #[arg(long, value_enum, default_value = "fourier")]
        formulation: Form,
        /// Harmonics of the Fourier series.
        #[arg(long, default_value_t = 6)]
        harmonics: usize,
        /// Fourier fundamental pi / t_burn instead of 2 pi / t_burn.
        #[arg(long)]
        half_period: bool,
        /// Peak thrust bound as a multiple of the neutral thrust (the paper's case: 2).
        #[arg(long, default_value_t = 2.0, conflicts_with_all = ["peak_thrust", "no_peak"])]
        peak_ratio: f64,
        /// Peak thrust bound, N.
        #[arg(long)]
        peak_thrust: Option<f64>,
        /// No peak bound beyond the coefficient bounds (+-1e5 N).
        #[arg(long)]
        no_peak: bool,
        /// Nodes of the free thrust table.
        #[arg(long, default_value_t = 61)]
        nodes: usize,
        /// Window of the free thrust table, as a multiple of t_burn.
        #[arg(long, default_value_t = 5.0)]
        window: f64,
        /// Starting points of the global stage.
        #[arg(long, default_value_t = 12)]
        starts: usize,
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Worker threads, each with its own FMU instance (default: all cores).
        #[arg(long)]
        workers: Option<usize>,
        /// Write the results as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
        /// Write CSV of the thrust curves and trajectories here.
        #[arg(long)]
        out: Option<PathBuf>,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
    },
}

fn main() {
    if let Err(e) = run(Cli::parse()) {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn run(cli: Cli) -> Result<(), String> {
    let path = cli.fmu.unwrap_or_else(default_path);
    let fmu = Arc::new(Fmu::load(&path).map_err(|e| e.to_string())?);
    match cli.command {
        Command::Optimize {
            formulation,
            harmonics,
            half_period,
            peak_ratio,
            peak_thrust,
            no_peak,
            nodes,
            window,
            starts,
            seed,
            workers,
            json,
            out,
            quiet,
        } => {
            let vehicle = Vehicle::PAPER;
            let peak = if no_peak {
                None
            } else {
                Some(peak_thrust.unwrap_or(peak_ratio * vehicle.neutral_thrust()))
            };
            let bounded = peak.unwrap_or(COEFFICIENT_BOUND);
            let form: Box<dyn Formulation> = match formulation {
                Form::Fourier => Box::new(Fourier::new(vehicle, harmonics, half_period, peak)),
                Form::Free => Box::new(FreeTable {
                    vehicle,
                    nodes: nodes.clamp(3, 64),
                    window: window * vehicle.t_burn,
                    peak: bounded,
                }),
                Form::DualThrust => Box::new(DualThrust {
                    vehicle,
                    peak: bounded,
                }),
            };
            let workers = workers.unwrap_or_else(|| {
                std::thread::available_parallelism().map_or(1, |n| n.get())
            });
            let opts = Options {
                workers,
                starts,
                seed,
                original: None,
                quiet: quiet || !std::io::IsTerminal::is_terminal(&std::io::stderr()),
            };
            let r = optimize::run(fmu.clone(), form.as_ref(), vehicle, &opts)?;
            print!("{}", report::table(&r));
            if let Some(p) = json {
                let text = serde_json::to_string_pretty(&report::json(&r)).expect("JSON");
                std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))?;
            }
            if let Some(dir) = out {
                std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
                report::write_curves_csv(&r, &dir).map_err(|e| e.to_string())?;
                let pairs: Vec<(String, f64)> = form.setup();
                let setup: Vec<(&str, f64)> = pairs.iter().map(|(n, v)| (n.as_str(), *v)).collect();
                let mut flyer = Flyer::new(&fmu, &setup).map_err(|e| e.to_string())?;
                let vrs: Vec<u32> = form
                    .parameter_names()
                    .iter()
                    .map(|n| fmu.vr(n))
                    .collect::<Result<_, _>>()
                    .map_err(|e| e.to_string())?;
                let mut csv = String::from("stage,t_s,h_m,r_m,V_mps,m_kg,F_N\n");
                for st in r.stages.iter().skip(1) {
                    let traj = flyer
                        .trajectory(&vrs, &form.parameters(&st.z), 0.05, false)
                        .map_err(|e| e.to_string())?;
                    for s in traj {
                        csv.push_str(&format!(
                            "{},{},{},{},{},{},{}\n",
                            st.name, s.t, s.h, s.r, s.v, s.m, s.f
                        ));
                    }
                }
                std::fs::write(dir.join("trajectories.csv"), csv).map_err(|e| e.to_string())?;
            }
            Ok(())
        }
    }
}

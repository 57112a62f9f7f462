//! The command line of `apogee` (compiled into the binary only: `mod cli` in src/main.rs).

use std::path::{Path, PathBuf};

use apogee::formulation::COEFFICIENT_BOUND;
use apogee::problem::{Form, PeakOptions};
use clap::{Args, Parser, Subcommand};

#[derive(Parser)]
#[command(version, about)]
pub struct Cli {
    /// The FMU to drive, any FMI 2.0 build of Rocket3DOF (default: the one built into this
    /// binary).
    #[arg(long, global = true)]
    pub fmu: Option<PathBuf>,
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Maximize apogee with the fuel mass fixed (the paper's section 2.4, and beyond).
    Optimize(OptimizeArgs),
    /// Fly one thrust curve: Fourier coefficients, a table (CSV) or a RASP .eng motor.
    Simulate(SimulateArgs),
    /// Fit a Fourier series to a tabulated curve by nonlinear least squares (the paper's Fig. 5).
    Fit(FitArgs),
    /// Monte Carlo dispersion campaign: fly the vehicle many times, some Real parameters drawn
    /// from their uncertainties (or given in a CSV), each flight to ground impact.
    Dispersion(DispersionArgs),
}

#[derive(Args)]
#[command(
    mut_arg("json", |a| a.help(
        "The statistics as JSON (default: OUT/dispersion.json; with --no-out, only if given)"
    )),
    mut_arg("out", |a| a.default_value("target/dispersion").help(
        "Plots (apogee_histogram.svg, impact_points.svg), the maps of the landing zone \
         (landing.kml, landing.geojson) for a site with a latitude and longitude, and the CSV \
         and JSON by default"
    )),
    mut_arg("no_out", |a| a.help(
        "Write no CSV, plots or maps (and no JSON unless --json is given): the summary only"
    )),
)]
pub struct DispersionArgs {
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Flights to draw.
    #[arg(long, default_value_t = 1000, conflicts_with = "from_csv")]
    pub samples: usize,
    /// Seed of the draws (the same seed gives the same samples, whatever --workers).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// A normal one-sigma on a Real FMU parameter, in its unit: NAME=VALUE (repeatable).
    #[arg(long, value_name = "NAME=VALUE")]
    pub sigma: Vec<String>,
    /// A uniform range of a Real FMU parameter: NAME=LO,HI (repeatable).
    #[arg(long, value_name = "NAME=LO,HI")]
    pub uniform: Vec<String>,
    /// Fly the samples of this CSV instead (a header of FMU parameter names, an optional
    /// `sample` column; a campaign's own CSV can be flown again).
    #[arg(long, conflicts_with_all = ["sigma", "uniform"])]
    pub from_csv: Option<PathBuf>,
    /// Worker threads, each with its own FMU instance (default: all cores).
    #[arg(long)]
    pub workers: Option<usize>,
    #[command(flatten)]
    pub output: OutputArgs,
    /// One row per sample (default: OUT/dispersion.csv).
    #[arg(long, conflicts_with = "no_out")]
    pub csv: Option<PathBuf>,
    #[command(flatten)]
    pub progress: ProgressArgs,
    /// Go on with an interrupted campaign: keep the complete rows of its CSV (checked to be
    /// this campaign's first samples) and fly only the samples missing.
    #[arg(long, conflicts_with = "no_out")]
    pub resume: bool,
}

#[derive(Args)]
#[command(
    mut_arg("json", |a| a.help("Write the results as JSON")),
    mut_arg("out", |a| a.default_value("target/optimize").help(
        "Write CSV and SVG plots of the thrust curves and trajectories here"
    )),
    mut_arg("no_out", |a| a.help("Write no CSV or plots")),
)]
pub struct OptimizeArgs {
    #[arg(long, value_enum, default_value = "fourier")]
    pub formulation: Form,
    /// Harmonics of the Fourier series (1 to what the FMU holds).
    #[arg(long, default_value_t = 6)]
    pub harmonics: usize,
    /// Fourier fundamental pi / t_burn instead of 2 pi / t_burn.
    #[arg(long)]
    pub half_period: bool,
    /// Peak thrust bound as a multiple of the neutral thrust (default 2, the paper's case,
    /// unless the vehicle file's [limits] peak_thrust says otherwise).
    #[arg(long, conflicts_with_all = ["peak_thrust", "no_peak"])]
    pub peak_ratio: Option<f64>,
    /// Peak thrust bound, N.
    #[arg(long, conflicts_with = "no_peak")]
    pub peak_thrust: Option<f64>,
    /// Path constraint: the flight's largest g-load (the FMU's g_load_max).
    #[arg(long, value_name = "G")]
    pub max_g_load: Option<f64>,
    /// Path constraint: the flight's largest dynamic pressure, Pa (the FMU's q_max).
    #[arg(long, value_name = "PA")]
    pub max_q: Option<f64>,
    /// No peak bound beyond the coefficient bounds (+-1e5 N).
    #[arg(long)]
    pub no_peak: bool,
    /// Nodes of the free thrust table.
    #[arg(long, default_value_t = 61)]
    pub nodes: usize,
    /// Window of the free thrust table, as a multiple of t_burn.
    #[arg(long, default_value_t = 5.0)]
    pub window: f64,
    /// Starting points of the global stage.
    #[arg(long, default_value_t = 6)]
    pub starts: usize,
    /// The original thrust curve (CSV table or RASP .eng), fitted by the Fourier series at
    /// the formulation's omega; stage 1 starts from it (default: the neutral curve).
    #[arg(long)]
    pub original: Option<PathBuf>,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads, each with its own FMU instance (default: all cores).
    #[arg(long)]
    pub workers: Option<usize>,
    #[command(flatten)]
    pub output: OutputArgs,
    #[command(flatten)]
    pub progress: ProgressArgs,
    #[command(flatten)]
    pub vehicle: VehicleArgs,
}

#[derive(Args)]
#[command(
    mut_arg("json", |a| a.help("Write the flight summary as JSON")),
    mut_arg("out", |a| a.help(
        "Write CSV and SVG plots of the thrust curve and trajectory here"
    )),
    mut_arg("no_out", |a| a.help("Write no CSV or plots (as without --out)")),
)]
pub struct SimulateArgs {
    /// Thrust curve file: a table (`t, F` per line, header optional) or a RASP `.eng` motor
    /// (by its extension). Without it the Fourier series of --a0, --a, --b is flown.
    #[arg(conflicts_with_all = ["a0", "a", "b", "omega"])]
    pub curve: Option<PathBuf>,
    /// Fourier constant term, N (default: the neutral thrust m_fuel g Isp / t_burn).
    #[arg(long, allow_hyphen_values = true)]
    pub a0: Option<f64>,
    /// Fourier cosine coefficients a[1], a[2], ..., N (comma separated).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub a: Vec<f64>,
    /// Fourier sine coefficients b[1], b[2], ..., N (comma separated).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub b: Vec<f64>,
    /// Fourier fundamental, rad/s (default 2 pi / t_burn).
    #[arg(long)]
    pub omega: Option<f64>,
    /// Burn window, s: thrust acts for t < t_burn (default: the paper's 6.16 s for a series,
    /// the last time of a table).
    #[arg(long)]
    pub t_burn: Option<f64>,
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Trajectory sampling interval for the CSV and plot, s.
    #[arg(long, default_value_t = 0.05)]
    pub dt: f64,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Where a subcommand's results go: a JSON file, and a folder for its other files (CSV,
/// plots, maps) unless `--no-out`. The same options of `optimize`, `simulate` and
/// `dispersion`: each says in its `#[command(mut_arg)]` what it writes and its default
/// folder (none for `simulate`). `fit` keeps its own `--out`: it writes no JSON.
#[derive(Args)]
pub struct OutputArgs {
    /// Write the results as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Write the files here.
    #[arg(long, conflicts_with = "no_out")]
    pub out: Option<PathBuf>,
    /// Write no files.
    #[arg(long)]
    pub no_out: bool,
}

impl OutputArgs {
    /// The folder of the files: none with `--no-out`, or without `--out` and a default.
    pub fn dir(&self) -> Option<&Path> {
        match self.no_out {
            true => None,
            false => self.out.as_deref(),
        }
    }
}

/// The progress bar of the subcommands that fly many times (`optimize`, `dispersion`).
#[derive(Args)]
pub struct ProgressArgs {
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

impl ProgressArgs {
    /// Whether to show no bar: asked so, or standard error is not a terminal.
    pub fn quiet(&self) -> bool {
        self.quiet || !std::io::IsTerminal::is_terminal(&std::io::stderr())
    }
}

/// What flies: the vehicle file, its overrides, and `--set`. Precedence: the FMU's defaults
/// (the paper's rocket) < the vehicle file < these options < `--set`.
#[derive(Args)]
pub struct VehicleArgs {
    /// Vehicle file (TOML, docs/vehicles.md); default: the paper's rocket
    /// (examples/vehicles/paper.toml).
    #[arg(long, value_name = "FILE")]
    pub vehicle: Option<PathBuf>,
    /// Set an FMU parameter by its modelDescription name (repeatable): a number, an
    /// integer, true/false or an enumeration item name, as the FMU declares it.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// The airframe's dry mass, kg: with a .eng motor, m0 = dry mass + the motor's total mass.
    #[arg(long, value_name = "KG")]
    pub dry_mass: Option<f64>,
    /// Propellant mass, kg (default 10.84).
    #[arg(long)]
    pub m_fuel: Option<f64>,
    /// Lift-off mass, kg (default 34.68).
    #[arg(long)]
    pub m0: Option<f64>,
    /// Specific impulse, s (default 196.5).
    #[arg(long)]
    pub isp: Option<f64>,
    /// Launch rail length, m (default: none, or 1 m when the thrust at ignition does not
    /// exceed the weight: such a curve lifts off at thrust = weight at the tiny launch speed
    /// and, without a rail, tips over at once).
    #[arg(long)]
    pub rail_length: Option<f64>,
}

#[derive(Args)]
pub struct FitArgs {
    /// The curve: a table (`t, F` per line, header optional) or a RASP `.eng` motor.
    pub file: PathBuf,
    /// Harmonics (7 gives the paper's 15 coefficients).
    #[arg(long, default_value_t = 7)]
    pub harmonics: usize,
    /// Fix omega, rad/s, instead of fitting it.
    #[arg(long, conflicts_with_all = ["omega_min", "omega_max"])]
    pub omega: Option<f64>,
    /// Lower end of the omega search, rad/s (default pi / T, T the curve's last time).
    #[arg(long)]
    pub omega_min: Option<f64>,
    /// Upper end of the omega search, rad/s (default 4 pi / T).
    #[arg(long)]
    pub omega_max: Option<f64>,
    /// Bound on every coefficient, N (the paper's). As omega falls the residual keeps
    /// falling while the coefficients grow and cancel; the bound stops that.
    #[arg(long, default_value_t = COEFFICIENT_BOUND)]
    pub max_coefficient: f64,
    /// Fit to this many evenly spaced samples of the interpolated curve instead of the
    /// file's points (which may be unevenly spaced).
    #[arg(long)]
    pub uniform: Option<usize>,
    /// Write a plot of the data and the fit (fit.svg) and fit.csv here.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

impl OptimizeArgs {
    pub fn peak(&self) -> PeakOptions {
        PeakOptions {
            no_peak: self.no_peak,
            thrust: self.peak_thrust,
            ratio: self.peak_ratio,
        }
    }
}

impl VehicleArgs {
    pub fn overrides(&self) -> apogee::vehicle::Overrides {
        apogee::vehicle::Overrides {
            m0: self.m0,
            m_fuel: self.m_fuel,
            isp: self.isp,
            dry_mass: self.dry_mass,
            rail_length: self.rail_length,
            sets: self.set.clone(),
        }
    }
}

//! The optimization problem `apogee optimize` is asked for: which formulation, the peak
//! thrust bound and where it came from, the path limits, and the original curve stage 1
//! starts from; every option checked, with the numbers, before any flight.
//!
//! The policy: an option beats the vehicle file's `[limits]`, which beats the default
//! (a peak of twice the neutral thrust, the paper's case; no path limits). A peak bound must
//! deliver the propellant's impulse within the formulation's burn window: the fixed burn
//! for `fourier`, `--window` burns for `free`; `dual-thrust` has no window (its sustain
//! lasts as long as it needs), and without a peak bound the coefficients are bounded by
//! [`COEFFICIENT_BOUND`].

use std::path::Path;

use crate::checks;
use crate::curves;
use crate::fmu::Sizes;
use crate::formulation::{DualThrust, Formulation, Fourier, FreeTable, Vehicle, COEFFICIENT_BOUND};
use crate::optimize::PathLimits;
use crate::vehicle::Limits;

/// The formulations of `--formulation`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Form {
    Fourier,
    Free,
    DualThrust,
}

/// The peak thrust bound as the options give it (clap lets at most one of them be given).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PeakOptions {
    pub no_peak: bool,
    /// `--peak-thrust`, N.
    pub thrust: Option<f64>,
    /// `--peak-ratio`, times the neutral thrust.
    pub ratio: Option<f64>,
}

/// What the command line asks for.
#[derive(Clone, Debug)]
pub struct Request<'a> {
    pub formulation: Form,
    pub harmonics: usize,
    pub half_period: bool,
    pub peak: PeakOptions,
    /// `--nodes` and `--window` of the free table.
    pub nodes: usize,
    pub window: f64,
    pub max_g_load: Option<f64>,
    pub max_q: Option<f64>,
    /// `--original`: the curve stage 1 starts from (a CSV table or a RASP `.eng` motor).
    pub original: Option<&'a Path>,
}

/// What the FMU offers the problem: the sizes of its thrust models, and whether it has an
/// output (the limits need theirs).
pub struct Offer<'a> {
    pub sizes: Sizes,
    pub has: &'a dyn Fn(&str) -> bool,
}

/// The problem, checked.
pub struct Problem {
    pub form: Box<dyn Formulation>,
    pub limits: PathLimits,
    /// The original curve in the formulation's variables (None: stage 1 starts from the
    /// neutral curve).
    pub original: Option<Vec<f64>>,
    /// What the set-up did that the user should know (standard error): the original
    /// curve's fit.
    pub notes: Vec<String>,
}

/// The peak bound, N (None: no peak bound), and the words for what set it.
pub fn peak_bound(
    options: PeakOptions,
    file_peak: Option<f64>,
    neutral: f64,
) -> (Option<f64>, String) {
    match (options, file_peak) {
        (PeakOptions { no_peak: true, .. }, _) => (None, String::new()),
        (
            PeakOptions {
                thrust: Some(p), ..
            },
            _,
        ) => (Some(p), format!("--peak-thrust {p}")),
        (PeakOptions { ratio: Some(r), .. }, _) => (Some(r * neutral), format!("--peak-ratio {r}")),
        (_, Some(p)) => (Some(p), "the vehicle file's [limits] peak_thrust".into()),
        _ => (Some(2.0 * neutral), "the default peak ratio 2".into()),
    }
}

impl Problem {
    /// The problem of `request` for `vehicle`, whose file gave the `limits`.
    pub fn new(
        request: &Request,
        vehicle: Vehicle,
        limits: &Limits,
        fmu: &Offer,
    ) -> Result<Self, String> {
        let (peak, what) = peak_bound(request.peak, limits.peak_thrust, vehicle.neutral_thrust());
        checks::harmonics(request.harmonics, fmu.sizes)?;
        checks::within("--nodes", request.nodes, 3, fmu.sizes.table_points)?;
        checks::positive("--window", Some(request.window))?;
        let window = match request.formulation {
            Form::Fourier => Some(vehicle.t_burn),
            Form::Free => Some(request.window * vehicle.t_burn),
            Form::DualThrust => None,
        };
        if let (Some(p), Some(w)) = (peak, window) {
            checks::peak(&what, p, vehicle.impulse(), w)?;
        }
        let limits = path_limits(request, limits, fmu.has)?;
        let bounded = peak.unwrap_or(COEFFICIENT_BOUND);
        let fourier = Fourier::new(vehicle, request.harmonics, request.half_period, peak);
        let (original, notes) = match (request.original, request.formulation) {
            (Some(_), Form::Free | Form::DualThrust) => {
                return Err("--original applies to --formulation fourier".into())
            }
            (Some(path), Form::Fourier) => {
                let (z, note) = fit_original(&fourier, &curves::load(path)?)?;
                (Some(z), vec![note])
            }
            (None, _) => (None, Vec::new()),
        };
        let form: Box<dyn Formulation> = match request.formulation {
            Form::Fourier => Box::new(fourier),
            Form::Free => Box::new(FreeTable {
                vehicle,
                nodes: request.nodes,
                window: request.window * vehicle.t_burn,
                peak: bounded,
            }),
            Form::DualThrust => Box::new(DualThrust {
                vehicle,
                peak: bounded,
            }),
        };
        Ok(Self {
            form,
            limits,
            original,
            notes,
        })
    }
}

/// The path limits: each option beats the vehicle file's; positive, and only on an FMU
/// with the limit's output.
fn path_limits(
    request: &Request,
    file: &Limits,
    has: &dyn Fn(&str) -> bool,
) -> Result<PathLimits, String> {
    let limits = PathLimits {
        max_g_load: request.max_g_load.or(file.max_g_load),
        max_q_pa: request.max_q.or(file.max_q),
    };
    for (what, x, output) in [
        ("--max-g-load", limits.max_g_load, "g_load_max"),
        ("--max-q", limits.max_q_pa, "q_max"),
    ] {
        checks::positive(what, x)?;
        if x.is_some() && !has(output) {
            return Err(format!(
                "{what} needs the FMU output {output}, which this FMU lacks"
            ));
        }
    }
    Ok(limits)
}

/// The original curve's Fourier fit, and what it says.
fn fit_original(fourier: &Fourier, curve: &curves::Curve) -> Result<(Vec<f64>, String), String> {
    let (z, fit) = fourier.fit(&curve.points)?;
    let note = format!(
        "original curve {}: {} points fitted by {} harmonics, RMS residual {:.1} N",
        curve.name,
        curve.points.len(),
        fourier.harmonics,
        fit.rms
    );
    Ok((z, note))
}

#[cfg(test)]
mod tests {
    use super::*;

    const SIZES: Sizes = Sizes {
        table_points: 64,
        harmonics: 12,
    };

    fn request<'a>(formulation: Form) -> Request<'a> {
        Request {
            formulation,
            harmonics: 6,
            half_period: false,
            peak: PeakOptions::default(),
            nodes: 61,
            window: 5.0,
            max_g_load: None,
            max_q: None,
            original: None,
        }
    }

    fn problem(
        request: &Request,
        limits: &Limits,
        has: &dyn Fn(&str) -> bool,
    ) -> Result<Problem, String> {
        let fmu = Offer { sizes: SIZES, has };
        Problem::new(request, Vehicle::PAPER, limits, &fmu)
    }

    fn every_output(_: &str) -> bool {
        true
    }

    #[test]
    fn an_option_beats_the_vehicle_file_which_beats_twice_the_neutral_thrust() {
        let neutral = 3400.0;
        let given = |no_peak, thrust, ratio| PeakOptions {
            no_peak,
            thrust,
            ratio,
        };
        let bound = |o, file| peak_bound(o, file, neutral);
        assert_eq!(
            bound(given(true, None, None), Some(9000.0)),
            (None, String::new())
        );
        assert_eq!(
            bound(given(false, Some(8000.0), None), Some(9000.0)),
            (Some(8000.0), "--peak-thrust 8000".into())
        );
        assert_eq!(
            bound(given(false, None, Some(1.5)), Some(9000.0)),
            (Some(5100.0), "--peak-ratio 1.5".into())
        );
        assert_eq!(
            bound(PeakOptions::default(), Some(9000.0)),
            (
                Some(9000.0),
                "the vehicle file's [limits] peak_thrust".into()
            )
        );
        assert_eq!(
            bound(PeakOptions::default(), None),
            (Some(6800.0), "the default peak ratio 2".into())
        );
    }

    #[test]
    fn a_peak_bound_must_deliver_the_impulse_within_the_formulations_window() {
        // The paper's impulse, 20 889 N s, needs 3391 N over its 6.16 s burn, but only a
        // fifth of that over the free table's five burns; dual-thrust has no window.
        let mut r = request(Form::Fourier);
        r.peak.thrust = Some(3000.0);
        let e = problem(&r, &Limits::default(), &every_output)
            .err()
            .unwrap();
        assert!(
            e.starts_with("--peak-thrust 3000: a peak of 3000.0 N cannot deliver"),
            "{e}"
        );
        assert!(e.contains("within the 6.16 s burn"), "{e}");
        r.formulation = Form::Free;
        assert_eq!(
            problem(&r, &Limits::default(), &every_output)
                .unwrap()
                .form
                .name(),
            "free"
        );
        r.peak.thrust = Some(600.0);
        assert!(problem(&r, &Limits::default(), &every_output).is_err());
        r.formulation = Form::DualThrust;
        let p = problem(&r, &Limits::default(), &every_output).unwrap();
        assert_eq!(p.form.name(), "dual-thrust");
        let file = Limits {
            peak_thrust: Some(-1.0),
            ..Limits::default()
        };
        let e = problem(&request(Form::Fourier), &file, &every_output)
            .err()
            .unwrap();
        assert!(
            e.contains("[limits] peak_thrust: the peak thrust -1 N must be positive"),
            "{e}"
        );
    }

    #[test]
    fn the_limits_come_from_the_options_or_the_file_and_need_the_fmus_outputs() {
        let file = Limits {
            max_g_load: Some(25.0),
            max_q: Some(2e5),
            peak_thrust: None,
        };
        let mut r = request(Form::Fourier);
        r.max_g_load = Some(20.0);
        let p = problem(&r, &file, &every_output).unwrap();
        assert_eq!(
            p.limits,
            PathLimits {
                max_g_load: Some(20.0),
                max_q_pa: Some(2e5)
            }
        );
        let no_q = |name: &str| name != "q_max";
        let e = problem(&r, &file, &no_q).err().unwrap();
        assert_eq!(
            e,
            "--max-q needs the FMU output q_max, which this FMU lacks"
        );
        r.max_g_load = Some(0.0);
        let e = problem(&r, &Limits::default(), &every_output)
            .err()
            .unwrap();
        assert_eq!(e, "--max-g-load 0: must be positive");
        let p = problem(&request(Form::Fourier), &Limits::default(), &no_q).unwrap();
        assert!(!p.limits.any());
    }

    #[test]
    fn options_out_of_range_are_refused_with_the_rule() {
        let mut r = request(Form::Fourier);
        r.harmonics = 13;
        let e = problem(&r, &Limits::default(), &every_output)
            .err()
            .unwrap();
        assert_eq!(
            e,
            "--harmonics 13: the FMU's Fourier series holds 1 to 12 harmonics"
        );
        let mut r = request(Form::Free);
        r.nodes = 65;
        let e = problem(&r, &Limits::default(), &every_output)
            .err()
            .unwrap();
        assert_eq!(e, "--nodes 65: must be 3 to 64");
        let mut r = request(Form::Free);
        r.window = f64::NAN;
        assert!(problem(&r, &Limits::default(), &every_output).is_err());
    }

    #[test]
    fn an_original_curve_is_fitted_for_the_fourier_formulation_only() {
        let dir = std::env::temp_dir().join(format!("apogee-problem-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("original.csv");
        let curve: String = (0..=20)
            .map(|k| format!("{},{}\n", 0.308 * k as f64, 3391.0 + 100.0 * (k % 3) as f64))
            .collect();
        std::fs::write(&path, curve).unwrap();
        let mut r = request(Form::Free);
        r.original = Some(&path);
        let e = problem(&r, &Limits::default(), &every_output)
            .err()
            .unwrap();
        assert_eq!(e, "--original applies to --formulation fourier");
        r.formulation = Form::Fourier;
        let p = problem(&r, &Limits::default(), &every_output).unwrap();
        assert_eq!(p.original.as_ref().map(Vec::len), Some(13));
        assert!(
            p.notes[0].starts_with("original curve original: 21 points fitted by 6 harmonics"),
            "{:?}",
            p.notes
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}

//! The optimizer end to end through the packaged FMU: the paper's case (n = 6, peak 2x
//! neutral) must reproduce its +2.5 % and V shape with the constraints held; the free and
//! boost-sustain formulations must beat it.

use std::sync::Arc;

use apogee::flight::Flyer;
use apogee::fmu::{default_path, sensitivity_of, Fmu};
use apogee::formulation::{DualThrust, Formulation, Fourier, FreeTable, Vehicle};
use apogee::optimize::{run, Gradients, Options, Report, FLIGHT_RTOL};
use apogee::pool::Pool;

/// The paper's vehicle: the packaged FMU's defaults.
fn paper() -> Vehicle {
    let fmu = Fmu::load(&default_path()).unwrap();
    Vehicle::from_defaults(fmu.variables()).unwrap()
}

fn optimize(form: &dyn Formulation, starts: usize) -> (Arc<Fmu>, Report) {
    let fmu = Arc::new(Fmu::load(&default_path()).unwrap());
    let opts = Options {
        workers: 2,
        starts,
        seed: 7,
        original: None,
        quiet: true,
        ..Options::default()
    };
    let report = run(fmu.clone(), form, paper(), &opts).unwrap();
    (fmu, report)
}

/// Fly z again in a fresh instance at the FMU's default tolerance.
fn refly(fmu: &Fmu, form: &dyn Formulation, z: &[f64]) -> f64 {
    let vrs = fmu.vrs(&form.parameter_names()).unwrap();
    let mut flyer = Flyer::new(fmu, &form.setup()).unwrap();
    flyer.fly(&vrs, &form.parameters(z)).unwrap().apogee_m
}

#[test]
fn paper_case_reproduces_the_v_and_its_gain() {
    let v = paper();
    let neutral = v.neutral_thrust();
    let form = Fourier::new(v, 6, false, Some(2.0 * neutral));
    let (fmu, r) = optimize(&form, 3);
    let best = r.best();
    let gain = r.gain_pct(best);
    // The paper: +2.5 % over the neutral curve (9588 m vs 9351 m).
    assert!((2.0..3.0).contains(&gain), "gain {gain} %");
    // Fuel equality, measured by the FMU on the re-flown curve.
    assert!(
        (best.flight.fuel_used_kg - v.m_fuel).abs() < 1e-6,
        "{}",
        best.flight.fuel_used_kg
    );
    // Thrust >= 0 and <= the peak on a grid ten times finer than the constraint grid.
    let fine = 10 * form.grid;
    let thrust: Vec<f64> = (0..=fine)
        .map(|k| form.thrust(&best.z, v.t_burn * k as f64 / fine as f64))
        .collect();
    let (min, max) = thrust
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &f| (a.min(f), b.max(f)));
    assert!(min >= -1e-6, "min thrust {min}");
    assert!(max <= 2.0 * neutral + 1e-6, "peak {max}");
    // The V: at the peak at both ends, down to (near) zero in the middle third of the burn
    // and low there on average (the bottom of the V is a Fourier-rippled low sustain).
    let third: Vec<f64> = thrust[fine / 3..2 * fine / 3].to_vec();
    let lowest = third.iter().cloned().fold(f64::MAX, f64::min);
    let mean = third.iter().sum::<f64>() / third.len() as f64;
    assert!(
        lowest < 0.02 * neutral,
        "the V reaches (near) zero: {lowest}"
    );
    assert!(mean < 0.5 * neutral, "the middle third is low: {mean}");
    assert!(thrust[0] > 1.9 * neutral && thrust[fine] > 1.9 * neutral);
    // The reported apogee is what the FMU flies at its default tolerance.
    assert!((refly(&fmu, &form, &best.z) - best.flight.apogee_m).abs() < 1e-3);
}

#[test]
fn free_timing_and_boost_sustain_beat_the_fourier_v() {
    let v = paper();
    let peak = 2.0 * v.neutral_thrust();
    let free = FreeTable {
        vehicle: v,
        nodes: 41,
        window: 4.0 * v.t_burn,
        peak,
    };
    let (_, rf) = optimize(&free, 1);
    let dual = DualThrust { vehicle: v, peak };
    let (_, rd) = optimize(&dual, 3);
    let (gf, gd) = (rf.gain_pct(rf.best()), rd.gain_pct(rd.best()));
    // The free table takes the FMU's gradients; the boost-sustain motor moves table times,
    // which have none: central differences.
    assert_eq!(rf.gradients, Gradients::Fmu);
    assert!(rf.gradient_flights > 0 && rf.gradient_flights < rf.total_flights);
    assert!(
        rd.gradients.reason().unwrap().contains("table_t"),
        "{:?}",
        rd.gradients
    );
    assert_eq!(rd.gradient_flights, 0);
    // Goddard's problem: several percent above the V's +2.5 %.
    assert!(gf > 4.5, "free: {gf} %");
    assert!(gd > 4.5, "dual-thrust: {gd} %");
    for r in [&rf, &rd] {
        let b = r.best();
        assert!((b.flight.fuel_used_kg - v.m_fuel).abs() < 1e-6);
        assert!(b.min_thrust_n >= -1e-6 && b.peak_thrust_n <= peak + 1e-6);
        assert!(
            b.burnout_s > v.t_burn,
            "burn timing is free: {}",
            b.burnout_s
        );
    }
}

/// Residuals of Goddard's singular-arc condition D (1 + V/c) = m g along the sustain arc of
/// the boost-sustain optimum (printed for docs/optimizer.md; asserted loosely: a constant sustain
/// can only follow the singular arc on average).
#[test]
fn boost_sustain_optimum_sits_near_goddards_singular_arc() {
    let v = paper();
    let peak = 2.0 * v.neutral_thrust();
    let dual = DualThrust { vehicle: v, peak };
    let (fmu, r) = optimize(&dual, 3);
    let best = r.best();
    let vrs = fmu.vrs(&dual.parameter_names()).unwrap();
    let mut flyer = Flyer::new(&fmu, &dual.setup()).unwrap();
    let traj = flyer
        .trajectory(&vrs, &dual.parameters(&best.z), 0.01, false)
        .unwrap();
    let res = apogee::goddard::singular_arc_residuals(&traj, v.g * v.isp, v.g, 1.0, 0.99 * peak);
    assert!(res.len() > 100, "a sustain arc of {} samples", res.len());
    let mean = res.iter().sum::<f64>() / res.len() as f64;
    let worst = res.iter().fold(0.0_f64, |m, r| m.max(r.abs()));
    println!(
        "singular-arc residual: mean {mean:+.4}, max |r| {worst:.4} over {} samples",
        res.len()
    );
    assert!(mean.abs() < 0.01, "mean residual {mean}");
    assert!(worst < 0.05, "largest residual {worst}");
}

/// Fly a thrust table given by its exact breakpoints (steps as two points at one time)
/// through the FMU's table model, in a fresh instance at the FMU's default tolerance.
fn fly_breakpoints(fmu: &Fmu, points: &[(f64, f64)]) -> apogee::flight::FlightSummary {
    let table = apogee::curves::flyable(points);
    let mut setup = apogee::formulation::table_model(table.len());
    let t_end = table[table.len() - 1].0;
    setup.push(("t_burn".into(), (t_end + 1.0).into()));
    for (k, (t, f)) in table.iter().enumerate() {
        setup.push((format!("table_t[{}]", k + 1), (*t).into()));
        setup.push((format!("table_F[{}]", k + 1), (*f).into()));
    }
    apogee::flight::fly(fmu, &setup).unwrap()
}

/// The JSON's thrust_curve of the dual-thrust optimum is its exact breakpoints, boost to
/// sustain as a step: re-flown as a table it gives the same apogee and propellant.
#[test]
fn the_exported_dual_thrust_curve_refies_to_the_same_apogee_and_fuel() {
    let v = paper();
    let dual = DualThrust {
        vehicle: v,
        peak: 2.0 * v.neutral_thrust(),
    };
    let (fmu, r) = optimize(&dual, 2);
    let j = apogee::report::json(&r);
    let curve: Vec<(f64, f64)> = j["thrust_curve"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect();
    assert_eq!(curve.len(), 5, "{curve:?}");
    assert_eq!(
        curve[1].0, curve[2].0,
        "the boost-to-sustain step: {curve:?}"
    );
    assert_eq!((curve[3].0, curve[4]), (curve[4].0, (curve[4].0, 0.0)));
    let best = r.best();
    let again = fly_breakpoints(&fmu, &curve);
    let da = again.apogee_m - best.flight.apogee_m;
    let df = again.fuel_used_kg - best.flight.fuel_used_kg;
    assert!(
        da.abs() < 0.05,
        "apogee {} vs {}",
        again.apogee_m,
        best.flight.apogee_m
    );
    assert!(
        df.abs() < 1e-6,
        "fuel {} vs {}",
        again.fuel_used_kg,
        best.flight.fuel_used_kg
    );
    assert!((again.fuel_used_kg - v.m_fuel).abs() < 1e-6);
}

/// The outputs the path constraints need (issue 11's new FMU outputs).
const PATH_OUTPUTS: [&str; 2] = ["g_load_max", "q_max"];

fn require_path_outputs(fmu: &Fmu) {
    let missing: Vec<&str> = PATH_OUTPUTS
        .into_iter()
        .filter(|n| !fmu.has(&[n]))
        .collect();
    assert!(
        missing.is_empty(),
        "the packaged FMU lacks the outputs {missing:?}"
    );
}

/// `--max-g-load` below the unconstrained optimum's g-load gives an optimum whose re-flown
/// g_load_max (a fresh instance at the FMU's default tolerance) is on the limit, within
/// 0.1 % above it and 0.5 % below, at a lower apogee, for the Fourier and dual-thrust
/// formulations; the limit is the SQP's constraint, its gradient the FMU's where it has the
/// outputs (else central differences, saying so).
#[test]
fn a_g_load_limit_below_the_optimums_is_met_at_a_lower_apogee() {
    let fmu = Arc::new(Fmu::load(&default_path()).unwrap());
    require_path_outputs(&fmu);
    let v = paper();
    let peak = 2.0 * v.neutral_thrust();
    let forms: [Box<dyn Formulation>; 2] = [
        Box::new(Fourier::new(v, 6, false, Some(peak))),
        Box::new(DualThrust { vehicle: v, peak }),
    ];
    let limit_outputs = (0..=2 * 6).all(|k| {
        let p = if k == 0 {
            "a0".to_string()
        } else if k <= 6 {
            format!("a[{k}]")
        } else {
            format!("b[{}]", k - 6)
        };
        fmu.has(&[&format!("dg_load_max_d{p}")])
    });
    for form in &forms {
        let (_, free) = optimize(form.as_ref(), 2);
        let g_free = free.best().flight.g_load_max.unwrap();
        let limit = 0.8 * g_free;
        let opts = Options {
            workers: 2,
            starts: 2,
            seed: 7,
            quiet: true,
            limits: apogee::optimize::PathLimits {
                max_g_load: Some(limit),
                max_q_pa: None,
            },
            ..Options::default()
        };
        let r = run(fmu.clone(), form.as_ref(), v, &opts).unwrap();
        let best = r.best();
        let vrs = fmu.vrs(&form.parameter_names()).unwrap();
        let mut flyer = Flyer::new(&fmu, &form.setup()).unwrap();
        let again = flyer.fly(&vrs, &form.parameters(&best.z)).unwrap();
        let g = again.g_load_max.unwrap();
        assert!(
            g <= limit * 1.001 && g >= limit * 0.995,
            "{}: g-load {g} vs limit {limit}",
            form.name()
        );
        assert!(
            best.flight.apogee_m < free.best().flight.apogee_m,
            "{}",
            form.name()
        );
        assert_eq!(apogee::report::json(&r)["limits"]["met"], true);
        let limits = r.limit_gradients.clone().unwrap();
        if form.name() == "fourier" {
            // The apogee's gradient is the FMU's; the limit's too where it has the outputs.
            assert_eq!(r.gradients, Gradients::Fmu);
            assert!(r.gradient_flights > 0);
            if limit_outputs {
                assert_eq!(limits, Gradients::Fmu);
            } else {
                let why = limits.reason().unwrap();
                assert!(why.contains("dg_load_max_da0"), "{why}");
            }
        } else {
            assert_eq!(
                limits.reason(),
                Some("from the same flights as the apogee's"),
                "{limits:?}"
            );
            assert_eq!(r.gradient_flights, 0);
        }
    }
}

/// `apogee optimize` with `args` (and --quiet --no-out): its JSON.
fn optimize_cli(args: &[&str]) -> serde_json::Value {
    let json = std::env::temp_dir().join(format!(
        "apogee-opt-{}-{}.json",
        std::process::id(),
        args.join("_")
            .replace(|c: char| !c.is_ascii_alphanumeric(), "")
    ));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_apogee"))
        .args(["optimize", "--quiet", "--no-out"])
        .args(args)
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    std::fs::remove_file(&json).ok();
    j
}

/// The apogee, the flights and those of them with sensitivities of an `apogee optimize` run's
/// JSON, which must have used the FMU's gradients.
fn on_fmu_gradients(j: &serde_json::Value, what: &str) -> (f64, u64, u64) {
    let apogee = j["apogee_m"].as_f64().unwrap();
    let flights = j["flights"].as_u64().unwrap();
    let gradient_flights = j["gradient_flights"].as_u64().unwrap();
    println!("{what}: {apogee:.4} m, {flights} flights ({gradient_flights} with gradients)");
    assert_eq!(
        j["gradients"]["method"], "fmu sensitivities",
        "{}",
        j["gradients"]
    );
    where_the_time_goes(j, what);
    (apogee, flights, gradient_flights)
}

/// The JSON tells where the time went (issue 19): `flight_s` and `qp_s`, for the run and each
/// stage, are parts of its `wall_s` summed over the threads that ran SQP runs in parallel
/// (stage 2's, one per worker: the CLI's default is one worker per core), so they add up to
/// at most that many times `wall_s`, and a stage that flew spent time flying.
fn where_the_time_goes(j: &serde_json::Value, what: &str) {
    let parts = |x: &serde_json::Value| {
        let get = |k: &str| x[k].as_f64().unwrap_or_else(|| panic!("{what}: no {k}"));
        (get("wall_s"), get("flight_s"), get("qp_s"))
    };
    let threads = apogee::pool::default_workers() as f64;
    let (wall, flight, qp) = parts(j);
    println!("{what}: wall {wall:.3} s, flights {flight:.3} s, QP {qp:.3} s");
    assert!(
        flight > 0.0 && qp > 0.0 && flight + qp <= wall * threads,
        "{what}: {wall} {flight} {qp}"
    );
    for st in j["stages"].as_array().unwrap() {
        let (wall, flight, qp) = parts(st);
        assert!(
            flight >= 0.0 && qp >= 0.0 && flight + qp <= wall * threads,
            "{what}: {st}"
        );
        if st["flights"].as_u64().unwrap() > 0 {
            assert!(flight > 0.0, "{what}: {st}");
        }
    }
}

/// The paper's case as `apogee optimize` runs it by default, on the FMU's gradients: the
/// same optimum as with central differences (13014.930 m in 6,453 flights) in at most 700
/// flights, every one counted, those with sensitivities among them.
#[test]
fn the_papers_case_on_the_fmus_gradients_takes_at_most_700_flights() {
    let j = optimize_cli(&[]);
    let (apogee, flights, gradient_flights) = on_fmu_gradients(&j, "paper case");
    assert!((apogee - 13014.931).abs() < 0.05, "apogee {apogee}");
    assert!(flights <= 700, "{flights} flights");
    assert!(0 < gradient_flights && gradient_flights < flights);
    let stages: u64 = j["stages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["flights"].as_u64().unwrap())
        .sum();
    assert!(
        stages < flights,
        "the re-flights count too: {stages} of {flights}"
    );
}

/// The free formulation (61 nodes over 5 t_burn) by default on the FMU's gradients: its
/// optimum in at most 6000 flights. Central differences reach 13380.857 m in 44,862
/// flights; the exact gradients take another path through this flat problem to another
/// local optimum (5 mm lower with the FMU of b46bf67, 5 cm with an earlier one, 16.5 cm with
/// the predictive step-size controller: 13380.692 m), hence the wider tolerance.
#[test]
fn the_free_formulation_on_the_fmus_gradients_takes_at_most_6000_flights() {
    let j = optimize_cli(&["--formulation", "free"]);
    let (apogee, flights, gradient_flights) = on_fmu_gradients(&j, "free");
    assert!(j["improvement_pct"].as_f64().unwrap() > 4.5, "{apogee}");
    assert!((apogee - 13380.857).abs() < 0.5, "apogee {apogee}");
    assert!(flights <= 6000, "{flights} flights");
    assert!(0 < gradient_flights && gradient_flights < flights);
}

/// The FMU's d h_max / d parameters, through the formulation's Jacobian, against central
/// differences of flown apogees, at points where h_max is smooth (90 % of the propellant's
/// impulse: no flame-out); h_max with sensitivities is the plain flight's.
#[test]
fn the_fmus_gradient_agrees_with_central_differences() {
    let fmu = Arc::new(Fmu::load(&default_path()).unwrap());
    let v = paper();
    let fourier = Fourier::new(v, 6, false, Some(2.0 * v.neutral_thrust()));
    let free = FreeTable {
        vehicle: v,
        nodes: 21,
        window: 3.0 * v.t_burn,
        peak: 2.0 * v.neutral_thrust(),
    };
    let mut z_fourier = vec![0.0; 13];
    z_fourier[0] = 1.0;
    z_fourier[1] = 0.3;
    z_fourier[8] = -0.2;
    // A decreasing table, every node above zero.
    let z_free: Vec<f64> = (0..21).map(|k| 1.0 - k as f64 / 24.0).collect();
    let cases: [(&dyn Formulation, Vec<f64>); 2] = [(&fourier, z_fourier), (&free, z_free)];
    for (form, z) in cases {
        // Scaled to 90 % of the propellant's impulse (the fuel row is linear in z).
        let (row, impulse) = form.constraints(&z).eq.remove(0);
        let now: f64 = row.iter().zip(&z).map(|(a, z)| a * z).sum();
        let z: Vec<f64> = z.iter().map(|z| z * 0.9 * impulse / now).collect();
        let mut setup = form.setup();
        setup.push(("rel_tol".into(), FLIGHT_RTOL.into()));
        let names = form.parameter_names();
        let outputs = names.iter().map(|n| sensitivity_of(n)).collect();
        let mut pool = Pool::with_gradients(fmu.clone(), setup, names, outputs, 2).unwrap();
        let p = form.parameters(&z);
        let (s, dh_dp) = pool
            .fly_with_gradients(std::slice::from_ref(&p))
            .remove(0)
            .unwrap();
        assert!(s.fuel_used_kg < 0.95 * v.m_fuel, "{}", s.fuel_used_kg);
        // With sensitivities the FMU's step control also watches their error, so the steps
        // (and h_max, in its last digits) may differ from the plain flight's: 6e-8 m on the
        // series here, none on the table. Far below the integrator's own error (3 um at
        // FLIGHT_RTOL).
        let plain = pool.fly(&[p]).remove(0).unwrap();
        let dh = plain.apogee_m - s.apogee_m;
        assert!(dh.abs() < 1e-6, "{}: h_max {dh:e} m apart", form.name());
        let jac = form.jacobian().unwrap();
        let h = 1e-3;
        let mut points = Vec::new();
        for j in 0..z.len() {
            for sign in [1.0, -1.0] {
                let mut zj = z.clone();
                zj[j] += sign * h;
                points.push(form.parameters(&zj));
            }
        }
        let apogees: Vec<f64> = pool
            .fly(&points)
            .into_iter()
            .map(|r| r.unwrap().apogee_m)
            .collect();
        let exact: Vec<f64> = (0..z.len())
            .map(|j| dh_dp.iter().zip(&jac).map(|(d, row)| d * row[j]).sum())
            .collect();
        let scale = exact.iter().fold(0.0_f64, |m, g| m.max(g.abs()));
        for j in 0..z.len() {
            let fd = (apogees[2 * j] - apogees[2 * j + 1]) / (2.0 * h);
            assert!(
                (fd - exact[j]).abs() < 1e-5 * scale,
                "{} z[{j}]: central differences {fd} m, the FMU's {} m (largest {scale})",
                form.name(),
                exact[j]
            );
        }
        assert_eq!(
            (pool.flights(), pool.gradient_flights()),
            (2 + 2 * z.len(), 1)
        );
    }
}

/// The paper's absolute figures (docs/optimizer.md, "What the paper's figures show"): its
/// Table 1 with the skin friction of its eq. 2.8-2.10
/// (examples/vehicles/paper-skin-friction.toml) flies the neutral curve to the paper's
/// 9351 m, and the paper's own optimization (n = 6, peak 2x neutral) reaches at least the
/// 9588 m it reports.
#[test]
fn with_skin_friction_the_papers_absolute_figures_come_back() {
    let vehicle = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/vehicles/paper-skin-friction.toml"
    );
    let j = optimize_cli(&["--starts", "2", "--vehicle", vehicle]);
    let neutral = j["neutral_apogee_m"].as_f64().unwrap();
    let best = j["apogee_m"].as_f64().unwrap();
    assert!((neutral - 9351.0).abs() < 2.0, "neutral apogee {neutral}");
    assert!(best >= 9588.0, "optimum {best}");
    assert!((j["fuel_kg"].as_f64().unwrap() - 10.84).abs() < 1e-6);
}

/// `apogee simulate` of the Fourier curve of `z` (the optimizer's scaled variables of n
/// harmonics: coefficients z times the neutral thrust, which the neutral curve's own
/// `simulate --json` gives as its propellant's impulse over its burn): its JSON. A flight
/// by another subcommand, in a fresh process at the FMU's default tolerance.
fn simulate_fourier(z: &[f64]) -> serde_json::Value {
    let simulate = |args: &[String], name: &str| -> serde_json::Value {
        let json =
            std::env::temp_dir().join(format!("apogee-sim-{}-{name}.json", std::process::id()));
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_apogee"))
            .arg("simulate")
            .args(args)
            .arg("--json")
            .arg(&json)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let j = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        std::fs::remove_file(&json).ok();
        j
    };
    let neutral = simulate(&[], "neutral");
    let scale =
        neutral["fuel_impulse_ns"].as_f64().unwrap() / neutral["t_burn_s"].as_f64().unwrap();
    let n = (z.len() - 1) / 2;
    let list = |c: &[f64]| {
        c.iter()
            .map(|x| (x * scale).to_string())
            .collect::<Vec<_>>()
            .join(",")
    };
    let args = vec![
        format!("--a0={}", z[0] * scale),
        format!("--a={}", list(&z[1..=n])),
        format!("--b={}", list(&z[n + 1..])),
    ];
    simulate(&args, "curve")
}

/// The best stage's z of an `apogee optimize` JSON (the stage whose apogee is the run's).
fn best_z(j: &serde_json::Value) -> Vec<f64> {
    let apogee = j["apogee_m"].as_f64().unwrap();
    let best = j["stages"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["apogee_m"].as_f64().unwrap() == apogee)
        .unwrap();
    best["z"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Issue 19's g-load case: `apogee optimize --max-g-load 20` on the paper's case. The
/// optimum's curve, flown again by `apogee simulate`, pulls at most 20 g (within 0.1 %) and
/// climbs at least 12978.5 m (the penalty this constraint replaced reached 12978.4 m at
/// 20.003 g); with the FMU's gradients of g_load_max the run takes at most 600 flights.
#[test]
fn max_g_load_20_is_met_on_the_re_flown_optimum() {
    let j = optimize_cli(&["--max-g-load", "20"]);
    where_the_time_goes(&j, "--max-g-load 20");
    let again = simulate_fourier(&best_z(&j));
    let (g, apogee) = (
        again["g_load_max"].as_f64().unwrap(),
        again["apogee_m"].as_f64().unwrap(),
    );
    println!(
        "--max-g-load 20: re-flown {apogee:.3} m at {g:.5} g, {} flights",
        j["flights"]
    );
    assert!(g <= 20.0 * 1.001, "g-load {g}");
    assert!(apogee >= 12978.5, "apogee {apogee}");
    assert!(
        (apogee - j["apogee_m"].as_f64().unwrap()).abs() < 1e-2,
        "{apogee} vs {}",
        j["apogee_m"]
    );
    assert_eq!(j["limits"]["met"], true);
    assert_eq!(j["gradients"]["method"], "fmu sensitivities");
    let limits = &j["gradients"]["limits"];
    if limits["method"] == "fmu sensitivities" {
        assert!(
            j["flights"].as_u64().unwrap() <= 600,
            "{} flights",
            j["flights"]
        );
    } else {
        let why = limits["reason"].as_str().unwrap();
        assert!(why.contains("dg_load_max_d"), "{why}");
    }
}

/// A dynamic-pressure limit 5 % below the paper's optimum's (180.3 kPa: `--max-q 171300`)
/// and a g-load limit together: the re-flown optimum meets both within 0.1 %, with the
/// q limit on its bound (within 0.5 %), below the unlimited optimum's apogee.
#[test]
fn max_q_and_max_g_load_are_met_together_on_the_re_flown_optimum() {
    let j = optimize_cli(&["--max-q", "171300", "--max-g-load", "24", "--starts", "2"]);
    let again = simulate_fourier(&best_z(&j));
    let (g, q) = (
        again["g_load_max"].as_f64().unwrap(),
        again["q_max_pa"].as_f64().unwrap(),
    );
    println!(
        "--max-q 171300 --max-g-load 24: {} m at {q:.1} Pa, {g:.4} g",
        again["apogee_m"]
    );
    assert!((171300.0 * 0.995..=171300.0 * 1.001).contains(&q), "q {q}");
    assert!(g <= 24.0 * 1.001, "g-load {g}");
    assert!(again["apogee_m"].as_f64().unwrap() < 13014.9);
    assert_eq!(j["limits"]["met"], true);
}

/// Stage 2's runs go in rounds of one per worker (docs/optimizer.md): the result must not
/// depend on which thread finishes first, so two runs on two workers give the same curve,
/// in the same flights.
#[test]
fn the_parallel_global_stage_gives_the_same_result_every_time() {
    let runs: Vec<_> = (0..2)
        .map(|_| optimize_cli(&["--workers", "2", "--starts", "4"]))
        .collect();
    for key in ["apogee_m", "flights", "gradient_flights"] {
        assert_eq!(runs[0][key], runs[1][key], "{key}");
    }
    assert_eq!(runs[0]["thrust_curve"], runs[1]["thrust_curve"]);
}

//! `apogee simulate` end to end through the built binary and the packaged FMU: the neutral
//! flight's verified apogee, Fourier series and tables from the command line, the propellant
//! warnings with masses computed here from the curves, the JSON and CSV outputs, and the
//! error paths.

mod common;

use common::{apogee, array_len, json, num, number_after, ok, packaged_xml, scratch, start, words};
use common::{trapezoids, write_table};

use apogee::fmu::{default_path, Fmu};
use apogee::formulation::Vehicle;

/// The neutral apogee of the paper's vehicle: an independent scipy DOP853 integration and
/// JSBSim agree with it (tests/python/test_fmu_fmpy.py, tests/python/test_jsbsim.py).
const NEUTRAL_APOGEE_M: f64 = 12_694.37;

/// The paper's vehicle as the packaged XML states it: m0, m_fuel, g Isp (m/s), t_burn.
fn vehicle() -> (f64, f64, f64, f64) {
    let xml = packaged_xml();
    let s = |n| start(&xml, n);
    (s("m0"), s("m_fuel"), s("g") * s("Isp"), s("t_burn"))
}

#[test]
fn the_host_reads_the_paper_vehicle_from_the_fmu() {
    let fmu = Fmu::load(&default_path()).unwrap();
    let from_fmu = Vehicle::from_defaults(fmu.variables()).unwrap();
    let (m0, m_fuel, c, t_burn) = vehicle();
    assert_eq!(
        (from_fmu.m0, from_fmu.m_fuel, from_fmu.t_burn),
        (m0, m_fuel, t_burn)
    );
    assert_eq!(from_fmu.g * from_fmu.isp, c);
    let sizes = fmu.sizes();
    let xml = packaged_xml();
    assert_eq!(sizes.table_points, array_len(&xml, "table_t"));
    assert_eq!(sizes.harmonics, array_len(&xml, "a"));
}

#[test]
fn the_neutral_flight_reaches_the_verified_apogee() {
    let dir = scratch("neutral");
    let j = dir.join("neutral.json");
    let out = ok(&["simulate", "--json", j.to_str().unwrap()]);
    let (_, m_fuel, c, t_burn) = vehicle();
    assert!(
        out.starts_with(&format!("curve      neutral; burn window {t_burn:.3} s\n")),
        "{out}"
    );
    assert!(!out.contains("warning"), "{out}");
    let apogee = number_after(&out, "apogee     ");
    assert!((apogee - NEUTRAL_APOGEE_M).abs() < 0.005, "{out}");
    let j = json(&j);
    assert!(
        (num(&j, "apogee_m") - NEUTRAL_APOGEE_M).abs() < 0.005,
        "{j}"
    );
    // The neutral curve carries exactly the propellant's impulse, and burns all of it.
    let fuel_impulse = m_fuel * c;
    assert!((num(&j, "fuel_impulse_ns") - fuel_impulse).abs() < 1e-9);
    assert!((num(&j, "impulse_ns") - fuel_impulse).abs() < 1e-6, "{j}");
    assert_eq!(j["negative_impulse_ns"], 0.0);
    assert!((num(&j, "fuel_kg") - m_fuel).abs() < 1e-6, "{j}");
    assert_eq!(
        (j["m_fuel_kg"].as_f64(), j["t_burn_s"].as_f64()),
        (Some(m_fuel), Some(t_burn))
    );
    assert_eq!(j["curve"], "neutral");
    let t_apogee = num(&j, "t_apogee_s");
    assert!((t_apogee - number_after(&out, "t_apogee   ")).abs() < 5e-4);
}

#[test]
fn a_fourier_series_from_the_command_line() {
    let dir = scratch("series");
    let j = dir.join("series.json");
    let out = ok(&words(&format!(
        "simulate --a0 3000 --a 200,-100 --b 50 --json {}",
        j.display()
    )));
    let (_, m_fuel, c, t_burn) = vehicle();
    // Over whole periods of omega = 2 pi / t_burn only a0 carries impulse.
    let impulse = 3000.0 * t_burn;
    let j = json(&j);
    assert_eq!(j["curve"], "Fourier series (2 harmonics)");
    assert!((num(&j, "impulse_ns") - impulse).abs() < 1e-6, "{j}");
    // The FMU burns impulse / (g Isp); the rest is carried unburned, and said so.
    let burned = impulse / c;
    let fuel = num(&j, "fuel_kg");
    assert!((fuel - burned).abs() < 1e-6, "fuel {fuel} vs {burned}");
    let short = m_fuel * c - impulse;
    assert!(
        (number_after(&out, "falls short of m_fuel g Isp by ") - short).abs() < 5e-4,
        "{out}"
    );
    let unburned = number_after(&out, "%): ");
    assert!((unburned - (m_fuel - burned)).abs() < 1e-6, "{out}");
    assert!(out.contains("kg of propellant is carried unburned"));
    // Less propellant burned: lower than the neutral flight.
    assert!(num(&j, "apogee_m") < NEUTRAL_APOGEE_M - 1000.0);
}

#[test]
fn a_series_that_dips_below_zero_delivers_only_its_positive_part() {
    let dir = scratch("negative");
    let j = dir.join("negative.json");
    let out = ok(&words(&format!(
        "simulate --a0=2000 --a=-3000 --omega 1.0 --t-burn 6.283185307179586 --json {}",
        j.display()
    )));
    let j = json(&j);
    let (pos, neg) = (num(&j, "impulse_ns"), num(&j, "negative_impulse_ns"));
    // One whole period: positive minus negative part is a0 T.
    assert!(
        (pos - neg - 2000.0 * 2.0 * std::f64::consts::PI).abs() < 1e-6,
        "{pos} {neg}"
    );
    // 2000 - 3000 cos t < 0 for |t| < acos(2/3): the negative part in closed form.
    let x = (2.0f64 / 3.0).acos();
    let exact = 2.0 * (3000.0 * x.sin() - 2000.0 * x);
    // (Simpson over the kinks at the zeros: to ~1e-5 N s.)
    assert!((neg - exact).abs() < 1e-4, "{neg} vs {exact}");
    assert!(
        out.contains(&format!("{neg:.3} N s not delivered")),
        "{out}"
    );
    assert_eq!(j["t_burn_s"], 2.0 * std::f64::consts::PI);
}

#[test]
fn the_regressive_motor_table_carries_the_propellant() {
    let dir = scratch("regressive");
    let (j, out_dir) = (dir.join("r.json"), dir.join("out"));
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/regressive_motor.csv");
    let out = ok(&words(&format!(
        "simulate {} --json {} --out {}",
        file,
        j.display(),
        out_dir.display()
    )));
    let text = std::fs::read_to_string(file).unwrap();
    let points: Vec<(f64, f64)> = text
        .lines()
        .skip(1)
        .map(|l| {
            let (t, f) = l.split_once(',').unwrap();
            (t.parse().unwrap(), f.parse().unwrap())
        })
        .collect();
    let j = json(&j);
    assert_eq!(j["curve"], "regressive_motor");
    assert_eq!(j["t_burn_s"].as_f64(), Some(points.last().unwrap().0));
    assert!(
        (num(&j, "impulse_ns") - trapezoids(&points)).abs() < 1e-6,
        "{j}"
    );
    assert!(
        !out.contains("resampled"),
        "the file fits the FMU's table: {out}"
    );
    // A regressive curve with the same propellant flies higher than the neutral one.
    let apogee = num(&j, "apogee_m");
    assert!(apogee > NEUTRAL_APOGEE_M, "{apogee}");
    // The table flown is the file's, and the trajectory ends at the apogee.
    let curves = std::fs::read_to_string(out_dir.join("thrust_curves.csv")).unwrap();
    assert_eq!(curves.lines().count(), 1 + points.len());
    let traj = std::fs::read_to_string(out_dir.join("trajectories.csv")).unwrap();
    let last: Vec<f64> = traj
        .lines()
        .last()
        .unwrap()
        .split(',')
        .skip(1)
        .map(|x| x.parse().unwrap())
        .collect();
    // Within the integrator's accuracy at the default rel_tol 1e-8 (the chopped flight's
    // steps end at the communication points): 14 um measured.
    assert!((last[1] - apogee).abs() < 5e-5, "{last:?} apogee {apogee}");
    let t: Vec<f64> = traj
        .lines()
        .skip(1)
        .take(3)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    assert_eq!(t, [0.0, 0.05, 0.1], "sampled every --dt 0.05 s by default");
    for svg in ["thrust_curves.svg", "trajectories.svg"] {
        assert!(std::fs::read_to_string(out_dir.join(svg))
            .unwrap()
            .starts_with("<svg"));
    }
}

#[test]
fn a_table_short_of_the_propellant_says_how_much_is_carried_unburned() {
    let dir = scratch("short");
    let file = dir.join("short.csv");
    let points = [(0.0, 3000.0), (2.0, 3000.0), (5.0, 1500.0)];
    write_table(&file, &points);
    let out = ok(&["simulate", file.to_str().unwrap()]);
    let (_, m_fuel, c, _) = vehicle();
    let impulse = trapezoids(&points);
    assert!(
        (number_after(&out, "impulse    ") - impulse).abs() < 5e-4,
        "{out}"
    );
    let unburned = m_fuel - impulse / c;
    assert!(
        (number_after(&out, "%): ") - unburned).abs() < 1e-6,
        "{out}"
    );
    assert!(
        (number_after(&out, "fuel used  ") - impulse / c).abs() < 1e-6,
        "{out}"
    );
    assert!(
        out.contains(&format!(
            "{unburned:.6} kg of propellant is carried unburned"
        )),
        "{out}"
    );
}

#[test]
fn a_table_beyond_the_propellant_burns_out_early() {
    let dir = scratch("big");
    let file = dir.join("big.csv");
    write_table(&file, &[(0.0, 5000.0), (6.0, 5000.0)]);
    let out = ok(&["simulate", file.to_str().unwrap()]);
    let (_, m_fuel, c, _) = vehicle();
    let excess = 30_000.0 - m_fuel * c;
    assert!(
        (number_after(&out, "exceeds m_fuel g Isp by ") - excess).abs() < 5e-4,
        "{out}"
    );
    let warning = &out[out.find("exceeds").unwrap()..];
    assert!(
        (number_after(warning, "N s (") - excess / c).abs() < 1e-6,
        "{out}"
    );
    let burnout = m_fuel * c / 5000.0;
    assert!(
        (number_after(&out, "runs out at t = ") - burnout).abs() < 5e-4,
        "{out}"
    );
    assert!(
        (number_after(&out, "fuel used  ") - m_fuel).abs() < 1e-6,
        "{out}"
    );
}

#[test]
fn a_long_table_is_resampled_to_the_fmus_table() {
    let dir = scratch("long");
    let (file, out_dir) = (dir.join("long.csv"), dir.join("out"));
    let points: Vec<(f64, f64)> = (0..=200)
        .map(|k| {
            let t = 6.0 * k as f64 / 200.0;
            (t, 1500.0 + 2000.0 * (std::f64::consts::PI * t / 6.0).sin())
        })
        .collect();
    write_table(&file, &points);
    let out = ok(&words(&format!(
        "simulate {} --out {}",
        file.display(),
        out_dir.display()
    )));
    let n = array_len(&packaged_xml(), "table_t");
    assert!(
        out.starts_with(&format!(
            "note: the curve has 201 points and the FMU's table holds {n}: resampled to {n} points"
        )),
        "{out}"
    );
    // Refitted knots keep the impulse of a smooth curve (to 1e-5 here).
    let i1 = number_after(&out, "impulse    ");
    assert!((i1 - trapezoids(&points)).abs() < 1e-5 * i1, "{out}");
    let csv = std::fs::read_to_string(out_dir.join("thrust_curves.csv")).unwrap();
    let file_rows = csv
        .lines()
        .filter(|l| l.starts_with("long (file: 201 points),"))
        .count();
    let flown = format!("long (flown: {n} points),");
    let flown_rows = csv.lines().filter(|l| l.starts_with(&flown)).count();
    assert_eq!((file_rows, flown_rows), (201, n));
}

#[test]
fn a_slow_motor_gets_a_launch_rail_unless_told_otherwise() {
    let dir = scratch("slow");
    let file = dir.join("slow.csv");
    write_table(&file, &[(0.0, 100.0), (1.0, 3000.0), (6.0, 3000.0)]);
    let (m0, _, _, _) = vehicle();
    let g = start(&packaged_xml(), "g");
    let out = ok(&["simulate", file.to_str().unwrap()]);
    let note = format!("note: the thrust at ignition (100.0 N) does not exceed the weight ({:.1} N): flying from a 1 m launch rail", m0 * g);
    assert!(out.starts_with(&note), "{out}");
    assert!(number_after(&out, "apogee     ") > 5000.0, "{out}");
    // Without the rail the point mass tips over on the pad.
    let out = ok(&["simulate", file.to_str().unwrap(), "--rail-length", "0"]);
    assert!(!out.contains("launch rail ("), "{out}");
    assert!(out.contains("warning: the rocket never climbed"), "{out}");
}

#[test]
fn vehicle_overrides_change_the_propellant() {
    let dir = scratch("overrides");
    let j = dir.join("o.json");
    ok(&words(&format!(
        "simulate --m-fuel 9 --isp 200 --json {}",
        j.display()
    )));
    let j = json(&j);
    let (_, _, c, t_burn) = vehicle();
    let g = c / start(&packaged_xml(), "Isp");
    // The neutral curve of the new propellant: 9 kg g 200 s over t_burn, all burned.
    assert!(
        (num(&j, "fuel_impulse_ns") - 9.0 * g * 200.0).abs() < 1e-9,
        "{j}"
    );
    assert!(
        (num(&j, "impulse_ns") - 9.0 * g * 200.0).abs() < 1e-6,
        "{j}"
    );
    assert!((num(&j, "fuel_kg") - 9.0).abs() < 1e-6, "{j}");
    assert_eq!(j["t_burn_s"].as_f64(), Some(t_burn));
}

#[test]
fn errors_exit_non_zero_with_a_message() {
    let fail = |args: &[&str], message: &str| {
        let r = apogee(args);
        assert_eq!(r.status, 1, "{args:?}: {}", r.stdout);
        assert!(r.stderr.contains(message), "{args:?}: {}", r.stderr);
        assert!(r.stderr.starts_with("error: "), "{}", r.stderr);
    };
    fail(&["simulate", "--dt", "0"], "--dt 0 must be positive");
    let n = array_len(&packaged_xml(), "a");
    let many = vec!["1"; n + 1].join(",");
    fail(
        &["simulate", "--a", &many],
        &format!("{} harmonics given; the FMU's series holds {n}", n + 1),
    );
    fail(
        &["simulate", "/nonexistent/curve.csv"],
        "/nonexistent/curve.csv: No such file",
    );
    let dir = scratch("errors");
    let file = dir.join("backwards.csv");
    write_table(&file, &[(0.0, 100.0), (2.0, 50.0), (1.0, 10.0)]);
    fail(
        &["simulate", file.to_str().unwrap()],
        "point 3: time 1 s does not increase",
    );
    fail(
        &["--fmu", "/nonexistent.fmu", "simulate"],
        "cannot load the FMU: /nonexistent.fmu",
    );
}

/// The trajectory CSV of `--out`: (t, h, r, V) rows.
fn trajectory_rows(dir: &std::path::Path) -> Vec<[f64; 4]> {
    let text = std::fs::read_to_string(dir.join("trajectories.csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("stage,t_s,h_m,r_m,V_mps,m_kg,F_N"));
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').skip(1).map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect()
}

/// Column `c` of sampled rows at time `t`, linear between samples.
fn at_time(rows: &[[f64; 4]], t: f64, c: usize) -> f64 {
    let k = rows.windows(2).position(|w| w[1][0] >= t).unwrap();
    let (a, b) = (rows[k], rows[k + 1]);
    a[c] + (t - a[0]) / (b[0] - a[0]) * (b[c] - a[c])
}

/// Main listed before the drogue (the FMU's device 1 is the main): the deployments come in
/// the order of their times, each with its own number.
const TWO_CHUTES: &str = "\
[wind]
h = [0.0, 1000.0, 4000.0]
speed = [4.0, 9.0, 15.0]
from_deg = [270.0, 300.0, 330.0]

[site]
rail_length = 3.0
azimuth_deg = 30.0

[[recovery]]
name = \"main\"
cds = 5.5
trigger = \"altitude\"
altitude = 300.0
fill_time = 3.0

[[recovery]]
name = \"drogue\"
cds = 0.6
trigger = \"apogee\"
delay = 2.0
fill_time = 0.8
";

#[test]
fn the_landing_and_the_deployments_are_the_fmus_own() {
    use apogee::flight::Flyer;
    use apogee::variables::Value;
    let dir = scratch("landing");
    let toml = dir.join("v.toml");
    std::fs::write(&toml, TWO_CHUTES).unwrap();
    let j = dir.join("landing.json");
    let out = ok(&words(&format!(
        "simulate --vehicle {} --json {} --out {} --dt 0.01",
        toml.display(),
        j.display(),
        dir.join("out").display()
    )));
    let j = json(&j);
    // The same flight set up here by name from the file's numbers (the FMU's defaults are
    // the paper's vehicle and its neutral curve, which simulate flies without a motor).
    let r = f64::to_radians;
    let mut setup: Vec<(String, Value)> = vec![
        ("end_at_apogee".into(), false.into()),
        ("rail_length".into(), 3.0.into()),
        ("azimuth".into(), r(30.0).into()),
        ("wind_n".into(), 3.into()),
        ("chute_n".into(), 2.into()),
        ("chute_cds[1]".into(), 5.5.into()),
        ("chute_trigger[1]".into(), Value::item("altitude")),
        ("chute_altitude[1]".into(), 300.0.into()),
        ("chute_fill[1]".into(), 3.0.into()),
        ("chute_cds[2]".into(), 0.6.into()),
        ("chute_trigger[2]".into(), Value::item("apogee")),
        ("chute_delay[2]".into(), 2.0.into()),
        ("chute_fill[2]".into(), 0.8.into()),
    ];
    for (k, (h, s, d)) in [
        (0.0, 4.0, 270.0),
        (1000.0, 9.0, 300.0),
        (4000.0, 15.0, 330.0),
    ]
    .into_iter()
    .enumerate()
    {
        setup.push((format!("wind_h[{}]", k + 1), h.into()));
        setup.push((format!("wind_speed[{}]", k + 1), s.into()));
        setup.push((format!("wind_from[{}]", k + 1), r(d).into()));
    }
    let fmu = Fmu::load(&default_path()).unwrap();
    let names = [
        "east",
        "north",
        "v_impact",
        "t_impact",
        "apogee_east",
        "apogee_north",
        "t_deploy[1]",
        "t_deploy[2]",
        "t_apogee",
    ];
    let mut flyer = Flyer::new(&fmu, &setup).unwrap();
    let (_, o) = flyer
        .fly_reading(&[], &[], &fmu.vrs(&names).unwrap())
        .unwrap();
    // simulate's neutral constant term is m_fuel g0 Isp / t_burn computed on the host, the
    // FMU's default a0 the same to rounding: the flights agree to far below a millimetre.
    let close = |key: &str, want: f64| {
        let got = num(&j, key);
        assert!(
            (got - want).abs() < 1e-6,
            "{key}: {got} vs the FMU's {want}"
        );
    };
    close("landing_east_m", o[0]);
    close("landing_north_m", o[1]);
    close("landing_range_m", o[0].hypot(o[1]));
    close("v_impact_ms", o[2]);
    close("t_impact_s", o[3]);
    close("drift_m", (o[0] - o[4]).hypot(o[1] - o[5]));
    // A crosswind from the west to north-west on a launch towards 30 deg: the rocket lands
    // off the launch plane, down the wind from its apogee.
    assert!(o[0].abs() > 100.0 && num(&j, "drift_m") > 500.0, "{j}");
    let d = j["deployments"].as_array().unwrap();
    assert_eq!(d.len(), 2, "{j}");
    assert_eq!(
        (&d[0]["name"], &d[0]["device"]),
        (&"drogue".into(), &2.into())
    );
    assert_eq!(
        (&d[1]["name"], &d[1]["device"]),
        (&"main".into(), &1.into())
    );
    let (t_drogue, t_main) = (num(&d[0], "t_s"), num(&d[1], "t_s"));
    assert!((t_drogue - o[7]).abs() < 1e-9 && (t_main - o[6]).abs() < 1e-9);
    assert!(
        (t_drogue - (o[8] + 2.0)).abs() < 1e-9,
        "2 s after the apogee"
    );
    // The main opens where the descent crosses 300 m above the pad.
    assert!((num(&d[1], "altitude_m") - 300.0).abs() < 1e-6, "{j}");
    // Height and speed at each deployment against the descent sampled every 0.01 s (a
    // separate flight, --out): linear between samples.
    let rows = trajectory_rows(&dir.join("out"));
    for dep in d {
        let t = num(dep, "t_s");
        let (h, v) = (at_time(&rows, t, 1), at_time(&rows, t, 3));
        assert!((num(dep, "altitude_m") - h).abs() < 0.01, "{dep} vs h {h}");
        assert!((num(dep, "speed_ms") - v).abs() < 0.01, "{dep} vs V {v}");
    }
    // The trajectory goes on to the landing: h 0 at the impact, r the landing range.
    let last = rows[rows.len() - 1];
    assert_eq!(last[1], 0.0);
    assert!((last[0] - o[3]).abs() < 1e-3, "{last:?}");
    assert!(
        (last[2] - num(&j, "landing_range_m")).abs() < 1e-2,
        "{last:?}"
    );
    // The report says it too.
    assert!(out.contains("deploys    drogue at t = "), "{out}");
    assert!(out.contains("deploys    main at t = "), "{out}");
    let range = number_after(&out, "north: ");
    assert!((range - num(&j, "landing_range_m")).abs() < 0.05, "{out}");
}

#[test]
fn the_recovery_example_flies_to_its_landing_under_both_canopies() {
    let example = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/vehicles/kestrel-recovery.toml");
    let dir = scratch("recovery-example");
    let j = dir.join("r.json");
    ok(&words(&format!(
        "simulate --vehicle {} --json {} --out {} --dt 0.01",
        example.display(),
        j.display(),
        dir.join("out").display()
    )));
    let j = json(&j);
    let d = j["deployments"].as_array().unwrap();
    let names: Vec<&str> = d.iter().map(|x| x["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["drogue", "main"], "{j}");
    assert!((num(&d[0], "t_s") - num(&j, "t_apogee_s") - 1.0).abs() < 1e-9);
    assert!((num(&d[1], "altitude_m") - 300.0).abs() < 1e-6);
    // Under both canopies the descent rate at the pad is sqrt(2 m g / (rho CD S)), CD S
    // the drag areas of the canopies and the body (CD 0.45 at low Mach, kestrel-cd.csv), rho
    // the ISA density at the 1400 m site, m the dry mass and the burnt-out motor. The
    // descent rate is the sampled trajectory's over its last 0.01 s.
    let (t0, p0, lapse, r_air): (f64, f64, f64, f64) = (288.15, 101_325.0, 0.0065, 287.052_87);
    let g0: f64 = 9.806_65;
    let temp = t0 - lapse * 1400.0;
    let rho = p0 * (temp / t0).powf(g0 / (lapse * r_air)) / (r_air * temp);
    let mass = 12.0 + 3.650 - 2.037;
    let cds = 0.45 + 6.5 + 0.45 * 0.007_543_0;
    let descent = (2.0 * mass * g0 / (rho * cds)).sqrt();
    let rows = trajectory_rows(&dir.join("out"));
    let n = rows.len();
    let (a, b) = (rows[n - 3], rows[n - 2]);
    let vz = (a[1] - b[1]) / (b[0] - a[0]);
    assert!(
        (vz - descent).abs() < 1e-3 * descent,
        "descent rate {vz} m/s vs {descent} m/s"
    );
    // The rest of the landing speed is the ground wind (3 m/s, kestrel-wind.csv) the
    // rocket drifts with.
    let v = num(&j, "v_impact_ms");
    let across = (v * v - vz * vz).sqrt();
    assert!((across - 3.0).abs() < 0.1, "{v} m/s: {across} m/s across");
    assert!(num(&j, "drift_m") > 100.0, "{j}");
}

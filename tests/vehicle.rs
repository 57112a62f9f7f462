//! Vehicle files, `--set` and the CLI's error paths end to end through the built binary and
//! the packaged FMU: the example vehicles, a `.eng` motor's masses, precedence, and every bad
//! input with its message and exit status. Expectations are computed here from the files
//! and the packaged XML, not taken from the host code.

mod common;

use std::path::{Path, PathBuf};

use common::{apogee, json, num, number_after, ok, packaged_xml, scratch, start, trapezoids};

fn example(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/vehicles")
        .join(name)
        .to_str()
        .unwrap()
        .to_string()
}

/// `apogee` with `args` must fail with status 1, `message` on standard error, and no panic.
fn fails(args: &[&str], message: &str) {
    let r = apogee(args);
    assert_eq!(r.status, 1, "{args:?}: {}{}", r.stdout, r.stderr);
    assert!(r.stderr.starts_with("error: "), "{args:?}: {}", r.stderr);
    assert!(r.stderr.contains(message), "{args:?}: {}", r.stderr);
    assert!(!r.stderr.contains("panicked"), "{args:?}: {}", r.stderr);
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p: PathBuf = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn the_paper_vehicle_file_flies_exactly_the_default() {
    let plain = ok(&["simulate"]);
    let file = ok(&["simulate", "--vehicle", &example("paper.toml")]);
    assert_eq!(plain, file);
    // With skin friction: the paper's own 9351 m (docs/optimizer.md, "Results (measured)").
    let out = ok(&[
        "simulate",
        "--vehicle",
        &example("paper-skin-friction.toml"),
    ]);
    let apogee = number_after(&out, "apogee     ");
    assert!((apogee - 9352.3).abs() < 0.1, "{out}");
}

#[test]
fn an_eng_motor_brings_its_propellant_burn_and_isp() {
    let dir = scratch("eng-motor");
    let j = dir.join("eng.json");
    let eng = example("kestrel-L1030.eng");
    let out = ok(&[
        "simulate",
        &eng,
        "--dry-mass",
        "12",
        "--rail-length",
        "4",
        "--json",
        j.to_str().unwrap(),
    ]);
    // The file's numbers, read here: header prop 2.037 kg, total 3.650 kg; the curve from
    // (0, 0) to its last point.
    let text = std::fs::read_to_string(&eng).unwrap();
    let mut lines = text.lines().filter(|l| !l.starts_with(';'));
    let header: Vec<&str> = lines.next().unwrap().split_whitespace().collect();
    let (prop, total): (f64, f64) = (header[4].parse().unwrap(), header[5].parse().unwrap());
    let mut points = vec![(0.0, 0.0)];
    points.extend(lines.map(|l| {
        let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
        (v[0], v[1])
    }));
    let g = start(&packaged_xml(), "g");
    let isp = trapezoids(&points) / (prop * g);
    let j = json(&j);
    assert_eq!(num(&j, "m_fuel_kg"), prop);
    assert!((num(&j, "m0_kg") - (12.0 + total)).abs() < 1e-12, "{j}");
    assert!((num(&j, "isp_s") - isp).abs() < 1e-9, "{j}");
    assert_eq!(num(&j, "t_burn_s"), points.last().unwrap().0);
    // The burn uses exactly the motor's propellant, and nothing is said to be unburned.
    assert!((num(&j, "fuel_kg") - prop).abs() < 1e-6, "{j}");
    assert!(!out.contains("warning"), "{out}");
    // The flight goes on to the ground: impact after apogee, downrange of the pad.
    assert!(num(&j, "t_impact_s") > num(&j, "t_apogee_s"), "{j}");
    assert!(num(&j, "impact_range_m") > 0.0, "{j}");
    // Without a dry mass the airframe is the vehicle's m0 - m_fuel, and it says so.
    let out = ok(&["simulate", &eng, "--rail-length", "4"]);
    assert!(out.contains("note: no dry mass given"), "{out}");
}

#[test]
fn set_wins_over_options_which_win_over_the_file() {
    let dir = scratch("precedence");
    let run = |extra: &[&str]| {
        let j = dir.join("p.json");
        let (paper, jp) = (example_paper(), j.to_str().unwrap().to_string());
        let mut args = vec!["simulate", "--vehicle", &paper, "--json", &jp];
        args.extend_from_slice(extra);
        ok(&args);
        json(&j)
    };
    assert_eq!(num(&run(&[]), "m_fuel_kg"), 10.84);
    assert_eq!(num(&run(&["--m-fuel", "9"]), "m_fuel_kg"), 9.0);
    assert_eq!(
        num(&run(&["--m-fuel", "9", "--set", "m_fuel=8"]), "m_fuel_kg"),
        8.0
    );
    // A vehicle file's value over the FMU's default.
    let file = write(&dir, "heavy.toml", "[parameters]\nm0 = 40\n");
    let j = dir.join("h.json");
    ok(&[
        "simulate",
        "--vehicle",
        &file,
        "--json",
        j.to_str().unwrap(),
    ]);
    assert_eq!(num(&json(&j), "m0_kg"), 40.0);
    // An enumeration and a Boolean by --set: the skin-friction flight of the example.
    let out = ok(&[
        "simulate",
        "--set",
        "skin_friction=true",
        "--set",
        "thrust_model=fourier",
    ]);
    assert!(
        (number_after(&out, "apogee     ") - 9352.3).abs() < 0.1,
        "{out}"
    );
}

fn example_paper() -> String {
    example("paper.toml")
}

#[test]
fn fmu_errors_carry_the_fmus_own_message() {
    let xml = packaged_xml();
    let m_fuel = start(&xml, "m_fuel");
    let said = format!("m_fuel = {m_fuel} kg must be less than m0 = 5 kg");
    fails(&["simulate", "--m0", "5"], &said);
    fails(&["simulate", "--set", "m0=5"], &said);
    fails(&["simulate", "--set", "Isp=0"], "Isp = 0 s is out of range");
    fails(&["optimize", "--no-out", "--set", "m0=5"], &said);
}

#[test]
fn bad_options_are_refused_before_any_flight() {
    let xml = packaged_xml();
    let n = common::array_len(&xml, "a");
    fails(
        &["optimize", "--harmonics", "40"],
        &format!("--harmonics 40: the FMU's Fourier series holds 1 to {n} harmonics"),
    );
    fails(&["optimize", "--harmonics", "0"], "--harmonics 0");
    // The neutral thrust, from the XML: a peak of half of it cannot burn the propellant.
    let s = |name| start(&xml, name);
    let impulse = s("m_fuel") * s("g") * s("Isp");
    let neutral = impulse / s("t_burn");
    fails(
        &["optimize", "--peak-ratio", "0.5"],
        &format!(
            "--peak-ratio 0.5: a peak of {:.1} N cannot deliver the propellant's impulse \
             {impulse:.1} N s within the {:.2} s burn (it needs at least {neutral:.1} N)",
            0.5 * neutral,
            s("t_burn")
        ),
    );
    fails(
        &["optimize", "--peak-thrust", "100"],
        "--peak-thrust 100: a peak of 100.0 N",
    );
    fails(
        &["optimize", "--nodes", "1000"],
        "--nodes 1000: must be 3 to",
    );
    fails(
        &["simulate", "--dry-mass=-1"],
        "--dry-mass -1: must be positive",
    );
    fails(
        &["simulate", "--set", "mfuel=3"],
        "no variable named \"mfuel\" (closest: m_fuel",
    );
    fails(
        &["simulate", "--set", "m0"],
        "--set m0: expected NAME=VALUE",
    );
    fails(
        &["simulate", "--set", "skin_friction=yes"],
        "skin_friction is a Boolean",
    );
    fails(
        &["simulate", "--set", "table_n=2.5"],
        "table_n is an Integer",
    );
    fails(
        &["simulate", "--set", "thrust_model=tabel"],
        "\"tabel\" is not an item of",
    );
    // Until the FMU has the path outputs, the limits say what they need.
    let fmu = apogee::fmu::Fmu::load(&apogee::fmu::default_path()).unwrap();
    if !fmu.has(&["g_load_max"]) {
        fails(
            &["optimize", "--max-g-load", "10"],
            "needs the FMU output g_load_max",
        );
    }
    fails(&["optimize", "--max-q", "0"], "--max-q 0: must be positive");
}

#[test]
fn bad_vehicle_files_name_the_file_and_the_key() {
    let dir = scratch("bad-vehicles");
    fails(
        &["simulate", "--vehicle", "/nonexistent/v.toml"],
        "vehicle file /nonexistent/v.toml: No such file",
    );
    let cases = [
        (
            "unknown-key.toml",
            "dry_mas = 3\n",
            "unknown field `dry_mas`",
        ),
        ("wrong-type.toml", "dry_mass = \"heavy\"\n", "dry_mass"),
        (
            "unknown-param.toml",
            "[parameters]\nIsp_s = 200\n",
            "[parameters] the FMU has no variable named \"Isp_s\" (closest: Isp",
        ),
        (
            "param-type.toml",
            "[parameters]\nskin_friction = 1\n",
            "skin_friction = 1: expected true or false",
        ),
        ("motor.toml", "[motor]\neng = \"missing.eng\"\n", "[motor] "),
    ];
    for (name, text, message) in cases {
        let path = write(&dir, name, text);
        fails(
            &["simulate", "--vehicle", &path],
            &format!("vehicle file {path}: "),
        );
        fails(&["simulate", "--vehicle", &path], message);
    }
}

#[test]
fn an_eng_file_with_a_garbage_line_is_an_error_naming_file_and_line() {
    let dir = scratch("garbage-eng");
    let eng = write(
        &dir,
        "bad.eng",
        "; a motor\nX1 98 400 P 1.0 2.0 Maker\n0.1 500\n0.5 5OO\n1.0 0\n",
    );
    fails(
        &["simulate", &eng],
        &format!("{eng}: line 4: expected `time thrust`"),
    );
    let toml = write(&dir, "v.toml", "[motor]\neng = \"bad.eng\"\n");
    fails(&["simulate", "--vehicle", &toml], "bad.eng: line 4");
}

/// Issue 11's new FMU variables that the vehicle file's [drag], [wind] and [site] need.
const ISSUE_11_VARIABLES: [&str; 14] = [
    "drag_model",
    "cd_table_n",
    "cd_table_mach[1]",
    "cd_table_cd[1]",
    "h0",
    "wind_n",
    "wind_h[1]",
    "wind_speed[1]",
    "after_impact",
    "altitude",
    "q_max",
    "mach_max",
    "g_load_max",
    "v_rail",
];

fn require_issue_11_variables() {
    let xml = packaged_xml();
    let missing: Vec<&str> = ISSUE_11_VARIABLES
        .into_iter()
        .filter(|n| !xml.contains(&format!("<ScalarVariable name=\"{n}\"")))
        .collect();
    assert!(missing.is_empty(), "the packaged FMU lacks {missing:?}");
}

/// The realistic example vehicle with its CD(Mach) table, wind and site
/// elevation flies, and `simulate --json` reports the flight's extremes.
#[test]
fn the_kestrel_vehicle_flies_with_its_drag_curve_wind_and_site() {
    require_issue_11_variables();
    let dir = scratch("kestrel");
    let j = dir.join("k.json");
    let out = ok(&[
        "simulate",
        "--vehicle",
        &example("kestrel.toml"),
        "--json",
        j.to_str().unwrap(),
    ]);
    assert!(!out.contains("warning"), "{out}");
    let j = json(&j);
    assert!((num(&j, "fuel_kg") - 2.037).abs() < 1e-6, "{j}");
    assert!((num(&j, "m0_kg") - 15.65).abs() < 1e-12, "{j}");
    for key in ["q_max_pa", "mach_max", "g_load_max", "v_rail_ms"] {
        assert!(num(&j, key) > 0.0, "{key}: {j}");
    }
    // A small L-motor rocket: subsonic, a couple of kilometres.
    assert!(
        num(&j, "mach_max") < 1.0 && (1000.0..4000.0).contains(&num(&j, "apogee_m")),
        "{j}"
    );
    // The drag model matters: the file's constant CD flies to another apogee.
    let k = dir.join("c.json");
    ok(&[
        "simulate",
        "--vehicle",
        &example("kestrel.toml"),
        "--set",
        "drag_model=constant",
        "--json",
        k.to_str().unwrap(),
    ]);
    assert_ne!(num(&json(&k), "apogee_m"), num(&j, "apogee_m"));
}

#[test]
fn site_and_limits_sections_reach_the_fmu_and_the_optimizer() {
    let dir = scratch("site-limits");
    // [site] launch_angle_deg is gamma0 in radians, and the rail its rail_length.
    let file = write(
        &dir,
        "site.toml",
        "[site]\nlaunch_angle_deg = 80.0\nrail_length = 2.0\n",
    );
    let from_file = ok(&["simulate", "--vehicle", &file]);
    let gamma0 = format!("gamma0={}", 80.0f64.to_radians());
    let by_set = ok(&["simulate", "--set", &gamma0, "--set", "rail_length=2"]);
    assert_eq!(from_file, by_set);
    assert!(
        number_after(&from_file, "apogee     ") < 12_000.0,
        "{from_file}"
    );
    // [limits] peak_thrust is optimize's bound unless the command line gives one.
    let file = write(&dir, "limits.toml", "[limits]\npeak_thrust = 100.0\n");
    fails(
        &["optimize", "--vehicle", &file],
        "the vehicle file's [limits] peak_thrust: a peak of 100.0 N cannot deliver",
    );
    fails(
        &["optimize", "--vehicle", &file, "--peak-thrust", "200"],
        "--peak-thrust 200: a peak of 200.0 N",
    );
}

#[test]
fn a_table_with_a_step_flies_the_steps_impulse() {
    let dir = scratch("step");
    // 2 s at 4000 N, a step down to 500 N for 8 s: 12 000 N s.
    let csv = write(
        &dir,
        "step.csv",
        "t,F\n0,4000\n2,4000\n2,500\n10,500\n10,0\n",
    );
    let j = dir.join("s.json");
    ok(&["simulate", &csv, "--json", j.to_str().unwrap()]);
    let j = json(&j);
    assert!((num(&j, "impulse_ns") - 12_000.0).abs() < 1e-6, "{j}");
    let c = num(&j, "fuel_impulse_ns") / num(&j, "m_fuel_kg");
    assert!((num(&j, "fuel_kg") - 12_000.0 / c).abs() < 1e-6, "{j}");
}

/// The landing fields of a `simulate --json` of `toml` (with `extra` arguments).
fn landing_of(dir: &Path, toml: &str, extra: &[&str]) -> serde_json::Value {
    let j = dir.join(format!(
        "{}.json",
        Path::new(toml).file_stem().unwrap().to_str().unwrap()
    ));
    let mut args = vec!["simulate", "--vehicle", toml, "--json", j.to_str().unwrap()];
    args.extend(extra);
    ok(&args);
    json(&j)
}

const LANDING_KEYS: [&str; 6] = [
    "landing_east_m",
    "landing_north_m",
    "v_impact_ms",
    "drift_m",
    "t_impact_s",
    "apogee_m",
];

/// A drogue at the apogee on the default vehicle from a 3 m rail at 1200 m: what the wind
/// files below fly.
const DROGUE_AT_1200_M: &str = "[site]\nelevation = 1200.0\nrail_length = 3.0\n\n\
    [[recovery]]\nname = \"drogue\"\ncds = 0.8\ntrigger = \"apogee\"\ndelay = 1.0\n";

#[test]
fn a_wind_csv_above_sea_level_flies_as_the_same_profile_above_the_pad() {
    let dir = scratch("wind-forms");
    // (h above the pad, speed, from_deg): a wind veering from the south-west to the north.
    let rows = [
        (0.0, 3.0, 225.0),
        (800.0, 8.0, 260.0),
        (3000.0, 14.0, 300.0),
        (9000.0, 25.0, 350.0),
    ];
    let csv = |head: &str, dh: f64| {
        let mut t = format!("{head}\n");
        for (h, s, d) in rows {
            t += &format!("{},{s},{d}\n", h + dh);
        }
        t
    };
    write(&dir, "h.csv", &csv("h,speed,from_deg", 0.0));
    write(&dir, "asl.csv", &csv("altitude,speed,from_deg", 1200.0));
    let file = |wind: &str| format!("{DROGUE_AT_1200_M}\n[wind]\n{wind}\n");
    let by_h = write(&dir, "by-h.toml", &file("csv = \"h.csv\""));
    let asl = write(&dir, "asl.toml", &file("csv = \"asl.csv\""));
    let inline = write(
        &dir,
        "inline.toml",
        &file(&format!(
            "h = {:?}\nspeed = {:?}\nfrom_deg = {:?}",
            rows.map(|r| r.0),
            rows.map(|r| r.1),
            rows.map(|r| r.2)
        )),
    );
    let calm = write(&dir, "calm.toml", DROGUE_AT_1200_M);
    let (a, b, c) = (
        landing_of(&dir, &by_h, &[]),
        landing_of(&dir, &asl, &[]),
        landing_of(&dir, &inline, &[]),
    );
    let calm = landing_of(&dir, &calm, &[]);
    for key in LANDING_KEYS {
        assert_eq!(a[key], b[key], "{key}: h and altitude forms");
        assert_eq!(a[key], c[key], "{key}: the csv and inline");
    }
    assert_eq!(a["deployments"], b["deployments"]);
    // The wind carries the descent the way it blows: from the apogee's point towards a
    // bearing between 45 deg (where the ground wind blows) and 170 deg (the top's).
    let (e, n) = (num(&a, "landing_east_m"), num(&a, "landing_north_m"));
    let (de, dn) = (e - num(&a, "apogee_east_m"), n - num(&a, "apogee_north_m"));
    let bearing = de.atan2(dn).to_degrees();
    assert!(
        (45.0..170.0).contains(&bearing) && de.hypot(dn) > 1000.0,
        "{a}"
    );
    assert!((de.hypot(dn) - num(&a, "drift_m")).abs() < 1e-9);
    // Calm, on a northward launch: nothing east, a short drift.
    assert_eq!(num(&calm, "landing_east_m"), 0.0, "{calm}");
    assert!(num(&calm, "drift_m") < 10.0, "{calm}");

    // The pad 500 m higher (--set h0, which the altitudes follow): the first point is
    // below the pad. Above it the profile is the file's, the wind at the pad interpolated
    // between the points around it by east and north components, as the FMU does: written
    // out here as a profile above the new pad.
    let uv = |s: f64, d: f64| {
        let d = d.to_radians();
        (-s * d.sin(), -s * d.cos())
    };
    let ((u0, v0), (u1, v1)) = (uv(rows[0].1, rows[0].2), uv(rows[1].1, rows[1].2));
    let f = 500.0 / 800.0;
    let (u, v) = (u0 + f * (u1 - u0), v0 + f * (v1 - v0));
    let mut shifted = format!(
        "h,speed,from_deg\n0,{},{}\n",
        u.hypot(v),
        (-u).atan2(-v).to_degrees().rem_euclid(360.0)
    );
    for (h, s, d) in &rows[1..] {
        shifted += &format!("{},{s},{d}\n", h - 500.0);
    }
    write(&dir, "shifted.csv", &shifted);
    let high = write(&dir, "high.toml", &file("csv = \"shifted.csv\""));
    let r = apogee(&["simulate", "--vehicle", &asl, "--set", "h0=1700"]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    let note = "asl.csv: 1 of 4 points lie below the pad (elevation 1700 m) and are left out";
    assert!(r.stdout.contains(note), "{}", r.stdout);
    let clipped = landing_of(&dir, &asl, &["--set", "h0=1700"]);
    let written = landing_of(&dir, &high, &["--set", "h0=1700"]);
    for key in LANDING_KEYS {
        let (x, y) = (num(&clipped, key), num(&written, key));
        assert!((x - y).abs() < 1e-6, "{key}: {x} vs {y}");
    }
    assert!(
        (num(&clipped, "landing_east_m") - e).abs() > 1.0,
        "the pad moved"
    );
}

#[test]
fn a_vehicle_without_recovery_lands_ballistic_and_its_trajectory_stops_at_apogee() {
    let dir = scratch("no-recovery");
    let j = dir.join("k.json");
    let out = dir.join("out");
    ok(&[
        "simulate",
        "--vehicle",
        &example("kestrel.toml"),
        "--json",
        j.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let j = json(&j);
    assert_eq!(j["deployments"], serde_json::json!([]));
    // Ballistic: far faster than under a canopy; the landing the impact's range.
    assert!(num(&j, "v_impact_ms") > 100.0, "{j}");
    assert_eq!(num(&j, "landing_range_m"), num(&j, "impact_range_m"));
    let csv = std::fs::read_to_string(out.join("trajectories.csv")).unwrap();
    let last: Vec<f64> = csv
        .lines()
        .last()
        .unwrap()
        .split(',')
        .skip(1)
        .map(|x| x.parse().unwrap())
        .collect();
    assert!((last[1] - num(&j, "apogee_m")).abs() < 0.01, "{last:?}");
}

#[test]
fn bad_recovery_and_wind_sections_name_the_table_the_key_and_the_rule() {
    let dir = scratch("bad-recovery");
    let five: String = (1..=5)
        .map(|k| format!("[[recovery]]\nname = \"d{k}\"\ncds = 1\ntrigger = \"apogee\"\n"))
        .collect();
    let cases = [
        (
            "five.toml",
            five.as_str(),
            "5 [[recovery]] tables; the FMU holds at most 4 recovery devices (chute_n <= 4)",
        ),
        (
            "trigger.toml",
            "[[recovery]]\nname = \"main\"\ncds = 5\ntrigger = \"altitud\"\naltitude = 300\n",
            "[[recovery]] 1 (\"main\"): trigger = \"altitud\" must be \"apogee\", \"altitude\" or \"burnout\"",
        ),
        (
            "no-altitude.toml",
            "[[recovery]]\nname = \"main\"\ncds = 5\ntrigger = \"altitude\"\n",
            "[[recovery]] 1 (\"main\"): trigger = \"altitude\" needs altitude",
        ),
        (
            "header.toml",
            "[wind]\ncsv = \"wind.csv\"\n",
            "wind.csv: line 1: the header must be h,speed,from_deg",
        ),
    ];
    write(&dir, "wind.csv", "alt,speed,dir\n0,1,2\n");
    for (name, text, message) in cases {
        let path = write(&dir, name, text);
        fails(
            &["simulate", "--vehicle", &path],
            &format!("vehicle file {path}: "),
        );
        fails(&["simulate", "--vehicle", &path], message);
    }
}

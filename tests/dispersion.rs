//! `apogee dispersion` end to end through the built binary and the packaged FMU: the
//! statistics in the JSON recomputed here from the CSV, the same rows whatever the number of
//! workers, a CSV campaign flown again from its own file, failing samples reported with the
//! FMU's reason while the campaign goes on, and the errors of bad options. (The scipy
//! reference re-flies samples in tests/python/test_dispersion.py.)

mod common;

use std::path::Path;

use common::{apogee, json, num, ok, scratch};

/// The fields of a CSV line: a field in quotes may hold commas, and "" is a quote.
fn fields(line: &str) -> Vec<String> {
    let (mut out, mut field, mut quoted, mut chars) =
        (Vec::new(), String::new(), false, line.chars().peekable());
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut field)),
            (c, _) => field.push(c),
        }
    }
    out.push(field);
    out
}

/// The rows of a campaign's CSV: header and fields.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = fields(lines.next().unwrap());
    (header, lines.map(fields).collect())
}

fn column(header: &[String], rows: &[Vec<String>], name: &str) -> Vec<f64> {
    let c = header.iter().position(|h| h == name).unwrap();
    rows.iter()
        .filter(|r| !r[c].is_empty())
        .map(|r| r[c].parse().unwrap())
        .collect()
}

/// Mean, sample standard deviation and the linear-interpolation percentile, written here
/// from their definitions.
fn mean_std(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, var.sqrt())
}

fn percentile(v: &[f64], p: f64) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let rank = (s.len() - 1) as f64 * p / 100.0;
    let (lo, hi) = (rank.floor() as usize, rank.ceil() as usize);
    s[lo] + (rank - lo as f64) * (s[hi] - s[lo])
}

fn campaign(dir: &Path, extra: &str) -> (serde_json::Value, Vec<String>, Vec<Vec<String>>) {
    let line = format!(
        "dispersion --quiet --samples 400 --seed 11 --sigma CD=0.012 --sigma Isp=2 \
         --uniform m0=34.2,35.2 --out {} {extra}",
        dir.display()
    );
    ok(&common::words(&line));
    let (header, rows) = read_csv(&dir.join("dispersion.csv"));
    (json(&dir.join("dispersion.json")), header, rows)
}

#[test]
fn the_statistics_are_those_of_the_csv() {
    let dir = scratch("dispersion-stats");
    let (j, header, rows) = campaign(&dir, "");
    assert_eq!(
        header,
        [
            "sample",
            "CD",
            "Isp",
            "m0",
            "h_max",
            "t_apogee",
            "r_impact",
            "t_impact",
            "g_load_max",
            "q_max",
            "error",
            "east",
            "north",
            "v_impact",
            "apogee_east",
            "apogee_north"
        ]
    );
    assert_eq!(rows.len(), 400);
    assert_eq!(num(&j, "samples"), 400.0);
    assert_eq!(num(&j, "failed"), 0.0);
    assert!(num(&j, "flights_per_s") > 0.0 && num(&j, "wall_s") > 0.0);
    for key in ["h_max", "r_impact"] {
        let v = column(&header, &rows, key);
        let (mean, std) = mean_std(&v);
        let s = &j[key];
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1.0);
        assert!(close(num(s, "mean"), mean), "{key} mean");
        assert!(close(num(s, "std"), std), "{key} std");
        for (p, name) in [
            (1.0, "p01"),
            (5.0, "p05"),
            (50.0, "p50"),
            (95.0, "p95"),
            (99.0, "p99"),
        ] {
            assert!(close(num(s, name), percentile(&v, p)), "{key} {name}");
        }
        let (lo, hi) = v
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
        assert_eq!((num(s, "min"), num(s, "max")), (lo, hi));
    }
    // The draws have the asked spread: sigma 0.012 on CD around the paper's 0.24059
    // (within sampling error for 400 draws), m0 inside its range.
    let (cd_mean, cd_std) = mean_std(&column(&header, &rows, "CD"));
    assert!((cd_mean - 0.24059).abs() < 0.003, "{cd_mean}");
    assert!((cd_std - 0.012).abs() < 0.0015, "{cd_std}");
    assert!(column(&header, &rows, "m0")
        .iter()
        .all(|m| (34.2..=35.2).contains(m)));
    // More drag, lower apogee: the correlation over the campaign is clearly negative.
    let (cd, h) = (
        column(&header, &rows, "CD"),
        column(&header, &rows, "h_max"),
    );
    let (mc, mh) = (mean_std(&cd).0, mean_std(&h).0);
    let cov: f64 = cd.iter().zip(&h).map(|(a, b)| (a - mc) * (b - mh)).sum();
    assert!(cov < 0.0);
    let svg = std::fs::read_to_string(dir.join("apogee_histogram.svg")).unwrap();
    assert!(svg.contains("nominal flight"));
    let svg = std::fs::read_to_string(dir.join("impact_points.svg")).unwrap();
    for label in [
        "nominal landing",
        "pad",
        "1 sigma ellipse",
        "2 sigma ellipse",
        "3 sigma ellipse",
        "east of the pad, m",
        "north of the pad, m",
    ] {
        assert!(svg.contains(label), "impact_points.svg: {label}");
    }
    assert!(!dir.join("landing.kml").exists(), "no site, no maps");
    // The impact speed's statistics, as h_max's.
    let v = column(&header, &rows, "v_impact");
    assert!((num(&j["v_impact"], "mean") - mean_std(&v).0).abs() < 1e-9);
    assert_eq!(num(&j["v_impact"], "p50"), percentile(&v, 50.0));
    // This FMU flies in one vertical plane and has no east and north outputs: the landing
    // point is r_impact along north, and the apogee's point is between the pad and it.
    let (east, north) = (
        column(&header, &rows, "east"),
        column(&header, &rows, "north"),
    );
    assert!(east.iter().all(|e| *e == 0.0));
    assert_eq!(north, column(&header, &rows, "r_impact"));
    for (key, (ce, cn)) in [
        ("landing", ("east", "north")),
        ("apogee_point", ("apogee_east", "apogee_north")),
    ] {
        let points: Vec<(f64, f64)> = column(&header, &rows, ce)
            .into_iter()
            .zip(column(&header, &rows, cn))
            .collect();
        zone_is_that_of(&j[key], &points, key);
    }
}

/// The landing zone of `points` computed here from the definitions, against the JSON's:
/// the mean, the sample covariance's eigenvalues from its trace and determinant, the
/// major axis from an eigenvector, the Mahalanobis distances with the inverse matrix (or,
/// for points on a line, along it), the radii as percentiles of the distances.
fn zone_is_that_of(z: &serde_json::Value, points: &[(f64, f64)], what: &str) {
    let n = points.len() as f64;
    let me = points.iter().map(|p| p.0).sum::<f64>() / n;
    let mn = points.iter().map(|p| p.1).sum::<f64>() / n;
    let (mut a, mut b, mut c) = (0.0, 0.0, 0.0);
    for (e, nn) in points {
        a += (e - me) * (e - me);
        b += (e - me) * (nn - mn);
        c += (nn - mn) * (nn - mn);
    }
    let (a, b, c) = (a / (n - 1.0), b / (n - 1.0), c / (n - 1.0));
    let (t, d) = (a + c, a * c - b * b);
    let root = (t * t / 4.0 - d).max(0.0).sqrt();
    let (l1, l2) = (t / 2.0 + root, (t / 2.0 - root).max(0.0));
    // An eigenvector of l1: (b, l1 - a), or an axis when b = 0.
    let (ve, vn) = if b != 0.0 {
        (b, l1 - a)
    } else if a >= c {
        (1.0, 0.0)
    } else {
        (0.0, 1.0)
    };
    let bearing = ve.atan2(vn).to_degrees().rem_euclid(180.0);
    let close = |x: f64, y: f64, tol: f64| (x - y).abs() <= tol * y.abs().max(1.0);
    assert!(close(num(z, "mean_east"), me, 1e-9), "{what} mean_east");
    assert!(close(num(z, "mean_north"), mn, 1e-9), "{what} mean_north");
    let mahalanobis2 = |(e, nn): (f64, f64)| {
        let (de, dn) = (e - me, nn - mn);
        if d > 1e-9 * t * t {
            (c * de * de - 2.0 * b * de * dn + a * dn * dn) / d
        } else {
            let along = (de * ve + dn * vn) / ve.hypot(vn);
            along * along / l1
        }
    };
    let ellipses = z["ellipses"].as_array().unwrap();
    assert_eq!(ellipses.len(), 3);
    for (k, e) in ellipses.iter().enumerate() {
        let s = (k + 1) as f64;
        assert_eq!(num(e, "sigma"), s);
        assert!(
            close(num(e, "semi_major_m"), s * l1.sqrt(), 1e-6),
            "{what} {e}"
        );
        assert!((num(e, "semi_minor_m") - s * l2.sqrt()).abs() < 1e-6 * s * l1.sqrt());
        let db = (num(e, "bearing_deg") - bearing).abs();
        assert!(db.min(180.0 - db) < 1e-6, "{what} {e}: bearing {bearing}");
        let inside = points.iter().filter(|p| mahalanobis2(**p) <= s * s).count() as f64;
        assert!(
            (num(e, "inside") * n - inside).abs() <= 1.0,
            "{what} {e}: {inside}"
        );
    }
    let r: Vec<f64> = points
        .iter()
        .map(|(e, nn)| (e - me).hypot(nn - mn))
        .collect();
    for (key, p) in [("r50_m", 50.0), ("r90_m", 90.0), ("r95_m", 95.0)] {
        assert!(close(num(z, key), percentile(&r, p), 1e-9), "{what} {key}");
    }
}

#[test]
fn the_rows_do_not_depend_on_the_number_of_workers() {
    let (one, two) = (scratch("dispersion-1w"), scratch("dispersion-2w"));
    campaign(&one, "--workers 1");
    campaign(&two, "--workers 2");
    let read = |d: &Path| std::fs::read_to_string(d.join("dispersion.csv")).unwrap();
    assert_eq!(read(&one), read(&two));
    // Another seed, other rows.
    let other = scratch("dispersion-seed");
    ok(&common::words(&format!(
        "dispersion --quiet --samples 400 --seed 12 --sigma CD=0.012 --sigma Isp=2 \
         --uniform m0=34.2,35.2 --out {}",
        other.display()
    )));
    assert_ne!(read(&one), read(&other));
}

#[test]
fn a_campaign_csv_flies_again_to_the_same_results() {
    let dir = scratch("dispersion-again");
    campaign(&dir, "");
    let again = scratch("dispersion-again-2");
    ok(&common::words(&format!(
        "dispersion --quiet --from-csv {} --out {}",
        dir.join("dispersion.csv").display(),
        again.display()
    )));
    let read = |d: &Path| std::fs::read_to_string(d.join("dispersion.csv")).unwrap();
    assert_eq!(read(&dir), read(&again));
}

#[test]
fn failing_samples_are_reported_and_the_campaign_goes_on() {
    let dir = scratch("dispersion-fail");
    // m_fuel around m0 = 34.68 kg: about half the draws are at or above it.
    let line = format!(
        "dispersion --quiet --samples 200 --uniform m_fuel=30,40 --out {}",
        dir.display()
    );
    ok(&common::words(&line));
    let j = json(&dir.join("dispersion.json"));
    let (header, rows) = read_csv(&dir.join("dispersion.csv"));
    let fuel = column(&header, &rows, "m_fuel");
    let expected_failures = fuel.iter().filter(|m| **m >= 34.68).count();
    assert!(expected_failures > 50 && expected_failures < 150);
    assert_eq!(num(&j, "failed") as usize, expected_failures);
    let e = header.iter().position(|h| h == "error").unwrap();
    for (row, m) in rows.iter().zip(&fuel) {
        let failed = !row[e].is_empty();
        assert_eq!(failed, *m >= 34.68, "m_fuel {m}: {row:?}");
        if failed {
            assert!(row[e].contains("m_fuel"), "the FMU's reason: {:?}", row[e]);
        }
    }
    assert!(
        j["h_max"]["mean"].is_number(),
        "statistics of the samples that flew"
    );
}

#[test]
fn bad_options_are_errors_that_say_why() {
    let dir = scratch("dispersion-bad");
    let out = dir.display().to_string();
    for (args, needle) in [
        ("--sigma nope=1", "nope"),
        ("--sigma CD", "NAME=VALUE"),
        ("--sigma CD=-1", ">= 0"),
        ("--uniform CD=1,0", "LO <= HI"),
        ("--sigma skin_friction=1", "not a Real parameter"),
        ("--samples 10", "nothing is dispersed"),
        (
            "--vehicle examples/vehicles/kestrel.toml --sigma CD=0.01",
            "disperse the table's points cd_table_cd[k]",
        ),
    ] {
        let r = apogee(&common::words(&format!(
            "dispersion --quiet {args} --out {out}"
        )));
        assert_ne!(r.status, 0, "{args}");
        assert!(r.stderr.contains(needle), "{args}: {}", r.stderr);
    }
}

/// The campaign of the interruption test: long enough (seconds on two cores) to be
/// interrupted once its CSV has rows, short enough for CI.
const LONG: &str = "dispersion --quiet --samples 60000 --seed 21 --workers 2 --sigma CD=0.012 \
                    --sigma Isp=2 --uniform m0=34.2,35.2 --uniform m_fuel=10,36";

/// The JSON without what differs from run to run (wall time, rate, rows resumed).
fn statistics(j: &serde_json::Value) -> serde_json::Value {
    let mut j = j.clone();
    for key in ["wall_s", "flights_per_s", "resumed"] {
        j.as_object_mut().unwrap().remove(key);
    }
    j
}

#[cfg(unix)]
#[test]
fn an_interrupted_campaign_resumes_to_the_rows_of_one_flown_at_once() {
    use std::process::{Command, Stdio};
    let (whole, cut) = (scratch("dispersion-whole"), scratch("dispersion-cut"));
    let args = |dir: &Path| common::words(&format!("{LONG} --out {}", dir.display()));
    let csv = cut.join("dispersion.csv");
    let mut child = Command::new(env!("CARGO_BIN_EXE_apogee"))
        .args(args(&cut))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // SIGINT once the CSV holds rows past its header (the rows are flushed every second).
    let started = std::time::Instant::now();
    while std::fs::read(&csv).map_or(0, |b| b.iter().filter(|&&c| c == b'\n').count()) < 2 {
        assert!(
            started.elapsed().as_secs() < 60,
            "no rows in {}",
            csv.display()
        );
        assert!(
            child.try_wait().unwrap().is_none(),
            "the campaign ended early"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let kill = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{stderr}");
    assert!(stderr.contains("--resume"), "says how to resume: {stderr}");
    // A valid CSV: the header and complete rows, numbered from 1, fewer than the campaign's.
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.ends_with('\n'), "no half-written line");
    let (header, rows) = read_csv(&csv);
    assert_eq!(header.len(), 1 + 4 + 12);
    assert!(
        !rows.is_empty() && rows.len() < 60000,
        "{} rows",
        rows.len()
    );
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row[0], (k + 1).to_string());
        assert_eq!(row.len(), header.len(), "row {}: {row:?}", k + 1);
        let (error, results) = (&row[11], [&row[5..11], &row[12..]].concat());
        if error.is_empty() {
            assert!(results.iter().all(|x| x.parse::<f64>().is_ok()), "{row:?}");
        } else {
            assert!(results.iter().all(String::is_empty), "{row:?}");
        }
    }
    assert!(
        stderr.contains(&format!("interrupted: {} of 60000", rows.len())),
        "{stderr}"
    );
    // A process killed in the middle of a write leaves a piece of a row: --resume drops it.
    let piece = format!("{},0.2", rows.len() + 1);
    std::fs::write(&csv, format!("{text}{piece}")).unwrap();
    let resumed = ok(&{
        let mut a = args(&cut);
        a.push("--resume".into());
        a
    });
    assert!(resumed.contains("from the interrupted run"), "{resumed}");
    ok(&args(&whole));
    let read = |d: &Path| std::fs::read_to_string(d.join("dispersion.csv")).unwrap();
    assert!(read(&whole) == read(&cut), "the same rows, byte for byte");
    let (jw, jc) = (
        json(&whole.join("dispersion.json")),
        json(&cut.join("dispersion.json")),
    );
    assert_eq!(statistics(&jw), statistics(&jc));
    for zone in ["landing", "apogee_point"] {
        assert!(jc[zone]["ellipses"].is_array(), "{zone}");
        assert_eq!(jc[zone], jw[zone], "the resumed {zone} is the whole run's");
    }
    assert_eq!(num(&jc, "resumed") as usize, rows.len());
    assert!(num(&jw, "failed") > 0.0, "failures are resumed too");
}

#[test]
fn resume_refuses_the_csv_of_another_campaign() {
    let dir = scratch("dispersion-other");
    let line = |seed: u32, extra: &str| {
        common::words(&format!(
            "dispersion --quiet --samples 50 --seed {seed} --sigma CD=0.012 --out {} {extra}",
            dir.display()
        ))
    };
    ok(&line(11, ""));
    let csv = dir.join("dispersion.csv");
    let before = std::fs::read(&csv).unwrap();
    for (args, needle) in [
        (line(12, "--resume"), "sample 1 of seed 12 is"),
        (line(11, "--sigma Isp=2 --resume"), "its header is"),
        (
            line(11, "--set skin_friction=true --resume"),
            "flies again to other results",
        ),
    ] {
        let r = apogee(&args);
        assert_ne!(r.status, 0, "{args:?}");
        assert!(
            r.stderr.contains("cannot resume") && r.stderr.contains(needle),
            "{}",
            r.stderr
        );
        assert_eq!(
            std::fs::read(&csv).unwrap(),
            before,
            "the CSV is left as it was"
        );
    }
    // Fewer samples than the CSV's rows: not this campaign either.
    let r = apogee(&common::words(&format!(
        "dispersion --quiet --samples 40 --seed 11 --sigma CD=0.012 --out {} --resume",
        dir.display()
    )));
    assert_ne!(r.status, 0);
    assert!(
        r.stderr.contains("more rows than the campaign's 40"),
        "{}",
        r.stderr
    );
    // More samples: the campaign goes on from its 50 rows to the rows of one of 80.
    let more = |d: &Path, extra: &str| {
        ok(&common::words(&format!(
            "dispersion --quiet --samples 80 --seed 11 --sigma CD=0.012 --out {} {extra}",
            d.display()
        )))
    };
    more(&dir, "--resume");
    let at_once = scratch("dispersion-other-80");
    more(&at_once, "");
    let read = |d: &Path| std::fs::read_to_string(d.join("dispersion.csv")).unwrap();
    assert_eq!(read(&dir), read(&at_once));
}

/// A vehicle file with a site: `[site]` as given.
fn vehicle_with_site(dir: &Path, site: &str) -> std::path::PathBuf {
    let path = dir.join("site.toml");
    std::fs::write(&path, format!("name = \"paper at a site\"\n[site]\n{site}")).unwrap();
    path
}

#[test]
fn a_site_with_coordinates_gets_the_landing_zone_as_geojson_and_kml() {
    let dir = scratch("dispersion-maps");
    let vehicle = vehicle_with_site(&dir, "latitude = 39.39\nlongitude = -8.29\n");
    ok(&common::words(&format!(
        "dispersion --quiet --vehicle {} --samples 300 --seed 4 --sigma CD=0.012 \
         --sigma gamma0=0.01 --out {}",
        vehicle.display(),
        dir.display()
    )));
    let (header, rows) = read_csv(&dir.join("dispersion.csv"));
    let points: Vec<(f64, f64)> = column(&header, &rows, "east")
        .into_iter()
        .zip(column(&header, &rows, "north"))
        .collect();
    assert_eq!(points.len(), 300);
    // GeoJSON: a FeatureCollection of a Point per landing point (300), a Polygon per
    // ellipse (3) and the pad, nominal and mean landing points (3).
    let text = std::fs::read_to_string(dir.join("landing.geojson")).unwrap();
    let g: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(g["type"], "FeatureCollection");
    let features = g["features"].as_array().unwrap();
    assert_eq!(features.len(), 300 + 3 + 3);
    let of_kind = |kind: &str| -> Vec<&serde_json::Value> {
        features
            .iter()
            .filter(|f| f["properties"]["kind"] == kind)
            .collect()
    };
    let landing = of_kind("landing");
    assert_eq!(landing.len(), 300);
    for (f, (e, n)) in landing.iter().zip(&points) {
        assert_eq!(f["type"], "Feature");
        assert_eq!(f["geometry"]["type"], "Point");
        let c = f["geometry"]["coordinates"].as_array().unwrap();
        let (lon, lat) = (c[0].as_f64().unwrap(), c[1].as_f64().unwrap());
        // A degree of latitude is 111.0 km there (within 0.3 %), and east is 0 (no wind, at
        // azimuth 0 the flight stays in the north-south plane): the longitude is the pad's.
        assert!((((lat - 39.39) * 111_000.0) - n).abs() <= 0.003 * n.abs() + 1e-6);
        assert!((lon - -8.29).abs() < 1e-12 && *e == 0.0);
        assert_eq!(num(&f["properties"], "north_m"), *n);
    }
    let pad = of_kind("pad");
    assert_eq!(pad.len(), 1);
    assert_eq!(
        pad[0]["geometry"]["coordinates"],
        serde_json::json!([-8.29, 39.39])
    );
    assert_eq!(of_kind("nominal landing").len(), 1);
    let ellipses = of_kind("ellipse");
    assert_eq!(ellipses.len(), 3);
    for (k, f) in ellipses.iter().enumerate() {
        assert_eq!(f["geometry"]["type"], "Polygon");
        assert_eq!(num(&f["properties"], "sigma"), (k + 1) as f64);
        let rings = f["geometry"]["coordinates"].as_array().unwrap();
        assert_eq!(rings.len(), 1, "one exterior ring");
        let ring = rings[0].as_array().unwrap();
        assert!(ring.len() >= 4);
        assert_eq!(ring.first(), ring.last(), "a closed ring");
        for p in ring {
            let p = p.as_array().unwrap();
            assert_eq!(p.len(), 2);
            let (lon, lat) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
            assert!((-180.0..=180.0).contains(&lon) && (-90.0..=90.0).contains(&lat));
        }
    }
    // KML: well-formed XML (quick-xml checks that every end tag closes its start tag),
    // a Placemark for each of the 306 features, three Polygons with closed rings.
    let kml = std::fs::read_to_string(dir.join("landing.kml")).unwrap();
    let mut reader = quick_xml::Reader::from_str(&kml);
    let (mut stack, mut placemarks, mut polygons, mut rings) = (Vec::new(), 0, 0, Vec::new());
    loop {
        use quick_xml::events::Event;
        match reader.read_event().expect("well-formed KML") {
            Event::Start(e) => {
                let name = e.name().0.to_string();
                placemarks += usize::from(name == "Placemark");
                polygons += usize::from(name == "Polygon");
                stack.push(name);
            }
            Event::End(_) => {
                stack.pop();
            }
            Event::Text(t)
                if stack.last().map(String::as_str) == Some("coordinates")
                    && stack.iter().any(|s| s == "LinearRing") =>
            {
                rings.push(t.into_inner().into_owned());
            }
            Event::Eof => break,
            _ => {}
        }
    }
    assert!(stack.is_empty(), "every element closed");
    assert!(kml.contains("<kml xmlns=\"http://www.opengis.net/kml/2.2\">"));
    assert_eq!((placemarks, polygons, rings.len()), (306, 3, 3));
    for ring in rings {
        let p: Vec<&str> = ring.split_whitespace().collect();
        assert!(p.len() >= 4 && p.first() == p.last(), "a closed ring");
    }
}

#[test]
fn no_out_writes_nothing() {
    let dir = scratch("dispersion-no-out");
    let run = |args: &str| {
        std::process::Command::new(env!("CARGO_BIN_EXE_apogee"))
            .args(common::words(args))
            .current_dir(&dir)
            .output()
            .unwrap()
    };
    let out = run("dispersion --quiet --no-out --samples 50 --sigma CD=0.012");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("50 flights") && stdout.contains("wrote no files"));
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        0,
        "nothing written"
    );
    // With --json, that file only.
    let out = run("dispersion --quiet --no-out --json s.json --samples 50 --sigma CD=0.012");
    assert!(out.status.success());
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, ["s.json"]);
    assert_eq!(num(&json(&dir.join("s.json")), "samples"), 50.0);
    for other in ["--csv x.csv", "--out o", "--resume"] {
        let out = run(&format!("dispersion --no-out {other} --sigma CD=0.01"));
        assert!(!out.status.success());
        assert!(String::from_utf8_lossy(&out.stderr).contains("cannot be used with"));
    }
}

#[test]
fn a_site_is_checked_field_by_field() {
    let dir = scratch("dispersion-bad-site");
    for (site, needle) in [
        (
            "latitude = 91\nlongitude = 0\n",
            "[site] latitude = 91 must be within",
        ),
        (
            "longitude = 10\n",
            "[site] longitude is given without latitude",
        ),
        (
            "azimuth_deg = 360\n",
            "[site] azimuth_deg = 360 must be in [0, 360)",
        ),
    ] {
        let vehicle = vehicle_with_site(&dir, site);
        let r = apogee(&common::words(&format!(
            "dispersion --quiet --vehicle {} --samples 5 --sigma CD=0.01 --out {}",
            vehicle.display(),
            dir.display()
        )));
        assert_ne!(r.status, 0, "{site}");
        assert!(r.stderr.contains(needle), "{site}: {}", r.stderr);
    }
}

/// `[site] azimuth_deg` turns the launch plane: launched towards the east in calm air, every
/// sample lands on the east axis, its distance from the pad the `r_impact` it has at azimuth
/// 0 on the north axis.
#[test]
fn the_launch_azimuth_turns_the_landing_zone() {
    let run = |name: &str, site: &str| {
        let dir = scratch(name);
        let vehicle = vehicle_with_site(&dir, site);
        let r = apogee(&common::words(&format!(
            "dispersion --quiet --vehicle {} --samples 20 --seed 4 --sigma CD=0.01 \
             --sigma gamma0=0.01 --out {}",
            vehicle.display(),
            dir.display()
        )));
        assert_eq!(r.status, 0, "{}", r.stderr);
        let (header, rows) = read_csv(&dir.join("dispersion.csv"));
        let col = |n: &str| header.iter().position(|h| h == n).unwrap();
        let num = |row: &Vec<String>, n: &str| row[col(n)].parse::<f64>().unwrap();
        rows.iter()
            .map(|row| (num(row, "east"), num(row, "north"), num(row, "r_impact")))
            .collect::<Vec<_>>()
    };
    let north = run("dispersion-azimuth-0", "azimuth_deg = 0\n");
    let east = run("dispersion-azimuth-90", "azimuth_deg = 90\n");
    for ((e0, n0, r0), (e1, n1, r1)) in north.iter().zip(&east) {
        assert!(r0 > &1.0, "the samples fly off the vertical: r_impact {r0}");
        assert_eq!((*e0, *n0), (0.0, *n0));
        assert!((n0.abs() - r0).abs() <= 1e-9 * r0);
        assert!(
            n1.abs() <= 1e-9 * r1,
            "east launch lands on the east axis: north {n1}"
        );
        assert!((e1.abs() - r1).abs() <= 1e-9 * r1);
        // The same flight, turned: the same distance from the pad.
        assert!((r1 - r0).abs() <= 1e-9 * r0, "{r0} {r1}");
    }
}

//! Shared by the CLI tests (tests/simulate.rs, tests/fit.rs): run the built `apogee`, a
//! scratch folder per test, and the packaged FMU's modelDescription.xml read directly from
//! the .fmu, so that expectations do not come from the host code under test.
#![allow(dead_code)] // each test file uses its own part

use std::io::Read;
use std::path::PathBuf;
use std::process::Output;

pub struct Run {
    pub status: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Run the built binary with `args`.
pub fn apogee<S: AsRef<std::ffi::OsStr>>(args: &[S]) -> Run {
    let out: Output = std::process::Command::new(env!("CARGO_BIN_EXE_apogee"))
        .args(args)
        .output()
        .expect("run apogee");
    Run {
        status: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// A command line split at white space (the scratch paths have none).
pub fn words(line: &str) -> Vec<String> {
    line.split_whitespace().map(String::from).collect()
}

/// `apogee` with `args`, which must succeed.
pub fn ok<S: AsRef<std::ffi::OsStr>>(args: &[S]) -> String {
    let r = apogee(args);
    assert_eq!(r.status, 0, "stdout:\n{}\nstderr:\n{}", r.stdout, r.stderr);
    r.stdout
}

/// An empty scratch folder for one test.
pub fn scratch(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("apogee-cli-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

pub fn json(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// A number field of a JSON object.
pub fn num(j: &serde_json::Value, key: &str) -> f64 {
    j[key]
        .as_f64()
        .unwrap_or_else(|| panic!("no number {key:?} in {j}"))
}

/// The modelDescription.xml inside the .fmu that build.rs packaged.
pub fn packaged_xml() -> String {
    let file = std::fs::File::open(apogee::fmu::default_path()).unwrap();
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut xml)
        .unwrap();
    xml
}

/// How many variables `base[k]` the XML declares (a plain text count).
pub fn array_len(xml: &str, base: &str) -> usize {
    xml.matches(&format!("name=\"{base}[")).count()
}

/// The start value of a Real variable in the XML (a plain text search).
pub fn start(xml: &str, name: &str) -> f64 {
    let at = xml
        .find(&format!("<ScalarVariable name=\"{name}\""))
        .unwrap();
    let rest = &xml[at..];
    let value = rest
        .split("start=\"")
        .nth(1)
        .unwrap()
        .split('"')
        .next()
        .unwrap();
    value.parse().unwrap()
}

/// The number that follows `label` in `text` (up to the next space).
pub fn number_after(text: &str, label: &str) -> f64 {
    let at = text
        .find(label)
        .unwrap_or_else(|| panic!("{label:?} not in:\n{text}"));
    let word = text[at + label.len()..].split_whitespace().next().unwrap();
    word.trim_end_matches([',', ':', ')'])
        .parse()
        .unwrap_or_else(|_| panic!("no number after {label:?}: {word:?}"))
}

/// Write a `t,F` table.
pub fn write_table(path: &std::path::Path, points: &[(f64, f64)]) {
    let mut s = String::from("t_s,F_N\n");
    for (t, f) in points {
        s.push_str(&format!("{t},{f}\n"));
    }
    std::fs::write(path, s).unwrap();
}

/// Trapezoid integral of a table, N s.
pub fn trapezoids(points: &[(f64, f64)]) -> f64 {
    points
        .windows(2)
        .map(|w| 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0))
        .sum()
}

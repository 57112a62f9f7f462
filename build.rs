//! Packages the FMU: `target/fmu/Rocket3DOF.fmu` (FMI 2.0) with `modelDescription.xml` and
//! `binaries/linux64/Rocket3DOF.so`, and `target/fmu/Rocket3DOF-fmi3.fmu` (FMI 3.0) with the
//! FMI 3.0 `modelDescription.xml` and the same library as `binaries/x86_64-linux/Rocket3DOF.so`
//! (it exports both interfaces' functions).
//!
//! The FMU crate (`fmu/`) is built by a nested `cargo build -p rocket3dof --profile fmu
//! --message-format=json` into a target directory of its own under OUT_DIR, and the files
//! are the ones cargo's messages name: the cdylib of the `compiler-artifact` message, and
//! the modelDescription.xml that the FMU crate's build script wrote into the OUT_DIR of its
//! `build-script-executed` message (the XML whose hash the library embeds as its GUID).
//! Nothing depends on where cargo keeps its files, and the FMU crate is built once per
//! target directory (no "output filename collision" with a workspace build of it).

use std::fs::{self, File};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use zip::write::SimpleFileOptions;

fn main() {
    let root = PathBuf::from(env("CARGO_MANIFEST_DIR"));
    for watched in ["fmu", "Cargo.toml", "Cargo.lock", "build.rs"] {
        println!("cargo:rerun-if-changed={}", root.join(watched).display());
    }
    println!("cargo:rerun-if-env-changed=CARGO_TARGET_DIR");
    let out_dir = PathBuf::from(env("OUT_DIR"));
    let built = build_fmu_crate(&root, &out_dir.join("fmu-build"));
    let xml =
        fs::read_to_string(&built.xml).unwrap_or_else(|e| panic!("{}: {e}", built.xml.display()));
    let identifier = model_identifier(&xml);
    // The packaged FMU goes where users and the Python tests look for it: target/fmu/ (or
    // under CARGO_TARGET_DIR when that is set).
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .map(|t| if t.is_relative() { root.join(t) } else { t })
        .unwrap_or_else(|| root.join("target"));
    let fmu_dir = target.join("fmu");
    fs::create_dir_all(&fmu_dir).expect("create target/fmu");
    let fmu = fmu_dir.join(format!("{identifier}.fmu"));
    package(&fmu, &xml, identifier, &built.library, "linux64").expect("write the .fmu");
    println!("cargo:rustc-env=ROCKET3DOF_FMU={}", fmu.display());
    let xml3 =
        fs::read_to_string(&built.xml3).unwrap_or_else(|e| panic!("{}: {e}", built.xml3.display()));
    let identifier3 = model_identifier(&xml3);
    let fmu3 = fmu_dir.join(format!("{identifier3}-fmi3.fmu"));
    package(&fmu3, &xml3, identifier3, &built.library, "x86_64-linux")
        .expect("write the FMI 3.0 .fmu");
    println!("cargo:rustc-env=ROCKET3DOF_FMU3={}", fmu3.display());
}

/// The `modelIdentifier` the XML declares for co-simulation: the library's name in the
/// archive.
fn model_identifier(xml: &str) -> &str {
    let key = "modelIdentifier=\"";
    let at = xml.find(key).expect("the XML declares a modelIdentifier") + key.len();
    let len = xml[at..].find('"').expect("a quoted attribute");
    &xml[at..at + len]
}

/// Whether a cargo package id is the FMU crate's (`path+file:///...#rocket3dof@0.1.0`, or
/// `rocket3dof 0.1.0 (path+file://...)` from older cargo).
fn is_fmu_crate(id: &str) -> bool {
    id.contains("#rocket3dof@") || id.starts_with("rocket3dof ")
}

fn env(name: &str) -> String {
    std::env::var(name).unwrap_or_else(|_| panic!("cargo sets {name}"))
}

/// What the nested build produced.
struct Built {
    library: PathBuf,
    xml: PathBuf,
    /// The FMI 3.0 modelDescription.xml, beside the FMI 2.0 one.
    xml3: PathBuf,
}

/// `cargo build -p rocket3dof --profile fmu` into `target_dir`; the cdylib and the XML as
/// cargo reports them.
fn build_fmu_crate(root: &Path, target_dir: &Path) -> Built {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let output = Command::new(cargo)
        .current_dir(root)
        .args(["build", "-p", "rocket3dof", "--lib", "--profile", "fmu"])
        .args(["--message-format", "json-render-diagnostics"])
        .arg("--manifest-path")
        .arg(root.join("Cargo.toml"))
        .arg("--target-dir")
        .arg(target_dir)
        // The outer build's flags for build scripts are not the FMU's.
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        .env_remove("RUSTC_WORKSPACE_WRAPPER")
        .output()
        .expect("run cargo for the FMU crate");
    if !output.status.success() {
        panic!(
            "building the FMU crate failed:\n{}",
            String::from_utf8_lossy(&output.stderr)
        );
    }
    let mut library = None;
    let mut xml = None;
    for line in String::from_utf8_lossy(&output.stdout).lines() {
        let Ok(message) = serde_json::from_str::<serde_json::Value>(line) else {
            continue;
        };
        // The library target's artifact, or the package's build script run (which has no
        // target field).
        let ours = message["package_id"].as_str().is_some_and(is_fmu_crate)
            && message["target"]["name"].as_str().unwrap_or("rocket3dof") == "rocket3dof";
        match message["reason"].as_str() {
            Some("compiler-artifact") if ours => {
                library = message["filenames"]
                    .as_array()
                    .into_iter()
                    .flatten()
                    .filter_map(|f| f.as_str())
                    .find(|f| f.ends_with(".so"))
                    .map(PathBuf::from);
            }
            Some("build-script-executed") if ours => {
                xml = message["out_dir"]
                    .as_str()
                    .map(|d| Path::new(d).join("modelDescription.xml"));
            }
            _ => {}
        }
    }
    let xml: PathBuf = xml.expect("cargo reported the FMU crate's build script");
    Built {
        library: library.expect("cargo reported the FMU's cdylib"),
        xml3: xml.with_file_name("modelDescription-fmi3.xml"),
        xml,
    }
}

/// Write the archive to a temporary name, then rename: a reader never sees half an FMU.
/// `platform`: the binaries folder, `linux64` (FMI 2.0) or `x86_64-linux` (FMI 3.0).
fn package(
    fmu: &Path,
    xml: &str,
    identifier: &str,
    library: &Path,
    platform: &str,
) -> std::io::Result<()> {
    let partial = fmu.with_extension("fmu.partial");
    let mut zip = zip::ZipWriter::new(File::create(&partial)?);
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    zip.start_file("modelDescription.xml", options)?;
    zip.write_all(xml.as_bytes())?;
    zip.add_directory("binaries/", options)?;
    zip.add_directory(format!("binaries/{platform}/"), options)?;
    zip.start_file(
        format!("binaries/{platform}/{identifier}.so"),
        options.unix_permissions(0o755),
    )?;
    zip.write_all(&fs::read(library)?)?;
    zip.finish()?;
    fs::rename(partial, fmu)
}

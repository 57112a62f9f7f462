//! Packages the FMU: `target/fmu/Rocket3DOF.fmu` with modelDescription.xml (generated from
//! the FMU crate's variable table) and `binaries/linux64/Rocket3DOF.so`.
//!
//! A build script cannot see its own package's cdylib, but a build-dependency's cdylib is
//! compiled before the script runs: the FMU crate is listed under [build-dependencies], and
//! its `librocket3dof.so` sits in `target/<profile>/deps/`, three levels above OUT_DIR.

use std::fs::{self, File};
use std::io::Write;
use std::path::{Path, PathBuf};

use rocket3dof::model_description::{self, MODEL_IDENTIFIER};
use zip::write::SimpleFileOptions;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let out_dir = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    // OUT_DIR = target/<profile>/build/apogee-<hash>/out
    let profile_dir = out_dir.ancestors().nth(3).expect("target/<profile>");
    let library = profile_dir.join("deps").join("librocket3dof.so");
    if !library.exists() {
        panic!(
            "the FMU library {} was not built; it is a build-dependency, so cargo builds it first",
            library.display()
        );
    }
    let target_dir = profile_dir.parent().expect("target/");
    let fmu_dir = target_dir.join("fmu");
    fs::create_dir_all(&fmu_dir).expect("create target/fmu");
    let fmu = fmu_dir.join(format!("{MODEL_IDENTIFIER}.fmu"));
    package(&fmu, &model_description::xml(), &library).expect("write the .fmu");
    println!("cargo:rustc-env=ROCKET3DOF_FMU={}", fmu.display());
}

/// Write the archive to a temporary name, then rename: a reader never sees half an FMU.
fn package(fmu: &Path, xml: &str, library: &Path) -> std::io::Result<()> {
    let partial = fmu.with_extension("fmu.partial");
    let mut zip = zip::ZipWriter::new(File::create(&partial)?);
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    zip.start_file("modelDescription.xml", options)?;
    zip.write_all(xml.as_bytes())?;
    zip.add_directory("binaries/", options)?;
    zip.add_directory("binaries/linux64/", options)?;
    zip.start_file(
        format!("binaries/linux64/{MODEL_IDENTIFIER}.so"),
        options.unix_permissions(0o755),
    )?;
    zip.write_all(&fs::read(library)?)?;
    zip.finish()?;
    fs::rename(partial, fmu)
}

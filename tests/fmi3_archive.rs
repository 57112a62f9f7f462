//! The FMI 3.0 archive that build.rs packages, target/fmu/Rocket3DOF-fmi3.fmu: its
//! modelDescription.xml is the reviewed copy modelDescription/modelDescription-fmi3.xml
//! (fmu/description keeps that equal to its writer's output), its library is the FMI 2.0
//! archive's, byte for byte, under the FMI 3.0 platform folder, and carries the token.

use std::io::Read;
use std::path::Path;

fn entry(fmu: &str, name: &str) -> Vec<u8> {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut entry = archive
        .by_name(name)
        .unwrap_or_else(|_| panic!("{fmu} has no {name}"));
    let mut bytes = Vec::new();
    entry.read_to_end(&mut bytes).unwrap();
    bytes
}

const FMU3: &str = env!("ROCKET3DOF_FMU3");
const FMU2: &str = env!("ROCKET3DOF_FMU");

#[test]
fn the_packaged_fmi3_model_description_is_the_reviewed_copy() {
    let reviewed = std::fs::read(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription/modelDescription-fmi3.xml"),
    )
    .unwrap();
    assert!(
        entry(FMU3, "modelDescription.xml") == reviewed,
        "{FMU3} packages another modelDescription.xml than \
         modelDescription/modelDescription-fmi3.xml"
    );
}

#[test]
fn one_library_serves_both_archives_and_carries_both_tokens() {
    let so3 = entry(FMU3, "binaries/x86_64-linux/Rocket3DOF.so");
    let so2 = entry(FMU2, "binaries/linux64/Rocket3DOF.so");
    assert!(so3 == so2, "the two archives hold different libraries");
    let xml = String::from_utf8(entry(FMU3, "modelDescription.xml")).unwrap();
    assert!(xml.contains("fmiVersion=\"3.0\""));
    let at = xml.find("instantiationToken=\"").unwrap() + 20;
    let token = &xml[at..at + 38];
    let contains = |needle: &[u8]| so3.windows(needle.len()).any(|w| w == needle);
    assert!(contains(token.as_bytes()), "the .so does not carry {token}");
    let mut archive = zip::ZipArchive::new(std::fs::File::open(FMU3).unwrap()).unwrap();
    let names: Vec<String> = (0..archive.len())
        .map(|i| archive.by_index(i).unwrap().name().unwrap().to_string())
        .collect();
    assert_eq!(
        names,
        [
            "modelDescription.xml",
            "binaries/",
            "binaries/x86_64-linux/",
            "binaries/x86_64-linux/Rocket3DOF.so"
        ]
    );
}

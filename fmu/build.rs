//! Writes modelDescription.xml and its GUID, and the FMI 3.0 modelDescription-fmi3.xml and
//! its instantiation token, into OUT_DIR: the library embeds the GUID (`rocket3dof::GUID`)
//! and the token (`rocket3dof::INSTANTIATION_TOKEN`), the root build.rs packages each XML
//! beside the library in its archive. Both come
//! from `rocket3dof_description::xml`, so the library itself links no XML writer.

use std::path::PathBuf;

fn main() {
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let xml = rocket3dof_description::xml();
    let guid = rocket3dof_description::guid();
    std::fs::write(out.join("modelDescription.xml"), xml).expect("write modelDescription.xml");
    std::fs::write(out.join("guid.txt"), guid).expect("write guid.txt");
    std::fs::write(
        out.join("modelDescription-fmi3.xml"),
        rocket3dof_description::xml3(),
    )
    .expect("write modelDescription-fmi3.xml");
    std::fs::write(
        out.join("token3.txt"),
        rocket3dof_description::instantiation_token(),
    )
    .expect("write token3.txt");
    println!("cargo:rerun-if-changed=build.rs");
}

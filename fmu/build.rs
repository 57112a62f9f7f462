//! Writes modelDescription.xml and its GUID into OUT_DIR: the library embeds the GUID
//! (`rocket3dof::GUID`), the root build.rs packages the XML beside the library. Both come
//! from `rocket3dof_description::xml`, so the library itself links no XML writer.

use std::path::PathBuf;

fn main() {
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let xml = rocket3dof_description::xml();
    let guid = rocket3dof_description::guid();
    std::fs::write(out.join("modelDescription.xml"), xml).expect("write modelDescription.xml");
    std::fs::write(out.join("guid.txt"), guid).expect("write guid.txt");
    println!("cargo:rerun-if-changed=build.rs");
}

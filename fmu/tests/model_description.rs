//! The reviewed copy in modelDescription/ must equal what build.rs packages. After a
//! deliberate interface change: `UPDATE_MODEL_DESCRIPTION=1 cargo test -p rocket3dof`.

use std::path::PathBuf;

#[test]
fn reviewed_copy_equals_the_generated_xml() {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/modelDescription.xml");
    let generated = rocket3dof::model_description::xml();
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::write(&path, &generated).expect("write the reviewed copy");
    }
    let reviewed = std::fs::read_to_string(&path).expect("modelDescription/modelDescription.xml");
    assert!(
        reviewed == generated,
        "modelDescription/modelDescription.xml differs from the generated XML: review the \
         change, then run UPDATE_MODEL_DESCRIPTION=1 cargo test -p rocket3dof"
    );
}

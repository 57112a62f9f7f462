//! Which FMU the CLI flies (issue 17 item 6): without `--fmu`, the one built into the binary
//! (src/fmu.rs, `EMBEDDED`: the bytes build.rs packaged, so an installed binary needs no
//! build tree; tests/install.sh installs one); with `--fmu PATH`, on every subcommand, the
//! given .fmu: here also a repackaged copy that declares the switches as FMI 2.0
//! Enumerations, as the builds before issue 17 did.

mod common;

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use apogee::fmu::{default_path, Fmu, EMBEDDED};
use apogee::variables::Kind;
use common::{apogee, json, num, ok, packaged_xml, scratch};

#[test]
fn the_embedded_fmu_is_the_one_build_rs_packaged() {
    let packaged = std::fs::read(default_path()).unwrap();
    assert!(
        EMBEDDED == packaged.as_slice(),
        "EMBEDDED is target/fmu's .fmu"
    );
    let embedded = Fmu::embedded().unwrap();
    let loaded = Fmu::load(&default_path()).unwrap();
    assert_eq!(embedded.sizes(), loaded.sizes());
    let dir = scratch("embedded");
    let (a, b) = (dir.join("a.json"), dir.join("b.json"));
    let fmu = default_path();
    ok(&["simulate", "--json", a.to_str().unwrap()]);
    ok(&[
        "simulate",
        "--fmu",
        fmu.to_str().unwrap(),
        "--json",
        b.to_str().unwrap(),
    ]);
    let (a, b) = (num(&json(&a), "apogee_m"), num(&json(&b), "apogee_m"));
    assert_eq!(a.to_bits(), b.to_bits(), "{a} {b}");
}

#[test]
fn every_subcommand_loads_the_fmu_that_fmu_names() {
    let dir = scratch("fmu-missing");
    let missing = dir.join("missing.fmu");
    let missing = missing.to_str().unwrap();
    let curve = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/regressive_motor.csv");
    let out = dir.to_str().unwrap();
    for args in [
        vec!["simulate"],
        vec!["optimize", "--no-out", "--quiet"],
        vec!["dispersion", "--samples", "2", "--quiet", "--out", out],
        vec!["fit", curve],
    ] {
        let r = apogee(&[args.as_slice(), &["--fmu", missing]].concat());
        assert_eq!(r.status, 1, "{args:?}: {}", r.stdout);
        assert!(
            r.stderr
                .contains(&format!("error: cannot load the FMU: {missing}: ")),
            "{args:?}: {}",
            r.stderr
        );
    }
}

/// The packaged FMU's modelDescription.xml with the switches declared as FMI 2.0
/// Enumerations of TypeDefinitions built from the annotations (the form of the builds before
/// issue 17), the annotations gone, and the switches' names. The GUID attribute stays: the
/// library checks that one.
fn with_enumeration_types(xml: &str) -> (String, Vec<String>) {
    let open = xml.find("  <VendorAnnotations>").expect("the annotations");
    let close = "</VendorAnnotations>\n";
    let end = xml.find(close).unwrap() + close.len();
    let mut out = format!("{}{}", &xml[..open], &xml[end..]);
    let mut types = String::from("  <TypeDefinitions>\n");
    let mut switches = Vec::new();
    // One type for all the elements of an array of switches (chute_trigger[k]).
    let mut declared: Vec<(String, String)> = Vec::new();
    for part in xml[open..end].split("<Enumeration variable=\"").skip(1) {
        let variable = &part[..part.find('"').unwrap()];
        let at = part.find(" name=\"").unwrap() + " name=\"".len();
        let type_name = &part[at..at + part[at..].find('"').unwrap()];
        let items = &part[part.find('>').unwrap() + 1..part.find("</Enumeration>").unwrap()];
        match declared.iter().find(|(name, _)| name == type_name) {
            Some((_, same)) => assert_eq!(same, items, "{type_name}: items differ"),
            None => {
                declared.push((type_name.to_string(), items.to_string()));
                types.push_str(&format!(
                    "    <SimpleType name=\"{type_name}\">\n      <Enumeration>{items}</Enumeration>\n    </SimpleType>\n"
                ));
            }
        }
        let at = out
            .find(&format!("<ScalarVariable name=\"{variable}\""))
            .unwrap();
        let element = at + out[at..].find("<Integer ").unwrap();
        let element_end = element + out[element..].find("/>").unwrap() + 2;
        out.replace_range(
            element..element_end,
            &format!("<Enumeration declaredType=\"{type_name}\" start=\"1\"/>"),
        );
        switches.push(variable.to_string());
    }
    types.push_str("  </TypeDefinitions>\n");
    let at = out.find("  <LogCategories>").unwrap();
    out.insert_str(at, &types);
    (out, switches)
}

/// A copy of the packaged .fmu at `path` with `xml` as its modelDescription.xml.
fn repackage(path: &Path, xml: &str) {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(default_path()).unwrap()).unwrap();
    let mut copy = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for k in 0..archive.len() {
        let mut file = archive.by_index(k).unwrap();
        let name = file.name().unwrap().to_string();
        let options = zip::write::SimpleFileOptions::default()
            .unix_permissions(file.unix_mode().unwrap_or(0o644));
        if file.is_dir() {
            copy.add_directory(name, options).unwrap();
            continue;
        }
        let mut bytes = Vec::new();
        file.read_to_end(&mut bytes).unwrap();
        if name == "modelDescription.xml" {
            bytes = xml.as_bytes().to_vec();
        }
        copy.start_file(name, options).unwrap();
        copy.write_all(&bytes).unwrap();
    }
    copy.finish().unwrap();
}

#[test]
fn fmu_flies_a_build_that_declares_the_switches_as_enumerations() {
    let dir = scratch("fmu-enumerations");
    let old = dir.join("Rocket3DOF-enumerations.fmu");
    let (xml, switches) = with_enumeration_types(&packaged_xml());
    assert!(xml.contains("<Enumeration declaredType=\"AfterImpact\" start=\"1\"/>"));
    repackage(&old, &xml);
    // The host reads the items from the TypeDefinitions there, the same as from the
    // annotations of today's FMU. The switches: the three scalar ones and chute_trigger[k]
    // for each recovery device.
    let (old_fmu, today) = (Fmu::load(&old).unwrap(), Fmu::embedded().unwrap());
    let devices = today.variables().array_len("chute_trigger");
    assert!(devices >= 1);
    let mut want: Vec<String> = ["thrust_model", "drag_model", "after_impact"]
        .map(String::from)
        .to_vec();
    want.extend((1..=devices).map(|k| format!("chute_trigger[{k}]")));
    assert_eq!(switches, want);
    for name in &switches {
        let name = name.as_str();
        let kind = &old_fmu.variables().get(name).unwrap().kind;
        assert!(matches!(kind, Kind::Enumeration { .. }), "{name}: {kind:?}");
        assert_eq!(kind, &today.variables().get(name).unwrap().kind, "{name}");
    }
    let sets = [
        "--set",
        "thrust_model=table",
        "--set",
        "after_impact=rest",
        "--set",
        "drag_model=mach_table",
    ];
    let fly = |fmu: Option<&PathBuf>, out: &str| {
        let out = dir.join(out);
        let mut args: Vec<&str> = vec!["simulate", "--json", out.to_str().unwrap()];
        args.extend(sets);
        let path;
        if let Some(fmu) = fmu {
            path = fmu.to_str().unwrap().to_string();
            args.extend(["--fmu", path.as_str()]);
        }
        ok(&args);
        num(&json(&out), "apogee_m")
    };
    let (a, b) = (fly(Some(&old), "old.json"), fly(None, "today.json"));
    assert_eq!(a.to_bits(), b.to_bits(), "{a} {b}");
    // A wrong item is refused by name from either declaration.
    let old = old.to_str().unwrap();
    for fmu in [Some(old), None] {
        let mut args = vec!["simulate", "--set", "after_impact=resting"];
        if let Some(f) = fmu {
            args.extend(["--fmu", f]);
        }
        let r = apogee(&args);
        assert_eq!(r.status, 1);
        assert!(
            r.stderr
                .contains("\"resting\" is not an item of AfterImpact (end, rest)"),
            "{fmu:?}: {}",
            r.stderr
        );
    }
}

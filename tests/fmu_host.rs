//! The packaged .fmu loaded with the `fmi` crate, as any Rust host would: lifecycle,
//! parameters, FMU state, parallel instances, communication-step independence.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::Fmi2Error;
use fmi::traits::{FmiImport, FmiStatus};

use apogee::flight::Flyer;
use apogee::fmu::{default_path, Fmu};

fn import() -> Fmi2Import {
    fmi::import::from_path(default_path()).expect("the FMU build.rs packaged")
}

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variable_by_name(name)
        .unwrap()
        .value_reference
}

fn initialized(import: &Fmi2Import) -> InstanceCS {
    let mut inst = import.instantiate_cs("test", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    inst
}

fn real(inst: &mut InstanceCS, import: &Fmi2Import, name: &str) -> f64 {
    let mut v = [0.0];
    inst.get_real(&[vr(import, name)], &mut v).unwrap();
    v[0]
}

/// Step with `dt` until the FMU ends the flight; returns (h_max, t_apogee, end time).
fn fly_with_step(import: &Fmi2Import, dt: f64) -> (f64, f64, f64) {
    let mut inst = initialized(import);
    let mut t = 0.0;
    loop {
        match inst.do_step(t, dt, true) {
            Ok(_) => t += dt,
            Err(Fmi2Error::Discard) => break,
            Err(e) => panic!("doStep at {t}: {e}"),
        }
    }
    assert!(inst.terminated().unwrap());
    let end = inst.last_successful_time().unwrap();
    (
        real(&mut inst, import, "h_max"),
        real(&mut inst, import, "t_apogee"),
        end,
    )
}

#[test]
fn whole_lifecycle_to_ground_impact() {
    let import = import();
    let (h_max, t_apogee, t_end) = fly_with_step(&import, 0.5);
    assert!((h_max - 12_694.37).abs() < 0.05, "{h_max}");
    assert!((t_apogee - 50.33).abs() < 0.01);
    assert!(t_end > 100.0 && t_end < 110.0, "impact at {t_end}");
    let mut inst = initialized(&import);
    Common::terminate(&mut inst).unwrap();
    Common::reset(&mut inst).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    inst.do_step(0.0, 10.0, true).unwrap();
    assert!(real(&mut inst, &import, "h") > 1000.0);
}

#[test]
fn apogee_does_not_depend_on_the_communication_step() {
    let import = import();
    let (one, t_one, _) = fly_with_step(&import, 1e4);
    for dt in [0.001, 0.013, 1.0, 7.3] {
        let (h, t, _) = fly_with_step(&import, dt);
        assert!((h - one).abs() < 1e-4, "dt {dt}: {h} vs {one}");
        assert!((t - t_one).abs() < 1e-6, "dt {dt}: {t} vs {t_one}");
    }
}

#[test]
fn parameters_change_the_flight() {
    let import = import();
    let mut inst = import.instantiate_cs("heavy", false, false).unwrap();
    inst.set_real(&[vr(&import, "m0")], &[44.68]).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let _ = inst.do_step(0.0, 1e4, true);
    let heavy = real(&mut inst, &import, "h_max");
    assert!(heavy < 12_000.0, "10 kg more must fly lower: {heavy}");
    // A fixed parameter cannot change after initialization; a tunable one can.
    let mut inst = initialized(&import);
    assert!(inst.set_real(&[vr(&import, "m0")], &[30.0]).is_err());
    assert!(inst.set_real(&[vr(&import, "CD")], &[0.3]).is_ok());
}

/// The switches are FMI 2.0 Integers in the XML (libcosim ignores Enumerations), and the host
/// still knows their items by name from the description's annotations: exactly the model's
/// own items (rocket3dof-model's enumerations are the reference). `after_impact = rest`, set
/// by name, keeps doStep going past the impact; `end` ends the flight there.
#[test]
fn the_switches_are_integers_whose_items_the_host_knows_by_name() {
    use apogee::variables::{Kind, Typed, Value};
    use fmi::fmi2::schema::ScalarVariableElement;
    use rocket3dof_model::vars::Enumerated;
    use rocket3dof_model::{AfterImpact, DragModel, ThrustModel};

    let import = import();
    let fmu = Fmu::load(&default_path()).unwrap();
    for (name, e) in [
        ("thrust_model", ThrustModel::TYPE),
        ("drag_model", DragModel::TYPE),
        ("after_impact", AfterImpact::TYPE),
    ] {
        let v = import.model_description().model_variable_by_name(name);
        assert!(
            matches!(v.unwrap().elem, ScalarVariableElement::Integer(_)),
            "{name} is an Integer in the XML"
        );
        let items = e.items.iter().map(|i| (i.name.to_string(), i.value));
        let expected = Kind::Enumeration {
            type_name: e.name.to_string(),
            items: items.collect(),
        };
        assert_eq!(fmu.variables().get(name).unwrap().kind, expected, "{name}");
    }
    for (item, ends_at_impact) in [("end", true), ("rest", false)] {
        let (switch, value) = fmu
            .variables()
            .resolve("after_impact", &Value::item(item))
            .unwrap();
        let Typed::Integer(value) = value else {
            panic!("an item travels as an Integer")
        };
        let mut inst = import.instantiate_cs(item, false, false).unwrap();
        inst.set_integer(&[switch], &[value]).unwrap();
        inst.setup_experiment(None, 0.0, None).unwrap();
        Common::enter_initialization_mode(&mut inst).unwrap();
        Common::exit_initialization_mode(&mut inst).unwrap();
        // The default rocket lands after about 110 s.
        let step = inst.do_step(0.0, 200.0, true);
        let mut landed = [0];
        inst.get_boolean(&[vr(&import, "landed")], &mut landed)
            .unwrap();
        if ends_at_impact {
            assert!(matches!(step, Err(Fmi2Error::Discard)), "{item}: {step:?}");
        } else {
            assert!(step.is_ok(), "{item}: {step:?}");
            assert!(
                inst.do_step(200.0, 10.0, true).is_ok(),
                "{item}: still resting"
            );
            assert_eq!(real(&mut inst, &import, "h"), 0.0);
        }
        assert_eq!(landed[0], 1, "{item}: landed");
    }
}

#[test]
fn a_restored_state_continues_bit_identically() {
    let import = import();
    let mut inst = initialized(&import);
    inst.do_step(0.0, 3.0, true).unwrap();
    let saved = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    inst.do_step(3.0, 20.0, true).unwrap();
    let first = real(&mut inst, &import, "h");
    inst.set_fmu_state(&saved).ok().unwrap();
    inst.do_step(3.0, 20.0, true).unwrap();
    assert_eq!(real(&mut inst, &import, "h").to_bits(), first.to_bits());
    // The same through serialization, in a fresh instance.
    let mut other = initialized(&import);
    let state = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&state).ok().unwrap();
    other.do_step(3.0, 20.0, true).unwrap();
    assert_eq!(real(&mut other, &import, "h").to_bits(), first.to_bits());
}

#[test]
fn two_instances_fly_in_parallel_threads() {
    let fmu = Fmu::load(&default_path()).unwrap();
    let a0 = fmu.vr("a0").unwrap();
    let alone: Vec<f64> = [3000.0, 3392.0]
        .iter()
        .map(|&f| {
            Flyer::new(&fmu, &[("t_burn", 6.16)])
                .unwrap()
                .fly(&[a0], &[f])
                .unwrap()
                .apogee_m
        })
        .collect();
    let parallel: Vec<f64> = std::thread::scope(|s| {
        let handles: Vec<_> = [3000.0, 3392.0]
            .iter()
            .map(|&f| {
                let fmu = &fmu;
                s.spawn(move || {
                    let mut flyer = Flyer::new(fmu, &[("t_burn", 6.16)]).unwrap();
                    (0..50)
                        .map(|_| flyer.fly(&[a0], &[f]).unwrap().apogee_m)
                        .last()
                        .unwrap()
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(alone, parallel);
    assert!(
        alone[0] < alone[1],
        "less thrust, same window: less fuel, lower apogee"
    );
}

/// One file of the packaged .fmu.
fn packaged(name: &str) -> Vec<u8> {
    let fmu = std::fs::File::open(default_path()).unwrap();
    let mut archive = zip::ZipArchive::new(fmu).unwrap();
    let mut entry = archive.by_name(name).unwrap();
    let mut bytes = Vec::new();
    std::io::Read::read_to_end(&mut entry, &mut bytes).unwrap();
    bytes
}

#[test]
fn the_packaged_library_needs_only_libc_libm_and_libgcc_s() {
    // Unpack the .so from the .fmu and read its dynamic section (NEEDED entries).
    let dir = std::env::temp_dir().join(format!("rocket3dof-needed-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let so = dir.join("Rocket3DOF.so");
    std::fs::write(&so, packaged("binaries/linux64/Rocket3DOF.so")).unwrap();
    let out = std::process::Command::new("readelf")
        .args(["-d", so.to_str().unwrap()])
        .output()
        .expect("readelf (binutils)");
    let text = String::from_utf8_lossy(&out.stdout);
    let needed: Vec<&str> = text
        .lines()
        .filter(|l| l.contains("(NEEDED)"))
        .filter_map(|l| l.split('[').nth(1)?.split(']').next())
        .collect();
    std::fs::remove_dir_all(&dir).ok();
    assert!(
        !needed.is_empty(),
        "readelf found no NEEDED entries: {text}"
    );
    for lib in &needed {
        assert!(
            [
                "libc.so.6",
                "libm.so.6",
                "libgcc_s.so.1",
                "ld-linux-x86-64.so.2"
            ]
            .contains(lib),
            "unexpected dependency {lib} (all: {needed:?})"
        );
    }
}

/// The .so embeds the GUID as a constant and carries no XML writer: quick-xml, the crate
/// that writes modelDescription.xml at build time, leaves no trace in it.
#[test]
fn the_packaged_library_embeds_the_guid_and_no_xml_writer() {
    let so = packaged("binaries/linux64/Rocket3DOF.so");
    let contains = |needle: &[u8]| so.windows(needle.len()).any(|w| w == needle);
    for writer in ["quick_xml", "quick-xml", "create_element", "BytesDecl"] {
        assert!(!contains(writer.as_bytes()), "the .so contains {writer:?}");
    }
    let xml = String::from_utf8(packaged("modelDescription.xml")).unwrap();
    let at = xml.find("guid=\"").unwrap() + 6;
    let guid = &xml[at..at + 38];
    assert!(contains(guid.as_bytes()), "the .so does not carry {guid}");
}

/// What is packaged is the reviewed copy in modelDescription/ (fmu/description keeps that
/// equal to what its writer generates).
#[test]
fn the_packaged_model_description_is_the_reviewed_copy() {
    let reviewed = std::fs::read(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("modelDescription/modelDescription.xml"),
    )
    .unwrap();
    assert!(
        packaged("modelDescription.xml") == reviewed,
        "target/fmu/Rocket3DOF.fmu packages another modelDescription.xml than \
         modelDescription/modelDescription.xml"
    );
}

//! modelDescription.xml, written with quick-xml from the model's table of variables, and the
//! GUID: a hash of that same XML (with an empty guid attribute), so any change to the
//! interface changes the GUID and a stale .fmu cannot be paired with a newer library. Both
//! are pure functions of the source: two builds give the same bytes.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use rocket3dof_model::vars::{
    self, Enumeration, Kind, Rule, Scalar, Type, Value, DISPLAY_UNITS, UNITS, VARIABLES,
};
use rocket3dof_model::Params;

use rocket3dof_model::hybrid::{INDICATORS, STATE_NAMES};

use crate::{
    CAPABILITIES, DEFAULT_STEP_SIZE, DEFAULT_STOP_TIME, LOG_CATEGORIES,
    MODEL_EXCHANGE_CAPABILITIES, MODEL_IDENTIFIER,
};

/// The GUID of this interface: `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
pub fn guid() -> String {
    let xml = write("").expect("writing XML to memory");
    braced_hash(&xml)
}

/// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`: the FNV-1a hash of `xml` (the GUID, and the FMI
/// 3.0 instantiation token).
pub(crate) fn braced_hash(xml: &str) -> String {
    let hex = format!("{:032x}", fnv1a_128(xml.as_bytes()));
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..]
    )
}

/// The complete modelDescription.xml.
pub fn xml() -> String {
    write(&guid()).expect("writing XML to memory")
}

/// FNV-1a, 128 bit: a stable hash with no dependency.
fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    bytes
        .iter()
        .fold(OFFSET, |h, &b| (h ^ b as u128).wrapping_mul(PRIME))
}

pub(crate) fn number(x: f64) -> String {
    // Rust's shortest round-trip representation; exponent form for very small or large.
    if x != 0.0 && (x.abs() < 1e-4 || x.abs() >= 1e9) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// FMI causality, variability and initial of a row's kind and type.
pub(crate) fn attributes(
    kind: Kind,
    ty: Type,
) -> (&'static str, &'static str, Option<&'static str>) {
    match kind {
        Kind::FixedParameter => ("parameter", "fixed", Some("exact")),
        Kind::TunableParameter => ("parameter", "tunable", Some("exact")),
        // Inputs take no `initial`.
        Kind::Input => ("input", "continuous", None),
        Kind::Output if ty == Type::Real => ("output", "continuous", Some("calculated")),
        Kind::Output => ("output", "discrete", Some("calculated")),
        Kind::Local => ("local", "continuous", Some("calculated")),
    }
}

/// The enumeration types of the table, each once, in order of first use.
pub(crate) fn enumerations() -> Vec<&'static Enumeration> {
    let mut out: Vec<&'static Enumeration> = Vec::new();
    for v in VARIABLES {
        if let Type::Enumeration(e) = v.ty {
            if !out.iter().any(|o| o.name == e.name) {
                out.push(e);
            }
        }
    }
    out
}

// The model's enumerations (`thrust_model`, `drag_model`, `after_impact`) are written as
// FMI 2.0 Integer variables, not as Enumerations: libcosim 0.11 (Open Simulation Platform)
// ignores FMI 2.0 Enumeration variables altogether, so they could not be set there, while
// every FMI 2.0 host sets an Integer. What an Enumeration would have said is kept twice:
//
// - for people and for hosts that only show the XML, in the variable itself: min and max
//   of its items' values and the items in its description ("what happens at ground impact:
//   1 = end, 2 = rest");
// - for hosts that set items by name (the `apogee` CLI, the Python harness), in
//   `<VendorAnnotations><Tool name="rocket3dof"><Enumerations>`: one `<Enumeration
//   variable=".." name="..">` per variable with its `<Item name value description>`s, the
//   shape of an FMI 2.0 Enumeration type. The standard's place for a tool's own data,
//   ignored by every other host, and structured: a host reads items from it instead of
//   parsing a description written for people. The XSD admits any one element in a Tool
//   (hence the one `Enumerations` around them; fmpy's validator refuses a second element).
//
// The FMU itself still refuses a value that is no item with a message naming the items
// (`vars::check`), and the model's table keeps `Type::Enumeration`: the FMI 3.0 description
// declares real Enumerations.

/// The tool name under which the description's VendorAnnotations hold the enumerations.
pub const ANNOTATIONS_TOOL: &str = "rocket3dof";

/// The scalars of the table whose type is an enumeration, with it.
fn enumerated_scalars() -> impl Iterator<Item = (Scalar, &'static Enumeration)> {
    vars::scalars().filter_map(|s| match s.var.ty {
        Type::Enumeration(e) => Some((s, e)),
        _ => None,
    })
}

/// "1 = end, 2 = rest": an enumeration's items for a variable's description.
fn item_list(e: &Enumeration) -> String {
    let items: Vec<String> = e
        .items
        .iter()
        .map(|i| format!("{} = {}", i.value, i.name))
        .collect();
    items.join(", ")
}

fn write(guid: &str) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let version = env!("CARGO_PKG_VERSION");
    let tool = format!("rocket3dof {version} (Rust, quick-xml)");
    let indicators = INDICATORS.to_string();
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", MODEL_IDENTIFIER),
            ("guid", guid),
            (
                "description",
                "3-DOF point-mass sounding rocket over a flat, non-rotating Earth with an ISA \
                 1976 atmosphere; thrust from a Fourier series, a table or an input \
                 (Abdulkerim 2022)",
            ),
            ("version", version),
            ("generationTool", tool.as_str()),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", indicators.as_str()),
        ])
        .write_inner_content(|w| {
            let me = MODEL_EXCHANGE_CAPABILITIES
                .iter()
                .map(|(name, flag)| (*name, if *flag { "true" } else { "false" }));
            w.create_element("ModelExchange")
                .with_attribute(("modelIdentifier", MODEL_IDENTIFIER))
                .with_attributes(me)
                .write_empty()?;
            let mut co = vec![("modelIdentifier", MODEL_IDENTIFIER)];
            for (name, flag) in CAPABILITIES {
                co.push((name, if *flag { "true" } else { "false" }));
            }
            // maxOutputDerivativeOrder goes after canInterpolateInputs, as before.
            let at = co
                .iter()
                .position(|(n, _)| *n == "canInterpolateInputs")
                .map_or(co.len(), |i| i + 1);
            co.insert(at, ("maxOutputDerivativeOrder", "0"));
            w.create_element("CoSimulation")
                .with_attributes(co)
                .write_empty()?;
            write_units(w)?;
            write_log_categories_and_experiment(w)?;
            write_annotations(w)?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| {
                    for s in vars::scalars() {
                        write_variable(w, s)?;
                    }
                    Ok(())
                })?;
            write_structure(w)?;
            Ok(())
        })?;
    let mut xml = String::from_utf8(w.into_inner()).expect("UTF-8");
    xml.push('\n');
    Ok(xml)
}

/// `<LogCategories>` and `<DefaultExperiment>`, the same elements in both FMI versions.
pub(crate) fn write_log_categories_and_experiment(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let stop = number(DEFAULT_STOP_TIME);
    let step = number(DEFAULT_STEP_SIZE);
    let tolerance = number(Params::default().rel_tol);
    w.create_element("LogCategories").write_inner_content(|w| {
        for (name, description) in LOG_CATEGORIES {
            w.create_element("Category")
                .with_attributes([("name", *name), ("description", *description)])
                .write_empty()?;
        }
        Ok(())
    })?;
    w.create_element("DefaultExperiment")
        .with_attributes([
            ("startTime", "0"),
            ("stopTime", stop.as_str()),
            ("tolerance", tolerance.as_str()),
            ("stepSize", step.as_str()),
        ])
        .write_empty()?;
    Ok(())
}

pub(crate) fn write_units(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for (name, exponents) in UNITS {
                let base: Vec<(&str, String)> = ["kg", "m", "s", "rad"]
                    .iter()
                    .zip(exponents)
                    .filter(|(_, e)| **e != 0)
                    .map(|(b, e)| (*b, e.to_string()))
                    .collect();
                w.create_element("Unit")
                    .with_attribute(("name", *name))
                    .write_inner_content(|w| {
                        w.create_element("BaseUnit")
                            .with_attributes(base.iter().map(|(b, e)| (*b, e.as_str())))
                            .write_empty()?;
                        for (unit, display, factor) in DISPLAY_UNITS {
                            if unit == name {
                                let factor = format!("{factor}");
                                w.create_element("DisplayUnit")
                                    .with_attributes([
                                        ("name", *display),
                                        ("factor", factor.as_str()),
                                    ])
                                    .write_empty()?;
                            }
                        }
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

/// The enumerations of the Integer switches, for hosts that set them by item name (see
/// the comment at [`ANNOTATIONS_TOOL`]).
fn write_annotations(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("VendorAnnotations")
        .write_inner_content(|w| {
            w.create_element("Tool")
                .with_attribute(("name", ANNOTATIONS_TOOL))
                .write_inner_content(|w| {
                    w.create_element("Enumerations")
                        .write_inner_content(write_annotated_enumerations)?;
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

/// One `Enumeration` per variable, by type in order of first use (each type is one
/// variable's today).
fn write_annotated_enumerations(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let by_type = enumerations()
        .into_iter()
        .flat_map(|e| enumerated_scalars().filter(move |(_, of)| of.name == e.name));
    for (s, e) in by_type {
        let variable = s.name();
        w.create_element("Enumeration")
            .with_attributes([("variable", variable.as_str()), ("name", e.name)])
            .write_inner_content(|w| {
                for item in e.items {
                    let value = item.value.to_string();
                    w.create_element("Item")
                        .with_attributes([
                            ("name", item.name),
                            ("value", value.as_str()),
                            ("description", item.description),
                        ])
                        .write_empty()?;
                }
                Ok(())
            })?;
    }
    Ok(())
}

fn write_variable(w: &mut Writer<Vec<u8>>, s: Scalar) -> io::Result<()> {
    let v = s.var;
    let name = s.name();
    let description = match v.ty {
        Type::Enumeration(e) => format!("{}: {}", s.description(), item_list(e)),
        _ => s.description(),
    };
    let vr = s.vr().to_string();
    let (causality, variability, initial) = attributes(v.kind, v.ty);
    let mut attrs = vec![
        ("name", name.as_str()),
        ("valueReference", vr.as_str()),
        ("description", description.as_str()),
        ("causality", causality),
        ("variability", variability),
    ];
    if let Some(initial) = initial {
        attrs.push(("initial", initial));
    }
    let (element, mut inner): (&str, Vec<(&str, String)>) = match v.ty {
        Type::Real => ("Real", vec![]),
        // An FMI 2.0 Integer (see ANNOTATIONS_TOOL); min and max below.
        Type::Integer | Type::Enumeration(_) => ("Integer", vec![]),
        Type::Boolean => ("Boolean", vec![]),
    };
    if let Some(unit) = v.unit {
        inner.push(("unit", unit.to_string()));
    }
    if let Some((_, display, _)) = DISPLAY_UNITS.iter().find(|(u, _, _)| Some(*u) == v.unit) {
        inner.push(("displayUnit", display.to_string()));
    }
    if let Some(state) = state_of_derivative(s) {
        inner.push(("derivative", (state.position + 1).to_string()));
    }
    if let Some(start) = vars::start(s) {
        inner.push((
            "start",
            match start {
                Value::Real(x) => number(x),
                Value::Integer(i) => i.to_string(),
                Value::Boolean(b) => b.to_string(),
            },
        ));
    }
    match (v.rule, v.ty) {
        (Rule::Range { min, max, .. }, Type::Real) => {
            inner.push(("min", number(min)));
            inner.push(("max", number(max)));
        }
        (Rule::Range { min, max, .. }, Type::Integer) => {
            inner.push(("min", (min as i64).to_string()));
            inner.push(("max", (max as i64).to_string()));
        }
        (_, Type::Enumeration(e)) => {
            let values = e.items.iter().map(|i| i.value);
            let (min, max) = (values.clone().min(), values.max());
            inner.push(("min", min.expect("an enumeration has items").to_string()));
            inner.push(("max", max.expect("an enumeration has items").to_string()));
        }
        _ => {}
    }
    w.create_element("ScalarVariable")
        .with_attributes(attrs)
        .write_inner_content(|w| {
            w.create_element(element)
                .with_attributes(inner.iter().map(|(k, x)| (*k, x.as_str())))
                .write_empty()?;
            Ok(())
        })?;
    Ok(())
}

/// The state whose derivative `s` is: `der(h)` is the derivative of `h`.
fn state_of_derivative(s: Scalar) -> Option<Scalar> {
    let name = s.var.name.strip_prefix("der(")?.strip_suffix(')')?;
    STATE_NAMES.contains(&name).then(|| vars::by_name(name))?
}

fn write_structure(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    // ModelStructure indices are 1-based positions in ModelVariables.
    let index = |s: Scalar| (s.position + 1).to_string();
    let outputs: Vec<String> = vars::scalars()
        .filter(|s| s.var.kind == Kind::Output)
        .map(index)
        .collect();
    // In the states' order, as fmi2GetDerivatives gives them.
    let derivatives: Vec<String> = STATE_NAMES
        .iter()
        .map(|name| {
            let der = vars::by_name(&format!("der({name})")).expect("declared in the table");
            index(der)
        })
        .collect();
    // Outputs, then the derivatives (the states are outputs): all calculated.
    let mut initial = outputs.clone();
    initial.extend(derivatives.iter().cloned());
    initial.sort_by_key(|i| i.parse::<usize>().expect("a number"));
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            for (section, list) in [
                ("Outputs", &outputs),
                ("Derivatives", &derivatives),
                ("InitialUnknowns", &initial),
            ] {
                w.create_element(section).write_inner_content(|w| {
                    for index in list {
                        w.create_element("Unknown")
                            .with_attribute(("index", index.as_str()))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            }
            Ok(())
        })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_is_a_hash_of_the_xml_and_embedded_in_it() {
        assert_eq!(guid(), guid());
        assert_eq!(guid().len(), 38);
        assert!(xml().contains(&format!("guid=\"{}\"", guid())));
    }

    #[test]
    fn every_variable_is_written_once_with_its_value_reference() {
        let xml = xml();
        for s in vars::scalars() {
            let needle = format!(
                "<ScalarVariable name=\"{}\" valueReference=\"{}\"",
                s.name(),
                s.vr()
            );
            assert_eq!(xml.matches(&needle).count(), 1, "{}", s.name());
        }
        // The FMI 2.0 schema rejects an empty <Derivatives/>.
        assert!(!xml.contains("<Derivatives/>"));
        assert!(xml.contains(&format!("numberOfEventIndicators=\"{INDICATORS}\"")));
    }

    /// The model's enumerations are FMI 2.0 Integers (libcosim ignores Enumerations) whose
    /// min and max are their items' and whose description lists them; the items are in the
    /// VendorAnnotations, with the value references unchanged.
    #[test]
    fn enumerations_are_integers_with_their_items_annotated() {
        let xml = xml();
        assert!(
            !xml.contains("<TypeDefinitions"),
            "no type is left to define"
        );
        assert!(!xml.contains("declaredType"));
        let expected = [
            (
                "thrust_model",
                18,
                "ThrustModel",
                "1 = fourier, 2 = table, 3 = input",
            ),
            (
                "drag_model",
                174,
                "DragModel",
                "1 = constant, 2 = mach_table",
            ),
            ("after_impact", 274, "AfterImpact", "1 = end, 2 = rest"),
        ];
        let chute_items = "1 = apogee, 2 = altitude, 3 = burnout";
        let chutes = [
            ("chute_trigger[1]", 427, "ChuteTrigger", chute_items),
            ("chute_trigger[2]", 428, "ChuteTrigger", chute_items),
            ("chute_trigger[3]", 429, "ChuteTrigger", chute_items),
            ("chute_trigger[4]", 430, "ChuteTrigger", chute_items),
        ];
        let expected: Vec<_> = expected.into_iter().chain(chutes).collect();
        assert_eq!(enumerated_scalars().count(), expected.len());
        for (name, vr, type_name, items) in expected {
            let s = vars::by_name(name).unwrap();
            assert_eq!(s.vr(), vr, "{name}: a value reference never changes");
            let Type::Enumeration(e) = s.var.ty else {
                panic!("{name} is an enumeration of the model");
            };
            let (min, max) = (e.items[0].value, e.items[e.items.len() - 1].value);
            let variable = format!(
                "<ScalarVariable name=\"{name}\" valueReference=\"{vr}\" description=\"{}: \
                 {items}\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\">\n      \
                 <Integer start=\"1\" min=\"{min}\" max=\"{max}\"/>",
                s.description()
            );
            assert_eq!(xml.matches(&variable).count(), 1, "{name}:\n{variable}");
            let mut annotation = format!("<Enumeration variable=\"{name}\" name=\"{type_name}\">");
            for item in e.items {
                annotation.push_str(&format!(
                    "\n          <Item name=\"{}\" value=\"{}\" description=\"{}\"/>",
                    item.name, item.value, item.description
                ));
            }
            assert_eq!(xml.matches(&annotation).count(), 1, "{name}:\n{annotation}");
        }
        let tool = xml
            .find("<Tool name=\"rocket3dof\">\n      <Enumerations>")
            .expect("the annotations, in the one element a Tool may hold");
        let (experiment, variables) = (
            xml.find("<DefaultExperiment").unwrap(),
            xml.find("<ModelVariables").unwrap(),
        );
        assert!(experiment < tool && tool < variables, "the XSD's order");
    }

    /// The reviewed copy in modelDescription/ must equal the generated XML. After a
    /// deliberate interface change: `UPDATE_MODEL_DESCRIPTION=1 cargo test -p
    /// rocket3dof-description --features xml`.
    #[test]
    fn reviewed_copy_equals_the_generated_xml() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../modelDescription/modelDescription.xml");
        let generated = xml();
        if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
            std::fs::write(&path, &generated).expect("write the reviewed copy");
        }
        let reviewed =
            std::fs::read_to_string(&path).expect("modelDescription/modelDescription.xml");
        assert!(
            reviewed == generated,
            "modelDescription/modelDescription.xml differs from the generated XML: review \
             the change, then run UPDATE_MODEL_DESCRIPTION=1 cargo test -p \
             rocket3dof-description --features xml"
        );
    }
}

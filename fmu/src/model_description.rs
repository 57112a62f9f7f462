//! modelDescription.xml, written with quick-xml from the variable table, and the GUID: a
//! hash of that same XML (with an empty guid attribute), so any change to the interface
//! changes the GUID and a stale .fmu cannot be paired with a newer library.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::vars::{
    self, Causality, Rule, Type, Value, Variability, Variable, DISPLAY_UNITS, THRUST_MODELS, UNITS,
};

/// The FMI model identifier: the name of the shared library in `binaries/linux64/`.
pub const MODEL_IDENTIFIER: &str = "Rocket3DOF";

/// Log categories the FMU knows (fmi2SetDebugLogging).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "errors: refused calls and values, with the reason",
    ),
    ("logStatusWarning", "warnings"),
    (
        "logEvents",
        "flight events: lift-off, rail exit, flame-out, apogee, impact",
    ),
    ("logCalls", "every FMI call (verbose)"),
];

/// Default experiment: the default rocket lands after about 110 s.
pub const DEFAULT_STOP_TIME: f64 = 150.0;
pub const DEFAULT_STEP_SIZE: f64 = 0.05;

/// The GUID of this build's interface.
pub fn guid() -> &'static str {
    // A fixed-size array, not a String: the statics of a shared library are not dropped
    // when a host unloads it (dlclose), so a heap GUID was lost with every load (valgrind).
    static GUID: std::sync::OnceLock<[u8; 38]> = std::sync::OnceLock::new();
    let bytes = GUID.get_or_init(|| {
        let xml = write("").expect("writing XML to memory");
        let hex = format!("{:032x}", fnv1a_128(xml.as_bytes()));
        let guid = format!(
            "{{{}-{}-{}-{}-{}}}",
            &hex[..8],
            &hex[8..12],
            &hex[12..16],
            &hex[16..20],
            &hex[20..]
        );
        guid.as_bytes()
            .try_into()
            .expect("a GUID has 38 characters")
    });
    std::str::from_utf8(bytes).expect("ASCII")
}

/// The complete modelDescription.xml.
pub fn xml() -> String {
    write(guid()).expect("writing XML to memory")
}

/// FNV-1a, 128 bit: a stable hash with no dependency.
fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    bytes
        .iter()
        .fold(OFFSET, |h, &b| (h ^ b as u128).wrapping_mul(PRIME))
}

fn number(x: f64) -> String {
    // Rust's shortest round-trip representation; exponent form for very small or large.
    if x != 0.0 && (x.abs() < 1e-4 || x.abs() >= 1e9) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

fn causality(v: &Variable) -> &'static str {
    match v.causality {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

fn variability(v: &Variable) -> &'static str {
    match v.variability {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// `initial` as FMI 2.0 requires it for each causality (inputs take none).
fn initial(v: &Variable) -> Option<&'static str> {
    match v.causality {
        Causality::Parameter => Some("exact"),
        Causality::Input => None,
        Causality::Output => Some("calculated"),
    }
}

fn write(guid: &str) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let version = env!("CARGO_PKG_VERSION");
    let tool = format!("rocket3dof {version} (Rust, quick-xml)");
    let stop = number(DEFAULT_STOP_TIME);
    let step = number(DEFAULT_STEP_SIZE);
    let tolerance = number(crate::model::Params::default().rel_tol);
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
            ("numberOfEventIndicators", "0"),
        ])
        .write_inner_content(|w| {
            w.create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", MODEL_IDENTIFIER),
                    ("needsExecutionTool", "false"),
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("canInterpolateInputs", "false"),
                    ("maxOutputDerivativeOrder", "0"),
                    ("canRunAsynchronuously", "false"),
                    ("canBeInstantiatedOnlyOncePerProcess", "false"),
                    ("canNotUseMemoryManagementFunctions", "true"),
                    ("canGetAndSetFMUstate", "true"),
                    ("canSerializeFMUstate", "true"),
                    ("providesDirectionalDerivative", "false"),
                ])
                .write_empty()?;
            write_units(w)?;
            write_types(w)?;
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
            w.create_element("ModelVariables")
                .write_inner_content(|w| {
                    for v in vars::variables() {
                        write_variable(w, v)?;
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

fn write_units(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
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

fn write_types(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("TypeDefinitions")
        .write_inner_content(|w| {
            w.create_element("SimpleType")
                .with_attribute(("name", "ThrustModel"))
                .write_inner_content(|w| {
                    w.create_element("Enumeration").write_inner_content(|w| {
                        for (name, value, description) in THRUST_MODELS {
                            let value = (*value as i32).to_string();
                            w.create_element("Item")
                                .with_attributes([
                                    ("name", *name),
                                    ("value", value.as_str()),
                                    ("description", *description),
                                ])
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

fn write_variable(w: &mut Writer<Vec<u8>>, v: &Variable) -> io::Result<()> {
    let vr = v.value_reference().to_string();
    let mut attrs = vec![
        ("name", v.name.as_str()),
        ("valueReference", vr.as_str()),
        ("description", v.description.as_str()),
        ("causality", causality(v)),
        ("variability", variability(v)),
    ];
    if let Some(initial) = initial(v) {
        attrs.push(("initial", initial));
    }
    let (element, mut inner): (&str, Vec<(&str, String)>) = match v.ty {
        Type::Real => ("Real", vec![]),
        Type::Integer => ("Integer", vec![]),
        Type::Boolean => ("Boolean", vec![]),
        Type::Enumeration => (
            "Enumeration",
            vec![("declaredType", "ThrustModel".to_string())],
        ),
    };
    if let Some(unit) = v.unit {
        inner.push(("unit", unit.to_string()));
    }
    if let Some(display) = v.display_unit {
        inner.push(("displayUnit", display.to_string()));
    }
    if let Some(start) = vars::start(v) {
        inner.push((
            "start",
            match start {
                Value::Real(x) => number(x),
                Value::Integer(i) => i.to_string(),
                Value::Boolean(b) => b.to_string(),
            },
        ));
    }
    if let (Rule::Range { min, max, .. }, Type::Real | Type::Integer) = (v.rule, v.ty) {
        let fmt = |x: f64| {
            if v.ty == Type::Integer {
                (x as i64).to_string()
            } else {
                number(x)
            }
        };
        inner.push(("min", fmt(min)));
        inner.push(("max", fmt(max)));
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

fn write_structure(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    // ModelStructure indices are 1-based positions in ModelVariables.
    let outputs: Vec<String> = vars::variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            for section in ["Outputs", "InitialUnknowns"] {
                w.create_element(section).write_inner_content(|w| {
                    for index in &outputs {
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
    fn guid_is_stable_and_embedded() {
        assert_eq!(guid(), guid());
        assert!(xml().contains(&format!("guid=\"{}\"", guid())));
        assert_eq!(guid().len(), 38);
    }

    #[test]
    fn every_variable_is_written_once() {
        let xml = xml();
        for v in vars::variables() {
            let needle = format!("<ScalarVariable name=\"{}\"", v.name);
            assert_eq!(xml.matches(&needle).count(), 1, "{}", v.name);
        }
        assert!(!xml.contains("<Derivatives"));
    }
}

//! The FMI 3.0 modelDescription.xml (Model Exchange and co-simulation), written with quick-xml from the same
//! table of variables as the FMI 2.0 one, and its instantiation token: a hash of that XML
//! with an empty token, as the FMI 2.0 GUID is.
//!
//! What differs from FMI 2.0: typed elements (`Float64`, `Int32`, `Boolean`, `Enumeration`);
//! a row of the table with more than one element is one array variable (`<Dimension
//! start="len"/>`, start values as a space-separated list) named without an index, whose
//! value reference is the row's `vr` (its first FMI 2.0 element's); one `independent`
//! variable `time` ([`TIME_VR`]); ModelStructure by value reference. A Float64's unit (and
//! display unit) is given by its declared type, one `Float64Type` per unit of the table
//! ([`unit_type`]): the standard allows both that and a `unit` attribute on the variable,
//! and fmi-sim 0.7 (fmi-schema 0.8) reads only the first.
//!
//! Model Exchange: the states are the FMI 2.0 ones (`hybrid::STATE_NAMES`), each `der(x)`
//! row carries `derivative` (the state's value reference); FMI 3.0 declares event indicators
//! as variables, so the twelve of `hybrid::Indicator` are local Float64 variables
//! `event_indicator.<name>` from [`EVENT_INDICATOR_VR`], of this XML only (the table and the
//! FMI 2.0 XML are unchanged).

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use rocket3dof_model::hybrid::{Indicator, STATE_NAMES};
use rocket3dof_model::vars::{
    self, Kind, Rule, Type, Value, Variable, DISPLAY_UNITS, UNITS, VARIABLES,
};

use crate::xml::{
    attributes, braced_hash, enumerations, number, write_log_categories_and_experiment, write_units,
};
use crate::{
    CAPABILITIES_FMI3, EVENT_INDICATOR_VR, MODEL_EXCHANGE_CAPABILITIES_FMI3, MODEL_IDENTIFIER,
    TIME_VR,
};

/// The instantiation token of this interface: `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
pub fn instantiation_token() -> String {
    braced_hash(&write("").expect("writing XML to memory"))
}

/// The complete FMI 3.0 modelDescription.xml.
pub fn xml3() -> String {
    write(&instantiation_token()).expect("writing XML to memory")
}

fn write(token: &str) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let version = env!("CARGO_PKG_VERSION");
    let tool = format!("rocket3dof {version} (Rust, quick-xml)");
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "3.0"),
            ("modelName", MODEL_IDENTIFIER),
            ("instantiationToken", token),
            (
                "description",
                "3-DOF point-mass sounding rocket over a flat, non-rotating Earth with an ISA \
                 1976 atmosphere; thrust from a Fourier series, a table or an input \
                 (Abdulkerim 2022)",
            ),
            ("version", version),
            ("generationTool", tool.as_str()),
            ("variableNamingConvention", "structured"),
        ])
        .write_inner_content(|w| {
            let mut me = vec![("modelIdentifier", MODEL_IDENTIFIER)];
            me.extend(MODEL_EXCHANGE_CAPABILITIES_FMI3.iter().copied());
            w.create_element("ModelExchange")
                .with_attributes(me)
                .write_empty()?;
            let mut co = vec![("modelIdentifier", MODEL_IDENTIFIER)];
            co.extend(CAPABILITIES_FMI3.iter().copied());
            w.create_element("CoSimulation")
                .with_attributes(co)
                .write_empty()?;
            write_units(w)?;
            w.create_element("TypeDefinitions")
                .write_inner_content(|w| {
                    for (unit, _) in UNITS {
                        let name = unit_type(unit);
                        let mut attrs = vec![("name", name.as_str()), ("unit", unit)];
                        if let Some((_, display, _)) =
                            DISPLAY_UNITS.iter().find(|(u, _, _)| u == unit)
                        {
                            attrs.push(("displayUnit", display));
                        }
                        w.create_element("Float64Type")
                            .with_attributes(attrs)
                            .write_empty()?;
                    }
                    for e in enumerations() {
                        w.create_element("EnumerationType")
                            .with_attribute(("name", e.name))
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
                })?;
            write_log_categories_and_experiment(w)?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| {
                    let vr = TIME_VR.to_string();
                    let seconds = unit_type("s");
                    w.create_element("Float64")
                        .with_attributes([
                            ("name", "time"),
                            ("valueReference", vr.as_str()),
                            ("description", "simulation time"),
                            ("causality", "independent"),
                            ("variability", "continuous"),
                            ("declaredType", seconds.as_str()),
                        ])
                        .write_empty()?;
                    for v in VARIABLES {
                        write_variable(w, v)?;
                    }
                    for (k, i) in Indicator::ALL.iter().enumerate() {
                        let name = format!("event_indicator.{}", i.name());
                        let vr = (EVENT_INDICATOR_VR + k as u32).to_string();
                        let description = format!(
                            "event indicator {} of {}: {} (1 when it does not apply)",
                            k + 1,
                            Indicator::ALL.len(),
                            i.description()
                        );
                        w.create_element("Float64")
                            .with_attributes([
                                ("name", name.as_str()),
                                ("valueReference", vr.as_str()),
                                ("description", description.as_str()),
                                ("causality", "local"),
                                ("variability", "continuous"),
                            ])
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            w.create_element("ModelStructure")
                .write_inner_content(|w| {
                    let outputs: Vec<u32> = VARIABLES
                        .iter()
                        .filter(|v| v.kind == Kind::Output)
                        .map(|v| v.vr)
                        .collect();
                    // In the states' order: that of fmi3GetContinuousStates.
                    let derivatives: Vec<u32> =
                        STATE_NAMES.iter().map(|x| derivative_of(x).vr).collect();
                    // The outputs (the states among them) and the derivatives: all
                    // calculated.
                    let mut initial: Vec<u32> =
                        outputs.iter().chain(&derivatives).copied().collect();
                    initial.sort_unstable();
                    let indicators: Vec<u32> = (0..Indicator::ALL.len() as u32)
                        .map(|k| EVENT_INDICATOR_VR + k)
                        .collect();
                    for (element, list) in [
                        ("Output", &outputs),
                        ("ContinuousStateDerivative", &derivatives),
                        ("InitialUnknown", &initial),
                        ("EventIndicator", &indicators),
                    ] {
                        for vr in list {
                            let vr = vr.to_string();
                            w.create_element(element)
                                .with_attribute(("valueReference", vr.as_str()))
                                .write_empty()?;
                        }
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    let mut xml = String::from_utf8(w.into_inner()).expect("UTF-8");
    xml.push('\n');
    Ok(xml)
}

/// The row `der(x)` of the state `x`.
fn derivative_of(state: &str) -> &'static Variable {
    let name = format!("der({state})");
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .expect("every state's derivative is a row of the table")
}

/// The state whose derivative the row `v` is: `der(h)` is the derivative of `h`.
fn state_of(v: &Variable) -> Option<&'static Variable> {
    let name = v.name.strip_prefix("der(")?.strip_suffix(')')?;
    STATE_NAMES
        .contains(&name)
        .then(|| VARIABLES.iter().find(|s| s.name == name))?
}

/// The name of the Float64Type of a unit: `m/s` -> `m_per_s`, `N.s` -> `N_s`.
fn unit_type(unit: &str) -> String {
    unit.replace('/', "_per_").replace('.', "_")
}

/// A row's description: an array's says `k` for the element index.
fn description(v: &Variable) -> String {
    if v.len == 1 {
        v.description.to_string()
    } else {
        format!("{} (k = 1..{})", v.description.replace("{}", "k"), v.len)
    }
}

/// One row of the table as one FMI 3.0 variable: a scalar, or an array of `len` elements.
fn write_variable(w: &mut Writer<Vec<u8>>, v: &Variable) -> io::Result<()> {
    let vr = v.vr.to_string();
    let description = description(v);
    let (causality, variability, initial) = attributes(v.kind, v.ty);
    let mut attrs: Vec<(&str, String)> = vec![
        ("name", v.name.to_string()),
        ("valueReference", vr),
        ("description", description),
        ("causality", causality.to_string()),
        ("variability", variability.to_string()),
    ];
    if let Some(initial) = initial {
        attrs.push(("initial", initial.to_string()));
    }
    let element = match v.ty {
        Type::Real => {
            if let Some(unit) = v.unit {
                attrs.push(("declaredType", unit_type(unit)));
            }
            "Float64"
        }
        Type::Integer => "Int32",
        Type::Boolean => "Boolean",
        Type::Enumeration(e) => {
            attrs.push(("declaredType", e.name.to_string()));
            "Enumeration"
        }
    };
    let starts: Option<Vec<String>> = (0..v.len)
        .map(|k| {
            let s = vars::by_vr(v.vr + k as u32).expect("every element has a value reference");
            vars::start(s).map(|x| match x {
                Value::Real(x) => number(x),
                Value::Integer(i) => i.to_string(),
                Value::Boolean(b) => b.to_string(),
            })
        })
        .collect();
    if let Some(starts) = starts {
        attrs.push(("start", starts.join(" ")));
    }
    if let Some(state) = state_of(v) {
        attrs.push(("derivative", state.vr.to_string()));
    }
    match (v.rule, v.ty) {
        (Rule::Range { min, max, .. }, Type::Real) => {
            attrs.push(("min", number(min)));
            attrs.push(("max", number(max)));
        }
        (Rule::Range { min, max, .. }, Type::Integer) => {
            attrs.push(("min", (min as i64).to_string()));
            attrs.push(("max", (max as i64).to_string()));
        }
        _ => {}
    }
    let start = w
        .create_element(element)
        .with_attributes(attrs.iter().map(|(k, x)| (*k, x.as_str())));
    if v.len == 1 {
        start.write_empty()?;
    } else {
        let len = v.len.to_string();
        start.write_inner_content(|w| {
            w.create_element("Dimension")
                .with_attribute(("start", len.as_str()))
                .write_empty()?;
            Ok(())
        })?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn token_is_a_hash_of_the_xml_and_embedded_in_it() {
        let token = instantiation_token();
        assert_eq!(token.len(), 38);
        assert!(xml3().contains(&format!("instantiationToken=\"{token}\"")));
        assert_ne!(token, crate::guid(), "the two interfaces are two XMLs");
    }

    #[test]
    fn every_row_is_one_variable_with_the_rows_value_reference() {
        let xml = xml3();
        for v in VARIABLES {
            let needle = format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr);
            assert_eq!(xml.matches(&needle).count(), 1, "{}", v.name);
        }
        assert_eq!(xml.matches("causality=\"independent\"").count(), 1);
        assert_eq!(
            xml.matches("<Dimension start=").count(),
            VARIABLES.iter().filter(|v| v.len > 1).count()
        );
        assert!(xml.contains("name=\"a\" valueReference=\"20\""));
        assert!(!xml.contains("name=\"a[1]\""));
        assert!(!xml.contains("ScalarVariable"));
    }

    #[test]
    fn model_exchange_declares_states_derivatives_and_event_indicators() {
        let xml = xml3();
        let me = xml
            .find("<ModelExchange ")
            .expect("a ModelExchange element");
        assert!(me < xml.find("<CoSimulation ").expect("a CoSimulation element"));
        assert!(xml.contains("needsCompletedIntegratorStep=\"true\""));
        // Each state's derivative points at the state, in the states' order.
        let mut last = 0;
        for state in STATE_NAMES {
            let s = VARIABLES.iter().find(|v| v.name == state).expect("a row");
            let d = derivative_of(state);
            let decl = format!("name=\"der({state})\" valueReference=\"{}\"", d.vr);
            let at = xml.find(&decl).expect("declared");
            let end = at + xml[at..].find("/>").expect("closed");
            assert!(
                xml[at..end].contains(&format!("derivative=\"{}\"", s.vr)),
                "{state}"
            );
            let entry = format!("<ContinuousStateDerivative valueReference=\"{}\"/>", d.vr);
            let k = xml.find(&entry).expect("in ModelStructure");
            assert!(k > last, "{state} in order");
            last = k;
            let initial = format!("<InitialUnknown valueReference=\"{}\"/>", d.vr);
            assert!(xml.contains(&initial), "{state}");
        }
        assert_eq!(xml.matches("derivative=\"").count(), STATE_NAMES.len());
        // Twelve event indicators: variables of their own, above the table's references.
        assert_eq!(
            xml.matches("<EventIndicator ").count(),
            Indicator::ALL.len()
        );
        for (k, i) in Indicator::ALL.iter().enumerate() {
            let vr = EVENT_INDICATOR_VR + k as u32;
            assert!(vars::by_vr(vr).is_none());
            let decl = format!(
                "name=\"event_indicator.{}\" valueReference=\"{vr}\"",
                i.name()
            );
            assert_eq!(xml.matches(&decl).count(), 1, "{}", i.name());
            assert!(xml.contains(&format!("<EventIndicator valueReference=\"{vr}\"/>")));
        }
    }

    /// The reviewed copy in modelDescription/ must equal the generated XML. After a
    /// deliberate interface change: `UPDATE_MODEL_DESCRIPTION=1 cargo test -p
    /// rocket3dof-description`.
    #[test]
    fn reviewed_copy_equals_the_generated_xml() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../modelDescription/modelDescription-fmi3.xml");
        let generated = xml3();
        if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
            std::fs::write(&path, &generated).expect("write the reviewed copy");
        }
        let reviewed =
            std::fs::read_to_string(&path).expect("modelDescription/modelDescription-fmi3.xml");
        assert!(
            reviewed == generated,
            "modelDescription/modelDescription-fmi3.xml differs from the generated XML: \
             review the change, then run UPDATE_MODEL_DESCRIPTION=1 cargo test -p \
             rocket3dof-description"
        );
    }
}

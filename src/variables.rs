//! The FMU's variables as its modelDescription.xml declares them: value reference, type,
//! start value and, for an Enumeration, its items by name. The host takes every size and
//! default of the FMU from here instead of restating them, and sets parameters by name with
//! a typed value checked against the declaration.
//!
//! The `fmi` crate's schema (`fmi::fmi2::schema`) gives names, value references and the start
//! values of Real, Integer and Boolean variables; it keeps neither the items of an
//! Enumeration type nor an Enumeration variable's declared type and start, so those are read
//! here from the same XML (`EnumerationXml`).
//!
//! Where the items come from: the Rocket3DOF FMU declares its switches (`thrust_model`,
//! `drag_model`, `after_impact`) as FMI 2.0 Integers, because libcosim ignores Enumeration
//! variables, and lists their items in `<VendorAnnotations><Tool name="rocket3dof">
//! <Enumerations>` as `<Enumeration variable="after_impact" name="AfterImpact"><Item
//! name="end" value="1"/>..`
//! (fmu/description/src/xml.rs). That block is read here: it is structured data the FMU's
//! own writer emits for this purpose, where the variable's description ("1 = end, 2 =
//! rest") is text for people that may be reworded. An Integer with items there is a
//! [`Kind::Enumeration`] to the host, set by item name like a real Enumeration; real FMI
//! 2.0 Enumerations (TypeDefinitions, as earlier builds of the FMU declared them) are still
//! read too, so `--fmu` flies either.

use std::collections::HashMap;
use std::str::FromStr;

use fmi::fmi2::schema::{Fmi2ModelDescription, ScalarVariableElement};
use hard_xml::XmlRead;

/// A parameter value as a host gives it: an Enumeration by item name.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    /// An item of an Enumeration type, by name (`thrust_model` = `"table"`).
    Item(String),
}

impl Value {
    pub fn item(name: &str) -> Self {
        Value::Item(name.to_string())
    }
}

impl From<f64> for Value {
    fn from(x: f64) -> Self {
        Value::Real(x)
    }
}

impl From<i32> for Value {
    fn from(x: i32) -> Self {
        Value::Integer(x)
    }
}

impl From<bool> for Value {
    fn from(x: bool) -> Self {
        Value::Boolean(x)
    }
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x}"),
            Value::Integer(x) => write!(f, "{x}"),
            Value::Boolean(x) => write!(f, "{x}"),
            Value::Item(name) => write!(f, "{name:?}"),
        }
    }
}

/// What an FMI set call carries: an Enumeration travels as its item's integer value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Typed {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// An enumeration's items: (name, value).
pub type Items = Vec<(String, i32)>;

/// A variable's type; an Enumeration with its type's name and items (name, value).
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    Enumeration { type_name: String, items: Items },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub vr: u32,
    pub kind: Kind,
    /// The start value, if the XML gives one (an Enumeration's as its integer value).
    pub start: Option<Typed>,
}

/// The variables of one model description, by name (String variables left out).
#[derive(Clone, Debug, Default)]
pub struct Variables {
    by_name: HashMap<String, Variable>,
}

impl Variables {
    /// From the `fmi` crate's parsed description and the XML it was parsed from.
    pub fn new(md: &Fmi2ModelDescription, xml: &str) -> Result<Self, String> {
        let enums = <EnumerationXml as XmlRead>::from_str(xml)
            .map_err(|e| format!("modelDescription: {e}"))?;
        // The Integers whose items the FMU's annotations list: variable -> (type, items).
        let mut annotated: HashMap<&str, (&str, Items)> = HashMap::new();
        let tools = enums.annotations.iter().flat_map(|a| &a.tools);
        for e in tools
            .filter(|t| t.name == ANNOTATIONS_TOOL)
            .flat_map(|t| &t.enumerations)
            .flat_map(|e| &e.enumerations)
        {
            let items = e.items.iter().map(|i| (i.name.clone(), i.value)).collect();
            if annotated
                .insert(e.variable.as_str(), (e.name.as_str(), items))
                .is_some()
            {
                return Err(format!(
                    "modelDescription: the items of {} are annotated twice",
                    e.variable
                ));
            }
        }
        let types: HashMap<&str, Vec<(String, i32)>> = enums
            .types
            .iter()
            .flat_map(|t| &t.types)
            .filter_map(|t| {
                let items = t.enumeration.as_ref()?.items.iter();
                Some((
                    t.name.as_str(),
                    items.map(|i| (i.name.clone(), i.value)).collect(),
                ))
            })
            .collect();
        let declared: HashMap<&str, &EnumerationVariable> = enums
            .variables
            .variables
            .iter()
            .filter_map(|v| Some((v.name.as_str(), v.enumeration.as_ref()?)))
            .collect();
        let mut by_name = HashMap::new();
        for v in &md.model_variables.variables {
            let (kind, start) = match &v.elem {
                ScalarVariableElement::Real(r) => (Kind::Real, r.start.map(Typed::Real)),
                ScalarVariableElement::Integer(i) => {
                    let kind = match annotated.remove(v.name.as_str()) {
                        Some((type_name, items)) => Kind::Enumeration {
                            type_name: type_name.to_string(),
                            items,
                        },
                        None => Kind::Integer,
                    };
                    (kind, i.start.map(Typed::Integer))
                }
                ScalarVariableElement::Boolean(b) => (Kind::Boolean, b.start.map(Typed::Boolean)),
                ScalarVariableElement::String => continue,
                ScalarVariableElement::Enumeration => {
                    let e = declared.get(v.name.as_str()).ok_or_else(|| {
                        format!("modelDescription: no Enumeration element for {}", v.name)
                    })?;
                    let items = types.get(e.declared_type.as_str()).ok_or_else(|| {
                        format!(
                            "modelDescription: {} declares the unknown type {:?}",
                            v.name, e.declared_type
                        )
                    })?;
                    let kind = Kind::Enumeration {
                        type_name: e.declared_type.clone(),
                        items: items.clone(),
                    };
                    (kind, e.start.map(Typed::Integer))
                }
            };
            let var = Variable {
                vr: v.value_reference,
                kind,
                start,
            };
            by_name.insert(v.name.clone(), var);
        }
        if let Some(name) = annotated.keys().min() {
            return Err(format!(
                "modelDescription: the annotations list items for {name}, which is no Integer \
                 variable"
            ));
        }
        Ok(Self { by_name })
    }

    /// Parse a whole modelDescription.xml.
    pub fn from_xml(xml: &str) -> Result<Self, String> {
        let md = <Fmi2ModelDescription as FromStr>::from_str(xml)
            .map_err(|e| format!("modelDescription: {e}"))?;
        Self::new(&md, xml)
    }

    pub fn get(&self, name: &str) -> Result<&Variable, String> {
        self.by_name.get(name).ok_or_else(|| {
            format!(
                "the FMU has no variable named {name:?} (closest: {})",
                self.closest(name, CLOSEST).join(", ")
            )
        })
    }

    /// The name of the Real variable with value reference `vr` (FMI 2.0 numbers each type's
    /// variables apart), for messages: a linear search.
    pub fn real_name(&self, vr: u32) -> Option<&str> {
        self.by_name
            .iter()
            .find(|(_, v)| v.vr == vr && v.kind == Kind::Real)
            .map(|(name, _)| name.as_str())
    }

    /// The `count` names nearest to `name` by edit distance (case-insensitive), nearest
    /// first, ties in name order.
    pub fn closest(&self, name: &str, count: usize) -> Vec<&str> {
        let key = name.to_lowercase();
        let mut ranked: Vec<(usize, &str)> = self
            .by_name
            .keys()
            .map(|n| (edit_distance(&key, &n.to_lowercase()), n.as_str()))
            .collect();
        ranked.sort();
        ranked.into_iter().take(count).map(|(_, n)| n).collect()
    }

    /// A value of `name`'s declared type from text: a number for a Real, an integer for an
    /// Integer, `true` or `false` for a Boolean, an item name for an Enumeration.
    pub fn parse(&self, name: &str, text: &str) -> Result<Value, String> {
        let var = self.get(name)?;
        let text = text.trim();
        let bad = || format!("{name} = {text:?}: {name} is {}", describe(&var.kind));
        let value = match &var.kind {
            Kind::Real => Value::Real(text.parse().map_err(|_| bad())?),
            Kind::Integer => Value::Integer(text.parse().map_err(|_| bad())?),
            Kind::Boolean => match text {
                "true" => Value::Boolean(true),
                "false" => Value::Boolean(false),
                _ => return Err(format!("{}, true or false", bad())),
            },
            Kind::Enumeration { .. } => Value::Item(text.to_string()),
        };
        self.resolve(name, &value)?;
        Ok(value)
    }

    /// The start value of a Real variable.
    pub fn start_real(&self, name: &str) -> Result<f64, String> {
        match self.get(name)?.start {
            Some(Typed::Real(x)) => Ok(x),
            _ => Err(format!("the FMU declares no Real start value for {name}")),
        }
    }

    /// The length of the array `base[1..n]`: the highest k of a variable `base[k]` (0 if none).
    pub fn array_len(&self, base: &str) -> usize {
        self.by_name
            .keys()
            .filter_map(|name| {
                let index = name
                    .strip_prefix(base)?
                    .strip_prefix('[')?
                    .strip_suffix(']')?;
                index.parse::<usize>().ok()
            })
            .max()
            .unwrap_or(0)
    }

    /// The value reference of `name` and `value` as the set call for its type carries it.
    /// The value's type must be the variable's: an Enumeration takes an item name.
    pub fn resolve(&self, name: &str, value: &Value) -> Result<(u32, Typed), String> {
        let var = self.get(name)?;
        let typed = match (&var.kind, value) {
            (Kind::Real, Value::Real(x)) => Typed::Real(*x),
            (Kind::Integer, Value::Integer(x)) => Typed::Integer(*x),
            (Kind::Boolean, Value::Boolean(x)) => Typed::Boolean(*x),
            (Kind::Enumeration { type_name, items }, Value::Item(item)) => {
                let found = items.iter().find(|(n, _)| n == item);
                let &(_, x) = found.ok_or_else(|| {
                    format!(
                        "{name} = {value}: {item:?} is not an item of {type_name} ({})",
                        item_names(items)
                    )
                })?;
                Typed::Integer(x)
            }
            (kind, _) => {
                return Err(format!(
                    "{name} = {value}: {name} is {}, not a {}",
                    describe(kind),
                    type_of(value)
                ))
            }
        };
        Ok((var.vr, typed))
    }
}

/// How many closest names an unknown name's error lists.
const CLOSEST: usize = 5;

/// Levenshtein distance over characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitute = diagonal + usize::from(ca != *cb);
            diagonal = row[j + 1];
            row[j + 1] = substitute.min(row[j] + 1).min(diagonal + 1);
        }
    }
    row[b.len()]
}

fn item_names(items: &[(String, i32)]) -> String {
    let names: Vec<&str> = items.iter().map(|(n, _)| n.as_str()).collect();
    names.join(", ")
}

fn describe(kind: &Kind) -> String {
    match kind {
        Kind::Real => "a Real".into(),
        Kind::Integer => "an Integer".into(),
        Kind::Boolean => "a Boolean".into(),
        Kind::Enumeration { type_name, items } => format!(
            "an item of {type_name}, set by item name ({})",
            item_names(items)
        ),
    }
}

fn type_of(value: &Value) -> &'static str {
    match value {
        Value::Real(_) => "Real",
        Value::Integer(_) => "Integer",
        Value::Boolean(_) => "Boolean",
        Value::Item(_) => "item name",
    }
}

/// The `Tool` of the VendorAnnotations that lists the items of the FMU's Integer switches.
pub const ANNOTATIONS_TOOL: &str = "rocket3dof";

/// The part of modelDescription.xml that the `fmi` crate's schema leaves out: Enumeration
/// types with their items, Enumeration variables with their declared type and start, and
/// the items of Integer switches in the VendorAnnotations. Every other element and
/// attribute is skipped.
#[derive(XmlRead)]
#[xml(tag = "fmiModelDescription")]
struct EnumerationXml {
    #[xml(child = "TypeDefinitions")]
    types: Option<TypeDefinitions>,
    #[xml(child = "VendorAnnotations")]
    annotations: Option<VendorAnnotations>,
    #[xml(child = "ModelVariables")]
    variables: ModelVariables,
}

#[derive(XmlRead)]
#[xml(tag = "VendorAnnotations")]
struct VendorAnnotations {
    #[xml(child = "Tool")]
    tools: Vec<Tool>,
}

#[derive(XmlRead)]
#[xml(tag = "Tool")]
struct Tool {
    #[xml(attr = "name")]
    name: String,
    #[xml(child = "Enumerations")]
    enumerations: Option<Enumerations>,
}

/// The one element of the Tool (the XSD admits one).
#[derive(XmlRead)]
#[xml(tag = "Enumerations")]
struct Enumerations {
    #[xml(child = "Enumeration")]
    enumerations: Vec<AnnotatedEnumeration>,
}

/// `<Enumeration variable="after_impact" name="AfterImpact"><Item name="end" value="1"/>..`
#[derive(XmlRead)]
#[xml(tag = "Enumeration")]
struct AnnotatedEnumeration {
    #[xml(attr = "variable")]
    variable: String,
    #[xml(attr = "name")]
    name: String,
    #[xml(child = "Item")]
    items: Vec<Item>,
}

#[derive(XmlRead)]
#[xml(tag = "TypeDefinitions")]
struct TypeDefinitions {
    #[xml(child = "SimpleType")]
    types: Vec<SimpleType>,
}

#[derive(XmlRead)]
#[xml(tag = "SimpleType")]
struct SimpleType {
    #[xml(attr = "name")]
    name: String,
    #[xml(child = "Enumeration")]
    enumeration: Option<EnumerationType>,
}

#[derive(XmlRead)]
#[xml(tag = "Enumeration")]
struct EnumerationType {
    #[xml(child = "Item")]
    items: Vec<Item>,
}

#[derive(XmlRead)]
#[xml(tag = "Item")]
struct Item {
    #[xml(attr = "name")]
    name: String,
    #[xml(attr = "value")]
    value: i32,
}

#[derive(XmlRead)]
#[xml(tag = "ModelVariables")]
struct ModelVariables {
    #[xml(child = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(XmlRead)]
#[xml(tag = "ScalarVariable")]
struct ScalarVariable {
    #[xml(attr = "name")]
    name: String,
    #[xml(child = "Enumeration")]
    enumeration: Option<EnumerationVariable>,
}

#[derive(XmlRead)]
#[xml(tag = "Enumeration")]
struct EnumerationVariable {
    #[xml(attr = "declaredType")]
    declared_type: String,
    #[xml(attr = "start")]
    start: Option<i32>,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small model description: an Enumeration whose values are not 1, 2, 3, arrays of
    /// three and two, and one variable of each other type.
    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{0}">
  <CoSimulation modelIdentifier="M"/>
  <TypeDefinitions>
    <SimpleType name="Mode">
      <Enumeration>
        <Item name="slow" value="4" description="d"/>
        <Item name="fast" value="9"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Length"><Real unit="m"/></SimpleType>
  </TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="mass" valueReference="0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="12.5"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="1" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Mode" start="9"/>
    </ScalarVariable>
    <ScalarVariable name="count" valueReference="2" causality="parameter" variability="tunable" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="stop" valueReference="3" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="x[1]" valueReference="4" causality="parameter" variability="tunable" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="x[3]" valueReference="5" causality="parameter" variability="tunable" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="6" causality="parameter" variability="tunable" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="xx[7]" valueReference="7" causality="parameter" variability="tunable" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="h" valueReference="8" causality="output" variability="continuous"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>
"#;

    #[test]
    fn enumeration_items_are_set_by_name_with_their_declared_values() {
        let v = Variables::from_xml(XML).unwrap();
        assert_eq!(
            v.resolve("mode", &Value::item("slow")),
            Ok((1, Typed::Integer(4)))
        );
        assert_eq!(
            v.resolve("mode", &Value::item("fast")),
            Ok((1, Typed::Integer(9)))
        );
        let e = v.resolve("mode", &Value::item("medium")).unwrap_err();
        assert!(
            e.contains("\"medium\" is not an item of Mode (slow, fast)"),
            "{e}"
        );
        // No number stands in for an item.
        let e = v.resolve("mode", &Value::Integer(4)).unwrap_err();
        assert!(e.contains("set by item name (slow, fast)"), "{e}");
        assert_eq!(v.get("mode").unwrap().start, Some(Typed::Integer(9)));
    }

    #[test]
    fn values_must_have_the_declared_type() {
        let v = Variables::from_xml(XML).unwrap();
        assert_eq!(v.resolve("mass", &2.0.into()), Ok((0, Typed::Real(2.0))));
        assert_eq!(v.resolve("count", &5.into()), Ok((2, Typed::Integer(5))));
        assert_eq!(
            v.resolve("stop", &false.into()),
            Ok((3, Typed::Boolean(false)))
        );
        let e = v.resolve("count", &Value::Real(5.0)).unwrap_err();
        assert_eq!(e, "count = 5: count is an Integer, not a Real");
        assert!(v.resolve("mass", &Value::Boolean(true)).is_err());
        let e = v.resolve("nothing", &1.0.into()).unwrap_err();
        assert!(e.contains("no variable named \"nothing\""), "{e}");
    }

    #[test]
    fn start_values_and_array_lengths_come_from_the_xml() {
        let v = Variables::from_xml(XML).unwrap();
        assert_eq!(v.start_real("mass"), Ok(12.5));
        assert!(v.start_real("h").is_err(), "an output without a start");
        assert!(v.start_real("count").is_err(), "not a Real");
        assert_eq!(v.get("stop").unwrap().start, Some(Typed::Boolean(true)));
        // The highest index, whatever the order; `xx[7]` is another array.
        assert_eq!(v.array_len("x"), 3);
        assert_eq!(v.array_len("xx"), 7);
        assert_eq!(v.array_len("mass"), 0);
    }

    #[test]
    fn an_unknown_name_lists_the_closest_ones() {
        let v = Variables::from_xml(XML).unwrap();
        let e = v.get("mas").unwrap_err();
        assert!(
            e.starts_with("the FMU has no variable named \"mas\" (closest: mass, "),
            "{e}"
        );
        assert_eq!(v.closest("Mode", 1), ["mode"]);
        assert_eq!(v.closest("x[4]", 3), ["x[1]", "x[2]", "x[3]"]);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
    }

    #[test]
    fn text_is_parsed_as_the_declared_type() {
        let v = Variables::from_xml(XML).unwrap();
        assert_eq!(v.parse("mass", "2.5"), Ok(Value::Real(2.5)));
        assert_eq!(v.parse("count", " 7 "), Ok(Value::Integer(7)));
        assert_eq!(v.parse("stop", "false"), Ok(Value::Boolean(false)));
        assert_eq!(v.parse("mode", "slow"), Ok(Value::item("slow")));
        let e = v.parse("count", "7.5").unwrap_err();
        assert_eq!(e, "count = \"7.5\": count is an Integer");
        let e = v.parse("stop", "yes").unwrap_err();
        assert!(e.ends_with("a Boolean, true or false"), "{e}");
        let e = v.parse("mode", "medium").unwrap_err();
        assert!(e.contains("is not an item of Mode (slow, fast)"), "{e}");
        assert!(v.parse("mass", "heavy").is_err());
    }

    /// How the Rocket3DOF FMU declares its switches (fmu/description/src/xml.rs): an FMI 2.0
    /// Integer whose items the VendorAnnotations of the tool `rocket3dof` list; another
    /// tool's annotations are no items.
    const ANNOTATED: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{0}">
  <CoSimulation modelIdentifier="M"/>
  <VendorAnnotations>
    <Tool name="other"><Enumerations><Enumeration variable="count" name="Count"><Item name="one" value="1"/></Enumeration></Enumerations></Tool>
    <Tool name="rocket3dof">
      <Enumerations>
        <Enumeration variable="mode" name="Mode">
          <Item name="slow" value="4" description="d"/>
          <Item name="fast" value="9" description="e"/>
        </Enumeration>
      </Enumerations>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="mode" valueReference="1" description="m: 4 = slow, 9 = fast" causality="parameter" variability="fixed" initial="exact">
      <Integer start="9" min="4" max="9"/>
    </ScalarVariable>
    <ScalarVariable name="count" valueReference="2" causality="parameter" variability="tunable" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>
"#;

    #[test]
    fn an_integer_with_annotated_items_is_set_by_item_name() {
        let v = Variables::from_xml(ANNOTATED).unwrap();
        let mode = v.get("mode").unwrap();
        assert_eq!(
            mode.kind,
            Kind::Enumeration {
                type_name: "Mode".into(),
                items: vec![("slow".into(), 4), ("fast".into(), 9)],
            }
        );
        assert_eq!(mode.start, Some(Typed::Integer(9)));
        assert_eq!(
            v.resolve("mode", &Value::item("slow")),
            Ok((1, Typed::Integer(4)))
        );
        assert_eq!(v.parse("mode", "fast"), Ok(Value::item("fast")));
        let e = v.parse("mode", "4").unwrap_err();
        assert!(
            e.contains("\"4\" is not an item of Mode (slow, fast)"),
            "{e}"
        );
        let e = v.resolve("mode", &Value::Integer(4)).unwrap_err();
        assert!(e.contains("set by item name (slow, fast)"), "{e}");
        // Another tool's annotation makes no items: count stays an Integer.
        assert_eq!(v.get("count").unwrap().kind, Kind::Integer);
        assert_eq!(v.resolve("count", &5.into()), Ok((2, Typed::Integer(5))));
    }

    #[test]
    fn annotated_items_of_no_integer_variable_are_refused() {
        let xml = ANNOTATED.replace(r#"variable="mode""#, r#"variable="gear""#);
        let e = Variables::from_xml(&xml).unwrap_err();
        assert!(
            e.contains("items for gear, which is no Integer variable"),
            "{e}"
        );
        let twice = ANNOTATED.replace(
            "<Tool name=\"rocket3dof\">\n      <Enumerations>",
            "<Tool name=\"rocket3dof\"><Enumerations><Enumeration variable=\"mode\" name=\"M\"/>",
        );
        let e = Variables::from_xml(&twice).unwrap_err();
        assert!(e.contains("the items of mode are annotated twice"), "{e}");
    }

    #[test]
    fn an_enumeration_of_an_undeclared_type_is_refused() {
        let xml = XML.replace("declaredType=\"Mode\"", "declaredType=\"Gear\"");
        let e = Variables::from_xml(&xml).unwrap_err();
        assert!(e.contains("mode declares the unknown type \"Gear\""), "{e}");
    }
}

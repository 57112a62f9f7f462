//! The one table of the model's variables. Every name a host sees, its value reference, type,
//! unit, rule, description and the field it reads or writes are declared once, in
//! [`VARIABLES`] (the parameters with their fields and defaults in `params.rs`, the outputs
//! here); the rest follows from it:
//!
//! - the flat list of scalars ([`scalars`]): an array row `a` of length 12 is the scalars
//!   `a[1]` .. `a[12]`, whose value references follow the row's own ([`Variable::vr`]);
//! - reading and writing by index ([`get`], [`set`]), with the rule checked on every write;
//! - the start values (the default [`Params`]) and the description a host interface writes.
//!
//! The table is a constant: nothing is allocated to build it, and it costs nothing to load.

use std::f64::consts::PI;

use crate::dynamics;
pub use crate::enumeration::{Enumerated, Enumeration, Item};
use crate::params::{Params, CHUTES, HARMONICS, PARAMETERS, TABLE_POINTS};
use crate::text::num;
use crate::Outputs;

/// The type of a variable's values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    /// An integer that takes the values of the named items (read and written as an integer).
    Enumeration(&'static Enumeration),
}

/// What a variable is to the flight.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Set before the flight starts, then constant.
    FixedParameter,
    /// May also change during the flight; takes effect from the time it is set.
    TunableParameter,
    /// A value another model supplies during the flight.
    Input,
    /// A result of the flight.
    Output,
    /// A value of the model a host may read that is not one of its results: the states'
    /// derivatives.
    Local,
}

impl Kind {
    /// A host may set it (a parameter or an input).
    pub const fn is_settable(self) -> bool {
        matches!(
            self,
            Kind::FixedParameter | Kind::TunableParameter | Kind::Input
        )
    }
}

/// What a value must satisfy. Real and Integer rows also declare it as their min/max.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rule {
    /// Any value (Booleans, enumerations, outputs).
    None,
    /// min <= value <= max; with `above_min`, min < value.
    Range { min: f64, max: f64, above_min: bool },
}

pub(crate) const fn range(min: f64, max: f64) -> Rule {
    Rule::Range {
        min,
        max,
        above_min: false,
    }
}

pub(crate) const fn positive(max: f64) -> Rule {
    Rule::Range {
        min: 0.0,
        max,
        above_min: true,
    }
}

/// A value of any type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    pub fn as_f64(self) -> f64 {
        match self {
            Value::Real(v) => v,
            Value::Integer(v) => v as f64,
            Value::Boolean(v) => v as i32 as f64,
        }
    }
}

/// A field of [`Params`] or [`Outputs`] as a [`Value`].
pub trait Field: Sized {
    fn value(&self) -> Value;
    /// The field's value for `v`; an error says why when it is not one (an enumeration value
    /// that is no item).
    fn from_value(v: Value) -> Result<Self, String>;
}

impl Field for f64 {
    fn value(&self) -> Value {
        Value::Real(*self)
    }
    fn from_value(v: Value) -> Result<Self, String> {
        Ok(v.as_f64())
    }
}

impl Field for i32 {
    fn value(&self) -> Value {
        Value::Integer(*self)
    }
    fn from_value(v: Value) -> Result<Self, String> {
        Ok(v.as_f64() as i32)
    }
}

impl Field for bool {
    fn value(&self) -> Value {
        Value::Boolean(*self)
    }
    fn from_value(v: Value) -> Result<Self, String> {
        Ok(v.as_f64() != 0.0)
    }
}

/// A field of [`Params`] by element: a scalar ([`Field`]) ignores the index, an array takes
/// element `i`.
pub trait Slot {
    fn get_slot(&self, i: usize) -> Value;
    fn set_slot(&mut self, i: usize, v: Value) -> Result<(), String>;
}

impl<T: Field> Slot for T {
    fn get_slot(&self, _: usize) -> Value {
        self.value()
    }
    fn set_slot(&mut self, _: usize, v: Value) -> Result<(), String> {
        *self = T::from_value(v)?;
        Ok(())
    }
}

impl<T: Field, const LEN: usize> Slot for [T; LEN] {
    fn get_slot(&self, i: usize) -> Value {
        self[i].value()
    }
    fn set_slot(&mut self, i: usize, v: Value) -> Result<(), String> {
        self[i] = T::from_value(v)?;
        Ok(())
    }
}

/// The access functions of a row: the field behind each of its scalars (`usize` is the
/// index within an array row, 0 for a scalar row).
#[derive(Clone, Copy)]
pub enum Access {
    Param {
        get: fn(&Params, usize) -> Value,
        set: fn(&mut Params, usize, Value) -> Result<(), String>,
    },
    Output(fn(&Outputs, usize) -> Value),
}

/// One row of the table: a scalar (`len` 1) or an array `name[1..len]`.
#[derive(Clone, Copy)]
pub struct Variable {
    /// The value reference of the first scalar; an array's element `k` (0-based) has
    /// `vr + k`. Fixed: hosts save set-ups by value reference, so a variable keeps its
    /// number for good (`modelDescription/value_references.csv` holds the published ones,
    /// a test holds the table to it) and a new variable takes a number never used before.
    pub vr: u32,
    pub name: &'static str,
    pub len: usize,
    pub ty: Type,
    pub kind: Kind,
    pub unit: Option<&'static str>,
    pub rule: Rule,
    /// For an array row, `{}` stands for the 1-based index.
    pub description: &'static str,
    pub access: Access,
}

impl std::fmt::Debug for Variable {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "Variable({}[{}])", self.name, self.len)
    }
}

/// The units the table uses, with their SI base-unit exponents (kg, m, s, rad).
pub const UNITS: &[(&str, [i32; 4])] = &[
    ("kg", [1, 0, 0, 0]),
    ("m", [0, 1, 0, 0]),
    ("m2", [0, 2, 0, 0]),
    ("s", [0, 0, 1, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("m/s2", [0, 1, -2, 0]),
    ("N", [1, 1, -2, 0]),
    ("N.s", [1, 1, -1, 0]),
    ("Pa", [1, -1, -2, 0]),
    ("kg/m3", [1, -3, 0, 0]),
    ("kg/s", [1, 0, -1, 0]),
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
    ("m/N", [-1, 0, 2, 0]),
    ("1/N", [-1, -1, 2, 0]),
    ("1/m2", [0, -2, 0, 0]),
];

/// Display units: (unit, display unit, factor from unit to display unit).
pub const DISPLAY_UNITS: &[(&str, &str, f64)] = &[("rad", "deg", 180.0 / PI)];

/// Access to a field of `Outputs`.
macro_rules! output {
    ($field:ident) => {
        Access::Output(|o, _| Field::value(&o.$field))
    };
    ($field:ident . $part:ident) => {
        Access::Output(|o, _| Field::value(&o.$field.$part))
    };
    ($field:ident . $part:ident[]) => {
        Access::Output(|o, i| Field::value(&o.$field.$part[i]))
    };
    ($field:ident[]) => {
        Access::Output(|o, i| Field::value(&o.$field[i]))
    };
    ($field:ident[$k:expr]) => {
        Access::Output(|o, _| Field::value(&o.$field[$k]))
    };
}

/// The table's rows, in the order of the model description.
macro_rules! row {
    ($vr:literal, $name:literal, $len:expr, $ty:expr, $kind:ident, $unit:expr, $rule:expr, $access:expr, $description:literal) => {
        Variable {
            vr: $vr,
            name: $name,
            len: $len,
            ty: $ty,
            kind: Kind::$kind,
            unit: $unit,
            rule: $rule,
            description: $description,
            access: $access,
        }
    };
}

/// The units of the rows, and the bound of the thrust coefficients.
pub(crate) mod units {
    pub const KG: Option<&str> = Some("kg");
    pub const M: Option<&str> = Some("m");
    pub const S: Option<&str> = Some("s");
    pub const N: Option<&str> = Some("N");
    pub const RAD: Option<&str> = Some("rad");
    pub const MPS: Option<&str> = Some("m/s");
    pub const M_PER_N: Option<&str> = Some("m/N");
    pub const PER_N: Option<&str> = Some("1/N");
    pub const PA_PER_N: Option<&str> = Some("1/m2");
    /// Bound of the thrust coefficients, N: far beyond any motor, far below overflow.
    pub const BIG: f64 = 1e9;
}

use units::{KG, M, MPS, M_PER_N, N, PA_PER_N, PER_N, RAD, S};

use Type::{Boolean, Real};

/// Every variable, in the order of the model description: the parameters and the input
/// (declared with their fields in `params.rs`), then the outputs.
pub const VARIABLES: &[Variable] = &ALL;

const ALL: [Variable; PARAMETERS.len() + OUTPUTS.len()] = concat(PARAMETERS, OUTPUTS);

/// `a` then `b`.
const fn concat<const C: usize>(a: &[Variable], b: &[Variable]) -> [Variable; C] {
    assert!(a.len() + b.len() == C);
    let mut out = [a[0]; C];
    let mut i = 0;
    while i < C {
        out[i] = if i < a.len() { a[i] } else { b[i - a.len()] };
        i += 1;
    }
    out
}

/// The outputs and the states' derivatives. One row per line: value reference, name,
/// length, type, kind, unit, rule, field of `Outputs`, description.
#[rustfmt::skip]
const OUTPUTS: &[Variable] = &[
    row!(277, "h", 1, Real, Output, M, Rule::None, output!(h), "height above the launch pad"),
    row!(278, "r", 1, Real, Output, M, Rule::None, output!(r), "horizontal distance from the pad"),
    row!(279, "V", 1, Real, Output, MPS, Rule::None, output!(v), "speed"),
    row!(280, "gamma", 1, Real, Output, RAD, Rule::None, output!(gamma), "flight-path angle in the launch plane, atan2(vz, vx)"),
    row!(281, "vx", 1, Real, Output, MPS, Rule::None, output!(vx), "horizontal velocity along the launch azimuth"),
    row!(282, "vz", 1, Real, Output, MPS, Rule::None, output!(vz), "vertical velocity"),
    row!(283, "m", 1, Real, Output, KG, Rule::None, output!(m), "mass"),
    row!(284, "F", 1, Real, Output, N, Rule::None, output!(f), "delivered thrust"),
    row!(285, "D", 1, Real, Output, N, Rule::None, output!(d), "drag"),
    row!(286, "q", 1, Real, Output, Some("Pa"), Rule::None, output!(q), "dynamic pressure of the air-relative speed"),
    row!(287, "rho", 1, Real, Output, Some("kg/m3"), Rule::None, output!(rho), "air density"),
    row!(288, "mach", 1, Real, Output, None, Rule::None, output!(mach), "Mach number of the air-relative speed"),
    row!(289, "accel", 1, Real, Output, Some("m/s2"), Rule::None, output!(accel), "rate of change of speed dV/dt"),
    row!(290, "h_max", 1, Real, Output, M, Rule::None, output!(h_max), "highest altitude so far (apogee once apogee_reached), located by root finding"),
    row!(291, "t_apogee", 1, Real, Output, S, Rule::None, output!(t_apogee), "time of h_max"),
    row!(292, "apogee_reached", 1, Boolean, Output, None, Rule::None, output!(apogee_reached), "the vertical velocity has crossed zero downwards"),
    row!(293, "fuel_used", 1, Real, Output, KG, Rule::None, output!(fuel_used), "propellant burned"),
    row!(294, "fuel_remaining", 1, Real, Output, KG, Rule::None, output!(fuel_remaining), "propellant left"),
    row!(295, "impulse", 1, Real, Output, Some("N.s"), Rule::None, output!(impulse), "total impulse delivered"),
    row!(296, "negative_impulse", 1, Real, Output, Some("N.s"), Rule::None, output!(negative_impulse), "integral of the negative part of the thrust command over the burn (not delivered)"),
    row!(297, "altitude", 1, Real, Output, M, Rule::None, output!(altitude), "altitude above sea level, h0 + h"),
    row!(298, "q_max", 1, Real, Output, Some("Pa"), Rule::None, output!(q_max), "largest dynamic pressure so far"),
    row!(299, "mach_max", 1, Real, Output, None, Rule::None, output!(mach_max), "largest Mach number so far"),
    row!(300, "g_load_max", 1, Real, Output, None, Rule::None, output!(g_load_max), "largest |thrust + aerodynamic force| / (m * 9.80665) so far: what an accelerometer in the payload reads, rail and pad reactions excluded"),
    row!(301, "v_rail", 1, Real, Output, MPS, Rule::None, output!(v_rail), "speed at rail exit (without a rail: at lift-off); 0 before"),
    row!(302, "landed", 1, Boolean, Output, None, Rule::None, output!(landed), "the vehicle has hit the ground (with after_impact = rest it stays there)"),
    row!(303, "dh_max_da0", 1, Real, Output, M_PER_N, Rule::None, output!(dh_max.a0), "d h_max / d a0 with sensitivities on (0 otherwise), valid once apogee_reached"),
    row!(304, "dh_max_da", HARMONICS, Real, Output, M_PER_N, Rule::None, output!(dh_max.a[]), "d h_max / d a[{}] with sensitivities on (0 otherwise), valid once apogee_reached"),
    row!(316, "dh_max_db", HARMONICS, Real, Output, M_PER_N, Rule::None, output!(dh_max.b[]), "d h_max / d b[{}] with sensitivities on (0 otherwise), valid once apogee_reached"),
    row!(328, "dh_max_dtable_F", TABLE_POINTS, Real, Output, M_PER_N, Rule::None, output!(dh_max.table_f[]), "d h_max / d table_F[{}] with sensitivities on (0 otherwise), valid once apogee_reached"),
    row!(392, "dh_max_dCD", 1, Real, Output, M, Rule::None, output!(dh_max.cd), "d h_max / d CD with sensitivities on (0 otherwise; 0 with drag_model = mach_table), valid once apogee_reached"),
    row!(394, "der(downrange)", 1, Real, Local, MPS, Rule::None, output!(der[dynamics::X]), "time derivative of the state downrange"),
    row!(395, "der(h)", 1, Real, Local, MPS, Rule::None, output!(der[dynamics::Z]), "time derivative of the state h"),
    row!(396, "der(vx)", 1, Real, Local, Some("m/s2"), Rule::None, output!(der[dynamics::VX]), "time derivative of the state vx"),
    row!(397, "der(vz)", 1, Real, Local, Some("m/s2"), Rule::None, output!(der[dynamics::VZ]), "time derivative of the state vz"),
    row!(398, "der(m)", 1, Real, Local, Some("kg/s"), Rule::None, output!(der[dynamics::M]), "time derivative of the state m (propellant flow)"),
    row!(399, "der(negative_impulse)", 1, Real, Local, N, Rule::None, output!(der[dynamics::NEG_IMPULSE]), "time derivative of the state negative_impulse"),
    row!(400, "t_impact", 1, Real, Output, S, Rule::None, output!(t_impact), "time of ground contact (0 before)"),
    row!(401, "v_impact", 1, Real, Output, MPS, Rule::None, output!(v_impact), "speed at ground contact (0 before)"),
    row!(443, "east", 1, Real, Output, M, Rule::None, output!(east), "distance east of the pad (the landing point once landed)"),
    row!(444, "north", 1, Real, Output, M, Rule::None, output!(north), "distance north of the pad (the landing point once landed)"),
    row!(445, "downrange", 1, Real, Output, M, Rule::None, output!(downrange), "distance along the launch azimuth"),
    row!(446, "crossrange", 1, Real, Output, M, Rule::None, output!(crossrange), "distance to the right of the launch azimuth"),
    row!(447, "vy", 1, Real, Output, MPS, Rule::None, output!(vy), "horizontal velocity to the right of the launch azimuth"),
    row!(448, "der(crossrange)", 1, Real, Local, MPS, Rule::None, output!(der[dynamics::Y]), "time derivative of the state crossrange"),
    row!(449, "der(vy)", 1, Real, Local, Some("m/s2"), Rule::None, output!(der[dynamics::VY]), "time derivative of the state vy"),
    row!(450, "t_deploy", CHUTES, Real, Output, S, Rule::None, output!(t_deploy[]), "deployment time of recovery device {} (0 before)"),
    row!(454, "chutes_deployed", 1, Type::Integer, Output, None, Rule::None, output!(chutes_deployed), "number of recovery devices deployed"),
    row!(455, "apogee_east", 1, Real, Output, M, Rule::None, output!(apogee_east), "distance east of the pad of the highest point so far"),
    row!(456, "apogee_north", 1, Real, Output, M, Rule::None, output!(apogee_north), "distance north of the pad of the highest point so far"),
    row!(457, "dg_load_max_da0", 1, Real, Output, PER_N, Rule::None, output!(dg_load_max.a0), "d g_load_max / d a0 with sensitivities on (0 otherwise)"),
    row!(458, "dg_load_max_da", HARMONICS, Real, Output, PER_N, Rule::None, output!(dg_load_max.a[]), "d g_load_max / d a[{}] with sensitivities on (0 otherwise)"),
    row!(470, "dg_load_max_db", HARMONICS, Real, Output, PER_N, Rule::None, output!(dg_load_max.b[]), "d g_load_max / d b[{}] with sensitivities on (0 otherwise)"),
    row!(482, "dg_load_max_dtable_F", TABLE_POINTS, Real, Output, PER_N, Rule::None, output!(dg_load_max.table_f[]), "d g_load_max / d table_F[{}] with sensitivities on (0 otherwise)"),
    row!(546, "dg_load_max_dCD", 1, Real, Output, None, Rule::None, output!(dg_load_max.cd), "d g_load_max / d CD with sensitivities on (0 otherwise; 0 with drag_model = mach_table)"),
    row!(547, "dq_max_da0", 1, Real, Output, PA_PER_N, Rule::None, output!(dq_max.a0), "d q_max / d a0 with sensitivities on (0 otherwise)"),
    row!(548, "dq_max_da", HARMONICS, Real, Output, PA_PER_N, Rule::None, output!(dq_max.a[]), "d q_max / d a[{}] with sensitivities on (0 otherwise)"),
    row!(560, "dq_max_db", HARMONICS, Real, Output, PA_PER_N, Rule::None, output!(dq_max.b[]), "d q_max / d b[{}] with sensitivities on (0 otherwise)"),
    row!(572, "dq_max_dtable_F", TABLE_POINTS, Real, Output, PA_PER_N, Rule::None, output!(dq_max.table_f[]), "d q_max / d table_F[{}] with sensitivities on (0 otherwise)"),
    row!(636, "dq_max_dCD", 1, Real, Output, Some("Pa"), Rule::None, output!(dq_max.cd), "d q_max / d CD with sensitivities on (0 otherwise; 0 with drag_model = mach_table)"),
];

/// Index of the first scalar of each row, and (last) the number of scalars.
const STARTS: [usize; ROWS + 1] = starts();
const ROWS: usize = VARIABLES.len();

const fn starts() -> [usize; ROWS + 1] {
    let mut out = [0; ROWS + 1];
    let mut i = 0;
    while i < ROWS {
        out[i + 1] = out[i] + VARIABLES[i].len;
        i += 1;
    }
    out
}

/// Number of scalars.
pub const COUNT: usize = STARTS[ROWS];

/// One past the largest value reference.
pub const VR_END: usize = vr_end();

const fn vr_end() -> usize {
    let (mut end, mut i) = (0, 0);
    while i < ROWS {
        let e = VARIABLES[i].vr as usize + VARIABLES[i].len;
        if e > end {
            end = e;
        }
        i += 1;
    }
    end
}

/// No scalar at this value reference.
const NONE: u16 = u16::MAX;

/// The row of each value reference ([`NONE`] where there is none). Built at compile time,
/// which also refuses a table in which two scalars share a value reference.
const ROW_OF_VR: [u16; VR_END] = row_of_vr();

const fn row_of_vr() -> [u16; VR_END] {
    let mut out = [NONE; VR_END];
    let mut i = 0;
    while i < ROWS {
        let mut k = 0;
        while k < VARIABLES[i].len {
            let vr = VARIABLES[i].vr as usize + k;
            assert!(out[vr] == NONE, "two scalars share a value reference");
            out[vr] = i as u16;
            k += 1;
        }
        i += 1;
    }
    out
}

/// Number of scalars that are not outputs (parameters and inputs): what a saved state of
/// the parameters holds.
pub const SETTABLE_COUNT: usize = settable_count();

const fn settable_count() -> usize {
    let (mut n, mut i) = (0, 0);
    while i < ROWS {
        if VARIABLES[i].kind.is_settable() {
            n += VARIABLES[i].len;
        }
        i += 1;
    }
    n
}

/// One scalar: row `var`, element `index` (0 for a scalar row).
#[derive(Clone, Copy, Debug)]
pub struct Scalar {
    pub var: &'static Variable,
    pub index: usize,
    /// Position in the flat list (the model description's order).
    pub position: usize,
}

impl Scalar {
    /// The value reference.
    pub fn vr(&self) -> u32 {
        self.var.vr + self.index as u32
    }

    /// The name: `m0`, or `a[3]` for element 2 of row `a`.
    pub fn name(&self) -> String {
        if self.var.len == 1 {
            self.var.name.to_string()
        } else {
            format!("{}[{}]", self.var.name, self.index + 1)
        }
    }

    pub fn description(&self) -> String {
        self.var
            .description
            .replace("{}", &(self.index + 1).to_string())
    }
}

/// The scalar at a position of the flat list.
pub fn by_position(position: usize) -> Option<Scalar> {
    if position >= COUNT {
        return None;
    }
    let row = STARTS.partition_point(|&s| s <= position) - 1;
    Some(Scalar {
        var: &VARIABLES[row],
        index: position - STARTS[row],
        position,
    })
}

/// The scalar of a value reference.
pub fn by_vr(vr: u32) -> Option<Scalar> {
    let row = *ROW_OF_VR.get(vr as usize)?;
    if row == NONE {
        return None;
    }
    let row = row as usize;
    let index = (vr - VARIABLES[row].vr) as usize;
    Some(Scalar {
        var: &VARIABLES[row],
        index,
        position: STARTS[row] + index,
    })
}

/// The scalar of a name (`m0`, `a[3]`).
pub fn by_name(name: &str) -> Option<Scalar> {
    let (base, index) = match name.strip_suffix(']').and_then(|n| n.split_once('[')) {
        Some((base, k)) => {
            let k: usize = k.parse().ok()?;
            // `a[03]` and `a[+3]` are not names of the table.
            if k == 0 || k.to_string().len() != name.len() - base.len() - 2 {
                return None;
            }
            (base, Some(k - 1))
        }
        None => (name, None),
    };
    let row = VARIABLES.iter().position(|v| v.name == base)?;
    let var = &VARIABLES[row];
    let index = match (index, var.len) {
        (None, 1) => 0,
        (Some(i), len) if len > 1 && i < len => i,
        _ => return None,
    };
    Some(Scalar {
        var,
        index,
        position: STARTS[row] + index,
    })
}

/// Every scalar, in position order.
pub fn scalars() -> impl Iterator<Item = Scalar> {
    (0..COUNT).map(|k| by_position(k).expect("in range"))
}

/// The value of a scalar.
pub fn get(s: Scalar, p: &Params, out: &Outputs) -> Value {
    match s.var.access {
        Access::Param { get, .. } => get(p, s.index),
        Access::Output(get) => get(out, s.index),
    }
}

/// The start value of a scalar: the default parameters' (outputs have none).
pub fn start(s: Scalar) -> Option<Value> {
    match s.var.access {
        Access::Param { get, .. } => Some(get(&Params::default(), s.index)),
        Access::Output(_) => None,
    }
}

/// Check a value against the scalar's rule; the message names the variable and the rule.
pub fn check(s: Scalar, value: Value) -> Result<(), String> {
    let x = value.as_f64();
    // Formatted only for a message: an optimizer sets 25 values per flight.
    let name = || s.name();
    if !x.is_finite() {
        let name = name();
        return Err(format!(
            "{name} = {x} is not allowed: it must be a finite number"
        ));
    }
    if let Type::Enumeration(e) = s.var.ty {
        if x.fract() != 0.0 || e.item(x as i32).is_none() {
            let items: Vec<String> = e
                .items
                .iter()
                .map(|i| format!("{} ({})", i.value, i.name))
                .collect();
            let name = name();
            return Err(format!(
                "{name} = {} is not one of {}",
                num(x),
                items.join(", ")
            ));
        }
    }
    if let Rule::Range {
        min,
        max,
        above_min,
    } = s.var.rule
    {
        let low_ok = if above_min { x > min } else { x >= min };
        if !low_ok || x > max {
            let lower = if above_min { "<" } else { "<=" };
            let unit = s.var.unit.map(|u| format!(" {u}")).unwrap_or_default();
            let name = name();
            return Err(format!(
                "{name} = {}{unit} is out of range: it must satisfy {min} {lower} {name} <= {max}",
                num(x),
            ));
        }
    }
    Ok(())
}

/// Set a parameter or input after checking its rule. Outputs cannot be set.
pub fn set(s: Scalar, p: &mut Params, value: Value) -> Result<(), String> {
    check(s, value)?;
    match s.var.access {
        Access::Param { set, .. } => set(p, s.index, value),
        Access::Output(_) => Err(format!(
            "{} is computed by the model and cannot be set",
            s.name()
        )),
    }
}

impl<T: Enumerated> Field for T {
    fn value(&self) -> Value {
        Value::Integer(self.to_i32())
    }
    fn from_value(v: Value) -> Result<Self, String> {
        let x = v.as_f64() as i32;
        T::from_i32(x).ok_or_else(|| format!("{x} is not an item of {}", T::TYPE.name))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_found_again() {
        let names: Vec<String> = scalars().map(|s| s.name()).collect();
        for (i, n) in names.iter().enumerate() {
            assert!(!names[..i].contains(n), "{n} twice");
            assert_eq!(by_name(n).unwrap().position, i, "{n}");
        }
        assert_eq!(by_name("a[12]").unwrap().name(), "a[12]");
        assert_eq!(by_name("table_F[64]").unwrap().index, 63);
        for bad in [
            "a[0]", "a[13]", "a", "m0[1]", "a[03]", "a[+3]", "nope", "a[x]",
        ] {
            assert!(by_name(bad).is_none(), "{bad}");
        }
    }

    /// Hosts save set-ups by value reference: every published one stays what it was.
    #[test]
    fn published_value_references_never_change() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../modelDescription/value_references.csv"
        );
        let list = std::fs::read_to_string(path).expect("modelDescription/value_references.csv");
        let mut published = 0;
        for line in list.lines().skip(1) {
            let (name, vr) = line.split_once(',').expect("name,valueReference");
            let vr: u32 = vr.parse().expect("a number");
            let s = by_name(name).unwrap_or_else(|| panic!("{name} was published and is gone"));
            assert_eq!(s.vr(), vr, "{name} was published with value reference {vr}");
            assert_eq!(by_vr(vr).unwrap().name(), name);
            published += 1;
        }
        assert!(
            published >= 393,
            "the list holds the 393 scalars of the first FMU"
        );
        for s in scalars() {
            assert_eq!(by_vr(s.vr()).unwrap().position, s.position, "{}", s.name());
        }
        assert!(by_vr(VR_END as u32).is_none());
    }

    #[test]
    fn every_start_value_obeys_its_own_rule() {
        for s in scalars() {
            if let Some(value) = start(s) {
                check(s, value).unwrap_or_else(|e| panic!("start of {}: {e}", s.name()));
            }
        }
    }

    #[test]
    fn set_then_get_round_trips_for_every_parameter() {
        let out = {
            let p = Params::default();
            crate::Flight::new(&p).outputs(&p)
        };
        for s in scalars().filter(|s| s.var.kind.is_settable()) {
            let mut p = Params::default();
            let value = match s.var.ty {
                Type::Real => Value::Real(match s.var.rule {
                    Rule::Range { min, max, .. } => 0.5 * (min + max.min(min + 2.0)),
                    Rule::None => 1.5,
                }),
                Type::Integer => Value::Integer(2),
                Type::Enumeration(e) => Value::Integer(e.items[1].value),
                Type::Boolean => Value::Boolean(true),
            };
            set(s, &mut p, value).unwrap();
            assert_eq!(get(s, &p, &out), value, "{}", s.name());
        }
    }

    #[test]
    fn bad_values_are_refused_with_the_name_and_the_rule() {
        let mut p = Params::default();
        let e = set(by_name("Isp").unwrap(), &mut p, Value::Real(0.0)).unwrap_err();
        assert!(e.contains("Isp") && e.contains("0 < Isp"), "{e}");
        let e = set(by_name("m0").unwrap(), &mut p, Value::Real(f64::NAN)).unwrap_err();
        assert!(e.contains("m0") && e.contains("finite"), "{e}");
        let e = set(by_name("table_n").unwrap(), &mut p, Value::Integer(65)).unwrap_err();
        assert!(e.contains("table_n") && e.contains("64"), "{e}");
        let e = set(by_name("thrust_model").unwrap(), &mut p, Value::Integer(4)).unwrap_err();
        assert!(e.contains("thrust_model") && e.contains("3 (input)"), "{e}");
        assert_eq!(p, Params::default(), "a refused value changes nothing");
    }
}

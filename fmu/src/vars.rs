//! The one table of the FMU's variables. Everything a host sees comes from here: the value
//! reference is the row's index, the start value is the default `Params`' value, the rule
//! gives both the check on set and the XML's min/max. `fmi2` dispatches get/set through
//! [`get`] and [`set`]; `model_description` writes the XML from [`variables`]; the GUID is a
//! hash of that XML.

use std::f64::consts::PI;
use std::ptr::null_mut;
use std::sync::atomic::{AtomicPtr, Ordering};

use crate::model::params::{Params, ThrustModel, HARMONICS, TABLE_POINTS};
use crate::model::Outputs;

/// FMI 2.0 base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    /// Read and written through the Integer functions.
    Enumeration,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialization only.
    Fixed,
    /// May also change between communication steps; takes effect from the current time.
    Tunable,
    Discrete,
    Continuous,
}

/// What a value must satisfy; also written to the XML as min/max.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rule {
    /// Any value (Booleans, outputs).
    None,
    /// min <= value <= max; with `above_min`, min < value.
    Range { min: f64, max: f64, above_min: bool },
}

const fn range(min: f64, max: f64) -> Rule {
    Rule::Range {
        min,
        max,
        above_min: false,
    }
}

const fn positive(max: f64) -> Rule {
    Rule::Range {
        min: 0.0,
        max,
        above_min: true,
    }
}

/// Which quantity a row stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Var {
    M0,
    MFuel,
    Isp,
    TBurn,
    SRef,
    D,
    L,
    Cd,
    Cl,
    AlphaT,
    G,
    Gamma0,
    V0,
    RailLength,
    SkinFriction,
    Geopotential,
    EndAtApogee,
    RelTol,
    ThrustModel,
    A0,
    /// a[i + 1]
    A(usize),
    /// b[i + 1]
    B(usize),
    Omega,
    TableN,
    /// table_t[i + 1]
    TableT(usize),
    /// table_F[i + 1]
    TableF(usize),
    FIn,
    Out(Out),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Out {
    H,
    R,
    V,
    Gamma,
    Vx,
    Vz,
    M,
    F,
    D,
    Q,
    Rho,
    Mach,
    Accel,
    HMax,
    TApogee,
    ApogeeReached,
    FuelUsed,
    FuelRemaining,
    Impulse,
    NegativeImpulse,
}

/// One row of the table.
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub var: Var,
    pub ty: Type,
    pub causality: Causality,
    pub variability: Variability,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub rule: Rule,
    pub description: String,
}

impl Variable {
    pub fn value_reference(&self) -> u32 {
        variables()
            .iter()
            .position(|v| v.var == self.var)
            .expect("a row of the table") as u32
    }
}

/// A value of any of the FMI types.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    fn as_f64(self) -> f64 {
        match self {
            Value::Real(v) => v,
            Value::Integer(v) => v as f64,
            Value::Boolean(v) => v as i32 as f64,
        }
    }
}

/// The units the table uses, with their SI base-unit exponents (kg, m, s, rad), for the XML.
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
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
];

/// Display units: (unit, display unit, factor from unit to display unit).
pub const DISPLAY_UNITS: &[(&str, &str, f64)] = &[("rad", "deg", 180.0 / PI)];

/// The enumeration type of `thrust_model`: (item name, value, description).
pub const THRUST_MODELS: &[(&str, ThrustModel, &str)] = &[
    (
        "fourier",
        ThrustModel::Fourier,
        "Fourier series a0 + sum a[i] cos(i omega t) + b[i] sin(i omega t) (paper eq. 2.1)",
    ),
    (
        "table",
        ThrustModel::Table,
        "linear interpolation of table_t, table_F; zero outside the table",
    ),
    ("input", ThrustModel::Input, "the input F_in"),
];

/// The table, built on first use. Not a `LazyLock`: the statics of a shared library are
/// not dropped when the host unloads it (dlclose; fmpy does that after every simulate_fmu),
/// so a lazily built table was lost with every load (about 78 KB, valgrind "definitely
/// lost"). `fmi2::api` frees it when the library is unloaded ([`free_table`]).
static TABLE: AtomicPtr<Vec<Variable>> = AtomicPtr::new(null_mut());

/// Every variable, in value-reference order.
pub fn variables() -> &'static [Variable] {
    let p = TABLE.load(Ordering::Acquire);
    if !p.is_null() {
        // SAFETY: set once from Box::into_raw below, freed only by `free_table`.
        return unsafe { &*p };
    }
    let new = Box::into_raw(Box::new(build_table()));
    match TABLE.compare_exchange(null_mut(), new, Ordering::AcqRel, Ordering::Acquire) {
        // SAFETY: as above.
        Ok(_) => unsafe { &*new },
        Err(built) => {
            // Another thread was first; ours was never shared.
            drop(unsafe { Box::from_raw(new) });
            unsafe { &*built }
        }
    }
}

/// Free the table (a later [`variables`] builds it again).
///
/// # Safety
/// No reference obtained from [`variables`] (or the functions that return table rows) may be
/// used after this call: for the library's unload, when no FMU function is running.
pub unsafe fn free_table() {
    let p = TABLE.swap(null_mut(), Ordering::AcqRel);
    if !p.is_null() {
        drop(Box::from_raw(p));
    }
}

/// The row of a value reference.
pub fn by_value_reference(vr: u32) -> Option<&'static Variable> {
    variables().get(vr as usize)
}

/// The row of a name.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    variables().iter().find(|v| v.name == name)
}

fn build_table() -> Vec<Variable> {
    use Causality::*;
    use Type::*;
    use Variability::*;
    let mut t = Vec::new();
    let mut row = |name: &str,
                   var: Var,
                   ty: Type,
                   variability: Variability,
                   unit: Option<&'static str>,
                   rule: Rule,
                   description: &str| {
        let causality = match var {
            Var::FIn => Input,
            Var::Out(_) => Output,
            _ => Parameter,
        };
        t.push(Variable {
            name: name.to_string(),
            var,
            ty,
            causality,
            variability,
            unit,
            display_unit: (unit == Some("rad")).then_some("deg"),
            rule,
            description: description.to_string(),
        });
    };
    let kg = Some("kg");
    let m = Some("m");
    let s = Some("s");
    let n = Some("N");
    let rad = Some("rad");
    let big = 1e9; // thrust coefficients: far beyond any motor, far below overflow
    row(
        "m0",
        Var::M0,
        Real,
        Fixed,
        kg,
        positive(1e7),
        "lift-off mass (with propellant)",
    );
    row(
        "m_fuel",
        Var::MFuel,
        Real,
        Tunable,
        kg,
        range(0.0, 1e7),
        "propellant mass; must be less than m0",
    );
    row(
        "Isp",
        Var::Isp,
        Real,
        Tunable,
        s,
        positive(1e5),
        "specific impulse; mdot = F / (g Isp)",
    );
    row(
        "t_burn",
        Var::TBurn,
        Real,
        Tunable,
        s,
        positive(1e5),
        "burn window: thrust acts for 0 <= t < t_burn while propellant remains",
    );
    row(
        "S_ref",
        Var::SRef,
        Real,
        Tunable,
        Some("m2"),
        range(0.0, 1e3),
        "aerodynamic reference area",
    );
    row(
        "d",
        Var::D,
        Real,
        Tunable,
        m,
        positive(1e3),
        "body diameter (skin-friction wetted area pi d L)",
    );
    row(
        "L",
        Var::L,
        Real,
        Tunable,
        m,
        positive(1e3),
        "body length (skin-friction Reynolds number)",
    );
    row(
        "CD",
        Var::Cd,
        Real,
        Tunable,
        None,
        range(0.0, 1e3),
        "drag coefficient, D = q S_ref CD",
    );
    row(
        "CL",
        Var::Cl,
        Real,
        Tunable,
        None,
        range(-1e3, 1e3),
        "lift coefficient, L = q S_ref CL",
    );
    row(
        "alpha_T",
        Var::AlphaT,
        Real,
        Tunable,
        rad,
        range(-PI / 2.0, PI / 2.0),
        "thrust angle to the velocity vector",
    );
    row(
        "g",
        Var::G,
        Real,
        Tunable,
        Some("m/s2"),
        positive(1e3),
        "gravity (constant), also in mdot = F / (g Isp)",
    );
    row(
        "gamma0",
        Var::Gamma0,
        Real,
        Fixed,
        rad,
        range(0.0, PI),
        "launch flight-path angle",
    );
    row(
        "V0",
        Var::V0,
        Real,
        Fixed,
        Some("m/s"),
        range(0.0, 1e4),
        "speed at lift-off (the paper's small start value)",
    );
    row(
        "rail_length",
        Var::RailLength,
        Real,
        Fixed,
        m,
        range(0.0, 1e4),
        "launch rail length; 0 for none",
    );
    row(
        "skin_friction",
        Var::SkinFriction,
        Boolean,
        Tunable,
        None,
        Rule::None,
        "add skin-friction drag (paper eq. 2.8 to 2.10)",
    );
    row("geopotential", Var::Geopotential, Boolean, Tunable, None, Rule::None, "convert geometric altitude to geopotential before the ISA (as JSBSim); false: altitude enters the ISA as geopotential (as MATLAB atmosisa)");
    row("end_at_apogee", Var::EndAtApogee, Boolean, Tunable, None, Rule::None, "end the flight at apogee (doStep returns fmi2Discard and fmi2Terminated is true, as at ground impact)");
    row(
        "rel_tol",
        Var::RelTol,
        Real,
        Tunable,
        None,
        range(1e-14, 1e-2),
        "integrator relative tolerance when fmi2SetupExperiment defines none",
    );
    row(
        "thrust_model",
        Var::ThrustModel,
        Enumeration,
        Fixed,
        None,
        range(1.0, 3.0),
        "how the thrust is given",
    );
    row(
        "a0",
        Var::A0,
        Real,
        Tunable,
        n,
        range(-big, big),
        "Fourier constant term (default: the neutral thrust m_fuel g Isp / t_burn of Table 1)",
    );
    for i in 0..HARMONICS {
        row(
            &format!("a[{}]", i + 1),
            Var::A(i),
            Real,
            Tunable,
            n,
            range(-big, big),
            &format!("Fourier cosine coefficient of harmonic {}", i + 1),
        );
    }
    for i in 0..HARMONICS {
        row(
            &format!("b[{}]", i + 1),
            Var::B(i),
            Real,
            Tunable,
            n,
            range(-big, big),
            &format!("Fourier sine coefficient of harmonic {}", i + 1),
        );
    }
    row(
        "omega",
        Var::Omega,
        Real,
        Tunable,
        Some("rad/s"),
        range(0.0, 1e6),
        "Fourier fundamental frequency (default 2 pi / t_burn of Table 1)",
    );
    row(
        "table_n",
        Var::TableN,
        Integer,
        Tunable,
        None,
        range(2.0, TABLE_POINTS as f64),
        "number of thrust table points in use",
    );
    for i in 0..TABLE_POINTS {
        row(
            &format!("table_t[{}]", i + 1),
            Var::TableT(i),
            Real,
            Tunable,
            s,
            range(0.0, 1e5),
            &format!(
                "thrust table time {}; increasing over the first table_n points",
                i + 1
            ),
        );
    }
    for i in 0..TABLE_POINTS {
        row(
            &format!("table_F[{}]", i + 1),
            Var::TableF(i),
            Real,
            Tunable,
            n,
            range(0.0, big),
            &format!("thrust table value {}", i + 1),
        );
    }
    row(
        "F_in",
        Var::FIn,
        Real,
        Continuous,
        n,
        range(-big, big),
        "thrust input for thrust_model = input; negative values deliver no thrust",
    );
    let outputs: [(&str, Out, Type, Option<&'static str>, &str); 20] = [
        ("h", Out::H, Real, m, "altitude"),
        ("r", Out::R, Real, m, "downrange distance"),
        ("V", Out::V, Real, Some("m/s"), "speed"),
        ("gamma", Out::Gamma, Real, rad, "flight-path angle"),
        ("vx", Out::Vx, Real, Some("m/s"), "horizontal velocity"),
        ("vz", Out::Vz, Real, Some("m/s"), "vertical velocity"),
        ("m", Out::M, Real, kg, "mass"),
        ("F", Out::F, Real, n, "delivered thrust"),
        ("D", Out::D, Real, n, "drag"),
        ("q", Out::Q, Real, Some("Pa"), "dynamic pressure"),
        ("rho", Out::Rho, Real, Some("kg/m3"), "air density"),
        ("mach", Out::Mach, Real, None, "Mach number"),
        (
            "accel",
            Out::Accel,
            Real,
            Some("m/s2"),
            "rate of change of speed dV/dt",
        ),
        (
            "h_max",
            Out::HMax,
            Real,
            m,
            "highest altitude so far (apogee once apogee_reached), located by root finding",
        ),
        ("t_apogee", Out::TApogee, Real, s, "time of h_max"),
        (
            "apogee_reached",
            Out::ApogeeReached,
            Boolean,
            None,
            "the vertical velocity has crossed zero downwards",
        ),
        ("fuel_used", Out::FuelUsed, Real, kg, "propellant burned"),
        (
            "fuel_remaining",
            Out::FuelRemaining,
            Real,
            kg,
            "propellant left",
        ),
        (
            "impulse",
            Out::Impulse,
            Real,
            Some("N.s"),
            "total impulse delivered",
        ),
        (
            "negative_impulse",
            Out::NegativeImpulse,
            Real,
            Some("N.s"),
            "integral of the negative part of the thrust command over the burn (not delivered)",
        ),
    ];
    for (name, out, ty, unit, description) in outputs {
        let variability = if ty == Real { Continuous } else { Discrete };
        row(
            name,
            Var::Out(out),
            ty,
            variability,
            unit,
            Rule::None,
            description,
        );
    }
    t
}

/// The value of a variable.
pub fn get(var: Var, p: &Params, out: &Outputs) -> Value {
    use Value::*;
    match var {
        Var::M0 => Real(p.m0),
        Var::MFuel => Real(p.m_fuel),
        Var::Isp => Real(p.isp),
        Var::TBurn => Real(p.t_burn),
        Var::SRef => Real(p.s_ref),
        Var::D => Real(p.d),
        Var::L => Real(p.l),
        Var::Cd => Real(p.cd),
        Var::Cl => Real(p.cl),
        Var::AlphaT => Real(p.alpha_t),
        Var::G => Real(p.g),
        Var::Gamma0 => Real(p.gamma0),
        Var::V0 => Real(p.v0),
        Var::RailLength => Real(p.rail_length),
        Var::SkinFriction => Boolean(p.skin_friction),
        Var::Geopotential => Boolean(p.geopotential),
        Var::EndAtApogee => Boolean(p.end_at_apogee),
        Var::RelTol => Real(p.rel_tol),
        Var::ThrustModel => Integer(p.thrust_model as i32),
        Var::A0 => Real(p.a0),
        Var::A(i) => Real(p.a[i]),
        Var::B(i) => Real(p.b[i]),
        Var::Omega => Real(p.omega),
        Var::TableN => Integer(p.table_n),
        Var::TableT(i) => Real(p.table_t[i]),
        Var::TableF(i) => Real(p.table_f[i]),
        Var::FIn => Real(p.f_in),
        Var::Out(o) => match o {
            Out::H => Real(out.h),
            Out::R => Real(out.r),
            Out::V => Real(out.v),
            Out::Gamma => Real(out.gamma),
            Out::Vx => Real(out.vx),
            Out::Vz => Real(out.vz),
            Out::M => Real(out.m),
            Out::F => Real(out.f),
            Out::D => Real(out.d),
            Out::Q => Real(out.q),
            Out::Rho => Real(out.rho),
            Out::Mach => Real(out.mach),
            Out::Accel => Real(out.accel),
            Out::HMax => Real(out.h_max),
            Out::TApogee => Real(out.t_apogee),
            Out::ApogeeReached => Boolean(out.apogee_reached),
            Out::FuelUsed => Real(out.fuel_used),
            Out::FuelRemaining => Real(out.fuel_remaining),
            Out::Impulse => Real(out.impulse),
            Out::NegativeImpulse => Real(out.negative_impulse),
        },
    }
}

/// The start value of a variable (outputs have none).
pub fn start(v: &Variable) -> Option<Value> {
    if v.causality == Causality::Output {
        return None;
    }
    let p = Params::default();
    let out = crate::model::Flight::new(&p).outputs(&p);
    Some(get(v.var, &p, &out))
}

/// A number for a message: plain where that is short, else in exponent form (`{}` writes
/// 1e300 with 301 digits).
pub fn num(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && a.is_finite() && !(1e-4..1e15).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// Check a value against the variable's rule; the message names the variable and the rule.
pub fn check(v: &Variable, value: Value) -> Result<(), String> {
    let x = value.as_f64();
    if !x.is_finite() {
        return Err(format!(
            "{} = {x} is not allowed: it must be a finite number",
            v.name
        ));
    }
    if let Rule::Range {
        min,
        max,
        above_min,
    } = v.rule
    {
        let low_ok = if above_min { x > min } else { x >= min };
        if !low_ok || x > max {
            let lower = if above_min { "<" } else { "<=" };
            let unit = v.unit.map(|u| format!(" {u}")).unwrap_or_default();
            return Err(format!(
                "{} = {}{unit} is out of range: it must satisfy {min} {lower} {} <= {max}",
                v.name,
                num(x),
                v.name
            ));
        }
    }
    Ok(())
}

/// Set a parameter or input after checking its rule. Outputs cannot be set.
pub fn set(v: &Variable, p: &mut Params, value: Value) -> Result<(), String> {
    check(v, value)?;
    let x = value.as_f64();
    let flag = x != 0.0;
    match v.var {
        Var::M0 => p.m0 = x,
        Var::MFuel => p.m_fuel = x,
        Var::Isp => p.isp = x,
        Var::TBurn => p.t_burn = x,
        Var::SRef => p.s_ref = x,
        Var::D => p.d = x,
        Var::L => p.l = x,
        Var::Cd => p.cd = x,
        Var::Cl => p.cl = x,
        Var::AlphaT => p.alpha_t = x,
        Var::G => p.g = x,
        Var::Gamma0 => p.gamma0 = x,
        Var::V0 => p.v0 = x,
        Var::RailLength => p.rail_length = x,
        Var::SkinFriction => p.skin_friction = flag,
        Var::Geopotential => p.geopotential = flag,
        Var::EndAtApogee => p.end_at_apogee = flag,
        Var::RelTol => p.rel_tol = x,
        Var::ThrustModel => {
            p.thrust_model = ThrustModel::from_i32(x as i32).ok_or_else(|| {
                format!("thrust_model = {x} is not one of 1 (fourier), 2 (table), 3 (input)")
            })?
        }
        Var::A0 => p.a0 = x,
        Var::A(i) => p.a[i] = x,
        Var::B(i) => p.b[i] = x,
        Var::Omega => p.omega = x,
        Var::TableN => p.table_n = x as i32,
        Var::TableT(i) => p.table_t[i] = x,
        Var::TableF(i) => p.table_f[i] = x,
        Var::FIn => p.f_in = x,
        Var::Out(_) => return Err(format!("{} is an output and cannot be set", v.name)),
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_structured() {
        let vars = variables();
        for (i, v) in vars.iter().enumerate() {
            assert!(vars[..i].iter().all(|w| w.name != v.name), "{}", v.name);
            assert_eq!(by_name(&v.name).unwrap().var, v.var);
            assert_eq!(v.value_reference() as usize, i);
        }
        assert_eq!(by_name("a[12]").unwrap().var, Var::A(11));
        assert_eq!(by_name("table_F[64]").unwrap().var, Var::TableF(63));
    }

    #[test]
    fn every_start_value_obeys_its_own_rule() {
        for v in variables() {
            if let Some(value) = start(v) {
                check(v, value).unwrap_or_else(|e| panic!("start of {}: {e}", v.name));
            }
        }
    }

    #[test]
    fn set_then_get_round_trips_for_every_parameter() {
        let out = {
            let p = Params::default();
            crate::model::Flight::new(&p).outputs(&p)
        };
        for v in variables()
            .iter()
            .filter(|v| v.causality != Causality::Output)
        {
            let mut p = Params::default();
            let value = match v.ty {
                Type::Real => Value::Real(match v.rule {
                    Rule::Range { min, max, .. } => 0.5 * (min + max.min(min + 2.0)),
                    Rule::None => 1.5,
                }),
                Type::Integer | Type::Enumeration => Value::Integer(2),
                Type::Boolean => Value::Boolean(true),
            };
            set(v, &mut p, value).unwrap();
            assert_eq!(get(v.var, &p, &out), value, "{}", v.name);
        }
    }

    #[test]
    fn bad_values_are_refused_with_the_name_and_the_rule() {
        let mut p = Params::default();
        let isp = by_name("Isp").unwrap();
        let e = set(isp, &mut p, Value::Real(0.0)).unwrap_err();
        assert!(e.contains("Isp") && e.contains("0 < Isp"), "{e}");
        let e = set(by_name("m0").unwrap(), &mut p, Value::Real(f64::NAN)).unwrap_err();
        assert!(e.contains("m0") && e.contains("finite"), "{e}");
        let e = set(by_name("table_n").unwrap(), &mut p, Value::Integer(65)).unwrap_err();
        assert!(e.contains("table_n") && e.contains("64"), "{e}");
        assert_eq!(p, Params::default(), "a refused value changes nothing");
    }
}

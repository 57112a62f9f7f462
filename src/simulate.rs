//! One curve flown through the FMU (`apogee simulate`): the FMU set-up of a table or a
//! Fourier series, the launch rail a slow motor needs, the report and its JSON, and the same
//! CSV and plots as `optimize --out`.

use std::fmt::Write as _;
use std::path::Path;

use crate::curves::{self, Curve, FourierSeries, SeriesRequest};
use crate::flight::{End, FlightSummary, Flyer, Sample, Touchdown, TOUCHDOWN};
use crate::fmu::{Fmu, Sizes};
use crate::formulation::{table_model, Vehicle};
use crate::impulse;
use crate::output::{self, create_dir, curves_csv, trajectories_csv, with_cutoff};
use crate::plot::{self, Run, Series};
use crate::variables::Value;
use crate::vehicle::Motor;

/// A curve ready to fly: its FMU set-up and what to report and plot about it.
#[derive(Clone, Debug)]
pub struct Flight {
    pub label: String,
    /// FMU parameters of the thrust model (thrust_model, table or series, t_burn).
    pub setup: Vec<(String, Value)>,
    /// The commanded thrust, finely sampled over the burn window.
    pub thrust: Vec<(f64, f64)>,
    /// Delivered impulse over the burn window and the negative part not delivered, N s.
    pub impulse: (f64, f64),
    /// The curve as thrust_curves.csv gives it: the table flown, or the series sampled.
    pub listed: Vec<(f64, f64)>,
    /// The original of a resampled table, with its label.
    pub original: Option<(String, Vec<(f64, f64)>)>,
    pub t_burn: f64,
    /// What the set-up did that the user should know (standard output, before the report).
    pub notes: Vec<String>,
}

/// A table curve, resampled to the FMU's table size if longer, with t_burn its last time
/// unless given.
pub fn table_flight(
    curve: Curve,
    t_burn: Option<f64>,
    vehicle: &Vehicle,
    sizes: Sizes,
) -> Result<Flight, String> {
    let Curve {
        name: label,
        points: file,
        eng,
    } = curve;
    // Steps (two points at one time) as the FMU's table holds them.
    let file = curves::flyable(&file);
    let (n, max) = (file.len(), sizes.table_points);
    let mut notes = Vec::new();
    if let Some(h) = &eng {
        notes.push(format!(
            "motor {} ({}), {n} points; flying m_fuel = {} kg, Isp = {:.2} s",
            h.name, h.manufacturer, vehicle.m_fuel, vehicle.isp
        ));
    }
    let points = curves::fit_table(&file, max);
    let mut original = None;
    if points.len() < n {
        let (i0, i1) = (curves::impulse(&file), curves::impulse(&points));
        notes.push(format!(
            "note: the curve has {n} points and the FMU's table holds {max}: resampled to \
             {max} points, least-squares values at {max} of its times (impulse {i0:.3} -> \
             {i1:.3} N s, {:+.5} %)",
            100.0 * (i1 / i0 - 1.0)
        ));
        original = Some((format!("{label} (file: {n} points)"), file));
    }
    let t_burn = t_burn.unwrap_or(points[points.len() - 1].0);
    let mut setup = table_model(points.len());
    setup.push(("t_burn".into(), t_burn.into()));
    for (k, (t, f)) in points.iter().enumerate() {
        setup.push((format!("table_t[{}]", k + 1), (*t).into()));
        setup.push((format!("table_F[{}]", k + 1), (*f).into()));
    }
    let thrust = impulse::table_samples(&points, t_burn);
    Ok(Flight {
        label,
        setup,
        impulse: impulse::delivered(&thrust),
        thrust,
        listed: points,
        original,
        t_burn,
        notes,
    })
}

/// The series of `request`, with the harmonics it does not give set to zero.
pub fn series_flight(
    request: &SeriesRequest,
    vehicle: &Vehicle,
    sizes: Sizes,
) -> Result<Flight, String> {
    let t_burn = request.t_burn.unwrap_or(vehicle.t_burn);
    let series = FourierSeries {
        a0: request.a0.unwrap_or(vehicle.impulse() / t_burn),
        a: request.a.clone(),
        b: request.b.clone(),
        omega: request.omega.unwrap_or(2.0 * std::f64::consts::PI / t_burn),
    };
    let max = sizes.harmonics;
    if series.harmonics() > max {
        return Err(format!(
            "{} harmonics given; the FMU's series holds {max}",
            series.harmonics()
        ));
    }
    let mut setup = vec![
        ("thrust_model".to_string(), Value::item("fourier")),
        ("t_burn".to_string(), t_burn.into()),
    ];
    setup.extend(series.parameters().into_iter().map(|(n, v)| (n, v.into())));
    // Harmonics not given are zero (the FMU's defaults are too, but say so).
    for (name, given) in [("a", series.a.len()), ("b", series.b.len())] {
        setup.extend((given..max).map(|i| (format!("{name}[{}]", i + 1), 0.0.into())));
    }
    let label = match (series.harmonics(), request.a0) {
        (0, None) => "neutral".to_string(),
        (0, Some(a0)) => format!("constant {a0} N"),
        (n, _) => format!("Fourier series ({n} harmonics)"),
    };
    let thrust = impulse::sample(|t| series.eval(t), t_burn);
    Ok(Flight {
        label,
        setup,
        impulse: impulse::series(&series, t_burn),
        listed: thrust.iter().copied().step_by(10).collect(),
        thrust,
        original: None,
        t_burn,
        notes: Vec::new(),
    })
}

/// The launch rail simulate uses when the thrust at ignition cannot lift the vehicle, m.
pub const DEFAULT_RAIL: f64 = 1.0;

/// DEFAULT_RAIL, and a note saying so, when the curve starts at or below the weight. Without
/// a rail such a curve lifts off at thrust = weight with the tiny launch speed V0, and the
/// 3-DOF gravity turn tips it over at once.
pub fn launch_rail(flight: &Flight, vehicle: &Vehicle) -> Option<(f64, String)> {
    let weight = vehicle.m0 * vehicle.g;
    let f0 = flight.thrust.first().map_or(0.0, |p| p.1);
    (f0 <= weight).then(|| {
        let note = format!(
            "note: the thrust at ignition ({f0:.1} N) does not exceed the weight ({weight:.1} N): \
             flying from a {DEFAULT_RAIL} m launch rail (--rail-length to change, 0 for none)"
        );
        (DEFAULT_RAIL, note)
    })
}

impl Flight {
    /// The FMU set-up of this curve's flight (the vehicle's goes around it,
    /// `vehicle::Resolved::setup`): the thrust model, the flight to the ground (for the
    /// impact), and the rail if given.
    pub fn fmu_setup(&self, rail_length: Option<f64>) -> Vec<(String, Value)> {
        let mut setup = self.setup.clone();
        setup.push(("end_at_apogee".into(), false.into()));
        if let Some(rail) = rail_length {
            setup.push(("rail_length".into(), rail.into()));
        }
        setup
    }
}

/// Propellant mismatch beyond which simulate warns, kg (the optimizer's fuel tolerance).
const FUEL_TOLERANCE_KG: f64 = 1e-6;

/// The report on standard output: the curve, the flight, and warnings about the propellant.
pub fn report(flight: &Flight, vehicle: &Vehicle, s: &FlightSummary) -> String {
    let (impulse, negative) = flight.impulse;
    let fuel = vehicle.impulse();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "curve      {}; burn window {:.3} s",
        flight.label, flight.t_burn
    );
    let _ = writeln!(
        out,
        "impulse    {impulse:.3} N s (m_fuel g Isp = {fuel:.3} N s)"
    );
    let _ = writeln!(out, "apogee     {:.3} m", s.apogee_m);
    let _ = writeln!(out, "t_apogee   {:.3} s", s.t_apogee_s);
    let _ = writeln!(
        out,
        "fuel used  {:.6} kg of {} kg",
        s.fuel_used_kg, vehicle.m_fuel
    );
    let excess = impulse - fuel;
    let (kg, pct) = (excess / (vehicle.g0 * vehicle.isp), 100.0 * excess / fuel);
    if kg > FUEL_TOLERANCE_KG {
        let _ = writeln!(
            out,
            "warning: the curve's impulse exceeds m_fuel g Isp by {excess:.3} N s ({kg:.6} kg of \
             propellant, {pct:.4} %): the propellant runs out at t = {:.3} s, before the curve ends",
            impulse::burnout(&flight.thrust, fuel)
        );
    } else if kg < -FUEL_TOLERANCE_KG {
        let _ = writeln!(
            out,
            "warning: the curve's impulse falls short of m_fuel g Isp by {:.3} N s ({:.4} %): \
             {:.6} kg of propellant is carried unburned",
            -excess,
            -pct,
            vehicle.m_fuel - s.fuel_used_kg
        );
    }
    if s.apogee_m < 1.0 {
        let _ = writeln!(
            out,
            "warning: the rocket never climbed: the flight ended at t = {:.3} s (a curve that \
             starts at the weight needs a launch rail: --rail-length)",
            s.t_end_s
        );
    }
    if negative > 1e-6 {
        let _ = writeln!(
            out,
            "warning: the curve is negative in places: {negative:.3} N s not delivered"
        );
    }
    out
}

/// The flight summary as `--json` writes it, with the landing's fields.
pub fn json(
    flight: &Flight,
    vehicle: &Vehicle,
    s: &FlightSummary,
    landing: Option<&Landing>,
) -> serde_json::Value {
    let (impulse, negative) = flight.impulse;
    let impact = (s.end == End::Impact).then_some(s.t_end_s);
    let mut j = serde_json::json!({
        "curve": flight.label,
        "t_burn_s": flight.t_burn,
        "impulse_ns": impulse,
        "negative_impulse_ns": negative,
        "fuel_impulse_ns": vehicle.impulse(),
        "m_fuel_kg": vehicle.m_fuel,
        "apogee_m": s.apogee_m,
        "t_apogee_s": s.t_apogee_s,
        "fuel_kg": s.fuel_used_kg,
        "m0_kg": vehicle.m0,
        "isp_s": vehicle.isp,
        "impact_range_m": impact.map(|_| s.r_end_m),
        "t_impact_s": impact,
        "q_max_pa": s.q_max_pa,
        "mach_max": s.mach_max,
        "g_load_max": s.g_load_max,
        "v_rail_ms": s.v_rail_ms,
    });
    if let Some(map) = j.as_object_mut() {
        map.extend(landing_json(landing));
    }
    j
}

/// A recovery device's deployment.
#[derive(Clone, Debug, PartialEq)]
pub struct Deployment {
    /// The device's number k (the FMU's `chute_*[k]`, the vehicle file's k-th
    /// `[[recovery]]`).
    pub device: usize,
    pub name: String,
    /// The FMU's `t_deploy[k]`, s.
    pub t_s: f64,
    /// Height above the pad and speed at that moment, from the FMU's own log line of the
    /// event (the values of the flight itself at the event, not a second flight sampled
    /// there); None if the FMU did not log it.
    pub altitude_m: Option<f64>,
    pub speed_ms: Option<f64>,
}

/// Where the flight came down (on an FMU that flies in three dimensions), and how.
#[derive(Clone, Debug, PartialEq)]
pub struct Landing {
    pub touchdown: Touchdown,
    /// The devices deployed, in order of time.
    pub deployments: Vec<Deployment>,
}

/// The device, time, height and speed of the FMU's log line "recovery device k deploys at
/// t = .. s at h = .. m, .. m/s" (Rust's shortest round-trip formatting of the flight's
/// own numbers: parsed back exactly).
pub fn parse_deployment(line: &str) -> Option<(usize, f64, f64, f64)> {
    let rest = &line[line.find("recovery device ")? + "recovery device ".len()..];
    let (k, rest) = rest.split_once(" deploys at t = ")?;
    let (t, rest) = rest.split_once(" s at h = ")?;
    let (h, rest) = rest.split_once(" m, ")?;
    let speed = rest.strip_suffix(" m/s")?;
    Some((
        k.parse().ok()?,
        t.parse().ok()?,
        h.parse().ok()?,
        speed.trim().parse().ok()?,
    ))
}

/// The last Integer value `setup` gives `name`.
fn integer(setup: &[(String, Value)], name: &str) -> Option<i32> {
    setup.iter().rev().find_map(|(n, v)| match v {
        Value::Integer(x) if n == name => Some(*x),
        _ => None,
    })
}

/// Whether `setup` flies recovery devices (`chute_n` > 0).
pub fn has_recovery(setup: &[(String, Value)]) -> bool {
    integer(setup, "chute_n").is_some_and(|n| n > 0)
}

/// Fly `setup` once to its end, with the FMU's events logged: the summary, and on an FMU
/// with the landing outputs the landing (None if the flight never touched the ground).
/// `names[k - 1]` names device k (`device k` beyond them).
pub fn fly(
    fmu: &Fmu,
    setup: &[(String, Value)],
    names: &[String],
) -> Result<(FlightSummary, Option<Landing>), String> {
    let fail = |e: crate::fmu::Error| e.to_string();
    let mut flyer = Flyer::new(fmu, setup).map_err(fail)?;
    if !fmu.has(&TOUCHDOWN) {
        return Ok((flyer.fly(&[], &[]).map_err(fail)?, None));
    }
    flyer.log_events().map_err(fail)?;
    let devices = match fmu.has(&["chute_n", "t_deploy[1]", "chutes_deployed"]) {
        true => usize::try_from(integer(setup, "chute_n").unwrap_or(0)).unwrap_or(0),
        false => 0,
    };
    let outputs: Vec<String> = (1..=devices).map(|k| format!("t_deploy[{k}]")).collect();
    let vrs = fmu.vrs(&outputs).map_err(fail)?;
    let (summary, t_deploy) = flyer.fly_reading(&[], &[], &vrs).map_err(fail)?;
    let events: Vec<(usize, f64, f64, f64)> = flyer
        .events()
        .iter()
        .filter_map(|m| parse_deployment(m))
        .collect();
    let Some(touchdown) = summary.touchdown else {
        return Ok((summary, None)); // it never touched the ground
    };
    let mut deployments = Vec::new();
    for (k, &t) in (1..=devices).zip(&t_deploy) {
        if t <= 0.0 {
            continue; // t_deploy: 0 before
        }
        let logged = events.iter().find(|e| e.0 == k);
        if let Some(&(_, t_logged, ..)) = logged {
            if t_logged != t {
                return Err(format!(
                    "the FMU's t_deploy[{k}] = {t} s and its log line of the deployment \
                     (t = {t_logged} s) disagree"
                ));
            }
        }
        deployments.push(Deployment {
            device: k,
            name: names
                .get(k - 1)
                .cloned()
                .unwrap_or_else(|| format!("device {k}")),
            t_s: t,
            altitude_m: logged.map(|e| e.2),
            speed_ms: logged.map(|e| e.3),
        });
    }
    deployments.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    let vr = fmu.vr("chutes_deployed").ok();
    if let Some(vr) = vr.filter(|_| devices > 0) {
        let said = flyer.integers(&[vr]).map_err(fail)?[0];
        if usize::try_from(said) != Ok(deployments.len()) {
            return Err(format!(
                "the FMU says chutes_deployed = {said}, but {} of its t_deploy are set",
                deployments.len()
            ));
        }
    }
    let landing = Landing {
        touchdown,
        deployments,
    };
    Ok((summary, Some(landing)))
}

/// The landing's lines of the report.
pub fn landing_report(landing: &Landing) -> String {
    let l = &landing.touchdown;
    let mut out = format!(
        "landing    {:.1} m east, {:.1} m north: {:.1} m from the pad at {:.2} m/s, t = {:.3} s\n\
         drift      {:.1} m from the apogee's point ({:.1} m east, {:.1} m north)\n",
        l.east_m,
        l.north_m,
        l.range_m(),
        l.v_impact_ms,
        l.t_impact_s,
        l.drift_m(),
        l.apogee_east_m,
        l.apogee_north_m
    );
    for d in &landing.deployments {
        let _ = write!(out, "deploys    {} at t = {:.3} s", d.name, d.t_s);
        if let (Some(h), Some(v)) = (d.altitude_m, d.speed_ms) {
            let _ = write!(out, ", h = {h:.1} m, {v:.2} m/s");
        }
        out.push('\n');
    }
    out
}

/// The landing's fields of `--json` (all null without a landing).
pub fn landing_json(landing: Option<&Landing>) -> serde_json::Map<String, serde_json::Value> {
    let field = |f: fn(&Touchdown) -> f64| landing.map(|l| f(&l.touchdown));
    let deployments: Vec<serde_json::Value> = landing
        .iter()
        .flat_map(|l| &l.deployments)
        .map(|d| {
            serde_json::json!({
                "name": d.name,
                "device": d.device,
                "t_s": d.t_s,
                "altitude_m": d.altitude_m,
                "speed_ms": d.speed_ms,
            })
        })
        .collect();
    let j = serde_json::json!({
        "landing_east_m": field(|l| l.east_m),
        "landing_north_m": field(|l| l.north_m),
        "landing_range_m": field(Touchdown::range_m),
        "v_impact_ms": field(|l| l.v_impact_ms),
        "drift_m": field(Touchdown::drift_m),
        "apogee_east_m": field(|l| l.apogee_east_m),
        "apogee_north_m": field(|l| l.apogee_north_m),
        "deployments": deployments,
    });
    match j {
        serde_json::Value::Object(map) => map,
        _ => unreachable!("an object"),
    }
}

/// The trajectory for the CSV and plots, sampled every `dt`: to the landing with recovery
/// devices, else to the apogee.
pub fn trajectory(fmu: &Fmu, setup: &[(String, Value)], dt: f64) -> Result<Vec<Sample>, String> {
    let mut flyer = Flyer::new(fmu, setup).map_err(|e| e.to_string())?;
    flyer
        .trajectory(&[], &[], dt, has_recovery(setup))
        .map_err(|e| e.to_string())
}

/// The motor `simulate` is asked to fly: the curve file, else a Fourier series where any
/// coefficient or omega is given, else none (the vehicle's own, or the neutral curve).
pub fn motor(curve: Option<&Path>, series: &SeriesRequest) -> Result<Option<Motor>, String> {
    let given = series.a0.is_some() || !series.a.is_empty() || !series.b.is_empty();
    Ok(match curve {
        Some(path) => Some(Motor::Table(curves::load(path)?)),
        None if given || series.omega.is_some() => Some(Motor::Series(series.clone())),
        None => None,
    })
}

/// The same files as optimize --out, for one curve: thrust_curves.{csv,svg} (a resampled
/// table's file curve, then the flown one) and trajectories.{csv,svg}.
pub fn write_outputs(flight: &Flight, samples: &[Sample], dir: &Path) -> Result<(), String> {
    create_dir(dir)?;
    let flown = match &flight.original {
        Some(_) => format!("{} (flown: {} points)", flight.label, flight.listed.len()),
        None => flight.label.clone(),
    };
    let original = flight
        .original
        .iter()
        .map(|(label, points)| (label, points.clone()));
    let listed: Vec<Series> = original
        .clone()
        .chain([(&flown, flight.listed.clone())])
        .map(|(label, points)| Series { label, points })
        .collect();
    output::write(&dir.join("thrust_curves.csv"), &curves_csv(&listed))?;
    let curves: Vec<Series> = original
        .chain([(&flown, with_cutoff(&flight.thrust))])
        .map(|(label, points)| Series { label, points })
        .collect();
    let runs = [Run {
        label: &flight.label,
        samples,
    }];
    output::write(&dir.join("trajectories.csv"), &trajectories_csv(&runs))?;
    let title = format!("thrust curve, {}", flight.label);
    plot::thrust_curves(&dir.join("thrust_curves.svg"), &title, &curves)?;
    plot::trajectories(
        &dir.join("trajectories.svg"),
        &format!("trajectory, {}", flight.label),
        &runs,
    )
}

/// The flight of a resolved vehicle (`vehicle::from_args`): its motor, or `series` when it
/// has none, as the FMU's thrust model; a launch rail for a motor that starts below the
/// weight unless a rail length was given (its note joins the flight's notes); and the whole
/// FMU set-up.
pub fn flight_of(
    fmu: &Fmu,
    resolved: &crate::vehicle::Resolved,
    series: &SeriesRequest,
    t_burn: Option<f64>,
) -> Result<(Flight, Vec<(String, Value)>), String> {
    let vehicle = resolved.vehicle;
    let mut flight = match &resolved.motor {
        Some(Motor::Table(c)) => table_flight(c.clone(), t_burn, &vehicle, fmu.sizes())?,
        Some(Motor::Series(s)) => {
            let s = SeriesRequest {
                t_burn: t_burn.or(s.t_burn),
                ..s.clone()
            };
            series_flight(&s, &vehicle, fmu.sizes())?
        }
        None => series_flight(series, &vehicle, fmu.sizes())?,
    };
    let mut rail = None;
    if !resolved.rail_given {
        if let Some((length, note)) = launch_rail(&flight, &vehicle) {
            flight.notes.push(note);
            rail = Some(length);
        }
    }
    let setup = resolved.setup(&flight.fmu_setup(rail));
    Ok((flight, setup))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A made-up vehicle and FMU size (not the paper's): 20 000 N s of propellant.
    const VEHICLE: Vehicle = Vehicle {
        m0: 30.0,
        m_fuel: 10.0,
        isp: 200.0,
        g: 10.0,
        g0: 10.0,
        t_burn: 5.0,
    };
    const SIZES: Sizes = Sizes {
        table_points: 8,
        harmonics: 3,
    };

    fn table(points: Vec<(f64, f64)>) -> Curve {
        Curve {
            name: "t".into(),
            points,
            eng: None,
        }
    }

    /// A table flown over its own time span.
    fn flight(points: Vec<(f64, f64)>) -> Flight {
        table_flight(table(points), None, &VEHICLE, SIZES).unwrap()
    }

    fn value<'a>(f: &'a Flight, name: &str) -> Vec<&'a Value> {
        f.setup
            .iter()
            .filter(|(n, _)| n == name)
            .map(|p| &p.1)
            .collect()
    }

    fn summary(apogee_m: f64, fuel_used_kg: f64) -> FlightSummary {
        FlightSummary {
            apogee_m,
            t_apogee_s: 40.0,
            fuel_used_kg,
            negative_impulse_ns: 0.0,
            t_end_s: 40.0,
            ..FlightSummary::default()
        }
    }

    #[test]
    fn a_short_table_is_flown_as_given_up_to_its_last_time() {
        let pts = vec![(0.0, 4000.0), (2.0, 4000.0), (4.0, 1000.0)];
        let f = flight(pts.clone());
        assert_eq!(value(&f, "thrust_model"), [&Value::item("table")]);
        assert_eq!(value(&f, "table_n"), [&Value::Integer(3)]);
        assert_eq!(value(&f, "t_burn"), [&Value::Real(4.0)]);
        assert_eq!(value(&f, "table_t[3]"), [&Value::Real(4.0)]);
        assert_eq!(value(&f, "table_F[2]"), [&Value::Real(4000.0)]);
        assert!(value(&f, "table_t[4]").is_empty());
        // 8000 N s, then the ramp 5000 N s: trapezoids of the table itself.
        assert!((f.impulse.0 - 13_000.0).abs() < 1e-9, "{:?}", f.impulse);
        assert_eq!((f.listed, f.original, f.notes.len()), (pts, None, 0));
        let f = table_flight(
            table(vec![(0.0, 1.0), (9.0, 1.0)]),
            Some(3.0),
            &VEHICLE,
            SIZES,
        );
        assert_eq!(f.unwrap().t_burn, 3.0);
    }

    #[test]
    fn a_long_table_is_resampled_to_the_fmus_size() {
        let pts: Vec<(f64, f64)> = (0..20)
            .map(|k| (k as f64, 1000.0 + 50.0 * k as f64))
            .collect();
        let f = flight(pts.clone());
        assert_eq!(f.listed.len(), 8);
        assert_eq!(value(&f, "table_n"), [&Value::Integer(8)]);
        assert!(value(&f, "table_F[8]").len() == 1 && value(&f, "table_F[9]").is_empty());
        let (label, original) = f.original.as_ref().unwrap();
        assert_eq!((label.as_str(), original), ("t (file: 20 points)", &pts));
        assert!(f.notes[0].contains("has 20 points and the FMU's table holds 8"));
        // A straight line: the resampled table keeps its impulse.
        assert!((f.impulse.0 - curves::impulse(&pts)).abs() < 1e-6);
    }

    #[test]
    fn a_motor_file_says_whose_propellant_is_flown() {
        let eng = curves::parse_eng("M1 75 500 P 2.5 4.0 Acme\n0.5 3000\n3 0\n").unwrap();
        let f = table_flight(eng, None, &VEHICLE, SIZES).unwrap();
        assert_eq!(
            f.notes[0],
            "motor M1 (Acme), 3 points; flying m_fuel = 10 kg, Isp = 200.00 s"
        );
    }

    #[test]
    fn a_series_sets_every_harmonic_the_fmu_holds() {
        let req = SeriesRequest {
            a: vec![100.0],
            b: vec![50.0, -20.0],
            ..SeriesRequest::default()
        };
        let f = series_flight(&req, &VEHICLE, SIZES).unwrap();
        assert_eq!(value(&f, "thrust_model"), [&Value::item("fourier")]);
        // The neutral constant term, the window's fundamental, zeros where nothing is given.
        assert_eq!(value(&f, "a0"), [&Value::Real(4000.0)]);
        let w = 2.0 * std::f64::consts::PI / 5.0;
        assert_eq!(value(&f, "omega"), [&Value::Real(w)]);
        for (name, x) in [
            ("a[1]", 100.0),
            ("a[2]", 0.0),
            ("a[3]", 0.0),
            ("b[2]", -20.0),
            ("b[3]", 0.0),
        ] {
            assert_eq!(value(&f, name), [&Value::Real(x)], "{name}");
        }
        assert!(value(&f, "a[4]").is_empty());
        assert_eq!(f.label, "Fourier series (2 harmonics)");
        // Over whole periods only a0 carries impulse.
        assert!((f.impulse.0 - 20_000.0).abs() < 1e-6, "{:?}", f.impulse);
    }

    #[test]
    fn series_labels_and_the_harmonic_limit() {
        let label = |req: SeriesRequest| series_flight(&req, &VEHICLE, SIZES).unwrap().label;
        assert_eq!(label(SeriesRequest::default()), "neutral");
        let constant = SeriesRequest {
            a0: Some(2500.0),
            ..SeriesRequest::default()
        };
        assert_eq!(label(constant), "constant 2500 N");
        let many = SeriesRequest {
            b: vec![1.0; 4],
            ..SeriesRequest::default()
        };
        let e = series_flight(&many, &VEHICLE, SIZES).unwrap_err();
        assert_eq!(e, "4 harmonics given; the FMU's series holds 3");
    }

    #[test]
    fn a_curve_starting_at_the_weight_gets_a_rail() {
        // Weight 30 kg * 10 m/s2 = 300 N.
        let slow = flight(vec![(0.0, 300.0), (4.0, 5000.0)]);
        let (rail, note) = launch_rail(&slow, &VEHICLE).unwrap();
        assert_eq!(rail, DEFAULT_RAIL);
        assert!(
            note.contains("(300.0 N) does not exceed the weight (300.0 N)"),
            "{note}"
        );
        let fast = flight(vec![(0.0, 301.0), (4.0, 5000.0)]);
        assert!(launch_rail(&fast, &VEHICLE).is_none());
    }

    #[test]
    fn the_fmu_setup_flies_to_the_ground_with_the_rail() {
        let f = series_flight(&SeriesRequest::default(), &VEHICLE, SIZES).unwrap();
        let setup = f.fmu_setup(Some(2.0));
        let get = |name: &str| setup.iter().find(|p| p.0 == name).map(|p| p.1.clone());
        assert_eq!(get("end_at_apogee"), Some(Value::Boolean(false)));
        assert_eq!(get("rail_length"), Some(Value::Real(2.0)));
        assert_eq!(f.fmu_setup(None).len(), setup.len() - 1);
    }

    #[test]
    fn the_report_warns_of_unburned_and_missing_propellant() {
        // 13 000 N s of 20 000: 7 000 N s short (35 %); the FMU burned 6.5 kg.
        let short = flight(vec![(0.0, 4000.0), (2.0, 4000.0), (4.0, 1000.0)]);
        let text = report(&short, &VEHICLE, &summary(5000.0, 6.5));
        assert!(
            text.contains(
                "falls short of m_fuel g Isp by 7000.000 N s (35.0000 %): \
                               3.500000 kg of propellant is carried unburned"
            ),
            "{text}"
        );
        // 4000 N for 6 s: 24 000 N s, the propellant's 20 000 are gone at 5 s.
        let long = flight(vec![(0.0, 4000.0), (6.0, 4000.0)]);
        let text = report(&long, &VEHICLE, &summary(5000.0, 10.0));
        assert!(
            text.contains("exceeds m_fuel g Isp by 4000.000 N s (2.000000 kg"),
            "{text}"
        );
        assert!(text.contains("runs out at t = 5.000 s"), "{text}");
        let text = report(&short, &VEHICLE, &summary(0.0, 0.01));
        assert!(text.contains("the rocket never climbed"), "{text}");
    }

    #[test]
    fn the_report_and_json_flag_a_negative_series() {
        // 4000 - 6000 cos(w t) dips below zero: its negative part is not delivered.
        let req = SeriesRequest {
            a: vec![-6000.0],
            ..SeriesRequest::default()
        };
        let f = series_flight(&req, &VEHICLE, SIZES).unwrap();
        let (pos, neg) = f.impulse;
        assert!(
            neg > 1.0 && (pos - neg - 20_000.0).abs() < 1e-6,
            "{pos} {neg}"
        );
        let text = report(&f, &VEHICLE, &summary(9000.0, 10.0));
        assert!(
            text.contains(&format!("{neg:.3} N s not delivered")),
            "{text}"
        );
        let j = json(&f, &VEHICLE, &summary(9000.0, 10.0), None);
        assert_eq!(j["negative_impulse_ns"], neg);
        assert_eq!(j["impulse_ns"], pos);
        assert_eq!(j["fuel_impulse_ns"], 20_000.0);
        assert_eq!(
            (j["apogee_m"].as_f64(), j["fuel_kg"].as_f64()),
            (Some(9000.0), Some(10.0))
        );
        assert_eq!(j["curve"], "Fourier series (1 harmonics)");
    }

    #[test]
    fn the_fmus_deployment_line_is_read_back_exactly() {
        use rocket3dof_model::hybrid::Milestone;
        // The FMU's own formatting of the event (fmu/model), its numbers awkward on purpose.
        let (t, h, speed) = (51.332_807_961_205_28, 300.000_000_302_250_04, 1.0 / 3.0);
        let line = Milestone::Deploy {
            device: 3,
            t,
            h,
            speed,
        }
        .to_string();
        assert_eq!(parse_deployment(&line), Some((3, t, h, speed)), "{line}");
        // As a host may prefix it.
        assert_eq!(
            parse_deployment(&format!("[0] rocket1: {line}")),
            Some((3, t, h, speed))
        );
        let apogee = Milestone::Apogee { t, h }.to_string();
        assert_eq!(parse_deployment(&apogee), None, "{apogee}");
        assert_eq!(
            parse_deployment("recovery device x deploys at t = 1 s"),
            None
        );
    }

    #[test]
    fn the_landing_json_holds_the_range_the_drift_and_each_deployment() {
        let none = landing_json(None);
        assert_eq!(none["landing_east_m"], serde_json::Value::Null);
        assert_eq!(none["deployments"], serde_json::json!([]));
        let landing = Landing {
            touchdown: Touchdown {
                east_m: 30.0,
                north_m: -40.0,
                v_impact_ms: 6.5,
                t_impact_s: 120.0,
                apogee_east_m: 30.0 - 5.0,
                apogee_north_m: -40.0 + 12.0,
            },
            deployments: vec![Deployment {
                device: 2,
                name: "main".into(),
                t_s: 99.5,
                altitude_m: Some(300.0),
                speed_ms: None,
            }],
        };
        let j = landing_json(Some(&landing));
        assert_eq!(j["landing_range_m"], 50.0);
        assert_eq!(j["drift_m"], 13.0);
        assert_eq!(j["v_impact_ms"], 6.5);
        assert_eq!(
            j["deployments"],
            serde_json::json!([{"name": "main", "device": 2, "t_s": 99.5,
                                "altitude_m": 300.0, "speed_ms": null}])
        );
        let text = landing_report(&landing);
        assert!(text.contains("50.0 m from the pad at 6.50 m/s"), "{text}");
        assert!(text.contains("deploys    main at t = 99.500 s\n"), "{text}");
    }

    #[test]
    fn recovery_is_what_the_last_chute_n_says() {
        let s = |n: i32| {
            vec![
                ("chute_n".to_string(), Value::Integer(2)),
                ("chute_n".to_string(), Value::Integer(n)),
            ]
        };
        assert!(has_recovery(&s(1)));
        assert!(!has_recovery(&s(0)));
        assert!(!has_recovery(&[]));
    }
}

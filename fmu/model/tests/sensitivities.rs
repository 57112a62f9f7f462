//! The forward sensitivities dh_max/dp against central differences of h_max, both from
//! flights at rel_tol 1e-12, for vehicles that exercise every jump and kink: random series,
//! a series clipped at zero, a table curve, a non-default CD, a rail, an early flame-out, a
//! late lift-off from the pad, wind with a CD(Mach) table and skin friction.

use rocket3dof_model::params::{DragModel, HARMONICS};
use rocket3dof_model::{Flight, Outcome, Params, ThrustModel};

/// The sensitivities' flights fly at `RTOL`; the central differences at `FD_RTOL`, with
/// steps of `FD_STEP` N and half of it (CD: 1e-4), extrapolated (Richardson: (4 D(h/2) -
/// D(h)) / 3 cancels the h^2 term). Measured on these cases: at 1e-12 with 0.5 N steps the
/// apogee's rounding at the tolerance (~1e-8 m) was 3e-5 of a small derivative; a clipped
/// series' plain central difference with 5 N steps was 1.6e-5 off by truncation (its
/// difference quotients at 1, 5 and 20 N differ in the 5th digit), 6e-7 with 1 N. The
/// sensitivities' own tolerance is 3e5 rel_tol (tangent::tolerance); at 1e6 rel_tol, at rel_tol
/// 1e-12 a clipped series' dh_max/db[11] (1e-3 of the largest) was 1.3e-5 of the largest off,
/// at 1e-13 4e-6.
const RTOL: f64 = 1e-13;
const FD_RTOL: f64 = 1e-14;
const FD_STEP: f64 = 4.0;
/// The path maxima's steps (see `path_maxima_derivatives_match_central_differences`).
const MAXIMA_STEP: f64 = 0.25;

fn h_max(p: &Params) -> (f64, Flight) {
    fly(p, RTOL)
}

fn fly(p: &Params, rtol: f64) -> (f64, Flight) {
    let mut fl = Flight::new(p);
    let r = fl.advance(p, rtol, 1e4);
    assert_eq!(r, Ok(Outcome::Ended), "{p:?}");
    assert!(fl.apogee_reached);
    (fl.h_max, fl)
}

/// A parameter with a sensitivity output: its name, its field, its index in the field.
type Parameter = (String, fn(&mut Params, usize) -> &mut f64, usize);

/// The parameters with a sensitivity output.
fn parameters(p: &Params) -> Vec<Parameter> {
    let mut out: Vec<Parameter> = vec![];
    out.push(("CD".into(), |p, _| &mut p.cd, 0));
    match p.thrust_model {
        ThrustModel::Fourier => {
            out.push(("a0".into(), |p, _| &mut p.a0, 0));
            for k in 0..HARMONICS {
                out.push((format!("a[{}]", k + 1), |p, k| &mut p.a[k], k));
                out.push((format!("b[{}]", k + 1), |p, k| &mut p.b[k], k));
            }
        }
        ThrustModel::Table => {
            for k in 0..p.table_n as usize {
                out.push((format!("table_F[{}]", k + 1), |p, k| &mut p.table_f[k], k));
            }
        }
        ThrustModel::Input => {}
    }
    out
}

/// The quantity whose derivatives are checked: the apogee, or a path maximum.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Quantity {
    Apogee,
    DynamicPressure,
    GLoad,
}

impl Quantity {
    fn of(self, fl: &Flight) -> f64 {
        match self {
            Quantity::Apogee => fl.h_max,
            Quantity::DynamicPressure => fl.peaks.q_max,
            Quantity::GLoad => fl.peaks.g_load_max,
        }
    }
}

fn output(fl: &Flight, p: &Params, name: &str, quantity: Quantity) -> f64 {
    let out = fl.outputs(p);
    let g = match quantity {
        Quantity::Apogee => out.dh_max,
        Quantity::DynamicPressure => out.dq_max,
        Quantity::GLoad => out.dg_load_max,
    };
    let index = |s: &str| {
        s[s.find('[').unwrap() + 1..s.len() - 1]
            .parse::<usize>()
            .unwrap()
            - 1
    };
    match name {
        "CD" => g.cd,
        "a0" => g.a0,
        n if n.starts_with("a[") => g.a[index(n)],
        n if n.starts_with("b[") => g.b[index(n)],
        n => g.table_f[index(n)],
    }
}

/// Every sensitivity of `p` within `rel` of the central difference (relative to the
/// largest thrust sensitivity for the small ones: a harmonic whose effect is 1e-6 of the
/// others' is compared at that scale).
fn check(what: &str, p: Params, rel: f64) {
    check_with_step(what, p, rel, FD_STEP)
}

fn check_with_step(what: &str, p: Params, rel: f64, fd_step: f64) {
    check_quantity(what, p, rel, fd_step, Quantity::Apogee)
}

fn check_quantity(what: &str, p: Params, rel: f64, fd_step: f64, quantity: Quantity) {
    let mut on = p;
    on.sensitivities = true;
    let (h0, fl) = h_max(&on);
    let (h_plain, _) = h_max(&p);
    assert!(
        (h0 - h_plain).abs() < 1e-6,
        "{what}: h_max {h0} with sensitivities, {h_plain} without"
    );
    let params = parameters(&p);
    let scale = params
        .iter()
        .skip(1)
        .map(|(n, _, _)| output(&fl, &on, n, quantity).abs())
        .fold(0.0, f64::max);
    for (name, field, k) in params {
        let mut step = if name == "CD" { 1e-4 } else { fd_step };
        if quantity != Quantity::Apogee && (name.starts_with("a[") || name.starts_with("b[")) {
            // A peak moves with harmonic k's coefficient at k times the rate: k times
            // shorter steps keep the difference quotient's curvature the same.
            let k: f64 = name[2..name.len() - 1].parse().unwrap();
            step /= k;
        }
        let fly = |d: f64| {
            let mut q = p;
            *field(&mut q, k) += d;
            quantity.of(&fly(&q, FD_RTOL).1)
        };
        let central = |d: f64| (fly(d) - fly(-d)) / (2.0 * d);
        let fd = (4.0 * central(step / 2.0) - central(step)) / 3.0;
        let s = output(&fl, &on, &name, quantity);
        let floor = if name == "CD" { s.abs() } else { 1e-3 * scale };
        if std::env::var("SHOW").is_ok() {
            eprintln!(
                "{what}: d{name}: {s:.9e} fd {fd:.9e} rel {:.2e}",
                (s - fd).abs() / s.abs().max(floor)
            );
        }
        assert!(
            (s - fd).abs() <= rel * s.abs().max(floor),
            "{what}: d{quantity:?}/d{name} = {s}, central difference {fd} (relative {:e})",
            (s - fd).abs() / s.abs().max(floor)
        );
    }
}

struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

/// A random series around 97 % of the neutral thrust: it leaves propellant at the burn end,
/// away from the kink of the neutral curve (see `neutral_curve_is_one_sided_in_a0`).
fn random_series(seed: u64, amplitude: f64, harmonics: usize) -> Params {
    let mut rng = Rng(seed);
    let mut p = Params {
        a0: 0.97 * Params::default().a0,
        ..Params::default()
    };
    for k in 0..harmonics {
        p.a[k] = amplitude * rng.unit() / (k + 1) as f64;
        p.b[k] = amplitude * rng.unit() / (k + 1) as f64;
    }
    p
}

#[test]
fn the_paper_rocket_below_its_fuel() {
    let p = Params {
        a0: 0.97 * Params::default().a0,
        ..Params::default()
    };
    check("97 % neutral curve", p, 1e-5);
}

#[test]
fn random_series_that_stay_positive() {
    for seed in 1..=3 {
        check(
            &format!("series {seed}"),
            random_series(seed, 600.0, 12),
            1e-5,
        );
    }
}

#[test]
fn a_series_clipped_at_zero() {
    let mut p = random_series(7, 900.0, 6);
    p.a[0] = 3600.0;
    // The command is negative over part of the burn.
    let negative = (0..1000)
        .map(|i| i as f64 * p.t_burn / 1000.0)
        .any(|t| rocket3dof_model::thrust::command(&p, t, HARMONICS) < 0.0);
    assert!(negative);
    check("clipped series", p, 1e-5);
}

#[test]
fn a_table_curve() {
    let mut p = Params {
        thrust_model: ThrustModel::Table,
        table_n: 6,
        ..Params::default()
    };
    p.table_t[..6].copy_from_slice(&[0.0, 0.2, 1.5, 3.0, 5.0, 6.16]);
    p.table_f[..6].copy_from_slice(&[4500.0, 6000.0, 3500.0, 2500.0, 3000.0, 1500.0]);
    check("table", p, 1e-5);
}

/// A table of 24 points, as the free formulation's (`apogee optimize --formulation free`):
/// its points begin to act one segment after another, so a flight takes their lanes as they
/// begin (`tangent::Work::lanes_for`); the fuel runs out at about 5.5 s, and from there
/// the thrust lanes are carried by the state transition matrix (`coast.rs`). Out of the
/// launch plane in a crosswind, so that the crossrange row goes through both.
#[test]
fn a_long_table_curve_that_flames_out() {
    let a0 = Params::default().a0;
    let mut p = Params {
        thrust_model: ThrustModel::Table,
        table_n: 24,
        rail_length: 5.0,
        t_burn: 14.0,
        ..Params::default()
    };
    for k in 0..24 {
        let t = 14.0 * k as f64 / 23.0;
        p.table_t[k] = t;
        // A boost of 1.5 s, then a sustain with a ripple (which the optimum of the free
        // formulation has too).
        let ripple = 0.1 * (k as f64 * 1.7).sin();
        p.table_f[k] = a0 * if t < 1.5 { 2.5 } else { 0.6 + ripple };
    }
    p.wind_n = 2;
    p.wind_h[..2].copy_from_slice(&[0.0, 5000.0]);
    p.wind_speed[..2].copy_from_slice(&[6.0, 20.0]);
    p.wind_from[..2].copy_from_slice(&[4.4, 5.0]);
    let (_, fl) = h_max(&Params {
        sensitivities: true,
        ..p
    });
    assert!(fl.flamed_out, "the fuel runs out before the table's end");
    check("long table", p, 1e-5);
    for quantity in [Quantity::DynamicPressure, Quantity::GLoad] {
        check_quantity("long table", p, 1e-5, MAXIMA_STEP, quantity);
    }
}

#[test]
fn a_non_default_cd_with_a_rail() {
    let p = Params {
        cd: 0.35,
        rail_length: 3.0,
        gamma0: 85_f64.to_radians(),
        ..random_series(3, 300.0, 3)
    };
    check("CD 0.35 on a rail", p, 1e-5);
}

#[test]
fn flame_out_before_the_burn_end() {
    let p = Params {
        a0: 1.3 * Params::default().a0,
        ..random_series(11, 300.0, 4)
    };
    let (_, fl) = h_max(&p);
    assert!(fl.flamed_out);
    // The impulse is fixed by the propellant: the harmonics move the apogee by 1e-3 of the
    // other cases, so the tolerance's rounding needs steps ten times longer to stay small.
    check_with_step("early flame-out", p, 1e-5, 40.0);
}

#[test]
fn lift_off_from_the_pad_on_a_ramp() {
    // The table ramps up from below the weight: the vehicle waits on the pad until the thrust exceeds its
    // weight, at a time that moves with the table's values.
    let mut p = Params {
        thrust_model: ThrustModel::Table,
        table_n: 4,
        rail_length: 3.0,
        ..Params::default()
    };
    p.table_t[..4].copy_from_slice(&[0.0, 0.5, 4.0, 6.16]);
    // Not from exactly zero: table_F >= 0, so at 0 the derivative would be one-sided.
    p.table_f[..4].copy_from_slice(&[200.0, 5000.0, 3000.0, 2000.0]);
    check("lift-off on a ramp", p, 1e-5);
}

#[test]
fn wind_cd_table_and_skin_friction() {
    let mut p = random_series(5, 400.0, 5);
    p.skin_friction = true;
    p.geopotential = true;
    p.h0 = 1400.0;
    p.rail_length = 5.0;
    p.gamma0 = 84_f64.to_radians();
    p.wind_n = 3;
    p.wind_h[..3].copy_from_slice(&[0.0, 1500.0, 6000.0]);
    p.wind_speed[..3].copy_from_slice(&[4.0, 12.0, 20.0]);
    p.drag_model = DragModel::MachTable;
    p.cd_table_n = 4;
    p.cd_table_mach[..4].copy_from_slice(&[0.3, 0.9, 1.2, 2.5]);
    p.cd_table_cd[..4].copy_from_slice(&[0.28, 0.33, 0.55, 0.40]);
    check("wind, CD table, skin friction", p, 1e-5);
}

/// The neutral curve burns exactly its propellant by t_burn: more a0 cannot be burned
/// (flame-out comes first), less leaves propellant. h_max has a kink in a0 there, and the
/// output is one of the two one-sided derivatives (docs/sensitivities.md).
#[test]
fn neutral_curve_is_one_sided_in_a0() {
    let p = Params::default();
    let mut on = p;
    on.sensitivities = true;
    let s = h_max(&on).1.outputs(&on).dh_max.a0;
    let d = 0.01;
    let at = |a0: f64| {
        let mut q = p;
        q.a0 = a0;
        fly(&q, FD_RTOL).0
    };
    let (up, down) = ((at(p.a0 + d) - at(p.a0)) / d, (at(p.a0) - at(p.a0 - d)) / d);
    assert!(up.abs() < 0.5 * down.abs(), "a kink: up {up}, down {down}");
    let near = |x: f64| (s - x).abs() < 1e-3 * down.abs();
    assert!(
        near(up) || near(down),
        "output {s}, one-sided {up} and {down}"
    );
}

/// Out of the launch plane: a sheared crosswind that turns with height (from the west at the
/// pad to the north-west aloft) carries the rocket across its launch plane from the rail on,
/// with the thrust spread of a campaign (`thrust_scale`) and a launch azimuth.
#[test]
fn a_turning_crosswind_out_of_the_launch_plane() {
    let mut p = random_series(7, 300.0, 4);
    p.rail_length = 5.0;
    p.gamma0 = 85_f64.to_radians();
    p.azimuth = 0.6;
    p.thrust_scale = 0.97;
    p.wind_n = 3;
    p.wind_h[..3].copy_from_slice(&[0.0, 2000.0, 7000.0]);
    p.wind_speed[..3].copy_from_slice(&[6.0, 14.0, 25.0]);
    p.wind_from[..3].copy_from_slice(&[270_f64, 300.0, 320.0].map(f64::to_radians));
    let (_, fl) = h_max(&p);
    assert!(
        fl.outputs(&p).crossrange.abs() > 100.0,
        "the flight leaves its launch plane"
    );
    check("turning crosswind", p, 1e-5);
}

/// A drogue deployed on the way up, 2 s after the burn end (a motor's ejection charge, at a
/// time fixed by t_burn), filling over 1 s: its drag enters the sensitivities.
#[test]
fn a_drogue_deployed_before_the_apogee() {
    let mut p = random_series(3, 300.0, 3);
    p.a0 *= 0.97; // no flame-out: the burn ends at t_burn
    p.chute_n = 1;
    p.chute_trigger[0] = rocket3dof_model::params::ChuteTrigger::Burnout;
    p.chute_delay[0] = 2.0;
    p.chute_fill[0] = 1.0;
    p.chute_cds[0] = 0.02;
    let (_, fl) = h_max(&p);
    assert!(fl.outputs(&p).t_deploy[0] > 0.0 && fl.outputs(&p).t_deploy[0] < fl.t_h_max);
    check("drogue before the apogee", p, 1e-5);
}

/// The path maxima's derivatives against central differences, on vehicles where the maximum
/// lies inside a step (q in the boost), at the burn end (the g-load of a regressive curve,
/// a fixed time), at a flame-out (a time that moves with the parameters), on a rail with a
/// table, and out of the launch plane. The steps are small (0.25 N): a maximum has a kink
/// where another peak overtakes it, and at 4 N the 97 % neutral curve's g-load peak at the
/// burn end was overtaken by one inside the burn for b[6] (the central difference jumped from
/// 1.9e-5 at 0.5 to 2 N to 1.4e-5 at 4 N and -6.9e-4 at 8 N; the derivative is 1.853647e-5);
/// and a peak inside the burn moves with a harmonic's coefficient, so the difference quotient
/// curves: the headwind's dg_load_max/da[6] is -5.68932e-4, the plain central differences at
/// 2, 1, 0.5, 0.25, 0.125 N -5.5590e-4, -5.6561e-4, -5.6810e-4, -5.6872e-4, -5.6888e-4.
#[test]
fn path_maxima_derivatives_match_central_differences() {
    let mut cases = vec![
        ("97 % neutral curve", random_series(0, 0.0, 0), MAXIMA_STEP),
        ("random series", random_series(2, 400.0, 6), MAXIMA_STEP),
    ];
    let mut table = Params {
        thrust_model: ThrustModel::Table,
        table_n: 4,
        rail_length: 3.0,
        cd: 0.35,
        ..Params::default()
    };
    table.table_t[..4].copy_from_slice(&[0.0, 0.5, 4.0, 6.16]);
    table.table_f[..4].copy_from_slice(&[1500.0, 5000.0, 3000.0, 2000.0]);
    cases.push(("table on a rail", table, MAXIMA_STEP));
    let flame_out = Params {
        a0: 1.3 * Params::default().a0,
        ..random_series(11, 300.0, 4)
    };
    cases.push(("early flame-out", flame_out, MAXIMA_STEP));
    let mut cross = random_series(7, 300.0, 4);
    cross.rail_length = 5.0;
    cross.azimuth = 0.6;
    cross.wind_n = 2;
    cross.wind_h[..2].copy_from_slice(&[0.0, 5000.0]);
    cross.wind_speed[..2].copy_from_slice(&[8.0, 30.0]);
    // A headwind along the launch plane: the g-load peaks inside the burn.
    let mut headwind = cross;
    headwind.wind_from[..2].copy_from_slice(&[0.6, 0.6]);
    cases.push(("headwind", headwind, MAXIMA_STEP));
    cross.wind_from[..2].copy_from_slice(&[4.4, 5.0]);
    cases.push(("turning crosswind", cross, MAXIMA_STEP));
    for (what, p, step) in cases {
        for quantity in [Quantity::DynamicPressure, Quantity::GLoad] {
            check_quantity(what, p, 1e-5, step, quantity);
        }
    }
}

//! Issue 11's model variables against independent expectations: the wind (a hand-written
//! RK4 of the equations in the air frame, the Galilean invariance of a flight without air
//! forces), the launch-site elevation (the ISA 1976 table), the CD(Mach) table (the constant
//! CD it must reproduce, and the ordering between two constants), the maxima of q, Mach and
//! g-load (a 1 ms sampling of the outputs), the rail exit speed (constant acceleration) and
//! the rest after impact.

use rocket3dof_model::atmosphere;
use rocket3dof_model::{AfterImpact, DragModel, Flight, Outcome, Params};

const G0: f64 = 9.80665;

fn fly(p: &Params, rtol: f64) -> Flight {
    let mut fl = Flight::new(p);
    assert_eq!(fl.advance(p, rtol, 1e4), Ok(Outcome::Ended));
    fl
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

fn with_wind(p: Params, points: &[(f64, f64)]) -> Params {
    let mut p = Params {
        wind_n: points.len() as i32,
        ..p
    };
    for (k, &(h, w)) in points.iter().enumerate() {
        p.wind_h[k] = h;
        p.wind_speed[k] = w;
    }
    p
}

/// The default flight is today's: its apogee to 1e-6 m.
#[test]
fn defaults_keep_the_apogee() {
    let fl = fly(&Params::default(), 1e-10);
    assert!((fl.h_max - 12694.372296).abs() < 1e-6, "{}", fl.h_max);
    let out = fl.outputs(&Params::default());
    assert_eq!(out.altitude, out.h);
    assert!(out.landed);
}

/// Without drag and lift, a uniform wind w only shifts the frame: the flight in the wind
/// from velocity v0 is the calm flight from v0 - w, moved by w t (the thrust follows the
/// air-relative velocity in both).
#[test]
fn uniform_wind_without_air_forces_is_a_moving_frame() {
    let w = 10.0;
    let base = Params {
        cd: 0.0,
        v0: 100.0,
        gamma0: 80_f64.to_radians(),
        ..Params::default()
    };
    let windy = with_wind(base, &[(0.0, w)]);
    let (vx, vz) = (base.v0 * base.gamma0.cos() - w, base.v0 * base.gamma0.sin());
    let calm = Params {
        v0: vx.hypot(vz),
        gamma0: vz.atan2(vx),
        ..base
    };
    let mut a = Flight::new(&windy);
    let mut b = Flight::new(&calm);
    for t in [3.0, 6.16, 20.0, 60.0] {
        a.advance(&windy, 1e-12, t).unwrap();
        b.advance(&calm, 1e-12, t).unwrap();
        let (oa, ob) = (a.outputs(&windy), b.outputs(&calm));
        assert!(
            (oa.h - ob.h).abs() < 1e-6 * (1.0 + ob.h),
            "h at {t}: {} {}",
            oa.h,
            ob.h
        );
        assert!(
            (oa.r - (ob.r + w * t)).abs() < 1e-6 * (1.0 + ob.r.abs()),
            "r at {t}"
        );
        assert!(
            (oa.vx - (ob.vx + w)).abs() < 1e-7 * (1.0 + ob.v),
            "vx at {t}"
        );
        assert!((oa.q - ob.q).abs() < 1e-6 * (1.0 + ob.q), "q at {t}");
    }
    assert!(rel(fly(&windy, 1e-12).h_max, fly(&calm, 1e-12).h_max) < 1e-9);
}

/// A shear wind with drag against a hand-written fixed-step RK4 of the same equations:
/// thrust along the air-relative velocity, drag against it, ISA density, wind linear in
/// height from 2 m/s at the pad to 20 m/s at 3 km and constant above.
#[test]
fn shear_wind_with_drag_matches_a_hand_integration() {
    let base = Params {
        v0: 50.0,
        gamma0: 85_f64.to_radians(),
        ..Params::default()
    };
    let p = with_wind(base, &[(0.0, 2.0), (3000.0, 20.0)]);
    let wind = |z: f64| 2.0 + 18.0 * (z / 3000.0).clamp(0.0, 1.0);
    let c = p.g * p.isp;
    // y = [x, z, vx, vz, m]
    let rate = |y: [f64; 5], thrust: f64| -> [f64; 5] {
        let (ax, az) = (y[2] - wind(y[1]), y[3]);
        let va = ax.hypot(az);
        let rho = atmosphere::isa(y[1]).density;
        let drag = 0.5 * rho * va * va * p.s_ref * p.cd;
        let k = (thrust - drag) / (y[4] * va);
        [y[2], y[3], k * ax, k * az - p.g, -thrust / c]
    };
    let rk4 = |mut y: [f64; 5], t0: f64, t1: f64, n: usize, thrust: f64| {
        let h = (t1 - t0) / n as f64;
        let add = |y: [f64; 5], k: [f64; 5], s: f64| std::array::from_fn(|i| y[i] + s * k[i]);
        for _ in 0..n {
            let k1 = rate(y, thrust);
            let k2 = rate(add(y, k1, h / 2.0), thrust);
            let k3 = rate(add(y, k2, h / 2.0), thrust);
            let k4 = rate(add(y, k3, h), thrust);
            y = std::array::from_fn(|i| {
                y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            });
        }
        y
    };
    let y0 = [0.0, 0.0, p.v0 * p.gamma0.cos(), p.v0 * p.gamma0.sin(), p.m0];
    let y_burn = rk4(y0, 0.0, p.t_burn, 12_320, p.a0);
    let y = rk4(y_burn, p.t_burn, 30.0, 47_680, 0.0);
    let mut fl = Flight::new(&p);
    fl.advance(&p, 1e-12, 30.0).unwrap();
    let out = fl.outputs(&p);
    for (what, got, want) in [
        ("r", out.r, y[0]),
        ("h", out.h, y[1]),
        ("vx", out.vx, y[2]),
        ("vz", out.vz, y[3]),
    ] {
        assert!(
            (got - want).abs() < 1e-3,
            "{what}: {got} vs hand RK4 {want}"
        );
    }
    // The wind drags the rocket downwind, and turns its thrust upwind: it flies into the
    // wind (r < 0), unlike the calm flight from the same launch angle.
    let calm = Flight::new(&base);
    let mut calm_fl = calm;
    calm_fl.advance(&base, 1e-12, 30.0).unwrap();
    assert!(out.r < calm_fl.outputs(&base).r);
}

/// A stable rocket weathercocks: launched vertically from a rail into a crosswind towards
/// +x (downrange), it drifts upwind (downrange < 0 at apogee; r, the horizontal distance, is
/// its size).
#[test]
fn vertical_launch_weathercocks_into_the_wind() {
    let p = with_wind(
        Params {
            gamma0: std::f64::consts::FRAC_PI_2,
            rail_length: 5.0,
            ..Params::default()
        },
        &[(0.0, 8.0)],
    );
    let mut fl = Flight::new(&p);
    fl.advance(&p, 1e-10, 0.2).unwrap();
    let out = fl.outputs(&p);
    // gamma0 = pi/2 is vertical to rounding (cos = 6e-17).
    assert!(
        out.r.abs() < 1e-12,
        "on the rail only the components along the rail move it"
    );
    let full = fly(&p, 1e-10);
    let mut at_apogee = Flight::new(&p);
    at_apogee.advance(&p, 1e-10, full.t_h_max).unwrap();
    let out = at_apogee.outputs(&p);
    let r = out.downrange;
    assert!(r < -100.0, "downrange at apogee {r} m");
    assert_eq!(out.r, -r);
    assert!(
        full.h_max < 12694.0,
        "a crosswind costs height: {}",
        full.h_max
    );
}

/// h0 = 1 km: the air at the pad is the ISA 1976 table's at 1 km geometric altitude
/// (1.1117 kg/m3, printed to 5 figures), the altitude output is h0 + h, and the thinner air
/// lets the same rocket climb higher.
#[test]
fn launch_elevation_shifts_the_atmosphere() {
    let p = Params {
        h0: 1000.0,
        geopotential: true,
        ..Params::default()
    };
    let out = Flight::new(&p).outputs(&p);
    assert!((out.rho - 1.1117).abs() <= 0.00005, "rho {}", out.rho);
    assert_eq!((out.h, out.altitude), (0.0, 1000.0));
    let high = fly(&p, 1e-10);
    assert!(high.h_max > 12694.372296 + 10.0, "{}", high.h_max);
    // The tropopause (11 km) is now 10 km above the pad; the layer events follow it.
    let mut fl = Flight::new(&p);
    fl.advance(&p, 1e-10, high.t_h_max).unwrap();
    let top = fl.outputs(&p);
    assert!((top.altitude - (1000.0 + top.h)).abs() < 1e-9);
    let isa = atmosphere::isa(atmosphere::geopotential(top.altitude));
    assert!(
        rel(top.rho, isa.density) < 1e-12,
        "{} {}",
        top.rho,
        isa.density
    );
}

/// A table that is constant at the constant CD reproduces the constant-CD flight.
#[test]
fn constant_cd_table_reproduces_constant_cd() {
    let constant = fly(&Params::default(), 1e-10).h_max;
    let mut p = Params {
        drag_model: DragModel::MachTable,
        cd_table_n: 5,
        ..Params::default()
    };
    p.cd_table_mach[..5].copy_from_slice(&[0.0, 0.5, 0.9, 1.2, 3.0]);
    p.cd_table_cd[..5].fill(0.24059);
    assert!(rel(fly(&p, 1e-10).h_max, constant) < 1e-9);
}

/// A table between two constants flies between their apogees.
#[test]
fn varying_cd_table_lies_between_its_bounds() {
    let apogee = |cd| {
        fly(
            &Params {
                cd,
                ..Params::default()
            },
            1e-10,
        )
        .h_max
    };
    let mut p = Params {
        drag_model: DragModel::MachTable,
        cd_table_n: 4,
        ..Params::default()
    };
    // A transonic drag rise, 0.24059 subsonic to 0.5 at Mach 1.
    p.cd_table_mach[..4].copy_from_slice(&[0.0, 0.8, 1.0, 2.0]);
    p.cd_table_cd[..4].copy_from_slice(&[0.24059, 0.24059, 0.5, 0.3]);
    let fl = fly(&p, 1e-10);
    let (low, high) = (apogee(0.5), apogee(0.24059));
    assert!(
        low < fl.h_max && fl.h_max < high - 100.0,
        "{low} {} {high}",
        fl.h_max
    );
    assert!(fl.peaks.mach_max > 1.0, "the flight is supersonic");
}

/// The rail exit speed of a constant acceleration a over the rail length L: sqrt(2 a L)
/// (no drag, and an Isp so high that the mass barely changes on the rail).
#[test]
fn rail_exit_speed_is_that_of_constant_acceleration() {
    let p = Params {
        cd: 0.0,
        v0: 0.0,
        isp: 1e5,
        rail_length: 5.0,
        gamma0: 80_f64.to_radians(),
        ..Params::default()
    };
    let a = p.a0 / p.m0 - p.g * p.gamma0.sin();
    let fl = fly(&p, 1e-10);
    let expect = (2.0 * a * p.rail_length).sqrt();
    // The mass falls by F t / (g Isp) = 1e-3 kg over the 0.34 s on the rail: 2e-5 of a.
    assert!(rel(fl.v_rail, expect) < 5e-5, "{} vs {expect}", fl.v_rail);
    // Without a rail: the speed at lift-off, V0.
    assert!(rel(fly(&Params::default(), 1e-10).v_rail, 1e-3) < 1e-12);
}

/// At lift-off the accelerometer reads F / (m g0) (the drag at V0 = 1 mm/s is nil).
#[test]
fn g_load_at_liftoff_is_thrust_over_weight() {
    let p = Params::default();
    let mut fl = Flight::new(&p);
    fl.advance(&p, 1e-10, 1e-7).unwrap();
    let expect = p.a0 / (p.m0 * G0);
    assert!(
        rel(fl.peaks.g_load_max, expect) < 1e-8,
        "{} {expect}",
        fl.peaks.g_load_max
    );
}

/// The maxima against the largest values of the outputs sampled every 1 ms, for a Fourier
/// thrust whose peaks fall inside the integrator's steps.
#[test]
fn maxima_match_a_fine_sampling() {
    let mut p = Params::default();
    p.a[0] = 1500.0;
    p.b[1] = -900.0;
    p.a[4] = 400.0;
    let rtol = 1e-9;
    let whole = fly(&p, rtol);
    let mut fl = Flight::new(&p);
    let (mut q, mut mach, mut g) = (0.0_f64, 0.0_f64, 0.0_f64);
    let mut k = 0;
    let mut times = (0..).map(|k| k as f64 * 1e-3).peekable();
    loop {
        // Also just before burn end, where the thrust drops to zero.
        let mut t = *times.peek().expect("endless");
        if k == 0 && t > p.t_burn - 1e-9 {
            t = p.t_burn - 1e-9;
            k = 1;
        } else {
            times.next();
        }
        let ended = fl.advance(&p, rtol, t).unwrap() == Outcome::Ended;
        let o = fl.outputs(&p);
        q = q.max(o.q);
        mach = mach.max(o.mach);
        if !ended {
            g = g.max((o.f - o.d).abs() / (o.m * G0));
        }
        if ended || t > whole.t_h_max {
            break;
        }
    }
    let peaks = whole.peaks;
    for (what, got, sampled) in [
        ("q_max", peaks.q_max, q),
        ("mach_max", peaks.mach_max, mach),
        ("g_load_max", peaks.g_load_max, g),
    ] {
        // At least the sampled maximum (to the flights' difference), and no more than a
        // 1 ms sampling can miss.
        assert!(
            rel(got, sampled) < 2e-6,
            "{what}: {got} vs sampled {sampled}"
        );
    }
    // The integrator's steps are far longer than 1 ms: the maxima are found inside them.
    assert!(
        whole.stats.accepted_steps < 400,
        "{}",
        whole.stats.accepted_steps
    );
}

/// after_impact = rest: the flight stays at its impact point, at rest (no speed, no
/// forces), every later advance reaches its time, the outputs do not change; the impact's
/// place, time and speed are those of the flight that ends there.
#[test]
fn rest_after_impact_keeps_the_impact() {
    let p = Params {
        after_impact: AfterImpact::Rest,
        ..Params::default()
    };
    let ended = fly(&Params::default(), 1e-10);
    let end = ended.outputs(&Params::default());
    let mut fl = Flight::new(&p);
    assert_eq!(fl.advance(&p, 1e-10, 1000.0), Ok(Outcome::Reached));
    assert!(fl.landed);
    let at_impact = fl.outputs(&p);
    let rest = (
        at_impact.r,
        at_impact.h_max,
        at_impact.t_impact,
        at_impact.v_impact,
    );
    assert_eq!(rest, (end.r, end.h_max, end.t_impact, end.v_impact));
    assert_eq!(end.v_impact, end.v);
    assert!(end.v > 300.0);
    for x in [
        at_impact.v,
        at_impact.vx,
        at_impact.vz,
        at_impact.q,
        at_impact.mach,
    ] {
        assert_eq!(x, 0.0);
    }
    assert_eq!((at_impact.d, at_impact.f, at_impact.accel), (0.0, 0.0, 0.0));
    assert_eq!(fl.advance(&p, 1e-10, 5000.0), Ok(Outcome::Reached));
    assert_eq!(fl.outputs(&p), at_impact);
    assert_eq!(at_impact.h, 0.0);
}

/// The wind profile's points and the CD table's Mach numbers are kinks: the flight ends
/// steps there (state events), so the error control is not fooled by them. Measured while
/// adding the events (rtol 1e-10, to apogee): the table flight below took 59 rejected steps
/// and 1372 right-hand-side evaluations without them, 12 and 906 with them; the apogee at
/// rtol 1e-8 was 1.3e-2 m off the 1e-10 one without, 2e-5 m with.
#[test]
fn kinks_end_steps() {
    let end = Params {
        end_at_apogee: true,
        ..Params::default()
    };
    let windy = with_wind(
        Params {
            rail_length: 5.0,
            ..end
        },
        &[
            (0.0, 3.0),
            (500.0, 8.0),
            (2000.0, 15.0),
            (5000.0, 30.0),
            (9000.0, 45.0),
            (12000.0, 20.0),
        ],
    );
    let mut table = Params {
        drag_model: DragModel::MachTable,
        cd_table_n: 6,
        ..end
    };
    table.cd_table_mach[..6].copy_from_slice(&[0.0, 0.6, 0.9, 1.05, 1.3, 3.0]);
    table.cd_table_cd[..6].copy_from_slice(&[0.24, 0.24, 0.35, 0.5, 0.42, 0.3]);
    for (what, p) in [("wind", windy), ("CD table", table)] {
        let fine = fly(&p, 1e-12);
        let coarse = fly(&p, 1e-8);
        assert!(
            (coarse.h_max - fine.h_max).abs() < 1e-3,
            "{what}: {} vs {}",
            coarse.h_max,
            fine.h_max
        );
        let f = fly(&p, 1e-10);
        assert!(f.stats.rejected_steps < 20, "{what}: {:?}", f.stats);
    }
}

use rocket3dof_model::{Flight, Params};
fn main() {
    let d = Params::default();
    let m_fuel = 10.0 * d.m_fuel;
    let p = Params {
        m0: d.m0 + 9.0 * d.m_fuel,
        m_fuel,
        t_burn: 61.6,
        omega: 2.0 * std::f64::consts::PI / 61.6,
        a0: m_fuel * d.g * d.isp / 61.6,
        end_at_apogee: true,
        ..d
    };
    let fly = |rtol: f64| {
        let mut f = Flight::new(&p);
        f.advance(&p, rtol, 1e4).unwrap();
        f
    };
    let r = fly(1e-13);
    for rtol in [1e-7, 1e-8, 1e-9, 1e-10, 1e-11] {
        let f = fly(rtol);
        println!(
            "{rtol:e}: err {:.3e} m steps {} rhs {}",
            f.h_max - r.h_max,
            f.stats.accepted_steps,
            f.stats.rhs_evaluations
        );
    }
    // where does it come from: compare at burn end
    let at = |rtol: f64, t: f64| {
        let mut f = Flight::new(&p);
        f.advance(&p, rtol, t).unwrap();
        f
    };
    for t in [1.0, 10.0, 61.6] {
        let (a, b) = (at(1e-8, t), at(1e-13, t));
        println!(
            "t {t}: z err {:.3e} vz err {:.3e} vx err {:.3e} (vx {:.4})",
            a.y[1] - b.y[1],
            a.y[3] - b.y[3],
            a.y[2] - b.y[2],
            b.y[2]
        );
    }
}

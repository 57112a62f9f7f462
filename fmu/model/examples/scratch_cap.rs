use rocket3dof_model::{Flight, Params};
fn main() {
    let p = Params::default();
    let fly = |rtol: f64| {
        let mut f = Flight::new(&p);
        f.advance(&p, rtol, 1e4).unwrap();
        f
    };
    let r = fly(1e-13);
    let pa = Params {
        end_at_apogee: true,
        ..p
    };
    for rtol in [1e-8, 2e-8] {
        let f = fly(rtol);
        let mut g = Flight::new(&pa);
        g.advance(&pa, rtol, 1e4).unwrap();
        println!("{rtol:e}: apogee steps {} rhs {}, apogee err {:.2e}, impact err {:.2e} (ref impact {:.3})", g.stats.accepted_steps, g.stats.rhs_evaluations, (f.h_max - r.h_max).abs(), (f.y[0]-r.y[0]).abs(), r.y[0]);
    }
}

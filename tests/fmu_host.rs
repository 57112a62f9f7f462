use apogee::fmu::{default_path, Flyer, Fmu};

#[test]
fn loads_and_flies() {
    let fmu = Fmu::load(&default_path()).unwrap();
    let mut f = Flyer::new(&fmu, &[]).unwrap();
    let s = f.fly(&[], &[]).unwrap();
    println!("{s:?}");
    assert!((s.apogee_m - 12694.37).abs() < 0.1);
}

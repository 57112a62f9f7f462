//! Many flights of the default rocket to apogee through the packaged FMU in process, as the
//! optimizer flies them (snapshot, set the 25 Fourier parameters, one doStep, read the
//! summary and, with `SENSITIVITIES=1`, the 25 gradient outputs), for profilers:
//! `cargo run --release --example profile_fmu -- [FLIGHTS]` (default 1000), for example
//! under `valgrind --tool=callgrind` (instruction counts, repeatable on a busy machine).
//! It prints the time per flight. The model's own counterpart without FMI is
//! `fmu/model/examples/profile_flight.rs`: the two differ by what the FMU's build (one
//! codegen unit, whole-program LTO) does to the code.
use apogee::flight::Flyer;
use apogee::fmu::{default_path, sensitivity_of, Fmu};
use apogee::formulation::{Formulation, Fourier, Vehicle};
use apogee::variables::Value;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let flights: usize = std::env::args().nth(1).map_or(Ok(1000), |a| a.parse())?;
    let sensitivities = std::env::var("SENSITIVITIES").is_ok_and(|v| !v.is_empty());
    let fmu = Fmu::load(&default_path())?;
    let names =
        Fourier::new(Vehicle::from_defaults(fmu.variables())?, 12, false, None).parameter_names();
    let vrs = fmu.vrs(&names)?;
    // The neutral curve: a0 at its default, the harmonics zero.
    let mut values = vec![0.0; names.len()];
    values[0] = fmu.variables().start_real("a0")?;
    let gradient = if sensitivities {
        fmu.vrs(&names.iter().map(|n| sensitivity_of(n)).collect::<Vec<_>>())?
    } else {
        Vec::new()
    };
    let mut flyer = Flyer::new(
        &fmu,
        &[
            ("rel_tol", Value::Real(1e-8)),
            ("sensitivities", Value::Boolean(sensitivities)),
        ],
    )?;
    let start = std::time::Instant::now();
    let mut apogee = 0.0;
    for _ in 0..flights {
        apogee = flyer.fly_reading(&vrs, &values, &gradient)?.0.apogee_m;
    }
    let us = start.elapsed().as_secs_f64() / flights.max(1) as f64 * 1e6;
    println!(
        "{flights} flights (sensitivities {sensitivities}): apogee {apogee} m, {us:.2} us each"
    );
    Ok(())
}

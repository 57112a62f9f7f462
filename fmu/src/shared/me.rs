//! Model Exchange as both interfaces do it, over the shared `Sim`: the flight a host reads
//! before the flight starts, time and states from the host's solver (checked), and the
//! event update with its flight events. No physics: the hybrid system is
//! `rocket3dof_model::hybrid`, on the instance's `Flight`; the two `model_exchange` layers
//! only turn these into their own statuses, structs and messages.

use rocket3dof_model::hybrid::{self, EventUpdate, Milestone};
use rocket3dof_model::Flight;

use crate::fmi2::sim::{Machine, Sim};

/// A host's array must have exactly `want` elements (`f`: the function, `what`: the
/// argument's name, for the message).
pub fn expect_len(f: &str, what: &str, n: usize, want: usize) -> Result<(), String> {
    if n == want {
        return Ok(());
    }
    Err(format!("{f}: {what} = {n}, but this FMU has {want}"))
}

/// The flight whose states, derivatives and indicators a host reads: before the flight
/// starts (`before_start`: Initialization Mode), the one that starts from the parameters as
/// they are.
pub fn flight<S: Machine>(sim: &Sim<S>, before_start: bool) -> Flight {
    if before_start {
        Flight::new(&sim.params)
    } else {
        sim.flight
    }
}

/// Set the time (a host's time, the flight's time since `start_time`).
pub fn set_time<S: Machine>(sim: &mut Sim<S>, f: &str, time: f64) -> Result<(), String> {
    if !time.is_finite() {
        return Err(format!("{f}: time = {time} must be finite"));
    }
    sim.time = time;
    sim.flight.t = time - sim.start_time;
    Ok(())
}

/// Take the continuous states from a host's solver, each checked.
pub fn set_states<S: Machine>(sim: &mut Sim<S>, f: &str, x: &[f64]) -> Result<(), String> {
    expect_len(f, "nx", x.len(), hybrid::STATES)?;
    if let Some(k) = x.iter().position(|v| !v.is_finite()) {
        return Err(format!(
            "{f}: x[{k}] ({}) = {} must be finite",
            hybrid::STATE_NAMES[k],
            x[k]
        ));
    }
    sim.flight.set_states(x.try_into().expect("length checked"));
    Ok(())
}

/// The nominal values of the states: the model description declares none, so 1 for each.
pub fn nominals(f: &str, x: &mut [f64]) -> Result<(), String> {
    expect_len(f, "nx", x.len(), hybrid::STATES)?;
    x.fill(1.0);
    Ok(())
}

/// The event update at the instance's time: each flight event to `log` at the host's time;
/// `next_time` as the host's (absolute) time. The end of the flight sets `sim.ended`.
pub fn event_update<S: Machine>(
    sim: &mut Sim<S>,
    f: &str,
    log: &mut dyn FnMut(&str),
) -> Result<EventUpdate, String> {
    let p = sim.params;
    p.check_consistency().map_err(|e| format!("{f}: {e}"))?;
    let t0 = sim.start_time;
    let mut update = sim
        .flight
        .event_update(&p, &mut |m: Milestone| log(&m.after(t0).to_string()));
    sim.ended |= update.terminate;
    update.next_time = update.next_time.map(|t| t0 + t);
    Ok(update)
}

/// After a host's integrator step.
pub fn completed_step<S: Machine>(sim: &mut Sim<S>) {
    let p = sim.params;
    sim.flight.completed_step(&p);
}

/// Why a Model Exchange instance refuses `sensitivities = true` (`co_simulation`: how to
/// instantiate for co-simulation).
pub fn sensitivities_refused(co_simulation: &str) -> String {
    format!(
        "sensitivities = true is available in co-simulation only (the sensitivities are \
         integrated beside the flight by the FMU's own integrator); instantiate the FMU for \
         co-simulation ({co_simulation}), or set sensitivities = false"
    )
}

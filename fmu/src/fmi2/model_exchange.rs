//! The model-exchange half of an instance: time and states from the host's solver, the
//! derivatives and event indicators back, and the event mode. No physics: the hybrid system
//! is `rocket3dof_model::hybrid`, on the instance's `Flight`.

use rocket3dof_model::hybrid::{self, Milestone};
use rocket3dof_model::Flight;

use super::function::Function;
use super::instance::Instance;
use super::logger::Category;
use super::sim::State;
use super::status::Fmi2Result;
use super::types::{EventInfo, Status, FALSE, TRUE};

fn boolean(b: bool) -> i32 {
    if b {
        TRUE
    } else {
        FALSE
    }
}

impl Instance {
    /// A host's array must have exactly `want` elements.
    fn expect_len(&self, f: Function, what: &str, n: usize, want: usize) -> Fmi2Result {
        if n == want {
            return Ok(());
        }
        Err(self.error(&format!(
            "{}: {what} = {n}, but this FMU has {want}",
            f.name()
        )))
    }

    /// The flight whose states and indicators a host reads: in initialization mode, the one
    /// that starts from the parameters as they are.
    fn me_flight(&self) -> Flight {
        if self.sim.state == State::InitializationMode {
            Flight::new(&self.sim.params)
        } else {
            self.sim.flight
        }
    }

    pub fn set_time(&mut self, time: f64) -> Fmi2Result {
        if !time.is_finite() {
            return Err(self.error(&format!("fmi2SetTime: time = {time} must be finite")));
        }
        self.sim.time = time;
        self.sim.flight.t = time - self.sim.start_time;
        Ok(())
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Fmi2Result {
        let f = Function::SetContinuousStates;
        self.expect_len(f, "nx", x.len(), hybrid::STATES)?;
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return Err(self.error(&format!(
                "fmi2SetContinuousStates: x[{k}] ({}) = {} must be finite",
                hybrid::STATE_NAMES[k],
                x[k]
            )));
        }
        self.sim
            .flight
            .set_states(x.try_into().expect("length checked"));
        Ok(())
    }

    pub fn get_continuous_states(&self, x: &mut [f64]) -> Fmi2Result {
        let f = Function::GetContinuousStates;
        self.expect_len(f, "nx", x.len(), hybrid::STATES)?;
        x.copy_from_slice(&self.me_flight().y);
        Ok(())
    }

    pub fn get_nominals(&self, x: &mut [f64]) -> Fmi2Result {
        let f = Function::GetNominalsOfContinuousStates;
        self.expect_len(f, "nx", x.len(), hybrid::STATES)?;
        // The model description declares no nominal values: 1 for each.
        x.fill(1.0);
        Ok(())
    }

    /// Values the model computed for the host (its solver's derivatives and indicators, the
    /// variables it reads): a value that is not finite means that the equations overflow
    /// at these states and parameters. The host cannot go on
    /// with it (and a solver fed an infinity or a NaN fails far from the cause), so the
    /// call is fmi2Error with the reason, the host's array is left as it was, and the
    /// instance is in the Error state, as a co-simulation step that fails.
    pub(super) fn computed(
        &mut self,
        f: Function,
        name: impl Fn(usize) -> String,
        values: &[f64],
    ) -> Fmi2Result {
        let Some(k) = values.iter().position(|v| !v.is_finite()) else {
            return Ok(());
        };
        self.sim.state = State::Error;
        let flight = self.me_flight();
        Err(self.error(&format!(
            "{}: {} = {} is not finite at t = {} s, x = {:?} ({}): the equations overflow \
             double precision at these states and parameters. The instance is now in the \
             Error state: fmi2Reset, or fmi2SetFMUstate to a saved state, to go on",
            f.name(),
            name(k),
            values[k],
            self.sim.start_time + flight.t,
            flight.y,
            hybrid::STATE_NAMES.join(", "),
        )))
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Fmi2Result {
        let f = Function::GetDerivatives;
        self.expect_len(f, "nx", dx.len(), hybrid::STATES)?;
        let d = self.me_flight().derivatives(&self.sim.params);
        self.computed(f, |k| format!("der({})", hybrid::STATE_NAMES[k]), &d)?;
        dx.copy_from_slice(&d);
        Ok(())
    }

    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> Fmi2Result {
        let f = Function::GetEventIndicators;
        self.expect_len(f, "ni", z.len(), hybrid::INDICATORS)?;
        let values = self.me_flight().event_indicators(&self.sim.params);
        self.computed(
            f,
            |k| format!("the event indicator {:?}", hybrid::Indicator::ALL[k]),
            &values,
        )?;
        z.copy_from_slice(&values);
        Ok(())
    }

    pub fn enter_event_mode(&mut self) -> Fmi2Result {
        self.sim.state = State::EventMode;
        Ok(())
    }

    pub fn enter_continuous_time_mode(&mut self) -> Fmi2Result {
        self.sim.state = State::ContinuousTimeMode;
        Ok(())
    }

    pub fn new_discrete_states(&mut self, info: &mut EventInfo) -> Fmi2Result {
        let p = self.sim.params;
        p.check_consistency()
            .map_err(|e| self.error(&format!("fmi2NewDiscreteStates: {e}")))?;
        // The event's decisions are taken along the motion (`Flight::event_update`): with
        // derivatives that overflow they would be nonsense (an infinite mass flow looks like
        // a flame-out at ignition).
        let d = self.sim.flight.derivatives(&p);
        let f = Function::NewDiscreteStates;
        self.computed(f, |k| format!("der({})", hybrid::STATE_NAMES[k]), &d)?;
        let (log, t0) = (&self.log, self.sim.start_time);
        let update = self.sim.flight.event_update(&p, &mut |m: Milestone| {
            if log.enabled(Category::Events) {
                log.log(Status::Ok, Category::Events, &m.after(t0).to_string());
            }
        });
        self.sim.ended |= update.terminate;
        *info = EventInfo {
            new_discrete_states_needed: FALSE,
            terminate_simulation: boolean(update.terminate),
            nominals_of_continuous_states_changed: FALSE,
            values_of_continuous_states_changed: boolean(update.states_changed),
            next_event_time_defined: boolean(update.next_time.is_some()),
            next_event_time: update.next_time.map_or(0.0, |t| t0 + t),
        };
        Ok(())
    }

    pub fn completed_integrator_step(&mut self) -> Fmi2Result {
        let p = self.sim.params;
        self.sim.flight.completed_step(&p);
        Ok(())
    }
}

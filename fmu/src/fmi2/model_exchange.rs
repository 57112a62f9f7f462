//! The model-exchange half of an instance: time and states from the host's solver, the
//! derivatives and event indicators back, and the event mode. No physics: the hybrid system
//! is `rocket3dof_model::hybrid`, on the instance's `Flight`; what FMI 3.0 Model Exchange does
//! alike is `shared::me`.

use rocket3dof_model::hybrid;
use rocket3dof_model::Flight;

use super::function::Function;
use super::instance::Instance;
use super::logger::Category;
use super::sim::State;
use super::status::Fmi2Result;
use super::types::{EventInfo, Status, FALSE, TRUE};
use crate::shared::me;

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
        me::expect_len(f.name(), what, n, want).map_err(|e| self.error(&e))
    }

    /// The flight whose states and indicators a host reads: in initialization mode, the one
    /// that starts from the parameters as they are.
    fn me_flight(&self) -> Flight {
        me::flight(&self.sim, self.sim.state == State::InitializationMode)
    }

    pub fn set_time(&mut self, time: f64) -> Fmi2Result {
        me::set_time(&mut self.sim, Function::SetTime.name(), time).map_err(|e| self.error(&e))
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Fmi2Result {
        let f = Function::SetContinuousStates.name();
        me::set_states(&mut self.sim, f, x).map_err(|e| self.error(&e))
    }

    pub fn get_continuous_states(&self, x: &mut [f64]) -> Fmi2Result {
        let f = Function::GetContinuousStates;
        self.expect_len(f, "nx", x.len(), hybrid::STATES)?;
        x.copy_from_slice(&self.me_flight().y);
        Ok(())
    }

    pub fn get_nominals(&self, x: &mut [f64]) -> Fmi2Result {
        let f = Function::GetNominalsOfContinuousStates.name();
        me::nominals(f, x).map_err(|e| self.error(&e))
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
        // The event's decisions are taken along the motion (`Flight::event_update`): with
        // derivatives that overflow they would be nonsense (an infinite mass flow looks like
        // a flame-out at ignition).
        let d = self.sim.flight.derivatives(&self.sim.params);
        let der = |k: usize| format!("der({})", hybrid::STATE_NAMES[k]);
        self.computed(Function::NewDiscreteStates, der, &d)?;
        let f = Function::NewDiscreteStates.name();
        let log = &self.log;
        let mut events = |line: &str| {
            if log.enabled(Category::Events) {
                log.log(Status::Ok, Category::Events, line);
            }
        };
        let update = me::event_update(&mut self.sim, f, &mut events);
        let update = update.map_err(|e| self.error(&e))?;
        *info = EventInfo {
            new_discrete_states_needed: FALSE,
            terminate_simulation: boolean(update.terminate),
            nominals_of_continuous_states_changed: FALSE,
            values_of_continuous_states_changed: boolean(update.states_changed),
            next_event_time_defined: boolean(update.next_time.is_some()),
            next_event_time: update.next_time.unwrap_or(0.0),
        };
        Ok(())
    }

    pub fn completed_integrator_step(&mut self) -> Fmi2Result {
        me::completed_step(&mut self.sim);
        Ok(())
    }
}

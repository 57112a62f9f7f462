//! The Model Exchange half of an FMI 3.0 instance: time and states from the host's solver,
//! the derivatives and event indicators back, Event Mode and Continuous-Time Mode. The same
//! as FMI 2.0's (`shared::me`); no physics: the hybrid system is `rocket3dof_model::hybrid`,
//! on the instance's `Flight`.

use rocket3dof_model::hybrid;
use rocket3dof_model::Flight;

use super::function::Function;
use super::instance::Instance;
use super::sim::State;
use super::status::Fmi3Result;
use super::types::Status;
use crate::fmi2::logger::Category;
use crate::shared::me;

/// What fmi3UpdateDiscreteStates returns.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DiscreteUpdate {
    pub discrete_states_need_update: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    pub next_event_time: Option<f64>,
}

impl Instance {
    fn expect_len(&self, f: Function, what: &str, n: usize, want: usize) -> Fmi3Result {
        me::expect_len(f.name(), what, n, want).map_err(|e| self.error(&e))
    }

    /// The flight whose states, derivatives and indicators a host reads: before the flight
    /// starts (Instantiated, Initialization Mode), the one that starts from the parameters as
    /// they are.
    pub(super) fn me_flight(&self) -> Flight {
        let before = matches!(
            self.sim.state,
            State::Instantiated | State::InitializationMode
        );
        me::flight(&self.sim, before)
    }

    pub fn set_time(&mut self, time: f64) -> Fmi3Result {
        me::set_time(&mut self.sim, Function::SetTime.name(), time).map_err(|e| self.error(&e))
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Fmi3Result {
        let f = Function::SetContinuousStates.name();
        me::set_states(&mut self.sim, f, x).map_err(|e| self.error(&e))
    }

    pub fn get_continuous_states(&self, x: &mut [f64]) -> Fmi3Result {
        let f = Function::GetContinuousStates;
        self.expect_len(f, "nContinuousStates", x.len(), hybrid::STATES)?;
        x.copy_from_slice(&self.me_flight().y);
        Ok(())
    }

    pub fn get_nominals(&self, x: &mut [f64]) -> Fmi3Result {
        let f = Function::GetNominalsOfContinuousStates.name();
        me::nominals(f, x).map_err(|e| self.error(&e))
    }

    pub fn get_derivatives(&self, dx: &mut [f64]) -> Fmi3Result {
        let f = Function::GetContinuousStateDerivatives;
        self.expect_len(f, "nContinuousStates", dx.len(), hybrid::STATES)?;
        dx.copy_from_slice(&self.me_flight().derivatives(&self.sim.params));
        Ok(())
    }

    pub fn get_event_indicators(&self, z: &mut [f64]) -> Fmi3Result {
        let f = Function::GetEventIndicators;
        self.expect_len(f, "nEventIndicators", z.len(), hybrid::INDICATORS)?;
        z.copy_from_slice(&self.me_flight().event_indicators(&self.sim.params));
        Ok(())
    }

    pub fn enter_event_mode(&mut self) -> Fmi3Result {
        self.sim.state = State::EventMode;
        Ok(())
    }

    pub fn enter_continuous_time_mode(&mut self) -> Fmi3Result {
        self.sim.state = State::ContinuousTimeMode;
        Ok(())
    }

    /// fmi3UpdateDiscreteStates: the event update; the end of the flight is
    /// terminateSimulation.
    pub fn update_discrete_states(&mut self) -> Result<DiscreteUpdate, super::status::Fmi3Error> {
        let f = Function::UpdateDiscreteStates.name();
        let log = &self.log;
        let mut events = |line: &str| {
            if log.enabled(Category::Events) {
                log.log(Status::Ok, Category::Events, line);
            }
        };
        let update = me::event_update(&mut self.sim, f, &mut events);
        let update = update.map_err(|e| self.error(&e))?;
        if update.terminate && self.log.enabled(Category::Events) {
            let what = self.sim.flight.end().expect("the flight has ended");
            self.log.log(
                Status::Ok,
                Category::Events,
                &format!(
                    "{what} at t = {} s: the flight has ended (terminateSimulation = true)",
                    self.sim.time
                ),
            );
        }
        Ok(DiscreteUpdate {
            discrete_states_need_update: false,
            terminate_simulation: update.terminate,
            nominals_of_continuous_states_changed: false,
            values_of_continuous_states_changed: update.states_changed,
            next_event_time: update.next_time,
        })
    }

    /// fmi3CompletedIntegratorStep: (enterEventMode, terminateSimulation). The FMU has no
    /// step events, and the end of the flight is an event (ground impact, or apogee with
    /// end_at_apogee), reported by fmi3UpdateDiscreteStates.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), super::status::Fmi3Error> {
        me::completed_step(&mut self.sim);
        Ok((false, self.sim.ended))
    }
}

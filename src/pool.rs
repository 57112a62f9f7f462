//! Worker threads, each with its own FMU instance (FMI allows parallel instances), flying
//! batches of candidates: the finite-difference gradient and the line-search trials of one
//! SQP iteration go out as one batch.
//!
//! A pool made `with_gradients` gives each worker a second instance, initialized with the
//! FMU's `sensitivities` on, that flies the candidates whose gradient is asked for and reads
//! the gradient outputs with the summary. Every flight counts once in `flights`; those of the
//! second instances are also counted in `gradient_flights`.

use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::Arc;
use std::thread::JoinHandle;

use crate::flight::{End, FlightSummary, Flyer, FLIGHT_LIMIT_S};
use crate::fmu::{Fmu, SENSITIVITIES};
use crate::variables::Value;

/// A candidate's index in its batch, its parameters, and whether to fly it with gradients.
type Job = (usize, Vec<f64>, bool);
type Answer = (usize, Flown);

/// A flight's summary and the outputs read with it (none for a flight without gradients),
/// or why it failed.
pub type Flown = Result<(FlightSummary, Vec<f64>), String>;

pub struct Pool {
    jobs: Vec<Sender<Job>>,
    answers: Receiver<Answer>,
    handles: Vec<JoinHandle<()>>,
    flights: usize,
    gradient_flights: usize,
    /// Wall time spent flying batches, s.
    flight_s: f64,
    /// Whether the workers have instances with sensitivities.
    gradients: bool,
}

impl Pool {
    /// `workers` threads whose instances are initialized with `setup` and fly candidates by
    /// setting the Real parameters `names`.
    pub fn new(
        fmu: Arc<Fmu>,
        setup: Vec<(String, Value)>,
        names: Vec<String>,
        workers: usize,
    ) -> Result<Self, String> {
        Self::start(fmu, setup, names, None, workers)
    }

    /// As `new`, and each worker has a second instance with `sensitivities` on, whose flights
    /// (`fly_with_gradients`) read the Real outputs `outputs` (the gradient of h_max with
    /// respect to `names`, `fmu::sensitivity_of`) with the summary.
    pub fn with_gradients(
        fmu: Arc<Fmu>,
        setup: Vec<(String, Value)>,
        names: Vec<String>,
        outputs: Vec<String>,
        workers: usize,
    ) -> Result<Self, String> {
        Self::start(fmu, setup, names, Some(outputs), workers)
    }

    fn start(
        fmu: Arc<Fmu>,
        setup: Vec<(String, Value)>,
        names: Vec<String>,
        outputs: Option<Vec<String>>,
        workers: usize,
    ) -> Result<Self, String> {
        let vrs = fmu.vrs(&names).map_err(|e| e.to_string())?;
        let output_vrs = match &outputs {
            Some(o) => Some(fmu.vrs(o).map_err(|e| e.to_string())?),
            None => None,
        };
        let (answer_tx, answers) = channel::<Answer>();
        let (ready_tx, ready) = channel::<Result<(), String>>();
        let mut jobs = Vec::new();
        let mut handles = Vec::new();
        for _ in 0..workers.max(1) {
            let (job_tx, job_rx) = channel::<Job>();
            jobs.push(job_tx);
            let (fmu, setup, vrs) = (fmu.clone(), setup.clone(), vrs.clone());
            let output_vrs = output_vrs.clone();
            let (answer_tx, ready_tx) = (answer_tx.clone(), ready_tx.clone());
            handles.push(std::thread::spawn(move || {
                let made = Flyer::new(&fmu, &setup).and_then(|plain| {
                    let sensitive = match &output_vrs {
                        Some(_) => {
                            let mut s = setup.clone();
                            s.push((SENSITIVITIES.into(), Value::Boolean(true)));
                            Some(Flyer::new(&fmu, &s)?)
                        }
                        None => None,
                    };
                    Ok((plain, sensitive))
                });
                let (mut plain, mut sensitive) = match made {
                    Ok(f) => {
                        let _ = ready_tx.send(Ok(()));
                        f
                    }
                    Err(e) => {
                        let _ = ready_tx.send(Err(e.to_string()));
                        return;
                    }
                };
                for (i, values, gradient) in job_rx {
                    let r = match (gradient, &mut sensitive, &output_vrs) {
                        (true, Some(flyer), Some(outputs)) => flyer
                            .fly_reading(&vrs, &values, outputs)
                            .map_err(|e| e.to_string())
                            .and_then(|(s, g)| {
                                // The gradient is h_max's at the apogee: a flight that
                                // ends without one has none.
                                if s.end != End::Limit {
                                    Ok((s, g))
                                } else {
                                    Err(format!(
                                        "no apogee within {FLIGHT_LIMIT_S} s: h_max has no \
                                         gradient"
                                    ))
                                }
                            }),
                        (true, ..) => unreachable!("fly_with_gradients checks the pool"),
                        (false, ..) => plain
                            .fly(&vrs, &values)
                            .map(|s| (s, Vec::new()))
                            .map_err(|e| e.to_string()),
                    };
                    if answer_tx.send((i, r)).is_err() {
                        return;
                    }
                }
            }));
        }
        for _ in 0..handles.len() {
            ready.recv().map_err(|e| e.to_string())??;
        }
        Ok(Self {
            jobs,
            answers,
            handles,
            flights: 0,
            gradient_flights: 0,
            flight_s: 0.0,
            gradients: outputs.is_some(),
        })
    }

    fn run(&mut self, batch: &[Vec<f64>], gradient: bool) -> Vec<Flown> {
        let started = std::time::Instant::now();
        for (i, values) in batch.iter().enumerate() {
            self.jobs[i % self.jobs.len()]
                .send((i, values.clone(), gradient))
                .expect("worker alive");
        }
        let mut out: Vec<Option<Flown>> = vec![None; batch.len()];
        for _ in 0..batch.len() {
            let (i, r) = self.answers.recv().expect("worker alive");
            out[i] = Some(r);
        }
        self.flights += batch.len();
        self.flight_s += started.elapsed().as_secs_f64();
        if gradient {
            self.gradient_flights += batch.len();
        }
        out.into_iter()
            .map(|r| r.expect("every job answered"))
            .collect()
    }

    /// Fly a batch; the answers come back in the batch's order.
    pub fn fly(&mut self, batch: &[Vec<f64>]) -> Vec<Result<FlightSummary, String>> {
        self.run(batch, false)
            .into_iter()
            .map(|r| r.map(|(s, _)| s))
            .collect()
    }

    /// Fly a batch on the instances with sensitivities: each summary with the outputs of
    /// `with_gradients`, in their order. A pool made with `new` answers every candidate
    /// with an error.
    pub fn fly_with_gradients(&mut self, batch: &[Vec<f64>]) -> Vec<Flown> {
        if !self.gradients {
            let none = "this pool has no instances with sensitivities".to_string();
            return vec![Err(none); batch.len()];
        }
        self.run(batch, true)
    }

    /// Whether `fly_with_gradients` can fly.
    pub fn has_gradients(&self) -> bool {
        self.gradients
    }

    /// Flights flown so far, with and without gradients.
    pub fn flights(&self) -> usize {
        self.flights
    }

    /// Of `flights`, those flown with sensitivities.
    pub fn gradient_flights(&self) -> usize {
        self.gradient_flights
    }

    /// Wall time spent flying batches so far, s (the reports' `flight_s`).
    pub fn flight_seconds(&self) -> f64 {
        self.flight_s
    }
}

impl Drop for Pool {
    fn drop(&mut self) {
        self.jobs.clear(); // closes the channels: the workers' loops end
        for h in self.handles.drain(..) {
            let _ = h.join();
        }
    }
}

//! Worker threads, each with its own FMU instance (FMI allows parallel instances), flying
//! batches of candidates: the finite-difference gradient and the line-search trials of one
//! SQP iteration go out as one batch.

use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::Arc;
use std::thread::JoinHandle;

use crate::fmu::{FlightSummary, Flyer, Fmu};
use crate::variables::Value;

type Job = (usize, Vec<f64>);
type Answer = (usize, Result<FlightSummary, String>);

pub struct Pool {
    jobs: Vec<Sender<Job>>,
    answers: Receiver<Answer>,
    handles: Vec<JoinHandle<()>>,
    flights: usize,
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
        let vrs = fmu.vrs(&names).map_err(|e| e.to_string())?;
        let (answer_tx, answers) = channel::<Answer>();
        let (ready_tx, ready) = channel::<Result<(), String>>();
        let mut jobs = Vec::new();
        let mut handles = Vec::new();
        for _ in 0..workers.max(1) {
            let (job_tx, job_rx) = channel::<Job>();
            jobs.push(job_tx);
            let (fmu, setup, vrs) = (fmu.clone(), setup.clone(), vrs.clone());
            let (answer_tx, ready_tx) = (answer_tx.clone(), ready_tx.clone());
            handles.push(std::thread::spawn(move || {
                let mut flyer = match Flyer::new(&fmu, &setup) {
                    Ok(f) => {
                        let _ = ready_tx.send(Ok(()));
                        f
                    }
                    Err(e) => {
                        let _ = ready_tx.send(Err(e.to_string()));
                        return;
                    }
                };
                for (i, values) in job_rx {
                    let r = flyer.fly(&vrs, &values).map_err(|e| e.to_string());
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
        })
    }

    /// Fly a batch; the answers come back in the batch's order.
    pub fn fly(&mut self, batch: &[Vec<f64>]) -> Vec<Result<FlightSummary, String>> {
        for (i, values) in batch.iter().enumerate() {
            self.jobs[i % self.jobs.len()]
                .send((i, values.clone()))
                .expect("worker alive");
        }
        let mut out: Vec<Option<Result<FlightSummary, String>>> = vec![None; batch.len()];
        for _ in 0..batch.len() {
            let (i, r) = self.answers.recv().expect("worker alive");
            out[i] = Some(r);
        }
        self.flights += batch.len();
        out.into_iter()
            .map(|r| r.expect("every job answered"))
            .collect()
    }

    /// Flights flown so far.
    pub fn flights(&self) -> usize {
        self.flights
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

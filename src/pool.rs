//! The host's one worker pool, [`Workers`]: threads that each hold their own FMU instances
//! (FMI allows parallel instances, never one instance on two threads at once), take jobs
//! from one queue as they come free, and answer in the order the jobs were given. The
//! optimizer flies its batches of candidates on it ([`Pool`]: the finite-difference
//! gradient and the line-search trials of one SQP iteration go out as one batch), and a
//! dispersion campaign its samples, a chunk a job (`dispersion/flights.rs`).
//!
//! The optimizer's pool has one of its workers on the caller's own thread
//! ([`Workers::start_on_caller`]), which takes jobs while the caller waits: its first stage's
//! batches of one candidate then stay on that thread.
//!
//! A worker that panics answers its job with the panic's message and ends (its instances
//! may be left in any state); the others go on, and once none is left every job still
//! owed is answered with an error. No panic crosses to the caller's thread.

use std::collections::{BTreeMap, VecDeque};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::mpsc::{channel, Receiver};
use std::sync::{Arc, Condvar, Mutex, MutexGuard, PoisonError};
use std::thread::JoinHandle;

use crate::flight::{End, FlightSummary, Flyer, FLIGHT_LIMIT_S};
use crate::fmu::{Fmu, SENSITIVITIES};
use crate::variables::Value;

/// A job's answer, or why the worker could not give it (it panicked, or none is left).
pub type Answer<A> = Result<A, String>;

/// The jobs not yet taken by a worker, each with its number. An idle worker waits on the
/// condition variable, not on the lock, so that a job wakes one worker and no other.
struct Queue<J> {
    jobs: Mutex<Jobs<J>>,
    given: Condvar,
}

struct Jobs<J> {
    waiting: VecDeque<(u64, J)>,
    /// Set when the pool is dropped: the workers end, and the jobs waiting are dropped.
    closed: bool,
}

impl<J> Queue<J> {
    /// The lock; a poisoned one still holds the queue (no panic happens while it is held).
    fn lock(&self) -> MutexGuard<'_, Jobs<J>> {
        self.jobs.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// The next job, waiting for one; None once the pool is dropped.
    fn next(&self) -> Option<(u64, J)> {
        let mut jobs = self.lock();
        loop {
            if jobs.closed {
                return None;
            }
            if let Some(job) = jobs.waiting.pop_front() {
                return Some(job);
            }
            jobs = self
                .given
                .wait(jobs)
                .unwrap_or_else(PoisonError::into_inner);
        }
    }
}

/// The worker on the caller's thread ([`Workers::start_on_caller`]): its state and work in
/// one closure, which answers a job or says how it panicked.
type CallerWorker<J, A> = Box<dyn FnMut(J) -> Answer<A>>;

/// Worker threads answering jobs `J` with `A`, in the jobs' order.
pub struct Workers<J, A> {
    queue: Arc<Queue<J>>,
    answers: Receiver<(u64, Answer<A>)>,
    /// Answers that came before an earlier job's.
    early: BTreeMap<u64, Answer<A>>,
    /// Jobs given and answers taken so far: the next answer is job `taken`'s.
    given: u64,
    taken: u64,
    handles: Vec<JoinHandle<()>>,
    /// A worker on the caller's thread, which takes waiting jobs while the caller waits for
    /// an answer (None without one, or once it has panicked).
    caller: Option<CallerWorker<J, A>>,
}

/// The default number of workers: one per core.
pub fn default_workers() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

impl<J: Send + 'static, A: Send + 'static> Workers<J, A> {
    /// `workers` threads (at least one), each with the state `make` gives it (its FMU
    /// instances), answering each job with `work`. Fails with the first worker's error if
    /// any cannot make its state.
    pub fn start<W: 'static, M, F>(workers: usize, make: M, work: F) -> Result<Self, String>
    where
        M: Fn() -> Result<W, String> + Send + Sync + 'static,
        F: Fn(&mut W, J) -> A + Send + Sync + 'static,
    {
        Self::start_with(workers.max(1), false, make, work)
    }

    /// As [`Workers::start`], with one of the `workers` on the caller's thread: it makes its
    /// state here and answers jobs whenever the caller waits for one. A batch of one job
    /// then needs no other thread: the SQP's first stage flies one candidate at a time, and
    /// handing each to a thread and back cost 88 us a flight with two workers (a flight of
    /// the paper's neutral curve with sensitivities takes 205 us). The workers are no longer
    /// `Send` then: they stay on the thread that started them.
    pub fn start_on_caller<W: 'static, M, F>(
        workers: usize,
        make: M,
        work: F,
    ) -> Result<Self, String>
    where
        M: Fn() -> Result<W, String> + Send + Sync + 'static,
        F: Fn(&mut W, J) -> A + Send + Sync + 'static,
    {
        Self::start_with(workers.max(1) - 1, true, make, work)
    }

    fn start_with<W: 'static, M, F>(
        threads: usize,
        on_caller: bool,
        make: M,
        work: F,
    ) -> Result<Self, String>
    where
        M: Fn() -> Result<W, String> + Send + Sync + 'static,
        F: Fn(&mut W, J) -> A + Send + Sync + 'static,
    {
        let (make, work) = (Arc::new(make), Arc::new(work));
        let queue = Arc::new(Queue {
            jobs: Mutex::new(Jobs {
                waiting: VecDeque::new(),
                closed: false,
            }),
            given: Condvar::new(),
        });
        let (answer_tx, answers) = channel();
        let (ready_tx, ready) = channel::<Result<(), String>>();
        let mut handles = Vec::new();
        for _ in 0..threads {
            let (make, work, queue) = (make.clone(), work.clone(), queue.clone());
            let (answer_tx, ready_tx) = (answer_tx.clone(), ready_tx.clone());
            handles.push(std::thread::spawn(move || {
                let mut state = match made(&*make) {
                    Ok(state) => {
                        let _ = ready_tx.send(Ok(()));
                        state
                    }
                    Err(e) => {
                        let _ = ready_tx.send(Err(e));
                        return;
                    }
                };
                drop(ready_tx);
                while let Some((i, job)) = queue.next() {
                    let answer = answered(&*work, &mut state, job);
                    // A worker that panicked ends: its instances may be left in any state.
                    let panicked = answer.is_err();
                    if answer_tx.send((i, answer)).is_err() || panicked {
                        return;
                    }
                }
            }));
        }
        drop(ready_tx);
        let caller = if on_caller {
            let mut state = match made(&*make) {
                Ok(state) => state,
                Err(e) => {
                    queue.lock().closed = true;
                    queue.given.notify_all();
                    return Err(e);
                }
            };
            let worker: CallerWorker<J, A> = Box::new(move |job| answered(&*work, &mut state, job));
            Some(worker)
        } else {
            None
        };
        let pool = Self {
            queue,
            answers,
            early: BTreeMap::new(),
            given: 0,
            taken: 0,
            handles,
            caller,
        };
        for _ in 0..pool.handles.len() {
            match ready.recv() {
                Ok(Ok(())) => {}
                Ok(Err(e)) => return Err(e),
                Err(_) => return Err("a worker ended before it was ready".into()),
            }
        }
        Ok(pool)
    }

    /// Give a job; its answer comes from [`Workers::take`] after those of the jobs before.
    pub fn give(&mut self, job: J) {
        let i = self.given;
        self.given += 1;
        self.queue.lock().waiting.push_back((i, job));
        self.queue.given.notify_one();
    }

    /// Jobs given whose answers are not taken yet.
    pub fn owed(&self) -> usize {
        (self.given - self.taken) as usize
    }

    /// The answer to the first job whose answer is not taken yet, waiting for it; None if
    /// every answer is taken.
    pub fn take(&mut self) -> Option<Answer<A>> {
        if self.taken == self.given {
            return None;
        }
        let i = self.taken;
        self.taken += 1;
        while !self.early.contains_key(&i) {
            // A worker on this thread takes a waiting job rather than wait.
            if let Some(caller) = self.caller.as_mut() {
                let job = self.queue.lock().waiting.pop_front();
                if let Some((k, job)) = job {
                    let answer = caller(job);
                    if answer.is_err() {
                        // It panicked: its instances may be left in any state.
                        self.caller = None;
                    }
                    self.early.insert(k, answer);
                    continue;
                }
            }
            match self.answers.recv() {
                Ok((k, answer)) => {
                    self.early.insert(k, answer);
                }
                // Every worker has ended (each answered the job it panicked on).
                Err(_) => return Some(Err(NO_WORKER.into())),
            }
        }
        self.early.remove(&i)
    }

    /// Give every job of `batch` and wait for their answers, in the batch's order.
    pub fn run(&mut self, batch: impl IntoIterator<Item = J>) -> Vec<Answer<A>> {
        let before = self.owed();
        batch.into_iter().for_each(|job| self.give(job));
        // Answers owed from before the batch are not the batch's.
        (0..before).for_each(|_| drop(self.take()));
        std::iter::from_fn(|| self.take()).collect()
    }
}

const NO_WORKER: &str = "no worker is left to fly: every one has panicked";

/// A worker's state from `make`, or why there is none (its error, or how it panicked).
fn made<W>(make: &dyn Fn() -> Result<W, String>) -> Result<W, String> {
    catch_unwind(AssertUnwindSafe(make))
        .unwrap_or_else(|p| Err(panicked("making its FMU instances", p)))
}

/// `work`'s answer to `job` on `state`, or how it panicked.
fn answered<W, J, A>(work: &dyn Fn(&mut W, J) -> A, state: &mut W, job: J) -> Answer<A> {
    catch_unwind(AssertUnwindSafe(|| work(state, job))).map_err(|p| panicked("flying", p))
}

/// A panic's message, as an error of the job.
fn panicked(doing: &str, payload: Box<dyn std::any::Any + Send>) -> String {
    let message = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(no message)".into());
    format!("a worker panicked {doing}: {message}")
}

impl<J, A> Drop for Workers<J, A> {
    fn drop(&mut self) {
        self.queue.lock().closed = true;
        self.queue.given.notify_all();
        for h in self.handles.drain(..) {
            let _ = h.join();
        }
    }
}

/// A candidate's parameters, and whether to fly it with gradients.
type Candidate = (Vec<f64>, bool);

/// A flight's summary and the outputs read with it (none for a flight without gradients),
/// or why it failed.
pub type Flown = Result<(FlightSummary, Vec<f64>), String>;

/// The optimizer's candidates, flown in batches on [`Workers`], each worker with an
/// instance restored from its snapshot per candidate.
///
/// A pool made `with_gradients` gives each worker a second instance, initialized with the
/// FMU's `sensitivities` on, that flies the candidates whose gradient is asked for and reads
/// the gradient outputs with the summary. Every flight counts once in `flights`; those of the
/// second instances are also counted in `gradient_flights`.
pub struct Pool {
    workers: Workers<Candidate, Flown>,
    flights: usize,
    gradient_flights: usize,
    /// Wall time spent flying batches, s.
    flight_s: f64,
    /// Whether the workers have instances with sensitivities.
    gradients: bool,
}

impl Pool {
    /// `workers` workers (one on the calling thread, `Workers::start_on_caller`) whose
    /// instances are initialized with `setup` and fly candidates by setting the Real
    /// parameters `names`.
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
        let text = |e: crate::fmu::Error| e.to_string();
        let vrs = fmu.vrs(&names).map_err(text)?;
        let output_vrs = match &outputs {
            Some(o) => Some(fmu.vrs(o).map_err(text)?),
            None => None,
        };
        let gradients = output_vrs.is_some();
        let make = move || {
            let plain = Flyer::new(&fmu, &setup).map_err(text)?;
            let sensitive = match gradients {
                true => {
                    let mut s = setup.clone();
                    s.push((SENSITIVITIES.into(), Value::Boolean(true)));
                    Some(Flyer::new(&fmu, &s).map_err(text)?)
                }
                false => None,
            };
            Ok((plain, sensitive))
        };
        let work = move |(plain, sensitive): &mut (Flyer, Option<Flyer>),
                         (values, gradient): Candidate| {
            match (gradient, sensitive, &output_vrs) {
                (true, Some(flyer), Some(outputs)) => flyer
                    .fly_reading(&vrs, &values, outputs)
                    .map_err(text)
                    .and_then(|(s, g)| {
                        // The gradient is h_max's at the apogee: a flight that ends
                        // without one has none.
                        if s.end != End::Limit {
                            Ok((s, g))
                        } else {
                            Err(format!(
                                "no apogee within {FLIGHT_LIMIT_S} s: h_max has no gradient"
                            ))
                        }
                    }),
                (true, ..) => Err("this pool has no instances with sensitivities".into()),
                (false, ..) => plain
                    .fly(&vrs, &values)
                    .map(|s| (s, Vec::new()))
                    .map_err(text),
            }
        };
        Ok(Self {
            workers: Workers::start_on_caller(workers, make, work)?,
            flights: 0,
            gradient_flights: 0,
            flight_s: 0.0,
            gradients,
        })
    }

    fn run(&mut self, batch: &[Vec<f64>], gradient: bool) -> Vec<Flown> {
        let started = std::time::Instant::now();
        let jobs = batch.iter().map(|values| (values.clone(), gradient));
        let out = self.workers.run(jobs);
        self.flights += batch.len();
        self.flight_s += started.elapsed().as_secs_f64();
        if gradient {
            self.gradient_flights += batch.len();
        }
        out.into_iter()
            .map(|answer| answer.and_then(|f| f))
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn answers_come_in_the_order_of_the_jobs_however_the_workers_go() {
        // Later jobs are quicker: they finish first, and wait for the earlier ones.
        let mut w = Workers::start(
            3,
            || Ok(0usize),
            |done: &mut usize, k: u64| {
                std::thread::sleep(std::time::Duration::from_millis(20 - k));
                *done += 1;
                k * k
            },
        )
        .unwrap();
        let answers: Vec<u64> = w.run(0..12).into_iter().map(Result::unwrap).collect();
        assert_eq!(answers, (0..12).map(|k| k * k).collect::<Vec<_>>());
        w.give(5);
        assert_eq!(w.owed(), 1);
        assert_eq!(w.take(), Some(Ok(25)));
        assert_eq!(w.take(), None);
    }

    #[test]
    fn a_panic_is_the_jobs_error_and_the_others_go_on() {
        let mut w = Workers::start(
            2,
            || Ok(()),
            |_: &mut (), k: u32| {
                if k == 3 {
                    panic!("job {k} breaks");
                }
                k
            },
        )
        .unwrap();
        let answers = w.run(0..6);
        assert_eq!(answers[2], Ok(2));
        let e = answers[3].as_ref().unwrap_err();
        assert!(e.contains("panicked") && e.contains("job 3 breaks"), "{e}");
        assert_eq!(answers[5], Ok(5), "the other worker flies on");
        // Once no worker is left, every job is answered with an error.
        let answers = w.run([3, 4]);
        assert!(answers[0].is_err() && answers[1].is_err(), "{answers:?}");
    }

    /// With a worker on the caller's thread, a pool of one flies every job there, and a pool
    /// of three answers in the jobs' order with some jobs flown there; once that worker has
    /// panicked the others fly on.
    #[test]
    fn a_worker_on_the_callers_thread_answers_in_order_and_panics_apart() {
        let caller = std::thread::current().id();
        let mut one = Workers::start_on_caller(
            1,
            || Ok(()),
            |_: &mut (), k: u64| (k, std::thread::current().id()),
        )
        .unwrap();
        for (k, answer) in one.run(0..5).into_iter().enumerate() {
            assert_eq!(answer, Ok((k as u64, caller)));
        }
        let mut three = Workers::start_on_caller(
            3,
            || Ok(()),
            |_: &mut (), k: u64| {
                std::thread::sleep(std::time::Duration::from_millis(12 - k));
                (k * k, std::thread::current().id())
            },
        )
        .unwrap();
        let answers = three.run(0..12);
        let squares: Vec<u64> = answers.iter().map(|a| a.as_ref().unwrap().0).collect();
        assert_eq!(squares, (0..12).map(|k| k * k).collect::<Vec<_>>());
        assert!(answers.iter().any(|a| a.as_ref().unwrap().1 == caller));
        assert!(answers.iter().any(|a| a.as_ref().unwrap().1 != caller));
        // A panic of the caller's worker (the only one) is its job's error; after it no
        // worker is left.
        let mut breaks = Workers::start_on_caller(
            1,
            || Ok(()),
            |_: &mut (), k: u32| {
                if k == 1 {
                    panic!("job {k} breaks");
                }
                k
            },
        )
        .unwrap();
        let answers = breaks.run(0..3);
        assert_eq!(answers[0], Ok(0));
        let e = answers[1].as_ref().unwrap_err();
        assert!(e.contains("panicked") && e.contains("job 1 breaks"), "{e}");
        assert_eq!(answers[2], Err(NO_WORKER.to_string()));
        let e = Workers::<(), ()>::start_on_caller(2, || Err::<(), _>("no FMU".into()), |_, _| ())
            .err()
            .unwrap();
        assert_eq!(e, "no FMU");
    }

    #[test]
    fn a_worker_that_cannot_start_fails_the_pool() {
        let e = Workers::<(), ()>::start(2, || Err::<(), _>("no FMU".to_string()), |_, _| ())
            .err()
            .unwrap();
        assert_eq!(e, "no FMU");
        let e = Workers::<(), ()>::start(1, || -> Result<(), String> { panic!("boom") }, |_, _| ())
            .err()
            .unwrap();
        assert!(e.contains("boom"), "{e}");
    }
}

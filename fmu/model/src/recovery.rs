//! Recovery devices (parachutes): when each is triggered and deployed, and the drag area the
//! deployed ones add to the body's.
//!
//! Device k (of the first `chute_n`) is triggered by its `chute_trigger`: the apogee, the
//! descent through `chute_altitude[k]` above the pad, or the motor's end (flame-out or
//! `t_burn`, whichever comes first). It deploys `chute_delay[k]` after its trigger, and its
//! drag area grows linearly from 0 to `chute_cds[k]` over `chute_fill[k]` (at once when 0).
//! Deployed areas add: a drogue stays attached when the main opens, and the body's own drag
//! keeps acting. Every change of the drag area's formula (a deployment, the end of a fill) is
//! an event at an exact time, so the integrator never steps across one.

use crate::params::{ChuteTrigger, Params, CHUTES};

/// A time not yet reached (times are since ignition, never negative).
const NOT_YET: f64 = -1.0;

/// Each device's trigger and deployment time, [`NOT_YET`] before.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Chutes {
    pub triggered: [f64; CHUTES],
    pub deployed: [f64; CHUTES],
}

impl Default for Chutes {
    fn default() -> Self {
        Self {
            triggered: [NOT_YET; CHUTES],
            deployed: [NOT_YET; CHUTES],
        }
    }
}

/// Two times within rounding of each other: the same event.
fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + a.abs())
}

impl Chutes {
    /// Device `k` has deployed.
    pub fn is_deployed(&self, k: usize) -> bool {
        self.deployed[k] >= 0.0
    }

    /// Devices deployed so far.
    pub fn count(&self) -> usize {
        self.deployed.iter().filter(|&&t| t >= 0.0).count()
    }

    /// Whether device `k` is in use and waits for `trigger`.
    pub fn waits_for(&self, p: &Params, k: usize, trigger: ChuteTrigger) -> bool {
        p.chutes().contains(&k) && self.triggered[k] < 0.0 && p.chute_trigger[k] == trigger
    }

    /// Whether some device in use waits for `trigger`.
    pub fn any_waits_for(&self, p: &Params, trigger: ChuteTrigger) -> bool {
        p.chutes().any(|k| self.waits_for(p, k, trigger))
    }

    /// The deployed devices' drag area from time `t` until the next [`Chutes::next_time`],
    /// m2: (a, b) with area a + b t.
    pub fn area(&self, p: &Params, t: f64) -> (f64, f64) {
        let (mut a, mut b) = (0.0, 0.0);
        for k in p.chutes().filter(|&k| self.is_deployed(k)) {
            let (cds, fill, t0) = (p.chute_cds[k], p.chute_fill[k], self.deployed[k]);
            if fill > 0.0 && t < t0 + fill && !same_time(t, t0 + fill) {
                // cds (t - t0) / fill
                let rate = cds / fill;
                (a, b) = (a - rate * t0, b + rate);
            } else {
                a += cds;
            }
        }
        (a, b)
    }

    /// The next time after `t` at which the drag area's formula changes: a triggered
    /// device's deployment, or a deployed one's end of fill. Infinite when there is none.
    pub fn next_time(&self, p: &Params, t: f64) -> f64 {
        let mut next = f64::INFINITY;
        for k in p.chutes() {
            let due = if self.is_deployed(k) {
                self.deployed[k] + p.chute_fill[k]
            } else if self.triggered[k] >= 0.0 {
                self.triggered[k] + p.chute_delay[k]
            } else {
                continue;
            };
            if due > t && !same_time(due, t) {
                next = next.min(due);
            }
        }
        next
    }

    /// Trigger device `k` at time `t`.
    pub fn trigger(&mut self, k: usize, t: f64) {
        if self.triggered[k] < 0.0 {
            self.triggered[k] = t;
        }
    }

    /// Trigger every device in use that waits for `trigger`, at time `t`.
    pub fn trigger_all(&mut self, p: &Params, trigger: ChuteTrigger, t: f64) {
        for k in p.chutes() {
            if self.waits_for(p, k, trigger) {
                self.trigger(k, t);
            }
        }
    }

    /// Deploy, at time `t`, the triggered devices whose delay has run out by then; calls
    /// `deployed` with each.
    pub fn deploy_due(&mut self, p: &Params, t: f64, mut deployed: impl FnMut(usize)) -> bool {
        let mut any = false;
        for k in p.chutes() {
            let trigger = self.triggered[k];
            if trigger < 0.0 || self.is_deployed(k) {
                continue;
            }
            let due = trigger + p.chute_delay[k];
            if t >= due || same_time(t, due) {
                self.deployed[k] = t;
                deployed(k);
                any = true;
            }
        }
        any
    }

    /// The times as words of a saved state.
    pub fn to_words(&self) -> [f64; 2 * CHUTES] {
        let mut w = [0.0; 2 * CHUTES];
        w[..CHUTES].copy_from_slice(&self.triggered);
        w[CHUTES..].copy_from_slice(&self.deployed);
        w
    }

    /// The times of [`Chutes::to_words`]; an error names a time that cannot be.
    pub fn from_words(w: &[f64]) -> Result<Self, String> {
        let mut c = Self::default();
        for k in 0..CHUTES {
            (c.triggered[k], c.deployed[k]) = (w[k], w[CHUTES + k]);
            for (what, x) in [("trigger", w[k]), ("deployment", w[CHUTES + k])] {
                if x != NOT_YET && x < 0.0 {
                    return Err(format!("recovery device {} has {what} time {x} s", k + 1));
                }
            }
            if c.deployed[k] >= 0.0 && c.triggered[k] < 0.0 {
                return Err(format!(
                    "recovery device {} is deployed without a trigger",
                    k + 1
                ));
            }
        }
        Ok(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_chutes() -> Params {
        let mut p = Params {
            chute_n: 2,
            ..Params::default()
        };
        p.chute_cds[..2].copy_from_slice(&[1.0, 10.0]);
        p.chute_delay[..2].copy_from_slice(&[1.5, 0.0]);
        p.chute_fill[..2].copy_from_slice(&[0.0, 2.0]);
        p.chute_trigger[1] = ChuteTrigger::Altitude;
        p
    }

    #[test]
    fn devices_deploy_after_their_delay_and_fill_linearly() {
        let p = two_chutes();
        let mut c = Chutes::default();
        c.trigger_all(&p, ChuteTrigger::Apogee, 30.0);
        assert_eq!(c.triggered[..2], [30.0, NOT_YET]);
        assert_eq!(c.next_time(&p, 30.0), 31.5);
        assert!(!c.deploy_due(&p, 31.0, |_| ()));
        let mut seen = vec![];
        assert!(c.deploy_due(&p, 31.5, |k| seen.push(k)));
        assert_eq!((seen, c.count()), (vec![0], 1));
        assert_eq!(c.area(&p, 40.0), (1.0, 0.0));
        assert_eq!(c.next_time(&p, 31.5), f64::INFINITY);
        // The main, at 100 s: 5 m2 half-way through its fill, then all of it.
        c.trigger(1, 100.0);
        c.deploy_due(&p, 100.0, |_| ());
        let (a, b) = c.area(&p, 100.0);
        assert!((a + b * 101.0 - 6.0).abs() < 1e-12);
        assert_eq!(c.next_time(&p, 100.0), 102.0);
        assert_eq!(c.area(&p, 102.0), (11.0, 0.0));
        assert_eq!(Chutes::from_words(&c.to_words()), Ok(c));
    }

    #[test]
    fn devices_beyond_chute_n_do_nothing() {
        let mut p = two_chutes();
        p.chute_n = 0;
        let mut c = Chutes::default();
        c.trigger_all(&p, ChuteTrigger::Apogee, 30.0);
        assert!(!c.deploy_due(&p, 1e9, |_| ()));
        assert_eq!(c.area(&p, 1e9), (0.0, 0.0));
    }
}

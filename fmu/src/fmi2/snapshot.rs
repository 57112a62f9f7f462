//! Serialized FMU states: a versioned, checksummed byte layout of `Sim`, read back with every
//! value checked (parameters through the variable table's rules), so arbitrary bytes give
//! an error, never a broken instance.

use super::instance::{Sim, State};
use crate::model::dynamics::Phase;
use crate::model::flight::Stats;
use crate::vars::{self, Causality, Type, Value};

const MAGIC: &[u8; 8] = b"R3DOFSTA";
/// Bump when the layout changes; older bytes are then refused with a clear message.
pub const VERSION: u32 = 1;

fn parameters() -> impl Iterator<Item = &'static vars::Variable> {
    vars::variables()
        .iter()
        .filter(|v| v.causality != Causality::Output)
}

/// Bytes of a serialized state.
pub fn size() -> usize {
    let header = MAGIC.len() + 4;
    let sim = 1 + 5 * 8 + 1;
    let flight = 8 + 6 * 8 + 3 + 3 * 8 + 1 + 3 * 8;
    header + sim + parameters().count() * 8 + flight + 8
}

fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf29ce484222325, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x100000001b3)
    })
}

struct Writer<'a> {
    buf: &'a mut [u8],
    at: usize,
}

impl Writer<'_> {
    fn bytes(&mut self, b: &[u8]) {
        self.buf[self.at..self.at + b.len()].copy_from_slice(b);
        self.at += b.len();
    }
    fn f64(&mut self, x: f64) {
        self.bytes(&x.to_le_bytes());
    }
    fn u64(&mut self, x: u64) {
        self.bytes(&x.to_le_bytes());
    }
    fn u8(&mut self, x: u8) {
        self.bytes(&[x]);
    }
}

/// Write `sim` into `buf`, which has exactly `size()` bytes.
pub fn encode(sim: &Sim, buf: &mut [u8]) {
    let mut w = Writer { buf, at: 0 };
    w.bytes(MAGIC);
    w.bytes(&VERSION.to_le_bytes());
    w.u8(sim.state as u8);
    for x in [
        sim.start_time,
        sim.stop_time,
        sim.tolerance,
        sim.time,
        sim.last_successful_time,
    ] {
        w.f64(x);
    }
    w.u8(sim.ended as u8);
    let outputs = sim.flight.outputs(&sim.params);
    for v in parameters() {
        let x = match vars::get(v.var, &sim.params, &outputs) {
            Value::Real(x) => x,
            Value::Integer(i) => i as f64,
            Value::Boolean(b) => b as i32 as f64,
        };
        w.f64(x);
    }
    let f = &sim.flight;
    w.f64(f.t);
    for x in f.y {
        w.f64(x);
    }
    w.u8(f.phase as u8);
    w.u8(f.flamed_out as u8);
    w.u8(f.layer as u8);
    for x in [f.h_next, f.h_max, f.t_h_max] {
        w.f64(x);
    }
    w.u8(f.apogee_reached as u8);
    for x in [
        f.stats.rhs_evaluations,
        f.stats.accepted_steps,
        f.stats.rejected_steps,
    ] {
        w.u64(x);
    }
    let end = w.at;
    let sum = checksum(&w.buf[..end]);
    w.u64(sum);
    debug_assert_eq!(w.at, size());
}

struct Reader<'a> {
    buf: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take<const K: usize>(&mut self) -> [u8; K] {
        let b: [u8; K] = self.buf[self.at..self.at + K]
            .try_into()
            .expect("length checked");
        self.at += K;
        b
    }
    fn f64(&mut self) -> f64 {
        f64::from_le_bytes(self.take())
    }
    fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take())
    }
    fn u8(&mut self) -> u8 {
        self.take::<1>()[0]
    }
    fn flag(&mut self, what: &str) -> Result<bool, String> {
        match self.u8() {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("{what} = {b} is not a Boolean")),
        }
    }
}

/// Read a state written by `encode`; any inconsistency is an error naming what is wrong.
pub fn decode(bytes: &[u8]) -> Result<Sim, String> {
    let n = size();
    if bytes.len() < MAGIC.len() + 4 || &bytes[..MAGIC.len()] != MAGIC {
        return Err("these bytes are not a Rocket3DOF FMU state (wrong magic number)".into());
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if version != VERSION {
        return Err(format!(
            "the serialized state has layout version {version}; this FMU reads version {VERSION}"
        ));
    }
    if bytes.len() != n {
        return Err(format!(
            "the serialized state has {} bytes; version {VERSION} has {n}",
            bytes.len()
        ));
    }
    let stored = u64::from_le_bytes(bytes[n - 8..].try_into().expect("8 bytes"));
    if checksum(&bytes[..n - 8]) != stored {
        return Err("the serialized state is corrupt (checksum mismatch)".into());
    }
    let mut r = Reader { buf: bytes, at: 12 };
    let mut sim = Sim {
        state: State::from_u8(r.u8()).ok_or("unknown instance state")?,
        ..Sim::default()
    };
    let [start, stop, tol, time, last] = [r.f64(), r.f64(), r.f64(), r.f64(), r.f64()];
    if !(start.is_finite() && time.is_finite() && last.is_finite() && !stop.is_nan()) {
        return Err("the serialized state holds a non-finite time".into());
    }
    if !(tol == 0.0 || (1e-14..=1e-2).contains(&tol)) {
        return Err(format!("the serialized state holds a tolerance of {tol}"));
    }
    (sim.start_time, sim.stop_time, sim.tolerance, sim.time) = (start, stop, tol, time);
    sim.last_successful_time = last;
    sim.ended = r.flag("ended")?;
    for v in parameters() {
        let x = r.f64();
        let value = match v.ty {
            Type::Real => Value::Real(x),
            Type::Integer | Type::Enumeration if x.fract() == 0.0 => Value::Integer(x as i32),
            Type::Integer | Type::Enumeration => {
                return Err(format!("{} = {x} is not an integer", v.name))
            }
            Type::Boolean => Value::Boolean(x != 0.0),
        };
        vars::set(v, &mut sim.params, value)
            .map_err(|e| format!("the serialized state holds a bad parameter: {e}"))?;
    }
    let f = &mut sim.flight;
    f.t = r.f64();
    for x in f.y.iter_mut() {
        *x = r.f64();
    }
    f.phase = Phase::from_u8(r.u8()).ok_or("unknown flight phase")?;
    f.flamed_out = r.flag("flamed_out")?;
    f.layer = r.u8() as usize;
    if f.layer >= crate::model::atmosphere::LAYERS {
        return Err(format!("ISA layer {} does not exist", f.layer));
    }
    (f.h_next, f.h_max, f.t_h_max) = (r.f64(), r.f64(), r.f64());
    f.apogee_reached = r.flag("apogee_reached")?;
    f.stats = Stats {
        rhs_evaluations: r.u64(),
        accepted_steps: r.u64(),
        rejected_steps: r.u64(),
    };
    let finite =
        f.y.iter()
            .chain([&f.t, &f.h_next, &f.h_max, &f.t_h_max])
            .all(|x| x.is_finite());
    if !finite || f.h_next < 0.0 {
        return Err("the serialized state holds a non-finite flight state".into());
    }
    Ok(sim)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Flight;

    fn flown() -> Sim {
        let mut sim = Sim::default();
        sim.params.a[2] = 123.0;
        sim.params.table_n = 5;
        sim.flight.advance(&sim.params, 1e-10, 20.0).unwrap();
        sim.time = 20.0;
        sim.state = State::StepComplete;
        sim
    }

    #[test]
    fn round_trip_is_exact() {
        let sim = flown();
        let mut buf = vec![0; size()];
        encode(&sim, &mut buf);
        assert_eq!(decode(&buf).unwrap(), sim);
    }

    #[test]
    fn restored_state_continues_bit_identically() {
        let sim = flown();
        let mut buf = vec![0; size()];
        encode(&sim, &mut buf);
        let mut a: Flight = sim.flight;
        let mut b: Flight = decode(&buf).unwrap().flight;
        a.advance(&sim.params, 1e-10, 60.0).unwrap();
        b.advance(&sim.params, 1e-10, 60.0).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn damaged_bytes_are_refused_with_a_reason() {
        let mut buf = vec![0; size()];
        encode(&flown(), &mut buf);
        assert!(decode(&buf[..buf.len() - 1]).unwrap_err().contains("bytes"));
        let mut bad = buf.clone();
        bad[40] ^= 1;
        assert!(decode(&bad).unwrap_err().contains("checksum"));
        let mut old = buf.clone();
        old[8] = 9;
        assert!(decode(&old).unwrap_err().contains("version 9"));
        assert!(decode(b"hello").unwrap_err().contains("magic"));
    }
}

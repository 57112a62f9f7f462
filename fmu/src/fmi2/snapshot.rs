//! Serialized FMU states: a versioned, checksummed byte layout of a [`Sim`], read back with
//! every value checked (the parameters through the model table's rules, the flight by
//! `Flight::from_words`), so arbitrary bytes give an error, never a broken instance.
//!
//! Layout: magic (8 bytes), version (4), then little-endian f64 words: the instance's
//! [`SIM_WORDS`], every parameter and input of the table in index order, the flight's
//! `Flight::WORDS`; then an FNV-1a checksum (8) of all that precedes it.

use rocket3dof_model::vars::{self, Type, Value};
use rocket3dof_model::Flight;

#[cfg(test)]
use super::sim::State;
use super::sim::{Machine, Sim};

/// The magic number is the interface's ([`Machine::MAGIC`]): FMI 2.0 `R3DOFSTA`, FMI 3.0
/// `R3DOF3ST`; the layout is the same.
const MAGIC_LEN: usize = 8;
/// Bump when the layout changes; older bytes are then refused with a clear message.
pub const VERSION: u32 = 10;
/// state, start_time, stop_time, tolerance, time, last_successful_time, ended, and the
/// interface type of the instance that saved it (0 model exchange, 1 co-simulation: the
/// fmi2Type and fmi3's order), so that a state goes back only to its own type.
const SIM_WORDS: usize = 8;
const HEADER: usize = MAGIC_LEN + 4;
const WORDS: usize = SIM_WORDS + vars::SETTABLE_COUNT + Flight::WORDS;
/// Bytes of a serialized state.
pub const SIZE: usize = HEADER + 8 * WORDS + 8;

fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf29ce484222325, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x100000001b3)
    })
}

fn settable() -> impl Iterator<Item = vars::Scalar> {
    vars::scalars().filter(|s| s.var.kind.is_settable())
}

/// Write `sim` into `buf`, which has exactly [`SIZE`] bytes.
pub fn encode<S: Machine>(sim: &Sim<S>, interface: u8, buf: &mut [u8]) {
    let mut words = Vec::with_capacity(WORDS);
    words.extend([
        sim.state.code() as f64,
        sim.start_time,
        sim.stop_time,
        sim.tolerance,
        sim.time,
        sim.last_successful_time,
        sim.ended as u8 as f64,
        interface as f64,
    ]);
    let outputs = sim.flight.outputs(&sim.params);
    words.extend(settable().map(|s| vars::get(s, &sim.params, &outputs).as_f64()));
    words.extend(sim.flight.to_words());
    debug_assert_eq!(words.len(), WORDS);
    buf[..MAGIC_LEN].copy_from_slice(S::MAGIC);
    buf[MAGIC_LEN..HEADER].copy_from_slice(&VERSION.to_le_bytes());
    for (k, w) in words.iter().enumerate() {
        buf[HEADER + 8 * k..HEADER + 8 * (k + 1)].copy_from_slice(&w.to_le_bytes());
    }
    let sum = checksum(&buf[..SIZE - 8]);
    buf[SIZE - 8..].copy_from_slice(&sum.to_le_bytes());
}

/// Read a state written by [`encode`]; any inconsistency is an error naming what is wrong.
pub fn decode<S: Machine>(bytes: &[u8]) -> Result<(Sim<S>, u8), String> {
    if bytes.len() < HEADER || &bytes[..MAGIC_LEN] != S::MAGIC {
        return Err(format!(
            "these bytes are not a Rocket3DOF {} FMU state (wrong magic number)",
            S::INTERFACE
        ));
    }
    let version = u32::from_le_bytes(bytes[MAGIC_LEN..HEADER].try_into().expect("4 bytes"));
    if version != VERSION {
        return Err(format!(
            "the serialized state has layout version {version}; this FMU reads version {VERSION}"
        ));
    }
    if bytes.len() != SIZE {
        return Err(format!(
            "the serialized state has {} bytes; version {VERSION} has {SIZE}",
            bytes.len()
        ));
    }
    let stored = u64::from_le_bytes(bytes[SIZE - 8..].try_into().expect("8 bytes"));
    if checksum(&bytes[..SIZE - 8]) != stored {
        return Err("the serialized state is corrupt (checksum mismatch)".into());
    }
    let mut words = bytes[HEADER..SIZE - 8]
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")));
    let mut next = move || words.next().expect("SIZE holds WORDS words");
    let state = next();
    let state = (state.fract() == 0.0 && (0.0..256.0).contains(&state))
        .then(|| S::from_code(state as u8))
        .flatten()
        .ok_or_else(|| format!("the serialized state holds an unknown instance state {state}"))?;
    let [start, stop, tol, time, last, ended, interface] = std::array::from_fn(|_| next());
    if interface != 0.0 && interface != 1.0 {
        return Err(format!(
            "interface = {interface} is neither model exchange (0) nor co-simulation (1)"
        ));
    }
    if !(start.is_finite() && time.is_finite() && last.is_finite() && !stop.is_nan()) {
        return Err("the serialized state holds a non-finite time".into());
    }
    if !(tol == 0.0 || (1e-14..=1e-2).contains(&tol)) {
        return Err(format!("the serialized state holds a tolerance of {tol}"));
    }
    if ended != 0.0 && ended != 1.0 {
        return Err(format!("ended = {ended} is not a Boolean"));
    }
    let mut sim = Sim {
        state,
        start_time: start,
        stop_time: stop,
        tolerance: tol,
        time,
        last_successful_time: last,
        ended: ended == 1.0,
        ..Sim::default()
    };
    for s in settable() {
        let x = next();
        let value = match s.var.ty {
            Type::Real => Value::Real(x),
            Type::Integer | Type::Enumeration(_) if x.fract() == 0.0 && x.abs() < 2e9 => {
                Value::Integer(x as i32)
            }
            Type::Integer | Type::Enumeration(_) => {
                return Err(format!("{} = {x} is not an integer", s.name()))
            }
            Type::Boolean => Value::Boolean(x != 0.0),
        };
        vars::set(s, &mut sim.params, value)
            .map_err(|e| format!("the serialized state holds a bad parameter: {e}"))?;
    }
    let flight: [f64; Flight::WORDS] = std::array::from_fn(|_| next());
    sim.flight = Flight::from_words(&flight).map_err(|e| format!("the serialized state: {e}"))?;
    Ok((sim, interface as u8))
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let mut buf = vec![0; SIZE];
        encode(&sim, 1, &mut buf);
        assert_eq!(decode(&buf).unwrap(), (sim, 1));
    }

    #[test]
    fn restored_state_continues_bit_identically() {
        let sim = flown();
        let mut buf = vec![0; SIZE];
        encode(&sim, 1, &mut buf);
        let mut a: Flight = sim.flight;
        let mut b: Flight = decode::<State>(&buf).unwrap().0.flight;
        a.advance(&sim.params, 1e-10, 60.0).unwrap();
        b.advance(&sim.params, 1e-10, 60.0).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn damaged_bytes_are_refused_with_a_reason() {
        let mut buf = vec![0; SIZE];
        encode(&flown(), 1, &mut buf);
        let decode = decode::<State>;
        assert!(decode(&buf[..buf.len() - 1]).unwrap_err().contains("bytes"));
        let mut bad = buf.clone();
        bad[40] ^= 1;
        assert!(decode(&bad).unwrap_err().contains("checksum"));
        // The layout before this one (the version is written little-endian after the magic).
        let mut old = buf.clone();
        old[MAGIC_LEN..HEADER].copy_from_slice(&(VERSION - 1).to_le_bytes());
        let why = decode(&old).unwrap_err();
        assert!(
            why.contains(&format!("version {}", VERSION - 1))
                && why.contains(&format!("reads version {VERSION}")),
            "{why}"
        );
        assert!(decode(b"hello").unwrap_err().contains("magic"));
    }
}

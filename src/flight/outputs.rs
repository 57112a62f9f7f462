//! The outputs a flyer reads, resolved by name once, when it is made: each named output's
//! slot in the one fmi2GetReal of a flight's end (or of a trajectory's sample), so that the
//! values are taken by name, never by a position written out again.

use crate::fmu::{Fmu, Result};

use super::{End, FlightSummary, Sample, Touchdown, TOUCHDOWN};

/// Where one output's value lands in the flight's one fmi2GetReal: resolved from its name
/// when the flyer is made.
#[derive(Clone, Copy, Debug)]
struct Slot(usize);

impl Slot {
    fn of(self, read: &[f64]) -> f64 {
        read[self.0]
    }
}

/// The value references one fmi2GetReal reads, gathered output by output.
#[derive(Default)]
pub(super) struct Reads(Vec<u32>);

impl Reads {
    /// The value references, in the order of the values read.
    pub(super) fn vrs(&self) -> &[u32] {
        &self.0
    }

    fn slot(&mut self, fmu: &Fmu, name: &str) -> Result<Slot> {
        self.0.push(fmu.vr(name)?);
        Ok(Slot(self.0.len() - 1))
    }

    /// Slots for all of `names`, or an error naming the first the FMU lacks.
    fn all<const N: usize>(&mut self, fmu: &Fmu, names: [&str; N]) -> Result<[Slot; N]> {
        let mut slots = [Slot(0); N];
        for (slot, name) in slots.iter_mut().zip(names) {
            *slot = self.slot(fmu, name)?;
        }
        Ok(slots)
    }

    /// Slots for all of `names` if the FMU has them all.
    fn all_if_declared<const N: usize>(
        &mut self,
        fmu: &Fmu,
        names: [&str; N],
    ) -> Option<[Slot; N]> {
        fmu.has(&names).then(|| self.all(fmu, names).ok()).flatten()
    }

    fn optional(&mut self, fmu: &Fmu, name: &str) -> Option<Slot> {
        self.all_if_declared(fmu, [name]).map(|[s]| s)
    }
}

/// The outputs of a [`FlightSummary`].
pub(super) struct SummaryOutputs {
    h_max: Slot,
    t_apogee: Slot,
    fuel_used: Slot,
    negative_impulse: Slot,
    r: Slot,
    q_max: Option<Slot>,
    mach_max: Option<Slot>,
    g_load_max: Option<Slot>,
    v_rail: Option<Slot>,
    touchdown: Option<TouchdownOutputs>,
}

struct TouchdownOutputs {
    east: Slot,
    north: Slot,
    v_impact: Slot,
    t_impact: Slot,
    apogee_east: Slot,
    apogee_north: Slot,
}

impl SummaryOutputs {
    /// The summary's outputs; the touchdown's only for a flight to the ground.
    pub(super) fn resolve(fmu: &Fmu, reads: &mut Reads, to_ground: bool) -> Result<Self> {
        let [h_max, t_apogee, fuel_used, negative_impulse, r] = reads.all(
            fmu,
            ["h_max", "t_apogee", "fuel_used", "negative_impulse", "r"],
        )?;
        let touchdown = to_ground
            .then(|| reads.all_if_declared(fmu, TOUCHDOWN))
            .flatten()
            .map(
                |[east, north, v_impact, t_impact, apogee_east, apogee_north]| TouchdownOutputs {
                    east,
                    north,
                    v_impact,
                    t_impact,
                    apogee_east,
                    apogee_north,
                },
            );
        Ok(Self {
            h_max,
            t_apogee,
            fuel_used,
            negative_impulse,
            r,
            q_max: reads.optional(fmu, "q_max"),
            mach_max: reads.optional(fmu, "mach_max"),
            g_load_max: reads.optional(fmu, "g_load_max"),
            v_rail: reads.optional(fmu, "v_rail"),
            touchdown,
        })
    }

    pub(super) fn summary(&self, read: &[f64], end: End, t_end_s: f64) -> FlightSummary {
        let optional = |s: Option<Slot>| s.map(|s| s.of(read));
        let touchdown = self.touchdown.as_ref().map(|t| Touchdown {
            east_m: t.east.of(read),
            north_m: t.north.of(read),
            v_impact_ms: t.v_impact.of(read),
            t_impact_s: t.t_impact.of(read),
            apogee_east_m: t.apogee_east.of(read),
            apogee_north_m: t.apogee_north.of(read),
        });
        FlightSummary {
            end,
            t_end_s,
            apogee_m: self.h_max.of(read),
            t_apogee_s: self.t_apogee.of(read),
            fuel_used_kg: self.fuel_used.of(read),
            negative_impulse_ns: self.negative_impulse.of(read),
            r_end_m: self.r.of(read),
            q_max_pa: optional(self.q_max),
            mach_max: optional(self.mach_max),
            g_load_max: optional(self.g_load_max),
            v_rail_ms: optional(self.v_rail),
            // t_impact is 0 before ground contact.
            touchdown: touchdown.filter(|t| t.t_impact_s > 0.0),
        }
    }
}

/// The outputs of a [`Sample`].
pub(super) struct SampleOutputs {
    reads: Reads,
    h: Slot,
    r: Slot,
    v: Slot,
    vz: Slot,
    m: Slot,
    f: Slot,
    d: Slot,
}

impl SampleOutputs {
    pub(super) fn resolve(fmu: &Fmu) -> Result<Self> {
        let mut reads = Reads::default();
        let [h, r, v, vz, m, f, d] = reads.all(fmu, ["h", "r", "V", "vz", "m", "F", "D"])?;
        Ok(Self {
            reads,
            h,
            r,
            v,
            vz,
            m,
            f,
            d,
        })
    }

    pub(super) fn vrs(&self) -> &[u32] {
        self.reads.vrs()
    }

    pub(super) fn sample(&self, t: f64, read: &[f64]) -> Sample {
        Sample {
            t,
            h: self.h.of(read),
            r: self.r.of(read),
            v: self.v.of(read),
            vz: self.vz.of(read),
            m: self.m.of(read),
            f: self.f.of(read),
            d: self.d.of(read),
        }
    }
}

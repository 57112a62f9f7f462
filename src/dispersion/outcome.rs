//! What a flown sample gives: the results of one flight to ground impact, the sample's
//! row of them, and the columns they take in the campaign's CSV. The records every other
//! module of a campaign passes around (the flights make them, the CSV and the statistics
//! read them), so this module depends on none of those.

use crate::flight::{End, FlightSummary, FLIGHT_LIMIT_S};

/// What one flight to ground impact gives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    pub h_max: f64,
    pub t_apogee: f64,
    /// Downrange distance at ground impact, m.
    pub r_impact: f64,
    pub t_impact: f64,
    pub g_load_max: f64,
    pub q_max: f64,
    /// The landing point, m east and north of the pad.
    pub east: f64,
    pub north: f64,
    /// Speed at ground contact, m/s.
    pub v_impact: f64,
    /// The apogee's point, m east and north of the pad.
    pub apogee_east: f64,
    pub apogee_north: f64,
}

/// One flown sample.
#[derive(Clone, Debug, PartialEq)]
pub struct Flown {
    pub sample: u64,
    pub values: Vec<f64>,
    pub result: Result<Outcome, String>,
}

/// The columns a campaign's CSV holds besides `sample` and the parameters: re-flying a
/// campaign's own CSV ignores them. The landing point, the impact speed and the apogee's
/// point came after `error`, appended so that the earlier columns keep their places.
pub const RESULT_COLUMNS: [&str; 12] = [
    "h_max",
    "t_apogee",
    "r_impact",
    "t_impact",
    "g_load_max",
    "q_max",
    "error",
    "east",
    "north",
    "v_impact",
    "apogee_east",
    "apogee_north",
];

/// Where `error` is among [`RESULT_COLUMNS`].
pub const ERROR_COLUMN: usize = 6;

impl Outcome {
    /// The numbers of [`RESULT_COLUMNS`] but `error`, in their order.
    pub fn numbers(&self) -> [f64; 11] {
        [
            self.h_max,
            self.t_apogee,
            self.r_impact,
            self.t_impact,
            self.g_load_max,
            self.q_max,
            self.east,
            self.north,
            self.v_impact,
            self.apogee_east,
            self.apogee_north,
        ]
    }

    /// The outcome of a flight to ground impact: an error for a flight that ended
    /// elsewhere, or on an FMU without the outputs (`flights::flyer` checks them first).
    pub fn of(s: &FlightSummary) -> Result<Self, String> {
        match s.end {
            End::Impact => {}
            End::Limit => {
                return Err(format!(
                    "no ground impact within {FLIGHT_LIMIT_S} s of flight"
                ))
            }
            End::Apogee => return Err("the flight ended at its apogee, not the ground".into()),
        }
        let needs = |name: &str| format!("dispersion needs the FMU output {name}");
        let t = s
            .touchdown
            .ok_or("the FMU reports no ground contact (t_impact = 0)")?;
        Ok(Self {
            h_max: s.apogee_m,
            t_apogee: s.t_apogee_s,
            r_impact: s.r_end_m,
            t_impact: s.t_end_s,
            g_load_max: s.g_load_max.ok_or_else(|| needs("g_load_max"))?,
            q_max: s.q_max_pa.ok_or_else(|| needs("q_max"))?,
            east: t.east_m,
            north: t.north_m,
            v_impact: t.v_impact_ms,
            apogee_east: t.apogee_east_m,
            apogee_north: t.apogee_north_m,
        })
    }

    /// The outcome of [`Outcome::numbers`].
    pub fn from_numbers(x: [f64; 11]) -> Self {
        Self {
            h_max: x[0],
            t_apogee: x[1],
            r_impact: x[2],
            t_impact: x[3],
            g_load_max: x[4],
            q_max: x[5],
            east: x[6],
            north: x[7],
            v_impact: x[8],
            apogee_east: x[9],
            apogee_north: x[10],
        }
    }
}

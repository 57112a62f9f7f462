//! What a flown sample gives: the results of one flight to ground impact, the sample's
//! row of them, and the columns they take in the campaign's CSV. The records every other
//! module of a campaign passes around (the flights make them, the CSV and the statistics
//! read them), so this module depends on none of those.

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

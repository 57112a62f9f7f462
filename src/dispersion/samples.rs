//! What a campaign flies: the dispersed parameters (`--sigma`, `--uniform`), the draws, one
//! stream per sample seeded by (seed, sample) alone, and samples given in a CSV.

use crate::fmu::Fmu;
use crate::random::Rng;
use crate::variables::{Kind, Value};

use super::outcome::RESULT_COLUMNS;

/// How a parameter is dispersed around its nominal value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Spread {
    /// Normal, with this standard deviation (in the parameter's unit).
    Normal(f64),
    /// Uniform on [lo, hi].
    Uniform(f64, f64),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Dispersed {
    pub name: String,
    pub spread: Spread,
}

/// `NAME=VALUE`: a normal one-sigma.
pub fn parse_sigma(arg: &str) -> Result<Dispersed, String> {
    let (name, value) = arg
        .split_once('=')
        .ok_or_else(|| format!("--sigma {arg}: expected NAME=VALUE"))?;
    let sigma: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("--sigma {arg}: {value:?} is not a number"))?;
    if !(sigma.is_finite() && sigma >= 0.0) {
        return Err(format!("--sigma {arg}: a standard deviation must be >= 0"));
    }
    Ok(Dispersed {
        name: name.trim().to_string(),
        spread: Spread::Normal(sigma),
    })
}

/// `NAME=LO,HI`: uniform on [LO, HI].
pub fn parse_uniform(arg: &str) -> Result<Dispersed, String> {
    let bad = || format!("--uniform {arg}: expected NAME=LO,HI with LO <= HI");
    let (name, range) = arg.split_once('=').ok_or_else(bad)?;
    let (lo, hi) = range.split_once(',').ok_or_else(bad)?;
    let (lo, hi): (f64, f64) = (
        lo.trim().parse().map_err(|_| bad())?,
        hi.trim().parse().map_err(|_| bad())?,
    );
    if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
        return Err(bad());
    }
    Ok(Dispersed {
        name: name.trim().to_string(),
        spread: Spread::Uniform(lo, hi),
    })
}

/// The samples to fly: the varied Real parameters and, per sample, its number and values.
#[derive(Clone, Debug, PartialEq)]
pub struct Samples {
    pub names: Vec<String>,
    pub rows: Vec<(u64, Vec<f64>)>,
}

/// The draws of a campaign, one sample at a time: sample k's values come from its own
/// stream seeded by (seed, k), so any sample can be drawn alone, in any order, and a
/// campaign of two million samples never holds them all.
#[derive(Clone, Debug, PartialEq)]
pub struct Draws {
    dispersed: Vec<Dispersed>,
    nominal: Vec<f64>,
    seed: u64,
}

impl Draws {
    /// The draws of the dispersed parameters around `nominal` (one value per dispersed
    /// parameter, in order).
    pub fn new(dispersed: &[Dispersed], nominal: &[f64], seed: u64) -> Self {
        Self {
            dispersed: dispersed.to_vec(),
            nominal: nominal.to_vec(),
            seed,
        }
    }

    /// Sample k's values (samples are numbered from 1).
    pub fn values(&self, k: u64) -> Vec<f64> {
        let mut g = Rng::for_sample(self.seed, k);
        self.dispersed
            .iter()
            .zip(&self.nominal)
            .map(|(d, &x0)| match d.spread {
                Spread::Normal(sigma) => x0 + sigma * g.normal(),
                Spread::Uniform(lo, hi) => lo + (hi - lo) * g.unit(),
            })
            .collect()
    }
}

/// `n` samples, numbered 1..=n, of the dispersed parameters around `nominal` (one value per
/// dispersed parameter, in order).
pub fn draw(dispersed: &[Dispersed], nominal: &[f64], n: usize, seed: u64) -> Samples {
    let draws = Draws::new(dispersed, nominal, seed);
    Samples {
        names: dispersed.iter().map(|d| d.name.clone()).collect(),
        rows: (1..=n as u64).map(|k| (k, draws.values(k))).collect(),
    }
}

/// What a campaign flies, sample by sample: `n` draws numbered 1..=n, drawn when flown, or
/// the rows of a CSV.
pub enum Source {
    Drawn {
        names: Vec<String>,
        draws: Draws,
        n: usize,
    },
    Given(Samples),
}

impl Source {
    pub fn names(&self) -> &[String] {
        match self {
            Source::Drawn { names, .. } => names,
            Source::Given(s) => &s.names,
        }
    }

    pub fn len(&self) -> usize {
        match self {
            Source::Drawn { n, .. } => *n,
            Source::Given(s) => s.rows.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The `i`-th sample (from 0): its number and values.
    pub fn row(&self, i: usize) -> (u64, Vec<f64>) {
        match self {
            Source::Drawn { draws, .. } => {
                let k = i as u64 + 1;
                (k, draws.values(k))
            }
            Source::Given(s) => s.rows[i].clone(),
        }
    }
}

/// Samples given in a CSV: a header naming Real FMU parameters (and optionally `sample`, the
/// sample's number; rows are numbered 1.. otherwise), one sample per line. The result
/// columns of a campaign's own CSV are ignored, so a campaign can be flown again.
pub fn from_csv(text: &str, fmu: &Fmu) -> Result<Samples, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (_, header) = lines
        .next()
        .ok_or("the CSV is empty: it needs a header line")?;
    let columns: Vec<&str> = header.split(',').map(str::trim).collect();
    let mut names = Vec::new();
    let mut used = Vec::new(); // (column, is the sample number)
    for (c, name) in columns.iter().enumerate() {
        if *name == "sample" {
            used.push((c, true));
        } else if RESULT_COLUMNS.contains(name) {
            continue;
        } else {
            real_parameter(fmu, name)?;
            names.push(name.to_string());
            used.push((c, false));
        }
    }
    let mut rows = Vec::new();
    for (i, line) in lines {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != columns.len() {
            return Err(format!(
                "line {}: {} fields, the header has {}",
                i + 1,
                fields.len(),
                columns.len()
            ));
        }
        let mut id = rows.len() as u64 + 1;
        let mut values = Vec::with_capacity(names.len());
        for &(c, is_id) in &used {
            let field = fields[c];
            if is_id {
                id = field
                    .parse()
                    .map_err(|_| format!("line {}: sample {field:?} is not a number", i + 1))?;
            } else {
                values.push(field.parse::<f64>().map_err(|_| {
                    format!("line {}: {} = {field:?} is not a number", i + 1, columns[c])
                })?);
            }
        }
        rows.push((id, values));
    }
    Ok(Samples { names, rows })
}

/// A Real parameter of the FMU, or an error that says what the name is instead.
fn real_parameter(fmu: &Fmu, name: &str) -> Result<(), String> {
    let v = fmu.variables().get(name)?;
    if v.kind != Kind::Real {
        return Err(format!(
            "{name} is not a Real parameter: only Real parameters are dispersed"
        ));
    }
    Ok(())
}

/// The nominal value of each dispersed parameter: the base set-up's, else the FMU's start.
pub fn nominal(fmu: &Fmu, base: &[(String, Value)], names: &[String]) -> Result<Vec<f64>, String> {
    names
        .iter()
        .map(|name| {
            real_parameter(fmu, name)?;
            match base.iter().rev().find(|(n, _)| n == name) {
                Some((_, Value::Real(x))) => Ok(*x),
                Some((_, other)) => Err(format!("{name} = {other} is not a Real value")),
                None => fmu.variables().start_real(name),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::summarize;

    #[test]
    fn draws_depend_on_the_seed_and_the_sample_only() {
        let d = [
            parse_sigma("CD=0.012").unwrap(),
            parse_uniform("Isp=190,200").unwrap(),
        ];
        let a = draw(&d, &[0.24, 196.5], 1000, 7);
        let b = draw(&d, &[0.24, 196.5], 10, 7);
        assert_eq!(a.rows[..10], b.rows[..]);
        assert_ne!(draw(&d, &[0.24, 196.5], 10, 8).rows, b.rows);
        assert_eq!(a.names, ["CD", "Isp"]);
        let source = Source::Drawn {
            names: a.names.clone(),
            draws: Draws::new(&d, &[0.24, 196.5], 7),
            n: 1000,
        };
        assert_eq!(source.len(), 1000);
        for i in [0, 1, 499, 999] {
            assert_eq!(source.row(i), a.rows[i], "sample {} drawn alone", i + 1);
        }
    }

    #[test]
    fn normal_and_uniform_draws_have_their_moments() {
        let d = [
            parse_sigma("CD=0.5").unwrap(),
            parse_uniform("Isp=10,20").unwrap(),
        ];
        let s = draw(&d, &[3.0, 0.0], 200_000, 1);
        let col = |j: usize| s.rows.iter().map(move |r| r.1[j]);
        let normal = summarize(col(0)).unwrap();
        assert!((normal.mean - 3.0).abs() < 0.01, "{normal:?}");
        assert!((normal.std - 0.5).abs() < 0.01, "{normal:?}");
        // 1.96 sigma holds 95 % of a normal.
        assert!(
            (normal.p95 - (3.0 + 1.6449 * 0.5)).abs() < 0.01,
            "{normal:?}"
        );
        let uniform = summarize(col(1)).unwrap();
        assert!(uniform.min >= 10.0 && uniform.max <= 20.0);
        assert!((uniform.mean - 15.0).abs() < 0.05);
        assert!((uniform.std - 10.0 / 12f64.sqrt()).abs() < 0.02);
    }

    #[test]
    fn bad_spreads_are_refused_with_the_rule() {
        assert!(parse_sigma("CD").unwrap_err().contains("NAME=VALUE"));
        assert!(parse_sigma("CD=x").unwrap_err().contains("not a number"));
        assert!(parse_sigma("CD=-1").unwrap_err().contains(">= 0"));
        assert!(parse_uniform("CD=2,1").unwrap_err().contains("LO <= HI"));
    }
}

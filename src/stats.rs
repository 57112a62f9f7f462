//! Summary statistics of a campaign's results: mean, standard deviation, extremes and
//! percentiles.

use serde_json::json;

/// The summary of one result over the samples that flew.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    pub count: usize,
    pub mean: f64,
    /// Sample standard deviation (divided by n - 1; 0 for one value).
    pub std: f64,
    pub min: f64,
    pub max: f64,
    pub p01: f64,
    pub p05: f64,
    pub p50: f64,
    pub p95: f64,
    pub p99: f64,
}

/// The percentile `p` (0..=100) of sorted values, interpolated linearly between the order
/// statistics at ranks (n - 1) p / 100 (numpy's default, "linear").
pub fn percentile(sorted: &[f64], p: f64) -> f64 {
    let rank = (sorted.len() - 1) as f64 * p / 100.0;
    let (lo, hi) = (rank.floor() as usize, rank.ceil() as usize);
    sorted[lo] + (rank - lo as f64) * (sorted[hi] - sorted[lo])
}

/// The summary of `values` (finite values only); None when there are none.
pub fn summarize(values: impl IntoIterator<Item = f64>) -> Option<Summary> {
    let mut v: Vec<f64> = values.into_iter().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let var = if v.len() > 1 {
        v.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    Some(Summary {
        count: v.len(),
        mean,
        std: var.sqrt(),
        min: v[0],
        max: v[v.len() - 1],
        p01: percentile(&v, 1.0),
        p05: percentile(&v, 5.0),
        p50: percentile(&v, 50.0),
        p95: percentile(&v, 95.0),
        p99: percentile(&v, 99.0),
    })
}

impl Summary {
    pub fn json(&self) -> serde_json::Value {
        json!({
            "mean": self.mean, "std": self.std, "min": self.min, "max": self.max,
            "p01": self.p01, "p05": self.p05, "p50": self.p50, "p95": self.p95,
            "p99": self.p99,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_interpolate_between_order_statistics() {
        let v: Vec<f64> = (1..=5).map(f64::from).collect(); // 1 2 3 4 5
        assert_eq!(percentile(&v, 0.0), 1.0);
        assert_eq!(percentile(&v, 50.0), 3.0);
        assert_eq!(percentile(&v, 100.0), 5.0);
        // rank 4 * 0.95 = 3.8: 4 + 0.8 (5 - 4)
        assert!((percentile(&v, 95.0) - 4.8).abs() < 1e-12);
    }

    #[test]
    fn summary_of_known_values() {
        let s = summarize([2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0, f64::NAN]).unwrap();
        assert_eq!(s.count, 8);
        assert_eq!(s.mean, 5.0);
        // Sum of squared deviations 32, over n - 1 = 7.
        assert!((s.std - (32.0f64 / 7.0).sqrt()).abs() < 1e-12);
        assert_eq!((s.min, s.max), (2.0, 9.0));
        assert!(summarize([f64::NAN]).is_none());
    }
}

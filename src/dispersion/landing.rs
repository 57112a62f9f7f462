//! Where a campaign's points fall on the ground: the mean point, the 1, 2 and 3 sigma
//! confidence ellipses and the R50, R90, R95 radii of a cloud of (east, north) points in
//! metres from the pad. Pure functions of the points.
//!
//! - The ellipses come from the eigen-decomposition of the sample covariance (divided by
//!   n - 1): the sigma-n ellipse has semi-axes n sqrt(lambda) along the eigenvectors, and
//!   `inside` is the share of the samples whose Mahalanobis distance from the mean,
//!   sqrt(d' C^-1 d), is at most n. For a normal cloud that share is 1 - exp(-n^2 / 2):
//!   39.3 %, 86.5 %, 98.9 %.
//! - `bearing_deg` is the direction of the major axis clockwise from north, in [0, 180).
//! - `r50_m`, `r90_m`, `r95_m`: the percentiles 50, 90 and 95 of the distances from the mean
//!   point, interpolated linearly between order statistics (numpy's default), as the other
//!   percentiles of a campaign.
//! - A cloud on a line (flights in calm air at azimuth 0 stay on the north axis) has a zero minor axis: the
//!   minor eigenvalue is floored at [`DEGENERATE`] times the major one for the Mahalanobis
//!   distance, so that rounding across the line does not count a point out.

use crate::stats::percentile;

/// The sigmas of the ellipses.
pub const SIGMAS: [u32; 3] = [1, 2, 3];

/// The smallest minor eigenvalue, as a share of the major one, in the Mahalanobis distance.
pub const DEGENERATE: f64 = 1e-12;

/// One confidence ellipse.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipse {
    pub sigma: u32,
    pub semi_major_m: f64,
    pub semi_minor_m: f64,
    /// The major axis' direction, clockwise from north, in [0, 180).
    pub bearing_deg: f64,
    /// The share of the samples inside (Mahalanobis distance <= sigma).
    pub inside: f64,
}

/// The statistics of a cloud of (east, north) points.
#[derive(Clone, Debug, PartialEq)]
pub struct Zone {
    pub count: usize,
    pub mean_east: f64,
    pub mean_north: f64,
    /// The sample covariance: east-east, east-north, north-north, m^2.
    pub covariance: [f64; 3],
    pub ellipses: Vec<Ellipse>,
    pub r50_m: f64,
    pub r90_m: f64,
    pub r95_m: f64,
}

/// The eigen-decomposition of the covariance [[ee, en], [en, nn]] of (east, north): the
/// eigenvalues (larger first) and the bearing of the larger one's eigenvector, clockwise
/// from north, in degrees in [0, 180). (In the frame (north, east), the matrix is
/// [[nn, en], [en, ee]] and its major eigenvector is at 0.5 atan2(2 en, nn - ee) from
/// north, toward east.)
fn eigen(ee: f64, en: f64, nn: f64) -> (f64, f64, f64) {
    let mid = 0.5 * (ee + nn);
    let half = (0.5 * (nn - ee)).hypot(en);
    let mut bearing = 0.5 * (2.0 * en).atan2(nn - ee).to_degrees();
    if bearing < 0.0 {
        bearing += 180.0;
    }
    if bearing >= 180.0 {
        bearing = 0.0;
    }
    (mid + half, (mid - half).max(0.0), bearing)
}

/// The statistics of `points` (east, north), m; None without a point. Non-finite points are
/// left out.
pub fn zone(points: &[(f64, f64)]) -> Option<Zone> {
    let finite = || {
        points
            .iter()
            .filter(|(e, n)| e.is_finite() && n.is_finite())
    };
    let count = finite().count();
    if count == 0 {
        return None;
    }
    let n = count as f64;
    let (se, sn) = finite().fold((0.0, 0.0), |(a, b), (e, n)| (a + e, b + n));
    let (me, mn) = (se / n, sn / n);
    let (mut cee, mut cen, mut cnn) = (0.0, 0.0, 0.0);
    for (e, n) in finite() {
        let (de, dn) = (e - me, n - mn);
        cee += de * de;
        cen += de * dn;
        cnn += dn * dn;
    }
    let dof = if count > 1 { n - 1.0 } else { 1.0 };
    let (cee, cen, cnn) = (cee / dof, cen / dof, cnn / dof);
    let (l1, l2, bearing_deg) = eigen(cee, cen, cnn);
    // Unit vectors (east, north) of the major axis and of the minor one, 90 deg clockwise.
    let b = bearing_deg.to_radians();
    let (major, minor) = ((b.sin(), b.cos()), (b.cos(), -b.sin()));
    let floor = l2.max(DEGENERATE * l1);
    // The squared Mahalanobis distance of every point, and its distance from the mean.
    let mut d2 = Vec::with_capacity(count);
    let mut r = Vec::with_capacity(count);
    for (e, n) in finite() {
        let (de, dn) = (e - me, n - mn);
        let (p, q) = (de * major.0 + dn * major.1, de * minor.0 + dn * minor.1);
        let m = if l1 > 0.0 {
            p * p / l1 + q * q / floor
        } else {
            0.0 // every point at the mean
        };
        d2.push(m);
        r.push(de.hypot(dn));
    }
    let ellipses = SIGMAS
        .iter()
        .map(|&s| {
            let k = f64::from(s);
            let inside = d2.iter().filter(|&&m| m <= k * k).count();
            Ellipse {
                sigma: s,
                semi_major_m: k * l1.sqrt(),
                semi_minor_m: k * l2.sqrt(),
                bearing_deg,
                inside: inside as f64 / n,
            }
        })
        .collect();
    drop(d2);
    r.sort_by(f64::total_cmp);
    Some(Zone {
        count,
        mean_east: me,
        mean_north: mn,
        covariance: [cee, cen, cnn],
        ellipses,
        r50_m: percentile(&r, 50.0),
        r90_m: percentile(&r, 90.0),
        r95_m: percentile(&r, 95.0),
    })
}

impl Ellipse {
    /// `count` points on the ellipse about (`east`, `north`), the first repeated at the end
    /// (a closed ring), from the end of the major axis clockwise as seen on a map.
    pub fn ring(&self, east: f64, north: f64, count: usize) -> Vec<(f64, f64)> {
        let b = self.bearing_deg.to_radians();
        // Unit vectors of the axes in (east, north): the major at bearing b, the minor at b + 90.
        let (u, v) = ((b.sin(), b.cos()), (b.cos(), -b.sin()));
        let mut ring: Vec<(f64, f64)> = (0..count)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / count as f64;
                let (x, y) = (self.semi_major_m * t.cos(), self.semi_minor_m * t.sin());
                (east + x * u.0 + y * v.0, north + x * u.1 + y * v.1)
            })
            .collect();
        ring.push(ring[0]);
        ring
    }
}

impl Zone {
    pub fn json(&self) -> serde_json::Value {
        let ellipses: Vec<serde_json::Value> = self
            .ellipses
            .iter()
            .map(|e| {
                serde_json::json!({
                    "sigma": e.sigma, "semi_major_m": e.semi_major_m,
                    "semi_minor_m": e.semi_minor_m, "bearing_deg": e.bearing_deg,
                    "inside": e.inside,
                })
            })
            .collect();
        serde_json::json!({
            "count": self.count,
            "mean_east": self.mean_east,
            "mean_north": self.mean_north,
            "ellipses": ellipses,
            "r50_m": self.r50_m,
            "r90_m": self.r90_m,
            "r95_m": self.r95_m,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` points of a normal cloud about (e0, n0) with standard deviations `major`, `minor`
    /// along axes whose major one is at `bearing` degrees clockwise from north.
    fn cloud(
        n: usize,
        (e0, n0): (f64, f64),
        major: f64,
        minor: f64,
        bearing: f64,
    ) -> Vec<(f64, f64)> {
        let mut g = crate::random::Rng::new(42);
        let b = bearing.to_radians();
        (0..n)
            .map(|_| {
                let (x, y) = (major * g.normal(), minor * g.normal());
                // Along the major axis (sin b, cos b), across it (cos b, -sin b).
                (
                    e0 + x * b.sin() + y * b.cos(),
                    n0 + x * b.cos() - y * b.sin(),
                )
            })
            .collect()
    }

    #[test]
    fn a_rotated_normal_cloud_has_its_axes_and_the_chi_square_shares() {
        let n = 200_000;
        let z = zone(&cloud(n, (300.0, -1200.0), 80.0, 20.0, 35.0)).unwrap();
        assert_eq!(z.count, n);
        // Sampling errors: the mean's is sigma / sqrt(n) (0.18 m along the major axis).
        assert!((z.mean_east - 300.0).abs() < 1.0, "{}", z.mean_east);
        assert!((z.mean_north + 1200.0).abs() < 1.0, "{}", z.mean_north);
        for (e, s) in z.ellipses.iter().zip(SIGMAS) {
            let k = f64::from(s);
            assert_eq!(e.sigma, s);
            // A standard deviation's relative sampling error is 1 / sqrt(2n) = 0.16 %.
            assert!((e.semi_major_m / (80.0 * k) - 1.0).abs() < 0.01, "{e:?}");
            assert!((e.semi_minor_m / (20.0 * k) - 1.0).abs() < 0.01, "{e:?}");
            assert!((e.bearing_deg - 35.0).abs() < 0.5, "{e:?}");
            // P(chi-square with 2 degrees of freedom <= k^2) = 1 - exp(-k^2 / 2), and a
            // share's sampling error is sqrt(p (1 - p) / n) (0.11 % at most).
            let p = 1.0 - (-k * k / 2.0).exp();
            assert!((e.inside - p).abs() < 0.005, "{e:?} against {p}");
        }
        let shares = [0.393, 0.865, 0.989];
        for (e, want) in z.ellipses.iter().zip(shares) {
            assert!((e.inside - want).abs() < 0.005);
        }
    }

    #[test]
    fn the_radii_of_a_circular_cloud_are_rayleigh_quantiles() {
        // Distances from the centre of a circular normal cloud follow Rayleigh's law:
        // P(r <= x) = 1 - exp(-x^2 / (2 sigma^2)), so r_p = sigma sqrt(-2 ln(1 - p)).
        let sigma = 50.0;
        let z = zone(&cloud(200_000, (-40.0, 2500.0), sigma, sigma, 0.0)).unwrap();
        for (r, p) in [(z.r50_m, 0.5), (z.r90_m, 0.9), (z.r95_m, 0.95)] {
            let want = sigma * (-2.0 * (1.0f64 - p).ln()).sqrt();
            assert!((r / want - 1.0).abs() < 0.01, "r{p}: {r} against {want}");
        }
    }

    #[test]
    fn a_small_cloud_worked_by_hand() {
        // (1, 0), (-1, 0), (0, 2), (0, -2): mean (0, 0); covariance (n - 1 = 3)
        // [[2/3, 0], [0, 8/3]]: the major axis along north (bearing 0), semi-axes
        // sqrt(8/3) and sqrt(2/3) at 1 sigma. Every point is at Mahalanobis distance
        // sqrt(1.5) = 1.22: outside the 1 sigma ellipse, inside the others. Distances
        // from the mean 1, 1, 2, 2: r50 at rank 1.5 = 1.5, r90 at rank 2.7 and r95 at 2.85 = 2.
        let base = [(1.0, 0.0), (-1.0, 0.0), (0.0, 2.0), (0.0, -2.0)];
        // The same points turned 30 degrees clockwise (as seen on a map) about the pad and
        // moved to (100, 200): the bearing becomes 30, nothing else changes.
        let turn = |(e, n): (f64, f64), deg: f64| {
            let b = f64::to_radians(deg);
            (
                100.0 + e * b.cos() + n * b.sin(),
                200.0 - e * b.sin() + n * b.cos(),
            )
        };
        for (deg, bearing) in [(0.0, 0.0), (30.0, 30.0), (120.0, 120.0), (-30.0, 150.0)] {
            let pts: Vec<(f64, f64)> = base.iter().map(|&p| turn(p, deg)).collect();
            let z = zone(&pts).unwrap();
            let close = |a: f64, b: f64| (a - b).abs() < 1e-9;
            assert!(
                close(z.mean_east, 100.0) && close(z.mean_north, 200.0),
                "{z:?}"
            );
            for e in &z.ellipses {
                let k = f64::from(e.sigma);
                assert!(close(e.semi_major_m, k * (8.0f64 / 3.0).sqrt()), "{e:?}");
                assert!(close(e.semi_minor_m, k * (2.0f64 / 3.0).sqrt()), "{e:?}");
                assert!(close(e.bearing_deg, bearing), "{deg}: {e:?}");
                assert_eq!(e.inside, if e.sigma == 1 { 0.0 } else { 1.0 });
            }
            assert!(close(z.r50_m, 1.5) && close(z.r90_m, 2.0) && close(z.r95_m, 2.0));
        }
    }

    #[test]
    fn a_cloud_on_a_line_has_no_minor_axis_and_counts_its_points() {
        // East 0 and north spread, as calm air at azimuth 0 gives: the major axis along north.
        let pts: Vec<(f64, f64)> = (0..101).map(|k| (0.0, 1000.0 + k as f64)).collect();
        let z = zone(&pts).unwrap();
        let sd = z.covariance[2].sqrt();
        let var: f64 = (0..101).map(|k| (k as f64 - 50.0).powi(2)).sum::<f64>() / 100.0;
        assert!((sd - var.sqrt()).abs() < 1e-9);
        let one = &z.ellipses[0];
        assert_eq!((one.semi_minor_m, one.bearing_deg), (0.0, 0.0));
        // Inside the 1 sigma ellipse: the points within one standard deviation of the mean.
        let within = (0..101).filter(|k| (*k as f64 - 50.0).abs() <= sd).count();
        assert_eq!(one.inside, within as f64 / 101.0);
        // One point: no spread, every share 1.
        let z = zone(&[(3.0, 4.0)]).unwrap();
        assert_eq!((z.mean_east, z.mean_north, z.r95_m), (3.0, 4.0, 0.0));
        assert!(z
            .ellipses
            .iter()
            .all(|e| e.inside == 1.0 && e.semi_major_m == 0.0));
        assert!(zone(&[]).is_none());
        assert!(zone(&[(f64::NAN, 1.0)]).is_none());
    }

    #[test]
    fn a_ring_is_closed_and_on_the_ellipse() {
        let e = Ellipse {
            sigma: 2,
            semi_major_m: 30.0,
            semi_minor_m: 10.0,
            bearing_deg: 60.0,
            inside: 0.0,
        };
        let ring = e.ring(5.0, -7.0, 72);
        assert_eq!(ring.len(), 73);
        assert_eq!(ring[0], ring[72]);
        // The first point is the major axis' end at bearing 60: 30 m that way.
        let b = 60f64.to_radians();
        assert!((ring[0].0 - (5.0 + 30.0 * b.sin())).abs() < 1e-9);
        assert!((ring[0].1 - (-7.0 + 30.0 * b.cos())).abs() < 1e-9);
        for &(x, y) in &ring {
            // In the axes' frame: along = d . (sin b, cos b), across = d . (cos b, -sin b).
            let (dx, dy) = (x - 5.0, y + 7.0);
            let (p, q) = (dx * b.sin() + dy * b.cos(), dx * b.cos() - dy * b.sin());
            assert!(((p / 30.0).powi(2) + (q / 10.0).powi(2) - 1.0).abs() < 1e-9);
        }
    }
}

//! The landing zone on the Earth, for a site with a latitude and longitude: `landing.kml`
//! (Google Earth) and `landing.geojson` (QGIS, geojson.io): the landing points, the 1, 2, 3
//! sigma ellipses as polygons, the pad, the nominal flight's landing point and the mean
//! landing point.
//!
//! East and north of the pad, in metres, become latitude and longitude on the local tangent
//! plane of the WGS84 ellipsoid at the pad (latitude phi0, longitude lambda0):
//!
//! ```text
//! a = 6378137 m, f = 1 / 298.257223563, e^2 = f (2 - f)
//! M = a (1 - e^2) / (1 - e^2 sin^2 phi0)^(3/2)    meridional radius of curvature
//! N = a / sqrt(1 - e^2 sin^2 phi0)                prime-vertical radius of curvature
//! phi    = phi0 + north / M                       (radians)
//! lambda = lambda0 + east / (N cos phi0)
//! ```
//!
//! This is first order in the distance d from the pad: against a projection that follows
//! the ellipsoid exactly (east, north, up from Earth-centred coordinates) it differs by about
//! d^2 tan(phi0) / (2 R) (under 0.1 m at 1 km, metres at 5 km and mid latitudes), the order
//! of what the FMU's flat Earth leaves out.

use crate::vehicle::GeoSite;

use super::landing::Zone;
use super::results::RING_POINTS;

/// Landing points written to a map at most: an even subset of the samples beyond (a map of
/// a million placemarks opens in no viewer).
pub const MAP_POINTS: usize = 10_000;

const WGS84_A: f64 = 6_378_137.0;
const WGS84_F: f64 = 1.0 / 298.257_223_563;

/// Latitude and longitude, degrees, of the point `east`, `north` metres from the pad.
pub fn geodetic(site: GeoSite, east: f64, north: f64) -> (f64, f64) {
    let e2 = WGS84_F * (2.0 - WGS84_F);
    let phi0 = site.latitude.to_radians();
    let w = 1.0 - e2 * phi0.sin().powi(2);
    let m = WGS84_A * (1.0 - e2) / w.powf(1.5);
    let n = WGS84_A / w.sqrt();
    let lat = site.latitude + (north / m).to_degrees();
    let lon = site.longitude + (east / (n * phi0.cos())).to_degrees();
    // Back into [-180, 180] across the antimeridian (only then: the pad keeps its digits).
    let lon = if lon > 180.0 {
        lon - 360.0
    } else if lon < -180.0 {
        lon + 360.0
    } else {
        lon
    };
    (lat, lon)
}

/// An ellipse drawn: its name, its description and its closed ring of (east, north).
type Drawn = (String, String, Vec<(f64, f64)>);

/// What the maps show: the site, the landing zone, the landing points and the nominal one.
pub struct Map<'a> {
    pub site: GeoSite,
    pub zone: Option<&'a Zone>,
    pub points: &'a [(f64, f64)],
    pub nominal: (f64, f64),
}

impl Map<'_> {
    /// The stride of the points drawn: every one, or an even subset of at most
    /// [`MAP_POINTS`].
    pub fn stride(&self) -> usize {
        self.points.len().div_ceil(MAP_POINTS).max(1)
    }

    fn drawn(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.points.iter().copied().step_by(self.stride())
    }

    fn lonlat(&self, (east, north): (f64, f64)) -> [f64; 2] {
        let (lat, lon) = geodetic(self.site, east, north);
        [lon, lat]
    }

    /// The ellipses' names, descriptions and closed rings of (east, north), counterclockwise
    /// on the map (as RFC 7946 wants exterior rings; `Ellipse::ring` goes clockwise).
    fn ellipses(&self) -> Vec<Drawn> {
        let Some(z) = self.zone else {
            return Vec::new();
        };
        z.ellipses
            .iter()
            .map(|e| {
                (
                    format!("{} sigma ellipse", e.sigma),
                    format!(
                        "semi-axes {:.1} m and {:.1} m, major axis at {:.1} deg from north; \
                         {:.1} % of the landing points inside",
                        e.semi_major_m,
                        e.semi_minor_m,
                        e.bearing_deg,
                        100.0 * e.inside
                    ),
                    e.ring(z.mean_east, z.mean_north, RING_POINTS)
                        .into_iter()
                        .rev()
                        .collect(),
                )
            })
            .collect()
    }

    /// The named points: the pad, the nominal landing point, the mean landing point.
    fn marks(&self) -> Vec<(&'static str, (f64, f64))> {
        let mut marks = vec![("pad", (0.0, 0.0)), ("nominal landing", self.nominal)];
        if let Some(z) = self.zone {
            marks.push(("mean landing point", (z.mean_east, z.mean_north)));
        }
        marks
    }

    /// A GeoJSON FeatureCollection (RFC 7946: positions longitude, latitude; polygons as
    /// closed rings, counterclockwise): a Point per landing point drawn (`kind`
    /// "landing"), a Polygon per ellipse (`kind` "ellipse", `sigma`, its axes and share
    /// inside), and Points for the marks (`kind` "pad", "nominal landing", "mean landing
    /// point").
    pub fn geojson(&self) -> serde_json::Value {
        use serde_json::json;
        let mut features = Vec::new();
        for p in self.drawn() {
            features.push(json!({
                "type": "Feature",
                "geometry": {"type": "Point", "coordinates": self.lonlat(p)},
                "properties": {"kind": "landing", "east_m": p.0, "north_m": p.1},
            }));
        }
        if let Some(z) = self.zone {
            for (e, (name, text, ring)) in z.ellipses.iter().zip(self.ellipses()) {
                let ring: Vec<[f64; 2]> = ring.iter().map(|&p| self.lonlat(p)).collect();
                features.push(json!({
                    "type": "Feature",
                    "geometry": {"type": "Polygon", "coordinates": [ring]},
                    "properties": {
                        "kind": "ellipse", "name": name, "description": text,
                        "sigma": e.sigma, "semi_major_m": e.semi_major_m,
                        "semi_minor_m": e.semi_minor_m, "bearing_deg": e.bearing_deg,
                        "inside": e.inside,
                    },
                }));
            }
        }
        for (name, p) in self.marks() {
            features.push(json!({
                "type": "Feature",
                "geometry": {"type": "Point", "coordinates": self.lonlat(p)},
                "properties": {"kind": name, "name": name, "east_m": p.0, "north_m": p.1},
            }));
        }
        json!({"type": "FeatureCollection", "features": features})
    }

    /// A KML 2.2 document: a folder of the landing points drawn, the ellipses as polygons
    /// (outlined, clamped to the ground) and placemarks for the marks.
    pub fn kml(&self, title: &str) -> String {
        use std::fmt::Write as _;
        let at = |p: (f64, f64)| {
            let [lon, lat] = self.lonlat(p);
            format!("{lon:.9},{lat:.9},0")
        };
        let mut k = String::new();
        k.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        k.push_str("<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n");
        let _ = writeln!(k, "<name>{}</name>", escape(title));
        let styles = [
            ("landing", "ff1f77b4", None),
            ("mark", "ff0000ff", None),
            ("sigma1", "ff2ca02c", Some(2.0)),
            ("sigma2", "ff0e7fff", Some(2.0)),
            ("sigma3", "ffbd6794", Some(2.0)),
        ];
        for (id, colour, width) in styles {
            match width {
                None => {
                    let _ = writeln!(
                        k,
                        "<Style id=\"{id}\"><IconStyle><color>{colour}</color><scale>0.5</scale>\
                         </IconStyle><LabelStyle><scale>0</scale></LabelStyle></Style>"
                    );
                }
                Some(w) => {
                    let _ = writeln!(
                        k,
                        "<Style id=\"{id}\"><LineStyle><color>{colour}</color><width>{w}</width>\
                         </LineStyle><PolyStyle><fill>0</fill><outline>1</outline></PolyStyle>\
                         </Style>"
                    );
                }
            }
        }
        let _ = writeln!(
            k,
            "<Folder><name>landing points ({} of {}{})</name>",
            self.points.len().div_ceil(self.stride()),
            self.points.len(),
            match self.stride() {
                1 => String::new(),
                s => format!(", every {s}"),
            }
        );
        for p in self.drawn() {
            let _ = writeln!(
                k,
                "<Placemark><styleUrl>#landing</styleUrl><description>{:.1} m east, {:.1} m \
                 north</description><Point><coordinates>{}</coordinates></Point></Placemark>",
                p.0,
                p.1,
                at(p)
            );
        }
        k.push_str("</Folder>\n");
        for (sigma, (name, text, ring)) in (1..).zip(self.ellipses()) {
            let coords: Vec<String> = ring.iter().map(|&p| at(p)).collect();
            let _ = writeln!(
                k,
                "<Placemark><name>{}</name><description>{}</description>\
                 <styleUrl>#sigma{sigma}</styleUrl><Polygon><tessellate>1</tessellate>\
                 <outerBoundaryIs><LinearRing><coordinates>{}</coordinates></LinearRing>\
                 </outerBoundaryIs></Polygon></Placemark>",
                escape(&name),
                escape(&text),
                coords.join(" ")
            );
        }
        for (name, p) in self.marks() {
            let _ = writeln!(
                k,
                "<Placemark><name>{name}</name><styleUrl>#mark</styleUrl><description>{:.1} m \
                 east, {:.1} m north</description><Point><coordinates>{}</coordinates></Point>\
                 </Placemark>",
                p.0,
                p.1,
                at(p)
            );
        }
        k.push_str("</Document>\n</kml>\n");
        k
    }
}

/// Text for XML: `&`, `<`, `>` and quotes escaped.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The point `east`, `north` metres from the pad in east, north, up coordinates of the
    /// pad, from Earth-centred coordinates of the ellipsoid (the exact route, written here
    /// apart from the tangent plane).
    fn enu(site: GeoSite, lat: f64, lon: f64) -> (f64, f64) {
        let e2 = WGS84_F * (2.0 - WGS84_F);
        let ecef = |lat: f64, lon: f64| {
            let (p, l) = (lat.to_radians(), lon.to_radians());
            let n = WGS84_A / (1.0 - e2 * p.sin().powi(2)).sqrt();
            [
                n * p.cos() * l.cos(),
                n * p.cos() * l.sin(),
                n * (1.0 - e2) * p.sin(),
            ]
        };
        let (a, b) = (ecef(site.latitude, site.longitude), ecef(lat, lon));
        let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let (p, l) = (site.latitude.to_radians(), site.longitude.to_radians());
        let east = -l.sin() * d[0] + l.cos() * d[1];
        let north = -p.sin() * l.cos() * d[0] - p.sin() * l.sin() * d[1] + p.cos() * d[2];
        (east, north)
    }

    #[test]
    fn the_tangent_plane_agrees_with_earth_centred_coordinates() {
        for (lat, lon) in [(39.5, -8.25), (-33.9, 151.2), (0.0, 0.0), (68.0, 20.0)] {
            let site = GeoSite {
                latitude: lat,
                longitude: lon,
            };
            for (e, n) in [
                (0.0, 0.0),
                (100.0, -50.0),
                (-800.0, 1200.0),
                (3000.0, 4000.0),
            ] {
                let (la, lo) = geodetic(site, e, n);
                let (e2, n2) = enu(site, la, lo);
                let d: f64 = f64::hypot(e, n);
                // First order in d: the second-order term is d^2 / R times tan(lat) or so.
                let tol = 1e-6 + 2.0 * d * d / 6.37e6 * (1.0 + lat.to_radians().tan().abs());
                assert!(
                    (e2 - e).abs() < tol && (n2 - n).abs() < tol,
                    "{lat},{lon} {e},{n}: {e2},{n2} (tol {tol})"
                );
            }
        }
        // One degree of latitude at 45 degrees is 111,132 m (the meridian arc there).
        let site = GeoSite {
            latitude: 45.0,
            longitude: 0.0,
        };
        let (lat, _) = geodetic(site, 0.0, 111_132.0);
        assert!((lat - 46.0).abs() < 2e-3, "{lat}");
        // Across the antimeridian the longitude comes back into [-180, 180].
        let site = GeoSite {
            latitude: 0.0,
            longitude: 179.9999,
        };
        let (_, lon) = geodetic(site, 100.0, 0.0);
        assert!((-180.0..-179.99).contains(&lon), "{lon}");
    }
}

//! A synthetic street grid as GeoJSON text, shaped like an OpenStreetMap export: the map
//! that load benchmarks and tests generate instead of shipping a large file.

use std::fmt::Write;

use super::projection::LocalProjection;

/// GeoJSON text of a `columns` x `rows` grid of intersections `spacing_m` apart (m), about
/// (26.95° E, 60.5° N): one `LineString` feature per block-long street segment, each with
/// the properties an OpenStreetMap export carries (`highway`, `name`, `oneway`,
/// `maxspeed`), so the text is about 200 bytes per edge as in a real export. Every fifth
/// street is one-way (`"oneway": "yes"`), the others `null`. Coordinates have 7 decimals
/// (about 1 cm).
///
/// The grid has `2 * columns * rows - columns - rows` edges: 79 600 for 200 x 200 (15.7
/// MB of text). Edge cases: fewer than 2 columns or rows give a grid of parallel streets or
/// a single point (no edge); a non-finite or tiny spacing gives coincident vertices, which
/// [`super::RoadNetwork::from_geojson_str`] refuses.
///
/// ```
/// use standoff_targets::RoadNetwork;
/// use standoff_targets::road::street_grid_geojson;
///
/// let text = street_grid_geojson(4, 3, 100.0);
/// let net = RoadNetwork::from_geojson_str(&text, None)?;
/// assert_eq!((net.node_count(), net.edge_count()), (12, 17));
/// assert_eq!(net.intersection_count(), 8); // all but the 4 corners
/// # Ok::<(), standoff_targets::TargetError>(())
/// ```
pub fn street_grid_geojson(columns: usize, rows: usize, spacing_m: f64) -> String {
    let proj = LocalProjection::new(26.95, 60.5).expect("a valid reference");
    let lon_lat = |i: usize, j: usize| {
        let x = (i as f64 - 0.5 * columns as f64) * spacing_m;
        let y = (j as f64 - 0.5 * rows as f64) * spacing_m;
        proj.to_lon_lat(glam::DVec2::new(x, y))
    };
    let mut out = String::with_capacity(200 * 2 * columns * rows + 200);
    out.push_str(r#"{"type":"FeatureCollection","features":["#);
    let mut first = true;
    let mut segment = |out: &mut String, street: String, oneway: bool, a, b| {
        let ((lon_a, lat_a), (lon_b, lat_b)) = (a, b);
        if !first {
            out.push(',');
        }
        first = false;
        let oneway = if oneway { r#""yes""# } else { "null" };
        // Writing into a String cannot fail.
        let _ = write!(
            out,
            r#"{{"type":"Feature","properties":{{"highway":"residential","name":"{street}","oneway":{oneway},"maxspeed":"30"}},"geometry":{{"type":"LineString","coordinates":[[{lon_a:.7},{lat_a:.7}],[{lon_b:.7},{lat_b:.7}]]}}}}"#
        );
    };
    for j in 0..rows {
        for i in 0..columns.saturating_sub(1) {
            let street = format!("Katu {j}");
            segment(
                &mut out,
                street,
                j % 5 == 4,
                lon_lat(i, j),
                lon_lat(i + 1, j),
            );
        }
    }
    for i in 0..columns {
        for j in 0..rows.saturating_sub(1) {
            let street = format!("Tie {i}");
            segment(
                &mut out,
                street,
                i % 5 == 4,
                lon_lat(i, j),
                lon_lat(i, j + 1),
            );
        }
    }
    out.push_str("]}");
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::RoadNetwork;

    #[test]
    fn the_200_grid_has_the_issue_size() {
        // Edge count and text size of the map in the load benchmark.
        let text = street_grid_geojson(200, 200, 100.0);
        assert!(
            (15.0e6..16.5e6).contains(&(text.len() as f64)),
            "{}",
            text.len()
        );
        let net = RoadNetwork::from_geojson_str(&text, None).unwrap();
        assert_eq!(net.edge_count(), 79_600);
        assert_eq!(net.node_count(), 40_000);
        assert_eq!(net.component_count(), 1);
        assert_eq!(net.intersection_count(), 40_000 - 4);
    }

    #[test]
    fn spacing_survives_the_rounding() {
        let net = RoadNetwork::from_geojson_str(&street_grid_geojson(3, 2, 100.0), None).unwrap();
        for e in 0..net.edge_count() {
            let len = net.edge_length_m(e);
            assert!((len - 100.0).abs() < 0.05, "edge {e}: {len} m");
        }
        // Every fifth street is one-way: none here (streets 0..2).
        assert_eq!(net.oneway_count(), 0);
        let five = RoadNetwork::from_geojson_str(&street_grid_geojson(5, 2, 50.0), None).unwrap();
        // Street `Tie 4` (one edge between the two rows) is one-way.
        assert_eq!(five.oneway_count(), 1);
    }
}

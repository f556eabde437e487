//! The typed GeoJSON reader against the `geojson` crate: the same nodes bit for bit (the
//! distinct line vertices in order of first appearance, projected), the same edges and
//! lanes, on the Kouvola extract and generated street grids; and what it refuses.

use std::collections::HashMap;

use geojson::{GeoJson, GeometryValue};
use glam::DVec2;
use standoff_targets::road::street_grid_geojson;
use standoff_targets::{LocalProjection, RoadNetwork, TargetError};

use crate::KOUVOLA_GEOJSON;

/// One line's (lon, lat) vertices and its feature's `oneway` property as text.
type Line = (Vec<(f64, f64)>, Option<String>);

/// The line vertices of a FeatureCollection as the `geojson` crate reads them.
fn reference_lines(text: &str) -> Vec<Line> {
    let GeoJson::FeatureCollection(fc) = text.parse::<GeoJson>().unwrap() else {
        panic!("a FeatureCollection");
    };
    let mut out = Vec::new();
    for f in &fc.features {
        let oneway = f
            .property("oneway")
            .and_then(|v| v.as_str())
            .map(str::to_string);
        let Some(g) = &f.geometry else { continue };
        let lines: Vec<&Vec<geojson::Position>> = match &g.value {
            GeometryValue::LineString { coordinates } => vec![coordinates],
            GeometryValue::MultiLineString { coordinates } => coordinates.iter().collect(),
            _ => vec![],
        };
        for l in lines {
            let pts = l
                .iter()
                .map(|p| (p.as_slice()[0], p.as_slice()[1]))
                .collect();
            out.push((pts, oneway.clone()));
        }
    }
    out
}

/// Checks `net` against the reference reading of `text`: every node bit for bit, the edge
/// count and the lane count.
fn assert_same_as_reference(text: &str, net: &RoadNetwork) {
    let lines = reference_lines(text);
    let (mut lo, mut hi) = (
        (f64::INFINITY, f64::INFINITY),
        (f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    for (pts, _) in &lines {
        for &(x, y) in pts {
            lo = (lo.0.min(x), lo.1.min(y));
            hi = (hi.0.max(x), hi.1.max(y));
        }
    }
    let proj = LocalProjection::new(0.5 * (lo.0 + hi.0), 0.5 * (lo.1 + hi.1)).unwrap();
    assert_eq!(net.reference(), Some(proj.reference()));
    let mut index: HashMap<(u64, u64), usize> = HashMap::new();
    let mut nodes: Vec<DVec2> = Vec::new();
    let mut pairs: HashMap<(usize, usize), (bool, bool)> = HashMap::new();
    for (pts, oneway) in &lines {
        let one = matches!(oneway.as_deref(), Some("yes" | "1" | "true"));
        let mut prev: Option<usize> = None;
        for &(x, y) in pts {
            let id = *index.entry((x.to_bits(), y.to_bits())).or_insert_with(|| {
                nodes.push(proj.to_local(x, y));
                nodes.len() - 1
            });
            if let Some(a) = prev.filter(|&a| a != id) {
                let dirs = pairs.entry((a.min(id), a.max(id))).or_default();
                let forward = a < id;
                if forward || !one {
                    dirs.0 = true;
                }
                if !forward || !one {
                    dirs.1 = true;
                }
            }
            prev = Some(id);
        }
    }
    assert_eq!(net.node_count(), nodes.len());
    for (i, (got, want)) in net.nodes().iter().zip(&nodes).enumerate() {
        assert_eq!(
            got.to_array().map(f64::to_bits),
            want.to_array().map(f64::to_bits),
            "node {i}"
        );
    }
    assert_eq!(net.edge_count(), pairs.len());
    let lanes: usize = pairs
        .values()
        .map(|d| usize::from(d.0) + usize::from(d.1))
        .sum();
    assert_eq!(net.lane_count(), lanes);
}

#[test]
fn kouvola_reads_as_the_geojson_crate_reads_it() {
    let net = RoadNetwork::from_geojson_str(KOUVOLA_GEOJSON, None).unwrap();
    assert_same_as_reference(KOUVOLA_GEOJSON, &net);
}

#[test]
fn a_street_grid_reads_as_the_geojson_crate_reads_it() {
    let text = street_grid_geojson(30, 20, 80.0);
    let net = RoadNetwork::from_geojson_str(&text, None).unwrap();
    assert_eq!(net.edge_count(), 2 * 30 * 20 - 30 - 20);
    assert_same_as_reference(&text, &net);
}

#[test]
fn members_in_any_order_and_foreign_members_are_read() {
    // `type` after the coordinates, unknown members of every kind, a null geometry, a
    // MultiLineString inside a GeometryCollection, integer coordinates, a height.
    let text = r#"{"features": [
        {"geometry": null, "type": "Feature", "properties": {"oneway": "yes"}},
        {"id": 7, "properties": {"oneway": "yes", "tags": {"a": [1, {"b": null}]}},
         "geometry": {"coordinates": [[0, 0, 12.5], [0.001, 0]], "type": "LineString", "bbox": [0, 0, 1, 1]},
         "type": "Feature"},
        {"type": "Feature", "properties": null, "geometry": {"type": "GeometryCollection",
         "geometries": [{"type": "Point", "coordinates": [5, 5]},
                        {"type": "MultiLineString", "coordinates": [[[0.001, 0], [0.001, 0.001]], [[0.001, 0.001], [0, 0.001]]]}]}}
        ], "type": "FeatureCollection", "crs": {"type": "name"}}"#;
    let net = RoadNetwork::from_geojson_str(text, None).unwrap();
    assert_eq!(
        (net.node_count(), net.edge_count(), net.lane_count()),
        (4, 3, 5)
    );
    assert_eq!(net.oneway_count(), 1);
}

#[test]
fn malformed_documents_name_what_is_wrong() {
    for (text, says) in [
        (
            r#"{"type": "LineString", "coordinates": [[[0, 0], [1, 1]]]}"#,
            "array of positions",
        ),
        (
            r#"{"type": "MultiLineString", "coordinates": [[0, 0], [1, 1]]}"#,
            "arrays of positions",
        ),
        (
            r#"{"type": "LineString", "coordinates": [[0, "x"]]}"#,
            "number or an array",
        ),
        (
            r#"{"type": "FeatureCollection", "features": [{"type": "Point", "coordinates": [0, 0]}]}"#,
            "feature 0",
        ),
        (r#"{"type": "FeatureCollection"}"#, "without features"),
        (
            r#"{"type": "Feature", "geometry": {"type": "Feature"}}"#,
            "geometry is expected",
        ),
        (
            r#"{"type": "Linestring", "coordinates": []}"#,
            "unknown GeoJSON type \"Linestring\"",
        ),
        (
            r#"{"coordinates": [[0, 0], [1, 1]]}"#,
            "missing field `type`",
        ),
    ] {
        let e = RoadNetwork::from_geojson_str(text, None).unwrap_err();
        assert!(matches!(e, TargetError::GeoJson { .. }), "{text}: {e:?}");
        let message = e.to_string();
        assert!(message.contains(says), "{text}: {message}");
        assert!(
            message.starts_with("invalid GeoJSON road map: "),
            "{message}"
        );
    }
    // A position with one number is a bad coordinate of its feature.
    let e = RoadNetwork::from_geojson_str(
        r#"{"type": "LineString", "coordinates": [[0, 0], [1]]}"#,
        None,
    )
    .unwrap_err();
    assert_eq!(
        e,
        TargetError::BadCoordinate {
            feature: 0,
            position: vec![1.0]
        }
    );
}

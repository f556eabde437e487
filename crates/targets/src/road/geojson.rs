//! Road networks from GeoJSON (OpenStreetMap exports): split ways at shared vertices.

use std::collections::HashMap;

use ::geojson::{Feature, GeoJson, Geometry, GeometryValue, JsonValue, Position};
use glam::DVec2;

use super::network::{EdgeDirs, MIN_EDGE_LENGTH_M, RoadNetwork};
use super::projection::LocalProjection;
use crate::TargetError;

/// Driving direction of a way, from its `oneway` property.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Oneway {
    No,
    Forward,
    Backward,
}

/// `oneway` = `yes`/`1`/`true` (string, number or boolean): forward; `-1`: reversed; anything
/// else (absent, `null`, `no`, `reversible`, ...): two-way.
fn oneway_of(value: Option<&JsonValue>) -> Oneway {
    match value {
        Some(JsonValue::Bool(true)) => Oneway::Forward,
        Some(JsonValue::Number(n)) => match n.as_f64() {
            Some(1.0) => Oneway::Forward,
            Some(-1.0) => Oneway::Backward,
            _ => Oneway::No,
        },
        Some(JsonValue::String(s)) => match s.trim().to_ascii_lowercase().as_str() {
            "yes" | "1" | "true" => Oneway::Forward,
            "-1" => Oneway::Backward,
            _ => Oneway::No,
        },
        _ => Oneway::No,
    }
}

/// One way: its vertices (lon, lat) and direction, and the feature it came from.
struct Way<'a> {
    feature: usize,
    coords: &'a [Position],
    oneway: Oneway,
}

fn collect_lines<'a>(
    geometry: &'a Geometry,
    feature: usize,
    oneway: Oneway,
    out: &mut Vec<Way<'a>>,
) {
    match &geometry.value {
        GeometryValue::LineString { coordinates } => out.push(Way {
            feature,
            coords: coordinates,
            oneway,
        }),
        GeometryValue::MultiLineString { coordinates } => {
            out.extend(coordinates.iter().map(|c| Way {
                feature,
                coords: c,
                oneway,
            }))
        }
        GeometryValue::GeometryCollection { geometries } => {
            for g in geometries {
                collect_lines(g, feature, oneway, out);
            }
        }
        _ => {}
    }
}

fn feature_lines<'a>(f: &'a Feature, index: usize, out: &mut Vec<Way<'a>>) {
    if let Some(g) = &f.geometry {
        collect_lines(g, index, oneway_of(f.property("oneway")), out);
    }
}

/// (lon, lat) of a position, checked.
fn lon_lat(p: &Position, feature: usize) -> Result<(f64, f64), TargetError> {
    let s = p.as_slice();
    match s {
        [lon, lat, ..]
            if lon.is_finite()
                && lat.is_finite()
                && (-180.0..=180.0).contains(lon)
                && (-90.0..=90.0).contains(lat) =>
        {
            Ok((*lon, *lat))
        }
        _ => Err(TargetError::BadCoordinate {
            feature,
            position: s.to_vec(),
        }),
    }
}

/// Bit pattern of a coordinate pair, with -0.0 read as 0.0, for exact vertex matching.
fn key(lon: f64, lat: f64) -> (u64, u64) {
    ((lon + 0.0).to_bits(), (lat + 0.0).to_bits())
}

impl RoadNetwork {
    /// A road network from GeoJSON text: every LineString and MultiLineString (also inside
    /// GeometryCollections, in a FeatureCollection, a single Feature or a bare Geometry) is a
    /// way; other geometries are ignored.
    ///
    /// - Positions are (lon, lat) in degrees (a third number, the height, is ignored) and are
    ///   projected to local metres about `reference` (lon, lat), by default the centre of
    ///   the bounding box of all line vertices, with [`LocalProjection`] (equirectangular;
    ///   16 m error at 10 km from the reference at 60.5° N, see there).
    /// - Vertices with identical coordinates are one node, so every vertex shared by two ways,
    ///   or visited twice by one, joins them: ways are split there. Each pair of consecutive
    ///   vertices is an edge; a consecutive repeat of the same vertex is skipped, and a
    ///   segment that two ways share is one edge (driven in every direction either way
    ///   allows).
    /// - The `oneway` property (`yes`, `1`, `true`, or `-1` for against the vertex order;
    ///   strings, numbers or booleans) makes a way one-way; anything else is two-way.
    ///   Directions implied by other tags (motorways, roundabouts) are not inferred.
    ///
    /// # Errors
    /// [`TargetError::GeoJson`] for text that is not GeoJSON; [`TargetError::NoLineFeatures`]
    /// without any line geometry; [`TargetError::BadCoordinate`] for a position that is not a
    /// finite (lon, lat); [`TargetError::BadReference`] for an unusable reference;
    /// [`TargetError::NoEdges`] if the lines hold no segment (all single points);
    /// [`TargetError::ZeroLengthEdge`] for two distinct vertices less than 1e-6 m apart.
    ///
    /// ```
    /// use standoff_targets::RoadNetwork;
    ///
    /// // Two ways crossing at a shared middle vertex: a 4-way intersection.
    /// let text = r#"{"type": "FeatureCollection", "features": [
    ///   {"type": "Feature", "properties": {"oneway": "yes"}, "geometry": {"type": "LineString",
    ///     "coordinates": [[26.940, 60.530], [26.941, 60.530], [26.942, 60.530]]}},
    ///   {"type": "Feature", "properties": {}, "geometry": {"type": "LineString",
    ///     "coordinates": [[26.941, 60.529], [26.941, 60.530], [26.941, 60.531]]}}
    /// ]}"#;
    /// let net = RoadNetwork::from_geojson_str(text, None)?;
    /// assert_eq!((net.node_count(), net.edge_count(), net.intersection_count()), (5, 4, 1));
    /// assert_eq!(net.lane_count(), 6); // the east-west way is one-way
    /// # Ok::<(), standoff_targets::TargetError>(())
    /// ```
    pub fn from_geojson_str(
        text: &str,
        reference: Option<(f64, f64)>,
    ) -> Result<Self, TargetError> {
        let doc: GeoJson = text
            .parse()
            .map_err(|e: ::geojson::Error| TargetError::GeoJson {
                message: e.to_string(),
            })?;
        let mut ways = Vec::new();
        match &doc {
            GeoJson::FeatureCollection(fc) => {
                for (i, f) in fc.features.iter().enumerate() {
                    feature_lines(f, i, &mut ways);
                }
            }
            GeoJson::Feature(f) => feature_lines(f, 0, &mut ways),
            GeoJson::Geometry(g) => collect_lines(g, 0, Oneway::No, &mut ways),
        }
        if ways.is_empty() {
            return Err(TargetError::NoLineFeatures);
        }
        // Check every position and find the bounding box.
        let (mut lo, mut hi) = (DVec2::INFINITY, DVec2::NEG_INFINITY);
        for w in &ways {
            for p in w.coords {
                let (lon, lat) = lon_lat(p, w.feature)?;
                lo = lo.min(DVec2::new(lon, lat));
                hi = hi.max(DVec2::new(lon, lat));
            }
        }
        let (ref_lon, ref_lat) = match reference {
            Some(r) => r,
            None if lo.is_finite() => (0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y)),
            None => return Err(TargetError::NoEdges),
        };
        let proj = LocalProjection::new(ref_lon, ref_lat)?;

        let mut index: HashMap<(u64, u64), usize> = HashMap::new();
        let mut nodes: Vec<DVec2> = Vec::new();
        let mut edges: Vec<EdgeDirs> = Vec::new();
        let mut edge_of_pair: HashMap<(usize, usize), usize> = HashMap::new();
        for w in &ways {
            let mut prev: Option<usize> = None;
            for p in w.coords {
                let (lon, lat) = lon_lat(p, w.feature)?;
                let next_id = nodes.len();
                let id = *index.entry(key(lon, lat)).or_insert(next_id);
                if id == next_id {
                    nodes.push(proj.to_local(lon, lat));
                }
                if let Some(a) = prev.filter(|&a| a != id) {
                    let b = id;
                    let length_m = nodes[a].distance(nodes[b]);
                    if length_m <= MIN_EDGE_LENGTH_M {
                        return Err(TargetError::ZeroLengthEdge {
                            edge: w.feature,
                            ax: nodes[a].x,
                            ay: nodes[a].y,
                            bx: nodes[b].x,
                            by: nodes[b].y,
                            length_m,
                        });
                    }
                    let (fwd, bwd) = match w.oneway {
                        Oneway::No => (true, true),
                        Oneway::Forward => (true, false),
                        Oneway::Backward => (false, true),
                    };
                    match edge_of_pair.get(&(a.min(b), a.max(b))) {
                        Some(&k) => {
                            // A shared segment: allow what either way allows.
                            let e = &mut edges[k];
                            let same = e.a == a;
                            e.forward |= if same { fwd } else { bwd };
                            e.backward |= if same { bwd } else { fwd };
                        }
                        None => {
                            edge_of_pair.insert((a.min(b), a.max(b)), edges.len());
                            edges.push(EdgeDirs {
                                a,
                                b,
                                forward: fwd,
                                backward: bwd,
                            });
                        }
                    }
                }
                prev = Some(id);
            }
        }
        // Vertices of lines without any segment are dropped (they join nothing).
        let mut used = vec![false; nodes.len()];
        for e in &edges {
            used[e.a] = true;
            used[e.b] = true;
        }
        let mut new_index = vec![usize::MAX; nodes.len()];
        let mut kept = Vec::with_capacity(nodes.len());
        for (i, p) in nodes.iter().enumerate() {
            if used[i] {
                new_index[i] = kept.len();
                kept.push(*p);
            }
        }
        for e in &mut edges {
            e.a = new_index[e.a];
            e.b = new_index[e.b];
        }
        let names = vec![None; kept.len()];
        RoadNetwork::checked(kept, names, edges, Some(proj.reference()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fc(features: &str) -> String {
        format!(r#"{{"type": "FeatureCollection", "features": [{features}]}}"#)
    }

    fn line(props: &str, coords: &str) -> String {
        format!(
            r#"{{"type": "Feature", "properties": {props}, "geometry": {{"type": "LineString", "coordinates": {coords}}}}}"#
        )
    }

    #[test]
    fn oneway_values() {
        let j = |s: &str| serde_json_value(s);
        assert_eq!(oneway_of(Some(&j(r#""yes""#))), Oneway::Forward);
        assert_eq!(oneway_of(Some(&j(r#""1""#))), Oneway::Forward);
        assert_eq!(oneway_of(Some(&j(r#""true""#))), Oneway::Forward);
        assert_eq!(oneway_of(Some(&j("true"))), Oneway::Forward);
        assert_eq!(oneway_of(Some(&j("1"))), Oneway::Forward);
        assert_eq!(oneway_of(Some(&j(r#""-1""#))), Oneway::Backward);
        assert_eq!(oneway_of(Some(&j("-1"))), Oneway::Backward);
        assert_eq!(oneway_of(Some(&j(r#""no""#))), Oneway::No);
        assert_eq!(oneway_of(Some(&j("null"))), Oneway::No);
        assert_eq!(oneway_of(None), Oneway::No);
    }

    fn serde_json_value(s: &str) -> JsonValue {
        // The geojson crate parses JSON for us: wrap the value as a property.
        let text = line(&format!(r#"{{"v": {s}}}"#), "[[0, 0], [1, 1]]");
        let f: Feature = text
            .parse::<GeoJson>()
            .ok()
            .and_then(|g| match g {
                GeoJson::Feature(f) => Some(f),
                _ => None,
            })
            .expect("valid test feature");
        f.property("v").cloned().expect("property v")
    }

    #[test]
    fn reversed_oneway_drives_against_vertex_order() {
        let text = fc(&line(r#"{"oneway": "-1"}"#, "[[0.0, 0.0], [0.001, 0.0]]"));
        let net = RoadNetwork::from_geojson_str(&text, Some((0.0, 0.0))).unwrap();
        assert_eq!(net.lane_count(), 1);
        let e = net.edge(0).unwrap();
        assert!(e.oneway);
        assert!(net.nodes()[e.to].x < net.nodes()[e.from].x);
    }

    #[test]
    fn shared_segment_merges_directions() {
        let a = line(r#"{"oneway": "yes"}"#, "[[0.0, 0.0], [0.001, 0.0]]");
        let b = line(r#"{"oneway": "yes"}"#, "[[0.001, 0.0], [0.0, 0.0]]");
        let net = RoadNetwork::from_geojson_str(&fc(&format!("{a}, {b}")), None).unwrap();
        assert_eq!((net.edge_count(), net.lane_count()), (1, 2));
    }

    #[test]
    fn way_visiting_a_vertex_twice_splits_there() {
        // A lollipop: 0 -> 1 -> 2 -> 3 -> 1; vertex 1 has three edges.
        let coords = "[[0.0, 0.0], [0.001, 0.0], [0.002, 0.0], [0.002, 0.001], [0.001, 0.0]]";
        let net = RoadNetwork::from_geojson_str(&fc(&line("{}", coords)), None).unwrap();
        assert_eq!((net.node_count(), net.edge_count()), (4, 4));
        assert_eq!(net.intersection_count(), 1);
        assert_eq!(net.dead_end_count(), 1);
    }

    #[test]
    fn bad_geojson_is_an_error() {
        assert!(matches!(
            RoadNetwork::from_geojson_str("{not json", None),
            Err(TargetError::GeoJson { .. })
        ));
        let point = r#"{"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [1, 2]}}"#;
        assert_eq!(
            RoadNetwork::from_geojson_str(&fc(point), None).unwrap_err(),
            TargetError::NoLineFeatures
        );
        assert_eq!(
            RoadNetwork::from_geojson_str(&fc(""), None).unwrap_err(),
            TargetError::NoLineFeatures
        );
        assert!(matches!(
            RoadNetwork::from_geojson_str(&fc(&line("{}", "[[0, 0], [200, 0]]")), None),
            Err(TargetError::BadCoordinate { feature: 0, .. })
        ));
        assert_eq!(
            RoadNetwork::from_geojson_str(&fc(&line("{}", "[[1, 1], [1, 1]]")), None).unwrap_err(),
            TargetError::NoEdges
        );
        assert!(matches!(
            RoadNetwork::from_geojson_str(&fc(&line("{}", "[[1, 1], [1, 2]]")), Some((0.0, 95.0))),
            Err(TargetError::BadReference { .. })
        ));
    }
}

//! Road networks from GeoJSON (OpenStreetMap exports): split ways at shared vertices.
//!
//! The text is read with serde straight into the few typed fields a road map needs (the
//! `type`s, the line coordinates as flat numbers, the `oneway` property); every other
//! member is skipped without being built, and the features are turned into ways as they
//! are read, so no JSON tree of the whole document is ever held.

use std::collections::HashMap;
use std::fmt;

use glam::DVec2;
use serde::Deserialize;
use serde::de::{self, DeserializeSeed, Deserializer, IgnoredAny, SeqAccess, Visitor};

use super::network::{EdgeDirs, FastHash, MIN_EDGE_LENGTH_M, RoadNetwork};
use super::projection::LocalProjection;
use crate::TargetError;

/// Driving direction of a way, from its `oneway` property.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
enum Oneway {
    #[default]
    No,
    Forward,
    Backward,
}

impl Oneway {
    /// `yes`/`1`/`true` (any case, trimmed): forward; `-1`: reversed; anything else: two-way.
    fn of_str(s: &str) -> Self {
        match s.trim().to_ascii_lowercase().as_str() {
            "yes" | "1" | "true" => Self::Forward,
            "-1" => Self::Backward,
            _ => Self::No,
        }
    }

    fn of_number(n: f64) -> Self {
        if n == 1.0 {
            Self::Forward
        } else if n == -1.0 {
            Self::Backward
        } else {
            Self::No
        }
    }
}

/// `oneway` = `yes`/`1`/`true` (string, number or boolean): forward; `-1`: reversed; anything
/// else (absent, `null`, `no`, `reversible`, an object, ...): two-way.
impl<'de> Deserialize<'de> for Oneway {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Oneway;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("any JSON value")
            }
            fn visit_bool<E>(self, v: bool) -> Result<Oneway, E> {
                Ok(if v { Oneway::Forward } else { Oneway::No })
            }
            fn visit_i64<E>(self, v: i64) -> Result<Oneway, E> {
                Ok(Oneway::of_number(v as f64))
            }
            fn visit_u64<E>(self, v: u64) -> Result<Oneway, E> {
                Ok(Oneway::of_number(v as f64))
            }
            fn visit_f64<E>(self, v: f64) -> Result<Oneway, E> {
                Ok(Oneway::of_number(v))
            }
            fn visit_str<E>(self, v: &str) -> Result<Oneway, E> {
                Ok(Oneway::of_str(v))
            }
            fn visit_unit<E>(self) -> Result<Oneway, E> {
                Ok(Oneway::No)
            }
            fn visit_none<E>(self) -> Result<Oneway, E> {
                Ok(Oneway::No)
            }
            fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Oneway, D::Error> {
                d.deserialize_any(self)
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Oneway, A::Error> {
                while seq.next_element::<IgnoredAny>()?.is_some() {}
                Ok(Oneway::No)
            }
            fn visit_map<A: de::MapAccess<'de>>(self, mut map: A) -> Result<Oneway, A::Error> {
                while map.next_entry::<IgnoredAny, IgnoredAny>()?.is_some() {}
                Ok(Oneway::No)
            }
        }
        d.deserialize_any(V)
    }
}

/// The `type` member of a GeoJSON object.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    FeatureCollection,
    Feature,
    Point,
    MultiPoint,
    LineString,
    MultiLineString,
    Polygon,
    MultiPolygon,
    GeometryCollection,
}

impl<'de> Deserialize<'de> for Kind {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl Visitor<'_> for V {
            type Value = Kind;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a GeoJSON type name")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Kind, E> {
                Ok(match v {
                    "FeatureCollection" => Kind::FeatureCollection,
                    "Feature" => Kind::Feature,
                    "Point" => Kind::Point,
                    "MultiPoint" => Kind::MultiPoint,
                    "LineString" => Kind::LineString,
                    "MultiLineString" => Kind::MultiLineString,
                    "Polygon" => Kind::Polygon,
                    "MultiPolygon" => Kind::MultiPolygon,
                    "GeometryCollection" => Kind::GeometryCollection,
                    _ => return Err(E::custom(format!("unknown GeoJSON type {v:?}"))),
                })
            }
        }
        d.deserialize_str(V)
    }
}

/// The `properties` of a feature: only `oneway` is read.
#[derive(Debug, Default, Deserialize)]
struct Properties {
    #[serde(default)]
    oneway: Oneway,
}

/// A `coordinates` member of any nesting depth, flat: every number in order, and where
/// each array closes (its depth, 1 for the member itself, and the count of numbers read
/// by then).
#[derive(Debug, Default)]
struct Coords {
    nums: Vec<f64>,
    closes: Vec<(u8, u32)>,
    /// Bit `k` set: some number sits directly in an array of depth `k`.
    number_depths: u32,
}

/// Reads the elements of one array of depth `depth` into a [`Coords`].
struct ArraySeed<'a> {
    out: &'a mut Coords,
    depth: u8,
}

/// Reads one element of an array of depth `depth`: a number, or an array one deeper.
struct ElementSeed<'a> {
    out: &'a mut Coords,
    depth: u8,
}

impl<'de> DeserializeSeed<'de> for ArraySeed<'_> {
    type Value = ();
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_seq(self)
    }
}

impl<'de> Visitor<'de> for ArraySeed<'_> {
    type Value = ();
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("an array of coordinates")
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        let depth = self.depth;
        while seq
            .next_element_seed(ElementSeed {
                out: &mut *self.out,
                depth,
            })?
            .is_some()
        {}
        let n = u32::try_from(self.out.nums.len())
            .map_err(|_| de::Error::custom("too many coordinates"))?;
        self.out.closes.push((depth, n));
        Ok(())
    }
}

impl<'de> DeserializeSeed<'de> for ElementSeed<'_> {
    type Value = ();
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_any(self)
    }
}

impl ElementSeed<'_> {
    fn number(self, v: f64) {
        self.out.nums.push(v);
        self.out.number_depths |= 1 << self.depth.min(31);
    }
}

impl<'de> Visitor<'de> for ElementSeed<'_> {
    type Value = ();
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a number or an array of coordinates")
    }
    fn visit_f64<E>(self, v: f64) -> Result<(), E> {
        self.number(v);
        Ok(())
    }
    fn visit_i64<E>(self, v: i64) -> Result<(), E> {
        self.number(v as f64);
        Ok(())
    }
    fn visit_u64<E>(self, v: u64) -> Result<(), E> {
        self.number(v as f64);
        Ok(())
    }
    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<(), A::Error> {
        if self.depth >= 8 {
            return Err(de::Error::custom("coordinates nested deeper than 8 arrays"));
        }
        ArraySeed {
            out: self.out,
            depth: self.depth + 1,
        }
        .visit_seq(seq)
    }
}

impl<'de> Deserialize<'de> for Coords {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let mut out = Coords::default();
        ArraySeed {
            out: &mut out,
            depth: 1,
        }
        .deserialize(d)?;
        Ok(out)
    }
}

/// One GeoJSON object: a FeatureCollection, a Feature or a Geometry (only the members a
/// road map needs; the others are skipped unread).
#[derive(Debug, Deserialize)]
struct Object {
    #[serde(rename = "type")]
    kind: Kind,
    /// A FeatureCollection's features, turned into ways as they are read.
    #[serde(default)]
    features: Option<Features>,
    #[serde(default)]
    geometry: Option<Box<Object>>,
    #[serde(default)]
    properties: Option<Properties>,
    #[serde(default)]
    coordinates: Option<Coords>,
    #[serde(default)]
    geometries: Option<Vec<Object>>,
}

/// Every way of a document: positions as flat numbers, each way a range of positions.
#[derive(Debug, Default)]
struct Lines {
    /// Every position's numbers, one after another.
    nums: Vec<f64>,
    /// End (in `nums`) of each position.
    position_ends: Vec<usize>,
    ways: Vec<Way>,
}

/// One way: the end of its positions (in `Lines::position_ends`), its feature and direction.
#[derive(Debug, Clone, Copy)]
struct Way {
    end: usize,
    feature: usize,
    oneway: Oneway,
}

impl Lines {
    /// The positions of way `w`, each as its numbers.
    fn positions(&self, w: usize) -> impl Iterator<Item = &[f64]> + '_ {
        let start = if w == 0 { 0 } else { self.ways[w - 1].end };
        let ends = &self.position_ends[start..self.ways[w].end];
        let mut from = if start == 0 {
            0
        } else {
            self.position_ends[start - 1]
        };
        ends.iter().map(move |&end| {
            let p = &self.nums[from..end];
            from = end;
            p
        })
    }

    /// Adds the line geometries of `obj` (a Geometry) for feature `feature`.
    fn add_geometry(&mut self, obj: &Object, feature: usize, oneway: Oneway) -> Result<(), String> {
        // Depth of the arrays that are positions: 2 in a LineString, 3 in a MultiLineString.
        let position_depth = match obj.kind {
            Kind::LineString => 2,
            Kind::MultiLineString => 3,
            Kind::GeometryCollection => {
                for g in obj.geometries.iter().flatten() {
                    self.add_geometry(g, feature, oneway)?;
                }
                return Ok(());
            }
            Kind::Feature | Kind::FeatureCollection => {
                return Err(format!("a {:?} where a geometry is expected", obj.kind));
            }
            _ => return Ok(()),
        };
        let Some(c) = &obj.coordinates else {
            return Err(format!("a {:?} without coordinates", obj.kind));
        };
        if c.number_depths & !(1 << position_depth) != 0 {
            return Err(format!(
                "{:?} coordinates must be {}",
                obj.kind,
                if position_depth == 2 {
                    "an array of positions"
                } else {
                    "an array of arrays of positions"
                }
            ));
        }
        let base = self.nums.len();
        self.nums.extend_from_slice(&c.nums);
        for &(depth, n) in &c.closes {
            if depth == position_depth {
                self.position_ends.push(base + n as usize);
            } else if depth + 1 == position_depth {
                self.ways.push(Way {
                    end: self.position_ends.len(),
                    feature,
                    oneway,
                });
            }
        }
        Ok(())
    }

    /// Adds the lines of feature `obj` (index `feature`).
    fn add_feature(&mut self, obj: &Object, feature: usize) -> Result<(), String> {
        if obj.kind != Kind::Feature {
            return Err(format!("a {:?} where a Feature is expected", obj.kind));
        }
        let oneway = obj.properties.as_ref().map_or(Oneway::No, |p| p.oneway);
        match &obj.geometry {
            Some(g) => self.add_geometry(g, feature, oneway),
            None => Ok(()),
        }
    }
}

/// A FeatureCollection's `features`, read one feature at a time into [`Lines`].
#[derive(Debug, Default)]
struct Features(Lines);

impl<'de> Deserialize<'de> for Features {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Features;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an array of features")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Features, A::Error> {
                let mut lines = Lines::default();
                let mut i = 0;
                while let Some(f) = seq.next_element::<Object>()? {
                    lines
                        .add_feature(&f, i)
                        .map_err(|m| de::Error::custom(format!("feature {i}: {m}")))?;
                    i += 1;
                }
                Ok(Features(lines))
            }
        }
        d.deserialize_seq(V)
    }
}

/// The ways of a GeoJSON document.
fn read_lines(text: &str) -> Result<Lines, TargetError> {
    let bad = |message: String| TargetError::GeoJson { message };
    let doc: Object = serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
    match doc.kind {
        Kind::FeatureCollection => match doc.features {
            Some(Features(lines)) => Ok(lines),
            None => Err(bad("a FeatureCollection without features".into())),
        },
        Kind::Feature => {
            let mut lines = Lines::default();
            lines.add_feature(&doc, 0).map_err(bad)?;
            Ok(lines)
        }
        _ => {
            let mut lines = Lines::default();
            lines.add_geometry(&doc, 0, Oneway::No).map_err(bad)?;
            Ok(lines)
        }
    }
}

/// (lon, lat) of a position, checked.
fn lon_lat(p: &[f64], feature: usize) -> Result<(f64, f64), TargetError> {
    match p {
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
            position: p.to_vec(),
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
        let lines = read_lines(text)?;
        if lines.ways.is_empty() {
            return Err(TargetError::NoLineFeatures);
        }
        // Check every position and find the bounding box.
        let (mut lo, mut hi) = (DVec2::INFINITY, DVec2::NEG_INFINITY);
        for (k, w) in lines.ways.iter().enumerate() {
            for p in lines.positions(k) {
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

        let positions = lines.position_ends.len();
        let mut index: HashMap<(u64, u64), usize, FastHash> =
            HashMap::with_capacity_and_hasher(positions, FastHash);
        let mut nodes: Vec<DVec2> = Vec::new();
        let mut edges: Vec<EdgeDirs> = Vec::with_capacity(positions);
        let mut edge_of_pair: HashMap<(usize, usize), usize, FastHash> =
            HashMap::with_capacity_and_hasher(positions, FastHash);
        for (k, w) in lines.ways.iter().enumerate() {
            let mut prev: Option<usize> = None;
            for p in lines.positions(k) {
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
        drop(lines);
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
        let j = |s: &str| serde_json::from_str::<Oneway>(s).unwrap();
        assert_eq!(j(r#""yes""#), Oneway::Forward);
        assert_eq!(j(r#"" YES ""#), Oneway::Forward);
        assert_eq!(j(r#""1""#), Oneway::Forward);
        assert_eq!(j(r#""true""#), Oneway::Forward);
        assert_eq!(j("true"), Oneway::Forward);
        assert_eq!(j("1"), Oneway::Forward);
        assert_eq!(j("1.0"), Oneway::Forward);
        assert_eq!(j(r#""-1""#), Oneway::Backward);
        assert_eq!(j("-1"), Oneway::Backward);
        assert_eq!(j(r#""no""#), Oneway::No);
        assert_eq!(j("false"), Oneway::No);
        assert_eq!(j("null"), Oneway::No);
        assert_eq!(j("2"), Oneway::No);
        assert_eq!(j(r#"{"a": [1, "yes"]}"#), Oneway::No);
        assert_eq!(j(r#"["yes"]"#), Oneway::No);
        assert_eq!(Properties::default().oneway, Oneway::No);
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

//! The error type of every validated constructor and loader in this crate.

use thiserror::Error;

/// Why a target model, road network or map file was rejected.
///
/// Every message names the offending parameter or map element, its value, and the rule it
/// breaks, so that a scenario author can fix the input without reading the code.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum TargetError {
    /// A scalar parameter is out of its allowed range (NaN, infinite, negative, ...).
    #[error("invalid {name} = {value}: {reason}")]
    InvalidParameter {
        /// Parameter name, with its unit (e.g. `speed_m_s`).
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The rule the value breaks (e.g. "must be finite and >= 0").
        reason: &'static str,
    },
    /// A point has a NaN or infinite coordinate.
    #[error("invalid {name}: ({x}, {y}) is not a finite point")]
    NonFinitePoint {
        /// Which point (e.g. `waypoint 3`, `node "a"`).
        name: String,
        /// Its x (east) coordinate, m.
        x: f64,
        /// Its y (north) coordinate, m.
        y: f64,
    },
    /// A speed range whose minimum exceeds its maximum.
    #[error("invalid speed range: speed_min_m_s = {min} exceeds speed_max_m_s = {max}")]
    SpeedRange {
        /// The minimum speed, m/s.
        min: f64,
        /// The maximum speed, m/s.
        max: f64,
    },
    /// An initial speed above the model's speed limit.
    #[error("invalid speed_m_s = {speed}: exceeds speed_max_m_s = {max}")]
    SpeedAboveMax {
        /// The initial speed, m/s.
        speed: f64,
        /// The maximum speed, m/s.
        max: f64,
    },
    /// A waypoint list that is too short to define any motion.
    #[error("invalid waypoints: {count} point(s) given, at least 2 are needed")]
    TooFewWaypoints {
        /// Number of points given.
        count: usize,
    },
    /// Two parallel lists whose lengths do not match.
    #[error("invalid {name}: {found} value(s) given, {expected} expected ({why})")]
    LengthMismatch {
        /// The list that has the wrong length (e.g. `speeds_m_s`).
        name: &'static str,
        /// The length it must have.
        expected: usize,
        /// The length it has.
        found: usize,
        /// Where the expected length comes from.
        why: &'static str,
    },
    /// One value of a list parameter is out of its allowed range.
    #[error("invalid {name}[{index}] = {value}: {reason}")]
    InvalidListValue {
        /// The list parameter, with its unit (e.g. `times_s`, `speeds_m_s`).
        name: &'static str,
        /// Index of the value in the list.
        index: usize,
        /// The rejected value.
        value: f64,
        /// The rule the value breaks.
        reason: &'static str,
    },
    /// A waypoint time that does not come strictly after the one before it.
    #[error(
        "invalid times_s[{index}] = {value}: waypoint times must increase strictly, \
         but times_s[{}] = {previous}", index - 1
    )]
    TimesNotIncreasing {
        /// Index of the offending time.
        index: usize,
        /// The offending time, s.
        value: f64,
        /// The time before it, s.
        previous: f64,
    },
    /// A road edge that names a node which does not exist.
    #[error("invalid edge {edge}: node {node} does not exist")]
    UnknownNode {
        /// Index of the edge (0-based, in file order).
        edge: usize,
        /// The unknown node id, as written.
        node: String,
    },
    /// Two nodes with the same id.
    #[error("invalid node {id}: the id is used by more than one node")]
    DuplicateNode {
        /// The repeated id.
        id: String,
    },
    /// A node that no edge uses.
    #[error("invalid node {id}: no edge uses it (isolated nodes are not allowed)")]
    UnusedNode {
        /// The node id.
        id: String,
    },
    /// An edge (or a piece of a polyline edge) whose two ends coincide.
    #[error(
        "invalid edge {edge}: segment from ({ax}, {ay}) to ({bx}, {by}) has length {length_m} m, \
         road segments must be longer than 1e-6 m"
    )]
    ZeroLengthEdge {
        /// Index of the edge (0-based, in file order; for GeoJSON the feature index).
        edge: usize,
        /// Start x, m.
        ax: f64,
        /// Start y, m.
        ay: f64,
        /// End x, m.
        bx: f64,
        /// End y, m.
        by: f64,
        /// The segment length, m.
        length_m: f64,
    },
    /// The same road segment given twice in a hand-written map.
    #[error("invalid edge {edge}: it repeats the segment between nodes {a} and {b}")]
    DuplicateEdge {
        /// Index of the repeating edge.
        edge: usize,
        /// One end, as written.
        a: String,
        /// The other end, as written.
        b: String,
    },
    /// A road network without a single edge.
    #[error("invalid road network: it has no edges")]
    NoEdges,
    /// A TOML map that does not parse or does not follow the map format.
    #[error("invalid TOML road map: {message}")]
    Toml {
        /// The parser's message (with line and column).
        message: String,
    },
    /// GeoJSON text that does not parse.
    #[error("invalid GeoJSON road map: {message}")]
    GeoJson {
        /// The parser's message.
        message: String,
    },
    /// GeoJSON without any LineString or MultiLineString geometry.
    #[error("invalid GeoJSON road map: no LineString or MultiLineString feature found")]
    NoLineFeatures,
    /// A GeoJSON position that is not a valid longitude/latitude pair.
    #[error(
        "invalid GeoJSON position in feature {feature}: {position:?} is not a finite (lon, lat) with |lon| <= 180 and |lat| <= 90"
    )]
    BadCoordinate {
        /// Index of the feature (0-based).
        feature: usize,
        /// The position's numbers, as given.
        position: Vec<f64>,
    },
    /// A projection reference point that is not usable.
    #[error(
        "invalid projection reference ({lon}, {lat}): lon must be finite in [-180, 180] and lat finite in (-90, 90)"
    )]
    BadReference {
        /// Reference longitude, degrees.
        lon: f64,
        /// Reference latitude, degrees.
        lat: f64,
    },
}

//! Every bad input of issue 3 is a clear, typed error that names the value and why.

use std::sync::Arc;

use glam::DVec2;
use standoff_targets::{
    ConstantVelocity, NcvParams, NearlyConstantVelocity, RoadEdge, RoadMotion, RoadNetwork,
    RoadWalker, SpeedWaypoints, TargetError, TimedWaypoints,
};

use crate::rng;

fn message_has(err: &TargetError, parts: &[&str]) {
    let msg = err.to_string();
    for p in parts {
        assert!(msg.contains(p), "message {msg:?} lacks {p:?}");
    }
}

#[test]
fn empty_or_single_point_waypoints() {
    for pts in [vec![], vec![DVec2::ZERO]] {
        let n = pts.len();
        let e = TimedWaypoints::new(pts.clone(), vec![0.0; n]).unwrap_err();
        assert_eq!(e, TargetError::TooFewWaypoints { count: n });
        message_has(&e, &["waypoints", &format!("{n} point"), "at least 2"]);
        let e = SpeedWaypoints::new(pts, vec![]).unwrap_err();
        assert_eq!(e, TargetError::TooFewWaypoints { count: n });
    }
}

#[test]
fn non_increasing_or_negative_times() {
    let pts = [DVec2::ZERO, DVec2::X, DVec2::Y];
    let e = TimedWaypoints::new(pts, [0.0, 5.0, 5.0]).unwrap_err();
    message_has(
        &e,
        &["times_s[2] = 5", "increase strictly", "times_s[1] = 5"],
    );
    let e = TimedWaypoints::new(pts, [0.0, 5.0, 4.0]).unwrap_err();
    assert!(matches!(
        e,
        TargetError::TimesNotIncreasing { index: 2, .. }
    ));
    let e = TimedWaypoints::new(pts, [-1.0, 5.0, 6.0]).unwrap_err();
    message_has(&e, &["times_s[0] = -1", ">= 0"]);
    let e = TimedWaypoints::new(pts, [0.0, f64::NAN, 6.0]).unwrap_err();
    message_has(&e, &["times_s[1] = NaN", "finite"]);
}

#[test]
fn negative_or_nan_speeds_and_deviations() {
    let e = ConstantVelocity::new(DVec2::ZERO, -2.0, 0.0).unwrap_err();
    message_has(&e, &["speed_m_s = -2", ">= 0"]);
    let e = ConstantVelocity::new(DVec2::ZERO, f64::NAN, 0.0).unwrap_err();
    message_has(&e, &["speed_m_s = NaN"]);

    let base = NcvParams::paper_figure_11();
    for (p, name) in [
        (
            NcvParams {
                speed_m_s: -1.0,
                ..base
            },
            "speed_m_s = -1",
        ),
        (
            NcvParams {
                speed_m_s: f64::NAN,
                ..base
            },
            "speed_m_s = NaN",
        ),
        (
            NcvParams {
                speed_max_m_s: f64::NAN,
                ..base
            },
            "speed_max_m_s = NaN",
        ),
        (
            NcvParams {
                speed_max_m_s: -3.0,
                ..base
            },
            "speed_max_m_s = -3",
        ),
        (
            NcvParams {
                accel_noise_m_s_per_sqrt_s: -0.1,
                ..base
            },
            "accel_noise_m_s_per_sqrt_s = -0.1",
        ),
        (
            NcvParams {
                accel_noise_m_s_per_sqrt_s: f64::NAN,
                ..base
            },
            "accel_noise_m_s_per_sqrt_s = NaN",
        ),
    ] {
        message_has(&NearlyConstantVelocity::new(p).unwrap_err(), &[name]);
    }
    let e = NearlyConstantVelocity::new(NcvParams {
        speed_m_s: 20.0,
        ..base
    })
    .unwrap_err();
    message_has(&e, &["speed_m_s = 20", "speed_max_m_s = 12"]);

    let pts = [DVec2::ZERO, DVec2::X, DVec2::Y];
    let e = SpeedWaypoints::new(pts, [3.0, -1.0]).unwrap_err();
    message_has(&e, &["speeds_m_s[1] = -1", "> 0"]);
    let e = SpeedWaypoints::new(pts, [f64::NAN, 1.0]).unwrap_err();
    message_has(&e, &["speeds_m_s[0] = NaN"]);
    // The paper's seven speeds for five segments are refused, not silently cut.
    let e = SpeedWaypoints::new(
        standoff_targets::paper::FIGURE_11_WAYPOINTS,
        [10.0, 8.0, 7.0, 2.0, 15.0, 12.0, 14.0],
    )
    .unwrap_err();
    message_has(&e, &["speeds_m_s", "7 value(s) given, 5 expected"]);

    let m = RoadMotion {
        speed_min_m_s: 1.0,
        speed_max_m_s: 5.0,
        speed_noise_std_m_s: 0.5,
        u_turn_probability: 0.1,
    };
    for (bad, name) in [
        (
            RoadMotion {
                speed_min_m_s: -1.0,
                ..m
            },
            "speed_min_m_s = -1",
        ),
        (
            RoadMotion {
                speed_max_m_s: f64::NAN,
                ..m
            },
            "speed_max_m_s = NaN",
        ),
        (
            RoadMotion {
                speed_noise_std_m_s: -0.5,
                ..m
            },
            "speed_noise_std_m_s = -0.5",
        ),
        (
            RoadMotion {
                speed_noise_std_m_s: f64::NAN,
                ..m
            },
            "speed_noise_std_m_s = NaN",
        ),
        (
            RoadMotion {
                u_turn_probability: -0.1,
                ..m
            },
            "u_turn_probability = -0.1",
        ),
    ] {
        message_has(&bad.validate().unwrap_err(), &[name]);
    }
}

#[test]
fn speed_min_above_speed_max() {
    let m = RoadMotion {
        speed_min_m_s: 9.0,
        speed_max_m_s: 5.0,
        speed_noise_std_m_s: 0.5,
        u_turn_probability: 0.1,
    };
    let e = m.validate().unwrap_err();
    assert_eq!(e, TargetError::SpeedRange { min: 9.0, max: 5.0 });
    message_has(&e, &["speed_min_m_s = 9", "exceeds", "speed_max_m_s = 5"]);
    let net = Arc::new(
        RoadNetwork::new(
            vec![DVec2::ZERO, DVec2::X],
            &[RoadEdge {
                from: 0,
                to: 1,
                oneway: false,
            }],
        )
        .unwrap(),
    );
    let e = RoadWalker::new(net, DVec2::ZERO, m, &mut rng(0)).unwrap_err();
    assert!(matches!(e, TargetError::SpeedRange { .. }));
}

const TWO_NODES: &str = r#"
[[nodes]]
id = "a"
x_m = 0.0
y_m = 0.0
[[nodes]]
id = "b"
x_m = 10.0
y_m = 0.0
"#;

#[test]
fn edges_naming_unknown_nodes() {
    let text = format!("{TWO_NODES}\n[[edges]]\nfrom = \"a\"\nto = \"zz\"\n");
    let e = RoadNetwork::from_toml_str(&text).unwrap_err();
    assert!(matches!(e, TargetError::UnknownNode { edge: 0, .. }));
    message_has(&e, &["edge 0", "\"zz\"", "does not exist"]);
    let text = format!("{TWO_NODES}\n[[edges]]\nfrom = 7\nto = \"a\"\n");
    message_has(
        &RoadNetwork::from_toml_str(&text).unwrap_err(),
        &["node 7 does not exist"],
    );
}

#[test]
fn zero_length_edges() {
    let text = format!("{TWO_NODES}\n[[edges]]\nfrom = \"a\"\nto = \"a\"\n");
    let e = RoadNetwork::from_toml_str(&text).unwrap_err();
    assert!(matches!(e, TargetError::ZeroLengthEdge { edge: 0, .. }));
    message_has(&e, &["edge 0", "length 0 m"]);
    // Two nodes at the same place.
    let text = "[[nodes]]\nid = 1\nx_m = 5.0\ny_m = 5.0\n[[nodes]]\nid = 2\nx_m = 5.0\ny_m = 5.0\n\
                [[edges]]\nfrom = 1\nto = 2\n";
    assert!(matches!(
        RoadNetwork::from_toml_str(text).unwrap_err(),
        TargetError::ZeroLengthEdge { .. }
    ));
    // A polyline with a repeated point: the error names the file's edge 1.
    let text = format!(
        "{TWO_NODES}\n[[edges]]\nfrom = \"a\"\nto = \"b\"\n\
         [[edges]]\nfrom = \"b\"\nto = \"a\"\npoints = [[5.0, 5.0], [5.0, 5.0]]\n"
    );
    let e = RoadNetwork::from_toml_str(&text).unwrap_err();
    assert!(
        matches!(e, TargetError::ZeroLengthEdge { edge: 1, .. }),
        "{e}"
    );
}

#[test]
fn road_networks_without_edges() {
    assert_eq!(
        RoadNetwork::from_toml_str("").unwrap_err(),
        TargetError::NoEdges
    );
    let e = RoadNetwork::from_toml_str(TWO_NODES).unwrap_err();
    assert_eq!(e, TargetError::NoEdges);
    message_has(&e, &["no edges"]);
    assert_eq!(
        RoadNetwork::new(vec![], &[]).unwrap_err(),
        TargetError::NoEdges
    );
}

#[test]
fn other_map_mistakes() {
    let dup = format!("{TWO_NODES}\n[[nodes]]\nid = \"a\"\nx_m = 1.0\ny_m = 1.0\n");
    message_has(
        &RoadNetwork::from_toml_str(&dup).unwrap_err(),
        &["\"a\"", "more than one"],
    );
    let twice = format!(
        "{TWO_NODES}\n[[edges]]\nfrom = \"a\"\nto = \"b\"\n[[edges]]\nfrom = \"b\"\nto = \"a\"\n"
    );
    let e = RoadNetwork::from_toml_str(&twice).unwrap_err();
    assert!(
        matches!(e, TargetError::DuplicateEdge { edge: 1, .. }),
        "{e}"
    );
    let unused = format!(
        "{TWO_NODES}\n[[nodes]]\nid = \"c\"\nx_m = 1.0\ny_m = 1.0\n[[edges]]\nfrom = \"a\"\nto = \"b\"\n"
    );
    message_has(
        &RoadNetwork::from_toml_str(&unused).unwrap_err(),
        &["node c", "no edge uses it"],
    );
    let nan = "[[nodes]]\nid = 1\nx_m = nan\ny_m = 0.0\n[[nodes]]\nid = 2\nx_m = 1.0\ny_m = 0.0\n\
               [[edges]]\nfrom = 1\nto = 2\n";
    message_has(
        &RoadNetwork::from_toml_str(nan).unwrap_err(),
        &["node 1", "not a finite point"],
    );
    let typo = format!("{TWO_NODES}\n[[edges]]\nfrom = \"a\"\nto = \"b\"\none_way = true\n");
    let e = RoadNetwork::from_toml_str(&typo).unwrap_err();
    assert!(matches!(e, TargetError::Toml { .. }));
    message_has(&e, &["one_way"]);
    let e = RoadNetwork::from_toml_str("[[nodes]\nid = ").unwrap_err();
    assert!(matches!(e, TargetError::Toml { .. }));
}

#[test]
fn malformed_geojson_or_no_line_features() {
    for text in [
        "",
        "{",
        "[1, 2]",
        r#"{"type": "Nonsense"}"#,
        r#"{"type": "LineString"}"#,
    ] {
        let e = RoadNetwork::from_geojson_str(text, None).unwrap_err();
        assert!(matches!(e, TargetError::GeoJson { .. }), "{text:?}: {e}");
        message_has(&e, &["invalid GeoJSON"]);
    }
    let polygon = r#"{"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
        "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]}}]}"#;
    let e = RoadNetwork::from_geojson_str(polygon, None).unwrap_err();
    assert_eq!(e, TargetError::NoLineFeatures);
    message_has(&e, &["no LineString or MultiLineString"]);
    let empty = r#"{"type": "FeatureCollection", "features": []}"#;
    assert_eq!(
        RoadNetwork::from_geojson_str(empty, None).unwrap_err(),
        TargetError::NoLineFeatures
    );
    let bad_lat = r#"{"type": "LineString", "coordinates": [[0, 0], [0, 91]]}"#;
    let e = RoadNetwork::from_geojson_str(bad_lat, None).unwrap_err();
    message_has(&e, &["feature 0", "[0.0, 91.0]"]);
}

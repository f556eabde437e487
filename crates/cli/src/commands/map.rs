//! `standoff map FILE`: load a road map (GeoJSON or TOML) as a scenario would and print its
//! local bounds in metres, its size and its connectivity.

use std::fmt::Write as _;
use std::path::Path;

use standoff_targets::RoadNetwork;

use crate::cli::MapArgs;
use crate::error::CliError;
use crate::output::print_stdout;

/// Loads the map and prints what it holds; any problem is bad input (exit 2).
pub fn map(args: &MapArgs) -> Result<(), CliError> {
    let path = &args.map;
    let bad = |m: String| CliError::BadInput(format!("{}: {m}", path.display()));
    let geojson = match extension(path).as_deref() {
        Some("toml") => false,
        Some("geojson" | "json") => true,
        _ => {
            return Err(bad(
                "unknown map format, expected a .toml or .geojson file".into()
            ));
        }
    };
    let text = super::read_text(path, standoff_sim::limits::MAX_MAP_BYTES)?;
    let network = if geojson {
        RoadNetwork::from_geojson_str(&text, None)
    } else {
        RoadNetwork::from_toml_str(&text)
    }
    .map_err(|e| bad(e.to_string()))?;
    print_stdout(&describe(path, geojson, &network))
}

/// The file's extension, lower case.
fn extension(path: &Path) -> Option<String> {
    path.extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
}

/// What `standoff map` prints for `network`, loaded from `path`.
fn describe(path: &Path, geojson: bool, network: &RoadNetwork) -> String {
    let mut s = String::new();
    let format = if geojson { "GeoJSON" } else { "TOML" };
    let _ = writeln!(s, "{}: {format} road map", path.display());
    if let Some((lon, lat)) = network.reference() {
        let _ = writeln!(
            s,
            "  local metres from lon {lon:.6} deg, lat {lat:.6} deg (east = x, north = y)"
        );
    }
    let (lo, hi) = network.nodes().iter().fold(
        (
            glam::DVec2::splat(f64::INFINITY),
            glam::DVec2::splat(f64::NEG_INFINITY),
        ),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let _ = writeln!(
        s,
        "  bounds      x_m [{:.1}, {:.1}], y_m [{:.1}, {:.1}] ({:.1} m x {:.1} m)",
        lo.x,
        hi.x,
        lo.y,
        hi.y,
        hi.x - lo.x,
        hi.y - lo.y
    );
    let _ = writeln!(
        s,
        "  nodes       {} ({} intersections, {} dead ends)",
        network.node_count(),
        network.intersection_count(),
        network.dead_end_count()
    );
    let _ = writeln!(
        s,
        "  edges       {} ({} one-way, {} lanes), {:.1} m of road",
        network.edge_count(),
        network.oneway_count(),
        network.lane_count(),
        network.total_length_m()
    );
    let _ = writeln!(s, "  components  {}", network.component_count());
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn describes_a_toml_map() {
        let net = RoadNetwork::from_toml_str(
            "[[nodes]]\nid = 1\nx_m = -10.0\ny_m = 0.0\n[[nodes]]\nid = 2\nx_m = 90.0\ny_m = 20.0\n\
             [[edges]]\nfrom = 1\nto = 2\noneway = true\n",
        )
        .unwrap();
        let s = describe(Path::new("m.toml"), false, &net);
        assert!(s.starts_with("m.toml: TOML road map\n"), "{s}");
        assert!(
            s.contains("x_m [-10.0, 90.0], y_m [0.0, 20.0] (100.0 m x 20.0 m)"),
            "{s}"
        );
        assert!(
            s.contains("nodes       2 (0 intersections, 2 dead ends)"),
            "{s}"
        );
        assert!(s.contains("edges       1 (1 one-way, 1 lanes)"), "{s}");
        assert!(s.contains("components  1"), "{s}");
        assert!(!s.contains("lon"), "{s}");
    }
}

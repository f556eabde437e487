//! One insta snapshot per scenario under scenarios/: the rounded summary and a downsampled
//! trajectory (about 20 samples), so a change in any scenario's behaviour shows in review.

use serde_json::{Value, json};

/// Rounds every number in `v` to `decimals` decimals (and -0 to 0).
pub fn round_json(v: &Value, decimals: i32) -> Value {
    match v {
        Value::Number(n) if n.is_f64() => {
            let f = n.as_f64().unwrap_or(0.0);
            json!(round(f, decimals))
        }
        Value::Array(a) => Value::Array(a.iter().map(|x| round_json(x, decimals)).collect()),
        Value::Object(m) => Value::Object(
            m.iter()
                .map(|(k, x)| (k.clone(), round_json(x, decimals)))
                .collect(),
        ),
        other => other.clone(),
    }
}

/// `x` rounded to `decimals` decimals, -0 as 0.
fn round(x: f64, decimals: i32) -> f64 {
    let s = 10f64.powi(decimals);
    let r = (x * s).round() / s;
    if r == 0.0 { 0.0 } else { r }
}

/// About `n` evenly spaced samples (always the first and the last), one line each:
/// `t_s | target x y | uav0 x y heading_deg | ...`, positions to 0.01 m, headings 0.1 deg.
fn downsample(trajectory: &standoff_sim::Trajectory, n: usize) -> Vec<String> {
    let len = trajectory.len();
    if len == 0 {
        return vec![];
    }
    let stride = len.div_ceil(n).max(1);
    let mut idx: Vec<usize> = (0..len).step_by(stride).collect();
    if idx.last() != Some(&(len - 1)) {
        idx.push(len - 1);
    }
    idx.into_iter()
        .map(|i| {
            let s = trajectory.get(i).expect("an index below the length");
            let mut row = format!(
                "t {:7.1} | target {:8.2} {:8.2}",
                round(s.t_s, 1),
                round(s.target_pos.x, 2),
                round(s.target_pos.y, 2)
            );
            for (k, u) in s.uavs.iter().enumerate() {
                row.push_str(&format!(
                    " | uav{k} {:8.2} {:8.2} {:6.1}",
                    round(u.pos.x, 2),
                    round(u.pos.y, 2),
                    round(u.heading_rad.to_degrees(), 1)
                ));
            }
            row
        })
        .collect()
}

#[test]
fn every_scenario_runs_and_matches_its_snapshot() {
    insta::glob!("../../../../scenarios", "*.toml", |path| {
        // The summary holds no path, so loading from the absolute path changes nothing.
        let scenario = standoff_sim::load_scenario(path)
            .unwrap_or_else(|e| panic!("{} does not load:\n{e}", path.display()));
        let result = standoff_sim::run(&scenario);
        let summary: Value = serde_json::from_str(&standoff_sim::summary_json(&result)).unwrap();
        let snap = json!({
            "summary": round_json(&summary, 3),
            "trajectory": downsample(&result.trajectory, 20),
        });
        insta::assert_json_snapshot!(snap);
    });
}

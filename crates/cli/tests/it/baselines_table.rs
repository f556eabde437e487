//! Issue 18's table of docs/results.md: every law (the paper's, tlvfg-plus and the
//! baselines `npfg` and `l1`) in six scenarios under six conditions, `standoff_rms_m` and
//! `fov_fraction_after_orbit` of each run (mean and worst over 20 seeds where the condition
//! is random), made from `baselines.csv` of `standoff figures` (the heat map's data).
//! Regenerate with
//! `STANDOFF_UPDATE_RESULTS=1 cargo test -p standoff-cli --test it baselines_table`.

use std::fs;
use std::path::Path;

use crate::helpers::{all_figures, code, repo, stderr};
use crate::results::check_block;

/// One row of baselines.csv.
struct Row {
    scenario: String,
    law: String,
    condition: String,
    random: bool,
    /// Mean rms, worst rms, mean fov, worst fov (NaN where empty).
    values: [f64; 4],
}

/// The rows of `baselines.csv` in the figure's order (scenario, law, condition).
fn rows(dir: &Path) -> Vec<Row> {
    let text = fs::read_to_string(dir.join("baselines.csv")).expect("baselines.csv");
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("scenario,law,condition,runs,rms_mean_m,rms_worst_m,fov_mean,fov_worst")
    );
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let num = |s: &str| s.parse().unwrap_or(f64::NAN);
            Row {
                scenario: f[0].into(),
                law: f[1].into(),
                condition: f[2].into(),
                random: num(f[3]) > 1.0,
                values: [num(f[4]), num(f[5]), num(f[6]), num(f[7])],
            }
        })
        .collect()
}

/// `a / b` with 2 decimals; 1.00 when both are 0 (to the printed precision).
fn ratio(a: f64, b: f64) -> String {
    if a < 0.005 && b < 0.005 {
        "1.00".into()
    } else if b < 0.005 {
        "inf".into()
    } else {
        format!("{:.2}", a / b)
    }
}

fn show(c: &[f64; 4], random: bool) -> String {
    let f = |x: f64, d: usize| {
        if x.is_finite() {
            format!("{x:.d$}")
        } else {
            "n/a".into()
        }
    };
    if random {
        format!(
            "{} ({}) / {} ({})",
            f(c[0], 2),
            f(c[1], 2),
            f(c[2], 3),
            f(c[3], 3)
        )
    } else {
        format!("{} / {}", f(c[0], 2), f(c[2], 3))
    }
}

/// Names in first-seen order.
fn names(rows: &[Row], key: impl Fn(&Row) -> &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for r in rows {
        if !out.iter().any(|n| n == key(r)) {
            out.push(key(r).to_owned());
        }
    }
    out
}

/// The two blocks: the full table and, per scenario and condition, the best law and
/// where tlvfg-plus stands.
fn tables(rows: &[Row]) -> (String, String) {
    let scenarios = names(rows, |r| &r.scenario);
    let laws = names(rows, |r| &r.law);
    let conditions = names(rows, |r| &r.condition);
    let (nl, nc) = (laws.len(), conditions.len());
    assert_eq!(rows.len(), scenarios.len() * nl * nc);
    let at = |s: usize, l: usize, c: usize| &rows[(s * nl + l) * nc + c];
    let mut full = String::from("| scenario | law |");
    for c in &conditions {
        full.push_str(&format!(" {c} |"));
    }
    full.push_str(&format!("\n| --- | --- |{}\n", " --- |".repeat(nc)));
    for (s, name) in scenarios.iter().enumerate() {
        for (l, law) in laws.iter().enumerate() {
            full.push_str(&format!("| {name} | {law} |"));
            for (c, cond) in conditions.iter().enumerate() {
                let r = at(s, l, c);
                assert_eq!((&r.scenario, &r.law, &r.condition), (name, law, cond));
                full.push_str(&format!(" {} |", show(&r.values, r.random)));
            }
            full.push('\n');
        }
    }
    let mut best = String::from(
        "| scenario | condition | best law (mean rms) | tlvfg-plus rms / best | tlvfg-plus fov - best fov | tlvfg-plus rms / tlvfg rms |\n| --- | --- | --- | ---: | ---: | ---: |\n",
    );
    let plus = laws.iter().position(|l| l == "tlvfg-plus").unwrap();
    let paper = laws.iter().position(|l| l == "tlvfg").unwrap();
    for (s, name) in scenarios.iter().enumerate() {
        for (c, cond) in conditions.iter().enumerate() {
            let (bi, b) = (0..nl)
                .map(|l| (l, at(s, l, c).values[0]))
                .filter(|(_, x)| x.is_finite())
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap_or((plus, f64::NAN));
            let best_fov = (0..nl)
                .map(|l| at(s, l, c).values[2])
                .filter(|x| x.is_finite())
                .fold(f64::NEG_INFINITY, f64::max);
            let p = at(s, plus, c).values;
            let fov = p[2] - best_fov;
            best.push_str(&format!(
                "| {name} | {cond} | {} ({b:.2}) | {} | {} | {} |\n",
                laws[bi],
                ratio(p[0], b),
                if fov.is_finite() {
                    format!("{fov:+.3}")
                } else {
                    "n/a".into()
                },
                ratio(p[0], at(s, paper, c).values[0]),
            ));
        }
    }
    (full, best)
}

#[test]
fn baselines_table_in_results_md_is_the_measured_one() {
    let (dir, out) = all_figures();
    assert_eq!(code(out), Some(0), "{}", stderr(out));
    let path = repo().join("docs/results.md");
    let mut doc = fs::read_to_string(&path).unwrap();
    let (full, best) = tables(&rows(dir));
    let errors: Vec<String> = [
        check_block(&mut doc, "baselines", &full),
        check_block(&mut doc, "baselines-best", &best),
    ]
    .into_iter()
    .filter_map(Result::err)
    .collect();
    if std::env::var_os("STANDOFF_UPDATE_RESULTS").is_some() {
        fs::write(&path, &doc).unwrap();
    }
    assert!(errors.is_empty(), "{}", errors.join("\n\n"));
}

/// docs/results.md shows the template the table flies (`baselines-cell.toml` of the
/// figure), and a cell flown from it in-process is the figure's cell.
#[test]
fn the_documented_cell_scenario_is_the_flown_one() {
    let (dir, out) = all_figures();
    assert_eq!(code(out), Some(0), "{}", stderr(out));
    let template = fs::read_to_string(dir.join("baselines-cell.toml")).unwrap();
    let doc = fs::read_to_string(repo().join("docs/results.md")).unwrap();
    assert!(
        doc.contains(&template),
        "docs/results.md must show:\n{template}"
    );
    // The cell tlvfg-plus, target at 5 m/s, ideal at dt 1 s, from the template.
    let text = template
        .replace("LAW", "tlvfg-plus")
        .replace(
            "WORLD\n",
            "[target]\nmodel = \"constant-velocity\"\nposition_m = [0.0, 0.0]\nspeed_m_s = 5.0\nheading_deg = 18.0\n",
        )
        .replace("CONDITIONS\n", "");
    let s = standoff_sim::parse_scenario(&text, Path::new("cell.toml")).unwrap();
    let m = standoff_sim::run(&s).summary.metrics.unwrap();
    let row = rows(dir)
        .into_iter()
        .find(|r| {
            r.scenario == "target 5 / calm"
                && r.law == "tlvfg-plus"
                && r.condition == "ideal / dt 1 s"
        })
        .expect("the cell");
    assert_eq!(m.standoff_rms_m.unwrap(), row.values[0]);
    assert_eq!(m.fov_fraction_after_orbit.unwrap(), row.values[2]);
}

//! The documents stay true to the code: every function, type, module and test that
//! `docs/equations.md` names exists, and no file of the repository points to a file outside
//! it (the repository stands alone).

use std::fs;
use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

/// Every file under `dir` (recursively) whose name ends with one of `exts`, skipping build
/// output and version control.
fn files(dir: &Path, exts: &[&str], out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if p.is_dir() {
            if !matches!(name, "target" | ".git" | "corpus" | "artifacts") {
                files(&p, exts, out);
            }
        } else if exts.iter().any(|e| name.ends_with(e)) {
            out.push(p);
        }
    }
}

/// The backticked spans of `line`.
fn code_spans(line: &str) -> Vec<&str> {
    line.split('`').skip(1).step_by(2).collect()
}

/// The source folder of a crate named in a Rust path (`standoff_guidance` ->
/// `crates/guidance/src`), `None` for a name that is not one of ours.
fn crate_src(name: &str) -> Option<PathBuf> {
    let root = repo();
    if name == "standoff" {
        return Some(root.join("src"));
    }
    let dir = root
        .join("crates")
        .join(name.strip_prefix("standoff_")?)
        .join("src");
    dir.is_dir().then_some(dir)
}

/// Whether `ident` is defined in `source`: an item (`fn`, `struct`, `enum`, `trait`,
/// `type`, `const`, `static`, `mod`) or an enum variant or field at the start of a line.
fn defines(source: &str, ident: &str) -> bool {
    let is_ident_end = |c: Option<char>| !c.is_some_and(|c| c.is_alphanumeric() || c == '_');
    for kw in [
        "fn ", "struct ", "enum ", "trait ", "type ", "const ", "static ", "mod ",
    ] {
        let pat = format!("{kw}{ident}");
        let mut from = 0;
        while let Some(i) = source[from..].find(&pat) {
            let at = from + i;
            let before_ok =
                at == 0 || !source[..at].ends_with(|c: char| c.is_alphanumeric() || c == '_');
            if before_ok && is_ident_end(source[at + pat.len()..].chars().next()) {
                return true;
            }
            from = at + pat.len();
        }
    }
    source.lines().any(|l| {
        let t = l
            .trim_start()
            .trim_start_matches("pub ")
            .trim_start_matches("pub(crate) ");
        t.strip_prefix(ident)
            .is_some_and(|rest| rest.starts_with([',', '(', '{', ' ', ':']))
    })
}

#[test]
fn every_reference_of_equations_md_exists() {
    let root = repo();
    let doc = fs::read_to_string(root.join("docs/equations.md")).unwrap();
    let mut sources: std::collections::BTreeMap<PathBuf, String> = Default::default();
    let mut crate_text = |dir: &Path| -> String {
        sources
            .entry(dir.to_path_buf())
            .or_insert_with(|| {
                let mut fs_list = Vec::new();
                files(dir, &[".rs"], &mut fs_list);
                fs_list
                    .iter()
                    .map(|f| fs::read_to_string(f).unwrap())
                    .collect::<Vec<_>>()
                    .join("\n")
            })
            .clone()
    };
    let (mut items, mut tests, mut missing) = (0, 0, Vec::new());
    for (n, line) in doc.lines().enumerate() {
        let mut last_file: Option<PathBuf> = None;
        for span in code_spans(line) {
            // A test: `crates/x/tests/it/file.rs::name`, or `::name` in the file named before.
            let (file, name) = match span.split_once(".rs::") {
                Some((file, name)) if file.starts_with("crates/") || file.starts_with("src/") => {
                    (Some(root.join(format!("{file}.rs"))), Some(name))
                }
                _ => match span.strip_prefix("::") {
                    Some(name) if last_file.is_some() => (last_file.clone(), Some(name)),
                    _ => (None, None),
                },
            };
            if let (Some(file), Some(name)) = (file, name) {
                tests += 1;
                let ok = name.chars().all(|c| c.is_alphanumeric() || c == '_')
                    && fs::read_to_string(&file).is_ok_and(|s| defines(&s, name));
                if !ok {
                    missing.push(format!("line {}: test {}::{name}", n + 1, file.display()));
                }
                last_file = Some(file);
                continue;
            }
            if span.ends_with(".rs") && (span.starts_with("crates/") || span.starts_with("src/")) {
                last_file = Some(root.join(span));
                if !root.join(span).is_file() {
                    missing.push(format!("line {}: file {span}", n + 1));
                }
                continue;
            }
            // An item path: `standoff_guidance::UavLimits::clamp_speed`.
            let segments: Vec<&str> = span.split("::").collect();
            let plain = segments.len() >= 2
                && segments
                    .iter()
                    .all(|s| !s.is_empty() && s.chars().all(|c| c.is_alphanumeric() || c == '_'));
            let Some(dir) = plain.then(|| crate_src(segments[0])).flatten() else {
                continue;
            };
            items += 1;
            let text = crate_text(&dir);
            for seg in &segments[1..] {
                if !defines(&text, seg) {
                    missing.push(format!("line {}: {span} ({seg} not found)", n + 1));
                    break;
                }
            }
        }
    }
    assert!(
        missing.is_empty(),
        "docs/equations.md names what does not exist:\n{}",
        missing.join("\n")
    );
    // The document is the map of the paper to the code: it names a great many of both.
    assert!(
        items > 100 && tests > 100,
        "{items} item paths, {tests} tests"
    );
}

#[test]
fn no_file_points_outside_the_repository() {
    let root = repo();
    let mut list = Vec::new();
    for dir in ["crates", "src", "docs", "scenarios", "fuzz", "tests", ".ci"] {
        files(
            &root.join(dir),
            &[".rs", ".md", ".toml", ".sh", ".py", ".txt", ""],
            &mut list,
        );
    }
    for f in ["README.md", "Cargo.toml", "justfile"] {
        list.push(root.join(f));
    }
    // Spelled in pieces so that this file does not match itself.
    let outside = [
        ["DESIGN", ".md"].concat(),
        ["shared", "/paper"].concat(),
        ["..", "/shared"].concat(),
    ];
    let mut hits = Vec::new();
    for f in &list {
        let Ok(text) = fs::read_to_string(f) else {
            continue; // binary or unreadable: not a document
        };
        for (n, line) in text.lines().enumerate() {
            if outside.iter().any(|o| line.contains(o.as_str())) {
                hits.push(format!(
                    "{}:{}: {line}",
                    f.strip_prefix(&root).unwrap().display(),
                    n + 1
                ));
            }
        }
    }
    assert!(
        hits.is_empty(),
        "files point outside the repository:\n{}",
        hits.join("\n")
    );
    assert!(list.len() > 100, "scanned only {} files", list.len());
}

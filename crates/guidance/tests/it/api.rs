//! The public API is what the crate doc lists: the names in its "Public API" table are
//! exactly the crate's root exports, their count is the one the doc states, and no module
//! is public.

use std::collections::BTreeSet;

/// The crate root's source.
const LIB: &str = include_str!("../../src/lib.rs");

/// The names `pub use` exports at the root (`pub use a::b::{C, d};` gives `C`, `d`).
fn exported() -> BTreeSet<String> {
    let mut names = BTreeSet::new();
    let mut rest = LIB;
    while let Some(at) = rest.find("\npub use ") {
        let stmt = &rest[at + 9..];
        let end = stmt.find(';').expect("a `pub use` ends with `;`");
        let path = &stmt[..end];
        let list = match path.find('{') {
            Some(open) => &path[open + 1..path.rfind('}').expect("braces close")],
            None => path.rsplit("::").next().unwrap_or(path),
        };
        names.extend(
            list.split(',')
                .map(|n| n.trim().rsplit(" as ").next().unwrap_or("").to_owned())
                .filter(|n| !n.is_empty()),
        );
        rest = &stmt[end..];
    }
    names
}

/// The names in the crate doc's "Public API" table and the count its text states.
fn documented() -> (BTreeSet<String>, usize) {
    let doc: Vec<&str> = LIB
        .lines()
        .take_while(|l| l.starts_with("//!"))
        .map(|l| l.trim_start_matches("//!").trim())
        .collect();
    let start = doc
        .iter()
        .position(|l| *l == "# Public API")
        .expect("a Public API section");
    let count = doc[start + 1]
        .split_whitespace()
        .next()
        .and_then(|n| n.parse().ok())
        .expect("the section opens with the item count");
    let mut names = BTreeSet::new();
    for row in doc[start..]
        .iter()
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .skip(2)
    {
        let items = row.split('|').nth(2).expect("a row has an items cell");
        names.extend(items.split(',').map(|n| {
            n.trim()
                .trim_start_matches("[`")
                .trim_end_matches("`]")
                .to_owned()
        }));
    }
    (names, count)
}

#[test]
fn the_crate_doc_lists_the_public_api() {
    let exported = exported();
    let (listed, count) = documented();
    assert_eq!(listed, exported, "crate doc table against `pub use`");
    assert_eq!(count, exported.len(), "the count the crate doc states");
    assert!(count <= 30, "{count} items: the API is meant to stay small");
    assert!(
        !LIB.lines().any(|l| l.starts_with("pub mod")
            || l.starts_with("pub fn")
            || l.starts_with("pub struct")
            || l.starts_with("pub enum")),
        "every public item is a re-export listed in the table"
    );
}

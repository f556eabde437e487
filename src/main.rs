//! The `standoff` command-line tool.
fn main() {}

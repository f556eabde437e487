//! Integration tests of standoff-obstacles: one binary, modules per concern.

mod closed_loop;
mod common;
mod properties;
mod scenarios;

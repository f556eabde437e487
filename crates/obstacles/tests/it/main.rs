//! Integration tests of standoff-obstacles: one binary, modules per concern.

mod closed_loop;
mod common;
mod no_nan;
mod properties;
mod scenarios;

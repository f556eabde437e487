//! Integration tests of standoff-predict (one binary): Prop. 4 against Monte Carlo, the
//! coverage index against brute force, and the particle predictor's behaviour.

mod common;
mod coverage_index;
mod grid;
mod predictor;
mod prop4;

//! Integration tests of standoff-predict (one binary): Prop. 4 against Monte Carlo, the
//! coverage index against brute force, the particle predictor's behaviour and the horizon
//! search's joint plans.

mod common;
mod coverage_index;
mod grid;
mod predictor;
mod prop4;
mod search;

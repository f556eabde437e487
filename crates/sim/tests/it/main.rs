//! Integration tests of standoff-sim: validation messages, the loop against Prop. 3,
//! determinism, and the shipped scenarios.

mod common;
mod conditions;
mod determinism;
mod obstacle_safety;
mod predictor;
mod prop3;
mod random_scenarios;
mod record;
mod road_search;
mod scenarios;
mod sweep;
mod team;
mod validation;

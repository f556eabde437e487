//! Integration tests of standoff-guidance: the discrete loop against Prop. 3, wind and
//! target motion, infeasible orbits, and property tests of the fields and commands.

mod api;
mod baselines;
mod efficiency;
mod flight;
mod grid;
mod infeasible;
mod moving;
mod never_worse;
mod plus;
mod props;
mod seeded;
mod stack;

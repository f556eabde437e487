//! Placeholder for standoff-sim.

//! Placeholder for standoff-targets.

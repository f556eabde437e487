//! Placeholder for standoff-obstacles.

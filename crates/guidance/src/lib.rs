//! Placeholder for standoff-guidance.

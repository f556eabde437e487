//! Placeholder for standoff-geometry.

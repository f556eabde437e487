//! Placeholder for standoff-predict.

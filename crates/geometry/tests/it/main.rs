//! Property tests of standoff-geometry's invariants (one integration binary, one module per
//! concern).

mod arc;
mod bitangent;
mod intersect;
mod lens;
mod no_nan;
mod strategies;
mod tangent;

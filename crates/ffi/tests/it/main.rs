//! Integration tests of the C ABI: the committed header is what cbindgen generates
//! (`header.rs`), and the C program `tests/c/fly.c`, compiled by the system C compiler
//! against the header and the static library, flies the same trajectories as the Rust
//! loop and gets error codes for bad input (`c_flight.rs`).

mod c_flight;
mod header;

//! Integration tests of the `standoff` facade and of the repository's documents: the
//! references of `docs/equations.md` resolve, and no file points outside the repository.

mod docs;
mod msrv;

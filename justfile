# One-line recipes for standoff. `just --list` shows them.

# Run the whole test suite (the README's test command).
test:
    cargo test --workspace

# Formatting and lints, as CI runs them.
lint:
    cargo fmt --all --check && cargo clippy --workspace --all-targets -- -D warnings

# API docs, warnings as errors.
doc:
    RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps

# Everything CI runs.
ci:
    .ci/run

# Regenerate every figure of the paper into docs/figures/.
figures:
    cargo run --release -- figures

# Regenerate one figure, e.g. `just figure fig07`.
figure id:
    cargo run --release -- figures --only {{id}}

# Criterion benchmarks.
bench:
    cargo bench --workspace

# Review pending insta snapshots.
snapshots:
    cargo insta review

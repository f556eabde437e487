#!/usr/bin/env bash
# The numpy/filterpy planning cycle against standoff's, side by side on one core.
# Makes a virtual environment in target/numpy-venv (numpy and filterpy from PyPI, pinned in
# requirements.txt), builds the cycle_timing example (release) and runs both interleaved,
# pinned to core 1 (CORE=n to change). Extra arguments go to run.py (--rounds, --repeats).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
venv="$root/target/numpy-venv"
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet -r "$here/requirements.txt"
fi
(cd "$root" && cargo build --release --quiet -p standoff-predict --example cycle_timing)
cd "$here"
exec taskset -c "${CORE:-1}" "$venv/bin/python" run.py \
    --standoff "$root/target/release/examples/cycle_timing" "$@"

#!/usr/bin/env bash
# README command 1: build gearpair.fmu and simulate its default experiment in
# fmpy, writing out/baseline.csv, out/baseline.png and out/baseline.json.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup-venv.sh
cargo run --release -p packaging
.venv/bin/python examples/simulate_baseline.py "$@"

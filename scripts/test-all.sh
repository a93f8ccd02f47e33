#!/usr/bin/env bash
# README command 2: run every test of gearpair.
#   1. the Python venv (.venv, pinned versions; created on first use)
#   2. cargo test --release -p gearpair (unit, integration, dlopen host,
#      random call sequences, model description, C harness compiled
#      against fmpy's official FMI headers), then -p packaging. Per package,
#      not --workspace: the library is then built with the same dependency
#      features as the gearpair.so that packaging ships (`cargo build -p
#      gearpair`); --workspace unifies features with packaging's zip tree.
#   3. the FMU (cargo run --release -p packaging) and `fmpy validate`
#   4. the C harness again, verbose
#   5. pytest tests/python (fmpy and libcosimpy hosts)
#   6. the soak tests (10^6 doSteps, 1000 instantiate/free cycles, RSS printed)
# Every stage runs even if an earlier one failed; a summary follows and the
# exit status is non-zero if any stage failed.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
export GEARPAIR_REQUIRE_FMI_HEADERS=1
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
# Where packaging writes the FMU (it follows CARGO_TARGET_DIR); pytest reads GEARPAIR_FMU.
export GEARPAIR_FMU="${CARGO_TARGET_DIR:-$root/target}/fmu/gearpair.fmu"

names=()
results=()
times=()
failed=0

stage() {
  local name="$1"
  shift
  echo
  echo "=== test-all: $name: $*"
  local t0=$SECONDS
  "$@"
  local rc=$?
  names+=("$name")
  times+=($((SECONDS - t0)))
  if [[ $rc -eq 0 ]]; then
    results+=("ok")
  else
    results+=("FAILED (exit $rc)")
    failed=$((failed + 1))
  fi
  return 0
}

run_pytest() {
  .venv/bin/python -m pytest -ra tests/python
  local rc=$?
  if [[ $rc -eq 5 ]]; then
    # pytest exit 5 = no test collected: the suite exists, so this is a
    # broken setup, not a pass.
    echo "test-all: pytest collected no tests in tests/python" >&2
  fi
  return $rc
}

stage "python venv" bash scripts/setup-venv.sh
stage "cargo test" cargo test --release -p gearpair --no-fail-fast
stage "cargo test packaging" cargo test --release -p packaging --no-fail-fast
stage "gearpair.fmu" cargo run --release -p packaging
stage "fmpy validate" .venv/bin/fmpy validate "$GEARPAIR_FMU"
stage "C harness" cargo test --release --test fmi_c_harness -- --nocapture
stage "pytest" run_pytest
stage "soak" cargo test --release --test fmi_soak -- --ignored --nocapture

echo
echo "=== test-all summary"
for i in "${!names[@]}"; do
  printf '  %-20s %-18s %5ss\n' "${names[$i]}" "${results[$i]}" "${times[$i]}"
done
echo "  total ${SECONDS}s"
echo "test-all: $(( ${#names[@]} - failed )) passed, $failed failed"
[[ $failed -eq 0 ]]

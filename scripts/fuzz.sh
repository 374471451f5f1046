#!/usr/bin/env bash
#! Runs the coverage-guided fuzz targets (cargo-fuzz, libFuzzer) over the readers of rccs.
# Usage: bash scripts/fuzz.sh [RUNS] [TARGET ...]   (defaults: 1000000 runs each; every target)
# Targets: scenario (reader + validator), mps (free-MPS reader + writer round trip), plan (plan JSON
# reader + verifier), experiment (rccs-bench experiment reader + validation). Corpora are seeded from
# the repository's files (scenarios/, scenarios/invalid/, the MIPLIB fixtures, plan fixtures,
# benches/experiments/) into fuzz/corpus/ (not committed). A failing input stops the run and lands
# in fuzz/artifacts/TARGET/; keep it as a regression test in the normal suite (tests/data/fuzz/).
# Needs the nightly toolchain (for the sanitizer flags) and cargo-fuzz, installed if missing.
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-1000000}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario mps plan experiment)
if ! cargo +nightly --version >/dev/null 2>&1; then
  echo "fuzz: the nightly toolchain is needed (rustup toolchain install nightly)" >&2
  exit 1
fi
command -v cargo-fuzz >/dev/null 2>&1 || cargo +nightly install cargo-fuzz
seed() {
  local target=$1; shift
  mkdir -p "fuzz/corpus/$target"
  for f in "$@"; do
    if [ -f "$f" ]; then cp "$f" "fuzz/corpus/$target/seed-$(basename "$f")"; fi
  done
}
seed scenario scenarios/*.toml scenarios/invalid/*.toml tests/data/fuzz/scenario/*
seed mps tests/data/miplib/*.mps crates/rccs-backends/tests/data/*.mps tests/data/fuzz/mps/*
seed plan tests/data/plans/*.json docs/paper-4x3/plan.json tests/data/fuzz/plan/*
seed experiment benches/experiments/*.toml tests/data/fuzz/experiment/*
cd fuzz
for t in "${targets[@]}"; do
  echo "== fuzz $t: $runs runs"
  # -timeout: an input that takes over 1 s is a hang; -rss_limit_mb: over 2 GiB is out of memory.
  cargo +nightly fuzz run "$t" -O -- -runs="$runs" -timeout=1 -rss_limit_mb=2048 \
    -max_len=262144 -print_final_stats=1 2>&1 | tee "/tmp/rccs-fuzz-$t.log" | grep -E "^(#[0-9]+ +DONE|Done|==[0-9]+==|SUMMARY|stat::number_of_executed_units)" || true
  if grep -qE "ERROR: libFuzzer|SUMMARY: |deadly signal|Test unit written" "/tmp/rccs-fuzz-$t.log"; then
    echo "fuzz $t: FAILED, see /tmp/rccs-fuzz-$t.log and fuzz/artifacts/$t/" >&2
    exit 1
  fi
done

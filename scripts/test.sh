#!/usr/bin/env bash
#! Runs the whole rccs test suite: every backend feature on its own, then all features together.
# Installs the system packages first (scripts/setup.sh, idempotent). Usage: bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/build-env.sh
# The backend features, from the backend registry (crates/rccs-backends/src/registry.rs).
features=$(cargo run -q -p rccs-backends --example backend-features)
[ -n "$features" ] || { echo "error: the backend registry lists no feature" >&2; exit 1; }
echo "== backend features: $(echo $features)"
# Each backend alone (the feature gates and the compile_error! for an empty set are part of the API).
for feature in $features; do
  echo "== cargo test -p rccs-backends --no-default-features --features $feature"
  cargo test -p rccs-backends --no-default-features --features "$feature"
done
# The facade and the CLI with each backend alone (that backend is then the default one); the
# HiGHS-paced e2e and CLI tests are compiled out without HiGHS (see tests/e2e.rs). `bnb` alone is the pure-Rust
# build: no C toolchain for the solver.
# Not repeated here what the all-features run below does anyway: the first feature's backend is the
# default there too (`BackendKind::default` is the registry's first compiled-in backend), so its tests
# are a subset of that run's and are only compiled (the feature gates); and the e2e test that loops
# over every compiled-in backend's skipped pairs (up to 60 s per pair on microlp) runs there for
# every backend at once.
first=$(echo $features | cut -d' ' -f1)
for feature in $features; do
  if [ "$feature" = "$first" ]; then
    echo "== cargo test -p rccs -p rccs-cli --no-default-features --features $feature --no-run"
    cargo test -p rccs -p rccs-cli --no-default-features --features "$feature" --no-run
  else
    echo "== cargo test -p rccs -p rccs-cli --no-default-features --features $feature -- --skip skipped_pairs_plan_the_optimum_through_the_pipeline"
    cargo test -p rccs -p rccs-cli --no-default-features --features "$feature" \
      -- --skip skipped_pairs_plan_the_optimum_through_the_pipeline
  fi
done
# The experiment checks that need a backend the build lacks (ignored when every backend is in).
echo "== cargo test -p rccs-bench --no-default-features --features bnb --test experiment_errors"
cargo test -p rccs-bench --no-default-features --features bnb --test experiment_errors
# Then everything together. The backend test suites ran above, one feature at a time (with their
# unit and doc tests); with every feature the backends crate adds the bnb-vs-HiGHS proptest.
echo "== cargo test --workspace --all-features --exclude rccs-backends"
cargo test --workspace --all-features --exclude rccs-backends
echo "== cargo test -p rccs-backends --all-features --test bnb against_highs"
cargo test -p rccs-backends --all-features --test bnb against_highs

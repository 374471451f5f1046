#!/usr/bin/env bash
#! Runs the whole rccs test suite: every backend feature on its own, then all features together.
# Installs the system packages first (scripts/setup.sh, idempotent). Usage: bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/build-env.sh
# Each backend alone (the feature gates and the compile_error! for an empty set are part of the API).
for feature in highs cbc good_lp bnb; do
  echo "== cargo test -p rccs-backends --no-default-features --features $feature"
  cargo test -p rccs-backends --no-default-features --features "$feature"
done
# Then everything together. The backend test suites ran above, one feature at a time; here the
# backends crate runs its unit and doc tests with every feature (e.g. the list of compiled-in backends)
echo "== cargo test --workspace --all-features --exclude rccs-backends"
cargo test --workspace --all-features --exclude rccs-backends
# ... and the tests that need two backends at once (bnb cross-checked against HiGHS).
echo "== cargo test -p rccs-backends --all-features (unit, doc, cross-backend tests)"
cargo test -p rccs-backends --all-features --lib
cargo test -p rccs-backends --all-features --doc
cargo test -p rccs-backends --all-features --test bnb against_highs

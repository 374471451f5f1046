#!/usr/bin/env bash
#! The main job: plans the paper's 4 m x 3 m mission, writes the plan and its figures, prints the report.
# Installs the system packages first (scripts/setup.sh, idempotent). Extra arguments go to `rccs plan`.
# The tight encodings (flow headings, hull dynamics) with the default strategy's horizon
# decomposition prove the mission's optimum within the budget on 2 cores (docs/formulations.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/build-env.sh
cargo run --release --quiet -p rccs-cli -- plan scenarios/paper_4x3.toml --time-limit 170 --heading flow --dynamics hull --out out/paper-4x3 "$@"

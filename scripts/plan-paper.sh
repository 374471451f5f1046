#!/usr/bin/env bash
#! The main job: plans the paper's 4 m x 3 m mission, writes the plan and its figures, prints the report.
# Installs the system packages first (scripts/setup.sh, idempotent). Extra arguments go to `rccs plan`.
# The default command: the first-plan race gives a verified plan in about 2 s, and the horizon
# decomposition (tight encodings, visit schedules on every core) proves the mission's optimum
# within the budget on 2 cores (docs/formulations.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/build-env.sh
cargo run --release --quiet -p rccs-cli -- plan scenarios/paper_4x3.toml --time-limit 170 --out out/paper-4x3 "$@"

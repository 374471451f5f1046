#!/usr/bin/env bash
#! Runs HiGHS and the in-house branch-and-bound side by side on MIPLIB-class instances and prints time ratios.
# Usage: bash scripts/bnb-vs-highs.sh [-t LIMIT_S] [-r REPEATS] [-b BACKEND[@THREADS]]... [DIR_OR_FILE...]
#   defaults: -t 60 -r 1 -b highs -b bnb, tests/data/miplib and benches/data/miplib.
#   BACKEND@N runs that backend with N threads (default 1): `-b bnb -b bnb@2` compares bnb's
#   parallel tree with one worker.
# Builds the release CLI (features highs, bnb), then for every instance and repetition runs each
# backend in turn (one thread, `rccs solve-mps --json`), so the backends share the same machine state;
# prints the machine, the commit, a table of status / time / nodes per backend, the median time
# ratios to the first backend, and whether each objective matches the folder's README table.
set -euo pipefail
cd "$(dirname "$0")/.."
limit=60
repeats=1
backends=()
while getopts "t:r:b:" opt; do
  case "$opt" in
    t) limit="$OPTARG" ;;
    r) repeats="$OPTARG" ;;
    b) backends+=("$OPTARG") ;;
    *) echo "usage: $0 [-t LIMIT_S] [-r REPEATS] [-b BACKEND]... [DIR_OR_FILE...]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ ${#backends[@]} -eq 0 ] && backends=(highs bnb)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(tests/data/miplib benches/data/miplib)
files=()
for t in "${targets[@]}"; do
  if [ -d "$t" ]; then
    for f in "$t"/*.mps; do files+=("$f"); done
  else
    files+=("$t")
  fi
done
source scripts/build-env.sh
# HiGHS (the default backend) is always built in, so that the shared `target/release/rccs` keeps
# working with its default backend after a comparison of other backends.
features=$(printf '%s\n' highs "${backends[@]}" | sed 's/@.*$//; s/^microlp$/good_lp/' | sort -u | paste -sd, -)
cargo build --release --quiet -p rccs-cli --no-default-features --features "$features"
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "commit: $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- crates || echo ' (with uncommitted changes)'); $(date -u +%Y-%m-%dT%H:%MZ)"
echo "time limit ${limit} s, 1 thread unless BACKEND@N, relative gap 1e-6, ${repeats} repetition(s), backends ${backends[*]}"
echo
results=$(mktemp)
trap 'rm -f "$results"' EXIT
for f in "${files[@]}"; do
  for rep in $(seq "$repeats"); do
    for b in "${backends[@]}"; do
      threads=1
      [[ "$b" == *@* ]] && threads="${b#*@}"
      json=$(target/release/rccs solve-mps "$f" --backend "${b%@*}" --time-limit "$limit" --threads "$threads" --json --quiet 2>/dev/null | tr -d '\n' || true)
      printf '%s\t%s\t%s\t%s\n' "$f" "$rep" "$b" "$json" >> "$results"
    done
  done
done
python3 - "$results" "${backends[@]}" <<'PY'
import json, os, statistics, sys
rows = [l.rstrip("\n").split("\t", 3) for l in open(sys.argv[1])]
backends = sys.argv[2:]
expected = {}
for d in {os.path.dirname(f) for f, *_ in rows}:
    try:
        for line in open(os.path.join(d, "README.md")):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) >= 5 and cells[0].endswith(".mps"):
                expected[os.path.join(d, cells[0])] = (cells[3], cells[4])
    except OSError:
        pass
runs = {}
for f, rep, b, js in rows:
    try:
        r = json.loads(js)
    except ValueError:
        r = None
    runs.setdefault(f, {}).setdefault(b, []).append(r)
def done(r):
    return r is not None and r["status"] in ("optimal", "infeasible", "unbounded")
def right(f, r, b):
    e = expected.get(f)
    if e is None:
        # No README table: compare with the first backend where both finished.
        refs = [x for x in runs[f].get(backends[0], []) if done(x)]
        if b == backends[0] or r is None or not refs or not done(r):
            return "?" if r is None else ("ok" if done(r) else "open")
        ref = refs[0]
        if r["status"] != ref["status"]:
            return f"WRONG STATUS (vs {backends[0]})"
        if r["status"] == "optimal":
            o = ref["objective"]
            if abs(r["objective"] - o) > 1e-6 * max(1.0, abs(o)):
                return f"WRONG OBJECTIVE (vs {backends[0]})"
        return "ok"
    if r is None:
        return "?"
    status, obj = e
    if r["status"] != status and done(r):
        return "WRONG STATUS"
    if status == "optimal" and r.get("objective") is not None:
        try:
            o = float(obj.split()[0])
        except ValueError:
            return "?"
        ok = abs(r["objective"] - o) <= 1e-6 * max(1.0, abs(o))
        if not ok and done(r):
            return "WRONG OBJECTIVE"
        return "ok" if ok else "open"
    return "ok" if done(r) else "open"
ref = backends[0]
print("| instance | " + " | ".join(f"{b} (status, median s, nodes)" for b in backends)
      + " | " + " | ".join(f"{b} / {ref} time" for b in backends[1:]) + " | check |")
print("|---|" + "---|" * (2 * len(backends) - 1) + "---|")
for f in sorted(runs, key=lambda f: os.path.basename(f)):
    cells, ratios, checks = [], [], []
    med = {}
    for b in backends:
        rs = runs[f].get(b, [])
        if not rs or any(r is None for r in rs):
            cells.append("error (no report)")
            continue
        t = statistics.median(r["time_s"] for r in rs)
        med[b] = (t, all(done(r) for r in rs))
        nodes = rs[0].get("nodes")
        statuses = sorted({r["status"] for r in rs})
        cells.append(f"{'/'.join(statuses)}, {t:.3g}, {nodes if nodes is not None else '–'}")
        checks.append(f"{b} " + "/".join(sorted({right(f, r, b) for r in rs})))
    for b in backends[1:]:
        if ref in med and b in med and med[ref][0] > 0:
            # Paired per repetition: the median of the per-run ratios.
            pairs = [x["time_s"] / y["time_s"] for x, y in zip(runs[f][b], runs[f][ref]) if y["time_s"] > 0]
            ratio = statistics.median(pairs)
            ratios.append(("" if med[b][1] else "≥ ") + f"{ratio:.3g}×")
        else:
            ratios.append("–")
    print(f"| {os.path.basename(f)} | " + " | ".join(cells) + " | " + " | ".join(ratios) + " | " + "; ".join(checks) + " |")
PY

#!/usr/bin/env python3
#! Solves every MPS file of some directories with two backends and flags answers that contradict each other.
"""Cross-checks two backends on MPS models, for example the models a plan run wrote with
`rccs plan SCENARIO --write-models DIR`.

Usage: python3 scripts/cross-check-models.py [-t LIMIT_S] [-a BACKEND] [-b BACKEND] [--rccs PATH] DIR_OR_FILE...
  defaults: -t 10, -a highs, -b bnb, --rccs target/release/rccs (build it with the features of
  both backends first, e.g. `cargo build --release -p rccs-cli --features rccs-cli/bnb`).

Each file is solved by both backends at once (`rccs solve-mps --json`, one thread each: the
times are not comparable, the answers are). A pair is flagged when one backend proves the model
infeasible while the other has a solution, when one's bound lies beyond the other's solution, or
when both prove optima that differ by more than 1e-4 relative, or when one says unbounded and the
other proves an optimum. Every solution itself has already passed the IR checker inside `rccs
solve-mps`. A file where one backend proves its answer (optimal, infeasible, unbounded) and the
other ends without a proof is not a contradiction; it is counted in the summary. Prints one line
per file and a summary; exits 1 when anything is flagged, 2 on bad arguments. Random models with
the format's awkward corners: `scripts/random-milps.py`.
"""
import argparse
import glob
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor


def solve(rccs, path, backend, limit):
    proc = subprocess.run(
        [rccs, "solve-mps", path, "-b", backend, "-t", str(limit), "--json"],
        capture_output=True,
        text=True,
    )
    try:
        return json.loads(proc.stdout)
    except json.JSONDecodeError:
        return {"status": "error", "error": proc.stderr.strip()[-300:]}


def maximises(path):
    """Whether the MPS file's OBJSENSE section (before ROWS) says MAX."""
    words = []
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("ROWS"):
                break
            words += line.split()
    return any(w.upper().startswith("MAX") for w in words[words.index("OBJSENSE"):]) if "OBJSENSE" in words else False


def contradictions(a, b, names, maximise):
    """What the two reports `a`, `b` (of backends `names`) say that cannot both be true."""
    flags = []
    tol = lambda v: 1e-6 * max(1.0, abs(v))
    for (x, y), (nx, ny) in (((a, b), names), ((b, a), names[::-1])):
        if x.get("status") == "infeasible" and y.get("objective") is not None:
            flags.append(f"{nx} infeasible, {ny} has a solution")
        # Unbounded means "unbounded or infeasible" (a relaxation with a direction of descent):
        # it contradicts a proven optimum, not a mere solution.
        if x.get("status") == "unbounded" and y.get("status") == "optimal":
            flags.append(f"{nx} unbounded, {ny} optimal")
        # Objectives and bounds are in the model's sense: a minimisation's bound lies below.
        xb, yo = x.get("bound"), y.get("objective")
        if xb is not None and yo is not None:
            beyond = xb < yo - tol(yo) if maximise else xb > yo + tol(yo)
            if beyond:
                flags.append(f"{nx}'s bound {xb:.9g} is beyond {ny}'s solution {yo:.9g}")
    if a.get("status") == "optimal" and b.get("status") == "optimal":
        oa, ob = a["objective"], b["objective"]
        if abs(oa - ob) > 1e-4 * max(1.0, abs(oa)):
            flags.append(f"optima differ: {oa:.9g} and {ob:.9g}")
    for r, n in ((a, names[0]), (b, names[1])):
        if r.get("status") == "error":
            flags.append(f"{n} failed: {r.get('error')}")
    return flags


PROOFS = ("optimal", "infeasible", "unbounded")


def weaker(a, b, names):
    """Which backend (of `names`) ended without the proof the other one has, if any."""
    pa, pb = a.get("status") in PROOFS, b.get("status") in PROOFS
    return names[1] if pa and not pb else names[0] if pb and not pa else None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("paths", nargs="+", metavar="DIR_OR_FILE")
    parser.add_argument("-t", "--limit", type=float, default=10.0)
    parser.add_argument("-a", default="highs", metavar="BACKEND")
    parser.add_argument("-b", default="bnb", metavar="BACKEND")
    parser.add_argument("--rccs", default="target/release/rccs")
    args = parser.parse_args()
    if not (args.limit > 0):
        parser.error("-t must be positive")
    if not os.access(args.rccs, os.X_OK):
        parser.error(f"--rccs {args.rccs}: not an executable (build the release CLI first)")
    files = []
    for p in args.paths:
        if os.path.isdir(p):
            files += sorted(glob.glob(os.path.join(p, "*.mps")))
        elif os.path.isfile(p):
            files.append(p)
        else:
            parser.error(f"{p}: no such file or directory")
    if not files:
        parser.error("no .mps file found")
    names = (args.a, args.b)
    flagged = 0
    unproven = {n: 0 for n in names}
    with ThreadPoolExecutor(2) as pool:
        for path in files:
            ra, rb = pool.map(lambda n: solve(args.rccs, path, n, args.limit), names)
            flags = contradictions(ra, rb, names, maximises(path))
            flagged += bool(flags)
            weak = weaker(ra, rb, names)
            if weak:
                unproven[weak] += 1
            show = lambda r: f"{r.get('status')} {r.get('objective')}"
            print(f"{os.path.basename(path)}: {names[0]} {show(ra)} | {names[1]} {show(rb)}"
                  + ("".join(f"\n  FLAG {f}" for f in flags))
                  + (f"\n  unproven by {weak} (the other backend has a proof)" if weak else ""),
                  flush=True)
    print(f"{len(files)} models, {flagged} flagged ({names[0]} against {names[1]}, {args.limit:g} s each); "
          + ", ".join(f"{n} without the other's proof on {k}" for n, k in unproven.items()))
    sys.exit(1 if flagged else 0)


if __name__ == "__main__":
    main()

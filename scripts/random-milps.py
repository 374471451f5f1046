#!/usr/bin/env python3
#! Writes random small MILPs in free MPS with the awkward corners of the format, for cross-checking backends.
"""Writes random small MILPs as free-MPS files, one per seed, for cross-checking backends with
`scripts/cross-check-models.py`.

Usage: python3 scripts/random-milps.py OUT_DIR [--seeds FIRST..END] (default 0..200; END excluded)

Each model has 2 to 9 columns and 1 to 8 rows and mixes what real models do and small tests
rarely cover: binaries, integers and continuous columns; free columns (FR), columns bounded only
above (MI with UP), only below, fixed (FX) or boxed; L, G and E rows, ranged ones (RANGES, both
signs), a constant in the objective (RHS on the objective row), both senses. About half are
infeasible or unbounded. The same seed always writes the same file. Only the standard library.
"""
import argparse
import os
import random
import sys


def number(v):
    return repr(float(v))


def model(seed):
    """The MPS text of the model of `seed`."""
    rng = random.Random(seed)
    n, m = rng.randint(2, 9), rng.randint(1, 8)
    cols = [f"x{j}" for j in range(n)]
    kinds = [rng.choice(["bin", "int", "cont", "cont"]) for _ in range(n)]
    bounds = {}
    for c, kind in zip(cols, kinds):
        t = rng.random()
        if kind == "bin":
            bounds[c] = [f" BV bnd {c}"]
        elif t < 0.15:
            bounds[c] = [f" FR bnd {c}"]
        elif t < 0.3:
            bounds[c] = [f" MI bnd {c}", f" UP bnd {c} {number(rng.randint(-3, 8))}"]
        elif t < 0.45:
            bounds[c] = [f" LO bnd {c} {number(rng.randint(-6, 3))}"]
        elif t < 0.55:
            bounds[c] = [f" FX bnd {c} {number(rng.randint(-2, 3))}"]
        elif t < 0.8:
            lo = rng.randint(-5, 2)
            bounds[c] = [f" LO bnd {c} {number(lo)}", f" UP bnd {c} {number(lo + rng.randint(0, 9))}"]
        else:
            bounds[c] = []  # the defaults: [0, inf), or [0, 1] for an integer column (MARKER)
    rows = []
    for i in range(m):
        kind = rng.choice("LLGGE")
        coefs = {c: rng.choice([-3, -2, -1, 1, 1, 2, 3, 0.5, -1.5, 4]) for c in cols if rng.random() < 0.6}
        coefs = coefs or {cols[0]: 1}
        rhs = rng.randint(-8, 12) + rng.choice([0, 0, 0, 0.5, 0.25])
        span = rng.choice([None, None, None, rng.randint(1, 6), -rng.randint(1, 4)])
        rows.append((f"r{i}", kind, coefs, rhs, span))
    obj = {c: rng.choice([-3, -2, -1, 0, 1, 2, 3, 0.5]) for c in cols}
    out = [f"NAME rnd{seed}"]
    if rng.random() < 0.5:
        out += ["OBJSENSE", "    MAX"]
    out += ["ROWS", " N obj"] + [f" {k} {r}" for r, k, _, _, _ in rows] + ["COLUMNS"]
    in_marker = False
    for j, (c, kind) in enumerate(zip(cols, kinds)):
        integer = kind in ("bin", "int")
        if integer != in_marker:
            out.append(f"    M{j} 'MARKER' '{'INTORG' if integer else 'INTEND'}'")
            in_marker = integer
        # Every column appears in COLUMNS, with a zero cost if it has no other entry.
        entries = [(r, coefs[c]) for r, _, coefs, _, _ in rows if c in coefs]
        if obj[c] != 0 or not entries:
            out.append(f"    {c} obj {number(obj[c])}")
        out += [f"    {c} {r} {number(v)}" for r, v in entries]
    if in_marker:
        out.append("    MEND 'MARKER' 'INTEND'")
    out.append("RHS")
    if rng.random() < 0.3:
        out.append(f"    rhs obj {number(rng.randint(-5, 5))}")
    out += [f"    rhs {r} {number(b)}" for r, _, _, b, _ in rows if b != 0]
    if any(s is not None for *_, s in rows):
        out.append("RANGES")
        out += [f"    rng {r} {number(s)}" for r, _, _, _, s in rows if s is not None]
    out.append("BOUNDS")
    for c in cols:
        out += bounds[c]
    out.append("ENDATA")
    return "\n".join(out) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out_dir")
    parser.add_argument("--seeds", default="0..200", help="FIRST..END, END excluded")
    args = parser.parse_args()
    try:
        first, end = (int(v) for v in args.seeds.split(".."))
    except ValueError:
        parser.error(f"--seeds {args.seeds}: expected FIRST..END, e.g. 0..200")
    if not 0 <= first < end:
        parser.error(f"--seeds {args.seeds}: expected 0 <= FIRST < END")
    os.makedirs(args.out_dir, exist_ok=True)
    for seed in range(first, end):
        with open(os.path.join(args.out_dir, f"rnd_{seed:05d}.mps"), "w") as f:
            f.write(model(seed))
    print(f"{end - first} models in {args.out_dir}", file=sys.stderr)


if __name__ == "__main__":
    main()

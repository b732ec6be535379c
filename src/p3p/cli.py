"""The ``p3p`` command: exact classification of P3P instances from the shell.

    p3p classify 1 1 3/2 3/2 4/3      # a b p q r, any rationals or decimals
    p3p demo                          # the papers' examples and a random scene
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from p3p.classify import classify
from p3p.exact import count_physical_solutions
from p3p.geometry import exact_poses
from p3p.scenes import random_scene

DEMO_EXAMPLES = [
    ("Zhou-Wang Ex. 5.11 P1", (1, 2, "3/2", 1, "1/2")),
    ("Zhou-Wang Ex. 5.11 P2", (1, 2, "7/5", "1/2", "1/2")),
    ("Zhou-Wang Ex. 5.11 P3", (1, "1/2", 1, "31/20", "1/2")),
    ("Zhou-Wang Ex. 5.11 P4", (1, 1, "3/2", "3/2", "4/3")),
    ("Zhou-Wang Ex. 5.8 P1 (paper: 1)", (1, 1, "5/6", "-3/2", 1)),
    ("Gao S2 (two solutions share x)", (1, 1, "1.2", "1.3", "1.2")),
]


def describe(params) -> str:
    res = count_physical_solutions(params)
    lines = [f"  parameters      {res.params}"]
    if res.count is None:
        lines.append("  physical        infinitely many (p1 and p2 share the line %s = 0)" % res.common_line.to_mpoly())
    else:
        lines.append(f"  physical        {res.count} distinct (x > 0, y > 0)")
    lines.append(f"  complex         {res.complex_count if res.complex_count is not None else 'infinite'} with multiplicity")
    lines.append(f"  real            {res.real_count} distinct")
    if res.coplanar:
        lines.append("  coplanar        yes: the camera lies in the plane ABC")
    else:
        c = classify(res.params, method="cgs")
        if isinstance(c.branch, int):
            lists = "  ".join(f"{k}={''.join('+' if v > 0 else '-' if v < 0 else '0' for v in s)}" for k, s in c.sign_lists.items())
            lines.append(f"  CGS branch      Zhou-Wang {c.branch} (ours {c.cgs_branch}, {c.shape}): {c.count} by sign lists")
            if lists:
                lines.append(f"  sign lists      {lists}")
        else:
            lines.append(f"  CGS branch      {c.branch}")
    for k, sol in enumerate(res.solutions):
        x, y = sol.approx()
        mult = "" if sol.multiplicity == 1 else f"  multiplicity {sol.multiplicity}"
        lines.append(f"  solution {k + 1}      x = {x:.15g}, y = {y:.15g}{mult}")
    return "\n".join(lines)


def demo() -> None:
    print("p3p: exact number of physical P3P solutions (ground truth, no floating point decisions)\n")
    for label, params in DEMO_EXAMPLES:
        print(label)
        print(describe(params))
        print()
    rng = np.random.default_rng(2026)
    sc = random_scene(rng)
    poses = exact_poses(sc.bearings, sc.points)
    err = min(max(np.abs(P.R - sc.R).max(), np.abs(P.t - sc.t).max()) for P in poses)
    print(f"A random 60-degree scene: {len(poses)} exact poses; the design pose is among them (max error {err:.1e}).")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="p3p", description="Exact classification of Perspective-Three-Point instances.")
    sub = parser.add_subparsers(dest="command")
    cls = sub.add_parser("classify", help="count the physical solutions of a b p q r exactly")
    for name in "abpqr":
        cls.add_argument(name, help=f"parameter {name} (int, decimal or fraction like 3/2)")
    sub.add_parser("demo", help="classify the papers' examples and solve a random scene")
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["classify"] and "--" not in argv:
        argv.insert(1, "--")  # so that negative values like -7/4 are not read as options
    args = parser.parse_args(argv)
    if args.command == "classify":
        try:
            print(describe(tuple(getattr(args, n) for n in "abpqr")))
        except (ValueError, TypeError) as err:
            print(f"p3p: error: {err}", file=sys.stderr)
            return 2
        return 0
    demo()
    return 0


if __name__ == "__main__":
    sys.exit(main())

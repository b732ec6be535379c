"""``python -m p3p.papers``: one paper's statements checked against the exact truth.

Commands (each prints a table, or JSON with ``--json``):
  gao-criteria [--n N] [--only ID]   Gao et al. 2003, Theorems 3–6, (13) and Section 3.4, statement by statement
  geometric [--n N] [--only ID]      Gao et al. 2003, Section 5: Lemma 8, Theorem 9 and the points of 5.1
  cassc [--n N]                      Gao et al. 2003, Section 4: CASSC's float rules against the exact truth
  margin [--n N]                     the certified stability margin: soundness and tightness
  zw-criteria [--n N] [--only ID]    Zhou & Wang 2016, Section 5, statement by statement
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from p3p.papers.claims import readable


def _table(claims) -> str:
    """One row per statement: its verdict, where it was exercised, and the evidence."""
    rows = ["| id | verdict | statement or where it holds | evidence |", "| --- | --- | --- | --- |"]
    for c in claims:
        o = c.ours if isinstance(c.ours, dict) else {"ours": c.ours}
        if "verdict" in o:
            seen = o.get("counts_seen", "")
            where = f"holds at {o['points_where_it_holds']}/{o.get('points', '')} points" + (
                f"; counts there: {readable(seen)}" if seen else "")
            ce = o.get("counterexample")
            evidence = f"counterexample {readable(ce)}" if ce else ""
            rows.append(f"| {c.id} | {o['verdict']} | {where} | {evidence} |")
        else:
            evidence = readable(c.ours)
            evidence = evidence if len(evidence) <= 300 else evidence[:300].rsplit(" ", 1)[0] + " … (--json has all)"
            rows.append(f"| {c.id} | {'agrees' if c.agrees else 'disagrees'} | {c.statement} | {evidence} |")
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m p3p.papers", description=__doc__.split("\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n", 2)[2])
    sub = parser.add_subparsers(dest="command", required=True)
    for name, default in (("gao-criteria", 2000), ("geometric", 50_000), ("cassc", 2000), ("margin", 10_000), ("zw-criteria", 300)):
        p = sub.add_parser(name)
        p.add_argument("--n", type=int, default=default, help=f"points per theorem (default {default})")
        p.add_argument("--only", default=None, help="only the ids starting with this")
        p.add_argument("--json", action="store_true")
        p.add_argument("--seed", type=int, default=None)
    args = parser.parse_args(argv)
    if args.n < 1:
        print("error: --n must be at least 1", file=sys.stderr)
        return 2
    if args.seed is not None and args.seed < 0:
        print("error: --seed must be >= 0", file=sys.stderr)
        return 2
    start = time.perf_counter()
    if args.command == "gao-criteria":
        from p3p.papers.experiments import gao_criteria as module
    elif args.command == "geometric":
        from p3p.papers.experiments import geometric as module
    elif args.command == "cassc":
        from p3p.papers.experiments import cassc as module
    elif args.command == "zw-criteria":
        from p3p.papers.experiments import zw_criteria as module
    else:
        from p3p.papers.experiments import stability_margin as module
    kwargs = {} if args.seed is None else {"seed": args.seed}
    if args.command == "zw-criteria":
        kwargs["only"] = args.only
    claims, _ = module.run(args.n, **kwargs)
    if args.command == "gao-criteria":  # and Section 3.4's statements, on their own slice
        from p3p.papers.experiments import gao_section_3_4

        claims += gao_section_3_4.run(max(args.n, 2000))[0]
    claims = [c for c in claims if args.only is None or c.id.startswith(args.only)]
    if not claims:
        print(f"error: no statement id starts with {args.only!r}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps([c.to_json() for c in claims], indent=1, default=str, ensure_ascii=False))
    else:
        print(_table(claims))
        print(f"\n{len(claims)} statements, {sum(not c.agrees for c in claims)} not correct; "
              f"{time.perf_counter() - start:.1f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

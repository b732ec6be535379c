"""``python -m p3p.derive``: regenerate the tables of src/p3p/exact/data from the P3P equations.

Commands:
  cgs [--out DIR] [--tree]      the comprehensive Gröbner system (Zhou–Wang's branches)
  gao [--out DIR]               a zero decomposition into triangular sets (order p<q<r<b<a<x<y)
  family NAME                   the same engine on a sub-family: isosceles (a = b) or
                                equilateral (a = b = 1), to show it is general
  gao-map [--out DIR]           which of Gao et al.'s components holds each of our sets
                                (data/p3p_gao_map.json and docs/gao_map.md; no Singular needed)
  zw-map [--out FILE]           which of our branches meet (equal) which of Zhou & Wang's 13
                                (docs/zhou_wang_map.md is this command's output)
Every command writes where it is told, by default into the current directory, never into
the installed package: to regenerate the committed tables of a checkout, pass
``--out src/p3p/exact/data`` (and ``--doc docs/gao_map.md`` for gao-map).
Needs the ``derive`` extra (Singular); the library itself only reads the files written here.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

DATA = Path(__file__).resolve().parent.parent / "exact" / "data"  # read (the committed CGS), never written
HERE = Path(".")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m p3p.derive", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    c = sub.add_parser("cgs", help="the P3P comprehensive Gröbner system")
    c.add_argument("--out", type=Path, default=HERE, help="output folder (default: the current directory)")
    c.add_argument("--tree", action="store_true", help="print the KSW branching tree")
    g = sub.add_parser("gao", help="triangular sets of a zero decomposition, from the committed CGS")
    g.add_argument("--out", type=Path, default=HERE, help="output folder (default: the current directory)")
    f = sub.add_parser("family", help="a CGS of a parameter sub-family")
    f.add_argument("name", choices=["isosceles", "equilateral"])
    f.add_argument("--tree", action="store_true")
    gm = sub.add_parser("gao-map", help="which of Gao et al.'s components holds each of our triangular sets")
    gm.add_argument("--out", type=Path, default=HERE, help="folder of the JSON table (default: the current directory)")
    gm.add_argument("--doc", type=Path, default=HERE / "gao_map.md",
                    help="where to write the Markdown table (default ./gao_map.md)")
    z = sub.add_parser("zw-map", help="which of our branches meet (equal) which of Zhou & Wang's")
    z.add_argument("--out", type=Path, default=None, help="write the Markdown table here (default: print it)")
    args = parser.parse_args(argv)
    for folder in [getattr(args, "out", None)] if args.command in ("cgs", "gao", "gao-map") else []:
        if folder.exists() and not folder.is_dir():  # checked before the work, not after it
            parser.error(f"--out {folder}: a file, not a folder")
        folder.mkdir(parents=True, exist_ok=True)
    for target in [args.doc] if args.command == "gao-map" else ([args.out] if args.command == "zw-map" and args.out else []):
        if not target.parent.is_dir():
            parser.error(f"{target}: no folder {target.parent}")

    from p3p.derive.singular import SingularError

    try:
        if args.command == "cgs":
            from p3p.derive.p3p_cgs import derive_cgs, write_cgs

            start = time.perf_counter()
            data, stats = derive_cgs()
            path = write_cgs(data, args.out)
            if args.tree:
                print("\n".join(stats["tree"]))
            print(
                f"{len(data['branches'])} branches with solutions, Zhou & Wang's 13 one-to-one (KSW tree: "
                f"{stats['tree_branches']}; cut to their partition: {stats['cut_pieces']}; merged where one basis "
                f"serves the union), {len(data['empty'])} without; "
                f"{stats['groebner_calls']} Gröbner/closure computations; KSW {stats['ksw_seconds']:.2f} s; "
                f"wall time {time.perf_counter() - start:.2f} s; wrote {path}"
            )
        elif args.command == "gao":
            import json

            from p3p.derive.zero_decomposition import decompose, write_decomposition

            start = time.perf_counter()
            data, stats = decompose(json.loads((DATA / "p3p_cgs.json").read_text()))
            path = write_decomposition(data, args.out)
            print(
                f"{len(data['components'])} triangular sets; {stats['saturation_checks']} saturation checks; "
                f"wall time {time.perf_counter() - start:.2f} s; wrote {path}"
            )
        elif args.command == "gao-map":
            from p3p.derive.gao_map import gao_map, map_markdown, write_map

            start = time.perf_counter()
            data = gao_map()
            path = write_map(data, args.out)
            args.doc.write_text(map_markdown(data))
            print(f"{len(data['sets'])} sets mapped; wall time {time.perf_counter() - start:.2f} s; wrote {path} and {args.doc}")
        elif args.command == "zw-map":
            from p3p.derive.zhou_wang_map import map_markdown, zhou_wang_map

            start = time.perf_counter()
            text = map_markdown(zhou_wang_map())
            if args.out is None:
                print(text, end="")
            else:
                args.out.write_text(text)
            print(f"wall time {time.perf_counter() - start:.2f} s" + (f"; wrote {args.out}" if args.out else ""), file=sys.stderr)
        else:
            from p3p.derive.families import derive_family

            start = time.perf_counter()
            cgs = derive_family(args.name)
            if args.tree:
                print("\n".join(cgs.tree))
            for k, br in enumerate(cgs.branches, 1):
                E = ", ".join(str(e) for e in br.E) or "-"
                print(f"branch {k}: complex count {br.complex_count}, E = {{{E}}}")
            print(f"{len(cgs.branches)} branches; wall time {time.perf_counter() - start:.2f} s")
    except SingularError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())

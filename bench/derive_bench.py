"""Wall time of the derivations in p3p.derive (needs the derive extra: Singular).

    python bench/derive_bench.py [--write-docs]

Runs, in one process and into a scratch directory (the committed tables are not touched):
the P3P comprehensive Gröbner system (KSW tree, cuts to Zhou & Wang's partition, merges,
sampling recipes), the zero decomposition into triangular sets, the exact map to Zhou &
Wang's branches, and the isosceles and equilateral sub-families.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

from report import add_docs_argument, publish, table

from p3p.derive.families import derive_family
from p3p.derive.p3p_cgs import derive_cgs, write_cgs
from p3p.derive.singular import Singular
from p3p.derive.zero_decomposition import decompose
from p3p.derive.zhou_wang_map import map_markdown, zhou_wang_map


def timed(fn):
    start = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - start


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_docs_argument(ap)
    args = ap.parse_args()
    rows = []
    with Singular() as engine:
        (data, stats), seconds = timed(lambda: derive_cgs(engine))
        rows.append(["`python -m p3p.derive cgs`", f"{seconds:.1f} s",
                     f"{len(data['branches'])} branches ({stats['groebner_calls']} Gröbner/closure computations, "
                     f"KSW tree {stats['ksw_seconds']:.1f} s)"])
        with tempfile.TemporaryDirectory() as tmp:
            written = json.loads(write_cgs(data, Path(tmp)).read_text())
        (dec, dstats), seconds = timed(lambda: decompose(written, engine))
        rows.append(["`python -m p3p.derive gao`", f"{seconds:.1f} s",
                     f"{len(dec['components'])} triangular sets, {dstats['saturation_checks']} saturation checks"])
    _, seconds = timed(lambda: map_markdown(zhou_wang_map()))
    rows.append(["`python -m p3p.derive zw-map`", f"{seconds:.1f} s", "our 13 branches against Zhou & Wang's printed conditions"])
    for name in ("isosceles", "equilateral"):
        cgs, seconds = timed(lambda name=name: derive_family(name))
        rows.append([f"`python -m p3p.derive family {name}`", f"{seconds:.1f} s", f"{len(cgs.branches)} branches"])
    body = "Wall time of each derivation on Singular 4.4 (the CGS and the decomposition share one Singular process).\n\n"
    body += table(["command", "wall time", "result"], rows)
    publish("derive_bench", "Derivation", body, args.write_docs)


if __name__ == "__main__":
    main()

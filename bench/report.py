"""Benchmark reports: the one table format of the bench scripts, and docs/benchmarks.md.

Each bench script builds its report as Markdown, prints it, and with ``--write-docs``
replaces its own section of docs/benchmarks.md (between ``<!-- begin NAME -->`` and
``<!-- end NAME -->``), stamped with the command, the date and the machine, so every
number in that file comes from a command anyone can rerun.
"""

from __future__ import annotations

import datetime
import os
import platform
import re
import shutil
import subprocess
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parents[1] / "docs" / "benchmarks.md"


def machine() -> str:
    """One line naming the machine: cores, CPU, compiler, Python."""
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    gxx = "no g++"
    if shutil.which("g++"):
        gxx = subprocess.run(["g++", "-dumpfullversion"], capture_output=True, text=True).stdout.strip()
        gxx = f"g++ {gxx}"
    return f"{os.cpu_count()} cores ({cpu}), {gxx}, Python {platform.python_version()}"


def main_branch_points(n: int, seed: int = 7) -> list[tuple]:
    """n random points of Zhou–Wang's main branch (8): a, b in (0, 3], p, q, r in [−2, 2],
    denominators 100 — the exact benches' common sample, drawn before any timing."""
    import random

    from flint import fmpq

    from p3p.exact import cgs

    rng = random.Random(seed)
    pts = []
    while len(pts) < n:
        pt = tuple(fmpq(rng.randint(1, 300), 100) for _ in range(2)) + tuple(fmpq(rng.randint(-200, 200), 100) for _ in range(3))
        if cgs.branch_of(pt) == 8:  # (in range: |p|, |q|, |r| <= 2, a, b > 0)
            pts.append(pt)
    return pts


def main_branch_bench_arguments(description: str, default_n: int):
    """The command line of a bench over ``main_branch_points`` (--n, --json, --write-docs),
    parsed, and its points: (args, points)."""
    import argparse

    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--n", type=int, default=default_n, help="number of main-branch points")
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    add_docs_argument(ap)
    args = ap.parse_args()
    return args, main_branch_points(args.n)


def table(headers: list[str], rows: list[list]) -> str:
    """A Markdown table."""
    out = ["| " + " | ".join(headers) + " |", "| " + " | ".join("---" for _ in headers) + " |"]
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(out)


def add_docs_argument(parser) -> None:
    parser.add_argument("--write-docs", action="store_true", help="also write this report into docs/benchmarks.md")


def publish(name: str, title: str, body: str, write_docs: bool) -> None:
    """Print the report; with ``write_docs``, replace section ``name`` of docs/benchmarks.md."""
    command = "python " + " ".join([os.path.relpath(sys.argv[0], DOCS.parents[1])] + [a for a in sys.argv[1:] if a != "--write-docs"])
    stamp = f"`{command}` — {datetime.date.today().isoformat()}, {machine()}."
    section = f"<!-- begin {name} -->\n## {title}\n\n{stamp}\n\n{body.strip()}\n<!-- end {name} -->"
    print(section)
    if not write_docs:
        return
    text = DOCS.read_text() if DOCS.exists() else "# Benchmarks\n"
    pattern = re.compile(rf"<!-- begin {re.escape(name)} -->.*?<!-- end {re.escape(name)} -->", re.S)
    text = pattern.sub(lambda _: section, text) if pattern.search(text) else text.rstrip() + "\n\n" + section + "\n"
    DOCS.write_text(text)

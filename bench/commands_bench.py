"""Wall time of the command-line runs a reader starts with: the demo, `p3p reproduce --quick`
and each `python -m p3p.papers` check at its default size.

    python bench/commands_bench.py [--write-docs] [--json]

Each command runs once, as a fresh process in a scratch directory, one after the other (so
they do not share the cores); the table gives its wall time and the summary line it printed.
The README quotes no time of its own: it points here.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time

from report import add_docs_argument, publish, table

COMMANDS = [
    ["p3p", "demo"],
    ["p3p", "reproduce", "--quick", "--out", "repro"],
    ["python", "-m", "p3p.papers", "gao-criteria"],
    ["python", "-m", "p3p.papers", "geometric"],
    ["python", "-m", "p3p.papers", "cassc"],
    ["python", "-m", "p3p.papers", "margin"],
    ["python", "-m", "p3p.papers", "zw-criteria"],
]


def timed_run(argv: list[str], cwd: str) -> dict:
    """One command as its own process: wall time, exit status and its last line of output."""
    exe = [sys.executable, "-m", "p3p", *argv[1:]] if argv[0] == "p3p" else [sys.executable, *argv[1:]]
    t0 = time.perf_counter()
    run = subprocess.run(exe, capture_output=True, text=True, cwd=cwd)
    seconds = time.perf_counter() - t0
    # The command's summary: stdout's last line (stderr carries progress), or stderr's where
    # stdout ends in a table (the papers' checks print their count there).
    out = [ln for ln in run.stdout.splitlines() if ln.strip()]
    err = [ln for ln in run.stderr.splitlines() if ln.strip()]
    lines = out if out and not out[-1].startswith("|") else err
    return {"command": " ".join(argv), "seconds": seconds, "returncode": run.returncode,
            "last_line": lines[-1] if lines else ""}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    add_docs_argument(ap)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        results = [timed_run(argv, scratch) for argv in COMMANDS]
    failed = [r["command"] for r in results if r["returncode"] != 0]
    if failed:
        raise SystemExit(f"commands failed: {failed}")
    if args.json:
        print(json.dumps(results, indent=1))
        return
    body = table(["command", "wall time", "what it printed last"],
                 [[f"`{r['command']}`", f"{r['seconds']:.1f} s", r["last_line"].replace("|", "\\|")[:160]]
                  for r in results])
    publish("commands_bench", "Command-line runs", body, args.write_docs)


if __name__ == "__main__":
    main()

"""The ``p3p`` command.

    p3p classify 1 1 3/2 3/2 4/3      # a b p q r, any rationals or decimals: exact count
    p3p classify --file scene.json    # instances (bearings + points): certificate and exact count
    p3p solve problems.json --json    # every pose of many problems (JSON, CSV, .npy, .npz)
    p3p solve problems.json --certify # ... with each problem's certified count (or why critical)
    p3p map --res 200 --out map.png   # exact count map of a 2-D parameter slice
    p3p reproduce --quick --out DIR   # both papers' claims, judged exactly, with figures
    p3p sweep --n 10**6 --fov 60      # how often 0..4 poses: certified Monte-Carlo (all cores or Dask)
    p3p demo [--plot scene.png]       # the papers' examples and a random scene

Errors are one line on stderr with exit status 2; no traceback for a user's mistake.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import sys
from pathlib import Path

import numpy as np

from p3p.exact.classification import classification_record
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
    """:func:`p3p.exact.classification.classification_record` as the lines ``p3p classify``
    and ``p3p demo`` print."""
    rec = classification_record(params)
    lines = ["  parameters      " + ", ".join(f"{k}={v}" for k, v in rec["params"].items())]
    algebraic = "" if rec["geometric"] else f"{rec['not_geometric_because']}; the algebraic count is "
    if rec["count"] is None:
        lines.append(f"  physical        {algebraic}infinitely many (p1 and p2 share the line {rec['common_line']} = 0)")
    else:
        lines.append(f"  physical        {algebraic}{rec['count']} distinct (x > 0, y > 0)")
    complex_count = rec["complex_count"] if rec["complex_count"] is not None else "infinite"
    lines.append(f"  complex         {complex_count} with multiplicity")
    lines.append(f"  real            {rec['real_count']} distinct")
    if rec["coplanar"]:
        lines.append("  coplanar        yes: the camera lies in the plane ABC")
    elif "cgs_branch" not in rec:
        lines.append(f"  CGS branch      {rec['zhou_wang_branch']}")
    else:
        lines.append(f"  CGS branch      Zhou-Wang {rec['zhou_wang_branch']} (ours {rec['cgs_branch']}, {rec['shape']}): "
                     f"{rec['cgs_count']} by sign lists")
        if rec["sign_lists"]:
            lines.append("  sign lists      " + "  ".join(f"{k}={v}" for k, v in rec["sign_lists"].items()))
        lines.append(f"  Gao component   C{rec['gao_component']} (TS{rec['gao_triangular_set']}; our set "
                     f"{', '.join(rec['gao_sets'])}): {rec['gao_count']} by formula (7)")
        m = rec["margin"]
        verdict = (f"stable: the count holds within max-norm distance {m['rho']} (≈ {m['rho_float']:.3g})"
                   if m["stable"] else f"critical: {m['reason']}")
        lines.append(f"  margin          {verdict}")
    for k, sol in enumerate(rec["solutions"]):
        mult = "" if sol["multiplicity"] == 1 else f"  multiplicity {sol['multiplicity']}"
        lines.append(f"  solution {k + 1}      x = {sol['x']:.15g}, y = {sol['y']:.15g}{mult}")
    return "\n".join(lines)


def demo(plot: Path | None = None) -> None:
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
    # One scene view, where asked or else in the temporary directory (when matplotlib is there).
    try:
        from p3p.plots import plot_scene, require_matplotlib

        require_matplotlib()
    except ImportError as err:
        if plot is not None:
            raise
        print(f"(no scene view: {err})")
        return
    if plot is None:
        import tempfile

        plot = Path(tempfile.gettempdir()) / "p3p_demo_scene.png"
    path = plot_scene(sc.bearings, sc.points, poses, plot, truth=-sc.R.T @ sc.t)
    print(f"Scene view (triangle, candidate cameras, rays) written to {path}")



def _progress(total: int, what: str):
    """A tqdm bar on stderr when tqdm is installed and the job is long, else nothing."""
    try:
        from tqdm import tqdm
    except ImportError:
        return None
    if total < 2:
        return None
    bar = tqdm(total=total, desc=what, unit="row", file=sys.stderr, leave=False)

    def update(done: int, _total: int) -> None:
        bar.n = done
        bar.refresh()
        if done >= _total:
            bar.close()

    return update


def _certificate_text(r: dict) -> str:
    if r["exact"]:
        n = r["certified_count"]
        return f"exact {n}" if n is not None else "exact: infinitely many"
    return f"{r['certified_count']}" if not r["critical"] else f"critical ({r['reason']})"


def _solve(args) -> int:
    from p3p.io import read_problems, solved_records

    B, X = read_problems(args.file, _camera_file(args.camera) if args.camera else args.K)
    certify = args.certify
    rows = solved_records(B, X, certify=certify, exact_fallback=args.exact_fallback,
                          progress=_progress(len(B), "problems") if len(B) > 50_000 else None)
    if args.json:  # streamed: one problem per line of the array
        sys.stdout.write("[")
        for n, r in enumerate(rows):
            sys.stdout.write(("," if n else "") + "\n" + json.dumps(r))
        sys.stdout.write("\n]\n")
    elif args.csv:
        w = csv.writer(sys.stdout)
        cert_cols = ["certified_count", "critical", "reason", "exact"] if certify else []
        flag_cols = ["boundary", "near_double"] if certify else []
        w.writerow(["problem", "status", "count"] + cert_cols + ["pose", "qw", "qx", "qy", "qz", "tx", "ty", "tz", "multiplicity"] + flag_cols)
        for r in rows:
            cert = ["" if r[c] is None else r[c] for c in cert_cols]
            if not r["poses"]:
                w.writerow([r["problem"], r["status"], 0] + cert + [""] * (9 + len(flag_cols)))
            for k, pz in enumerate(r["poses"]):
                w.writerow([r["problem"], r["status"], r["count"]] + cert + [k] + [f"{v:.17g}" for v in pz["quaternion_wxyz"] + pz["t"]]
                           + [pz["multiplicity"]] + [pz[c] for c in flag_cols])
    else:
        cert_head = f" {'certified':<24}" if certify else ""
        print(f"{'problem':>7}  {'status':<18} {'poses':>5}{cert_head}  quaternion (w, x, y, z) and t of each pose")
        width = 32 + (25 if certify else 0)
        for r in rows:
            first = True
            for pz in r["poses"] or [None]:
                cert = f" {_certificate_text(r):<24}" if certify else ""
                lead = f"{r['problem']:>7}  {r['status']:<18} {r['count']:>5}{cert}" if first else " " * width
                first = False
                if pz is None:
                    print(lead)
                else:
                    q = " ".join(f"{v:+.6f}" for v in pz["quaternion_wxyz"])
                    t = " ".join(f"{v:+.6g}" for v in pz["t"])
                    notes = [n for n, on in (("double", pz["multiplicity"] > 1), ("boundary", pz.get("boundary")),
                                             ("near double", pz.get("near_double"))) if on]
                    print(f"{lead}  q = {q}  t = {t}" + (f"  ({', '.join(notes)})" if notes else ""))
    return 0


def _camera_file(path: str) -> dict:
    """--camera FILE.json: a COLMAP/PoseLib camera dict (p3p.camera), checked."""
    from p3p.camera import camera_model

    try:
        camera = json.loads(Path(path).read_text())
    except json.JSONDecodeError as err:
        raise ValueError(f"{path}: not JSON ({err.msg}, line {err.lineno})") from None
    camera_model(camera)
    return camera


def _classify_instances(path: str, K, as_json: bool = False) -> int:
    """The certificate and the exact count of each instance (bearings + points) in a file."""
    from p3p.io import classified_records, read_problems

    records = classified_records(*read_problems(path, K))
    if as_json:  # exact_count None: infinitely many, or not an instance (status says which)
        print(json.dumps(list(records), indent=2))
        return 0
    for r in records:
        if r["status"] not in ("ok", "no_solution", "infinite_solutions"):
            print(f"instance {r['instance']}: not an instance ({r['status'].replace('_', ' ')})")
            continue
        if r["critical"]:
            cert = f"critical: {r['reason'].replace('_', ' ')} (the float fast path cannot certify the count)"
        else:
            cert = f"{r['certified_count']} physical solutions, certified in floating point"
        exact = "infinitely many" if r["exact_count"] is None else r["exact_count"]
        print(f"instance {r['instance']}: certificate: {cert}; exact value of the float data: {exact} physical solutions")
    return 0


def _count_arg(text: str) -> int:
    """An int as people write large ones: 1000000, 10**6, 1e6, 2*10**8."""
    import re

    t = text.replace("_", "").strip()
    if re.fullmatch(r"\d+", t):
        return int(t)
    m = re.fullmatch(r"(?:(\d+)\*)?(\d+)\*\*(\d+)", t)
    if m:
        return int(m.group(1) or 1) * int(m.group(2)) ** int(m.group(3))
    m = re.fullmatch(r"(\d+(?:\.\d+)?)[eE](\d+)", t)
    if m and float(t).is_integer():
        return int(float(t))
    raise argparse.ArgumentTypeError(f"not a count: {text!r} (write e.g. 1000000, 10**6 or 1e6)")


def _noise_sweep(args) -> int:
    from p3p.scale.sweep import run_noise_sweep

    # A pixel moved by d turns its bearing by at most d / f (the inverse gnomonic map is
    # 1-Lipschitz): the noise in radians that holds every pixel noise of d.
    sigmas = [s / args.focal for s in args.noise] if args.focal else list(args.noise)
    rows = run_noise_sweep(args.fov, sigmas, args.n, depth=tuple(args.depth), seed=args.seed, chunk=args.chunk)
    if args.json:
        print(json.dumps(rows, indent=1))
    else:
        unit = f" (σ px / f = {args.focal:g})" if args.focal else ""
        print(f"{'fov':>5} {'sigma rad':>10} {'n':>12}  ambiguous share{unit}")
        for r in rows:
            lo, hi = r["interval"]
            print(f"{r['fov']:>5g} {r['sigma']:>10.3g} {r['n']:>12,}  {r['share']:.5f} [{lo:.5f}, {hi:.5f}]")
    if args.plot:
        from p3p.plots import plot_noise_sweep

        print(f"wrote {plot_noise_sweep(rows, args.plot)}", file=sys.stderr)
    return 0


def _sweep(args) -> int:
    from p3p.scale.sweep import SweepSpec, run_sweep

    if args.noise:
        return _noise_sweep(args)
    results = []
    for fov in args.fov:
        spec = SweepSpec(n=args.n, fov=fov, depth=tuple(args.depth), layout=args.layout, delta=args.delta, seed=args.seed,
                         chunk=args.chunk)
        resume = args.resume if len(args.fov) == 1 else (f"{args.resume}.fov{fov:g}" if args.resume else None)
        results.append(run_sweep(spec, scheduler=args.scheduler, cluster=args.cluster, resume=resume, progress=not args.json))
    if args.json:
        print(json.dumps([r.to_json() for r in results], indent=1))
    else:
        if args.layout != "random":
            print(f"{args.layout}, δ = {args.delta:g}")
        # Each share with the larger half-width of its 95% Wilson interval: one line per field
        # of view in under 120 columns (--json has the intervals themselves).
        print(f"{'fov':>5} {'n':>12}  " + " ".join(f"{f'P({k})':<15}" for k in range(5)) + " critical")
        for r in results:
            cells = []
            for k in range(5):
                p, lo, hi = r.share(k)
                cells.append(f"{p:.5f}±{max(p - lo, hi - p):.1e}".ljust(15))
            c, clo, chi = r.critical_share()
            print(f"{r.spec.fov:>5g} {r.n:>12,}  " + " ".join(cells) + f" {c:.1e}±{max(c - clo, chi - c):.0e}")
        rates = ", ".join(f"{r.n / r.seconds:,.0f}" for r in results if r.seconds)
        print(f"samples per second: {rates}; shares ± the half-width of their 95% interval", file=sys.stderr)
    if args.plot:
        from p3p.plots import plot_count_distribution

        print(f"wrote {plot_count_distribution(results, args.plot)}", file=sys.stderr)
    return 0


def _key_values(items: list[str], what: str) -> dict:
    out = {}
    for item in items or []:
        if "=" not in item:
            raise ValueError(f"{what} takes NAME=VALUE, got {item!r}")
        k, v = item.split("=", 1)
        out[k.strip()] = v.strip()
    return out


def _map(args) -> int:
    from p3p.scale import FIG2_SLICE, Slice, run_grid_sweep

    default = args.x is None and args.y is None and not args.fix and not args.tie
    if default:
        s = Slice.parse(FIG2_SLICE.x, FIG2_SLICE.x_range, FIG2_SLICE.y, FIG2_SLICE.y_range, FIG2_SLICE.fixed,
                        FIG2_SLICE.tied, args.res)
    else:
        if args.x is None or args.y is None:
            raise ValueError("give both --x NAME LOW HIGH and --y NAME LOW HIGH (or neither, for Fig. 2's slice)")
        s = Slice.parse(args.x[0], args.x[1:], args.y[0], args.y[1:], _key_values(args.fix, "--fix"),
                        _key_values(args.tie, "--tie"), args.res)
    print(f"p3p map: {s.describe()}", file=sys.stderr)
    if args.out:
        from p3p.plots import require_matplotlib

        require_matplotlib()  # before the computation, not after it
    cmap = run_grid_sweep(s, scheduler=args.scheduler, cluster=args.cluster, jobs=args.jobs, resume=args.resume)
    if args.json:
        print(json.dumps(cmap.to_json()))
    if args.npy:
        npy = _npy_path(args.npy)
        np.save(npy, cmap.counts)
        print(f"counts written to {npy}", file=sys.stderr)
    if args.out:
        from p3p.plots import plot_count_map

        curves = []
        if default:  # Gao et al. 2003, Fig. 2
            curves = [("L1: p = (4+q²)/4", lambda q: (4 + q * q) / 4), ("L2: p = q² − 2", lambda q: q * q - 2),
                      ("L3: p = 3 − 4/q²", lambda q: 3 - 4 / (q * q))]
        print(f"map written to {plot_count_map(cmap, args.out, curves)}", file=sys.stderr)
    values, counts = np.unique(cmap.counts, return_counts=True)
    summary = ", ".join(f"{'infinite' if v < 0 else v}: {c}" for v, c in zip(values.tolist(), counts.tolist()))
    print(f"points by count ({s.res * s.res} in all): {summary}", file=sys.stderr if args.json else sys.stdout)
    return 0


EXAMPLES = {
    "classify": "examples:\n  p3p classify 1 1 3/2 3/2 4/3\n  p3p classify 1 1 5/6 -3/2 1     # negative values are fine\n"
    "  p3p classify 1 2 7/5 1/2 1/2 --json\n"
    "  p3p classify --file scene.json   # instances: the float certificate and the exact count",
    "solve": "examples:\n  p3p solve problems.json\n  p3p solve scenes.csv --K 500 500 320 240 --csv > poses.csv\n"
    "  p3p solve fisheye_pixels.csv --camera camera.json\n"
    "  p3p solve problems.json --certify --exact-fallback\n"
    "  p3p solve batch.npz --json\n\n" + "formats: see p3p.io.problem_files (JSON objects with bearings or pixels+K, CSV columns\n"
    "bAx..bCz or uA vA..vC and XAx..XCz, .npy (N,2,3,3), .npz arrays bearings/pixels/K/dist/points)",
    "map": "examples:\n  p3p map --out fig2.png                      # Gao et al. Fig. 2: a = b = 1, r = q, over (q, p)\n"
    "  p3p map --x p -2 2 --y q -2 2 --fix a=1 b=1 --tie r=q --res 400 --json > grid.json\n"
    "  p3p map --x a 1/10 3 --y b 1/10 3 --fix p=1 q=1 r=1 --npy counts.npy\n"
    "  p3p map --res 400 --cluster local 2 --resume rows.jsonl --out fig2.png   # on Dask, resumable",
    "demo": "example:\n  p3p demo --plot scene.png",
    "sweep": "examples:\n  p3p sweep --n 10**6 --fov 60\n  p3p sweep --n 10**8 --fov 60 120 --json > sweep.json\n"
    "  p3p sweep --n 10**6 --cluster local 2            # the same aggregates on a Dask LocalCluster\n"
    "  p3p sweep --n 10**5 --layout danger_cylinder --delta 1e-6 --chunk 10**4\n"
    "  p3p sweep --n 10**6 --fov 10 30 50 70 90 110 130 150 170 --plot fov.png\n"
    "  p3p sweep --n 10**6 --fov 30 60 90 --noise 1e-5 1e-4 1e-3    # ambiguous within the noise (radians)\n"
    "  p3p sweep --n 10**6 --noise 0.5 1 2 --focal 800                # the same in pixels",
    "reproduce": "example:\n  p3p reproduce --quick --out repro   # report.md, claims.json and the figures in repro/",
}


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error and exit status 2."""

    def error(self, message: str):  # noqa: D401
        self.exit(2, f"{self.prog}: error: {message}\n")


class _Intrinsics(argparse.Action):
    """--K FX FY CX CY: the pinhole camera matrix, as every verb that reads pixels takes it."""

    def __call__(self, parser, namespace, values, option_string=None):
        fx, fy, cx, cy = values
        setattr(namespace, self.dest, np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1.0]]))


class _LocalCluster(argparse.Action):
    """--cluster local N: the number of workers of a Dask LocalCluster."""

    def __call__(self, parser, namespace, values, option_string=None):
        kind, n = values
        if kind != "local":
            parser.error(f"--cluster takes 'local N', got {kind!r}")
        try:
            setattr(namespace, self.dest, _count_arg(n))
        except argparse.ArgumentTypeError as err:
            parser.error(f"--cluster: {err}")


def _intrinsics_option(p: argparse.ArgumentParser, what: str) -> None:
    p.add_argument("--K", nargs=4, type=float, action=_Intrinsics, metavar=("FX", "FY", "CX", "CY"),
                   help=f"intrinsics for pixel input{what}")


def _where_options(p: argparse.ArgumentParser, what: str) -> None:
    """--scheduler / --cluster / --resume: where a long job runs and where it keeps its parts."""
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help=f"compute the {what} on the Dask scheduler at tcp://HOST:PORT")
    where.add_argument("--cluster", nargs=2, action=_LocalCluster, metavar=("local", "N"),
                       help=f"compute the {what} on a Dask LocalCluster of N workers")
    p.add_argument("--resume", help=f"JSON-lines file of finished {what}: read first, appended to")


def _parser() -> argparse.ArgumentParser:
    from p3p import __version__

    fmt = argparse.RawDescriptionHelpFormatter
    parser = _Parser(prog="p3p", description="Complete Perspective-Three-Point solving, with exact solution counts.",
                     epilog="run 'p3p VERB --help' for each verb's options and an example", formatter_class=fmt)
    parser.add_argument("--version", action="version", version=f"p3p {__version__}")
    sub = parser.add_subparsers(dest="command", parser_class=_Parser)
    cls = sub.add_parser("classify", help="count the physical solutions of a b p q r exactly", epilog=EXAMPLES["classify"],
                         formatter_class=fmt, allow_abbrev=False)
    cls.add_argument("params", nargs="*", metavar="a b p q r", help="the five parameters (int, decimal or fraction like 3/2)")
    cls.add_argument("--file", help="classify instances instead: a problem file as for 'p3p solve' (bearings + points)")
    _intrinsics_option(cls, " (--file)")
    cls.add_argument("--json", action="store_true", help="JSON output: count, branch, component, margin, solutions (with --file: each instance's certificate and exact count)")
    sol = sub.add_parser("solve", help="every pose of the problems in a file", epilog=EXAMPLES["solve"], formatter_class=fmt)
    sol.add_argument("file", help="a .json, .csv, .npy or .npz file of problems")
    _intrinsics_option(sol, "")
    sol.add_argument("--camera", metavar="FILE.json",
                     help='the camera of pixel input instead of --K: a COLMAP/PoseLib camera dict {"model", "width", '
                          '"height", "params"} (SIMPLE_PINHOLE ... OPENCV_FISHEYE, FULL_OPENCV)')
    out = sol.add_mutually_exclusive_group()
    out.add_argument("--json", action="store_true", help="JSON output")
    out.add_argument("--csv", action="store_true", help="CSV output, one row per pose")
    sol.add_argument("--certify", action="store_true",
                     help="add each problem's certified count (or why it is critical) and each pose's flags")
    sol.add_argument("--exact-fallback", action="store_true",
                     help="with --certify: decide critical problems by the exact oracle on the float data")
    mp = sub.add_parser("map", help="exact count map of a 2-D slice of (a, b, p, q, r)", epilog=EXAMPLES["map"],
                        formatter_class=fmt)
    mp.add_argument("--x", nargs=3, metavar=("NAME", "LOW", "HIGH"), help="horizontal parameter and range")
    mp.add_argument("--y", nargs=3, metavar=("NAME", "LOW", "HIGH"), help="vertical parameter and range")
    mp.add_argument("--fix", nargs="*", action="extend", metavar="NAME=VALUE", help="fixed parameters, e.g. a=1 b=1")
    mp.add_argument("--tie", nargs="*", action="extend", metavar="NAME=OTHER", help="tied parameters, e.g. r=q")
    mp.add_argument("--res", type=int, default=200, help="grid points per axis (default 200)")
    mp.add_argument("--jobs", type=int, default=None, help="worker processes (default: all cores)")
    mp.add_argument("--out", help="write the map as PNG (needs matplotlib: pip install \"p3p[plot]\")")
    mp.add_argument("--json", action="store_true", help="JSON output: the grid and its counts")
    mp.add_argument("--npy", help="write the counts as .npy (rows: y, columns: x; -1 = infinitely many)")
    _where_options(mp, "rows")
    rp = sub.add_parser("reproduce", help="regenerate and judge both papers' checkable claims", epilog=EXAMPLES["reproduce"],
                        formatter_class=fmt)
    rp.add_argument("--out", default="reproduce", help="output directory (default ./reproduce)")
    rp.add_argument("--quick", action="store_true", help="smaller samples, for a first look (its time: docs/benchmarks.md)")
    rp.add_argument("--only", help="only the claims whose id starts with this")
    sw = sub.add_parser("sweep", help="how often 0..4 poses: a certified Monte-Carlo sweep", epilog=EXAMPLES["sweep"],
                        formatter_class=fmt)
    sw.add_argument("--n", type=_count_arg, default=10**6, help="samples per field of view (1000000, 10**6, 1e6; default 10**6)")
    sw.add_argument("--fov", type=float, nargs="+", default=[60.0], help="field(s) of view in degrees (default 60)")
    sw.add_argument("--depth", type=float, nargs=2, default=[1.0, 10.0], metavar=("MIN", "MAX"), help="depth range (default 1 10)")
    sw.add_argument("--layout", default="random", help="'random' (default) or a degenerate layout of p3p.scenes")
    sw.add_argument("--delta", type=float, default=0.0, help="the layout's perturbation δ (relative)")
    sw.add_argument("--seed", type=int, default=0, help="seed (default 0): equal seeds give equal aggregates")
    sw.add_argument("--chunk", type=_count_arg, default=10**6, help="samples per task (default 10**6)")
    _where_options(sw, "chunks")
    sw.add_argument("--json", action="store_true", help="JSON output")
    sw.add_argument("--plot", help="with several --fov: the count distribution against the field of view, as PNG")
    sw.add_argument("--noise", type=float, nargs="+", help="bearing noise(s) σ: the share of scenes whose count is ambiguous "
                    "within σ (radians, or pixels with --focal); random scenes, local cores")
    sw.add_argument("--focal", type=float, help="with --noise: σ in pixels of a camera of this focal length (pixels)")
    dm = sub.add_parser("demo", help="classify the papers' examples and solve a random scene", epilog=EXAMPLES["demo"],
                        formatter_class=fmt)
    dm.add_argument("--plot", help="where to write the 3-D view of the random scene (default: the temporary directory)")
    return parser


def _reproduce(args) -> int:
    import time

    from p3p.papers.reproduce import reproduce

    t0 = time.perf_counter()
    out = Path(args.out)
    claims = reproduce(out, args.quick, args.only)
    print(f"{len(claims)} claims ({sum(not c.agrees for c in claims)} where the paper is not right) in "
          f"{time.perf_counter() - t0:.0f} s: {out / 'report.md'}, claims.json")
    return 0


def _classify(args) -> int:
    if args.file is not None:
        return _classify_instances(args.file, args.K, args.json)
    if args.json:
        print(json.dumps(classification_record(tuple(args.params)), indent=2))
    else:
        print(describe(tuple(args.params)))
    return 0


def _written_files(args) -> list[Path]:
    """The files a verb is told to write (figures, .npy), with the suffix they will be given;
    ValueError for a figure format matplotlib does not write."""
    out = []
    for name, suffix in (("out", ".png"), ("npy", ".npy"), ("plot", ".png")):
        value = getattr(args, name, None) if args.command != "reproduce" else None
        if value:
            out.append(_npy_path(value) if name == "npy" else _figure_path(value))
    return out


def _npy_path(value) -> Path:
    """Where np.save writes ``value``: with ".npy" appended unless it ends so."""
    path = Path(value)
    return path if path.suffix == ".npy" else path.with_name(path.name + ".npy")


def _figure_path(value) -> Path:
    path = Path(value)
    if not path.suffix:
        return path.with_suffix(".png")
    from p3p.plots import require_matplotlib

    plt = require_matplotlib()
    fig = plt.figure()
    formats = fig.canvas.get_supported_filetypes()
    plt.close(fig)
    if path.suffix[1:].lower() not in formats:
        raise ValueError(f"{path}: matplotlib writes {', '.join('.' + f for f in sorted(formats))}, not {path.suffix}")
    return path


def _check_sweep_options(parser, args) -> None:
    """The options that mean something only for random scenes, or only for a layout."""
    if args.layout == "random" and args.delta != 0:
        parser.error("--delta moves a degenerate layout's camera: give --layout too")
    if args.layout != "random" and (args.fov != [60.0] or args.depth != [1.0, 10.0]):
        parser.error(f"--fov and --depth draw random scenes; the layout {args.layout} has its own geometry")
    if not 0 <= args.delta < 1:
        parser.error(f"--delta is a relative perturbation in [0, 1), got {args.delta:g}")
    if args.noise and (args.layout != "random" or args.scheduler or args.cluster or args.resume):
        parser.error("--noise sweeps random scenes on this machine's cores (no --layout, Dask or --resume)")
    if args.noise and not all(s >= 0 and math.isfinite(s) for s in args.noise):
        parser.error("--noise must be finite and >= 0")
    if args.focal is not None and not (args.noise and args.focal > 0):
        parser.error("--focal (> 0) converts --noise from pixels")


VERBS = {"classify": _classify, "solve": _solve, "map": _map, "sweep": _sweep, "reproduce": _reproduce,
         "demo": lambda args: demo(getattr(args, "plot", None)) or 0}


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if (argv[:1] == ["classify"] and "--" not in argv and not any(a in ("-h", "--help") for a in argv[1:])
            and not any(a.startswith("--file") or a == "--K" for a in argv[1:])):
        # "--" so that negative values like -7/4 are not read as options: the options (they
        # start with "--"; a negative number with one "-") go before it.
        flags = [a for a in argv[1:] if a.startswith("--")]
        argv = ["classify", *flags, "--", *(a for a in argv[1:] if not a.startswith("--"))]
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command == "classify" and (args.file is None) == (len(args.params) != 5):
        parser.error("classify takes five parameters a b p q r, or --file with instances")
    if args.command == "solve" and args.camera and args.K is not None:
        parser.error("give the camera of pixels as --K or as --camera, not both")
    if args.command == "solve" and args.exact_fallback and not args.certify:
        parser.error("--exact-fallback decides critical certificates: give --certify too")
    if args.command == "classify" and args.K is not None and args.file is None:
        parser.error("--K gives the intrinsics of pixels in a --file: five parameters take none")
    if args.command == "sweep":
        _check_sweep_options(parser, args)
    try:
        written = _written_files(args)
    except (ValueError, ImportError) as err:
        parser.error(str(err))
    for path in written:  # where the results go, checked before the work
        if path.is_dir() or not path.parent.is_dir():
            parser.error(f"cannot write {path}: " + ("a folder" if path.is_dir() else f"no folder {path.parent}"))
    try:
        return VERBS[args.command or "demo"](args)
    except BrokenPipeError:  # the reader went away (p3p ... | head): stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except (ValueError, OSError, ImportError) as err:  # the library's errors: a bad value, a file, a missing extra
        msg = str(err).splitlines()[0] if str(err) else type(err).__name__
        print(f"p3p: error: {msg}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("p3p: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())

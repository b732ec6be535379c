"""``p3p reproduce``: both papers' checkable statements, regenerated and judged by the
exact computation, into one directory: ``report.md`` (per claim: source, statement, the
paper's value, ours, the verdict and the command that checks it), ``claims.json`` (a list
of ``{"id", "source", "statement", "paper", "ours", "agrees", "command"}``) and the
figures as PNG. The command is ``p3p reproduce [--out DIR] [--quick] [--only ID_PREFIX]``.
"""

from __future__ import annotations

import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Optional

from p3p.geometry import int_argument
from p3p.papers.claims import readable


__all__ = ["reproduce"]

SIZES = {  # quick: a first look; full: a few minutes (both timed in docs/benchmarks.md)
    True: dict(fig2_res=100, fig3a_trials=10, fig3a_sets=100, fig3b_n=200, thm41_samples=10, residual_n=100, sec34_n=4000, geometric_n=5000, criteria_n=2000, cassc_n=500, margin_n=150, zw_n=20, slice_n=2000, slice_scenes=200, noise_n=20000),
    False: dict(fig2_res=400, fig3a_trials=100, fig3a_sets=100, fig3b_n=1000, thm41_samples=50, residual_n=100, sec34_n=40000, geometric_n=50000, criteria_n=4000, cassc_n=2000, margin_n=10000, zw_n=300, slice_n=8000, slice_scenes=2000, noise_n=1000000),
}
_EXPERIMENTS = "p3p.papers.experiments."
# The longest steps start first, so that the side-by-side run ends soonest (their order in
# the report does not change).
_LONGEST_FIRST = ("Gao Theorem 4", "The certified stability margin", "Gao Section 5 (Lemma 8, Theorem 9, 5.1)",
                  "Gao Fig. 3a, 3b and S1-S3", "Gao Theorem 3", "Gao Theorems 5, 6 and (13)",
                  "Gao CASSC (Section 4): float rules, stable or critical", "Gao Fig. 2 / Section 3.4")  # by title


def _steps(z: dict, out: Path) -> list[tuple[tuple[str, ...], str, str, dict]]:
    """(the id prefixes a step produces, its title, its function, the function's arguments),
    in the report's order. Each function returns its claims (and a dict of details)."""
    return [
        (("zw2016.ex",), "Zhou & Wang examples", "zhou_wang_examples.example_claims", {}),
        (("zw2016.thm4.1",), "Zhou & Wang Theorem 4.1", "zhou_wang_examples.theorem_4_1_claims",
         {"samples": z["thm41_samples"]}),
        (("zw2016.case1", "zw2016.cor5", "zw2016.thm5", "zw2016.sec5", "zw2016.ex5.13.P"),
         "Zhou & Wang Section 5, statement by statement", "zw_criteria.run", {"n": z["zw_n"]}),
        (("gao2003.fig2",), "Gao Fig. 2 / Section 3.4", "fig2.run", {"res": z["fig2_res"], "out_dir": out, "jobs": 1}),
        (("gao2003.sec3.4", "gao2003.eq16", "gao2003.eq17"), "Gao Section 3.4 statements", "gao_section_3_4.run",
         {"n": z["sec34_n"]}),
        (("gao2003.eq15", "gao2003.eq17.component", "gao2003.eq16.one.complete", "gao2003.table2",
          "gao2003.fig2.likelihood.scenes", "gao2003.residual.cassc"),
         "Gao Section 3.4: (15), (16), (17), Table 2, Fig. 2's remarks; CASSC's residual", "gao_slice.run",
         {"n": z["slice_n"], "scenes": z["slice_scenes"]}),
        (("gao2003.appendix",), "Gao Appendix A: TS₁'s printed coefficients, term by term", "appendix_polys.run", {}),
        # Theorem 4's hypothesis is the slowest to sample: its own step, beside the others.
        (("gao2003.thm3",), "Gao Theorem 3", "gao_criteria.run", {"n": z["criteria_n"], "theorems": ("thm3",)}),
        (("gao2003.thm4",), "Gao Theorem 4", "gao_criteria.run", {"n": z["criteria_n"], "theorems": ("thm4",)}),
        (("gao2003.thm5", "gao2003.thm6", "gao2003.eq13"), "Gao Theorems 5, 6 and (13)", "gao_criteria.run",
         {"n": z["criteria_n"], "theorems": ("thm5", "thm6", "eq13")}),
        (("gao2003.thm9", "gao2003.lemma8", "gao2003.sec5"), "Gao Section 5 (Lemma 8, Theorem 9, 5.1)", "geometric.run",
         {"n": z["geometric_n"]}),
        (("gao2003.fig3", "gao2003.S"), "Gao Fig. 3a, 3b and S1-S3", "fig3.run",
         {"trials": z["fig3a_trials"], "per_trial": z["fig3a_sets"], "n3b": z["fig3b_n"], "out_dir": out}),
        (("gao2003.residual", "gao2003.timing"), "Gao residual and timing", "residual_timing.run", {"n": z["residual_n"]}),
        (("gao2003.cassc", "gao2003.S1.", "gao2003.S2.", "gao2003.S3."),
         "Gao CASSC (Section 4): float rules, stable or critical", "cassc.run", {"n": z["cassc_n"]}),
        (("p3p.margin",), "The certified stability margin", "stability_margin.run", {"n": z["margin_n"]}),
        (("p3p.noise",), "Certified under noise: how often noise can change the count", "noise_sweep.run",
         {"n": z["noise_n"], "out_dir": out}),
    ]


def run_step(function: str, kwargs: dict) -> tuple[list, dict, float]:
    """One step in this process: (its claims, its details, its wall time)."""
    import importlib

    module, name = function.rsplit(".", 1)
    t0 = time.perf_counter()
    result = getattr(importlib.import_module(_EXPERIMENTS + module), name)(**kwargs)
    claims, detail = result if isinstance(result, tuple) else (result, {})
    return claims, detail, time.perf_counter() - t0


def reproduce(out: Path, quick: bool = False, only: Optional[str] = None, log=None, jobs: Optional[int] = None) -> list:
    """Every claim of both papers judged, into ``out``; progress lines to ``log`` (default:
    stderr). The steps run side by side over ``jobs`` processes (default: all cores; 1: in
    this process, one after the other); the report is the same either way."""
    log = sys.stderr if log is None else log
    steps = _steps(SIZES[quick], out)
    if only is not None and not only:
        raise ValueError("--only takes a claim id prefix, e.g. gao2003.thm3 (leave it out for every claim)")
    if only and not any(p.startswith(only) or only.startswith(p) for prefixes, *_ in steps for p in prefixes):
        known = ", ".join(p for prefixes, *_ in steps for p in prefixes)
        raise ValueError(f"no claim id starts with {only!r} (the ids start with {known})")
    if out.exists() and not out.is_dir():
        raise ValueError(f"--out {out}: a file, not a folder")
    out.mkdir(parents=True, exist_ok=True)
    chosen = [st for st in steps if not only or any(p.startswith(only) or only.startswith(p) for p in st[0])]
    jobs = min(len(chosen), os.cpu_count() or 1) if jobs is None else int_argument("jobs", jobs, 1, 1024)
    results: dict[int, tuple] = {}

    def finished(k: int, result: tuple) -> None:
        results[k] = result
        cs, _, seconds = result
        print(f"{chosen[k][1]}: {len(cs)} claims, {sum(not c.agrees for c in cs)} disagree ({seconds:.1f} s)", file=log)

    if jobs <= 1:
        for k, (_, _, function, kwargs) in enumerate(chosen):
            finished(k, run_step(function, kwargs))
    else:
        pool = ProcessPoolExecutor(max_workers=jobs)
        try:
            order = sorted(range(len(chosen)), key=lambda k: _LONGEST_FIRST.index(chosen[k][1])
                           if chosen[k][1] in _LONGEST_FIRST else len(_LONGEST_FIRST))
            futures = {pool.submit(run_step, chosen[k][2], chosen[k][3]): k for k in order}
            for future in as_completed(futures):
                finished(futures[future], future.result())
        finally:  # a failed step ends the run at once: the steps not started are cancelled
            pool.shutdown(wait=True, cancel_futures=True)
    claims, details = [], {}
    for k, (_, title, _, _) in enumerate(chosen):
        cs, detail, _ = results[k]
        claims += [c for c in cs if not only or c.id.startswith(only)]
        details[title] = detail
    if not claims:
        raise ValueError(f"no claim id starts with {only!r}; the ids of that part of the report start with "
                         + ", ".join(sorted({c.id.rsplit('.', 1)[0] for k in results for c in results[k][0]})[:12]))
    (out / "claims.json").write_text(json.dumps([c.to_json() for c in claims], indent=1, default=str))
    (out / "details.json").write_text(json.dumps(details, indent=1, default=str))
    (out / "report.md").write_text(_report(claims, details, quick))
    return claims


_CELL_LIMIT = 400  # characters of a report cell; claims.json holds every value whole

CAPTIONS = {
    "gao2003_fig2.png": "Gao et al.'s Fig. 2 slice (a = b = 1, r = q) with exact counts; pale where no real camera has "
                        "the parameters; crosses where Section 3.4's regions give another count.",
    "gao2003_fig2_regions.png": "The same slice with each region of Section 3.4 labelled by its exact count and the "
                                "component(s), (16) or (17), that supply its solutions, beside Table 2 as printed.",
    "gao2003_fig3a.png": "Fig. 3a with exact counts: the paper's relative sets error over the trials (left) and the share "
                         "of noisy copies the certified margin proves unchanged (right).",
    "gao2003_fig3b.png": "Fig. 3b with exact counts: the share of noisy copies of S1, S2, S3 whose count changes, with "
                         "95% Wilson intervals.",
    "gao2003_counts.png": "The exact counts of Fig. 3a's random parameter sets, split by whether a real camera has the "
                          "parameters (log scale).",
}


def _cell(v) -> str:
    if v is None:
        return "—"
    text = readable(v)
    if len(text) > _CELL_LIMIT:
        text = text[:_CELL_LIMIT].rsplit(" ", 1)[0] + " … (whole in claims.json)"
    return text.replace("|", "\\|").replace("\n", " ")


def _report(claims, details, quick: bool) -> str:
    lines = [
        "# Reproduction of the seed papers' claims",
        "",
        f"Generated by `p3p reproduce{' --quick' if quick else ''}`. Every value under *ours* is exact (the oracle on",
        "rational values) or measured as stated; where a claim does not hold, docs/errata.md has the evidence.",
        "",
        f"{len(claims)} claims, {sum(c.agrees for c in claims)} agree, {sum(not c.agrees for c in claims)} do not.",
        "",
        "| id | source | statement | paper | ours | agrees | check |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for c in claims:
        verdict = "yes" if c.agrees else "**no** (docs/errata.md)"
        lines.append(f"| {c.id} | {c.source} | {_cell(c.statement)} | {_cell(c.paper)} | {_cell(c.ours)} | {verdict} | `{c.command}` |")
    figures = [f for d in details.values() for f in ([d["figure"]] if "figure" in d else []) + d.get("figures", [])]
    if figures:
        lines += ["", "## Figures", ""]
        for f in figures:
            lines += [f"![{f}]({f})", "", f"*{CAPTIONS.get(f, f)}*", ""]
    return "\n".join(lines) + "\n"

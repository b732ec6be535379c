"""``p3p.exact.classification``: one answer type for every exact classification method.

``method="cgs"`` decides the instance by the comprehensive Gröbner system
(:mod:`p3p.exact.cgs`: its branch, Theorem 4.1's complex count, and the revised sign lists
of the discriminant sequences that gave the count); ``method="gao"`` by Gao et al.'s
components and formula (7) (:mod:`p3p.exact.gao`: also the paper's component and
triangular set); ``method="oracle"`` by exact conic intersection (:mod:`p3p.exact.oracle`),
which also covers coplanar cameras. All fill the same :class:`Classification`, so their
answers can be compared field by field.

>>> c = classify({"a": 1, "b": 1, "p": "3/2", "q": "3/2", "r": "4/3"})
>>> c.count, c.multiplicities, c.complex_count, c.branch
(4, [1, 1, 1, 1], 4, 8)
>>> classify((1, 1, "3/2", "3/2", "4/3"), method="oracle").count
4
>>> g = classify((1, 1, "3/2", "3/2", "4/3"), method="gao")
>>> g.count, g.component, g.triangular_set
(4, 1, 1)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np

from p3p.exact import cgs, gao
from p3p.exact.oracle import count_physical_solutions
from p3p.exact.system import Params, rational_rows
from p3p.exact.poses import params_of_instance

__all__ = ["Classification", "classify", "classification_record", "METHODS"]

METHODS = ("cgs", "gao", "oracle")


@dataclass
class Classification:
    """The exact classification of one instance.

    ``count``: distinct physical solutions (x > 0, y > 0; None if infinitely many);
    ``multiplicities``: one per physical solution, largest first; ``complex_count``: all
    complex solutions with multiplicity; ``branch``: Zhou–Wang's branch number (1–13) or
    ``"no complex solution"`` / ``"outside S"``; ``cgs_branch``: ours, the same number (see
    :func:`p3p.exact.cgs.branches`); ``sign_lists``: the revised sign lists the count was read
    from (cgs method); ``shape``: which Sec. 5 case decided it.
    """

    params: Params
    method: str
    count: int | None
    multiplicities: list[int]
    complex_count: int | None
    branch: int | str
    cgs_branch: int | None = None
    shape: str | None = None
    sign_lists: dict[str, list[int]] = field(default_factory=dict)
    component: int | None = None
    triangular_set: int | None = None
    gao_steps: list[dict] = field(default_factory=list)

    @cached_property
    def margin(self):
        """The certified stability margin (:func:`p3p.exact.margin.stability_margin`): a
        rational ρ such that every point within max-norm distance ρ has this count, 0 on the
        border (``margin.reason`` says which). Computed on first access (a few ms)."""
        from p3p.exact.margin import stability_margin

        return stability_margin(self.params)

    @property
    def geometric(self) -> bool:
        """Whether a real camera and triangle have these parameters (``params.is_geometric``):
        where not, ``count`` is the algebraic count of the system, which no camera realises."""
        return self.params.is_geometric

    @property
    def critical(self) -> bool:
        """Whether the count can change arbitrarily close: ``margin.rho == 0``."""
        return self.margin.rho == 0


def _params_of(obj: Any) -> Params:
    if isinstance(obj, tuple) and len(obj) == 2 and all(np.shape(o) == (3, 3) for o in obj):
        try:
            return params_of_instance(rational_rows(obj[0], "bearings"), rational_rows(obj[1], "points"))
        except ValueError as err:
            if "not a rational square" not in str(err):
                raise
            raise ValueError(
                "classify needs rational parameters, and float unit bearings have irrational cosines "
                f"({err}). For such an instance p3p.exact_pose_count(bearings, points) gives its exact count, "
                "p3p.certify(bearings, points) the certified one; classify takes exactly unit rational bearings "
                "or the parameters (a, b, p, q, r)") from None
    # The one parser: out-of-range values raise ValueError naming the argument. An explicit
    # Params.unchecked(...) (an algebraic point outside the geometric range) passes as is.
    return Params.of(obj)


def classify(params_or_instance: Any, method: str = "cgs") -> Classification:
    """Classify ``params_or_instance`` exactly.

    Accepts a :class:`~p3p.exact.system.Params`, a mapping with keys a, b, p, q, r, five
    numbers (floats are taken at their exact binary value), or ``(bearings, points)``
    ((3, 3) arrays whose cosines are rational, e.g. exactly unit rational bearings).
    ``method``: ``"cgs"`` (Zhou & Wang's method; ValueError outside their set S, i.e. for
    a coplanar camera), ``"gao"`` (Gao et al.'s; the same domain) or ``"oracle"``.
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    prm = _params_of(params_or_instance)
    located = cgs.locate(prm)
    branch = located.zhou_wang if isinstance(located, cgs.Branch) else located
    if method == "oracle":
        res = count_physical_solutions(prm)
        return Classification(
            params=prm,
            method=method,
            count=res.count,
            multiplicities=sorted(res.multiplicities, reverse=True),
            complex_count=res.complex_count,
            branch=branch,
            cgs_branch=located.index if isinstance(located, cgs.Branch) else None,
        )
    if branch == cgs.OUTSIDE_S:
        raise ValueError(
            "the instance is outside Zhou & Wang's parameter set S (a coplanar camera): "
            "use method='oracle'"
        )
    if branch == cgs.NO_SOLUTION:
        return Classification(prm, method, 0, [], 0, branch)
    if method == "gao":
        res = gao.count_in_branch(prm.as_tuple(), located)
        return Classification(
            params=prm,
            method=method,
            count=res.count,
            multiplicities=res.multiplicities,
            complex_count=res.complex_count,
            branch=branch,
            cgs_branch=located.index,
            component=res.component.component,
            triangular_set=res.component.triangular_set,
            gao_steps=res.steps,
        )
    res = cgs.cgs_count(prm)
    return Classification(
        params=prm,
        method=method,
        count=res.count,
        multiplicities=res.multiplicities,
        complex_count=res.branch.complex_count,
        branch=branch,
        cgs_branch=res.branch.index,
        shape=res.shape,
        sign_lists=res.sign_lists,
    )


def _signs(values) -> str:
    return "".join("+" if v > 0 else "-" if v < 0 else "0" for v in values)


def classification_record(params: Any) -> dict:
    """Everything known exactly of a parameter point, computed once, as one JSON-ready
    object (rationals as strings, beside floats where a number is wanted): the oracle's
    counts and solutions; off a coplanar camera the CGS branch and its sign lists; on a
    branch, Gao's component and count and the certified stability margin. What
    ``p3p classify`` prints."""
    res = count_physical_solutions(params)
    rec: dict = {
        "params": {k: str(getattr(res.params, k)) for k in "abpqr"},
        "count": res.count,
        "complex_count": res.complex_count,
        "real_count": res.real_count,
        "coplanar": bool(res.coplanar),
        "geometric": bool(res.geometric),
    }
    if not res.geometric:
        rec["not_geometric_because"] = res.params.not_geometric_because
    if res.count is None:
        rec["common_line"] = str(res.common_line.to_mpoly())
    if not res.coplanar:
        c = classify(res.params, method="cgs")
        rec["zhou_wang_branch"] = c.branch
        if isinstance(c.branch, int):
            rec["cgs_branch"], rec["shape"], rec["cgs_count"] = c.cgs_branch, c.shape, c.count
            rec["sign_lists"] = {k: _signs(v) for k, v in c.sign_lists.items()}
            g = classify(res.params, method="gao")
            rec["gao_component"], rec["gao_triangular_set"] = g.component, g.triangular_set
            rec["gao_sets"], rec["gao_count"] = [str(st["set"]) for st in g.gao_steps], g.count
            m = g.margin
            rec["margin"] = {"rho": str(m.rho), "rho_float": float(m.rho), "stable": m.rho > 0, "reason": m.reason}
    rec["solutions"] = []
    for sol in res.solutions:
        x, y = sol.approx()
        rec["solutions"].append({"x": x, "y": y, "multiplicity": sol.multiplicity})
    return rec

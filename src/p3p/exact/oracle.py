"""The exact oracle: how many physical solutions a P3P instance has, decided exactly.

``count_physical_solutions(params)`` intersects the conics ``p1 = p2 = 0`` over Q
(:mod:`p3p.exact.conics`), then decides ``x > 0`` and ``y > 0`` at every real
intersection by exact sign determination at real algebraic numbers
(:mod:`p3p.exact.algebraic`). No float enters a decision. It is the ground truth
every other part of p3p is measured against.

>>> res = count_physical_solutions({"a": 1, "b": 2, "p": "7/5", "q": "1/2", "r": "1/2"})
>>> res.count, res.complex_count, [s.multiplicity for s in res.solutions]
(2, 4, [1, 1])
>>> [round(v, 6) for v in res.solutions[0].approx()]
[0.564354, 0.609671]
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from flint import arb, ctx, fmpq

from p3p.exact.conics import Conic, ConicIntersection, RealPoint, intersect_conics, line_meets_open_quadrant
from p3p.exact.system import Params, p3p_conics

__all__ = ["PhysicalSolution", "OracleResult", "count_physical_solutions", "physical_solutions_of"]


def _arb_bounds(v: arb, bits: int) -> tuple[fmpq, fmpq]:
    """Exact rational endpoints of the ball ``v`` (rounded outwards at ``bits + 32`` bits)."""
    with ctx.workprec(bits + 32):
        lo_man, lo_exp = v.lower().man_exp()
        hi_man, hi_exp = v.upper().man_exp()
    return fmpq(lo_man) * fmpq(2) ** int(lo_exp), fmpq(hi_man) * fmpq(2) ** int(hi_exp)


@dataclass
class PhysicalSolution:
    """One distinct solution with ``x > 0``, ``y > 0``; ``multiplicity`` 2 means tangent."""

    point: RealPoint
    multiplicity: int

    def box(self, bits: int = 53) -> tuple[tuple[fmpq, fmpq], tuple[fmpq, fmpq]]:
        """Exact rational bounds ``((x_lo, x_hi), (y_lo, y_hi))`` of width below ``2**(1-bits)``."""
        bx, by = self.point.refine(bits)
        return _arb_bounds(bx, bits), _arb_bounds(by, bits)

    def approx(self) -> tuple[float, float]:
        """``(x, y)`` rounded to floats (correct to about 1e-16 relative)."""
        bx, by = self.point.refine(60)
        return float(bx.mid()), float(by.mid())

    def __repr__(self) -> str:
        x, y = self.approx()
        return f"PhysicalSolution(x~{x:.15g}, y~{y:.15g}, multiplicity={self.multiplicity})"


@dataclass
class OracleResult:
    """The exact answer for one instance.

    ``count``: distinct physical solutions (x > 0, y > 0); None when there are
    infinitely many. ``complex_count``: all complex solutions of p1 = p2 = 0 counted
    with multiplicity (None when the solution set is infinite). ``real_count``:
    distinct real solutions of any sign. ``coplanar``: the camera lies in the plane
    ABC (the instance is still solved and counted). ``infinite``: p1 and p2 share a
    line; ``common_line`` then holds it and ``count`` is None iff that line meets
    the open positive quadrant. ``geometric``: whether a real camera and triangle have these
    parameters (:attr:`~p3p.exact.system.Params.is_geometric`); where not, ``count`` is the
    algebraic count of the system and no camera realises it.
    """

    params: Params
    count: int | None
    solutions: list[PhysicalSolution]
    complex_count: int | None
    real_count: int
    coplanar: bool
    infinite: bool = False
    common_line: Conic | None = None
    intersection: ConicIntersection | None = field(default=None, repr=False)

    @property
    def multiplicities(self) -> list[int]:
        return [s.multiplicity for s in self.solutions]

    @property
    def geometric(self) -> bool:
        """Whether a real camera and triangle have these parameters (``params.is_geometric``)."""
        return self.params.is_geometric

    def separate_boxes(self, bits: int = 53) -> list[tuple[tuple[fmpq, fmpq], tuple[fmpq, fmpq]]]:
        """Boxes of all solutions, refined until pairwise disjoint (so each isolates its solution)."""
        while True:
            boxes = [s.box(bits) for s in self.solutions]
            if all(
                i >= j or bi[0][1] < bj[0][0] or bj[0][1] < bi[0][0] or bi[1][1] < bj[1][0] or bj[1][1] < bi[1][0]
                for i, bi in enumerate(boxes)
                for j, bj in enumerate(boxes)
            ):
                return boxes
            bits += 8


def physical_solutions_of(intersection: ConicIntersection) -> tuple[list[PhysicalSolution], int]:
    """The real intersection points with ``x > 0`` and ``y > 0``, and the number of real points."""
    real = intersection.real_points()
    physical = [PhysicalSolution(pt, pt.multiplicity) for pt in real if pt.sign_x() > 0 and pt.sign_y() > 0]
    return physical, len(real)


def count_physical_solutions(params: Any, eliminate: str = "y") -> OracleResult:
    """Exact number of physical solutions of the P3P instance ``params``.

    ``params``: a :class:`~p3p.exact.system.Params`, a mapping with keys a, b, p, q, r,
    or a sequence of five numbers (int, Fraction, str, fmpq or float; floats are taken
    at their exact binary value). Raises ValueError for a <= 0, b <= 0, |p|, |q| or
    |r| > 2 or non-finite values, TypeError for values that are not numbers.

    ``eliminate``: which unknown the resultant eliminates, ``"y"`` (default) or
    ``"x"``. The answers agree; the second route exists to cross-check the first.
    """
    prm = Params.of(params)
    p1, p2 = p3p_conics(prm)
    if eliminate == "y":
        inter = intersect_conics(p1, p2)
    elif eliminate == "x":
        inter = intersect_conics(p1.swapped(), p2.swapped()).swapped()
    else:
        raise ValueError(f"eliminate must be 'x' or 'y', got {eliminate!r}")
    solutions, real_count = physical_solutions_of(inter)
    count: int | None = len(solutions)
    if inter.infinite and line_meets_open_quadrant(inter.common_line):
        count = None
    return OracleResult(
        params=prm,
        count=count,
        solutions=solutions,
        complex_count=inter.complex_count,
        real_count=real_count,
        coplanar=prm.is_coplanar,
        infinite=inter.infinite,
        common_line=inter.common_line,
        intersection=inter,
    )

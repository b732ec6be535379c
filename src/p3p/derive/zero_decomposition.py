"""A zero decomposition of the P3P system into triangular sets, from the derived CGS.

Gao et al. 2003 decompose ``Zero(p1, p2)`` by Wu–Ritt's method, with all seven
quantities as variables ordered ``p ≺ q ≺ r ≺ b ≺ a ≺ x ≺ y``, into
``∪ Zero(TS_k / T_k)``: each ``TS_k`` a triangular set (one polynomial per class, rising
in that order) and ``T_k`` the polynomials that must not vanish. We derive such a
decomposition (on ``a·b·(p²+q²+r²−pqr−4) ≠ 0``) from the CGS instead of by pseudo-division,
because the CGS already says where each lex basis ``{f(x), g(x, y), ...}`` is valid:

* the parameter part of a branch is an irreducible variety minus a hypersurface; its
  lex Gröbner basis in ``a ≻ b ≻ r ≻ q ≻ p`` holds a triangular set CS (the member of
  lowest degree in each class) with ``sat(CS, I) = P`` (checked), so
  ``Zero(P) \\ Zero(N) = Zero(CS / I·N) ∪ (Zero(P + I_j) \\ Zero(N))``, and the second
  part is decomposed again (lower dimension, so this ends);
* the unknown part is the branch basis when it has two members (``f(x)`` and ``g`` of
  degree 1 or 2 in y, initials ``lc(f)`` and ``lc_y(g)`` in the parameters); a basis
  ``{g(y²), c(x)·y + h₀(x), f(x)}`` (``c = b(rx − p)``) gives two triangular sets,
  ``{f, c y + h₀} / c`` and ``{r x − p, g}`` on the parameters where ``f(p/r) = h₀(p/r) = 0``
  — Gao's pair TS₁₀ / TS₁₁ for the same situation.

Each component records the CGS branch it came from (and so Zhou–Wang's number).
"""

from __future__ import annotations

import itertools
import json
import time
from pathlib import Path

from flint import fmpq_mpoly_ctx

from p3p.derive.ksw import normalized, sort_key
from p3p.derive.singular import Singular
from p3p.exact.polytext import parse, to_text

__all__ = ["ORDER", "decompose", "write_decomposition", "FILENAME"]

ORDER = ("p", "q", "r", "b", "a", "x", "y")  # Gao's order, lowest first
_PAR_HIGH_FIRST = ("a", "b", "r", "q", "p")
FILENAME = "p3p_zero_decomposition.json"


def _class(poly, names: tuple[str, ...]) -> int:
    """Index in ORDER of the highest variable of ``poly`` (-1 for a constant)."""
    degs = poly.degrees()
    used = [ORDER.index(n) for n, d in zip(names, degs) if d > 0]
    return max(used, default=-1)


def _degree_in(poly, names, var: str) -> int:
    return int(poly.degrees()[names.index(var)])


def _initial(poly, names, var: str):
    """Leading coefficient of ``poly`` in ``var``."""
    i = names.index(var)
    d = int(poly.degrees()[i])
    ctx = poly.context()
    return ctx.from_dict(
        {tuple(0 if k == i else e for k, e in enumerate(m)): c for m, c in zip(poly.monoms(), poly.coeffs()) if m[i] == d}
    )


class _Decomposer:
    def __init__(self, s: Singular):
        self.s = s
        self.par = fmpq_mpoly_ctx.get(("a", "b", "p", "q", "r"), "degrevlex")
        self.names = self.par.names()
        self.components: list[dict] = []
        self.checks = 0

    def lex_basis(self, P: list[str]) -> list:
        out = self.s.groebner(P, list(_PAR_HIGH_FIRST), "lp")
        return [normalized(parse(t, self.par)) for t in out]

    def candidates(self, P: list[str]) -> list[list]:
        """Members of the lex basis of the prime P per class, lowest degree (then size) first."""
        by_class: dict[int, list] = {}
        for g in self.lex_basis(P):
            by_class.setdefault(_class(g, self.names), []).append(g)
        return [
            sorted(by_class[cls], key=lambda g, v=ORDER[cls]: (_degree_in(g, self.names, v), sort_key(g)))
            for cls in sorted(by_class)
        ]

    def saturates_to(self, chain: list, initials: list, P: list[str]) -> bool:
        self.checks += 1
        prod = "*".join(f"({to_text(i)})" for i in initials) or "1"
        return self.s.saturation_equals([to_text(c) for c in chain], prod, P, list(_PAR_HIGH_FIRST))

    def parameter_pieces(self, E: list[str], N: list[str]):
        """``Zero(E) \\ Zero(N)`` as disjoint pieces ``(chain, nonzero)`` (both lists of polys)."""
        for P in self.s.components(E, N, list(self.names)):
            # One member per class; the first choice (in candidate order) whose saturation by
            # its initials is P itself, so that Zero(CS / I) holds exactly the generic points.
            for chain in itertools.islice(itertools.product(*self.candidates(P)), 200):
                chain = list(chain)
                initials = self.initials(chain, N)
                if self.saturates_to(chain, initials, P):
                    break
            else:
                raise AssertionError(f"no triangular subset of the lex basis of {P} saturates to it")
            yield chain, [parse(n, self.par) for n in N] + initials
            for j, ini in enumerate(initials):
                sub_N = N + [to_text(i) for i in initials[:j]]
                yield from self.parameter_pieces(P + [to_text(ini)], sub_N)

    def initials(self, chain: list, N: list[str]) -> list:
        out = []
        for c in chain:
            ini = _initial(c, self.names, ORDER[_class(c, self.names)])
            if not ini.is_constant():
                for fac, _ in ini.factor()[1]:
                    fac = normalized(fac)
                    if all(fac != o for o in out) and to_text(fac) not in N:
                        out.append(fac)
        return out

    def add(self, branch: dict, chain, nonzero, unknowns: list[str], unknown_nonzero: list[str], kind: str):
        self.components.append(
            {
                "index": len(self.components) + 1,
                "cgs_branch": branch["index"],
                "zhou_wang": branch["zhou_wang"],
                "kind": kind,
                "parameter_chain": [to_text(c) for c in chain],
                "unknown_chain": unknowns,
                "nonzero": sorted({to_text(n) for n in nonzero} | set(unknown_nonzero), key=lambda t: (len(t), t)),
            }
        )

    def branch(self, br: dict, full) -> None:
        G = [parse(t, full) for t in br["G"]]
        fx = [g for g in G if g.degrees()[0] == 0]
        withy = sorted((g for g in G if g.degrees()[0] > 0), key=lambda g: int(g.degrees()[0]))
        f = fx[0]
        if len(withy) == 1:  # {f(x), g(x, y)}: already triangular
            for chain, nonzero in self.parameter_pieces(br["E"], br["N"]):
                self.add(br, chain, nonzero, [to_text(f), to_text(withy[0])], [], "basis")
            return
        h, g = withy  # h = c(x) y + h0(x) (degree 1 in y), g of degree 2 in y
        c = _initial(h, full.names(), "y")
        for chain, nonzero in self.parameter_pieces(br["E"], br["N"]):
            self.add(br, chain, nonzero, [to_text(f), to_text(h)], [to_text(normalized(c))], "c(x) != 0")
        # c(x) = 0: x = x0 = p/r, where f(x0) = h0(x0) = 0 are conditions on the parameters.
        cfac = [normalized(fac) for fac, _ in c.factor()[1] if fac.degrees()[1] > 0]
        (line,) = cfac  # b (r x - p): the factor of c that holds x
        conds = []
        for poly in (f, h):
            at = self._at_root(poly, line, full)
            if not at.is_zero():
                conds.append(to_text(at))
        E = list(br["E"]) + conds
        for chain, nonzero in self.parameter_pieces(E, br["N"]):
            self.add(br, chain, nonzero, [to_text(line), to_text(g)], [], "c(x) = 0")

    def _at_root(self, poly, line, full):
        """``poly`` with x replaced by the root of ``line = l1 x + l0``, times ``l1^deg``."""
        names = full.names()
        l1 = _initial(line, names, "x")
        l0 = line - l1 * full.gens()[1]
        d = int(poly.degrees()[1])
        acc = full.constant(0)
        for m, cf in zip(poly.monoms(), poly.coeffs()):
            ex = int(m[1])
            rest = full.from_dict({(m[0], 0) + tuple(m[2:]): cf})
            acc += rest * (-l0) ** ex * l1 ** (d - ex)
        return normalized(parse(to_text(acc), self.par)) if not acc.is_zero() else acc


def decompose(cgs_data: dict, engine: Singular | None = None) -> tuple[dict, dict]:
    """The zero decomposition as JSON-ready data, and run statistics."""
    own = engine is None
    s = engine or Singular()
    try:
        start = time.perf_counter()
        d = _Decomposer(s)
        full = fmpq_mpoly_ctx.get(("y", "x", "a", "b", "p", "q", "r"), "lex")
        for br in cgs_data["branches"]:
            d.branch(br, full)
        data = {
            "order": "p < q < r < b < a < x < y (Gao et al. 2003); parameters in lex a > b > r > q > p",
            "system": cgs_data["system"],
            "nonzero": cgs_data["nonzero"],
            "components": d.components,
        }
        return data, {"seconds": time.perf_counter() - start, "saturation_checks": d.checks}
    finally:
        if own:
            s.close()


def write_decomposition(data: dict, out_dir: Path) -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / FILENAME
    path.write_text(json.dumps(data, indent=1) + "\n")
    return path

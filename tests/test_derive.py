"""derive/: the KSW engine on Singular, the committed CGS data, and other parametric systems.

These tests need Singular (the ``derive`` extra, which the README's test command installs);
without it they are skipped with the reason.
"""

from __future__ import annotations

import json
import random

import pytest
from flint import fmpq, fmpq_mpoly_ctx

from p3p.derive.singular import Singular, SingularError, find_singular
from p3p.exact import cgs
from p3p.exact.polytext import parse, to_text
from p3p.exact.system import P1_TEXT, P2_TEXT, Params

try:
    find_singular()
except SingularError as exc:  # pragma: no cover - depends on the environment
    pytest.skip(str(exc), allow_module_level=True)

from p3p.derive.families import FAMILIES, derive_family, family_system  # noqa: E402
from p3p.derive.ksw import comprehensive_groebner_system, sampling_recipe  # noqa: E402
from p3p.derive.p3p_cgs import FILENAME, derive_cgs, write_cgs  # noqa: E402


@pytest.fixture(scope="module")
def singular():
    with Singular() as s:
        yield s


def test_singular_process_reports_errors(singular):
    assert singular.groebner(["a^2-1", "a-1"], ["a"], "dp") == ["a-1"]
    assert singular.groebner(["a", "a-1"], ["a"], "dp") == ["1"]
    with pytest.raises(SingularError, match="not defined"):
        singular.groebner(["a+zz"], ["a"], "dp")
    assert singular.groebner(["a^2-1", "a-1"], ["a"], "dp") == ["a-1"]  # a fresh process answers


def test_singular_request_that_never_completes_is_killed():
    import time

    with Singular(timeout=3) as s:
        for script in ("ring R = 0, (x), dp; int k; for (k = 1; k < 3; k++) { print(k);", 'print("abc);'):
            start = time.monotonic()
            with pytest.raises(SingularError, match="did not finish within 3 s"):
                s.run(script)
            assert time.monotonic() - start < 10
        assert s.groebner(["x^2-1"], ["x"], "dp") == ["x^2-1"]


def test_singular_close_ends_the_process():
    import os

    s = Singular()
    s.groebner(["x"], ["x"], "dp")
    pid = s.pid
    s.close()
    assert s.pid is None
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)


def test_rederivation_gives_the_committed_file_byte_for_byte(tmp_path, singular):
    data, stats = derive_cgs(singular)
    path = write_cgs(data, tmp_path)
    assert path.read_bytes() == cgs.DATA.read_bytes()
    assert path.name == FILENAME
    assert stats["seconds"] < 120  # measured ~3 s; grobcov's cgsdr did not finish in 40 min


def test_zhou_wang_example_3_4():
    # F1 = {x^2 - y^2, a b^2 x^2 - b^2 x y^2, y^2 - a x + 1}, lex x > y (the paper's example):
    # no solution for b != 0; four for b = 0, a != 0; four for a = b = 0.
    out = comprehensive_groebner_system(
        ["x^2-y^2", "a*b^2*x^2-b^2*x*y^2", "y^2-a*x+1"], ("x", "y"), ("a", "b")
    )
    got = sorted((tuple(to_text(e) for e in br.E), br.complex_count) for br in out.branches)
    assert got == [(("a", "b"), 4), (("b",), 4)]
    assert any(not e.nonzero_any and not e.E or e.nonzero_any for e in out.empty)
    (generic,) = [br for br in out.branches if len(br.E) == 1]
    assert [to_text(n) for n in generic.N] == ["a"]


def _reduced_at(polys_text: list[str], params: dict[str, str], s: Singular, minpoly: str | None = None) -> list[str]:
    """Reduced lex (y > x) basis of the polynomials at the parameter values, in Singular."""
    ring = "ring R = (0,s), (y,x), lp;" if minpoly else "ring R = 0, (y,x), lp;"
    subs = ";".join(f"poly {k} = {v}" for k, v in params.items())
    script = (
        f"{ring} short = 0; {'minpoly = ' + minpoly + ';' if minpoly else ''} {subs};\n"
        f"ideal I = {','.join(polys_text)}; ideal G = std(I); G = simplify(G, 1);\n"
        "int k; for (k = 1; k <= size(G); k++) { print(string(G[k])); }"
    )
    return sorted(ln.strip() for ln in s.run(script) if ln.strip())


def _in_branch_over_field(br, params: dict[str, str], minpoly: str, s: Singular) -> bool:
    """Whether the point of Q(s)^5 satisfies the branch's E and N (exact, in Singular)."""
    subs = ";".join(f"poly {k} = {v}" for k, v in params.items())
    checks = [f"print(string(({to_text(e)}) == 0));" for e in br.E] + [f"print(string(({to_text(n)}) != 0));" for n in br.N]
    script = f"ring R = (0,s), (y,x), lp; short = 0; minpoly = {minpoly}; {subs};\n" + "\n".join(checks)
    return all(ln.strip() == "1" for ln in s.run(script) if ln.strip())


@pytest.mark.parametrize(
    "branch, minpoly, point",
    [
        # Zhou–Wang 9 (p = 0, a = b + 1, (b + 1) r^2 = 4b) at a = 2, b = 1, r = s, s^2 = 2.
        (9, "s^2-2", lambda q: {"a": "2", "b": "1", "p": "0", "q": q, "r": "s"}),
        # Zhou–Wang 2 (a = 3, b = 1, r^2 = 3, p r = q) has no rational point: r = s, s^2 = 3.
        (2, "s^2-3", lambda q: {"a": "3", "b": "1", "p": f"({q})*s/3", "q": q, "r": "s"}),
    ],
    ids=["zw9-sqrt2", "zw2-sqrt3"],
)
def test_branch_basis_at_irrational_points_over_a_number_field(branch, minpoly, point, singular):
    # Branches with no rational point near these are checked over Q(s) at 20 values of q.
    br = next(b for b in cgs.branches() if b.index == branch)
    rng = random.Random(branch)
    G = [to_text(g) for g in br.G]
    done = 0
    for _ in range(100):
        params = point(f"{rng.randint(-40, 40)}/{rng.randint(1, 9)}")
        if done == 20 or not _in_branch_over_field(br, params, minpoly, singular):
            continue
        assert _reduced_at(G, params, singular, minpoly) == _reduced_at([P1_TEXT, P2_TEXT], params, singular, minpoly)
        done += 1
    assert done == 20


def _family_point(br, params, recipe, rng):
    """A rational point of branch ``br`` of a family CGS, or None."""
    ctx = fmpq_mpoly_ctx.get(tuple(params), "degrevlex")
    point = {v: fmpq(rng.randint(-30, 30), rng.randint(1, 9)) for v in recipe["free"]}
    for v, rel in recipe["relations"].items():
        roots = cgs.rational_roots(parse(rel, ctx).subs({k: point[k] for k in recipe["free"]}), params.index(v))
        if not roots:
            return None
        point[v] = rng.choice(roots)
    if all(e.subs(point).is_zero() for e in br.E) and not any(n.subs(point).is_zero() for n in br.N):
        return point
    return None


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_the_engine_on_sub_families(family, singular):
    params = FAMILIES[family][1]
    system = family_system(family)
    out = derive_family(family, engine=singular)
    rng = random.Random(3)
    checked = 0
    for br in out.branches:
        if len(singular.components([to_text(e) for e in br.E], [to_text(n) for n in br.N], list(params))) != 1:
            continue
        recipe = sampling_recipe(br.E, params, singular)
        for _ in range(30):
            point = _family_point(br, params, recipe, rng)
            if point is None:
                continue
            text = {k: str(v) for k, v in point.items()}
            assert _reduced_at([to_text(g) for g in br.G], text, singular) == _reduced_at(system, text, singular)
            checked += 1
    assert checked >= 100


def test_data_file_is_plain_json_with_the_documented_keys():
    data = json.loads(cgs.DATA.read_text())
    assert set(data) == {"system", "unknowns", "parameters", "order", "nonzero", "branches", "empty"}
    assert data["system"] == [P1_TEXT, P2_TEXT]


def test_zero_decomposition_rederives_byte_for_byte(tmp_path, singular):
    from p3p.derive.zero_decomposition import FILENAME as ZD, decompose, write_decomposition

    data, _ = decompose(json.loads(cgs.DATA.read_text()), singular)
    path = write_decomposition(data, tmp_path)
    assert path.read_bytes() == (cgs.DATA.parent / ZD).read_bytes()


def test_zero_decomposition_has_the_zeros_of_p1_p2(singular):
    # At five sampled points of each CGS branch, the union of Zero(TS/T) over the triangular sets
    # whose parameter part holds the point equals Zero(p1, p2) (radicals compared in Singular).
    from p3p.derive.zero_decomposition import FILENAME as ZD

    comps = json.loads((cgs.DATA.parent / ZD).read_text())["components"]
    par = cgs.PARAMETER_RING
    rng = random.Random(11)
    checked = 0
    for br in cgs.branches():
        for _ in range(5):
            pt = cgs.sample_branch(br, rng)
            if pt is None:
                continue
            values = dict(zip("abpqr", pt))
            mine = []
            for c in comps:
                chain = [parse(t, par) for t in c["parameter_chain"]]
                nz_par = [parse(t, par) for t in c["nonzero"] if "x" not in t and "y" not in t]
                if all(e(*pt) == 0 for e in chain) and all(n(*pt) != 0 for n in nz_par):
                    mine.append(c)
            assert mine, (br.index, pt)
            subs = ";".join(f"poly {k} = {v}" for k, v in values.items())
            parts = []
            for c in mine:
                nz = "*".join(f"({t})" for t in c["nonzero"])
                parts.append(f"sat(ideal({','.join(c['unknown_chain'])}), {nz})")
            union = parts[0] if len(parts) == 1 else f"intersect({', '.join(parts)})"
            script = (
                f"ring R = 0, (y,x), lp; short = 0; {subs};\n"
                f"ideal U = std(radical({union})); ideal S = std(radical(ideal({P1_TEXT},{P2_TEXT})));\n"
                "print(string(size(reduce(U, S)) == 0 && size(reduce(S, U)) == 0));"
            )
            assert singular.run(script)[-1].strip() == "1", (br.index, pt)
            checked += 1
    assert checked >= 50


def test_zhou_wang_map_is_the_committed_table(singular):
    from pathlib import Path

    from p3p.derive.ksw import KSW
    from p3p.derive.zhou_wang_2016 import PRINTED, WALLS
    from p3p.derive.zhou_wang_map import map_markdown, zhou_wang_map

    meetings = zhou_wang_map(singular)
    doc = Path(__file__).resolve().parents[1] / "docs" / "zhou_wang_map.md"
    assert map_markdown(meetings) == doc.read_text()
    # One-to-one: our branch k is their branch k, equal as sets where theirs is printed.
    assert sorted((m.theirs, m.ours) for m in meetings) == [(k, k) for k in range(1, 14)]
    assert all(m.equal is (True if m.theirs in PRINTED else None) for m in meetings)
    # Their 1 and 3 (E corrupted in print): their printed non-zero conditions hold on ours.
    k = KSW(singular, ("y", "x"), ("a", "b", "p", "q", "r"), "lp")
    br = {b.index: b for b in cgs.branches()}
    for j in (1, 3):
        E, N = [parse(to_text(e), k.par) for e in br[j].E], [parse(to_text(n), k.par) for n in br[j].N]
        assert k.consistent(E, N)
        assert not any(k.consistent(E + [parse(w, k.par)], N) for w in WALLS[j]), j


def _ksw_branch(b, k):
    from p3p.derive.ksw import Branch

    return Branch(
        [parse(to_text(e), k.par) for e in b.E],
        [parse(to_text(n), k.par) for n in b.N],
        [parse(to_text(g), k.full) for g in b.G],
        [tuple(m) for m in b.leading_monomials],
        b.complex_count,
    )


@pytest.mark.parametrize("pair", [(1, 2), (5, 6)])
def test_their_branches_1_2_and_5_6_admit_one_basis(pair, singular):
    """Evidence for docs/errata.md: Zhou & Wang's system, whose partition ours follows, is
    not the coarsest — one verified basis serves their 1 ∪ 2 and their 5 ∪ 6."""
    from p3p.derive.ksw import CGS, KSW
    from p3p.derive.refine import merge_branches

    k = KSW(singular, ("y", "x"), ("a", "b", "p", "q", "r"), "lp")
    br = {b.index: b for b in cgs.branches()}
    system = CGS(("y", "x"), ("a", "b", "p", "q", "r"), [_ksw_branch(br[i], k) for i in pair], [])
    merge_branches(system, singular, [P1_TEXT, P2_TEXT])
    assert len(system.branches) == 1


def test_cut_and_merge_reproduce_their_bases_3_and_4(singular):
    """Our 3 (their 3: our tree's branch with the p = q = 0 part cut off, merged with the
    tree's q = 0 branch) has their walls p and a r² − p² − 4a + 4 as its y-member's leading
    coefficient; our 4 (the cut-off part merged with the tree's p = q = 0, a = b − 1 branch)
    has their g₄ = (a − b − 1) r y + (b r² − 2a − 2b + 2) x."""
    from p3p.derive.ksw import KSW

    k = KSW(singular, ("y", "x"), ("a", "b", "p", "q", "r"), "lp")
    br = {b.index: b for b in cgs.branches()}
    y3 = next(g for g, lm in zip(br[3].G, br[3].leading_monomials) if tuple(lm) == (1, 0))
    assert sorted(to_text(f) for f in k.factors(k.split_x(parse(to_text(y3), k.full))[1])) == ["a*r^2-p^2-4*a+4", "p"]
    g4 = parse("(a-b-1)*r*y+(b*r^2-2*a-2*b+2)*x", k.full)
    assert any(parse(to_text(g), k.full) in (g4, -g4) for g in br[4].G)


def test_a_point_of_zhou_wang_4_is_in_our_4():
    # (1, 9, 0, 0, 3): p = q = 0 and a b r^2 = (a + b - 1)^2 with Zhou & Wang's N_4 non-zero
    # (a CGS not held to their partition puts it in its branch 3).
    from p3p.derive.zhou_wang_2016 import PRINTED

    pt = (fmpq(1), fmpq(9), fmpq(0), fmpq(0), fmpq(3))
    ctx = fmpq_mpoly_ctx.get(("a", "b", "p", "q", "r"), "lex")
    E4, N4 = PRINTED[4]
    assert all(parse(e, ctx)(*pt) == 0 for e in E4) and all(parse(n, ctx)(*pt) != 0 for n in N4)
    assert cgs.locate(Params.unchecked(*pt)).index == 4


def test_their_f1_with_content_and_its_misprint(singular):
    """docs/errata.md: their f₁ = (pqr − ar² − q² − r² + 4a)(qx − 1) lies in ⟨p1, p2⟩ + E₁
    (E₁ ours, equal to theirs as a set) where the printed qr² in place of r² does not; the
    content vanishes on all of their branch 2."""
    E1 = [to_text(e) for e in cgs.branches()[0].E]
    E2 = [to_text(e) for e in cgs.branches()[1].E]
    XU = ["y", "x", "a", "b", "p", "q", "r"]
    content, misprint = "p*q*r-a*r^2-q^2-r^2+4*a", "p*q*r-a*r^2-q^2-q*r^2+4*a"
    assert singular.in_ideal([f"({content})*(q*x-1)", f"({misprint})*(q*x-1)"], [P1_TEXT, P2_TEXT] + E1, XU) == [True, False]
    assert singular.in_ideal([content], E2, ["a", "b", "p", "q", "r"]) == [True]

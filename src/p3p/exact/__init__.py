"""Exact algebra for P3P on python-flint: the oracle, the CGS and Gao classifications, exact
poses and the certified stability margin; no float enters any decision here.
May import python-flint, numpy (array handling only) and p3p.exact itself: never the compiled
core, the float API, or anything else of p3p."""

from p3p.exact.classification import Classification, classify
from p3p.exact.oracle import OracleResult, PhysicalSolution, count_physical_solutions
from p3p.exact.system import InfiniteSolutions, Params, p3p_conics, rational_rows, to_rational

__all__ = ["Classification", "InfiniteSolutions", "OracleResult", "PhysicalSolution", "Params", "classify",
           "count_physical_solutions", "p3p_conics", "rational_rows", "to_rational"]

"""Exact algebra for P3P on python-flint: no float enters any decision here."""

from p3p.exact.oracle import OracleResult, PhysicalSolution, count_physical_solutions
from p3p.exact.system import Params, p3p_conics, to_rational

__all__ = ["OracleResult", "PhysicalSolution", "Params", "count_physical_solutions", "p3p_conics", "to_rational"]

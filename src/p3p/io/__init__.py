"""Many problems at once: read from JSON, CSV, .npy or .npz files (bearings, or pixels with
intrinsics), and solved or classified into JSON-ready records, one per problem.
May import the float API (p3p.solver, p3p.certify, p3p.geometry, p3p.camera), p3p.exact and numpy."""

from p3p.io.problem_files import read_problems
from p3p.io.records import certificate_fields, classified_records, solved_records

__all__ = ["certificate_fields", "classified_records", "read_problems", "solved_records"]

"""Many problems solved or classified, one JSON-ready record per problem: what ``p3p solve``
and ``p3p classify --file`` print (as JSON, CSV or text) and what a script can keep.

A solved record is ``{"problem", "status", "count", "poses"}``, each pose ``{"R", "t",
"quaternion_wxyz", "multiplicity"}``; with ``certify`` the record also holds the certificate
(``certified_count``, ``critical``, ``reason``, ``exact``) and each pose its flags
(``boundary``, ``near_double``), all from one :func:`p3p.solve_certified` per problem, so the
flags belong to the poses they stand beside. A classified record is ``{"instance", "status",
"certified_count", "critical", "reason", "exact_count"}`` (``exact_count`` None: infinitely
many solutions, or not an instance).
"""

from __future__ import annotations

from typing import Callable, Iterator, Optional

import numpy as np

from p3p.certify import Certificate, certify_batch, solve_certified
from p3p.exact import InfiniteSolutions
from p3p.geometry import Pose, exact_pose_count, int_argument, quaternion_from_rotation
from p3p.solver import Status, solve_batch

__all__ = ["solved_records", "classified_records", "certificate_fields"]

_VALID = (Status.OK, Status.NO_SOLUTION)


def certificate_fields(c: Certificate) -> dict:
    """A certificate as a record's fields (``reason``: its label, e.g. 'near_double')."""
    return {"certified_count": c.count, "critical": c.critical, "reason": c.label, "exact": c.exact}


def _pose_record(R: np.ndarray, t: np.ndarray, multiplicity: int) -> dict:
    return {"R": R.tolist(), "t": t.tolist(), "quaternion_wxyz": quaternion_from_rotation(R).tolist(),
            "multiplicity": int(multiplicity)}


def _certified_record(P: Pose) -> dict:
    return _pose_record(P.R, P.t, P.multiplicity) | {"boundary": bool(P.boundary), "near_double": bool(P.near_double)}


def _certified_row(i: int, b: np.ndarray, x: np.ndarray, status: Status, exact_fallback: bool) -> dict:
    row = {"problem": i, "status": status.name.lower(), "count": 0, "poses": []}
    if status == Status.INFINITE_SOLUTIONS:
        return row | {"certified_count": None, "critical": True, "reason": "infinite_solutions", "exact": False}
    if status not in _VALID:
        return row | {"certified_count": None, "critical": True, "reason": "invalid_input", "exact": False}
    poses, cert = solve_certified(b, x, exact_fallback=exact_fallback)
    if cert.status == Status.INFINITE_SOLUTIONS:  # the exact oracle found the set the float core did not
        poses = []
        row["status"] = cert.status.name.lower()
    else:
        row["status"] = (Status.OK if poses else Status.NO_SOLUTION).name.lower()
    return row | {"count": len(poses), "poses": [_certified_record(P) for P in poses]} | certificate_fields(cert)


def solved_records(bearings: np.ndarray, points: np.ndarray, *, certify: bool = False, exact_fallback: bool = False,
                   chunk_size: int = 50_000, progress: Optional[Callable[[int, int], None]] = None) -> Iterator[dict]:
    """One solved record per problem of (N,3,3) arrays, in order, chunk by chunk (the
    batch solver on every chunk; with ``certify``, :func:`p3p.solve_certified` on each valid
    problem). ``progress(done, total)`` after each chunk."""
    if exact_fallback and not certify:
        raise ValueError("exact_fallback decides critical certificates: it needs certify")
    chunk_size = int_argument("chunk_size", chunk_size, 1)
    n = len(bearings)
    for s0 in range(0, n, chunk_size):
        b, x = bearings[s0:s0 + chunk_size], points[s0:s0 + chunk_size]
        out = solve_batch(b, x)
        for i in range(len(out.counts)):
            status = Status(int(out.status[i]))
            if certify:
                yield _certified_row(s0 + i, b[i], x[i], status, exact_fallback)
                continue
            poses = [_pose_record(out.R[i, k], out.t[i, k], 2 if out.tangent[i, k] else 1) for k in range(int(out.counts[i]))]
            yield {"problem": s0 + i, "status": status.name.lower(), "count": len(poses), "poses": poses}
        if progress:
            progress(min(n, s0 + chunk_size), n)


def classified_records(bearings: np.ndarray, points: np.ndarray) -> Iterator[dict]:
    """One classified record per instance: the float certificate (:func:`p3p.certify_batch`)
    beside the exact count of the same float data (:func:`p3p.exact_pose_count`). An invalid
    instance keeps its status and has neither count."""
    certs = certify_batch(bearings, points)
    for i in range(len(certs.counts)):
        c = certs.certificate(i)
        exact = None
        if c.status in _VALID:
            try:
                exact = exact_pose_count(bearings[i], points[i])
            except InfiniteSolutions:
                exact = None
        fields = certificate_fields(c)
        yield {"instance": i, "status": c.status.name.lower(), "certified_count": fields["certified_count"],
               "critical": fields["critical"], "reason": fields["reason"], "exact_count": exact}

"""A checked statement of a paper: what it says, what the exact computation says."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any, Optional, Sequence


@dataclass(frozen=True)
class Claim:
    """``id`` as in ``p3p reproduce``'s claims.json; ``paper`` and ``ours`` are
    JSON-serialisable values (``paper`` None where the paper states nothing checkable);
    ``agrees`` is the verdict, ``command`` reruns the check."""

    id: str
    source: str
    statement: str
    paper: Any
    ours: Any
    agrees: bool
    command: str

    def to_json(self) -> dict:
        return asdict(self)


def verdict(holds: Sequence[bool], counts: Sequence, stated: int, covered: Sequence[bool]) -> tuple[str, Optional[Any]]:
    """The verdict of a statement "``stated`` solutions iff it holds" on a sample.

    ``counts[i]`` is ``(point, exact count)``; ``holds[i]``: the statement holds at point i;
    ``covered[i]``: some statement of its group holds there. ``wrong``: it holds where the
    count differs (that point is returned); ``incomplete``: a point with the stated count
    that no statement of the group covers; else ``correct``.
    """
    for h, c in zip(holds, counts):
        if h and c[1] != stated:
            return "wrong", c
    for h, cov, c in zip(holds, covered, counts):
        if not cov and c[1] == stated:
            return "incomplete", c
    return "correct", None


def readable(value: Any) -> str:
    """A claim's value as a reader reads it: mappings as 'key: value' lists, numbers short,
    not Python's repr (the reports' and tables' cells; claims.json keeps the value itself)."""
    if isinstance(value, dict):
        return "; ".join(f"{k}: {'(' + readable(v) + ')' if isinstance(v, dict) else readable(v)}" for k, v in value.items())
    if isinstance(value, (list, tuple)):
        return ", ".join(readable(v) for v in value)
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)

"""A checked statement of a paper: what it says, what the exact computation says."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any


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

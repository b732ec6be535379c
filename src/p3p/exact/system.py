"""The P3P system over Q: exact parameters and the two conics p1, p2.

With ``x = |PA|/|PC|`` and ``y = |PB|/|PC|`` the law of cosines in the triangles
PAB, PBC, PAC, divided by ``|PC|^2`` and by ``|AB|^2``, gives (derived here, not
transcribed; it matches Gao et al. 2003 eq. (2) and Zhou & Wang 2016 (4.1))::

    p1 = (1-a) y^2 - a x^2 - p y + a r x y + 1
    p2 = (1-b) x^2 - b y^2 - q x + b r x y + 1

with ``a = |BC|^2/|AB|^2``, ``b = |AC|^2/|AB|^2``, ``p = 2cos(BPC)``,
``q = 2cos(APC)``, ``r = 2cos(APB)``.

>>> P = Params.of("1", "2", "3/2", "1", "1/2")
>>> P
Params(a=1, b=2, p=3/2, q=1, r=1/2)
>>> P.coplanarity
-5/4
>>> p1, p2 = p3p_conics(P)
>>> p1(0, 0), p2(0, 0)
(1, 1)
"""

from __future__ import annotations

import math
import numbers
import re
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Mapping

from flint import fmpq, fmpz

from p3p.exact.conics import Conic

__all__ = ["InfiniteSolutions", "Params", "to_rational", "rational_rows", "p3p_conics", "coplanarity_term", "P1_TEXT",
           "P2_TEXT"]

# The two equations as text in x, y, a, b, p, q, r (for derive/ and the CGS tables).
P1_TEXT = "(1-a)*y^2-a*x^2-p*y+a*r*x*y+1"
P2_TEXT = "(1-b)*x^2-b*y^2-q*x+b*r*x*y+1"

_NAMES = ("a", "b", "p", "q", "r")
# A decimal string's exponent, at most: 1e100000 is already an exact integer of 100,001 digits.
MAX_DECIMAL_EXPONENT = 100_000


class InfiniteSolutions(ValueError):
    """The instance has infinitely many solutions (a camera on the circumcircle of ABC, in its
    plane), so no finite list of poses or count can be returned. A ``ValueError``, so that
    code which treats every unanswerable instance alike may catch that instead."""


def to_rational(value: Any, name: str = "value") -> fmpq:
    """The exact rational value of ``value``.

    Accepts int, :class:`fractions.Fraction`, a decimal or fraction string
    (``"3/2"``, ``"-0.75"``), :class:`flint.fmpq`/``fmpz`` and finite floats (a float
    *is* a rational: 0.1 becomes 3602879701896397/36028797018963968).

    >>> to_rational("0.6"), to_rational(0.5), to_rational(Fraction(-7, 4))
    (3/5, 1/2, -7/4)
    >>> to_rational(float("nan"), "q")
    Traceback (most recent call last):
    ...
    ValueError: q must be finite, got nan
    """
    if isinstance(value, bool):
        raise TypeError(f"{name} must be a number, got a bool")
    if isinstance(value, fmpq):
        return value
    if isinstance(value, (int, fmpz)):
        return fmpq(value)
    if isinstance(value, Fraction):
        return fmpq(value.numerator, value.denominator)
    if isinstance(value, str):
        exponent = re.search(r"[eE]([+-]?\d+)\s*$", value)
        if exponent and abs(int(exponent.group(1))) > MAX_DECIMAL_EXPONENT:
            raise ValueError(f"{name}: the exponent of {value.strip()!r} is beyond ±{MAX_DECIMAL_EXPONENT:,} "
                             "(an exact rational of that many digits); give it as a fraction if it is meant")
        try:
            frac = Fraction(value.strip())
        except (ValueError, ZeroDivisionError):
            raise ValueError(f"{name} must be a rational like '3/2' or '-0.75', got {value!r}") from None
        return fmpq(frac.numerator, frac.denominator)
    if isinstance(value, numbers.Real):
        f = float(value)
        if not math.isfinite(f):
            raise ValueError(f"{name} must be finite, got {f}")
        n, d = f.as_integer_ratio()
        return fmpq(n, d)
    raise TypeError(f"{name} must be an int, Fraction, str, fmpq or float, got {type(value).__name__}")


def _short(v: fmpq) -> str:
    """A rational for a message: as it is when short, else its size and an approximation."""
    text = str(v)
    return text if len(text) <= 40 else f"{text[:12]}… ({len(text)} characters)"


def rational_rows(values: Any, name: str) -> list[list[fmpq]]:
    """Three rows of three exact rationals: a (3, 3) array or nested sequence of numbers, each
    taken at its exact value (floats at their exact binary value).

    >>> rational_rows([[1, 0, 0], [0, "1/2", 0], [0, 0, 0.25]], "points")[1]
    [0, 1/2, 0]
    >>> rational_rows([[1, 0], [0, 1]], "points")
    Traceback (most recent call last):
    ...
    ValueError: points must be 3 rows of 3 numbers
    """
    if hasattr(values, "tolist") and not isinstance(values, (str, bytes)):
        values = values.tolist()  # numpy scalars become Python ints and floats
    try:
        rows = [list(row) for row in values]
    except TypeError:
        raise ValueError(f"{name} must be 3 rows of 3 numbers") from None
    if len(rows) != 3 or any(len(r) != 3 for r in rows):
        raise ValueError(f"{name} must be 3 rows of 3 numbers")
    try:
        return [[to_rational(v, f"{name}[{i}][{j}]") for j, v in enumerate(row)] for i, row in enumerate(rows)]
    except TypeError as exc:
        raise ValueError(f"{name} must be 3 rows of 3 numbers: {exc}") from None


def coplanarity_term(p: fmpq, q: fmpq, r: fmpq) -> fmpq:
    """``p^2 + q^2 + r^2 - pqr - 4``: zero iff the camera lies in the plane ABC.

    It is ``-4`` times the Gram determinant of the three unit bearings. Erratum:
    Gao et al. 2003 print ``-1`` instead of ``-4`` (docs/errata.md).
    """
    return p * p + q * q + r * r - p * q * r - 4


@dataclass(frozen=True)
class Params:
    """Exact P3P parameters; ``a, b > 0`` and ``|p|, |q|, |r| <= 2`` are enforced."""

    a: fmpq
    b: fmpq
    p: fmpq
    q: fmpq
    r: fmpq

    def __post_init__(self):
        for name in ("a", "b"):
            v = getattr(self, name)
            if not v > 0:
                raise ValueError(f"{name} must be > 0 (a squared length ratio), got {_short(v)}")
        for name in ("p", "q", "r"):
            v = getattr(self, name)
            if abs(v) > 2:
                raise ValueError(f"{name} must lie in [-2, 2] (twice a cosine), got {_short(v)}")

    @classmethod
    def of(cls, *args, **kwargs) -> "Params":
        """Build from five values, a sequence of five, a mapping with keys a,b,p,q,r, or a Params."""
        if kwargs:
            if args:
                raise TypeError("give the parameters either positionally or by name, not both")
            return cls.of(kwargs)
        if len(args) == 1:
            (obj,) = args
            if isinstance(obj, Params):
                return obj
            if isinstance(obj, Mapping):
                missing = [k for k in _NAMES if k not in obj]
                extra = [k for k in obj if k not in _NAMES]
                if missing or extra:
                    raise ValueError(f"parameters need exactly the keys a, b, p, q, r; missing {missing}, unknown {extra}")
                return cls(*(to_rational(obj[k], k) for k in _NAMES))
            if isinstance(obj, (str, bytes)) or not hasattr(obj, "__len__"):
                raise TypeError(f"expected five parameters (a, b, p, q, r), got {type(obj).__name__}")
            args = tuple(obj)
        if len(args) != 5:
            raise ValueError(f"expected five parameters (a, b, p, q, r), got {len(args)}")
        return cls(*(to_rational(v, k) for v, k in zip(args, _NAMES)))

    @classmethod
    def unchecked(cls, a, b, p, q, r) -> "Params":
        """Any five rationals, without the geometric range checks.

        For algebraic work on the whole parameter space (the CGS branches and their tests):
        the oracle still counts the real solutions with x > 0, y > 0 of p1 = p2 = 0, which
        need not come from a triangle and a camera.
        """
        obj = object.__new__(cls)
        for name, v in zip(_NAMES, (a, b, p, q, r)):
            object.__setattr__(obj, name, to_rational(v, name))
        return obj

    @property
    def coplanarity(self) -> fmpq:
        return coplanarity_term(self.p, self.q, self.r)

    @property
    def is_coplanar(self) -> bool:
        return self.coplanarity == 0

    @property
    def is_geometric(self) -> bool:
        """Whether a real triangle and a real bearing triple have these parameters.

        Needs a non-degenerate triangle with sides ``sqrt(a), sqrt(b), 1`` (|BC|, |AC|, |AB|
        in units of |AB|) and a positive semi-definite Gram matrix of unit bearings:
        ``coplanarity <= 0`` (with ``|p|, |q|, |r| <= 2`` already given). Whether a pose
        then exists is what the solution count says.
        """
        return self.not_geometric_because is None

    @property
    def not_geometric_because(self) -> str | None:
        """Why no real camera has these parameters (None where one does, :attr:`is_geometric`).

        >>> Params.of(1, 1, -2, -2, -2).not_geometric_because
        'no real camera has these angles (p² + q² + r² − pqr − 4 > 0)'
        """
        a, b = self.a, self.b
        # Strict triangle inequality for sides sqrt(a), sqrt(b), 1, squared out exactly:
        # 2(ab + a + b) - (a^2 + b^2 + 1) > 0 is 16 * area^2 > 0 (Heron).
        if 2 * (a * b + a + b) - (a * a + b * b + 1) <= 0:
            return "no real triangle has these sides (|BC|² = a, |AC|² = b, |AB|² = 1)"
        if self.coplanarity > 0:
            return "no real camera has these angles (p² + q² + r² − pqr − 4 > 0)"
        if abs(self.p) == 2 and abs(self.q) == 2 and abs(self.r) == 2:
            # The Gram matrix of rank 1: the three bearings on one line, which no triangle
            # looks like from any camera.
            return "the three bearings lie on one line (|p| = |q| = |r| = 2): no triangle looks so"
        return None

    def as_tuple(self) -> tuple[fmpq, ...]:
        return (self.a, self.b, self.p, self.q, self.r)

    def __repr__(self) -> str:
        return "Params(" + ", ".join(f"{k}={v}" for k, v in zip(_NAMES, self.as_tuple())) + ")"


def p3p_conics(params: Params) -> tuple[Conic, Conic]:
    """The conics ``p1`` and ``p2`` of the module docstring."""
    a, b, p, q, r = params.as_tuple()
    one, zero = fmpq(1), fmpq(0)
    p1 = Conic(c00=one, c10=zero, c01=-p, c20=-a, c11=a * r, c02=1 - a)
    p2 = Conic(c00=one, c10=-q, c01=zero, c20=1 - b, c11=b * r, c02=-b)
    return p1, p2

"""Polynomials over Q as text: the one format shared by derive/'s data files and Singular.

A polynomial is written as a sum of terms ``c*v1^e1*v2*...``, where ``c`` is an integer or a
fraction ``n/d`` and the variables are names of a given context; spaces are ignored, and
``^`` or ``**`` both mean a power. :func:`to_text` writes a canonical form (terms in the
context's order, no spaces), so a file written twice from the same polynomials is the same
byte for byte.

>>> from flint import fmpq_mpoly_ctx
>>> ctx = fmpq_mpoly_ctx.get(("a", "b", "p"), "degrevlex")
>>> f = parse("-3*a^2*b + 1/2*p - a*b - 7", ctx)
>>> to_text(f)
'-3*a^2*b-a*b+1/2*p-7'
>>> parse(to_text(f), ctx) == f
True
>>> parse("(1-a)^2*b/2", ctx) == parse("1/2*b - a*b + 1/2*a^2*b", ctx)
True
>>> parse("a*z", ctx)
Traceback (most recent call last):
...
ValueError: unknown variable 'z' in 'a*z' (variables: a, b, p)
"""

from __future__ import annotations

import re

from flint import fmpq, fmpq_mpoly, fmpq_mpoly_ctx

__all__ = ["parse", "to_text"]

_TERM = re.compile(r"([+-]?)([^+-]+)")


def parse(text: str, ctx: fmpq_mpoly_ctx) -> fmpq_mpoly:
    """The polynomial of ``text`` in the context ``ctx`` (exact; raises ValueError on junk).

    Parentheses are allowed (``"(1-a)*y^2"``); text without them, as :func:`to_text` and
    Singular write it, is read term by term.
    """
    compact = text.replace(" ", "").replace("**", "^")
    if not compact:
        raise ValueError("empty polynomial text")
    if "(" in compact or ")" in compact:
        return _Expression(compact, ctx).parse()
    names = ctx.names()
    index = {n: i for i, n in enumerate(names)}
    terms: dict[tuple[int, ...], fmpq] = {}
    pos = 0
    for m in _TERM.finditer(compact):
        if m.start() != pos:
            raise ValueError(f"cannot read {text!r} at position {pos}")
        pos = m.end()
        coeff = fmpq(-1 if m.group(1) == "-" else 1)
        exps = [0] * len(names)
        for factor in m.group(2).split("*"):
            if not factor:
                raise ValueError(f"empty factor in {text!r}")
            if factor[0].isdigit():
                num, _, den = factor.partition("/")
                coeff *= fmpq(int(num), int(den) if den else 1)
                continue
            name, _, power = factor.partition("^")
            if name not in index:
                raise ValueError(f"unknown variable {name!r} in {text!r} (variables: {', '.join(names)})")
            exps[index[name]] += int(power) if power else 1
        key = tuple(exps)
        terms[key] = terms.get(key, fmpq(0)) + coeff
    if pos != len(compact):
        raise ValueError(f"cannot read {text!r} at position {pos}")
    return ctx.from_dict({k: v for k, v in terms.items() if v != 0})


class _Expression:
    """Recursive descent over ``+ - * / ^`` and parentheses (division by constants only)."""

    def __init__(self, text: str, ctx: fmpq_mpoly_ctx):
        self.text, self.ctx, self.pos = text, ctx, 0
        self.gens = dict(zip(ctx.names(), ctx.gens()))

    def parse(self) -> fmpq_mpoly:
        value = self.expr()
        if self.pos != len(self.text):
            raise ValueError(f"cannot read {self.text!r} at position {self.pos}")
        return value

    def peek(self) -> str:
        return self.text[self.pos] if self.pos < len(self.text) else ""

    def expr(self) -> fmpq_mpoly:
        value = self.term()
        while self.peek() in ("+", "-") and self.peek():
            op = self.text[self.pos]
            self.pos += 1
            value = value + self.term() if op == "+" else value - self.term()
        return value

    def term(self) -> fmpq_mpoly:
        value = self.factor()
        while self.peek() in ("*", "/") and self.peek():
            op = self.text[self.pos]
            self.pos += 1
            rhs = self.factor()
            if op == "*":
                value = value * rhs
            elif rhs.is_constant() and not rhs.is_zero():
                value = value * (1 / rhs.leading_coefficient())
            else:
                raise ValueError(f"division by a non-constant or zero in {self.text!r}")
        return value

    def factor(self) -> fmpq_mpoly:
        if self.peek() in ("+", "-") and self.peek():
            sign = self.text[self.pos]
            self.pos += 1
            return self.factor() if sign == "+" else -self.factor()
        base = self.base()
        if self.peek() == "^":
            self.pos += 1
            m = re.match(r"\d+", self.text[self.pos :])
            if not m:
                raise ValueError(f"expected an exponent in {self.text!r} at position {self.pos}")
            self.pos += m.end()
            base = base ** int(m.group())
        return base

    def base(self) -> fmpq_mpoly:
        if self.peek() == "(":
            self.pos += 1
            value = self.expr()
            if self.peek() != ")":
                raise ValueError(f"missing ')' in {self.text!r}")
            self.pos += 1
            return value
        m = re.match(r"\d+|[A-Za-z_][A-Za-z_0-9]*", self.text[self.pos :])
        if not m:
            raise ValueError(f"cannot read {self.text!r} at position {self.pos}")
        self.pos += m.end()
        token = m.group()
        if token[0].isdigit():
            return self.ctx.constant(int(token))
        if token not in self.gens:
            raise ValueError(f"unknown variable {token!r} in {self.text!r} (variables: {', '.join(self.ctx.names())})")
        return self.gens[token]


def to_text(f: fmpq_mpoly) -> str:
    """Canonical text of ``f`` (terms in the order of its context, no spaces)."""
    names = f.context().names()
    out = []
    for exps, c in zip(f.monoms(), f.coeffs()):
        factors = [n if e == 1 else f"{n}^{e}" for n, e in zip(names, exps) if e]
        mag = abs(c)
        if not factors:
            body = str(mag)
        elif mag == 1:
            body = "*".join(factors)
        else:
            body = str(mag) + "*" + "*".join(factors)
        out.append(("-" if c < 0 else "+") + body)
    if not out:
        return "0"
    text = "".join(out)
    return text[1:] if text[0] == "+" else text

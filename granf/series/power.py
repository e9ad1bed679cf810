"""Truncated power series c_0 + c_1 eps + ... + c_(n-1) eps^(n-1) over a
coefficient domain (granf.series.field), the arithmetic the order-by-order
solve and the re-expansion in 1 - alpha^2 run on."""

from __future__ import annotations

from .field import rational

__all__ = ["Series", "lift", "compose"]


class Series:
    """c[0] + c[1] eps + ... + c[n-1] eps^(n-1), truncated at n terms."""

    __slots__ = ("c", "dom")

    def __init__(self, coeffs, dom):
        self.c = list(coeffs)
        self.dom = dom

    @property
    def n(self):
        return len(self.c)

    @classmethod
    def constant(cls, value, n, dom):
        return cls([value] + [dom.zero] * (n - 1), dom)

    def _lift(self, other):
        return other if isinstance(other, Series) else Series.constant(other, self.n, self.dom)

    def __add__(self, other):
        o = self._lift(other)
        return Series([a + b for a, b in zip(self.c, o.c)], self.dom)

    __radd__ = __add__

    def __neg__(self):
        return Series([-a for a in self.c], self.dom)

    def __sub__(self, other):
        return self + (-self._lift(other))

    def __rsub__(self, other):
        return self._lift(other) - self

    def __mul__(self, other):
        if not isinstance(other, Series):
            return Series([a * other for a in self.c], self.dom)
        z = self.dom.zero
        if all(x == z for x in other.c[1:]):   # a constant: n products, not n^2
            return Series([a * other.c[0] for a in self.c], self.dom)
        if all(x == z for x in self.c[1:]):
            return Series([self.c[0] * b for b in other.c], self.dom)
        n, a, b = self.n, self.c, other.c
        out = []
        for k in range(n):
            s = z
            for i in range(k + 1):
                if a[i] != z and b[k - i] != z:
                    s = s + a[i] * b[k - i]
            out.append(self.dom.simplify(s))
        return Series(out, self.dom)

    __rmul__ = __mul__

    def inverse(self):
        a, n, z = self.c, self.n, self.dom.zero
        inv0 = self.dom.one / a[0]
        out = [inv0]
        for k in range(1, n):
            s = z
            for i in range(1, k + 1):
                s = s + a[i] * out[k - i]
            out.append(self.dom.simplify(-s * inv0))
        return Series(out, self.dom)

    def __truediv__(self, other):
        if not isinstance(other, Series):
            return self * (self.dom.one / other)
        return self * other.inverse()

    def __rtruediv__(self, other):
        return self._lift(other) * self.inverse()

    def sqrt(self):
        a, n = self.c, self.n
        s0 = self.dom.sqrt(a[0])
        half_inv = self.dom.one / (2 * s0)
        out = [s0]
        for k in range(1, n):
            s = a[k]
            for i in range(1, k):
                s = s - out[i] * out[k - i]
            out.append(self.dom.simplify(s * half_inv))
        return Series(out, self.dom)

    def __pow__(self, p):
        p = rational(p)
        if p.denominator == 2:
            return self.sqrt() ** p.numerator
        if p.denominator != 1:
            raise ValueError(f"exponent {p} not supported")
        k = p.numerator
        base = self if k >= 0 else self.inverse()
        result = Series.constant(self.dom.one, self.n, self.dom)
        for _ in range(abs(k)):
            result = result * base
        return result

    def shift(self):
        """eps * self (truncated)."""
        return Series([self.dom.zero] + self.c[:-1], self.dom)

    def truncate(self, n):
        return Series(self.c[:n] + [self.dom.zero] * max(0, n - len(self.c)), self.dom)


def lift(x, n, dom) -> Series:
    """x as a series of n terms (a domain element becomes a constant series)."""
    return x if isinstance(x, Series) else Series.constant(x, n, dom)


def compose(f: Series, g: Series) -> Series:
    """f(g(e)) for g with zero constant term (Horner)."""
    n, dom = g.n, g.dom
    out = Series.constant(f.c[-1] if len(f.c) else dom.zero, n, dom)
    for c in reversed(f.c[:-1]):
        out = out * g + c
    return out

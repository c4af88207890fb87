"""Plain-text building blocks shared by the text renderers: aligned tables, polynomials."""

from __future__ import annotations

from fractions import Fraction

__all__ = ["table", "polynomial_text", "as_typed"]


def as_typed(x) -> str | None:
    """A bound the user typed as a float, shown as that float: an exact binary value
    (denominator 2^k, k > 20) that a float holds exactly; None for other numbers.

    >>> as_typed(Fraction(0.9)), as_typed(Fraction(1, 3))
    ('0.9', None)
    """
    q = Fraction(x)
    d = q.denominator
    if d > 1 << 20 and d & (d - 1) == 0 and Fraction(float(q)) == q:
        return repr(float(q))
    return None

def table(header: list[str] | None, rows: list[list[str]]) -> str:
    """Align string cells in columns (left-aligned, two spaces apart)."""
    allrows = ([header] if header else []) + rows
    width = max(len(r) for r in allrows)
    cells = [r + [""] * (width - len(r)) for r in allrows]
    sizes = [max(len(r[j]) for r in cells) for j in range(width)]
    lines = ["  ".join(c.ljust(s) for c, s in zip(r, sizes, strict=True)).rstrip()
             for r in cells]
    if header:
        lines.insert(1, "  ".join("-" * s for s in sizes))
    return "\n".join(lines)


def polynomial_text(coeffs: list[int], var: str = "ω", terms: int = 4) -> str:
    """An integer polynomial (highest degree first) as ``ω^10 + 5ω^8 − 3ω + 1``; after
    ``terms`` terms the rest is ``…`` (with the degree stated when cut).

    >>> polynomial_text([1, 0, -2, 3])
    'ω^3 − 2ω + 3'
    >>> polynomial_text([2, 1, 1, 1, 1, 1], terms=2)
    '2ω^5 + ω^4 + … (degree 5)'
    """
    n = len(coeffs) - 1
    parts = []
    shown = [(n - k, c) for k, c in enumerate(coeffs) if c]
    for j, (e, c) in enumerate(shown[:terms]):
        mag = abs(c)
        body = (f"{mag}" if mag != 1 or e == 0 else "") + \
            (var if e >= 1 else "") + (f"^{e}" if e >= 2 else "")
        sign = ("−" if c < 0 else "") if j == 0 else (" − " if c < 0 else " + ")
        parts.append(sign + body)
    if len(shown) > terms:
        parts.append(f" + … (degree {n})")
    return "".join(parts) or "0"

"""Certified signs of a regular Routh table in ball arithmetic.

One algorithm written against two ball contexts: python-flint's ``arb`` (rows are
``arb_poly`` vectors, so a row update is a single call into C) and mpmath's ``iv``
intervals (pure Python, used when python-flint is not installed).  A sign is
accepted only when the ball excludes zero; the caller raises precision and, past a
cap, falls back to exact arithmetic.  Precision is changed only inside a context
manager that restores it.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager

try:  # optional: python-flint
    import flint

    HAVE_FLINT = True
except ImportError:  # pragma: no cover - exercised in the no-flint CI job
    flint = None
    HAVE_FLINT = False

__all__ = ["HAVE_FLINT", "routh_right_count"]


@contextmanager
def _flint_precision(bits: int) -> Iterator[None]:
    old = flint.ctx.prec
    flint.ctx.prec = bits
    try:
        yield
    finally:
        flint.ctx.prec = old


@contextmanager
def _mpmath_precision(bits: int):
    from mpmath import iv

    old = iv.prec
    iv.prec = bits
    try:
        yield iv
    finally:
        iv.prec = old


def _signs_flint(coeffs: Sequence[int], bits: int) -> tuple[list[int], bool]:
    with _flint_precision(bits):
        prev = flint.arb_poly([flint.arb(c) for c in coeffs[0::2]])
        cur = flint.arb_poly([flint.arb(c) for c in coeffs[1::2]])
        signs = [1 if coeffs[0] > 0 else -1]
        for _ in range(len(coeffs) - 1):
            pivot = cur[0]
            if pivot > 0:
                signs.append(1)
            elif pivot < 0:
                signs.append(-1)
            else:
                return signs, False
            nxt = prev.right_shift(1) - (prev[0] / pivot) * cur.right_shift(1)
            prev, cur = cur, nxt
        return signs, True


def _signs_mpmath(coeffs: Sequence[int], bits: int) -> tuple[list[int], bool]:
    with _mpmath_precision(bits) as iv:
        prev = [iv.mpf(c) for c in coeffs[0::2]]
        cur = [iv.mpf(c) for c in coeffs[1::2]]
        zero = iv.mpf(0)
        signs = [1 if coeffs[0] > 0 else -1]
        for _ in range(len(coeffs) - 1):
            pivot = cur[0] if cur else zero
            if pivot.a > 0:
                signs.append(1)
            elif pivot.b < 0:
                signs.append(-1)
            else:
                return signs, False
            ratio = prev[0] / pivot
            width = max(len(prev), len(cur)) - 1
            prev_t = prev[1:] + [zero] * (width - len(prev) + 1)
            cur_t = cur[1:] + [zero] * (width - len(cur) + 1)
            nxt = [a - ratio * b for a, b in zip(prev_t, cur_t, strict=True)]
            prev, cur = cur, nxt
        return signs, True


def routh_right_count(coeffs: Sequence[int], *, max_bits: int | None = None,
                      use_flint: bool | None = None) -> tuple[int, int] | None:
    """Right-half-plane root count from a certified regular Routh table.

    Parameters
    ----------
    coeffs : sequence of int
        Integer coefficients, **highest degree first**.
    max_bits : int, optional
        Precision cap; beyond it, give up (None).  Default: 16 bits per coefficient bit
        and per degree, at least 4096.
    use_flint : bool, optional
        Force or forbid python-flint (default: use it when installed).

    Notes
    -----
    A pass costs O(n²) ball operations.  Precision starts at 128 bits; after a
    failed pass it is set from the loss rate observed so far (the loss per row is
    nearly constant), so typically two or three passes are needed.

    Returns
    -------
    (right, bits) or None
        The number of sign changes in the first column, and the working precision
        at which every first-column sign was certified; None when some sign could not
        be certified (a zero pivot, or the cap was reached).
    """
    flint_ok = HAVE_FLINT if use_flint is None else (use_flint and HAVE_FLINT)
    signs_at = _signs_flint if flint_ok else _signs_mpmath
    n = len(coeffs) - 1
    if max_bits is None:
        max_bits = max(4096, 16 * (max(abs(c).bit_length() for c in coeffs) + n))
    bits = 128
    best, stalls = -1, 0
    while True:
        signs, done = signs_at(coeffs, bits)
        if done:
            right = sum(1 for a, b in zip(signs, signs[1:], strict=False) if a != b)
            return right, bits
        if len(signs) > best:
            best, stalls = len(signs), 0
        else:  # no new row certified although precision rose: likely an exact zero
            stalls += 1
            if stalls >= 2:
                break
        if bits >= max_bits:
            break
        # The precision lost per row is nearly constant: extrapolate from the rows
        # that were certified (when there are enough of them), with a margin, by at
        # least a quarter, and never beyond the cap.
        rows = len(signs) - 1
        guess = int(1.1 * bits * n / rows) + 128 if rows >= 8 else 4 * bits
        bits = min(max_bits, max(bits + bits // 4, guess, 2 * bits if stalls else 0))
    return None

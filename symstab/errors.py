"""Errors: one base class, each subclass also a matching built-in exception.

Every error carries the offending input as an attribute so that callers (and the
command line) can report it without parsing the message.
"""

from __future__ import annotations

from typing import Any

__all__ = [
    "SymstabError",
    "ParseError",
    "InputError",
    "NotPolynomialError",
    "VariableError",
    "DegenerateError",
    "MatrixShapeError",
    "PrecisionError",
]


def shown(x: Any, limit: int = 200) -> str:
    """``repr(x)`` for an error message: short, and never itself an error — an integer
    beyond Python's int-to-str limit (4,300 digits) is described by its size.

    >>> shown(10**5000), shown("ab")
    ('<an integer of 16610 bits>', "'ab'")
    >>> deep = [1]
    >>> for _ in range(100000): deep = [deep]
    >>> shown(deep)
    '<a list nested too deep to print>'

    """
    if getattr(x, "is_Integer", False) is True and hasattr(x, "p"):  # a sympy Integer
        x = int(x.p)
    if isinstance(x, int) and not isinstance(x, bool) and x.bit_length() > 10_000:
        return f"<an integer of {x.bit_length()} bits>"
    if isinstance(x, int) and not isinstance(x, bool) and x.bit_length() > 160:
        digits = str(abs(x))
        return f"{'-' if x < 0 else ''}{digits[:6]}…({len(digits)} digits)"
    try:
        text = repr(x)
    except (ValueError, OverflowError):  # a sympy Integer of that size, and the like
        return f"<a {type(x).__name__} too large to print>"
    except RecursionError:  # a list nested thousands deep
        return f"<a {type(x).__name__} nested too deep to print>"
    except Exception:  # noqa: BLE001 - an object whose repr fails: described, never raised
        return f"<a {type(x).__name__}>"
    text = " ".join(text.split())  # one line, whatever the object's repr
    return text if len(text) <= limit else text[: limit - 1] + "…"


class SymstabError(Exception):
    """Base class of every error raised by symstab."""

    def __init__(self, message: str, *, value: Any = None) -> None:
        super().__init__(message)
        self.value = value


class ParseError(SymstabError, ValueError):
    """A string that the strict grammar does not accept.

    Attributes
    ----------
    text : str
        The whole input.
    position : int
        0-based index of the offending character.
    """

    def __init__(self, message: str, *, text: str, position: int) -> None:
        pointer = f"{text}\n{' ' * position}^"
        super().__init__(f"{message} at position {position}\n{pointer}", value=text)
        self.text = text
        self.position = position
        self.reason = message


class InputError(SymstabError, ValueError):
    """Input of an unsupported kind or value (NaN, infinity, empty, …)."""


class NotPolynomialError(InputError):
    """The expression is not a polynomial in the characteristic variable."""


class VariableError(InputError):
    """The characteristic variable cannot be determined, or is not present."""


class DegenerateError(InputError):
    """A zero polynomial, a constant, or a leading coefficient that vanishes."""


class MatrixShapeError(InputError):
    """A matrix that is not square, or ragged nested lists."""


class PrecisionError(SymstabError, ArithmeticError):
    """A numeric answer could not be certified within the precision cap."""

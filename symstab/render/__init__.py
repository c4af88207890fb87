"""Rendering: text tables, LaTeX (booktabs), JSON and matplotlib figures.

Renderers read result objects and never recompute; matplotlib is imported inside
:mod:`.plots` functions only.
"""

from __future__ import annotations

import contextvars
import sys
from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["RENDERERS", "complex_text", "exact_digits", "certificate_details",
           "CERTIFICATE_DETAILS"]


#: whether the text views show a certificate's internals (pieces, enclosures, bits);
#: the command line shows them with --verbose only
CERTIFICATE_DETAILS: contextvars.ContextVar[bool] = contextvars.ContextVar(
    "symstab_certificate_details", default=True)


@contextmanager
def certificate_details(show: bool) -> Iterator[None]:
    """Within the block, the text views show (or leave out) the certificates' internals."""
    token = CERTIFICATE_DETAILS.set(show)
    try:
        yield
    finally:
        CERTIFICATE_DETAILS.reset(token)


@contextmanager
def exact_digits() -> Iterator[None]:
    """Let exact integers of any length be printed while a result is rendered.

    Python refuses to turn integers of more than 4,300 digits into strings (a guard for
    parsers of untrusted text, CVE-2020-10735); the exact entries of a table — Hurwitz
    minors of large coefficients — can be longer.  The limit is lifted for the rendering
    only and restored after.
    """
    get = getattr(sys, "get_int_max_str_digits", None)
    if get is None:  # Python without the limit
        yield
        return
    old = get()
    sys.set_int_max_str_digits(0)
    try:
        yield
    finally:
        sys.set_int_max_str_digits(old)


# Result class name → renderer function name, the same in text.py and latex.py.
RENDERERS = {
    "RouthTable": "_routh", "HurwitzMatrix": "_hurwitz", "Conditions": "_conditions",
    "Region2D": "_region2d", "Mikhailov": "_mikhailov", "Interlacing": "_interlacing",
    "ArgumentCertificate": "_certificate", "Nyquist": "_nyquist", "Margins": "_margins",
    "DelayIntervals": "_delay_intervals", "Roots": "_roots", "Monodromy": "_monodromy",
    "Floquet": "_floquet", "Margin": "_margin", "PeriodicReduction": "_reduction",
    "DelayCheck": "_delay_check", "DelayFloquet": "_delay_floquet", "Chart": "_chart",
    "DelayRegion": "_delay_region", "JuryTable": "_jury", "MimoNyquist": "_mimo_nyquist",
    "Robust": "_robust", "RootLocus": "_root_locus", "RobustEdges": "_robust_edges",
    "PidRegion": "_pid_region", "DelayMargin": "_delay_margin", "Bode": "_bode",
    "ParameterIntervals": "_parameter_intervals", "DSubdivision": "_coefficient_region",
    "DelayIndependent": "_delay_independent", "IndependentPlane": "_region2d",
    "Model": "_model", "Equilibrium": "_equilibrium", "Equilibria": "_equilibria",
    "Linearization": "_linearization", "Bifurcations": "_bifurcations",
    "HopfPoint": "_hopf_point",
}


def complex_text(z: complex, digits: int = 10) -> str:
    """a ± bi with ``digits`` significant digits (text and LaTeX tables)."""
    return f"{z.real:.{digits}g} {'+' if z.imag >= 0 else '-'} {abs(z.imag):.{digits}g}i"

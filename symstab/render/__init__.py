"""Rendering: text tables, LaTeX (booktabs), JSON and matplotlib figures.

Renderers read result objects and never recompute; matplotlib is imported inside
:mod:`.plots` functions only.
"""

# Result class name → renderer function name, the same in text.py and latex.py.
RENDERERS = {
    "RouthTable": "_routh", "HurwitzMatrix": "_hurwitz", "Conditions": "_conditions",
    "Region2D": "_region2d", "Mikhailov": "_mikhailov", "Interlacing": "_interlacing",
    "ArgumentCertificate": "_certificate", "Nyquist": "_nyquist", "Margins": "_margins",
    "DelayIntervals": "_delay_intervals", "Roots": "_roots", "Monodromy": "_monodromy",
    "Floquet": "_floquet", "Margin": "_margin", "PeriodicReduction": "_reduction",
    "DelayCheck": "_delay_check", "DelayFloquet": "_delay_floquet", "Chart": "_chart",
}


def complex_text(z: complex, digits: int = 10) -> str:
    """a ± bi with ``digits`` significant digits (text and LaTeX tables)."""
    return f"{z.real:.{digits}g} {'+' if z.imag >= 0 else '-'} {abs(z.imag):.{digits}g}i"

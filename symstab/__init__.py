"""symstab: exact and certified stability analysis of linear dynamical systems.

>>> import symstab
>>> symstab.routh("s^3 + 3s^2 + 3s + 1").verdict.name
'ASYMPTOTICALLY_STABLE'
"""

from typing import TYPE_CHECKING

from .errors import (
    DegenerateError,
    InputError,
    MatrixShapeError,
    NotPolynomialError,
    ParseError,
    PrecisionError,
    SymstabError,
    VariableError,
    shown,
)
from .version import __version__

# The public names load their modules on first use (PEP 562): ``import symstab`` costs
# little more than ``import sympy``, and a command-line call loads only what it runs.
_LAZY = {
    "charpoly": "algebraic",
    "conditions": "algebraic",
    "hurwitz": "algebraic",
    "jury": "algebraic",
    "inertia": "algebraic",
    "region": "algebraic",
    "routh": "algebraic",
    "stability": "algebraic",
    "Chart": "charts",
    "chart": "charts",
    "DelayIntervals": "delay",
    "Roots": "delay_roots",
    "delay_intervals": "delay",
    "delay_margin": "delay",
    "DelayMargin": "delay",
    "delay_region": "delay_plane",
    "DelayRegion": "delay_plane",
    "roots": "delay_roots",
    "spectral_abscissa": "delay_roots",
    "interlacing": "frequency",
    "mikhailov": "frequency",
    "margins": "loops",
    "bode": "loops",
    "Bode": "results_frequency",
    "nyquist": "loops",
    "Margin": "margin",
    "stability_margin": "margin",
    "Polynomial": "models",
    "QuasiPolynomial": "models",
    "TransferFunction": "models",
    "StateSpace": "models",
    "robust": "interval",
    "root_locus": "locus",
    "RootLocus": "locus",
    "Robust": "interval",
    "RobustEdges": "interval",
    "pid_region": "pid",
    "PidRegion": "pid",
    "TransferMatrix": "models",
    "as_polynomial": "parse",
    "as_quasi_polynomial": "parse",
    "quasi_from_form2": "parse",
    "quasi_from_matrices": "parse",
    "as_transfer_function": "parse",
    "parse_expr": "parse",
    "latex_document": "render.latex",
    "Floquet": "periodic",
    "Monodromy": "periodic",
    "PeriodicSystem": "periodic",
    "floquet": "periodic",
    "monodromy": "periodic",
    "periodic_system": "periodic",
    "DelayCheck": "periodic_delays",
    "DelayFloquet": "periodic_delays",
    "PeriodicReduction": "periodic_delays",
    "delay_floquet": "periodic_delays",
    "periodic_delay": "periodic_delays",
    "ArgumentCertificate": "results",
    "Conditions": "results",
    "HurwitzMatrix": "results",
    "Inertia": "results",
    "JuryTable": "results",
    "CircleInertia": "results",
    "Interlacing": "results_frequency",
    "Margins": "results_frequency",
    "Mikhailov": "results_frequency",
    "Nyquist": "results_frequency",
    "MimoNyquist": "results_frequency",
    "Region2D": "results",
    "RouthEvent": "results",
    "RouthTable": "results",
    "Verdict": "results",
    "poles": "views",
    "zeros": "views",
    "dcgain": "views",
    "isstable": "views",
    "stability_margins": "views",
    "allmargin": "views",
    "disk_margins": "views",
}


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'symstab' has no attribute {shown(name)}")
    import importlib

    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


if TYPE_CHECKING:  # the same names, for type checkers and IDEs
    from .algebraic import (
        charpoly,
        conditions,
        hurwitz,
        inertia,
        jury,
        region,
        routh,
        stability,
    )
    from .charts import Chart, chart
    from .delay import DelayIntervals, DelayMargin, delay_intervals, delay_margin
    from .delay_plane import DelayRegion, delay_region
    from .delay_roots import Roots, roots, spectral_abscissa
    from .frequency import interlacing, mikhailov
    from .interval import Robust, RobustEdges, robust
    from .locus import RootLocus, root_locus
    from .loops import bode, margins, nyquist
    from .margin import Margin, stability_margin
    from .models import (
        Polynomial,
        QuasiPolynomial,
        StateSpace,
        TransferFunction,
        TransferMatrix,
    )
    from .parse import (
        as_polynomial,
        as_quasi_polynomial,
        as_transfer_function,
        parse_expr,
        quasi_from_form2,
        quasi_from_matrices,
    )
    from .periodic import Floquet, Monodromy, PeriodicSystem, floquet, monodromy, periodic_system
    from .periodic_delays import (
        DelayCheck,
        DelayFloquet,
        PeriodicReduction,
        delay_floquet,
        periodic_delay,
    )
    from .pid import PidRegion, pid_region
    from .results import (
        CircleInertia,
        Conditions,
        HurwitzMatrix,
        Inertia,
        JuryTable,
        Region2D,
        RouthEvent,
        RouthTable,
        Verdict,
    )
    from .results_frequency import (
        ArgumentCertificate,
        Bode,
        Interlacing,
        Margins,
        Mikhailov,
        Nyquist,
    )
    from .views import (
        allmargin,
        dcgain,
        disk_margins,
        isstable,
        poles,
        stability_margins,
        zeros,
    )

__all__ = [
    "__version__",
    "charpoly",
    "routh",
    "hurwitz",
    "jury",
    "inertia",
    "stability",
    "conditions",
    "region",
    "mikhailov",
    "interlacing",
    "nyquist",
    "margins",
    "bode",
    "Bode",
    "stability_margins",
    "allmargin",
    "disk_margins",
    "poles",
    "zeros",
    "dcgain",
    "isstable",
    "delay_intervals",
    "delay_margin",
    "DelayIntervals",
    "DelayMargin",
    "delay_region",
    "DelayRegion",
    "roots",
    "spectral_abscissa",
    "Roots",
    "chart",
    "Chart",
    "stability_margin",
    "Margin",
    "monodromy",
    "floquet",
    "periodic_system",
    "Monodromy",
    "Floquet",
    "PeriodicSystem",
    "periodic_delay",
    "delay_floquet",
    "PeriodicReduction",
    "DelayCheck",
    "DelayFloquet",
    "parse_expr",
    "latex_document",
    "as_polynomial",
    "as_quasi_polynomial",
    "quasi_from_form2",
    "quasi_from_matrices",
    "as_transfer_function",
    "Polynomial",
    "Verdict",
    "Inertia",
    "RouthTable",
    "JuryTable",
    "RouthEvent",
    "HurwitzMatrix",
    "Conditions",
    "Region2D",
    "Mikhailov",
    "Interlacing",
    "ArgumentCertificate",
    "Nyquist",
    "Margins",
    "TransferFunction",
    "StateSpace",
    "TransferMatrix",
    "robust",
    "Robust",
    "RobustEdges",
    "root_locus",
    "RootLocus",
    "pid_region",
    "PidRegion",
    "CircleInertia",
    "QuasiPolynomial",
    "SymstabError",
    "ParseError",
    "InputError",
    "NotPolynomialError",
    "VariableError",
    "DegenerateError",
    "MatrixShapeError",
    "PrecisionError",
]

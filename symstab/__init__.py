"""symstab: exact and certified stability analysis of linear dynamical systems.

>>> import symstab
>>> symstab.routh("s^3 + 3s^2 + 3s + 1").verdict.name
'ASYMPTOTICALLY_STABLE'
"""

from .algebraic import charpoly, conditions, hurwitz, inertia, region, routh, stability
from .charts import Chart, chart
from .delay import DelayIntervals, Roots, delay_intervals, delay_margin, roots, spectral_abscissa
from .errors import (
    DegenerateError,
    InputError,
    MatrixShapeError,
    NotPolynomialError,
    ParseError,
    PrecisionError,
    SymstabError,
    VariableError,
)
from .frequency import interlacing, mikhailov
from .loops import margins, nyquist
from .margin import Margin, stability_margin
from .models import Polynomial, QuasiPolynomial, TransferFunction
from .parse import as_polynomial, parse_expr
from .periodic import Floquet, Monodromy, PeriodicSystem, floquet, monodromy, periodic_system
from .periodic_delays import (
    DelayCheck,
    DelayFloquet,
    PeriodicReduction,
    delay_floquet,
    periodic_delay,
)
from .results import (
    ArgumentCertificate,
    Conditions,
    HurwitzMatrix,
    Inertia,
    Interlacing,
    Margins,
    Mikhailov,
    Nyquist,
    Region2D,
    RouthEvent,
    RouthTable,
    Verdict,
)
from .version import __version__

__all__ = [
    "__version__",
    "charpoly",
    "routh",
    "hurwitz",
    "inertia",
    "stability",
    "conditions",
    "region",
    "mikhailov",
    "interlacing",
    "nyquist",
    "margins",
    "delay_intervals",
    "delay_margin",
    "DelayIntervals",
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
    "as_polynomial",
    "Polynomial",
    "Verdict",
    "Inertia",
    "RouthTable",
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

"""symstab: exact and certified stability analysis of linear dynamical systems.

>>> import symstab
>>> symstab.routh("s^3 + 3s^2 + 3s + 1").verdict.name
'ASYMPTOTICALLY_STABLE'
"""

import importlib
import sys
from importlib.machinery import ModuleSpec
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
    "charpoly": "algebraic.criteria",
    "conditions": "algebraic.criteria",
    "hurwitz": "algebraic.criteria",
    "jury": "algebraic.criteria",
    "inertia": "algebraic.criteria",
    "region": "delay.doors",
    "delay_independent": "delay.independent",
    "DelayIndependent": "delay.independent",
    "ParameterIntervals": "delay.parameters",
    "DSubdivision": "delay.dsubdivision",
    "routh": "algebraic.criteria",
    "stability": "delay.doors",
    "Chart": "periodic.charts",
    "chart": "periodic.charts",
    "DelayIntervals": "delay.intervals",
    "Roots": "delay.roots",
    "delay_intervals": "delay.intervals",
    "delay_margin": "delay.intervals",
    "DelayMargin": "delay.intervals",
    "delay_region": "delay.plane",
    "DelayRegion": "delay.plane",
    "roots": "delay.roots",
    "spectral_abscissa": "delay.roots",
    "interlacing": "frequency.hodograph",
    "mikhailov": "frequency.hodograph",
    "margins": "frequency.loops",
    "bode": "frequency.loops",
    "Bode": "frequency.results",
    "nyquist": "frequency.loops",
    "Margin": "periodic.margin",
    "stability_margin": "periodic.margin",
    "Polynomial": "input.models",
    "QuasiPolynomial": "input.models",
    "TransferFunction": "input.models",
    "StateSpace": "input.models",
    "evalf": "exact.evaluate",
    "robust": "design.robust",
    "root_locus": "design.locus",
    "RootLocus": "design.locus",
    "Robust": "design.robust",
    "RobustEdges": "design.robust",
    "pid_region": "design.pid",
    "PidRegion": "design.pid",
    "TransferMatrix": "input.models",
    "as_polynomial": "input.parse",
    "as_quasi_polynomial": "input.parse",
    "quasi_from_form2": "input.delay_forms",
    "quasi_from_matrices": "input.delay_forms",
    "as_transfer_function": "input.parse",
    "parse_expr": "input.parse",
    "latex_document": "render.latex",
    "Floquet": "periodic.multipliers",
    "Monodromy": "periodic.multipliers",
    "PeriodicSystem": "periodic.multipliers",
    "floquet": "periodic.multipliers",
    "monodromy": "periodic.multipliers",
    "periodic_system": "periodic.multipliers",
    "DelayCheck": "periodic.delays",
    "DelayFloquet": "periodic.delays",
    "PeriodicReduction": "periodic.delays",
    "delay_floquet": "periodic.delays",
    "periodic_delay": "periodic.delays",
    "ArgumentCertificate": "results",
    "Conditions": "results",
    "HurwitzMatrix": "results",
    "Inertia": "results",
    "JuryTable": "results",
    "CircleInertia": "results",
    "Interlacing": "frequency.results",
    "Margins": "frequency.results",
    "Mikhailov": "frequency.results",
    "Nyquist": "frequency.results",
    "MimoNyquist": "frequency.results",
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
    "model": "input.dynamics",
    "Model": "input.dynamics",
    "equilibria": "dynamics.equilibria",
    "Equilibria": "dynamics.equilibria",
    "Equilibrium": "dynamics.equilibria",
    "linearize": "dynamics.linearization",
    "Linearization": "dynamics.linearization",
    "bifurcations": "dynamics.bifurcations",
    "Bifurcations": "dynamics.bifurcations",
    "HopfPoint": "dynamics.bifurcations",
}


# Version 0.2's flat module paths (``symstab.loops``, ``symstab.parse``, …) are the
# domain folders' modules now; importing an old path gives the same module object.
_MOVED = {
    "axis": "frequency.axis",
    "charts": "periodic.charts",
    "cli_common": "cli.common",
    "cli_design": "cli.design",
    "crossings": "delay.crossings",
    "delay_plane": "delay.plane",
    "delay_roots": "delay.roots",
    "discrete_loops": "frequency.discrete",
    "grammar": "input.grammar",
    "interval": "design.robust",
    "limits": "input.limits",
    "locus": "design.locus",
    "loops": "frequency.loops",
    "margin": "periodic.margin",
    "mimo": "frequency.mimo",
    "models": "input.models",
    "numbers": "input.numbers",
    "parse": "input.parse",
    "periodic_delays": "periodic.delays",
    "pid": "design.pid",
    "pid_delay": "design.pid_delay",
    "pid_range": "design.pid_range",
    "pid_slices": "design.pid_slices",
    "readers": "input.readers",
    "results_frequency": "frequency.results",
}


class _MovedModules:
    """A meta-path finder and loader: ``symstab.<old name>`` is the module it moved to
    (one module, two names)."""

    def find_spec(self, fullname, path=None, target=None):
        head, _, old = fullname.partition(".")
        if head != __name__ or old not in _MOVED:
            return None
        return ModuleSpec(fullname, self)

    def create_module(self, spec):
        return importlib.import_module(f"{__name__}.{_MOVED[spec.name.partition('.')[2]]}")

    def exec_module(self, module) -> None:  # already executed under its new name
        pass


if not any(isinstance(f, _MovedModules) for f in sys.meta_path):
    sys.meta_path.insert(0, _MovedModules())  # before the path finders


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        if name in _MOVED:  # symstab.loops after ``import symstab``: the moved module
            return importlib.import_module(f"{__name__}.{_MOVED[name]}")
        raise AttributeError(f"module 'symstab' has no attribute {shown(name)}")

    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


if TYPE_CHECKING:  # the same names, for type checkers and IDEs
    from .algebraic.criteria import (
        charpoly,
        conditions,
        hurwitz,
        inertia,
        jury,
        region,
        routh,
        stability,
    )
    from .delay.intervals import DelayIntervals, DelayMargin, delay_intervals, delay_margin
    from .delay.plane import DelayRegion, delay_region
    from .delay.roots import Roots, roots, spectral_abscissa
    from .design.locus import RootLocus, root_locus
    from .design.pid import PidRegion, pid_region
    from .design.robust import Robust, RobustEdges, robust
    from .dynamics.bifurcations import Bifurcations, HopfPoint, bifurcations
    from .dynamics.equilibria import Equilibria, Equilibrium, equilibria
    from .dynamics.linearization import Linearization, linearize
    from .exact.evaluate import evalf
    from .frequency.hodograph import interlacing, mikhailov
    from .frequency.loops import bode, margins, nyquist
    from .frequency.results import (
        ArgumentCertificate,
        Bode,
        Interlacing,
        Margins,
        Mikhailov,
        Nyquist,
    )
    from .input.delay_forms import quasi_from_form2, quasi_from_matrices
    from .input.dynamics import Model, model
    from .input.models import (
        Polynomial,
        QuasiPolynomial,
        StateSpace,
        TransferFunction,
        TransferMatrix,
    )
    from .input.parse import (
        as_polynomial,
        as_quasi_polynomial,
        as_transfer_function,
        parse_expr,
    )
    from .periodic.charts import Chart, chart
    from .periodic.delays import (
        DelayCheck,
        DelayFloquet,
        PeriodicReduction,
        delay_floquet,
        periodic_delay,
    )
    from .periodic.margin import Margin, stability_margin
    from .periodic.multipliers import (
        Floquet,
        Monodromy,
        PeriodicSystem,
        floquet,
        monodromy,
        periodic_system,
    )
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
    "evalf",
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
    "ParameterIntervals",
    "DSubdivision",
    "delay_independent",
    "DelayIndependent",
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
    "model",
    "Model",
    "equilibria",
    "Equilibria",
    "Equilibrium",
    "linearize",
    "Linearization",
    "bifurcations",
    "Bifurcations",
    "HopfPoint",
]

"""Periodic systems (P10–P12): monodromy matrices, Floquet multipliers, periodic delays
by Taylor reduction and semi-discretisation, the stability margin and instability
measure, stability charts."""

from .multipliers import *  # noqa: F403 - the domain's entry points
from .multipliers import __all__  # noqa: F401

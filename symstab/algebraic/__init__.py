"""Algebraic criteria (P1–P3, P13): characteristic polynomials, Routh, Hurwitz, Jury and
Schur–Cohn tables, exact inertia, stability conditions and parameter regions.  The tables
themselves are built by the exact engines (:mod:`symstab.exact`); their result types live
below the engines, in :mod:`symstab.results`."""

from .criteria import *  # noqa: F403 - the domain's entry points
from .criteria import __all__  # noqa: F401

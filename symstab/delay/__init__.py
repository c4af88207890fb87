"""Delay equations (P8–P9): quasi-polynomial counts, crossing frequencies and critical
delays, stability intervals in one delay, the two-delay plane and the rightmost roots."""

from .intervals import *  # noqa: F403 - the domain's entry points
from .intervals import __all__  # noqa: F401

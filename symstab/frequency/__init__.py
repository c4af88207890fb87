"""Frequency criteria (P4–P7): Mikhailov's hodograph and its interlacing form, the
imaginary-axis machinery they share with the delay criteria, Nyquist's criterion and the
loop margins (continuous, discrete, delayed, multi-input multi-output), with their
results."""

from .hodograph import *  # noqa: F403 - the domain's entry points
from .hodograph import __all__  # noqa: F401

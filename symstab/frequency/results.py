"""Results of the frequency criteria: the argument certificate, Mikhailov's hodograph,
the interlacing test, Nyquist's criterion and the loop margins (split from
:mod:`symstab.results`; like it, no engine is imported)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import sympy as sp

from ..input.models import Polynomial
from ..results import ArgumentCertificate, Inertia, Rendered, Verdict

__all__ = ["ArgumentCertificate", "Mikhailov", "Interlacing", "Nyquist", "MimoNyquist",
           "Margins", "Bode", "wrap_degrees"]


@dataclass(frozen=True, repr=False)
class Mikhailov(Rendered):
    """Mikhailov's criterion (P4, P6): the argument increment of f(iω), ω ∈ [0, ∞).

    Attributes
    ----------
    polynomial : Polynomial or QuasiPolynomial
    n : int
        The degree (of the delay-free part for a quasi-polynomial).
    angle : sympy.Expr or None
        Φ = m·π/2 (exact); None when f has a zero on the imaginary axis.
    turns : int or None
        m = 2Φ/π, the number of quadrants passed (counter-clockwise positive).
    right : int
        Roots with Re λ > 0: (n − m)/2, or from exact inertia when ``on_axis``.
    verdict : Verdict
    on_axis : tuple of sympy.Expr
        The frequencies ω ≥ 0 with f(iω) = 0 (exact), where the hodograph passes
        through the origin and no count is defined.
    method : str
        ``"certified"``, ``"ode"`` or ``"exact"`` (Cauchy index).
    certificate : ArgumentCertificate or None
    finitized : bool
        Whether the drawing uses g(t) = (1 − t)^n f(i t/(1 − t)) (P6).
    samples : (t, g(t)) and (ω, f(iω)) numpy arrays for drawing
    """

    polynomial: Any
    n: int
    angle: sp.Expr | None
    turns: int | None
    right: int
    verdict: Verdict
    on_axis: tuple[sp.Expr, ...] = ()
    method: str = "certified"
    certificate: ArgumentCertificate | None = None
    finitized: bool = True
    samples: dict = field(default_factory=dict, compare=False)

    def plot(self, ax=None, *, finitized: bool | None = None, **kwargs):
        """The hodograph with the origin marked and the turn count shown; ``kwargs``
        (``color``, ``label``, ``linestyle``) go to the curve."""
        from ..render import plots

        return plots.mikhailov(self, ax=ax,
                               finitized=self.finitized if finitized is None else finitized,
                               **kwargs)

    def __repr__(self) -> str:
        return (f"Mikhailov({self.polynomial}, turns={self.turns}, right={self.right}, "
                f"verdict={self.verdict.name})")


@dataclass(frozen=True, repr=False)
class Interlacing(Rendered):
    """The interlacing form of Mikhailov's criterion (P5, Hermite–Biehler).

    f(iω) = u(ω) + i·v(ω); f (with a_n > 0) is asymptotically stable iff a_0·a_1 > 0
    and the non-negative roots of u and v are real, simple and alternate,
    0 = ω_0 < ω_1 < … < ω_{n−1}, n of them in all.

    Attributes
    ----------
    polynomial : Polynomial
    u, v : sympy.Expr
        Real and imaginary parts of f(iω) as polynomials in ``omega``.
    u_roots, v_roots : tuple of sympy.Expr
        Their distinct non-negative real roots, exact, ascending.
    alternate : bool
        Whether the roots alternate as required (n in all, starting with v's root 0).
    verdict : Verdict
        Asymptotically stable exactly when ``alternate`` and a_0·a_1 > 0; otherwise
        the exact verdict (marginal or unstable) from exact inertia.
    """

    polynomial: Polynomial
    u: sp.Expr
    v: sp.Expr
    u_roots: tuple[sp.Expr, ...]
    v_roots: tuple[sp.Expr, ...]
    alternate: bool
    verdict: Verdict

    def plot(self, ax=None):
        """u(ω) and v(ω) with their roots marked."""
        from ..render import plots

        return plots.interlacing(self, ax=ax)

    @property
    def sequence(self) -> tuple[tuple[str, sp.Expr], ...]:
        """All roots ascending, each labelled ``"u"`` or ``"v"``."""
        both = [("u", r) for r in self.u_roots] + [("v", r) for r in self.v_roots]
        return tuple(sorted(both, key=lambda x: (x[1], x[0])))

    def __repr__(self) -> str:
        return f"Interlacing({self.polynomial}, alternate={self.alternate})"


class _LoopModels:
    """The loop of a result with ``open_loop`` and ``gain``, back out as models."""

    def loop(self, closed: bool = False):
        """K·W as a symstab ``TransferFunction``, or the closed loop K W/(1 + K W)
        (rational loops; exact, nothing cancelled)."""
        return _loop_model(self.open_loop, self.gain, closed)

    def to_control(self, closed: bool = False):
        """The loop (or the closed loop) as a python-control transfer function."""
        return self.loop(closed).to_control()

    def to_sympy(self, closed: bool = False):
        """The loop (or the closed loop) as a sympy.physics.control transfer function."""
        return self.loop(closed).to_sympy()


@dataclass(frozen=True, repr=False)
class Nyquist(_LoopModels, Rendered):
    """Nyquist's criterion (P13) for the loop K·W(λ)·e^{−λτ} closed by unit feedback.

    Attributes
    ----------
    open_loop : TransferFunction
    gain : sympy.Rational
    open_loop_right : int
        k: open-loop poles with Re λ > 0 (exact inertia of M).
    open_loop_axis : tuple of sympy.Expr
        Frequencies ω ≥ 0 of open-loop poles on the imaginary axis (exact).  The
        Nyquist contour passes them by small semicircles to the *right*, so they count
        as left-half-plane poles (not in k).
    encirclements : int or None
        Counter-clockwise encirclements of −1 by K·W(iω)e^{−iωτ}, ω from −∞ to ∞
        (along the indented contour): k − Z.  None when the plot passes through −1.
    closed_loop_right : int or None
        Z: closed-loop roots (of M + K·N·e^{−λτ}) with Re λ > 0.
    closed_loop_axis : tuple of sympy.Expr
        Frequencies ω ≥ 0 of closed-loop roots on the axis (the plot passes through −1).
    verdict : Verdict
        Of the closed loop: marginal (not unstable) when its only boundary roots are
        simple axis roots.
    certificate : ArgumentCertificate or None
        Of the closed-loop count (certified argument increment).
    omega_cut : sympy.Rational or None
        With a delay: the frequency Ω beyond which ``|K·N(iω)| < |M(iω)|``, so that the rest
        of the increment is M's plus a principal value (the exact tail).
    samples : ω, t and K·W values for drawing
    hidden_modes : sympy.Expr or None
        The factor that N and M share (monic), when they are not coprime: modes that the
        loop's input or output does not see.  Nothing is cancelled — the closed-loop
        polynomial M + K·N keeps the factor, so :attr:`verdict` is of **internal**
        stability; an unstable shared factor makes it unstable whatever the plot shows.
    hidden_inertia : Inertia or None
        Roots of :attr:`hidden_modes` left, on and right of the imaginary axis.
    """

    open_loop: Any
    gain: sp.Expr
    open_loop_right: int
    open_loop_axis: tuple[sp.Expr, ...]
    encirclements: int | None
    closed_loop_right: int | None
    closed_loop_axis: tuple[sp.Expr, ...]
    verdict: Verdict
    certificate: ArgumentCertificate | None = None
    omega_cut: sp.Expr | None = None
    samples: dict = field(default_factory=dict, compare=False)
    hidden_modes: sp.Expr | None = None
    hidden_inertia: Inertia | None = None

    @property
    def indentation(self) -> str:
        return "right" if self.open_loop_axis else "none"

    def plot(self, ax=None, *, finitized: bool = False, compress: bool | None = None,
             radius: float | None = None, xlim=None, ylim=None, **kwargs):
        """The Nyquist diagram, linear inside a radius that holds −1 and the interesting
        part, compressed (dashed) beyond, the contour closed by its arcs at infinity at
        poles on the axis, −1 at −1 (see :func:`symstab.render.plots.nyquist`);
        ``compress=False``, ``radius``, ``xlim``/``ylim`` override; ``kwargs`` go to the
        curve."""
        from ..render import plots

        return plots.nyquist(self, ax=ax, finitized=finitized, compress=compress,
                             radius=radius, xlim=xlim, ylim=ylim, **kwargs)

    def __repr__(self) -> str:
        return (f"Nyquist({self.open_loop}, gain={self.gain}, k={self.open_loop_right}, "
                f"encirclements={self.encirclements}, Z={self.closed_loop_right})")


def wrap_degrees(angle: float) -> float:
    """An angle in degrees reduced to (−180, 180].

    >>> wrap_degrees(404.5), wrap_degrees(-180.0), wrap_degrees(180.0)
    (44.5, 180.0, 180.0)
    """
    x = math.fmod(angle, 360.0)
    if x <= -180.0:
        x += 360.0
    elif x > 180.0:
        x -= 360.0
    return x


@dataclass(frozen=True, repr=False)
class Margins(_LoopModels, Rendered):
    """Gain, phase and delay margins of the loop K·W(λ)·e^{−λτ} (unit feedback).

    Attributes
    ----------
    open_loop : TransferFunction
    gain : sympy.Rational
    gain_crossovers : tuple of float
        Every ω > 0 with ``|K W(iω)| = 1`` (roots of ``|M(iω)|² − K²|N(iω)|²``, isolated
        exactly, refined to ``digits``).
    phase_margins : tuple of float
        At each gain crossover: 180° + φ(ω_c), the phase φ of K W(iω) taken modulo 360°
        into (−360°, 0°] — a value in (−180°, 180°], the convention of MATLAB ``margin``
        / ``allmargin`` and python-control ``stability_margins`` (``2/(s − 1)``: 60°).
    phase_crossovers : tuple of float
        Every ω ≥ 0 where K W(iω) is real and negative — ω = 0 included when the loop's
        DC gain is finite and negative (``2/(s − 1)``: phase −180° at DC).
    gain_margins : tuple of float
        ``1/|K W(iω)|`` at each phase crossover (a factor; 20·log10 for dB).  A margin
        below 1 means that *reducing* the gain by that factor destabilises.
    delay_margin : float or None
        The smallest extra delay that destabilises the closed loop (min over gain
        crossovers of (phase margin mod 360°)/ω; ``inf`` without a gain crossover); None
        when it is not stable.
    stable : bool
        Whether the closed loop is asymptotically stable (by :func:`nyquist`).
    exact_gain_crossovers, exact_phase_crossovers : tuple of sympy.Expr
        The crossovers as exact algebraic numbers where they are (no delay for the
        phase crossovers); properties over ``gain_crossover_roots`` /
        ``phase_crossover_roots`` (isolated roots), built when first read.
    digits : int
    unwrapped_phase_margins : tuple of float
        At each gain crossover: 180° + the **unwrapped** phase φ(ω_c) in degrees — the
        continuous Bode phase that starts at the exact low-frequency asymptote (−90° per
        pole at the origin, +90° per zero at the origin, +180° when the low-frequency
        gain is negative), the delay's −ωτ included, −180° per axis pole passed on the
        right — not reduced modulo 360° (``2/(s − 1)``: 420°; ``4e^{−5s}/(s + 1)³``:
        −326.03° where the peers say 33.97°).
    modulus_margin : float or None
        sm = ``min |1 + K W(iω)|`` over ω ∈ [0, ∞] — the distance of the Nyquist curve to
        −1 —, exactly located (a real root of the derivative of the rational function
        ``|1 + L|²`` of ω, or an end); 0 when a closed-loop root is on the axis.  A
        delayed loop's is certified by branch and bound on balls (enclosed to a relative
        1e-10, :func:`symstab.frequency.loops.delayed_min_abs_ratio`).  ``sensitivity_peak``
        Ms = 1/sm.
    modulus_margin_frequency : float or None
        Where it is attained (``inf``: approached as ω → ∞).
    sensitivity_minima : tuple of (ω, value)
        The interior local minima (0 < ω < ∞); python-control's ``stability_margins``
        reports the smallest of these only (``inf`` when there is none), so it differs
        when the minimum is at ω = 0 or ω → ∞.
    """

    open_loop: Any
    gain: sp.Expr
    gain_crossovers: tuple[float, ...]
    phase_margins: tuple[float, ...]
    phase_crossovers: tuple[float, ...]
    gain_margins: tuple[float, ...]
    delay_margin: float | None
    stable: bool
    gain_crossover_roots: tuple = field(default=(), repr=False, compare=False,
                                        metadata={"json": False})
    phase_crossover_roots: tuple = field(default=(), repr=False, compare=False,
                                         metadata={"json": False})
    digits: int = 15
    #: the sample time of a discrete loop (None: continuous); frequencies in rad/s
    dt: sp.Expr | None = None
    unwrapped_phase_margins: tuple[float, ...] = ()
    #: () -> (sm, its frequency, interior minima): computed when first read
    modulus_data: Any = field(default=None, repr=False, compare=False,
                              metadata={"json": False})
    _json_views = ("wrapped_phase_margins", "phase_margin", "gain_margin",
                   "modulus_margin", "modulus_margin_frequency", "sensitivity_minima",
                   "sensitivity_peak",
                   "phase_margin_frequency", "gain_margin_frequency",
                   "exact_gain_crossovers", "exact_phase_crossovers", "delay_margin_samples")

    @property
    def delay_margin_samples(self) -> float | None:
        """A discrete loop's delay margin in sample periods (MATLAB's convention for
        discrete systems); None for a continuous loop or without a delay margin."""
        if self.dt is None or self.delay_margin is None:
            return None
        return self.delay_margin / float(self.dt)

    @property
    def exact_gain_crossovers(self) -> tuple[sp.Expr, ...]:
        """The gain crossovers as exact algebraic numbers (built on first use)."""
        return tuple(getattr(r, "value", r) for r in self.gain_crossover_roots)

    @property
    def exact_phase_crossovers(self) -> tuple[sp.Expr, ...]:
        """The phase crossovers as exact algebraic numbers (no delay; built on first use)."""
        return tuple(getattr(r, "value", r) for r in self.phase_crossover_roots)

    def _pm_index(self) -> int | None:
        if not self.phase_margins:
            return None
        return min(range(len(self.phase_margins)), key=lambda k: abs(self.phase_margins[k]))

    def _gm_index(self) -> int | None:
        finite = [k for k, g in enumerate(self.gain_margins) if 0 < g < math.inf]
        if not finite:
            return None
        return min(finite, key=lambda k: abs(math.log(self.gain_margins[k])))

    @property
    def phase_margin(self) -> float:
        """The phase margin as MATLAB and python-control report it: of the
        :attr:`phase_margins`, the one smallest in absolute value (degrees); ``inf``
        without a gain crossover."""
        k = self._pm_index()
        return math.inf if k is None else self.phase_margins[k]

    @property
    def phase_margin_frequency(self) -> float:
        """The gain crossover of :attr:`phase_margin` (MATLAB's ``Wcp``, python-control's
        ``wgc``); ``nan`` without one."""
        k = self._pm_index()
        return math.nan if k is None else self.gain_crossovers[k]

    @property
    def gain_margin(self) -> float:
        """The gain margin as MATLAB and python-control report it: of the
        :attr:`gain_margins`, the one closest to 1 on a log scale (a factor); ``inf``
        without a phase crossover."""
        k = self._gm_index()
        return math.inf if k is None else self.gain_margins[k]

    @property
    def gain_margin_frequency(self) -> float:
        """The phase crossover of :attr:`gain_margin` (MATLAB's ``Wcg``, python-control's
        ``wpc``); ``nan`` without one."""
        k = self._gm_index()
        return math.nan if k is None else self.phase_crossovers[k]

    @cached_property
    def _modulus(self) -> tuple:
        return self.modulus_data() if self.modulus_data is not None else (None, None, ())

    @property
    def modulus_margin(self) -> float | None:
        """sm = ``min |1 + K W(iω)|`` over ω ∈ [0, ∞] (built when first read)."""
        return self._modulus[0]

    @property
    def modulus_margin_frequency(self) -> float | None:
        """Where the modulus margin is attained (``inf``: approached as ω → ∞)."""
        return self._modulus[1]

    @property
    def sensitivity_minima(self) -> tuple[tuple[float, float], ...]:
        """The interior local minima (ω, ``|1 + L|``), 0 < ω < ∞."""
        return self._modulus[2]

    @property
    def sensitivity_peak(self) -> float | None:
        """Ms = ``max |S(iω)|`` = 1/sm (``inf`` when a closed-loop root is on the axis)."""
        if self.modulus_margin is None:
            return None
        return math.inf if self.modulus_margin == 0 else 1 / self.modulus_margin

    @property
    def wrapped_phase_margins(self) -> tuple[float, ...]:
        """The phase margins in (−180°, 180°] (the same as :attr:`phase_margins`; kept
        for code written against version 0.2)."""
        return self.phase_margins

    def plot(self, ax=None, **kwargs):
        """A Bode diagram (gain in dB, unwrapped phase) with the crossovers marked;
        returns both axes as ``(gain, phase)``."""
        from ..render import plots

        return plots.bode(self, ax=ax, **kwargs)

    def __repr__(self) -> str:
        return (f"Margins({self.open_loop}, gain_margin={self.gain_margin}, "
                f"phase_margin={self.phase_margin}, delay_margin={self.delay_margin})")


@dataclass(frozen=True, repr=False)
class Bode(Rendered):
    """A loop's frequency response with its margins (:func:`symstab.bode`).

    Attributes
    ----------
    margins : Margins
        The exact or certified crossovers and margins (the numbers the figure marks).
    omega : numpy.ndarray
        The frequencies (rad/s).
    response : numpy.ndarray
        K·W(iω)e^{−iωτ} there (complex; K·W(e^{iωh}) for a discrete loop).
    phase : numpy.ndarray
        The continuous (unwrapped) phase in degrees, anchored on the certified value at
        the first gain crossover; ``wrapped_phase`` is it in (−180°, 180°].
    """

    margins: Margins
    omega: Any = field(repr=False)
    response: Any = field(repr=False)
    phase: Any = field(repr=False)
    _json_views = ("magnitude",)

    @property
    def magnitude(self):
        """``|K W(iω)|`` (a factor, as python-control's ``frequency_response``)."""
        import numpy as np

        return np.abs(self.response)

    @property
    def magnitude_db(self):
        """``20·log10 |K W(iω)|`` (dB, as MATLAB's ``bode`` draws it)."""
        import numpy as np

        with np.errstate(divide="ignore"):
            return 20 * np.log10(self.magnitude)

    @property
    def wrapped_phase(self):
        """The phase in degrees reduced into (−180°, 180°]."""
        import numpy as np

        return -(np.mod(-self.phase + 180, 360) - 180)

    def to_numpy(self):
        """A structured array of ``omega``, ``magnitude`` (a factor) and ``phase`` (the
        unwrapped phase, degrees)."""
        import numpy as np

        out = np.empty(len(self.omega), dtype=[("omega", "f8"), ("magnitude", "f8"),
                                                ("phase", "f8")])
        out["omega"], out["magnitude"], out["phase"] = self.omega, self.magnitude, self.phase
        return out

    def plot(self, ax=None, **kwargs):
        """The Bode diagram of this data with the margins marked (two panels; returns
        ``(gain, phase)`` axes)."""
        from ..render import plots

        return plots.bode(self, ax=ax, **kwargs)

    def __repr__(self) -> str:
        return (f"Bode({self.margins.open_loop}, {len(self.omega)} frequencies, "
                f"gain_margin={self.margins.gain_margin}, "
                f"phase_margin={self.margins.phase_margin})")


def _loop_model(tf, gain, closed: bool):
    """K·W, or K·N/(M + K·N) (the closed loop, exact) as a ``TransferFunction``."""
    from ..input.models import TransferFunction

    K = sp.Rational(gain)
    num = [K * c for c in tf.num]
    if not closed:
        return TransferFunction(tuple(num), tuple(tf.den), tf.var, tf.delay,
                                tf.floats_converted, tf.dt)
    if tf.delay:
        from ..errors import InputError

        raise InputError("the closed loop of a delayed loop is not a rational transfer "
                         "function", value=tf)
    n = max(len(num), len(tf.den))
    pad = [sp.Integer(0)] * (n - len(num)) + num
    den = [sp.Integer(0)] * (n - len(tf.den)) + list(tf.den)
    cl = [a + b for a, b in zip(pad, den, strict=True)]
    while cl and cl[0] == 0:
        cl.pop(0)
    return TransferFunction(tuple(num), tuple(cl), tf.var, sp.Integer(0), tf.floats_converted,
                            tf.dt)


@dataclass(frozen=True, repr=False)
class MimoNyquist(Rendered):
    """The generalized Nyquist criterion for a multi-input multi-output loop L·K in unit
    negative feedback (u = −K y).

    Attributes
    ----------
    loop : TransferMatrix or StateSpace
    feedback : sympy.Matrix
        K (the identity by default).
    open_loop_poles : Polynomial
        φ_ol: det(λE − A) of a state-space loop (every mode), or the McMillan
        denominator (least common denominator of all minors) of a transfer matrix.
    closed_loop : Polynomial
        φ_cl = φ_ol · det(I + L K): the closed-loop characteristic polynomial.
    open_loop_right : int
        P: roots of φ_ol with Re λ > 0 (exact).
    open_loop_axis : tuple of sympy.Expr
        Frequencies of open-loop poles on the axis (the contour passes them on the right).
    encirclements : int or None
        N = P − Z: counter-clockwise encirclements of 0 by det(I + L(iω)K), ω from −∞
        to ∞; None when a closed-loop root is on the axis.
    closed_loop_right : int or None
        Z: closed-loop roots with Re λ > 0 (exact inertia of φ_cl).
    closed_loop_axis : tuple of sympy.Expr
    verdict : Verdict
    certificate : ArgumentCertificate or None
        Of the winding of φ_cl (exact, or the certified engine with method="certified").
    samples : dict
        ω, the characteristic loci (eigenvalues of L(iω)K) and det(I + L(iω)K).
    hidden_modes : sympy.Expr or None
        The product of the factors the entries' numerators and denominators share as
        typed (not cancelled): hidden modes, counted in φ_ol and φ_cl — the verdict is of
        internal stability, as for a single-input single-output loop.
    hidden_inertia : Inertia or None
        Roots of :attr:`hidden_modes` left, on and right of the imaginary axis.
    """

    loop: Any
    feedback: Any
    open_loop_poles: Polynomial
    closed_loop: Polynomial
    open_loop_right: int
    open_loop_axis: tuple[sp.Expr, ...]
    encirclements: int | None
    closed_loop_right: int | None
    closed_loop_axis: tuple[sp.Expr, ...]
    verdict: Verdict
    certificate: ArgumentCertificate | None = None
    sampler: Any = field(default=None, repr=False, compare=False, metadata={"json": False})
    hidden_modes: sp.Expr | None = None
    hidden_inertia: Inertia | None = None

    @cached_property
    def samples(self) -> dict:
        """ω, the characteristic loci and det(I + L(iω)K), computed when first read (for
        the figure; the verdict never needs them)."""
        return self.sampler() if self.sampler is not None else {}

    def to_control(self):
        """The open loop L as python-control's model: a MIMO ``TransferFunction`` with
        the entries' numerators and denominators as typed (floats), or a ``StateSpace``;
        channel delays, which python-control cannot hold exactly, are refused."""
        import control  # optional dependency

        loop = self.loop
        if hasattr(loop, "A"):
            mats = [[[float(v) for v in row] for row in getattr(loop, k).tolist()]
                    for k in "ABCD"]
            return control.ss(*mats, float(loop.dt)) if loop.dt is not None else \
                control.ss(*mats)
        if loop.delays is not None:
            from ..errors import InputError

            raise InputError("python-control has no exact delay: the channels' delays "
                             "stay in symstab", value=loop)
        x = loop.var

        def coeffs(e):
            return [float(c) for c in sp.Poly(e, x).all_coeffs()] if e != 0 else [0.0]
        p, m = loop.shape
        num = [[coeffs(loop.numerators[i, j]) for j in range(m)] for i in range(p)]
        den = [[coeffs(loop.denominators[i, j]) for j in range(m)] for i in range(p)]
        return control.tf(num, den, float(loop.dt)) if loop.dt is not None else \
            control.tf(num, den)

    def to_sympy(self):
        """The open loop L as sympy.physics.control's ``TransferFunctionMatrix`` (exact,
        entries as typed; a channel delay kept in its numerator) or ``StateSpace``."""
        from sympy.physics.control import StateSpace as SympySS
        from sympy.physics.control import TransferFunction as SympyTF
        from sympy.physics.control import TransferFunctionMatrix

        loop = self.loop
        if hasattr(loop, "A"):
            return SympySS(loop.A, loop.B, loop.C, loop.D)
        x = loop.var
        p, m = loop.shape
        rows = []
        for i in range(p):
            row = []
            for j in range(m):
                tau = loop.delays[i, j] if loop.delays is not None else 0
                num = loop.numerators[i, j] * (sp.exp(-tau * x) if tau else 1)
                row.append(SympyTF(num, loop.denominators[i, j], x))
            rows.append(row)
        return TransferFunctionMatrix(rows)

    def plot(self, ax=None, **kwargs):
        """The characteristic loci (eigenvalues of L(iω)K, ω ≥ 0 and its mirror) with
        the point −1."""
        from ..render import plots

        return plots.characteristic_loci(self, ax=ax, **kwargs)

    def __repr__(self) -> str:
        return (f"MimoNyquist(P={self.open_loop_right}, N={self.encirclements}, "
                f"Z={self.closed_loop_right}, {self.verdict.name})")

"""One system, every form it can be given in: the same verdict, the same P, Z and hidden
modes, equal to an independent exact oracle.

Random loops with a *planted* shared factor (a hidden mode, stable or not) are written as
strings, coefficient pairs, symstab models, python-control ``tf``/``ss``, scipy
``lti``/``dlti`` and sympy ``TransferFunction``/``TransferFunctionMatrix``/
``StateSpace``; state-space models carry uncontrollable or unobservable modes.  The oracle
is sympy's exact complex root isolation (``Poly.intervals(all=True)``) of the closed-loop
polynomial computed here from scratch — none of symstab's engines."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import symstab

control = pytest.importorskip("control")
signal = pytest.importorskip("scipy.signal")
from sympy.physics.control import StateSpace as SymSS  # noqa: E402
from sympy.physics.control import TransferFunction as SymTF  # noqa: E402
from sympy.physics.control import TransferFunctionMatrix  # noqa: E402

s, z = sp.symbols("s z")
SETTINGS = settings(max_examples=25, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


def right_roots(poly: sp.Poly) -> int:
    """Roots with Re > 0, counted with multiplicity, by sympy's exact isolating
    intervals and rectangles (refined until each lies on one side of the axis)."""
    count = 0
    for f, mult in sp.factor_list(poly.as_expr(), poly.gen)[1]:
        f = sp.Poly(f, poly.gen)
        if f.degree() < 1:
            continue
        for eps in (None, sp.Rational(1, 10**6), sp.Rational(1, 10**15)):
            real, cplx = f.intervals(all=True, eps=eps) if eps else f.intervals(all=True)
            spans = [(a, b) for (a, b), _ in real]
            spans += [(sp.re(c1), sp.re(c2)) for (c1, c2), _ in cplx]
            if all(lo > 0 or hi < 0 for lo, hi in spans):
                count += mult * sum(1 for lo, _ in spans if lo > 0)
                break
        else:
            raise OnTheAxis(f)
    return count


class OnTheAxis(Exception):
    """The oracle found a root on the boundary: such draws are skipped (the boundary
    cases have their own tests)."""


def same_factor(expr: sp.Expr, h: sp.Poly) -> bool:
    """expr (in whatever variable the form named) is the polynomial h."""
    (x,) = expr.free_symbols
    return sp.Poly(expr, x).all_coeffs() == h.monic().all_coeffs()


def outside_circle(poly: sp.Poly) -> int:
    """Roots with |z| > 1, with multiplicity (mpmath at 60 digits, separated by 1e-20)."""
    import mpmath

    with mpmath.workdps(60):
        roots = mpmath.polyroots([mpmath.mpf(sp.Rational(c).p) / sp.Rational(c).q
                                  for c in poly.all_coeffs()], maxsteps=400, extraprec=400)
        mods = [abs(r) for r in roots]
    if not all(abs(m - 1) > mpmath.mpf(10) ** -20 for m in mods):
        raise OnTheAxis(poly)
    return sum(1 for m in mods if m > 1)


@st.composite
def siso_loops(draw):
    """(N, M, h): N and M share the planted factor h = x − r (as typed, not cancelled)."""
    M = sp.Poly(1, s)
    for _ in range(draw(st.integers(1, 3))):
        M *= sp.Poly(s + draw(st.sampled_from([-2, -1, 1, 2, 3, 5])), s)
    k = draw(st.sampled_from([-3, 1, 2, 7, 20]))
    N = sp.Poly(k, s)
    if draw(st.booleans()) and M.degree() > 1:
        N *= sp.Poly(s + draw(st.sampled_from([-1, 1, 4])), s)
    r = draw(st.sampled_from([-4, -1, 1, 3]))  # the hidden mode (unstable when r > 0)
    h = sp.Poly(s - r, s)
    return N * h, M * h, h


def siso_forms(N: sp.Poly, M: sp.Poly, h: sp.Poly):
    num, den = [int(c) for c in N.all_coeffs()], [int(c) for c in M.all_coeffs()]
    n_red, _ = sp.div(N, h)
    m_red, _ = sp.div(M, h)
    text = f"({n_red.as_expr()})({h.as_expr()})/(({m_red.as_expr()})({h.as_expr()}))"
    yield "string", text.replace("**", "^")
    yield "pair", (num, den)
    yield "numpy", (np.array(num, dtype=float), np.array(den, dtype=float))
    yield "model", symstab.TransferFunction(tuple(map(sp.Integer, num)),
                                            tuple(map(sp.Integer, den)), s)
    yield "control tf", control.tf(num, den)
    yield "scipy lti", signal.lti(num, den)
    yield "sympy tf", SymTF(N.as_expr(), M.as_expr(), s)


@SETTINGS
@given(siso_loops())
def test_siso_loops_in_every_form(loop):
    N, M, h = loop
    try:
        Z, P, hidden_right = right_roots(N + M), right_roots(M), right_roots(h)
    except OnTheAxis:
        assume(False)
    seen = set()
    for name, form in siso_forms(N, M, h):
        r = symstab.nyquist(form)
        assert (r.open_loop_right, r.closed_loop_right) == (P, Z), name
        assert r.hidden_modes is not None and same_factor(r.hidden_modes, h), name
        assert r.hidden_inertia.right == hidden_right, name
        assert r.verdict.name == ("ASYMPTOTICALLY_STABLE" if Z == 0 else "UNSTABLE"), name
        m = symstab.margins(form)
        assert m.stable is (Z == 0), name
        seen.add(name)
    assert len(seen) == 7


@st.composite
def mimo_loops(draw):
    """A 2×2 loop: diagonal entries k/(x + a), one off-diagonal entry, and one entry with
    a planted shared factor (x − r)."""
    a = [draw(st.sampled_from([1, 2, 3, -1])) for _ in range(2)]
    k = [draw(st.sampled_from([1, 2, 5])) for _ in range(2)]
    c = draw(st.sampled_from([0, 1, -2]))
    r = draw(st.sampled_from([-3, 2]))
    where = draw(st.sampled_from([(0, 0), (1, 1), (0, 1)]))
    nums = [[sp.Integer(k[0]), sp.Integer(c)], [sp.Integer(0), sp.Integer(k[1])]]
    dens = [[s + a[0], s + 4], [sp.Integer(1), s + a[1]]]
    i, j = where
    if nums[i][j] == 0:
        nums[i][j] = sp.Integer(1)
    nums[i][j] = nums[i][j] * (s - r)
    dens[i][j] = dens[i][j] * (s - r)
    return nums, dens, s - r


def _mimo_oracle(nums, dens, h) -> tuple[int, int]:
    """(P, Z) from scratch: the McMillan denominator of the cancelled matrix (lcm of every
    minor's denominator, sympy cancel) times the hidden factor, and φ_cl = φ_ol·det(I+L)."""
    L = sp.Matrix(2, 2, [sp.cancel(nums[i][j] / dens[i][j]) for i in range(2) for j in range(2)])
    minors = [L[i, j] for i in range(2) for j in range(2)] + [L.det()]
    phi = sp.Integer(1)
    for m in minors:
        phi = sp.lcm(phi, sp.fraction(sp.cancel(m))[1])
    phi = sp.Poly(phi * h, s)
    cl = sp.Poly(sp.cancel(phi.as_expr() * (sp.eye(2) + L).det()), s)
    return right_roots(phi), right_roots(cl)


def mimo_forms(nums, dens):
    text = "; ".join(", ".join(f"({nums[i][j]})/({dens[i][j]})" for j in range(2))
                     for i in range(2)).replace("**", "^")
    yield "string", text
    yield "nested strings", [[f"({nums[i][j]})/({dens[i][j]})" for j in range(2)]
                             for i in range(2)]

    def coeffs(e):
        return [int(c) for c in sp.Poly(e, s).all_coeffs()]
    yield "control tf", control.tf([[coeffs(nums[i][j]) for j in range(2)] for i in range(2)],
                                   [[coeffs(dens[i][j]) for j in range(2)] for i in range(2)])
    yield "sympy TFM", TransferFunctionMatrix([[SymTF(nums[i][j], dens[i][j], s)
                                                for j in range(2)] for i in range(2)])
    yield "model", symstab.TransferMatrix(
        sp.Matrix(2, 2, [nums[i][j] / dens[i][j] for i in range(2) for j in range(2)]), s,
        denominators=[[dens[i][j] for j in range(2)] for i in range(2)])


@SETTINGS
@given(mimo_loops())
def test_mimo_loops_in_every_form(loop):
    nums, dens, h = loop
    try:
        P, Z = _mimo_oracle(nums, dens, h)
    except OnTheAxis:
        assume(False)
    for name, form in mimo_forms(nums, dens):
        r = symstab.nyquist(form)
        assert (r.open_loop_right, r.closed_loop_right) == (P, Z), name
        assert same_factor(r.hidden_modes, sp.Poly(h, s)), name
        assert r.verdict.name == ("ASYMPTOTICALLY_STABLE" if Z == 0 else "UNSTABLE"), name


@st.composite
def discrete_loops(draw):
    M = sp.Poly(1, z)
    for _ in range(draw(st.integers(1, 3))):
        M *= sp.Poly(z - sp.Rational(draw(st.sampled_from([-9, -5, 1, 3, 6, 15])), 10), z)
    k = sp.Rational(draw(st.sampled_from([1, 2, 5, -3])), 10)
    r = sp.Rational(draw(st.sampled_from([-5, 3, 20])), 10)  # hidden: z = 2 is unstable
    h = sp.Poly(z - r, z)
    return sp.Poly(k, z) * h, M * h, h


@SETTINGS
@given(discrete_loops())
def test_discrete_loops_in_every_form(loop):
    N, M, h = loop
    try:
        Z = outside_circle(N + M)
    except OnTheAxis:
        assume(False)
    dt = 0.1
    num = [float(c) for c in N.all_coeffs()]
    den = [float(c) for c in M.all_coeffs()]
    forms = [("string", (f"({sp.div(N, h)[0].as_expr()})({h.as_expr()})/"
                         f"(({sp.div(M, h)[0].as_expr()})({h.as_expr()}))").replace("**", "^"),
              {"dt": dt}),
             ("control tf", control.tf(num, den, dt), {}),
             ("scipy dlti", signal.dlti(num, den, dt=dt), {})]
    for name, form, kw in forms:
        r = symstab.nyquist(form, floats="decimal", **kw)
        assert r.closed_loop_right == Z, name
        assert r.verdict.name == ("ASYMPTOTICALLY_STABLE" if Z == 0 else "UNSTABLE"), name


@st.composite
def state_space(draw):
    """A 3-state SISO system in which one mode (λ = m) is uncontrollable or unobservable."""
    m = draw(st.sampled_from([-2, 1, 3]))
    a1, a2 = draw(st.sampled_from([-1, -3, 2])), draw(st.sampled_from([-4, -1]))
    A = sp.Matrix([[a1, 1, 0], [0, a2, 0], [0, 0, m]])
    if draw(st.booleans()):  # mode m uncontrollable: no input reaches the third state
        B, C = sp.Matrix([0, 1, 0]), sp.Matrix([[1, 0, 1]])
    else:  # unobservable: the output never sees it
        B, C = sp.Matrix([0, 1, 1]), sp.Matrix([[1, 0, 0]])
    k = draw(st.sampled_from([1, 4, -2]))
    return A, B * k, C, sp.Matrix([[0]])


@SETTINGS
@given(state_space())
def test_state_space_models_in_every_form(sys_):
    A, B, C, D = sys_
    lam = sp.Symbol("lambda")
    ol = sp.Poly((lam * sp.eye(3) - A).det(), lam)
    cl = sp.Poly((lam * sp.eye(3) - (A - B * C)).det(), lam)  # u = −y, D = 0
    try:
        P, Z = right_roots(ol), right_roots(cl)
    except OnTheAxis:
        assume(False)
    An, Bn, Cn, Dn = (np.array(M.tolist(), dtype=float) for M in (A, B, C, D))
    forms = [("model", symstab.StateSpace(A, B, C, D)), ("tuple", (A, B, C, D)),
             ("control ss", control.ss(An, Bn, Cn, Dn)),
             ("scipy lti", signal.lti(An, Bn, Cn, Dn)),
             ("sympy ss", SymSS(A, B, C, D))]
    for name, form in forms:
        assert symstab.stability(form).name == ("ASYMPTOTICALLY_STABLE" if P == 0
                                                else "UNSTABLE"), name
        r = symstab.nyquist(form)
        assert (r.open_loop_right, r.closed_loop_right) == (P, Z), name

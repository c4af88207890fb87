"""Mikhailov's criterion and the certified argument engine against exact inertia."""

from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import symstab
from symstab.errors import InputError, PrecisionError
from symstab.numeric.argument import (
    argument_increment,
    finitized_axis,
    imaginary_axis,
)
from symstab.numeric.intervals import HAVE_FLINT
from tests.oracle import known_polynomial

BACKENDS = [False, True] if HAVE_FLINT else [False]


@settings(max_examples=400)
@given(known_polynomial(max_degree=40))
def test_certified_count_is_the_exact_inertia(case):
    coeffs, (left, imaginary, right), simple = case
    r = symstab.mikhailov(coeffs)
    assert r.right == right
    if imaginary:
        assert r.on_axis and r.turns is None and r.angle is None
        assert r.verdict is not symstab.Verdict.ASYMPTOTICALLY_STABLE
    else:
        assert r.turns == len(coeffs) - 1 - 2 * right
        assert r.angle == r.turns * sp.pi / 2
        assert r.certificate.exact and r.certificate.margin == 1.0
        assert (r.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE) == (right == 0)


@settings(max_examples=120)
@given(st.lists(st.integers(-20, 20), min_size=2, max_size=13).filter(lambda c: c[0] != 0))
def test_all_methods_and_backends_agree(coeffs):
    exact = symstab.mikhailov(coeffs, method="exact")
    for use_flint in BACKENDS:
        r = symstab.mikhailov(coeffs, use_flint=use_flint)
        assert (r.turns, r.right, r.on_axis) == (exact.turns, exact.right, exact.on_axis)
    assert symstab.inertia(coeffs).right == exact.right
    assert symstab.routh(coeffs).inertia.right == exact.right  # Mikhailov m agrees with Routh


@pytest.mark.slow
@pytest.mark.parametrize("coeffs", [
    [1, 3, 3, 1], [1, 2, 3, 4, 5, 6], [1, -1, 2, 1], [2, 1, 7, 3, 5, 1, 2],
    [1, 0.2, 4, 0.1, 3], [1, 10, 35, 50, 24]])
def test_paper_ode_agrees_with_the_certified_count(coeffs):
    ode = symstab.mikhailov(coeffs, method="ode")
    cert = symstab.mikhailov(coeffs)
    assert ode.turns == cert.turns
    assert ode.certificate.method == "ode" and ode.certificate.margin > 0.5


def test_lightly_damped_roots_near_the_axis():
    # (λ² + 2ζλ + 1)(λ² − 2ζλ + 4)(λ + 1) with ζ = 1e-9: two right roots 1e-9 off the axis
    z = Fraction(1, 10**9)
    p = sp.Poly((sp.Symbol("x")**2 + 2 * sp.Rational(z) * sp.Symbol("x") + 1)
                * (sp.Symbol("x")**2 - 2 * sp.Rational(z) * sp.Symbol("x") + 4)
                * (sp.Symbol("x") + 1))
    for use_flint in BACKENDS:
        r = symstab.mikhailov(p.all_coeffs(), use_flint=use_flint)
        assert (r.turns, r.right) == (1, 2)
    # numpy's roots cannot see the sign of a real part of 1e-9 reliably; the count is exact
    assert symstab.inertia(p.all_coeffs()).right == 2


def test_pieces_tile_the_path_and_their_signs_hold():
    path = finitized_axis([1, 2, 3, 4, 5, 6])
    cert = argument_increment(path)
    ends = sorted(cert.pieces)
    assert ends[0][0] == 0 and ends[-1][1] == 1
    for (_, b, _, _), (c, _, _, _) in zip(ends, ends[1:], strict=False):
        assert b == c
    for a, b, chart, sign in cert.pieces:
        t = np.linspace(float(a), float(b), 9)
        z = path.floats(t)
        part = z.real if chart == "u" else z.imag
        assert np.all(np.sign(part) == sign)


def test_increment_on_a_partial_path_matches_mpmath():
    coeffs = [1, 2, 3, 4, 5, 6]
    path = imaginary_axis(coeffs)
    for b in (Fraction(1, 2), Fraction(3, 2), Fraction(5, 1)):
        cert = argument_increment(path, 0, b)
        assert not cert.exact
        ws = np.linspace(0, float(b), 20001)
        phase = np.unwrap(np.angle(np.polyval(coeffs, 1j * ws)))
        expected = 2 * (phase[-1] - phase[0]) / np.pi
        assert cert.turns[0] <= expected + 1e-9 and expected - 1e-9 <= cert.turns[1]
        assert cert.turns[1] - cert.turns[0] < 1e-12


def test_zero_on_a_general_path_raises_instead_of_guessing():
    # λ² + 1 on the axis, bypassing the exact gcd check of mikhailov()
    with pytest.raises(PrecisionError, match="zero on the path"):
        argument_increment(imaginary_axis([1, 0, 1]), 0, 2, max_bits=128)


def test_root_on_the_axis_is_reported_exactly():
    r = symstab.mikhailov("(s^2 + 2)^2 (s + 1)")
    assert r.on_axis == (sp.sqrt(2),)
    assert r.verdict is symstab.Verdict.UNSTABLE  # repeated axis roots
    r = symstab.mikhailov("s (s + 1)")
    assert r.on_axis == (0,) and r.verdict is symstab.Verdict.MARGINALLY_STABLE


def test_paper_figure_1_pair():
    from symstab.paper import FIG1

    stable, unstable = FIG1
    assert symstab.mikhailov(stable).verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    r = symstab.mikhailov(unstable)
    assert r.verdict is symstab.Verdict.UNSTABLE and r.right == 2
    assert stable[1:] == unstable[1:] and stable[0] != unstable[0]  # only a_5 differs


def test_bad_input():
    with pytest.raises(InputError, match="numeric coefficients"):
        symstab.mikhailov("s^2 + k s + 1", "s")
    with pytest.raises(InputError, match="unknown method"):
        symstab.mikhailov("s + 1", method="fast")


@settings(max_examples=150)
@given(st.lists(st.integers(-9, 9), min_size=2, max_size=10).filter(lambda c: c[0] != 0))
def test_interlacing_agrees_with_routh(coeffs):
    r = symstab.interlacing(coeffs)
    assert r.verdict is symstab.stability(coeffs)
    if r.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE:
        assert r.alternate
        assert len(r.u_roots) + len(r.v_roots) == len(coeffs) - 1


def test_interlacing_exact_roots():
    r = symstab.interlacing("s^3 + 2 s^2 + 3 s + 1")
    assert r.u_roots == (sp.sqrt(2) / 2,) and r.v_roots == (0, sp.sqrt(3))
    assert [lab for lab, _ in r.sequence] == ["v", "u", "v"]
    assert r.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    r = symstab.interlacing("s^3 + s^2 + 2 s + 8")  # u root 2*sqrt(2) > v root sqrt(2)
    assert not r.alternate and r.verdict is symstab.Verdict.UNSTABLE


def test_renderings(tmp_path):
    import json

    r = symstab.mikhailov("s^3 + 3 s^2 + 3 s + 1")
    assert "m = 3 quadrants" in str(r) and "exact: m = 3 from the exact inertia" in str(r)
    c = symstab.mikhailov("s^3 + 3 s^2 + 3 s + 1", method="certified")
    assert "certified (exact)" in str(c) and c.certificate.pieces
    assert r"\Delta \arg" in r.to_latex()
    json.dumps(r.to_dict())
    json.dumps(symstab.interlacing("s^2 + s + 1").to_dict())
    mpmath.mp.dps = 15  # the ODE method must not have changed the global context


def test_flat_cluster_of_roots_near_the_axis_is_resolved():
    """A 5-fold pair 1e-4 off the axis: the full Taylor form (not the square-free split)
    certifies it directly, with either backend."""
    x = sp.Symbol("x")
    p = sp.Poly((x**2 + sp.Rational(2, 10**4) * x + 1) ** 5 * (x + 1), x)
    coeffs = [Fraction(int(a.p), int(a.q)) for a in p.all_coeffs()]
    for use_flint in BACKENDS:
        cert = argument_increment(finitized_axis(coeffs), use_flint=use_flint)
        assert cert.quarters == 11 and cert.bits <= 212

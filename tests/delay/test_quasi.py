"""Quasi-polynomials (P7): the model, the parser, and the certified Mikhailov count
against known stability sets of delay equations, 1e-4 either side of every boundary."""

import math

import mpmath
import pytest
import sympy as sp

import symstab
from symstab.errors import InputError, PrecisionError
from symstab.input.delay_forms import quasi_from_matrices
from symstab.input.parse import as_quasi_polynomial

S = sp.Symbol("s")


def test_parse_forms():
    q = as_quasi_polynomial("s^2 + 0.5 s + 1 + 0.6 exp(-s*tau)", "s")
    assert q.delays == (sp.Symbol("tau"),) and q.degree == 2 and q.is_retarded
    assert not q.is_numeric
    q = as_quasi_polynomial("λ^3 + 2λ^2 e^(-λ τ) + λ e^(-2λ) + 1", "lambda", at={"tau": 1})
    assert [t for t, _ in q.terms] == [0, 1, 2]
    assert q.terms[1][1] == (2, 0, 0) and q.terms[2][1] == (1, 0)
    assert q.delay_free().coeffs == (1, 2, 1, 1)
    # a common delay shifts away: e^{-s}(s + 1) + e^{-2s} has the roots of s + 1 + e^{-s}
    q = as_quasi_polynomial("exp(-s)(s + 1) + exp(-2 s)")
    assert q.terms == ((0, (1, 1)), (1, (1,)))


def test_neutral_equation_is_refused_with_the_reason():
    with pytest.raises(InputError, match="neutral.*take neutral ones"):
        as_quasi_polynomial("s (1 + 0.5 exp(-s)) + 1")
    with pytest.raises(InputError, match="not a delay factor"):
        as_quasi_polynomial("s + exp(-s^2)")
    with pytest.raises(InputError, match="constant factor|irrational constant E"):
        as_quasi_polynomial("s + exp(-s + 1)")


def test_from_matrices():
    # x'' = -x - x'(t - 1) as a system
    q = quasi_from_matrices([[0, 1], [-1, 0]], [([[0, 0], [0, -1]], 1)])
    assert q.terms == ((0, (1, 0, 1)), (1, (1, 0)))


# y'' + 0.5 y' + y + 0.6 y(t - tau) = 0: stable on [0, 1.0627809552),
# (3.4601846197, 6.7294372930), (12.1686749645, 12.3960936309)
BOUNDS = [1.0627809552, 3.4601846197, 6.7294372930, 12.1686749645, 12.3960936309]


def _stable(tau: float) -> bool:
    r = symstab.mikhailov("s^2 + 0.5 s + 1 + 0.6 exp(-s*tau)", "s", at={"tau": tau})
    return r.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE


@pytest.mark.parametrize("k, edge", list(enumerate(BOUNDS)))
def test_second_order_delay_equation_either_side_of_each_boundary(k, edge):
    inside_left = k % 2 == 0  # stable just left of BOUNDS[0], BOUNDS[2], BOUNDS[4]
    assert _stable(edge - 1e-4) == inside_left
    assert _stable(edge + 1e-4) == (not inside_left)


@pytest.mark.parametrize("tau, stable", [(0.5, True), (2, False), (5, True), (10, False),
                                         (12.3, True), (13, False), (20, False)])
def test_second_order_delay_equation_inside(tau, stable):
    assert _stable(tau) == stable


@pytest.mark.parametrize("c", [1, 2, 0.3])
def test_first_order_delay_equation(c):
    # y' = -c y(t - tau): stable iff 0 < c tau < pi/2
    for ct, stable in ((math.pi / 2 - 1e-4, True), (math.pi / 2 + 1e-4, False), (0.5, True)):
        r = symstab.mikhailov(f"s + {c} exp(-s tau)", "s", at={"tau": ct / c})
        assert (r.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE) == stable


def test_hayes_region():
    # y' = a y + b y(t - tau), tau = 1, a = 1/2: stable iff a < -b < sqrt(xi^2 + a^2),
    # xi in (0, pi) with xi = a tan xi
    a = 0.5
    xi = mpmath.findroot(lambda x: x - a * mpmath.tan(x), (0.5, 1.5), solver="bisect")
    top = float(mpmath.sqrt(xi**2 + a**2))

    def stable(b):
        r = symstab.mikhailov(f"s - {a} - ({b}) exp(-s)", "s")
        return r.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    assert stable(-(a + 1e-4)) and not stable(-(a - 1e-4))
    assert stable(-(top - 1e-4)) and not stable(-(top + 1e-4))


def test_counts_and_certificate():
    r = symstab.mikhailov("s + 1 + 2 exp(-10 s)")
    assert r.right == 6 and r.turns == -11 and r.certificate.margin > 0.5
    assert "quarter turns" in str(r)


def test_root_at_zero_is_reported():
    with pytest.raises(PrecisionError, match="lambda = 0"):
        symstab.mikhailov("s^2 + s + 1 - exp(-s)")


def test_symbolic_delay_needs_a_value():
    with pytest.raises(InputError, match="numeric delays"):
        symstab.mikhailov("s + exp(-s tau)", "s")


def test_paper_figure_3_pair():
    from symstab.paper import FIG3

    q = as_quasi_polynomial(FIG3, "lambda")
    assert q.delay_free().coeffs == (1, 5, 10, 10, 5, 1)  # the same sum of coefficients
    stable = symstab.mikhailov(FIG3, "lambda", at={"tau": "0.3"})
    unstable = symstab.mikhailov(FIG3, "lambda", at={"tau": "5.3"})
    assert stable.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    assert unstable.verdict is symstab.Verdict.UNSTABLE and unstable.right == 2


@pytest.mark.parametrize("tau, answers", [("0.5", True), ("2", True), ("5", True),
                                          ("10", False)])
def test_epsilon_cut_off_agrees_where_it_answers(tau, answers):
    f = "s^2 + 0.5 s + 1 + 0.6 exp(-s*tau)"
    cert = symstab.mikhailov(f, "s", at={"tau": tau})
    try:
        eps = symstab.mikhailov(f, "s", at={"tau": tau}, method="epsilon")
    except PrecisionError:
        assert not answers  # it may decline where it is unsure; it must not disagree
        return
    assert (eps.turns, eps.right) == (cert.turns, cert.right)
    assert eps.certificate.method == "epsilon" and abs(eps.certificate.turns[0] - eps.turns) < 0.25


@pytest.mark.slow
@pytest.mark.parametrize("f, tau", [("s^2 + 0.5 s + 1 + 0.6 exp(-s*tau)", "2"),
                                    ("s + exp(-s tau)", "1"),
                                    ("s^3 + 2 s^2 + 0.5 s exp(-s tau) + 1", "2.5")])
def test_paper_ode_agrees_for_delays(f, tau):
    ode = symstab.mikhailov(f, "s", at={"tau": tau}, method="ode")
    cert = symstab.mikhailov(f, "s", at={"tau": tau})
    assert ode.turns == cert.turns and ode.certificate.margin > 0.5

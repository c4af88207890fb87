"""The contract at every door: no wrong number from a misread input, no code execution,
no hang — regression tests for each defect found, and a test per class of defect."""

import decimal
import fractions
import os

import mpmath
import numpy as np
import pytest
import sympy as sp
from test_fuzz import time_limit

import symstab
from symstab.input.models import Polynomial, QuasiPolynomial, TransferFunction
from symstab.input.parse import as_transfer_function, coerce_number, parse_expr

s = sp.Symbol("s")


# -- superscripts and Unicode digits ------------------------------------------------------
@pytest.mark.parametrize(("text", "expected"), [
    ("s³ + 1", s**3 + 1),
    ("s² + 1", s**2 + 1),
    ("λ² + 1", sp.Symbol("lambda") ** 2 + 1),
    ("s⁴ + 2", s**4 + 2),
    ("2s³ + s²", 2 * s**3 + s**2),
    ("(s + 1)²", (s + 1) ** 2),
    ("s¹⁰ + 1", s**10 + 1),
    ("s⁻¹ + s", 1 / s + s),
    ("k₁ s + 1", sp.Symbol("k1") * s + 1),
    ("ｓ^2 + 1", s**2 + 1),
])
def test_superscripts_are_exponents_and_names_are_normalised(text, expected):
    assert sp.expand(parse_expr(text).expr - expected) == 0


@pytest.mark.parametrize("text", ["s³ + 1", "s² + 1", "λ² + 1", "s⁴ + 2"])
def test_superscript_polynomials_get_the_right_verdict(text):
    # every one of these has roots off the left half-plane
    assert symstab.stability(text) is not symstab.Verdict.ASYMPTOTICALLY_STABLE
    poly = symstab.as_polynomial(text)
    assert poly.degree == int(text.split("+")[0].strip()[-1].translate(
        str.maketrans("²³⁴", "234")))


@pytest.mark.parametrize("text", ["½ s + 1", "s + ٣", "s + ⅓", "s + ①", "s⁻ + 1", "³s",
                                  "s + ²", "s + Ⅻ"])
def test_unicode_numbers_are_refused(text):
    with pytest.raises(symstab.ParseError):
        parse_expr(text)


def test_no_parsed_name_contains_a_non_ascii_digit():
    for text in ["s³", "a₁b²", "x¹y²z³", "ｋ１", "k𝟙", "k٣", "x²"]:
        try:
            expr = parse_expr(text).expr
        except symstab.ParseError:
            continue
        for sym in expr.free_symbols:
            assert all(c.isascii() or not c.isdigit() for c in sym.name), sym.name


# -- wide floats ---------------------------------------------------------------------------
def test_longdouble_is_converted_exactly():
    c = np.longdouble(1) + np.longdouble(2) ** -60
    if c == 1:
        pytest.skip("longdouble is double on this platform")
    assert symstab.stability([1, 1, 1, c]) is symstab.Verdict.UNSTABLE
    p = symstab.as_polynomial([1, 1, 1, c])
    assert p.coeffs[-1] == 1 + sp.Rational(1, 2**60) and p.floats_converted
    A = np.array([[0, 1], [-c, -1]], dtype=np.longdouble)
    assert symstab.charpoly(A).all_coeffs()[-1] == 1 + sp.Rational(1, 2**60)


@pytest.mark.parametrize("x", [np.float16(0.1), np.float32(0.1), np.float64(0.1), 0.1,
                               np.longdouble("0.1"), mpmath.mpf("0.1"),
                               decimal.Decimal("0.1"), fractions.Fraction(1, 10)])
def test_every_numeric_type_is_exact(x):
    value, _ = coerce_number(x)
    if isinstance(x, decimal.Decimal | fractions.Fraction):
        assert value == sp.Rational(1, 10)
    elif isinstance(x, mpmath.mpf):
        man, exp = x.man_exp
        assert value == sp.Integer(int(man)) * sp.Integer(2) ** exp
    else:
        p, q = x.as_integer_ratio()
        assert value == sp.Rational(p, q)


@pytest.mark.parametrize("x", [complex(1, 2), np.complex128(1), np.bool_(True), True,
                               float("nan"), np.longdouble("inf"), decimal.Decimal("nan"),
                               mpmath.mpf("inf"), object()])
def test_inexact_or_foreign_numbers_are_refused(x):
    with pytest.raises(symstab.InputError):
        coerce_number(x)


# -- loops as typed ------------------------------------------------------------------------
def test_string_loops_keep_common_factors():
    r = symstab.nyquist("(s/2-1/2)/(s^2-s)", "s", gain=7)
    same = symstab.nyquist(([1, -1], [2, -2, 0]), gain=7)
    # the uncancelled closed loop 2s^2 - 2s + 7(s - 1) = (s - 1)(2s + 7) is unstable
    assert r.verdict is same.verdict is symstab.Verdict.UNSTABLE
    assert r.closed_loop_right == same.closed_loop_right == 1
    assert r.hidden_modes == s - 1 and r.hidden_inertia.right == 1
    assert "share the factor s - 1" in str(r)
    assert not symstab.margins("(s/2-1/2)/(s^2-s)", gain=7).stable


def test_stable_hidden_modes_are_reported_and_do_not_change_the_verdict():
    r = symstab.nyquist("(s + 2)/((s + 2)(s + 1))")
    assert r.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    assert r.hidden_modes == s + 2 and r.hidden_inertia.left == 1
    assert symstab.nyquist("1/(s + 1)").hidden_modes is None


def test_sums_of_fractions_go_over_the_least_common_denominator():
    tf = as_transfer_function("1/(s + 1) + 1/(s + 2)")
    assert tf.num == (2, 3) and tf.den == (1, 3, 2)
    tf = as_transfer_function("1/s + 1/s")
    assert tf.num == (2,) and tf.den == (1, 0)


def test_every_input_form_of_a_loop_with_a_shared_factor_agrees():
    forms = ["(s - 1)/((s - 1)(s + 3))", ([1, -1], [1, 2, -3]),
             TransferFunction((1, -1), (1, 2, -3), s)]
    verdicts = {symstab.nyquist(f, gain=2).verdict for f in forms}
    assert verdicts == {symstab.Verdict.UNSTABLE}


# -- no code execution ---------------------------------------------------------------------
PAYLOADS = [
    "__import__('os').system('touch {canary}') or 1",
    "exec(\"open('{canary}', 'w')\")",
    "eval('__import__(\"os\").system(\"touch {canary}\")')",
    "lambda: open('{canary}', 'w')",
    "Symbol('x').__class__.__init__.__globals__['os'].system('touch {canary}')",
]


def _calls(payload):
    x = sp.Symbol("s")
    t = sp.Symbol("t")
    yield lambda: symstab.routh(Polynomial((payload, 1, 2), x))
    yield lambda: Polynomial((1, payload), x).domain
    yield lambda: TransferFunction((payload,), (1, 1), x)
    yield lambda: QuasiPolynomial(((0, (1, payload)),), x)
    yield lambda: QuasiPolynomial(((payload, (1, 1)),), x)
    yield lambda: symstab.stability(payload)
    yield lambda: symstab.stability([1, payload])
    yield lambda: symstab.routh(payload)
    yield lambda: symstab.inertia([payload, 1])
    yield lambda: symstab.charpoly([[payload]])
    yield lambda: symstab.nyquist(payload)
    yield lambda: symstab.nyquist(([1], [1, payload]))
    yield lambda: symstab.margins(payload)
    yield lambda: symstab.mikhailov(payload)
    yield lambda: symstab.region(payload, "s", "K")
    yield lambda: symstab.region("s^2 + s + K", "s", payload)
    yield lambda: symstab.conditions(payload)
    yield lambda: symstab.stability("s + 1", at={"K": payload})
    yield lambda: symstab.floquet(payload, "t", "pi")
    yield lambda: symstab.floquet([[payload]], t, "pi")
    yield lambda: symstab.floquet("s^2 + 1", "t", payload)
    yield lambda: symstab.delay_intervals(payload, "tau", "s")
    yield lambda: symstab.roots(payload)
    yield lambda: symstab.periodic_delay(payload, "1", var="s")
    yield lambda: symstab.hurwitz(payload)
    yield lambda: symstab.interlacing(payload)
    yield lambda: symstab.stability_margin(payload)
    yield lambda: symstab.delay_floquet(payload, "1", var="s")
    yield lambda: symstab.chart(lambda a, b: True, (payload, 0, 1, 2), ("b", 0, 1, 2))
    yield lambda: symstab.periodic.charts.criterion(payload, "a", "b")
    yield lambda: symstab.as_quasi_polynomial(payload)
    yield lambda: symstab.parse_expr(payload)
    yield lambda: symstab.as_polynomial([payload])
    yield lambda: symstab.nyquist("1/(s + 1)", gain=payload)
    yield lambda: symstab.margins("1/(s + 1)", delay=payload)
    yield lambda: symstab.monodromy("s^2 + 1", "t", payload)


def test_no_payload_runs(tmp_path):
    canary = tmp_path / "canary"
    for template in PAYLOADS:
        payload = template.format(canary=canary)
        for call in _calls(payload):
            try:
                call()
            except symstab.SymstabError:
                pass
            assert not canary.exists(), payload
    assert not os.path.exists(canary)


# -- bounded work --------------------------------------------------------------------------
@pytest.mark.parametrize("text", [
    "1e999999999 s + 1",
    "(s^10000)^10000",
    "(s^4000)^2",
    "s^4000 s^4000",
    "(" * 190 + "s+1" + ")" * 190,
    "s" + "^1" * 500,
    "exp(" * 200 + "s" + ")" * 200,
    "9^9999",
    "9" * 5000 + " s + 1",
    "x" * 100_001,
])
def test_oversized_input_is_refused_at_once(text, no_engine):
    with pytest.raises(symstab.SymstabError):
        symstab.stability(text)


def test_many_unary_signs_do_not_recurse():
    assert parse_expr("-" * 5000 + "s").expr == s
    assert parse_expr("-" * 5001 + "s").expr == -s


@pytest.mark.parametrize("text", ["s^2 + pi s + 1", "s^2 + sqrt(2) s + 1", s + sp.I,
                                  "s + exp(69)", "s^2 + e s + 1"])
def test_irrational_constants_in_the_exact_entry_points(text):
    with pytest.raises(symstab.InputError, match="constant"):
        symstab.conditions(text)
    if text in ("s^2 + sqrt(2) s + 1",):  # real algebraic: exact in ℚ(√2)
        assert symstab.inertia(text) == symstab.Inertia(2, 0, 0)
        assert symstab.routh(text).verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
        assert symstab.hurwitz(text).verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE
    else:  # transcendental or complex: the exact inertia and tables refuse it
        for fn in (symstab.inertia, symstab.routh, symstab.hurwitz):
            with pytest.raises(symstab.InputError, match="constant"):
                fn(text)


@pytest.mark.parametrize(("text", "verdict"), [
    ("s^2 + pi s + 1", "ASYMPTOTICALLY_STABLE"), ("s^2 + sqrt(2) s + 1", "ASYMPTOTICALLY_STABLE"),
    ("s + exp(69)", "ASYMPTOTICALLY_STABLE"), ("s^2 - e s + 1", "UNSTABLE")])
def test_real_constants_are_decided_by_the_certified_count(text, verdict):
    assert symstab.stability(text).name == verdict
    assert symstab.mikhailov(text).verdict.name == verdict


def test_complex_constants_are_refused_by_the_certified_count_too():
    for fn in (symstab.stability, symstab.mikhailov):
        with pytest.raises(symstab.InputError, match="constant"):
            fn(s + sp.I)


@pytest.mark.parametrize("text", ["s + (pi/2) exp(-s)", "s + sqrt(2) exp(-s)"])
def test_irrational_constants_in_delay_equations(text):
    if "pi/2" in text:  # λ + (π/2)e^{−λ}: the roots ±iπ/2 on the axis, said so
        for call in (symstab.mikhailov, symstab.roots):
            with pytest.raises(symstab.PrecisionError):
                call(text)
    else:  # λ + √2 e^{−λ}: the rightmost roots W_0(−√2) and its conjugate
        assert symstab.mikhailov(text).right == 0
        r = symstab.roots(text, count=2)
        w = complex(mpmath.lambertw(-mpmath.sqrt(2)))
        assert r.right == 0 and min(abs(complex(z) - w) for z in r.roots) < 1e-12


# -- one bound on precision, digits, counts, grids, workers ---------------------------------
LIMIT_CALLS = [
    lambda: symstab.roots("s + exp(-s)", dps=10**7),
    lambda: symstab.roots("s + exp(-s)", dps=0),
    lambda: symstab.roots("s + exp(-s)", dps=-5),
    lambda: symstab.roots("s + exp(-s)", count=0),
    lambda: symstab.roots("s + exp(-s)", count=10**6),
    lambda: symstab.roots("s + exp(-s)", region=float("nan")),
    lambda: symstab.margins("1/(s + 1)", digits=10**6),
    lambda: symstab.margins("1/(s + 1)", digits=-1),
    lambda: symstab.mikhailov("s^2 + s + 1", method="ode", dps=10**7),
    lambda: symstab.mikhailov("s^2 + s + 1", omega_max=float("inf")),
    lambda: symstab.floquet("s^2 + 2 - 0.4 cos(2t)", "t", "pi", dps=10**7),
    lambda: symstab.delay_intervals("s + exp(-s tau)", "tau", "s", tau_max=float("inf")),
    lambda: symstab.delay_intervals("s + exp(-s tau)", "tau", "s", tau_max=float("nan")),
    lambda: symstab.delay_intervals("s + exp(-s tau)", "tau", "s", tau_max=-1),
    lambda: symstab.delay_intervals("s + exp(-s tau)", "tau", "s", tau_max=1e6),
    lambda: symstab.delay_intervals("s + exp(-s tau)", "tau", "s", digits=10**6),
    lambda: symstab.stability_margin("s^2 + s + 1", tol=float("nan")),
    lambda: symstab.stability_margin("s^2 + s + 1", tol=float("inf")),
    lambda: symstab.chart(lambda x, y: True, ("a", 0, 1, 10**8), ("b", 0, 1, 2)),
    lambda: symstab.chart(lambda x, y: True, ("a", 0, 1, 4000), ("b", 0, 1, 4000)),
    lambda: symstab.chart(lambda x, y: True, ("a", 0, 1, 3), ("a", 0, 1, 3)),
    lambda: symstab.routh("s^100 + s + 1"),
    lambda: symstab.routh("(s + 1)^500"),
    lambda: symstab.hurwitz("(s + 1)^500"),
    lambda: symstab.conditions("s^400 + 1"),
    lambda: symstab.stability_margin("s^1239 + 1"),
    lambda: symstab.roots("s^1010 + 1"),
    lambda: symstab.floquet("s^129 + s + 1", "t", "pi"),
    lambda: symstab.nyquist("; ".join(", ".join(f"1/(s + {i + j + 1})" for j in range(17))
                                      for i in range(17))),
]


@pytest.mark.parametrize("text", ["(s + 2)^5", "(s + 2)^40", "s^31 + 1", "s^300 + 1",
                                  "(s^2 + 0.25)^3 (s + 0.3)"])
def test_margins_of_multiple_and_circle_roots_are_right(text):
    with time_limit(120):  # a hang fails; speed is in benchmarks/
        m = symstab.stability_margin(text)
    lo, hi = m.bracket
    want = {"(s + 2)^5": 2, "(s + 2)^40": 2, "s^31 + 1": 1, "s^300 + 1": 1,
            "(s^2 + 0.25)^3 (s + 0.3)": fractions.Fraction(1, 2)}[text]
    assert lo <= want <= hi and hi - lo <= 1e-11 * max(1, want)


#: limits checked as the first statement of their engine, or after a cheap first step
#: whose result they bound (the number of critical delays from the crossing frequencies;
#: whether a Routh table needs the ε-method)
OWN_LIMIT = {14: ("inertia_of_coefficients", "crossing_frequencies", "real_roots",
                  "nonnegative_roots"),
             21: ("routh_table",), 22: ("routh_table",), 23: ("hurwitz_table",),
             24: ("lienard_chipart",)}


@pytest.mark.parametrize("index", range(len(LIMIT_CALLS)))
def test_work_beyond_the_documented_limits_is_refused_at_once(index, no_engine):
    no_engine.allow(*OWN_LIMIT.get(index, ()))
    with pytest.raises(symstab.InputError):
        LIMIT_CALLS[index]()


def test_the_exact_verdict_needs_no_table_beyond_the_table_limits():
    assert symstab.stability("s^100 + s + 1") is symstab.Verdict.UNSTABLE
    assert symstab.stability("(s + 1)^500") is symstab.Verdict.ASYMPTOTICALLY_STABLE


def _system_models():
    from sympy.physics.control import StateSpace, TransferFunctionMatrix
    from sympy.physics.control import TransferFunction as SympyTF

    models = [StateSpace(sp.Matrix([[0, 1], [-2, -3]]), sp.Matrix([[0], [1]]),
                         sp.Matrix([[1, 0]]), sp.Matrix([[0]])),
              TransferFunctionMatrix([[SympyTF(1, s + 1, s)]])]
    control = pytest.importorskip("control")
    signal = pytest.importorskip("scipy.signal")
    models += [control.ss([[0, 1], [-2, -3]], [[0], [1]], [[1, 0]], 0),
               control.tf([1], [1, 1], 0.1), signal.lti([1], [1, 1]),
               signal.dlti([1], [1, 1])]
    return models


def test_system_models_where_they_are_not_read_get_a_clear_error():
    """The algebraic entry points and the loops read system models (tests/test_systems.py,
    tests/test_mimo.py); the other criteria, a discrete system in a continuous-only one,
    and MIMO margins without a channel are one-line InputErrors."""
    for model in _system_models():
        discrete = getattr(model, "dt", None) not in (None, 0)
        mimo = type(model).__name__ == "TransferFunctionMatrix"
        calls = [symstab.mikhailov, lambda m: symstab.floquet(m, "t", 1)]
        if discrete:
            calls += [symstab.routh, symstab.hurwitz, symstab.nyquist, symstab.margins]
        if mimo:
            calls += [symstab.margins, symstab.charpoly]
        for call in calls:
            with pytest.raises(symstab.InputError) as info:
                call(model)
            assert "\n" not in str(info.value)


def test_exact_integers_beyond_4300_digits_render(capsys):
    import json

    c = [1, 10**2990, 10**2990, 1]  # Hurwitz minors of about 6,000 digits
    for result in (symstab.hurwitz(c), symstab.conditions(c), symstab.routh(c)):
        assert str(result) and result.to_latex()
        json.dumps(result.to_dict(), allow_nan=False)
    minors = symstab.hurwitz(c).to_dict()["minors"]
    assert any(isinstance(m, dict) and len(m["exact"]) > 4300 for m in minors)


def test_tiny_roots_are_isolated_without_hanging():
    # |M|^2 - |K N|^2 has a cluster of roots near 0 (a triple pole and K ~ 1e-139): the
    # isolating interval once grew from a 2^-60 floor, took in -r as well and never
    # showed a sign change (found by the fuzz suite)
    with time_limit(120):  # a hang fails; speed is in benchmarks/
        m = symstab.margins(([9.264096231363615e-139], [0, 464, 418, -378, -44799, 0, 0.0,
                                                          0]))
    assert len(m.gain_crossovers) == 1 and 0 < m.gain_crossovers[0] < 1e-40


NEW_ENTRY_POINTS = {
    "delay_region": lambda x: symstab.delay_region(x, var="s"),
    "delay_region bounds": lambda x: symstab.delay_region(
        "s + 2 + exp(-s tau1) + exp(-s tau2)", bounds=((0, x), (0, 1))),
    "commensurate tau_max": lambda x: symstab.delay_intervals(
        "s + exp(-s tau) + exp(-2 s tau)", "tau", "s", tau_max=x),
    "robust": lambda x: symstab.robust(x),
    "robust bounds": lambda x: symstab.robust("s^2 + a s + 1", {"a": x}, "s"),
    "root_locus": lambda x: symstab.root_locus(x),
    "jury": lambda x: symstab.jury(x),
    "inertia discrete": lambda x: symstab.inertia(x, sense="discrete"),
    "StateSpace": lambda x: symstab.StateSpace(x, [[1]], [[1]], [[0]]),
    "StateSpace dt": lambda x: symstab.StateSpace([[0]], [[1]], [[1]], [[0]], dt=x),
    "MIMO entry": lambda x: symstab.nyquist([["1/(s+1)", x], ["0", "1/(s+2)"]]),
    "MIMO feedback": lambda x: symstab.nyquist("1/(s+1), 0; 0, 1/(s+2)", feedback=x),
    "discrete margins dt": lambda x: symstab.margins("0.2/(z - 1)", dt=x),
    "channel": lambda x: symstab.margins("1/(s+1), 0; 0, 1/(s+2)", channel=x),
    "floats": lambda x: symstab.routh([1, 0.5, 1], floats=x),
    "latex_document": lambda x: symstab.latex_document(x),
    "sense": lambda x: symstab.stability("s + 1", sense=x),
    "pid plant": lambda x: symstab.pid_region(x, kp=1),
    "pid kp": lambda x: symstab.pid_region("1/(s^2 + 3 s + 2)", kp=x),
    "pid bounds": lambda x: symstab.pid_region("1/(s^2 + 3 s + 2)", kp=1,
                                               bounds={"ki": (0, 1), "kd": (0, x)}),
    "pid kind": lambda x: symstab.pid_region("1/(s^2 + 3 s + 2)", kp=1, kind=x),
    "pid delay": lambda x: symstab.pid_region("exp(-s)/(s^2 + 3 s + 2)", kp=x,
                                              bounds={"ki": (0, 1), "kd": (0, 1)}),
    "pid stable_at": lambda x: symstab.pid_region("1/(s^2 + 3 s + 2)", kp=1).stable_at(x),
    "robust complex": lambda x: symstab.robust([(1, 1), ((1, 1), (0, x))]),
}
NASTY = [10**5000, "(" * 500 + "s" + ")" * 500, "__import__('os')", float("nan"), float("inf"),
         object(), np.longdouble(1) + np.longdouble(2) ** -60, [[1, 2], [3]], {"a": 1}, None,
         "s +", -1e308]


@pytest.mark.parametrize("name", sorted(NEW_ENTRY_POINTS))
def test_new_entry_points_raise_only_symstab_errors(name):
    """Huge numbers, deep nesting, code, NaN, wrong types, wide floats: a SymstabError (with
    a message that can itself be printed) or an answer — nothing else."""
    for x in NASTY:
        try:
            NEW_ENTRY_POINTS[name](x)
        except symstab.SymstabError as e:
            assert len(str(e)) < 2000


@pytest.mark.parametrize("value", [np.float64(2.0), np.float32(2.0), np.longdouble(2), np.int64(2),
                                   2.0, fractions.Fraction(2), sp.Integer(2)])
def test_holds_takes_every_numeric_type(value):
    """Conditions.holds and DelayIndependent.holds read a value through one helper: numpy's
    float64 (a float subclass whose repr is 'np.float64(2.0)') was refused."""
    assert symstab.conditions("s^2 + a s + 1", "s").holds({"a": value})
    assert symstab.delay_independent("s^2 + a s + 1 + 0.5 exp(-s tau)", "s").holds({"a": value})
    with pytest.raises(symstab.InputError, match="finite real number"):
        symstab.conditions("s^2 + a s + 1", "s").holds({"a": np.float64("nan")})

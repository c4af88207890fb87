"""Fuzzing every door: grammar-aware strings, coefficient lists of every numeric type,
matrices, every public function and CLI command.  The only exceptions allowed are
SymstabError subclasses; the CLI exits 0 or 2 with one line on stderr; every call is
bounded in time (a SIGALRM turns a hang into a failure) and, for the CLI, in memory.

And the exact oracle: every verdict-producing entry point gives the same verdict for
the same polynomial in every input form, equal to an independent count (factors with
known roots)."""

import contextlib
import decimal
import fractions
import resource
import signal
import subprocess
import sys

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from oracle import known_polynomial

import symstab
from symstab.cli import main

SECONDS = 30  # a generous bound per call; a hang or a cliff fails instead of stalling CI


class TookTooLong(Exception):
    pass


@contextlib.contextmanager
def time_limit(seconds: float = SECONDS):
    def stop(signum, frame):
        raise TookTooLong(f"more than {seconds} s")

    old = signal.signal(signal.SIGALRM, stop)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


# -- grammar-aware strings -----------------------------------------------------------------
numbers = st.one_of(
    st.integers(0, 10**6).map(str),
    st.decimals(allow_nan=False, allow_infinity=False, places=4).map(lambda d: str(abs(d))),
    st.builds(lambda a, e: f"{a}e{e}", st.integers(1, 9), st.integers(-400, 400)),
    st.sampled_from(["1e999999999", "9" * 4000, "0.000", ".5", "5.", "1/0", "9^9999",
                     "2^-3", "1e-320", "1e309"]),
)
names = st.one_of(
    st.sampled_from(["s", "λ", "lambda", "tau", "τ", "K", "k₁", "α", "β", "ω", "t", "x2",
                     "ｓ", "ж", "ß", "e", "pi", "I", "E", "_z0", "__import__", "eval"]),
    st.text(alphabet="abcxyzαβγж₀₁²³", min_size=1, max_size=4),
)
atoms = st.one_of(numbers, names,
                  st.sampled_from(["s²", "s³", "λ⁴", "s⁻¹", "½", "٣", "①", "s⁻", "³"]))


@st.composite
def expressions(draw, depth: int = 0):
    if depth > 3 or draw(st.integers(0, 3)) == 0:
        return draw(atoms)
    kind = draw(st.sampled_from(["bin", "bin", "imp", "pow", "paren", "func", "neg"]))
    a = draw(expressions(depth + 1))
    if kind == "bin":
        return f"{a} {draw(st.sampled_from(['+', '-', '*', '/', '^', '**']))} " \
               f"{draw(expressions(depth + 1))}"
    if kind == "imp":
        return f"{a}{draw(expressions(depth + 1))}"
    if kind == "pow":
        return f"({a})^{draw(st.integers(-3, 12))}"
    if kind == "paren":
        return f"({a})"
    if kind == "func":
        return f"{draw(st.sampled_from(['exp', 'sin', 'cos', 'sqrt', 'e^', 'log']))}({a})"
    return f"-{a}"


texts = st.one_of(
    expressions(),
    st.builds(lambda d: "(" * d + "s+1" + ")" * d, st.integers(0, 300)),
    st.builds(lambda d: "-" * d + "s", st.integers(0, 6000)),
    st.builds(lambda d: "s" + "^1" * d, st.integers(0, 300)),
    st.builds(lambda d: "exp(" * d + "s" + ")" * d, st.integers(0, 200)),
    st.builds(lambda n: "s*" * n + "s+1", st.integers(0, 3000)),
    st.sampled_from(["(s^10000)^10000", "s^10000 s^10000", "s^100 + s + 1", "", " ",
                     "s^2 + pi s + 1", "s + (pi/2) exp(-s)", "s + sqrt(2) exp(-s)",
                     "__import__('os').system('true')", "s^2 + 2s + 1; 1", "0 1; -1 0"]),
    st.text(max_size=40),
)

numeric_values = st.one_of(
    st.integers(-10**30, 10**30),
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(-1e3, 1e3).map(np.float32),
    st.floats(-1e3, 1e3).map(np.float16),
    st.floats(-1e3, 1e3).map(np.longdouble),
    st.integers(-100, 100).map(np.int64),
    st.fractions(max_denominator=1000),
    st.decimals(allow_nan=True, allow_infinity=True, places=3),
    st.floats(-1e3, 1e3).map(mpmath.mpf),
    st.sampled_from([sp.pi, sp.sqrt(2), sp.I, sp.E, sp.Rational(1, 3), sp.oo, sp.nan,
                     True, np.bool_(False), complex(1, 2), "3/4", "0.1", "s", None,
                     decimal.Decimal("1e-5000"), fractions.Fraction(10**5000, 3)]),
)
coefficient_lists = st.lists(numeric_values, min_size=0, max_size=8)

POLY_CALLS = {
    "stability": lambda p: symstab.stability(p),
    "inertia": lambda p: symstab.inertia(p),
    "routh": lambda p: symstab.routh(p),
    "hurwitz": lambda p: symstab.hurwitz(p),
    "conditions": lambda p: symstab.conditions(p),
    "mikhailov": lambda p: symstab.mikhailov(p),
    "interlacing": lambda p: symstab.interlacing(p),
    "margin": lambda p: symstab.stability_margin(p),
    "roots": lambda p: symstab.roots(p, count=2),
    "nyquist": lambda p: symstab.nyquist(p),
    "margins": lambda p: symstab.margins(p),
}


def _only_symstab_errors(call, arg):
    with time_limit():
        try:
            call(arg)
        except symstab.SymstabError:
            pass


FUZZ = settings(max_examples=60, deadline=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


@pytest.mark.parametrize("name", sorted(POLY_CALLS))
@FUZZ
@given(text=texts)
def test_strings_only_raise_symstab_errors(name, text):
    _only_symstab_errors(POLY_CALLS[name], text)


@pytest.mark.parametrize("name", ["stability", "inertia", "routh", "mikhailov", "margin"])
@FUZZ
@given(coeffs=coefficient_lists)
def test_coefficient_lists_only_raise_symstab_errors(name, coeffs):
    _only_symstab_errors(POLY_CALLS[name], coeffs)


@FUZZ
@given(pair=st.tuples(coefficient_lists, coefficient_lists))
def test_loops_only_raise_symstab_errors(pair):
    _only_symstab_errors(symstab.nyquist, pair)
    _only_symstab_errors(symstab.margins, pair)


matrices = st.one_of(
    st.integers(1, 4).flatmap(lambda n: st.lists(st.lists(numeric_values, min_size=n,
                                                           max_size=n),
                                                  min_size=n, max_size=n)),
    st.lists(st.lists(st.integers(-5, 5), max_size=3), max_size=3),
    st.sampled_from([[], [[]], [[1, 2]], [[1], [2, 3]], np.zeros((0, 0)), np.eye(3),
                     np.array(3.0), np.zeros((2, 2, 2))]),
)


@FUZZ
@given(M=matrices)
def test_matrices_only_raise_symstab_errors(M):
    _only_symstab_errors(symstab.stability, M)
    _only_symstab_errors(symstab.charpoly, M)


# periodic systems: orders above the documented 32 are refused at once
small_texts = texts


@settings(max_examples=40, deadline=None)
@given(text=small_texts, name=st.sampled_from(["t", "s"]), period=st.sampled_from(
    ["pi", "1", "-1", "0", "nan", "inf", "1e309", "x"]))
def test_periodic_inputs_only_raise_symstab_errors(text, name, period):
    _only_symstab_errors(lambda a: symstab.floquet(a, name, period), text)


@settings(max_examples=40, deadline=None)
@given(text=texts, tau_max=st.sampled_from([1, 14, 0, -1, float("inf"), float("nan"), 1e6]))
def test_delay_inputs_only_raise_symstab_errors(text, tau_max):
    _only_symstab_errors(lambda f: symstab.delay_intervals(f, "tau", tau_max=tau_max), text)


# -- the command line, in process and as a process -----------------------------------------
COMMANDS = ["stability", "inertia", "routh", "hurwitz", "conditions", "region", "mikhailov",
            "interlacing", "nyquist", "margins", "delay", "floquet", "margin", "chart",
            "charpoly"]
OPTIONS = st.lists(st.sampled_from(
    ["--json", "--latex", "--var", "s", "--at", "K=1", "--at=--", "--at", "k=abc",
     "--param", "K", "--param", "a,b", "--bounds", "1,2", "--gain", "2", "--gain", "x",
     "--delay", "-1", "--period", "pi", "--period", "0", "--p1", "a:0:1:3", "--p2",
     "b:0:1:3", "--p1", "a:0:1:100000000", "--workers", "0", "--dps", "10000000",
     "--roots", "2", "--roots", "-1", "--tau-max", "nan", "--intervals", "tau",
     "--digits", "-1", "--method", "ode", "--plot", "", "--plot", "/nonexistent/x.png",
     "--plot", "x.xyz", "--tol", "nan"]), max_size=6)


@settings(max_examples=150, deadline=None)
@given(command=st.sampled_from(COMMANDS), text=texts, options=OPTIONS)
def test_cli_exits_zero_or_two_with_one_line(command, text, options, tmp_path_factory):
    import io
    from contextlib import redirect_stderr, redirect_stdout

    out, err = io.StringIO(), io.StringIO()
    with time_limit(), redirect_stdout(out), redirect_stderr(err):
        try:
            code = main([command, text, *options])
        except SystemExit as exc:  # argparse: a usage error, one line, status 2
            code = exc.code
    message = err.getvalue()
    assert code in (0, 2), message
    assert "Traceback" not in message
    if code == 2:
        assert message.count("\n") == 1, message


@pytest.mark.slow
@pytest.mark.parametrize("argv", [
    ["stability", "9" * 4000 + " s + 1"],
    ["stability", "(s+1)^1500"],
    ["chart", "s^2 + a s + b", "--p1", "a:0:1:4000", "--p2", "b:0:1:4000"],
    ["routh", "(s + 1)^300"],
    ["delay", "s + exp(-s)", "--roots", "1000", "--dps", "1000"],
])
def test_cli_runs_are_bounded_in_memory(argv, tmp_path):
    def limit():  # 2 GiB of address space: a runaway allocation fails, not the machine
        resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))

    r = subprocess.run([sys.executable, "-m", "symstab.cli", *argv], capture_output=True,
                       text=True, timeout=600, preexec_fn=limit, cwd=tmp_path)
    assert r.returncode in (0, 2), r.stderr[-500:]
    assert "Traceback" not in r.stderr and "MemoryError" not in r.stderr


# -- one polynomial, every input form, every verdict: the same, and right --------------------
def _forms(coeffs):
    s = sp.Symbol("s")
    expr = sp.Add(*[c * s ** (len(coeffs) - 1 - k) for k, c in enumerate(coeffs)])
    text = " + ".join(f"({c}) s^{len(coeffs) - 1 - k}" for k, c in enumerate(coeffs))
    return [coeffs, np.array(coeffs, dtype=object), [float(c) for c in coeffs]
            if all(abs(c) < 2**52 for c in coeffs) else coeffs,
            [fractions.Fraction(c) for c in coeffs], expr, sp.Poly(expr, s), text,
            symstab.Polynomial(tuple(sp.Integer(c) for c in coeffs), s)]


def _expected(inertia, simple):
    L, I, R = inertia
    if R:
        return symstab.Verdict.UNSTABLE
    if not I:
        return symstab.Verdict.ASYMPTOTICALLY_STABLE
    return symstab.Verdict.MARGINALLY_STABLE if simple else symstab.Verdict.UNSTABLE


@settings(max_examples=60, deadline=None)
@given(known_polynomial(max_degree=14))
def test_every_form_and_entry_point_agrees_with_the_factor_oracle(case):
    coeffs, inertia, simple = case
    want = _expected(inertia, simple)
    for form in _forms(coeffs):
        with time_limit():
            assert tuple(symstab.inertia(form, var="s" if not isinstance(form, list | np.ndarray)
                                         else None)) == inertia
            v = "s" if not isinstance(form, list | np.ndarray) else None
            assert symstab.stability(form, v) is want
            assert symstab.routh(form, v).verdict is want
            m = symstab.mikhailov(form, v)
            assert m.verdict is want
            if not inertia[1]:
                assert m.right == inertia[2]
    # the matrix form: the companion matrix has this characteristic polynomial
    lead = sp.Integer(coeffs[0])
    n = len(coeffs) - 1
    C = sp.zeros(n, n)
    for i in range(n - 1):
        C[i, i + 1] = 1
    for j in range(n):
        C[n - 1, j] = -sp.Integer(coeffs[n - j]) / lead
    assert tuple(symstab.inertia(symstab.charpoly(C).all_coeffs())) == inertia
    if inertia[2]:
        assert symstab.stability(C) is symstab.Verdict.UNSTABLE
    elif not inertia[1]:
        assert symstab.stability(C) is symstab.Verdict.ASYMPTOTICALLY_STABLE


@settings(max_examples=40, deadline=None)
@given(known_polynomial(max_degree=10), st.integers(1, 20))
def test_closed_loops_agree_with_the_factor_oracle_in_every_form(case, k):
    """M(s) = the known polynomial, N = k·(s + 1): Nyquist's Z = the exact inertia of
    M + N, whatever form the loop is given in."""
    coeffs, _, _ = case
    if len(coeffs) < 3:
        return
    s = sp.Symbol("s")
    M = sp.Poly(coeffs, s)
    N = sp.Poly(k * (s + 1), s)
    cl = symstab.inertia((M + N).all_coeffs())
    if cl.imaginary:
        return
    forms = [([k, k], coeffs), f"{k}(s + 1)/({M.as_expr()})",
             symstab.TransferFunction((sp.Integer(k), sp.Integer(k)),
                                      tuple(sp.Integer(c) for c in coeffs), s)]
    for form in forms:
        with time_limit():
            r = symstab.nyquist(form)
        assert r.closed_loop_right == cl.right, form

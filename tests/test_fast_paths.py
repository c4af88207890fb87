"""Fast paths agree with the slow, well-tested ones (issue 11): every speed-up keeps the
answer exact."""

from __future__ import annotations

from fractions import Fraction

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from symstab.exact.balls import HAVE_FLINT
from symstab.exact.minors import INTERPOLATE_FROM, last_minor, ring_minors
from symstab.exact.realroots import real_roots, simplest_between

K = sp.Symbol("K")
R = sp.ZZ[K]
needs_flint = pytest.mark.skipif(not HAVE_FLINT, reason="python-flint fast path")


@needs_flint
@settings(max_examples=40, deadline=None)
@given(st.integers(INTERPOLATE_FROM, 30), st.data())
def test_last_minor_interpolated_equals_table(n, data):
    """Δ_{n−1} from resultants and interpolation = the fraction-free table's pivot,
    including coefficients of several degrees in K and a zero leading entry at some K."""
    coeff = st.builds(lambda a, b, c: R(a) + b * R.gens[0] + c * R.gens[0] ** 2,
                      st.integers(-9, 9), st.integers(-2, 2), st.integers(-1, 1))
    coeffs = data.draw(st.lists(coeff, min_size=n + 1, max_size=n + 1))
    if not coeffs[0]:
        coeffs[0] = R(1)
    assert last_minor(coeffs, R) == ring_minors(coeffs, R)[n - 2]


@needs_flint
def test_last_minor_region_boundary():
    s = sp.Symbol("s")
    p = sp.Poly(sp.expand(sp.prod([s + i for i in range(1, 25)]) + K), s)
    coeffs = [R(sp.Poly(c, K).as_expr()) for c in p.all_coeffs()]
    assert last_minor(coeffs, R) == ring_minors(coeffs, R)[-2]


@settings(max_examples=200, deadline=None)
@given(st.fractions(), st.fractions(min_value=Fraction(1, 10**6), max_value=100))
def test_simplest_between(x, w):
    y = x + w
    d = simplest_between(x, y)
    assert x < d < y
    assert d.denominator & (d.denominator - 1) == 0  # dyadic
    # fewest bits: no dyadic with a smaller denominator lies strictly inside
    if d.denominator > 1:
        half = d.denominator // 2
        import math
        assert math.floor(x * half) + 1 >= y * half


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(-30, 30), min_size=2, max_size=9))
def test_real_roots_isolate(coeffs):
    """Every real root lies in exactly one (coarsened) interval, intervals disjoint."""
    x = sp.Symbol("x")
    if coeffs[0] == 0:
        coeffs[0] = 1
    poly = sp.Poly(coeffs, x, domain=sp.ZZ)
    roots = real_roots(poly)
    truth = sp.Poly(poly, x).real_roots(multiple=True)
    distinct = sorted(set(truth), key=lambda r: sp.N(r, 50))
    assert len(roots) == len(distinct)
    for a, b in zip(roots, roots[1:], strict=False):
        assert a.hi < b.lo
    for r, t in zip(roots, distinct, strict=True):
        assert sp.Rational(r.lo.numerator, r.lo.denominator) <= t <= \
            sp.Rational(r.hi.numerator, r.hi.denominator)
        assert abs(sp.N(r.value, 40) - sp.N(t, 40)) < 1e-30  # the same root, by index


@needs_flint
@settings(max_examples=40, deadline=None)
@given(st.integers(1, 9), st.data())
def test_charpoly_flint_equals_berkowitz(n, data):
    """The flint door (plain numbers) and the sympy door (a sympy Matrix of the same
    numbers, DomainMatrix Berkowitz) give the same polynomial, ints, floats and
    Fractions alike."""
    import numpy as np
    from sympy.polys.matrices import DomainMatrix

    import symstab

    entry = st.one_of(st.integers(-50, 50), st.fractions(max_denominator=20),
                      st.floats(-100, 100, allow_nan=False, width=64))
    rows = data.draw(st.lists(st.lists(entry, min_size=n, max_size=n), min_size=n, max_size=n))
    lam = sp.Symbol("lambda")
    M = sp.Matrix([[sp.Rational(Fraction(x)) for x in r] for r in rows])
    dm = DomainMatrix.from_Matrix(M)
    expected = sp.Poly([(-1) ** n * dm.domain.to_sympy(c) for c in dm.charpoly()], lam)
    got = symstab.charpoly(rows)
    assert got.all_coeffs() == expected.all_coeffs()
    assert symstab.charpoly(M).all_coeffs() == expected.all_coeffs()
    if all(type(x) is int for r in rows for x in r):
        assert symstab.charpoly(np.array(rows, dtype=np.int64)).all_coeffs() == \
            expected.all_coeffs()


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(1, 4), min_size=0, max_size=3),
       st.lists(st.integers(-6, 6).filter(bool), min_size=0, max_size=4),
       st.lists(st.integers(-5, 5), min_size=1, max_size=6))
def test_inertia_with_axis_roots_equals_sturm(axis, pairs, rest):
    """Axis roots (s² + k²), symmetric pairs (s² − r²) and a random factor: the fast
    inertia (flint gcd split, then balls) equals the pure Cauchy-index count."""
    from symstab.exact.cauchy import inertia_of_coefficients

    s = sp.Symbol("s")
    p = sp.prod([s**2 + k**2 for k in axis]) * sp.prod([s**2 - r**2 for r in pairs]) * \
        sp.Poly(rest or [1], s).as_expr()
    coeffs = sp.Poly(sp.expand(p) + 0 * s, s).all_coeffs()
    if len(coeffs) < 2:
        return
    fast = inertia_of_coefficients(coeffs)
    slow = inertia_of_coefficients(coeffs, method="cauchy")
    assert fast == slow


@settings(max_examples=80, deadline=None)
@given(st.lists(st.integers(-9, 9), min_size=2, max_size=7), st.integers(0, 3))
def test_axis_roots_through_the_square(coeffs, zeros):
    """Roots ω ≥ 0 of ω^e·g(ω²) found through g (half the degree) equal sympy's real
    roots of the polynomial itself: the same count, disjoint isolating intervals, the
    same values."""
    from symstab.frequency.axis import OMEGA, nonnegative_roots

    w = OMEGA
    g = sum(c * w ** (2 * k) for k, c in enumerate(coeffs))
    q = sp.Poly(sp.expand(g * w**zeros), w)
    if q.is_zero or q.degree() < 1:
        return
    roots = nonnegative_roots(q)
    truth = sorted({x for x in q.real_roots() if x >= 0}, key=float)
    assert len(roots) == len(truth)
    for a, b in zip(roots, roots[1:], strict=False):
        assert a.hi < b.lo
    for r, t in zip(roots, truth, strict=True):
        assert sp.Rational(r.lo.numerator, r.lo.denominator) <= t <= \
            sp.Rational(r.hi.numerator, r.hi.denominator)
        assert abs(sp.N(r.value, 30) - sp.N(t, 30)) < 1e-20


@settings(max_examples=25, deadline=None)
@given(st.lists(st.integers(-20, 20), min_size=2, max_size=4),
       st.lists(st.integers(-20, 20), min_size=1, max_size=3))
def test_critical_delays_certified_floats_equal_exact(p, q):
    """The certified float of every critical delay equals its exact expression (built on
    demand), and at it f(iω) = 0 exactly to 30 digits: the fast path (balls) and the
    exact path (atan2 of algebraic numbers) agree."""
    import symstab
    from symstab.errors import SymstabError

    s, tau = sp.symbols("s tau")
    p = [1] + p[1:]
    P = sp.Poly(p, s).as_expr()
    Q = sp.Poly(q, s).as_expr()
    if sp.Poly(q, s).degree() >= len(p) - 1 or Q == 0:
        return
    try:
        r = symstab.delay_intervals(P + Q * sp.exp(-s * tau), "tau", "s", tau_max=8,
                                    check=False)
    except SymstabError:
        return
    for c in r.crossings[:4]:
        exact = sp.N(c.tau, 30)
        assert abs(exact - c.value) <= 1e-12 * max(1, abs(c.value))
        w = sp.N(c.omega, 30)
        f = (P + Q * sp.exp(-s * tau)).subs({s: sp.I * w, tau: exact})
        assert abs(sp.N(f, 30)) < 1e-20 * (1 + abs(sp.N(P.subs(s, sp.I * w), 30)))


@settings(max_examples=30, deadline=None)
@given(st.lists(st.integers(-9, 9), min_size=1, max_size=4),
       st.lists(st.integers(-9, 9), min_size=2, max_size=7), st.integers(-5, 5))
def test_exact_counts_equal_the_ball_engine(num, den, gain):
    """nyquist and mikhailov: the exact default count (from the inertia) equals the
    certified ball engine's (method="certified") on random loops and polynomials."""
    import symstab
    from symstab.errors import SymstabError

    if den[0] == 0 or gain == 0 or len(num) >= len(den) or not any(num):
        return
    try:
        fast = symstab.nyquist((num, den), "s", gain=gain)
        slow = symstab.nyquist((num, den), "s", gain=gain, method="certified")
    except SymstabError:
        return
    assert (fast.open_loop_right, fast.encirclements, fast.closed_loop_right, fast.verdict) \
        == (slow.open_loop_right, slow.encirclements, slow.closed_loop_right, slow.verdict)
    try:
        m_fast = symstab.mikhailov(den, "s")
        m_slow = symstab.mikhailov(den, "s", method="certified")
    except SymstabError:
        return
    assert (m_fast.turns, m_fast.right, m_fast.verdict) == \
        (m_slow.turns, m_slow.right, m_slow.verdict)


@needs_flint
@settings(max_examples=25, deadline=None)
@given(st.integers(3, 6), st.data())
def test_routh_rows_in_lowest_terms_equal_cancel(n, data):
    """Routh rows reduced by a flint gcd equal the textbook recursion computed
    independently with sympy, and are in lowest terms."""
    import symstab

    s, a, b = sp.symbols("s a b")
    coeff = st.builds(lambda i, j, k: i + j * a + k * b, st.integers(-3, 3),
                      st.integers(-1, 1), st.integers(-1, 1))
    cs = data.draw(st.lists(coeff, min_size=n + 1, max_size=n + 1))
    cs[0] = 1
    p = sum(c * s**k for k, c in enumerate(reversed(cs)))
    try:
        table = symstab.routh(p, "s")
    except symstab.SymstabError:
        return
    rows = table.rows
    if table.epsilon is not None or table.special:
        return  # special cases: another test's business
    expected = [list(rows[0]), list(rows[1])]
    for i in range(2, len(rows)):  # the textbook recursion, independently, with sympy
        prev, cur = expected[i - 2], expected[i - 1]
        expected.append([sp.cancel((cur[0] * (prev[j + 1] if j + 1 < len(prev) else 0)
                                    - prev[0] * (cur[j + 1] if j + 1 < len(cur) else 0))
                                   / cur[0]) for j in range(len(rows[i]))])
    for row, want in zip(rows, expected, strict=True):
        for entry, w in zip(row, want, strict=True):
            assert sp.cancel(entry - w) == 0
            num, den = sp.fraction(sp.together(entry))
            assert sp.gcd(num, den).is_number  # in lowest terms


@needs_flint
@settings(max_examples=20, deadline=None)
@given(st.integers(10, 13), st.data())
def test_lienard_minors_equal_the_table(n, data):
    """Δ_{n−1} from the fmpz_mpoly resultant (four parameters) or the table's last rows
    (two), Δ_{n−3}, … from the truncated table, equal the full fraction-free table's
    pivots (zero leading coefficients included: then the table)."""
    from symstab.exact.minors import RESULTANT_PARAMETERS, lienard_minors

    names = data.draw(st.sampled_from(["a b", "a b c d"]))
    R = sp.ZZ[sp.symbols(names)]
    g = R.gens
    assert (len(g) >= RESULTANT_PARAMETERS) == (len(g) == 4)
    coeff = st.builds(lambda i, j, k, m: R(i) + j * g[0] + k * g[1] + m * g[-1] * g[0],
                      st.integers(-3, 3), st.integers(-1, 1), st.integers(-1, 1),
                      st.integers(-1, 1))
    coeffs = data.draw(st.lists(coeff, min_size=n + 1, max_size=n + 1))
    if not coeffs[0]:
        coeffs[0] = R(1)
    slow = ring_minors(coeffs, R)
    fast = lienard_minors(coeffs, R)
    assert sorted(fast) == list(range(1 if n % 2 == 0 else 2, n, 2))
    for k, v in fast.items():
        assert v == slow[k - 1]


@settings(max_examples=30, deadline=None)
@given(st.lists(st.integers(-9, 9), min_size=1, max_size=3),
       st.lists(st.integers(-9, 9), min_size=2, max_size=6), st.integers(-5, 5))
def test_margins_verdict_is_nyquists(num, den, gain):
    """margins decides closed-loop stability from the exact inertia directly; it is
    nyquist's verdict."""
    import symstab
    from symstab.errors import SymstabError

    if den[0] == 0 or gain == 0 or len(num) >= len(den) or not any(num):
        return
    try:
        n = symstab.nyquist((num, den), "s", gain=gain)
        m = symstab.margins((num, den), "s", gain=gain)
    except SymstabError:
        return
    assert m.stable == (n.verdict is symstab.Verdict.ASYMPTOTICALLY_STABLE)


def test_perturbation_batch_equals_one_by_one(monkeypatch):
    """A chart row's multipliers and estimates at once = the same matrix by matrix, also
    on the path taken when the eigenvectors of some matrix are singular."""
    import numpy as np

    from symstab.periodic import multipliers as periodic

    rng = np.random.default_rng(3)
    B = rng.normal(size=(6, 3, 3))
    errors = rng.uniform(1e-14, 1e-10, size=6)
    for batch in (periodic.perturbation_batch(B, errors), None):
        if batch is None:  # the fallback: inv of the stacked eigenvectors fails
            def singular(V, inv=np.linalg.inv):  # stacked fails, one by one does not
                if V.ndim == 3:
                    raise np.linalg.LinAlgError("singular")
                return inv(V)
            monkeypatch.setattr(periodic.np.linalg, "inv", singular)
            batch = periodic.perturbation_batch(B, errors)
            monkeypatch.undo()
        rho, delta = batch
        for k in range(6):
            r, d = periodic.perturbation(B[k], float(errors[k]))
            order, mine = np.argsort(r), np.argsort(rho[k])
            assert np.allclose(r[order], rho[k][mine])
            assert np.allclose(d[order], delta[k][mine])


# ---------------------------------------------------------------- Descartes isolation
# (issue 24: margins of large loops; real roots of irreducible factors from degree 16)

def _complex_roots_real(f):
    """The oracle: flint's certified complex roots, the real ones as (lo, hi)."""
    from symstab.exact.realroots import arb_to_fraction

    out = []
    for r, _ in f.complex_roots():
        if r.imag == 0:
            m, d = arb_to_fraction(r.real.mid()), arb_to_fraction(r.real.rad())
            out.append((m - d, m + d))
    return sorted(out)


def _check_isolation(f, intervals):
    from symstab.exact.realroots import sign_at

    coeffs = [int(c) for c in f.coeffs()][::-1]
    truth = _complex_roots_real(f)
    assert len(intervals) == len(truth)
    for (lo, hi), (a, b) in zip(intervals, truth, strict=True):
        assert sign_at(coeffs, lo) * sign_at(coeffs, hi) < 0  # a root inside, exactly
        assert lo <= b and a <= hi  # the oracle's root is that one
    for (_, hi), (lo, _) in zip(intervals, intervals[1:], strict=False):
        assert hi < lo


@needs_flint
@settings(max_examples=60, deadline=None)
@given(st.integers(16, 40), st.integers(0, 10**6), st.sampled_from([3, 30, 300]))
def test_descartes_intervals_equal_complex_roots(n, seed, size):
    import random

    import flint

    from symstab.exact.isolation import real_intervals

    rng = random.Random(seed)
    coeffs = [rng.randint(-size, size) for _ in range(n)] + [rng.randint(1, size)]
    _, factors = flint.fmpz_poly(coeffs).factor()
    for f, _ in factors:
        if f.degree() >= 2:
            _check_isolation(f, real_intervals(f))


@needs_flint
@pytest.mark.parametrize("kind", ["mignotte", "chebyshev", "wilkinson_shift", "sparse"])
def test_descartes_on_hard_polynomials(kind):
    """Close roots (Mignotte: two roots 2·a^−(n+2)/2 apart), all roots real
    (Chebyshev + 1/3), many real roots (∏(x − k) + 1), a sparse x^n − 3x + 1: isolated
    exactly, through Descartes or its fallback."""
    import flint

    from symstab.exact.isolation import real_intervals

    x = flint.fmpz_poly([0, 1])
    if kind == "mignotte":
        f = x**20 - 2 * (50 * x - 1) ** 2
    elif kind == "chebyshev":
        T = [flint.fmpz_poly([1]), x]
        for _ in range(23):
            T.append(2 * x * T[-1] - T[-2])
        f = 3 * T[-1] + 1
    elif kind == "wilkinson_shift":
        f = flint.fmpz_poly([1])
        for k in range(1, 21):
            f *= x - k
        f += 1
    else:
        f = x**31 - 3 * x + 1
    for g, _ in f.factor()[1]:
        if g.degree() >= 2:
            _check_isolation(g, real_intervals(g))


@needs_flint
def test_refinement_at_the_coefficients_precision():
    """Interval Newton near a root of a polynomial with large coefficients needs their
    bits on top of the target: every root converges, none falls back."""
    import random

    import flint

    from symstab.exact import isolation
    from symstab.exact.isolation import real_intervals, refined_midpoints

    rng = random.Random(7)
    f = flint.fmpz_poly([1])
    for _ in range(30):  # real roots 0.1 … 5 with 60-bit rational approximations
        q = Fraction(rng.randint(1, 50), 10) + Fraction(rng.randint(1, 2**40), 2**60)
        f *= flint.fmpz_poly([-q.numerator, q.denominator])
    f += 1  # irreducible, coefficients of a few hundred bits
    g = f.factor()[1][0][0]
    coeffs = [int(c) for c in g.coeffs()][::-1]
    ivs = real_intervals(g)
    calls = []
    real_newton = isolation._interval_newton

    def spy(*args):
        calls.append(real_newton(*args))
        return calls[-1]

    isolation._interval_newton = spy
    try:
        xs = refined_midpoints(coeffs, ivs, 144)
    finally:
        isolation._interval_newton = real_newton
    assert calls and all(c is not None for c in calls)
    for x, (lo, hi) in zip(xs, ivs, strict=True):
        assert lo <= x <= hi


@needs_flint
def test_phase_crossovers_dropped_by_sign_equal_the_refined_ones():
    """margins drops roots of Im(K N conj M) where Re > 0 before refining them; the
    phase crossovers are those of the check at the refined points."""
    import random

    import numpy as np

    import symstab
    from symstab.frequency.axis import axis_parts, nonnegative_roots, qpoly, signs_on

    rng = random.Random(11)
    decided = 0
    for _ in range(6):
        poles = [-rng.uniform(0.2, 4) for _ in range(12)]
        den = [Fraction(float(c)) for c in np.real(np.poly(poles))]
        num = [Fraction(rng.randint(1, 9))]
        mu, mv = (qpoly(c) for c in axis_parts(den))
        nu, nv = (qpoly(c) for c in axis_parts(num))
        im, re = nv * mu - nu * mv, nu * mu + nv * mv
        roots = [r for r in nonnegative_roots(im) if r.hi > 0 and not r.is_zero]
        signs = signs_on(re, [r.tight or (r.lo, r.hi) for r in roots])
        for r, s in zip(roots, signs, strict=True):
            exact = sp.sign(re.as_expr().subs(re.gens[0], r.value).evalf(60))
            assert s == 0 or s == exact
            decided += s != 0
        m = symstab.margins((num, den), "s")
        negative = [r for r, s in zip(roots, signs, strict=True) if s < 0]
        assert len(m.phase_crossovers) == len(negative) + (1 if num[-1] * den[-1] < 0 else 0)
    assert decided > 20  # the filter decides, not only passes everything on

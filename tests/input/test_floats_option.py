"""``floats=`` is applied in one place (``numbers.float_fraction`` / ``reading_floats``)
for every entry point that takes it.  The entry points are enumerated from
``symstab.__all__``: one that takes ``floats`` and has no sample input below fails the
test, so a new one cannot escape."""

import inspect
import json

import pytest
import sympy as sp

import symstab

s, K = sp.symbols("s K")

T = sp.Rational(1, 10)
# name: (args with the float 0.1, the same with the exact 1/10, keyword arguments)
SAMPLES = {
    "charpoly": (([[0.1, 1.0], [0.0, 2.0]],), ([[T, 1], [0, 2]],), {}),
    "routh": (([1, 0.1, 1],), ([1, T, 1],), {}),
    "hurwitz": (([1, 0.1, 1],), ([1, T, 1],), {}),
    "jury": (([1, 0.1, 0.2],), ([1, T, 2 * T],), {"var": "z"}),
    "inertia": (([1, 0.1, 1],), ([1, T, 1],), {}),
    "stability": (([[0.1, 1.0], [-1.0, -2.0]],), ([[T, 1], [-1, -2]],), {}),
    "conditions": ((s**3 + sp.Float(0.1) * s**2 + s + K, "s"), (s**3 + T * s**2 + s + K, "s"),
                   {}),
    "region": ((s**3 + sp.Float(0.1) * s**2 + s + K, "s", "K"),
               (s**3 + T * s**2 + s + K, "s", "K"), {}),
    "nyquist": ((([0.1], [1, 0.1, 1]),), (([T], [1, T, 1]),), {"gain": 20}),
    "margins": ((([0.1], [1, 0.1, 1]),), (([T], [1, T, 1]),), {"gain": 20}),
    "bode": ((([0.1], [1, 0.1, 1]),), (([T], [1, T, 1]),), {"gain": 20, "points": 20}),
}


#: results that show the coefficients (an inertia or a verdict is the same either way)
EXPOSED = {"charpoly", "routh", "hurwitz", "jury", "conditions", "region", "margins", "bode"}


def _takes_floats():
    for name in symstab.__all__:
        f = getattr(symstab, name)
        if inspect.isfunction(f) and "floats" in inspect.signature(f).parameters:
            yield name


def _core(result) -> str:
    """The result without how it was typed (the floats_converted flags, and the input
    shown as typed: ``0.1`` or ``1/10``)."""
    if isinstance(result, sp.Poly):
        return str(result.all_coeffs())
    if isinstance(result, sp.Basic) or not hasattr(result, "to_dict"):
        return repr(result)

    def strip(x):
        if isinstance(x, dict):
            return {k: strip(v) for k, v in x.items() if k not in ("floats_converted", "expr")}
        if isinstance(x, list):
            return [strip(v) for v in x]
        return x
    return json.dumps(strip(result.to_dict()), sort_keys=True)


def test_every_entry_point_with_floats_has_a_sample():
    missing = set(_takes_floats()) - set(SAMPLES)
    assert not missing, f"add a sample input for {sorted(missing)}"


@pytest.mark.parametrize("name", sorted(_takes_floats()))
def test_decimal_floats_give_the_result_of_the_decimals(name):
    floats, exact, kwargs = SAMPLES[name]
    f = getattr(symstab, name)
    want = _core(f(*exact, **kwargs))
    assert _core(f(*floats, floats="decimal", **kwargs)) == want, name
    if name in EXPOSED:  # binary: the double's own value shows in the result
        assert _core(f(*floats, **kwargs)) != want, name


def test_charpoly_of_a_float_matrix_reads_the_decimal():
    assert symstab.charpoly([[0.1]], floats="decimal").all_coeffs() == [-1, sp.Rational(1, 10)]
    assert symstab.charpoly([[0.1]]).all_coeffs()[1] == sp.Rational(0.1)

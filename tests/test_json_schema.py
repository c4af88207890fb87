"""One JSON schema for every command and every result (symstab/schema.json): strict JSON
(no Infinity or NaN), a type and the version on top, structured numbers and sets."""

import json
from importlib import resources

import pytest

import symstab
from symstab.cli import main

jsonschema = pytest.importorskip("jsonschema")

COMMANDS = [
    ["charpoly", "0 1; -2 -3"],
    ["charpoly", "0 1; -k -3"],
    ["stability", "s^2 + s + 1"],
    ["stability", "s^2 + a s + 1", "--var", "s"],
    ["stability", "0 1; -1 0"],
    ["routh", "s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10"],
    ["routh", "s^3 + 3s^2 + 2s + K", "--var", "s"],
    ["hurwitz", "s^3 + 3s^2 + 3s + 1"],
    ["inertia", "s^3 + 1"],
    ["conditions", "s^3 + a s^2 + b s + 1", "--var", "s"],
    ["region", "s^3 + 3s^2 + 3s + 1 + K", "--var", "s", "--param", "K"],
    ["region", "s^2 + K s + K^2 - 1", "--var", "s", "--param", "K"],
    ["region", "s^3 + a s^2 + b s + 1", "--var", "s", "--param", "a,b", "--bounds=-1,4,-1,4"],
    ["region", "s + 1 + b exp(-s)", "--var", "s", "--param", "b", "--bounds=-5,5"],
    ["region", "s + a + b exp(-s)", "--var", "s", "--param", "a,b", "--bounds=-3,3,-3,3"],
    ["delay", "s^2 + a s + 1 + 0.5 exp(-s tau)", "--var", "s", "--independent"],
    ["delay", "s + 2 + exp(-s tau)", "--var", "s", "--independent"],
    ["mikhailov", "s^5 + 2s^4 + 3s^3 + 4s^2 + 5s + 6"],
    ["mikhailov", "s^2 + 1"],
    ["interlacing", "s^3 + 2s^2 + 3s + 1"],
    ["nyquist", "2 exp(-10 s)/(s + 1)"],
    ["nyquist", "(s/2-1/2)/(s^2-s)", "--gain", "7"],
    ["margins", "1/(s + 1)^3", "--gain", "4"],
    ["margins", "1/(s + 1)"],
    ["margins", "4 exp(-5 s)/(s + 1)^3"],
    ["delay", "s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "--var", "s", "--intervals", "tau",
     "--tau-max", "14"],
    ["delay", "s + exp(-s)", "--roots", "3", "--dps", "20"],
    ["delay", "s + exp(-2 s)"],
    ["delay", "(s + 1 + 2 exp(-s tau)) (s + 3 + 4 exp(-s tau))", "--var", "s", "--intervals",
     "tau", "--tau-max", "3"],
    ["delay", "s^2 + s + 2 + exp(-s tau1) + exp(-s tau2)", "--var", "s", "--region",
     "tau1,tau2", "--bounds", "0,6,0,6"],
    ["inertia", "(z - 1/2)(z + 1)(z - 3)", "--dt", "1"],
    ["jury", "z^3 - 1.2 z^2 + 0.5 z - 0.1"],
    ["nyquist", "1/(s+1), 2/(s+3); 0, 1/(s+2)"],
    ["nyquist", "4/(s+1)^3, 0; 0, 1/(s-1)"],
    ["jury", "z^2 + a z + b", "--var", "z"],
    ["jury", "(z^2 + 1)(z - 1/3)"],
    ["stability", "z^2 + a z + b", "--var", "z", "--dt", "0.5"],
    ["region", "z^2 - z + K", "--var", "z", "--param", "K", "--dt", "1"],
    ["floquet", "s^2 + 0.2 s + 2 - 0.4 cos(2t)", "--period", "pi"],
    ["margin", "s^2 + 0.2 s + 2 - 0.4 cos(2t)", "--period", "pi"],
    ["margin", "s^2 + 3s + 2", "--continuous"],
    ["chart", "s^2 + a s + b", "--p1", "a:-1:1:3", "--p2", "b:-1:1:3"],
    ["robust", "1, 2:3, 2:3, 1:5"],
    ["robust", "s^3 + (2 + q) s^2 + (1 + q + r) s + r", "--var", "s", "--bounds",
     "q=0:1,r=1:2"],
    ["locus", "1/(s (s + 1) (s + 2))"],
    ["pid", "(s - 1)/(s^3 + 4 s^2 + 5 s + 2)", "--kp", "-1"],
    ["pid", "1/(s^2 + 3 s + 2)", "--kp", "0:2:3", "--kind", "PI"],
    ["pid", "exp(-s)/(s^2 + 3 s + 2)", "--kp", "1", "--bounds", "ki=-1:3,kd=-2:2"],
    ["model", "x' = a - (b + 1) x + x^2 y; y' = b x - x^2 y"],
    ["model", "x' = s (y - x); y' = r x - y - x z; z' = x y - b z"],
    ["model", "x' = a - (b + 1) x + x^2 y; y' = b x - x^2 y", "--hopf", "b"],
    ["model", "x' = a - (b + 1) x + x^2 y; y' = b x - x^2 y", "--hopf", "b", "--point",
     "a=1"],
    ["model", "x' = r x (1 - x(t - tau))", "--equilibrium", "x=1", "--at", "r=1", "--delay",
     "tau", "--tau-max", "10"],
]


@pytest.fixture(scope="module")
def validator():
    schema = json.loads(resources.files("symstab").joinpath("schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def _strict(text: str):
    def refuse(name):
        raise AssertionError(f"non-JSON constant {name}")
    return json.loads(text, parse_constant=refuse)


@pytest.mark.parametrize("argv", COMMANDS, ids=lambda a: " ".join(a)[:50])
def test_every_command_writes_json_that_follows_the_schema(capsys, validator, argv):
    assert main([*argv, "--json"]) == 0
    data = _strict(capsys.readouterr().out)
    validator.validate(data)
    assert data["symstab"] == symstab.__version__
    text = json.dumps(data)
    assert "Interval." not in text and "Interval(" not in text  # sets are structured


def test_every_command_is_covered():
    covered = {a[0] for a in COMMANDS}
    commands = set(symstab.cli.build_parser()._subparsers._group_actions[0].choices) - {"paper"}
    assert commands <= covered, commands - covered


def test_infinite_and_exact_numbers_are_structured(capsys):
    assert main(["margins", "1/(s + 1)", "--json"]) == 0
    data = _strict(capsys.readouterr().out)
    assert data["delay_margin"] == {"value": None, "exact": "oo"}
    assert main(["margins", "1/(s + 1)^3", "--gain", "4", "--json"]) == 0
    data = _strict(capsys.readouterr().out)
    assert data["exact_phase_crossovers"] == [{"value": 3 ** 0.5, "exact": "sqrt(3)"}]
    assert main(["region", "s^3 + 3s^2 + 3s + 1 + K", "--var", "s", "--param", "K",
                 "--json"]) == 0
    data = _strict(capsys.readouterr().out)
    assert data["region"] == {"set": "interval", "lo": -1, "hi": 8, "lo_open": True,
                              "hi_open": True}


def _large_floquet():
    """A 20-dimensional Floquet result: multipliers counted exactly, no certificate."""
    import sympy as sp

    t = sp.Symbol("t")
    n = 20
    A = -sp.eye(n) + sp.Matrix(n, n, lambda i, j: sp.Rational((i * 7 + j * 3) % 5 - 2, 4 * n)
                                * (1 + sp.cos(t)))
    return symstab.floquet(A, t, 2 * sp.pi)


PYTHON_RESULTS = [
    lambda: symstab.monodromy("s^2 + 2 - 0.4 cos(2t)", "t", "pi"),
    _large_floquet,
    lambda: symstab.periodic_delay("s + exp(-s tau)", "1.2", order=2, var="s"),
    lambda: symstab.periodic_delay("s + exp(-s tau)", "1.2", order=2, var="s").check(),
    lambda: symstab.delay_floquet("s + exp(-s tau)", "1.2", var="s"),
    lambda: symstab.mikhailov("s^3 + s^2 + s + 0.5").certificate,
    lambda: symstab.interlacing("s^3 + 2s^2 + 3s + 1"),
    lambda: symstab.stability_margin("s^2 + s + 0.5"),
    lambda: symstab.inertia("s^3 + 1"),
    lambda: symstab.inertia("z^2 - 0.25", sense="discrete"),
    lambda: symstab.delay_margin("s^2 + 0.5 s + 1 + 0.6 exp(-s tau)", "tau", "s"),
    lambda: symstab.delay_margin("s + 2 + exp(-s tau)", "tau", "s"),
    lambda: symstab.nyquist("(s-1)/((s-1)(s+1)), 0; 0, 1/(s+2)"),
    lambda: symstab.margins("2/(s - 1)"),
    lambda: symstab.bode("2/(s - 1)", points=20),
    lambda: symstab.region("s^3 + a s^2 + b s + 1", "s", ("a", "b"), bounds=((0, 4), (0, 4))),
]


@pytest.mark.parametrize("make", PYTHON_RESULTS)
def test_python_results_follow_the_schema(validator, make):
    data = _strict(json.dumps(make().to_dict(), allow_nan=False))
    validator.validate(data)


def test_the_schema_refuses_what_the_old_output_was(capsys, validator):
    assert main(["margins", "1/(s + 1)", "--json"]) == 0
    data = _strict(capsys.readouterr().out)
    for key, bad in [("delay_margin", "inf"), ("symstab", None), ("stable", "yes")]:
        broken = dict(data, **{key: bad})
        with pytest.raises(jsonschema.ValidationError):
            validator.validate(broken)
    with pytest.raises(jsonschema.ValidationError):
        validator.validate({"type": "Region", "symstab": "0", "parameter": "K",
                            "region": "Interval.open(-1, 8)"})
    with pytest.raises(jsonschema.ValidationError):
        validator.validate({k: v for k, v in data.items() if k != "type"})

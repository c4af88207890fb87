"""The introspective contract sweep: every door, found by enumeration, not from a list.

* every public function in ``symstab.__all__``, called from the first example of its own
  docstring (so an entry point added later is swept as soon as it is documented, and
  ``test_docstrings`` makes the example compulsory) with each parameter in turn replaced
  by hostile values;
* every model class in ``symstab.__all__`` (the frozen dataclasses of
  ``symstab.input.models``), each field in turn replaced by hostile values;
* every CLI subcommand and option from the argument parser, from the examples of the
  command's own ``--help``, each option's value replaced by hostile text.

Only ``SymstabError`` subclasses escape; a code string never runs (a canary file is
never created); every call is bounded in time (a SIGALRM turns a hang into a failure;
the bound is generous — speed is measured in ``benchmarks/``, this only catches work
that does not end)."""

from __future__ import annotations

import argparse
import ast
import dataclasses
import inspect
import io
import shlex
from contextlib import redirect_stderr, redirect_stdout
from fractions import Fraction

import numpy as np
import pytest
import sympy as sp
from test_fuzz import time_limit

import symstab
from symstab import models
from symstab.cli import build_parser, main
from symstab.errors import shown

CANARY = "symstab_canary_file"
CODE = f"__import__('os').system('touch {CANARY}') or 1"


def _deep(n: int):
    out: list = [1]
    for _ in range(n):
        out = [out]
    return out


HOSTILE = [
    None, True, 0, -1, 10**400, -(10**400), 2**70, float("nan"), float("inf"),
    -float("inf"), 1e-320, "", "  ", CODE, "nan", "1e309", "s" * 5000, "(" * 300,
    b"s^2 + 3 s + 2", [], [[]], [[1, 2], [3]], {}, {"a": 1}, {CODE: 1}, (1, 2, 3), object(),
    sp.nan, sp.zoo, sp.Symbol("q"), sp.Symbol(r"\input{x}"), complex(1, 2),
    np.array([np.nan]), np.zeros((2, 2, 2)), lambda x: x, _deep(3000), Fraction(1, 3),
    10**6, -0.0,
    # a parameter in a non-polynomial position, in a delay equation and a polynomial
    "s + sqrt(q) + exp(-s tau)", "s^2 + exp(q) s + q",
]


def _ids(values):
    return [f"{type(v).__name__}{k}" for k, v in enumerate(values)]


def _example_call(func) -> tuple[tuple, dict] | None:
    """(args, kwargs) of the first call of ``func`` in its docstring's examples whose
    arguments are all literals."""
    name = func.__name__
    lines, current = [], None
    for raw in (func.__doc__ or "").splitlines():
        line = raw.strip()
        if line.startswith(">>> "):
            if current is not None:
                lines.append(current)
            current = line[4:]
        elif line.startswith("... ") and current is not None:
            current += "\n" + line[4:]
        elif current is not None:
            lines.append(current)
            current = None
    if current is not None:
        lines.append(current)
    namespace = {n: getattr(symstab, n) for n in symstab.__all__}
    namespace.update({"np": np, "sp": sp, "symstab": symstab})
    for code in lines:
        try:
            tree = ast.parse(code)
        except SyntaxError:
            continue
        for node in ast.walk(tree):
            if not isinstance(node, ast.Call):
                continue
            f = node.func
            called = f.id if isinstance(f, ast.Name) else f.attr if isinstance(
                f, ast.Attribute) else None
            if called != name or any(k.arg is None for k in node.keywords) or any(
                    isinstance(a, ast.Starred) for a in node.args):
                continue

            def value(expr):  # an argument of our own doctest, evaluated as doctest does
                return eval(compile(ast.Expression(expr), "<example>", "eval"), namespace)
            try:
                return (tuple(value(a) for a in node.args),
                        {k.arg: value(k.value) for k in node.keywords})
            except Exception:  # noqa: BLE001 - a name the example defines later
                break
        try:  # the line defines what later lines use (imports, functions, values)
            exec(compile(code, "<example>", "exec"), namespace)
        except Exception:  # noqa: BLE001
            pass
    return None


FUNCTIONS = sorted(n for n in symstab.__all__ if inspect.isfunction(getattr(symstab, n)))


def test_every_public_function_has_a_literal_example():
    missing = [n for n in FUNCTIONS if _example_call(getattr(symstab, n)) is None]
    assert not missing, f"no literal example call in the docstring of {missing}"


def _slots():
    """(function name, parameter) for every parameter of every public function."""
    for name in FUNCTIONS:
        func = getattr(symstab, name)
        for p in inspect.signature(func).parameters.values():
            if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
                continue
            yield name, p.name


def _call_with(name: str, param: str, value):
    func = getattr(symstab, name)
    args, kwargs = _example_call(func)
    sig = inspect.signature(func)
    bound = sig.bind_partial(*args, **kwargs)
    bound.arguments[param] = value
    return func(*bound.args, **bound.kwargs)


#: a bound that only catches work that does not end (a loaded CI machine runs the
#: slowest legitimate call here, an integration over a stiff period, in about 20 s)
BOUND = 120


def _only_symstab_errors(call, *args):
    with time_limit(BOUND):
        try:
            call(*args)
        except symstab.SymstabError as exc:
            assert str(exc).strip(), "an error without a message"


@pytest.fixture(autouse=True)
def _in_tmp(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    yield
    assert not (tmp_path / CANARY).exists(), "a string was executed"


@pytest.mark.slow
@pytest.mark.parametrize("name, param", list(_slots()))
def test_every_parameter_of_every_function_takes_hostile_values(name, param):
    for value in HOSTILE:
        try:
            _only_symstab_errors(_call_with, name, param, value)
        except AssertionError:
            raise
        except Exception as exc:  # report which value broke which door
            raise AssertionError(f"{name}({param}={shown(value, 80)}) raised "
                                 f"{type(exc).__name__}: {exc}") from exc


# -- model classes -------------------------------------------------------------------------
def _model_classes():
    return sorted((n for n in symstab.__all__
                   if inspect.isclass(getattr(symstab, n))
                   and dataclasses.is_dataclass(getattr(symstab, n))
                   and getattr(symstab, n).__module__ == models.__name__), key=str)


s = sp.Symbol("s")
VALID_MODELS = {
    "Polynomial": lambda: symstab.as_polynomial("s^3 + 2 s^2 + 3 s + 1"),
    "TransferFunction": lambda: symstab.as_transfer_function("(s + 1)/(s^2 + 3 s + 2)"),
    "TransferMatrix": lambda: models.TransferMatrix(sp.Matrix([[1 / (s + 1), 0],
                                                               [0, 2 / (s + 3)]]), s),
    "QuasiPolynomial": lambda: symstab.as_quasi_polynomial("s^2 + s + exp(-s)", "s"),
    "StateSpace": lambda: models.StateSpace(sp.Matrix([[0, 1], [-2, -3]]),
                                            sp.Matrix([0, 1]), sp.Matrix([[1, 0]]),
                                            sp.Matrix([[0]])),
}


def test_every_model_class_has_a_valid_instance():
    assert set(_model_classes()) <= set(VALID_MODELS), set(_model_classes()) - set(VALID_MODELS)


def _model_slots():
    for name in _model_classes():
        for f in dataclasses.fields(getattr(symstab, name)):
            if f.init:
                yield name, f.name


@pytest.mark.parametrize("name, field", list(_model_slots()))
def test_every_model_field_takes_hostile_values(name, field):
    base = VALID_MODELS[name]()
    for value in HOSTILE:
        try:
            _only_symstab_errors(lambda v: dataclasses.replace(base, **{field: v}), value)
        except AssertionError:
            raise
        except Exception as exc:
            raise AssertionError(f"{name}({field}={shown(value, 80)}) raised "
                                 f"{type(exc).__name__}: {exc}") from exc


@pytest.mark.parametrize("name", list(VALID_MODELS))
def test_models_analysed_after_construction(name):
    """A model that constructs is one the criteria accept or refuse cleanly."""
    model = VALID_MODELS[name]()
    for call in (symstab.stability, symstab.nyquist, symstab.margins, symstab.mikhailov):
        _only_symstab_errors(call, model)


# -- the command line ----------------------------------------------------------------------
def _commands() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return dict(action.choices)


def _examples(sub: argparse.ArgumentParser) -> list[list[str]]:
    out = []
    for line in (sub.epilog or "").splitlines():
        line = line.strip()
        if line.startswith("symstab "):
            out.append(shlex.split(line)[1:])
    return out


def test_every_command_has_an_example():
    missing = [n for n, sub in _commands().items() if not _examples(sub)]
    assert not missing, missing


HOSTILE_TEXT = ["", " ", "nan", "inf", "-inf", "1e309", "-1e309", "0", "-1", "10" * 200,
                CODE, "x" * 3000, "a:b:c", "1,2,3,4,5", "--", "é", "(" * 300, "1/0",
                "-2:1:3", "0:1:100000000", "s^2+1"]


def _option_slots():
    for name, sub in _commands().items():
        for action in sub._actions:
            if not action.option_strings or action.nargs == 0 or action.dest == "help":
                continue
            yield name, action.option_strings[-1]


def _run_cli(argv: list[str]) -> tuple[int, str]:
    out, err = io.StringIO(), io.StringIO()
    with time_limit(BOUND), redirect_stdout(out), redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as exc:  # argparse's usage errors: status 2, one line
            code = exc.code
    return code, err.getvalue()


def _check_cli(argv: list[str]) -> None:
    code, message = _run_cli(argv)
    assert code in (0, 2), (argv, message[-500:])
    assert "Traceback" not in message, (argv, message[-500:])
    if code == 2:
        assert message.strip() and message.strip().count("\n") <= 1 or \
            message.startswith("usage:"), (argv, message)


@pytest.fixture
def _paper_checks_only(monkeypatch):
    """The paper job's own work is the README's first command (run in CI); here only its
    option handling is swept: after the output folder is checked, no example runs."""
    import symstab.paper as paper

    monkeypatch.setattr(paper, "_Doc", _NoDoc)


class _NoDoc:
    def __init__(self, *a, **k) -> None:
        raise symstab.InputError("(the sweep stops the paper job after its checks)")


@pytest.mark.slow
@pytest.mark.parametrize("name, option", list(_option_slots()))
def test_every_cli_option_takes_hostile_text(name, option, _paper_checks_only):
    base = _examples(_commands()[name])[0]
    for value in HOSTILE_TEXT:
        argv = [a for a in base]
        if option in argv:
            argv[argv.index(option) + 1] = value
        else:
            argv += [option, value]
        _check_cli(argv)


@pytest.mark.parametrize("name", [n for n in _commands() if n != "paper"])  # paper: no input
def test_every_cli_input_takes_hostile_text(name):
    base = _examples(_commands()[name])[0]
    for value in HOSTILE_TEXT:
        argv = [base[0], value, *base[2:]]
        _check_cli(argv)

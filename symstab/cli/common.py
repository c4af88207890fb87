"""What every command of the command line shares: the parser that fails in one line, the
common arguments, output (text, JSON, LaTeX) and figures."""

from __future__ import annotations

import argparse
import difflib
import json
import os
import re

from ..errors import InputError, shown
from ..input.parse import parse_expr
from ..render import jsonable, latex

__all__ = ["Parser", "check_plot", "print_json", "emit", "parse_range", "save_plot",
           "add_common", "exact_number", "join_negative_values", "value_options"]


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors (status 2) that suggest the closest command or
    option for a typo (``nyqist`` → ``nyquist``, ``--gian`` → ``--gain``)."""

    def error(self, message: str):  # one line, status 2
        self.exit(2, f"symstab: error: {message}{self._suggestion(message)}\n")

    def _options(self) -> list[str]:
        out = []
        for action in self._actions:
            out += [o for o in action.option_strings if o.startswith("--")]
            if isinstance(action, argparse._SubParsersAction):
                for sub in action.choices.values():
                    out += [o for a in sub._actions for o in a.option_strings
                            if o.startswith("--")]
        return sorted(set(out))

    def _suggestion(self, message: str) -> str:
        m = re.search(r"invalid choice: '([^']*)'", message)
        if m:
            choices = [c for a in self._actions for c in (getattr(a, "choices", None) or ())]
            near = difflib.get_close_matches(m.group(1), [str(c) for c in choices], n=1)
            return f"; did you mean {near[0]!r}?" if near else ""
        m = re.search(r"unrecognized arguments: (.*)", message)
        if m:
            for token in m.group(1).split():
                if token.startswith("--"):
                    near = difflib.get_close_matches(token.split("=")[0], self._options(), n=1)
                    if near:
                        return f"; did you mean {near[0]}?"
        return ""


def value_options(parser: argparse.ArgumentParser) -> set[str]:
    """The long options of the parser and its subcommands that take a value."""
    out: set[str] = set()
    for action in parser._actions:
        if action.option_strings and action.nargs != 0:
            out |= {o for o in action.option_strings if o.startswith("--")}
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                out |= value_options(sub)
    return out


def join_negative_values(argv: list[str], takes_value: set[str]) -> list[str]:
    """``--kp -2:1:3`` as ``--kp=-2:1:3``: after an option that takes a value, a value
    that starts with a minus sign (a negative number or range) is that value, not
    another option.

    >>> join_negative_values(["pid", "1/(s+1)", "--kp", "-2:1:3", "--json"], {"--kp"})
    ['pid', '1/(s+1)', '--kp=-2:1:3', '--json']
    """
    out: list[str] = []
    k = 0
    while k < len(argv):
        a = argv[k]
        if a in takes_value and k + 1 < len(argv) and re.match(r"-[0-9.]", argv[k + 1]):
            out.append(f"{a}={argv[k + 1]}")
            k += 2
            continue
        out.append(a)
        k += 1
    return out


def check_plot(args, result=None) -> None:
    """--plot FILE: a name, an existing folder, a format matplotlib writes — checked before
    any work; and, once the result is there, that it has a figure."""
    path = getattr(args, "plot", None)
    if path is None:
        return
    if result is not None:
        if not hasattr(result, "plot"):
            raise InputError(f"--plot: a {type(result).__name__} result has no figure (a "
                             "one-parameter region is an interval; plot two parameters)")
        return
    if not path.strip():
        raise InputError("--plot needs a file name, e.g. --plot figure.png")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise InputError(f"--plot: the folder {folder} does not exist", value=path)
    from ..render import plots

    if not plots.available():
        raise InputError("--plot needs matplotlib: pip install 'symstab[plot]'", value=path)
    ext = os.path.splitext(path)[1].lstrip(".").lower()
    formats = plots.formats()
    if ext not in formats:
        raise InputError(f"--plot: unknown figure format {shown(ext or '(none)')}; use one of "
                         f"{', '.join(sorted(formats))}", value=path)


def print_json(data, indent: int | None = None) -> None:
    """Strict JSON: a NaN or an infinity that slipped through is an error, not output."""
    print(json.dumps(data, indent=indent, allow_nan=False))


def emit(result, args) -> None:
    if args.json:
        data = result.to_dict() if hasattr(result, "to_dict") else \
            jsonable.document(type(result).__name__, value=result)
        print_json(data, indent=2)
    elif args.latex:
        print(result.to_latex() if hasattr(result, "to_latex") else f"${latex.math(result)}$")
    else:
        print(result)


def parse_range(text: str | None, flag: str) -> tuple[str, float, float, int]:
    parts = (text or "").split(":")
    if len(parts) != 4:
        raise InputError(f"{flag} takes NAME:LO:HI:N, got {shown(text)}", value=text)
    try:
        lo, hi = (float(parse_expr(x).expr.evalf()) for x in parts[1:3])
        n = int(parts[3])
    except (ValueError, TypeError):
        raise InputError(f"{flag}: LO and HI must be numbers and N an integer",
                         value=text) from None
    return parts[0].strip(), lo, hi, n


def save_plot(result, path: str, **kwargs) -> None:
    from ..render import plots

    if not hasattr(result, "plot"):
        raise InputError(f"--plot: a {type(result).__name__} result has no figure")
    try:
        plots.save(result, path, **kwargs)
    except OSError as exc:
        raise InputError(f"--plot: cannot write {path}: {exc.strerror or exc}",
                         value=path) from None


def add_common(cmd, input_help: str, var_help: str) -> None:
    """The arguments every analysis command takes: INPUT, --var, --at, --json | --latex."""
    cmd.add_argument("input", help=input_help + " (- reads it from standard input)")
    cmd.add_argument("--var", help=var_help)
    cmd.add_argument("--at", action="append", metavar="NAME=VALUE",
                     help="substitute a parameter value (repeatable)")
    out = cmd.add_mutually_exclusive_group()
    cmd.add_argument("--verbose", action="store_true",
                     help="show the certificates' internals (pieces, enclosures, bits)")
    out.add_argument("--json", action="store_true", help="JSON output (to_dict)")
    out.add_argument("--latex", action="store_true", help="LaTeX output")


def exact_number(text: str, what: str):
    """A number given on the command line, exact (a rational or a closed form)."""
    try:
        x = parse_expr(text).expr
    except InputError:
        raise InputError(f"{what}: {shown(text)} is not a number", value=text) from None
    if not (x.is_number and x.is_extended_real and x.is_finite):
        raise InputError(f"{what}: {shown(text)} is not a real number", value=text)
    return x

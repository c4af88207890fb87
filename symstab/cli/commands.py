"""The command line: ``symstab <command> INPUT [options]`` over the public functions.

Exit status 0 on success, 2 on bad input with a one-line message on stderr.
"""

from __future__ import annotations

import argparse
import os
import sys
import warnings
from collections.abc import Sequence

import numpy as np
import sympy as sp

from ..algebraic import criteria as algebraic
from ..delay import doors as delay_doors
from ..delay import parameters as delay_parameters
from ..errors import InputError, SymstabError, shown
from ..exact.balls import HAVE_FLINT
from ..frequency import hodograph as frequency
from ..frequency import loops
from ..input.grammar import is_name, normalize_name
from ..input.limits import MAX_GRID_POINTS, check_count, check_workers
from ..input.parse import parse_expr
from ..render import certificate_details, exact_digits, jsonable, latex
from ..version import __version__
from .common import Parser as _Parser
from .common import add_common as _common
from .common import check_plot as _check_plot
from .common import emit as _emit
from .common import join_negative_values, value_options
from .common import parse_range as _range
from .common import print_json as _print_json
from .common import save_plot as _save_plot
from .design import DESIGN_HELP, add_design_commands, run_design
from .model import add_model_command, run_model

__all__ = ["main"]

POLY_COMMANDS = ("routh", "hurwitz", "jury", "inertia", "conditions", "region")
FREQUENCY_COMMANDS = ("mikhailov", "interlacing", "nyquist", "margins", "delay")
PERIODIC_COMMANDS = ("floquet", "margin", "chart")



def _four_bounds(text: str):
    """--bounds LO1,HI1,LO2,HI2 as ((LO1, HI1), (LO2, HI2)), exact real numbers."""
    ends = [parse_expr(b).expr for b in text.split(",")]
    if len(ends) != 4 or not all(e.is_number and e.is_extended_real for e in ends):
        raise InputError("--bounds takes four numbers LO1,HI1,LO2,HI2, got "
                         f"{shown(text)}", value=text)
    return (ends[0], ends[1]), (ends[2], ends[3])

def _matrix(text: str) -> list[list[sp.Expr]]:
    """Rows separated by ';', entries by ',' (or blanks when no comma): '0 1; -2 -3'."""
    body = text.strip().removeprefix("[").removesuffix("]")
    rows = [r.strip().strip("[]") for r in body.replace("],", ";").split(";") if r.strip()]
    out = []
    for r in rows:
        cells = r.split(",") if "," in r else r.split()
        out.append([parse_expr(c).expr for c in cells if c.strip()])
    if not out:
        raise InputError("empty matrix", value=text)
    return out


def _values(pairs: Sequence[str] | None) -> dict[str, str] | None:
    """--at NAME=VALUE items: NAME a name of the grammar, VALUE a real number."""
    if not pairs:
        return None
    out = {}
    for item in pairs:
        item = " ".join(item) if isinstance(item, list) else str(item)
        name, sep, value = item.partition("=")
        name = name.strip()
        if not sep or not is_name(name):
            raise InputError(f"--at takes NAME=VALUE, got {shown(item)}", value=item)
        number = parse_expr(value.strip()).expr
        if not (number.is_number and number.is_extended_real):
            raise InputError(f"--at {name}=...: the value must be a real number, got "
                             f"{shown(value.strip())}", value=item)
        out[name] = value.strip()
    return out


def _names_in(system) -> set[str]:
    """The names that occur in a command's input (text or matrix rows)."""
    if isinstance(system, str):
        return {s.name for s in parse_expr(system).expr.free_symbols}
    return {s.name for row in system for c in row for s in c.free_symbols}


def _check_at(at: dict | None, system, extra: Sequence[str] = ()) -> None:
    """Every --at name must occur in the input: a typo is an error, not ignored."""
    if not at:
        return
    names = _names_in(system) | set(extra)
    missing = [k for k in at if normalize_name(k) not in names]
    if missing:
        raise InputError(f"--at {', '.join(missing)}: no such name in the input "
                         f"(it has {', '.join(sorted(names)) or 'none'})", value=missing)


def _run(args) -> None:
    if args.command in DESIGN_HELP:
        run_design(args)
        return
    if args.command == "model":
        run_model(args)
        return
    at = _values(args.at)
    _check_plot(args)
    if args.command != "charpoly":
        _check_at(at, _system_input(args.input), [args.t] if hasattr(args, "t") else [])
    if args.command == "charpoly":
        poly = algebraic.charpoly(_matrix(args.input), var=args.var or "lambda")
        expr = poly.as_expr()
        if args.json:
            _print_json(jsonable.document("CharPoly", charpoly=sp.sstr(expr),
                                          var=sp.sstr(poly.gens[0]),
                                          coefficients=list(poly.all_coeffs())))
        else:
            print(f"${latex.math(expr)}$" if args.latex else sp.sstr(expr))
        return
    if args.command == "stability":
        text = args.input
        system = _matrix(text) if ";" in text or text.strip().startswith("[") else text
        result = delay_doors.stability(system, args.var, at=at, sense=_sense(args))
        if isinstance(result, algebraic.Verdict):
            if args.json:
                _print_json(jsonable.document("Verdict", verdict=result))
            elif args.latex:
                print(rf"\textbf{{verdict:}} {result}")
            else:
                print(result)
        else:
            _emit(result, args)
        return
    if args.command == "region":
        params = args.param.split(",") if args.param else None
        if params and len(params) == 2:
            bounds = _four_bounds(args.bounds) if args.bounds else None
            result = delay_doors.region(args.input, args.var, params, at=at, bounds=bounds,
                                          sense=_sense(args))
            _emit(result, args)
            if args.plot:
                _save_plot(result, args.plot)
            return
        if params and len(params) > 2:
            raise InputError(f"--param takes one or two names, got {shown(args.param)}")
        if args.plot and params:  # one parameter named: refused before any work
            raise InputError("--plot: a one-parameter region is an interval, with no figure; "
                             "give two parameters (--param a,b)")
        window = None
        if args.bounds:  # one parameter: the window of a delay equation
            ends = [parse_expr(b).expr for b in args.bounds.split(",")]
            if len(ends) != 2 or not all(e.is_number and e.is_extended_real for e in ends):
                raise InputError("--bounds takes two numbers LO,HI for one parameter (the "
                                 f"window of a delay equation), got {shown(args.bounds)}",
                                 value=args.bounds)
            window = (ends[0], ends[1])
        result = delay_doors.region(args.input, args.var, params[0] if params else None,
                                         at=at, bounds=window, sense=_sense(args))
        if args.plot:
            raise InputError("--plot: a one-parameter region is an interval, with no figure; "
                             "give two parameters (--param a,b)")
        if isinstance(result, delay_parameters.ParameterIntervals):
            _emit(result, args)
        elif window is not None:
            raise InputError("--bounds with one parameter is the window of a delay equation; "
                             "a polynomial's region is exact on the whole line", value=args.bounds)
        elif args.json:
            _print_json(jsonable.document("Region", parameter=params[0] if params else None,
                                          region=result))
        else:
            print(f"${latex.math(result)}$" if args.latex else sp.sstr(result))
        return
    if args.command in FREQUENCY_COMMANDS:
        _frequency(args, at)
        return
    if args.command in PERIODIC_COMMANDS:
        _periodic(args, at)
        return
    func = getattr(algebraic, args.command)
    if args.command in ("inertia", "conditions"):
        result = func(args.input, args.var, at=at, sense=_sense(args))
    else:
        result = func(args.input, args.var, at=at)
    if args.command == "inertia":
        if args.json:
            _print_json(jsonable.document(type(result).__name__, **result.to_dict()))
        elif args.latex:
            names = list(result.to_dict())
            print("\n".join([r"\begin{tabular}{" + "r" * len(names) + "}", r"\toprule",
                             " & ".join(names) + r" \\", r"\midrule",
                             " & ".join(f"${v}$" for v in result.to_dict().values()) + r" \\",
                             r"\bottomrule", r"\end{tabular}"]))
        else:
            print(result)
        return
    _emit(result, args)


def _dt(args):
    """--dt H for a loop: the sample time, exact (a discrete loop in z)."""
    if getattr(args, "dt", None) is None:
        return None
    _sense(args)
    return parse_expr(args.dt).expr


def _sense(args) -> str | None:
    """--dt H: a discrete-time system (the polynomial in z, Schur stability)."""
    dt = getattr(args, "dt", None)
    if dt is None:
        return None
    value = parse_expr(dt).expr
    if not (value.is_number and value.is_real and value > 0):
        raise InputError(f"--dt takes a positive sample time, got {shown(dt)}", value=dt)
    return "discrete"


def _frequency(args, at) -> None:
    if args.command == "mikhailov":
        result = frequency.mikhailov(args.input, args.var, at=at, method=args.method,
                                     dps=args.dps, finitized=not args.raw)
    elif args.command == "nyquist":
        if at:
            raise InputError("nyquist takes numeric open loops (no --at)", value=at)
        result = loops.nyquist(args.input, args.var, gain=args.gain, delay=args.delay,
                               dt=_dt(args))
    elif args.command == "margins":
        if at:
            raise InputError("margins takes numeric open loops (no --at)", value=at)
        result = loops.margins(args.input, args.var, gain=args.gain, delay=args.delay,
                               digits=args.digits, dt=_dt(args), channel=args.channel)
    elif args.command == "delay":
        from ..delay import intervals as delay
        from ..delay import roots as delay_roots

        if args.tau is not None:
            at = dict(at or {})
            at["tau"] = args.tau
        if args.independent:
            from ..delay import independent as delay_independent

            names = [p.strip() for p in args.param.split(",")] if args.param else None
            result = delay_independent.delay_independent(
                args.input, args.var, at=at,
                param=names if names and len(names) > 1 else args.param,
                bounds=_four_bounds(args.bounds) if args.bounds else None)
        elif args.region:
            from ..delay import plane as delay_plane

            names = [t.strip() for t in args.region.split(",")]
            if len(names) != 2:
                raise InputError(f"--region takes two delay symbols TAU1,TAU2, got "
                                 f"{shown(args.region)}", value=args.region)
            box = _four_bounds(args.bounds) if args.bounds else ((0, 10), (0, 10))
            result = delay_plane.delay_region(args.input, names, box, args.var, at=at)
        elif args.intervals:
            result = delay.delay_intervals(args.input, args.intervals, args.var, at=at,
                                           tau_max=args.tau_max)
        elif args.roots is not None:
            result = delay_roots.roots(args.input, args.var, at=at, count=args.roots,
                                 dps=args.dps or 30)
        else:
            result = frequency.mikhailov(args.input, args.var, at=at)
    else:
        result = frequency.interlacing(args.input, args.var, at=at)
    _emit(result, args)
    if getattr(args, "plot", None):
        _save_plot(result, args.plot)


def _system_input(text: str):
    """A matrix (rows separated by ';') or a scalar equation / polynomial as text."""
    return _matrix(text) if ";" in text or text.strip().startswith("[") else text


def _periodic(args, at) -> None:
    from ..periodic import charts, margin
    from ..periodic import multipliers as periodic

    if args.period is None and args.command != "floquet" and \
            normalize_name(args.t) in _names_in(_system_input(args.input)):
        raise InputError(f"the input depends on the time {args.t}: a periodic system needs "
                         "--period T (or name another time variable with --t)")

    if args.command == "floquet":
        if args.period is None:
            raise InputError("floquet needs --period T")
        result = periodic.floquet(_system_input(args.input), args.t, args.period,
                                  method=args.method, dps=args.dps, var=args.var, at=at)
        _emit(result, args)
        if args.plot:
            _save_plot(result, args.plot, three_d=args.three_d)
        return
    if args.command == "margin":
        system = _system_input(args.input)
        if args.period is not None:
            system = periodic.floquet(system, args.t, args.period, var=args.var, at=at)
            result = margin.stability_margin(system, tol=args.tol)
        else:
            result = margin.stability_margin(system, args.var, at=at, tol=args.tol,
                                             sense="continuous" if args.continuous else None)
        _emit(result, args)
        if args.plot:
            _save_plot(result, args.plot)
        return
    p1, p2 = (_range(r, flag) for r, flag in ((args.p1, "--p1"), (args.p2, "--p2")))
    workers = check_workers(args.workers)
    if p1[0] == p2[0]:
        raise InputError(f"--p1 and --p2 name the same parameter {shown(p1[0])}")
    check_count(p1[3] * p2[3], "the number of grid points", MAX_GRID_POINTS)
    criterion = charts.criterion(_system_input(args.input), p1[0], p2[0], t=args.t,
                                 period=args.period, var=args.var, at=at)
    executor = None
    if workers > 1:
        from concurrent.futures import ProcessPoolExecutor

        executor = ProcessPoolExecutor(workers)
    try:
        result = charts.chart(criterion, p1, p2, executor=executor,
                              progress=not (args.json or args.latex),
                              label="spectral radius" if args.period else "verdict")
    finally:
        if executor is not None:
            executor.shutdown()
    _emit(result, args)
    if args.plot:
        _save_plot(result, args.plot)


_POLY_INPUT = ("a polynomial (\"s^3 + 3s^2 + 3s + 1\", coefficients allowed as parameters), or "
               "a square matrix as rows separated by ';' (\"0 1; -2 -3\")")
_LOOP_INPUT = ("an open loop W(s): \"4/(s+1)^3\", \"2 exp(-10 s)/(s + 1)\" (an exact delay), a "
               "discrete loop in z with --dt, or a MIMO loop as rows of transfer functions "
               "(\"1/(s+1), 2/(s+3); 0, 1/(s+2)\")")
#: command → (what it does, what INPUT is, examples)
_HELP = {
    "charpoly": ("The characteristic polynomial det(A - lambda E) of a square matrix (exact).",
                 "a square matrix as rows separated by ';' (\"0 1; -k -3\")",
                 ['symstab charpoly "0 1; -2 -3"', 'symstab charpoly "0 1; -k -3" --latex']),
    "stability": ("The verdict (asymptotically / marginally stable, unstable) of a polynomial or "
                  "matrix, or the stability conditions when it has parameters.", _POLY_INPUT,
                  ['symstab stability "s^3 + 3s^2 + 3s + 1"', 'symstab stability "0 1; -1 0"',
                   'symstab stability "s^2 + a s + b" --var s',
                   'symstab stability "z^2 - z + 0.5" --dt 1   # discrete: inside |z| = 1']),
    "routh": ("The Routh table with its special cases, exact counts and verdict (symbolic: the "
              "conditions and where a pivot vanishes).", _POLY_INPUT,
              ['symstab routh "s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10"',
               'symstab routh "s^3 + 3s^2 + 2s + K" --var s --latex']),
    "hurwitz": ("The Hurwitz matrix and its leading minors.", _POLY_INPUT,
                ['symstab hurwitz "s^3 + 3s^2 + 3s + 1"']),
    "jury": ("The discrete-time table (Bistritz's tabulation): roots inside the unit circle.",
             "a polynomial in z, a matrix, or a model",
             ['symstab jury "z^3 - 1.2 z^2 + 0.5 z - 0.1"',
              'symstab jury "z^2 + a z + b" --var z']),
    "inertia": ("Exact numbers of roots left of / on / right of the imaginary axis (with --dt: "
                "inside / on / outside the unit circle).", _POLY_INPUT,
                ['symstab inertia "(s^2 + 1)(s - 2)(s + 3)"',
                 'symstab inertia "(z - 1/2)(z + 1)(z - 3)" --dt 1']),
    "conditions": ("Necessary and sufficient stability conditions in the parameters "
                   "(Liénard–Chipart; with --dt the discrete ones).", _POLY_INPUT,
                   ['symstab conditions "s^3 + a s^2 + b s + 1" --var s',
                    'symstab conditions "z^2 + a z + b" --var z --dt 1']),
    "region": ("The exact set of parameter values giving stability: an interval set in one "
               "parameter, a certified cell decomposition in two.", _POLY_INPUT,
               ['symstab region "s^3 + 3s^2 + 3s + 1 + K" --var s --param K',
                'symstab region "s^3 + a s^2 + b s + 1" --var s --param a,b '
                '--bounds=-1,4,-1,4 --plot region.png',
                'symstab region "s + 1 + b exp(-s)" --var s --param b --bounds=-5,5']),
    "mikhailov": ("Mikhailov's criterion: the certified argument increment of f(i omega) "
                  "(also for delay equations).", "a polynomial or a quasi-polynomial "
                  "(\"s + exp(-s)\")",
                  ['symstab mikhailov "s^5 + 2s^4 + 3s^3 + 4s^2 + 5s + 6" --plot hodograph.png',
                   'symstab mikhailov "s^2 + 0.5 s + 1 + 0.6 exp(-1.2 s)"']),
    "interlacing": ("The interlacing (Hermite–Biehler) form of Mikhailov's criterion.",
                    "a polynomial", ['symstab interlacing "s^3 + 2s^2 + 3s + 1"']),
    "nyquist": ("Nyquist's criterion for a loop in unit negative feedback (generalized for "
                "MIMO loops; on the unit circle with --dt).", _LOOP_INPUT,
                ['symstab nyquist "2 exp(-10 s)/(s + 1)"',
                 'symstab nyquist "(s/2-1/2)/(s^2-s)" --gain 7',
                 'symstab nyquist "1/(s+1), 2/(s+3); 0, 1/(s+2)"',
                 'symstab nyquist "2/(z - 0.5)" --dt 1']),
    "margins": ("Gain, phase (unwrapped) and delay margins with every crossover, exact.",
                _LOOP_INPUT, ['symstab margins "1/(s + 1)^3" --gain 4',
                              'symstab margins "0.2/(z - 1)" --dt 0.1',
                              'symstab margins "4/(s+1)^3, 0.5/(s+2); 0, 1/(s+3)" --channel 0']),
    "delay": ("Delay equations: the certified count at fixed delays, the stability intervals in "
              "one (or commensurate) delay, the plane of two delays, the rightmost roots, or "
              "stability for every delay.",
              "a quasi-polynomial with the delay(s) as symbols or numbers",
              ['symstab delay "s + exp(-2 s)"',
               'symstab delay "s^2 + 0.5 s + 1 + 0.6 exp(-s tau)" --var s --intervals tau '
               '--tau-max 14',
               'symstab delay "s^2 + s + 2 + exp(-s tau1) + exp(-s tau2)" --var s '
               '--region tau1,tau2',
               'symstab delay "s + exp(-s)" --roots 6 --dps 25',
               'symstab delay "s^2 + a s + 1 + 0.5 exp(-s tau)" --var s --independent']),
    "floquet": ("Floquet multipliers of a periodic system (monodromy matrix, certified count "
                "inside the unit circle).", "", ['symstab floquet "s^2 + 0.2 s + 2 - 0.4 cos(2t)" '
                                                 '--period pi --plot fig4.png --three-d']),
    "margin": ("The stability margin / instability measure (bisection on the radius), or with "
               "--continuous the stability degree.", "",
               ['symstab margin "s^2 + 0.2 s + 2 - 0.4 cos(2t)" --period pi',
                'symstab margin "s^2 + 3s + 2" --continuous']),
    "chart": ("A stability chart: the certified verdict over a grid of two parameters.", "",
              ['symstab chart "s^2 + a s + b" --p1 a:-1:1:21 --p2 b:-1:1:21 --plot chart.png']),
}


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="symstab", description="Exact and certified stability analysis of "
                     "linear dynamical systems: polynomials, matrices, loops, delay and "
                     "periodic equations.", epilog="symstab COMMAND --help shows each "
                     "command's input and examples.")
    parser.add_argument("--version", action="version",
                        version=f"symstab {__version__} (python-flint "
                        f"{'yes' if HAVE_FLINT else 'no'})")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser,
                                metavar="COMMAND")
    for name in ("charpoly", "stability", *POLY_COMMANDS, *FREQUENCY_COMMANDS):
        what, inp, examples = _HELP[name]
        cmd = sub.add_parser(name, help=what, description=what,
                             epilog="examples:\n" + "\n".join(f"  {e}" for e in examples),
                             formatter_class=argparse.RawDescriptionHelpFormatter)
        _common(cmd, inp, "the variable (inferred when the input has one symbol)")
        if name in ("stability", "inertia", "conditions", "region"):
            cmd.add_argument("--dt", metavar="H", help="discrete time with sample time H: "
                             "roots inside the unit circle (the polynomial in z)")
        if name == "region":
            cmd.add_argument("--param", help="parameter, or two separated by a comma")
            cmd.add_argument("--bounds", help="k1lo,k1hi,k2lo,k2hi for two parameters; lo,hi "
                             "the window for one parameter of a delay equation")
            cmd.add_argument("--plot", metavar="FILE", help="save a figure (two parameters)")
        if name == "mikhailov":
            cmd.add_argument("--method", default="auto",
                             choices=("auto", "certified", "ode", "exact"))
            cmd.add_argument("--dps", type=int, help="digits for --method ode")
            cmd.add_argument("--raw", action="store_true",
                             help="draw f(i omega) instead of the finite spiral")
            cmd.add_argument("--plot", metavar="FILE", help="save the hodograph")
        if name in ("nyquist", "margins"):
            cmd.add_argument("--dt", metavar="H", help="a discrete loop in z with sample time H")
            cmd.add_argument("--gain", default="1", help="loop gain K (exact)")
            cmd.add_argument("--delay", default="0", help="delay tau >= 0 (exact)")
        if name == "delay":
            cmd.add_argument("--intervals", metavar="TAU",
                             help="stability intervals in the delay TAU (a symbol)")
            cmd.add_argument("--tau-max", type=float, help="follow switches up to here")
            cmd.add_argument("--region", metavar="TAU1,TAU2",
                             help="cells and crossing curves in the plane of two delays")
            cmd.add_argument("--bounds", help="tau1lo,tau1hi,tau2lo,tau2hi for --region "
                             "(default 0,10,0,10); alo,ahi,blo,bhi for the plane of "
                             "--independent --param a,b (default -10,10,-10,10)")
            cmd.add_argument("--roots", type=int, metavar="N", help="the N rightmost roots")
            cmd.add_argument("--tau", help="value of the delay symbol tau (like --at tau=...)")
            cmd.add_argument("--independent", action="store_true",
                             help="stability for every delay tau >= 0: the verdict, the "
                                  "conditions in the parameters, the exact set in --param")
            cmd.add_argument("--param", help="the parameter of --independent's exact set, or "
                                              "two (a,b) for its exact plane")
            cmd.add_argument("--dps", type=int, help="digits of the roots")
        if name in ("nyquist", "margins", "interlacing", "delay"):
            cmd.add_argument("--plot", metavar="FILE", help="save a figure")
        if name == "margins":
            cmd.add_argument("--digits", type=int, default=15, help="digits of crossovers")
            cmd.add_argument("--channel", type=int, metavar="I",
                             help="loop-at-a-time margins of channel I of a MIMO loop")
    for name in ("floquet", "margin", "chart"):
        text, _, examples = _HELP[name]
        cmd = sub.add_parser(name, help=text, description=text,
                             epilog="examples:\n" + "\n".join(f"  {e}" for e in examples),
                             formatter_class=argparse.RawDescriptionHelpFormatter)
        _common(cmd, "matrix rows in t separated by ';', a scalar equation in the derivative "
                "(\"s^2 + 2 - 0.4 cos(2t)\"), or a polynomial",
                "derivative / characteristic variable")
        cmd.add_argument("--t", default="t", help="time variable (default t)")
        cmd.add_argument("--period", help="the period T (periodic systems)")
        if name == "floquet":
            cmd.add_argument("--method", default="auto",
                             choices=("auto", "collocation", "extrapolation", "taylor",
                                      "euler", "rk4", "dop853", "mp"))
            cmd.add_argument("--dps", type=int, help="digits (method mp)")
            cmd.add_argument("--three-d", action="store_true", help="3-D hodograph (Fig. 4)")
        if name == "margin":
            cmd.add_argument("--continuous", action="store_true",
                             help="spectral abscissa (stability degree) instead of radius")
            cmd.add_argument("--tol", type=float, default=1e-12, help="relative bracket width")
        if name == "chart":
            cmd.add_argument("--p1", required=True, metavar="NAME:LO:HI:N")
            cmd.add_argument("--p2", required=True, metavar="NAME:LO:HI:N")
            cmd.add_argument("--workers", type=int, default=1, help="processes (default 1)")
        cmd.add_argument("--plot", metavar="FILE", help="save a figure")
    add_design_commands(sub)
    add_model_command(sub)
    paper = sub.add_parser("paper", help="reproduce the paper's examples (text, LaTeX, "
                           "figures)", description="Reproduce every example of the paper: "
                           "text on stdout, a LaTeX document and figures in --out.",
                           epilog="examples:\n  symstab paper --out paper-output",
                           formatter_class=argparse.RawDescriptionHelpFormatter)
    paper.add_argument("--out", default="paper-output", help="output folder")
    paper.add_argument("--author", default=None, help="the document's author (plain text)")
    return parser


def help_texts() -> list[tuple[str, str]]:
    """[("symstab", main help), (command, its --help), …] for the documentation."""
    parser = build_parser()
    out = [("symstab", parser.format_help())]
    for action in parser._subparsers._group_actions:  # the one sub-command action
        out += [(name, sub.format_help()) for name, sub in action.choices.items()]
    return out


# the library's keyword advice, in the command line's words
_ADVICE = (("with var=", "with --var"), ("(var=)", "(--var)"), ("with at=", "with --at NAME=VALUE"),
           ("(use at=)", "(use --at NAME=VALUE)"), ("(at=)", "(--at NAME=VALUE)"),
           ("raise dps=", "raise --dps"))


def _cli_message(exc: SymstabError) -> str:
    message = " ".join(str(exc).split("\n")[:1])
    for lib, cli in _ADVICE:
        message = message.replace(lib, cli)
    return message


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``symstab`` command; returns the exit status.

    0 on success, 2 on bad input (one line on stderr), 130 on Ctrl-C; a closed pipe
    (``symstab ... --json | head``) ends quietly.  Anything else is a bug in symstab:
    one line asking for a report, status 3 — never a traceback.
    """
    parser = build_parser()
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser.parse_args(join_negative_values(argv, value_options(parser)))
    if getattr(args, "input", None) == "-":  # the input from stdin (a pipe, a file)
        args.input = sys.stdin.read().strip()
    try:
        with warnings.catch_warnings(), np.errstate(all="ignore"), exact_digits():
            warnings.simplefilter("ignore", RuntimeWarning)
            if args.command == "paper":
                from ..paper import run

                run(args.out, author=args.author)
            else:
                with certificate_details(bool(getattr(args, "verbose", False))):
                    _run(args)
            sys.stdout.flush()
    except SymstabError as exc:
        print(f"symstab: error: {type(exc).__name__}: {_cli_message(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("symstab: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # the reader went away (| head): no more output, no traceback at exit
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0
    except Exception as exc:  # noqa: BLE001 - the last guard: a bug, said in one line
        print(f"symstab: internal error (please report it): {type(exc).__name__}: "
              f"{' '.join(str(exc).split())[:300]}", file=sys.stderr)
        return 3
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

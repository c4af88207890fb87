"""The design commands of the command line: ``robust``, ``locus``, ``pid``."""

from __future__ import annotations

import argparse

from ..design.locus import root_locus
from ..design.pid import pid_region
from ..design.robust import robust
from ..errors import InputError, shown
from .common import add_common, check_plot, emit, exact_number, save_plot

__all__ = ["DESIGN_HELP", "add_design_commands", "run_design"]

#: command → (what it does, what INPUT is, examples)
DESIGN_HELP = {
    "robust": ("Robust stability over a box of uncertain coefficients: Kharitonov's four "
               "polynomials for independent intervals, the edge theorem for coefficients "
               "affine in shared parameters (exact).",
               "a polynomial whose parameters get --bounds, or the coefficient intervals "
               "highest degree first (\"1, 2:3, 2:3, 1:5\")",
               ['symstab robust "s^3 + a2 s^2 + a1 s + a0" --var s '
                '--bounds a2=2:3,a1=2:3,a0=1:2',
                'symstab robust "1, 2:3, 2:3, 1:5"',
                'symstab robust "s^3 + (2 + q) s^2 + (1 + q + r) s + r" --var s '
                '--bounds q=0:1,r=1:2']),
    "locus": ("The root locus of K·W(s) in unit negative feedback with its exact events: "
              "axis-crossing gains and frequencies, breakaway points, asymptotes, the stable "
              "gain set.", "an open loop W(s) without delay: \"1/(s (s + 1) (s + 2))\"",
              ['symstab locus "1/(s (s + 1) (s + 2))"',
               'symstab locus "(s + 3)/(s (s - 1) (s + 6))" --gain K --plot locus.png']),
    "pid": ("Stabilising PID (PI, PD) gains of a plant, exactly: for each kp the stable "
            "polygons in (ki, kd) (intervals for PI/PD), each checked by exact inertia, and "
            "the kp range with stabilising gains.",
            "a proper plant N(s)/D(s), optionally with a delay exp(-L s): "
            "\"(s - 1)/(s^3 + 4 s^2 + 5 s + 2)\" (with a delay, give --kp and --bounds)",
            ['symstab pid "(s - 1)/(s^3 + 4 s^2 + 5 s + 2)" --kp -1',
             'symstab pid "(s^3 - 4 s^2 + s + 2)/(s^5 + 8 s^4 + 32 s^3 + 46 s^2 + 46 s + 17)" '
             '--kp=-6:3:4 --plot pid.png',
             'symstab pid "1/(s^2 + 3 s + 2)" --kind PI --kp 1',
             'symstab pid "exp(-s)/(s^2 + 3 s + 2)" --kp 1 --bounds ki=-1:3,kd=-2:2']),
}


def add_design_commands(sub) -> None:
    """Add robust, locus and pid to the sub-command parsers."""
    for name, (what, inp, examples) in DESIGN_HELP.items():
        cmd = sub.add_parser(name, help=what, description=what,
                             epilog="examples:\n" + "\n".join(f"  {e}" for e in examples),
                             formatter_class=argparse.RawDescriptionHelpFormatter)
        add_common(cmd, inp, "the variable (inferred when the input has one symbol)")
        if name == "robust":
            cmd.add_argument("--bounds", metavar="NAME=LO:HI,...",
                             help="the box of the parameters")
        if name == "locus":
            cmd.add_argument("--gain", default="K", help="the gain's name (default K)")
        if name == "pid":
            cmd.add_argument("--kp", metavar="KP | LO:HI:N",
                             help="one kp, or N values from LO to HI (write --kp=-6:3:4 when LO "
                             "< 0); default: spread over the kp range")
            cmd.add_argument("--kind", default="PID", choices=("PID", "PI", "PD"))
            cmd.add_argument("--bounds", metavar="ki=LO:HI,kd=LO:HI",
                             help="the window of the free gains")
        cmd.add_argument("--plot", metavar="FILE", help="save a figure")


def _pairs(text: str, flag: str) -> dict:
    """NAME=LO:HI,... → {name: (lo, hi)}, exact."""
    out = {}
    for item in text.split(","):
        name, eq, rng = item.partition("=")
        ends = rng.split(":")
        if not eq or not name.strip() or len(ends) != 2:
            raise InputError(f"{flag} takes NAME=LO:HI items separated by commas, got "
                             f"{shown(item)}", value=text)
        out[name.strip()] = tuple(exact_number(e, f"{flag} {name.strip()}") for e in ends)
    return out


def _intervals(text: str) -> list:
    """Coefficient intervals "1, 2:3, 1:5" (highest degree first)."""
    out = []
    for item in text.split(","):
        ends = item.split(":")
        if len(ends) > 2 or not item.strip():
            raise InputError("coefficient intervals are NUMBER or LO:HI separated by commas, "
                             f"got {shown(item)}", value=text)
        vals = [exact_number(e, "coefficient interval") for e in ends]
        out.append(tuple(vals) if len(vals) == 2 else vals[0])
    return out


def _kp_values(text: str | None):
    if text is None:
        return None
    parts = text.split(":")
    if len(parts) == 1:
        return exact_number(parts[0], "--kp")
    if len(parts) != 3:
        raise InputError(f"--kp takes KP or LO:HI:N, got {shown(text)}", value=text)
    lo, hi = (exact_number(p, "--kp") for p in parts[:2])
    try:
        n = int(parts[2])
    except ValueError:
        raise InputError(f"--kp: N must be an integer, got {shown(parts[2])}",
                         value=text) from None
    if n < 1 or n > 200:
        raise InputError(f"--kp: N must be between 1 and 200, got {n}", value=text)
    if not lo <= hi or (n > 1 and lo == hi):
        raise InputError(f"--kp: LO < HI is needed, got {shown(text)}", value=text)
    return [lo + (hi - lo) * k / max(1, n - 1) for k in range(n)]


def run_design(args) -> None:
    """Run robust, locus or pid from parsed arguments."""
    check_plot(args)
    if args.at:
        raise InputError(f"--at: {args.command} takes its parameters from --bounds")
    if args.command == "robust":
        if args.bounds:
            result = robust(args.input, _pairs(args.bounds, "--bounds"), args.var)
        else:
            if any(ch.isalpha() for ch in args.input):
                raise InputError("robust: give --bounds NAME=LO:HI,... for the parameters, "
                                 "or the coefficient intervals as \"1, 2:3, 1:5\"",
                                 value=args.input)
            result = robust(_intervals(args.input), None, args.var)
    elif args.command == "locus":
        result = root_locus(args.input, args.var, gain=args.gain)
    else:
        bounds = _pairs(args.bounds, "--bounds") if args.bounds else None
        result = pid_region(args.input, kp=_kp_values(args.kp), bounds=bounds,
                            kind=args.kind, var=args.var)
        if not result.plant.delay:
            _ = result.kp_range  # shown with the slices
    emit(result, args)
    if args.plot:
        save_plot(result, args.plot)

"""Plain-text views of results: aligned tables."""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from ..input.models import display_number
from . import CERTIFICATE_DETAILS, RENDERERS, complex_text, text_design, text_dynamics
from .latex_math import math as _tex
from .tables import polynomial_text, table

__all__ = ["render", "renderer_for", "table", "polynomial_text", "algebraic_value",
           "critical_delay"]


def _s(x) -> str:
    return sp.sstr(x)


def _decimal(x, upward: bool, digits: int = 10) -> str:
    """A rational as a decimal: exact when short, else rounded outward."""
    from decimal import ROUND_CEILING, ROUND_FLOOR, Context, Decimal

    exact = Decimal(x.numerator) / Decimal(x.denominator) if x.denominator & \
        (x.denominator - 1) == 0 else None  # dyadic: finite decimal
    if exact is not None and len(exact.as_tuple().digits) <= digits:
        return f"{exact.normalize():f}" if exact else "0"
    ctx = Context(prec=digits, rounding=ROUND_CEILING if upward else ROUND_FLOOR)
    d = ctx.divide(Decimal(x.numerator), Decimal(x.denominator))
    return f"{d.normalize():f}"


def algebraic_value(value: float, F, interval, var: str = "ω") -> str:
    """A real algebraic number as its value and where it is exactly:
    ``0.4626… (root of ω^10 + 5ω^8 + … in (0.46, 0.47))``."""
    F = F.clear_denoms()[1].primitive()[1] if F.degree() > 0 else F
    coeffs = [int(c) for c in F.all_coeffs()]
    if coeffs and coeffs[0] < 0:
        coeffs = [-c for c in coeffs]
    lo, hi = interval
    if lo == hi:  # a rational root: the number says it all
        return f"{lo.numerator}" if lo.denominator == 1 else f"{lo.numerator}/{lo.denominator}"
    where = f"in ({_decimal(lo, False)}, {_decimal(hi, True)})"
    return f"{value:.12g} (root of {polynomial_text(coeffs, var)} {where})"


def critical_delay(c) -> str:
    """``1.0627 = (θ + 2π·1)/ω, θ = 0.95, ω = 0.89 (root of … in …)``."""
    fr = c.frequency
    theta = sum(fr.theta_bounds) / 2
    scale = "" if fr.scale == 1 else f"{fr.scale}·"
    turn = f" + 2π·{c.m}" if c.m else ""
    formula = f"{scale}(θ{turn})/ω" if turn else f"{scale}θ/ω"
    return (f"{c.value:.12g} = {formula}, θ = {theta:.12g}, "
            f"ω = {algebraic_value(fr.value, fr.F, fr.interval)}")


def _delay_margin(r) -> str:
    if r.crossing is None:
        return "delay margin: " + ("oo (no root ever crosses)" if r.value == math.inf else
                                   "0 (not asymptotically stable at tau = 0)")
    return f"delay margin: {critical_delay(r.crossing)}"


def _entry(c, floats: bool) -> str:
    """A table entry; with float input, a long exact rational is shown rounded (≈)."""
    if floats and isinstance(c, sp.Rational) and not c.is_Integer:
        shown = display_number(c, True)
        if shown != sp.sstr(c):
            return shown
        if len(shown) > 16:
            return f"≈{float(c):.12g}"
    return _s(c)


def _routh(t) -> str:
    var = t.polynomial.var
    floats = t.polynomial.floats_converted
    rows = [[f"{var}^{k}", *(_entry(c, floats) for c in row)]
            for k, row in zip(t.powers, t.rows, strict=True)]
    out = [f"Routh table of {t.polynomial}", table(None, rows)]
    for e in t.special:
        what = ("zero pivot replaced by epsilon -> 0+" if e.kind == "zero_pivot"
                else f"row of zeros: derivative of auxiliary polynomial {e.auxiliary}")
        out.append(f"row {var}^{e.power}: {what}")
    out.extend(_summary(t))
    return "\n".join(out)


def _jury(t) -> str:
    var = t.polynomial.var
    n = t.polynomial.degree
    width = max(len(r) for r in t.rows)
    rows = [[f"T{n - k}", *(_s(c) for c in row), *[""] * (width - len(row)),
             f"T{n - k}(1) = {_s(v)}"]
            for k, (row, v) in enumerate(zip(t.rows, t.values_at_one, strict=True))]
    out = [f"discrete-time (Bistritz) table of {t.polynomial} in {var}", table(None, rows)]
    if t.singular_row is not None:
        what = {"zero_row": "a row of zeros (reciprocal factors)",
                "zero_constant": "T_k(0) = 0", "zero_at_one": "T_k(1) = 0"}[t.singular_kind]
        out.append(f"singular at T{t.singular_row}: {what}; counts from the exact bilinear "
                   "map")
    if t.inertia is not None:
        out.append(f"roots: {t.inertia}")
        out.append(f"verdict: {t.verdict}")
    if t.conditions is not None:
        out.append("Schur stable iff: " + ", ".join(f"{_s(f)} > 0"
                                                    for f in t.conditions.factors))
    return "\n".join(out)


def _summary(t) -> list[str]:
    lines = []
    if t.inertia is not None:
        lines.append(f"roots: {t.inertia}")
    if t.verdict is not None:
        lines.append(f"verdict: {t.verdict}")
    if getattr(t, "conditions", None) is not None:
        lines.append("stable iff: " + ", ".join(f"{_s(f)} > 0" for f in t.conditions.factors))
    if getattr(t, "degenerate_values", ()):
        vals = ", ".join(_s(v) for v in t.degenerate_values)
        lines.append(f"table not valid where a pivot vanishes: {vals}")
    elif getattr(t, "degenerate", ()):
        lines.append("table not valid where any of these vanishes: "
                     + ", ".join(_s(d) for d in t.degenerate))
    if t.polynomial.floats_converted:
        lines.append("note: decimals and floats were read exactly (floats as the binary "
                     "rationals they hold unless floats='decimal'); entries marked ≈ are "
                     "exact values rounded for display")
    return lines


def _hurwitz(h) -> str:
    m = h.matrix
    rows = [[_s(m[i, j]) for j in range(m.cols)] for i in range(m.rows)]
    minors = [[f"D{k}", _s(d)] for k, d in enumerate(h.minors, start=1)]
    out = [f"Hurwitz matrix of {h.polynomial}", table(None, rows), "leading minors:",
           table(None, minors)]
    if h.verdict is not None:
        out.append(f"verdict: {h.verdict}")
    return "\n".join(out)


def _conditions(c) -> str:
    if getattr(c, "sense", "continuous") == "discrete":
        n = c.polynomial.degree
        names = {"a0": "q(0) = p(1)", f"a{n}": f"leading coefficient of q: (-1)^{n} p(-1)"}
        lines = [f"Schur stable (every root inside the unit circle) iff all of, for "
                 f"p = {c.source}",
                 f"(Liénard–Chipart for its bilinear transform q(w) = (1 - w)^{n} "
                 f"p((1 + w)/(1 - w)) = {c.polynomial}):"]
        lines += [f"  {_s(f)} > 0    [{names.get(k, k + ' of q')}]"
                  for f, k in zip(c.factors, c.kinds, strict=False)]
        return "\n".join(lines)
    lines = [f"stable iff all of ({c.polynomial}):"]
    lines += [f"  {_s(f)} > 0    [{k}]" for f, k in zip(c.factors, c.kinds, strict=False)]
    return "\n".join(lines)


def section_text(sec, k2, edge, latex: bool = False) -> str:
    """A cell's bound in k2 over its strip: the box edge, the explicit curve k2 = e(k1),
    or "the j-th root in k2 of f"."""
    show = _tex if latex else _s
    if sec is None:
        return show(edge)
    if sec.explicit is not None:
        return show(sec.explicit)
    nth = ["1st", "2nd", "3rd"][sec.index] if sec.index < 3 else f"{sec.index + 1}th"
    if latex:
        return rf"\text{{{nth} root in ${_tex(k2)}$ of }} {_tex(sec.factor)} = 0"
    return f"[{nth} root in {k2} of {_s(sec.factor)} = 0]"


def _region2d(r) -> str:
    k1, k2 = r.params
    (a, b), (c, d) = r.bounds
    lines = [f"{r.heading} in ({k1}, {k2}) over the box "
             f"{_s(a)} < {k1} < {_s(b)}, {_s(c)} < {k2} < {_s(d)}",
             "boundary curves:"]
    lines += [f"  {name}: {_s(f)} = 0" for name, f in r.boundaries]
    rows = [[f"{_s(cell.k1[0])} < {k1} < {_s(cell.k1[1])}",
             f"{section_text(cell.lower, k2, c)} < {k2} < {section_text(cell.upper, k2, d)}",
             f"({_s(cell.sample[0])}, {_s(cell.sample[1])})", str(cell.right),
             "stable" if cell.stable else ""] for cell in r.cells]
    lines.append(f"cells (cylindrical: {k1} in an open strip, {k2} between the curves over "
                 f"that {k1}; every point of a cell has its sample's count):")
    lines.append(table([str(k1), str(k2), "sample", r.count_label, ""], rows))
    bounding = r.stable_boundaries
    if not any(cell.stable for cell in r.cells):
        lines.append("no stable point in the box")
    elif bounding:
        lines.append("the stable set in the box is bounded by "
                     + ", ".join(f"{_s(f)} = 0" for f in bounding) + " and the box")
    else:
        lines.append("the whole box is stable")
    lines.append(f"the cells are open; a point on a curve: stable_at({k1}, {k2}) decides it "
                 f"exactly (right_at({k1}, {k2}): the count)")
    return "\n".join(lines)


def _certificate(c) -> str:
    if not CERTIFICATE_DETAILS.get():  # the command line without --verbose
        what = ("the paper's ODE (3)" if c.method == "ode" else
                "exact (Cauchy index)" if c.method == "cauchy" or c.exact else
                "certified ball arithmetic")
        return f"count: {what} (--verbose shows the certificate)"
    return _certificate_details(c)


def _certificate_details(c) -> str:
    if c.method == "ode":
        return (f"ODE (3) at {c.bits} bits: m = {c.turns[0]:.6g} .. {c.turns[1]:.6g} "
                f"(margin {c.margin:.3g} to the nearest wrong integer)")
    if c.method == "cauchy":
        return (f"exact: m = {c.quarters} from the exact inertia (the Cauchy index of "
                "v/u; no sampling)")
    kind = "exact" if c.exact else f"m in [{c.turns[0]:.17g}, {c.turns[1]:.17g}]"
    return (f"certified ({kind}): {c.quarters} quarter turns over {len(c.pieces)} pieces, "
            f"{c.bits}-bit {c.backend} balls, {c.evaluations} enclosures, "
            f"margin {c.margin:.3g}")


def _mikhailov(m) -> str:
    out = [f"Mikhailov hodograph of {m.polynomial} (degree {m.n})"]
    if m.on_axis:
        out.append("f(i omega) = 0 at omega = " + ", ".join(_s(w) for w in m.on_axis)
                   + ": roots on the imaginary axis, the hodograph passes through 0")
    else:
        way = ", counter-clockwise" if m.turns > 0 else ", clockwise" if m.turns < 0 else ""
        out.append(f"argument increment: {_s(m.angle)}  (m = {m.turns} quadrants{way})")
        out.append(f"right-half-plane roots: (n - m)/2 = {m.right}")
    if m.certificate is not None:
        out.append(_certificate(m.certificate))
    out.append(f"verdict: {m.verdict}")
    return "\n".join(out)


def _interlacing(r) -> str:
    rows = [[lab, _s(w), f"{float(w):.6g}"] for lab, w in r.sequence]
    out = [f"interlacing (P5) for {r.polynomial}", f"u(omega) = {_s(r.u)}",
           f"v(omega) = {_s(r.v)}", table(["part", "root", "value"], rows),
           f"roots alternate: {'yes' if r.alternate else 'no'}", f"verdict: {r.verdict}"]
    return "\n".join(out)


def _loop(r) -> str:
    """K·W as typed: the gain shown only when it is not 1."""
    return f"{_s(r.gain)}*({r.open_loop})" if r.gain != 1 else str(r.open_loop)


def _nyquist(r) -> str:
    dt = getattr(r.open_loop, "dt", None)
    region = "outside the unit circle" if dt is not None else "in the right half-plane"
    boundary = "unit circle" if dt is not None else "axis"
    head = f"Nyquist criterion for the loop {_loop(r)} (unit negative feedback)"
    if dt is not None:
        head += f", discrete with sample time h = {float(dt):.12g}: z = e^(iωh), ω in [0, π/h]"
    out = [head, f"open-loop poles {region}: k = {r.open_loop_right}"]
    if r.open_loop_axis:
        out.append(f"open-loop poles on the {boundary} at omega = "
                   + ", ".join(_s(w) for w in r.open_loop_axis)
                   + (": passed on the outside (counted inside)" if dt is not None else
                      ": passed by semicircles to the right (counted as left)"))
    if r.closed_loop_axis:
        out.append(f"closed-loop roots on the {boundary} at omega = "
                   + ", ".join(_s(w) for w in r.closed_loop_axis)
                   + ": the plot passes through -1")
    else:
        out.append(f"counter-clockwise encirclements of -1: {r.encirclements}"
                   f" (needed for stability: {r.open_loop_right})")
    if r.closed_loop_right is not None:
        out.append(f"closed-loop roots {region}: Z = {r.closed_loop_right}")
    if r.hidden_modes is not None:
        out.append(_hidden_line(r, "numerator and denominator share"))
    if r.omega_cut is not None:
        out.append(f"exact tail past omega = {_s(r.omega_cut)} (|K N| < |M| there)")
    if r.certificate is not None:
        out.append(_certificate(r.certificate))
    out.append(f"verdict (closed loop): {r.verdict}")
    return "\n".join(out)


def _hidden_line(r, who: str) -> str:
    h = r.hidden_inertia
    return (f"{who} the factor {_s(r.hidden_modes)} (not cancelled): hidden modes, "
            f"{h.left} left / {h.imaginary} on the axis / {h.right} right; the verdict is "
            "of internal stability")


def _mimo_nyquist(r) -> str:
    loop = r.loop
    size = "×".join(map(str, loop.shape)) if hasattr(loop, "entries") else \
        f"{loop.shape[2]}×{loop.shape[1]} state-space ({loop.shape[0]} states)"
    out = [f"generalized Nyquist criterion, {size} loop, u = -K y with K = "
           f"{_s(r.feedback.tolist())}",
           f"open-loop poles φ_ol = {r.open_loop_poles}: P = {r.open_loop_right} in the "
           "right half-plane" + (f", on the axis at ω = {', '.join(map(_s, r.open_loop_axis))}"
                                 " (passed on the right)" if r.open_loop_axis else ""),
           f"closed loop φ_cl = φ_ol·det(I + L K) = {r.closed_loop}"]
    if r.encirclements is None:
        out.append(f"det(I + L K) passes through 0: closed-loop roots on the axis at ω = "
                   f"{', '.join(map(_s, r.closed_loop_axis))}")
    else:
        out.append(f"det(I + L(iω)K) encircles 0 N = {r.encirclements} times "
                   f"counter-clockwise: Z = P − N = {r.closed_loop_right} closed-loop "
                   "roots in the right half-plane")
    if r.hidden_modes is not None:
        out.append(_hidden_line(r, "the entries' numerators and denominators share"))
    out.append(f"verdict: {r.verdict}")
    return "\n".join(out)


def _margins(m) -> str:
    dt = getattr(m, "dt", None)
    out = [f"margins of the loop {_loop(m)}" + (
        f", discrete with sample time h = {float(dt):.12g} (frequencies in rad/s, up to π/h)"
        if dt is not None else "")]
    unwrapped = m.unwrapped_phase_margins or m.phase_margins
    rows = [["gain crossover", f"{w:.{m.digits}g}",
             f"phase margin {pm:.6f} deg" + (f" (unwrapped phase: {pu:.6f})"
                                             if abs(pu - pm) > 1e-9 else "")]
            for w, pm, pu in zip(m.gain_crossovers, m.phase_margins, unwrapped, strict=True)]
    rows += [["phase crossover", f"{w:.{m.digits}g}",
              f"gain margin {g:.10g} ({20 * math.log10(g):.4f} dB)"]
             for w, g in zip(m.phase_crossovers, m.gain_margins, strict=True)]
    if rows:
        out.append(table(["", "omega", ""], rows))
    else:
        out.append("no gain or phase crossover")
    gm, pm = m.gain_margin, m.phase_margin
    out.append("gain margin " + (f"{gm:.10g} ({20 * math.log10(gm):.4f} dB) at omega = "
                                 f"{m.gain_margin_frequency:.10g}" if math.isfinite(gm)
                                 else "inf (no phase crossover)")
               + "; phase margin " + (f"{pm:.6f} deg at omega = "
                                      f"{m.phase_margin_frequency:.10g}" if math.isfinite(pm)
                                      else "inf (no gain crossover)")
               + " (as MATLAB margin and python-control stability_margins report them)")
    if m.modulus_margin is not None:
        w = m.modulus_margin_frequency
        at = "as omega -> oo" if w == math.inf else f"at omega = {w:.10g}"
        out.append(f"modulus margin min|1 + L| = {m.modulus_margin:.10g} {at} (sensitivity "
                   f"peak Ms = {m.sensitivity_peak:.10g})")
    if not m.stable:
        out.append("closed loop not asymptotically stable: no delay margin")
    elif dt is not None:
        out.append(f"delay margin: {m.delay_margin:.10g} s = {m.delay_margin_samples:.10g} "
                   "samples")
    else:
        out.append(f"delay margin: {m.delay_margin}")
    return "\n".join(out)


def _bode(b) -> str:
    w = b.omega
    return (f"frequency response at {len(w)} frequencies, omega from {w[0]:.4g} to "
            f"{w[-1]:.4g} rad/s (the data: .omega, .magnitude, .phase, .to_numpy())\n"
            + _margins(b.margins))


def _frequencies(r) -> str:
    """The crossing frequencies as numbers and the polynomial they are the roots of
    (not the raw CRootOf expressions)."""
    freqs = getattr(r, "crossing_frequencies", ())
    if not r.frequencies:
        return "crossing frequencies: none (no root reaches the imaginary axis)"
    if not freqs:
        return "crossing frequencies: " + ", ".join(_s(w) for w in r.frequencies)
    values = ", ".join(f"{fr.value:.12g}" for fr in freqs)
    F = freqs[0].F.clear_denoms()[1].primitive()[1]
    coeffs = [int(c) for c in F.all_coeffs()]
    if coeffs[0] < 0:
        coeffs = [-c for c in coeffs]
    what = "|P(iω)|² − |Q(iω)|²" if len(r.quasi.terms) == 2 else \
        "the resultant in z = e^(-iωh) of f(iω, z) and its reflection"
    return (f"crossing frequencies ω: {values} (positive roots of {what} ∝ "
            f"{polynomial_text(coeffs, terms=6)})")


def neutral_note(q) -> str | None:
    """What a neutral equation's answer rests on: the difference operator and why its
    chains stay left (None for a retarded equation)."""
    ops = q.difference_operator
    if not ops:
        return None
    x = q.var
    D = " + ".join(f"({_s(b)})·{_s(sp.exp(-t * x))}" for t, b in ops)
    total = sum(abs(float(b)) for _, b in ops)
    if total < 1:
        return (f"neutral: the difference operator 1 + {D} is strongly stable (Σ|b_j| = "
                f"{total:.6g} < 1), so the roots' chains stay left of the axis; the counts "
                "use the neutral cut-off")
    dp = q.difference_polynomial  # the doors accept Σ|b_j| ≥ 1 only for a stable one
    return (f"neutral: the difference polynomial {dp.text(x)} has every root outside the "
            "unit circle (exact count), so the roots' chains stay left of the axis at these "
            f"delays' ratios; it is not strongly stable (Σ|b_j| = {total:.6g} ≥ 1): a small "
            "change of the ratio of the delays can move a chain right")


def _delay_intervals(r) -> str:
    out = [f"stability in the delay {r.tau} of {r.quasi}", _frequencies(r)]
    rows = [[f"{lo:.12g}", f"{hi:.12g}", str(n), "stable" if n == 0 else ""]
            for lo, hi, n in r.intervals]
    out.append(table([f"{r.tau} from", "to", "right", ""], rows))
    out.append(f"switches followed up to {r.tau} = {r.tau_max:.6g}" + (
        " (chosen: 10 × the largest first switch and its period; tau_max= or --tau-max "
        "sets it)"
        if r.tau_max_chosen else ""))
    if r.crossings:
        out.append(f"first critical delay: {r.crossings[0]}")
    if r.confirmed and len(r.confirmed) == len(r.intervals):
        out.append("every count confirmed by the certified Mikhailov count")
    elif r.confirmed:
        lo, hi, _ = r.intervals[r.confirmed[-1]]
        out.append(f"counts from the signed switches (exact directions); the count on "
                   f"({lo:.6g}, {hi:.6g}) confirmed by the certified Mikhailov count")
    out += [note for note in (neutral_note(r.quasi),) if note]
    return "\n".join(out)


def crossing_value(c) -> str:
    """How a crossing value is known: exact at ω = 0, certified at ω > 0."""
    if c.exact is not None:
        return "λ = 0: f(0) = 0, exact"
    if c.algebraic:
        poly = sp.Poly(c.polynomial, sorted(c.polynomial.free_symbols, key=str)[0])
        where = f"ω a root of {polynomial_text([int(x) for x in poly.all_coeffs()])}"
    else:
        where = "ω a root of Im A(iω)·conj B(iω)"
    if c.bounds[0] == c.bounds[1]:
        return f"±iω: {where}, value −Re A·conj B/|B|² (exactly this float)"
    width = max(c.bounds[1] - c.bounds[0], abs(c.value) * 2.0 ** -52)
    return f"±iω: {where}, value −Re A·conj B/|B|² (certified ±{width:.0e})"


def _parameter_intervals(r) -> str:
    a = r.param
    lo, hi = r.bounds
    out = [f"stability in the parameter {a} of {r.quasi}",
           f"f = A + {a}·B, A = {_s(r.split[0])}, B = {_s(r.split[1])}"]
    rows = [[f"{x:.12g}", f"{y:.12g}", str(n), "stable" if n == 0 else ""]
            for x, y, n in r.intervals]
    out.append(table([f"{a} from", "to", "right", ""], rows))
    out.append(f"window {a} in [{lo:g}, {hi:g}]" + (
        " (the default; bounds= or --bounds sets it)" if r.bounds_chosen else "") +
        ": every crossing value inside it found")
    if r.ends:
        rows = [[_s(c.exact) if c.exact is not None else f"{c.value:.12g}",
                 f"{c.omega:.12g}", crossing_value(c)] for c in r.ends]
        out.append("crossing values (a root on the imaginary axis):")
        out.append(table([a.name, "ω", "how"], rows))
    out.append("every count certified by the argument principle at a rational sample "
               "point of its interval")
    out += [note for note in (neutral_note(r.quasi),) if note]
    return "\n".join(out)


def _delay_independent(r) -> str:
    out = [f"stability for every delay τ ≥ 0 of {r.quasi}", f"P = {_s(r.P)}, Q = {_s(r.Q)}",
           "iff (i) P + Q is Hurwitz and (ii) F(y) = |P(i√y)|² − |Q(i√y)|² > 0 for every "
           "y = ω² > 0",
           f"F(y) = {_s(r.F)}"]
    if r.stable is not None:
        out.append("verdict: stable for every delay" if r.stable else
                   "verdict: not stable for every delay (P + Q not Hurwitz, or a root "
                   "reaches the axis at some delay: delay_intervals finds where)")
        return "\n".join(out)
    out.append("(i) " + "; ".join(f"{_s(c)}" for c in r.hurwitz.inequalities))
    if r.explicit is not None:
        out.append(f"(ii) {_s(r.explicit)}")
    else:
        out.append("(ii) F has no root in (0, ∞) and a positive leading coefficient "
                   "(decided exactly by holds(at=...))")
    if r.region is not None:
        out.append(f"exactly for {r.param} in {_s(r.region)}")
    if r.plane is not None:
        out += ["exactly, in the plane:", _region2d(r.plane)]
    return "\n".join(out)


def _coefficient_region(r) -> str:
    (a, b), (c, d) = r.bounds
    p, q = r.params
    if r.kind == "gains":
        A, B1, B2 = r.split
        head = (f"f = A + {p}·B1 + {q}·B2, A = {_s(A)}, B1 = {_s(B1)}, B2 = {_s(B2)}")
        curve = f"ω ↦ ({p}, {q}) solving {p}·B1(iω) + {q}·B2(iω) = −A(iω)"
    else:
        A0, A1, B0, B1, delay = r.split
        z = f"e^(-λ·{_s(delay)})"
        head = (f"f = A0 + A1·{z} + {p}·(B0 + B1·{z}), A0 = {_s(A0)}, A1 = {_s(A1)}, "
                f"B0 = {_s(B0)}, B1 = {_s(B1)}")
        curve = (f"ω ↦ ({p}, {q}): |A0 + {p}B0| = |A1 + {p}B1| at iω (two gains per ω), "
                 f"{_s(delay)} = (−arg z + 2πm)/ω with z = −(A0 + {p}B0)/(A1 + {p}B1)")
    out = [f"stability in the parameters ({p}, {q}) of {r.quasi}", head,
           f"box: {p} in [{a:g}, {b:g}], {q} in [{c:g}, {d:g}]; {r.resolution}² pixels"]
    for ln in r.lines:
        where = "λ = 0 a root" if ln.omega == 0 else f"±iω a root, ω = {ln.omega:.12g}"
        if ln.beta == 0:
            out.append(f"crossing line {p} = {-ln.gamma / ln.alpha:.12g} ({where})")
        else:
            out.append(f"crossing line {ln.alpha:.12g}·{p} + {ln.beta:.12g}·{q} + "
                       f"{ln.gamma:.12g} = 0 ({where})")
    out.append(f"crossing curve: {curve}")
    rows = [[f"{float(cell.sample[0]):.6g}", f"{float(cell.sample[1]):.6g}", str(cell.right),
             f"{100 * cell.area:.1f} %", "stable" if cell.right == 0 else ""]
            for cell in sorted(r.cells, key=lambda x: (x.right, -x.area))[:40]]
    out.append(table([f"{p} sample", f"{q} sample", "right", "area", ""], rows))
    out.append(f"stable share of the box: {100 * r.stable_area:.1f} %; every count certified "
               "by the argument principle at its rational sample point")
    out += [note for note in (neutral_note(r.quasi),) if note]
    return "\n".join(out)


def _delay_region(r) -> str:
    (a, b), (c, d) = r.bounds
    t1, t2 = r.taus
    out = [f"stability in the delays ({t1}, {t2}) of {r.quasi}",
           f"box: {t1} in [{a:g}, {b:g}], {t2} in [{c:g}, {d:g}]"]
    if r.crossing_set:
        parts = " ∪ ".join(f"[{lo:.12g}, {hi:.12g}]" for lo, hi in r.crossing_set)
        coeffs = [int(x) for x in r.heron.all_coeffs()]
        if coeffs[0] < 0:
            coeffs = [-x for x in coeffs]
        out.append(f"crossing set Ω: ω in {parts} (where H(ω) ≥ 0, the triangle |P0|, |P1|, "
                   f"|P2| closes; ends are roots of {polynomial_text(coeffs, terms=5)})")
    else:
        out.append("crossing set Ω: empty (|P0|, |P1|, |P2| never close a triangle: no root "
                   "reaches the axis for any delays)")
    pieces = sum(1 for _ in r.curves)
    out.append(f"crossing curves: {pieces} copies (branch, u, v) in the box")
    rows = [[f"{float(cell.sample[0]):.6g}", f"{float(cell.sample[1]):.6g}", str(cell.right),
             f"{100 * cell.area:.1f} %", "stable" if cell.right == 0 else ""]
            for cell in sorted(r.cells, key=lambda x: (x.right, -x.area))[:40]]
    out.append(table([f"{t1}", f"{t2}", "right", "area", ""], rows))
    if len(r.cells) > 40:
        out.append(f"… and {len(r.cells) - 40} smaller cells")
    out.append(f"asymptotically stable on {100 * r.stable_area:.1f} % of the box; each count "
               f"certified at its sample point ({r.resolution}² grid)")
    out += [note for note in (neutral_note(r.quasi),) if note]
    return "\n".join(out)


def _roots(r) -> str:
    import mpmath

    rows = [[mpmath.nstr(z.real, r.dps), mpmath.nstr(z.imag, r.dps)] for z in r.roots]
    out = [f"rightmost roots of {r.quasi} ({r.dps} digits)", table(["Re", "Im"], rows),
           f"right-half-plane roots (certified count): {r.right}"
           + ("; all of them found" if r.verified else "; NOT all found: raise count or N")]
    ops = r.quasi.difference_operator
    if ops:
        out.append(neutral_note(r.quasi))
        if len(ops) == 1 and not r.verified:
            (t, b), = ops
            out.append(f"the chain of roots approaches Re λ = ln|b|/τ = "
                       f"{math.log(abs(float(b))) / float(t):.12g}: infinitely many roots lie "
                       "right of any line left of it, so no count of them is complete there")
    return "\n".join(out)


def _monodromy(m) -> str:
    B = m.matrix
    rows = [[f"{x:.12g}" for x in row] for row in B]
    return "\n".join([f"monodromy matrix of {m.system.description}, period {m.period:.12g}",
                       table(None, rows),
                       f"method {m.method}, estimated error {m.error:.2g}"])


def _floquet(f) -> str:
    rows = [[complex_text(r), f"{abs(r):.12g}", f"{d:.2g}"]
            for r, d in zip(f.multipliers, f.errors, strict=True)]
    out = [f"Floquet multipliers of {f.monodromy.system.description}, period "
           f"{f.monodromy.period:.12g} ({f.monodromy.method}, error {f.monodromy.error:.2g})",
           table(["multiplier", "|ρ|", "error est."], rows),
           f"spectral radius: {f.spectral_radius:.12g}"]
    if f.winding is not None:
        how = (f"the winding on |ρ| = 1, certified, {len(f.certificate.pieces)} pieces"
               if f.certificate is not None else "an exact count through the bilinear map")
        out.append(f"det(B − ρE): {f.winding} of {len(f.multipliers)} roots inside |ρ| = 1 "
                   f"({how})")
    out.append(f"verdict: {f.verdict} — {f.reason}")
    return "\n".join(out)


def _margin(m) -> str:
    lo, hi = (float(x) for x in m.bracket)
    if m.sense == "discrete":
        out = [f"roots of {m.system} in the discrete sense (boundary |ρ| = 1)",
               f"max |ρ| = {m.radius:.12g}, certified in [{lo:.15g}, {hi:.15g}] "
               f"({m.counts} certified disc counts); eigenvalues: {m.estimate:.12g}"]
        if m.instability_measure is not None:
            out.append(f"instability measure R0 − 1 = {m.instability_measure:.12g}")
        else:
            out.append(f"stability margin r0 = {m.radius:.12g}")
    else:
        out = [f"spectral abscissa of {m.system}: max Re λ = {m.abscissa:.12g}, certified in "
               f"[{lo:.15g}, {hi:.15g}] ({m.counts} certified counts); roots: "
               f"{m.estimate:.12g}"]
        if m.degree is not None:
            out.append(f"stability degree {m.degree:.12g}")
        if m.chain is not None:
            out.append(f"neutral: a chain of roots approaches the difference operator's line "
                       f"Re λ = {m.chain:.12g}, "
                       "so max Re λ is a supremum at least that"
                       + (" — here the bracket reaches it: the supremum may be that line, "
                          "approached and not attained" if lo <= m.chain + 1e-15 else ""))
    if m.input_error:
        out.append(f"input error estimate {m.input_error:.2g} (the bracket is for the "
                   "computed matrix)")
    out.append(f"verdict: {m.verdict}")
    return "\n".join(out)


def _reduction(r) -> str:
    return "\n".join([
        f"Taylor reduction (P11) of {r.quasi}, τ(t) = {_s(r.tau)}, order {r.order}",
        f"reduced equation (s = d/dt): {_s(r.equation)} = 0, period {_s(r.period)}",
        f"first dropped term: {_s(r.dropped)}",
        f"error estimate (max coefficient over a period): {r.error_estimate:.3g} — an "
        "estimate, not a bound: compare check()"])


def _delay_check(c) -> str:
    return c.message


def _delay_floquet(d) -> str:
    rows = [[complex_text(z), f"{abs(z):.10g}"] for z in d.multipliers]
    return "\n".join([f"semi-discretisation, {d.steps} steps per period",
                       table(["multiplier", "|ρ|"], rows),
                       f"spectral radius {d.spectral_radius:.10g} ± {d.error:.2g}",
                       f"verdict: {d.verdict or 'undecided (within the error of 1)'}"])


def _chart(c) -> str:
    n1, n2 = c.names
    out = [f"stability chart: {c.label} over {n1} in [{c.x[0]:.6g}, {c.x[-1]:.6g}] "
           f"({len(c.x)}) × {n2} in [{c.y[0]:.6g}, {c.y[-1]:.6g}] ({len(c.y)})"]
    counts = {name: int((c.verdicts == k).sum()) for k, name in
              ((0, "asymptotically stable"), (1, "marginally stable"), (2, "unstable"))}
    if any(counts.values()):
        out.append(", ".join(f"{v} {k}" for k, v in counts.items()) +
                   f", {c.undecided} undecided")
        if len(c.x) * len(c.y) <= 2500:  # a character map: S stable, m marginal, . unstable
            sym = {0: "S", 1: "m", 2: ".", -1: "?"}
            out.append(f"{n2} ↑, {n1} →  (S stable, m marginal, . unstable, ? undecided)")
            for j in range(len(c.y) - 1, -1, -1):
                out.append("".join(sym[int(c.verdicts[i, j])] for i in range(len(c.x))))
    else:
        v = c.values[np.isfinite(c.values)]
        if v.size:
            out.append(f"values from {v.min():.6g} to {v.max():.6g}")
    return "\n".join(out)


def render(obj) -> str:
    """The readable text view of a result object."""
    return renderer_for(type(obj).__name__)(obj)


def renderer_for(kind: str):
    """The text renderer of a result kind (here, in :mod:`.text_design` or in
    :mod:`.text_dynamics`)."""
    name = RENDERERS[kind]
    return globals().get(name) or getattr(text_design, name.lstrip("_"), None) or \
        getattr(text_dynamics, name.lstrip("_"))

"""``symstab paper``: the paper's examples, printed and written to a folder.

Algebraic criteria (P1–P3): a matrix and its det(A − λE), Routh and Hurwitz verdicts
(with both special cases of the Routh table), symbolic conditions and parameter
regions.  Frequency criteria (P4–P6, P9, P13): the finite hodographs of Fig. 1,
interlacing, the ODE (3), the Nyquist pair of Fig. 5 (k = 4) and the finitization timing.
Delay equations (P7–P8): the Fig. 3 pair and the stability intervals in τ.  Periodic
systems (P10–P12): a 7th-order A(t) with its Floquet multipliers, the hodograph of Fig. 4
(flat and 3-D), the stability margin and an instability measure; the Taylor reduction of
a periodic delay (P11) against semi-discretisation; a Mathieu stability chart.
Every table is also written as LaTeX, and collected in ``paper.tex``.
"""

from __future__ import annotations

from pathlib import Path

import sympy as sp

from .algebraic import criteria as algebraic
from .delay import intervals as delay
from .delay import plane as delay_plane
from .errors import InputError, shown
from .frequency import hodograph as frequency
from .frequency import loops
from .render.blocks import RULE, Fragment, Math, Num, Table, to_latex
from .render.latex import paper_document

__all__ = ["run", "EXAMPLES", "FIG1", "FIG3", "FIG4", "FIG5", "finitization_timing",
           "fig4_system"]

# A 4 × 4 system dx/dt = A x (stable) and polynomials from the textbook cases.
MATRIX = [[-2, 1, 0, 0], [0, -1, 1, 0], [1, 0, -3, 1], [0, 2, 0, -4]]
EXAMPLES = {
    "stable quintic": "λ^5 + 5λ^4 + 12λ^3 + 16λ^2 + 12λ + 4",
    "zero pivot (ε-method)": "λ^5 + 2λ^4 + 2λ^3 + 4λ^2 + 11λ + 10",
    "row of zeros": "λ^5 + 7λ^4 + 6λ^3 + 42λ^2 + 8λ + 56",
}
PARAMETRIC = "λ^3 + 3λ^2 + 2λ + K"
REGION = "λ^3 + 3λ^2 + 3λ + 1 + K"
GENERIC_CUBIC = "a3 λ^3 + a2 λ^2 + a1 λ + a0"
TWO_PARAMETERS = ("λ^3 + a λ^2 + b λ + 1", ("a", "b"), ((-1, 5), (-1, 5)))
# Fig. 1: two 5th-order equations differing only in a_5 (stable iff 0 < a_5 < 80√5 − 175).
FIG1 = ([1, 5, 10, 10, 5, 1], [4, 5, 10, 10, 5, 1])
# Fig. 3: one 5th-order delay equation; a_k + b_k are the coefficients of (λ+1)^5 for
# every τ (the same sum of coefficients); stable on [0, 1.4439…), so at τ = 0.3, not at 5.3.
FIG3 = "λ^5 + 5λ^4 + 10λ^3 + 6λ^2 + 3λ + 1 + (4λ^2 + 2λ) exp(-λ τ)"
#: two delayed loops in series (delays τ and 2τ): commensurate
SERIES = "(λ + 1 + 2 exp(-λ τ)) (λ + 3 + 4 exp(-λ τ))"
#: Fig. 3's equation with its two delayed terms given their own delays (τ1 = τ2 is Fig. 3)
FIG3_TWO = "λ^5 + 5λ^4 + 10λ^3 + 6λ^2 + 3λ + 1 + 4λ^2 exp(-λ tau1) + 2λ exp(-λ tau2)"
# Fig. 5: an open loop with k = 4 right-half-plane poles, M = (λ²−2λ+2)(λ²−λ+3)(λ+1);
# N chosen so that M + N = (λ+1)(λ+2)(λ+3)(λ+4)(λ+5): stable at K = 1, unstable at K = 1/10.
FIG5 = ("(17λ^4 + 81λ^3 + 226λ^2 + 276λ + 114)/(λ^5 - 2λ^4 + 4λ^3 - λ^2 - 2λ + 6)",
        (1, sp.Rational(1, 10)))


# Fig. 4: a 7th-order periodic A(t) = R'R^T + R B R^T (R(t) rotations by t, 2t, t in three
# coordinate planes, period 2π): x = R z turns it into z' = Bz, so the exact multipliers
# are the eigenvalues of e^{2πB}: e^{2πλ_k} for λ_k = −1/20, −1/10 ± 4i/5, −1/5 ± 3i/2,
# −3/10 ± 2i/5 (stable, margin e^{−π/10}); shifted by +1/10 one pair leaves the disc.
FIG4 = ([sp.Rational(-1, 20)], [sp.Rational(-1, 10), sp.Rational(4, 5)],
        [sp.Rational(-1, 5), sp.Rational(3, 2)], [sp.Rational(-3, 10), sp.Rational(2, 5)])
# P11: y' = −y(t − τ(t)), τ(t) = τ0 + cos(t)/10: the Taylor reduction against the delay
# equation (cτ < π/2 for constant τ; the reduction says cτ < 1 or, from 3 terms, never).
TAYLOR = ("s + exp(-s tau)", ("0.3", "1.2"), "0.1")


def fig4_system(shift: sp.Expr = 0) -> tuple[sp.Matrix, sp.Symbol, sp.Matrix]:
    """(A(t), t, B) of the Fig. 4 example; ``shift`` adds shift·E to B."""
    t = sp.Symbol("t")
    blocks = [sp.Matrix([[FIG4[0][0]]])] + [sp.Matrix([[s, w], [-w, s]]) for s, w in FIG4[1:]]
    D = sp.diag(*blocks) + shift * sp.eye(7)
    S = sp.eye(7) + sp.Matrix(7, 7, lambda i, j: 1 if j == i + 1 else 0)
    B = S * D * S.inv()
    R = sp.eye(7)
    for (i, j), k in zip(((0, 1), (2, 3), (4, 5)), (1, 2, 1), strict=True):
        R[i, i], R[i, j], R[j, i], R[j, j] = (sp.cos(k * t), -sp.sin(k * t), sp.sin(k * t),
                                              sp.cos(k * t))
    A = (R.diff(t) * R.T + R * B * R.T).applyfunc(sp.expand)
    return A, t, B


def _section(title: str) -> str:
    return f"\n{title}\n{'=' * len(title)}"


class _Doc:
    """The paper document as it is built: sections, tables with captions and labels,
    figures, prose; every table also kept as a fragment ``{name: latex}``."""

    def __init__(self, folder: Path, echo) -> None:
        self.folder, self.echo = folder, echo
        self.parts: list[tuple] = []
        self.latex: dict[str, str] = {}

    def section(self, title: str, text: str = "") -> None:
        self.parts.append(("section", title, text))

    def table(self, name: str, result, caption: str) -> None:
        tex = result if isinstance(result, str) else result.to_latex()
        self.latex[name] = tex
        self.parts.append(("table", name, tex, caption))

    def text(self, tex: str) -> None:
        self.parts.append(("text", tex))

    def figure(self, name: str, result, caption: str, **kwargs) -> None:
        if _figure(result, self.folder / name, self.echo, **kwargs):
            self.parts.append(("figure", name, caption))


def output_folder(out: object) -> Path:
    """The paper's output folder, created; a name that is not a usable folder (empty,
    an existing file, not creatable) is an InputError before any work."""
    if not isinstance(out, str | Path) or not str(out).strip():
        raise InputError(f"--out must be a folder name, got {shown(out)}", value=out)
    folder = Path(out)
    try:
        if folder.exists() and not folder.is_dir():
            raise InputError(f"--out {shown(str(out))} is a file, not a folder", value=out)
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot create the folder {shown(str(out))}: {exc.strerror}",
                         value=out) from exc
    return folder


def run(out: str | Path = "paper-output", *, echo=print,
        author: str | None = None) -> dict[str, str]:
    """Print every example of the paper, write its LaTeX fragments, the figures (PNG and
    PDF) and ``paper.tex``, a document with a section per criterion (``author`` under
    its title); returns {name: latex}."""
    if author is not None and (not isinstance(author, str) or not author.strip()
                               or len(author) > 200):
        raise InputError(f"author must be a name of 1 to 200 characters, got {shown(author)}",
                         value=author)
    folder = output_folder(out)
    doc = _Doc(folder, echo)

    echo(_section("P1. Characteristic polynomial det(A - λE)"))
    A = sp.Matrix(MATRIX)
    poly = algebraic.charpoly(A)
    echo(f"A = {A.tolist()}\ndet(A - λE) = {sp.sstr(poly.as_expr())}")
    echo(f"verdict: {algebraic.stability(A)}")
    doc.section("The characteristic polynomial",
                rf"A stable $4 \times 4$ system $\dot x = Ax$ with $A = {sp.latex(A)}$ has "
                rf"$\det(A - \lambda E) = {sp.latex(poly.as_expr())}$ (Berkowitz, exact); its "
                r"Routh table is Table~\ref{tab:charpoly_routh}.")
    doc.table("charpoly_routh", algebraic.routh(poly),
              r"Routh table of $\det(A - \lambda E)$.")

    echo(_section("P2-P3. Routh and Hurwitz criteria"))
    doc.section("Routh and Hurwitz criteria",
                r"Three quintics: a stable one, a zero pivot (the $\varepsilon$-method, "
                r"Table~\ref{tab:routh_1}) and a row of zeros (the auxiliary polynomial, "
                r"Table~\ref{tab:routh_2}), each with its Hurwitz minors.")
    for i, (name, text) in enumerate(EXAMPLES.items()):
        echo(f"\n-- {name}: {text}")
        table, hw = algebraic.routh(text), algebraic.hurwitz(text)
        echo(str(table))
        echo(f"Hurwitz minors: {', '.join(sp.sstr(m) for m in hw.minors)}  ->  {hw.verdict}")
        p = sp.latex(table.polynomial.as_expr())
        label = name.replace("ε", r"$\varepsilon$")
        doc.table(f"routh_{i}", table, f"Routh table, {label}: ${p}$.")
        doc.table(f"hurwitz_{i}", hw, f"Hurwitz matrix and minors, {label}.")

    echo(_section("Symbolic coefficients: conditions and regions"))
    table = algebraic.routh(PARAMETRIC, "lambda")
    echo(str(table))
    conds = algebraic.conditions(GENERIC_CUBIC, "lambda")
    echo(str(conds))
    reg = algebraic.region(REGION, "lambda", "K")
    echo(f"region of {REGION} in K: {sp.sstr(reg)}")
    text, params, bounds = TWO_PARAMETERS
    reg2 = algebraic.region(text, "lambda", params, bounds=bounds)
    echo(str(reg2))
    cubic = sp.latex(algebraic.as_polynomial(REGION, "lambda").as_expr())
    doc.section("Symbolic coefficients: conditions and regions",
                r"With free parameters the tables give conditions (Table~\ref{tab:routh_symbolic}"
                r", Liénard--Chipart for the general cubic below) and exact regions: "
                rf"${cubic}$ is stable exactly for $K \in {sp.latex(reg)}$; "
                r"Figure~\ref{fig:region2d} and Table~\ref{tab:region2d} decompose a plane of "
                r"two parameters.")
    doc.table("routh_symbolic", table, f"Routh table with a parameter: "
              f"${sp.latex(table.polynomial.as_expr())}$.")
    doc.text(r"Stability conditions of the general cubic: " + conds.to_latex())
    doc.latex["conditions_cubic"] = conds.to_latex()
    doc.latex["region"] = f"$K \\in {sp.latex(reg)}$"
    doc.table("region2d", reg2, "Cells of the two-parameter region, each with its certified "
              "right-half-plane count at a rational sample point.")
    doc.figure("region2d", reg2, f"Stability region of ${sp.latex(reg2.polynomial.as_expr())}$ "
               "in $(a, b)$.")

    echo(_section("P4-P6, P9. Mikhailov: finite hodographs (Fig. 1), interlacing, ODE (3)"))
    doc.section("Mikhailov's criterion",
                r"The finite hodographs of Fig.~1 (Figure~\ref{fig:fig1_mikhailov}): two "
                r"quintics differing in $a_5$ only, the argument increment exact, and the "
                r"interlacing form (Tables~\ref{tab:mikhailov_0}--\ref{tab:interlacing_1}).")
    fig1 = []
    for i, coeffs in enumerate(FIG1):
        r = frequency.mikhailov(coeffs)
        # the paper's rule at 10 against 20 digits (the m's are integers to 1e-9 there;
        # 15 against 25, the library's default, took 2.4 s of the job)
        ode = frequency.mikhailov(coeffs, method="ode", dps=10)
        echo(f"\n-- Fig. 1{'ab'[i]}: a_5 = {coeffs[0]}")
        echo(str(r))
        echo(f"ODE (3): m = {ode.certificate.turns[0]:.9f} .. {ode.certificate.turns[1]:.9f}"
             f" -> {ode.turns} (agrees: {ode.turns == r.turns})")
        inter = frequency.interlacing(coeffs)
        echo(str(inter))
        doc.table(f"mikhailov_{i}", r, f"Mikhailov's criterion, Fig.~1{'ab'[i]} "
                  f"($a_5 = {coeffs[0]}$).")
        doc.table(f"interlacing_{i}", inter, f"Interlacing, Fig.~1{'ab'[i]}.")
        fig1.append(r)
    doc.figure("fig1_mikhailov", fig1, "Fig.~1: the finitized Mikhailov hodographs.")

    echo(_section("P7-P8. Delay equations: Fig. 3 (tau = 0.3 stable, tau = 5.3 unstable)"))
    doc.section("Delay equations",
                r"Fig.~3 (Figure~\ref{fig:fig3_delay}): one quintic with a delayed term, "
                r"stable at $\tau = 0.3$ and not at $5.3$; the stability switches in $\tau$ "
                r"(Table~\ref{tab:delay_intervals}); two delayed loops in series "
                r"(commensurate delays, Table~\ref{tab:delay_series}); and the plane of two "
                r"independent delays whose diagonal is Fig.~3 "
                r"(Figure~\ref{fig:fig3_two_delays}).")
    fig3 = []
    for i, tau in enumerate(("0.3", "5.3")):
        r = frequency.mikhailov(FIG3, "lambda", at={"tau": tau})
        echo(f"\n-- Fig. 3{'ab'[i]}: tau = {tau}")
        echo(str(r))
        doc.table(f"delay_mikhailov_{i}", r, rf"Fig.~3{'ab'[i]}: $\tau = {tau}$.")
        fig3.append(r)
    doc.figure("fig3_delay", fig3, r"Fig.~3: hodographs at $\tau = 0.3$ and $\tau = 5.3$.")
    switches = delay.delay_intervals(FIG3, "tau", "lambda", tau_max=8, check="all")
    echo(str(switches))
    doc.table("delay_intervals", switches, r"Stability intervals in $\tau$ of Fig.~3's "
              "equation, each count confirmed by the certified count.")
    series = delay.delay_intervals(SERIES, "tau", "lambda", tau_max=6)
    echo(f"\n-- commensurate delays (tau and 2 tau): {SERIES}")
    echo(str(series))
    doc.table("delay_series", series, r"Two delayed loops in series, "
              r"$(\lambda + 1 + 2e^{-\lambda\tau})(\lambda + 3 + 4e^{-\lambda\tau})$: "
              r"delays $\tau$ and $2\tau$.")
    doc.figure("fig3_series", series, r"Right-half-plane roots against $\tau$, two loops in "
               "series.")
    two = delay_plane.delay_region(FIG3_TWO, ("tau1", "tau2"), ((0, 8), (0, 8)), "lambda")
    echo(f"\n-- two independent delays (the diagonal tau1 = tau2 is Fig. 3): {FIG3_TWO}")
    echo(str(two))
    doc.table("delay_region", two, r"Cells in the plane $(\tau_1, \tau_2)$ of two delays.")
    doc.figure("fig3_two_delays", two, r"Fig.~3's equation with two delays: crossing curves "
               r"and stable cells (the diagonal $\tau_1 = \tau_2$ is Fig.~3).")

    echo(_section("P13. Nyquist with finitization (Fig. 5, k = 4)"))
    doc.section("Nyquist's criterion",
                r"Fig.~5: an open loop with $k = 4$ right-half-plane poles, closed-loop "
                r"stable at $K = 1$ and not at $K = 1/10$ (Tables~\ref{tab:nyquist_0}, "
                r"\ref{tab:nyquist_1}; Figure~\ref{fig:fig5_nyquist}); an exact delay "
                r"without a Padé approximant (Table~\ref{tab:nyquist_delay}).")
    fig5 = []
    for i, gain in enumerate(FIG5[1]):
        r = loops.nyquist(FIG5[0], gain=gain)
        echo(f"\n-- Fig. 5{'ab'[i]}: K = {gain}")
        echo(str(r))
        doc.table(f"nyquist_{i}", r, f"Nyquist's criterion, Fig.~5{'ab'[i]}: "
                  f"$K = {sp.latex(sp.nsimplify(gain))}$.")
        fig5.append(r)
    doc.figure("fig5_nyquist", fig5, "Fig.~5: the finitized Nyquist diagrams.", finitized=True)
    echo("\nThe paper's timing claim (omega in [0, 1000]: 0.875 s; t in [0, 1): 0.016 s):")
    for line in finitization_timing(FIG5[0]):
        echo("  " + line)
    delayed = loops.nyquist("2 exp(-10 λ)/(λ + 1)")
    echo("\n-- exact delay, no Pade: 2 e^(-10 λ)/(λ + 1)")
    echo(str(delayed))
    doc.table("nyquist_delay", delayed, r"Nyquist's criterion for "
              r"$2e^{-10\lambda}/(\lambda + 1)$, the delay exact.")

    _periodic(doc)

    latex = doc.latex
    for name, body in latex.items():
        (folder / f"{name}.tex").write_text(body + "\n", encoding="utf-8")
    (folder / "paper.tex").write_text(
        paper_document(doc.parts, title="symstab: the examples of the paper", author=author),
        encoding="utf-8")
    echo(f"\nLaTeX written to {folder}/ ({len(latex)} fragments and paper.tex)")
    return latex


def finitization_timing(W: str, tolerance: float = 0.01) -> list[str]:
    """Points and time to draw the Nyquist curve of W to a given smoothness, sampled
    uniformly in ω ∈ [0, 1000] (the paper's baseline), log-spaced in ω ∈ [1e-3, 1e3],
    and uniformly in t ∈ [0, 1) with ω = t/(1 − t).

    Smooth means: no step between consecutive points longer than ``tolerance`` times
    the curve's extent.  The number of points is doubled from 16 until that holds.
    """
    import time

    import numpy as np

    from .input.parse import as_transfer_function

    tf = as_transfer_function(W)
    num = np.array([float(c) for c in tf.num])
    den = np.array([float(c) for c in tf.den])

    def curve(w):
        return np.polyval(num, 1j * w) / np.polyval(den, 1j * w)

    grids = {
        "uniform omega in [0, 1000]": lambda n: np.linspace(0.0, 1000.0, n),
        "log omega in [1e-3, 1e3]": lambda n: np.concatenate(
            [[0.0], np.logspace(-3, 3, n - 1)]),
        "uniform t in [0, 1)": lambda n: (lambda t: t / (1 - t))(
            np.linspace(0.0, 1.0, n, endpoint=False)),
    }
    extent = np.ptp(curve(np.linspace(0, 50, 200001)).real)
    out, base, counts = [], None, []
    for name, grid in grids.items():
        n = 16
        while True:
            z = curve(grid(n))
            if np.max(np.abs(np.diff(z))) <= tolerance * extent or n > 2**24:
                break
            n *= 2
        t0 = time.perf_counter()
        for _ in range(20):
            curve(grid(n))
        dt = (time.perf_counter() - t0) / 20
        base = base or (n, dt)
        counts.append((n, dt))
        out.append(f"{name:28s} {n:9d} points  {dt * 1e3:8.3f} ms  "
                   f"({base[0] / n:5.1f}x fewer points than uniform omega)")
    (nu, tu), (nl, tl), (nt, tt) = counts
    out.append(f"Uniform t vs uniform omega: {nu / nt:.0f}x fewer points, {tu / tt:.0f}x less "
               f"time; vs log-spaced omega: {nl / nt:.0f}x fewer points, {tl / tt:.1f}x less "
               "time (point counts found by doubling, so ratios are powers of 2).")
    out.append("The gain is a point-count effect: uniform omega spends its points at large "
               "omega where the curve hardly moves; a log-spaced grid already removes most "
               "of it, leaving a small factor for the finitized grid.")
    return out


def _periodic(doc: _Doc) -> None:
    import numpy as np

    from .periodic.charts import chart, criterion
    from .periodic.delays import periodic_delay
    from .periodic.margin import stability_margin
    from .periodic.multipliers import floquet

    echo = doc.echo
    echo(_section("P10. A 7th-order periodic system: Floquet multipliers, Fig. 4"))
    doc.section("Periodic systems",
                r"A 7th-order periodic system with exact multipliers (Table~\ref{tab:floquet_fig4},"
                r" Figure~\ref{fig:fig4_hodograph}); its stability margin and, shifted, an "
                r"instability measure (Tables~\ref{tab:margin_fig4}, "
                r"\ref{tab:margin_fig4_shifted}); the Taylor reductions of a periodic delay "
                r"(Table~\ref{tab:taylor}); "
                r"a Mathieu chart (Figure~\ref{fig:mathieu_chart}).")
    A, t, B = fig4_system()
    F = floquet(A, t, 2 * sp.pi)
    echo(str(F))
    exact = np.array([complex(z) for z in (sp.exp(2 * sp.pi * lam) for lam in B.eigenvals())])
    gap = max(min(abs(z - e) for e in exact) for z in F.multipliers)
    echo(f"exact multipliers e^(2 pi lambda_k(B)): largest distance {gap:.1e}")
    doc.table("floquet_fig4", F, "Floquet multipliers of the 7th-order system (Fig.~4).")
    doc.figure("fig4_hodograph", F, "Fig.~4: the hodograph of $\\det(B - e^{i\\alpha}E)$, "
               "flat and unwound in 3-D.", pair=True)

    echo(_section("P12. Stability margin and instability measure (dichotomy)"))
    m = stability_margin(F)
    echo(str(m))
    echo(f"exact margin e^(-pi/10) = {float(sp.exp(-sp.pi / 10)):.12g}")
    doc.table("margin_fig4", m, "Stability margin of the 7th-order system (dichotomy).")
    A2, _, _ = fig4_system(sp.Rational(1, 10))
    m2 = stability_margin(floquet(A2, t, 2 * sp.pi))
    echo("\n-- the same system with B + E/10:")
    echo(str(m2))
    echo(f"exact measure e^(pi/10) - 1 = {float(sp.exp(sp.pi / 10) - 1):.12g}")
    doc.table("margin_fig4_shifted", m2, "Instability measure of the shifted system.")

    echo(_section("P11. Periodic delay y' = -y(t - tau(t)): Taylor reduction vs the delay "
                  "equation"))
    f, tau0s, amp = TAYLOR
    rows = []
    for tau0 in tau0s:
        for order in (1, 2, 3):
            r = periodic_delay(f, tau0, amp, 1, order=order, var="s")
            c = r.check()
            echo(f"tau = {tau0} + {amp} cos t, order {order}: {sp.sstr(r.equation)} = 0; "
                 f"estimate {r.error_estimate:.3g}\n  {c.message}")
            rows.append([Num(sp.Rational(tau0)) if order == 1 else "", Num(order),
                         str(c.reduction), str(c.direct),
                         (Num(c.spectral_radius, 4), " ", Math(r"\pm", "±"), " ",
                          Num(c.error, fmt=".0e")), "yes" if c.agree else "no"])
        if tau0 != tau0s[-1]:
            rows.append(RULE)
    table = Fragment([Table("rcllrl", rows, header=[
        Math(r"\tau_0", "τ0"), "order", "Taylor reduction", "semi-discretisation",
        "spectral radius", "agree"])])
    doc.table("taylor", to_latex(table), rf"Taylor reductions of $y' = -y(t - \tau(t))$, "
              rf"$\tau(t) = \tau_0 + {amp}\cos t$, against the delay equation "
              r"(semi-discretisation of the monodromy operator; the reduced equations are "
              r"in the job's text output).")

    echo(_section("Stability chart: the Mathieu equation y'' + (a - 2q cos 2t) y = 0"))
    mathieu = chart(criterion("s^2 + a - 2 q cos(2t)", "a", "q", period="pi"),
                    ("a", -2, 12, 85), ("q", 0, 6, 37), progress=False,
                    label="spectral radius")
    echo(repr(mathieu))
    doc.figure("mathieu_chart", mathieu, "A stability chart of the Mathieu equation "
               "(certified spectral radius of the monodromy matrix).")


def _figure(result, path: Path, echo, **kwargs) -> bool:
    """Save ``path``.png and ``path``.pdf; False without matplotlib."""
    from .render import plots

    if not plots.available():
        echo("(matplotlib not installed: figures skipped; pip install symstab[plot])")
        return False
    targets = [path.with_suffix(suffix) for suffix in (".png", ".pdf")]
    if isinstance(result, list):
        plots.save_row(result, targets, **kwargs)
    else:
        plots.save(result, targets, **kwargs)
    echo(f"figure: {path.with_suffix('.png')} (and .pdf)")
    return True

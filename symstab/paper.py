"""``symstab paper``: the paper's examples, printed and written to a folder.

Algebraic criteria (P1–P3): a matrix and its det(A − λE), Routh and Hurwitz verdicts
(with both special cases of the Routh table), symbolic conditions and parameter
regions.  Frequency criteria (P4–P6, P9): the finite hodographs of Fig. 1, interlacing,
the ODE (3).  Every table is also written as LaTeX, and collected in ``paper.tex``.
"""

from __future__ import annotations

from pathlib import Path

import sympy as sp

from . import algebraic, frequency
from .render.latex import document

__all__ = ["run", "EXAMPLES", "FIG1"]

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


def _section(title: str) -> str:
    return f"\n{title}\n{'=' * len(title)}"


def run(out: str | Path = "paper-output", *, echo=print) -> dict[str, str]:
    """Print every algebraic example and write its LaTeX; returns {name: latex}."""
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    latex: dict[str, str] = {}

    echo(_section("P1. Characteristic polynomial det(A - λE)"))
    A = sp.Matrix(MATRIX)
    poly = algebraic.charpoly(A)
    echo(f"A = {A.tolist()}\ndet(A - λE) = {sp.sstr(poly.as_expr())}")
    echo(f"verdict: {algebraic.stability(A)}")
    latex["charpoly"] = (f"$A = {sp.latex(A)}$, \\quad "
                         f"$\\det(A - \\lambda E) = {sp.latex(poly.as_expr())}$")
    table = algebraic.routh(poly)
    echo(str(table))
    latex["charpoly_routh"] = table.to_latex()

    echo(_section("P2-P3. Routh and Hurwitz criteria"))
    for i, (name, text) in enumerate(EXAMPLES.items()):
        echo(f"\n-- {name}: {text}")
        table, hw = algebraic.routh(text), algebraic.hurwitz(text)
        echo(str(table))
        echo(f"Hurwitz minors: {', '.join(sp.sstr(m) for m in hw.minors)}  ->  {hw.verdict}")
        latex[f"routh_{i}"] = table.to_latex()
        latex[f"hurwitz_{i}"] = hw.to_latex()

    echo(_section("Symbolic coefficients: conditions and regions"))
    table = algebraic.routh(PARAMETRIC, "lambda")
    echo(str(table))
    latex["routh_symbolic"] = table.to_latex()
    conds = algebraic.conditions(GENERIC_CUBIC, "lambda")
    echo(str(conds))
    latex["conditions_cubic"] = conds.to_latex()
    reg = algebraic.region(REGION, "lambda", "K")
    echo(f"region of {REGION} in K: {sp.sstr(reg)}")
    latex["region"] = f"$K \\in {sp.latex(reg)}$"
    text, params, bounds = TWO_PARAMETERS
    reg2 = algebraic.region(text, "lambda", params, bounds=bounds)
    echo(str(reg2))
    latex["region2d"] = reg2.to_latex()
    _figure(reg2, folder / "region2d.png", echo)

    echo(_section("P4-P6, P9. Mikhailov: finite hodographs (Fig. 1), interlacing, ODE (3)"))
    fig1 = []
    for i, coeffs in enumerate(FIG1):
        r = frequency.mikhailov(coeffs)
        ode = frequency.mikhailov(coeffs, method="ode")
        echo(f"\n-- Fig. 1{'ab'[i]}: a_5 = {coeffs[0]}")
        echo(str(r))
        echo(f"ODE (3): m = {ode.certificate.turns[0]:.9f} .. {ode.certificate.turns[1]:.9f}"
             f" -> {ode.turns} (agrees: {ode.turns == r.turns})")
        inter = frequency.interlacing(coeffs)
        echo(str(inter))
        latex[f"mikhailov_{i}"] = r.to_latex()
        latex[f"interlacing_{i}"] = inter.to_latex()
        fig1.append(r)
    _figure(fig1, folder / "fig1_mikhailov.png", echo)

    for name, body in latex.items():
        (folder / f"{name}.tex").write_text(body + "\n", encoding="utf-8")
    (folder / "paper.tex").write_text(document(*latex.values()), encoding="utf-8")
    echo(f"\nLaTeX written to {folder}/ ({len(latex)} fragments and paper.tex)")
    return latex


def _figure(result, path: Path, echo) -> None:
    from .render import plots

    if not plots.available():
        echo("(matplotlib not installed: figures skipped; pip install symstab[plot])")
        return
    if isinstance(result, list):
        plots.save_row(result, path)
    else:
        plots.save(result, path)
    echo(f"figure: {path}")

"""Stability charts: a verdict or a number over a grid of two parameters.

The criterion is a Python callable f(x, y).  It is called over the grid row by row — in
this process, or mapped over any :class:`concurrent.futures.Executor`: a process pool on
one machine, or a dask.distributed client's ``client.get_executor()`` on a cluster (each
task is one row, so the function and its results must be picklable for process pools).
With ``vectorized=True``, f is called once with the two meshgrid arrays instead.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from concurrent.futures import Executor
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp

from ..algebraic import criteria as algebraic
from ..errors import InputError, PrecisionError, SymstabError, VariableError, shown
from ..frequency import hodograph as frequency
from ..frequency.axis import has_exp
from ..input.limits import MAX_GRID_POINTS, MAX_GRID_SIDE, check_count
from ..input.parse import as_symbol, parse_expr
from ..numeric.monodromy import monodromy_batch
from ..options import checked
from ..results import Rendered, Verdict
from .multipliers import Monodromy, floquet_from_monodromy, monodromy, perturbation_batch
from .system import (
    PeriodicSystem,
    exact_trace_integral,
    read_period,
    stack_entries,
    symbolic_matrix,
)

__all__ = ["Chart", "chart", "criterion", "PeriodicCriterion", "VerdictCriterion"]

_CODES = {Verdict.ASYMPTOTICALLY_STABLE: 0, Verdict.MARGINALLY_STABLE: 1, Verdict.UNSTABLE: 2}


def _axis(p: object, which: str) -> tuple[str, np.ndarray]:
    if not isinstance(p, Sequence) or isinstance(p, str) or len(p) not in (2, 4):
        raise InputError(f"{which} must be (name, lo, hi, n) or (name, values), got {shown(p)}",
                         value=p)
    name = str(p[0])
    if len(p) == 4:
        try:
            lo, hi, n = float(p[1]), float(p[2]), p[3]
        except (TypeError, ValueError):
            raise InputError(f"{which}: the ends must be numbers, got {shown(p)}",
                             value=p) from None
        if not isinstance(n, int) or n < 1 or not np.isfinite([lo, hi]).all():
            raise InputError(f"{which}: need finite ends and an integer count ≥ 1", value=p)
        check_count(n, f"{which}: the number of points", MAX_GRID_SIDE)
        return name, np.linspace(lo, hi, n)
    try:
        values = np.asarray(p[1], dtype=float).ravel()
    except (TypeError, ValueError):
        raise InputError(f"{which}: the values must be numbers, got {shown(p)}", value=p) from None
    if values.size == 0 or not np.isfinite(values).all():
        raise InputError(f"{which}: the values must be finite and not empty", value=p)
    check_count(values.size, f"{which}: the number of points", MAX_GRID_SIDE)
    return name, values


def _cell(result: Any) -> tuple[float, int]:
    """(value, verdict code) of one result: a Verdict, a number, or an object with
    ``verdict`` and/or ``spectral_radius``."""
    if isinstance(result, Verdict):
        return float(_CODES[result]), _CODES[result]
    verdict = getattr(result, "verdict", None)
    radius = getattr(result, "spectral_radius", None)
    if verdict is not None or radius is not None:
        code = _CODES.get(verdict, -1)
        return (float(radius) if radius is not None else float(code)), code
    if isinstance(result, bool | np.bool_):
        return float(result), 0 if result else 2
    try:
        return float(result), -1
    except (TypeError, ValueError):
        raise InputError(f"the criterion returned {type(result).__name__}: return a Verdict, "
                         "a number, or a result with verdict / spectral_radius") from None


def _evaluate(f: Callable, x: float, y: float) -> Any:
    """The user's criterion at (x, y); its own failure is said as an InputError naming
    the point (the original exception chained, for debugging)."""
    try:
        return f(x, y)
    except SymstabError:
        raise
    except Exception as exc:  # noqa: BLE001 - the caller's function, not symstab
        where = f"({x:.6g}, {y:.6g})" if isinstance(x, float) else "on the grid"
        raise InputError(f"the criterion f{where} raised {type(exc).__name__}: "
                         f"{' '.join(str(exc).split())[:200]}", value=(x, y)) from exc


def _row(task: tuple[Callable, float, np.ndarray]) -> tuple[list[float], list[int]]:
    try:  # small dense solves: BLAS threads only contend with the other workers
        from threadpoolctl import threadpool_limits
    except ImportError:
        return _cells(task)
    with threadpool_limits(1):
        return _cells(task)


def _cells(task: tuple[Callable, float, np.ndarray]) -> tuple[list[float], list[int]]:
    f, x, ys = task
    row = getattr(f, "row", None)  # a criterion that evaluates a whole row at once
    results = row(float(x), np.asarray(ys, dtype=float)) if row is not None else None
    values, codes = [], []
    for k, y in enumerate(ys):
        try:
            if results is not None:
                if isinstance(results[k], PrecisionError):
                    raise results[k]
                v, c = _cell(results[k])
            else:
                v, c = _cell(_evaluate(f, float(x), float(y)))
        except PrecisionError:  # undecided (e.g. within the error of the boundary)
            v, c = float("nan"), -1
        values.append(v)
        codes.append(c)
    return values, codes


class _Progress:
    def __init__(self, total: int, enabled: bool) -> None:
        self.total, self.done, self.bar = total, 0, None
        self.enabled = enabled and total > 1
        if self.enabled:
            try:
                from tqdm import tqdm

                self.bar = tqdm(total=total, unit="row", desc="chart", leave=False)
            except ImportError:  # the plain fallback: one line rewritten on stderr
                self.bar = None

    def step(self) -> None:
        self.done += 1
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.update(1)
        else:
            sys.stderr.write(f"\rchart: {self.done}/{self.total} rows")
            if self.done == self.total:
                sys.stderr.write("\n")
            sys.stderr.flush()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


@dataclass(frozen=True, repr=False)
class Chart(Rendered):
    """A stability chart over two parameters.

    Attributes
    ----------
    names : (str, str)
    x, y : numpy.ndarray
        The grid values of the first and second parameter.
    values : numpy.ndarray
        Shape (len(x), len(y)): the spectral radius (or the number returned, or the
        verdict code); NaN where the criterion could not decide.
    verdicts : numpy.ndarray
        Codes: 0 asymptotically stable, 1 marginally stable, 2 unstable, −1 none/undecided.
    label : str
        What ``values`` holds.
    """

    names: tuple[str, str]
    x: np.ndarray = field(compare=False)
    y: np.ndarray = field(compare=False)
    values: np.ndarray = field(compare=False)
    verdicts: np.ndarray = field(compare=False)
    label: str = "value"

    def to_numpy(self) -> np.ndarray:
        """The values on the grid, shape (len(x), len(y)) (a copy)."""
        return np.array(self.values, dtype=float)

    @property
    def stable(self) -> np.ndarray:
        """Boolean grid: asymptotically stable cells."""
        return self.verdicts == 0

    @property
    def undecided(self) -> int:
        """Cells where the criterion raised an error (too close to a boundary)."""
        return int(np.isnan(self.values).sum())

    def plot(self, ax=None, *, threshold: float | None = None):
        """The chart: verdict colours, or the values with the contour ``threshold``."""
        from ..render import plots

        return plots.chart(self, ax=ax, threshold=threshold)

    def __repr__(self) -> str:
        return (f"Chart({self.names[0]} × {self.names[1]}: {len(self.x)}×{len(self.y)}, "
                f"{int(self.stable.sum())} stable, {self.undecided} undecided)")


@checked
def chart(f: Callable, p1: object, p2: object, *, executor: Executor | None = None,
          progress: bool = True, vectorized: bool = False, label: str = "value") -> Chart:
    """A stability chart: f(x, y) over the grid of two parameters.

    Parameters
    ----------
    f : callable
        f(x, y) → a Verdict, a number (such as a spectral radius), or a result with
        ``verdict`` / ``spectral_radius`` (Floquet, DelayFloquet, Margin, …).  A
        :class:`~symstab.errors.PrecisionError` marks the cell undecided; other errors
        propagate.
    p1, p2 : (name, lo, hi, n) or (name, values)
        The two parameters.
    executor : concurrent.futures.Executor, optional
        Map the rows over it (``ProcessPoolExecutor``, ``client.get_executor()`` of
        dask.distributed, …); default: this process.
    progress : bool
        A progress bar over the rows (tqdm when installed, else a line on stderr).
    vectorized : bool
        f accepts the meshgrid arrays X, Y (shape (len(x), len(y))) and returns an array.
    label : str
        What the values are, for the plot.

    Returns
    -------
    Chart

    Examples
    --------
    >>> import numpy as np
    >>> c = chart(lambda a, b: a * a + b * b < 1, ("a", -1, 1, 5), ("b", -1, 1, 5),
    ...           progress=False)
    >>> int(c.stable.sum())
    9
    >>> from symstab import Verdict, floquet
    >>> def damped_mathieu(a, q):
    ...     A = lambda t: np.array([[0, 1], [-(a - 2 * q * np.cos(2 * t)), -0.2]])
    ...     return floquet(A, T=np.pi, winding=False)
    >>> c = chart(damped_mathieu, ("a", 0.5, 4, 4), ("q", 0, 1, 3), progress=False)
    >>> c.verdicts.tolist()
    [[0, 0, 2], [0, 0, 2], [0, 0, 0], [0, 0, 0]]
    """
    (n1, xs), (n2, ys) = _axis(p1, "p1"), _axis(p2, "p2")
    if n1 == n2:
        raise InputError(f"p1 and p2 are the same parameter {shown(n1)}", value=n1)
    check_count(len(xs) * len(ys), "the number of grid points", MAX_GRID_POINTS)
    if not callable(f):
        raise InputError("f must be a callable f(x, y)", value=f)
    if executor is not None and not callable(getattr(executor, "map", None)):
        raise InputError(f"executor must be a concurrent.futures.Executor (with .map), such "
                         f"as ProcessPoolExecutor or a dask client's get_executor(), got "
                         f"{shown(executor)}", value=executor)
    if vectorized:
        X, Y = np.meshgrid(xs, ys, indexing="ij")
        out = _evaluate(f, X, Y)
        if isinstance(out, np.ndarray) and out.dtype == object:
            cells = [_cell(v) for v in out.ravel()]
            values = np.array([c[0] for c in cells]).reshape(X.shape)
            codes = np.array([c[1] for c in cells]).reshape(X.shape)
        else:
            values = np.broadcast_to(np.asarray(out, dtype=float), X.shape).copy()
            codes = np.where(values.astype(bool), 0, 2) if np.asarray(out).dtype == bool \
                else np.full(X.shape, -1)
        return Chart((n1, n2), xs, ys, values, codes, label)
    tasks = [(f, x, ys) for x in xs]
    bar = _Progress(len(tasks), progress)
    rows = []
    try:
        results = map(_row, tasks) if executor is None else executor.map(_row, tasks)
        for r in results:
            rows.append(r)
            bar.step()
    finally:
        bar.close()
    values = np.array([r[0] for r in rows], dtype=float)
    codes = np.array([r[1] for r in rows], dtype=int)
    return Chart((n1, n2), xs, ys, values, codes, label)


class _Bound:
    """A(t) of a compiled parametric matrix at fixed parameter values."""

    def __init__(self, f: Callable, n: int, x: float, y: float) -> None:
        self.f, self.n, self.x, self.y = f, n, x, y

    def __call__(self, t: float) -> np.ndarray:
        return np.array(self.f(t, self.x, self.y), dtype=float).reshape(self.n, self.n)

    def batch(self, ts: np.ndarray) -> np.ndarray:
        return stack_entries(self.f(ts, self.x, self.y), ts.shape, self.n)


_COMPILED: dict[str, tuple] = {}


class PeriodicCriterion:
    """f(x, y) = the Floquet result of dx/dt = A(t; x, y)x, compiled once (per process)
    with the two chart parameters as arguments, the exact ∫ tr A kept symbolic so that
    undamped (det B = 1) points still get their marginal verdict.  Picklable."""

    def __init__(self, A: object, p1: str, p2: str, *, t: str = "t", period: object,
                 var: str | None = None, at: dict | None = None) -> None:
        self.args = (A, p1, p2, t, period, var, at)
        self._compiled = None
        self._compile()  # errors now, not in the middle of the sweep

    def __getstate__(self) -> dict:
        return {"args": self.args}

    def __setstate__(self, state: dict) -> None:
        self.args, self._compiled = state["args"], None

    def _compile(self):
        key = repr(self.args)  # once per process: each pickled copy (task) reuses it
        if key not in _COMPILED:
            _COMPILED[key] = self._build()
        self._compiled = _COMPILED[key]
        return self._compiled

    def _build(self):
        import sympy as sp

        A, p1, p2, t, period, var, at = self.args
        tsym, x, y = as_symbol(t), as_symbol(p1), as_symbol(p2)
        Tf, Te = read_period(period)
        M, description = symbolic_matrix(A, tsym, var=var, at=at, period=Tf, keep=(x, y))
        free = M.free_symbols - {tsym, x, y}
        if free:
            raise VariableError(f"A({tsym}) has parameters {sorted(map(str, free))} besides "
                                f"{x}, {y}: give their values with at=", value=M)
        f = sp.lambdify((tsym, x, y), list(M), "numpy")
        ti = exact_trace_integral(M, tsym, Te)
        return (f, M.rows, Tf, Te, ti, x, y, description)

    def _system(self, a: float, b: float):
        f, n, Tf, Te, ti, x, y, description = self._compiled or self._compile()
        exact = ti.xreplace({x: a, y: b}) if ti is not None else None
        return PeriodicSystem(_Bound(f, n, a, b), n, Tf, period_exact=Te,
                              trace_integral=exact, description=description)

    def __call__(self, a: float, b: float):
        return floquet_from_monodromy(monodromy(self._system(a, b)), winding=False)

    def row(self, a: float, bs: np.ndarray) -> list:
        """The Floquet results for (a, b) for every b of a chart row: one batched
        collocation for the whole row, with twice the pieces for the points it does not
        accept (estimate or growth), up to 64; the rest are recomputed one by one.
        PrecisionError instances mark undecided points."""

        f, n, Tf = (self._compiled or self._compile())[:3]

        X = np.zeros((len(bs), n, n))
        err = np.zeros(len(bs))
        ok = np.zeros(len(bs), dtype=bool)
        todo = np.arange(len(bs))
        pieces = 8
        while len(todo) and pieces <= 64:  # batched, doubling the pieces for the rest
            sub = bs[todo]

            def A_batch(ts, sub=sub):
                return stack_entries(f(ts[None, :], a, sub[:, None]), (len(sub), len(ts)), n)

            with np.errstate(all="ignore"):
                Xs, es, oks = monodromy_batch(A_batch, Tf, n, len(sub), pieces=pieces)
            X[todo[oks]], err[todo[oks]], ok[todo[oks]] = Xs[oks], es[oks], True
            todo = todo[~oks]
            pieces *= 2
        rho, delta = perturbation_batch(X, err)
        out: list = []
        for k, b in enumerate(bs):
            try:
                if ok[k]:
                    M = Monodromy(X[k], float(err[k]), "collocation", Tf,
                                  self._system(a, float(b)))
                    out.append(floquet_from_monodromy(M, winding=False,
                                                      multipliers=(rho[k], delta[k])))
                else:
                    out.append(self(a, float(b)))
            except PrecisionError as exc:
                out.append(exc)
        return out


class VerdictCriterion:
    """f(x, y) = the exact verdict of a polynomial or quasi-polynomial at the point
    (:func:`~symstab.algebraic.criteria.stability`, or the certified Mikhailov count)."""

    def __init__(self, f: object, p1: str, p2: str, *, var: str | None = None,
                 at: dict | None = None) -> None:

        names = None  # the names must occur (an error now, not in the sweep)
        if isinstance(f, str):
            names = {str(s) for s in parse_expr(f).expr.free_symbols}
        elif isinstance(f, list | tuple) and f and all(isinstance(r, list | tuple) for r in f):
            names = {str(s) for r in f for c in r if isinstance(c, sp.Basic)
                     for s in c.free_symbols}
        if names is not None:
            missing = [p for p in (p1, p2) if p not in names]
            if missing:
                raise InputError(f"parameter {', '.join(missing)} does not occur in {shown(f)}",
                                 value=f)
        self.args = (f, p1, p2, var, dict(at or {}))

    def __call__(self, a: float, b: float):
        f, p1, p2, var, at = self.args
        values = {**at, p1: a, p2: b}
        if has_exp(f):
            return frequency.mikhailov(f, var, at=values).verdict
        return algebraic.stability(f, var, at=values)


def criterion(f: object, p1: str, p2: str, *, t: str = "t", period: object = None,
              var: str | None = None, at: dict | None = None):
    """The chart criterion for a system given as data (used by ``symstab chart``): with a
    ``period``, a periodic system (:class:`PeriodicCriterion`); otherwise a polynomial,
    matrix or quasi-polynomial verdict (:class:`VerdictCriterion`).

    >>> c = criterion("s^2 + a s + b", "a", "b")
    >>> c(1.0, 2.0).name, c(-1.0, 2.0).name
    ('ASYMPTOTICALLY_STABLE', 'UNSTABLE')
    """
    if period is not None:
        return PeriodicCriterion(f, p1, p2, t=t, period=period, var=var, at=at)
    return VerdictCriterion(f, p1, p2, var=var, at=at)

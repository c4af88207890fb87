"""Imports run one way (DESIGN.md): exact/ never imports numeric/, results.py no engine,
nothing but render/ imports matplotlib, and importing symstab loads no matplotlib."""

import ast
import subprocess
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "symstab"


def imports_of(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = "." * node.level + (node.module or "")
            names.add(base)
            names |= {f"{base}.{a.name}" for a in node.names}
    return names


def test_exact_never_imports_numeric():
    for path in (PACKAGE / "exact").glob("*.py"):
        assert not any("numeric" in n for n in imports_of(path)), path


def test_results_import_no_engine():
    names = imports_of(PACKAGE / "results.py")
    assert not any(n.startswith(("..exact", ".exact", ".numeric", "..numeric")) for n in names)


def test_only_render_imports_matplotlib():
    for path in PACKAGE.rglob("*.py"):
        if "render" in path.parts:
            continue
        assert not any("matplotlib" in n for n in imports_of(path)), path


def test_import_is_light():
    code = "import sys, symstab; print('matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stdout.strip() == "False"


def test_every_result_kind_has_a_text_and_a_latex_renderer():
    from symstab.render import RENDERERS, latex, text

    for kind in RENDERERS:
        assert callable(text.renderer_for(kind)), kind
        assert callable(latex.renderer_for(kind)), kind


def test_no_module_imports_another_modules_private_names():
    """A helper two modules need lives in the lower layer under a public name."""
    for path in PACKAGE.rglob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.level > 0:
                private = [a.name for a in node.names if a.name.startswith("_")
                           and not a.name.startswith("__")]
                assert not private, f"{path.name} imports {private} from {node.module}"


def test_modules_stay_readable_in_size():
    """Split a module when it passes ~600 lines, along the lines a reader looks for."""
    for path in PACKAGE.rglob("*.py"):
        assert len(path.read_text().splitlines()) <= 700, path


def test_engines_and_criteria_import_the_package_at_the_top():
    """No function-local import of a package module to dodge a circle: in the engines
    and criteria a local import may only bring in the drawing layer (``render``, when a
    figure is asked for) or an optional dependency."""
    modules = [*(PACKAGE / "exact").glob("*.py"), *(PACKAGE / "numeric").glob("*.py"),
               *(PACKAGE / name for name in (
                   "axis.py", "frequency.py", "loops.py", "delay.py", "margin.py", "crossings.py",
                   "delay_roots.py", "delay_plane.py",
                   "periodic.py", "periodic_delays.py", "charts.py", "algebraic.py",
                   "numbers.py", "parse.py", "grammar.py", "limits.py"))]
    for path in modules:
        tree = ast.parse(path.read_text())
        for fn in ast.walk(tree):
            if not isinstance(fn, ast.FunctionDef | ast.AsyncFunctionDef):
                continue
            for node in ast.walk(fn):
                if isinstance(node, ast.ImportFrom) and node.level > 0:
                    target = node.module or ""
                    assert target.startswith("render") or target == "" and all(
                        a.name == "render" for a in node.names), \
                        f"{path.name}:{node.lineno} imports .{target} inside {fn.name}"


def test_no_import_circles():
    """The package's module-level imports form a DAG (no circle to dodge with a local
    import): a depth-first search over ``from .x import``."""
    def module_of(path: Path) -> str:
        rel = path.relative_to(PACKAGE.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts.pop()
        return ".".join(parts)

    graph: dict[str, set[str]] = {}
    for path in PACKAGE.rglob("*.py"):
        name = module_of(path)
        package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
        deps = set()
        for node in ast.parse(path.read_text()).body:  # module level only
            if isinstance(node, ast.ImportFrom) and node.level > 0:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
                deps.add(target)
        graph[name] = deps
    for name in graph:
        graph[name] = {d for d in graph[name] if d in graph and d != "symstab"}
    state: dict[str, int] = {}

    def visit(n: str, stack: list[str]) -> None:
        state[n] = 1
        for d in graph[n]:
            if state.get(d) == 1:
                raise AssertionError("import circle: " + " -> ".join([*stack, n, d]))
            if not state.get(d):
                visit(d, [*stack, n])
        state[n] = 2

    for n in graph:
        if not state.get(n):
            visit(n, [])


def test_no_module_is_named_like_a_public_function():
    """Importing a submodule sets it as an attribute of the package: a module named like a
    public function (symstab.robust, symstab.delay_region) would replace that function."""
    import symstab

    modules = {p.stem for p in PACKAGE.glob("*.py")} | {p.name for p in PACKAGE.iterdir()
                                                         if p.is_dir()}
    clash = modules & {name for name in symstab.__all__ if callable(getattr(symstab, name))}
    assert not clash, clash


INPUT_LAYER = ("errors.py", "grammar.py", "numbers.py", "parse.py", "readers.py", "limits.py",
               "models.py", "options.py")
#: what would change a user's entry (cancel a factor, merge a fraction) or evaluate it
NOT_AS_TYPED = {"cancel", "together", "simplify", "sympify", "fraction", "nsimplify",
                "factor", "radsimp", "powsimp", "eval", "exec", "parse_expr_sympy"}


def test_the_input_layer_keeps_what_was_typed():
    """One as-typed rule: no call in the input layer or the models cancels, merges,
    simplifies or evaluates a user's entry (sympy.parse_expr included: the grammar has its
    own parse_expr)."""
    for name in INPUT_LAYER:
        tree = ast.parse((PACKAGE / name).read_text())
        for node in ast.walk(tree):
            if not isinstance(node, ast.Call):
                continue
            f = node.func
            called = f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(
                f, ast.Name) else None
            owner = f.value.id if isinstance(f, ast.Attribute) and isinstance(
                f.value, ast.Name) else None
            assert called not in NOT_AS_TYPED or owner not in ("sp", "sympy", None), \
                f"{name}:{node.lineno} calls {owner}.{called}"
            if owner in ("sp", "sympy"):
                assert called != "parse_expr", f"{name}:{node.lineno} calls sympy's parse_expr"


def test_the_engines_import_no_frequency_result():
    """The certificate is an engine's output, defined with the shared results below the
    engines: exact/ and numeric/ never import the criteria's result modules."""
    for folder in ("exact", "numeric"):
        for path in (PACKAGE / folder).glob("*.py"):
            assert not any("results_frequency" in n for n in imports_of(path)), path

import os

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile(
    "default", deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True
)
settings.load_profile("default")


@pytest.fixture
def in_ci() -> bool:
    return os.environ.get("CI", "").lower() in ("1", "true", "yes")


#: the engines: whatever does the work a limit protects — exact inertia and tables,
#: certified counts, root isolation, integration, spectral roots, chart rows
ENGINES = ("inertia_of_coefficients", "routh_table", "hurwitz_table", "hurwitz_minors",
           "cauchy_inertia", "argument_increment", "quasi_count", "polynomial_count",
           "exact_count", "nonnegative_roots", "refined_roots", "real_roots",
           "crossing_frequencies", "spectral_roots", "monodromy_matrix", "monodromy_batch",
           "mp_monodromy", "disc_count", "charpoly_coefficients", "lienard_chipart")


class EngineRan(AssertionError):
    pass


@pytest.fixture
def no_engine(monkeypatch):
    """Every engine, in every symstab module that imported it, replaced by a function that
    fails: a refusal asserted under this fixture happens before any work (no wall clock).
    ``no_engine.allow(name, ...)`` lets an engine run whose limit is its own first
    statement or depends on data it computes first (the crossing frequencies before the
    number of critical delays)."""
    import importlib
    import pkgutil
    import sys

    import symstab

    # every module imported first: a module imported later, under the guard, would keep
    # the refusing stand-ins it imported from the guarded ones (they are not restored)
    for info in pkgutil.walk_packages(symstab.__path__, "symstab."):
        if not info.name.endswith("__main__"):  # that one runs the command line
            importlib.import_module(info.name)

    def refuse(name):
        def engine(*args, **kwargs):
            raise EngineRan(f"the engine {name} ran before the limit was checked")
        return engine

    originals = {}
    seen = set()
    for modname, module in list(sys.modules.items()):
        if module is None or not (modname == "symstab" or modname.startswith("symstab.")):
            continue
        if id(module) in seen:  # an old module path (symstab.crossings) is the moved
            continue            # module itself: its "original" would be the stand-in
        seen.add(id(module))
        for name in ENGINES:
            f = getattr(module, name, None)
            if callable(f):
                originals[(modname, name)] = (module, f)
                monkeypatch.setattr(module, name, refuse(name))

    class Guard:
        @staticmethod
        def allow(*names):
            for (_, name), (module, f) in originals.items():
                if name in names:
                    monkeypatch.setattr(module, name, f)
    yield Guard

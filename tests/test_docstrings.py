"""Every public function documents every parameter and has a runnable example."""

import inspect

import pytest

import symstab

numpydoc = pytest.importorskip("numpydoc.docscrape")

FUNCTIONS = [getattr(symstab, name) for name in symstab.__all__
             if inspect.isfunction(getattr(symstab, name))]


@pytest.mark.parametrize("func", FUNCTIONS, ids=lambda f: f.__name__)
def test_parameters_documented(func):
    doc = numpydoc.FunctionDoc(func)
    documented = set()
    for param in doc["Parameters"]:
        documented |= {name.strip() for name in param.name.split(",")}
    wanted = set(inspect.signature(func).parameters)
    assert wanted <= documented, f"{func.__name__}: undocumented {wanted - documented}"
    assert doc["Examples"], f"{func.__name__} has no example"
    assert doc["Returns"], f"{func.__name__} documents no return value"


@pytest.mark.parametrize("func", FUNCTIONS, ids=lambda f: f.__name__)
def test_type_hints(func):
    sig = inspect.signature(func)
    assert sig.return_annotation is not inspect.Signature.empty, func.__name__
    for name, param in sig.parameters.items():
        assert param.annotation is not inspect.Parameter.empty, f"{func.__name__}({name})"

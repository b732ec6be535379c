"""Every docstring example in the package runs as a test."""

import doctest
import importlib
import pkgutil

import pytest

import p3p

MODULES = sorted(
    m.name for m in pkgutil.walk_packages(p3p.__path__, "p3p.") if not m.name.endswith("__main__")
)


@pytest.mark.parametrize("name", MODULES)
def test_doctests(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0


def test_readme_examples():
    """The README's >>> examples (the certificate on its first screen) run as written."""
    from pathlib import Path

    readme = Path(__file__).resolve().parents[1] / "README.md"
    result = doctest.testfile(str(readme), module_relative=False, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0 and result.failed == 0

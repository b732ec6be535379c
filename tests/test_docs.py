"""The documentation tells the truth about itself: one source for every measured figure, every
name, file and command it gives exists, and the README's commands are as the README gives them."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
BENCHMARKS = (ROOT / "docs" / "benchmarks.md").read_text()
DOCS = sorted((ROOT / "docs").glob("*.md")) + [ROOT / "README.md"]

# A measured figure: a number with a decimal point or a thousands separator, or one with a unit of time.
FIGURE = re.compile(
    r"(?<![\w.])\d{1,3}(?:,\d{3})+(?:\.\d+)?(?![\w])|(?<![\w.])\d+\.\d+(?![\w])|(?<![\w.])\d+(?=\s*(?:ns|µs|ms)(?!\w))"
)


def _section(text: str, title: str) -> str:
    return text.split(f"## {title}", 1)[1].split("\n## ", 1)[0]


@pytest.mark.parametrize("title", ["Solvers compared", "How often 0, 1, 2, 3 or 4 poses"])
def test_every_figure_the_readme_quotes_stands_in_benchmarks_md(title):
    quoted = FIGURE.findall(_section(README, title))
    assert len(quoted) >= 10, quoted
    missing = [f for f in quoted if f not in BENCHMARKS]
    assert not missing, f"figures in README.md that docs/benchmarks.md does not have: {missing}"


def test_the_command_line_block_and_help_quote_no_times():
    # How long a command takes is measured in docs/benchmarks.md (bench/commands_bench.py),
    # never typed beside the command.
    block = README.split("The command line:", 1)[1].split("```bash", 1)[1].split("```", 1)[0]
    timing = re.compile(r"\d\s*(?:s|ms|min|minutes?|seconds?)\b|under a minute")
    assert not timing.findall(block), timing.findall(block)
    from p3p.cli import _parser

    parser = _parser()
    verbs = parser._subparsers._group_actions[0].choices
    for name, sub in verbs.items():
        assert not timing.findall(sub.format_help()), (name, timing.findall(sub.format_help()))


# A name the docs give in backticks: p3p.module.attribute (the dotted path ends at the first
# character that cannot continue a name; a call's parentheses are left out).
DOTTED = re.compile(r"`(p3p(?:\.[A-Za-z_][A-Za-z0-9_]*)+)")
# A path inside the repository the docs point to.
PATH = re.compile(r"(?<![\w./-])((?:docs|include/p3p|bench|tests|src/p3p|\.ci)/[\w./-]*[\w])")


def _resolves(dotted: str) -> bool:
    import importlib

    parts = dotted.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        for name in parts[cut:]:
            if not hasattr(obj, name):
                return False
            obj = getattr(obj, name)
        return True
    return False


@pytest.mark.parametrize("path", DOCS, ids=lambda p: p.name)
def test_every_name_the_docs_give_exists(path):
    names = sorted(set(DOTTED.findall(path.read_text())))
    missing = [n for n in names if not _resolves(n)]
    assert not missing, f"{path.name} names what p3p does not have: {missing}"


def test_the_name_and_path_finders_find_names_and_paths():
    assert {"p3p.certify", "p3p.exact.cgs"} <= set(DOTTED.findall(README))
    assert "docs/errata.md" in PATH.findall(README) and "include/p3p/ransac.hpp" in PATH.findall(README)
    assert not _resolves("p3p.exact.no_such_name") and _resolves("p3p.exact.cgs.locate")


@pytest.mark.parametrize("path", DOCS, ids=lambda p: p.name)
def test_every_file_the_docs_point_to_exists(path):
    found = sorted(set(PATH.findall(path.read_text())))
    missing = [f for f in found if not (ROOT / f).exists() and "*" not in f]
    assert not missing, f"{path.name} points to files that are not in the repository: {missing}"


@pytest.mark.parametrize("path", DOCS, ids=lambda p: p.name)
def test_every_python_m_command_names_a_runnable_module(path):
    import importlib.util

    for module in sorted(set(re.findall(r"python -m (p3p[\w.]*)", path.read_text()))):
        spec = importlib.util.find_spec(module)
        assert spec is not None, f"{path.name}: python -m {module}: no such module"
        if spec.submodule_search_locations:  # a package runs through its __main__
            assert importlib.util.find_spec(f"{module}.__main__") is not None, f"{path.name}: {module} has no __main__"


def test_the_docs_stand_alone():
    for path in DOCS:
        text = path.read_text()
        assert "http://" not in text and "https://" not in text, f"{path.name} links outside the repository"


def test_readme_gives_the_two_commands():
    assert "python -m pip install . && python -m p3p" in README
    assert 'python -m pip install ".[test,derive]" && python -m pytest' in README
    ci = (ROOT / ".ci" / "run").read_text()
    assert 'python -m pip install -q ".[test,derive]" && python -m pytest' in ci


def test_the_compiled_core_ships_type_stubs():
    from p3p import _core

    stub = Path(_core.__file__).with_name("_core.pyi")
    assert stub.is_file(), stub
    text = stub.read_text()
    assert "def solve_batch(" in text and "def solve_one(" in text and "def params_batch(" in text

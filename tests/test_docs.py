"""The documentation tells the truth about itself: one source for every measured figure,
the project's own words only, and the README's commands as the README gives them."""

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


def test_every_figure_the_readme_quotes_stands_in_benchmarks_md():
    quoted = FIGURE.findall(_section(README, "Solvers compared"))
    assert len(quoted) >= 10, quoted
    missing = [f for f in quoted if f not in BENCHMARKS]
    assert not missing, f"figures in README.md that docs/benchmarks.md does not have: {missing}"


@pytest.mark.parametrize("path", DOCS, ids=lambda p: p.name)
def test_docs_speak_of_the_project_only(path):
    text = path.read_text()
    assert not re.search(r"\bsessions?\b", text, re.I), f"{path.name} speaks of sessions"
    assert not re.search(r"when the issue|the (solver|derive|foundation) issue", text, re.I)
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

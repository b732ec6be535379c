"""The API reference site builds without a warning (``python -m sphinx -W``, the ``docs``
extra) and its pages say what they document."""

import doctest
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    pytest.importorskip("sphinx")
    pytest.importorskip("myst_parser")
    pytest.importorskip("furo")
    out = tmp_path_factory.mktemp("site")
    # The p3p this test imports is the one documented (conf.py adds src/ only when p3p is
    # not importable).
    run = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html",
         "-d", str(out / "doctrees"), str(ROOT / "docs"), str(out / "html")],
        cwd=ROOT, capture_output=True, text=True, timeout=300,
    )
    assert run.returncode == 0, f"sphinx -W failed:\n{run.stdout}\n{run.stderr}"
    return out / "html"


def _page(site, path):
    page = site / path
    assert page.is_file(), f"{path} was not built"
    return page.read_text(encoding="utf-8")


def _text(html):
    """The words of a page, without its markup (highlighted code is split into spans)."""
    return re.sub(r"<[^>]+>", "", html).replace("&amp;", "&")


def test_the_index_links_the_quick_start_the_reference_and_the_guides(site):
    index = _page(site, "index.html")
    for href in ("quickstart.html", "api/index.html", "api/p3p.html", "conventions.html", "theory.html",
                 "errata.html", "robustness.html", "benchmarks.html", "gao_map.html", "zhou_wang_map.html"):
        assert f'href="{href}' in index, href


def test_the_quick_start_makes_the_first_calls(site):
    quick = _text(_page(site, "quickstart.html"))
    assert "python -m pip install . && python -m p3p" in quick
    assert 'python -m pip install ".[test,derive]" && python -m pytest' in quick.replace("&quot;", '"')
    for name in ("solve", "certify", "solve_certified", "count_physical_solutions", "classify",
                 "estimate_absolute_pose"):
        assert f"p3p.{name}" in quick, name


def test_the_quick_start_examples_run_as_written():
    text = (ROOT / "docs" / "quickstart.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)  # one interpreter, block after block
    test = doctest.DocTestParser().get_doctest("\n".join(blocks), {}, "quickstart.md", "docs/quickstart.md", 0)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    runner.run(test)
    result = runner.summarize(verbose=False)
    assert result.attempted >= 20 and result.failed == 0


def test_the_page_of_certify_gives_its_signature_and_certificate(site):
    page = _page(site, "api/generated/p3p.certify.html")
    assert 'id="p3p.certify"' in page
    assert "exact_fallback" in page and "Certificate" in page
    cert = _page(site, "api/generated/p3p.Certificate.html")
    assert 'id="p3p.Certificate"' in cert and "Critical" in cert and "label" in cert


def test_every_top_level_name_is_documented(site):
    import p3p

    listing = _page(site, "api/p3p.html")
    for name in p3p.__all__:
        assert f"p3p.{name}" in listing or f">{name}<" in listing, name
    for name in p3p.__all__:
        obj = getattr(p3p, name)
        if obj.__module__.startswith("p3p.exact"):  # documented where the exact side defines it
            home = obj.__module__
            assert f'id="{home}.{name}"' in _page(site, f"api/generated/{home}.html"), name
        else:
            assert f'id="p3p.{name}"' in _page(site, f"api/generated/p3p.{name}.html"), name


def test_the_subpackages_and_their_modules_have_pages(site):
    for module in ("p3p.exact", "p3p.exact.oracle", "p3p.exact.cgs", "p3p.scale", "p3p.scale.sweep", "p3p.io",
                   "p3p.scenes", "p3p.papers", "p3p.papers.cassc", "p3p.plots", "p3p.derive", "p3p.derive.ksw"):
        assert f'id="module-{module}"' in _page(site, f"api/generated/{module}.html"), module
    exact = _page(site, "api/generated/p3p.exact.oracle.html")
    assert "count_physical_solutions" in exact and "doctest" in exact  # the docstring's example

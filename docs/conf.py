"""Sphinx configuration of p3p's API reference site.

Build from the repository root (no warnings allowed):

    python -m pip install ".[docs]" && python -m sphinx -W -b html docs docs/_build/html
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import re
import sys

# The installed package is documented; a source checkout with the compiled core in
# src/p3p/ works too (src/ goes on the path only when p3p is not importable).
_SRC = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "src"))
if importlib.util.find_spec("p3p") is None and os.path.isdir(_SRC):
    sys.path.insert(0, _SRC)

import p3p  # noqa: E402

project = "p3p"
author = "the p3p authors"
copyright = "the p3p authors, BSD-3-Clause"
release = p3p.__version__
version = release

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.viewcode",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
templates_path = ["_templates"]
exclude_patterns = ["_build", "Thumbs.db", ".DS_Store"]

# MyST: the guides are plain Markdown; headings get anchors for in-page links.
myst_enable_extensions = ["dollarmath"]
myst_heading_anchors = 3

# Autodoc / autosummary: one page per top-level name and per module (generated into
# docs/api/generated/ at build time, not kept in git).
autosummary_generate = True
autosummary_ignore_module_all = False
autosummary_imported_members = False
autodoc_default_options = {
    "members": True,
    "undoc-members": True,
    "show-inheritance": True,
    "member-order": "bysource",
}
autodoc_typehints = "signature"
autodoc_typehints_format = "short"
autodoc_preserve_defaults = True
add_module_names = False
python_use_unqualified_type_names = True

html_theme = "furo"
html_title = f"p3p {release}"
html_theme_options = {"navigation_with_keys": True}


def _resolve_reexport(app, env, node, contnode):
    """A reference to a re-exported name (``p3p.classify``, ``p3p.exact.classify``) resolves
    to where it is documented (``p3p.exact.classification.classify``)."""
    if node.get("refdomain") != "py":
        return None
    target = node.get("reftarget", "")
    modname, _, attr = target.rpartition(".")
    if not modname:
        modname, attr = node.get("py:module") or "", target
    if not modname.startswith("p3p"):
        return None
    try:
        obj = getattr(importlib.import_module(modname), attr)
    except Exception:  # noqa: BLE001 - not a name of ours
        return None
    home, qual = getattr(obj, "__module__", None), getattr(obj, "__qualname__", None)
    if not home or not qual:
        return None
    domain = env.get_domain("py")
    for candidate in (f"{home}.{qual}", f"p3p.{qual}"):
        if candidate != target and candidate in domain.objects:
            return domain.resolve_xref(env, node["refdoc"], app.builder, node["reftype"], candidate, node, contnode)
    return None


# The docstrings are written for help() and the doctests as much as for Sphinx: |AB| is an
# absolute value (not a substitution), "V(E) \ V(N)" a set difference (not an escaped
# space), and a bullet list may follow its paragraph without a blank line. Prose lines are
# read that way; inline literals, roles, literal blocks and doctests as they are.
_LITERAL = re.compile(r"``.+?``|:[\w:.-]+:`[^`]*`|`[^`]*`_?")
_BULLET = re.compile(r"^(\s*)([*-]) (?=\S)")
_FIELD_ALIAS = re.compile(r"^Alias for field number \d+$")


def _escape(text: str) -> str:
    return text.replace("\\", "\\\\").replace("|", "\\|")


def _escape_prose(line: str) -> str:
    out, last = [], 0
    for m in _LITERAL.finditer(line):
        out += [_escape(line[last:m.start()]), m.group(0)]
        last = m.end()
    out.append(_escape(line[last:]))
    return "".join(out)


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip())


def _docstring_as_rest(lines: list[str]) -> list[str]:
    out: list[str] = []
    literal_from = None  # the indent of the paragraph that opened a literal block (::)
    doctest = False
    bullet_text = None  # the indent of the current bullet item's text
    for line in lines:
        blank = not line.strip()
        if literal_from is not None:
            if blank or _indent(line) > literal_from:
                out.append(line)
                continue
            literal_from = None
        if doctest:
            if not blank:
                out.append(line)
                continue
            doctest = False
        if blank:
            out.append(line)
            continue
        if line.lstrip().startswith(">>>"):
            doctest, bullet_text = True, None
            out.append(line)
            continue
        m = _BULLET.match(line)
        prev_blank = not out or not out[-1].strip()
        if m:
            if not prev_blank and bullet_text is None:
                out.append("")  # a list right after its paragraph
            bullet_text = len(m.group(1)) + 2
        elif bullet_text is not None and _indent(line) < bullet_text:
            if not prev_blank:
                out.append("")  # the paragraph right after a list
            bullet_text = None
        out.append(_escape_prose(line))
        if line.rstrip().endswith("::"):
            literal_from = _indent(line)
    return out


def _process_docstring(app, what, name, obj, options, lines):
    if len(lines) <= 2 and lines and _FIELD_ALIAS.match(lines[0].strip()):
        lines[:] = []  # a named tuple's field: its class docstring says what it holds
        return
    lines[:] = _docstring_as_rest(lines)


def _whole_markup(extract_summary):
    """Autosummary's one-line summary, extended until its inline markup is whole (the
    ``...`` inside a literal is not the end of a sentence)."""
    from docutils import nodes
    from sphinx.ext import autosummary

    parse = getattr(autosummary, "_parse_summary", None)

    def broken(text, settings):
        return any(parse([text], settings).findall(nodes.system_message))

    def extract(doc, settings):
        summary = extract_summary(doc, settings)
        if parse is None or not summary or not broken(summary, settings):
            return summary
        stanza = []
        for line in doc:
            if stanza and not line.strip():
                break
            if line.strip():
                stanza.append(line.strip())
        sentences = re.split(r"(?<=\.)\s+", " ".join(stanza))
        for i in range(1, len(sentences) + 1):
            candidate = " ".join(sentences[:i])
            if not broken(candidate, settings):
                return candidate
        return summary

    return extract


def setup(app):
    from sphinx.ext import autosummary

    autosummary.extract_summary = _whole_markup(autosummary.extract_summary)
    app.connect("autodoc-process-docstring", _process_docstring)
    app.connect("missing-reference", _resolve_reexport)

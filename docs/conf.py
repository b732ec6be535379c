"""Sphinx configuration of p3p's API reference site.

Build from the repository root (no warnings allowed):

    python -m pip install ".[docs]" && python -m sphinx -W -b html docs docs/_build/html
"""

from __future__ import annotations

import importlib
import importlib.util
import inspect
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
    "ignore-module-all": True,  # every public name a module defines, not only its __all__
}


# autodoc leaves out module-level data without a ``#:`` comment, even with undoc-members;
# the module template documents those of its module's public names (autodata) itself.
def _undocumented_data() -> dict[str, list[tuple[str, bool]]]:
    import ast
    import pkgutil

    from sphinx.pycode import ModuleAnalyzer

    out = {}
    for info in pkgutil.walk_packages(p3p.__path__, "p3p."):
        if any(part.startswith("_") for part in info.name.split(".")):
            continue
        try:
            module = importlib.import_module(info.name)
            with open(module.__file__, encoding="utf-8") as f:
                tree = ast.parse(f.read())
            commented = {name for (ns, name) in ModuleAnalyzer.for_module(info.name).find_attr_docs() if not ns}
        except Exception:  # noqa: BLE001 - autodoc reports what does not import
            continue
        names = []
        for node in tree.body:
            targets = node.targets if isinstance(node, ast.Assign) else [getattr(node, "target", None)]
            names += [t.id for t in targets if isinstance(t, ast.Name)]
        public = getattr(module, "__all__", None)
        found = []
        for name in dict.fromkeys(names):
            value = getattr(module, name, None)
            if name.startswith("_") or name in commented or (public is not None and name not in public):
                continue
            if callable(value) or inspect.ismodule(value):
                continue
            found.append((name, len(repr(value)) <= 60))
        if found:
            out[info.name] = found
    return out


autosummary_context = {
    "undocumented_data": _undocumented_data(),
    # the module behind each top-level name, whose section of api/p3p has the overview
    "defined_in": {name: getattr(getattr(p3p, name), "__module__", "") for name in p3p.__all__},
}
autodoc_typehints = "signature"
autodoc_typehints_format = "short"
autodoc_preserve_defaults = True
add_module_names = False
python_use_unqualified_type_names = True

# A docstring's displays are formulas and commands, not Python: shown plain (doctests and
# the quick start's fenced blocks are highlighted by their own language).
highlight_language = "none"

# Quotes and ellipses made typographic, dashes left alone (``--json`` in prose stays two).
smartquotes_action = "qe"

html_theme = "furo"
html_title = f"p3p {release}"
html_theme_options = {"navigation_with_keys": True}


def _lookup(dotted: str) -> list[str]:
    """The names the object a dotted name of p3p's stands for may be documented under."""
    parts = dotted.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        home = obj.__name__
        for name in parts[cut:]:
            obj = getattr(obj, name)
            qual = getattr(obj, "__qualname__", None) if not inspect.ismodule(obj) else None
            mod = getattr(obj, "__module__", None) if qual else None
            home = f"{mod}.{qual}" if isinstance(mod, str) and isinstance(qual, str) else f"{home}.{name}"
        return [c for c in (_TOP_LEVEL.get(id(obj)), home) if c]
    return []


# The float API is documented at its top-level names (p3p.certify, not p3p.certify.certify).
_TOP_LEVEL = {id(getattr(p3p, name)): f"p3p.{name}" for name in p3p.__all__}


def _resolve_reexport(app, env, node, contnode):
    """A reference to a re-exported name (``p3p.classify``, ``p3p.exact.classify``, or
    ``Params.of`` where Params is imported) resolves to where it is documented
    (``p3p.exact.classification.classify``, ``p3p.exact.system.Params.of``)."""
    if node.get("refdomain") != "py":
        return None
    target = node.get("reftarget", "")
    context = [c for c in (node.get("py:module"), node.get("py:class")) if c]
    scopes = [target] + [f"{'.'.join(context[:i])}.{target}" for i in range(len(context), 0, -1)]
    domain = env.get_domain("py")
    for dotted in scopes:
        if not dotted.startswith("p3p"):
            continue
        try:
            homes = _lookup(dotted)
        except Exception:  # noqa: BLE001 - not a name of ours
            continue
        for home in homes:
            if home != target and home in domain.objects:
                return domain.resolve_xref(env, node["refdoc"], app.builder, node["reftype"], home, node, contnode)
    return None


# The docstrings are written for help() and the doctests as much as for Sphinx: |AB| is an
# absolute value (not a substitution), "V(E) \ V(N)" a set difference (not an escaped
# space), a bullet list may follow its paragraph without a blank line, and an indented
# display (a formula, commands) is shown as it is written. Prose lines are read that way;
# inline literals, roles, literal blocks and doctests as they are.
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
    paragraph = ""  # the first line of the current paragraph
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
        base = bullet_text if bullet_text is not None else 0
        if prev_blank and not m and _indent(line) > base and not paragraph.startswith(".. "):
            # An indented display after a paragraph (a formula, commands): literal, as in help().
            out += [" " * base + "::", ""]
            out.append(line)
            literal_from = base
            continue
        if prev_blank:
            paragraph = line.strip()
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
    if what in ("data", "attribute") and lines and inspect.getdoc(type(obj)) and (
        "\n".join(lines).strip() == inspect.getdoc(type(obj)).strip()
    ):
        lines[:] = []  # a value without a doc comment: not its type's docstring
        return
    if len(lines) <= 2 and lines and _FIELD_ALIAS.match(lines[0].strip()):
        lines[:] = []  # a named tuple's field: its class docstring says what it holds
        return
    lines[:] = _docstring_as_rest(lines)


def _whole_markup(extract_summary):
    """Autosummary's one-line summary, extended until its inline markup and parentheses are
    whole (the ``...`` inside a literal, or "Secs." inside parentheses, ends no sentence)."""
    from docutils import nodes
    from docutils.parsers.rst import states
    from docutils.utils import Reporter, new_document

    def broken(text, settings):
        if text.count("(") != text.count(")"):
            return True
        document = new_document("", settings)
        document.reporter = Reporter("", 5, 5, stream=False)  # collects, prints nothing
        states.RSTStateMachine(states.state_classes, "Body").run([text], document)
        return any(document.findall(nodes.system_message))

    def extract(doc, context):
        summary = extract_summary(doc, context)
        settings = getattr(context, "settings", context)  # a document before Sphinx 8.2
        if not summary or not broken(summary, settings):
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

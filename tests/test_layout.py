"""The package's layout, read from its files: rooms that import one way, no import circles
(imports inside functions count), no private name used outside its module, and a short
top level. An AST pass over src/p3p; nothing is imported."""

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "p3p"
MAX_TOP_LEVEL = 14


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted(SRC.rglob("*.py")):
        parts = path.relative_to(SRC.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = path
    return out


MODULES = _modules()


def _imports(name: str, path: Path):
    """(target module, imported names) of every import in the file, at any depth."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, []
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                base = ".".join(up + ([node.module] if node.module else []))
            yield base, [a.name for a in node.names]


def _edges() -> dict[str, set[str]]:
    edges = {}
    for name, path in MODULES.items():
        targets = set()
        for base, names in _imports(name, path):
            for n in names or [None]:
                full = f"{base}.{n}" if n else base
                if n == "_core":  # the compiled extension: no Python module behind it
                    continue
                if full in MODULES:
                    targets.add(full)
                elif base in MODULES:
                    targets.add(base)
        edges[name] = targets - {name}
    return edges


def _cycles(edges) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in edges[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in edges:
        if v not in index:
            visit(v)
    return out


def test_no_import_circles():
    assert _cycles(_edges()) == []


def test_the_circle_finder_finds_circles():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def _private_uses() -> list[str]:
    """`from m import _name` and `m._name` (m a p3p module bound by an import) outside m."""
    found = []
    for name, path in MODULES.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        bound = {}  # local name -> p3p module it is bound to
        for base, names in _imports(name, path):
            if not base.startswith("p3p"):
                continue
            for n in names:
                if f"{base}.{n}" in MODULES:
                    bound[n] = f"{base}.{n}"
                elif n.startswith("_") and not n.startswith("__") and n != "_core" and base != name:
                    found.append(f"{name} imports {base}.{n}")
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                for alias in node.names:
                    if alias.asname and alias.name in bound:
                        bound[alias.asname] = bound[alias.name]
        for node in ast.walk(tree):
            if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in bound
                    and node.attr.startswith("_") and not node.attr.startswith("__")):
                found.append(f"{name} uses {bound[node.value.id]}.{node.attr}")
    return found


def test_no_private_names_across_modules():
    assert _private_uses() == []


def test_a_short_top_level():
    top = sorted(n for n in MODULES if n.count(".") == 1)
    assert len(top) <= MAX_TOP_LEVEL, top


@pytest.mark.parametrize("package", sorted(n for n, p in MODULES.items() if p.name == "__init__.py"))
def test_every_package_says_what_it_holds_and_may_import(package):
    doc = ast.get_docstring(ast.parse(MODULES[package].read_text(encoding="utf-8")))
    assert doc, f"{package} has no docstring"
    if package != "p3p":
        assert "import" in doc, f"{package}'s docstring does not say what it may import"


def _reaches(start: str, edges) -> set[str]:
    seen, todo = set(), [start]
    while todo:
        for w in edges[todo.pop()]:
            if w not in seen:
                seen.add(w)
                todo.append(w)
    return seen


def test_exact_never_imports_the_core_or_the_float_api():
    for name, path in MODULES.items():
        if not name.startswith("p3p.exact"):
            continue
        for base, names in _imports(name, path):
            if base.startswith("p3p"):
                assert base.startswith("p3p.exact"), f"{name} imports {base}"
                assert "_core" not in names, f"{name} imports the compiled core"


def test_nothing_in_the_library_imports_the_papers_or_the_cli():
    edges = _edges()
    for name in MODULES:
        if name.startswith(("p3p.papers", "p3p.cli", "p3p.__main__", "p3p.derive")):
            continue
        bad = {w for w in _reaches(name, edges) if w.startswith(("p3p.papers", "p3p.cli", "p3p.derive"))}
        assert not bad, f"{name} reaches {sorted(bad)}"

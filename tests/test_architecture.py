"""The package's shape: no import cycles between its packages, short functions, no system
named in library code (a system is its spec and URDF)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "graybox"
MAX_FUNCTION_LINES = 80


def _modules() -> dict[str, ast.Module]:
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        name = ".".join(path.relative_to(PACKAGE.parent).with_suffix("").parts)
        out[name.removesuffix(".__init__")] = ast.parse(path.read_text(), str(path))
    return out


def _unit(module: str) -> str:
    """The architectural unit of a module: graybox.<package>, or the top-level module."""
    parts = module.split(".")
    return ".".join(parts[:2])


def _imports(tree: ast.Module) -> set[str]:
    """Graybox modules a module imports at run time (TYPE_CHECKING blocks excluded)."""
    found = set()
    skip = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            skip.update(id(n) for n in ast.walk(node))
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.startswith("graybox"))
        elif isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("graybox"):
            found.add(node.module)
            found.update(f"{node.module}.{a.name}" for a in node.names)
    return found


def _graph(unit) -> dict[str, set[str]]:
    """Return the run-time import graph between units (``unit(module)``), the package root
    (which only re-exports lazily) left out."""
    modules = _modules()
    edges: dict[str, set[str]] = {}
    for name, tree in modules.items():
        src = unit(name)
        for target in _imports(tree):
            while target not in modules and "." in target:
                target = target.rsplit(".", 1)[0]
            dst = unit(target)
            if dst != src and dst != "graybox":
                edges.setdefault(src, set()).add(dst)
    return edges


@pytest.mark.parametrize("level", ["package", "module"])
def test_imports_have_no_cycles(level):
    """The graph of run-time imports between graybox's packages, and between its modules, is
    acyclic (a package's __init__ re-exporting its modules counts as the package)."""
    edges = _graph(_unit if level == "package" else lambda m: m)
    if level == "module":  # a package __init__ importing its own modules is not a cycle
        edges = {s: {d for d in ds if not d.startswith(s + ".")} for s, ds in edges.items()}
    _assert_acyclic(edges)


def _assert_acyclic(edges: dict[str, set[str]]) -> None:
    state: dict[str, int] = {}

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(edges.get(node, ())):
            if state.get(nxt) == 1:
                cycle = path[path.index(nxt) :] + [nxt] if nxt in path else [node, nxt]
                pytest.fail("import cycle: " + " -> ".join(cycle))
            if nxt not in state:
                visit(nxt, [*path, nxt])
        state[node] = 2

    for unit in sorted(edges):
        if unit not in state:
            visit(unit, [unit])


def function_lines(node: ast.FunctionDef | ast.AsyncFunctionDef) -> int:
    """Return a function's length in lines, from its first decorator to its last line."""
    first = min([node.lineno, *(d.lineno for d in node.decorator_list)])
    return node.end_lineno - first + 1


def test_no_function_is_longer_than_80_lines():
    """Every function and method of the package fits in 80 lines, its decorators included."""
    long = []
    for name, tree in _modules().items():
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                lines = function_lines(node)
                if lines > MAX_FUNCTION_LINES:
                    long.append(f"{name}.{node.name}: {lines} lines")
    assert not long, long


def test_function_length_counts_from_the_first_decorator():
    """A decorated function's length starts at its first decorator line, not at its def."""
    body = "\n".join(f"    x{i} = {i}" for i in range(3))
    source = f"@first\n@second(\n    1,\n)\ndef f():\n{body}\n"
    node = ast.parse(source).body[0]
    assert function_lines(node) == len(source.splitlines()) == 8


def test_library_code_names_no_bundled_system():
    """No string literal in graybox/ is the name of a bundled system: systems come from their
    specs, so a new system needs no code."""
    systems = {p.stem for p in (PACKAGE.parent / "models").glob("*.toml")}
    # the table of example-robot-data names (solo12 is one) names robots, not systems
    robots = {"graybox.robot.sources"}
    hits = [
        f"{name}:{node.lineno}: {node.value!r}"
        for name, tree in _modules().items()
        if name not in robots
        for node in ast.walk(tree)
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and node.value in systems
    ]
    assert not hits, hits

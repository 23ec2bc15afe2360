"""The static import graph of the ``arhc`` package, and the code a script runs (its import closure).

Static: sources are parsed, nothing is imported, and only the standard library is used, so the
workflow derives every rule's code inputs while parsing (workflow/rules/common.smk) without
loading the numerical stack.  An edge ``a -> b`` is any ``import`` of module ``b`` in ``a``, at
module level or inside a function, absolute or relative; ``from p import n`` names ``p`` and,
when it is a module, ``p.n``.  Importing a module also runs the ``__init__`` of every package
above it, so those are part of a closure too.  tests/test_imports.py checks the graph (no cycle,
``arhc.sim`` never imports ``arhc.report``).
"""

from __future__ import annotations

import ast
import functools
import pkgutil
from collections.abc import Iterable, Mapping
from pathlib import Path

#: The package's folder.
PACKAGE = Path(__file__).resolve().parent


def modules(path: Path = PACKAGE, name: str = "arhc") -> dict[str, Path]:
    """Source file of every module of the package at ``path`` (dotted name -> file), subpackages included."""
    found = {name: path / "__init__.py"}
    for info in pkgutil.iter_modules([str(path)]):
        if info.ispkg:
            found.update(modules(path / info.name, f"{name}.{info.name}"))
        else:
            found[f"{name}.{info.name}"] = path / f"{info.name}.py"
    return found


def imports(name: str, source: Path) -> set[str]:
    """Dotted names that module ``name`` (its file ``source``) imports, relative imports resolved.

    ``name`` may be ``"__main__"`` for a script outside the package (no relative imports then).
    """
    # the package a relative import starts from: the module's own for a package's __init__
    package = name.split(".") if source.name == "__init__.py" else name.split(".")[:-1]
    named: set[str] = set()
    for node in ast.walk(ast.parse(source.read_text(), filename=str(source))):
        if isinstance(node, ast.Import):
            named.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = ".".join(package[: len(package) - node.level + 1] + ([node.module] if node.module else []))
            else:
                base = node.module
            named.add(base)
            named.update(f"{base}.{alias.name}" for alias in node.names)
    return named


def import_graph(sources: Mapping[str, Path]) -> dict[str, set[str]]:
    """Module -> the modules of ``sources`` it imports (itself left out)."""
    return {name: (imports(name, source) & sources.keys()) - {name} for name, source in sources.items()}


def with_parents(names: Iterable[str]) -> set[str]:
    """``names`` and every package above each (``a.b.c`` -> ``a``, ``a.b``, ``a.b.c``)."""
    parts = (name.split(".") for name in names)
    return {".".join(p[:k]) for p in parts for k in range(1, len(p) + 1)}


@functools.cache
def _package_graph() -> tuple[dict[str, Path], dict[str, set[str]]]:
    sources = modules()
    return sources, import_graph(sources)


def closure(scripts: Iterable[str | Path] = (), module_names: Iterable[str] = ()) -> list[str]:
    """Source files of every ``arhc`` module that ``scripts`` and ``module_names`` run, sorted.

    The modules each script imports (and ``module_names``, for a module a script imports by a name
    it computes, as workflow/scripts/figure.py does), the modules those import, and so on, with
    the package ``__init__`` files above each.
    """
    sources, graph = _package_graph()
    start = set(module_names)
    for script in scripts:
        start |= imports("__main__", Path(script)) & sources.keys()
    unknown = set(module_names) - sources.keys()
    if unknown:
        raise ValueError(f"not modules of arhc: {sorted(unknown)}")
    seen: set[str] = set()
    todo = list(with_parents(start) & sources.keys())
    while todo:
        module = todo.pop()
        if module in seen:
            continue
        seen.add(module)
        todo.extend(with_parents(graph[module]) & sources.keys())
    return sorted(str(sources[module]) for module in seen)

"""No import cycle between the modules of ``arhc``, the simulation wing never imports the reporting wing,
and the import closure that gives the workflow's code inputs (``arhc.import_graph``).

Static: every module's source is parsed, nothing is imported.  An edge ``a -> b`` is any
``import`` of module ``b`` in ``a``, at module level or inside a function, absolute or relative;
``from p import n`` names ``p`` and, when it is a module, ``p.n``.
"""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Mapping
from pathlib import Path

from arhc.import_graph import PACKAGE, closure, import_graph, modules


def cycles(graph: Mapping[str, set[str]]) -> list[list[str]]:
    """One cycle (first module repeated at the end) per back edge of a depth-first search."""
    found: list[list[str]] = []
    done: set[str] = set()
    path: list[str] = []

    def visit(module: str) -> None:
        path.append(module)
        for target in sorted(graph[module]):
            if target in path:
                found.append(path[path.index(target) :] + [target])
            elif target not in done:
                visit(target)
        path.pop()
        done.add(module)

    for module in sorted(graph):
        if module not in done:
            visit(module)
    return found


def test_arhc_has_no_import_cycle() -> None:
    sources = modules(PACKAGE, "arhc")
    assert {"arhc.sim.bearings_only", "arhc.cli", "arhc.report.figures.common"} <= sources.keys()  # subpackages are walked
    found = cycles(import_graph(sources))
    assert not found, "import cycles in arhc:\n" + "\n".join(" -> ".join(cycle) for cycle in found)


def upward(graph: Mapping[str, set[str]], wing: str, forbidden: str) -> dict[str, set[str]]:
    """Modules of ``wing`` and the modules of ``forbidden`` each imports (directly)."""
    inside = lambda name, package: name == package or name.startswith(package + ".")  # noqa: E731
    return {
        module: {target for target in targets if inside(target, forbidden)}
        for module, targets in graph.items()
        if inside(module, wing) and any(inside(target, forbidden) for target in targets)
    }


def test_the_simulation_wing_never_imports_the_reporting_wing() -> None:
    graph = import_graph(modules(PACKAGE, "arhc"))
    assert {"arhc.sim.missions", "arhc.report.claims"} <= graph.keys()
    found = upward(graph, "arhc.sim", "arhc.report")
    assert not found, "arhc.sim imports arhc.report:\n" + "\n".join(f"{m} -> {sorted(t)}" for m, t in found.items())


def test_importing_a_mission_loads_no_reporting_module() -> None:
    # the same rule at run time, in a fresh interpreter (the acceptance one-liner of issue 25)
    code = "import arhc.sim.missions, sys; assert not any(m.startswith('arhc.report') for m in sys.modules)"
    subprocess.run([sys.executable, "-c", code], check=True, cwd=PACKAGE.parent)


def test_an_upward_import_is_found(tmp_path: Path) -> None:
    package = tmp_path / "pkg"
    for sub in ("sim", "report"):
        (package / sub).mkdir(parents=True)
        (package / sub / "__init__.py").write_text("")
    (package / "__init__.py").write_text("")
    (package / "report" / "table.py").write_text("from ..sim import model\n")
    (package / "sim" / "model.py").write_text("def f():\n    from pkg.report.table import x\n")
    graph = import_graph(modules(package, "pkg"))
    assert upward(graph, "pkg.sim", "pkg.report") == {"pkg.sim.model": {"pkg.report.table"}}
    assert upward(graph, "pkg.report", "pkg.sim") == {"pkg.report.table": {"pkg.sim", "pkg.sim.model"}}


def test_a_cycle_through_a_relative_import_in_a_function_is_found(tmp_path: Path) -> None:
    package = tmp_path / "pkg"
    (package / "sub").mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "sub" / "__init__.py").write_text("")
    (package / "model.py").write_text("def draw():\n    from .sub.plot import plot\n    return plot\n")
    (package / "sub" / "plot.py").write_text("from ..model import draw\nplot = None\n")
    (package / "other.py").write_text("import pkg.model\nfrom pkg import sub\n")
    graph = import_graph(modules(package, "pkg"))
    assert graph["pkg.other"] == {"pkg", "pkg.model", "pkg.sub"}
    assert cycles(graph) == [["pkg.model", "pkg.sub.plot", "pkg.model"]]


ROOT = PACKAGE.parent


def relative(files: list[str]) -> set[str]:
    return {str(Path(f).relative_to(ROOT)) for f in files}


def test_the_simulation_code_is_the_sim_wing_and_the_base_it_imports() -> None:
    code = relative(closure([ROOT / "workflow/scripts/simulate.py"]))
    assert {"arhc/__init__.py", "arhc/sim/__init__.py", "arhc/sim/slam.py", "arhc/sim/planner/slsqp.py"} <= code
    assert "arhc/cli.py" not in code and not [f for f in code if f.startswith("arhc/report/")]


def test_a_figure_closure_holds_its_module_and_not_the_others() -> None:
    code = relative(closure([ROOT / "workflow/scripts/figure.py"], ["arhc.report.figures.fig05"]))
    assert {"arhc/report/figures/fig05.py", "arhc/report/figures/common.py", "arhc/report/figures/__init__.py"} <= code
    assert "arhc/report/figures/fig09.py" not in code and "arhc/sim/slam.py" not in code


def test_a_closure_follows_imports_inside_functions_and_parents(tmp_path: Path) -> None:
    script = tmp_path / "script.py"
    script.write_text("def main():\n    from arhc.cli import main\n")
    code = relative(closure([script]))
    assert {"arhc/__init__.py", "arhc/cli.py", "arhc/numerics.py", "arhc/atomic.py"} <= code
    assert "arhc/sim/missions.py" in code  # arhc.cli imports it inside a function

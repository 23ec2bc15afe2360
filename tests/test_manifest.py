"""The paper manifest: light to import and consistent with the config, the paper values and the figure modules."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from arhc.report import manifest

ROOT = Path(__file__).resolve().parents[1]


def test_manifest_imports_no_numerical_or_simulation_module() -> None:
    """The workflow imports it while parsing: it must not pull in the numerical stack."""
    loaded = subprocess.run(
        [sys.executable, "-c", "import sys, arhc.report.manifest; print(' '.join(sys.modules))"],
        capture_output=True, text=True, check=True, cwd=ROOT, env={"PYTHONPATH": str(ROOT)},
    ).stdout.split()
    third_party = ("numpy", "numba", "cvxpy", "scipy", "pandas", "matplotlib", "yaml")
    assert not [name for name in loaded if name.split(".")[0] in third_party]
    assert [name for name in loaded if name.startswith("arhc")] == ["arhc", "arhc.report", "arhc.report.manifest"]


def test_ids_kinds_and_order() -> None:
    assert list(manifest.TABLES) == [f"table{n}" for n in range(1, 7)]
    assert list(manifest.FIGURES) == [f"fig{n:02d}" for n in range(4, 14)]
    assert list(manifest.figures_of_kind("cost_compute")) == ["fig06", "fig07", "fig08"]
    assert list(manifest.figures_of_kind("trace")) == ["fig05", "fig09", "fig10", "fig11", "fig12", "fig13"]
    assert manifest.TABLES["table4"].heading.startswith("Table 4. ")
    assert manifest.FIGURES["fig10"].heading.startswith("Figure 10. ")


def test_consistent_with_config_paper_values_and_modules() -> None:
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    schema = yaml.safe_load((ROOT / "workflow/schemas/config.schema.yaml").read_text())
    paper = yaml.safe_load((ROOT / "config/paper_values.yaml").read_text())
    scenarios = {spec.scenario for spec in manifest.FIGURES.values() if spec.scenario}
    scenarios |= {name for table in manifest.TABLES.values() for name in table.scenarios}
    assert scenarios <= set(config["scenarios"])
    assert set(manifest.TABLES) <= set(paper)
    # a trace figure's run is configured in `figures.<id>`, the only per-figure entries
    assert set(schema["properties"]["figures"]["required"]) == {"dpi", *manifest.figures_of_kind("trace")}
    for figure, spec in manifest.FIGURES.items():
        module = "cost_compute" if spec.kind == "cost_compute" else figure
        assert (ROOT / "arhc/report/figures" / f"{module}.py").is_file()


@pytest.mark.parametrize(("kind", "scenario"), [("example", "nav-fixed"), ("trace", None), ("plot", "nav-fixed")])
def test_a_figure_needs_a_known_kind_and_a_scenario_unless_bot(kind: str, scenario: str | None) -> None:
    with pytest.raises(ValueError, match="fig99"):
        manifest.Figure("fig99", kind, scenario, "title", "caption")  # type: ignore[arg-type]

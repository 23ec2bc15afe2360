"""The Snakemake pipeline: config validation, lint, and the shape of its DAG (dry runs only).

The schema tests validate in-process (fast).  The others run ``snakemake`` as a subprocess on
this checkout with ``--dry-run`` (nothing is simulated or written) and are marked slow.
"""

from __future__ import annotations

import ast
import copy
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = str(ROOT / "workflow/schemas/config.schema.yaml")
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))


def full_config() -> dict:
    """config/config.yaml with config/closest_reading.yaml merged over it, as the Snakefile does."""
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    closest = ROOT / "config/closest_reading.yaml"
    return merged(config, yaml.safe_load(closest.read_text()) or {}) if closest.exists() else config


def merged(base: dict, overlay: dict) -> dict:
    """Snakemake's merge of a --configfile over the default one (mappings key by key)."""
    out = copy.deepcopy(base)
    for key, value in overlay.items():
        out[key] = merged(out[key], value) if isinstance(value, dict) and isinstance(out.get(key), dict) else value
    return out


def test_shipped_configs_are_valid() -> None:
    validate(full_config(), SCHEMA)
    ci = merged(full_config(), yaml.safe_load((ROOT / "config/ci.yaml").read_text()))
    validate(ci, SCHEMA)
    # the quick check must never write the committed full-run report
    assert Path(ci["output_dir"]).resolve() != Path(full_config()["output_dir"]).resolve()


@pytest.mark.parametrize(
    ("overlay", "named"),
    [
        ({"seedz": {"count": 3}}, "'seedz' was unexpected"),
        ({"seeds": {"count": -3}}, "instance['seeds']['count']"),
        ({"seeds": {"count": 0}}, "minimum of 1"),
        ({"scenarios": {"nav-foo": {"settings": ["Short"], "params": {}}}}, "'nav-foo' was unexpected"),
        ({"scenarios": {"nav-fixed": {"settings": ["Short", "Medium"], "params": {}}}}, "'Medium' is not one of"),
        ({"scenarios": {"intercept": {"settings": ["Short"], "params": {}}}}, "'Short' is not one of"),
        ({"batch_size": {"grid": 7}}, "instance['batch_size']['grid']"),
        ({"batch_size": {"trajectories": 10}}, "'trajectories' was unexpected"),
        ({"bootstrap": {"confidence": 1.5}}, "instance['bootstrap']['confidence']"),
        ({"traces": {"nav-fixed": {"settings": ["Adapt1"], "seeds": [-1]}}}, "instance['traces']['nav-fixed']['seeds'][0]"),
    ],
)
def test_schema_rejects_and_names(overlay: dict, named: str) -> None:
    with pytest.raises(WorkflowError) as error:
        validate(merged(full_config(), overlay), SCHEMA)
    assert named in str(error.value)


def snakemake(*args: str, configfile: Path | None = None) -> subprocess.CompletedProcess:
    # `--quiet host`: the profile's `quiet: [host, rules]` would hide the rule blocks these tests read
    command = [SNAKEMAKE, "--directory", str(ROOT), "--snakefile", str(ROOT / "Snakefile"), "--quiet", "host", *args]
    if configfile is not None:
        command += ["--configfile", str(configfile)]
    return subprocess.run(command, capture_output=True, text=True, timeout=300, cwd=ROOT)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("overlay", "named"),
    [
        ({"seeds": {"count": -3}}, "Configuration refused: config seeds.count: -3 is less than the minimum of 1"),
        ({"scenarios": {"nav-foo": {"settings": ["Short"], "params": {}}}}, "'nav-foo' was unexpected"),
        ({"seeds": {"count": 15}}, "config seeds: first (0) and count (15) must be multiples of batch_size.grid (100)"),
        ({"bootstrap": {"resamples": 10**12}}, "config bootstrap.resamples: 1000000000000 is greater than the maximum of 100000"),
        ({"run_label": "a\n.. raw:: html"}, "config run_label: 'a\\n.. raw:: html' must be one line"),
        ({"output_dir": "../x"}, "config output_dir: '../x' leaves the repository"),
        ({"scenarios": {}}, "scenarios is an empty mapping, which changes nothing"),
        ({"scenarios": {"nav-fixed": {"params": {"n_treez": 3}}}}, "config scenarios.nav-fixed.params: unknown parameter 'n_treez'"),
        ({"figures": {"fig05": {"seed": 7}}}, "config figures.fig05"),
        ({"scenarios": {"standoff": {"params": {"dt": 0}}}}, "config scenarios.standoff.params: parameter 'dt'"),
        ({"scenarios": {"nav-fixed": {"params": {"leg_time_limit_s": float("inf")}}}}, "leg_time_limit_s: inf is not a finite number"),
        ({"scenarios": {"nav-fixed": {"params": {"safety": "bogus"}}}}, "parameter 'safety'"),
        ({"readings": {"quantities": {"gradients": {"alternatives": {"gradients-fd": {"backend": "newton"}}}}}},
         "config readings.quantities.gradients.alternatives.gradients-fd: parameter 'backend'"),
        ({"readings": {"quantities": {"gradients": {"alternatives": {"gradients-fd": {"gradientz": 1}}}}}},
         "gradients-fd: unknown parameter 'gradientz'"),
        ({"readings": {"seeds": {"first": 0, "count": 15}}}, "must be multiples of batch_size.readings (10)"),
        ({"figures": {"reading_beside": "range-gauss4"}}, "config figures.reading_beside: 'range-gauss4' is not a reading"),
    ],
)
def test_bad_config_stops_before_any_job(tmp_path: Path, overlay: dict, named: str) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"output_dir": "output/refused", **overlay}))
    run = snakemake("--dry-run", configfile=bad)
    assert run.returncode != 0
    assert named in run.stdout + run.stderr
    assert "Job stats" not in run.stdout + run.stderr  # stopped while parsing: no DAG, no job
    assert "Traceback" not in run.stderr and '  File "' not in run.stderr  # one line, no stack frames
    assert not (ROOT / "output" / "refused").exists()  # nothing created, not even output_dir


@pytest.mark.slow
@pytest.mark.parametrize(
    ("text", "named"),
    [
        ("output_dir: .\n", "config output_dir: '.' is the full run's folder"),
        ("output_dir: output/refused\nseeds: {first: 0, count: 2}\nseeds: {first: 0, count: 4}\n", "line 3: duplicate key 'seeds' (first at line 2)"),
    ],
)
def test_a_small_config_may_not_write_the_full_runs_folder(tmp_path: Path, text: str, named: str) -> None:
    """`snakemake --configfile config/ci.yaml <output_dir: .> -n` refuses while parsing (issue 26)."""
    overlay = tmp_path / "overlay.yaml"
    overlay.write_text(text)
    command = [SNAKEMAKE, "--directory", str(ROOT), "--snakefile", str(ROOT / "Snakefile"), "--dry-run",
               "--configfile", str(ROOT / "config/ci.yaml"), str(overlay)]
    run = subprocess.run(command, capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert run.returncode != 0 and named in run.stderr, run.stderr
    assert "Job stats" not in run.stdout + run.stderr and '  File "' not in run.stderr
    assert not (ROOT / "output" / "refused").exists()


@pytest.mark.slow
def test_the_quick_check_configuration_plans_its_jobs() -> None:
    run = snakemake("--dry-run", "--forceall", configfile=ROOT / "config/ci.yaml")
    assert run.returncode == 0, run.stdout + run.stderr
    assert job_counts(run.stdout)["simulate"] > 0


@pytest.mark.slow
def test_lint_is_clean() -> None:
    run = snakemake("--lint")
    assert run.returncode == 0, run.stdout + run.stderr
    assert "Congratulations, your workflow is in a good condition!" in run.stdout + run.stderr


@pytest.mark.slow
def test_workflow_is_snakefmt_formatted() -> None:
    run = subprocess.run([str(Path(sys.executable).with_name("snakefmt")), "--check", "."], capture_output=True, text=True,
                         timeout=120, cwd=ROOT)
    assert run.returncode == 0, run.stdout + run.stderr


def job_counts(output: str) -> dict[str, int]:
    table = output.split("Job stats:")[1].split("total")[0]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^([\w-]+)\s+(\d+)$", table, re.M)}


@pytest.mark.slow
def test_dag_of_the_full_configuration() -> None:
    """100 seeds x 24 (scenario, setting) pairs in blocks of 100, traces in blocks of 10."""
    run = snakemake("--dry-run", "--forceall")
    assert run.returncode == 0, run.stderr
    counts = job_counts(run.stdout)
    config = full_config()
    pairs = sum(len(s["settings"]) for s in config["scenarios"].values())
    trace_batch = config["batch_size"]["traces"]
    trace_blocks = sum(len(t["settings"]) * len({seed // trace_batch for seed in t["seeds"]}) for t in config["traces"].values())
    assert counts["simulate"] == pairs * config["seeds"]["count"] // config["batch_size"]["grid"] == 24
    assert counts["trace"] == trace_blocks == 12
    assert counts["table"] == 6 and counts["summary_table"] == len(config["scenarios"])
    assert counts["fig04"] == 1 and counts["cost_compute_figure"] == 3 and counts["trace_figure"] == 6
    for rule in ("aggregate", "claims", "compare", "report_index"):
        assert counts[rule] >= 1


@pytest.mark.slow
def test_one_seed_is_addressable_and_reruns_only_its_block() -> None:
    """Asking for one seed's file schedules exactly its block (all 100 seeds of its setting in the
    full configuration), with the simulation code as input."""
    run = snakemake("--dry-run", "--forceall", "results/runs/nav-fixed/Adapt1/seed0037.json")
    assert run.returncode == 0, run.stderr
    counts = job_counts(run.stdout)
    assert counts == {"simulate": 1}
    outputs = re.search(r"rule simulate:.*?output: ([^\n]+)", run.stdout, re.S).group(1).split(", ")
    assert outputs == [f"results/runs/nav-fixed/Adapt1/seed{k:04d}.json" for k in range(100)]
    inputs = re.search(r"rule simulate:.*?input: ([^\n]+)", run.stdout, re.S).group(1).split(", ")
    assert str(ROOT / "arhc/sim/planner/planning.py") in inputs  # repository files by absolute path (outputs go to output_dir)
    assert not [path for path in inputs if "/arhc/report/" in path]  # a simulation never depends on how it is judged


@pytest.mark.slow
def test_a_figure_is_a_target_of_its_own() -> None:
    """A figure's own job reads aggregates, not simulations, and figure code only feeds figures."""
    run = snakemake("--dry-run", "--forceall", "report/figures/fig06.png")
    assert run.returncode == 0, run.stderr
    block = re.search(r"rule cost_compute_figure:.*?input: ([^\n]+)", run.stdout, re.S).group(1)
    assert "report/data/nav-fixed/legs.csv" in block and "results/runs" not in block
    assert "arhc/report/figures/cost_compute.py" in block


@pytest.mark.slow
def test_every_reading_has_jobs_and_one_reading_seed_reruns_alone() -> None:
    """`snakemake -n` plans every reading of the config; naming one reading's seed plans its block only
    (every setting of the scenario, on the block's seeds)."""
    config = full_config()
    run = snakemake("--dry-run", "--forceall", "readings")
    assert run.returncode == 0, run.stderr
    # the section and the default's shared claims are no readings
    planned = set(re.findall(r"results/readings/([a-z0-9-]+)/", run.stdout)) - {"report", "default"}
    alternatives = {name for spec in config["readings"]["quantities"].values() for name in spec["alternatives"]}
    assert planned == alternatives
    one = snakemake("--dry-run", "--forceall", "results/readings/range-gauss5/nav-info/Adapt2/seed0003.json")
    assert one.returncode == 0, one.stderr
    assert job_counts(one.stdout) == {"simulate_reading_nav_info": 1}  # its block, every setting
    outputs = re.search(r"rule simulate_reading_nav_info:.*?output: ([^\n]+)", one.stdout, re.S).group(1).split(", ")
    settings = config["scenarios"]["nav-info"]["settings"]
    assert outputs == [f"results/readings/range-gauss5/nav-info/{s}/seed000{k}.json" for s in settings for k in range(10)]


def test_the_committed_copies_hold_the_configured_grid() -> None:
    """Every committed aggregate under report/data holds exactly the (setting, seed) runs the
    config asks for: a fresh clone treats these copies as up to date (keep.smk), so a copy made
    under another grid would be read as this one's (or stop the run), never rebuilt.  Checked by
    the readers' own grid check (checked_files.read_legs under expect_config)."""
    from arhc.report.checked_files import expect_config, expected_grid, read_legs
    from arhc.report.readings_config import readings_of

    config = full_config()
    configured = {f"report/data/{scenario}/legs.csv" for scenario in config["scenarios"]} | {
        f"report/data/readings/{reading.name}/{scenario}/legs.csv"
        for reading in readings_of(config["readings"]).values()
        for scenario in reading.scenarios
    }
    committed = {str(path.relative_to(ROOT)) for path in (ROOT / "report/data").glob("**/legs.csv")}
    assert committed == configured, f"committed, of no configured grid: {sorted(committed - configured)}; missing: {sorted(configured - committed)}"
    expect_config(config)
    try:
        for path in sorted(configured):
            frame = read_legs(ROOT / path)  # raises naming the file: runs outside the grid, or missing
            _, settings, seeds = expected_grid(ROOT / path)
            assert set(frame["setting"]) == set(settings), f"{path}: settings {sorted(set(frame['setting']))}, configured {settings}"
            assert set(frame["seed"]) == set(seeds), f"{path}: seeds differ from the configured {seeds}"
    finally:
        expect_config({})


@pytest.mark.slow
@pytest.mark.parametrize(
    "target",
    [["report/index.md"], ["report/figures/fig06.png"], ["report/figures/fig05.png"], ["report/figures/fig04.png"],
     ["report/tables/table2.md"], ["report/tables/summary-nav-fixed.md"], ["--report", "x.html"]],
)  # fmt: skip
def test_a_fresh_clone_plans_nothing_and_changes_no_committed_file(tmp_path: Path, target: list[str]) -> None:
    """On a fresh clone (no results/, no metadata, checkout times) a committed product is up to date:
    no job of any kind is planned (so none of the simulating rules, simulate, trace, simulate_reading_*,
    closest_reading), and the tracked files stay as committed."""
    clone = tmp_path / "clone"
    subprocess.run(["git", "clone", "--quiet", str(ROOT), str(clone)], check=True, timeout=120)
    run = subprocess.run([SNAKEMAKE, "--dry-run", *target], capture_output=True, text=True, timeout=300, cwd=clone)
    assert run.returncode == 0, run.stdout + run.stderr
    planned = job_counts(run.stdout) if "Job stats:" in run.stdout else {}
    assert planned == {}, planned
    if target[0] != "--report":
        assert "Nothing to be done" in run.stdout
    status = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True, cwd=clone)
    assert status.stdout == ""


@pytest.fixture(scope="module")
def completed_clone(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A clone in which the quick configuration has run: every output exists and is newer than the code.

    The outputs are empty files (a dry run only compares times), all of one time; every tracked
    file is 10 s older.
    """
    clone = tmp_path_factory.mktemp("completed") / "clone"
    subprocess.run(["git", "clone", "--quiet", str(ROOT), str(clone)], check=True, timeout=120)
    summary = subprocess.run([SNAKEMAKE, "--summary", "--configfile", "config/ci.yaml"], capture_output=True, text=True,
                             timeout=300, cwd=clone, check=True).stdout  # fmt: skip
    outputs = [line.split("\t")[0] for line in summary.splitlines()[1:] if line.strip()]
    workdir = clone / yaml.safe_load((clone / "config/ci.yaml").read_text())["output_dir"]
    now = time.time()
    for output in outputs:
        (workdir / output).parent.mkdir(parents=True, exist_ok=True)
        (workdir / output).touch()
        os.utime(workdir / output, (now, now))
    tracked = subprocess.run(["git", "ls-files"], capture_output=True, text=True, cwd=clone, check=True).stdout.split()
    for path in tracked:
        os.utime(clone / path, (now - 10, now - 10))
    return clone


def planned_after_touching(clone: Path, path: str, *targets: str) -> dict[str, int]:
    """Jobs a dry run plans once ``path`` is touched; its time is put back afterwards."""
    file = clone / path
    before = file.stat().st_mtime
    file.touch()
    try:
        run = subprocess.run([SNAKEMAKE, "--dry-run", *targets, "--configfile", "config/ci.yaml"], capture_output=True,
                             text=True, timeout=300, cwd=clone)  # fmt: skip
        assert run.returncode == 0, run.stdout + run.stderr
        return job_counts(run.stdout) if "Job stats:" in run.stdout else {}
    finally:
        os.utime(file, (before, before))


@pytest.mark.slow
def test_a_completed_run_plans_nothing_and_touching_the_cli_changes_that_not(completed_clone: Path) -> None:
    assert planned_after_touching(completed_clone, "README.md") == {}
    assert planned_after_touching(completed_clone, "arhc/cli.py") == {}  # no rule's script runs the CLI


@pytest.mark.slow
def test_touching_a_figure_module_plans_only_that_figure(completed_clone: Path) -> None:
    # the target rule `figures` (no job of its own) is listed beside the one figure job
    assert planned_after_touching(completed_clone, "arhc/report/figures/fig05.py", "figures") == {"trace_figure": 1, "figures": 1}
    assert planned_after_touching(completed_clone, "arhc/report/figures/cost_compute.py", "figures") == {
        "cost_compute_figure": 3, "figures": 1}


@pytest.mark.slow
def test_touching_the_slam_plans_every_simulation(completed_clone: Path) -> None:
    planned = planned_after_touching(completed_clone, "arhc/sim/slam.py")
    run = subprocess.run([SNAKEMAKE, "--dry-run", "--forceall", "--configfile", "config/ci.yaml"], capture_output=True,
                         text=True, timeout=300, cwd=completed_clone)  # fmt: skip
    every = job_counts(run.stdout)
    simulating = {rule for rule in every if rule in ("simulate", "trace", "closest_reading") or rule.startswith("simulate_reading_")}
    assert {"simulate", "trace"} <= simulating and any(rule.startswith("simulate_reading_") for rule in simulating)
    assert {rule: planned.get(rule) for rule in simulating} == {rule: every[rule] for rule in simulating}
    assert "bearings_only_example" not in planned  # Fig. 4's example does not use the SLAM


PARSE_ONLY = """
import atexit, sys
from snakemake.cli import main
before = set(sys.modules)  # Snakemake itself loads numpy (through its ILP scheduler's libraries)
def report():
    added = set(sys.modules) - before
    print("NUMERICAL", sorted({m.split(".")[0] for m in added} & set(sys.argv[1].split(","))))
    print("ARHC", sorted(m for m in added if m.startswith("arhc")))
atexit.register(report)
main(sys.argv[2:])
"""
NUMERICAL = ("numpy", "scipy", "numba", "llvmlite", "pandas", "matplotlib", "cvxpy", "clarabel", "filterpy", "threadpoolctl")


@pytest.mark.slow
def test_parsing_the_workflow_loads_no_numerical_library(tmp_path) -> None:
    # an empty output folder: where a run left Snakemake's metadata, Snakemake itself imports
    # pandas to compare the jobs' params (a second `bash scripts/test.sh` failed here)
    run = subprocess.run(
        [sys.executable, "-c", PARSE_ONLY, ",".join(NUMERICAL), "--dry-run", "--configfile", "config/ci.yaml",
         "--config", f"output_dir={tmp_path}"],
        capture_output=True, text=True, timeout=300, cwd=ROOT,
    )  # fmt: skip
    assert run.returncode == 0, run.stdout + run.stderr
    lines = dict(line.split(" ", 1) for line in run.stdout.splitlines() if line.startswith(("NUMERICAL ", "ARHC ")))
    assert lines["NUMERICAL"] == "[]"
    loaded = set(ast.literal_eval(lines["ARHC"]))
    assert not {m for m in loaded if m.startswith("arhc.sim.") and m != "arhc.sim.validate"}, loaded
    assert "arhc.report.paper_readings" not in loaded and "arhc.report.claims" not in loaded

# Grid of the pipeline: scenario x setting x seed, from the (schema-validated) config.
#
# A seed's result lives at results/runs/{scenario}/{setting}/seed{NNNN}.json (four digits).
# One simulation job computes one block of consecutive seeds (`batch_size`: 1, 10 or 100 per kind
# of job).  The block wildcard is the seeds' common leading digits: in blocks of 10, "003" ->
# seeds 0030-0039, and the job's outputs are seed0030.json ... seed0039.json, so every seed stays
# addressable, and deleting one seed's file re-runs exactly its block and what depends on it.

import re
from pathlib import Path

from arhc.import_graph import closure
from arhc.report import manifest


def cancel_scheduler_timers():
    """Cancel the pending `threading.Timer`s of Snakemake's scheduler (see the Snakefile)."""
    import threading

    for thread in threading.enumerate():
        if isinstance(thread, threading.Timer):
            thread.cancel()


def repo(path):
    """A file of the repository (code, paper values), by absolute path: outputs go to `output_dir`."""
    return str(Path(workflow.basedir) / path)


SEED_DIGITS = 4


class SeedBlocks:
    """Simulation jobs of `size` (1, 10 or 100) consecutive seeds, named by their leading digits."""

    def __init__(self, kind):
        self.kind = kind
        self.size = config["batch_size"][kind]
        self.digits = SEED_DIGITS - {1: 0, 10: 1, 100: 2}[self.size]
        slot_digits = SEED_DIGITS - self.digits
        self.slots = [f"{slot:0{slot_digits}d}" if slot_digits else "" for slot in range(self.size)]
        self.wildcard = rf"\d{{{self.digits}}}"  # constraint of the `block` wildcard

    def outputs(self, pattern):
        """The files of one block job: `pattern` with `{seed}` -> `{block}<slot>`."""
        return [pattern.replace("{seed}", f"{{block}}{slot}") for slot in self.slots]

    def seeds(self, block):
        """Seed numbers of one block."""
        first = int(block) * self.size
        return list(range(first, first + self.size))

    def of(self, seeds):
        """Block wildcards of the jobs that simulate `seeds`."""
        return sorted({seed_name(seed)[: self.digits] for seed in seeds})

    def check(self, key, first, count):
        """Seeds `first .. first + count - 1` (config `key`) fill whole jobs."""
        if first % self.size or count % self.size:
            raise ValueError(
                f"config {key}: first ({first}) and count ({count}) must be multiples of "
                f"batch_size.{self.kind} ({self.size}); a simulation job runs one block of {self.size} consecutive seeds"
            )


GRID_BLOCKS, READING_BLOCKS, TRACE_BLOCKS = (SeedBlocks(kind) for kind in ("grid", "readings", "traces"))

SCENARIOS = list(config["scenarios"])

#: Snakemake `priority` of a scenario's simulation jobs: the longest start first, so that both
#: cores stay busy to the end (longest processing time first).  CPU seconds per seed in the
#: committed run: exploration 0.4, navigation 0.2-0.3, standoff 0.25, intercept 0.04; a main-grid
#: job runs 100 seeds (20-40 s), above a reading's (10 seeds of each setting; its priority is its
#: number of settings, at most 6).
SIMULATION_PRIORITY = {"exploration": 9, "intercept": 7}  # every other scenario: 8


def simulation_priority(wildcards):
    return SIMULATION_PRIORITY.get(wildcards.scenario, 8)


#: Software of every rule (see the file; the default profile runs in the project's venv).
CONDA_ENV = "../envs/arhc.yaml"

RUN = "results/runs/{scenario}/{setting}/seed{seed}.json"
#: Figure 4's data: the bearings-only example and its closest-approach times (rule bearings_only_example).
FIG04_DATA = "results/fig04.csv"
FIG04_CAP_TIMES = "results/fig04_cap.json"
TRACE = "results/traces/{scenario}/{setting}/seed{seed}.npz"
TRACE_RESULT = "results/traces/{scenario}/{setting}/seed{seed}.json"
# Committed copies (workflow/rules/keep.smk): figures, claims and the re-run check read these, so a
# fresh clone redraws and re-checks without re-simulating.
KEPT_TRACE = "report/data/traces/{scenario}/{setting}/seed{seed}.npz"
KEPT_TRACE_RESULT = "report/data/traces/{scenario}/{setting}/seed{seed}.json"
KEPT_RUN = "report/data/runs/{scenario}/{setting}/seed{seed}.json"
KEPT_PATTERNS = (KEPT_TRACE, KEPT_TRACE_RESULT, KEPT_RUN)


def one_of(names):
    """Wildcard constraint matching exactly one of `names`."""
    return "|".join(re.escape(name) for name in names)


wildcard_constraints:
    scenario=one_of(SCENARIOS),
    setting=r"[A-Za-z][A-Za-z0-9]*",
    seed=rf"\d{{{SEED_DIGITS}}}",


def seed_name(seed):
    return f"{seed:0{SEED_DIGITS}d}"


def scenario_seeds(scenario):
    """Seed numbers of one scenario (its own `seeds` or the global ones)."""
    seeds = config["scenarios"][scenario].get("seeds", config["seeds"])
    return list(range(seeds["first"], seeds["first"] + seeds["count"]))


def settings_of(scenario):
    return config["scenarios"][scenario]["settings"]


def run_files(scenario, seeds=None, pattern=RUN, **fields):
    """Result JSON of every (setting, seed) of one scenario: its own seeds by default; with
    `pattern` (and the pattern's other `fields`, e.g. `reading`) other per-run files."""
    seeds = scenario_seeds(scenario) if seeds is None else seeds
    return [
        pattern.format(scenario=scenario, setting=setting, seed=seed_name(seed), **fields)
        for setting in settings_of(scenario)
        for seed in seeds
    ]


def traced_runs(scenario):
    """Wildcards of the runs `traces` asks for (none when the scenario has no entry)."""
    traced = config["traces"].get(scenario, {"settings": [], "seeds": []})
    return [
        {"scenario": scenario, "setting": setting, "seed": seed_name(seed)}
        for setting in traced["settings"]
        for seed in traced["seeds"]
    ]


def kept_runs(scenario):
    """(source, committed copy) of every file kept of one scenario's traced runs (keep.smk)."""
    pairs = list(zip((TRACE, TRACE_RESULT, RUN), KEPT_PATTERNS, strict=True))
    return [(source.format(**run), copy.format(**run)) for run in traced_runs(scenario) for source, copy in pairs]


def trace_files(scenario, pattern=TRACE):
    """Trace files (or, with `pattern`, other per-run files) of one scenario's traced runs."""
    return [pattern.format(**run) for run in traced_runs(scenario)]


def aggregate_files(scenarios, name="legs.csv"):
    return [f"report/data/{scenario}/{name}" for scenario in scenarios if scenario in SCENARIOS]


def _check_config():
    """Checks the JSON schema cannot express; each error names the offending key."""
    for scenario in SCENARIOS:
        key = f"scenarios.{scenario}.seeds" if "seeds" in config["scenarios"][scenario] else "seeds"
        seeds = config["scenarios"][scenario].get("seeds", config["seeds"])
        GRID_BLOCKS.check(key, seeds["first"], seeds["count"])
        if seeds["first"] + seeds["count"] > 10**SEED_DIGITS:
            raise ValueError(
                f"config {key}: seeds must stay below {10**SEED_DIGITS} (file names have {SEED_DIGITS} digits)"
            )
    for scenario, traced in config["traces"].items():
        if scenario not in SCENARIOS:
            raise ValueError(f"config traces.{scenario}: scenario {scenario!r} is not in `scenarios`")
        for setting in traced["settings"]:
            if setting not in settings_of(scenario):
                raise ValueError(
                    f"config traces.{scenario}.settings: {setting!r} is not a setting of scenarios.{scenario}"
                )
        for seed in traced["seeds"]:
            if seed not in scenario_seeds(scenario):
                raise ValueError(f"config traces.{scenario}.seeds: seed {seed} is not simulated for {scenario!r}")
    for figure, spec in TRACE_FIGURES.items():
        scenario = spec.scenario
        if scenario not in SCENARIOS:
            continue
        run = config["figures"][figure]
        traced = config["traces"].get(scenario)
        settings = [run["setting"]] if "setting" in run else settings_of(scenario)
        if traced is None or run["seed"] not in traced["seeds"] or not set(settings) <= set(traced["settings"]):
            raise ValueError(
                f"config figures.{figure}: scenario {scenario}, settings {settings}, seed {run['seed']} "
                f"must be listed in traces.{scenario}"
            )
    PARAMETER_CHECKS.extend(
        (f"config scenarios.{scenario}.params", scenario, config["scenarios"][scenario]["params"])
        for scenario in SCENARIOS
    )


#: (where in the config, scenario, overrides) of every set of parameter overrides, checked
#: together in one child process after the readings' (arhc/sim/validate.py): resolving them
#: loads the numerical stack, which parsing the workflow does not.
PARAMETER_CHECKS = []


#: Figures drawn from traced runs (Figs. 5, 9-13) and from aggregates (Figs. 6-8), by id.
TRACE_FIGURES = manifest.figures_of_kind("trace")
COST_COMPUTE_FIGURES = manifest.figures_of_kind("cost_compute")

try:
    _check_config()
except ValueError as error:
    config_check.refuse(error)  # one line, no traceback (Snakefile)


#: Tables and figures (ids, the paper's order) whose scenarios are all configured.
TABLES = [table for table, spec in manifest.TABLES.items() if set(spec.scenarios) <= set(SCENARIOS)]
FIGURES = [figure for figure, spec in manifest.FIGURES.items() if spec.scenario in (None, *SCENARIOS)]


def table_scenarios(wildcards):
    """The scenarios one table is built from (`table` wildcard)."""
    return list(manifest.TABLES[wildcards.table].scenarios)


def table_inputs(wildcards):
    needs = table_scenarios(wildcards)
    return {
        "legs": [f"report/data/{scenario}/legs.csv" for scenario in needs],
        "timing": [f"report/data/{scenario}/timing.csv" for scenario in needs],
        "params": [f"report/data/{scenario}/params.json" for scenario in needs],
        "paper": repo(config["paper_values"]),
    }


def traced_run(figure, pattern=KEPT_TRACE):
    """Trace file(s) drawn by a trace figure: its configured setting, or every setting."""
    run = config["figures"][figure]
    scenario = TRACE_FIGURES[figure].scenario
    if scenario not in SCENARIOS:
        return []
    settings = [run["setting"]] if "setting" in run else settings_of(scenario)
    return [pattern.format(scenario=scenario, setting=setting, seed=seed_name(run["seed"])) for setting in settings]


def figure_options(figure):
    """Plot options of a trace figure (everything in its config entry but the run's identity)."""
    return {key: value for key, value in config["figures"][figure].items() if key not in ("setting", "seed")}


def figure_report(figure):
    """Subcategory and label of one figure in the HTML report.

    One label: in a subcategory of two figures Snakemake's report takes a second label whose two
    values occur once each for a toggle between them, and then cannot open either figure
    (abstract_results.js: "Cannot read properties of undefined (reading 'mime_type')").
    """
    spec = manifest.FIGURES[figure]
    scenario = spec.scenario or "bearings-only example"
    return {"subcategory": scenario, "labels": {"figure": spec.heading}}


#: Every trace re-run and the batch result of the same (scenario, setting, seed).
RERUNS = [
    (KEPT_TRACE_RESULT.format(**run), KEPT_RUN.format(**run)) for scenario in SCENARIOS for run in traced_runs(scenario)
]


def benchmark_files():
    """Benchmark file of every job behind the report (for its job-time accounting)."""
    files = [
        f"results/benchmarks/simulate/{scenario}/{setting}/block{block}.tsv"
        for scenario in SCENARIOS
        for setting in settings_of(scenario)
        for block in GRID_BLOCKS.of(scenario_seeds(scenario))
    ]
    files += [
        f"results/benchmarks/trace/{scenario}/{setting}/block{block}.tsv"
        for scenario, traced in config["traces"].items()
        for setting in traced["settings"]
        for block in TRACE_BLOCKS.of(traced["seeds"])
    ]
    files += [f"results/benchmarks/aggregate/{scenario}.tsv" for scenario in SCENARIOS]
    files += [f"results/benchmarks/tables/{table}.tsv" for table in TABLES]
    files += [f"results/benchmarks/tables/summary-{scenario}.tsv" for scenario in SCENARIOS]
    files += [f"results/benchmarks/figures/{figure}.tsv" for figure in FIGURES]
    files += ["results/benchmarks/bearings_only_example.tsv"]
    files += [
        f"results/benchmarks/readings/{reading}/{scenario}/block{block}.tsv"
        for reading in READINGS
        for scenario in READINGS[reading].scenarios
        for block in READING_BLOCKS.of(READINGS[reading].seeds)
    ]
    files += [f"results/benchmarks/readings/{reading}/claims.tsv" for reading in READINGS]
    spans = sorted({readings_module.seed_span(reading.seeds) for reading in READINGS.values()})
    files += [f"results/benchmarks/readings/default/seeds{span}.tsv" for span in spans]
    return files + ["results/benchmarks/compare.tsv", "results/benchmarks/claims.tsv"]


# Code inputs: a job re-runs when the `arhc` code behind its output changes (Snakemake's own
# `code` trigger only sees the rule's script).  Derived, never listed: the modules the rule's
# script runs, i.e. the static import closure of the script over the package
# (arhc/import_graph.py, standard library only), plus arhc/numerics.py, which sets every job's
# numerical environment.  A simulation therefore depends on `arhc/sim` and the base modules it
# imports, never on `arhc/report` or `arhc/cli.py`; a figure on its own module.
def code(script, *modules):
    """Source files the rule's `script` (in workflow/scripts) runs, with `modules` it imports by a
    computed name (workflow/scripts/figure.py), e.g. code("figure.py", "arhc.report.figures.fig05")."""
    files = closure([repo(f"workflow/scripts/{script}")], modules) + [repo("arhc/numerics.py")]
    return list(dict.fromkeys(files))


#: Every file the pipeline makes (inputs of `all`, see the Snakefile).
ALL_PRODUCTS = [
    *[f"results/params/{scenario}.yaml" for scenario in SCENARIOS],
    *[path for scenario in SCENARIOS for path in run_files(scenario)],
    *[path for scenario in SCENARIOS for pattern in (TRACE, TRACE_RESULT) for path in trace_files(scenario, pattern)],
    *[path for scenario in SCENARIOS for pattern in KEPT_PATTERNS for path in trace_files(scenario, pattern)],
    *[f"report/data/{scenario}/{name}" for scenario in SCENARIOS for name in ("legs.csv", "timing.csv", "params.json")],
    # the aggregates themselves too, not only their kept copies: after an aggregate failed on a
    # damaged result, the next run tries it again (and names the file again) instead of building
    # from the kept copy of an earlier run
    *[
        f"results/aggregate/{scenario}/{name}"
        for scenario in SCENARIOS
        for name in ("legs.csv", "timing.csv", "params.json")
    ],
    *[
        f"report/tables/{table}{timing}.{ext}"
        for table in TABLES
        for timing in ("", "-timing")
        for ext in ("csv", "md")
    ],
    *[f"report/tables/summary-{scenario}.{ext}" for scenario in SCENARIOS for ext in ("csv", "md")],
    *[f"report/tables/summary-{scenario}-timing.{ext}" for scenario in SCENARIOS for ext in ("csv", "md")],
    *[f"report/figures/{figure}.png" for figure in FIGURES],
    FIG04_DATA,
    FIG04_CAP_TIMES,
    "report/data/claims.csv",
    "report/data/claims-timing.csv",
    "report/data/compare/cells.csv",
    "report/data/compare/cells-timing.csv",
    "report/data/compare/reruns.csv",
    "report/workflow.rst",
    "report/html/claims.html",
    "report/html/deviations.html",
    *[f"report/html/{table}.html" for table in TABLES],
]


# -- readings (config `readings`, arhc/report/paper_readings.py) -------------------------------------------
from arhc.report import readings_config as readings_module

READINGS = readings_module.readings_of(config["readings"])
#: Every seed a reading flies: the main grid's legs on them are the default's side (arhc/report/closed_loop.py).
READING_SEEDS = sorted({seed for reading in READINGS.values() for seed in reading.seeds})
#: Scenarios whose claims read traces: their reading runs write a trace for every seed.
TRACED_READING_SCENARIOS = ("intercept", "standoff")
READING_RUN = "results/readings/{reading}/{scenario}/{setting}/seed{seed}.json"
READING_TRACE = "results/readings/{reading}/{scenario}/{setting}/seed{seed}.npz"


def reading_job(scenario):
    """Outputs and parameters of one (reading, block) job of `scenario`: every setting of it.

    A reading job runs all settings of its scenario on its block of seeds, so that the Python and
    numba start-up (~2 s) is paid once per block, not once per setting (6x fewer jobs).  Every
    (setting, seed) still has its own file, and naming one re-runs its block.
    """
    patterns = {"runs": READING_RUN} | ({"traces": READING_TRACE} if scenario in TRACED_READING_SCENARIOS else {})
    outputs = {
        kind: [
            path
            for setting in settings_of(scenario)
            for path in READING_BLOCKS.outputs(pattern.replace("{scenario}", scenario).replace("{setting}", setting))
        ]
        for kind, pattern in patterns.items()
    }
    return outputs, {
        "scenario": scenario,
        "settings": settings_of(scenario),
        "overrides": lambda wildcards: readings_module.reading_params(
            config["scenarios"][scenario]["params"], READINGS[wildcards.reading], scenario
        ),
        "seeds": lambda wildcards: READING_BLOCKS.seeds(wildcards.block),
    }


def reading_runs(reading, scenario, pattern=READING_RUN):
    """Result JSON (or, with `pattern`, trace) of every (setting, seed) of one reading's scenario."""
    return run_files(scenario, READINGS[reading].seeds, pattern, reading=reading)


def reading_aggregates(reading, name="legs.csv"):
    return [f"report/data/readings/{reading}/{scenario}/{name}" for scenario in READINGS[reading].scenarios]


def reading_traces(reading, pattern=READING_TRACE):
    return [
        path
        for scenario in READINGS[reading].scenarios
        if scenario in TRACED_READING_SCENARIOS
        for path in reading_runs(reading, scenario, pattern)
    ]


def _check_readings():
    """Readings of configured scenarios, seed blocks as the main grid's, overrides valid."""
    for name, reading in READINGS.items():
        where = f"config readings.quantities.{reading.quantity}"
        seeds = reading.seeds
        READING_BLOCKS.check(f"readings.quantities.{reading.quantity}.seeds", seeds[0], len(seeds))
        for scenario in reading.scenarios:
            if scenario not in SCENARIOS:
                raise ValueError(f"{where}.scenarios: {scenario!r} is not in `scenarios`")
            if not set(seeds) <= set(scenario_seeds(scenario)):
                raise ValueError(
                    f"{where}.seeds: the reading's seeds must be seeds of the main grid of {scenario!r} (paired)"
                )
            try:
                overrides = readings_module.reading_params(config["scenarios"][scenario]["params"], reading, scenario)
            except ValueError as error:
                raise ValueError(f"{where}.alternatives.{name}: {error}") from None
            PARAMETER_CHECKS.append((f"{where}.alternatives.{name}", scenario, overrides))
    beside = config["figures"].get("reading_beside")
    if beside is not None and beside not in READINGS:
        raise ValueError(
            f"config figures.reading_beside: {beside!r} is not a reading; choose one of {sorted(READINGS)}"
        )


try:
    _check_readings()
except ValueError as error:
    config_check.refuse(error)


def _check_parameters():
    """Every scenario's and reading's overrides resolve (in a child process, arhc/sim/validate.py)."""
    from arhc.sim.validate import problems_in_child

    for where, error in problems_in_child(PARAMETER_CHECKS):
        raise ValueError(f"{where}: {error}")


_check_parameters()


def reading_beside(scenario):
    """Legs of the reading Figs. 6-8 draw beside the default (`figures.reading_beside`), if it affects `scenario`."""
    name = config["figures"].get("reading_beside")
    if name is None or scenario not in READINGS[name].scenarios:
        return []
    return [f"report/data/readings/{name}/{scenario}/legs.csv"]


#: A scenario that is another plus the information cost (Table 4 compares the two): Fig. 8 says
#: how far its legs are from the same seeds' legs without it.
WITHOUT_INFORMATION_COST = {"nav-info": "nav-mahalanobis"}


def without_info_legs(scenario, reading=False):
    """Legs of the scenario that is `scenario` without its information cost (default, or under `reading_beside`)."""
    twin = WITHOUT_INFORMATION_COST.get(scenario)
    if twin is None or twin not in SCENARIOS:
        return []
    return reading_beside(twin) if reading else aggregate_files([twin])


def figure_caption(figure):
    """A figure's caption: the manifest's, then its n and its reading (from the configuration)."""
    spec = manifest.FIGURES[figure]
    if spec.scenario is None:
        return f"{spec.caption} A computed example (no simulated seeds)."
    if figure in TRACE_FIGURES:
        run = config["figures"][figure]
        which = f"{run['setting']}, " if "setting" in run else "every setting, "
        return f"{spec.caption} One traced run (n = 1): {spec.scenario} {which}seed {run['seed']}, the default reading."
    seeds = len(scenario_seeds(spec.scenario))
    out = f"{spec.caption} Upper row: the default reading, n = {seeds} seeds per setting."
    if reading_beside(spec.scenario):
        reading = READINGS[config["figures"]["reading_beside"]]
        changed = ", ".join(f"{key} = {value}" for key, value in reading.params.items())
        out += (
            f" Lower row: the reading {reading.name} of the {reading.quantity} ({changed}), n = {len(reading.seeds)} "
            "seeds per setting (the first seeds of the upper row)."
        )
    return out


#: Every file the readings add (inputs of `all`).
READING_PRODUCTS = [
    *[
        path
        for reading in READINGS
        for scenario in READINGS[reading].scenarios
        for path in reading_runs(reading, scenario)
    ],
    *[path for reading in READINGS for path in reading_traces(reading)],
    *[
        path
        for reading in READINGS
        for name in ("legs.csv", "timing.csv", "params.json")
        for path in reading_aggregates(reading, name)
    ],
    *[
        path.replace("report/data/", "results/aggregate/", 1)
        for reading in READINGS
        for name in ("legs.csv", "timing.csv", "params.json")
        for path in reading_aggregates(reading, name)
    ],
    "report/readings.md",
    # the CPU-second cells under every reading: timing only (paper_readings.timing_markdown)
    "report/readings-timing.md",
    "report/data/readings/cells-timing.csv",
]

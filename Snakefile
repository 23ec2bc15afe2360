# Reproduction pipeline of Frew, Langelaan & Joo, "Adaptive Planning Horizon Based on Information
# Velocity for Vision-Based Navigation" (Sec. V: Tables 1-6, Figures 4-13).
#
#     snakemake                          # full (config/config.yaml)
#     snakemake --configfile config/ci.yaml   # quick check
#     snakemake check                    # compare with the paper
#
# Targets and keys: config/README.md.  The rules are in workflow/rules/*.smk, the thin scripts in
# workflow/scripts/, all computation in the `arhc` package.


import logging
import os

from snakemake.utils import min_version, validate

min_version("9.0")


# by absolute path: a SLURM job step re-parses this file from inside `output_dir`
configfile: os.path.join(workflow.basedir, "config/config.yaml")


# The closest reading found by `snakemake closest_reading` (docs/readings.md#the-closest-reading):
# a `readings` quantity of its own, run beside the others, once the search has written it.
if os.path.exists(os.path.join(workflow.basedir, "config/closest_reading.yaml")):

    configfile: os.path.join(workflow.basedir, "config/closest_reading.yaml")


validate(config, "workflow/schemas/config.schema.yaml")

# Jobs already fill the cores: one BLAS/OpenMP/numba thread each (docs/design.md#seed-blocks-code-inputs-and-threads),
# and the same kernels on every machine (arhc/numerics.py).  Jobs inherit the environment of
# this process, also when re-parsed on a cluster node.
from arhc import numerics

numerics.apply()
# Jobs import `arhc` from this checkout, also in a conda environment (workflow/envs/arhc.yaml);
# an existing (optional, hence not an `envvars:` requirement) search path is kept after it.
_search_path = "PYTHONPATH"
os.environ[_search_path] = os.pathsep.join(filter(None, [workflow.basedir, os.environ.get(_search_path)]))


# Console: an estimate of the time left under each "N of M steps done" line (arhc/report/progress.py).
from arhc.report.progress import TimeLeft

_snakemake_logger = logging.getLogger("snakemake.logging")
if not any(isinstance(handler, TimeLeft) for handler in _snakemake_logger.handlers):
    _snakemake_logger.addHandler(TimeLeft())


# Every output goes below `output_dir`; inputs from the repository (code, paper values) are
# named by absolute path (`repo()` in common.smk).
workdir: os.path.join(workflow.basedir, config["output_dir"])


# Front page of `snakemake --report report/report.html`: generated from the results by rule
# report_description (report.smk), so the HTML report carries the claims and the tables beside the paper.
report: os.path.join(config["output_dir"], "report/workflow.rst")


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/aggregate.smk"
include: "workflow/rules/keep.smk"
include: "workflow/rules/tables.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/check.smk"
include: "workflow/rules/readings.smk"
include: "workflow/rules/report.smk"


# Snakemake (9.27) arms a non-daemon timer of one rate-limit window at every scheduler wake-up
# (snakemake/snakemake#3744), and the finished process waits for the last of them: up to 30 s
# per call of scripts/reproduce.sh.  Once the workflow has ended they have nothing to wake.
onsuccess:
    cancel_scheduler_timers()


onerror:
    cancel_scheduler_timers()


# Every product is a direct input here, not only the report: Snakemake (>= 7.7) does not re-create
# a deleted intermediate file while its consumers are up to date, but it does re-create a missing
# input of the target rule and then re-runs what depends on it.  So deleting one seed's JSON (or
# a figure, a table...) and running `snakemake` again re-creates it and rebuilds what uses it.
rule all:
    default_target: True
    input:
        "report/index.md",
        ALL_PRODUCTS,
        READING_PRODUCTS,


rule grid:
    """The paper's tables, figures and claims from the 100-seed main grid, before the readings
    (scripts/reproduce.sh runs it first; Figs. 6-8 also draw `figures.reading_beside`)."""
    input:
        ALL_PRODUCTS,

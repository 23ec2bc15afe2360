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

from snakemake.utils import min_version

min_version("9.0")


# Every check of the configuration runs here, while parsing, before `workdir:` creates
# `output_dir`: a refused configuration prints one line naming the file or key (SystemExit: no
# traceback) and writes nothing (arhc/config.py).
from arhc import config as config_check

_FULL_CONFIG = os.path.join(workflow.basedir, "config/config.yaml")
_CLOSEST_READING = os.path.join(workflow.basedir, "config/closest_reading.yaml")
#: The full configuration: config.yaml and, once `snakemake closest_reading` wrote it, its reading.
_DEFAULT_CONFIGS = [_FULL_CONFIG] + ([_CLOSEST_READING] if os.path.exists(_CLOSEST_READING) else [])


try:
    config_check.check_files(_DEFAULT_CONFIGS, overlays=workflow.overwrite_configfiles)
except config_check.ConfigError as error:
    config_check.refuse(error)


# by absolute path: a SLURM job step re-parses this file from inside `output_dir`
configfile: _FULL_CONFIG


# The closest reading found by `snakemake closest_reading` (docs/readings.md#the-closest-reading):
# a `readings` quantity of its own, run beside the others, once the search has written it.
if _CLOSEST_READING in _DEFAULT_CONFIGS:

    configfile: _CLOSEST_READING


try:
    config_check.check_schema(config, os.path.join(workflow.basedir, "workflow/schemas/config.schema.yaml"))
    config_check.check_files(
        [os.path.join(workflow.basedir, config[key]) for key in ("paper_values", "tolerances", "regression_bands")]
    )
except config_check.ConfigError as error:
    config_check.refuse(error)


# Jobs already fill the cores: one BLAS/OpenMP/numba thread each (docs/design.md#seed-blocks-code-inputs-and-threads),
# and the same kernels on every machine (arhc/numerics.py).  Jobs inherit the environment of
# this process, also when re-parsed on a cluster node.
from arhc import numerics

numerics.apply()
# A fresh clone: its checkout times, in path order, would make committed products look older than
# their scripts; once, unchanged tracked files get one time and report/ one second more, so a
# fresh clone re-makes nothing that is committed (arhc/checkout.py).
from arhc.checkout import order_fresh_checkout

order_fresh_checkout(workflow.basedir)
# Jobs import `arhc` from this checkout, also in a conda environment (workflow/envs/arhc.yaml);
# an existing (optional, hence not an `envvars:` requirement) search path is kept after it.
_search_path = "PYTHONPATH"
os.environ[_search_path] = os.pathsep.join(filter(None, [workflow.basedir, os.environ.get(_search_path)]))


# Console: an estimate of the time left under each "N of M steps done" line (arhc/report/progress.py).
from arhc.report.progress import FailedJobs, TimeLeft

_snakemake_logger = logging.getLogger("snakemake.logging")
if not any(isinstance(handler, TimeLeft) for handler in _snakemake_logger.handlers):
    _snakemake_logger.addHandler(TimeLeft())

# A failed job's rule, wildcards, error and log on the console, also with `quiet: rules`.
if not any(isinstance(handler, FailedJobs) for handler in _snakemake_logger.handlers):
    _snakemake_logger.addHandler(FailedJobs.of(workflow))


# Grid, seed blocks and the checks the schema cannot express (refused like the above).
include: "workflow/rules/common.smk"


try:
    _OUTPUT_FOLDER = config_check.output_folder(
        config["output_dir"], workflow.basedir, full=config_check.is_full(config, _DEFAULT_CONFIGS)
    )
except config_check.ConfigError as error:
    config_check.refuse(error)


# Every output goes below `output_dir`; inputs from the repository (code, paper values) are
# named by absolute path (`repo()` in common.smk).
workdir: _OUTPUT_FOLDER


# Front page of `snakemake --report report/report.html`: generated from the results by rule
# report_description (report.smk), so the HTML report carries the claims and the tables beside the paper.
report: os.path.join(_OUTPUT_FOLDER, "report/workflow.rst")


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
    """The paper's tables, figures and claims from the 100-seed main grid, without re-simulating
    the readings: their claims (the HTML pages) and Figs. 6-8's `figures.reading_beside` come from
    their committed copies.  `snakemake` (scripts/reproduce.sh) builds everything in one call."""
    input:
        ALL_PRODUCTS,

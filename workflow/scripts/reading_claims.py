"""Claims and deviating table cells under one reading and under the default, on the reading's seeds."""

import json
import sys
from pathlib import Path

from arhc.report import aggregate, claims, paper_readings, tolerance
from arhc.report import checked_files

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
checked_files.expect_config(snakemake.config)  # legs frames are checked against the configured grid

inp = snakemake.input
reading = paper_readings.readings_of(snakemake.config["readings"])[snakemake.wildcards.reading]
evidence = claims.Evidence.load(legs=inp.legs, paper=inp.paper, fig04=inp.fig04, fig04_cap=inp.fig04_cap, traces=zip(inp.traces, inp.trace_results, strict=True))
verdicts, cells = paper_readings.evaluate_reading(
    reading,
    evidence,
    params={s: json.loads(Path(p).read_text()) for s, p in zip(snakemake.params.scenarios, inp.params, strict=True)},
    reading_legs={s: aggregate.read_frame(p) for s, p in zip(reading.scenarios, inp.reading_legs, strict=True)},
    reading_params={s: json.loads(Path(p).read_text()) for s, p in zip(reading.scenarios, inp.reading_params, strict=True)},
    reading_traces=claims.load_traced_runs(zip(inp.reading_traces, inp.reading_trace_results, strict=True)),
    tolerances=tolerance.load_tolerances(inp.tolerances, inp.paper),
    boot=aggregate.Bootstrap(**snakemake.params.bootstrap),
    thresholds=snakemake.params.thresholds,
    default_claims=aggregate.read_frame(inp.default_claims),
)
aggregate.write_frame(verdicts, snakemake.output.verdicts)
aggregate.write_frame(cells, snakemake.output.cells)
print(f"{reading.name}: {int((verdicts['default'] != verdicts['reading']).sum())} of {len(verdicts)} claim verdicts changed")

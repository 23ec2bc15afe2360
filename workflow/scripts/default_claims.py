"""The claims of the main grid on one block of seeds: the default's side of every reading on them."""

import sys

from arhc.report import aggregate, claims, paper_readings

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

inp = snakemake.input
first, last = (int(s) for s in snakemake.wildcards.span.split("-"))
evidence = claims.Evidence.load(legs=inp.legs, paper=inp.paper, fig04=inp.fig04, fig04_cap=inp.fig04_cap, traces=zip(inp.traces, inp.trace_results, strict=True))
frame = claims.evaluate(paper_readings.on_seeds(evidence, range(first, last + 1)), aggregate.Bootstrap(**snakemake.params.bootstrap),
                        **snakemake.params.thresholds)
aggregate.write_frame(frame, snakemake.output[0])

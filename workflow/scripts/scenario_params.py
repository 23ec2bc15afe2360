"""Write one scenario's parameter overrides as YAML (the file `arhc run --params` reads).

The overrides were checked against arhc.sim.missions.resolve_params when the workflow was parsed.
"""

import sys

import yaml

from arhc.atomic import write_text

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

header = f"# parameter overrides of scenario {snakemake.wildcards.scenario} (config/config.yaml)\n"
write_text(snakemake.output[0], header + yaml.safe_dump(dict(snakemake.params.overrides), sort_keys=True))

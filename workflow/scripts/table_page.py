"""Write one of Tables 1-6 as a page of Snakemake's HTML report."""

import sys

from arhc.report import html_report
from arhc.atomic import write_text

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

write_text(snakemake.output[0], html_report.table_page(snakemake.input.table))

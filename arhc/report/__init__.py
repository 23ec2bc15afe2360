"""The reporting wing: everything that reads results (paper Sec. V, Tables 1-6, Figs. 4-13).

The list of the paper's products (``manifest``, standard library only), aggregation and
statistics (``aggregate``), tolerances (``tolerance``), lower bounds of costs
(``cost_bounds``), the paper's claims (``claims``), the readings of what the paper leaves
unstated (``paper_readings``), the reports (``markdown_report``, ``html_report``), the
figures (``figures``) and the Snakemake console's time-left line (``progress``).  It may import
:mod:`arhc.sim`, never the other way round.
"""

"""The simulation wing: everything ``arhc run`` needs (paper Secs. II-V).

Models (``dynamics``, ``sensors``, ``world``), estimation and information (``slam``,
``information``), planning (``costs``, ``planner``, ``sqp``, ``horizon``, ``schedule``) and the
missions built from them (``simulation``, ``standoff_tracking``, ``missions``, ``parameters``),
plus the bearings-only example of Fig. 4 (``bearings_only``).  Nothing here imports
:mod:`arhc.report`: a simulation never depends on how its results are judged
(tests/test_imports.py).
"""

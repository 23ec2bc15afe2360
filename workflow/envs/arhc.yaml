# Software of every rule (used with `--software-deployment-method conda`; the default profile
# runs in the project's venv instead).  The direct dependencies of pyproject.toml, pinned the
# same way (requirements.lock pins the whole environment); the `arhc` package itself is imported
# from this checkout (the Snakefile puts the repository root on PYTHONPATH for every job).
# Untested here: this machine has no conda (tests/test_pins.py only checks the pins agree with pyproject.toml).
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - pip
  - pip:
      - numpy==2.4.6
      - scipy==1.17.1
      - filterpy==2.0.0
      - cvxpy==1.9.3
      - clarabel==0.11.1
      - numba==0.68.1
      - pandas==3.1.2
      - matplotlib==3.11.2
      - pyyaml==6.0.4
      - snakemake==9.27.1
      - docutils==0.22.4
      - threadpoolctl==3.8.0

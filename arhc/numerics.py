"""The numerical libraries' environment of every run: one that gives a seed the same bits on any
x86-64 machine with AVX2 and FMA (docs/design.md#same-bits-on-every-machine).

The libraries read it when they load, so :func:`apply` must run before numpy is imported: the
command line (``arhc.cli``), the Snakefile (for its jobs, which inherit it) and the tests
(``tests/conftest.py``) call it first.

* One thread for BLAS, OpenMP, MKL and numba: a multi-threaded BLAS sums in another order.
* OpenBLAS's Haswell kernels (``OPENBLAS_CORETYPE``) wherever the CPU has AVX2 and FMA.  OpenBLAS
  otherwise picks its kernels by CPU (SkylakeX on AVX-512 Intel, Haswell on AMD Zen), and their
  sums differ in the last bits.
* numpy without its AVX-512 loops (``NPY_DISABLE_CPU_FEATURES``): with them numpy computes
  ``arctan2`` and ``sin`` with other approximations (SVML) than everywhere else.  Measured: the
  committed run of an Intel AVX-512 machine and the same commit on an AMD AVX2 machine agreed in
  navigation to ~1e-15 and diverged in exploration (a re-plan's optimum moved).
"""

from __future__ import annotations

import os
import platform
from pathlib import Path

#: ``platform.machine()`` of the machines whose kernels are pinned.
X86_64 = ("x86_64", "amd64")
SINGLE_THREAD = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS")
#: OpenBLAS kernels of every AVX2 + FMA CPU.
OPENBLAS_CORETYPE = "Haswell"
#: numpy's (2.4) dispatch targets above AVX2; its AVX2 target stays on.
NUMPY_AVX512_TARGETS = "X86_V4 AVX512_ICL AVX512_SPR"


def cpu_flags(cpuinfo: Path = Path("/proc/cpuinfo")) -> set[str]:
    """The CPU's feature flags (Linux), or none where they cannot be read."""
    try:
        for line in cpuinfo.read_text().splitlines():
            if line.startswith("flags"):
                return set(line.partition(":")[2].split())
    except OSError:
        pass
    return set()


def environment(machine: str, flags: set[str]) -> dict[str, str]:
    """The variables :func:`apply` sets on a machine of this architecture and CPU flags."""
    variables = {name: "1" for name in SINGLE_THREAD}
    if machine.lower() in X86_64:
        variables["NPY_DISABLE_CPU_FEATURES"] = NUMPY_AVX512_TARGETS
        if {"avx2", "fma"} <= flags:
            variables["OPENBLAS_CORETYPE"] = OPENBLAS_CORETYPE
    return variables


def here() -> dict[str, str]:
    """:func:`environment` of this machine."""
    return environment(platform.machine(), cpu_flags())


def apply() -> None:
    """Set the environment of this process (and of the processes it starts)."""
    os.environ.update(here())

"""The numerical environment every run gets (``arhc.numerics``)."""

from __future__ import annotations

import platform
from pathlib import Path

import pytest
import scipy.linalg  # noqa: F401  (loads scipy's own OpenBLAS too)
from threadpoolctl import threadpool_info

from arhc import numerics


def test_an_avx2_machine_gets_one_thread_haswell_kernels_and_no_avx512_loops() -> None:
    variables = numerics.environment("x86_64", {"sse2", "avx2", "fma", "avx512f"})
    assert {variables[name] for name in numerics.SINGLE_THREAD} == {"1"}
    assert variables["OPENBLAS_CORETYPE"] == "Haswell"
    assert variables["NPY_DISABLE_CPU_FEATURES"].split() == ["X86_V4", "AVX512_ICL", "AVX512_SPR"]


def test_other_machines_keep_their_kernels_but_get_one_thread() -> None:
    assert "OPENBLAS_CORETYPE" not in numerics.environment("x86_64", {"sse2", "avx"})  # Haswell kernels need AVX2
    assert set(numerics.environment("aarch64", {"asimd"})) == set(numerics.SINGLE_THREAD)


def test_cpu_flags_are_read_from_cpuinfo(tmp_path: Path) -> None:
    cpuinfo = tmp_path / "cpuinfo"
    cpuinfo.write_text("processor\t: 0\nflags\t\t: fpu sse2 avx2 fma\nbugs\t\t: none\n")
    assert numerics.cpu_flags(cpuinfo) == {"fpu", "sse2", "avx2", "fma"}
    assert numerics.cpu_flags(tmp_path / "missing") == set()


@pytest.mark.skipif(platform.machine().lower() not in numerics.X86_64, reason="x86-64 pins only")
def test_the_libraries_loaded_here_run_the_pinned_kernels() -> None:
    # tests/conftest.py applied the environment before numpy loaded, as the CLI and the Snakefile do
    from numpy._core._multiarray_umath import __cpu_features__

    assert not any(__cpu_features__.get(target) for target in numerics.NUMPY_AVX512_TARGETS.split())
    openblas = [lib for lib in threadpool_info() if lib["internal_api"] == "openblas"]
    assert openblas and all(lib["num_threads"] == 1 for lib in openblas)
    if {"avx2", "fma"} <= numerics.cpu_flags():
        assert {lib["architecture"] for lib in openblas} == {"Haswell"}

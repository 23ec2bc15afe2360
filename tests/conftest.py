"""Tests run in the runs' numerical environment (one thread, the same kernels: ``arhc.numerics``),
set here, before any test module imports numpy."""

from arhc import numerics

numerics.apply()

"""Figure builders: one module per paper figure, each taking data frames or traces and writing a PNG."""

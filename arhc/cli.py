"""Command line: ``arhc run`` simulates one (scenario, setting, seed); ``arhc fig4`` writes Figure 4.

Bad input (unknown scenario, setting or parameter, negative seed) exits with status 2 and a
message naming it, and writes no output file.
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
from pathlib import Path
from typing import NoReturn, Sequence

from . import numerics

# Set before numpy loads: results must not depend on the caller's shell or machine
# (``missions.run_scenario`` also limits the threads of libraries already loaded, via threadpoolctl).
numerics.apply()

import yaml  # noqa: E402

from .atomic import OutputError, OutputSet, json_writer, npz_writer  # noqa: E402


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="arhc", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="simulate one (scenario, setting, seed)")
    run.add_argument("--scenario", required=True)
    run.add_argument("--setting", required=True)
    run.add_argument("--seed", type=int, required=True)
    run.add_argument("--out", type=Path, required=True, help="result JSON")
    run.add_argument("--trace", type=Path, help="optional trace .npz for the figures")
    run.add_argument("--params", type=Path, help="YAML mapping of parameter overrides")
    fig4 = sub.add_parser("fig4", help="write the bearings-only tracking example of Figure 4")
    fig4.add_argument("--out", type=Path, required=True, help="output folder")
    return parser


#: Signals received by this process's :func:`main`, also those whose exception a library swallowed
#: (Python prints "Exception ignored" for one raised inside a ctypes callback, e.g. while numba
#: compiles a kernel, and goes on).
_RECEIVED: list[int] = []


def _interrupt(signum: int) -> BaseException:
    # SIGTERM unwinds like Ctrl-C, so temporary outputs are removed
    return KeyboardInterrupt() if signum == signal.SIGINT else SystemExit(128 + signum)


def _on_signal(signum: int, frame: object) -> None:
    _RECEIVED.append(signum)
    raise _interrupt(signum)


def _raise_if_interrupted() -> None:
    """Raise the interrupt of a signal received earlier whose exception did not reach us."""
    if _RECEIVED:
        raise _interrupt(_RECEIVED[0])


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    _RECEIVED.clear()
    previous = {signum: signal.signal(signum, _on_signal) for signum in (signal.SIGTERM, signal.SIGINT)}
    try:
        return _main(args)
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


def _main(args: argparse.Namespace) -> int:
    try:
        if args.command == "fig4":
            return _fig4(args.out)
        return _run(args)
    except (ValueError, OSError, yaml.YAMLError) as error:  # ParameterError and OutputError are ValueErrors
        print(f"arhc {args.command}: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"arhc {args.command}: interrupted; nothing written", file=sys.stderr)
        return 130
    except Exception as error:
        # a signal inside a library call (e.g. numba loading its cache) can surface as another error
        interrupt = _interrupt_behind(error)
        if interrupt is None:
            raise
        print(f"arhc {args.command}: interrupted; nothing written", file=sys.stderr)
        return 130 if isinstance(interrupt, KeyboardInterrupt) else int(interrupt.code)


def _interrupt_behind(error: BaseException) -> KeyboardInterrupt | SystemExit | None:
    """The Ctrl-C or SIGTERM an exception was raised from, if any."""
    while error is not None:
        if isinstance(error, (KeyboardInterrupt, SystemExit)):
            return error
        error = error.__cause__ or error.__context__
    return None


def _run(args: argparse.Namespace) -> int:
    from arhc.sim.missions import run_scenario

    if args.params is None:
        params = None
    elif not args.params.is_file():
        raise ValueError(f"--params {args.params}: no such file")
    else:
        params = yaml.safe_load(args.params.read_text())
        if params is not None and not isinstance(params, dict):
            raise ValueError(f"--params {args.params}: expected a mapping of parameter overrides")
    outputs = OutputSet({"--out": args.out, "--trace": args.trace})
    try:
        run = run_scenario(args.scenario, args.setting, args.seed, params, record=args.trace is not None)
        writers = {"--trace": npz_writer(run.trace)} if args.trace is not None else {}
        _raise_if_interrupted()  # an interrupt swallowed on the way still leaves nothing written
        outputs.commit({**writers, "--out": json_writer(run.result)})  # the result last: it marks completion
    except BaseException:
        outputs.discard()
        raise
    return 0


def _fig4(out_dir: Path) -> int:
    if out_dir.exists() and not out_dir.is_dir():
        raise OutputError(f"--out {out_dir}: exists and is not a directory; give a folder")
    # here, not at module level: `arhc run` loads no plotting
    from arhc.report.figures.common import save_figure
    from arhc.report.figures.fig04 import render
    from arhc.sim.bearings_only import write_example

    data, cap_times, png = out_dir / "fig04.csv", out_dir / "fig04_cap.json", out_dir / "fig04.png"
    try:
        write_example(data, cap_times)
        save_figure(render(data, cap_times), png)
    except OutputError as error:
        raise OutputError(f"--out {out_dir}: {error}") from None
    for path in (data, cap_times, png):
        print(path)
    return 0


def entry_point() -> NoReturn:
    """The ``arhc`` command: :func:`main`'s status as the process's; after a Ctrl-C the process
    ends by SIGINT itself, as Python does on an uncaught one.

    A calling shell or make then sees the interrupt (and a script around it stops), and the status
    does not depend on where the signal landed: a Ctrl-C caught after it passed through code that
    Python runs from C (Cython's module set-up, in the lazy imports of a run's first steps) makes
    Python end by SIGINT at exit anyway.
    """
    status = main()
    if status == 128 + signal.SIGINT:
        sys.stdout.flush()
        sys.stderr.flush()
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        os.kill(os.getpid(), signal.SIGINT)
    sys.exit(status)


if __name__ == "__main__":
    entry_point()

"""Command line: ``arhc run`` simulates one (scenario, setting, seed); ``arhc fig4`` writes Figure 4.

``arhc --version`` prints the package version; ``arhc run --help`` lists every scenario and setting.

Bad input (unknown scenario, setting or parameter, a seed that is not a plain number from 0 to
:data:`arhc.run_result.MAX_SEED`, the same file for ``--out`` and ``--trace``, a ``--params`` file
with a duplicate key or a YAML error) exits with status 2 and a message naming it, and writes no
output file.
"""

from __future__ import annotations

import argparse
import os
import re
import signal
import sys
from pathlib import Path
from typing import NoReturn, Sequence

from . import __version__, numerics

# Set before numpy loads: results must not depend on the caller's shell or machine
# (``missions.run_scenario`` also limits the threads of libraries already loaded, via threadpoolctl).
numerics.apply()

import yaml  # noqa: E402

from .atomic import OutputError, OutputSet, json_writer, npz_writer  # noqa: E402
from .run_result import MAX_SEED, trace_arrays  # noqa: E402
from .strict_yaml import load as load_yaml  # noqa: E402

_PLAIN_NUMBER = re.compile(r"[0-9]+")  # ASCII digits only: int() also reads "1_0" and other scripts' digits


def seed_number(text: str) -> int:
    """A ``--seed`` value: plain ASCII digits, from 0 to :data:`MAX_SEED` (the pipeline's seed range).

    Raises
    ------
    ValueError
        naming the value: ``int()`` would also read ``1_0`` as 10 and other scripts' digits.
    """
    if not _PLAIN_NUMBER.fullmatch(text):
        raise ValueError(f"--seed {text!r}: not a seed; give a plain number 0-{MAX_SEED} (digits 0-9 only)")
    if len(text) > len(str(MAX_SEED)) or int(text) > MAX_SEED:
        shown = text if len(text) <= 30 else f"{text[:20]}... ({len(text)} digits)"
        raise ValueError(f"--seed {shown}: not a seed; seeds run from 0 to {MAX_SEED} (the pipeline's file names have four digits)")
    return int(text)


DESCRIPTION = """\
arhc run simulates one (scenario, setting, seed) of the reproduction and writes its result JSON
(and, with --trace, its trace); arhc fig4 writes Figure 4's bearings-only example.  Bad input
(unknown scenario, setting or parameter, a seed outside 0-9999, a duplicate YAML key) exits with status 2, names what is wrong
and writes no file.  The pipeline (snakemake) runs the whole grid: README.md."""


def _scenario_help() -> str:
    """Every scenario with its settings (imports the scenario registry: asked for by --help only)."""
    from .sim.missions import SCENARIOS, settings

    return "".join(f"\n  {name:<16} {', '.join(settings(name))}" for name in SCENARIOS)


def _parser(list_values: bool = False) -> argparse.ArgumentParser:
    """The command line; with ``list_values`` the help lists every scenario and its settings."""
    values = _scenario_help() if list_values else " see arhc run --help"
    parser = argparse.ArgumentParser(prog="arhc", description=DESCRIPTION)
    parser.add_argument("--version", action="version", version=f"arhc {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="{run,fig4}")
    run = sub.add_parser(
        "run",
        help="simulate one (scenario, setting, seed)",
        description="Simulate one (scenario, setting, seed) and write its result JSON; on success print one\n"
        "line: the output file, the legs that reached their goal and the cost.",
        epilog=f"scenarios (--scenario) and their settings (--setting):{values}",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    run.add_argument("--scenario", required=True, metavar="NAME", help="the mission (listed below)")
    run.add_argument("--setting", required=True, metavar="NAME", help="a setting of that scenario (listed below): "
                     "Table 2's horizons for the forest scenarios, Table 6's cases for intercept")  # fmt: skip
    run.add_argument("--seed", required=True, metavar="N",
                     help=f"seed of every random stream of the run, 0-{MAX_SEED} (plain digits)")
    run.add_argument("--out", type=Path, required=True, metavar="FILE", help="result JSON to write (its folder is created)")
    run.add_argument("--trace", type=Path, metavar="FILE", help="also write the run's trace (.npz) for the figures")
    run.add_argument("--params", type=Path, metavar="FILE", help="YAML mapping of parameter overrides (keys and "
                     "allowed values: the scenario's defaults in the result's params; a bad key or value exits 2)")  # fmt: skip
    fig4 = sub.add_parser("fig4", help="write the bearings-only tracking example of Figure 4",
                          description="Write Figure 4's data (fig04.csv, fig04_cap.json) and the figure (fig04.png).")  # fmt: skip
    fig4.add_argument("--out", type=Path, required=True, metavar="FOLDER", help="output folder (created)")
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
    arguments = sys.argv[1:] if argv is None else list(argv)
    args = _parser(list_values=any(a in ("-h", "--help") for a in arguments)).parse_args(arguments)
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
        if isinstance(error, OSError) and error.filename is not None:  # e.g. a library's cache file: name it
            error = f"{error.filename}: {error.strerror or error}"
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

    seed = seed_number(args.seed)  # before any file is touched
    if args.trace is not None and args.trace.resolve() == args.out.resolve():
        raise OutputError(f"--trace {args.trace}: is the --out file; give the trace its own file (e.g. .npz)")
    if args.params is None:
        params = None
    elif not args.params.is_file():
        raise ValueError(f"--params {args.params}: no such file")
    else:
        params = load_yaml(args.params)  # a duplicate key or a syntax error names the file and line
        if params is not None and not isinstance(params, dict):
            raise ValueError(f"--params {args.params}: expected a mapping of parameter overrides")
    outputs = OutputSet({"--out": args.out, "--trace": args.trace})
    try:
        run = run_scenario(args.scenario, args.setting, seed, params, record=args.trace is not None)
        trace = trace_arrays(run.trace, args.scenario, args.setting, seed) if args.trace is not None else None
        writers = {"--trace": npz_writer(trace)} if trace is not None else {}
        _raise_if_interrupted()  # an interrupt swallowed on the way still leaves nothing written
        outputs.commit({**writers, "--out": json_writer(run.result)})  # the result last: it marks completion
    except BaseException:
        outputs.discard()
        raise
    print(summary_line(args.out, run.result["legs"]))
    return 0


def summary_line(path: Path, legs: Sequence[dict]) -> str:
    """``<path>: legs reached 2/2 (there, back), cost 6.60e+04 + 6.89e+04``: the one line of a run."""
    reached = [leg["name"] for leg in legs if leg.get("reached")]
    names = f" ({', '.join(reached)})" if reached else ""
    costs = " + ".join("nan" if leg.get("cost") is None else f"{leg['cost']:.4g}" for leg in legs)
    return f"{path}: legs reached {len(reached)}/{len(legs)}{names}, cost {costs}"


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

"""Bad input fails before any work, naming the problem; failures leave nothing behind.

The parameter fuzz is generated from each scenario's own declaration (``missions.PARAMS``):
every key gets values its rule must refuse (wrong type, non-finite, out of range), so a key
added later is fuzzed too.
"""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

from arhc.cli import main
from arhc.sim.missions import PARAMS, resolve_params
from arhc.sim.parameters import Choice, Count, Interval, Param, ParameterError, Real, Vector
from arhc.run_result import DamagedResult, load_run, load_runs

ARHC = [sys.executable, "-m", "arhc.cli"]


def refused_values(rule: Any) -> list[Any]:
    """Values ``rule`` must refuse."""
    common = [None, True, [1.0, 2.0, 3.0, 4.0], {"a": 1}]
    if isinstance(rule, Real):
        out = common + ["abc", math.inf, -math.inf, math.nan]
        if rule.low is not None:
            out.append(rule.low if rule.open_low else rule.low - 1.0)
        if rule.high is not None:
            out.append(rule.high * 2 + 1.0)
        return out + [10**400, "1e400"]  # overflow a float: a named error, not an OverflowError
    if isinstance(rule, Count):
        return common + [2.7, "3", rule.low - 1, math.inf, rule.high + 1, 10**400]
    if isinstance(rule, Choice):
        return [None, True, 3, "bogus"]
    if isinstance(rule, Vector):
        return [None, 1.0, [0.0] * (rule.n + 1), [None] * rule.n, [math.inf] * rule.n, ["x"] * rule.n]
    if isinstance(rule, Interval):
        return [None, [1.0], [300.0, 0.0], [5.0, 5.0], [0.0, math.inf]]
    raise AssertionError(f"no refused values for {rule!r}")


def fuzz_cases() -> list[tuple[str, str, dict[str, Any]]]:
    """(scenario, dotted key, override) for every refused value of every parameter."""
    cases = []
    for scenario, spec in PARAMS.items():
        for key, entry in spec.items():
            group = entry.items() if isinstance(entry, dict) else [(None, entry)]
            for sub, param in group:
                assert isinstance(param, Param)
                for value in refused_values(param.rule):
                    name = key if sub is None else f"{key}.{sub}"
                    cases.append((scenario, name, {key: value} if sub is None else {key: {sub: value}}))
    return cases


@pytest.mark.parametrize(("scenario", "key", "override"), fuzz_cases(), ids=lambda v: str(v)[:40])
def test_every_refused_value_is_named(scenario: str, key: str, override: dict) -> None:
    with pytest.raises(ParameterError, match=f"parameter '{key}'"):
        resolve_params(scenario, override)


def test_defaults_pass_their_own_rules() -> None:
    for scenario in PARAMS:
        assert resolve_params(scenario, None) == resolve_params(scenario, resolve_params(scenario, None))


def test_integral_floats_and_numeric_strings_are_accepted() -> None:
    p = resolve_params("nav-fixed", {"n_trees": 20.0, "weights": {"w_safe": "1e10"}})  # PyYAML reads 1e10 as a string
    assert p["n_trees"] == 20 and isinstance(p["n_trees"], int) and p["weights"]["w_safe"] == 1e10


def run_args(tmp_path: Path, *extra: str, scenario: str = "intercept", setting: str = "Case4") -> list[str]:
    return ["run", "--scenario", scenario, "--setting", setting, "--seed", "0", *extra]


def left_behind(folder: Path) -> list[Path]:
    return sorted(p for p in folder.rglob("*") if p.name != "p.yaml")


# Rows of the reliability audit: a params file -> the key the message must name.
AUDIT_PARAMS = [
    ("nav-fixed", "n_trees: null", "n_trees"),
    ("nav-fixed", "weights: {w_u0: null}", "weights.w_u0"),
    ("nav-fixed", "n_trees: [1, 2]", "n_trees"),
    ("nav-fixed", "start_m: [null, 0]", "start_m"),
    ("nav-fixed", "leg_time_limit_s: .inf", "leg_time_limit_s"),
    ("exploration", "duration_s: .inf", "duration_s"),
    ("standoff", "dt: 0", "dt"),
    ("standoff", "ts: 0", "ts"),
    ("standoff", "speed: 0", "speed"),
    ("nav-fixed", "safety: bogus", "safety"),
    ("nav-fixed", "n_trees: 2.7", "n_trees"),
    ("nav-fixed", "n_trees: true", "n_trees"),
    ("nav-fixed", "leg_time_limit_s: 0", "leg_time_limit_s"),
    ("nav-fixed", "goal_radius_m: 0", "goal_radius_m"),
    ("nav-fixed", "leg_time_limit_s: abc", "leg_time_limit_s"),
    ("nav-fixed", "leg_time_limit_s: .nan", "leg_time_limit_s"),
    ("nav-fixed", "x_range_m: [300, 0]", "x_range_m"),
    ("nav-fixed", "n_trees: 1" + "0" * 400, "n_trees"),  # issue 26: an OverflowError traceback before
    ("nav-fixed", "leg_time_limit_s: 1" + "0" * 400, "leg_time_limit_s"),
    ("nav-fixed", "random_candidates: 1000000000", "random_candidates"),  # OOM-killed after 75 s before
    ("nav-fixed", "n_trees: 100000000", "n_trees"),
    ("exploration", "duration_s: 1000000", "duration_s"),
    ("standoff", "dt: 1.0e-9", "dt"),
]


# Rows of the issue 26 audit refused by the command line itself: extra arguments -> the message.
AUDIT_ARGUMENTS = [
    (["--seed", str(2**70)], "--seed 1180591620717411303424: not a seed; seeds run from 0 to 9999"),
    (["--seed", "1_0"], "--seed '1_0': not a seed"),
    (["--seed", "\u0663"], "--seed '\u0663': not a seed"),  # an Arabic-Indic 3
    (["--seed", "-1"], "--seed '-1': not a seed"),
    (["--out", "{tmp}/out/x", "--trace", "{tmp}/out/x"], "--trace {tmp}/out/x: is the --out file"),
    (["--params", "{tmp}/dup.yaml"], "dup.yaml, line 2: duplicate key 'backend' (first at line 1)"),
    (["--params", "{tmp}/syntax.yaml"], "syntax.yaml, line 2, column 1: not valid YAML"),
    (["--params", "{tmp}/digits.yaml"], "digits.yaml, line 1: '1_0' is not a plain decimal number"),
]


@pytest.mark.parametrize(("extra", "message"), AUDIT_ARGUMENTS, ids=lambda v: str(v)[:30])
def test_cli_refuses_the_audits_arguments_and_writes_nothing(tmp_path: Path, capsys, extra: list[str], message: str) -> None:
    (tmp_path / "dup.yaml").write_text("backend: sqp\nbackend: scp\n")
    (tmp_path / "syntax.yaml").write_text("backend: [sqp\n")
    (tmp_path / "digits.yaml").write_text("random_candidates: 1_0\n")
    args = {"--scenario": "intercept", "--setting": "Case4", "--seed": "0", "--out": f"{tmp_path}/out/run.json"}
    extra = [part.replace("{tmp}", str(tmp_path)) for part in extra]
    for flag, value in zip(extra[::2], extra[1::2]):
        args[flag] = value
    argv = ["run", *[part for pair in args.items() for part in pair]]
    assert main(argv) == 2
    assert message.replace("{tmp}", str(tmp_path)) in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(("scenario", "text", "key"), AUDIT_PARAMS)
def test_cli_names_the_bad_parameter_and_writes_nothing(tmp_path: Path, capsys, scenario: str, text: str, key: str) -> None:
    params = tmp_path / "p.yaml"
    params.write_text(text + "\n")
    setting = {"nav-fixed": "Long", "exploration": "Long", "standoff": "Adapt"}[scenario]
    argv = ["run", "--scenario", scenario, "--setting", setting, "--seed", "0", "--params", str(params),
            "--out", str(tmp_path / "out" / "run.json"), "--trace", str(tmp_path / "out" / "run.npz")]
    assert main(argv) == 2
    assert f"parameter '{key}'" in capsys.readouterr().err
    assert left_behind(tmp_path) == []


@pytest.mark.parametrize("target", ["/proc/x.json", "directory", "/proc/new/x.json"])
def test_unwritable_or_directory_out_fails_before_simulating(tmp_path: Path, capsys, target: str) -> None:
    out = tmp_path if target == "directory" else Path(target)
    trace = tmp_path / "deep" / "run.npz"
    start = time.process_time()
    assert main(["run", "--scenario", "exploration", "--setting", "Long", "--seed", "0",
                 "--out", str(out), "--trace", str(trace)]) == 2
    assert time.process_time() - start < 1.0  # refused at once: an exploration run takes seconds
    assert "--out" in capsys.readouterr().err
    assert left_behind(tmp_path) == []


def test_out_and_trace_are_written_together(tmp_path: Path) -> None:
    out, trace = tmp_path / "a" / "run.json", tmp_path / "b" / "run.npz"
    assert main(run_args(tmp_path, "--out", str(out), "--trace", str(trace))) == 0
    assert load_run(out)["scenario"] == "intercept"
    assert {p.name for p in left_behind(tmp_path) if p.is_file()} == {"run.json", "run.npz"}


@pytest.mark.parametrize("target", ["/proc/fig", "file"])
def test_fig4_refuses_a_bad_folder(tmp_path: Path, capsys, target: str) -> None:
    out = tmp_path / "existing.txt" if target == "file" else Path(target)
    if target == "file":
        out.write_text("keep me\n")
    assert main(["fig4", "--out", str(out)]) == 2
    assert "--out" in capsys.readouterr().err
    assert [p.name for p in left_behind(tmp_path)] == (["existing.txt"] if target == "file" else [])


@pytest.mark.parametrize("interrupt", [signal.SIGINT, signal.SIGTERM])
def test_an_interrupted_run_leaves_nothing(tmp_path: Path, interrupt: signal.Signals) -> None:
    out = tmp_path / "new" / "run.json"
    # finite differences make the run last seconds (~3 s here, ~0.7 s with exact gradients), so
    # the signal comes while it simulates, also on a faster machine
    params = tmp_path / "p.yaml"
    params.write_text("backend: slsqp-fd\n")
    command = [*ARHC, "run", "--scenario", "exploration", "--setting", "Long", "--seed", "0", "--params", str(params),
               "--out", str(out), "--trace", str(tmp_path / "new" / "run.npz")]
    # SIGINT at its default in the child: a shell starts background jobs with SIGINT ignored, and
    # a test suite launched in the background (`... &`) would pass that on (Ctrl-C semantics)
    process = subprocess.Popen(command, stderr=subprocess.PIPE, text=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 60
    while not out.parent.exists() and time.monotonic() < deadline:  # the folder exists once outputs are checked
        time.sleep(0.05)
    time.sleep(0.2)
    process.send_signal(interrupt)
    _, err = process.communicate(timeout=60)
    # SIGINT: the process ends by the signal (cli.entry_point), as Python does; SIGTERM: status 128 + 15
    assert process.returncode == (-interrupt if interrupt == signal.SIGINT else 128 + interrupt), err
    assert left_behind(tmp_path) == []


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")  # the dropped exception, expected
@pytest.mark.parametrize("interrupt", [signal.SIGINT, signal.SIGTERM])
def test_an_interrupt_a_library_swallowed_still_leaves_nothing(tmp_path: Path, monkeypatch, interrupt: signal.Signals) -> None:
    """A signal whose exception Python raises inside a ctypes callback is printed and dropped
    ("Exception ignored on calling ctypes callback function": what numba's object-cache callback
    does if the signal lands while it compiles); the run must still end as interrupted."""
    import ctypes
    import ctypes.util

    from arhc.sim import missions

    libc = ctypes.CDLL(ctypes.util.find_library("c"))
    compare = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p)

    def signalled_inside_a_callback(*args, **kwargs):
        def callback(a, b):
            signal.raise_signal(interrupt)  # the handler's exception is swallowed by ctypes
            return 0

        libc.qsort((ctypes.c_int * 2)(2, 1), 2, ctypes.sizeof(ctypes.c_int), compare(callback))
        return run_scenario(*args, **kwargs)

    run_scenario = missions.run_scenario
    monkeypatch.setattr(missions, "run_scenario", signalled_inside_a_callback)
    handlers = [signal.getsignal(number) for number in (signal.SIGINT, signal.SIGTERM)]  # SIG_IGN under `cmd &`
    out = tmp_path / "new" / "run.json"
    if interrupt == signal.SIGINT:
        assert main(run_args(tmp_path, "--out", str(out))) == 130
    else:
        with pytest.raises(SystemExit) as exit_:
            main(run_args(tmp_path, "--out", str(out)))
        assert exit_.value.code == 128 + interrupt
    assert left_behind(tmp_path) == []
    assert [signal.getsignal(number) for number in (signal.SIGINT, signal.SIGTERM)] == handlers  # main restored them


def test_damaged_result_is_named_with_its_fix(tmp_path: Path) -> None:
    good = tmp_path / "seed0000.json"
    assert main(run_args(tmp_path, "--out", str(good))) == 0
    text = good.read_text()
    damaged = tmp_path / "seed0001.json"
    damaged.write_text(text[: len(text) // 2])
    with pytest.raises(DamagedResult, match=r"seed0001\.json: not a complete run result .*delete it and rerun"):
        load_runs([good, damaged])
    incomplete = json.loads(text)
    del incomplete["legs"][0]["cost"]
    damaged.write_text(json.dumps(incomplete))
    with pytest.raises(DamagedResult, match=r"seed0001\.json: .*legs\[0\]\.cost missing"):
        load_runs([good, damaged])


def test_same_bits_under_any_blas_thread_setting(tmp_path: Path) -> None:
    """Exploration (a 150-state SLAM, BLAS-heavy) gives the same result with 1 and 2 BLAS threads."""
    results = []
    for threads in ("1", "2"):
        out = tmp_path / f"threads{threads}.json"
        env = {**os.environ, "OPENBLAS_NUM_THREADS": threads, "OMP_NUM_THREADS": threads}
        subprocess.run([*ARHC, "run", "--scenario", "exploration", "--setting", "Adapt1", "--seed", "1", "--out", str(out)],
                       check=True, env=env, timeout=300)
        results.append(json.loads(out.read_text()))
    for result in results:
        result.pop("wall_s"), result.pop("comp_s")
        for leg in result["legs"]:
            leg.pop("comp_s")
    assert results[0] == results[1]


def test_run_scenario_pins_blas_threads_of_an_importing_process() -> None:
    """Inside a process whose BLAS already runs 2 threads, a run gives the single-thread bits."""
    from threadpoolctl import threadpool_limits

    from arhc.sim.missions import run_scenario

    def strip(result: dict) -> dict:
        return {k: v for k, v in result.items() if k not in ("wall_s", "comp_s", "legs")}

    with threadpool_limits(2):
        two = run_scenario("exploration", "Adapt1", 1, {"duration_s": 20.0}).result
    with threadpool_limits(1):
        one = run_scenario("exploration", "Adapt1", 1, {"duration_s": 20.0}).result
    assert strip(one) == strip(two)


"""Fault injection with seeded random payloads (issue 26): every damaged, misplaced or hostile input is
refused with a message naming it, and nothing it should not reach is reached.

1. damaged and misplaced data: legs frames, claims.csv, result JSON and traces, damaged at random;
2. where the pipeline writes: random ``output_dir`` values stay inside the repository (or are
   absolute on purpose) and never name the full run's folder for another configuration;
3. report text: random mixes of reStructuredText, Jinja, HTML and Markdown payloads, escaped,
   render as themselves (Jinja, then docutils, as Snakemake's report does);
4. strict parsing: YAML 1.1 number forms, duplicate keys at any depth, seeds in other scripts'
   digits, sizes beyond their bounds and numbers that overflow.

The payloads are drawn from ``random.Random`` with fixed seeds, so a failure is reproducible.
"""

from __future__ import annotations

import io
import json
import random
import zipfile
from pathlib import Path

import jinja2
import numpy as np
import pandas as pd
import pytest
from docutils.core import publish_parts

from arhc import config as config_check
from arhc.cli import seed_number
from arhc.report import checked_files
from arhc.report.markup import markdown_text, rst_text
from arhc.run_result import MAX_SEED, DamagedResult, LegResult, MisplacedResult, load_run, load_trace, load_traced_run, trace_arrays
from arhc.sim.missions import PARAMS, resolve_params
from arhc.sim.parameters import Count, Real
from arhc.strict_yaml import YamlFileError, loads

ROOT = Path(__file__).resolve().parents[1]
SETTINGS, SEEDS, LEGS = ["Short", "Long", "Adapt1"], list(range(4)), ["there", "back"]
CONFIG = {"seeds": {"first": 0, "count": len(SEEDS)}, "scenarios": {"nav-fixed": {"settings": SETTINGS}},
          "readings": {"seeds": {"first": 0, "count": 2}, "quantities": {}}}


# -- 1. damaged and misplaced data -----------------------------------------------------------
def legs_text() -> str:
    """A complete legs frame of CONFIG's grid, as the aggregate writes it."""
    rng = np.random.default_rng(0)
    rows = [
        {"scenario": "nav-fixed", "setting": s, "seed": n, "leg": leg, "cost": float(rng.normal(5e4, 500)),
         "comp_s": 0.1, "evaluations": 10, "optimiser_evaluations": 5, "stage_evaluations": 100, "replans": 3,
         "fallbacks": 0, "reached": True, "collisions": 0, "min_clearance_m": 2.5, "sim_time_s": 30.0, "mean_horizon_s": 3.0}
        for s in SETTINGS for n in SEEDS for leg in LEGS
    ]
    return pd.DataFrame(rows).to_csv(index=False)


def damage(text: str, rng: random.Random) -> tuple[str, str]:
    """``text`` (a CSV) damaged one random way, and the way."""
    lines = text.splitlines(keepends=True)
    kind = rng.choice(["truncate", "drop line", "duplicate line", "bad number", "empty name", "extra field", "drop column"])
    if kind == "truncate":
        return text[: rng.randrange(len(lines[0]) // 2, len(text))], kind
    row = rng.randrange(1, len(lines))
    if kind == "drop line":
        return "".join(lines[:row] + lines[row + 1:]), kind
    if kind == "duplicate line":
        return "".join(lines[: row + 1] + [lines[rng.randrange(1, len(lines))]] + lines[row + 1:]), kind
    fields = lines[row].rstrip("\n").split(",")
    header = lines[0].rstrip("\n").split(",")
    if kind == "bad number":
        fields[header.index(rng.choice(["seed", "cost", "evaluations", "reached"]))] = rng.choice(["abc", "1,5", "--", "1e"])
    elif kind == "empty name":
        fields[header.index(rng.choice(["scenario", "setting", "leg"]))] = ""
    elif kind == "extra field":
        fields.append("1")
    else:  # a column gone from one row only
        del fields[rng.randrange(len(fields))]
    lines[row] = ",".join(fields) + "\n"
    return "".join(lines), kind


@pytest.fixture
def with_config():
    checked_files.expect_config(CONFIG)
    yield
    checked_files.expect_config({})


def legs_path(tmp_path: Path) -> Path:
    path = tmp_path / "report" / "data" / "nav-fixed" / "legs.csv"
    path.parent.mkdir(parents=True, exist_ok=True)
    return path


def test_a_complete_legs_frame_is_read(tmp_path: Path, with_config) -> None:
    path = legs_path(tmp_path)
    path.write_text(legs_text())
    assert len(checked_files.read_legs(path)) == len(SETTINGS) * len(SEEDS) * len(LEGS)


@pytest.mark.parametrize("seed", range(60))
def test_a_randomly_damaged_legs_frame_is_named(tmp_path: Path, with_config, seed: int) -> None:
    path = legs_path(tmp_path)
    text, kind = damage(legs_text(), random.Random(seed))
    path.write_text(text)
    with pytest.raises(checked_files.DamagedFile, match=r"legs\.csv: .*delete it and rerun") as error:
        checked_files.read_legs(path)
    assert str(path) in str(error.value), kind


@pytest.mark.parametrize("setting_count", [1, 2])
def test_a_legs_frame_missing_whole_settings_is_incomplete(tmp_path: Path, with_config, setting_count: int) -> None:
    """Cut at a line boundary after the first settings (Table 2 from 613 of 1,200 rows): only the
    configured grid can tell."""
    path = legs_path(tmp_path)
    lines = legs_text().splitlines(keepends=True)
    path.write_text("".join(lines[: 1 + setting_count * len(SEEDS) * len(LEGS)]))
    with pytest.raises(checked_files.DamagedFile, match="incomplete"):
        checked_files.read_legs(path)


def test_a_legs_frame_of_another_scenario_is_misplaced(tmp_path: Path, with_config) -> None:
    path = legs_path(tmp_path)
    path.write_text(legs_text().replace("nav-fixed", "nav-info"))
    with pytest.raises(checked_files.DamagedFile, match="its name is that of 'nav-fixed'"):
        checked_files.read_legs(path)


def claims_text(ids: list[str]) -> str:
    rows = []
    for claim in ids:
        rows.append({"claim": claim, "level": "claim", "kind": "result", "test": "", "statement": "s", "quote": "q",
                     "source": "Sec. V", "estimate": None, "ci_low": None, "ci_high": None, "hypothesis": "", "n": 3,
                     "verdict": "holds", "note": "", "evidence": "1 test(s): 1 holds"})
        rows.append({**rows[-1], "level": "test", "test": "t", "estimate": -1.0, "ci_low": -2.0, "ci_high": -0.5, "hypothesis": "< 0"})
    return pd.DataFrame(rows).to_csv(index=False)


@pytest.mark.parametrize("seed", range(30))
def test_a_randomly_damaged_claims_file_is_named(tmp_path: Path, seed: int) -> None:
    rng = random.Random(1000 + seed)
    ids = [f"claim-{i}" for i in range(8)]
    path = tmp_path / "claims.csv"
    text = claims_text(ids)
    lines = text.splitlines(keepends=True)
    kind = rng.choice(["truncate", "cut at a line", "claim twice"])
    if kind == "truncate":
        text = text[: rng.randrange(len(lines[0]), len(text) - 1)]
    elif kind == "cut at a line":
        text = "".join(lines[: rng.randrange(2, len(lines) - 2)])
    else:
        text = text + lines[1]
    path.write_text(text)
    with pytest.raises(checked_files.DamagedFile, match=r"claims\.csv: "):
        checked_files.read_claims(path, ids)


def run_result(scenario: str, setting: str, seed: int) -> dict:
    leg = LegResult("there", 1.0, 0.1, 1, 1, 1, 1, 0, True, 0, 2.0, 9.95, 3.0).as_dict()
    return {"scenario": scenario, "setting": setting, "seed": seed, "params": {}, "legs": [leg],
            "comp_s": 0.1, "wall_s": 0.2, "versions": {}}


@pytest.mark.parametrize("seed", range(20))
def test_a_result_under_another_runs_name_is_misplaced(tmp_path: Path, seed: int) -> None:
    rng = random.Random(2000 + seed)
    named = (rng.choice(["nav-fixed", "nav-info", "intercept"]), rng.choice(["Short", "Adapt1", "Case4"]), rng.randrange(MAX_SEED + 1))
    found = list(named)
    which = rng.randrange(3)
    found[which] = {0: "exploration", 1: "Long", 2: (named[2] + 1) % (MAX_SEED + 1)}[which]
    if tuple(found) == named:
        return
    path = tmp_path / named[0] / named[1] / f"seed{named[2]:04d}.json"
    path.parent.mkdir(parents=True)
    path.write_text(json.dumps(run_result(*found)))
    with pytest.raises(MisplacedResult, match=rf"seed{named[2]:04d}\.json: holds the result of .*delete it and rerun"):
        load_run(path)
    path.write_text(json.dumps(run_result(*named)))
    assert load_run(path)["seed"] == named[2]


def trace(t_end: float = 9.95) -> dict:
    t = np.arange(0.05, t_end + 1e-9, 0.05)
    return {"t": t, "true_pose": np.zeros((len(t), 3))}


@pytest.mark.parametrize("seed", range(20))
def test_a_randomly_truncated_trace_is_named(tmp_path: Path, seed: int) -> None:
    path = tmp_path / "nav-fixed" / "Short" / "seed0001.npz"
    path.parent.mkdir(parents=True)
    buffer = io.BytesIO()
    np.savez_compressed(buffer, **trace_arrays(trace(), "nav-fixed", "Short", 1))
    data = buffer.getvalue()
    path.write_bytes(data[: random.Random(3000 + seed).randrange(len(data) - 1)])
    with pytest.raises(DamagedResult, match=r"seed0001\.npz: not a complete trace .*delete it and rerun"):
        load_trace(path)


def test_a_trace_of_another_seed_is_misplaced(tmp_path: Path) -> None:
    folder = tmp_path / "report" / "data" / "traces" / "nav-fixed" / "Short"
    folder.mkdir(parents=True)
    np.savez(folder / "seed0002.npz", **trace_arrays(trace(), "nav-fixed", "Short", 3))  # seed 3's trace, seed 2's name
    (folder / "seed0002.json").write_text(json.dumps(run_result("nav-fixed", "Short", 2)))
    with pytest.raises(MisplacedResult, match=r"seed0002\.npz: holds the trace of nav-fixed Short seed 3"):
        load_traced_run(folder / "seed0002.npz", folder / "seed0002.json")
    np.savez(folder / "seed0002.npz", **trace(t_end=20.0))  # a trace of the old format: the flight time tells
    with pytest.raises(MisplacedResult, match="flew 9.95 s"):
        load_traced_run(folder / "seed0002.npz", folder / "seed0002.json")
    np.savez(folder / "seed0002.npz", **trace_arrays(trace(), "nav-fixed", "Short", 2))
    assert load_traced_run(folder / "seed0002.npz", folder / "seed0002.json")[1]["seed"] == 2


def test_the_scenario_names_of_the_layout_are_the_missions() -> None:
    from arhc.run_result import SCENARIO_NAMES
    from arhc.sim.missions import SCENARIOS

    assert set(SCENARIO_NAMES) == set(SCENARIOS)


# -- 2. where the pipeline writes ------------------------------------------------------------
def random_output_dir(rng: random.Random) -> str:
    parts = [rng.choice([".", "..", "output", "x", "report", "a b", ""]) for _ in range(rng.randrange(1, 5))]
    return "/".join(parts).lstrip("/") or "."  # relative: an absolute path is the user's choice (test_output_dir_rules)


@pytest.mark.parametrize("seed", range(200))
def test_a_random_output_dir_stays_in_the_repository(tmp_path: Path, seed: int) -> None:
    repository = tmp_path / "repo"
    (repository / "output").mkdir(parents=True)
    given = random_output_dir(random.Random(4000 + seed))
    try:
        folder = config_check.output_folder(given, repository, full=False)
    except config_check.ConfigError as error:
        assert str(error).startswith("config output_dir: ")
        return
    assert repository.resolve() in folder.parents  # below the repository, never the full run's folder


def test_output_dir_rules() -> None:
    repository = ROOT
    assert config_check.output_folder(".", repository, full=True) == repository
    assert config_check.output_folder("output/ci", repository, full=False) == repository / "output" / "ci"
    assert config_check.output_folder("/tmp/arhc-elsewhere", repository, full=False) == Path("/tmp/arhc-elsewhere")
    for refused in (".", "./", "output/..", "..", "../x", "output/../../x", str(repository), f"{repository}/output/.."):
        with pytest.raises(config_check.ConfigError, match="config output_dir"):
            config_check.output_folder(refused, repository, full=False)


# -- 3. report text --------------------------------------------------------------------------
PAYLOADS = [
    ".. raw:: html\n\n   <script>alert(1)</script>\n", "{% endraw %}{{ 6*7 }}{% raw %}", "[x](javascript:alert(1))",
    "<script>alert(2)</script>", "javascript:alert(3)", ":raw-html:`<b>x</b>`", "`x <javascript:alert(4)>`_", "|sub|",
    "{{ snakemake.config }}", "{# c #}", "**bold**", "_x_", "![i](http://x/i.png)", "<img src=x onerror=alert(5)>",
    "\n\n.. include:: /etc/passwd\n", ".. _t: javascript:alert(6)", "\\", "%}", "{%", "}}", "&lt;", "\r\n# h\n", "||", "a::",
]


def random_payload(rng: random.Random) -> str:
    return "".join(rng.choice(PAYLOADS + [" ", "a", ".", ":", "{", "}", "%", "#", "`", "<", ">"]) for _ in range(rng.randrange(1, 8)))


def render_like_snakemake(rst: str) -> str:
    """A description as Snakemake's report renders it: Jinja first, then docutils (HTML)."""
    rendered = jinja2.Environment().from_string(rst).render(snakemake=None, categories={}, files={})
    return publish_parts(rendered, writer="html", settings_overrides={"report_level": 5})["body"]


@pytest.mark.parametrize("seed", range(150))
def test_escaped_rst_renders_as_the_text_itself(seed: int) -> None:
    payload = random_payload(random.Random(5000 + seed))
    html = " ".join(render_like_snakemake(f"Label: {rst_text(payload)}\n").split())
    shown = plain_html(" ".join(payload.split()))
    assert f"<p>Label: {shown}</p>".replace(" </p>", "</p>") in html  # the text itself, in one paragraph: no markup, nothing evaluated
    rest = html.replace(shown, "")
    assert "<script" not in rest and "javascript:" not in rest and "<img" not in rest and "href" not in rest


def plain_html(text: str) -> str:
    """``text`` as docutils prints plain text in HTML."""
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;")


MARKDOWN_ACTIVE = "`*_[]<>|#~{}&"


@pytest.mark.parametrize("seed", range(150))
def test_escaped_markdown_has_no_active_character(seed: int) -> None:
    payload = random_payload(random.Random(6000 + seed))
    escaped = markdown_text(payload)
    assert "\n" not in escaped and "\r" not in escaped
    i = 0
    while i < len(escaped):  # every active character is escaped, and an escape escapes one character
        if escaped[i] == "\\":
            assert escaped[i + 1] in MARKDOWN_ACTIVE + "\\"
            i += 2
            continue
        assert escaped[i] not in MARKDOWN_ACTIVE, (payload, escaped)
        i += 1


# -- 4. strict parsing and bounds ------------------------------------------------------------
NUMBER_FORMS = ["1_0", "0x1f", "017", "1:30", "0b101", "1_000.5", "+0x10", "-1_2", "1:30.5"]


@pytest.mark.parametrize("seed", range(40))
def test_yaml_number_forms_and_duplicate_keys_are_refused_with_file_and_line(seed: int) -> None:
    rng = random.Random(7000 + seed)
    depth, line = rng.randrange(1, 4), rng.randrange(1, 4)
    filler = "".join(f"k{i}: {i}\n" for i in range(line - 1))
    nest = "".join("  " * d + f"n{d}:\n" for d in range(depth - 1))
    indent = "  " * (depth - 1)
    if rng.random() < 0.5:
        text = filler + nest + f"{indent}a: {rng.choice(NUMBER_FORMS)}\n"
        problem = "'.*' is not a plain decimal number"
    else:
        text = filler + nest + f"{indent}a: 1\n{indent}b: 2\n{indent}a: 3\n"
        problem = "duplicate key 'a'"
    expected_line = line + depth - 1 + (2 if "duplicate" in problem else 0)
    with pytest.raises(YamlFileError, match=rf"^f\.yaml, line {expected_line}: {problem}"):
        loads(text, "f.yaml")


DIGITS_ELSEWHERE = "٠١٢٣٤٥٦٧٨٩۰۱۲۳۴۵۶۷۸۹०१२३४५६७८९０１２３"


@pytest.mark.parametrize("seed", range(60))
def test_a_seed_is_plain_ascii_digits_in_range(seed: int) -> None:
    rng = random.Random(8000 + seed)
    kind = rng.choice(["plain", "too large", "other digits", "underscore", "sign or space"])
    if kind == "plain":
        value = rng.randrange(MAX_SEED + 1)
        assert seed_number(str(value)) == value
        return
    text = {
        "too large": str(rng.choice([MAX_SEED + 1, 2**31, 2**70, 10**400])),
        "other digits": "".join(rng.choice(DIGITS_ELSEWHERE + "0123") for _ in range(rng.randrange(1, 4))),
        "underscore": "1_0" if rng.random() < 0.5 else "2_000",
        "sign or space": rng.choice(["+3", "-3", " 3", "3 ", "3.0", "0x3", ""]),
    }[kind]
    if kind == "other digits" and text.isascii():
        text = "٣" + text
    with pytest.raises(ValueError, match="not a seed"):
        seed_number(text)


def bounded_rules():
    for scenario, spec in PARAMS.items():
        for key, entry in spec.items():
            for sub, param in (entry.items() if isinstance(entry, dict) else [(None, entry)]):
                if isinstance(param.rule, (Count, Real)) and param.rule.high is not None:
                    yield scenario, key, sub, param.rule


@pytest.mark.parametrize("seed", range(40))
def test_sizes_beyond_their_bounds_and_overflowing_numbers_are_named(seed: int) -> None:
    rng = random.Random(9000 + seed)
    scenario, key, sub, rule = rng.choice(list(bounded_rules()))
    value = rng.choice([rule.high + 1, int(rule.high) * 10**rng.randrange(1, 30), 10**rng.randrange(309, 500), f"1e{rng.randrange(309, 400)}"])
    name = key if sub is None else f"{key}.{sub}"
    with pytest.raises(ValueError, match=rf"parameter '{name}' .*must be"):
        resolve_params(scenario, {key: value} if sub is None else {key: {sub: value}})


def test_every_count_has_an_upper_bound_with_its_reason() -> None:
    counts = [(s, k, p.rule) for s, spec in PARAMS.items() for k, p in spec.items() if not isinstance(p, dict) and isinstance(p.rule, Count)]
    assert counts and all(rule.high is not None and rule.why for _, _, rule in counts)


@pytest.mark.parametrize("seed", range(20))
def test_config_numbers_that_overflow_are_named(seed: int) -> None:
    rng = random.Random(10000 + seed)
    path = rng.choice([["bootstrap", "seed"], ["claims", "order_of_magnitude"], ["scenarios", "nav-fixed", "params", "goal_radius_m"]])
    config: dict = {}
    node = config
    for part in path[:-1]:
        node = node.setdefault(part, {})
    node[path[-1]] = 10 ** rng.randrange(20, 500) * rng.choice([1, -1])
    with pytest.raises(config_check.ConfigError, match=rf"config {'.'.join(path)}: .* is too large"):
        config_check.check_values(config)


def test_a_zip_that_is_not_a_trace_is_named(tmp_path: Path) -> None:
    path = tmp_path / "x.npz"
    with zipfile.ZipFile(path, "w") as archive:
        archive.writestr("other.txt", "not an array")
    with pytest.raises(DamagedResult, match=r"x\.npz: not a complete trace"):
        load_trace(path)


def test_a_readings_cells_file_may_hold_no_rows_but_not_be_cut(tmp_path: Path) -> None:
    """A reading of a scenario without paper tables (the standoff) has no table cells: its
    cells.csv is a header alone, which is complete; without its header it is still damaged."""
    from arhc.report import checked_files

    cells = tmp_path / "results" / "readings" / "standoff-speed-16" / "cells.csv"
    cells.parent.mkdir(parents=True)
    cells.write_text("cell,value,ci_low,ci_high\n")
    assert checked_files.read_csv(cells).empty
    cells.write_text("")
    with pytest.raises(checked_files.DamagedFile, match="empty"):
        checked_files.read_csv(cells)
    main_cells = tmp_path / "report" / "data" / "compare" / "cells.csv"
    main_cells.parent.mkdir(parents=True)
    main_cells.write_text("cell,value\n")
    with pytest.raises(checked_files.DamagedFile):
        checked_files.read_csv(main_cells)

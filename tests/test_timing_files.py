"""Timing lives in files of its own: a second run of the same seeds changes only those.

The machine-independent form of "a second clean run changes nothing but timing": the same legs
with every timing column (CPU and wall seconds, ``arhc.run_result.is_timing``) multiplied by random
factors must give byte-identical non-timing files, and the timing file must carry the change.
"""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from arhc.report import aggregate, tolerance
from arhc.report.checked_files import DamagedFile
from arhc.run_result import is_timing, is_timing_column

DATA = Path(__file__).resolve().parent.parent / "report" / "data"


def _legs(rows: int = 12) -> pd.DataFrame:
    rng = np.random.default_rng(3)
    return pd.DataFrame(
        {
            "scenario": "nav-fixed",
            "setting": np.repeat(["Short", "Long"], rows // 2),
            "seed": np.tile(np.arange(rows // 4), 4),
            "leg": np.tile(np.repeat(["there", "back"], rows // 4), 2),
            "cost": rng.uniform(4e4, 6e4, rows),
            "stage_evaluations": rng.integers(10_000, 90_000, rows),
            "comp_s": rng.uniform(0.01, 0.1, rows),
            "run_comp_s": rng.uniform(0.02, 0.2, rows),
            "wall_s": rng.uniform(0.1, 0.5, rows),
            "reached": True,
        }
    )


def _perturbed(frame: pd.DataFrame, seed: int) -> pd.DataFrame:
    """The frame with every timing column times factors in [0.7, 1.3] (another machine's load)."""
    rng = np.random.default_rng(seed)
    out = frame.copy()
    for column in aggregate.timing_columns(frame):
        out[column] = out[column] * rng.uniform(0.7, 1.3, len(out))
    return out


def test_timing_columns_are_exactly_the_timing_keys():
    frame = _legs()
    assert aggregate.timing_columns(frame) == ["comp_s", "run_comp_s", "wall_s"]
    assert all(is_timing(c.removeprefix("run_")) for c in aggregate.timing_columns(frame))


def test_write_legs_puts_timing_beside_and_read_legs_joins_it_back(tmp_path):
    frame = _legs()
    timing_path = aggregate.write_legs(frame, tmp_path / "legs.csv")
    assert timing_path == tmp_path / "timing.csv"
    legs_only = pd.read_csv(tmp_path / "legs.csv")
    assert not aggregate.timing_columns(legs_only)
    assert list(pd.read_csv(timing_path).columns) == [*aggregate.KEYS, "comp_s", "run_comp_s", "wall_s"]
    back = aggregate.read_frame(tmp_path / "legs.csv")
    pd.testing.assert_frame_equal(back[frame.columns], frame, check_dtype=False)


@pytest.mark.parametrize("seed", range(5))
def test_perturbed_timing_changes_only_the_timing_file(tmp_path, seed):
    frame = _legs()
    first, second = tmp_path / "a", tmp_path / "b"
    first.mkdir(), second.mkdir()
    aggregate.write_legs(frame, first / "legs.csv")
    aggregate.write_legs(_perturbed(frame, seed), second / "legs.csv")
    assert (first / "legs.csv").read_bytes() == (second / "legs.csv").read_bytes()
    assert (first / "timing.csv").read_bytes() != (second / "timing.csv").read_bytes()


@pytest.mark.parametrize("seed", range(3))
def test_summaries_of_perturbed_timing_differ_only_in_their_timing_files(tmp_path, seed):
    """The summaries still show the CPU seconds (in their own files) and only those files move."""
    frame = _legs(24)
    bootstrap = aggregate.Bootstrap(resamples=200, seed=0)
    written = {}
    for name, legs in (("a", frame), ("b", _perturbed(frame, seed))):
        names = [tmp_path / f"{name}.{ext}" for ext in ("csv", "md", "timing.csv", "timing.md")]
        aggregate.write_summary(aggregate.summary_table(legs, bootstrap), *names)
        written[name] = [path.read_bytes() for path in names]
    assert written["a"][:2] == written["b"][:2]  # summary CSV and Markdown: byte-identical
    assert written["a"][2] != written["b"][2] and written["a"][3] != written["b"][3]
    main, timing = pd.read_csv(tmp_path / "a.csv"), pd.read_csv(tmp_path / "a.timing.csv")
    assert not main["metric"].map(is_timing_column).any()
    assert set(timing["metric"]) == {"comp_s", "run_comp_s", "wall_s"}
    assert "comp_s [s] mean (median)" in (tmp_path / "a.timing.md").read_text()


def test_a_timing_file_of_other_rows_is_refused(tmp_path):
    frame = _legs()
    aggregate.write_legs(frame, tmp_path / "legs.csv")
    timing = pd.read_csv(tmp_path / "timing.csv")
    timing.iloc[::-1].to_csv(tmp_path / "timing.csv", index=False)
    with pytest.raises(DamagedFile, match="not the rows of legs.csv"):
        aggregate.read_frame(tmp_path / "legs.csv")


@pytest.mark.skipif(not (DATA / "nav-fixed" / "timing.csv").exists(), reason="no committed timing.csv")
def test_committed_legs_hold_no_timing_and_their_timing_files_match():
    paths = sorted([*DATA.glob("*/legs.csv"), *DATA.glob("readings/*/*/legs.csv")])
    assert paths
    for path in paths:
        assert not aggregate.timing_columns(pd.read_csv(path)), path
        assert "comp_s" in aggregate.read_frame(path).columns, path


# -- tables, compared cells, claims, the reports and the kept run copies (issue 27) ---------------
ROOT = DATA.parent.parent
COMMITTED = pytest.mark.skipif(not (DATA / "nav-fixed" / "timing.csv").exists(), reason="no committed report/data")


def _table2_files(folder: Path, legs: pd.DataFrame) -> dict[str, bytes]:
    """Table 2 and its compared cells from ``legs`` (nav-fixed), written as the pipeline writes them."""
    folder.mkdir()
    aggregate.write_legs(legs, folder / "legs.csv")
    cells = aggregate.build_table(
        "table2", {"nav-fixed": folder / "legs.csv"}, {"nav-fixed": DATA / "nav-fixed" / "params.json"},
        ROOT / "config" / "paper_values.yaml", aggregate.Bootstrap(resamples=200, seed=0),
    )
    names = ["table2.csv", "table2.md", "table2-timing.csv", "table2-timing.md"]
    aggregate.write_table(cells, *(folder / name for name in names))
    compared = tolerance.compare_tables([folder / "table2.csv"], ROOT / "config" / "paper_values.yaml",
                                        ROOT / "config" / "tolerances.yaml", ROOT / "config" / "regression_bands.yaml")
    aggregate.write_split(compared, compared["cell"].map(aggregate.is_timing_cell), folder / "cells.csv")
    return {name: (folder / name).read_bytes() for name in [*names, "cells.csv", "cells-timing.csv"]}


@COMMITTED
@pytest.mark.parametrize("seed", range(2))
def test_table2_and_its_cells_of_perturbed_timing_differ_only_in_their_timing_files(tmp_path, seed):
    legs = aggregate.read_frame(DATA / "nav-fixed" / "legs.csv")
    first, second = _table2_files(tmp_path / "a", legs), _table2_files(tmp_path / "b", _perturbed(legs, seed))
    differ = sorted(name for name in first if first[name] != second[name])
    assert differ == ["cells-timing.csv", "table2-timing.csv", "table2-timing.md"]
    main, timing = pd.read_csv(tmp_path / "a" / "table2.csv"), pd.read_csv(tmp_path / "a" / "table2-timing.csv")
    assert set(timing["column"]) == {"comp_there", "comp_back", "comp_there_ratio", "comp_back_ratio"}
    assert not main["column"].map(aggregate.is_timing_cell).any() and "stage_evals_there_ratio" in set(main["column"])
    # the checked reader gives every cell back, CPU seconds with the tolerance kinds they had
    cells = aggregate.read_frame(tmp_path / "a" / "cells.csv", timing=True)
    assert len(cells) == len(main) + len(timing)
    assert set(cells.loc[cells["cell"].map(aggregate.is_timing_cell), "kind"]) <= {"not_compared", "deviates", "factor"}


def test_timing_cells_are_the_cpu_second_columns_only():
    assert aggregate.TIMING_CELL_COLUMNS == {"comp_there", "comp_back", "comp_there_ratio", "comp_back_ratio"}
    assert aggregate.is_timing_cell("table2.Long.comp_back_ratio") and aggregate.is_timing_cell("comp_there")
    assert not any(map(aggregate.is_timing_cell, ["table2.Long.stage_evals_back_ratio", "table2.Short.cost_there",
                                                  "table2.Long.evals_there_ratio", "table6.Case1.cap_m"]))


@COMMITTED
def test_the_reports_count_every_cell_but_list_cpu_seconds_only_in_timing_files():
    from arhc.report import html_report, markdown_report

    cells = aggregate.read_frame(DATA / "compare" / "cells.csv", timing=True)
    reruns = aggregate.read_frame(DATA / "compare" / "reruns.csv")
    timing = cells[cells["cell"].map(aggregate.is_timing_cell)]
    assert len(timing) and len(cells) == len(pd.read_csv(DATA / "compare" / "cells.csv")) + len(timing)
    sentence = tolerance.counts_sentence(cells, reruns)
    for section in (markdown_report.tolerance_section(cells, reruns), html_report.deviations_section(cells, reruns)):
        assert sentence.split(":")[0] in section.replace("\n", " ")  # "<all> table cells with a paper value"
        plain = section.replace("\\", "")
        assert not [cell for cell in timing["cell"] if cell in plain]
    assert tolerance.check_message(cells, reruns).split(".  ", 1)[1].startswith(sentence.split(":")[0])


@COMMITTED
def test_committed_claims_hold_no_timing_test_and_the_timing_file_only_those():
    main, timing = pd.read_csv(DATA / "claims.csv"), pd.read_csv(DATA / "claims-timing.csv")
    assert (main["role"] != "timing").all() and len(timing) and (timing["role"] == "timing").all()
    both = aggregate.read_frame(DATA / "claims.csv", timing=True)
    assert len(both) == len(main) + len(timing) and (both["level"] == "claim").sum() == (main["level"] == "claim").sum()


def _timing_keys(value, where=""):
    if isinstance(value, dict):
        return [f"{where}.{k}" for k in value if is_timing(k)] + [
            key for k, v in value.items() for key in _timing_keys(v, f"{where}.{k}")]
    if isinstance(value, list):
        return [key for i, v in enumerate(value) for key in _timing_keys(v, f"{where}[{i}]")]
    return []


@COMMITTED
def test_committed_run_copies_hold_no_timing_and_still_load(tmp_path):
    import json

    from arhc.run_result import keep_without_timing, load_run, load_traced_run

    paths = sorted([*(DATA / "runs").rglob("*.json"), *(DATA / "traces").rglob("*.json")])
    assert paths
    assert {str(p): _timing_keys(json.loads(p.read_text())) for p in paths if _timing_keys(json.loads(p.read_text()))} == {}
    trace = paths[-1].with_suffix(".npz")
    load_traced_run(trace, paths[-1])  # the figures' and claims' loader accepts the copies
    # a result as the simulation writes it, with timing: copied, it is the committed copy byte for byte
    result = json.loads(paths[0].read_text())
    with_timing = {**result, "comp_s": 1.5, "wall_s": 2.5, "legs": [{**leg, "comp_s": 0.7} for leg in result["legs"]]}
    source = tmp_path / paths[0].relative_to(DATA)
    source.parent.mkdir(parents=True)
    source.write_text(json.dumps(with_timing))
    with pytest.raises(Exception, match="comp_s"):
        load_run(paths[0])  # a per-seed result must have its timing (the aggregates read it)
    copy = tmp_path / "copy" / paths[0].name
    copy.parent.mkdir()
    keep_without_timing([source], [copy])
    assert copy.read_bytes() == paths[0].read_bytes()


def _config_as_the_snakefile_merges_it() -> dict:
    """config.yaml with config/closest_reading.yaml merged in (the Snakefile's two `configfile:`)."""
    import yaml

    def merge(base: dict, extra: dict) -> dict:
        for key, value in extra.items():
            base[key] = merge(base[key], value) if isinstance(value, dict) and isinstance(base.get(key), dict) else value
        return base

    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    closest = ROOT / "config" / "closest_reading.yaml"
    return merge(config, yaml.safe_load(closest.read_text())) if closest.exists() else config


@COMMITTED
def test_committed_readings_keep_cpu_seconds_in_their_timing_files_only():
    """report/readings.md and readings-timing.md are what rule readings_report writes from the
    committed readings data (its per-reading inputs are their concatenation), and only the timing
    files hold Table 2's CPU-second cells."""
    from arhc.report import closed_loop, paper_readings
    from arhc.report.markdown_report import wrap_prose

    readings_data = DATA / "readings"
    main, timing = pd.read_csv(readings_data / "cells.csv"), pd.read_csv(readings_data / "cells-timing.csv")
    assert not main["cell"].map(aggregate.is_timing_cell).any() and timing["cell"].map(aggregate.is_timing_cell).all()
    section = _config_as_the_snakefile_merges_it()["readings"]
    readings = paper_readings.readings_of(section)
    verdicts = aggregate.read_frame(readings_data / "verdicts.csv")
    cells = aggregate.read_frame(readings_data / "cells.csv", timing=True)
    claims_frame = aggregate.read_frame(DATA / "claims.csv", timing=True)
    is_timing_row = cells["cell"].map(aggregate.is_timing_cell)
    legs = closed_loop.read_legs(sorted(DATA.glob("*/legs.csv")), sorted(readings_data.glob("*/*/legs.csv")))
    loop = closed_loop.closed_loop_rows(legs, sorted({seed for r in readings.values() for seed in r.seeds}))
    text = wrap_prose(paper_readings.markdown(section, readings, verdicts, cells[~is_timing_row], claims_frame,
                                              closed_loop.closed_loop_markdown(loop)))
    assert text == (ROOT / "report" / "readings.md").read_text()
    timing_text = wrap_prose(paper_readings.timing_markdown(cells[is_timing_row], readings))
    assert timing_text == (ROOT / "report" / "readings-timing.md").read_text()
    assert "| comp_there |" in timing_text and "| comp_there |" not in text and "comp_back_ratio" not in text

"""Report writer: job-time accounting and a complete index from small synthetic inputs."""

from __future__ import annotations

import subprocess

import pandas as pd

from arhc.report import markdown_report


def test_the_longest_stretch_splits_at_idle_gaps_and_skips_a_later_small_rerun() -> None:
    jobs = pd.DataFrame(
        {"start": [0.0, 5.0, 500.0, 510.0, 505.0, 2000.0], "end": [10.0, 20.0, 520.0, 530.0, 600.0, 2001.0], "rule": "r"}
    )
    jobs["wall_s"] = jobs["end"] - jobs["start"]
    assert sorted(markdown_report.longest_stretch(jobs, gap_s=60.0)["start"]) == [500.0, 505.0, 510.0]
    assert len(markdown_report.longest_stretch(jobs, gap_s=2000.0)) == 6


def test_job_times_from_benchmark_files(tmp_path) -> None:
    folder = tmp_path / "results" / "benchmarks" / "simulate"
    folder.mkdir(parents=True)
    for name, seconds in (("a.tsv", 2.0), ("b.tsv", 3.0)):
        (folder / name).write_text(f"s\th:m:s\tmax_rss\tcpu_time\n{seconds}\t0:00:0{int(seconds)}\t1.0\t{seconds / 2}\n")
    per_rule, totals = markdown_report.job_times([folder / "a.tsv", folder / "b.tsv", folder / "missing.tsv"])
    assert per_rule.to_dict("records") == [{"rule": "simulate", "jobs": 2, "wall_s": 5.0, "cpu_s": 2.5}]
    assert totals["jobs"] == 2 and totals["missing"] == 1 and totals["cpu_s"] == 2.5
    (folder / "b.cpu").write_text("2.75\n")  # a job's own record replaces the sampled cpu_time
    per_rule, totals = markdown_report.job_times([folder / "a.tsv", folder / "b.tsv"])
    assert per_rule.loc[0, "cpu_s"] == totals["cpu_s"] == 1.0 + 2.75


def write_sample_index(tmp_path, words: int = 1, benchmarks=()) -> str:
    """Write an index from small synthetic inputs; ``words`` repeats every free text (quotes, reasons...)."""
    (tmp_path / "table2.md").write_text("| | a |\n|---|---|\n| Short | 1 · paper 1 |\n")
    (tmp_path / "summary-nav-fixed.md").write_text("| setting |\n|---|\n| Short |\n")
    params = tmp_path / "nav-fixed" / "params.json"
    params.parent.mkdir()
    params.write_text('{"Short": {"n_trees": 100, "weights": {"w_u0": 0.5}}}')
    claims = pd.DataFrame(
        [
            {"claim": "c1", "level": "claim", "kind": "result", "test": "", "statement": " ".join(["s"] * words), "quote": " ".join(["q"] * words), "source": "Sec. V",
             "verdict": "holds", "n": 3, "note": "", "evidence": " ".join(["1 test(s): 1 holds"] * words), "headline": True,
             "cause": "a cause"},
            {"claim": "c1", "level": "test", "kind": "result", "test": "t", "statement": "s", "quote": "q", "source": "Sec. V",
             "estimate": -1.0, "ci_low": -2.0, "ci_high": -0.5, "hypothesis": "< 0", "n": 3, "verdict": "holds", "note": ""},
        ]
    )
    claims.to_csv(tmp_path / "claims.csv", index=False)
    pd.DataFrame([{"cell": "table2.Short.a", "ours": 1.0, "paper": 2.0, "ci_low": 0.5, "ci_high": 1.5, "kind": "relative",
                   "tol": 0.1, "band_low": None, "band_high": None, "lower_bound": None, "passed": False,
                   "reason": " ".join(["r"] * words)}]).to_csv(tmp_path / "cells.csv", index=False)
    pd.DataFrame([{"rerun": "x", "batch": "y", "identical": True, "difference": ""}]).to_csv(tmp_path / "reruns.csv", index=False)
    config = {"run_label": "test", "seeds": {"first": 0, "count": 3}, "batch_size": {"grid": 1, "readings": 1, "traces": 1},
              "bootstrap": {"resamples": 100, "confidence": 0.95, "seed": 1},
              "assumptions": [" ".join(["an assumption"] * words)], "scenarios": {"nav-fixed": {"params": {"n_trees": 100}}}}
    out = tmp_path / "report" / "index.md"
    markdown_report.write_index(
        out, tables=[tmp_path / "table2.md"], summaries=[tmp_path / "summary-nav-fixed.md"], figures=[tmp_path / "report/figures/fig06.png"],
        params=[params], claims=tmp_path / "claims.csv", cells=tmp_path / "cells.csv", reruns=tmp_path / "reruns.csv",
        config=config, benchmarks=list(benchmarks), claim_ids=["c1"],
    )
    return out.read_text()


def test_write_index_has_every_section(tmp_path) -> None:
    text = write_sample_index(tmp_path)
    for heading in ("# Reproduction report: test", "## Claims of the paper", "## Comparison with the paper's tables", "## Tables 1-6",
                    "## Figures 4-13", "## Runs per scenario", "## Assumptions", "## Run"):
        assert heading in text
    assert "1 compared with it within their tolerance (relative 1)" in " ".join(text.split()) and "; 1 fail;" in " ".join(text.split())
    assert "table2.Short.a" in text
    assert "| c1 | result | ✅ holds | Sec. V |" in text
    assert "- **c1**: the paper says “q”\n  *Evidence:* 1 test(s): 1 holds" in text
    assert "| table2.Short.a | 1 | 0.5 | 1.5 | 2 | relative | 0.1 |" in text and "- **[R1]** r" in text
    assert "### Figure 6. Navigation with fixed-radius obstacles (nav-fixed)\n\n![fig06](figures/fig06.png)\n\nFinal trajectory cost" in text
    assert "### Table 2. Adaptive parameters" in text
    assert "- an assumption" in text and "| n\\_trees | 100 | config |" in text
    assert "1 of 1 traced re-runs reproduce" in text
    assert "**Machine.** cores:" in text and "snakemake" in text


def _benchmarks(folder, seconds):
    """Snakemake benchmark records (``s``, ``cpu_time``) of two rules with the given job times."""
    paths = []
    for rule, s in zip(("simulate", "claims"), seconds):
        path = folder / "results" / "benchmarks" / f"{rule}.tsv"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(f"s\tcpu_time\n{s}\t{s * 0.9}\n")
        paths.append(path)
    return paths


def test_job_times_and_the_date_go_to_timing_md_only(tmp_path) -> None:
    """Another machine's job times (and another date) change timing.md, never index.md."""
    first, second = tmp_path / "a", tmp_path / "b"
    first.mkdir(), second.mkdir()
    index_a = write_sample_index(first, benchmarks=_benchmarks(first, (12.5, 3.25)))
    index_b = write_sample_index(second, benchmarks=_benchmarks(second, (17.0, 2.5)))
    assert index_a == index_b
    timing_a = (first / "report" / markdown_report.TIMING_PAGE).read_text()
    timing_b = (second / "report" / markdown_report.TIMING_PAGE).read_text()
    assert timing_a != timing_b
    assert "| simulate | 1 | 12.5 |" in timing_a and "Generated 20" in timing_a
    assert "](timing.md)" in index_a and "Generated 20" not in index_a and "| simulate |" not in index_a


def test_the_top_of_the_index_answers_whether_the_paper_reproduces(tmp_path) -> None:
    top = write_sample_index(tmp_path).splitlines()[:30]
    assert top[2] == "## Does the paper reproduce?"
    assert any(line.startswith(r"| ✅ **holds** | “q” (Sec. V; `c1`) | t = -1 \[-2, -0.5\], want \< 0 (n = 3) | – |") for line in top)


def test_index_lines_stay_readable(tmp_path) -> None:
    """Long quotes, evidence, reasons and assumptions go to wrapped lists: no line over 400 characters."""
    text = write_sample_index(tmp_path, words=60)
    assert "r r r" in text and "q q q" in text
    assert max(map(len, text.splitlines())) <= 400


def test_the_revision_is_dirty_for_changed_code_not_for_regenerated_report_files(tmp_path, monkeypatch) -> None:
    def git(*args: str) -> None:
        subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", *args], cwd=tmp_path, check=True, capture_output=True)

    (tmp_path / "report").mkdir()
    (tmp_path / "report/index.md").write_text("old\n")
    (tmp_path / "code.py").write_text("x = 1\n")
    git("init", "-q")
    git("add", ".")
    git("commit", "-qm", "first")
    monkeypatch.chdir(tmp_path / "report")  # the pipeline runs below the root: the rule holds from anywhere
    clean = markdown_report.code_revision()
    assert clean and not clean.endswith("-dirty")
    (tmp_path / "report/index.md").write_text("regenerated\n")
    (tmp_path / "untracked.txt").write_text("scratch\n")
    assert markdown_report.code_revision() == clean
    # the regenerated report and the README committed after the run: still the code's revision
    (tmp_path / "README.md").write_text("the run took 12 min\n")
    git("add", "README.md", "report")
    git("commit", "-qm", "report and README")
    assert markdown_report.code_revision() == clean
    (tmp_path / "code.py").write_text("x = 2\n")
    assert markdown_report.code_revision() == f"{clean}-dirty"
    git("commit", "-qam", "code")
    assert markdown_report.code_revision() not in (clean, f"{clean}-dirty")


def test_counts_and_reason_numbers_are_the_same_in_every_report() -> None:
    """index.md, the HTML front page and the check state one count sentence and one [R<n>] per reason."""
    from pathlib import Path

    from arhc.report import html_report, tolerance

    data = Path(__file__).resolve().parents[1] / "report" / "data" / "compare"
    cells, reruns = pd.read_csv(data / "cells.csv"), pd.read_csv(data / "reruns.csv")
    sentence = tolerance.counts_sentence(cells, reruns)
    markdown = " ".join(markdown_report.tolerance_section(cells, reruns).replace("\\", "").split())  # Markdown escapes _
    html = " ".join(html_report.deviations_section(cells, reruns).replace("\\", "").split())  # rst escapes _
    check = " ".join(tolerance.check_message(cells, reruns).split())
    counts = tolerance.cell_counts(cells)
    assert sum(counts["by_kind"].values()) == counts["cells"] == len(cells)
    assert counts["compared"] + counts["deviating"] + counts["not_compared"] == counts["cells"]
    for text in (markdown, html, check):
        assert " ".join(sentence.split()) in text
    numbers = tolerance.reason_numbers(cells)
    for reason in set(cells.loc[cells["kind"] == "deviates", "reason"]):
        ref = f"[R{numbers[reason]}]"
        first_words = " ".join(reason.split()[:6])
        assert f"**{ref}** {first_words}" in markdown and f"**{ref}** {first_words}" in html


def test_the_report_says_when_the_information_cost_is_inert(tmp_path) -> None:
    """From Table 4's cells: equal mean costs with and without the information cost are called
    inert with the largest relative difference; a 1 % difference is not."""
    import pandas as pd

    from arhc.report.markdown_report import inert_terms_section

    def table(with_info_back: float) -> list[Path]:
        rows = [{"row": "Long", "column": c, "value": v} for c, v in
                (("with_info_there", 50_000.0), ("without_info_there", 50_000.0), ("with_info_back", with_info_back),
                 ("without_info_back", 70_000.0))]
        pd.DataFrame(rows).to_csv(tmp_path / "table4.csv", index=False)
        return [tmp_path / "table4.md"]

    text = inert_terms_section(table(70_000.7))
    assert "is inert under the default" in text and "2 paired cells" in text and "2 differ by less" in text
    assert "Long back, by +0.0010 %" in text
    # one cell of two above the threshold is not "nearly" inert: that takes most cells
    assert "changes the flights" in inert_terms_section(table(70_700.0))
    assert inert_terms_section([tmp_path / "table2.md"]) == ""


def test_the_inert_section_counts_the_paired_legs_and_names_the_largest(tmp_path) -> None:
    """Leg by leg: nav-info against nav-mahalanobis on the same setting, seed and leg; the legs of
    other scenarios and the unpaired ones are left out; the paper's pairs are quoted beside ours."""
    import pandas as pd

    from arhc.report.markdown_report import inert_terms_section

    cells = [("Long", "with_info_there", 50_000.0, 60_000.0), ("Long", "without_info_there", 50_000.0, 58_000.0),
             ("Long", "with_info_back", 70_000.0, 80_000.0), ("Long", "without_info_back", 70_000.0, 72_000.0),
             ("Short", "with_info_there", 50_100.0, 50_000.0), ("Short", "without_info_there", 50_000.0, 50_000.0)]
    pd.DataFrame(cells, columns=["row", "column", "value", "paper"]).to_csv(tmp_path / "table4.csv", index=False)
    legs = pd.DataFrame(
        [(scenario, "Long", seed, "back", cost, time) for seed in range(3)
         for scenario, cost, time in (("nav-info", 60_000.0 if seed == 2 else 70_000.0, 28.75),
                                      ("nav-mahalanobis", 75_000.0 if seed == 2 else 70_000.0, 31.35))]
        + [("nav-fixed", "Long", 0, "back", 1.0, 1.0), ("nav-info", "Short", 0, "there", 5.0, 1.0)],
        columns=["scenario", "setting", "seed", "leg", "cost", "sim_time_s"])
    text = inert_terms_section([tmp_path / "table4.md"], legs)
    assert "is nearly inert under the default" in text and "2 differ by less than 0.1 %" in text
    assert "the largest, Short there, by +0.2000 %" in text
    assert "The paper's pairs differ by 0.0 % to 11.1 % (median 3.4 %)" in text
    assert "2 of 3 paired legs" in text and "Long seed 2 back, by -20.0 %" in text
    assert "(flight time 28.75 s against 31.35 s)" in text

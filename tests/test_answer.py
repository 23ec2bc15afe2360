"""The answer block ("does the paper reproduce?") follows the claims: nothing in it is fixed text
but the causes, which show only beside a verdict that does not hold."""

from __future__ import annotations

import pandas as pd

from arhc.report import answer, html_report

CELLS = pd.DataFrame([
    {"cell": "t.a.x", "kind": "mc_error", "passed": True, "reason": "r1"},
    {"cell": "t.b.x", "kind": "deviates", "passed": True, "reason": "r2"},
    {"cell": "t.c.x", "kind": "not_compared", "passed": True, "reason": "r3"},
])


def claim_rows(claim: str, verdict: str, tests: list[tuple[str, float, float, float, str, str]], headline: bool = True,
               cause: str = "a mechanism", kind: str = "result") -> list[dict]:
    rows = [{"claim": claim, "level": "claim", "kind": kind, "test": "", "quote": f"quote of {claim}", "source": "Sec. V",
             "verdict": verdict, "note": "", "headline": headline, "cause": cause, "role": "", "n": 10}]
    rows += [{"claim": claim, "level": "test", "kind": kind, "test": name, "estimate": est, "ci_low": low, "ci_high": high,
              "hypothesis": "< 0", "n": 10, "verdict": v, "note": "", "role": role, "headline": "", "cause": ""}
             for name, est, low, high, v, role in tests]
    return rows


def frame(*groups: list[dict]) -> pd.DataFrame:
    return pd.DataFrame([row for group in groups for row in group])


def test_the_lines_follow_the_verdicts_and_the_deciding_tests() -> None:
    claims = frame(
        claim_rows("a", "does not hold", [("work A < B", 5.0, 4.0, 6.0, "does not hold", "decides"),
                                          ("cpu A < B", -5.0, -6.0, -4.0, "holds", "timing")]),
        claim_rows("b", "holds", [("x < 0", -1.0, -2.0, -0.5, "holds", "decides")]),
        claim_rows("c", "holds", [("y < 0", -1.0, -2.0, -0.5, "holds", "decides")], headline=False),
        claim_rows("d", "identity", [("z", 0.0, 0.0, 0.0, "holds", "decides")], kind="identity", headline=False),
    )
    rows = answer.headline_rows(claims)
    assert [r["claim"] for r in rows] == ["a", "b"]  # headline claims only, in their order
    assert rows[0]["number"] == "work A < B = 5 [4, 6], want < 0 (n = 10)"  # the deciding test, never the timing one
    assert rows[0]["cause"] == "a mechanism" and rows[1]["cause"] == ""  # a cause only where it does not hold
    paragraph = answer.answer_paragraph(claims, CELLS)
    assert paragraph.startswith("**In part.** Of the paper's 3 sentences tested on the regenerated data, 2 hold, 1 do not")
    assert "1 more are identities" in paragraph and "Of 3 table cells with a paper value, 1 are compared" in paragraph
    flipped = claims.assign(verdict=claims["verdict"].replace({"does not hold": "holds"}))
    assert answer.answer_paragraph(flipped, CELLS).startswith("**Yes.**")


def test_readings_that_change_a_verdict_are_named_beside_it() -> None:
    claims = frame(claim_rows("a", "inconclusive", [("t", 1.0, -1.0, 2.0, "inconclusive", "decides")]))
    readings = pd.DataFrame([
        {"claim": "a", "reading_name": "range-gauss5", "default": "inconclusive", "reading": "holds"},
        {"claim": "a", "reading_name": "spacing-6m", "default": "inconclusive", "reading": "inconclusive"},
    ])
    (row,) = answer.headline_rows(claims, readings)
    assert row["reading"] == "range-gauss5: holds (default inconclusive on its seeds)"
    (unchanged,) = answer.headline_rows(claims, readings.assign(reading="inconclusive"))
    assert unchanged["reading"] == "no reading changes it"


def test_markdown_and_rst_carry_the_same_lines() -> None:
    claims = frame(claim_rows("a", "does not hold", [("work_A < B", 5.0, 4.0, 6.0, "does not hold", "decides")]))
    markdown = answer.answer_markdown(claims, CELLS)
    rst = html_report.answer_block(claims, CELLS)
    assert markdown.startswith("## Does the paper reproduce?\n")
    # results text is escaped for Markdown (arhc/report/markup.py): "\_", "\<" and "\[" render as themselves
    assert r"| ❌ **does not hold** | “quote of a” (Sec. V; `a`) | work\_A \< B = 5 \[4, 6\], want \< 0 (n = 10) | a mechanism | – |" in markdown
    assert rst.startswith("Does the paper reproduce?\n-------------------------\n")
    assert "``a``" in rst and r"work\_A < B = 5" in rst and "Why: a mechanism." in rst

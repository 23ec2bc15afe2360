"""Snakemake's HTML report opened in a headless Chromium: the front page and every entry.

The report is the one ``scripts/test.sh`` builds from the small pipeline
(``snakemake --configfile config/ci.yaml --report output/ci/report.html``); it names it in
``ARHC_HTML_REPORT`` and runs this file.  In a browser, as a reader would: the top of the front page
is inside the window (Snakemake's template centres the front page vertically, so a page taller than
the window overflows upwards, out of reach), every category and subcategory opens, every figure and
page opens with its image loaded or its page shown, and no JavaScript error occurs on the way.
With ``ARHC_HTML_SHOTS`` set to a directory, a screenshot of the front page and of every entry is
saved there.  Skips with the reason when there is no report, no Chromium (``.ci/run`` installs
Debian's ``chromium`` as root with apt-get) or no DevTools client.
"""

from __future__ import annotations

import json
import os
import re
import shutil
from pathlib import Path

import pytest

from browser import Browser, find_chromium

REPORT = os.environ.get("ARHC_HTML_REPORT")
SHOTS = os.environ.get("ARHC_HTML_SHOTS")
WIDTH, HEIGHT = 1280, 900  # a laptop's browser window

if not REPORT:
    pytest.skip("no HTML report to open: scripts/test.sh builds one and sets ARHC_HTML_REPORT", allow_module_level=True)
if find_chromium() is None:
    reason = "apt-get is there: .ci/run installs it as root" if shutil.which("apt-get") else "and no apt-get to install it"
    pytest.skip(f"no Chromium on PATH ({reason})", allow_module_level=True)
pytest.importorskip("websocket", reason="websocket-client (the test extra) drives Chromium")


def shot(browser: Browser, name: str) -> None:
    if SHOTS:
        Path(SHOTS).mkdir(parents=True, exist_ok=True)
        browser.screenshot(Path(SHOTS) / f"{re.sub(r'[^A-Za-z0-9.-]+', '_', name)}.png")


@pytest.fixture(scope="module")
def page():
    """The report loaded in a fresh headless Chromium, its front page rendered."""
    path = Path(REPORT)
    if not path.is_file():
        pytest.fail(f"ARHC_HTML_REPORT={REPORT}: no such file")
    with Browser(WIDTH, HEIGHT) as browser:
        browser.open(path)
        browser.wait_for("typeof app !== 'undefined' && document.querySelector('.prose h1, .prose h2') !== null", "front page")
        browser.settle()
        yield browser


#: Where an element is in the window: its top and bottom edges and the window's height.
BOX = "(el => { const r = el.getBoundingClientRect(); return {top: r.top, bottom: r.bottom, height: innerHeight}; })"


def test_the_top_of_the_front_page_is_in_the_window(page) -> None:
    title = page.evaluate("document.querySelector('.prose h1, .prose h2').textContent")
    box = page.evaluate(f"{BOX}(document.querySelector('.prose h1, .prose h2'))")
    shot(page, "front-page")
    assert 0 <= box["top"] and box["bottom"] <= box["height"], f"first heading {title!r} at {box} (window {WIDTH}x{HEIGHT})"
    assert page.errors == [], "JavaScript errors on the front page"


def categories(page) -> dict[str, dict[str, list[str]]]:
    return page.evaluate("categories")


def test_the_front_page_links_every_category(page) -> None:
    links = page.evaluate("Array.from(document.querySelectorAll('.prose a')).map(a => decodeURIComponent(a.href))")
    named = {match for link in links for match in re.findall(r"app\.showCategory\('([^']*)'\)", link)}
    assert named == set(categories(page)), "the front page's links and the report's categories differ"


def open_entry(page, group: int) -> dict:
    """Click the view button of the ``group``-th entry of the open subcategory; what it shows."""
    button = f"document.querySelectorAll('div[role=group]')[{group}].querySelector('a')"
    href = page.evaluate(f"{button}.getAttribute('href')")
    if href != "#":  # a download link (CSV): its data must be there
        return {"download": href, "path": None}
    page.evaluate(f"{button}.click(), true")
    page.settle()
    return page.evaluate("({path: app.state.resultPath, content: app.state.content, src: app.state.contentPath})")


def check_shown(page, shown: dict, results: dict) -> list[str]:
    """Problems with what an entry shows: an image that does not load or lies partly above the
    window, a page that is empty or lies above the window."""
    if shown["path"] is None:
        return [] if shown["download"].startswith("data:") and len(shown["download"]) > 100 else [f"empty download {shown['download'][:60]}"]
    entry = results[shown["path"]]
    name = entry["name"]
    if shown["src"] != entry["data_uri"]:
        return [f"{name}: the view shows another entry"]
    if shown["content"] == "img":
        page.wait_for(
            "(img => img !== null && img.complete)(document.querySelector('#app img[src^=\"data:\"]'))", f"{name}: image"
        )
        image = page.evaluate("(img => ({width: img.naturalWidth, top: img.getBoundingClientRect().top}))(document.querySelector('#app img[src^=\"data:\"]'))")
        problems = [] if image["width"] > 0 else [f"{name}: the image does not load"]
        problems += [] if image["top"] >= 0 else [f"{name}: the image's top is {-image['top']:.0f} px above the window"]
        return problems
    if shown["content"] == "html":
        frame = page.evaluate(f"{BOX}(document.querySelector('#app iframe'))")
        text = page.evaluate(f"fetch({json.dumps(entry['data_uri'])}).then(r => r.text())")
        problems = [] if "<h1" in text else [f"{name}: the page has no heading"]
        problems += [] if frame["top"] >= 0 else [f"{name}: the page's top is above the window"]
        return problems
    return [f"{name}: shown as {shown['content']!r}"]


def click_menu_item(page, label: str) -> bool:
    """Click the menu item named ``label`` in the navigation bar, as a reader does; False if there is none."""
    return page.evaluate(
        "(label => { const item = Array.from(document.querySelectorAll('nav li a'))"
        f".find(a => a.textContent.trim() === label); if (item) item.click(); return !!item; }})({json.dumps(label)})"
    )


def open_subcategory(page, category: str, subcategory: str, single: bool) -> bool:
    """From the main menu, click the category and (when it has several) the subcategory.

    Always from the main menu: Snakemake's results list keeps the entries it was first drawn with
    when the view switches straight from one subcategory to another, which no reader can do.
    """
    page.evaluate("app.setView({navbarMode: 'menu'}), true")
    page.settle()
    if not click_menu_item(page, category):
        return False
    page.settle()
    if not single:
        if not click_menu_item(page, subcategory):
            return False
        page.settle()
    return True


def test_every_category_subcategory_and_entry_opens(page) -> None:
    results = page.evaluate("results")
    problems, opened = [], set()
    for category, subcategories in categories(page).items():
        for subcategory, paths in subcategories.items():
            before = len(page.errors)
            where = f"{category} -> {subcategory}"
            if not open_subcategory(page, category, subcategory, single=len(subcategories) == 1):
                problems.append(f"{where}: no menu item to open it")
                continue
            groups = page.evaluate("document.querySelectorAll('div[role=group]').length")
            if groups != len(paths):
                problems.append(f"{where}: {groups} entries listed of {len(paths)}")
            for group in range(groups):
                shown = open_entry(page, group)
                problems += [f"{where}: {problem}" for problem in check_shown(page, shown, results)]
                if shown["path"] is not None:
                    opened.add(shown["path"])
                    shot(page, results[shown["path"]]["name"])
            problems += [f"{where}: JavaScript error {error}" for error in page.errors[before:]]
    viewable = {path for path, entry in results.items() if entry["mime_type"] in ("image/png", "text/html")}
    problems += [f"never opened: {results[path]['name']}" for path in sorted(viewable - opened)]
    assert problems == [], "\n".join(problems)
    assert any(results[path]["mime_type"] == "image/png" for path in opened), "no figure was opened"

"""The classroom features in headless Chromium: language switch, b/a sweep animation,
CSV/JSON export and the offline HTML report (the paper figures: test_browser_paper.py)."""

from __future__ import annotations

import json
import re
import zipfile
from collections import Counter
from pathlib import Path
from urllib.parse import parse_qs

import numpy as np
import pytest
from playwright.sync_api import expect

from suspdash.ui.export import _component_html, read_csv
from suspdash.ui.i18n import tr
from suspdash.ui.layout import SWEEP_TICK_MS
from suspdash.ui.readouts import readouts
from suspdash.ui.results import Bundle
from suspdash.ui.urlstate import parse_query
from tests.browser import (
    GRAPHS,
    SETTLE_MS,
    assert_console_clean,
    clocked_page,
    current_marks,
    fingerprint,
    open_app,
    readout_cells,
    readouts_html,
    recorded_page,
    search,
    show_view,
    slider_value,
    traces,
    visible_text,
    wait_for_idle,
    wait_for_plots_change,
    wait_for_search_change,
    wait_for_view,
)

pytestmark = [pytest.mark.browser]

LINK = "?zeta=0.45&m=420&fn=1.3&ba=30000&fin=1.5&Z=20"

#: ASCII words that are names, units or symbols in both languages.
ALLOWED_WORDS = {"suspdash", "English", "CSV", "JSON", "HTML", "zip", "docs", "errata", "RMS",
                 "ISO", "VDV", "MTVV", "min",
                 "rad", "Hz", "kg", "sin", "cos", "exp"}

# The tab redrawn in Japanese: every paper figure's title, or the equations' first paragraph.
JAPANESE_TAB_JS = """
(view) => {
  const ja = /[\u3040-\u30ff\u4e00-\u9fff]/;
  if (view === 'equations') {
    const p = document.querySelector('#equations p');
    return !!p && ja.test(p.innerText) && !!document.querySelector('#equations math');
  }
  const gds = Array.from(document.querySelectorAll('.paper .js-plotly-plot'));
  return gds.length === 14 && gds.every((gd) => gd._fullData && gd._fullData.length
    && gd._fullLayout && ja.test(gd._fullLayout.title.text)
    && gd.querySelector('.gtitle') && ja.test(gd.querySelector('.gtitle').textContent));
}
"""


def english_words(texts: list[str]) -> list[str]:
    joined = re.sub(r"docs/errata\.md", "", " ".join(texts))
    return sorted({w for w in re.findall(r"[A-Za-z]{3,}", joined) if w not in ALLOWED_WORDS})


def numbers(texts: list[str]) -> Counter:
    return Counter(re.findall(r"\d+(?:\.\d+)?", " ".join(texts)))


def choose_language(pg, lang: str) -> None:
    before = search(pg)
    pg.locator(f"#lang-switch input[value={lang}]").check()
    wait_for_search_change(pg, before)
    wait_for_idle(pg)


def wait_for_heading(pg, part: str) -> None:
    """Until the page's heading on the screen reads ``part``."""
    pg.wait_for_function("(p) => Array.from(document.querySelectorAll('h1')).some("
                         "(h) => h.checkVisibility() && h.innerText.includes(p))", arg=part)


def show_tab(pg, view: str, label: str) -> None:
    """Select a tab by its label (it must read ``label``) and wait until it is drawn."""
    expect(pg.locator(f"#tab-{view}")).to_have_text(label)
    show_view(pg, view)


def all_graph_data(pg) -> list:
    """Each graph's traces (name, finite x, finite y) and its current-b/a markers."""
    fin = lambda a: a[np.isfinite(a)].tolist()  # noqa: E731  (a legend-only trace is [nan])
    return [[(t.name, fin(t.x), fin(t.y)) for t in traces(pg, g)]
            + [("marks", *(m.tolist() for m in current_marks(pg, g)))] for g in GRAPHS]


# --------------------------------------------------------------------------------- language

def test_switching_language_translates_every_visible_string_and_keeps_every_number(
        page, live_server):
    open_app(page, live_server, LINK)
    en_live, en_cells, en_data = visible_text(page), readout_cells(page), all_graph_data(page)
    assert "Parameters" in en_live
    choose_language(page, "ja")
    assert search(page) == LINK + "&lang=ja"
    expect(page).to_have_title(tr("ja", "page_title"))
    wait_for_heading(page, "サスペンション")
    ja_live = visible_text(page)
    assert not english_words(ja_live), english_words(ja_live)
    assert numbers(ja_live) == numbers(en_live), (numbers(ja_live) - numbers(en_live),
                                                  numbers(en_live) - numbers(ja_live))
    # the same numbers plotted and in the readouts, under translated labels
    ja_data = all_graph_data(page)
    for g_en, g_ja in zip(en_data, ja_data, strict=True):
        assert [t[1:] for t in g_en] == [t[1:] for t in g_ja]
    row_numbers = lambda cells: [re.findall(r"[−+-]?\d+(?:\.\d+)?(?:×10\S+)?", " ".join(c))  # noqa: E731
                                 for c in cells.values()]
    assert row_numbers(readout_cells(page)) == row_numbers(en_cells)
    assert len(en_cells) >= 15
    assert readouts_html(page) == _component_html(
        readouts(Bundle.of(parse_query(LINK)[0]).live, "ja"))
    # the other tabs, in Japanese
    for view in ("paper", "equations", "design"):
        show_tab(page, view, tr("ja", "tab_" + view))
        words = english_words(visible_text(page))
        assert not words, (view, words)
    # a link with lang=ja opens in Japanese; back to English restores the English text
    page.goto(live_server + "/" + LINK + "&lang=ja")
    wait_for_heading(page, "サスペンション")
    wait_for_idle(page)
    assert not english_words(visible_text(page))
    choose_language(page, "en")
    assert search(page) == LINK
    wait_for_heading(page, "suspension")
    expect(page).to_have_title(tr("en", "page_title"))
    assert_console_clean(page)


#: The equations the page shows (MathML).
MATHS_JS = "() => document.querySelectorAll('math:not(#errata math)').length"


@pytest.mark.parametrize("view", ["paper", "equations"])
def test_the_paper_and_equations_tabs_keep_their_numbers_in_japanese(page, live_server, view):
    page.goto(live_server + "/" + LINK + f"&view={view}")
    wait_for_view(page, view)
    en = visible_text(page)
    maths_en = page.evaluate(MATHS_JS)
    assert maths_en > 40 if view == "equations" else maths_en == 0
    choose_language(page, "ja")
    assert search(page) == LINK + f"&lang=ja&view={view}"
    wait_for_heading(page, "サスペンション")
    page.wait_for_function(JAPANESE_TAB_JS, arg=view)
    wait_for_idle(page)
    ja = visible_text(page)
    assert not english_words(ja), english_words(ja)
    assert numbers(ja) == numbers(en), (numbers(ja) - numbers(en), numbers(en) - numbers(ja))
    assert page.evaluate(MATHS_JS) == maths_en
    assert_console_clean(page)


# -------------------------------------------------------------------------------- animation

def test_the_sweep_moves_plots_and_url_is_one_history_entry_and_pause_stops_both(
        browser, live_server):
    with clocked_page(browser) as page:
        open_app(page, live_server, LINK)
        start_ba = slider_value(page, "slider-ba")
        history0 = page.evaluate("history.length")
        button = page.locator("#sweep-button")
        before_url, before_plots = search(page), fingerprint(page)
        button.click()
        expect(button).to_have_attribute("aria-pressed", "true")
        # frames, each a tick on from the last, over more than two of the link's settle
        # windows: the URL and the plots keep moving, and the frames after the first
        # replace the history entry it made
        # (counted in ticks: the page's clock also flows with real time, which a loaded
        # machine stretches)
        seen = set()
        for _ in range(2 * SETTLE_MS // SWEEP_TICK_MS + 1):
            page.clock.run_for(SWEEP_TICK_MS)
            before_url = wait_for_search_change(page, before_url)
            seen.add(parse_query(before_url)[0]["ba"])
            wait_for_plots_change(page, before_plots, graphs=("graph-locus", "graph-kappa"))
            before_plots = fingerprint(page)
        assert len(seen) >= 3, seen
        button.click()
        expect(button).to_have_attribute("aria-pressed", "false")
        wait_for_idle(page)
        # a tick the timer fired as the button was pressed is drawn to its end: the link
        # then holds the slider's value
        page.wait_for_function(
            "() => { const t = document.querySelector('#slider-ba [role=slider]');"
            " const q = new URLSearchParams(window.location.search).get('ba');"
            " return t && q && Math.abs(Math.log10(+q) - +t.getAttribute('aria-valuenow'))"
            " < 1e-5; }")
        wait_for_idle(page)
        paused_url, paused_plots = search(page), fingerprint(page)
        paused_ba = slider_value(page, "slider-ba")
        assert paused_ba != start_ba
        page.clock.run_for(2 * SWEEP_TICK_MS + 100)       # two ticks: nothing may move now
        wait_for_idle(page)
        assert search(page) == paused_url and fingerprint(page) == paused_plots
        assert slider_value(page, "slider-ba") == paused_ba
        assert page.evaluate("history.length") - history0 <= 2
        # what is shown is the URL's state, written to at most 6 significant digits
        ba_text = parse_qs(paused_url.lstrip("?"))["ba"][0]
        assert len(re.sub(r"[^0-9]", "", ba_text.split("e")[0]).strip("0")) <= 6, ba_text
        assert parse_query(paused_url)[0]["ba"] == float(f"{10 ** paused_ba:.6g}")
        assert_console_clean(page)


# The sweep button's visible label: each character that draws as a character no font has
# (U+0378, unassigned), and its icon (drawn by CSS before the word).
_LABEL_JS = """
() => {
  const button = document.getElementById('sweep-button');
  const shown = Array.from(button.querySelectorAll('span'))
    .filter((el) => getComputedStyle(el).display !== 'none');
  const cs = getComputedStyle(button);
  const c = document.createElement('canvas');
  c.width = 96; c.height = 64;
  const ctx = c.getContext('2d', {willReadFrequently: true});
  const draw = (ch) => {
    ctx.clearRect(0, 0, c.width, c.height);
    ctx.font = `${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
    ctx.fillText(ch, 16, 44);
    return Array.from(ctx.getImageData(0, 0, c.width, c.height).data).join();
  };
  const none = draw('\\u0378');
  const text = button.innerText.trim();
  const icon = shown.length === 1 ? getComputedStyle(shown[0], '::before') : null;
  return {text, missing: Array.from(text).filter((ch) => ch.trim() && draw(ch) === none),
          icon: icon ? [icon.content, parseFloat(icon.borderLeftWidth)] : null};
}
"""


def check_sweep_label(pg, word: str) -> None:
    """The sweep button reads ``word`` beside a drawn icon, and every character it shows
    is one the page's fonts have (no empty box)."""
    got = pg.evaluate(_LABEL_JS)
    assert not got["missing"], f"drawn as an empty box: {got}"
    assert got["text"] == word, got
    assert got["icon"] is not None and got["icon"][0] == '""' and got["icon"][1] > 0, got


def test_the_sweep_turns_round_at_the_end_of_the_range(page, live_server):
    """The sweep turns round at 10¹⁰; its button reads Pause, then Play, each beside a
    drawn icon, in characters the page's fonts have."""
    open_app(page, live_server, "?zeta=0.3&m=300&fn=1&ba=8e9&fin=2&Z=29.42")
    page.locator("#sweep-speed input").nth(2).check()        # fast: 0.2 decade per tick
    page.locator("#sweep-button").click()
    expect(page.locator("#sweep-button")).to_have_attribute("aria-pressed", "true")
    check_sweep_label(page, tr("en", "pause"))
    page.wait_for_function(
        "() => +document.querySelector('#slider-ba [role=slider]')"
        ".getAttribute('aria-valuenow') >= 10")
    page.wait_for_function(
        "() => +document.querySelector('#slider-ba [role=slider]')"
        ".getAttribute('aria-valuenow') <= 9.5")
    page.locator("#sweep-button").click()
    expect(page.locator("#sweep-button")).to_have_attribute("aria-pressed", "false")
    check_sweep_label(page, tr("en", "play"))
    wait_for_idle(page)
    assert_console_clean(page)


# ----------------------------------------------------------------------------------- export

def download(pg, kind: str):
    with pg.expect_download() as info:
        pg.locator(f"button[id*='\"index\":\"{kind}\"']").click()
    return info.value


def test_csv_and_json_exports_hold_the_plotted_values(page, live_server, tmp_path):
    open_app(page, live_server, LINK)
    params = parse_query(LINK)[0]
    zip_path = tmp_path / "export.zip"
    dl = download(page, "csv")
    assert dl.suggested_filename == "suspdash-en_zeta-0.45_m-420_fn-1.3_ba-30000_fin-1.5_Z-20.zip"
    dl.save_as(zip_path)
    with zipfile.ZipFile(zip_path) as zf:
        files = {n: zf.read(n).decode("utf-8-sig") for n in zf.namelist()}
    assert {"live-locus.csv", "live-kappa.csv", "live-accel.csv"} <= files.keys()
    assert len([n for n in files if n.startswith("paper-")]) == 14
    assert len([n for n in files if n.startswith("design-")]) == 5
    for name in ("live-accel.csv", "design-readouts.csv", "design-accel.csv"):
        head, _ = read_csv(files[name])
        for token in ("ζ = 0.45", "m = 420 kg", "f_n = 1.3 Hz", "b/a = 30000 kg²",
                      "f_in = 1.5 Hz", "Z = 20 N"):
            assert token in head, (name, head)
    # each live plot's traces, read back, are what the browser plots
    _, locus = read_csv(files["live-locus.csv"])
    plotted = traces(page, "graph-locus")
    f32 = lambda a: np.asarray(a, dtype=np.float32).astype(float)  # noqa: E731
    np.testing.assert_array_equal(f32(locus["Re λ₁ [rad/s]"]), plotted[0].x)
    np.testing.assert_array_equal(f32(locus["Im λ₁ [rad/s]"]), plotted[0].y)
    np.testing.assert_array_equal(f32(locus["Re λ₂ [rad/s]"]), plotted[1].x)
    np.testing.assert_array_equal(f32(locus["Im λ₂ [rad/s]"]), plotted[1].y)
    marks = current_marks(page, "graph-locus")
    np.testing.assert_allclose(locus["current b/a: Re λ [rad/s]"], marks[0], rtol=1e-15)
    np.testing.assert_allclose(locus["current b/a: Im λ [rad/s]"], marks[1], rtol=1e-15)
    _, kappa = read_csv(files["live-kappa.csv"])
    plotted = traces(page, "graph-kappa")
    np.testing.assert_array_equal(f32(kappa["b/a [kg²]"]), plotted[0].x)
    np.testing.assert_array_equal(f32(kappa["κ₁ [–]"]), plotted[0].y)
    np.testing.assert_array_equal(f32(kappa["κ₂ [–]"]), plotted[1].y)
    np.testing.assert_allclose(np.concatenate([kappa["current b/a: κ₁ [–]"],
                                               kappa["current b/a: κ₂ [–]"]]),
                               current_marks(page, "graph-kappa")[1], rtol=1e-15)
    _, accel = read_csv(files["live-accel.csv"])
    plotted = traces(page, "graph-accel")
    np.testing.assert_array_equal(f32(accel["t [s]"]), plotted[0].x)
    np.testing.assert_array_equal(f32(accel["uncontrolled (b/a = 0): ẋ₂ [m/s²]"]), plotted[0].y)
    np.testing.assert_array_equal(f32(accel["with regulator: ẋ₂ [m/s²]"]), plotted[1].y)
    assert plotted[2].y.max() == np.float32(20.0)      # the force: Z, at the pulse's middle
    assert float(np.max(accel["axle force f [N]"])) <= 20.0
    # JSON: the same columns, and the parameters with units
    json_path = tmp_path / "export.json"
    download(page, "json").save_as(json_path)
    doc = json.loads(json_path.read_text(encoding="utf-8"))
    assert {k: v["value"] for k, v in doc["parameters"].items()} == params
    assert doc["parameters"]["m"]["unit"] == "kg"
    assert doc["parameters"]["ba"]["unit"] == "kg²"          # the units as the CSV writes them
    for name, text in files.items():
        _, cols = read_csv(text)
        got = doc["plots"][name.removesuffix(".csv")]["columns"]
        assert got.keys() == cols.keys()
        for col, values in cols.items():
            if isinstance(values, list):     # a name column (the Design readouts)
                assert got[col] == values
                continue
            finite = np.isfinite(values)     # JSON has no inf: null stands for it
            assert [x is None for x in got[col]] == list(~finite), col
            np.testing.assert_array_equal(np.array(got[col], dtype=float)[finite],
                                          values[finite], err_msg=col)
    assert_console_clean(page)


def test_the_html_report_opens_offline_with_every_plot_and_the_pages_numbers(
        page, live_server, browser, tmp_path):
    open_app(page, live_server, LINK + "&lang=ja")
    cells = readout_cells(page)
    report = tmp_path / "report.html"
    download(page, "html").save_as(report)
    assert_console_clean(page)
    html = report.read_text(encoding="utf-8")
    assert html[:15].lower() == "<!doctype html>"
    assert not re.search(r"<script[^>]+src=|<link[^>]+href=", html)   # one self-contained file
    # the readouts in the report are the page's readouts (as innerText shows them)
    flat = re.sub(r"\s+", " ", html)
    for row in cells.values():
        for cell in row:
            assert cell in flat, cell
    offline = browser.new_context(offline=True)
    requests = []
    offline.on("request", lambda r: requests.append(r.url))
    try:
        pg = offline.new_page()
        errors = []
        pg.on("pageerror", lambda e: errors.append(str(e)))
        pg.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        pg.goto(Path(report).as_uri())
        n = pg.evaluate("() => document.querySelectorAll('.plot').length")
        assert n == 3 + 4 + 14              # live, Design, paper
        pg.wait_for_function(
            "() => Array.from(document.querySelectorAll('.plot')).every((gd) =>"
            " gd._fullData && gd._fullData.length > 0 && gd.querySelector('.main-svg'))")
        drawn = pg.evaluate("""() => Array.from(document.querySelectorAll('.plot')).map((gd) =>
            gd._fullData.reduce((n, t) => n + (t.y ? t.y.length : 0), 0))""")
        assert all(k > 0 for k in drawn), drawn
        body = pg.inner_text("body")
        assert "k₁" in body and "κ₁" in body and tr("ja", "tab_equations") in body
        assert not errors, errors
        assert all(u.startswith("file:") or u.startswith("data:") for u in requests), requests
    finally:
        offline.close()


def test_the_toolbar_saves_png_of_a_live_plot_and_svg_of_a_paper_figure(browser_context,
                                                                       live_server):
    for query, graph, suffix in ((LINK, "graph-locus", ".png"),
                                 (LINK + "&view=paper", "graph-paper-3-4", ".svg")):
        with recorded_page(browser_context) as page:     # a page each: nothing aborted
            toolbar_download(page, live_server + "/" + query, graph, suffix)


def toolbar_download(page, url: str, graph: str, suffix: str) -> None:
    """Open ``url``, save ``graph`` from its toolbar: a file named with ``suffix``."""
    page.goto(url)
    page.wait_for_function(
        "(id) => { const gd = document.querySelector('#' + id + ' .js-plotly-plot');"
        " return !!gd && !!gd._fullData && gd._fullData.length > 0; }", arg=graph)
    page.locator(f"#{graph}").hover()
    with page.expect_download() as info:
        page.locator(f"#{graph} .modebar-btn[data-title^='Download plot']").click()
    assert info.value.suggested_filename.endswith(suffix), info.value.suggested_filename
    assert info.value.failure() is None
    assert page.locator(f"#{graph} .modebar-btn[data-title^='Share']").count() == 0
    assert_console_clean(page)

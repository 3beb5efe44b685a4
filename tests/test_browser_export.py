"""Exports and notation in headless Chromium: the report's link reopens the same state, the
downloads carry the Design tab and its settings from the link, the report draws its
equations as MathML on a desk and on a phone, the errata open from the footer in both
languages (MathML too), and no visible text writes ẍ₂ or m/s^1.75."""

from __future__ import annotations

import json
import zipfile
from pathlib import Path
from urllib.parse import urlsplit
from xml.etree import ElementTree

import pytest
from latex2mathml.converter import convert
from playwright.sync_api import expect

from suspdash.ui.equations import ERRATA, erratum_parts
from suspdash.ui.export import read_csv, report_html
from suspdash.ui.i18n import tr
from suspdash.ui.results import Bundle
from suspdash.ui.urlstate import defaults, parse_design, parse_query
from tests.browser import (
    assert_console_clean,
    recorded_page,
    search,
    slider_value,
    wait_for_drawn,
    wait_for_idle,
    wait_for_view,
)
from tests.test_browser_classroom import download
from tests.test_browser_tabs import _CUT_OFF_JS

pytestmark = [pytest.mark.browser]

#: A state with Design settings away from their defaults, a b/a off the slider's grid
#: and the Design tab shown.
STATE = ("?zeta=0.45&m=420&fn=1.3&ba=30000&fin=1.5&Z=20&view=design&cost=stroke&sigma=2"
         "&zmin=0.6&ts=3&wk=0")
DESIGN_GRAPHS = ("graph-design-locus", "graph-design-accel", "graph-design-weighted",
                 "graph-design-frequency")
SLIDERS = {"zeta": "slider-zeta", "m": "slider-m", "f_n": "slider-fn", "f_in": "slider-fin"}


def open_state(pg, base: str, query: str) -> None:
    pg.goto(base + "/" + query)
    wait_for_drawn(pg, DESIGN_GRAPHS)       # the Design tab: the live plots are not shown


def shown_state(pg) -> dict:
    """What the page shows: the sliders, Z, the Design controls and the link."""
    return {
        **{name: slider_value(pg, sid) for name, sid in SLIDERS.items()},
        "ba_exponent": slider_value(pg, "slider-ba"),
        "Z": pg.locator("#input-Z").input_value(),
        "form": pg.locator("#design-form input:checked").get_attribute("value"),
        "sigma": slider_value(pg, "slider-stroke"),
        "zeta_min": pg.locator("#input-zeta-min").input_value(),
        "t_s": pg.locator("#input-ts").input_value(),
        "wk": pg.locator("#check-wk input").is_checked(),
        "search": search(pg),
    }


def test_the_reports_link_reopens_the_same_state(page, live_server, browser_context, tmp_path):
    # in Japanese: the language, too, must come back through the report's link (English,
    # the default, needs nothing in it)
    lang = "ja"
    query = STATE + "&lang=ja"
    open_state(page, live_server, query)
    # a step after the page opened: the report's link is the page's address now
    opened = search(page)
    page.locator("#slider-m [role=slider]").focus()
    page.keyboard.press("ArrowRight")
    page.wait_for_function("(q) => window.location.search !== q", arg=opened)
    wait_for_idle(page)
    before = shown_state(page)
    m = before["m"]
    assert m != 420
    dl = download(page, "html")
    assert dl.suggested_filename == (f"suspdash-{lang}_zeta-0.45_m-{m:g}_fn-1.3_ba-30000"
                                     "_fin-1.5_Z-20.html")
    report = tmp_path / "report.html"
    dl.save_as(report)
    assert_console_clean(page)
    with recorded_page(browser_context) as pg:
        pg.goto(Path(report).as_uri())
        link = pg.locator("a#state-link")
        href = link.get_attribute("href")
        assert link.inner_text() == href
        assert href.startswith(live_server + "/?")          # the page's own address
        # the report holds the Design tab with its settings (σ = 2 of the stroke cost)
        expect(pg.locator("#design-readout")).to_contain_text(tr(lang, "d_vdv"))
        link.click()
        pg.wait_for_url(live_server + "/?*")
        wait_for_drawn(pg, DESIGN_GRAPHS)
        wait_for_idle(pg)
        after = shown_state(pg)
        assert after == before, (before, after)
        assert urlsplit(pg.url).query == urlsplit(href).query
        assert parse_query(after["search"])[0] == {**parse_query(query)[0], "m": m}
        assert parse_design(after["search"])[0] == parse_design(query)[0]
        expect(pg.locator("html")).to_have_attribute("lang", lang)
        assert_console_clean(pg)     # the report's page, then the app it opened


def test_csv_and_json_carry_the_design_tab_with_the_links_settings(page, live_server,
                                                                   tmp_path):
    open_state(page, live_server, STATE)
    zip_path = tmp_path / "export.zip"
    dl = download(page, "csv")
    assert dl.suggested_filename.startswith("suspdash-en_")
    dl.save_as(zip_path)
    with zipfile.ZipFile(zip_path) as zf:
        raw = {n: zf.read(n) for n in zf.namelist()}
    assert all(b.startswith(b"\xef\xbb\xbf") for b in raw.values())
    files = {n: b.decode("utf-8-sig") for n, b in raw.items()}
    for name in ("design-locus", "design-accel", "design-weighted", "design-frequency",
                 "design-readouts"):
        head, cols = read_csv(files[name + ".csv"])
        assert "σ = 2" in head and tr("en", "d_form_stroke") in head, (name, head)
        assert cols, name
    head, cols = read_csv(files["design-locus.csv"])
    assert "ζ_min = 0.6" in head and "T_s = 3 s" in head
    _, freq = read_csv(files["design-frequency.csv"])
    assert "|Wk| [–]" not in freq                          # wk=0: not drawn, not exported
    # the readouts, as the page shows them: VDV of the chosen regulator
    _, ro = read_csv(files["design-readouts.csv"])
    vdv_row = page.evaluate("""() => Array.from(document.querySelectorAll(
        '#design-readouts tr')).find((tr) => tr.querySelector('th')
        && tr.querySelector('th').innerText.startsWith('VDV'))
        .querySelector('td').innerText""")
    from suspdash.ui.format import fmt
    assert fmt(float(ro["VDV over T [m/s¹·⁷⁵]"][0])) == vdv_row
    json_path = tmp_path / "export.json"
    download(page, "json").save_as(json_path)
    doc = json.loads(json_path.read_text(encoding="utf-8"))
    assert doc["design settings"] == {"form": "stroke", "sigma": 2.0, "zeta_min": 0.6,
                                      "t_s [s]": 3.0, "wk": False}
    assert doc["link"] == live_server + "/" + STATE
    assert list(doc["plots"]["design-readouts"]["columns"]) == list(ro)
    assert_console_clean(page)


def test_the_errata_open_from_the_footer(page, live_server):
    """In English, then (the language switched on the same page) in Japanese."""
    page.goto(live_server + "/?view=paper")
    wait_for_view(page, "paper")
    summary = page.locator("#errata summary")
    items = page.locator("#errata-list li")
    for lang in ("en", "ja"):
        if lang == "ja":
            page.locator("#lang-switch input[value=ja]").check()
            page.wait_for_function("() => document.documentElement.lang === 'ja'")
            wait_for_idle(page)
        expect(summary).to_have_text(tr(lang, "errata_title"))
        if lang == "en":
            assert not items.first.is_visible()               # closed until asked for
        if not items.first.is_visible():
            summary.scroll_into_view_if_needed()
            summary.click()
        expect(items.first).to_be_visible()
        expect(items).to_have_count(len(ERRATA))
        expect(page.locator("#errata")).to_contain_text(tr(lang, "errata_intro"))
        # each item: the words of the language and its printed and correct forms as
        # MathML, the elements latex2mathml makes of the Equations tab's TeX, drawn
        shown = page.evaluate(_ITEMS_JS)
        for key, item in zip(ERRATA, shown, strict=True):
            parts = erratum_parts(key, lang)
            tex = [value for kind, value in parts if kind == "tex"]
            assert [m["ns"] for m in item["math"]] == [MATHML_NS] * len(tex) == [MATHML_NS] * 2
            # (HTML writes a no-break space as &nbsp;, which XML does not know)
            assert [canonical(ElementTree.fromstring(m["html"].replace("&nbsp;", "\xa0")))
                    for m in item["math"]] == [
                canonical(ElementTree.fromstring(convert(t))) for t in tex], key
            assert all(m["width"] > 0 and m["height"] > 0 for m in item["math"]), key
            assert item["text"] == "".join(
                value if kind == "text"
                else "".join(ElementTree.fromstring(convert(value)).itertext())
                for kind, value in parts)
            assert "&#x" not in item["text"]
    assert_console_clean(page)


MATHML_NS = "http://www.w3.org/1998/Math/MathML"

# Each errata item: its text, and each <math> in it (namespace, markup, drawn size).
_ITEMS_JS = """
() => Array.from(document.querySelectorAll('#errata-list li')).map((li) => ({
  text: li.textContent,
  math: Array.from(li.querySelectorAll('math')).map((m) => {
    const box = m.getBoundingClientRect();
    return {ns: m.namespaceURI, html: m.outerHTML, width: box.width, height: box.height};
  }),
}))
"""


def canonical(el) -> tuple:
    """An element without namespaces: (tag, attributes but xmlns, text, children, tail)."""
    return (el.tag.rpartition("}")[2], {k: v for k, v in el.attrib.items() if k != "xmlns"},
            el.text or "", [canonical(c) for c in el], el.tail or "")


# Every <math> of the report (namespace, drawn size), and how the equations sit on the screen.
_REPORT_MATH_JS = """
() => ({
  math: Array.from(document.querySelectorAll('math')).map((m) => {
    const box = m.getBoundingClientRect();
    return {ns: m.namespaceURI, width: box.width, height: box.height};
  }),
  pageWidth: document.documentElement.scrollWidth,
  viewWidth: window.innerWidth,
  sectionsRight: Math.max(...Array.from(document.querySelectorAll('section.eqs'))
    .map((s) => s.getBoundingClientRect().right)),
  scrolling: Array.from(document.querySelectorAll('.eq .math'))
    .filter((b) => b.scrollWidth > b.clientWidth + 1).length,
})
"""


#: The report's load event waits for its 21 plots to be drawn (~5 s here, more under load).
REPORT_LOAD_MS = 60_000


@pytest.mark.parametrize("lang", ["en", "ja"])
def test_the_report_draws_its_equations_as_mathml(browser_context, tmp_path, lang):
    """Opened offline, the report draws every equation (MathML, no script) with a size; on a
    phone the page does not scroll sideways: a wide equation scrolls in its own box."""
    html = report_html(Bundle.of(defaults()), lang)
    report = tmp_path / "report.html"
    report.write_text(html, encoding="utf-8")
    with recorded_page(browser_context) as pg:
        for width, height in ((1280, 720), (390, 844)):
            pg.set_viewport_size({"width": width, "height": height})
            pg.goto(report.as_uri(), timeout=REPORT_LOAD_MS)
            seen = pg.evaluate(_REPORT_MATH_JS)
            assert len(seen["math"]) == html.count("<math ") > 60
            assert all(m["ns"] == MATHML_NS for m in seen["math"])
            assert all(m["width"] > 0 and m["height"] > 0 for m in seen["math"])
            assert seen["pageWidth"] <= seen["viewWidth"] == width
            assert seen["sectionsRight"] <= width
            if width < 500:
                assert seen["scrolling"] > 0          # the long ones, in their own box
                # and nothing is cut off (the readouts' unit column, the tables)
                pg.wait_for_function("() => document.querySelectorAll("
                                     "'.js-plotly-plot .main-svg').length > 0")
                assert pg.evaluate(_CUT_OFF_JS, width) == []
        assert_console_clean(pg)


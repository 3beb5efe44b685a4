"""WCAG 2.1 AA in a real headless Chromium: axe-core's check (:func:`axe_violations`,
run by test_browser_tabs.py on every view at each screen size, in both languages);
<html lang> and every control's name follow the language; each plot says its
key numbers in words; the whole page works from the keyboard with a visible focus.

axe-core is the one bundled with axe-playwright-python, injected into pages of a browser
context created with ``bypass_csp=True`` (the app's CSP forbids inline scripts) for these
checks only; every other test here runs under the app's real CSP.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from playwright.sync_api import expect

import suspdash as sd
from suspdash.ui import ids
from suspdash.ui.format import fmt, fmt_pole
from suspdash.ui.i18n import LANG_NAMES, tr
from suspdash.ui.results import Bundle, DesignSettings
from suspdash.ui.state import ba_from_exponent
from suspdash.ui.urlstate import PRESETS, encode_query, parse_query
from tests.browser import (
    assert_console_clean,
    open_app,
    search,
    slider_thumb,
    wait_for_drawn,
    wait_for_idle,
    wait_for_search,
    wait_for_search_change,
)
from tests.test_browser_family import record, wait_for_family
from tests.test_every_figure import contrast as over_contrast

pytestmark = [pytest.mark.browser]

WCAG_AA = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]
VIEWS = ("live", "paper", "equations", "design")
LINK = "?zeta=0.5&m=400&fn=1.5&ba=1e6&fin=3&Z=10"
DESIGN_GRAPHS = {"locus": "graph-design-locus", "accel": "graph-design-accel",
                 "weighted": "graph-design-weighted", "frequency": "graph-design-frequency"}


def _axe_script() -> str:
    import axe_playwright_python

    return (Path(axe_playwright_python.__file__).parent / "axe.min.js").read_text("utf-8")


# axe-core's WCAG rules; its colour-contrast rule over MathML's thousands of elements
# (the Equations tab) takes seconds, so it runs outside <math>, and MATH_COLOURS_JS
# reads what each MathML element stands on instead.
_AXE_JS = """
async (tags) => {
  const only = {type: 'tag', values: tags};
  const rest = await axe.run(document, {runOnly: only, resultTypes: ['violations'],
                                        rules: {'color-contrast': {enabled: false}}});
  const contrast = await axe.run({exclude: [['math']]}, {
    runOnly: {type: 'rule', values: ['color-contrast']}, resultTypes: ['violations']});
  return [...rest.violations, ...contrast.violations];
}
"""

# Each shown MathML element's text colour and the background it stands on (the first
# opaque one up its ancestors; the page's white at the top), once per pair.
MATH_COLOURS_JS = """
() => {
  const seen = new Map();
  const ground = (el) => {
    for (let e = el; e; e = e.parentElement) {
      const bg = getComputedStyle(e).backgroundColor;
      if (bg !== 'rgba(0, 0, 0, 0)' && bg !== 'transparent') return bg;
    }
    return 'rgb(255, 255, 255)';
  };
  for (const m of document.querySelectorAll('math')) {
    if (!m.getClientRects().length) continue;            // not shown
    for (const el of [m, ...m.querySelectorAll('*')]) {
      const s = getComputedStyle(el);
      if (!el.textContent.trim() || s.visibility !== 'visible') continue;
      const key = s.color + '|' + ground(el) + '|' + s.opacity;
      if (!seen.has(key)) seen.set(key, {color: s.color, bg: ground(el), opacity: s.opacity,
                                         text: el.textContent.trim().slice(0, 40)});
    }
  }
  return [...seen.values()];
}
"""


def axe_violations(pg) -> list[dict]:
    """axe-core's WCAG 2.1 A/AA violations on the page as it is now, and MathML text that
    stands less than 4.5:1 against its background (WCAG 1.4.3, read as axe would)."""
    pg.add_script_tag(content=_axe_script())
    found = [{"id": v["id"], "impact": v["impact"], "help": v["help"],
              "nodes": [n["target"] for n in v["nodes"]]}
             for v in pg.evaluate(_AXE_JS, WCAG_AA)]
    for c in pg.evaluate(MATH_COLOURS_JS):
        ratio = over_contrast(c["color"], c["bg"])     # a translucent colour composited
        if ratio < 4.5 or float(c["opacity"]) < 1:
            found.append({"id": "color-contrast", "impact": "serious",
                          "help": f"MathML text in {c['color']} stands {ratio:.2f}:1 on "
                                  f"{c['bg']} (opacity {c['opacity']})",
                          "nodes": [c["text"]]})
    return found


# ------------------------------------------------------------------ language and names

def _lang(pg) -> str:
    return pg.evaluate("document.documentElement.lang")


def switch_language(pg, lang: str) -> None:
    pg.get_by_role("radio", name=LANG_NAMES[lang]).check()
    pg.wait_for_function("(l) => document.documentElement.lang === l", arg=lang)
    wait_for_idle(pg)


#: The description of each slider in its label (i18n key).
SLIDER_NAMES = {ids.SLIDER_ZETA: "what_zeta", ids.SLIDER_M: "what_m", ids.SLIDER_FN: "what_f_n",
                ids.SLIDER_BA: "what_ba", ids.SLIDER_FIN: "what_f_in"}


def check_names(pg, lang: str) -> None:
    """Every control of the live tab is found by its role and its name in ``lang``."""
    for sid, key in SLIDER_NAMES.items():
        thumb = pg.get_by_role("slider", name=tr(lang, key))
        expect(thumb, f"{sid} named in {lang}").to_have_count(1)   # a11y.js names it
        assert thumb.get_attribute("aria-valuenow") == slider_thumb(pg, sid) \
            .get_attribute("aria-valuenow")
        # its number box (a text box: what is typed reaches the app as typed)
        assert pg.get_by_role("textbox", name=tr(lang, key)).count() == 1, (sid, lang)
    assert pg.get_by_role("textbox", name=tr(lang, "what_Z")).count() == 1
    assert pg.get_by_role("radiogroup", name=tr(lang, "language")).count() == 1
    assert pg.get_by_role("radiogroup", name=tr(lang, "speed")).count() == 1
    assert pg.get_by_role("radio", name=tr(lang, "speed_fast")).count() == 1
    assert pg.get_by_role("checkbox", name=tr(lang, "toggle").strip()).count() == 1
    for view in VIEWS:
        assert pg.get_by_role("tab", name=tr(lang, "tab_" + view)).count() == 1
    assert pg.get_by_role("tab", selected=True).count() == 1
    assert pg.get_by_role("button", name=tr(lang, "play")).count() == 1
    assert pg.get_by_role("button", name=tr(lang, "defaults"), exact=True).count() == 1
    assert pg.get_by_role("button", name=tr(lang, "preset_name", fig="4-6")).count() == 1
    assert pg.get_by_role("button", name=tr(lang, "export_csv")).count() == 1
    ba = slider_thumb(pg, ids.SLIDER_BA).get_attribute("aria-valuetext")
    assert ba.endswith(" kg²") and "×10" in ba and "^" not in ba
    # each plot's toolbar speaks the page's language, in at most four Tab stops
    for bar in pg.evaluate(_TOOLBARS_JS, list(LIVE_GRAPHS)):
        assert bar["lang"] == lang and len(bar["titles"]) >= 3, bar
        script = JAPANESE if lang == "ja" else re.compile(r"^[A-Za-z .]+$")
        assert all(script.search(t or "") for t in bar["titles"]), bar
        assert bar["stops"] <= MAX_TOOLBAR_STOPS, bar


LIVE_GRAPHS = (ids.GRAPH_LOCUS, ids.GRAPH_KAPPA, ids.GRAPH_ACCEL)
JAPANESE = re.compile(r"[\u3040-\u30ff\u4e00-\u9fff]")
#: A plot's stops for the Tab key: its toolbar's buttons (save, zoom, pan, reset).
MAX_TOOLBAR_STOPS = 4
# Each graph's toolbar: its buttons' names, the language they are marked in, and how many
# of the graph's elements the Tab key stops at.
_TOOLBARS_JS = """
(ids) => ids.map((id) => {
  const gd = document.querySelector('#' + id + ' .js-plotly-plot');
  const bar = gd.querySelector('.modebar');
  return {id, lang: bar ? bar.closest('[lang]').getAttribute('lang') : null,
          titles: Array.from(gd.querySelectorAll('.modebar-btn'))
            .map((b) => b.getAttribute('data-title')),
          stops: Array.from(gd.querySelectorAll('*'))
            .filter((el) => el.tabIndex >= 0 && !el.disabled).length};
})
"""


def test_html_lang_title_and_every_controls_name_follow_the_language(page, live_server):
    served = page.request.get(live_server + "/?lang=ja").text()   # the first paint's
    assert '<html lang="ja">' in served and f"<title>{tr('ja', 'page_title')}</title>" in served
    open_app(page, live_server, "?lang=ja")
    assert _lang(page) == "ja" and page.title() == tr("ja", "page_title")
    check_names(page, "ja")
    switch_language(page, "en")
    assert page.title() == tr("en", "page_title")
    assert "lang=ja" not in search(page)
    check_names(page, "en")
    assert page.get_by_role("slider", name=tr("ja", "what_zeta")).count() == 0
    switch_language(page, "ja")
    assert page.title() == tr("ja", "page_title") and "lang=ja" in search(page)
    check_names(page, "ja")                      # switched to, as well as opened in
    assert_console_clean(page)


def test_the_ba_slider_says_when_the_regulator_is_off(page, live_server):
    """At b/a = 0 (Fig. 4-5, or the toggle off) 0 is not on the b/a slider (10⁰…10¹⁰ kg²):
    its thumb, where it stays, is hollow and says so in the page's language, as its
    label does; a key press (drawn from the b/a family) turns the regulator on at the
    thumb's value, and all agree."""
    calls = record(page)
    open_app(page, live_server)
    wait_for_family(page, calls)       # Fig. 4-5 has the same family: b/a is drawn from it
    thumb = page.get_by_role("slider", name=tr("en", "what_ba"))
    label = page.locator("#" + ids.BA_VALUE)
    toggle = page.get_by_role("checkbox", name=tr("en", "toggle").strip())
    white = "rgb(255, 255, 255)"
    page.get_by_role("button", name=tr("en", "preset_name", fig="4-5"), exact=True).click()
    expect(label).to_have_text("= 0 kg² (regulator off)")
    expect(thumb).to_have_attribute("aria-valuetext", "0 kg² (regulator off)")
    expect(toggle).not_to_be_checked()
    expect(thumb).to_have_css("background-color", white)    # visibly not in use
    wait_for_idle(page)
    before = search(page)
    calls.clear()
    thumb.focus()
    page.keyboard.press("ArrowRight")
    ba = parse_query(wait_for_search_change(page, before))[0]["ba"]
    assert ba == ba_from_exponent(5.1)        # the thumb stayed at 10⁵; one step on
    expect(toggle).to_be_checked()
    expect(label).to_have_text(f"= {fmt(ba)} kg²")
    expect(thumb).to_have_attribute("aria-valuetext", f"{fmt(ba)} kg²")
    expect(thumb).not_to_have_css("background-color", white)
    wait_for_idle(page)
    assert not [c for c in calls if c["status"] == 200], calls     # drawn in the browser
    # the toggle off, in Japanese: the same, in Japanese
    switch_language(page, "ja")
    page.get_by_role("checkbox", name=tr("ja", "toggle").strip()).uncheck()
    expect(label).to_have_text("= 0 kg² (レギュレータ オフ)")
    expect(page.get_by_role("slider", name=tr("ja", "what_ba"))).to_have_attribute(
        "aria-valuetext", "0 kg² (レギュレータ オフ)")
    assert_console_clean(page)


# ------------------------------------------------------------------ text alternatives

def alt(pg, gid: str) -> str:
    return pg.get_attribute(f"#{ids.graph_box(gid)}", "aria-label") or ""


def check_live_alts(pg, p: dict, lang: str) -> None:
    """The live graphs' text alternatives hold the core's numbers for ``p``."""
    s = sd.Suspension(p["m"], p["f_n"], p["zeta"])
    reg, passive = sd.regulate(s, p["ba"]), sd.regulate(s, 0.0)
    live = Bundle.of(p).live
    locus = alt(pg, ids.GRAPH_LOCUS)
    assert pg.get_by_role("figure", name=tr(lang, "locus_title")).count() == 1
    for pole in (*reg.poles, *passive.poles):
        assert fmt_pole(complex(pole)) in locus, (fmt_pole(complex(pole)), locus)
    assert f"{fmt(sd.critical_ba(s))} kg²" in locus and f"{fmt(p['ba'])} kg²" in locus
    kappa = alt(pg, ids.GRAPH_KAPPA)
    assert f"κ₁ = {fmt(float(reg.kappa1))}" in kappa and f"κ₂ = {fmt(float(reg.kappa2))}" in kappa
    accel = alt(pg, ids.GRAPH_ACCEL)
    assert fmt(live.m_controlled.peak_acceleration) in accel
    assert fmt(live.m_uncontrolled.peak_acceleration) in accel
    assert tr(lang, "accel_title") in accel


def test_each_plot_says_its_key_numbers(page, live_server):
    open_app(page, live_server, LINK)
    p = parse_query(LINK)[0]
    check_live_alts(page, p, "en")
    before = search(page)
    thumb = slider_thumb(page, ids.SLIDER_BA)
    thumb.focus()
    page.keyboard.press("ArrowRight")                  # b/a × 10^0.1: new numbers
    moved = parse_query(wait_for_search_change(page, before))[0]
    wait_for_idle(page)
    check_live_alts(page, moved, "en")
    switch_language(page, "ja")
    check_live_alts(page, moved, "ja")
    crit = sd.critical_ba(sd.Suspension(moved["m"], moved["f_n"], moved["zeta"]))
    assert tr("ja", "alt_critical", ba=fmt(crit)) in alt(page, ids.GRAPH_LOCUS)
    # the Design tab: its four graphs, against the bundle's design results
    page.get_by_role("tab", name=tr("ja", "tab_design")).click()
    wait_for_drawn(page, DESIGN_GRAPHS.values())
    d = Bundle.of(moved, DesignSettings()).design
    accel, weighted = alt(page, DESIGN_GRAPHS["accel"]), alt(page, DESIGN_GRAPHS["weighted"])
    for m, c in zip(d.metrics, d.comfort, strict=True):
        assert fmt(m.peak_acceleration) in accel and fmt(c.a_w) in weighted
    for pole in d.chosen.poles:
        assert fmt_pole(complex(pole)) in alt(page, DESIGN_GRAPHS["locus"])
    assert tr("ja", "d_freq_title") in alt(page, DESIGN_GRAPHS["frequency"])
    # the paper's figures are named by their captions
    page.get_by_role("tab", name=tr("ja", "tab_paper")).click()
    caption = page.locator(f"#{ids.paper_graph('3-4')}-caption")
    caption.wait_for()
    page.wait_for_function("(id) => document.getElementById(id).innerText.length > 0",
                           arg=f"{ids.paper_graph('3-4')}-caption")
    assert page.get_by_role("figure", name=caption.inner_text()).count() == 1
    wait_for_idle(page)
    assert_console_clean(page)


# ---------------------------------------------------------------------- the keyboard

# What has the focus, and how its focus ring looks (computed style).
_FOCUSED_JS = """
() => {
  const el = document.activeElement;
  if (!el || el === document.body) return null;
  const cs = getComputedStyle(el);
  const group = el.closest('.modebar-group');
  return {tag: el.tagName.toLowerCase(), role: el.getAttribute('role'),
          type: el.getAttribute('type'), cls: String(el.className.baseVal ?? el.className),
          id: el.id, style: cs.outlineStyle, width: parseFloat(cs.outlineWidth),
          color: cs.outlineColor,
          shown: group ? parseFloat(getComputedStyle(group).opacity) : 1};
}
"""


def _luminance(rgb: str) -> float:
    r, g, b = (int(float(v)) / 255 for v in rgb[rgb.index("(") + 1:rgb.index(")")]
               .split(",")[:3])
    lin = [c / 12.92 if c <= 0.03928 else ((c + 0.055) / 1.055) ** 2.4 for c in (r, g, b)]
    return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]


def contrast(a: str, b: str) -> float:
    hi, lo = sorted((_luminance(a), _luminance(b)), reverse=True)
    return (hi + 0.05) / (lo + 0.05)


def _kind(f: dict) -> str:
    if "modebar-btn" in f["cls"]:
        return "modebar"
    if f["role"] in ("slider", "tab"):
        return f["role"]
    if f["tag"] == "input":
        return f["type"]
    return f["tag"]


def test_tab_reaches_every_control_with_a_visible_focus(page, live_server):
    open_app(page, live_server)
    page.locator("body").focus()
    seen = {}
    for _ in range(120):
        page.keyboard.press("Tab")
        f = page.evaluate(_FOCUSED_JS)
        if f is None:
            continue
        where = f"{_kind(f)} {f['id'] or f['cls']}"
        assert f["style"] != "none" and f["width"] >= 2, (where, f)
        for bg in ("rgb(255, 255, 255)", "rgb(246, 247, 249)"):   # panel and page
            assert contrast(f["color"], bg) >= 3, (where, f["color"])
        if f["shown"] < 1:          # the modebar fades in (0.3 s) when it gets the focus
            page.wait_for_function("() => getComputedStyle(document.activeElement"
                                   ".closest('.modebar-group')).opacity === '1'")
        seen.setdefault(_kind(f), where)
    for kind in ("tab", "slider", "button", "radio", "checkbox", "text", "modebar"):
        assert kind in seen, (kind, sorted(seen))
    assert_console_clean(page)


def test_the_app_works_from_the_keyboard(page, live_server):
    open_app(page, live_server)
    wait_for_search(page, encode_query(parse_query("")[0]))
    # a slider: the arrow key moves ζ by its step
    before = search(page)
    slider_thumb(page, ids.SLIDER_ZETA).focus()
    page.keyboard.press("ArrowRight")
    assert parse_query(wait_for_search_change(page, before))[0]["zeta"] == pytest.approx(0.31)
    wait_for_idle(page)
    # a tab: arrows move the focus along the tabs, Enter selects
    page.locator(f"#{ids.TAB_LIVE}").focus()
    page.keyboard.press("ArrowRight")
    assert page.evaluate("document.activeElement.id") == ids.TAB_PAPER
    page.keyboard.press("Enter")
    page.wait_for_function("() => window.location.search.includes('view=paper')")
    page.keyboard.press("ArrowLeft")
    page.keyboard.press(" ")
    page.wait_for_function("() => !window.location.search.includes('view=')")
    assert page.get_by_role("tab", selected=True).inner_text() == tr("en", "tab_live")
    wait_for_idle(page)
    # the language: the arrow key in the radio group picks 日本語
    page.get_by_role("radio", name=LANG_NAMES["en"]).focus()
    page.keyboard.press("ArrowRight")
    page.wait_for_function("() => window.location.search.includes('lang=ja')")
    page.wait_for_function("() => document.documentElement.lang === 'ja'")
    wait_for_idle(page)
    # a preset: Enter on its button loads Table 4-1's case
    before = search(page)
    page.get_by_role("button", name=tr("ja", "preset_name", fig="4-6")).focus()
    page.keyboard.press("Enter")
    after = parse_query(wait_for_search_change(page, before))[0]
    assert {k: after[k] for k in ("ba", "f_in")} == {k: PRESETS["Fig. 4-6"][k]
                                                    for k in ("ba", "f_in")}
    wait_for_idle(page)
    assert_console_clean(page)

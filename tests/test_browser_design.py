"""The Design tab in headless Chromium: the cost selector, the comfort readouts and the
frequency plot show the core's numbers."""

from __future__ import annotations

import numpy as np
import pytest
from playwright.sync_api import expect

import suspdash as sd
from suspdash.ui.figures import SWEEP_BA
from suspdash.ui.format import fmt
from suspdash.ui.i18n import tr
from suspdash.ui.results import DESIGN_SAMPLES as SAMPLES
from suspdash.ui.results import FREQS
from suspdash.ui.urlstate import parse_query
from tests.browser import (
    assert_close,
    assert_console_clean,
    fingerprint,
    show_view,
    traces,
    wait_for_drawn,
    wait_for_idle,
    wait_for_plots_change,
)

pytestmark = [pytest.mark.browser]

LINK = "?zeta=0.45&m=420&fn=1.3&ba=30000&fin=1.5&Z=20&view=design"
P = parse_query(LINK)[0]
S = sd.Suspension(P["m"], P["f_n"], P["zeta"])
GRAPHS = ("graph-design-locus", "graph-design-accel", "graph-design-weighted",
          "graph-design-frequency")
RTOL = 2e-6

def drawn(pg):
    wait_for_drawn(pg, GRAPHS)


def blue(pg, graph):
    """The chosen regulator's curves (drawn in blue)."""
    colors = pg.evaluate("(id) => document.querySelector('#' + id + ' .js-plotly-plot')"
                         "._fullData.map((t) => t.line ? t.line.color : null)", graph)
    return [t for t, c in zip(traces(pg, graph), colors, strict=True) if c == "#0072B2"]


def readout(pg, label: str) -> list[str]:
    return pg.evaluate("""(label) => {
      for (const tr of document.querySelectorAll('#design-readouts tr')) {
        const th = tr.querySelector('th[scope=row]');
        if (th && th.innerText.trim() === label)
          return Array.from(tr.querySelectorAll('td')).map((td) => td.innerText.trim());
      }
      return null; }""", label)


def test_the_cost_selector_moves_locus_waveform_and_comfort(page, live_server):
    page.goto(live_server + "/" + LINK)
    drawn(page)
    for form, sigma in (("true", 0.0), ("stroke", 1.0), ("paper", 0.0)):
        if form != "true":
            before = fingerprint(page, GRAPHS)
            page.locator(f"#design-form input[value={form}]").check()
            wait_for_plots_change(page, before, graphs=("graph-design-locus",))
            wait_for_idle(page)
        chosen = sd.lq_regulate(S, SWEEP_BA, form=form, stroke=sigma)
        branches = blue(page, "graph-design-locus")
        assert len(branches) == 2, form
        for i, branch in enumerate(branches):
            assert_close(branch.x, chosen.poles[:, i].real, f"{form}: Re λ", RTOL)
            assert_close(branch.y, chosen.poles[:, i].imag, f"{form}: Im λ", RTOL)
        # the stroke weight is in use only for (c)
        disabled = page.locator("#slider-stroke .dash-slider-root").get_attribute("aria-disabled")
        assert (disabled == "true") == (form != "stroke"), (form, disabled)
        assert page.locator("#input-stroke").is_disabled() == (form != "stroke")
        # waveform and comfort of the chosen regulator, against the core
        now = sd.lq_regulate(S, P["ba"], form=form, stroke=sigma)
        acc = blue(page, "graph-design-accel")[0]
        assert acc.x.size == SAMPLES
        grid = np.linspace(0.0, float(acc.x[-1]), SAMPLES)
        resp = sd.gain_response(S, float(now.k1), float(now.k2), P["f_in"], P["Z"], grid)
        assert_close(acc.y, resp.acceleration, f"{form}: ẋ₂", RTOL)
        cm = sd.comfort_metrics(grid, resp.acceleration)
        assert_close(blue(page, "graph-design-weighted")[0].y, cm.weighted, f"{form}: a_w(t)",
                     RTOL)
        assert readout(page, tr("en", "d_aw"))[0] == fmt(cm.a_w)
        assert readout(page, tr("en", "d_vdv"))[0] == fmt(cm.vdv)
        # ... over the duration the caption states: the plotted window
        caption = page.locator("#design-readouts caption").inner_text()
        assert f"T = {fmt(cm.duration)} s" in caption and cm.duration == acc.x[-1]
        assert readout(page, "MTVV (1 s)")[0] == fmt(cm.mtvv)
        assert readout(page, "k₁")[0] == fmt(float(now.k1))
        # the frequency response of the chosen gains
        h = blue(page, "graph-design-frequency")[0]
        assert_close(h.x, FREQS, "f", RTOL)
        assert_close(h.y, np.abs(sd.acceleration_response(S, FREQS, float(now.k1),
                                                          float(now.k2))), f"{form}: |H|", RTOL)
    assert_console_clean(page)


def test_the_frequency_plot_marks_f_in_and_shows_wk_on_request(page, live_server):
    page.goto(live_server + "/" + LINK)
    drawn(page)
    names = lambda: [t.name for t in traces(page, "graph-design-frequency")]  # noqa: E731
    assert "|Wk| (ISO 2631-1)" in names()
    wk = next(t for t in traces(page, "graph-design-frequency") if t.name.startswith("|Wk|"))
    assert_close(wk.y, np.abs(sd.wk_response(FREQS)), "|Wk|", RTOL)
    spectrum = next(t for t in traces(page, "graph-design-frequency") if "|F|" in t.name)
    assert_close(spectrum.y, np.abs(sd.half_sine_spectrum(FREQS, P["f_in"], P["Z"])), "|F|",
                 RTOL)
    page.locator("#check-wk input").uncheck()
    page.wait_for_function("() => !Array.from(document.querySelector("
                           "'#graph-design-frequency .js-plotly-plot')._fullData)"
                           ".some((t) => t.name.startsWith('|Wk|'))")
    x0 = page.evaluate("() => document.querySelector('#graph-design-frequency .js-plotly-plot')"
                       "._fullLayout.shapes[0].x0")
    assert x0 == P["f_in"]
    # a bad requirement is named, the last accepted kept and read back into its box
    page.locator("#input-ts").fill("0")
    page.locator("#input-ts").press("Enter")
    expect(page.locator("#design-message")).to_contain_text("T_s = '0'")
    expect(page.locator("#design-message")).to_contain_text("0.05 to 60 s; keeping 1.5 s")
    expect(page.locator("#input-ts")).to_have_value("1.5")
    assert_console_clean(page)


def test_the_design_settings_live_in_the_link(page, live_server):
    link = LINK + "&cost=stroke&sigma=2&zmin=0.6&ts=3&wk=0"
    page.goto(live_server + "/" + link)
    drawn(page)
    assert page.locator("#design-form input[value=stroke]").is_checked()
    expect(page.locator("#input-zeta-min")).to_have_value("0.6")
    expect(page.locator("#input-ts")).to_have_value("3")
    assert not page.locator("#check-wk input").is_checked()
    chosen = sd.lq_regulate(S, SWEEP_BA, form="stroke", stroke=2.0)
    assert_close(blue(page, "graph-design-locus")[0].x, chosen.poles[:, 0].real, "Re λ", RTOL)
    # a control writes the link; Back brings the previous settings back
    before = fingerprint(page, GRAPHS)
    page.locator("#design-form input[value=paper]").check()
    page.wait_for_function("() => window.location.search.includes('cost=paper')")
    wait_for_plots_change(page, before, graphs=("graph-design-locus",))
    assert "sigma=2" in page.evaluate("window.location.search")
    page.go_back()
    page.wait_for_function("() => window.location.search.includes('cost=stroke')")
    page.wait_for_function("() => document.querySelector("
                           "'#design-form input[value=stroke]').checked")
    wait_for_idle(page)
    assert_close(blue(page, "graph-design-locus")[0].x, chosen.poles[:, 0].real,
                 "Re λ after Back", RTOL)
    assert_console_clean(page)


def apart(a: dict, b: dict) -> bool:
    """Whether two bounding boxes share no pixel."""
    return a["y"] + a["height"] <= b["y"] or b["y"] + b["height"] <= a["y"] or \
        a["x"] + a["width"] <= b["x"] or b["x"] + b["width"] <= a["x"]


def test_the_messages_and_a_presets_notice_stack_none_covering_another(page, live_server):
    """A rejected parameter and a rejected Design setting at once: both messages on
    screen, one below the other. A preset's notice (no error: announced politely, in
    other colours) with a Design message: the same; each closes on its own."""
    page.goto(live_server + "/" + LINK.replace("fn=1.3", "fn=abc"))
    drawn(page)
    wait_for_idle(page)
    main, design = page.locator("#message"), page.locator("#design-message")
    notice = page.locator("#notice")
    expect(main).to_contain_text("f_n = 'abc' rejected")
    page.locator("#input-zeta-min").fill("abc")
    page.locator("#input-zeta-min").press("Enter")
    expect(design).to_contain_text("ζ_min = 'abc' rejected")
    expect(main).to_contain_text("f_n = 'abc' rejected")
    assert_apart_on_screen(page, main, design)
    # a preset: its notice says what else it set; then a Design message below it
    before = fingerprint(page, GRAPHS)
    page.get_by_role("button", name="Fig. 4-5", exact=True).click()
    expect(notice).to_contain_text("Fig. 4-5 also set ζ = 0.3 (was 0.45), m = 300 kg (was "
                                   "420 kg)")
    assert notice.get_attribute("role") == "status"            # announced, politely
    assert notice.get_attribute("aria-live") == "polite"
    expect(main).to_have_text("")
    wait_for_plots_change(page, before, graphs=GRAPHS)     # the Design tab redrawn
    wait_for_idle(page)
    page.locator("#input-ts").fill("-1")
    page.locator("#input-ts").press("Enter")
    expect(design).to_contain_text("T_s = '-1' rejected")
    expect(notice).to_contain_text("m = 300 kg (was 420 kg)")
    assert_apart_on_screen(page, notice, design)
    colour = "(e) => getComputedStyle(e).borderTopColor"
    assert notice.evaluate(colour) != design.evaluate(colour)
    # closing one leaves the other
    notice.locator(".message-close").click()
    expect(notice).to_be_hidden()
    expect(design).to_contain_text("T_s = '-1' rejected")
    # the Design tab's message goes with its tab
    show_view(page, "live")
    expect(design).to_be_hidden()
    assert_console_clean(page)


def assert_apart_on_screen(pg, *shown) -> None:
    """Each of ``shown`` on screen, in full, and no two sharing a pixel."""
    boxes = [s.bounding_box() for s in shown]
    assert all(b and b["width"] > 0 and b["height"] > 0 for b in boxes), boxes
    view = pg.viewport_size
    assert all(b["y"] >= 0 and b["y"] + b["height"] <= view["height"] for b in boxes), boxes
    assert all(apart(a, b) for i, a in enumerate(boxes) for b in boxes[i + 1:]), boxes

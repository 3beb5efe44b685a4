"""The page's weight and stability as a browser loads it.

- Only the vendored partial plotly.js bundle (and its Japanese locale) is fetched (never
  Dash's plotly.min.js), and it draws the live plots, the paper figures and the Design tab.
- The first paint, before any script has run, is the page's header in the link's
  language (the title, the introduction but in presentation mode, a line saying the plots
  load), and it gives way to the page Dash draws: one header on the screen, then as before.
- No layout shift while loading (Cumulative Layout Shift, the ``layout-shift`` entries of
  a PerformanceObserver, buffered, summed as Chromium scores them): ≤ 0.1 at a desk's
  1280×720 and a phone's 390×844, with the plots' and sliders' code held back until the
  rest of the page has been painted, so each part arrives into a painted page.

Each test opens a fresh browser context: nothing comes from the session's HTTP cache.
"""

from __future__ import annotations

import contextlib
import time

import pytest

from suspdash.ui import ids, plotlyjs
from suspdash.ui.i18n import LANG_NAMES, tr
from tests.browser import (
    GRAPHS,
    TIMEOUT_MS,
    assert_console_clean,
    recorded_page,
    wait_for_drawn,
    wait_for_first_render,
    wait_for_idle,
)
from tests.test_plotlyjs import registered_traces

pytestmark = [pytest.mark.browser]

TARGET_CLS = 0.1
PAPER = [ids.paper_graph(k) for k in ids.PAPER_KEYS]
DESIGN = list(ids.GRAPH_DESIGN.values())

# Layout shifts as Chromium reports them, from the first paint on (buffered), with what
# moved (for the failure message).
_SHIFTS_JS = """
window.__shifts = [];
new PerformanceObserver((list) => {
  for (const e of list.getEntries()) {
    window.__shifts.push({t: Math.round(e.startTime), value: e.value,
      input: e.hadRecentInput,
      moved: (e.sources || []).map((s) => {
        const n = s.node;
        const el = n && n.nodeType === 1 ? n : (n && n.parentElement);
        return el ? el.tagName.toLowerCase() + (el.id ? '#' + el.id : '')
          + (el.className && typeof el.className === 'string'
             ? '.' + el.className.trim().split(/\\s+/).join('.') : '') : '?';
      })});
  }
}).observe({type: 'layout-shift', buffered: true});
"""

_FRAMES_JS = """
() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))
"""


@contextlib.contextmanager
def fresh_page(browser, viewport, init_script: str | None = None):
    context = browser.new_context(viewport=viewport)
    context.set_default_timeout(TIMEOUT_MS)
    context.add_init_script("""
      window.__pending = 0;
      const fetch0 = window.fetch;
      window.fetch = function (...a) {
        window.__pending += 1;
        return fetch0.apply(this, a).finally(() => { window.__pending -= 1; });
      };""")
    if init_script:
        context.add_init_script(init_script)
    try:
        with recorded_page(context) as pg:
            yield pg
    finally:
        context.close()


def test_the_page_loads_only_the_partial_bundle_and_it_draws(browser, live_server):
    with fresh_page(browser, {"width": 1280, "height": 720}) as page:
        urls: list[str] = []
        page.on("request", lambda r: urls.append(r.url))
        page.goto(live_server + "/")
        wait_for_first_render(page)
        wait_for_drawn(page, GRAPHS, min_x=10)
        assert page.evaluate("() => window.Plotly.version") == plotlyjs.version()
        in_page = page.evaluate("() => Object.keys(window.Plotly.PlotSchema.get().traces)")
        assert set(in_page) == registered_traces()
        for tab, graphs in ((ids.TAB_PAPER, PAPER), (ids.TAB_DESIGN, DESIGN)):
            page.locator(f"#{tab}").click()
            wait_for_drawn(page, graphs, min_x=10)
        plotly = [u for u in urls if "plotly" in u.lower()]
        vendored = [plotlyjs.BUNDLE_PATH, *plotlyjs.LOCALES.values()]
        assert len(plotly) == len(vendored) and all(
            path in url for path, url in zip(vendored, plotly, strict=True)), plotly
        assert not any("plotly.min.js" in u for u in urls)
        assert_console_clean(page)


@pytest.mark.parametrize(("lang", "present"), [("en", False), ("ja", True)])
def test_the_first_paint_is_the_header_in_the_links_language(browser, live_server, lang,
                                                              present):
    with fresh_page(browser, {"width": 390, "height": 844}) as page:
        held, released = [], []
        # no script runs until released
        page.route("**/*.js", lambda r: r.continue_() if released else held.append(r))
        page.goto(f"{live_server}/?lang={lang}" + ("&present=1" if present else ""),
                  wait_until="commit")     # the scripts held: "load" never comes
        page.get_by_role("status").wait_for()
        shown = page.locator("h1:visible, p:visible")
        expected = [tr(lang, "title"), *([] if present else [tr(lang, "intro")]),
                    tr(lang, "loading")]
        assert shown.all_inner_texts() == expected
        assert page.get_by_role("status").inner_text() == tr(lang, "loading")
        released.append(True)
        for route in held:
            route.continue_()
        wait_for_first_render(page)
        # Dash's page in place of the first paint: one title, and no loading line
        assert page.locator("h1:visible").all_inner_texts() == [tr(lang, "title")]
        assert page.get_by_text(tr(lang, "loading")).is_hidden()
        assert_console_clean(page)


_BOXES_JS = """
(root) => [...document.querySelectorAll(root + ' .header h1, ' + root + ' .header p')]
  .filter((e) => e.getClientRects().length)          // shown
  .map((e) => { const b = e.getBoundingClientRect(); return [b.x, b.y, b.width, b.height]; })
"""


@pytest.mark.parametrize(("width", "height", "lang", "present"),
                         [(1280, 720, "en", False), (1024, 768, "ja", False),
                          (1280, 720, "ja", True)],
                         ids=["1280x720-en", "1024x768-ja", "1280x720-ja-present"])
def test_the_first_paints_header_stands_where_dashs_will(page, live_server, width, height,
                                                         lang, present):
    """Beside the language switch's room: the title and the introduction are not laid
    out again when Dash draws the page (in presentation mode, the row's height may grow
    by the switch's few pixels: the title keeps its lines)."""
    page.set_viewport_size({"width": width, "height": height})
    held, released = [], []
    page.route("**/*.js", lambda r: r.continue_() if released else held.append(r))
    page.goto(f"{live_server}/?lang={lang}" + ("&present=1" if present else ""),
              wait_until="commit")
    page.get_by_role("status").wait_for()
    # laid out with the style sheet (a layout read before it comes has none)
    page.wait_for_function("() => getComputedStyle(document.querySelector('.skeleton .lang'))"
                           ".visibility === 'hidden'")
    first = page.evaluate(_BOXES_JS, ".skeleton")
    released.append(True)
    for route in held:
        route.continue_()
    wait_for_first_render(page)
    drawn = page.evaluate(_BOXES_JS, "#react-entry-point")
    assert len(first) == len(drawn) == (1 if present else 2)
    for (x0, y0, w0, h0), (x1, y1, w1, h1) in zip(first, drawn, strict=True):
        assert (x0, w0, h0) == pytest.approx((x1, w1, h1), abs=0.5), (first, drawn)
        assert y0 == pytest.approx(y1, abs=3 if present else 0.5), (first, drawn)


# Every different reading of Dash's page, one a frame: its class, title and tab labels.
_READINGS_JS = """
(() => {
  window.__readings = [];
  const look = () => {
    const page = document.querySelector('#react-entry-point .page');
    if (page) {
      const tabs = [...page.querySelectorAll('[id^="tab-"]')].map((t) => t.textContent);
      const now = [page.className, page.querySelector('h1').textContent, ...tabs].join(' | ');
      const seen = window.__readings;
      if (seen[seen.length - 1] !== now) seen.push(now);
    }
    requestAnimationFrame(look);
  };
  requestAnimationFrame(look);
})()
"""


@pytest.mark.parametrize("present", [False, True], ids=["page", "present"])
def test_a_links_language_and_mode_are_the_pages_from_dashs_first_render(page, live_server,
                                                                         present):
    page.add_init_script(_READINGS_JS)
    page.goto(f"{live_server}/?lang=ja" + ("&present=1" if present else ""))
    wait_for_first_render(page)
    wait_for_idle(page)
    tabs = [tr("ja", "tab_" + v) for v in ("live", "paper", "equations", "design")]
    first = " | ".join(["page present" if present else "page", tr("ja", "title"), *tabs])
    assert page.evaluate("window.__readings") == [first]
    assert page.get_by_role("radio", name=LANG_NAMES["ja"]).is_checked()
    assert_console_clean(page)


@pytest.mark.parametrize("viewport", [{"width": 1280, "height": 720},
                                      {"width": 390, "height": 844}],
                         ids=["1280x720", "390x844"])
def test_no_layout_shift_while_the_page_loads(browser, live_server, viewport):
    with fresh_page(browser, viewport, _SHIFTS_JS) as page:
        held = []
        for chunk in ("async-graph.js", "async-slider.js"):
            page.route(f"**/{chunk}", lambda route: held.append(route))
        page.goto(live_server + "/")
        page.locator(".graph-box").first.wait_for()
        page.locator(f"#{ids.TABS}").wait_for()
        deadline = time.monotonic() + TIMEOUT_MS / 1000
        while len(held) < 2:     # both asked for: the page without them is laid out
            assert time.monotonic() < deadline, f"only {len(held)} of the chunks were asked for"
            page.evaluate(_FRAMES_JS)
        page.evaluate(_FRAMES_JS)   # ... and painted
        for route in held:
            route.continue_()
        wait_for_first_render(page)
        wait_for_idle(page)
        page.evaluate(_FRAMES_JS)
        shifts = [s for s in page.evaluate("() => window.__shifts") if not s["input"]]
        cls = sum(s["value"] for s in shifts)
        assert cls <= TARGET_CLS, f"CLS {cls:.3f} at {viewport}: " + "; ".join(
            f"{s['value']:.3f} at {s['t']} ms moving {', '.join(s['moved'][:5])}"
            for s in shifts)
        assert_console_clean(page)

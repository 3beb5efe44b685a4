"""Shared fixtures and helpers for the browser tests (Playwright + Debian's Chromium).

One werkzeug server, one Chromium and one browser context per session, a new
page per test. The page fixture records console errors and warnings, page
errors and failed HTTP responses; every test ends with
:func:`assert_console_clean`.

Waits poll a condition in the page (``page.wait_for_function`` with a JS
function string, or Playwright's ``expect``), never a fixed sleep; where the page itself
waits on time (the link's settle window, the sweep's interval), the test runs Playwright's
clock (:func:`clocked_page`).
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass

import numpy as np
import pytest

from harness import chromium
from harness.chromium import GRAPHS, VIEWPORT, ConsoleLog, record
from harness.server import serve_in_thread

TIMEOUT_MS = 15_000       # any single wait
RENDER_TIMEOUT_MS = 10_000  # the first render of a page (~2 s here)
#: assets/suspdash.js: a change this long after the last one makes a new history entry [ms].
SETTLE_MS = 1000


# ------------------------------------------------------------------------------- fixtures

@pytest.fixture(scope="session")
def live_server():
    """Base URL of ``app.server`` served by werkzeug in a thread, for the whole session."""
    from app import app  # the repo root is on sys.path (rootdir, tests/ is a package)

    with serve_in_thread(app.server) as base:
        yield base


@pytest.fixture(scope="session")
def browser():
    """Headless Debian Chromium, shared by the session. Fails (never skips) without it."""
    why = chromium.missing()
    if why:
        pytest.fail(f"browser tests need Debian's Chromium: {why}", pytrace=False)
    with chromium.launch(chromium.SHARED_PROCESS) as b:
        yield b


_LOGS: dict[int, ConsoleLog] = {}

# Counts the page's fetches in flight (Dash's callback requests), for :func:`wait_for_idle`.
_PENDING_JS = """
(() => {
  window.__pending = 0;
  window.__idleFrames = 0;
  const fetch0 = window.fetch;
  window.fetch = function (...args) {
    window.__pending += 1;
    return fetch0.apply(this, args).finally(() => { window.__pending -= 1; });
  };
})();
"""


@pytest.fixture(scope="session")
def browser_context(browser, live_server):
    """One context for the session: its HTTP cache spares each page Plotly's 4.8 MB, and
    a page of the server's origin kept open (its health check) keeps the origin's
    renderer process alive, so each test's page starts in it
    (:data:`harness.chromium.SHARED_PROCESS`).

    Nothing else is shared between pages: the app keeps its state in the URL and in a
    memory dcc.Store, and sets no cookies.
    """
    context = browser.new_context(viewport=VIEWPORT)
    context.set_default_timeout(TIMEOUT_MS)
    context.add_init_script(_PENDING_JS)
    keeper = context.new_page()
    keeper.goto(f"{live_server}/health")
    try:
        yield context
    finally:
        context.close()


@contextlib.contextmanager
def recorded_page(context):
    """A new page of ``context`` whose console is recorded (:func:`assert_console_clean`),
    closed with the ``with`` block."""
    pg = context.new_page()
    _LOGS[id(pg)] = record(pg)
    try:
        yield pg
    finally:
        _LOGS.pop(id(pg), None)
        pg.close()


@contextlib.contextmanager
def clocked_page(browser, viewport=VIEWPORT, **options):
    """A recorded page in a context of its own whose clock is Playwright's (installed
    before the page loads): time flows as usual until the test runs it on
    (``pg.clock.run_for``, ``pg.clock.fast_forward``). A context of its own because the
    clock is the whole context's; ``options`` are the context's (``has_touch``...)."""
    context = browser.new_context(viewport=viewport, **options)
    context.set_default_timeout(TIMEOUT_MS)
    context.add_init_script(_PENDING_JS)
    context.clock.install()
    try:
        with recorded_page(context) as pg:
            yield pg
    finally:
        context.close()


@pytest.fixture
def page(browser_context):
    """A new 1280×720 page whose console is recorded (see :func:`assert_console_clean`)."""
    with recorded_page(browser_context) as pg:
        yield pg


def console_log(pg) -> ConsoleLog:
    return _LOGS[id(pg)]


def assert_console_clean(pg) -> None:
    """No console error or warning, no page error and no HTTP error so far."""
    problems = console_log(pg).problems
    assert not problems, "the browser console was not clean:\n" + "\n".join(problems)


# --------------------------------------------------------------------------- reading the page

# Fingerprint of the plotted data (names, lengths, sums): cheap to poll, changes with any value.
_FINGERPRINT_JS = """
(ids) => ids.map((id) => {
  const gd = document.querySelector('#' + id + ' .js-plotly-plot');
  if (!gd || !gd._fullData) return null;
  return gd._fullData.map((tr) => {
    const sig = (a) => {
      if (!a) return 'none';
      let s = 0, w = 0;
      for (let i = 0; i < a.length; i++) { s += a[i]; w += (i + 1) * a[i]; }
      return a.length + ':' + s + ':' + w;
    };
    return tr.name + '|' + sig(tr.x) + '|' + sig(tr.y);
  }).join(';') + '#' + JSON.stringify((gd._fullLayout.shapes || []).map(
    (s) => [s.xanchor, s.yanchor, s.x0, s.x1]));
})
"""

# The current-b/a markers (layout shapes named "current-ba"): where Plotly holds them and
# where it drew them, in pixels of the graph, beside where the axes put their anchor.
_MARKS_JS = """
(id) => {
  const gd = document.querySelector('#' + id + ' .js-plotly-plot');
  const fl = gd._fullLayout, box = gd.getBoundingClientRect();
  const out = [];
  fl.shapes.forEach((s, i) => {
    if (s.name !== 'current-ba') return;
    const el = gd.querySelector('.shapelayer path[data-index="' + i + '"]');
    const bb = el.getBoundingClientRect();
    out.push({x: s.xanchor, y: s.yanchor,
              px: bb.x + bb.width / 2 - box.x, py: bb.y + bb.height / 2 - box.y,
              ex: fl.xaxis._offset + fl.xaxis.c2p(s.xanchor),
              ey: fl.yaxis._offset + fl.yaxis.c2p(s.yanchor), width: bb.width});
  });
  return out;
}
"""

_TRACES_JS = """
(id) => {
  const gd = document.querySelector('#' + id + ' .js-plotly-plot');
  return gd._fullData.map((tr) => ({
    name: tr.name,
    x: tr.x ? Array.from(tr.x) : [],
    y: tr.y ? Array.from(tr.y) : [],
  }));
}
"""

# Rendered by the callback: branches, κ curves and both waveforms drawn, readouts filled.
_RENDERED_JS = """
() => {
  const len = (id, i, k) => {
    const gd = document.querySelector('#' + id + ' .js-plotly-plot');
    const tr = gd && gd._fullData && gd._fullData[i];
    return tr && tr[k] ? tr[k].length : 0;
  };
  const ro = document.querySelector('#readout-tables');
  return len('graph-locus', 0, 'x') > 0 && len('graph-kappa', 0, 'y') > 0
    && len('graph-accel', 0, 'y') > 0 && len('graph-accel', 1, 'y') > 0
    && len('graph-accel', 2, 'y') > 0 && !!ro && ro.innerText.includes('k₁');
}
"""


@dataclass
class Trace:
    name: str
    x: np.ndarray
    y: np.ndarray


# Every graph has more than one trace, one of them (with min_x) longer than min_x points.
_DRAWN_JS = """
([ids, minX]) => ids.every((id) => {
  const gd = document.querySelector('#' + id + ' .js-plotly-plot');
  return gd && gd._fullData && gd._fullData.length > 1
    && (!minX || gd._fullData.some((t) => t.x && t.x.length > minX));
})
"""


def wait_for_drawn(pg, graphs, min_x: int = 0) -> None:
    """Until every one of ``graphs`` draws several traces (one with more than ``min_x``
    x values), then until no callback is in flight."""
    pg.wait_for_function(_DRAWN_JS, arg=[list(graphs), min_x])
    wait_for_idle(pg)


def open_app(pg, base: str, query: str = "") -> None:
    """Load the page and wait until the first callback has drawn everything."""
    pg.goto(base + "/" + query)
    wait_for_first_render(pg)


def wait_for_first_render(pg) -> None:
    """Until all plots and the readouts are filled; a clear failure if they never are."""
    from playwright.sync_api import TimeoutError as PlaywrightTimeout

    try:
        pg.wait_for_function(_RENDERED_JS, timeout=RENDER_TIMEOUT_MS)
    except PlaywrightTimeout:
        statuses = console_log(pg).callbacks
        pytest.fail(f"the dashboard at {pg.url} never rendered within "
                    f"{RENDER_TIMEOUT_MS / 1000:g} s: plots and readouts stayed empty "
                    f"(HTTP status of the callback responses: {statuses}; a 204 means a "
                    "PreventUpdate answered the call that superseded the first render)",
                    pytrace=False)


def traces(pg, graph: str) -> list[Trace]:
    """The decoded data of each trace of a graph (``gd._fullData``, float32 → float64)."""
    return [Trace(t["name"], np.asarray(t["x"], dtype=float), np.asarray(t["y"], dtype=float))
            for t in pg.evaluate(_TRACES_JS, graph)]


def current_marks(pg, graph: str) -> tuple[np.ndarray, np.ndarray]:
    """x and y (data units) of a graph's current-b/a markers; each must be drawn where its
    axes put it (within 1 px) and be a circle of at least 10 px."""
    marks = pg.evaluate(_MARKS_JS, graph)
    for m in marks:
        assert abs(m["px"] - m["ex"]) <= 1 and abs(m["py"] - m["ey"]) <= 1, \
            f"{graph}: a current-b/a marker drawn at {m['px']:.1f}, {m['py']:.1f} px, " \
            f"its axes put it at {m['ex']:.1f}, {m['ey']:.1f} px"
        assert m["width"] >= 10, f"{graph}: a current-b/a marker {m['width']:.1f} px wide"
    return (np.array([m["x"] for m in marks], dtype=float),
            np.array([m["y"] for m in marks], dtype=float))


def fingerprint(pg, graphs=GRAPHS) -> list:
    return pg.evaluate(_FINGERPRINT_JS, list(graphs))


def wait_for_search(pg, expected: str) -> None:
    """Until ``window.location.search`` is exactly ``expected``."""
    pg.wait_for_function("(q) => window.location.search === q", arg=expected)


def wait_for_search_change(pg, before: str) -> str:
    pg.wait_for_function("(q) => window.location.search !== q", arg=before)
    return search(pg)


def wait_for_plots_change(pg, before: list, graphs=GRAPHS) -> None:
    """Until every one of ``graphs`` plots other data than in fingerprint ``before``."""
    pg.wait_for_function(
        "([ids, before]) => { const now = (" + _FINGERPRINT_JS + ")(ids);"
        " return now.every((f, i) => f !== null && f !== before[i]); }",
        arg=[list(graphs), before])


def wait_for_text_change(pg, selector: str, before: str) -> None:
    pg.wait_for_function("([sel, t]) => document.querySelector(sel).innerText !== t",
                         arg=[selector, before])


def wait_for_idle(pg, frames: int = 3) -> None:
    """Until no callback request has been in flight for ``frames`` animation frames."""
    pg.evaluate("window.__idleFrames = 0")
    pg.wait_for_function(
        "(n) => { window.__idleFrames = window.__pending === 0 ? window.__idleFrames + 1 : 0;"
        " return window.__idleFrames >= n; }", arg=frames)


# Each tab is drawn when what it shows is there (its callbacks have answered).
VIEW_READY = {
    "live": "() => ['graph-locus', 'graph-kappa', 'graph-accel'].every((id) => {"
            " const gd = document.querySelector('#' + id + ' .js-plotly-plot');"
            " return gd && gd._fullData && gd._fullData.length > 1; })"
            " && document.querySelector('#readout-tables').innerText.includes('k₁')",
    "paper": "() => document.querySelectorAll('.paper figcaption').length === 14"
             " && Array.from(document.querySelectorAll('.paper figure')).every((f) => {"
             " const gd = f.querySelector('.js-plotly-plot');"
             " return gd && gd._fullData && gd._fullData.length > 0"
             " && f.querySelector('figcaption').innerText.length > 0; })",
    "equations": "() => !!document.querySelector('#equations math')",
    "design": "() => document.querySelectorAll('.design .js-plotly-plot').length === 4"
              " && Array.from(document.querySelectorAll('.design .js-plotly-plot'))"
              ".every((gd) => gd._fullData && gd._fullData.length > 1)"
              " && !!document.querySelector('#design-readouts table')",
}


def wait_for_view(pg, view: str) -> None:
    """Until the tab ``view`` (live, paper, equations, design) is drawn and no callback is
    in flight."""
    pg.wait_for_function(VIEW_READY[view])
    wait_for_idle(pg)


def show_view(pg, view: str) -> None:
    """Select the tab ``view`` as a user does (a click) and wait until it is drawn."""
    pg.locator(f"#tab-{view}").click()
    wait_for_view(pg, view)


# Every text node that is rendered (HTML and SVG), in document order, but the axes' tick
# labels: Plotly picks them for the plot's size, which depends on how the title and the
# legend wrap in each language (the plotted values are compared instead).
_VISIBLE_TEXT_JS = """
() => {
  const out = [];
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  const skip = 'script, style, math, .modebar, .xaxislayer-above, .yaxislayer-above';
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const t = n.textContent.trim();
    const el = n.parentElement;
    if (!t || !el || el.closest(skip)) continue;
    const st = getComputedStyle(el);
    if (st.visibility === 'hidden' || st.display === 'none' || el.getClientRects().length === 0)
      continue;
    out.push(t);
  }
  return out;
}
"""


def visible_text(pg, readings: int = 40) -> list[str]:
    """The rendered text once it has stopped changing (Plotly finishes its redraws): read
    again after each spell of animation frames with no callback in flight, until two
    readings agree."""
    before = pg.evaluate(_VISIBLE_TEXT_JS)
    for _ in range(readings):
        wait_for_idle(pg)
        now = pg.evaluate(_VISIBLE_TEXT_JS)
        if now == before:
            return now
        before = now
    raise AssertionError(f"the page text never settled over {readings} readings")


def search(pg) -> str:
    return pg.evaluate("window.location.search")


def rejected_lines(pg) -> list[str]:
    """The lines of the message shown (it must be shown)."""
    from playwright.sync_api import expect

    expect(pg.locator("#message li").first).to_be_visible()
    return [li.inner_text() for li in pg.locator("#message li").all()]


def text(pg, selector: str) -> str:
    return pg.evaluate("(s) => document.querySelector(s).innerText", selector)


def readout_cells(pg) -> dict[str, list[str]]:
    """Row label → the row's cells, for both readout tables."""
    return pg.evaluate("""() => {
      const out = {};
      document.querySelectorAll('#readout-tables tr').forEach((tr) => {
        const th = tr.querySelector('th[scope=row]');
        if (th) out[th.innerText.trim()] = Array.from(tr.querySelectorAll('td'))
          .map((td) => td.innerText.trim());
      });
      return out;
    }""")


def readouts_html(pg) -> str:
    """The live readout tables as drawn (assets/readouts.js), written as
    ``suspdash.ui.export._component_html`` writes html components: tag, then class,
    scope and id, text escaped as html.escape escapes it."""
    return pg.evaluate("""() => {
      const esc = (t) => t.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;')
        .replace(/"/g, '&quot;').replace(/'/g, '&#x27;');
      const ser = (n) => {
        if (n.nodeType === Node.TEXT_NODE) return esc(n.data);
        if (n.nodeType !== Node.ELEMENT_NODE) return '';
        let attrs = '';
        for (const name of ['class', 'scope', 'id']) {
          const v = n.getAttribute(name);
          if (v !== null) attrs += ` ${name}="${esc(v)}"`;
        }
        const tag = n.tagName.toLowerCase();
        return `<${tag}${attrs}>${Array.from(n.childNodes).map(ser).join('')}</${tag}>`;
      };
      return Array.from(document.getElementById('readout-tables').childNodes).map(ser).join('');
    }""")


def slider_thumb(pg, slider_id: str):
    return pg.locator(f"#{slider_id} [role=slider]")


def slider_value(pg, slider_id: str) -> float:
    return float(slider_thumb(pg, slider_id).get_attribute("aria-valuenow"))


# ------------------------------------------------------------------------------- comparing

def assert_close(plotted, expected, what: str, rtol: float = 1e-6) -> None:
    """Equal to ``rtol`` relative to the largest |expected| (data travel as float32)."""
    plotted, expected = np.asarray(plotted, float), np.asarray(expected, float)
    assert plotted.shape == expected.shape, f"{what}: {plotted.shape} != {expected.shape}"
    scale = float(np.max(np.abs(expected))) if expected.size else 0.0
    err = float(np.max(np.abs(plotted - expected))) if expected.size else 0.0
    assert err <= rtol * scale, f"{what}: max error {err:.3g} > {rtol:g} × {scale:.6g}"


def assert_close_at_x(trace: Trace, f, what: str, rtol: float = 1e-6) -> None:
    """``trace.y`` against ``f(trace.x)``: rtol of the max |f|, plus slope × float32 step of x.

    The plotted x are float32 roundings of the times the app evaluated, so
    f(x) may differ from the app's value by up to |f'|·ulp(x).
    """
    x = trace.x
    expected = np.asarray(f(x), float)
    assert trace.y.shape == expected.shape, f"{what}: {trace.y.shape} != {expected.shape}"
    scale = float(np.max(np.abs(expected)))
    with np.errstate(divide="ignore", invalid="ignore"):   # x repeated after rounding
        slope = np.abs(np.gradient(expected, x)) if x.size > 1 else np.zeros_like(x)
    slope = np.nan_to_num(slope, nan=0.0, posinf=0.0)
    ulp = np.spacing(np.abs(x).astype(np.float32)).astype(float)
    tol = rtol * scale + slope * ulp
    bad = np.abs(trace.y - expected) > tol
    assert not bad.any(), (
        f"{what}: {int(bad.sum())} points off, first at x = {x[bad][0]:.9g}: "
        f"{trace.y[bad][0]:.9g} plotted, {expected[bad][0]:.9g} expected")

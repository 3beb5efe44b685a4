"""The shims over libraries (assets/shims/): the library still needs each, and each works.

Each shim works around a behaviour of a library; here that behaviour is watched for on a
small plain Dash page of this module (the installed dash, dcc and plotly.js, no asset of
the app): the day a library stops behaving so, the test says which shim (or which part of
it) to remove. The same page with assets/shims/ loaded shows each shim at work, with
plotly.js loaded by dcc.Graph (after the assets ran) or as a script before them (the way
to serve a plotly.js bundle of one's own: dcc.Graph then uses ``window.Plotly``).
What a shim saves is measured by bench/shims.py; tests/test_shims.py pins the versions.
"""

from __future__ import annotations

import contextlib
from pathlib import Path

import numpy as np
import pytest
from dash import Dash, Input, Output, Patch, dcc, html
from flask import Response
from plotly.offline import get_plotlyjs

from harness.server import serve_in_thread
from suspdash.ui.plotkit import pack
from tests.browser import assert_console_clean, recorded_page

pytestmark = [pytest.mark.browser]

SHIMS = Path(__file__).resolve().parents[1] / "assets" / "shims"
X = np.linspace(0.0, 1.0, 200)


def figure(packed: bool) -> dict:
    """A line of 200 points, its arrays as the app sends them ({dtype, bdata}) or as lists."""
    xs, ys = (pack(X), pack(X ** 2)) if packed else (X.tolist(), (X ** 2).tolist())
    return {"data": [{"type": "scatter", "mode": "lines", "x": xs, "y": ys}],
            "layout": {"width": 400, "height": 300}}


def plain_app(shims: bool, plotly_first: bool = False) -> Dash:
    """Dash's own components, nothing of the app: a labelled slider, radio items, a
    checklist, tabs and two graphs (packed arrays, lists); the button sends both graphs a
    Patch that moves a shape only. ``shims``: assets/shims/ loaded; ``plotly_first``:
    plotly.js as a script before the assets."""
    app = Dash(__name__, assets_folder=str(SHIMS), include_assets_files=shims,
               serve_locally=True, update_title=None,
               external_scripts=["/plotly.min.js"] if plotly_first else [])
    app.server.add_url_rule("/plotly.min.js", "plotly", lambda: Response(
        get_plotlyjs(), mimetype="text/javascript"))
    app.layout = html.Main([
        html.Label("Damping", id="s-label", htmlFor="s-box"),
        dcc.Input(id="s-box"),
        dcc.Slider(id="s", min=0, max=1, step=0.1, value=0.5),
        html.Label("Speed", id="r-label", htmlFor="r"),
        dcc.RadioItems(id="r", options=["slow", "fast"], value="slow"),
        dcc.Checklist(id="c", options=["more"], value=[]),
        dcc.Tabs(id="t", value="one", children=[dcc.Tab(label="One", value="one"),
                                                dcc.Tab(label="Two", value="two")]),
        dcc.Graph(id="packed", figure=figure(True)),
        dcc.Graph(id="lists", figure=figure(False)),
        html.Button("Move", id="move"),
    ])

    @app.callback(Output("packed", "figure"), Output("lists", "figure"),
                  Input("move", "n_clicks"), prevent_initial_call=True)
    def move(n):
        shape = Patch()
        shape["layout"]["shapes"] = [{"type": "line", "x0": n / 10, "x1": n / 10,
                                      "y0": 0, "y1": 1}]
        return shape, shape

    return app


@contextlib.contextmanager
def plain_page(browser_context, **options):
    with serve_in_thread(plain_app(**options).server) as base, \
            recorded_page(browser_context) as pg:
        pg.goto(base + "/")
        pg.wait_for_function("() => ['packed', 'lists'].every((id) => {"
                             " const gd = document.querySelector('#' + id + ' .js-plotly-plot');"
                             " return gd && gd.calcdata && gd.calcdata.length === 1; })")
        yield pg


# Keeps each graph's calcdata (what Plotly.react computes for the traces it takes for
# changed), clicks the button, waits for both shapes; then which graphs kept theirs.
_KEPT_CALC_JS = """
async () => {
  const gds = Object.fromEntries(['packed', 'lists'].map(
    (id) => [id, document.querySelector('#' + id + ' .js-plotly-plot')]));
  const before = Object.fromEntries(Object.entries(gds).map(([id, gd]) => [id, gd.calcdata]));
  document.getElementById('move').click();
  const drawn = () => Object.values(gds).every((gd) => gd._fullLayout.shapes.length === 1);
  const start = performance.now();
  while (!drawn() && performance.now() - start < 10000) {
    await new Promise((r) => requestAnimationFrame(r));
  }
  return Object.fromEntries(Object.entries(gds).map(
    ([id, gd]) => [id, drawn() ? gd.calcdata === before[id] : 'not drawn']));
}
"""


def test_plotly_recalculates_packed_arrays_on_each_react(browser_context):
    """The condition assets/shims/decode_once.js works around, without it: a Patch that
    moves a shape only keeps the calculation of a trace of lists, but plotly.js decodes
    packed arrays afresh and recalculates (and redraws) their trace."""
    with plain_page(browser_context, shims=False) as pg:
        kept = pg.evaluate(_KEPT_CALC_JS)
        assert kept["lists"] is True, (
            f"a layout-only Patch recalculated a trace of lists ({kept}): Dash or plotly.js "
            "no longer keeps unchanged data across Plotly.react, which decode_once.js needs")
        assert kept["packed"] is False, (
            f"plotly.js {pg.evaluate('Plotly.version')} keeps the calculation of packed "
            f"arrays across Plotly.react ({kept}): assets/shims/decode_once.js is no longer "
            "needed; remove it (bench/shims.py measures what it saves)")
        assert_console_clean(pg)


@pytest.mark.parametrize("plotly_first", [False, True], ids=["graph-loads-plotly",
                                                             "plotly-before-assets"])
def test_decode_once_keeps_unchanged_packed_arrays(browser_context, plotly_first):
    """With the shims, the same Patch keeps the packed trace's calculation too: with
    plotly.js loaded by dcc.Graph after the assets ran, and loaded before them."""
    with plain_page(browser_context, shims=True, plotly_first=plotly_first) as pg:
        assert pg.evaluate(_KEPT_CALC_JS) == {"packed": True, "lists": True}
        fetched = pg.evaluate("() => performance.getEntriesByType('resource')"
                              ".filter((e) => e.name.includes('plotly')).map((e) => e.name)")
        assert len(fetched) == 1, fetched     # one plotly.js: the page's, or dcc.Graph's
        assert_console_clean(pg)


# What Dash's components give assistive technology by themselves.
_A11Y_JS = """
() => {
  const one = (selector, read) => {
    const el = document.querySelector(selector);
    return el ? read(el) : 'no ' + selector;
  };
  return {
    thumbNamed: one('#s [role=slider]', (el) => el.hasAttribute('aria-labelledby')
                                                || el.hasAttribute('aria-label')),
    radiosRole: one('#r', (el) => el.getAttribute('role')),
    optionRole: one('#r .dash-options-list-option', (el) => el.getAttribute('role')),
    tabRole: one('#t .tab', (el) => el.getAttribute('role')),
    tabFocusable: one('#t .tab', (el) => el.tabIndex >= 0),
  };
}
"""


def test_dash_components_still_lack_what_a11y_js_gives(browser_context):
    """The conditions assets/shims/a11y.js works around, without it: each fix it makes
    is still missing from Dash's own components (the app's accessibility tests,
    tests/test_browser_a11y.py, check that it makes them)."""
    with plain_page(browser_context, shims=False) as pg:
        got = pg.evaluate(_A11Y_JS)
        drop = f"dcc {dcc.__version__} now {{}}: drop {{}} of assets/shims/a11y.js ({got})"
        assert got["thumbNamed"] is False, drop.format("names a slider's thumb", "sliders()")
        assert got["radiosRole"] == "listbox" and got["optionRole"] == "option", \
            drop.format("no longer renders RadioItems as a listbox of options",
                        "optionLists()")
        assert got["tabRole"] is None and got["tabFocusable"] is False, drop.format(
            "gives its tabs role=tab or the focus", "tabs() and the keydown listener")
        assert_console_clean(pg)

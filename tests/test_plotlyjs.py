"""The page's plotly.js: the vendored partial bundle (suspdash/ui/plotlyjs.py).

It must be the plotly.js version plotly.py ships (the figures are built and serialised
for it), and hold every trace type the app draws: on every tab, as the page's callbacks
draw them (through Dash's dispatch, tests/dash_page.py), and in the HTML report, which
inlines the same bundle. tests/test_browser_light.py checks that the page loads it and
nothing else.
"""

from __future__ import annotations

import json
import re

import pytest
from plotly.offline import get_plotlyjs_version

from app import create_app
from suspdash.ui import plotlyjs
from suspdash.ui.export import report_html
from suspdash.ui.results import Bundle, DesignSettings
from suspdash.ui.serving import Settings
from tests.dash_page import DashPage

# Each trace module of a plotly.js bundle registers itself with these two fields.
_TRACE_MODULE = re.compile(r'moduleType:"trace",name:"(\w+)"')
# The links the page is opened at: every tab, every cost form of the Design tab, a
# passive and an undamped case, presentation mode, Japanese.
LINKS = ("", "?view=paper", "?view=equations", "?view=design",
         "?view=design&cost=stroke&sigma=2&wk=0", "?view=design&cost=paper",
         "?zeta=0&ba=1e10&view=paper", "?ba=0&view=design", "?present=1&lang=ja")


def registered_traces() -> set[str]:
    """The trace types the vendored bundle registers."""
    return set(_TRACE_MODULE.findall(plotlyjs.source()))


def trace_types(figure: dict) -> set[str]:
    """The trace types of a figure (plotly.js draws a trace without a type as scatter)."""
    return {t.get("type", "scatter") for t in figure.get("data") or []}


def report_figures(html: str) -> list[tuple[str, list]]:
    """(name, data) of every ``Plotly.newPlot(name, data, layout, config)`` of a report."""
    decoder, out = json.JSONDecoder(), []
    for m in re.finditer(r"Plotly\.newPlot\(", html):
        name, end = decoder.raw_decode(html, m.end())
        data, _ = decoder.raw_decode(html, end + len(", "))
        out.append((name, data))
    return out


@pytest.fixture(scope="module")
def client():
    return create_app(Settings()).server.test_client()


def test_the_bundle_is_the_plotly_js_of_plotly_py():
    assert plotlyjs.version() == get_plotlyjs_version()
    assert "scatter" in registered_traces()   # the module list is found at all


def test_the_bundle_is_the_partial_one():
    """scatter, bar and pie: what npm's plotly.js-basic-dist-min holds."""
    assert registered_traces() == {"scatter", "bar", "pie"}
    assert plotlyjs.BUNDLE.stat().st_size < 1_300_000


@pytest.mark.parametrize("link", LINKS)
def test_every_trace_the_page_draws_is_in_the_bundle(client, link):
    page = DashPage(client, link)
    figures = {cid: v["figure"] for cid, v in page.props.items()
               if isinstance(v.get("figure"), dict)}
    drawn = {cid: trace_types(f) for cid, f in figures.items() if f.get("data")}
    view = dict(p.split("=") for p in link.lstrip("?").split("&") if p).get("view", "live")
    expected = {"live": "graph-locus", "paper": "graph-paper-3-1",
                "equations": "graph-accel", "design": "graph-design-locus"}[view]
    assert expected in drawn, f"{link}: {expected} was not drawn ({sorted(drawn)})"
    missing = {cid: types - registered_traces() for cid, types in drawn.items()
               if types - registered_traces()}
    assert not missing, f"{link}: trace types not in the bundle: {missing}"


@pytest.mark.parametrize("settings", [DesignSettings(), DesignSettings("stroke", 2.0),
                                      DesignSettings("paper")])
def test_every_trace_of_the_report_is_in_the_bundle(settings):
    html = report_html(Bundle.of({"zeta": 0.45, "m": 420.0, "f_n": 1.3, "ba": 3e4,
                                  "f_in": 1.5, "Z": 20.0}, settings), "en")
    assert plotlyjs.source() in html
    figures = report_figures(html)
    assert len(figures) == 3 + 4 + 14
    missing = {name: {t.get("type", "scatter") for t in data} - registered_traces()
               for name, data in figures}
    assert not any(missing.values()), missing


def test_the_page_loads_the_bundle_before_dash_and_never_the_full_one(client):
    """The bundle is a script of the page ahead of dash-renderer and the components, its
    Japanese locale right after it (it registers with the bundle); Dash's own
    plotly.min.js, and the bundle as an automatically included asset, are not."""
    html = client.get("/").get_data(as_text=True)
    scripts = re.findall(r'<script src="([^"]+)"', html)
    ours = [i for i, s in enumerate(scripts) if plotlyjs.BUNDLE_PATH in s]
    assert len(ours) == 1, scripts
    assert scripts[ours[0]].endswith(f"?v={plotlyjs.version()}")
    first_dash = min(i for i, s in enumerate(scripts)
                     if "dash_renderer" in s or "dash_core_components" in s)
    assert ours[0] < first_dash
    locale = [i for i, s in enumerate(scripts) if plotlyjs.LOCALES["ja"] in s]
    assert locale == [ours[0] + 1], scripts
    assert not any("plotly.min.js" in s for s in scripts)
    served = client.get("/assets/" + plotlyjs.BUNDLE_PATH)
    assert served.status_code == 200 and served.get_data() == plotlyjs.BUNDLE.read_bytes()
    served.close()


def test_a_url_prefix_prefixes_the_bundle():
    app = create_app(Settings(url_prefix="/suspdash/"))
    html = app.server.test_client().get("/suspdash/").get_data(as_text=True)
    assert f'src="/suspdash/assets/{plotlyjs.BUNDLE_PATH}?v=' in html

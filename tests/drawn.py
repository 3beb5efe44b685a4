"""Every figure the app draws, as the browser receives it: the live, paper and Design tabs
and presentation mode from the page's callbacks (tests/dash_page.py, in this process), and
the HTML report from its download button, in both languages and over states that change
what is drawn (no control, no damping, overdamping, a Design cost of each form)."""

from __future__ import annotations

import base64
import functools
import json
import re

from app import create_app
from suspdash.ui import ids
from suspdash.ui.serving import Settings
from tests.dash_page import DashPage

#: States whose figures differ in what they draw: the defaults, a student's overcritical
#: b/a, the passive system, no damping, heavy damping, and the Design tab's other costs.
STATES = ("", "?zeta=0.45&m=250&fn=1.2&ba=3e6&fin=1.5&Z=50", "?ba=0", "?zeta=0&ba=1e10",
          "?zeta=1.6&m=2000&fn=0.2", "?cost=stroke&sigma=2&wk=0", "?cost=paper")
VIEWS = ("", "view=paper", "view=design", "present=1")
LANGS = ("en", "ja")


def link(state: str, view: str, lang: str) -> str:
    parts = [p for p in (state.lstrip("?"), view, "lang=ja" if lang == "ja" else "") if p]
    return "?" + "&".join(parts) if parts else ""


#: (state, view, language) of each page: every view in both languages at the defaults, each
#: other state on every view once, the language alternating.
CASES = [("", v, lang) for v in VIEWS for lang in LANGS] + [
    (s, v, LANGS[(i + j) % 2]) for i, s in enumerate(STATES[1:]) for j, v in enumerate(VIEWS)
    if not (s.startswith("?cost") and v != "view=design")]


@functools.lru_cache(maxsize=1)
def client():
    return create_app(Settings()).server.test_client()


def page_figures(search: str) -> dict[str, dict]:
    """Every graph's figure (with data) on the page opened at ``search``, by graph id."""
    page = DashPage(client(), search)
    return {p["id"]: p["figure"] for p in page.props.values()
            if isinstance(p.get("figure"), dict) and p["figure"].get("data")}


def report_plots(html: str) -> dict[str, dict]:
    """Each ``Plotly.newPlot(name, data, layout, config)`` of a report: name → its
    figure (data, layout) and config."""
    decoder, out = json.JSONDecoder(), {}
    for m in re.finditer(r"Plotly\.newPlot\(", html):
        args, end = [], m.end()
        for _ in range(4):
            value, end = decoder.raw_decode(html, end)
            args.append(value)
            end += len(", ")
        name, data, layout, config = args
        out[name] = {"data": data, "layout": layout, "config": config}
    return out


def report(search: str) -> tuple[str, dict[str, dict]]:
    """The HTML report the page at ``search`` downloads, and its plots by name."""
    page = DashPage(client(), search)
    page.click(page.ids_matching({"type": ids.EXPORT, "index": "html"})[0])
    html = base64.b64decode(page[f"{ids.DOWNLOAD}.data"]["content"]).decode("utf-8")
    return html, report_plots(html)


def every_figure():
    """(where, figure) of every figure of :data:`CASES` and of the reports of the
    defaults and the student's state, in both languages."""
    for state, view, lang in CASES:
        search = link(state, view, lang)
        for gid, fig in page_figures(search).items():
            yield f"{search or '(defaults)'} {gid}", fig
    for state in STATES[:2]:
        for lang in LANGS:
            search = link(state, "", lang)
            for name, fig in report(search)[1].items():
                yield f"report {search} {name}", fig

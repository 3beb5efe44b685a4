"""Live results → the readout tables: their data, their place in the page, the report's.

In the page, the server sends the two tables as data (:func:`readout_data`, about 1 kB)
to a ``dcc.Store`` (``ids.READOUTS``), and a clientside callback (:func:`register`,
assets/readouts.js) draws them into their container (``ids.READOUT_TABLES``) with the
DOM's own functions. Not as html components sent as ``children``: those are 83 Dash
components, and every store update of a step runs a selector of each mounted component
(a CPU profile of 20 b/a steps in Chromium put Dash's renderer at 22.8 ms a step with them,
15.0 ms with one component drawing the tables instead; React at 8.4 and 6.3 ms,
docs/operations.md). Not as a component of the app's own: Dash makes component classes
from a React build (dash-generate-components). A store and Dash's documented clientside
callback need neither. The report's static HTML builds the same data as html components
(:func:`tables`): the same elements (table, caption, thead, th scope=row, td), which
tests/test_browser.py compares tag for tag.
"""

from __future__ import annotations

import math

from dash import ClientsideFunction, Input, State, dcc, html

from . import ids
from .format import fmt, fmt_pole
from .i18n import tr
from .results import LiveResults

#: The readout's word for each damping regime of the closed loop (RegulatorResult.regime).
READOUT_REGIME = {"under": "ro_under", "critical": "ro_critdamped", "over": "ro_over"}


def _row(label, unit, *cells):
    return html.Tr([html.Th(label, scope="row"), *[html.Td(c) for c in cells],
                    html.Td(unit, className="unit")])


def _change(new: float, old: float) -> str:
    if not (math.isfinite(new) and math.isfinite(old)) or old == 0:
        return "–"
    pct = 100.0 * (new - old) / old
    return f"{pct:+.1f} %".replace("-", "−")


def _rows(res: LiveResults, lang: str) -> tuple[list, list]:
    """(label, unit, value cells) of the regulator table and of the comparison table."""
    r, ba = res.reg, res.params.ba
    crit = res.critical_ba
    if math.isinf(crit):
        crit_text = tr(lang, "ro_crit_never")
    elif crit == 0:
        crit_text = tr(lang, "ro_crit_zero")
    else:
        crit_text = fmt(crit)
    regime = tr(lang, READOUT_REGIME[r.regime])         # the sign of (3·6)'s discriminant
    lam1, lam2 = complex(r.poles[0]), complex(r.poles[1])
    reg_rows = [
        ("b/a", "kg²", [tr(lang, "ro_off") if ba == 0 else fmt(ba)]),
        ("k₁ (3·2)", "N/m", [fmt(float(r.k1))]),
        ("k₂ (3·2)", "N·s/m", [fmt(float(r.k2))]),
        ("κ₁ = k₁/(mω²) (3·3)", "–", [fmt(float(r.kappa1))]),
        ("κ₂ = k₂/(2ζmω) (3·3)", "–", [fmt(float(r.kappa2))]),
        ("f_q (3·8)", "Hz", [fmt(float(r.f_q))]),
        ("ζ_q (3·9)", "–", [fmt(float(r.zeta_q))]),
        ("f_dq (3·10)", "Hz", [fmt(float(r.f_dq))]),
        (tr(lang, "ro_poles"), "rad/s", [f"{fmt_pole(lam1)},  {fmt_pole(lam2)}  ({regime})"]),
        (tr(lang, "ro_critical"), "kg²", [crit_text]),
    ]
    mc, mu = res.m_controlled, res.m_uncontrolled
    pairs = [
        (tr(lang, "ro_peak_acc"), "m/s²", mc.peak_acceleration, mu.peak_acceleration),
        (tr(lang, "ro_rms_acc"), "m/s²", mc.rms_acceleration, mu.rms_acceleration),
        (tr(lang, "ro_stroke"), "mm", 1e3 * mc.peak_stroke, 1e3 * mu.peak_stroke),
        (tr(lang, "ro_peak_u"), "N", mc.peak_control, mu.peak_control),
        (tr(lang, "ro_settling"), "s", mc.settling_time, mu.settling_time),
    ]
    window = tr(lang, "ro_window")      # a settling time beyond the plotted window
    cmp_rows = [(name, unit, [window if math.isinf(c) else fmt(c),
                              window if math.isinf(p) else fmt(p), _change(c, p)])
                for name, unit, c, p in pairs]
    return reg_rows, cmp_rows


def readout_data(res: LiveResults, lang: str = "en") -> list[dict]:
    """The two readout tables as data: what the page draws from ``ids.READOUTS`` and
    :func:`readouts` builds as components (the report). Per table its id, caption, column
    heads (or None) and rows of [label, value cells, unit]."""
    reg_rows, cmp_rows = _rows(res, lang)
    head = ["", tr(lang, "ro_regulated"), tr(lang, "ro_passive"), tr(lang, "ro_change"), ""]
    return [
        {"id": "readout-regulator", "caption": tr(lang, "ro_regulator"), "head": None,
         "rows": [[label, cells, unit] for label, unit, cells in reg_rows]},
        {"id": "readout-compare", "caption": tr(lang, "ro_response"), "head": head,
         "rows": [[label, cells, unit] for label, unit, cells in cmp_rows]},
    ]


def tables(data: list[dict]) -> list:
    """:func:`readout_data` as Dash html components, the elements assets/readouts.js
    draws from the same data."""
    out = []
    for t in data:
        body = html.Tbody([_row(label, unit, *cells) for label, cells, unit in t["rows"]])
        parts = [html.Caption(t["caption"])]
        if t["head"] is not None:
            parts.append(html.Thead(html.Tr([html.Th(c) for c in t["head"]])))
        out.append(html.Table(className="readout-table", id=t["id"], children=[*parts, body]))
    return out


def readouts(res: LiveResults, lang: str = "en") -> list:
    """Regulator values and the controlled-vs-passive comparison tables, in ``lang``, as
    components (the report's static HTML)."""
    return tables(readout_data(res, lang))


def live_tables() -> list:
    """The live tab's readouts: the store the server writes :func:`readout_data` to and
    the container the tables are drawn in (see :func:`register`)."""
    return [dcc.Store(id=ids.READOUTS), html.Div(id=ids.READOUT_TABLES, className="readouts",
                                                tabIndex=0)]   # it may scroll sideways


def register(app) -> None:
    """The clientside callback that draws the tables whenever their store changes."""
    # also when the live tab is shown again: its content (the container) is made anew
    app.clientside_callback(ClientsideFunction("readouts", "draw"),
                            Input(ids.READOUTS, "data"), Input(ids.TABS, "value"),
                            State(ids.READOUT_TABLES, "id"), prevent_initial_call=True)

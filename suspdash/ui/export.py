"""Downloads of the current state: CSV (a zip, one file per plot), JSON, and a one-file
HTML report that opens offline.

Every table holds exactly the numbers drawn, in full float64 precision (the plots
carry them as float32): the live plots' traces column by column, and the paper
figures' columns. Numbers are written as the shortest text that reads back as the
same float (``format_number``), ``inf`` as ``inf``.
"""

from __future__ import annotations

import html as _html
import io
import json
import math
import zipfile
from dataclasses import dataclass

import numpy as np
from plotly.io.json import to_json_plotly
from plotly.offline import get_plotlyjs

from .equations import equations_text
from .figures import (
    LOG_SWEEP,
    SWEEP_BA,
    accel_base,
    accel_updates,
    apply_updates,
    critical_point,
    display_index,
    display_step,
    force_samples,
    kappa_base,
    kappa_updates,
    locus_base,
    locus_updates,
)
from .i18n import tr
from .paper import paper_figures
from .readouts import readouts
from .results import Bundle, LiveResults, Params
from .urlstate import PARAMS, encode_query, format_number

__all__ = ["Table", "csv_text", "export_file", "json_text", "live_tables", "read_csv",
           "report_html", "tables"]


@dataclass(frozen=True)
class Table:
    """The numbers of one plot: named columns (name with unit) of possibly unequal length."""

    name: str                          # file stem, e.g. "live-locus", "paper-3-4"
    title: str
    columns: dict[str, np.ndarray]


def live_tables(res: LiveResults, lang: str = "en") -> list[Table]:
    """The three live plots' traces as tables (the markers repeat the lines' points)."""
    sw, ctrl, unc = res.sweep, res.controlled, res.uncontrolled
    cur = res.reg.poles if res.params.ba > 0 else np.empty(0, complex)
    crit = critical_point(res)
    locus = {
        "b/a [kg²]": SWEEP_BA, "log10(b/a) [–]": LOG_SWEEP,
        "Re λ₁ [rad/s]": sw.poles[:, 0].real, "Im λ₁ [rad/s]": sw.poles[:, 0].imag,
        "Re λ₂ [rad/s]": sw.poles[:, 1].real, "Im λ₂ [rad/s]": sw.poles[:, 1].imag,
        "f_q [Hz]": sw.f_q, "ζ_q [–]": sw.zeta_q,
        tr(lang, "passive_poles") + ": Re λ [rad/s]": res.passive.poles.real,
        tr(lang, "passive_poles") + ": Im λ [rad/s]": res.passive.poles.imag,
        tr(lang, "current_ba") + ": Re λ [rad/s]": cur.real,
        tr(lang, "current_ba") + ": Im λ [rad/s]": cur.imag,
        tr(lang, "critical_ba") + ": Re λ [rad/s]": np.array(crit),
        tr(lang, "critical_ba") + ": Im λ [rad/s]": np.zeros(len(crit)),
    }
    k2 = sw.kappa2 if np.all(np.isfinite(sw.kappa2)) else np.empty(0)
    marks = [float(res.reg.kappa1)] + ([float(res.reg.kappa2)]
                                       if math.isfinite(float(res.reg.kappa2)) else [])
    kappa = {
        "b/a [kg²]": SWEEP_BA, "κ₁ [–]": sw.kappa1, "κ₂ [–]": k2,
        tr(lang, "current_ba") + ": b/a [kg²]":
            np.full(len(marks), res.params.ba) if res.params.ba > 0 else np.empty(0),
        tr(lang, "current_ba") + ": κ [–]":
            np.array(marks) if res.params.ba > 0 else np.empty(0),
    }
    shown = display_index(ctrl.t, ctrl.tau, display_step(res))
    tf, f = force_samples(res)
    accel = {
        "t [s]": ctrl.t[shown],
        tr(lang, "uncontrolled") + ": ẋ₂ [m/s²]": unc.acceleration[shown],
        tr(lang, "with_regulator") + ": ẋ₂ [m/s²]": ctrl.acceleration[shown],
        tr(lang, "axle_force") + ": t [s]": tf,
        tr(lang, "axle_force") + ": f [N]": f,
    }
    return [Table("live-locus", tr(lang, "locus_title"), locus),
            Table("live-kappa", tr(lang, "kappa_title"), kappa),
            Table("live-accel", tr(lang, "accel_title"), accel)]


def tables(bundle: Bundle, lang: str = "en") -> list[Table]:
    """Every plot's table: the live plots, then the paper's figures."""
    out = live_tables(bundle.live, lang)
    for f in paper_figures(bundle, lang):
        out.append(Table(f"paper-{f.key}", f.title, dict(f.columns)))
    return out


def parameter_line(params: Params) -> str:
    """The parameters with units, for the first line of every file."""
    values = params.as_dict()
    return ", ".join(f"{p.label} = {format_number(values[p.name])}{' ' + p.unit if p.unit else ''}"
                     for p in PARAMS)


def _cell(x: float) -> str:
    x = float(x)
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return format_number(x)


def csv_text(table: Table, params: Params) -> str:
    """One plot as CSV: a ``#`` line with the parameters and the plot's title, a header
    row of column names with units, then the rows (short columns end in empty cells)."""
    names = list(table.columns)
    cols = [np.asarray(table.columns[n], dtype=float).ravel() for n in names]
    rows = max((c.size for c in cols), default=0)
    buf = io.StringIO()
    buf.write(f"# suspdash {table.title}: {parameter_line(params)}\n")
    buf.write(",".join(_quote(n) for n in names) + "\n")
    for i in range(rows):
        buf.write(",".join(_cell(c[i]) if i < c.size else "" for c in cols) + "\n")
    return buf.getvalue()


def _quote(name: str) -> str:
    return '"' + name.replace('"', '""') + '"' if ("," in name or '"' in name) else name


def read_csv(text: str) -> tuple[str, dict[str, np.ndarray]]:
    """The inverse of :func:`csv_text`: (the ``#`` line, columns)."""
    import csv

    lines = text.splitlines()
    head, body = lines[0], list(csv.reader(lines[1:]))
    names, rows = body[0], body[1:]
    cols = {n: np.array([float(r[j]) for r in rows if j < len(r) and r[j] != ""])
            for j, n in enumerate(names)}
    return head, cols


def _finite_or_none(values) -> list:
    return [float(x) if math.isfinite(x) else None for x in np.asarray(values, float).ravel()]


def json_text(bundle: Bundle, lang: str = "en") -> str:
    """Parameters (with units), readouts and every plot's columns as one JSON document.
    JSON has no infinity: a non-finite number is ``null``."""
    res, values = bundle.live, bundle.params.as_dict()
    r, mc, mu = res.reg, res.m_controlled, res.m_uncontrolled
    doc = {
        "parameters": {p.name: {"value": values[p.name], "unit": p.unit or "-"}
                       for p in PARAMS},
        "link": encode_query(values, lang=lang),
        "regulator": {
            "k1 [N/m]": float(r.k1), "k2 [N*s/m]": float(r.k2),
            "kappa1 [-]": float(r.kappa1), "kappa2 [-]": _finite_or_none([r.kappa2])[0],
            "f_q [Hz]": float(r.f_q), "zeta_q [-]": float(r.zeta_q), "f_dq [Hz]": float(r.f_dq),
            "poles [rad/s]": [[float(p.real), float(p.imag)] for p in r.poles],
            "critical b/a [kg^2]": _finite_or_none([res.critical_ba])[0],
        },
        "metrics": {
            name: {
                "peak acceleration [m/s^2]": m.peak_acceleration,
                "rms acceleration [m/s^2]": m.rms_acceleration,
                "peak stroke [m]": m.peak_stroke, "peak control [N]": m.peak_control,
                "settling time [s]": _finite_or_none([m.settling_time])[0],
            } for name, m in (("regulated", mc), ("passive", mu))
        },
        "plots": {t.name: {"title": t.title,
                           "columns": {n: _finite_or_none(v) for n, v in t.columns.items()}}
                  for t in tables(bundle, lang)},
    }
    return json.dumps(doc, ensure_ascii=False, indent=1, allow_nan=False)


def _component_html(node) -> str:
    """Dash html components (the readout tables) as static HTML."""
    if node is None:
        return ""
    if isinstance(node, (list, tuple)):
        return "".join(_component_html(n) for n in node)
    if isinstance(node, (str, int, float)):
        return _html.escape(str(node))
    tag = type(node).__name__.lower()
    attrs = ""
    for prop, name in (("className", "class"), ("scope", "scope"), ("id", "id")):
        value = getattr(node, prop, None)
        if isinstance(value, str):
            attrs += f' {name}="{_html.escape(value)}"'
    return f"<{tag}{attrs}>{_component_html(getattr(node, 'children', None))}</{tag}>"


#: The report's plots: no logo, no upload to an outside service.
REPORT_CONFIG = '{"displaylogo": false, "modeBarButtonsToRemove": ["sendChartToCloud"]}'

REPORT_CSS = """
body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,sans-serif;color:#1a1a1a;
max-width:1100px;margin:0 auto;padding:12px}
h1{font-size:1.4rem}h2{font-size:1.15rem;margin-top:1.6em}
table{border-collapse:collapse;font-variant-numeric:tabular-nums;margin:6px 0 14px}
th,td{padding:3px 10px 3px 0;border-bottom:1px solid #eee;text-align:right}
th[scope=row],caption{text-align:left}caption{font-weight:700}
.plot{height:420px;border:1px solid #ddd;border-radius:6px;margin:8px 0}
.eq{margin:6px 0 12px}
.eq .sym{font-family:'Cambria Math','STIX Two Math',serif;white-space:pre-line}
.erratum{color:#6b2600;font-size:.92rem}figcaption{color:#555;font-size:.92rem}
"""


def report_html(bundle: Bundle, lang: str = "en") -> str:
    """A one-file HTML report: parameters, readouts, every plot (plotly.js inlined, so it
    opens offline) and the equations with the current numbers."""
    res, params = bundle.live, bundle.params.as_dict()
    live = []
    for name, base, updates in (
            ("live-locus", locus_base, locus_updates(res, True, lang)),
            ("live-kappa", kappa_base, kappa_updates(res, True, lang)),
            ("live-accel", accel_base, accel_updates(res, True, lang))):
        live.append((name, apply_updates(base(lang), updates), ""))
    paper = [(f"paper-{f.key}", f.figure, f.caption) for f in paper_figures(bundle, lang)]
    param_rows = "".join(
        f"<tr><th scope='row'>{_html.escape(p.label)}</th>"
        f"<td>{format_number(params[p.name])}</td><td>{_html.escape(p.unit or '–')}</td></tr>"
        for p in PARAMS)
    eqs = "".join(
        f"<div class='eq'><b>{_html.escape(e['title'])}</b><br>"
        f"<span class='sym'>{_html.escape(e['symbolic'])}</span><br>"
        f"<span class='sym'>{_html.escape(e['substituted'])}</span>"
        + (f"<br><span class='erratum'>{_html.escape(e['erratum'])}</span>"
           if e.get("erratum") else "") + "</div>"
        for e in equations_text(bundle, lang))
    plots, scripts = [], []
    for name, fig, caption in live + paper:
        plots.append(f"<figure><div class='plot' id='{name}'></div>"
                     f"<figcaption>{_html.escape(caption)}</figcaption></figure>")
        scripts.append(f"Plotly.newPlot({json.dumps(name)}, {to_json_plotly(fig['data'])}, "
                       f"{to_json_plotly(fig['layout'])}, {REPORT_CONFIG});")
    title = tr(lang, "title")
    return (
        f"<!DOCTYPE html><html lang='{lang}'><head><meta charset='utf-8'>"
        f"<meta name='viewport' content='width=device-width, initial-scale=1'>"
        f"<title>{_html.escape(title)}</title><style>{REPORT_CSS}</style>"
        f"<script>{get_plotlyjs()}</script></head><body>"
        f"<h1>{_html.escape(title)}</h1>"
        f"<p><code>{_html.escape(encode_query(params, lang=lang))}</code></p>"
        f"<h2>{_html.escape(tr(lang, 'parameters'))}</h2><table>{param_rows}</table>"
        f"<h2>{_html.escape(tr(lang, 'readouts'))}</h2>{_component_html(readouts(res, lang))}"
        f"<h2>{_html.escape(tr(lang, 'tab_live'))}</h2>{''.join(plots[:len(live)])}"
        f"<h2>{_html.escape(tr(lang, 'tab_paper'))}</h2>{''.join(plots[len(live):])}"
        f"<h2>{_html.escape(tr(lang, 'tab_equations'))}</h2>{eqs}"
        f"<script>{''.join(scripts)}</script></body></html>")


def export_file(kind: str, bundle: Bundle, lang: str = "en") -> tuple[str, bytes, str]:
    """(file name, content, MIME type) of the ``kind`` export: csv, json or html."""
    query = encode_query(bundle.params.as_dict())
    stem = "suspdash" + query.replace("?", "_").replace("&", "_").replace("=", "-")
    if kind == "csv":
        buf = io.BytesIO()
        with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
            for t in tables(bundle, lang):
                zf.writestr(f"{t.name}.csv", csv_text(t, bundle.params).encode("utf-8"))
        return f"{stem}.zip", buf.getvalue(), "application/zip"
    if kind == "json":
        return f"{stem}.json", json_text(bundle, lang).encode("utf-8"), "application/json"
    if kind == "html":
        return f"{stem}.html", report_html(bundle, lang).encode("utf-8"), "text/html"
    raise ValueError(f"unknown export kind {kind!r}: allowed csv, json, html")

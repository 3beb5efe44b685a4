"""Downloads of the current state: CSV (a zip, one file per plot), JSON, and a one-file
HTML report that opens offline.

Every table holds exactly the numbers drawn, in full float64 precision (the plots
carry them as float32): the live plots' traces, the Design tab's curves and readouts,
and the paper figures' columns. One quantity per column, each named with its unit
(``[–]`` for none), no name twice in a file. Numbers are written as the shortest text
that reads back as the same float (``format_number``), ``inf`` as ``inf``.

Each table states once the parameters its numbers depend on (:attr:`Table.params`):
the state's, except where a figure fixes its own (Table 4-1's b/a and f_in for Figs.
4-2…4-7, ζ = 0 for Fig. 3-6). A file's header writes them as people read them
(1×10⁵, :func:`.format.fmt_exact`, every digit kept); the link in the JSON and the
report writes them machine-readable and reopens the same state.
"""

from __future__ import annotations

import csv
import html as _html
import io
import json
import math
import zipfile
from dataclasses import dataclass, field
from urllib.parse import urlsplit, urlunsplit

import numpy as np
from plotly.io.json import to_json_plotly

from . import plotlyjs
from .design import BAND_KEYS, FORM_NAMES, VDV_UNIT, design_view
from .equations import ERRATA, equation_sections, erratum_parts
from .figures import (
    LOG_SWEEP,
    SWEEP_BA,
    accel_base,
    accel_updates,
    apply_updates,
    critical_point,
    display_index,
    display_step,
    kappa_base,
    kappa_updates,
    locus_base,
    locus_updates,
)
from .format import fmt_exact
from .i18n import tr
from .layout import FORM_LABELS
from .mathml import mathml
from .paper import paper_figures
from .plotkit import graph_config
from .readouts import readouts
from .results import FREQS, Bundle, DesignResults, LiveResults
from .urlstate import (
    BY_NAME,
    DESIGN_PARAMS,
    PARAMS,
    Search,
    encode_query,
    format_number,
    parse_choices,
)

__all__ = ["Table", "csv_text", "design_tables", "export_file", "file_stem", "json_text",
           "live_tables", "parameter_line", "read_csv", "report_html", "state_link", "tables"]

#: The six parameters, in the link's order.
ALL_PARAMS = tuple(p.name for p in PARAMS)
#: What the live locus depends on: the b/a sweep and the current b/a's marks (f_in and Z
#: enter only the waveform).
SYSTEM_AND_BA = ("zeta", "m", "f_n", "ba")
#: κ₁ = R₁ − 1 and κ₂ = R₂ − 1 (3·3) do not depend on f_n: R₁ = √(1 + b/(am²)) (2·10).
KAPPA_PARAMS = ("zeta", "m", "ba")
#: What each paper figure's columns depend on (the markers of the current point are not
#: columns; tests/test_export.py changes every other parameter and finds the file equal).
PAPER_PARAMS = {"2-1": ("zeta", "m", "f_n"), "3-1": ("zeta", "m", "f_n"),
                "3-2": ("zeta", "m", "f_n"), "3-3": ("zeta", "m", "f_n"),
                "3-4": ("zeta", "m", "ba"), "3-5": ("zeta", "m"),
                "3-6": ("zeta", "m"), "3-7": ("m", "ba")}
#: Figs. 4-2…4-7: Table 4-1's b/a and f_in with the state's m, f_n, ζ and Z.
WAVE_PARAMS = ("zeta", "m", "f_n", "ba", "f_in", "Z")
#: The i18n key of a paper figure's title without the values its header states.
FILE_TITLES = {"3-6": "p_t_3-6_file", "3-7": "p_t_3-7_file", "4": "p_t_4_file"}


@dataclass(frozen=True)
class Table:
    """The numbers of one plot or readout table: named columns (name with unit) of
    possibly unequal length, and the parameters they depend on."""

    name: str                          #: file stem, e.g. "live-locus", "paper-3-4"
    title: str                         #: what it shows, without parameter values
    columns: dict[str, np.ndarray | list[str]]   #: numbers, or words (a name column)
    params: dict[str, float] = field(default_factory=dict)   #: name → value, link order
    settings: dict[str, object] = field(default_factory=dict)  #: Design settings used


def _subset(values: dict, names) -> dict[str, float]:
    return {n: float(values[n]) for n in names}


def live_tables(res: LiveResults, lang: str = "en") -> list[Table]:
    """The three live plots' traces as tables (the markers repeat the lines' points)."""
    sw, ctrl, unc = res.sweep, res.controlled, res.uncontrolled
    state = res.params.as_dict()
    on = res.params.ba > 0
    cur = res.reg.poles if on else np.empty(0, complex)
    crit = critical_point(res)
    locus = {
        "b/a [kg²]": SWEEP_BA, "log₁₀(b/a) [–]": LOG_SWEEP,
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
    k2_now = float(res.reg.kappa2)
    # the current point's κ₁ and κ₂, one column each (at b/a of the header)
    kappa = {
        "b/a [kg²]": SWEEP_BA, "κ₁ [–]": sw.kappa1, "κ₂ [–]": k2,
        tr(lang, "current_ba") + ": κ₁ [–]": np.array([float(res.reg.kappa1)] if on else []),
        tr(lang, "current_ba") + ": κ₂ [–]":
            np.array([k2_now] if on and math.isfinite(k2_now) else []),
    }
    shown = display_index(ctrl.t, ctrl.tau, display_step(res))
    # one time column: the force (4·1) at the waveform's times (the plot draws it from
    # 101 samples over the pulse, the same half-sine)
    accel = {
        "t [s]": ctrl.t[shown],
        tr(lang, "uncontrolled") + ": ẋ₂ [m/s²]": unc.acceleration[shown],
        tr(lang, "with_regulator") + ": ẋ₂ [m/s²]": ctrl.acceleration[shown],
        tr(lang, "axle_force") + " [N]": ctrl.force[shown],
    }
    return [Table("live-locus", tr(lang, "locus_title"), locus, _subset(state, SYSTEM_AND_BA)),
            Table("live-kappa", tr(lang, "kappa_title"), kappa, _subset(state, KAPPA_PARAMS)),
            Table("live-accel", tr(lang, "accel_title"), accel, _subset(state, ALL_PARAMS))]


def _design_settings(d: DesignResults, *names: str) -> dict[str, object]:
    s = d.settings
    out = {"form": s.form}
    if s.form == "stroke":              # σ enters only the stroke-weighted cost
        out["sigma"] = s.sigma
    for n in names:
        out[n] = getattr(s, n)
    return out


def design_tables(bundle: Bundle, lang: str = "en") -> list[Table]:
    """The Design tab's four plots and its readout table, as :func:`.design.design_view`
    draws them: the chosen cost's regulator, the paper's (unless it is the chosen one)
    and the passive system."""
    d, state = bundle.design, bundle.params.as_dict()
    form = d.settings.form
    show_paper = form != "paper"
    chosen, paper, passive = (tr(lang, FORM_NAMES[form]), tr(lang, "d_paper"),
                              tr(lang, "d_passive"))
    locus = {"b/a [kg²]": SWEEP_BA}
    for name, sweep in ((chosen, d.sweep), *([(paper, d.paper_sweep)] if show_paper else [])):
        for i in (0, 1):
            locus[f"{name}: Re λ{'₁₂'[i]} [rad/s]"] = sweep.poles[:, i].real
            locus[f"{name}: Im λ{'₁₂'[i]} [rad/s]"] = sweep.poles[:, i].imag
    locus[tr(lang, "passive_poles") + ": Re λ [rad/s]"] = d.passive.poles.real
    locus[tr(lang, "passive_poles") + ": Im λ [rad/s]"] = d.passive.poles.imag
    now = d.chosen.poles if bundle.params.ba > 0 else np.empty(0, complex)
    locus[tr(lang, "current_ba") + ": Re λ [rad/s]"] = now.real
    locus[tr(lang, "current_ba") + ": Im λ [rad/s]"] = now.imag
    rows = [(passive, 2), *([(paper, 1)] if show_paper else []), (chosen, 0)]
    accel = {"t [s]": d.t, **{f"{n}: ẋ₂ [m/s²]": d.responses[i].acceleration for n, i in rows}}
    weighted = {"t [s]": d.t, **{f"{n}: a_w(t) [m/s²]": d.comfort[i].weighted for n, i in rows}}
    h = (d.h_chosen, d.h_paper, d.h_passive)
    frequency = {"f [Hz]": FREQS, **{f"{n}: |ẋ₂/f| [1/kg]": h[i] for n, i in rows},
                 "|F| [N·s]": d.spectrum, **({"|Wk| [–]": d.wk} if d.settings.wk else {})}
    everything = _subset(state, ALL_PARAMS)
    return [
        Table("design-locus", tr(lang, "d_locus_title"), locus, _subset(state, SYSTEM_AND_BA),
              _design_settings(d, "zeta_min", "t_s")),
        Table("design-accel", tr(lang, "d_accel_title"), accel, everything,
              _design_settings(d)),
        Table("design-weighted", tr(lang, "d_weighted_title"), weighted, everything,
              _design_settings(d)),
        Table("design-frequency", tr(lang, "d_freq_title"), frequency, everything,
              _design_settings(d)),
        Table("design-readouts", tr(lang, "d_ro_file"), _design_readouts(d, lang), everything,
              _design_settings(d)),
    ]


def _design_readouts(d: DesignResults, lang: str) -> dict[str, np.ndarray | list[str]]:
    """The Design readout table, one row per regulator (chosen, paper's, passive) and one
    quantity per column; stroke in m (the page shows mm)."""
    regs = (d.chosen, d.paper, d.passive)
    names = [tr(lang, FORM_NAMES[d.settings.form]), tr(lang, "d_paper"), tr(lang, "d_passive")]
    col = lambda f: np.array([float(f(x)) for x in regs])  # noqa: E731
    cm = lambda f: np.array([float(f(c)) for c in d.comfort])  # noqa: E731
    return {
        tr(lang, "d_regulator") + " [–]": names,
        "k₁ [N/m]": np.array([float(d.chosen.k1), float(d.paper.k1), 0.0]),
        "k₂ [N·s/m]": np.array([float(d.chosen.k2), float(d.paper.k2), 0.0]),
        "f_q [Hz]": col(lambda r: r.f_q), "ζ_q [–]": col(lambda r: r.zeta_q),
        "Re λ₁ [rad/s]": col(lambda r: r.poles[0].real),
        "Im λ₁ [rad/s]": col(lambda r: r.poles[0].imag),
        "Re λ₂ [rad/s]": col(lambda r: r.poles[1].real),
        "Im λ₂ [rad/s]": col(lambda r: r.poles[1].imag),
        tr(lang, "ro_peak_acc") + " [m/s²]": np.array([m.peak_acceleration for m in d.metrics]),
        tr(lang, "ro_stroke") + " [m]": np.array([m.peak_stroke for m in d.metrics]),
        "T [s]": cm(lambda c: c.duration),
        tr(lang, "d_aw") + " [m/s²]": cm(lambda c: c.a_w),
        tr(lang, "d_vdv") + f" [{VDV_UNIT}]": cm(lambda c: c.vdv),
        "MTVV (1 s) [m/s²]": cm(lambda c: c.mtvv),
        tr(lang, "d_crest") + " [–]": cm(lambda c: c.crest_factor),
        tr(lang, "d_band") + " [–]": [" / ".join(tr(lang, BAND_KEYS[b]) for b in c.bands)
                                      for c in d.comfort],
    }


def _paper_params(key: str, bundle: Bundle) -> dict[str, float]:
    state = bundle.params.as_dict()
    if key.startswith("4-"):
        case = bundle.paper.cases[key]
        return _subset({**state, "ba": case.ba, "f_in": case.f_in}, WAVE_PARAMS)
    if key == "3-6":                   # the undamped system (3·12)
        return _subset({**state, "zeta": 0.0}, PAPER_PARAMS[key])
    return _subset(state, PAPER_PARAMS[key])


def _paper_title(key: str, title: str, lang: str) -> str:
    what = FILE_TITLES.get("4" if key.startswith("4-") else key)
    return tr(lang, "p_fig", key=key, what=tr(lang, what)) if what else title


def tables(bundle: Bundle, lang: str = "en") -> list[Table]:
    """Every table: the live plots, the Design tab's, then the paper's figures."""
    out = live_tables(bundle.live, lang) + design_tables(bundle, lang)
    for f in paper_figures(bundle, lang):
        out.append(Table(f"paper-{f.key}", _paper_title(f.key, f.title, lang),
                         dict(f.columns), _paper_params(f.key, bundle)))
    return out


# -- CSV -------------------------------------------------------------------------------------

def _setting_text(name: str, value, lang: str) -> str:
    if name == "form":
        return f"{tr(lang, 'd_form')} = {tr(lang, FORM_LABELS[value])}"
    p = next(q for q in DESIGN_PARAMS if q.name == name)
    return f"{p.label} = {fmt_exact(value)}{' ' + p.unit if p.unit else ''}"


def parameter_line(table: Table, lang: str = "en") -> str:
    """The table's parameters with units, each once, as people read them (1×10⁵ kg²),
    then the Design settings it was computed with."""
    parts = [f"{BY_NAME[n].label} = {fmt_exact(v)}"
             f"{' ' + BY_NAME[n].unit if BY_NAME[n].unit else ''}"
             for n, v in table.params.items()]
    parts += [_setting_text(n, v, lang) for n, v in table.settings.items()]
    return ", ".join(parts)


def _cell(x) -> str:
    if isinstance(x, str):
        return _quote(x)
    x = float(x)
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return format_number(x)


def _column(values) -> list | np.ndarray:
    return list(values) if isinstance(values, list) else np.asarray(values, float).ravel()


def csv_text(table: Table, lang: str = "en") -> str:
    """One table as CSV: two ``#`` lines (the title; the parameters; each one field,
    quoted when it holds a comma), a header row of column names with units, then the rows
    (short columns end in empty cells)."""
    names = list(table.columns)
    cols = [_column(table.columns[n]) for n in names]
    rows = max((len(c) for c in cols), default=0)
    buf = io.StringIO()
    buf.write(f"{_quote('# suspdash: ' + table.title)}\n"
              f"{_quote('# ' + parameter_line(table, lang))}\n")
    buf.write(",".join(_quote(n) for n in names) + "\n")
    for i in range(rows):
        buf.write(",".join(_cell(c[i]) if i < len(c) else "" for c in cols) + "\n")
    return buf.getvalue()


def _quote(name: str) -> str:
    return '"' + name.replace('"', '""') + '"' if any(c in name for c in ',"\n') else name


def read_csv(text: str) -> tuple[str, dict[str, np.ndarray | list[str]]]:
    """The inverse of :func:`csv_text` (a leading byte-order mark is skipped): (the ``#``
    lines, columns); a column that is not all numbers comes back as its words."""
    rows = list(csv.reader(text.removeprefix("\ufeff").splitlines()))
    n = next(i for i, row in enumerate(rows) if not (row and row[0].startswith("#")))
    head = "\n".join(row[0] for row in rows[:n])
    names, rows = rows[n], rows[n + 1:]
    cols = {}
    for j, name in enumerate(names):
        cells = [r[j] for r in rows if j < len(r) and r[j] != ""]
        try:
            cols[name] = np.array([float(c) for c in cells])
        except ValueError:
            cols[name] = cells
    return head, cols


# -- the link and the file names -------------------------------------------------------------

def state_link(bundle: Bundle, href, lang: str = "en") -> str:
    """The link that reopens the exported state: the page's own address (``href``, as
    the browser shows it) with the query of the state, its Design settings, its language
    and the view of ``href``. Without a usable http(s) address, the query alone."""
    search = Search("")
    base = ""
    if isinstance(href, str) and len(href) <= 4096:
        parts = urlsplit(href)
        if parts.scheme in ("http", "https") and parts.netloc:
            base = urlunsplit((parts.scheme, parts.netloc, parts.path or "/", "", ""))
            search = Search("?" + parts.query)
    choices, _ = parse_choices(search)
    s = bundle.settings
    design = {"form": s.form, "sigma": s.sigma, "zeta_min": s.zeta_min, "t_s": s.t_s,
              "wk": s.wk}
    return base + encode_query(bundle.params.as_dict(), design, lang=lang,
                               view=choices["view"], present=choices["present"])


def file_stem(bundle: Bundle, lang: str = "en") -> str:
    """``suspdash-en_zeta-0.3_m-300_fn-1_ba-1e5_fin-2_Z-29.42``: the language and the six
    parameters, machine-readable."""
    values = bundle.params.as_dict()
    return f"suspdash-{lang}_" + "_".join(f"{p.key}-{format_number(values[p.name])}"
                                          for p in PARAMS)


# -- JSON -----------------------------------------------------------------------------------

def _finite_or_none(values) -> list:
    return [float(x) if math.isfinite(x) else None for x in np.asarray(values, float).ravel()]


def _json_column(values) -> list:
    return list(values) if isinstance(values, list) else _finite_or_none(values)


def json_text(bundle: Bundle, lang: str = "en", href=None) -> str:
    """Parameters (with units), the Design settings, the link, readouts and every table's
    columns with the parameters they depend on, as one JSON document. JSON has no
    infinity: a non-finite number is ``null``."""
    res, values = bundle.live, bundle.params.as_dict()
    r, mc, mu = res.reg, res.m_controlled, res.m_uncontrolled
    s = bundle.settings
    doc = {
        "parameters": {p.name: {"value": values[p.name], "unit": p.unit or "-"}
                       for p in PARAMS},
        "design settings": {"form": s.form, "sigma": s.sigma, "zeta_min": s.zeta_min,
                            "t_s [s]": s.t_s, "wk": s.wk},
        "link": state_link(bundle, href, lang),
        "regulator": {
            "k1 [N/m]": float(r.k1), "k2 [N·s/m]": float(r.k2),
            "kappa1 [-]": float(r.kappa1), "kappa2 [-]": _finite_or_none([r.kappa2])[0],
            "f_q [Hz]": float(r.f_q), "zeta_q [-]": float(r.zeta_q), "f_dq [Hz]": float(r.f_dq),
            "poles [rad/s]": [[float(p.real), float(p.imag)] for p in r.poles],
            "critical b/a [kg²]": _finite_or_none([res.critical_ba])[0],
        },
        "metrics": {
            name: {
                "peak acceleration [m/s²]": m.peak_acceleration,
                "rms acceleration [m/s²]": m.rms_acceleration,
                "peak stroke [m]": m.peak_stroke, "peak control [N]": m.peak_control,
                "settling time [s]": _finite_or_none([m.settling_time])[0],
            } for name, m in (("regulated", mc), ("passive", mu))
        },
        "plots": {t.name: {"title": t.title, "parameters": t.params,
                           **({"design settings": t.settings} if t.settings else {}),
                           "columns": {n: _json_column(v) for n, v in t.columns.items()}}
                  for t in tables(bundle, lang)},
    }
    return json.dumps(doc, ensure_ascii=False, indent=1, allow_nan=False)


# -- the HTML report -------------------------------------------------------------------------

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



#: The report's style. Its MathML is drawn by the browser in the first math font it has;
#: MathML Core reads no columnalign or columnspacing, so CSS aligns the split of (4·3).
REPORT_CSS = """
body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,sans-serif;color:#1a1a1a;
max-width:1100px;margin:0 auto;padding:12px}
h1{font-size:1.4rem}h2{font-size:1.15rem;margin-top:1.6em}
table{border-collapse:collapse;font-variant-numeric:tabular-nums;margin:6px 0 14px;
display:block;max-width:100%;overflow-x:auto}
th,td{padding:3px 10px 3px 0;border-bottom:1px solid #eee;text-align:right}
th[scope=row],caption{text-align:left}caption{font-weight:700}
.plot{height:420px;border:1px solid #ddd;border-radius:6px;margin:8px 0}
math{font-family:'Cambria Math','STIX Two Math','Latin Modern Math','DejaVu Math TeX Gyre',
math}
mtd[columnalign=left]{text-align:left}mtd[columnalign=right]{text-align:right}
mtable[columnspacing='0em']>mtr>mtd{padding-left:0;padding-right:0}
h3{font-size:1rem;margin:1.2em 0 .3em}
.eq{display:flex;align-items:center;gap:12px;margin:2px 0}
.eq .math{flex:1 1 auto;min-width:0;overflow-x:auto;overflow-y:hidden;padding:2px 0}
.eq .tag{flex:none;color:#555}
.note{margin:0 0 6px;color:#555;font-size:.92rem}
.erratum{color:#6b2600;font-size:.92rem}.errata li{margin:4px 0}
.m{display:inline-block;max-width:100%;overflow-x:auto;overflow-y:hidden;vertical-align:middle}
figcaption,.caption{color:#555;font-size:.92rem}
.link a{overflow-wrap:anywhere}
"""


def _plots(figures, lang: str) -> tuple[list[str], list[str]]:
    """(figure elements, Plotly.newPlot calls) of (id, figure, caption) triples: each with
    the page's toolbar, in ``lang``."""
    plots, scripts = [], []
    for name, fig, caption in figures:
        config = json.dumps(graph_config(lang, paper=name.startswith("paper-")),
                            ensure_ascii=False)
        plots.append(f"<figure><div class='plot' id='{name}'></div>"
                     f"<figcaption>{_html.escape(caption)}</figcaption></figure>")
        scripts.append(f"Plotly.newPlot({json.dumps(name)}, {to_json_plotly(fig['data'])}, "
                       f"{to_json_plotly(fig['layout'])}, {config});")
    return plots, scripts


def _h2(lang: str, key: str) -> str:
    return f"<h2>{_html.escape(tr(lang, key))}</h2>"


def _erratum_html(key: str, lang: str) -> str:
    """One erratum as a sentence: its words escaped, its printed and correct forms MathML."""
    return "".join(f"<span class='m'>{mathml(value)}</span>" if kind == "tex"
                   else _html.escape(value) for kind, value in erratum_parts(key, lang))


def _equations_html(bundle: Bundle, lang: str) -> str:
    """The Equations tab: each section's equations as MathML (from the TeX the tab shows),
    each in a box that scrolls sideways on its own when it is wider than the page, with
    the paper's number beside it, its note under it and the errata after them."""
    out = []
    for sec in equation_sections(bundle, lang):
        out.append(f"<section class='eqs' id='eq-{sec.key}'><h3>{_html.escape(sec.title)}</h3>")
        for eq in sec.symbolic + sec.substituted:
            tag = f"<span class='tag'>({_html.escape(eq.tag)})</span>" if eq.tag else ""
            out.append(f"<div class='eq'><div class='math'>{mathml(eq.tex, 'block')}</div>"
                       f"{tag}</div>")
            if eq.note:
                out.append(f"<p class='note'>{_html.escape(eq.note)}</p>")
        out += [f"<p class='erratum'>{_erratum_html(key, lang)}</p>" for key in sec.errata]
        out.append("</section>")
    return "".join(out)


def report_html(bundle: Bundle, lang: str = "en", href=None) -> str:
    """A one-file HTML report: the link that reopens the state, parameters, readouts,
    every plot (the page's plotly.js bundle inlined, so it opens offline), the Design tab,
    the equations with the current numbers and the errata."""
    res, params = bundle.live, bundle.params.as_dict()
    live = [(name, apply_updates(base(lang), updates), "") for name, base, updates in (
        ("live-locus", locus_base, locus_updates(res, True, lang)),
        ("live-kappa", kappa_base, kappa_updates(res, True, lang)),
        ("live-accel", accel_base, accel_updates(res, True, lang)))]
    view = design_view(bundle, lang)
    design = [(f"design-{k}", getattr(view, k), "")
              for k in ("locus", "frequency", "accel", "weighted")]
    paper = [(f"paper-{f.key}", f.figure, f.caption) for f in paper_figures(bundle, lang)]
    param_rows = "".join(
        f"<tr><th scope='row'>{_html.escape(p.label)}</th>"
        f"<td>{fmt_exact(params[p.name])}</td><td>{_html.escape(p.unit or '–')}</td></tr>"
        for p in PARAMS)
    errata = "".join(f"<li>{_erratum_html(key, lang)}</li>" for key in ERRATA)
    (p_live, s_live), (p_design, s_design), (p_paper, s_paper) = (
        _plots(live, lang), _plots(design, lang), _plots(paper, lang))
    scripts = s_live + s_design + s_paper
    link = _html.escape(state_link(bundle, href, lang), quote=True)
    title = tr(lang, "title")
    return (
        f"<!DOCTYPE html><html lang='{lang}'><head><meta charset='utf-8'>"
        f"<meta name='viewport' content='width=device-width, initial-scale=1'>"
        f"<title>{_html.escape(title)}</title><style>{REPORT_CSS}</style>"
        f"<script>{plotlyjs.source()}</script>"
        f"<script>{plotlyjs.locale_source(lang)}</script></head><body>"
        f"<h1>{_html.escape(title)}</h1>"
        f"<p class='link'>{_html.escape(tr(lang, 'report_link'))} "
        f"<a id='state-link' href=\"{link}\">{link}</a></p>"
        f"{_h2(lang, 'parameters')}<table>{param_rows}</table>"
        f"{_h2(lang, 'readouts')}{_component_html(readouts(res, lang))}"
        f"{_h2(lang, 'tab_live')}{''.join(p_live)}"
        f"{_h2(lang, 'tab_design')}{''.join(p_design)}{_component_html(view.readouts)}"
        f"{_h2(lang, 'tab_paper')}{''.join(p_paper)}"
        f"{_h2(lang, 'tab_equations')}{_equations_html(bundle, lang)}"
        f"{_h2(lang, 'errata_title')}<ul class='errata'>{errata}</ul>"
        f"<script>{''.join(scripts)}</script></body></html>")


def export_file(kind: str, bundle: Bundle, lang: str = "en", href=None
                ) -> tuple[str, bytes, str]:
    """(file name, content, MIME type) of the ``kind`` export: csv, json or html.

    ``href``: the page's address, for the link that reopens the state (JSON, report).
    CSV files start with a UTF-8 byte-order mark, so that spreadsheet programs read their
    Greek and Japanese as UTF-8.
    """
    stem = file_stem(bundle, lang)
    if kind == "csv":
        buf = io.BytesIO()
        with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
            for t in tables(bundle, lang):
                zf.writestr(f"{t.name}.csv", csv_text(t, lang).encode("utf-8-sig"))
        return f"{stem}.zip", buf.getvalue(), "application/zip"
    if kind == "json":
        return (f"{stem}.json", json_text(bundle, lang, href).encode("utf-8"),
                "application/json")
    if kind == "html":
        return f"{stem}.html", report_html(bundle, lang, href).encode("utf-8"), "text/html"
    raise ValueError(f"unknown export kind {kind!r}: allowed csv, json, html")

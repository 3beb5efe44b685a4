"""The "Design" tab: the cost formulation, ISO 2631 comfort and the frequency response.

Beyond the paper: the regulator that prices the true sprung-mass acceleration
(with and without a stroke weight) next to the paper's, its pole locus with the design
requirements shaded, its waveform and Wk-weighted waveform, and |ẋ₂/f| against frequency.
Plain-dict figures from :mod:`.plotkit`, pure functions of
:class:`.results.DesignResults` (:func:`suspdash.lq_regulate`, :func:`suspdash.gain_response`,
:func:`suspdash.comfort_metrics` and :func:`suspdash.acceleration_response`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from dash import html

from . import plotkit as pk
from .format import fmt, fmt_pole
from .i18n import tr
from .plotkit import BLACK, BLUE, GREEN, GREY, PURPLE, VERMILLION
from .results import FREQS, SWEEP_BA, Bundle, DesignResults
from .urlstate import DESIGN_DEFAULTS

__all__ = ["BAND_KEYS", "DESIGN_DEFAULTS", "FORMS", "FORM_NAMES", "FREQS", "SPECTRUM_DECADES",
           "VDV_UNIT", "DesignView", "design_view", "settle_line", "spectrum_range"]

#: Cost formulations: (a) the paper's, (b) the true acceleration, (c) (b) plus stroke.
FORMS = ("paper", "true", "stroke")
#: The i18n key of each form's regulator, as legends and the readout table name it.
FORM_NAMES = {"paper": "d_chosen_paper", "true": "d_chosen_true", "stroke": "d_chosen_stroke"}
#: The i18n key of each ISO 2631-1 Annex C band (the names of suspdash.comfort.COMFORT_BANDS).
BAND_KEYS = {"not_uncomfortable": "band_not_uncomfortable",
             "a_little_uncomfortable": "band_a_little_uncomfortable",
             "fairly_uncomfortable": "band_fairly_uncomfortable",
             "uncomfortable": "band_uncomfortable",
             "very_uncomfortable": "band_very_uncomfortable",
             "extremely_uncomfortable": "band_extremely_uncomfortable"}
#: b/a of each point of the b/a sweep, as every b/a is written (format.fmt).
BA_TEXT = [fmt(float(b)) for b in SWEEP_BA]
#: The unit of the vibration dose value (∫a_w⁴dt)^¼, ISO 2631-1 6.3.2.
VDV_UNIT = "m/s¹·⁷⁵"
SHADE = "rgba(213,94,0,0.10)"


@dataclass(frozen=True)
class DesignView:
    """Everything the Design tab shows for one state."""

    locus: dict
    accel: dict
    weighted: dict
    frequency: dict
    readouts: list
    chosen: object       # LQResult at the current b/a
    t: np.ndarray        # the waveforms' time grid [s]


def settle_line(t_s: float) -> float:
    """Re λ = −4.6/T_s: a pole right of it decays by less than 1 % in T_s. [1/s]"""
    return -4.6 / t_s


def design_view(bundle: Bundle, lang: str = "en") -> DesignView:
    """The Design tab for one state and the tab's own settings (``bundle.settings``)."""
    d = bundle.design
    form = d.settings.form
    r_chosen, r_paper, r_passive = d.responses
    c_chosen, c_paper, c_passive = d.comfort
    show_paper = form != "paper"
    t = d.t
    return DesignView(
        locus=_locus(d, show_paper, lang),
        accel=_waves(t, [(r_passive, "d_passive", GREY, 2.5, None),
                         *([(r_paper, "d_paper", PURPLE, 2.5, "dot")] if show_paper else []),
                         (r_chosen, FORM_NAMES[form], BLUE, 3, None)],
                     "d_accel_title", "ẋ₂ [m/s²]", lang),
        weighted=_waves(t, [(c_passive, "d_passive", GREY, 2.5, None),
                            *([(c_paper, "d_paper", PURPLE, 2.5, "dot")] if show_paper else []),
                            (c_chosen, FORM_NAMES[form], BLUE, 3, None)],
                        "d_weighted_title", "a_w(t) [m/s²]", lang, weighted=True),
        frequency=_frequency(d, show_paper, lang),
        readouts=_readouts(d, lang),
        chosen=d.chosen, t=t)


# -- figures ----------------------------------------------------------------------------

def _line(name, x, y, color, width=3, dash=None, hover="", yaxis="y", text=None):
    """A curve without the points an axis cannot show (|ẋ₂/f| of an undamped passive system
    is infinite at resonance; nothing is drawn there)."""
    return pk.line(name, x, y, color, pk.hover(hover), dash=dash, width=width, yaxis=yaxis,
                   text=text, mask=pk.finite(x, y))


def _points(name, x, y, color, symbol, hover):
    return pk.points(name, x, y, color, pk.hover(hover), symbol=symbol, size=14,
                     outline=color, outline_width=3)


def _locus(d: DesignResults, show_paper: bool, lang: str) -> dict:
    sweep, paper_sweep, now = d.sweep, d.paper_sweep, d.chosen
    zeta_min, t_s = d.settings.zeta_min, d.settings.t_s
    hover = "b/a = %{text} kg²<br>λ = %{x:.4g} %{y:+.4g}i rad/s"
    data = []
    if show_paper:
        for i in (0, 1):
            p = paper_sweep.poles[:, i]
            data.append({**_line(tr(lang, "d_paper") if i == 0 else "", p.real, p.imag,
                                 PURPLE, 2, "dot", hover, text=BA_TEXT),
                         "showlegend": i == 0})
    for i in (0, 1):
        p = sweep.poles[:, i]
        data.append({**_line(tr(lang, FORM_NAMES[now.form]) if i == 0 else "", p.real,
                             p.imag, BLUE, 3, None, hover, text=BA_TEXT),
                     "showlegend": i == 0})
    passive = d.passive.poles
    data.append(_points(tr(lang, "passive_poles"), passive.real, passive.imag, BLACK,
                        "x-thin", "λ = %{x:.4g} %{y:+.4g}i rad/s"))
    if float(now.ba) > 0:
        data.append(_points(tr(lang, "current_ba"), now.poles.real, now.poles.imag, VERMILLION,
                            "circle-open", "λ = %{x:.4g} %{y:+.4g}i rad/s"))
    pts = np.concatenate([sweep.poles.ravel(), passive, paper_sweep.poles.ravel()
                          if show_paper else passive])
    cplx = pts[np.abs(pts.imag) > 0]
    left = float(np.min((cplx if cplx.size else pts).real)) * 1.3
    left = min(left, 1.5 * settle_line(t_s), -1e-3)
    top = max(float(np.max(np.abs(pts.imag))) * 1.15, 0.3 * -left)
    # requirement regions (shaded where a pole would miss it), as MATLAB's tool draws them
    theta = math.acos(min(max(zeta_min, 0.0), 1.0))
    far = 10.0 * max(-left, top)
    wedge = [(0.0, 0.0), (-far * math.cos(theta), far * math.sin(theta)),
             (0.0, far * math.sin(theta))]
    path = lambda pts_: "M " + " L ".join(f"{x:.6g},{y:.6g}" for x, y in pts_) + " Z"  # noqa: E731
    shapes = [
        {"type": "path", "path": path(wedge), "fillcolor": SHADE, "line": {"width": 0},
         "layer": "below"},
        {"type": "path", "path": path([(x, -y) for x, y in wedge]), "fillcolor": SHADE,
         "line": {"width": 0}, "layer": "below"},
        {"type": "line", "x0": 0, "y0": 0, "x1": -far * math.cos(theta),
         "y1": far * math.sin(theta), "line": {"color": VERMILLION, "width": 1.5, "dash": "dash"}},
        {"type": "line", "x0": 0, "y0": 0, "x1": -far * math.cos(theta),
         "y1": -far * math.sin(theta), "line": {"color": VERMILLION, "width": 1.5,
                                                 "dash": "dash"}},
        {"type": "rect", "x0": settle_line(t_s), "x1": far, "y0": -far, "y1": far,
         "fillcolor": SHADE, "line": {"width": 0}, "layer": "below"},
        {"type": "line", "x0": settle_line(t_s), "x1": settle_line(t_s), "y0": -far, "y1": far,
         "line": {"color": GREEN, "width": 1.5, "dash": "dash"}},
    ]
    notes = [
        {"x": settle_line(t_s), "y": 0.02, "xref": "x", "yref": "paper", "showarrow": False,
         "xanchor": "right", "yanchor": "bottom",
         "text": tr(lang, "d_settle_note", ts=fmt(t_s), re=fmt(settle_line(t_s))),
         "font": {"color": pk.text_color(GREEN), "size": 12},
         "bgcolor": "rgba(255,255,255,0.85)"},
        {"x": 0.01, "y": 0.98, "xref": "paper", "yref": "paper", "showarrow": False,
         "xanchor": "left", "yanchor": "top", "text": tr(lang, "d_zeta_note", z=fmt(zeta_min)),
         "font": {"color": pk.text_color(VERMILLION), "size": 12},
         "bgcolor": "rgba(255,255,255,0.85)"},
    ]
    return {"data": data, "layout": pk.layout(
        tr(lang, "d_locus_title"), shapes=shapes, annotations=notes,
        xaxis=pk.axis("Re λ [rad/s]", range=[left, 0.1 * -left]),
        yaxis=pk.axis("Im λ [rad/s]", range=[-top, top], scaleanchor="x", scaleratio=1))}


def _waves(t, rows, title_key, y_title, lang, weighted=False) -> dict:
    data = []
    for src, key, color, width, dash in rows:
        y = src.weighted if weighted else src.acceleration
        data.append(_line(tr(lang, key), t, y, color, width, dash,
                          y_title.split(" [")[0] + " = %{y:.4g} m/s²"))
    return {"data": data, "layout": pk.layout(
        tr(lang, title_key), xaxis=pk.axis("t [s]", range=[0.0, float(t[-1])],
                                           unifiedhovertitle=pk.time_hover()),
        yaxis=pk.axis(y_title), hovermode="x unified")}


def _frequency(d: DesignResults, show_paper: bool, lang: str) -> dict:
    f, form, f_in, show_wk = FREQS, d.settings.form, d.params.f_in, d.settings.wk
    h_passive, h_chosen, spectrum = d.h_passive, d.h_chosen, d.spectrum
    hover = "f = %{x:.4g} Hz<br>|ẋ₂/f| = %{y:.4g} 1/kg"
    data = [_line(tr(lang, "d_passive"), f, h_passive, GREY, 2.5, None, hover)]
    if show_paper:
        data.append(_line(tr(lang, "d_paper"), f, d.h_paper, PURPLE, 2.5, "dot", hover))
    data.append(_line(tr(lang, FORM_NAMES[form]), f, h_chosen, BLUE, 3, None, hover))
    data.append(_line(tr(lang, "d_spectrum"), f, spectrum, BLACK, 2, "dash",
                      "f = %{x:.4g} Hz<br>|F| = %{y:.4g} N·s", yaxis="y2"))
    # decades only, labelled, with unlabelled minor ticks: "10⁻¹ 2" read as "10⁻¹²"
    decades = {"type": "log", "exponentformat": "power", "dtick": 1,
               "minor": {"ticks": "outside", "ticklen": 4, "showgrid": False}}
    layout = {
        "xaxis": pk.axis("f [Hz]", anchor="y3", **decades),
        "yaxis": pk.axis("|ẋ₂/f| [1/kg]", domain=[0.3, 1.0] if show_wk else [0.0, 1.0],
                         **decades),
        "yaxis2": {**pk.axis("|F| [N·s]", range=spectrum_range(spectrum), **decades),
                   "overlaying": "y", "side": "right", "showgrid": False, "mirror": False},
        "shapes": [{"type": "line", "xref": "x", "yref": "paper", "x0": f_in, "x1": f_in,
                    "y0": 0, "y1": 1, "line": {"color": VERMILLION, "width": 2}}],
        "annotations": [{"x": math.log10(f_in), "y": 1.0, "xref": "x", "yref": "paper",
                         "text": f"f_in = {fmt(f_in)} Hz", "showarrow": False,
                         "xanchor": "left", "yanchor": "top", "xshift": 4,
                         "font": {"color": pk.text_color(VERMILLION), "size": 12},
                         "bgcolor": "rgba(255,255,255,0.85)"}],
    }
    if show_wk:
        data.append(_line("|Wk| (ISO 2631-1)", f, d.wk, GREEN, 2.5, None,
                          "f = %{x:.4g} Hz<br>|Wk| = %{y:.3f}", yaxis="y3"))
        layout["yaxis3"] = pk.axis("|Wk| [–]", domain=[0.0, 0.22], range=[0, 1.15])
    else:
        layout["yaxis3"] = {"visible": False, "domain": [0.0, 0.0]}
        layout["xaxis"]["anchor"] = "y"
    return {"data": data, "layout": pk.layout(tr(lang, "d_freq_title"), **layout)}


#: Decades of the pulse spectrum shown below its peak: its zeros (at multiples of the pulse
#: frequency past the main lobe) would otherwise stretch the axis over 17 decades.
SPECTRUM_DECADES = 5


def spectrum_range(spectrum: np.ndarray) -> list[float]:
    """log₁₀ range of the pulse-spectrum axis: from SPECTRUM_DECADES below the peak of
    |F| to a little above it (a fixed range: autorange follows the zeros). [log₁₀ N·s]"""
    finite = np.asarray(spectrum, float)
    finite = finite[np.isfinite(finite) & (finite > 0)]
    top = math.log10(float(np.max(finite))) if finite.size else 0.0
    return [top - SPECTRUM_DECADES, top + 0.2]


# -- readouts ---------------------------------------------------------------------------

def _readouts(d: DesignResults, lang: str) -> list:
    now, paper, s, ba, form = d.chosen, d.paper, d.s, d.params.ba, d.settings.form
    c_c, c_p, c_0 = d.comfort
    m_c, m_p, m_0 = d.metrics

    def row(label, unit, *cells):
        return html.Tr([html.Th(label, scope="row"), *[html.Td(c) for c in cells],
                        html.Td(unit, className="unit")])

    poles = [", ".join(fmt_pole(complex(p)) for p in x) for x in
             (now.poles, paper.poles, d.passive.poles)]
    return [html.Table(className="readout-table", id="design-readout", children=[
        # one grid for the three loops: one duration T for every comfort value
        html.Caption(tr(lang, "d_ro_caption", ba=fmt(ba), T=fmt(c_c.duration))),
        html.Thead(html.Tr([html.Th(""), html.Th(tr(lang, FORM_NAMES[form])),
                            html.Th(tr(lang, "d_paper")), html.Th(tr(lang, "d_passive")),
                            html.Th("")])),
        html.Tbody([
            row("k₁", "N/m", fmt(float(now.k1)), fmt(float(paper.k1)), "0"),
            row("k₂", "N·s/m", fmt(float(now.k2)), fmt(float(paper.k2)), "0"),
            row("f_q", "Hz", fmt(float(now.f_q)), fmt(float(paper.f_q)), fmt(s.f_n)),
            row("ζ_q", "–", fmt(float(now.zeta_q)), fmt(float(paper.zeta_q)), fmt(s.zeta)),
            row("λ₁, λ₂", "rad/s", *poles),
            row(tr(lang, "ro_peak_acc"), "m/s²", *(fmt(m.peak_acceleration)
                                                   for m in (m_c, m_p, m_0))),
            row(tr(lang, "ro_stroke"), "mm", *(fmt(1e3 * m.peak_stroke)
                                                for m in (m_c, m_p, m_0))),
            row(tr(lang, "d_aw"), "m/s²", *(fmt(c.a_w) for c in (c_c, c_p, c_0))),
            row(tr(lang, "d_vdv"), VDV_UNIT, *(fmt(c.vdv) for c in (c_c, c_p, c_0))),
            row("MTVV (1 s)", "m/s²", *(fmt(c.mtvv) for c in (c_c, c_p, c_0))),
            row(tr(lang, "d_crest"), "–", *(fmt(c.crest_factor) for c in (c_c, c_p, c_0))),
            row(tr(lang, "d_band"), "", *(" / ".join(tr(lang, BAND_KEYS[b]) for b in c.bands)
                                          for c in (c_c, c_p, c_0))),
        ])]),
        html.P(tr(lang, "d_ro_note"), className="caption")]

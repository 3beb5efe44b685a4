"""The paper's figures (Figs. 2-1 … 4-7), live for the current parameters.

:func:`paper_figures` turns the core results of one state
(:class:`.results.PaperResults`) into one :class:`PaperFigure` per figure of the
paper, in the paper's order: a plain-dict Plotly figure (as :mod:`suspdash.ui.figures` builds them:
no go.Figure, curves as float32 typed arrays), its title, a caption naming the
equations it draws with the current numbers, and the float64 values behind
every curve (``columns``, for CSV/JSON export).

Every sweep is one vectorised core call (made in :mod:`.results`): the b/a
sweep (Figs. 2-1, 3-1, 3-2, 3-3, 3-5) is shared, Fig. 3-4 sweeps κ₁, Fig. 3-6 the
undamped system and Fig. 3-7 ζ (:func:`suspdash.regulate_zeta`); Figs. 4-2…4-7 are
the six cases of Table 4-1 with the current m, f_n, ζ and Z.

Every user-visible string is in :data:`suspdash.ui.i18n.TEXT` (keys ``p_…``);
formulas, which are symbols only and the same in both languages, are in
:data:`EQUATIONS`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import plotkit as pk
from .format import fmt
from .i18n import strings
from .plotkit import BLACK, BLUE, GREEN, GREY, ORANGE, PURPLE, PURPLE_TEXT, VERMILLION
from .results import SWEEP_BA, ZETA_SWEEP, Bundle, PaperResults

__all__ = ["EQUATIONS", "PAPER_KEYS", "ZETA_SWEEP", "PaperFigure", "paper_figures",
           "paper_graph_id"]

#: The paper's figures, in its order (Fig. 4-1, the input pulse, is drawn in every 4-x).
PAPER_KEYS = ("2-1", "3-1", "3-2", "3-3", "3-4", "3-5", "3-6", "3-7",
              "4-2", "4-3", "4-4", "4-5", "4-6", "4-7")
SQRT_HALF = math.sqrt(0.5)


def paper_graph_id(key: str) -> str:
    """Graph id of the paper's figure ``key``, e.g. ``graph-paper-3-4``."""
    return f"graph-paper-{key}"


@dataclass(frozen=True)
class PaperFigure:
    """One figure of the paper for the current parameters.

    ``columns`` maps a column name (with its unit, in the figure's language) to
    the float64 values of the curves as computed by the core: the x values
    first, then each curve's y values in trace order, all of one length (one
    CSV table per figure); Fig. 3-1 adds its sweep parameter b/a first. The
    traces draw exactly these values (as float32) except entries an axis
    cannot show, which are left out of the trace: inf (κ₂ at ζ = 0; Fig. 3-4
    draws no curve at ζ = 0) and, on a log axis, values <= 0 (κ₂ at b/a = 0).
    Marker points (the current parameters) are not in ``columns``.
    """

    key: str                         #: the paper's figure number, e.g. "3-4"
    graph_id: str                    #: dcc.Graph id, e.g. "graph-paper-3-4"
    title: str                       #: also the figure's layout title
    caption: str                     #: the equations drawn, with the current numbers
    equations: tuple[str, ...]       #: the equation numbers drawn, e.g. ("3·11",)
    figure: dict                     #: plain-dict Plotly figure
    columns: dict[str, np.ndarray]   #: name [unit] → float64 values of the curves


# ------------------------------------------------------------------------------ strings

#: Formulas, as in the paper (corrected where docs/errata.md says so): the same in
#: both languages.
EQUATIONS = {
    "2-1": "(2·7) v = am²ω²(R₁ − 1), (2·8) w = 2am²ζω(R₂ − 1), (2·10) R₁ = √(1 + b/(am²)), "
           "R₂ = √(R₁² + (R₁ − 1)/(2ζ²)).",
    "3-1": "(3·6) λ₁,₂ = ω(−ζR₂ ± √((ζR₂)² − R₁)); (3·7) b/a = [((1 + √(1 + 8ζ²))/(4ζ²))² − 1]m².",
    "3-2": "(3·8) f_q = f_n√(1 + κ₁), (3·9) ζ_q = ζ√(1 + κ₁ + (1/(2ζ²))(1 − 1/(1 + κ₁))).",
    "3-3": "(3·8) f_q = f_n√R₁, (3·9) ζ_q = ζR₂/√R₁, (3·10) f_dq = √(R₁ − (ζR₂)²)·f_n "
           "= √(1 − ζ_q²)·f_q.",
    "3-4": "(3·11) (κ₁ + 1 + 1/(4ζ²))² − (κ₂ + 1)² = (1/(2ζ²))(1 + 1/(8ζ²)); "
           "κ₂ → κ₁ + 1/(4ζ²).",
    "3-5": "(3·3) κ₁ = k₁/k = R₁ − 1, κ₂ = k₂/c = R₂ − 1.",
    "3-6": "(2·14) ζR₂|ζ=0 = √(½(R₁ − 1)); (3·12) ζ_q = √(½(1 − 1/R₁)) "
           "= √(½(1 − 1/(1 + κ₁))) → 1/√2 (b/a → ∞).",
    "3-7": "(3·3) κ₂ = R₂ − 1, (3·9) ζ_q = ζR₂/√R₁, R₂ = √(R₁² + (R₁ − 1)/(2ζ²)).",
    "4": "(4·1) X(s) = L[x(t)], f(t) = Z sin(πt/τ) (0 ≤ t ≤ τ); (4·2) D = ζωR₂, "
         "J = √(ω²R₁ − D²), K = (ω²R₁ − (π/τ)²)/(2D); (4·3) ẋ₂(t); "
         "(4·4) S = 0 (t ≤ τ), 1 (t > τ).",
}


# ------------------------------------------------------------------------------ plot pieces

LOG_BA = {"type": "log", "exponentformat": "power", "dtick": 2, "range": [0, 10]}
TWO_PANELS = ([0.55, 1.0], [0.0, 0.45])   # y domains: top, bottom


def _ba_lines(core: PaperResults, T: dict, label_y: float = 0.02) -> tuple[list, list]:
    """Vertical lines and labels at the current and the critical b/a (log b/a axis)."""
    shapes, notes = [], []
    ba, crit = core.params.ba, core.crit
    if ba > 0:
        shapes.append(pk.vline(ba, VERMILLION, "solid"))
        notes.append(pk.note(T["current"], math.log10(ba), label_y, VERMILLION,
                           yanchor="bottom"))
    if SWEEP_BA[0] < crit < SWEEP_BA[-1]:
        shapes.append(pk.vline(crit, GREEN, "dot"))
        right = math.log10(crit) > 6.0          # left of the line near the axis' end
        # two lines: beside its line it stays clear of the tick labels, also in large type
        notes.append(pk.note(f"{T['critical']}<br>{fmt(crit)} kg²", math.log10(crit), 0.98, GREEN,
                           yanchor="top", xanchor="right" if right else "left"))
    return shapes, notes


def _title(T: dict, key: str, what_key: str, **fields) -> str:
    return T["fig"].format(key=key, what=T[what_key].format(**fields))


def _entry(key, title, caption, equations, data, layout, columns) -> PaperFigure:
    figure = {"data": data, "layout": pk.layout(title, **layout)}
    return PaperFigure(key=key, graph_id=paper_graph_id(key), title=title, caption=caption,
                       equations=equations, figure=figure,
                       columns={k: np.asarray(v, dtype=float) for k, v in columns.items()})


#: b/a in a hover, as every b/a is written (format.fmt): from each point's ``text``.
B_HOVER = "b/a = %{text} kg²"


def _ba_text(ba) -> list[str]:
    """The ``text`` of a curve over b/a: each point's b/a for :data:`B_HOVER`."""
    return [fmt(float(b)) for b in ba]


def _ba_now(ba: float) -> str:
    """The current b/a in a marker's hover."""
    return f"b/a = {fmt(ba)} kg²"


# ------------------------------------------------------------------------------ the figures

def _fig_2_1(core: PaperResults, T: dict) -> PaperFigure:
    """v and w of (2·7), (2·8) against b/a, for a = 1 (P scales with a)."""
    sw, ba, reg = core.sweep, core.params.ba, core.reg
    text = _ba_text(core.grid)
    data = [
        pk.line(T["v"], core.grid, sw.v, BLUE, pk.hover(B_HOVER, "v = %{y:.4g} s/m²"), text=text),
        pk.line(T["w"], core.grid, sw.w, PURPLE, pk.hover(B_HOVER, "w = %{y:.4g} s²/m²"),
              dash="dash", yaxis="y2", text=text),
    ]
    shapes, notes = _ba_lines(core, T, label_y=0.5)        # labels in the panels' gap
    if ba > 0:
        name = T["current_ba"].format(ba=fmt(ba))
        data += [pk.points(name, [ba], [reg.v], VERMILLION,
                         pk.hover(T["h_current"], _ba_now(ba), "v = %{y:.4g} s/m²")),
                 pk.points(name, [ba], [reg.w], VERMILLION,
                         pk.hover(T["h_current"], _ba_now(ba), "w = %{y:.4g} s²/m²"), yaxis="y2",
                         showlegend=False)]
        now = T["c_2-1_now"].format(ba=fmt(ba), v=fmt(float(reg.v)), w=fmt(float(reg.w)))
    else:
        now = T["c_off"]
    layout = {"xaxis": pk.axis(T["ax_ba"], anchor="y2", **LOG_BA),
              "yaxis": pk.axis(T["ax_v"], type="log", exponentformat="power",
                             domain=TWO_PANELS[0], nticks=4),     # labels apart
              "yaxis2": pk.axis(T["ax_w"], type="log", exponentformat="power",
                              domain=TWO_PANELS[1], nticks=4),
              "shapes": shapes, "annotations": notes}
    return _entry("2-1", _title(T, "2-1", "t_2-1"),
                  T["c_2-1"].format(eq=EQUATIONS["2-1"], now=now), ("2·7", "2·8", "2·10"),
                  data, layout,
                  {"b/a [kg²]": core.grid, "v [s/m²]": sw.v, "w [s²/m²]": sw.w})


def _locus_view(core: PaperResults) -> tuple[list, list]:
    """Axis ranges of the locus: its complex part, the passive poles, the double pole and
    the slow real branch, with the fast real pole allowed to leave on the left."""
    p = core.sweep.poles
    return pk.locus_view([core.passive.poles.ravel(), p[np.abs(p.imag) > 0], p[:, 0]],
                         reach=1.6)                                  # p[:, 0]: slow


def _fig_3_1(core: PaperResults, T: dict) -> PaperFigure:
    """Both closed-loop poles (3·6) over b/a, the passive poles and the double pole (3·7)."""
    sw, ba, crit = core.sweep, core.params.ba, core.crit
    lam = sw.poles
    hover = pk.hover("b/a = %{text} kg²", "λ = %{x:.4g} %{y:+.4g}i rad/s")
    ba_text = [fmt(b) for b in core.grid]
    data = [
        pk.line(T["branch1"], lam[:, 0].real, lam[:, 0].imag, BLUE, hover, text=ba_text),
        pk.line(T["branch2"], lam[:, 1].real, lam[:, 1].imag, PURPLE, hover, dash="dash",
                text=ba_text),
        {**pk.points(T["passive_poles"], core.passive.poles.real, core.passive.poles.imag, BLACK,
                   pk.hover(T["h_passive"], "λ = %{x:.4g} %{y:+.4g}i rad/s"), symbol="x-thin",
                   size=14),
         "marker": {"symbol": "x-thin", "size": 14, "color": BLACK,
                    "line": {"width": 3, "color": BLACK}}},
    ]
    if SWEEP_BA[0] < crit < SWEEP_BA[-1]:
        i = int(np.searchsorted(core.grid, crit))
        double = float(lam[i, 0].real)
        data.append(pk.points(T["double_pole"], [double], [0.0], GREEN,
                            pk.hover(f"{T['critical']} = {fmt(crit)} kg²", T["h_double"]
                                   + " λ = %{x:.4g} rad/s"), symbol="diamond", size=13))
        crit_text = T["c_3-1_crit"].format(ba=fmt(crit), lam=fmt(double))
    elif math.isinf(crit):
        crit_text = T["c_3-1_never"]
    elif crit == 0:
        crit_text = T["c_3-1_zero"]
    else:
        crit_text = T["c_3-1_outside"].format(ba=fmt(crit))
    xr, yr = _locus_view(core)
    notes = []
    if ba > 0:
        cp = core.reg.poles
        # an open marker is stroked in marker.color
        data.append({**pk.points(T["current_poles"], cp.real, cp.imag, VERMILLION,
                               pk.hover(T["current_ba"].format(ba=fmt(ba)),
                                      "λ = %{x:.4g} %{y:+.4g}i rad/s")),
                     "marker": {"symbol": "circle-open", "size": 16, "color": VERMILLION,
                                "line": {"width": 3, "color": VERMILLION}}})
        for pole in cp:
            if pole.real < xr[0]:   # the fast real pole beyond the view: say where it is
                notes.append({"x": 0.0, "xref": "paper", "y": 0.0, "yref": "y", "ax": 70,
                              "ay": 28, "showarrow": True, "arrowhead": 2,
                              "arrowcolor": VERMILLION, "xanchor": "left",
                              "text": T["off_view"].format(lam=fmt(pole.real)),
                              "font": {"color": pk.text_color(VERMILLION)},
                              "bgcolor": "rgba(255,255,255,0.85)"})
    layout = {"xaxis": pk.axis(T["ax_re"], range=xr),
              "yaxis": pk.axis(T["ax_im"], range=yr, scaleanchor="x", scaleratio=1),
              "annotations": notes}
    cols = {"b/a [kg²]": core.grid, "Re λ₁ [rad/s]": lam[:, 0].real,
            "Im λ₁ [rad/s]": lam[:, 0].imag, "Re λ₂ [rad/s]": lam[:, 1].real,
            "Im λ₂ [rad/s]": lam[:, 1].imag}
    return _entry("3-1", _title(T, "3-1", "t_3-1"),
                  T["c_3-1"].format(eq=EQUATIONS["3-1"], crit=crit_text), ("3·6", "3·7"),
                  data, layout, cols)


def _fig_3_2(core: PaperResults, T: dict) -> PaperFigure:
    """f_q (3·8) and ζ_q (3·9) against κ₁, over the b/a sweep (log–log, two panels)."""
    sw, ba, reg = core.sweep, core.params.ba, core.reg
    k1 = sw.kappa1
    data = [
        pk.line(T["f_q"], k1, sw.f_q, BLUE, pk.hover("κ₁ = %{x:.4g}", "f_q = %{y:.4g} Hz")),
        pk.line(T["zeta_q"], k1, sw.zeta_q, PURPLE, pk.hover("κ₁ = %{x:.4g}", "ζ_q = %{y:.4g}"),
              dash="dash", yaxis="y2"),
    ]
    shapes, notes = [], []
    if ba > 0:
        name = T["current_ba"].format(ba=fmt(ba))
        data += [pk.points(name, [reg.kappa1], [reg.f_q], VERMILLION,
                         pk.hover(T["h_current"], "κ₁ = %{x:.4g}", "f_q = %{y:.4g} Hz")),
                 pk.points(name, [reg.kappa1], [reg.zeta_q], VERMILLION,
                         pk.hover(T["h_current"], "κ₁ = %{x:.4g}", "ζ_q = %{y:.4g}"),
                         yaxis="y2", showlegend=False)]
        shapes.append(pk.vline(float(reg.kappa1), VERMILLION, "solid"))
        now = T["c_3-2_now"].format(k1=fmt(float(reg.kappa1)), fq=fmt(float(reg.f_q)),
                                    zq=fmt(float(reg.zeta_q)))
    else:
        now = T["c_off"]
    shapes.append(pk.hline(1.0, GREY, "dot", "y2"))
    notes.append(pk.note(T["zq_one"], 0.0, 1.0, GREY, xref="paper", yref="y2",
                       yanchor="bottom"))
    layout = {"xaxis": pk.axis(T["ax_kappa1"], anchor="y2", type="log", exponentformat="power"),
              "yaxis": pk.axis(T["ax_fq_short"], domain=TWO_PANELS[0], rangemode="tozero"),
              "yaxis2": pk.axis(T["ax_zq_short"], domain=TWO_PANELS[1], rangemode="tozero"),
              "shapes": shapes, "annotations": notes}
    return _entry("3-2", _title(T, "3-2", "t_3-2"),
                  T["c_3-2"].format(eq=EQUATIONS["3-2"], m=fmt(core.s.m), now=now,
                                    lo=fmt(float(SWEEP_BA[0])), hi=fmt(float(SWEEP_BA[-1]))),
                  ("3·8", "3·9"), data, layout,
                  {"κ₁ [–]": k1, "f_q [Hz]": sw.f_q, "ζ_q [–]": sw.zeta_q})


def _fig_3_3(core: PaperResults, T: dict) -> PaperFigure:
    """f_q, f_dq (3·8), (3·10) and ζ_q (3·9) against b/a (two panels)."""
    sw, ba, reg = core.sweep, core.params.ba, core.reg
    text = _ba_text(core.grid)
    data = [
        pk.line(T["f_q"], core.grid, sw.f_q, BLUE, pk.hover(B_HOVER, "f_q = %{y:.4g} Hz"),
                text=text),
        pk.line(T["f_dq"], core.grid, sw.f_dq, BLACK, pk.hover(B_HOVER, "f_dq = %{y:.4g} Hz"),
              dash="dot", text=text),
        pk.line(T["zeta_q"], core.grid, sw.zeta_q, PURPLE, pk.hover(B_HOVER, "ζ_q = %{y:.4g}"),
              dash="dash", yaxis="y2", text=text),
    ]
    shapes, notes = _ba_lines(core, T, label_y=0.5)        # labels in the panels' gap
    if ba > 0:
        name = T["current_ba"].format(ba=fmt(ba))
        data += [pk.points(name, [ba, ba], [reg.f_q, reg.f_dq], VERMILLION,
                         pk.hover(T["h_current"], _ba_now(ba), "f = %{y:.4g} Hz")),
                 pk.points(name, [ba], [reg.zeta_q], VERMILLION,
                         pk.hover(T["h_current"], _ba_now(ba), "ζ_q = %{y:.4g}"), yaxis="y2",
                         showlegend=False)]
        now = T["c_3-3_now"].format(ba=fmt(ba), fq=fmt(float(reg.f_q)),
                                    zq=fmt(float(reg.zeta_q)), fdq=fmt(float(reg.f_dq)))
    else:
        now = T["c_off"]
    shapes.append(pk.hline(1.0, GREY, "dot", "y2"))
    notes.append(pk.note(T["zq_one"], 0.0, 1.0, GREY, xref="paper", yref="y2",
                       yanchor="bottom"))
    layout = {"xaxis": pk.axis(T["ax_ba"], anchor="y2", **LOG_BA),
              "yaxis": pk.axis(T["ax_freq"], domain=TWO_PANELS[0], rangemode="tozero"),
              "yaxis2": pk.axis(T["ax_zq_short"], domain=TWO_PANELS[1], rangemode="tozero"),
              "shapes": shapes, "annotations": notes}
    return _entry("3-3", _title(T, "3-3", "t_3-3"),
                  T["c_3-3"].format(eq=EQUATIONS["3-3"], now=now), ("3·8", "3·9", "3·10"),
                  data, layout,
                  {"b/a [kg²]": core.grid, "f_q [Hz]": sw.f_q, "f_dq [Hz]": sw.f_dq,
                   "ζ_q [–]": sw.zeta_q})


def _fig_3_4(core: PaperResults, T: dict) -> PaperFigure:
    """κ₂ against κ₁: the branch of the hyperbola (3·11) from b/a = 0, and its asymptote."""
    z, ba, reg = core.s.zeta, core.params.ba, core.reg
    end = float(core.kappa_axis[-1])
    sw = core.kappa_sweep                     # at b/a = κ₁(κ₁ + 2)m² (3·3)
    k1, k2 = sw.kappa1, sw.kappa2
    c = 0.25 / (z * z) if z > 0 else math.inf                 # 1/(4ζ²), inf at ζ = 0
    asym = k1 + c
    hover = pk.hover("κ₁ = %{x:.4g}", "κ₂ = %{y:.4g}", "b/a = %{text} kg²")
    data, notes = [], []
    drawn = np.isfinite(k2) & (z > 0)          # at ζ = 0 only b/a = 0 is finite: no curve
    data.append(pk.line(T["hyperbola"], k1, k2, BLUE, hover, mask=drawn,
                        text=[fmt(b) for b in sw.ba]))
    data.append(pk.line(T["asymptote"], k1, asym, GREY, pk.hover("κ₁ = %{x:.4g}",
                                                              "κ₁ + 1/(4ζ²) = %{y:.4g}"),
                      dash="dash", width=2.5, mask=np.isfinite(asym)))
    if z > 0:
        rhs = (0.5 / (z * z)) * (1.0 + 0.125 / (z * z))
        notes.append({"x": 0.0, "y": c, "xref": "x", "yref": "y", "text": f"(0, {fmt(c)})",
                      "showarrow": True, "ax": 40, "ay": -24, "arrowcolor": GREY,
                      "font": {"color": GREY, "size": 13}, "bgcolor": "rgba(255,255,255,0.85)"})
        if ba > 0:
            now = T["c_3-4_now"].format(k1=fmt(float(reg.kappa1)), k2=fmt(float(reg.kappa2)))
        else:
            now = T["c_off"]
        caption = T["c_3-4"].format(eq=EQUATIONS["3-4"], zeta=fmt(z), rhs=fmt(rhs), c=fmt(c),
                                    now=now)
        top = 1.02 * (end + c)                   # the asymptote's end: above the branch
        yaxis = pk.axis(T["ax_kappa2"], range=[0.0, top], scaleanchor="x", scaleratio=1,
                      constrain="domain")
    else:
        notes.append(pk.note(T["k2_unbounded"], 0.5, 0.5, PURPLE_TEXT, xref="paper",
                           xanchor="center"))
        caption = T["c_3-4_zero"].format(eq=EQUATIONS["3-4"])
        yaxis = pk.axis(T["ax_kappa2"], range=[0.0, end], scaleanchor="x", scaleratio=1,
                      constrain="domain")
    if ba > 0 and math.isfinite(float(reg.kappa2)):
        data.append(pk.points(T["current_ba"].format(ba=fmt(ba)), [reg.kappa1], [reg.kappa2],
                            VERMILLION, pk.hover(T["h_current"], "κ₁ = %{x:.4g}",
                                               "κ₂ = %{y:.4g}")))
    layout = {"xaxis": pk.axis(T["ax_kappa1"], range=[0.0, end], constrain="domain"),
              "yaxis": yaxis, "annotations": notes}
    return _entry("3-4", _title(T, "3-4", "t_3-4"), caption, ("3·11",), data,
                  layout, {"κ₁ [–]": k1, "κ₂ [–]": k2, "κ₁ + 1/(4ζ²) [–]": asym})


def _fig_3_5(core: PaperResults, T: dict) -> PaperFigure:
    """κ₁ and κ₂ (3·3) against b/a (log–log)."""
    sw, ba, reg = core.sweep, core.params.ba, core.reg
    k2 = sw.kappa2
    text = _ba_text(core.grid)
    data = [
        pk.line(T["kappa1"], core.grid, sw.kappa1, BLUE, pk.hover(B_HOVER, "κ₁ = %{y:.4g}"),
                text=text),
        pk.line(T["kappa2"], core.grid, k2, PURPLE, pk.hover(B_HOVER, "κ₂ = %{y:.4g}"),
              dash="dash", mask=np.isfinite(k2) & (k2 > 0), text=text),
    ]
    shapes, notes = _ba_lines(core, T)
    if ba > 0:
        ys = [reg.kappa1] + ([reg.kappa2] if math.isfinite(float(reg.kappa2)) else [])
        data.append(pk.points(T["current_ba"].format(ba=fmt(ba)), [ba] * len(ys), ys, VERMILLION,
                            pk.hover(T["h_current"], _ba_now(ba), "κ = %{y:.4g}")))
        now = T["c_3-5_now"].format(ba=fmt(ba), k1=fmt(float(reg.kappa1)),
                                    k2=fmt(float(reg.kappa2)))
    else:
        now = T["c_off"]
    if core.s.zeta == 0:
        notes.append(pk.note(T["k2_unbounded"], 0.02, 0.5, PURPLE_TEXT, xref="paper"))
    layout = {"xaxis": pk.axis(T["ax_ba"], **LOG_BA),
              "yaxis": pk.axis(T["ax_kappa"], type="log", exponentformat="power"),
              "shapes": shapes, "annotations": notes}
    return _entry("3-5", _title(T, "3-5", "t_3-5"),
                  T["c_3-5"].format(eq=EQUATIONS["3-5"], now=now), ("3·3",), data, layout,
                  {"b/a [kg²]": core.grid, "κ₁ [–]": sw.kappa1, "κ₂ [–]": k2})


def _fig_3_6(core: PaperResults, T: dict) -> PaperFigure:
    """ζ_q of the undamped system (ζ = 0) against b/a (3·12), and its limit 1/√2."""
    sw = core.undamped
    ba = core.params.ba
    data = [pk.line(T["zq_undamped"], SWEEP_BA, sw.zeta_q, BLUE,
                  pk.hover(B_HOVER, "ζ_q = %{y:.5g}"), text=_ba_text(SWEEP_BA))]
    shapes = [pk.hline(SQRT_HALF, GREY, "dash")]
    notes = [pk.note(T["limit"], 0.0, SQRT_HALF, GREY, xref="paper", yref="y",
                   yanchor="bottom")]
    if ba > 0:
        now_zq = float(core.undamped_now.zeta_q)
        data.append(pk.points(T["current_ba"].format(ba=fmt(ba)), [ba], [now_zq], VERMILLION,
                            pk.hover(T["h_current"], _ba_now(ba), "ζ_q = %{y:.5g}")))
        shapes.append(pk.vline(ba, VERMILLION, "solid"))
        now = T["c_3-6_now"].format(ba=fmt(ba), zq=fmt(now_zq))
    else:
        now = T["c_off"]
    layout = {"xaxis": pk.axis(T["ax_ba"], **LOG_BA),
              "yaxis": pk.axis(T["ax_zq"], range=[0.0, 0.8]),
              "shapes": shapes, "annotations": notes}
    return _entry("3-6", _title(T, "3-6", "t_3-6"),
                  T["c_3-6"].format(eq=EQUATIONS["3-6"], m=fmt(core.s.m), now=now),
                  ("3·12", "2·14"), data, layout,
                  {"b/a [kg²]": SWEEP_BA, "ζ_q (ζ = 0) [–]": sw.zeta_q})


def _fig_3_7(core: PaperResults, T: dict) -> PaperFigure:
    """κ₂ (3·3) and ζ_q (3·9) against the passive ζ at the current b/a (one ζ sweep)."""
    s, ba, reg = core.s, core.params.ba, core.reg
    sw = core.zeta_sweep
    k2 = sw.kappa2
    data = [
        pk.line(T["kappa2"], ZETA_SWEEP, k2, PURPLE, pk.hover("ζ = %{x:.4g}", "κ₂ = %{y:.4g}"),
              dash="dash", mask=np.isfinite(k2) & (k2 > 0)),
        pk.line(T["zeta_q"], ZETA_SWEEP, sw.zeta_q, BLUE, pk.hover("ζ = %{x:.4g}",
                                                             "ζ_q = %{y:.4g}"), yaxis="y2"),
    ]
    name = T["current_zeta"].format(zeta=fmt(s.zeta))
    if math.isfinite(float(reg.kappa2)) and reg.kappa2 > 0:
        data.append(pk.points(name, [s.zeta], [reg.kappa2], VERMILLION,
                              pk.hover(T["h_current"], "ζ = %{x:.4g}", "κ₂ = %{y:.4g}")))
    data.append(pk.points(name, [s.zeta], [reg.zeta_q], VERMILLION,
                          pk.hover(T["h_current"], "ζ = %{x:.4g}", "ζ_q = %{y:.4g}"),
                          yaxis="y2", showlegend=len(data) == 2))
    shapes = [{"type": "line", "xref": "x", "yref": "paper", "x0": s.zeta, "x1": s.zeta,
               "y0": 0, "y1": 1, "line": {"color": VERMILLION, "width": 2}},
              {"type": "line", "xref": "x", "yref": "y2", "x0": 0.0, "y0": 0.0, "x1": 2.0,
               "y1": 2.0, "line": {"color": GREY, "width": 2, "dash": "dot"}},
              pk.hline(1.0, GREY, "dot", "y2")]
    notes = [pk.note(T["zq_passive"], 2.0, 2.0, GREY, yref="y2", xanchor="right",
                   yanchor="top"),                      # below the line, at its end
             pk.note(T["zq_one"], 0.0, 1.0, GREY, xref="paper", yref="y2", yanchor="bottom")]
    if ba == 0:
        notes.append(pk.note(T["k2_zero"], 0.5, 0.78, PURPLE_TEXT, xref="paper", xanchor="center"))
    layout = {"xaxis": pk.axis(T["ax_zeta"], anchor="y2", range=[0.0, 2.0]),
              "yaxis": pk.axis(T["ax_kappa2_short"], type="log", exponentformat="power",
                             dtick=1, domain=TWO_PANELS[0]),   # decades only
              "yaxis2": pk.axis(T["ax_zq_short"], domain=TWO_PANELS[1], rangemode="tozero"),
              "shapes": shapes, "annotations": notes}
    caption = T["c_3-7"].format(eq=EQUATIONS["3-7"], k1=fmt(float(reg.kappa1)),
                                fq=fmt(float(reg.f_q)), zeta=fmt(s.zeta),
                                k2=fmt(float(reg.kappa2)), zq=fmt(float(reg.zeta_q)))
    return _entry("3-7", _title(T, "3-7", "t_3-7", ba=fmt(ba)), caption,
                  ("3·3", "3·9"), data, layout,
                  {"ζ [–]": ZETA_SWEEP, "κ₂ [–]": k2, "ζ_q [–]": sw.zeta_q})


def _fig_4(core: PaperResults, T: dict, key: str) -> PaperFigure:
    """One case of Table 4-1: ẋ₂ (4·3) with the regulator against the uncontrolled system,
    on one time grid that resolves both."""
    case = core.cases[key]
    s, ba, f_in, t = core.s, case.ba, case.f_in, case.t
    ctrl, unc = case.controlled, case.uncontrolled
    regulated = T["regulated"] if ba > 0 else T["regulated_off"]
    # unified hover lists both curves at one t: each line names its curve
    data = [pk.line(T["uncontrolled"], t, unc.acceleration, GREY,
                  pk.hover(T["uncontrolled"] + ": ẋ₂ = %{y:.4g} m/s²"), width=2.5),
            pk.line(regulated, t, ctrl.acceleration, BLUE,
                  pk.hover(regulated + ": ẋ₂ = %{y:.4g} m/s²"))]
    tau = ctrl.tau
    shapes = [{"type": "rect", "xref": "x", "yref": "paper", "x0": 0.0, "x1": tau, "y0": 0,
               "y1": 1, "fillcolor": ORANGE, "opacity": 0.12, "line": {"width": 0},
               "layer": "below"}]
    notes = [{**pk.note(T["pulse"].format(tau=fmt(tau)), 0.0, 0.98, "#8a5a00", yanchor="top"),
              "bgcolor": "rgba(0,0,0,0)"}]
    layout = {"xaxis": pk.axis(T["ax_t"], range=[0.0, float(t[-1])],
                               unifiedhovertitle=pk.time_hover()),
              "yaxis": pk.axis(T["ax_acc"]), "hovermode": "x unified",
              "shapes": shapes, "annotations": notes}
    caption = T["c_4"].format(
        eq=EQUATIONS["4"], ba=fmt(ba), f_in=fmt(f_in), tau=fmt(tau), m=fmt(s.m),
        f_n=fmt(s.f_n), zeta=fmt(s.zeta), Z=fmt(core.params.Z),
        pc=fmt(case.m_controlled.peak_acceleration),
        pu=fmt(case.m_uncontrolled.peak_acceleration))
    if ba == 0:
        caption += T["c_4_off"]
    return _entry(key, _title(T, key, "t_4", ba=fmt(ba), f_in=fmt(f_in)), caption,
                  ("4·1", "4·2", "4·3", "4·4"), data, layout,
                  {"t [s]": t, T["col_uncontrolled"]: unc.acceleration,
                   T["col_regulated"]: ctrl.acceleration})


_BUILDERS = {"2-1": _fig_2_1, "3-1": _fig_3_1, "3-2": _fig_3_2, "3-3": _fig_3_3,
             "3-4": _fig_3_4, "3-5": _fig_3_5, "3-6": _fig_3_6, "3-7": _fig_3_7}


def paper_figures(bundle: Bundle, lang: str = "en",
                  keys: tuple[str, ...] = PAPER_KEYS) -> list[PaperFigure]:
    """Every figure of the paper for one state, in the paper's order.

    Parameters
    ----------
    bundle : Bundle
        The state's core results; its ``paper`` part is used. Figs. 4-2…4-7 take
        b/a and f_in from Table 4-1 instead (``PRESETS``) and the other four
        parameters from the state.
    lang : str
        ``"en"`` or ``"ja"``; anything else gives English.
    keys : tuple of str
        The figures to build (default every one, :data:`PAPER_KEYS`).

    Returns
    -------
    list of PaperFigure
        One per key of ``keys``, in that order.

    """
    T = strings(lang, "p_")
    core = bundle.paper
    out = [_BUILDERS[key](core, T) if key in _BUILDERS else _fig_4(core, T, key)
           for key in keys]
    return out

"""Live results → plain-dict Plotly figures and their Patch updates.

Each figure is a static skeleton (``*_base``) plus a list of (path, value)
updates computed from :class:`.results.LiveResults`. The first render applies the
updates to the skeleton; later renders send the same updates as a ``dash.Patch``,
and only for the parts whose inputs changed. Nothing here builds a go.Figure or
calls the core; the pieces come from :mod:`.plotkit`.
"""

from __future__ import annotations

import math

import numpy as np
from plotly.colors import sample_colorscale

from .format import fmt
from .i18n import tr
from .plotkit import (
    BLACK,
    BLUE,
    GREEN,
    GREY,
    PURPLE,
    PURPLE_TEXT,
    VERMILLION,
    apply_updates,
    axis,
    circle_path,
    layout,
    locus_view,
    pack,
    pack2,
    text_color,
    time_hover,
    vlabel,
    vline,
)
from .results import SWEEP_BA, LiveResults, display_index, drawn_error

__all__ = ["LOG_SWEEP", "SWEEP_BA", "accel_base", "accel_updates", "apply_updates",
           "critical_point", "current_hover", "current_mark", "current_points",
           "display_index", "display_step", "display_tail", "drawable", "force_samples",
           "kappa_base", "kappa_range", "kappa_updates", "locus_base", "locus_updates"]

LOG_SWEEP = np.log10(SWEEP_BA)

def live_axis(title: str, **extra) -> dict:
    """An axis of a live plot, its tick labels drawn as they are: by default Plotly
    measures every tick label on each redraw to hide those past the graph's edge (the
    margins hold them here)."""
    return axis(title, ticklabeloverflow="allow", **extra)




# -- 1. pole locus ---------------------------------------------------------------------------

# b/a comes from the static ``text`` (sent once, with the skeleton); f_q and ζ_q move with
# m, f_n and ζ, so they are the ``customdata`` the updates resend.
LOCUS_HOVER = ("b/a = %{text} kg²<br>λ = %{x:.4g} %{y:+.4g}i rad/s"
               "<br>f_q = %{customdata[0]:.4g} Hz<br>ζ_q = %{customdata[1]:.4g}<extra></extra>")


#: Every MARK_EVERY-th sweep point carries a coloured marker, two a decade per branch:
#: each individually coloured SVG marker costs a redraw ~0.1 ms (800 took ~30 ms, 80
#: ~10 ms of a ζ step here); the lines carry every point.
MARK_EVERY = 20
MARKED = np.arange(0, SWEEP_BA.size, MARK_EVERY)
#: Marker colour by log₁₀ b/a: Plotly3 (blue, violet, pink) up to 0.9 of the scale, its
#: lightness rising 23 → 83 (CIELAB L*) with and without a colour-vision deficiency, and
#: far (ΔE ≥ 40 simulated for protan-, deutan- and tritanopia) from the critical point's
#: Okabe–Ito green, which viridis' teal matched within ΔE 2–6 (tests/test_plotkit.py).
#: Fixed colours per marker, a dark outline so the palest stands out on white.
COLORSCALE = "Plotly3"
TOP = 0.9
MARK_COLORS = sample_colorscale(COLORSCALE, list(np.tile(LOG_SWEEP[MARKED], 2) / 10.0 * TOP))
#: b/a of each sweep point for the hover, as 1.023×10⁵ (sent once, with the skeleton).
BA_TEXT = [fmt(b) for b in SWEEP_BA]


def _color_key(lang: str = "en") -> dict:
    """The marker colour key, a coloured square per even decade of b/a, as the title's
    subtitle: it reserves its own room above the plot at any width (a Plotly colour bar
    costs ~6 ms on every redraw; an annotation under the plot ran off a phone's screen)."""
    decades = range(0, 11, 2)
    colors = sample_colorscale(COLORSCALE, [k / 10.0 * TOP for k in decades])
    sup = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")
    chips = " ".join(f"<span style='color:{c}'>■</span>10{str(k).translate(sup)}"
                     for k, c in zip(decades, colors, strict=True))
    return {"text": tr(lang, "markers", chips=chips), "font": {"size": 12, "color": "#333"}}


COLOR_KEYS = {lang: _color_key(lang) for lang in ("en", "ja")}
#: The room the colour key's line takes under the locus title [px] (12 px type).
SUBTITLE_ROOM = 18


def locus_base(lang: str = "en") -> dict:
    branch = {"type": "scatter", "mode": "lines", "hovertemplate": LOCUS_HOVER, "text": BA_TEXT,
              "line": {"color": GREY, "width": 2.5}, "showlegend": False}
    fig = {
        "data": [
            {**branch, "name": tr(lang, "locus_branch", lam="λ₁")},
            {**branch, "name": tr(lang, "locus_branch", lam="λ₂")},
            {"type": "scatter", "mode": "markers", "name": tr(lang, "passive_poles"),
             "marker": {"symbol": "x-thin", "size": 14, "color": BLACK,
                        "line": {"width": 3, "color": BLACK}},
             "hovertemplate": tr(lang, "passive_pole_hover")
             + "<br>λ = %{x:.4g} %{y:+.4g}i rad/s<extra></extra>"},
            # the legend's entry only: the current poles are layout shapes (current_marks)
            {"type": "scatter", "mode": "markers", "name": tr(lang, "current_ba"),
             "x": [None], "y": [None], "hoverinfo": "skip",
             "marker": {"symbol": "circle-open", "size": 16, "color": VERMILLION,
                        "line": {"width": 3, "color": VERMILLION}}},
            {"type": "scatter", "mode": "markers", "name": tr(lang, "critical_ba"),
             "marker": {"symbol": "diamond-wide", "size": 17, "color": GREEN,
                        "line": {"width": 2.5, "color": BLACK}},
             "hovertemplate": "%{text}<extra></extra>"},
            {"type": "scatter", "mode": "markers", "name": tr(lang, "marker_trace"),
             "showlegend": False, "hovertemplate": LOCUS_HOVER,
             "text": [BA_TEXT[i] for i in MARKED] * 2,
             "marker": {"size": 8, "color": MARK_COLORS,
                        "line": {"width": 1, "color": "#333"}}},
        ],
        "layout": layout(
            tr(lang, "locus_title"),
            # the aspect without Plotly rewriting a range we set (which redraws the axes
            # on every step): the x range is set and, where the plot is too wide for it,
            # its domain narrows; the y range is Plotly's own (autorange), grown to the
            # aspect where the plot is too tall. A y domain that narrows instead cost
            # every automargin pass of a first draw a whole draw (locus 156 → 60 ms).
            xaxis=live_axis("Re λ [rad/s]", constrain="domain"),
            yaxis=live_axis("Im λ [rad/s]", scaleanchor="x", scaleratio=1),
            shapes=[], annotations=[],
        ),
    }
    fig["layout"]["title"]["subtitle"] = COLOR_KEYS[lang]
    # the subtitle hangs below the title's anchor: the pad under the title holds it
    fig["layout"]["title"]["pad"] = {**fig["layout"]["title"]["pad"], "b": 6 + SUBTITLE_ROOM}
    return fig


def _locus_view(res: LiveResults):
    """Axis ranges: the complex part of the locus, the passive poles, the critical point,
    and the real branches out to twice that far (the fast real pole may leave the view)."""
    p = res.sweep.poles
    cplx = p[np.abs(p.imag) > 0]
    pts = [res.passive.poles]
    if cplx.size:
        pts.append(cplx)
    if res.critical_pole is not None:
        pts.append(np.atleast_1d(complex(-res.critical_pole, 0.0)))
    return locus_view(pts, reach=2.0)


def locus_updates(res: LiveResults, curves: bool, lang: str = "en"):
    """Updates for the locus; ``curves`` when m, f_n or ζ changed (the branches move)."""
    out = []
    xr, _ = _locus_view(res)      # also tells which current pole is off view
    if curves:
        sw = res.sweep
        custom = np.stack([sw.f_q, sw.zeta_q], -1)                   # f_q, ζ_q per point
        for i in (0, 1):
            out += [(("data", i, "x"), pack(sw.poles[:, i].real)),
                    (("data", i, "y"), pack(sw.poles[:, i].imag)),
                    (("data", i, "customdata"), pack2(custom))]
        marked = sw.poles[MARKED]
        out += [(("data", 5, "x"), pack(np.concatenate([marked[:, 0].real, marked[:, 1].real]))),
                (("data", 5, "y"), pack(np.concatenate([marked[:, 0].imag, marked[:, 1].imag]))),
                (("data", 5, "customdata"), pack2(np.concatenate([custom[MARKED]] * 2)))]
        pp = res.passive.poles
        out += [(("data", 2, "x"), pp.real.tolist()), (("data", 2, "y"), pp.imag.tolist())]
        if crit := critical_point(res):
            lam = crit[0]
            out += [(("data", 4, "x"), [lam]), (("data", 4, "y"), [0.0]),
                    (("data", 4, "text"), [tr(lang, "critical_ba_is", ba=fmt(res.critical_ba))
                                           + "<br>" + tr(lang, "double_pole", lam=f"{lam:.4g}")]),
                    (("data", 4, "name"), tr(lang, "critical_ba_is", ba=fmt(res.critical_ba)))]
        else:
            why = "critical_never" if res.suspension.zeta == 0 else "critical_zero"
            out += [(("data", 4, "x"), []), (("data", 4, "y"), []),
                    (("data", 4, "name"), tr(lang, why))]
        p = res.params
        key = [p.m, p.f_n, p.zeta]
        out += [(("layout", "xaxis", "range"), xr), (("layout", "uirevision"), str(key))]
    notes, shapes = [], []
    if res.params.ba > 0:
        cp = res.reg.poles
        head = tr(lang, "current_ba") + f" = {fmt(res.params.ba)} kg²"
        for lam in cp:
            shapes.append(current_mark(lam.real, lam.imag, open_=True))
            notes.append(current_hover(lam.real, lam.imag,
                                       f"{head}<br>λ = {lam.real:.4g} {lam.imag:+.4g}i rad/s"))
        out.append((("data", 3, "name"), tr(lang, "current_ba")))
        left = xr[0]
        for lam in cp:
            if lam.real < left:   # the fast real pole beyond the view: say where it is
                notes.append({"x": 0.0, "xref": "paper", "y": 0.0, "yref": "y",
                              "ax": 70, "ay": 28, "showarrow": True,
                              "arrowhead": 2, "arrowcolor": VERMILLION, "xanchor": "left",
                              "text": f"λ = {fmt(lam.real)} rad/s",
                              "font": {"color": text_color(VERMILLION)},
                              "bgcolor": "rgba(255,255,255,0.85)", "standoff": 4})
    else:
        out.append((("data", 3, "name"), tr(lang, "regulator_off")))
    out += [(("layout", "shapes"), shapes), (("layout", "annotations"), notes)]
    return out


#: Radius of a current-b/a marker [px].
MARK_RADIUS = 8


def current_mark(x: float, y: float, open_: bool, r: float = MARK_RADIUS) -> dict:
    """A current-b/a marker as a layout shape (a circle of ``r`` px at x, y in data units):
    a step that moves only markers is a layout change, which Plotly draws without
    redrawing the traces. ``open_``: a ring (the locus), else a dot with an outline (κ)."""
    # a path, not a "circle": on a log axis Plotly reads a circle's pixel x0 = −r as an
    # invalid position and draws it from the anchor to +r
    return {"type": "path", "name": "current-ba", "xref": "x", "yref": "y",
            "xsizemode": "pixel", "ysizemode": "pixel", "xanchor": x, "yanchor": y,
            "path": circle_path(r), "layer": "above",
            "line": {"color": VERMILLION if open_ else BLACK, "width": 3 if open_ else 1},
            "fillcolor": "rgba(0,0,0,0)" if open_ else VERMILLION}


def current_points(shapes: list) -> list[tuple[float, float]]:
    """(x, y) of the current-b/a markers among a figure's shapes, in data units."""
    return [(s["xanchor"], s["yanchor"]) for s in shapes if s.get("name") == "current-ba"]


def current_hover(x: float, y: float, text: str) -> dict:
    """An invisible box over a current-b/a marker that shows ``text`` on hover (a shape
    has no hover); on a log axis x and y are log₁₀ of the value (Plotly's convention)."""
    d = 2 * MARK_RADIUS + 4
    return {"x": x, "y": y, "xref": "x", "yref": "y", "text": " ", "showarrow": False,
            "width": d, "height": d, "hovertext": text, "captureevents": True,
            "hoverlabel": {"bgcolor": "white", "bordercolor": VERMILLION}}


# -- 2. κ₁, κ₂ against b/a -----------------------------------------------------------------

def kappa_base(lang: str = "en") -> dict:
    line = {"type": "scatter", "mode": "lines", "x": pack(SWEEP_BA), "text": BA_TEXT}
    return {
        "data": [
            {**line, "name": "κ₁ = k₁/(mω²)", "line": {"color": BLUE, "width": 3},
             "hovertemplate": "b/a = %{text} kg²<br>κ₁ = %{y:.4g}<extra></extra>"},
            {**line, "name": "κ₂ = k₂/(2ζmω)",
             "line": {"color": PURPLE, "width": 3, "dash": "dash"},
             "hovertemplate": "b/a = %{text} kg²<br>κ₂ = %{y:.4g}<extra></extra>"},
        ],
        "layout": layout(
            tr(lang, "kappa_title"),
            xaxis=live_axis("b/a [kg²]", type="log", exponentformat="power", dtick=2,
                        range=[0, 10]),
            yaxis=live_axis("κ [–]", type="log", exponentformat="power"),
            shapes=[], annotations=[],
        ),
    }


def kappa_updates(res: LiveResults, curves: bool, lang: str = "en"):
    out = []
    ba, crit = res.params.ba, res.critical_ba
    if curves:
        out.append((("data", 0, "y"), pack(res.sweep.kappa1)))
        k2 = res.sweep.kappa2
        out.append((("data", 1, "y"), pack(k2) if drawable(k2) else []))
        out.append((("layout", "yaxis", "range"), kappa_range(res)))
    shapes, notes = [], []
    if ba > 0:
        shapes.append(vline(ba, VERMILLION, "solid"))
        notes.append(vlabel(ba, tr(lang, "current"), VERMILLION, 0.04))
        for name, k in (("κ₁", float(res.reg.kappa1)), ("κ₂", float(res.reg.kappa2))):
            if math.isfinite(k) and k > 0:
                shapes.append(current_mark(ba, k, open_=False, r=6))
                notes.append(current_hover(math.log10(ba), math.log10(k),
                                           f"{tr(lang, 'current_ba')} = {fmt(ba)} kg²"
                                           f"<br>{name} = {k:.4g}"))
    if math.isfinite(crit) and SWEEP_BA[0] <= crit <= SWEEP_BA[-1]:
        shapes.append(vline(crit, GREEN, "dot"))
        notes.append(vlabel(crit, tr(lang, "critical", ba=fmt(crit)), GREEN, 0.95))
    if res.suspension.zeta == 0 or not drawable(res.sweep.kappa2):
        why = (tr(lang, "kappa2_unbounded") if res.suspension.zeta == 0 else
               tr(lang, "kappa2_too_large", zeta=fmt(res.suspension.zeta), top=fmt(F32_MAX)))
        notes.append({"x": 0.02, "y": 0.5, "xref": "paper", "yref": "paper", "showarrow": False,
                      "xanchor": "left", "text": why, "font": {"color": PURPLE_TEXT, "size": 13}})
    out += [(("layout", "shapes"), shapes), (("layout", "annotations"), notes)]
    return out


#: The largest magnitude a plotted (float32) array holds.
F32_MAX = float(np.finfo(np.float32).max)


def drawable(values) -> bool:
    """Whether every value is finite and within float32 (the plots' arrays): κ₂ at a ζ of
    10⁻¹⁹⁵ is finite in float64 but no plot can hold it."""
    v = np.asarray(values, dtype=float)
    return bool(np.all(np.isfinite(v) & (np.abs(v) <= F32_MAX)))


def kappa_range(res: LiveResults) -> list[float]:
    """The κ axis' range, log₁₀ [–]: the curves' finite positive values with Plotly's
    autorange margin (5 % a side); fixed per curve family, so a b/a step leaves it."""
    k2 = res.sweep.kappa2 if drawable(res.sweep.kappa2) else np.empty(0)
    k = np.concatenate([res.sweep.kappa1, k2])
    k = k[np.isfinite(k) & (k > 0)]
    if not k.size:
        return [-1.0, 1.0]
    lo, hi = float(np.log10(k.min())), float(np.log10(k.max()))
    pad = 0.05 * max(hi - lo, 0.1)
    return [lo - pad, hi + pad]


# -- 3. acceleration against time -------------------------------------------------------

def accel_base(lang: str = "en") -> dict:
    return {
        "data": [
            {"type": "scatter", "mode": "lines", "name": tr(lang, "uncontrolled"),
             "line": {"color": GREY, "width": 2.5},
             "hovertemplate": "ẋ₂ = %{y:.4g} m/s²<extra></extra>"},
            {"type": "scatter", "mode": "lines", "name": tr(lang, "with_regulator"),
             "line": {"color": BLUE, "width": 3},
             "hovertemplate": "ẋ₂ = %{y:.4g} m/s²<extra></extra>"},
            {"type": "scatter", "mode": "lines", "name": tr(lang, "axle_force"), "yaxis": "y2",
             "line": {"color": PURPLE, "width": 2.5},
             "hovertemplate": "f = %{y:.4g} N<extra></extra>"},
        ],
        "layout": layout(
            tr(lang, "accel_title"),
            xaxis=live_axis("t [s]", anchor="y2", unifiedhovertitle=time_hover()),
            yaxis=live_axis("ẋ₂ [m/s²]", domain=[0.3, 1.0]),
            yaxis2=live_axis("f [N]", domain=[0.0, 0.2], nticks=3),   # a short panel
            hovermode="x unified",
        ),
    }


#: Largest gap drawn, relative to the peak, between a waveform and the straight segments
#: through the samples drawn; the readouts are computed from every sample.
DISPLAY_TOL = 5e-3


def display_tail(res: LiveResults, step: int) -> tuple[np.ndarray, float]:
    """:func:`display_index` of the live grid for ``step`` and the passive waveform's drawn
    error there (computed once with the passive part: a b/a step has the same grid)."""
    return res.display_tails[step]


def display_step(res: LiveResults) -> int:
    """The coarsest tail step (4, 2 or 1) at which both waveforms, drawn through the kept
    samples, stay within DISPLAY_TOL of their peak: most states keep every fourth tail
    sample (a third of the bytes), a fast oscillation in a long window keeps them all."""
    t = res.controlled.t
    for step in (4, 2):
        idx, passive_error = display_tail(res, step)
        if passive_error <= DISPLAY_TOL and \
                drawn_error(t, res.controlled.acceleration, idx) <= DISPLAY_TOL:
            return step
    return 1


def force_samples(res: LiveResults) -> tuple[np.ndarray, np.ndarray]:
    """The force trace (4·1): 101 points over the pulse and one at the window's end. [s], [N]"""
    return res.force_t, res.force


def critical_point(res: LiveResults) -> list[float]:
    """Re λ of the double pole at the critical b/a when it is on the locus, else []. [rad/s]"""
    return [] if res.critical_pole is None else [-res.critical_pole]


def accel_updates(res: LiveResults, passive: bool, lang: str = "en", step: int | None = None):
    """Updates for the waveform plot; ``passive`` when the grid, the baseline or the tail
    ``step`` (default :func:`display_step`) changed."""
    step = display_step(res) if step is None else step
    ctrl, unc = res.controlled, res.uncontrolled
    shown = display_tail(res, step)[0]
    out = [(("data", 1, "y"), pack(ctrl.acceleration[shown])),
           (("data", 1, "name"), tr(lang, "with_regulator" if res.params.ba > 0
                                    else "with_regulator_off"))]
    if passive:
        t = pack(ctrl.t[shown])
        T = float(ctrl.t[-1])
        tf, f = force_samples(res)
        out += [(("data", 0, "x"), t), (("data", 0, "y"), pack(unc.acceleration[shown])),
                (("data", 1, "x"), t),
                (("data", 2, "x"), pack(tf)), (("data", 2, "y"), pack(f)),
                (("layout", "xaxis", "range"), [0.0, T])]
    return out

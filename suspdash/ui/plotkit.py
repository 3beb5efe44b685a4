"""The plotting kit shared by the live, paper and Design figures.

Palette, font, axes, layout, typed-array packing, lines, markers, reference lines,
labels and the pole-locus view. Figures are plain dicts (no go.Figure validation on
the hot path). Arrays go over the wire as little-endian float32 base64 (``bdata``):
seven significant digits, far below a pixel; readouts and exports carry float64.
"""

from __future__ import annotations

import base64
import functools
import math
import re
import unicodedata

import numpy as np

__all__ = ["BLACK", "BLUE", "FONT", "GREEN", "GREY", "LINE_COLORS", "ORANGE", "PURPLE",
           "PURPLE_TEXT", "TEXT_COLORS", "VERMILLION",
           "apply_updates", "axis", "circle_path", "circle_radius", "finite", "graph_config",
           "hline", "hover",
           "layout", "line", "locus_view",
           "note", "pack", "pack2", "points", "text_color", "text_em", "time_hover", "vlabel",
           "vline", "wrap"]

# The colours of lines and markers: Okabe–Ito's hues that reach 3:1 against the white plot
# (WCAG 2.1 1.4.11: blue 5.2, vermilion 3.9, bluish green 3.4, reddish purple 3.1), a dark
# grey (5.1) and black, apart with every common colour-vision deficiency
# (tests/test_plotkit.py). Okabe–Ito's orange (2.2:1) and sky blue (2.3:1) are too light
# for a line: orange only shades an area.
BLUE, VERMILLION, GREEN, PURPLE, GREY, BLACK = (
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#6e6e6e", "#000000")
LINE_COLORS = (BLUE, VERMILLION, GREEN, PURPLE, GREY, BLACK)
ORANGE = "#E69F00"
#: The reddish purple dark enough for text beside its curve (4.8:1; 1.4.3 asks 4.5:1).
PURPLE_TEXT = "#A8568A"
#: Each line colour as a label beside its line writes it: the same hue, dark enough for
#: text (WCAG 2.1 1.4.3: 4.5:1 against white; vermilion 5.3, bluish green 5.5).
TEXT_COLORS = {VERMILLION: "#B04E00", GREEN: "#00785A", PURPLE: PURPLE_TEXT}


def text_color(color: str) -> str:
    """The colour a label in ``color`` is written in (:data:`TEXT_COLORS`)."""
    return TEXT_COLORS.get(color, color)


FONT = {"family": "system-ui, -apple-system, 'Segoe UI', Roboto, 'Hiragino Sans', 'Yu Gothic', "
                  "'Noto Sans JP', 'Noto Sans CJK JP', sans-serif", "size": 14}
LABEL_BG = "rgba(255,255,255,0.85)"


#: A plot's toolbar: save the picture, zoom, pan, back to the whole plot. Each button is a
#: Tab stop (Plotly's own toolbar has nine); no "Share chart…" (it would upload the figure
#: to an outside service).
MODEBAR = [["toImage"], ["zoom2d", "pan2d", "resetScale2d"]]
#: Words of the toolbar where plotly.js 4.1.1's Japanese is wrong: it calls Pan 拡大
#: ("zoom in").
TOOLBAR_WORDS = {"ja": {"dictionary": {"Pan": "パン"}}}


def graph_config(lang: str = "en", paper: bool = False) -> dict:
    """A dcc.Graph's config: its toolbar (:data:`MODEBAR`) in ``lang`` (plotly.js's
    locale, assets/vendor); a paper figure's camera button saves SVG (a vector figure for
    a handout), the others' a PNG at twice the size. dcc.Graph takes a new config only
    with a new figure: a callback sends the two together."""
    return {"displaylogo": False, "responsive": True, "modeBarButtons": MODEBAR,
            "toImageButtonOptions": ({"format": "svg"} if paper
                                     else {"format": "png", "scale": 2}),
            "locale": lang, "locales": TOOLBAR_WORDS}


# -- packing --------------------------------------------------------------------------------

def pack(values) -> dict:
    """A float array as Plotly's typed-array JSON (float32, base64)."""
    arr = np.ascontiguousarray(values, dtype="<f4")
    return {"dtype": "f4", "bdata": base64.b64encode(arr.tobytes()).decode("ascii")}


def pack2(values) -> dict:
    """A 2-D float array (rows × columns) as typed-array JSON, e.g. customdata."""
    arr = np.ascontiguousarray(values, dtype="<f4")
    return {**pack(arr.ravel()), "shape": f"{arr.shape[0]}, {arr.shape[1]}"}


def apply_updates(fig, updates):
    """Apply (path, value) updates to a plain-dict figure or a dash.Patch (each an
    Assign at its location); return it."""
    for path, value in updates:
        node = fig
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = value
    return fig


# -- axes and layout ------------------------------------------------------------------------

def axis(title: str, **extra) -> dict:
    """A framed axis with outside ticks and a light grid."""
    return {"title": {"text": title, "standoff": 8}, "showline": True, "linewidth": 1,
            "linecolor": "#444", "mirror": True, "ticks": "outside", "gridcolor": "#e6e6e6",
            "zeroline": False, "automargin": True, **extra}


#: A title line's width budget in em of the title font: a 390-px phone leaves ~340 px
#: of a graph's SVG for it (the title starts at the SVG's left edge, not the plot's).
TITLE_EM = 20.0
TITLE_SIZE = 16


def text_em(text: str) -> float:
    """Rough rendered width of ``text`` in em: wide (CJK) characters 1, others 0.55
    (measured in Chromium: 0.46–0.53 for these titles)."""
    return sum(1.0 if _wide(c) else 0.55 for c in text)


def _wide(c: str) -> bool:
    return unicodedata.east_asian_width(c) in "WF"


def _may_break(before: str, after: str) -> bool:
    """Whether a line may end between the words ``before`` and ``after``: never around
    "=", between a number and its unit ("10⁵ kg²", "2 Hz"), nor between a symbol and
    the Japanese that follows it ("ζ に対する")."""
    if before in ("=", "±", "≤", "≥") or after in ("=", "±", "≤", "≥"):
        return False
    if _wide(after[0]) and not _wide(before[-1]):
        return False
    if before.endswith("),") and after.startswith("("):    # "(2·7), (2·8)": one group
        return False
    number = bool(re.search(r"[0-9⁰¹²³⁴⁵⁶⁷⁸⁹]$", before))
    return not (number and re.match(r"(kg|Hz|s|N|m|rad)\b", after))


def _good_break(before: str, space: str, after: str) -> bool:
    return (before.endswith((":", ",")) or after.startswith("(") or len(space) > 1
            or after in ("and", "over", "under", "against"))


def wrap(text: str, em: float = TITLE_EM) -> str:
    """``text`` with ``<br>`` for spaces so that each line is at most ``em`` wide
    (:func:`text_em`) where it can be: at the last space that fits, or at an earlier one
    after ":" or "," or before "(" if that keeps at least half a line. Plotly never wraps
    a title by itself; a title wider than its SVG is cut off."""
    parts = re.split(r"( +)", text)           # words at even, spaces at odd indices
    lines, start = [], 0
    while text_em("".join(parts[start:])) > em:
        fit = good = None
        for j in range(start + 1, len(parts), 2):
            if text_em("".join(parts[start:j])) > em:
                break
            if _may_break(parts[j - 1], parts[j + 1]):
                fit = j
                if _good_break(parts[j - 1], parts[j], parts[j + 1]):
                    good = j
        if good is not None and text_em("".join(parts[start:good])) >= em / 2:
            fit = good
        if fit is None:                       # no break that fits: let it overflow
            break
        lines.append("".join(parts[start:fit]))
        start = fit + 1
    lines.append("".join(parts[start:]))
    return "<br>".join(lines)


def layout(title: str, **extra) -> dict:
    """The common layout: font, white background, the title (wrapped to a phone's width)
    at the top left of the SVG and the legend at its bottom, each reserving its own
    margin (``automargin``; the legend by ``yref: "container"``), so that neither covers
    the other, a plot or an axis title at any width; no drag action (so a swipe over a
    plot scrolls the page on a phone)."""
    return {"font": FONT, "paper_bgcolor": "white", "plot_bgcolor": "white",
            "margin": {"l": 64, "r": 24, "t": 12, "b": 8}, "hovermode": "closest",
            # a finger on a plot scrolls the page; zoom and pan from the toolbar
            "dragmode": False,
            "title": {"text": wrap(title), "x": 0, "xref": "container", "xanchor": "left",
                      "y": 1, "yref": "paper", "yanchor": "bottom",
                      "pad": {"l": 10, "t": 8, "b": 6}, "automargin": True,
                      "font": {"size": TITLE_SIZE}},
            "legend": {"orientation": "h", "x": 0, "xanchor": "left", "y": 0,
                       "yref": "container", "yanchor": "bottom", "itemwidth": 30,
                       "tracegroupgap": 0, "bgcolor": "rgba(255,255,255,0.8)",
                       "font": {"size": 12}},
            **extra}


# -- traces ---------------------------------------------------------------------------------

def time_hover() -> dict:
    """An axis' ``unifiedhovertitle`` for time: the head of a unified hover
    (``hovermode="x unified"``) says "t = 1.718 s", where Plotly shows the bare number."""
    return {"text": "t = %{x:.4g} s"}


def hover(*lines: str) -> str:
    """A hover template of ``lines``, without the trace-name box."""
    return "<br>".join(lines) + "<extra></extra>"


def finite(*arrays) -> np.ndarray:
    """Where every one of ``arrays`` is finite (for ``mask``)."""
    keep = np.ones(np.shape(arrays[0]), bool)
    for a in arrays:
        keep &= np.isfinite(np.asarray(a, float))
    return keep


def line(name, x, y, color, hovertemplate, *, dash=None, width=3, yaxis="y",
         customdata=None, mask=None, text=None) -> dict:
    """A curve as packed float32 arrays; ``mask`` leaves out points the axes cannot show;
    ``text``: a string per point for the hover (``%{text}``, e.g. b/a as 1.23×10⁵)."""
    x, y = np.asarray(x), np.asarray(y)
    if mask is not None:
        x, y = x[mask], y[mask]
        customdata = None if customdata is None else np.asarray(customdata)[mask]
        text = None if text is None else [t for t, keep in zip(text, mask, strict=True) if keep]
    trace = {"type": "scatter", "mode": "lines", "name": name, "x": pack(x), "y": pack(y),
             "line": {"color": color, "width": width, **({"dash": dash} if dash else {})},
             "hovertemplate": hovertemplate, "xaxis": "x", "yaxis": yaxis}
    if customdata is not None:
        trace["customdata"] = pack(customdata)
    if text is not None:
        trace["text"] = list(text)
    return trace


def points(name, x, y, color, hovertemplate, *, symbol="circle", size=12, yaxis="y",
           showlegend=True, outline=BLACK, outline_width=1.5) -> dict:
    """Marker points at full precision (the current parameters, a double pole …)."""
    return {"type": "scatter", "mode": "markers", "name": name,
            "x": [float(v) for v in x], "y": [float(v) for v in y],
            "marker": {"symbol": symbol, "size": size, "color": color,
                       "line": {"width": outline_width, "color": outline}},
            "hovertemplate": hovertemplate, "xaxis": "x", "yaxis": yaxis,
            "showlegend": showlegend}


# -- reference lines and labels -------------------------------------------------------------

def vline(x: float, color: str, dash: str) -> dict:
    """A vertical line across the plot at ``x`` (data units of the x axis)."""
    return {"type": "line", "xref": "x", "yref": "paper", "x0": x, "x1": x, "y0": 0, "y1": 1,
            "line": {"color": color, "width": 2, "dash": dash}}


def hline(y: float, color: str, dash: str, yref: str = "y") -> dict:
    """A horizontal line across the plot at ``y``."""
    return {"type": "line", "xref": "paper", "yref": yref, "x0": 0, "x1": 1, "y0": y, "y1": y,
            "line": {"color": color, "width": 2, "dash": dash}}


def note(text: str, x: float, y: float, color: str, *, xref="x", yref="paper",
         xanchor="left", yanchor="middle", size=13) -> dict:
    """A label; on a log axis ``x`` or ``y`` is log₁₀ of the value (Plotly's convention)."""
    return {"x": x, "y": y, "xref": xref, "yref": yref, "text": text, "showarrow": False,
            "xanchor": xanchor, "yanchor": yanchor,
            "xshift": {"left": 4, "right": -4}.get(xanchor, 0),
            "font": {"color": text_color(color), "size": size}, "bgcolor": LABEL_BG}


def vlabel(x: float, text: str, color: str, y: float) -> dict:
    """A label beside a vertical line at b/a = x on a log b/a axis: left of the line in
    the right part of the axis (past 10⁶), so that it is not cut off at the edge."""
    right = math.log10(x) > 6.0
    return {"x": math.log10(x), "xref": "x", "y": y, "yref": "paper", "text": text,
            "showarrow": False, "xanchor": "right" if right else "left",
            "xshift": -4 if right else 4, "font": {"color": text_color(color), "size": 13},
            "bgcolor": LABEL_BG}


#: Control-point distance of a quarter circle drawn as a cubic Bézier curve, × the radius.
KAPPA = 0.5522847498


@functools.lru_cache(maxsize=16)
def circle_path(r: float) -> str:
    """An SVG path of a circle of radius ``r`` [px] about (0, 0), for a pixel-sized shape:
    four cubic Bézier quarters (Plotly's shape paths have no arcs). Memoised: a few
    radii serve every step."""
    c = KAPPA * r
    pts = [(r, 0), (r, c, c, r, 0, r), (-c, r, -r, c, -r, 0), (-r, -c, -c, -r, 0, -r),
           (c, -r, r, -c, r, 0)]
    num = lambda v: f"{v:.3f}".rstrip("0").rstrip(".")   # noqa: E731
    head = f"M{num(pts[0][0])},{num(pts[0][1])}"
    return head + "".join("C" + " ".join(f"{num(q[i])},{num(q[i + 1])}" for i in (0, 2, 4))
                          for q in pts[1:]) + "Z"


def circle_radius(path: str) -> float | None:
    """The radius of a :func:`circle_path`, else None."""
    m = re.fullmatch(r"M([0-9.]+),0C.*", path)
    return float(m[1]) if m and path == circle_path(float(m[1])) else None


# -- the pole locus -------------------------------------------------------------------------

def locus_view(pts, reach: float) -> tuple[list, list]:
    """Axis ranges [x], [y] of a pole locus [rad/s] showing every pole of ``pts``.

    The left end is ``reach`` × the leftmost of them (so a real branch runs on out of
    view), the right end a tenth of the span past the imaginary axis, and the y range
    symmetric with room above the highest pole.
    """
    pts = np.concatenate([np.atleast_1d(p) for p in pts])
    left = reach * float(np.min(pts.real))
    top = float(np.max(np.abs(pts.imag)))
    span = max(-left, top, 1e-9)
    half = 1.15 * max(top, 0.3 * span)
    return [left - 0.05 * span, 0.1 * span], [-half, half]

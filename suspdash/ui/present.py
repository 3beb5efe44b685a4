"""Presentation mode for the projector: the live figures in large type with thick lines.

Pure functions of plain-dict figures and of their (path, value) updates, so the same
figures serve the desk and the projector: :func:`figure` restyles a full figure (the
first render), :func:`updates` the parts a later Patch replaces (the annotations).
Sizes are CSS pixels at 100 % zoom: tick labels ≥ 16 px and titles ≥ 20 px are legible
from the back of a lecture room on a 1024×768 projector.
"""

from __future__ import annotations

import copy

from .plotkit import circle_path, circle_radius, wrap

__all__ = ["ANNOTATION", "AXIS_TITLE", "BASE", "LEGEND", "LINE_SCALE", "MARKER_SCALE",
           "TICKS", "TITLE", "figure", "updates"]

BASE = 16          #: the figure's font (and so the tick labels) [px]
TICKS = 16         #: tick labels [px]
AXIS_TITLE = 18    #: axis titles [px]
TITLE = 20         #: the figure's title [px]
LEGEND = 16        #: legend entries [px]
ANNOTATION = 16    #: labels on the plot [px]
LINE_SCALE = 1.6   #: line widths ×
MARKER_SCALE = 1.3  #: marker sizes ×
GRID = "#c8c8c8"   #: darker grid lines for a washed-out projector image
WRAP_EM = 15.0     #: a title line's width: a third of a 1024-px projector at TITLE px [em]
SUBTITLE = 16      #: the locus' colour key under its title, in two lines (a third of 1024 px)
SUBTITLE_ROOM = 30  #: the room the key's two lines take beyond its one line at 12 px [px]
SHORT_AXIS = 0.3   #: an axis shorter than this share of the plot gets 3 ticks (no overlap)


def _font(node: dict, size: int) -> None:
    node["font"] = {**node.get("font", {}), "size": max(size, node.get("font", {}).get(
        "size", 0))}


def _wrap(title: str) -> str:
    """The title wrapped again for the projector's larger type (:func:`.plotkit.wrap`)."""
    return wrap(title.replace("<br>", " "), em=WRAP_EM)


def _two_lines(key: str) -> str:
    """The colour key (its words, then six chips ■10⁰ … ■10¹⁰) in two lines, three chips
    each, so that it is legible at the projector's size in a third of 1024 px."""
    parts = key.split(" <span")
    if "<br>" in key or len(parts) < 7:
        return key
    return " <span".join(parts[:4]) + "<br><span" + " <span".join(parts[4:])


def _annotations(notes: list) -> list:
    out = []
    for note in notes:
        note = dict(note)
        _font(note, ANNOTATION)
        out.append(note)
    return out


def _axis(ax: dict) -> None:
    ax["tickfont"] = {**ax.get("tickfont", {}), "size": TICKS}
    lo, hi = ax.get("domain", (0.0, 1.0))
    if hi - lo < SHORT_AXIS:
        ax["nticks"] = 3
    title = ax.get("title")
    if isinstance(title, dict):
        ax["title"] = {**title, "font": {**title.get("font", {}), "size": AXIS_TITLE}}
    if "gridcolor" in ax:
        ax["gridcolor"] = GRID
    if "linewidth" in ax:
        ax["linewidth"] = 2


def _trace(trace: dict) -> None:
    if isinstance(trace.get("line"), dict) and "width" in trace["line"]:
        trace["line"] = {**trace["line"], "width": trace["line"]["width"] * LINE_SCALE}
    marker = trace.get("marker")
    if isinstance(marker, dict) and isinstance(marker.get("size"), (int, float)):
        trace["marker"] = {**marker, "size": marker["size"] * MARKER_SCALE}


def _shape(shape: dict) -> dict:
    """Thicker lines; a marker drawn as a pixel-sized shape grows as markers do."""
    shape = dict(shape)
    if isinstance(shape.get("line"), dict) and "width" in shape["line"]:
        shape["line"] = {**shape["line"], "width": shape["line"]["width"] * LINE_SCALE}
    r = circle_radius(shape["path"]) if isinstance(shape.get("path"), str) else None
    if r is not None:
        shape["path"] = circle_path(r * MARKER_SCALE)
    return shape


def figure(fig: dict) -> dict:
    """A copy of ``fig`` in presentation style: larger fonts, thicker lines, darker grid."""
    fig = copy.deepcopy(fig)
    layout = fig["layout"]
    _font(layout, BASE)
    if isinstance(layout.get("title"), dict):
        title = layout["title"] = {**layout["title"],
                                   "text": _wrap(layout["title"].get("text", "")),
                                   "font": {**layout["title"].get("font", {}), "size": TITLE}}
        if isinstance(title.get("subtitle"), dict):
            sub = title["subtitle"]
            title["subtitle"] = {**sub, "text": _two_lines(sub.get("text", "")),
                                 "font": {**sub.get("font", {}), "size": SUBTITLE}}
            # the pad under the title holds the subtitle's two lines (it hangs below)
            pad = title.get("pad", {})
            title["pad"] = {**pad, "b": pad.get("b", 0) + SUBTITLE_ROOM}
    if isinstance(layout.get("legend"), dict):
        _font(layout["legend"], LEGEND)
    for key, value in layout.items():
        if key.startswith(("xaxis", "yaxis")) and isinstance(value, dict):
            _axis(value)
    if "annotations" in layout:
        layout["annotations"] = _annotations(layout["annotations"])
    if "shapes" in layout:
        layout["shapes"] = [_shape(s) for s in layout["shapes"]]
    for trace in fig["data"]:
        _trace(trace)
    return fig


def updates(items: list) -> list:
    """(path, value) updates with what they replace restyled as :func:`figure` styles it:
    annotations and shapes (the current-b/a labels and lines move with b/a)."""
    out = []
    for path, value in items:
        if path == ("layout", "annotations"):
            value = _annotations(value)
        elif path == ("layout", "shapes"):
            value = [_shape(s) for s in value]
        out.append((path, value))
    return out

"""What every figure the app draws (tests/drawn.py: every tab, presentation mode, the
report, both languages) owes its reader: lines and markers that stand out against the
plot (WCAG 2.1 1.4.11, graphics needed to understand the content: 3:1), and a hover that
says what each of its numbers is and in which unit."""

from __future__ import annotations

import functools
import re

import pytest

from tests import drawn

#: WCAG 2.1 1.4.11: graphical objects against adjacent colours.
MIN_CONTRAST = 3.0
NAMED = {"white": (255, 255, 255), "black": (0, 0, 0)}


@functools.lru_cache(maxsize=1)
def figures() -> list[tuple[str, dict]]:
    return list(drawn.every_figure())


def rgb(color: str, over=(255, 255, 255)) -> tuple[float, float, float]:
    """A CSS colour as sRGB 0–255, a translucent one composited over ``over``."""
    color = color.strip().lower()
    if color in NAMED:
        return NAMED[color]
    if m := re.fullmatch(r"#([0-9a-f]{6})", color):
        return tuple(int(m[1][i:i + 2], 16) for i in (0, 2, 4))
    if m := re.fullmatch(r"#([0-9a-f]{3})", color):
        return tuple(int(c * 2, 16) for c in m[1])
    if m := re.fullmatch(r"rgba?\(([^)]*)\)", color):
        parts = [float(v) for v in m[1].split(",")]
        alpha = parts[3] if len(parts) == 4 else 1.0
        return tuple(alpha * c + (1 - alpha) * o for c, o in zip(parts[:3], over, strict=True))
    raise AssertionError(f"a colour this test cannot read: {color!r}")


def luminance(c) -> float:
    """WCAG 2.1 relative luminance of an sRGB colour."""
    lin = [v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4
           for v in (x / 255 for x in c)]
    return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]


def contrast(color: str, background: str) -> float:
    bg = rgb(background)
    hi, lo = sorted((luminance(rgb(color, bg)), luminance(bg)), reverse=True)
    return (hi + 0.05) / (lo + 0.05)


def test_the_contrast_ratio_is_wcag_s():
    assert contrast("#000000", "#ffffff") == pytest.approx(21.0)
    assert contrast("#767676", "white") == pytest.approx(4.54, abs=0.01)
    assert contrast("rgba(0,0,0,0.5)", "#fff") == pytest.approx(contrast("#808080", "#fff"),
                                                                rel=0.02)


def _colors(value) -> list[str]:
    return list(value) if isinstance(value, (list, tuple)) else [value]


def _low(colors, bg) -> list[str]:
    return [c for c in _colors(colors) if c is None or contrast(c, bg) < MIN_CONTRAST]


def trace_problems(trace: dict, bg: str) -> list[str]:
    """What of a trace's lines and markers is too faint against ``bg``: a colour below
    3:1, or none given (Plotly would take one of its own). A marker whose fill is pale
    stands out by an outline of at least 1 px that reaches 3:1 (not an open marker: it is
    its outline, drawn in the fill's colour)."""
    if trace.get("visible") is False:
        return []
    mode = trace.get("mode", "lines+markers")
    name = trace.get("name")
    out = []
    if "lines" in mode:
        if low := _low((trace.get("line") or {}).get("color"), bg):
            out.append(f"line of {name!r}: {low}")
    if "markers" in mode:
        marker = trace.get("marker") or {}
        edge = marker.get("line") or {}
        outlined = ("open" not in str(marker.get("symbol", "circle"))
                    and edge.get("width", 0) >= 1 and not _low(edge.get("color"), bg))
        if (low := _low(marker.get("color"), bg)) and not (outlined and None not in low):
            out.append(f"markers of {name!r}: {low[:3]}")
    return out


def layout_problems(layout: dict, bg: str) -> list[str]:
    """Lines drawn as shapes (the current and critical b/a, reference lines) and
    annotation arrows below 3:1; filled areas and the grid are decoration."""
    out = []
    for shape in layout.get("shapes") or []:
        line = shape.get("line") or {}
        if line.get("width", 2) > 0 and "color" in line and _low(line["color"], bg):
            out.append(f"{shape.get('type')} shape: {line['color']}")
    for note in layout.get("annotations") or []:
        if note.get("showarrow") and _low(note.get("arrowcolor", "#444"), bg):
            out.append(f"arrow of {note.get('text')!r}: {note.get('arrowcolor')}")
    return out


def test_every_line_and_marker_stands_out_against_its_plot():
    problems, seen = [], 0
    for where, fig in figures():
        layout = fig.get("layout") or {}
        bg = layout.get("plot_bgcolor", "white")
        for trace in fig["data"]:
            seen += 1
            problems += [f"{where}: {p}" for p in trace_problems(trace, bg)]
        problems += [f"{where}: {p}" for p in layout_problems(layout, bg)]
    assert seen > 500
    assert not problems, f"{len(problems)} below {MIN_CONTRAST}:1:\n" + "\n".join(
        sorted(set(problems))[:40])


# ---------------------------------------------------------------------------- the hover

def axis_title(layout: dict, ref: str) -> str:
    axis = layout[f"{ref[0]}axis{ref[1:]}"]
    title = axis["title"]["text"] if isinstance(axis.get("title"), dict) else axis["title"]
    return title.replace("<br>", " ").strip()


def axis_unit(layout: dict, ref: str) -> str:
    """The unit of the axis ``ref`` ("x", "y2"): its title ends in "[unit]"."""
    return re.search(r"\[([^\]]+)\]$", axis_title(layout, ref))[1]


def complex_part(layout: dict, ref: str) -> str | None:
    """λ of an axis "Re λ [rad/s]" or "Im λ [rad/s]": a value of λ names both parts."""
    m = re.search(r"\b(?:Re|Im) (\S+) \[", axis_title(layout, ref))
    return m[1] if m else None


def hover_lines(template: str, text=None, name: str = "") -> list[str]:
    """The lines a hover template shows, with the point's ``text`` (the first point's)."""
    if isinstance(text, (list, tuple)):
        text = text[0] if text else ""
    shown = re.sub(r"<extra>.*?</extra>", "", template)
    shown = shown.replace("%{text}", str(text)).replace("%{fullData.name}", name)
    return shown.split("<br>")


def names(lines: list[str], letter: str, unit: str, part_of: str | None = None) -> bool:
    """Whether a line says "name = value unit" of the axis ``letter``'s quantity: its
    value is that axis' (``%{x…}``) or written out (from the point's text), or it is the
    complex quantity ``part_of`` whose real or imaginary part the axis is; a dimensionless
    quantity ("[–]") has no unit."""
    for line in lines:
        m = re.fullmatch(r"(.*\S) = (.+)", line.strip())
        if not m:
            continue
        name, value = m[1], m[2]
        own = f"%{{{letter}" in value or "%{" not in value or (
            part_of is not None and name.endswith(part_of))
        if own and (unit == "–" or value.endswith(" " + unit)):
            return True
    return False


def hover_problems(where: str, fig: dict) -> list[str]:
    layout, out = fig.get("layout") or {}, []
    unified = layout.get("hovermode") == "x unified"
    for trace in fig["data"]:
        if trace.get("hoverinfo") in ("skip", "none") or trace.get("visible") is False:
            continue
        if not trace.get("x", [None]):         # no point: no hover
            continue
        template = trace.get("hovertemplate")
        if not template:
            out.append(f"{where} {trace.get('name')!r}: no hover template")
            continue
        lines = hover_lines(template, trace.get("text"), trace.get("name", ""))
        refs = {"x": trace.get("xaxis", "x"), "y": trace.get("yaxis", "y")}
        if unified:           # one head for every curve: the x axis' unified hover title
            head = (layout[f"xaxis{refs['x'][1:]}"].get("unifiedhovertitle") or {})
            lines = [head.get("text", "%{x}"), *lines]
        for letter, ref in refs.items():
            unit = axis_unit(layout, ref)
            if not names(lines, letter, unit, complex_part(layout, ref)):
                out.append(f"{where} {trace.get('name')!r}: the hover {lines} does not name "
                           f"its {letter} [{unit}]")
    for note in layout.get("annotations") or []:     # the boxes over the current b/a
        if note.get("hovertext"):
            lines = note["hovertext"].split("<br>")
            for letter in "xy":
                ref = note.get(f"{letter}ref", letter)
                if not names(lines, letter, axis_unit(layout, ref), complex_part(layout, ref)):
                    out.append(f"{where} a current-b/a box: {lines} does not name its "
                               f"{letter} [{unit}]")
    return out


def test_names_reads_a_hover_as_a_person_does():
    assert names(["t = %{x:.4g} s", "ẋ₂ = %{y:.4g} m/s²"], "x", "s")
    assert not names(["%{x}", "ẋ₂ = %{y:.4g} m/s²"], "x", "s")          # a bare number
    assert not names(["ẋ₂ = %{y:.4g}"], "y", "m/s²")                     # no unit
    assert names(["λ = %{x:.4g} %{y:+.4g}i rad/s"], "y", "rad/s")
    assert names(["b/a = 1×10⁵ kg²"], "x", "kg²") and not names(["%{y:.4g}"], "y", "–")
    assert names(["double pole λ = %{x:.4g} rad/s"], "y", "rad/s", part_of="λ")


def test_every_hover_names_its_x_and_y_with_their_units():
    problems = [p for where, fig in figures() for p in hover_problems(where, fig)]
    assert not problems, f"{len(problems)} hovers:\n" + "\n".join(sorted(set(problems))[:30])

"""What makes a figure readable, measured in headless Chromium: :data:`_GEOMETRY_JS` and
:func:`check_locus_aspect`, which test_browser_tabs.py applies to every tab at each screen
size, in both languages; here the locus at the extremes of its shape.

For every graph: its title, subtitle, legend, axis titles and annotations lie inside the
graph's own SVG; the title and subtitle stay off the plot areas; the title is drawn whole
(the figure's title, less its ``<br>``); the legend meets neither the title nor an axis
title; no label on the plot covers a tick label; tick labels on a log axis stay apart;
the first plot area is at least :data:`MIN_PLOT_PX` a side (never a sliver under large
type); and the Design tab's pulse-spectrum axis spans a handful of decades, not its zeros'
seventeen. The locus keeps equal scales over the x range the server chose, with every
branch in view, at each size. On a 1920×1080 screen the sliders are long enough for a
fine hand (≥ 300 px) and the figures still fit.
"""
from __future__ import annotations

import pytest

from harness.chromium import GRAPHS
from suspdash.ui import ids
from tests.browser import (
    assert_console_clean,
    recorded_page,
    wait_for_drawn,
    wait_for_first_render,
    wait_for_idle,
)

pytestmark = [pytest.mark.browser]

TABS = {
    "live": ("", GRAPHS),
    "present": ("present=1", GRAPHS),          # presentation mode: the live plots, large
    "paper": ("view=paper", tuple(ids.paper_graph(k) for k in ids.PAPER_KEYS)),
    "design": ("view=design", ("graph-design-locus", "graph-design-accel",
                               "graph-design-weighted", "graph-design-frequency")),
}
SIZES = {"1280x720": (1280, 720), "1024x768": (1024, 768), "390x844": (390, 844)}
MAX_SPECTRUM_DECADES = 8
MIN_PLOT_PX = 80      #: a figure's first plot area, each side, on any screen (px)

# For each graph: its SVG box and the boxes of the parts that must fit in it; what is wrong.
_GEOMETRY_JS = """
(ids) => ids.map((id) => {
  const MIN_PLOT_PX = MIN_PLOT;
  const gd = document.querySelector('#' + id + ' .js-plotly-plot');
  const svgEl = gd.querySelector('.main-svg');
  const svg = svgEl.getBoundingClientRect();
  const box = (el) => { const r = el.getBoundingClientRect();
    return {l: r.left, t: r.top, r: r.right, b: r.bottom, w: r.width, h: r.height}; };
  const shown = (el) => el.getBoundingClientRect().width > 0 && el.textContent.trim() !== '';
  const inside = (r) => r.l >= svg.left - 0.5 && r.r <= svg.right + 0.5
    && r.t >= svg.top - 0.5 && r.b <= svg.bottom + 0.5;
  // apart: overlapping by more than a pixel either way counts as meeting
  const meet = (a, b) => a.l < b.r - 1 && b.l < a.r - 1 && a.t < b.b - 1 && b.t < a.b - 1;
  const fmt = (r) => '[' + [r.l, r.t, r.r, r.b].map((v) => v.toFixed(0)).join(', ') + ']';
  const problems = [];
  const parts = {};
  gd.querySelectorAll('.infolayer text.gtitle, .infolayer text.gtitle-subtitle').forEach((el) => {
    if (shown(el)) parts[el.getAttribute('class')] = box(el); });
  const legend = gd.querySelector('.infolayer .legend');
  if (legend && legend.getBoundingClientRect().width > 0) parts.legend = box(legend);
  const axisTitles = [];
  gd.querySelectorAll('.infolayer text[class$="title"]').forEach((el) => {
    const c = el.getAttribute('class');
    if (/^[xy]\\d*title$/.test(c) && shown(el)) { parts[c] = box(el); axisTitles.push(c); } });
  gd.querySelectorAll('.annotation').forEach((el, i) => {
    if (shown(el)) parts[`annotation ${i} "${el.textContent.slice(0, 40)}"`] = box(el); });
  for (const [k, r] of Object.entries(parts))
    if (!inside(r)) problems.push(`${k} ${fmt(r)} outside the SVG ${fmt(box(svgEl))}`);
  const want = ((gd.layout.title || {}).text || '').replace(/<br>/g, '');
  const title = gd.querySelector('.infolayer text.gtitle');
  const drawn = title ? title.textContent : '';
  if (drawn !== want) problems.push(`title drawn as "${drawn}", not "${want}"`);
  for (const t of ['gtitle', 'gtitle-subtitle'])
    if (parts[t] && parts.legend && meet(parts[t], parts.legend))
      problems.push(`the legend meets the ${t}`);
  for (const a of axisTitles)
    if (parts.legend && meet(parts[a], parts.legend)) problems.push(`the legend meets the ${a}`);
  // a label on the plot covers no tick label
  const ticks = Array.from(gd.querySelectorAll('.xtick text, .ytick text')).filter(shown);
  for (const [k, r] of Object.entries(parts))
    if (k.startsWith('annotation'))
      for (const t of ticks)
        if (meet(r, box(t))) problems.push(`${k} covers the tick label "${t.textContent}"`);
  // the plot areas (inside their frames: the axes' lines), clear of the title and its
  // subtitle
  for (const [name, sp] of Object.entries(gd._fullLayout._plots || {})) {
    const xa = sp.xaxis, ya = sp.yaxis;
    if (!xa || !ya) continue;
    const area = {l: svg.left + xa._offset, t: svg.top + ya._offset,
                  r: svg.left + xa._offset + xa._length, b: svg.top + ya._offset + ya._length};
    for (const t of ['gtitle', 'gtitle-subtitle'])
      if (parts[t] && meet(parts[t], area))
        problems.push(`the ${t} ${fmt(parts[t])} meets the plot area ${name} ${fmt(area)}`);
  }
  // the figure's first plot area has room to read: not a sliver under large type
  const first = (gd._fullLayout._plots || {}).xy;
  if (first && Math.min(first.xaxis._length, first.yaxis._length) < MIN_PLOT_PX)
    problems.push(`the plot area is ${first.xaxis._length.toFixed(0)}×`
                  + `${first.yaxis._length.toFixed(0)} px, under ${MIN_PLOT_PX} px a side`);
  const fl = gd._fullLayout;
  const logRanges = {};
  for (const name of Object.keys(fl)) {
    const m = /^([xy])axis(\\d*)$/.exec(name);
    if (!m || fl[name].type !== 'log' || !fl[name].visible) continue;
    logRanges[name] = fl[name].range;
    const labels = Array.from(gd.querySelectorAll(`.${m[1]}${m[2]}tick text`))
      .filter(shown).map((el) => ({text: el.textContent, r: box(el)}));
    for (let i = 0; i < labels.length; i++)
      for (let j = i + 1; j < labels.length; j++)
        if (meet(labels[i].r, labels[j].r))
          problems.push(`${name} tick labels "${labels[i].text}" and "${labels[j].text}" overlap`);
  }
  return {id, problems, logRanges};
})
""".replace("MIN_PLOT;", f"{MIN_PLOT_PX};")


def open_tab(pg, base: str, tab: str, lang: str) -> tuple[str, ...]:
    query, graphs = TABS[tab]
    qs = "&".join(q for q in (query, "lang=ja" if lang == "ja" else "") if q)
    pg.goto(base + "/" + (f"?{qs}" if qs else ""))
    if tab in ("live", "present"):
        wait_for_first_render(pg)
    wait_for_drawn(pg, graphs, min_x=10)
    wait_for_idle(pg)
    return graphs


_LOCUS_JS = """
() => {
  const gd = document.querySelector('#graph-locus .js-plotly-plot');
  const fl = gd._fullLayout, xa = fl.xaxis, ya = fl.yaxis;
  let top = 0;
  for (const i of [0, 1, 2]) for (const y of gd._fullData[i].y) top = Math.max(top, Math.abs(y));
  return {sent: gd.layout.xaxis.range, x: xa.range.slice(), y: ya.range.slice(),
          xPerPx: (xa.range[1] - xa.range[0]) / xa._length,
          yPerPx: (ya.range[1] - ya.range[0]) / ya._length, top};
}
"""


def check_locus_aspect(pg, where: str) -> None:
    """The locus is drawn at equal scales (1 rad/s the same length on both axes), over the
    x range the server chose (Plotly narrows the plot instead of rewriting it, which would
    redraw the axes on every step), with every branch and the passive poles inside its y
    range (Plotly's own, grown to the aspect)."""
    got = pg.evaluate(_LOCUS_JS)
    assert got["x"] == pytest.approx(got["sent"], rel=1e-9, abs=1e-9), \
        f"{where}: the locus's x range {got['x']} is not the server's {got['sent']}"
    assert got["xPerPx"] == pytest.approx(got["yPerPx"], rel=5e-3), \
        f"{where}: the locus's scales differ: {got}"
    assert got["y"][0] < -got["top"] and got["y"][1] > got["top"], \
        f"{where}: a branch leaves the locus's y range: {got}"


# The default link's locus is checked at every size by test_every_figure_fits_its_box
# (the live and presentation tabs); here the two extremes of its shape, each in the box
# that strains it most: the tall locus of a light damping (poles near the imaginary axis)
# in the widest, flattest box (1024 px, one column: Plotly narrows the x domain most),
# the flat locus of a heavy damping (real poles far out) in the phone's narrow, tall box
# (its y range grows most).
LOCUS_CASES = [("?zeta=0.05&fn=5&ba=1e3", "1024x768"), ("?zeta=1.6&m=2000&fn=0.2", "390x844")]


@pytest.mark.parametrize(("link", "size"), LOCUS_CASES)
def test_the_locus_keeps_its_aspect_and_its_x_range(browser_context, live_server, link, size):
    width, height = SIZES[size]
    with recorded_page(browser_context) as pg:
        pg.set_viewport_size({"width": width, "height": height})
        pg.goto(live_server + "/" + link)
        wait_for_first_render(pg)
        wait_for_drawn(pg, (ids.GRAPH_LOCUS,), min_x=10)
        wait_for_idle(pg)
        check_locus_aspect(pg, f"{link} at {size}")
        assert_console_clean(pg)


#: The shortest slider track a wide screen gives [px]: b/a's ten decades over 300 px.
MIN_WIDE_TRACK = 300
SLIDERS = (ids.SLIDER_ZETA, ids.SLIDER_M, ids.SLIDER_FN, ids.SLIDER_BA, ids.SLIDER_FIN)


def test_at_1920x1080_the_sliders_are_long_and_every_figure_fits(browser_context, live_server):
    with recorded_page(browser_context) as pg:
        pg.set_viewport_size({"width": 1920, "height": 1080})
        graphs = open_tab(pg, live_server, "live", "en")
        tracks = pg.evaluate("(ids) => ids.map((id) => document.querySelector("
                             "'#' + id + ' .dash-slider-track').getBoundingClientRect().width)",
                             list(SLIDERS))
        assert min(tracks) >= MIN_WIDE_TRACK, dict(zip(SLIDERS, tracks, strict=True))
        found = pg.evaluate(_GEOMETRY_JS, list(graphs))
        problems = [f"{g['id']}: {p}" for g in found for p in g["problems"]]
        assert not problems, "at 1920x1080:\n" + "\n".join(problems)
        check_locus_aspect(pg, "live tab at 1920x1080")
        assert_console_clean(pg)

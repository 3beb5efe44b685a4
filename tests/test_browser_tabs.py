"""Every tab, and presentation mode, on each screen a class meets, in both languages, in
headless Chromium: one page per screen visits them all as a user does (a tab's click,
the presentation button) and checks on each

- that nothing is cut off or reached only by scrolling the page sideways: every element's
  box lies inside the screen's width, read element by element (a page whose overflow is
  hidden keeps its scroll width at the screen's while its panels are cut); only a formula
  or a table may be wider, in a box of its own that scrolls;
- that a choice's button sits on the line of its label, a tab's label wraps only between
  words, and a text box shows its whole text (b/a's box its longest slider value);
- that every line and marker drawn stands out against its plot (3:1, WCAG 2.1 1.4.11),
  and every label on a plot reads as text does (4.5:1, 1.4.3);
- that nothing covers a figure's title, legend or axis titles on the screen;
- that every figure is readable (:data:`tests.test_browser_figures._GEOMETRY_JS`: title,
  legend, axis titles inside the graph and apart; the locus at equal scales);
- that axe-core finds no WCAG 2.1 AA violation, on a pairwise cover (:data:`AXE_ON`; axe
  needs the page's CSP bypassed, so these pages run without it; every other test runs
  under it);
- that no visible text writes jerk's ẍ for the acceleration or a caret in a unit, and
  that each b/a it writes is in the readouts' notation (tests/test_ba_notation.py);
- with a mouse, that the acceleration plot's hover names time and each quantity with
  its unit;
- on a desk or projector screen, that the first screen shows a plot.

The screens: the phone (390×844), where width is tightest, in both languages; each desktop
layout (one column at 1024×768, two at 1280×720) once, the narrower with the wider CJK
text. A tab's layout does not depend on how it was reached, so one page visits them all.
"""

from __future__ import annotations

import contextlib
import re

import pytest
from playwright.sync_api import TimeoutError as PlaywrightTimeout

from harness.chromium import GRAPHS
from suspdash.ui import ids
from tests.browser import (
    _PENDING_JS,
    TIMEOUT_MS,
    assert_console_clean,
    recorded_page,
    show_view,
    visible_text,
    wait_for_drawn,
    wait_for_idle,
    wait_for_view,
)
from tests.test_ba_notation import ba_tokens, in_notation
from tests.test_browser_a11y import axe_violations
from tests.test_browser_figures import _GEOMETRY_JS, MAX_SPECTRUM_DECADES, check_locus_aspect
from tests.test_every_figure import contrast

pytestmark = [pytest.mark.browser]

#: Jerk's ẍ written for the acceleration ẋ₂, or a caret in a unit (m/s^1.75).
JERK_OR_CARET = re.compile(r"ẍ|s\^1\.75")
#: b/a at a slider position whose box text is as long as any (9 characters)
LINK = "?zeta=0.3&m=300&fn=1&ba=5.01187e6&fin=2&Z=29.42"
SCREENS = [(390, 844, "en"), (390, 844, "ja"), (1024, 768, "ja"), (1280, 720, "en")]
#: Where axe-core runs (it takes seconds a view): each view once per language and once on
#: a phone and on a desktop screen (a pairwise cover of view × language × screen): the
#: language changes every name and <html lang>, the screen the layout; colours and roles
#: are the same in each combination.
AXE_ON = {(390, "en"): {"paper", "design", "present"}, (390, "ja"): {"live", "equations"},
          (1024, "ja"): {"paper", "design", "present"}, (1280, "en"): {"live", "equations"}}
#: Each tab's graphs (presentation mode shows the live ones).
TAB_GRAPHS = {
    "live": GRAPHS,
    "paper": tuple(ids.paper_graph(k) for k in ids.PAPER_KEYS),
    "equations": (),
    "design": tuple(ids.GRAPH_DESIGN[k] for k in ("locus", "frequency", "accel", "weighted")),
    "present": GRAPHS,
    "present-paper": tuple(ids.paper_graph(k) for k in ids.PAPER_KEYS),
}

# Every shown element outside the screen's width, or cut by an ancestor that hides its
# overflow; a formula or a table may be wider, inside a box of its own that scrolls
# sideways and is itself on the screen. A plot's SVG is the figure checks'.
_CUT_OFF_JS = """
(width) => {
  const OWN_SCROLL = 'math, table';
  const problems = [];
  const name = (el) => el.tagName.toLowerCase() + (el.id ? '#' + el.id : '')
    + (typeof el.className === 'string' && el.className
       ? '.' + el.className.trim().split(/\\s+/).join('.') : '');
  const shown = (el, r) => {
    if (r.width < 2 || r.height < 2) return false;      // none, or visually hidden text
    const st = getComputedStyle(el);
    return st.visibility !== 'hidden' && st.display !== 'none';
  };
  for (const el of document.body.querySelectorAll('*')) {
    // a plot's SVG and its toolbar
    if (el.closest('svg, .modebar-container')) continue;
    const r = el.getBoundingClientRect();
    if (!shown(el, r)) continue;
    let clip = null;
    for (let a = el.parentElement; a && a !== document.body; a = a.parentElement) {
      if (getComputedStyle(a).overflowX !== 'visible') { clip = a; break; }
    }
    if (clip) {
      const c = clip.getBoundingClientRect();
      if (c.width < 2 || c.height < 2) continue;      // text for screen readers only
      const scrolls = /auto|scroll/.test(getComputedStyle(clip).overflowX);
      if (scrolls && el.closest(OWN_SCROLL) && clip.contains(el.closest(OWN_SCROLL))
          && c.left >= -0.5 && c.right <= width + 0.5) continue;   // a wide formula/table
      // a line cut short with an ellipsis says so
      if (!scrolls && getComputedStyle(clip).textOverflow === 'ellipsis'
          && c.left >= -0.5 && c.right <= width + 0.5) continue;
      if (!scrolls && (r.left < c.left - 1 || r.right > c.right + 1)) {
        problems.push(`${name(el)} [${r.left.toFixed(0)}, ${r.right.toFixed(0)}] is cut by `
                      + `${name(clip)} [${c.left.toFixed(0)}, ${c.right.toFixed(0)}]`);
        continue;
      }
    }
    if (r.left < -0.5 || r.right > width + 0.5)
      problems.push(`${name(el)} [${r.left.toFixed(0)}, ${r.right.toFixed(0)}] leaves the `
                    + `screen's width ${width}`);
  }
  return problems;
}
"""

# Each shown radio button and checkbox beside its label's text, on one line.
_CHOICES_JS = """
() => Array.from(document.querySelectorAll('label input[type=radio], label input[type=checkbox]'))
  .filter((i) => i.getBoundingClientRect().width > 0)
  .map((i) => {
    const r = i.getBoundingClientRect();
    const range = document.createRange();
    range.selectNodeContents(i.closest('label'));
    const text = Array.from(range.getClientRects()).filter((t) => t.width > 0
      && (t.right <= r.left + 1 || t.left >= r.right - 1));
    const mid = (r.top + r.bottom) / 2;
    const beside = text.some((t) => t.top <= mid && mid <= t.bottom);
    return beside ? null : `${i.closest('label').innerText.trim()}: its button is not on the `
      + `line of its label`;
  }).filter((p) => p)
"""


# The colours each graph draws its lines and markers in (SVG, as rendered), and its plot's
# background: a marker outlined in 1 px or more stands out by its outline.
_DRAWN_COLOURS_JS = """
(ids) => ids.map((id) => {
  const gd = document.querySelector('#' + id + ' .js-plotly-plot');
  const paint = (c, a) => (a !== '' && parseFloat(a) < 1)
    ? c.replace(/^rgb\\(([^)]*)\\)$/, `rgba($1, ${parseFloat(a)})`) : c;
  const marks = [];
  gd.querySelectorAll('.scatterlayer .trace').forEach((tr) => {
    if (parseFloat(getComputedStyle(tr).opacity) === 0) return;
    tr.querySelectorAll('path.js-line').forEach((p) => {
      const s = getComputedStyle(p);
      if (s.stroke !== 'none' && parseFloat(s.strokeWidth) > 0)
        marks.push(['line', paint(s.stroke, s.strokeOpacity), null]);
    });
    tr.querySelectorAll('path.point').forEach((p) => {
      const s = getComputedStyle(p);
      if (parseFloat(s.fillOpacity) === 0 && s.stroke === 'none') return;   // hover only
      const outline = s.stroke !== 'none' && parseFloat(s.strokeWidth) >= 1
        ? paint(s.stroke, s.strokeOpacity) : null;
      marks.push(['marker', paint(s.fill, s.fillOpacity), outline]);
    });
  });
  // the labels on the plot: text, read as text (its colour, its size)
  const labels = Array.from(gd.querySelectorAll('.annotation text')).map((t) => {
    const s = getComputedStyle(t);
    return [t.textContent.slice(0, 40), paint(s.fill, s.fillOpacity), parseFloat(s.fontSize),
            s.fontWeight];
  });
  return {id, bg: gd._fullLayout.plot_bgcolor, marks, labels};
})
"""

# What covers a figure's title, legend or axis title on the screen: each part's centre,
# where it is on the screen, shows the figure itself (the phone's b/a bar, fixed at the
# foot for the thumb, is passed by scrolling).
_COVERED_JS = """
(ids) => ids.flatMap((id) => {
  const gd = document.querySelector('#' + id + ' .js-plotly-plot');
  const parts = gd.querySelectorAll('.infolayer .gtitle, .infolayer .legend, '
                                    + '.infolayer [class$="title"]');
  return Array.from(parts).flatMap((el) => {
    const r = el.getBoundingClientRect();
    const x = r.left + r.width / 2, y = r.top + r.height / 2;
    if (!r.width || x < 0 || y < 0 || x >= innerWidth || y >= innerHeight) return [];
    const hit = document.elementFromPoint(x, y);
    if (!hit || gd.contains(hit) || hit.closest('.control-ba')) return [];
    const host = hit.closest('[id]');
    const name = (hit.id ? '#' + hit.id : hit.tagName.toLowerCase() + '.' + hit.className)
      + (host && host !== hit ? ' in #' + host.id : '') + ` at ${x.toFixed(0)}, ${y.toFixed(0)}`;
    return [`${id}: its ${el.getAttribute('class')} is covered by ${name}`];
  });
})
"""

# Every graph drawn at the size of its box (Plotly resizes a plot after its box changed).
_SIZED_JS = """
(ids) => ids.every((id) => {
  const gd = document.querySelector('#' + id + ' .js-plotly-plot');
  const svg = gd && gd.querySelector('.main-svg');
  return svg && Math.abs(svg.getBoundingClientRect().width - gd.clientWidth) <= 1
    && Math.abs(svg.getBoundingClientRect().height - gd.clientHeight) <= 1;
})
"""

# Each shown slider's tick labels apart from each other (4 px at least: read as numbers,
# not run together).
_MARKS_JS = """
() => Array.from(document.querySelectorAll('.slider')).flatMap((s) => {
  const r = Array.from(s.querySelectorAll('.dash-slider-mark'))
    .filter((m) => m.textContent.trim() && m.getBoundingClientRect().width > 0)
    .map((m) => [m.textContent.trim(), m.getBoundingClientRect()])
    .sort((a, b) => a[1].left - b[1].left);
  return r.slice(1).map(([t, b], i) => [r[i][0], t, b.left - r[i][1].right])
    .filter(([, , gap]) => gap < 4)
    .map(([a, b, gap]) => `#${s.id}: its tick labels ${a} and ${b} stand `
                          + `${gap.toFixed(2)} px apart`);
})
"""

# Each shown text box wide enough for its whole text.
_BOXES_JS = """
() => Array.from(document.querySelectorAll('input[type=text]'))
  .filter((i) => i.getBoundingClientRect().width > 0 && i.scrollWidth > i.clientWidth + 1)
  .map((i) => `the box #${i.id} (${i.clientWidth} px) cuts its text "${i.value}" `
              + `(${i.scrollWidth} px)`)
"""

# A tab's label written without spaces (a Japanese word) on one line: it may wrap between
# words only.
_TAB_LABELS_JS = """
() => Array.from(document.querySelectorAll('[role=tab]')).map((tab) => {
  const label = tab.innerText.trim();
  if (tab.scrollWidth > tab.clientWidth + 1) return `the tab "${label}" is wider than its tab`;
  if (/\\s/.test(label)) return null;
  const range = document.createRange();
  range.selectNodeContents(tab);
  const tops = new Set(Array.from(range.getClientRects()).filter((r) => r.width > 0)
    .map((r) => Math.round(r.top)));
  return tops.size > 1 ? `the tab "${label}" wraps inside its word` : null;
}).filter((p) => p)
"""


@contextlib.contextmanager
def axe_screen(browser, width: int, height: int):
    """A page of its own size (a touch screen on the phone), its CSP bypassed for axe."""
    touch = width < 500
    context = browser.new_context(viewport={"width": width, "height": height},
                                  has_touch=touch, is_mobile=touch, bypass_csp=True)
    context.set_default_timeout(TIMEOUT_MS)
    context.add_init_script(_PENDING_JS)
    try:
        with recorded_page(context) as pg:
            yield pg
    finally:
        context.close()


def check_tab(pg, tab: str, width: int, axe: bool) -> tuple[list[str], list[str]]:
    """What is wrong on the tab shown (with axe-core's findings if ``axe``), and its
    visible text."""
    problems = [*pg.evaluate(_CUT_OFF_JS, width), *pg.evaluate(_CHOICES_JS),
                *pg.evaluate(_TAB_LABELS_JS), *pg.evaluate(_BOXES_JS),
                *pg.evaluate(_MARKS_JS)]
    graphs = TAB_GRAPHS[tab]
    if graphs:
        # each graph resized to its box (a change of layout resizes the plots after it)
        pg.wait_for_function(_SIZED_JS, arg=list(graphs))
        found = pg.evaluate(_GEOMETRY_JS, list(graphs))
        # lines and markers stand out against the plot (WCAG 2.1 1.4.11: 3:1)
        for g in pg.evaluate(_DRAWN_COLOURS_JS, list(graphs)):
            for kind, colour, outline in set(map(tuple, g["marks"])):
                drawn = [c for c in (colour, outline) if c and c != "none"]  # an open marker
                best = max((contrast(c, g["bg"]) for c in drawn), default=21.0)
                if best < 3:
                    problems.append(f"{g['id']}: a {kind} in {colour} stands {best:.2f}:1 "
                                    f"against the plot's {g['bg']}")
            # a label is text (1.4.3): 4.5:1, or 3:1 when large (24 px, or 18.66 px bold)
            for label, colour, size, weight in set(map(tuple, g["labels"])):
                large = size >= 24 or (size >= 18.66 and int(weight) >= 700)
                ratio = contrast(colour, g["bg"])
                if ratio < (3 if large else 4.5):
                    problems.append(f"{g['id']}: the label {label!r} in {colour} stands "
                                    f"{ratio:.2f}:1 against the plot's {g['bg']}")
        problems += [f"{g['id']}: {p}" for g in found for p in g["problems"]]
        problems += pg.evaluate(_COVERED_JS, list(graphs))
        if tab == "design":
            lo, hi = next(g for g in found if g["id"] == ids.GRAPH_DESIGN["frequency"]
                          )["logRanges"]["yaxis2"]
            if not 3 <= hi - lo <= MAX_SPECTRUM_DECADES:
                problems.append(f"the pulse spectrum spans {hi - lo:.1f} decades")
        if ids.GRAPH_LOCUS in graphs:
            try:
                check_locus_aspect(pg, tab)
            except AssertionError as e:
                problems.append(str(e))
    if axe:
        problems += [f"axe: {v['id']} ({v['impact']}): {v['help']} at {v['nodes']}"
                     for v in axe_violations(pg)]
    texts = visible_text(pg)
    problems += [f"writes {t!r}" for t in texts if JERK_OR_CARET.search(t)]
    problems += [f"writes b/a as {token!r} in {t!r}, not in the readouts' notation"
                 for t in texts for token in ba_tokens(t) if not in_notation(token)]
    return problems, texts


# Where a unified hover of the acceleration plot at its middle shows, what it says.
_HOVER_AT_JS = """
(id) => {
  const gd = document.querySelector('#' + id + ' .js-plotly-plot');
  const xa = gd._fullLayout.xaxis, ya = gd._fullLayout.yaxis;
  const svg = gd.querySelector('.main-svg').getBoundingClientRect();
  return {x: svg.left + xa._offset + xa._length / 2, y: svg.top + ya._offset + ya._length / 2};
}
"""


def hover_problems(pg) -> list[str]:
    """The acceleration plot hovered at its middle with the mouse: the hover names time
    and each quantity with its unit ("t = 1.718 s", "ẋ₂ = … m/s²"), never a bare number."""
    pg.locator("#" + ids.GRAPH_ACCEL).scroll_into_view_if_needed()
    at = pg.evaluate(_HOVER_AT_JS, ids.GRAPH_ACCEL)
    pg.mouse.move(at["x"] - 20, at["y"])
    pg.mouse.move(at["x"], at["y"], steps=4)
    hover = pg.locator(f"#{ids.GRAPH_ACCEL} .hoverlayer")
    try:
        pg.wait_for_function("(el) => el.textContent.includes('m/s²')",
                             arg=hover.element_handle())
    except PlaywrightTimeout:       # reported below, with what the hover shows
        pass
    lines = [t.strip() for t in hover.locator("text").all_text_contents() if t.strip()]
    pg.mouse.move(0, 0)
    problems = []
    if not re.fullmatch(r"t = \d+(\.\d+)? s", lines[0] if lines else ""):
        problems.append(f"the hover's head is {lines[:1]}, not 't = … s'")
    if not any(re.match(r"ẋ₂ = −?-?\d.* m/s²$", t) for t in lines):
        problems.append(f"the hover names no ẋ₂ in m/s²: {lines}")
    if any(re.fullmatch(r"−?-?[\d.]+", t) for t in lines):
        problems.append(f"the hover shows a bare number: {lines}")
    return problems


@pytest.mark.parametrize(("width", "height", "lang"), SCREENS)
def test_every_tab_fits_the_screen_reads_whole_and_meets_wcag_aa(
        browser, live_server, width, height, lang):
    problems, seen = [], []
    with axe_screen(browser, width, height) as pg:
        pg.goto(f"{live_server}/{LINK}&lang={lang}")
        wait_for_view(pg, "live")
        wait_for_drawn(pg, GRAPHS, min_x=10)
        assert pg.evaluate("document.documentElement.lang") == lang
        if width >= 1000:       # a desk or a projector: the first screen shows a plot
            locus = pg.locator("#" + ids.graph_box(ids.GRAPH_LOCUS)).bounding_box()
            if locus["y"] + 300 > height:
                problems.append(f"the first screen shows no plot: the locus starts at "
                                f"{locus['y']:.0f} px of {height}")
        if pg.locator("#errata-list li").first.is_hidden():
            pg.locator("#errata summary").click()           # the errata open too
        # the paper's figures in presentation mode too: on a projector, and on a phone
        # (a teacher's link opened there)
        tabs = ("live", "paper", "equations", "design", "present",
                *(("present-paper",) if width >= 1000 or lang == "en" else ()))
        for tab in tabs:
            if tab == "present":
                show_view(pg, "live")
                pg.locator("#" + ids.PRESENT_BUTTON).click()
                pg.wait_for_function("(id) => document.getElementById(id)"
                                     ".classList.contains('present')", arg=ids.PAGE)
                # the server's restyle drawn: every graph's ticks in the projector's type
                pg.wait_for_function(
                    "(ids) => ids.every((id) => { const t = document.querySelector("
                    "'#' + id + ' .xtick text'); return t && parseFloat("
                    "getComputedStyle(t).fontSize) >= 16; })", arg=list(GRAPHS))
                wait_for_drawn(pg, GRAPHS, min_x=10)
            elif tab == "present-paper":
                show_view(pg, "paper")
                pg.wait_for_function(          # the paper's figures restyled
                    "() => Array.from(document.querySelectorAll('.paper .xtick text'))"
                    ".every((t) => parseFloat(getComputedStyle(t).fontSize) >= 16)")
                wait_for_idle(pg)
            elif tab != "live":
                show_view(pg, tab)
                wait_for_drawn(pg, TAB_GRAPHS[tab]) if TAB_GRAPHS[tab] else wait_for_idle(pg)
            found, texts = check_tab(pg, tab, width, tab in AXE_ON[width, lang])
            problems += [f"{tab}: {p}" for p in found]
            seen += texts
            if tab == "live" and width >= 1000:        # a mouse: the hover says what it shows
                problems += [f"hover: {p}" for p in hover_problems(pg)]
        assert_console_clean(pg)
    assert not problems, f"{width}×{height} ({lang}):\n" + "\n".join(problems)
    # the b/a notation was read: the readouts, the slider, the legends and titles
    assert sum(1 for t in seen for _ in ba_tokens(t)) >= 10
    if lang == "en":      # the Design tab's units, as written
        joined = " ".join(seen)
        assert "|ẋ₂/f|" in joined and "m/s¹·⁷⁵" in joined

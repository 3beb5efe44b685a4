"""Presentation mode on the projector and the phone layout, in headless Chromium.

Projector: at 1024×768 and 1280×720 the b/a slider and the three live plots are on one
screen without scrolling, in large type; `present=1` in the link opens it, the button
turns it on and off and the link follows. Phone (390×844; every tab's width:
test_browser_tabs.py): the b/a slider stays on screen while each plot is in view, a swipe
over a plot scrolls the page and leaves its axes alone, and every touch target is ≥ 24×24
px.
"""

from __future__ import annotations

import contextlib

import pytest
from playwright.sync_api import expect

from suspdash.ui import ids
from tests.browser import (
    _PENDING_JS,
    TIMEOUT_MS,
    assert_console_clean,
    fingerprint,
    recorded_page,
    search,
    show_view,
    slider_thumb,
    wait_for_first_render,
    wait_for_idle,
    wait_for_plots_change,
    wait_for_search,
    wait_for_search_change,
    wait_for_view,
)

pytestmark = [pytest.mark.browser]

LINK = "?zeta=0.3&m=300&fn=1&ba=1e5&fin=2&Z=29.42"
GRAPHS = (ids.GRAPH_LOCUS, ids.GRAPH_KAPPA, ids.GRAPH_ACCEL)
VIEWS = ("live", "paper", "equations", "design")


@contextlib.contextmanager
def screen(browser, width: int, height: int, touch: bool = False):
    """A page of its own size (and touch screen), its console recorded."""
    context = browser.new_context(viewport={"width": width, "height": height},
                                  has_touch=touch, is_mobile=touch)
    context.set_default_timeout(TIMEOUT_MS)
    context.add_init_script(_PENDING_JS)
    try:
        with recorded_page(context) as pg:
            yield pg
    finally:
        context.close()


def open_view(pg, url: str, view: str) -> None:
    """Load ``url`` and wait until the tab ``view`` is drawn and no callback is in flight."""
    pg.goto(url)
    wait_for_view(pg, view)


def box(pg, selector: str) -> dict:
    """The element's box in the viewport (CSS px)."""
    return pg.evaluate("(s) => { const r = document.querySelector(s).getBoundingClientRect();"
                       " return {x: r.left, y: r.top, r: r.right, b: r.bottom,"
                       " w: r.width, h: r.height}; }", selector)


def inside(b: dict, width: int, height: int) -> bool:
    return b["x"] >= 0 and b["y"] >= 0 and b["r"] <= width + 0.5 and b["b"] <= height + 0.5


def font_sizes(pg, graph: str, selector: str) -> list[float]:
    return pg.evaluate("([g, s]) => Array.from(document.querySelectorAll(`#${g} ${s}`))"
                       ".map(e => parseFloat(getComputedStyle(e).fontSize))", [graph, selector])


# Both projector screens and both languages, each once: the narrower screen with the
# wider (CJK) header and labels, the shorter screen with the English ones.
@pytest.mark.parametrize(("width", "height", "lang"), [(1024, 768, "ja"), (1280, 720, "en")])
def test_presentation_mode_puts_the_slider_and_the_plots_on_one_screen(
        browser, live_server, width, height, lang):
    with screen(browser, width, height) as pg:
        pg.goto(f"{live_server}/{LINK}&lang={lang}&present=1")
        wait_for_first_render(pg)
        wait_for_idle(pg)
        assert "present" in pg.get_attribute("#" + ids.PAGE, "class").split()
        assert pg.evaluate("window.scrollY") == 0
        for sel in [f"#{ids.SLIDER_BA} [role=slider]", *(f"#{g}" for g in GRAPHS)]:
            b = box(pg, sel)
            assert inside(b, width, height), (sel, b)
        for g in GRAPHS:
            ticks = font_sizes(pg, g, ".xtick text, .ytick text")
            assert ticks and min(ticks) >= 16, (g, ticks)
            titles = font_sizes(pg, g, ".gtitle")
            assert titles and min(titles) >= 20, (g, titles)
            keys = font_sizes(pg, g, ".gtitle-subtitle")       # the locus' colour key
            assert min(keys, default=16) >= 16, (g, keys)
        # the b/a slider's tick labels: large, and as dark past the thumb as before it
        marks = pg.evaluate("Array.from(document.querySelectorAll('#slider-ba "
                            ".dash-slider-mark'), (e) => [e.textContent.trim(), "
                            "getComputedStyle(e).fontSize, getComputedStyle(e).color])")
        shown = [m for m in marks if m[0]]
        assert len(shown) == 6 and all(float(m[1][:-2]) >= 16 for m in shown), shown
        assert len({m[2] for m in shown}) == 1, shown
        # the other parameters: one tap away, and closed again
        more, zeta = pg.locator("#" + ids.MORE_CONTROLS), pg.locator("#" + ids.SLIDER_ZETA)
        expect(zeta).to_be_hidden()
        more.click()
        expect(zeta).to_be_visible()
        expect(more).to_have_attribute("aria-expanded", "true")
        more.click()
        expect(zeta).to_be_hidden()
        more.click()                                   # and by Esc, the focus back
        expect(zeta).to_be_visible()
        pg.keyboard.press("Escape")
        expect(zeta).to_be_hidden()
        expect(more).to_be_focused()
        more.click()                                   # and by a click outside them
        expect(zeta).to_be_visible()
        pg.locator("#" + ids.GRAPH_ACCEL).click(position={"x": 20, "y": 20})
        expect(zeta).to_be_hidden()
        expect(more).to_have_attribute("aria-expanded", "false")
        assert_console_clean(pg)


def test_the_button_turns_presentation_mode_on_and_off_and_the_link_keeps_it(
        browser, live_server):
    with screen(browser, 1024, 768) as pg:
        pg.goto(f"{live_server}/{LINK}")
        wait_for_first_render(pg)
        button = pg.locator("#" + ids.PRESENT_BUTTON)
        assert button.get_attribute("aria-pressed") == "false"
        button.click()
        wait_for_search(pg, LINK + "&present=1")
        wait_for_idle(pg)
        assert "present" in pg.get_attribute("#" + ids.PAGE, "class").split()
        assert button.get_attribute("aria-pressed") == "true"
        large = font_sizes(pg, ids.GRAPH_ACCEL, ".xtick text")
        assert min(large) >= 16
        button.click()
        wait_for_search(pg, LINK)
        wait_for_idle(pg)
        assert "present" not in pg.get_attribute("#" + ids.PAGE, "class").split()
        assert max(font_sizes(pg, ids.GRAPH_ACCEL, ".xtick text")) < min(large)
        assert_console_clean(pg)


def test_on_a_phone_the_ba_slider_stays_on_screen_beside_each_plot(browser, live_server):
    with screen(browser, 390, 844, touch=True) as pg:
        pg.goto(f"{live_server}/{LINK}")
        wait_for_first_render(pg)
        for g in GRAPHS:
            pg.locator("#" + g).scroll_into_view_if_needed()
            graph, thumb = box(pg, "#" + g), box(pg, f"#{ids.SLIDER_BA} [role=slider]")
            assert inside(thumb, 390, 844), (g, thumb)
            visible = min(graph["b"], thumb["y"]) - max(graph["y"], 0)
            assert visible >= 0.5 * graph["h"], (g, graph, thumb)   # the plot is in view
        # and it works there: a key press moves b/a, the link follows
        pg.locator(f"#{ids.SLIDER_BA} [role=slider]").press("ArrowRight")
        moved = wait_for_search_change(pg, LINK)
        assert "ba=1.25893e5" in moved
        wait_for_idle(pg)
        # every other parameter: in a sheet over the lower half, the plot in view above it
        more, sheet = pg.locator("#" + ids.MORE_CONTROLS_BAR), pg.locator("#" + ids.CONTROLS)
        zeta = slider_thumb(pg, ids.SLIDER_ZETA)
        pg.evaluate("(id) => document.getElementById(id).scrollIntoView({block: 'start'})",
                    ids.graph_box(ids.GRAPH_ACCEL))
        more.tap()
        expect(more).to_have_attribute("aria-expanded", "true")
        expect(zeta).to_be_visible()
        zeta.scroll_into_view_if_needed()
        top, graph = box(pg, "#" + ids.CONTROLS)["y"], box(pg, "#" + ids.graph_box(ids.GRAPH_ACCEL))
        thumb, bar = box(pg, f"#{ids.SLIDER_ZETA} [role=slider]"), box(pg, "#" + ids.BA_CONTROL)
        assert top <= thumb["y"] and thumb["b"] <= bar["y"], (top, thumb, bar)
        assert min(graph["b"], top) - max(graph["y"], 0) >= 300, (graph, top)
        before = fingerprint(pg, (ids.GRAPH_ACCEL,))
        zeta.press("ArrowRight")                       # ζ moves the plot in view
        wait_for_search_change(pg, moved)
        wait_for_plots_change(pg, before, (ids.GRAPH_ACCEL,))
        expect(more).to_have_attribute("aria-expanded", "true")
        pg.keyboard.press("Escape")                    # closed by Esc, the focus back
        expect(more).to_have_attribute("aria-expanded", "false")
        expect(more).to_be_focused()
        assert "expanded" not in (sheet.get_attribute("class") or "")
        more.tap()
        expect(more).to_have_attribute("aria-expanded", "true")
        pg.touchscreen.tap(195, 40)                    # closed by a tap on the plot above
        expect(more).to_have_attribute("aria-expanded", "false")
        assert_console_clean(pg)
        # a teacher's presentation link on the phone: the header two short lines, the
        # locus on the first half of the screen
        with recorded_page(pg.context) as shown:
            shown.goto(f"{live_server}/{LINK}&present=1")
            wait_for_first_render(shown)
            wait_for_idle(shown)
            header, locus = box(shown, ".header"), box(shown, "#" + ids.GRAPH_LOCUS)
            assert header["h"] <= 90, header
            assert locus["y"] < 844 / 2, locus
            assert_console_clean(shown)


def test_a_swipe_over_a_plot_scrolls_the_page_and_leaves_its_axes(browser, live_server):
    with screen(browser, 390, 844, touch=True) as pg:
        pg.goto(f"{live_server}/{LINK}")
        wait_for_first_render(pg)
        wait_for_idle(pg)
        gd = f"#{ids.GRAPH_KAPPA} .js-plotly-plot"
        pg.locator(gd).scroll_into_view_if_needed()
        ranges = ("(s) => { const l = document.querySelector(s)._fullLayout;"
                  " return [l.xaxis.range.slice(), l.yaxis.range.slice()]; }")
        before, y0 = pg.evaluate(ranges, gd), pg.evaluate("window.scrollY")
        b = box(pg, gd)
        x, y = b["x"] + b["w"] / 2, b["y"] + b["h"] * 0.7
        cdp = pg.context.new_cdp_session(pg)
        cdp.send("Input.dispatchTouchEvent", {"type": "touchStart",
                                              "touchPoints": [{"x": x, "y": y}]})
        for i in range(1, 11):
            cdp.send("Input.dispatchTouchEvent", {"type": "touchMove",
                                                  "touchPoints": [{"x": x, "y": y - 20 * i}]})
        cdp.send("Input.dispatchTouchEvent", {"type": "touchEnd", "touchPoints": []})
        pg.wait_for_function("(y0) => window.scrollY > y0 + 100", arg=y0)
        wait_for_idle(pg)       # frames after the swipe: any reaction of the plot is drawn
        assert pg.evaluate(ranges, gd) == before
        assert_console_clean(pg)


TARGETS = ("[role=slider], input[type=checkbox], input[type=radio], button, "
           "input[type=number], input[type=text], a[href], .tab")


def test_on_a_phone_every_touch_target_is_at_least_24_px(browser, live_server):
    with screen(browser, 390, 844, touch=True) as pg:
        open_view(pg, f"{live_server}/{LINK}", "live")
        for view in ("live", "design"):      # the live controls, then the Design tab's
            if view != "live":
                show_view(pg, view)
            small = pg.evaluate("(s) => Array.from(document.querySelectorAll(s))"
                                ".filter(e => e.offsetParent !== null || "
                                "getComputedStyle(e).position === 'fixed')"
                                ".map(e => [e.id || e.className || e.tagName, "
                                "e.getBoundingClientRect().width, "
                                "e.getBoundingClientRect().height])"
                                ".filter(([, w, h]) => w > 0 && (w < 24 || h < 24))", TARGETS)
            assert not small, (view, small)
        assert search(pg).startswith(LINK)
        assert_console_clean(pg)


_TOOLBAR_JS = """(g) => { const gd = document.querySelector('#' + g + ' .js-plotly-plot');
  const m = gd.querySelector('.modebar'), t = gd.querySelector('.gtitle');
  const a = m.getBoundingClientRect(), b = t.getBoundingClientRect();
  return a.width > 0 && a.left < b.right && b.left < a.right && a.top < b.bottom
    && b.top < a.bottom; }"""


TOOLBAR_GRAPHS = {"live": GRAPHS, "paper": ("graph-paper-3-3", "graph-paper-4-2"),
                  "design": ("graph-design-frequency",)}


# Both desktop layouts (the phone hides the toolbar); each tab in turn on one page.
@pytest.mark.parametrize(("width", "height"), [(1280, 720), (1024, 768)])
def test_the_plot_toolbar_never_covers_a_title(browser, live_server, width, height):
    with screen(browser, width, height) as pg:
        open_view(pg, f"{live_server}/{LINK}", "live")
        for view, graphs in TOOLBAR_GRAPHS.items():
            if view != "live":
                show_view(pg, view)
            for g in graphs:
                pg.locator(f"#{g} .gtitle").wait_for()
                pg.locator("#" + g).hover()                    # the toolbar shows on hover
                pg.locator(f"#{g} .modebar").wait_for()
                assert not pg.evaluate(_TOOLBAR_JS, g), (view, g)
        assert_console_clean(pg)

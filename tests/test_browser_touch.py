"""Touch drags of the b/a slider on a phone (390×844, Chromium's touch events by CDP).

When the finger lifts, the slider's thumb (its aria value), the b/a box and label, the
link and every plot show one b/a, the core's, and the thumb's tooltip is gone (it would
cover ▶ Play): on the b/a family's path
(drawn in the browser) and on the server's (ζ = 0, where no family is sent).
"""

from __future__ import annotations

import pytest
from playwright.sync_api import expect

from suspdash.ui import ids
from suspdash.ui.format import fmt
from suspdash.ui.urlstate import parse_query
from tests.browser import (
    assert_console_clean,
    clocked_page,
    open_app,
    search,
    slider_thumb,
    slider_value,
    wait_for_idle,
)
from tests.test_browser import check_all, url_params

pytestmark = [pytest.mark.browser]

PHONE = {"width": 390, "height": 844}
MOVES, MOVE_MS = 12, 40

# the link's b/a and the thumb's exponent agree (the link has 6 significant digits)
_AGREE_JS = """
() => {
  const t = document.querySelector('#slider-ba [role=slider]');
  const q = new URLSearchParams(location.search).get('ba');
  return !!t && !!q && Math.abs(Math.log10(+q) - +t.getAttribute('aria-valuenow')) < 1e-5;
}
"""


# What a tap at the middle of the element lands on is the element.
_TAPPED_JS = """
(id) => { const r = document.getElementById(id).getBoundingClientRect();
  const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
  return !!hit && !!hit.closest('#' + id); }
"""


def touch_drag(pg, cdp, decades_per_move: float) -> None:
    """A finger on the b/a thumb, MOVES moves MOVE_MS apart (the page's clock run on
    between them), then lifted."""
    track = pg.locator("#" + ids.SLIDER_BA).bounding_box()
    box = slider_thumb(pg, ids.SLIDER_BA).bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    px_per_decade = track["width"] / 10.0
    cdp.send("Input.dispatchTouchEvent", {"type": "touchStart", "touchPoints": [{"x": x, "y": y}]})
    for _ in range(MOVES):
        x = min(max(track["x"] + 1, x + decades_per_move * px_per_decade),
                track["x"] + track["width"] - 1)
        cdp.send("Input.dispatchTouchEvent",
                 {"type": "touchMove", "touchPoints": [{"x": x, "y": y}]})
        pg.clock.run_for(MOVE_MS)
    cdp.send("Input.dispatchTouchEvent", {"type": "touchEnd", "touchPoints": []})


# Six drags where a class drags (the family's path: each direction with each of the three
# lengths), four on the server's: its drags differ from the family's only in who draws
# each move.
@pytest.mark.parametrize(("link", "drags"), [("?zeta=0.3&m=300&fn=1&ba=1e5&fin=2&Z=29.42", 6),
                                             ("?zeta=0&m=300&fn=1&ba=1e5&fin=2&Z=29.42", 4)],
                         ids=["family", "server"])
def test_a_touch_drag_ends_with_everything_on_one_ba(browser, live_server, link, drags):
    with clocked_page(browser, PHONE, has_touch=True, is_mobile=True) as page:
        open_app(page, live_server, link)
        page.clock.run_for(1000)          # the page at rest: the family asked for
        wait_for_idle(page)
        cdp = page.context.new_cdp_session(page)
        for drag in range(drags):
            # alternately up and down, by a step that is no whole number of slider steps
            touch_drag(page, cdp, (0.26 if drag % 2 == 0 else -0.22) * (1 + drag % 3))
            page.clock.run_for(500)
            page.wait_for_function(_AGREE_JS)
            wait_for_idle(page)
            query = search(page)
            params = url_params(query)
            x = slider_value(page, ids.SLIDER_BA)
            assert params["ba"] == pytest.approx(10 ** x, rel=1e-5), (drag, query)
            box = page.locator("#" + ids.BOXES["ba"]).input_value()
            assert parse_query(f"?ba={box}")[0]["ba"] == params["ba"], (drag, box)
            label = page.locator("#" + ids.BA_VALUE).inner_text()
            assert fmt(params["ba"]) in label, (drag, label)
            # the finger lifted, the tooltip is gone: nothing covers ▶ Play below the thumb
            tooltip = page.locator("#" + ids.SLIDER_BA + " .dash-slider-tooltip")
            expect(tooltip).to_be_hidden()
            assert tooltip.first.text_content().startswith(fmt(params["ba"])), drag
            assert page.evaluate(_TAPPED_JS, ids.SWEEP_BUTTON), drag
            check_all(page, params)
        assert_console_clean(page)

"""b/a steps drawn in the browser from the b/a family, in a real headless Chromium.

Once the family of the state shown has come (after a settled step), a b/a key press
sends no callback request and nothing else reaches the server, and what is drawn after
it is what ``suspdash`` computes for that b/a; a ζ step goes to the server and brings
the family of the new state; a b/a typed between the slider's positions is the
server's.
"""

from __future__ import annotations

import json

import pytest

from suspdash.ui import ids
from tests.browser import assert_console_clean, open_app, search, wait_for_idle
from tests.test_browser import check_all, press, url_params

pytestmark = [pytest.mark.browser]


def record(pg) -> list[dict]:
    """Every callback request from now on: its callback's first output and status."""
    calls: list[dict] = []

    def answered(response):
        if "/_dash-update-component" in response.request.url:
            output = json.loads(response.request.post_data or "{}").get("output", "")
            calls.append({"output": output.strip(".").split(".")[0], "status": response.status})
    pg.on("response", answered)
    return calls


def from_the_server(pg) -> list[str]:
    """The URL of every response from now on that the server sent (the browser's cache
    answers the rest), read by CDP: Playwright's own events count cache hits too."""
    sent: list[str] = []
    cdp = pg.context.new_cdp_session(pg)
    cdp.send("Network.enable")

    def received(event):
        r = event["response"]
        if not (r.get("fromDiskCache") or r.get("fromPrefetchCache")
                or r.get("fromServiceWorker")):
            sent.append(r["url"])
    cdp.on("Network.responseReceived", received)
    return sent


def family_came(calls: list[dict]) -> bool:
    return any(c["output"] == ids.FAMILY and c["status"] == 200 for c in calls)


def wait_for_family(pg, calls: list[dict], timeout_s: float = 15.0) -> None:
    """Until the family asked for by the last settled step has come (the browser asks
    for it once the state has stayed a moment) and nothing is in flight."""
    # (Playwright hands events over only during its own calls: none is missed between
    # the look at the recorded calls and the wait)
    if not family_came(calls):
        pg.wait_for_event("response", timeout=timeout_s * 1000, predicate=lambda r: (
            "/_dash-update-component" in r.url and r.status == 200
            and json.loads(r.request.post_data or "{}").get("output", "").startswith(ids.FAMILY)))
    wait_for_idle(pg)
    assert family_came(calls), calls


def test_ba_key_presses_are_drawn_from_the_family(page, live_server):
    calls, sent = record(page), from_the_server(page)
    open_app(page, live_server, "?zeta=0.3&m=300&fn=1&ba=1e5&fin=2&Z=29.42")
    wait_for_family(page, calls)
    calls.clear()
    sent.clear()
    for key in ("ArrowRight",) * 3 + ("ArrowLeft",) * 2:
        query = press(page, ids.SLIDER_BA, key)
        check_all(page, url_params(query))
    wait_for_idle(page)
    assert calls == [], f"b/a key presses sent callback requests: {calls}"
    # nor anything else: the link changes at each step, and the favicon the browser asks
    # for again then comes from its cache
    assert sent == [], f"b/a key presses reached the server: {sent}"

    query = press(page, ids.SLIDER_ZETA)          # ζ: the server's, and a new family
    check_all(page, url_params(query))
    wait_for_family(page, calls)
    calls.clear()
    for _ in range(2):
        query = press(page, ids.SLIDER_BA)
        check_all(page, url_params(query))
    wait_for_idle(page)
    assert calls == [], f"b/a key presses after a ζ step sent requests: {calls}"
    assert_console_clean(page)


def test_a_typed_ba_between_positions_is_the_servers(page, live_server):
    calls = record(page)
    open_app(page, live_server)
    wait_for_family(page, calls)
    calls.clear()
    box, before = page.locator("#" + ids.BOXES["ba"]), search(page)
    box.fill("3.62e6")
    box.press("Enter")
    page.wait_for_function("(q) => window.location.search !== q", arg=before)
    wait_for_idle(page)
    p = url_params(search(page))
    assert p["ba"] == 3.62e6
    assert any(c["output"] == ids.GRAPH_LOCUS and c["status"] == 200 for c in calls), calls
    check_all(page, p)
    calls.clear()
    query = press(page, ids.SLIDER_BA)        # from off the positions onto one
    check_all(page, url_params(query))
    assert_console_clean(page)


def test_a_state_without_positions_steps_on_the_server(page, live_server):
    """Undamped (ζ = 0), the waveforms need more samples than a family may send: b/a
    key presses go to the server, and are drawn as the core computes them."""
    calls = record(page)
    open_app(page, live_server, "?zeta=0&m=300&fn=1&ba=1e5&fin=2&Z=29.42")
    wait_for_family(page, calls)
    calls.clear()
    query = press(page, ids.SLIDER_BA)
    check_all(page, url_params(query))
    wait_for_idle(page)
    assert any(c["output"] == ids.GRAPH_LOCUS and c["status"] == 200 for c in calls), calls
    assert_console_clean(page)

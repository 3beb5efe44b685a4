"""The dashboard in a real headless Chromium: what is plotted is what the core computes.

Every test opens its own page on the session's server, drives it as a
person would (links, keyboard, mouse, buttons, Back) and compares the
decoded plot data (``gd._fullData``) and the readouts with ``suspdash``
called directly. Each ends by asserting the browser console stayed clean.
"""

from __future__ import annotations

import contextlib
import gc
import json
import math
import warnings
from urllib.parse import parse_qs

import numpy as np
import pytest
from playwright.sync_api import Error as PlaywrightError
from playwright.sync_api import TimeoutError as PlaywrightTimeout
from playwright.sync_api import expect

import suspdash as sd
from suspdash.ui import ids
from suspdash.ui.export import _component_html
from suspdash.ui.format import fmt
from suspdash.ui.readouts import readouts
from suspdash.ui.results import Bundle
from suspdash.ui.urlstate import PRESETS, defaults, encode_query, parse_query
from tests.browser import (
    GRAPHS,
    SETTLE_MS,
    assert_close,
    assert_close_at_x,
    assert_console_clean,
    clocked_page,
    current_marks,
    fingerprint,
    open_app,
    readout_cells,
    readouts_html,
    rejected_lines,
    search,
    slider_thumb,
    slider_value,
    text,
    traces,
    wait_for_first_render,
    wait_for_idle,
    wait_for_plots_change,
    wait_for_search,
    wait_for_search_change,
    wait_for_text_change,
)

pytestmark = [pytest.mark.browser]

SWEEP_BA = np.logspace(0.0, 10.0, 400)   # the locus and κ sweep: the b/a slider's range
LINK = "?zeta=0.5&m=400&fn=1.5&ba=1e6&fin=3&Z=10"
LINK_PARAMS = {"zeta": 0.5, "m": 400.0, "f_n": 1.5, "ba": 1e6, "f_in": 3.0, "Z": 10.0}
TITLE = "suspdash: LQ optimal suspension regulator"


# ------------------------------------------------------------------- the core, called directly

def suspension(p: dict) -> sd.Suspension:
    return sd.Suspension(p["m"], p["f_n"], p["zeta"])


def url_params(query: str) -> dict:
    """The parameters a query string holds (it must be complete and valid)."""
    values, messages = parse_query(query)
    assert not messages, f"the app wrote an invalid link {query!r}: {messages}"
    return values


def check_locus(pg, p: dict) -> None:
    s = suspension(p)
    sweep = sd.regulate(s, SWEEP_BA)
    tr = traces(pg, "graph-locus")
    for i in (0, 1):
        assert_close(tr[i].x, sweep.poles[:, i].real, f"locus branch {i + 1}, Re λ")
        assert_close(tr[i].y, sweep.poles[:, i].imag, f"locus branch {i + 1}, Im λ")
    eig = np.linalg.eigvals(s.A)
    passive = tr[2].x + 1j * tr[2].y
    assert_close(np.sort_complex(passive).view(float), np.sort_complex(eig).view(float),
                 "passive poles (eigenvalues of A)")
    x, y = current_marks(pg, "graph-locus")
    if p["ba"] > 0:
        poles = sd.regulate(s, p["ba"]).poles
        current = x + 1j * y
        assert_close(np.sort_complex(current).view(float), np.sort_complex(poles).view(float),
                     "current-b/a poles")
    else:
        assert x.size == 0, "regulator off, yet a current-b/a pole is drawn"


def check_kappa(pg, p: dict) -> None:
    s = suspension(p)
    sweep = sd.regulate(s, SWEEP_BA)
    tr = traces(pg, "graph-kappa")
    assert_close(tr[0].x, SWEEP_BA, "κ₁ b/a axis")
    assert_close(tr[0].y, sweep.kappa1, "κ₁ over b/a")
    if p["zeta"] > 0:
        assert_close(tr[1].x, SWEEP_BA, "κ₂ b/a axis")
        assert_close(tr[1].y, sweep.kappa2, "κ₂ over b/a")
    x, y = current_marks(pg, "graph-kappa")
    if p["ba"] > 0:
        reg = sd.regulate(s, p["ba"])
        kappas = [float(k) for k in (reg.kappa1, reg.kappa2) if math.isfinite(k)]  # ζ = 0
        assert_close(x, [p["ba"]] * len(kappas), "κ markers, b/a")
        assert_close(y, kappas, "κ markers, κ₁ and κ₂")
    else:
        assert x.size == 0, "regulator off, yet κ markers are drawn"


def assert_drawn_from(x, grid, what: str) -> None:
    """The drawn times are samples of the core's grid, its first and its last among
    them (which samples: the server's display rule, or the b/a family's)."""
    g32 = grid.astype(np.float32).astype(float)
    pos = np.searchsorted(g32, x)
    assert np.all(pos < g32.size) and np.array_equal(g32[pos], x), f"{what}: not grid samples"
    assert pos[0] == 0 and pos[-1] == grid.size - 1 and np.all(np.diff(pos) > 0), what


def check_accel(pg, p: dict) -> None:
    s = suspension(p)
    ba, f_in, Z = p["ba"], p["f_in"], p["Z"]
    unc, ctrl, force = traces(pg, "graph-accel")
    grid = sd.response_grid(sd.regulate(s, SWEEP_BA), f_in)
    assert_drawn_from(ctrl.x, grid, "time grid of the controlled trace")
    assert_close(unc.x, ctrl.x, "time grid of the uncontrolled trace")
    assert_close_at_x(ctrl, lambda t: sd.half_sine_response(s, ba, f_in, Z, t).acceleration,
                      f"controlled acceleration (b/a = {ba:g})")
    assert_close_at_x(unc, lambda t: sd.half_sine_response(s, 0.0, f_in, Z, t).acceleration,
                      "uncontrolled acceleration (b/a = 0)")
    assert_close_at_x(force, lambda t: sd.half_sine_force(t, f_in, Z), "axle force")
    if ba == 0:
        np.testing.assert_array_equal(ctrl.y, unc.y, "b/a = 0: controlled ≠ uncontrolled")


def check_readouts(pg, p: dict) -> None:
    s = suspension(p)
    reg = sd.regulate(s, p["ba"])
    crit = sd.critical_ba(s)
    t = sd.response_grid(sd.regulate(s, SWEEP_BA), p["f_in"])
    mc = sd.response_metrics(sd.half_sine_response(s, p["ba"], p["f_in"], p["Z"], t))
    mu = sd.response_metrics(sd.half_sine_response(s, 0.0, p["f_in"], p["Z"], t), ba=p["ba"])
    rows = {label.split(" ")[0]: cells for label, cells in readout_cells(pg).items()}
    expected = {
        "b/a": fmt(p["ba"]) if p["ba"] > 0 else "0 (regulator off)",
        "k₁": fmt(float(reg.k1)), "k₂": fmt(float(reg.k2)),
        "κ₁": fmt(float(reg.kappa1)), "κ₂": fmt(float(reg.kappa2)),
        "f_q": fmt(float(reg.f_q)), "ζ_q": fmt(float(reg.zeta_q)), "f_dq": fmt(float(reg.f_dq)),
    }
    if math.isfinite(crit) and crit > 0:
        expected["critical"] = fmt(crit)
    for key, value in expected.items():
        assert rows[key][0] == value, f"readout {key}: {rows[key][0]!r}, core gives {value!r}"
    cells = readout_cells(pg)
    assert cells["peak |ẋ₂|"][:2] == [fmt(mc.peak_acceleration), fmt(mu.peak_acceleration)]
    # the tables drawn in the page are the elements the report writes, text for text
    assert readouts_html(pg) == _component_html(readouts(Bundle.of(p).live, "en"))
    assert cells["stroke, peak |x₁|"][:2] == [fmt(1e3 * mc.peak_stroke),
                                              fmt(1e3 * mu.peak_stroke)]


def check_all(pg, p: dict) -> None:
    """Every plot and the readouts agree with the core for parameters ``p``."""
    check_locus(pg, p)
    check_kappa(pg, p)
    check_accel(pg, p)
    check_readouts(pg, p)


def press(pg, slider_id: str, key: str = "ArrowRight") -> str:
    """Focus a slider's thumb, press a key, wait for the URL to follow; the new query."""
    before_query, before_plots = search(pg), fingerprint(pg)
    thumb = slider_thumb(pg, slider_id)
    thumb.focus()
    pg.keyboard.press(key)
    query = wait_for_search_change(pg, before_query)
    wait_for_plots_change(pg, before_plots, graphs=("graph-accel",))
    return query


def open_defaults(pg, base: str) -> None:
    open_app(pg, base)
    wait_for_search(pg, encode_query(defaults()))   # the first load completes the link


# --------------------------------------------------------------------------------- a. a link

def test_link_plots_the_core(page, live_server):
    open_app(page, live_server, LINK)
    assert search(page) == LINK   # a complete valid link is left alone
    check_all(page, LINK_PARAMS)
    assert text(page, "#message") == ""
    assert_console_clean(page)


def test_first_render_survives_the_sliders_drag_value_sync(page, live_server):
    """On load every slider copies value into drag_value, which fires the callback again
    (it answers PreventUpdate) while the first render may still be on its way; Dash drops
    a superseded response. Hold the first response until the second request is out, as a
    slow network or a busy server does, and the page must still render."""
    held, released = [], []

    def hold(route):
        (route.continue_() if released else held.append(route))

    page.route("**/_dash-update-component*", hold)
    page.goto(live_server + "/" + LINK)
    # until the second request is out (the sliders mount and sync on their own), or 10 s;
    # none is answered before (a request the handler has not seen yet is held too)
    with contextlib.suppress(PlaywrightTimeout):
        page.wait_for_function("() => window.__pending >= 2", timeout=10_000)
    assert page.evaluate("window.__pending") >= 1, "the page sent no callback request"
    released.append(True)
    for route in held:
        route.continue_()
    wait_for_first_render(page)
    wait_for_search(page, LINK)
    check_all(page, LINK_PARAMS)
    assert_console_clean(page)


def test_compressed_static_assets_close_their_files():
    """What Chromium asks for: /assets/* compressed (zstd). The served file must be closed."""
    from app import app

    client = app.server.test_client()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", ResourceWarning)
        for asset in ("style.css", "dcc_functions.js"):
            response = client.get(f"/assets/{asset}",
                                  headers={"Accept-Encoding": "gzip, deflate, br, zstd"})
            assert response.status_code == 200
            response.get_data()
            response.close()
            del response
        gc.collect()
    leaks = [str(w.message) for w in caught if issubclass(w.category, ResourceWarning)]
    assert not leaks, leaks


# ------------------------------------------------------------------------------ b. keyboard

def test_ba_slider_keyboard_moves_the_current_point(page, live_server):
    open_defaults(page, live_server)
    locus0, kappa0, accel0 = (traces(page, g) for g in GRAPHS)
    before, readouts0 = fingerprint(page), text(page, "#readout-tables")
    query = press(page, "slider-ba")
    wait_for_plots_change(page, before)              # every graph moved
    wait_for_text_change(page, "#readout-tables", readouts0)
    p = url_params(query)
    assert p["ba"] == float(f"{10**5.1:.6g}") == 125893.0      # 6 significant digits
    assert {k: v for k, v in p.items() if k != "ba"} == {
        k: v for k, v in defaults().items() if k != "ba"}
    assert slider_value(page, "slider-ba") == pytest.approx(5.1)
    check_all(page, p)
    locus, kappa, accel = (traces(page, g) for g in GRAPHS)
    for i in (0, 1, 2):   # branches and passive poles stay
        np.testing.assert_array_equal(locus[i].x, locus0[i].x)
    for i in (0, 1):      # κ curves stay
        np.testing.assert_array_equal(kappa[i].y, kappa0[i].y)
    # the passive response stays (drawn on the b/a family's samples: check_all compared
    # both waveforms with the core at the drawn times); the regulated one moved
    assert not np.array_equal(np.interp(accel0[1].x, accel[1].x, accel[1].y), accel0[1].y)
    assert text(page, "#ba-value") == f"= {fmt(p['ba'])} kg²"
    assert_console_clean(page)


def test_zeta_slider_keyboard_moves_the_locus(page, live_server):
    open_defaults(page, live_server)
    locus0 = traces(page, "graph-locus")
    before, readouts0 = fingerprint(page), text(page, "#readout-tables")
    query = press(page, "slider-zeta")
    wait_for_plots_change(page, before)
    wait_for_text_change(page, "#readout-tables", readouts0)
    assert parse_qs(query.lstrip("?"))["zeta"] == ["0.31"]
    p = url_params(query)
    assert slider_value(page, "slider-zeta") == pytest.approx(0.31)
    check_all(page, {**defaults(), "zeta": 0.31})
    locus = traces(page, "graph-locus")
    assert not np.array_equal(locus[0].x, locus0[0].x), "the locus branches did not move"
    assert p == {**defaults(), "zeta": 0.31}
    assert_console_clean(page)


def callback_calls(pg) -> list[dict]:
    """Every callback request from now on, as it is answered: which callback ("live" for
    the one that draws the live plots, "preset" for the presets', else its outputs) and
    the status."""
    calls: list[dict] = []

    def answered(response):
        request = response.request
        if "/_dash-update-component" in request.url:
            output = json.loads(request.post_data or "{}").get("output", "")
            calls.append({"callback": "live" if "graph-locus.figure" in output
                          else "preset" if output.startswith("history-store") else output,
                          "status": response.status})
    pg.on("response", answered)
    return calls


def answered(calls: list[dict], callback: str) -> list[dict]:
    """The calls of ``callback`` that changed the page (200: a 204 changes nothing)."""
    return [c for c in calls if c["callback"] == callback and c["status"] == 200]


def wait_for_answer(pg, calls: list[dict], callback: str) -> None:
    """Until ``callback`` has answered (200) since ``calls`` began, and nothing is in
    flight (Playwright hands events over only during its own calls: none is missed
    between the look at ``calls`` and the wait)."""
    if not answered(calls, callback):
        pg.wait_for_event("response", predicate=lambda r: (
            "/_dash-update-component" in r.url and r.status == 200
            and json.loads(r.request.post_data or "{}").get("output", "") == callback))
    wait_for_idle(pg)


def test_a_key_press_is_one_request_that_draws(page, live_server):
    """A step draws once: a b/a key press is drawn in the browser (no answered request);
    a ζ key press, the toggle it ticks and the box it writes make one answered request of
    the live callback (the controls it moves call it again only to learn that nothing
    changed: 204); a typed value is a step too, and a preset is its link applied, drawn
    once."""
    calls = callback_calls(page)
    open_defaults(page, live_server)
    page.locator("#toggle-control input[type=checkbox]").uncheck()   # the regulator off
    wait_for_search(page, encode_query({**defaults(), "ba": 0.0}))
    # the page is idle once the b/a family has come (asked once the state has stayed)
    wait_for_answer(page, calls, f"{ids.FAMILY}.data")
    calls.clear()
    for _ in range(3):
        press(page, "slider-ba")       # the first one ticks the toggle again
        wait_for_idle(page)
    # drawn in the browser from the b/a family: the toggle it ticks calls the live callback
    # once, which finds the state drawn (204)
    assert answered(calls, "live") == [], calls
    assert all(c["callback"] == "live" and c["status"] == 204 for c in calls), calls
    assert page.locator("#toggle-control input[type=checkbox]").is_checked()
    calls.clear()
    for _ in range(2):
        press(page, "slider-zeta")
        wait_for_idle(page)
    assert answered(calls, "live") == [{"callback": "live", "status": 200}] * 2, calls
    calls.clear()
    box, query = page.locator("#input-m"), search(page)
    box.fill("450")
    box.press("Enter")
    assert url_params(wait_for_search_change(page, query))["m"] == 450
    wait_for_idle(page)
    assert answered(calls, "live") == [{"callback": "live", "status": 200}], calls
    assert slider_value(page, "slider-m") == 450
    calls.clear()
    page.get_by_role("button", name="Fig. 4-6", exact=True).click()
    wait_for_search(page, encode_query(PRESETS["Fig. 4-6"]))
    wait_for_idle(page)
    assert answered(calls, "preset") == [{"callback": "preset", "status": 200}], calls
    assert answered(calls, "live") == [{"callback": "live", "status": 200}], calls
    check_all(page, PRESETS["Fig. 4-6"])
    assert_console_clean(page)


# ---------------------------------------------------------------------------- c. mouse drag

def test_m_slider_mouse_drag(page, live_server):
    open_defaults(page, live_server)
    before, query0 = fingerprint(page), search(page)
    history0 = page.evaluate("history.length")
    box = slider_thumb(page, "slider-m").bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    for dx in range(10, 90, 10):
        page.mouse.move(x + dx, y)
    wait_for_plots_change(page, before, ("graph-kappa",))   # the plots follow the drag...
    assert search(page) == query0                           # ...but the link waits
    page.mouse.up()
    query = wait_for_search_change(page, query0)
    wait_for_plots_change(page, before)
    wait_for_idle(page)
    p = url_params(query)
    assert p["m"] > 400, f"an 80-px drag to the right moved m only to {p['m']}"
    assert {k: v for k, v in p.items() if k != "m"} == {
        k: v for k, v in defaults().items() if k != "m"}
    assert slider_value(page, "slider-m") == p["m"]
    assert page.evaluate("history.length") == history0 + 1   # one entry for the whole drag
    check_all(page, p)
    assert_console_clean(page)


# ------------------------------------------------------------------------------- d. presets

def test_preset_buttons(page, live_server):
    """Each button, in turn (every click changes something), sets its Table 4-1 case."""
    open_app(page, live_server, LINK)
    toggle = page.locator("#toggle-control input[type=checkbox]")
    for name in [*PRESETS, "Defaults"]:
        before = fingerprint(page, ("graph-accel",))
        p = PRESETS.get(name, defaults())
        page.get_by_role("button", name=name, exact=True).click()
        wait_for_search(page, encode_query(p))
        wait_for_plots_change(page, before, ("graph-accel",))
        check_all(page, p)
        if p["ba"] == 0:   # Fig. 4-5: the passive system
            expect(toggle).not_to_be_checked()
            unc, ctrl, _ = traces(page, "graph-accel")
            np.testing.assert_array_equal(ctrl.y, unc.y, f"{name}: controlled ≠ uncontrolled")
        else:              # including Fig. 4-6 right after 4-5: the regulator is back on
            expect(toggle).to_be_checked()
            assert slider_value(page, "slider-ba") == pytest.approx(math.log10(p["ba"]))
        assert text(page, "#message") == "", name
    assert_console_clean(page)


# ---------------------------------------------------------------------------------- e. Back

def test_back_button_restores_the_previous_state(browser, live_server):
    """A press after a pause is a new history entry, and Back restores everything the
    entry before it showed. (ζ, a linear slider; b/a's log slider read back from the link
    after Back: test_back_after_a_run_of_key_presses_and_a_release_skips_them.)"""
    slider_id = "slider-zeta"
    with clocked_page(browser) as page:
        open_defaults(page, live_server)
        first = press(page, slider_id)
        wait_for_idle(page)
        state1 = (slider_thumb(page, slider_id).get_attribute("aria-valuenow"),
                  {g: traces(page, g) for g in GRAPHS}, text(page, "#readout-tables"))
        page.clock.fast_forward(SETTLE_MS + 200)   # a pause: the next press makes a new entry
        second = press(page, slider_id)
        assert second != first
        wait_for_idle(page)
        before_back = fingerprint(page, ("graph-accel",))
        history = page.evaluate("history.length")
        page.go_back()
        wait_for_search(page, first)
        wait_for_plots_change(page, before_back, ("graph-accel",))
        wait_for_idle(page)
        assert page.evaluate("history.length") == history   # Back wrote no new entry
        assert slider_thumb(page, slider_id).get_attribute("aria-valuenow") == state1[0]
        for g in GRAPHS:
            for now, then in zip(traces(page, g), state1[1][g], strict=True):
                np.testing.assert_array_equal(now.x, then.x, f"{g} {now.name}: x after Back")
                np.testing.assert_array_equal(now.y, then.y, f"{g} {now.name}: y after Back")
        assert text(page, "#readout-tables") == state1[2]
        assert search(page) == first
        assert_console_clean(page)


def test_back_after_a_run_of_key_presses_and_a_release_skips_them(browser, live_server):
    """Five b/a key presses and a drag release in a row, each less than SETTLE_MS of the
    page's time after the last (the run as a whole longer), are one history entry holding
    the last value; the address bar follows every press at once."""
    gap_ms = SETTLE_MS * 4 // 5
    with clocked_page(browser) as page:
        open_defaults(page, live_server)
        query0, history0 = search(page), page.evaluate("history.length")
        t = page.evaluate("Date.now()")

        def after_a_gap():          # the page's Date.now() moves on; its timers still run
            nonlocal t
            t += gap_ms
            page.clock.set_fixed_time(t / 1000)

        seen = []
        for _ in range(5):
            after_a_gap()
            seen.append(press(page, "slider-ba"))                 # each: the URL follows
        assert len(set(seen)) == 5 and query0 not in seen
        box = slider_thumb(page, "slider-ba").bounding_box()
        x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        after_a_gap()
        page.mouse.move(x, y)
        page.mouse.down()
        page.mouse.move(x + 30, y)
        page.mouse.up()
        last = wait_for_search_change(page, seen[-1])
        wait_for_idle(page)
        assert page.evaluate("history.length") == history0 + 1
        before_back = fingerprint(page)
        page.go_back()
        wait_for_search(page, query0)
        wait_for_plots_change(page, before_back, ("graph-kappa",))
        wait_for_idle(page)
        assert url_params(last)["ba"] > url_params(seen[-1])["ba"]
        assert slider_value(page, "slider-ba") == pytest.approx(5.0)
        check_all(page, defaults())
        page.go_forward()
        wait_for_search(page, last)
        wait_for_idle(page)
        check_all(page, url_params(last))
        assert_console_clean(page)


def pause_clock(pg, ahead_ms: int = 20) -> None:
    """Pause the page's clock now: Playwright pauses at a given moment, here one just
    ahead of the page's time (again, should the clock have passed it first)."""
    for _ in range(10):
        try:
            pg.clock.pause_at((pg.evaluate("Date.now()") + ahead_ms) / 1000)
            return
        except PlaywrightError as err:
            if "to the past" not in str(err):
                raise
    raise AssertionError("the page's clock ran past every moment to pause at")


def step_clock_until_search_changes(pg, before: str, step_ms: int = 5) -> str:
    """With the page's clock paused, run it on in small steps (the page's own timers fire)
    until the URL changes; the page's time moves on only by those steps."""
    for _ in range(SETTLE_MS // step_ms):
        if search(pg) != before:
            return search(pg)
        pg.clock.run_for(step_ms)
    raise AssertionError(f"the link stayed {before} for {SETTLE_MS} ms of the page's time")


def test_back_after_a_preset_half_a_second_after_a_key_press_goes_to_the_key_press(
        browser, live_server):
    """Another control makes a new history entry at once: End on b/a, then Fig. 4-6 half
    a second later; Back shows the End key's state, Back again the opened one."""
    with clocked_page(browser) as page:
        open_defaults(page, live_server)
        query0 = search(page)
        end = press(page, "slider-ba", "End")
        assert url_params(end)["ba"] == 1e10
        # the page's clock from the End key's link on: half a second, then the preset
        pause_clock(page)
        page.clock.run_for(500)
        page.get_by_role("button", name="Fig. 4-6", exact=True).click()
        preset = step_clock_until_search_changes(page, end)
        assert preset == encode_query(PRESETS["Fig. 4-6"])
        page.clock.resume()
        wait_for_idle(page)
        before_back = fingerprint(page, ("graph-accel",))
        page.go_back()
        assert wait_for_search_change(page, preset) == end, "Back skipped the End key's state"
        wait_for_plots_change(page, before_back, ("graph-accel",))
        wait_for_idle(page)
        assert slider_value(page, "slider-ba") == pytest.approx(10.0)
        check_all(page, url_params(end))
        page.go_back()
        wait_for_search(page, query0)
        assert_console_clean(page)


# ------------------------------------------------------------------------- f. invalid links

def test_invalid_link_names_every_rejected_value(page, live_server):
    open_app(page, live_server, "?zeta=abc&m=-4&fn=nan&ba=1e99&fin=&Z=1e999")
    lines = rejected_lines(page)
    expected = [("ζ", "'abc'", "0 to 2"), ("m", "'-4'", "50 to 2000 kg"),
                ("f_n", "'nan'", "0.2 to 5 Hz"), ("b/a", "'1e99'", "1 to 1×10¹⁰ kg²"),
                ("f_in", "'' (empty)", "0.1 to 10 Hz"), ("Z", "'1e999'", "−1×10⁶ to 1×10⁶ N")]
    assert len(lines) == len(expected), lines
    for (label, given, allowed), line in zip(expected, lines, strict=True):
        assert line.startswith(f"{label} = {given} rejected"), line
        assert allowed in line, f"{line!r} does not give the range {allowed!r}"
        assert "default" in line, line
    wait_for_search(page, encode_query(defaults()))
    check_all(page, defaults())
    assert_console_clean(page)


def test_link_with_text_and_missing_keys(page, live_server):
    open_app(page, live_server, "?zeta=0.5&m=heavy&ba=1e6")
    lines = rejected_lines(page)
    assert any(li.startswith("m = 'heavy' rejected") and "50 to 2000 kg" in li for li in lines)
    # the keys it leaves out take their defaults silently: only m is named
    assert len(lines) == 1, lines
    p = {**defaults(), "zeta": 0.5, "ba": 1e6}
    wait_for_search(page, encode_query(p))
    check_all(page, p)
    assert_console_clean(page)


# -------------------------------------------------------------------- g. title, narrow screen

def test_title_and_phone_width(page, live_server):
    page.set_viewport_size({"width": 390, "height": 844})
    open_app(page, live_server)
    expect(page).to_have_title(TITLE)
    width = page.evaluate("document.documentElement.scrollWidth")
    assert width <= 390 + 1, f"the page is {width} px wide at a 390-px viewport"
    for g in GRAPHS:
        graph = page.locator(f"#{g} .js-plotly-plot")
        graph.scroll_into_view_if_needed()
        expect(graph).to_be_visible()
        box = graph.bounding_box()
        assert box["width"] > 200 and box["x"] >= 0 and box["x"] + box["width"] <= 391, (g, box)
    assert_console_clean(page)

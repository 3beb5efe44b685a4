"""Typed values, messages, links and the notation of powers of ten, in Chromium.

Every edge a user hits says what happened: Enter commits a typed value as a slider
release does (plots, readouts and the link at once); the b/a box takes scientific
notation; a rejected value gets a message in the language shown that quotes what was
typed, names the range and the value kept, and moves no control; every power of ten on
screen is written 1.23×10⁵. (The sweep's one history entry: test_browser_classroom.py.)
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from playwright.sync_api import expect

from suspdash.ui import ids
from suspdash.ui.format import fmt
from suspdash.ui.i18n import tr
from suspdash.ui.urlstate import (
    BY_NAME,
    DESIGN_PARAMS,
    defaults,
    encode_query,
    format_number,
    parse_query,
)
from tests.browser import (
    assert_console_clean,
    fingerprint,
    open_app,
    readout_cells,
    rejected_lines,
    search,
    slider_thumb,
    slider_value,
    text,
    wait_for_drawn,
    wait_for_idle,
    wait_for_plots_change,
    wait_for_search,
)

pytestmark = [pytest.mark.browser]

BY_NAME_DESIGN = {p.name: p for p in DESIGN_PARAMS}
#: Words no visible text may hold: a value the app could not read is quoted as typed.
FORBIDDEN = re.compile(r"\b(None|NaN|null|undefined|nan|Infinity)\b")
#: A power of ten written for machines (1e5, 1.0e+05, 10^5) rather than as 1×10⁵.
MACHINE_POWER = re.compile(r"\d[eE][+-]?\d|\^")


def commit(pg, box: str, typed: str) -> None:
    """Type ``typed`` into a number box and press Enter."""
    field = pg.locator("#" + box)
    field.fill(typed)
    field.press("Enter")


def body_text(pg) -> str:
    return text(pg, "body")


# ------------------------------------------------------------------------------ 1. Enter

def test_enter_commits_a_typed_value_and_the_link_follows_within_a_second(page, live_server):
    """Each in turn on one page: a slider's box on its step (ζ), one off the slider's
    step (m), and Z, which has no slider (negative, decimal)."""
    open_app(page, live_server)
    wait_for_idle(page)
    expected = defaults()
    for box, typed, key, value in (("input-zeta", "0.7", "zeta", 0.7),
                                   ("input-m", "1234", "m", 1234.0),
                                   ("input-Z", "-12.5", "Z", -12.5)):
        before = fingerprint(page, (ids.GRAPH_ACCEL,))
        commit(page, box, typed)
        # the link, at once (no blur needed): within 1 s of the key press
        page.wait_for_function("(k) => new URLSearchParams(location.search).get(k[0]) === k[1]",
                               arg=[key, typed], timeout=1000)
        wait_for_plots_change(page, before, (ids.GRAPH_ACCEL,))
        wait_for_idle(page)
        expected[key] = value
        assert parse_query(search(page))[0] == expected, box
        if key != "Z":
            assert slider_value(page, ids.SLIDERS[key]) == pytest.approx(value), box
        assert page.locator("#" + box).input_value() == typed, box
        assert page.locator("#message").inner_text() == "", box
    assert_console_clean(page)


@pytest.mark.parametrize("view", ["live", "design"])
def test_what_is_typed_fast_stays_as_typed(page, live_server, view):
    """Keys 5 ms apart into every number box of the tab: the box holds exactly what was
    typed, characters in order (nothing is committed before Enter or leaving the box)."""
    page.goto(live_server + ("/" if view == "live" else "/?view=design&cost=stroke"))
    wait_for_drawn(page, [ids.GRAPH_LOCUS] if view == "live" else [ids.GRAPH_DESIGN["locus"]])
    wait_for_idle(page)
    boxes = ([*ids.BOXES.values(), ids.INPUT_Z] if view == "live"
             else [ids.INPUT_STROKE, ids.INPUT_ZETA_MIN, ids.INPUT_TS])
    link = search(page)
    for box in boxes:
        field = page.locator("#" + box)
        shown = field.input_value()
        field.click()
        for typed in ("-250", "abc", "1234.5", "3.62e6", "0,35", shown):
            page.keyboard.press("Control+A")
            page.keyboard.press("Backspace")
            page.keyboard.type(typed, delay=5)
            assert field.input_value() == typed, (box, typed)
    # typing alone commits nothing; leaving each box with its text as it was changes nothing
    wait_for_idle(page)
    assert search(page) == link
    assert_console_clean(page)


# --------------------------------------------------------------------------- 2. the b/a box

def test_the_ba_box_and_the_log_slider_follow_each_other(page, live_server):
    open_app(page, live_server)
    wait_for_idle(page)
    commit(page, "input-ba", "3.62e6")
    wait_for_search(page, encode_query({**defaults(), "ba": 3.62e6}))
    wait_for_idle(page)
    assert slider_value(page, ids.SLIDER_BA) == pytest.approx(math.log10(3.62e6), abs=1e-9)
    expect(page.locator("#" + ids.BA_VALUE)).to_have_text("= 3.62×10⁶ kg²")
    assert readout_cells(page)["b/a"][0] == fmt(3.62e6)
    # the other way: the slider's key moves the box, to 6 significant digits (the box
    # left first: leaving it commits its text again, which changes nothing)
    page.locator("#input-ba").blur()
    wait_for_idle(page)
    before = search(page)
    assert before == encode_query({**defaults(), "ba": 3.62e6})
    slider_thumb(page, ids.SLIDER_BA).focus()
    page.keyboard.press("ArrowRight")
    page.wait_for_function("(q) => location.search !== q", arg=before)
    wait_for_idle(page)
    ba = parse_query(search(page))[0]["ba"]
    exponent = slider_value(page, ids.SLIDER_BA)
    assert exponent > math.log10(3.62e6) and ba == float(f"{10 ** exponent:.6g}")
    assert page.locator("#input-ba").input_value() == format_number(ba)
    assert_console_clean(page)


# ----------------------------------------------------------------- 3. rejected values

CASES = [  # (box, its parameter, typed, the kept value as written, as the box reads it)
    ("input-zeta", "zeta", "", "0.3", "0.3"),
    ("input-zeta", "zeta", "abc", "0.3", "0.3"),
    ("input-m", "m", "0.5", "300 kg", "300"),
    ("input-ba", "ba", "3,62e6", "1×10⁵ kg²", "1e5"),
    ("input-Z", "Z", "1e9", "29.42 N", "29.42"),
    ("input-Z", "Z", "30,5", "29.42 N", "29.42"),
]


# Each case once, in one language or the other; each language gets a ζ and a Z case
# (a box with its slider, one without), and Japanese the empty value, whose name
# ("(empty)") is the one translated word the message quotes. The cases of a language run
# in turn on one page, each on a parameter of its own (what one case moves, the next one
# keeps).
REJECTED_CASES = {"ja": [CASES[0], CASES[2], CASES[5]], "en": [CASES[1], CASES[3], CASES[4]]}


@pytest.mark.parametrize("lang", REJECTED_CASES)
def test_a_rejected_value_says_what_was_typed_and_moves_no_control(page, live_server, lang):
    open_app(page, live_server, "?lang=ja" if lang == "ja" else "")
    wait_for_idle(page)
    for box, name, typed, kept, readback in REJECTED_CASES[lang]:
        case = (box, typed)
        link = search(page)
        thumb = slider_thumb(page, ids.SLIDER_BA)
        page.locator("#" + box).scroll_into_view_if_needed()    # where the user types
        where = thumb.bounding_box()
        commit(page, box, typed)
        (line,) = rejected_lines(page)
        shown = f"'{typed}'" if typed else tr(lang, "empty_value")
        allowed = BY_NAME[name].allowed(lang)
        assert line.startswith(BY_NAME[name].label + " = " + shown), (case, line)
        assert allowed in line and kept in line, (case, line)
        assert tr(lang, "msg_keep", value=kept) in line, (case, line)   # in the language shown
        assert not FORBIDDEN.search(body_text(page)), (case, body_text(page))
        # nothing moved under the pointer, nothing changed behind the message
        after = thumb.bounding_box()
        assert abs(after["y"] - where["y"]) <= 2 and abs(after["x"] - where["x"]) <= 2, case
        assert search(page) == link, case
        expect(page.locator("#" + box)).to_have_value(readback)   # the box reads it back
        # the control still works: its slider's arrow key (or the box again)
        if name != "Z":
            slider_thumb(page, ids.SLIDERS[name]).focus()
            page.keyboard.press("ArrowRight")
            page.wait_for_function("(q) => location.search !== q", arg=link)
        else:
            commit(page, box, "20")
            wait_for_search(page, encode_query({**parse_query(link)[0], "Z": 20.0})
                            + ("&lang=ja" if lang == "ja" else ""))
        wait_for_idle(page)
        expect(page.locator("#message")).to_have_text("")        # an accepted step clears it
        assert not FORBIDDEN.search(body_text(page)), case
    assert_console_clean(page)


def test_the_message_closes_from_its_button(page, live_server):
    open_app(page, live_server)
    wait_for_idle(page)
    commit(page, "input-m", "heavy")
    rejected_lines(page)
    page.locator("#message .message-close").click()
    expect(page.locator("#message")).to_have_text("")
    assert_console_clean(page)


# --------------------------------------------------------------- 4. powers of ten on screen

def machine_powers(pg) -> tuple[list[str], list[str]]:
    """The page's visible text, titles and slider texts that write a power of ten for
    machines, and all of them."""
    seen = [body_text(pg)]
    seen += pg.evaluate("Array.from(document.querySelectorAll('[title]'), e => e.title)")
    seen += pg.evaluate("Array.from(document.querySelectorAll('[aria-valuetext]'),"
                        " e => e.getAttribute('aria-valuetext'))")
    return [t for t in seen if MACHINE_POWER.search(t.replace("×10", ""))], seen


def test_every_power_of_ten_on_screen_is_written_as_times_ten_to_the(page, live_server):
    open_app(page, live_server, "?ba=1.02329e5")
    wait_for_idle(page)
    bad, seen = machine_powers(page)
    assert not bad, bad
    # the slider's tooltip, as shown while its thumb is pressed
    thumb = slider_thumb(page, ids.SLIDER_BA)
    box = thumb.bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    tooltip = page.locator(".dash-slider-tooltip:visible").filter(has_text="kg²")
    expect(tooltip).to_have_count(1)
    tip = tooltip.inner_text()
    page.mouse.up()
    assert not MACHINE_POWER.search(tip.replace("×10", "")), tip
    assert "1.023×10⁵ kg²" in tip
    expect(page.locator("#" + ids.BA_VALUE)).to_have_text("= 1.023×10⁵ kg²")
    assert readout_cells(page)["b/a"][0] == "1.023×10⁵"
    # the tooltip's formatter writes what fmt writes, over the slider's whole range
    for x in np.linspace(0, 10, 41):
        js = page.evaluate("(x) => window.dccFunctions.pow10(x)", float(x))
        assert js == f"{fmt(10 ** x)} kg²", (x, js)
    # the same page in Japanese: its own texts
    page.locator("#lang-switch input[value=ja]").check()
    page.wait_for_function("() => document.documentElement.lang === 'ja'")
    wait_for_idle(page)
    bad, seen_ja = machine_powers(page)
    assert not bad, bad
    assert seen_ja != seen
    expect(page.locator("#" + ids.BA_VALUE)).to_have_text("= 1.023×10⁵ kg²")
    assert_console_clean(page)


def test_the_design_boxes_say_what_was_typed(page, live_server):
    page.goto(live_server + "/?view=design&cost=stroke")
    wait_for_drawn(page, [ids.GRAPH_DESIGN[k] for k in ("locus", "accel")])
    expect(page.locator("#input-stroke")).to_be_enabled()
    wait_for_idle(page)
    # a rejected requirement, named in the language shown: English, then Japanese
    line = page.locator("#" + ids.DESIGN_MESSAGE + " li").first
    kept = page.locator("#input-zeta-min").input_value()
    for lang, typed in (("en", "2"), ("ja", "3")):
        if lang == "ja":
            page.locator("#lang-switch input[value=ja]").check()
            page.wait_for_function("() => document.documentElement.lang === 'ja'")
            wait_for_idle(page)
        commit(page, "input-zeta-min", typed)
        expect(line).to_contain_text(f"'{typed}'")
        expect(line).to_contain_text(BY_NAME_DESIGN["zeta_min"].allowed(lang))
        expect(line).to_contain_text(kept)              # the value kept, read back
        expect(page.locator("#input-zeta-min")).to_have_value(kept)
        assert not FORBIDDEN.search(body_text(page)), body_text(page)
    # an accepted one moves its slider and the link
    commit(page, "input-stroke", "2.5")
    page.wait_for_function("() => location.search.includes('sigma=2.5')", timeout=2000)
    wait_for_idle(page)
    assert slider_value(page, ids.SLIDER_STROKE) == pytest.approx(2.5)
    assert_console_clean(page)

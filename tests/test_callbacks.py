"""The live plots' callbacks as a browser drives them: the production callbacks through
Dash's own dispatch (:class:`tests.dash_page.DashPage`, Flask's test client), each user
action a change of the props the page holds.

A test opens the page at a link, sets a control (a key press, a drag, a typed value, a
preset, Back/Forward, the language, a tab) and reads what the callbacks sent (their
outputs and ``set_props`` updates, by 'id.prop') and what the page then holds (Patches
applied). The pure functions the callbacks delegate to (:mod:`suspdash.ui.state`, the
figures' decimation, the number format) are called directly.
"""

from __future__ import annotations

import base64
import copy
import itertools
import json
import math
import re

import numpy as np
import plotly.graph_objects as go
import pytest

import suspdash as sd
from app import create_app
from harness.dash_client import is_patch
from suspdash.ui import ids
from suspdash.ui.callbacks import page_href, params_from_store
from suspdash.ui.figures import SWEEP_BA, current_points, display_index, display_step
from suspdash.ui.format import fmt
from suspdash.ui.i18n import tr
from suspdash.ui.results import Bundle
from suspdash.ui.serving import Settings
from suspdash.ui.state import (
    SLIDER_ORDER,
    Controls,
    Trigger,
    UnknownTrigger,
    live_trigger,
    read_controls,
)
from suspdash.ui.urlstate import PRESETS, defaults, encode_query, format_number, parse_query
from tests.dash_page import UPDATE, DashPage

LAYOUT_VALUES = [0.3, 300.0, 1.0, 5.0, 2.0]   # the sliders as the layout creates them
DEFAULT_QUERY = encode_query(defaults())
BOXES0 = {"zeta": "0.3", "m": "300", "f_n": "1", "ba": "1e5", "f_in": "2"}

# what the live callback sends and the page holds, by 'id.prop'
LINK = f"{ids.LINK}.data"
STORE = f"{ids.VIEW_STORE}.data"
MESSAGE = f"{ids.MESSAGE}.children"
READOUTS = f"{ids.READOUTS}.data"
BA_LABEL = f"{ids.BA_VALUE}.children"
TOGGLE = f"{ids.TOGGLE_CONTROL}.value"
Z = f"{ids.INPUT_Z}.value"
LANG = f"{ids.LANG_SWITCH}.value"
VIEW = f"{ids.TABS}.value"
PAGE_CLASS = f"{ids.PAGE}.className"
PRESSED = f"{ids.PRESENT_BUTTON}.aria-pressed"
FIGURES = {"locus": f"{ids.GRAPH_LOCUS}.figure", "kappa": f"{ids.GRAPH_KAPPA}.figure",
           "accel": f"{ids.GRAPH_ACCEL}.figure"}
ALTS = {k: f"{ids.graph_box(g)}.aria-label" for k, g in
        (("locus", ids.GRAPH_LOCUS), ("kappa", ids.GRAPH_KAPPA), ("accel", ids.GRAPH_ACCEL))}
TAB_STORES = {"paper": f"{ids.PAPER_STORE}.data", "equations": f"{ids.EQUATIONS_STORE}.data",
              "design": f"{ids.DESIGN_STORE}.data"}
SLIDERS = {n: f"{ids.SLIDERS[n]}.value" for n in SLIDER_ORDER}
BOXES = {n: f"{ids.BOXES[n]}.value" for n in SLIDER_ORDER}


@pytest.fixture(scope="module")
def client():
    return create_app(Settings()).server.test_client()


def open_page(client, search: str = DEFAULT_QUERY) -> DashPage:
    return DashPage(client, search)


def preset(name: str) -> dict:
    return {"type": ids.PRESET, "index": name}


def sent(calls) -> dict:
    """What the live callback sent for one user action ('id.prop' → value as sent): its
    first call's outputs and set_props updates. The calls that the controls it set make
    find the state settled and send nothing (204)."""
    first, *rest = [c for c in calls if c.live]
    assert first.status == 200, first
    assert all(c.status == 204 for c in rest), [(c.changed, c.status) for c in rest]
    return {**first.outputs, **first.side}


def nothing_sent(calls) -> bool:
    """Whether the live callback was called and sent nothing."""
    live = [c for c in calls if c.live]
    return bool(live) and all(c.status == 204 for c in live)


def slider_values(p: dict) -> list[float]:
    return [p["zeta"], p["m"], p["f_n"], math.log10(p["ba"]) if p["ba"] > 0 else 5.0, p["f_in"]]


def held_sliders(page: DashPage) -> list:
    return [page[SLIDERS[n]] for n in SLIDER_ORDER]


def operations(patch: dict) -> dict[tuple, object]:
    """location → assigned value of every operation of a Patch (as sent)."""
    assert is_patch(patch), patch
    return {tuple(op["location"]): op["params"].get("value") for op in patch["operations"]}


def message_lines(message) -> list[str]:
    if not message:
        return []
    _strong, ul, _close = message
    return [li["props"]["children"] for li in ul["props"]["children"]]


def decode(array: dict) -> np.ndarray:
    return np.frombuffer(base64.b64decode(array["bdata"]), dtype=array["dtype"])


def nonfinite(obj, path: str = "out"):
    """Paths to every NaN or ±inf in what was sent, typed arrays (bdata) decoded."""
    if isinstance(obj, dict):
        if {"dtype", "bdata"} <= obj.keys():
            bad = ~np.isfinite(decode(obj))
            return [f"{path}[{i}]" for i in np.flatnonzero(bad)[:3]]
        return [p for k, v in obj.items() for p in nonfinite(v, f"{path}.{k}")]
    if isinstance(obj, (list, tuple)):
        return [p for i, v in enumerate(obj) for p in nonfinite(v, f"{path}[{i}]")]
    if isinstance(obj, float) and not math.isfinite(obj):
        return [path]
    return []


def assert_all_finite(out) -> None:
    bad = nonfinite(out)      # json parses NaN and Infinity into floats: found here too
    assert not bad, f"non-finite values at {bad[:10]}"


# ------------------------------------------------------------------------------ first render

@pytest.mark.parametrize("search", ["", "?"])
def test_first_render_returns_full_figures(client, search):
    page = open_page(client, search)
    out = sent(page.calls)
    assert out[LINK] == DEFAULT_QUERY          # an empty link is completed
    assert held_sliders(page) == LAYOUT_VALUES
    assert page[Z] == "29.42" and page[TOGGLE] == ["on"]
    for name in FIGURES.values():
        fig = out[name]
        assert not is_patch(fig) and {"data", "layout"} <= fig.keys()
        go.Figure(fig)                        # plotly accepts it (validation: tests only)
    kappa, accel = out[FIGURES["kappa"]], out[FIGURES["accel"]]
    s = sd.Suspension(300.0, 1.0, 0.3)
    np.testing.assert_allclose(decode(kappa["data"][0]["y"]),
                               sd.regulate(s, SWEEP_BA).kappa1, rtol=1e-6)
    assert len(decode(accel["data"][1]["y"])) == len(decode(accel["data"][1]["x"])) > 100
    assert out[MESSAGE] == []
    assert page[BA_LABEL] == "= 1×10⁵ kg²"


def test_first_render_of_a_complete_link_keeps_it(client):
    """The link store gets the link as it was opened (the address bar is left as it is:
    assets/suspdash.js writes it only when it differs)."""
    page = open_page(client, "?zeta=0.5&m=400&fn=1.5&ba=1e6&fin=3&Z=10")
    assert page[LINK] == "?zeta=0.5&m=400&fn=1.5&ba=1e6&fin=3&Z=10"
    assert held_sliders(page) == [0.5, 400.0, 1.5, 6.0, 3.0] and page[Z] == "10"
    assert {n: page[BOXES[n]] for n in SLIDER_ORDER} == \
        {"zeta": "0.5", "m": "400", "f_n": "1.5", "ba": "1e6", "f_in": "3"}


@pytest.mark.parametrize("view", ["live", "design"])
def test_a_links_rejected_design_setting_is_named_with_its_parameters(client, view):
    """The link is read once, as it is opened: a Design setting it holds that is not
    allowed is named with the parameters that are not (on any tab), and dropped."""
    link = DEFAULT_QUERY.replace("fn=1", "fn=abc") + f"&view={view}&zmin=abc&ts=3"
    page = open_page(client, link)
    lines = message_lines(page[MESSAGE]) + message_lines(page[f"{ids.DESIGN_MESSAGE}.children"])
    assert [line.split(" = ")[0] for line in lines] == ["f_n", "ζ_min"], lines
    assert lines[1] == "ζ_min = 'abc' rejected: allowed 0 to 1 (dimensionless); " \
        "using the default 0.5"
    assert page[LINK] == DEFAULT_QUERY + ("&view=design" if view == "design" else "") + "&ts=3"


def test_opening_the_default_link_moves_no_control(client):
    """The default link leaves the controls where the layout put them: one request, and
    no control set (no second update follows)."""
    page = open_page(client)
    (call,) = page.calls
    assert [c.status for c in page.idle()] == [200]   # then, the page at rest, the b/a family
    assert page[f"{ids.FAMILY}.data"]["n"] == 101
    out = sent(page.calls)
    moved = [*SLIDERS.values(), *BOXES.values(), Z, TOGGLE, LANG, VIEW]
    assert call.live and not [k for k in moved if k in out]
    # a slider's mount-time sync (drag_value set to its value) is no step
    assert nothing_sent(page.set(ids.SLIDER_M, drag_value=300.0))


def test_store_keys(client):
    store = open_page(client)[STORE]
    key = [300.0, 1.0, 0.3, 2.0, 29.42, "en", False]    # the b/a family's
    assert store == {"curves": [300.0, 1.0, 0.3], "grid": [300.0, 1.0, 0.3, 2.0, 29.42, 4],
                     "lang": "en", "params": defaults(), "present": False, "msg": False,
                     "x": 5.0, "fkey": key, "family": key, "dragged": False,
                     "notice": False}


def test_a_step_resends_only_what_it_changed(client):
    """A ζ step keeps the b/a label, the toggle and the (empty) message as they are; a b/a
    step changes the label, and the toggle only when it was off."""
    page = open_page(client)
    zeta = sent(page.set(ids.SLIDER_ZETA, value=0.5))
    assert BA_LABEL not in zeta and TOGGLE not in zeta and MESSAGE not in zeta
    assert [k for k in (*SLIDERS.values(), Z, PAGE_CLASS, PRESSED, LANG, VIEW) if k in zeta] == []
    ba = sent(page.set(ids.SLIDER_BA, value=6.0))
    assert ba[BA_LABEL] == "= 1×10⁶ kg²" and TOGGLE not in ba
    off = sent(page.set(ids.TOGGLE_CONTROL, value=[]))
    assert off[STORE]["params"]["ba"] == 0.0
    again = sent(page.set(ids.SLIDER_BA, value=6.5))
    assert again[TOGGLE] == ["on"] and again[BA_LABEL] == "= 3.162×10⁶ kg²"
    # a message shown is cleared by the next good step, and only then
    bad = sent(page.set(ids.INPUT_Z, value="x"))
    assert bad[MESSAGE] and bad[STORE]["msg"] is True
    good = sent(page.set(ids.INPUT_Z, value="-3"))
    assert good[MESSAGE] == [] and good[STORE]["msg"] is False


def test_the_link_read_is_the_link_stores_after_the_first_render(client):
    """After the first render a step reads the link store (what the last step wrote), not
    the link the page was opened with."""
    page = open_page(client, "?m=500")
    sent(page.set(ids.SLIDER_M, value=600.0))
    (line,) = message_lines(sent(page.set(ids.BOXES["m"], value="heavy"))[MESSAGE])
    assert line.endswith("; keeping 600 kg"), line
    # a history value of another shape reads as no link: the defaults
    out = sent(page.set(ids.HISTORY, data=["?m=3"]))
    assert out[LINK] == DEFAULT_QUERY and page[SLIDERS["m"]] == 300.0


def test_a_sync_before_anything_is_rendered_renders_everything(client):
    """The sliders copy value into drag_value when they mount. If that call supersedes the
    first render in the browser (store still None), it must render, not PreventUpdate."""
    page = DashPage(client, DEFAULT_QUERY, initial=False)
    out = sent(page.set(ids.SLIDER_M, drag_value=300.0))
    assert all(not is_patch(out[f]) for f in FIGURES.values())
    assert out[READOUTS] and out[LINK] == DEFAULT_QUERY


# ----------------------------------------------------------------------------- slider changes

def test_slider_change_patches_and_writes_the_url(client):
    page = open_page(client)
    out = sent(page.set(ids.SLIDER_BA, value=6.0))
    assert out[LINK] == encode_query({**defaults(), "ba": 1e6})
    assert not [k for k in (*SLIDERS.values(), Z) if k in out]
    assert TOGGLE not in out                 # on already (b/a was 10⁵)
    assert all(is_patch(out[f]) for f in FIGURES.values())
    locus = operations(out[FIGURES["locus"]])
    assert ("data", 0, "x") not in locus      # b/a alone moves the marker, not the branches
    poles = sd.regulate(sd.Suspension(300.0, 1.0, 0.3), 1e6).poles
    assert ("data", 3, "x") not in locus      # the markers are shapes: a layout change
    marks = current_points(locus[("layout", "shapes")])
    assert [x for x, _ in marks] == pytest.approx(poles.real.tolist(), rel=1e-12)
    assert [y for _, y in marks] == pytest.approx(poles.imag.tolist(), rel=1e-12)
    accel = operations(out[FIGURES["accel"]])
    assert ("data", 0, "y") not in accel      # the passive response stays
    assert out[BA_LABEL] == "= 1×10⁶ kg²"


def test_drag_value_change_patches_without_writing_the_url(client):
    page = open_page(client)
    out = sent(page.set(ids.SLIDER_M, drag_value=500.0))
    assert LINK not in out and page[LINK] == DEFAULT_QUERY
    assert all(is_patch(out[f]) for f in FIGURES.values())
    kappa = operations(out[FIGURES["kappa"]])
    expected = sd.regulate(sd.Suspension(500.0, 1.0, 0.3), SWEEP_BA).kappa1
    np.testing.assert_allclose(decode(kappa[("data", 0, "y")]), expected, rtol=1e-6)
    assert out[STORE]["curves"] == [500.0, 1.0, 0.3]


@pytest.mark.parametrize("drag", [300.0, None])
def test_drag_value_equal_to_value_is_no_update(client, drag):
    page = open_page(client)
    page.set(ids.SLIDER_M, drag_value=250.0)       # a drag, then back to the value
    assert nothing_sent(page.set(ids.SLIDER_M, drag_value=drag))


def test_read_controls_takes_the_dragged_slider_and_the_toggle():
    def controls(values, drags, toggle):
        return Controls.of({"values": dict(zip(SLIDER_ORDER, values, strict=True)),
                            "drags": dict(zip(SLIDER_ORDER, drags, strict=True)),
                            "boxes": BOXES0, "Z": "29.42", "toggle": toggle})
    values, drags = [0.3, 300.0, 1.0, 6.0, 2.0], [0.3, 800.0, 1.0, 7.0, 2.0]
    p, msgs = read_controls(Trigger("drag", "m"), controls(values, drags, ["on"]),
                            DEFAULT_QUERY)
    assert p == {**defaults(), "m": 800.0, "ba": 1e6} and msgs == []
    p, _ = read_controls(Trigger("value", "zeta"), controls(values, [None] * 5, []),
                         DEFAULT_QUERY)
    assert p["ba"] == 0.0                      # regulator off
    p, _ = read_controls(Trigger("value", "ba"), controls(values, [None] * 5, []),
                         DEFAULT_QUERY)
    assert p["ba"] == 1e6                      # moving b/a turns it back on


def test_a_release_sending_value_and_drag_value_is_a_commit(client):
    page = open_page(client)
    out = sent(page.set(ids.SLIDER_M, value=500.0, drag_value=500.0))
    assert out[LINK] == encode_query({**defaults(), "m": 500.0})


# ---------------------------------------------------------------------------- Back / Forward

def test_back_sets_the_controls_and_the_link_store(client):
    """Back/Forward (the history store, read as a link change): the controls follow the
    link, and the link store holds it again (the address bar has it already)."""
    page = open_page(client)
    p = {"zeta": 0.7, "m": 1200.0, "f_n": 2.5, "ba": 1e8, "f_in": 4.0, "Z": -5.0}
    out = sent(page.set(ids.HISTORY, data={"search": encode_query(p), "n": 1}))
    assert out[LINK] == encode_query(p)
    assert held_sliders(page) == pytest.approx(slider_values(p), rel=1e-12)
    assert page[Z] == "-5" and page[TOGGLE] == ["on"]
    assert all(is_patch(out[f]) for f in FIGURES.values())
    step = out[STORE]["grid"][-1]
    key = [1200.0, 2.5, 0.7, 4.0, -5.0, "en", False]
    assert out[STORE] == {"curves": [1200.0, 2.5, 0.7],
                          "grid": [1200.0, 2.5, 0.7, 4.0, -5.0, step],
                          "lang": "en", "params": p, "present": False, "msg": False,
                          "x": 8.0, "fkey": key, "family": key, "dragged": False,
                          "notice": False}


def test_back_to_a_link_with_the_regulator_off_unticks_the_toggle(client):
    page = open_page(client)
    out = sent(page.set(ids.HISTORY, data={"search": encode_query({**defaults(), "ba": 0.0}),
                                           "n": 1}))
    assert out[TOGGLE] == [] and out[BA_LABEL] == "= 0 kg² (regulator off)"


# ------------------------------------------------------------------------------------- Z

@pytest.mark.parametrize("typed", [None, "abc", "", "2e6", 2e6, "-1e7", "NaN", "inf",
                                   "Infinity"])
def test_invalid_Z_is_named_and_the_url_keeps_its_Z(client, typed):
    query = encode_query({**defaults(), "Z": 10.0})
    page = open_page(client, query)
    out = sent(page.set(ids.INPUT_Z, value=typed))
    lines = message_lines(out[MESSAGE])
    assert len(lines) == 1, lines
    assert lines[0].startswith("Z = "), lines
    assert "−1×10⁶ to 1×10⁶ N" in lines[0], lines      # the range and the unit
    assert lines[0].endswith("; keeping 10 N"), lines
    assert LINK not in out and page[LINK] == query    # the link still says Z = 10
    assert page[Z] == "10"                            # and so does the box again
    assert message_lines(page[MESSAGE]) == lines      # which calls no second update
    for word in ("None", "nan", "null", "undefined"):
        assert word not in lines[0], lines
    assert out[STORE]["grid"][4] == 10.0                # Z in the grid key


def test_valid_Z_is_written_to_the_url(client):
    page = open_page(client)
    out = sent(page.set(ids.INPUT_Z, value="-100"))
    assert out[LINK] == encode_query({**defaults(), "Z": -100.0})
    assert MESSAGE not in out          # none shown before, none now
    assert Z not in out                # the box reads what was typed


def test_a_denormal_Z_is_drawn_not_a_crash(client):
    page = open_page(client)
    out = sent(page.set(ids.INPUT_Z, value="5e-324"))
    assert out[STORE]["params"]["Z"] == 5e-324 and "4.941×10⁻³²⁴" in out[ALTS["accel"]]


# ---------------------------------------------------------------------------------- presets

def test_the_trigger_prefers_a_slider_commit_and_skips_mount_syncs():
    def controls(values, drags):
        return Controls.of({"values": values, "drags": drags})
    commit = controls({"m": 500}, {"m": 500})
    assert live_trigger(["slider-m.drag_value", "slider-m.value"], commit) == \
        Trigger("value", "m")
    mount = controls({"zeta": 0.3, "m": 300}, {"zeta": 0.3, "m": 700})
    assert live_trigger(["slider-zeta.drag_value", "slider-m.drag_value"], mount) == \
        Trigger("drag", "m")
    assert live_trigger(["."], mount) == Trigger("first") == live_trigger([], mount)
    with pytest.raises(UnknownTrigger, match=r"sweep-speed\.value"):
        live_trigger(["sweep-speed.value"], mount)


@pytest.mark.parametrize("name", [*PRESETS, "defaults"])
def test_preset_sets_controls_and_url(client, name):
    page = open_page(client, "?zeta=0.5&m=400&fn=1.5&ba=1e6&fin=3&Z=10")
    p = PRESETS.get(name, defaults())
    calls = page.click(preset(name))
    assert [c.status for c in calls if not c.live and not c.family] == [200]   # the preset's
    out = sent(calls)
    assert out[LINK] == encode_query(p)
    assert held_sliders(page) == pytest.approx(slider_values(p), rel=1e-12)
    assert page[Z] == format_number(p["Z"])
    assert page[TOGGLE] == (["on"] if p["ba"] > 0 else [])
    assert page[BA_LABEL] == ("= 0 kg² (regulator off)" if p["ba"] == 0
                              else f"= {fmt(p['ba'])} kg²")


def test_fig_4_5_plots_the_passive_response_twice(client):
    page = open_page(client)
    out = sent(page.click(preset("Fig. 4-5")))
    accel = operations(out[FIGURES["accel"]])
    locus = operations(out[FIGURES["locus"]])
    t = sd.response_grid(sd.regulate(sd.Suspension(300.0, 1.0, 0.3), SWEEP_BA), 2.0)
    t = t[display_index(t, 0.25, display_step(Bundle.of(PRESETS["Fig. 4-5"]).live))]
    passive = sd.half_sine_response(sd.Suspension(300.0, 1.0, 0.3), 0.0, 2.0, 29.42, t)
    np.testing.assert_allclose(decode(accel[("data", 1, "y")]), passive.acceleration,
                               rtol=1e-6, atol=1e-6 * np.max(np.abs(passive.acceleration)))
    assert current_points(locus[("layout", "shapes")]) == []   # no current-b/a marker


NOTICE = f"{ids.NOTICE}.children"


def words(component) -> str:
    """The text a component as sent (JSON) shows, but its buttons' (a close button)."""
    if isinstance(component, str):
        return component
    if isinstance(component, list):
        return "".join(words(c) for c in component)
    if isinstance(component, dict) and component.get("type") != "Button":
        return words(component.get("props", {}).get("children"))
    return ""


@pytest.mark.parametrize("lang", ["en", "ja"])
def test_a_figure_preset_says_what_else_of_table_4_1_it_set(client, lang):
    """A paper-figure preset sets Table 4-1's m, f_n, ζ and Z with its b/a and f_in, and
    says which of those it changed: the parameter, the unit, the old and the new value,
    in the language shown, as a notice (no error). The next step takes it away."""
    page = open_page(client, DEFAULT_QUERY + ("&lang=ja" if lang == "ja" else ""))
    page.set(ids.BOXES["m"], value="250")
    assert page[STORE]["params"]["m"] == 250.0 and words(page[NOTICE]) == ""
    page.click(preset("Fig. 4-5"))
    assert page[STORE]["params"] == PRESETS["Fig. 4-5"]
    said = words(page[NOTICE])
    if lang == "en":
        assert said == "Fig. 4-5 also set m = 300 kg (was 250 kg)."
    else:
        assert "図 4-5" in said and "m = 300 kg" in said and "250 kg" in said, said
        assert not english_words(said), said
    assert message_lines(page[MESSAGE]) == []
    page.set(ids.SLIDER_ZETA, value=0.4)
    assert words(page[NOTICE]) == ""


def english_words(text: str) -> set[str]:
    return set(re.findall(r"[A-Za-z]{3,}", text)) - {"Fig"}


def test_a_preset_names_each_parameter_it_changed_and_nothing_else(client):
    page = open_page(client, "?zeta=0.5&m=400&fn=1.5&ba=1e6&fin=3&Z=10")
    page.click(preset("Fig. 4-6"))
    assert words(page[NOTICE]) == ("Fig. 4-6 also set ζ = 0.3 (was 0.5), m = 300 kg (was "
                                   "400 kg), f_n = 1 Hz (was 1.5 Hz), Z = 29.42 N (was 10 N).")
    # what a figure varies (b/a, f_in) is its own: pressed with the rest of Table 4-1
    # already set, it says nothing extra (nor Back, nor the defaults, which reset all)
    for name in ("Fig. 4-5", "Fig. 4-7", "Fig. 4-7"):
        page.click(preset(name))
        assert words(page[NOTICE]) == "", name
    page.set(ids.HISTORY, data={"search": "?zeta=0.5&m=400&fn=1.5&ba=1e6&fin=3&Z=10", "n": 99})
    assert words(page[NOTICE]) == ""
    page.click(preset("defaults"))
    assert words(page[NOTICE]) == "" and page[STORE]["params"] == defaults()


def test_defaults_resets_the_design_settings_and_a_figure_preset_keeps_them(client):
    query = DEFAULT_QUERY + "&view=design&cost=stroke&sigma=2&wk=0"
    page = open_page(client, query)
    page.set(ids.SLIDER_M, value=400.0)
    assert sent(page.click(preset("defaults")))[LINK] == DEFAULT_QUERY + "&view=design"
    page = open_page(client, query)
    assert sent(page.click(preset("Fig. 4-6")))[LINK].endswith(
        "&view=design&cost=stroke&sigma=2&wk=0")


# ------------------------------------------------------------------------ unknown triggers

def test_an_input_no_concern_has_is_refused_with_400(client):
    page = open_page(client)
    live = page.callback(FIGURES["locus"])
    for name in ("nosuch.value", "sweep-speed.value", '{"index":"x","type":"preset"}.n_clicks'):
        resp = client.post(UPDATE, json=page.body(live, [name]))
        assert resp.status_code == 400, (name, resp.data)
        assert f"no live input is named {name!r}" in resp.get_data(as_text=True)


@pytest.mark.parametrize("cid", [{"type": ids.PRESET, "index": "Fig. 9-9"},
                                 {"type": ids.PRESET, "index": "Fig. 4-6", "x": 1},
                                 {"type": ids.EXPORT, "index": "defaults"}])
def test_a_preset_that_is_no_preset_is_refused_with_400(client, cid):
    page = open_page(client)
    cb = page.callback(f"{ids.HISTORY}.data")
    body = page.body(cb, [json.dumps(cid, sort_keys=True, separators=(",", ":")) + ".n_clicks"])
    body["inputs"][0].append({"id": cid, "property": "n_clicks", "value": 1})
    resp = client.post(UPDATE, json=body)
    assert resp.status_code == 400, resp.data
    assert "no preset is named" in resp.get_data(as_text=True)


# ------------------------------------------------------------------------- no NaN, no inf

CORNERS = list(itertools.product((0.0, 2.0), (50.0, 2000.0), (0.2, 5.0), (0.0, 1.0, 1e10),
                                 (0.1, 10.0), (-1e6, 1e6)))


@pytest.mark.parametrize(("zeta", "m", "f_n", "ba", "f_in", "Z"), CORNERS)
def test_outputs_are_finite_at_the_slider_extremes(client, zeta, m, f_n, ba, f_in, Z):
    p = {"zeta": zeta, "m": m, "f_n": f_n, "ba": ba, "f_in": f_in, "Z": Z}
    query = encode_query(p)
    assert parse_query(query) == (p, [])
    assert_all_finite(sent(open_page(client, query).calls))
    # and as a Patch, arriving from the defaults (Back to this link)
    page = open_page(client)
    assert_all_finite(sent(page.set(ids.HISTORY, data={"search": query, "n": 1})))
    assert_all_finite({f: page[f] for f in FIGURES.values()})


@pytest.mark.parametrize("zeta", [0.0, 0.01, 1.0, 2.0])
def test_outputs_are_finite_when_zeta_moves(client, zeta):
    page = open_page(client)
    assert_all_finite(sent(page.set(ids.SLIDER_ZETA, drag_value=zeta)))
    assert_all_finite(sent(page.set(ids.SLIDER_ZETA, value=zeta)))


# ------------------------------------------------------------------ language, tab, stores

def test_switching_the_language_redraws_everything_and_writes_lang_to_the_url(client):
    page = open_page(client)
    calls = page.set(ids.LANG_SWITCH, value="ja")
    out = sent(calls)
    assert out[LINK] == DEFAULT_QUERY + "&lang=ja"
    assert any(c.status == 200 and "tab-live.label" in c.outputs for c in calls)
    # full figures, not Patches
    assert not any(is_patch(out[f]) for f in FIGURES.values())
    assert (out[FIGURES["kappa"]]["layout"]["title"]["text"]
            == "b/a に対するゲイン倍率 κ₁, κ₂ (3·3)")
    assert out[STORE]["lang"] == "ja"
    # the same numbers in both languages
    en = open_page(client)
    for f in FIGURES.values():
        for tr_ja, tr_en in zip(out[f]["data"], en[f]["data"], strict=True):
            for key in ("x", "y"):
                assert tr_ja.get(key) == tr_en.get(key)
    # the next slider move in Japanese only patches
    out2 = sent(page.set(ids.SLIDER_BA, value=6.0))
    assert all(is_patch(out2[f]) for f in FIGURES.values())
    assert out2[LINK] == "?zeta=0.3&m=300&fn=1&ba=1e6&fin=2&Z=29.42&lang=ja"


def test_a_tab_change_only_writes_the_link(client):
    page = open_page(client)
    store = page[STORE]
    calls = page.set(ids.TABS, value="paper")
    out = sent(calls)
    assert out == {LINK: DEFAULT_QUERY + "&view=paper", TAB_STORES["paper"]: store}
    assert {c.changed[0] for c in calls if not c.live} == {TAB_STORES["paper"]}  # its figures


def test_only_the_tab_shown_gets_the_state(client):
    for view in ("live", "paper", "equations", "design"):
        shown = [v == view for v in TAB_STORES]
        page = open_page(client, DEFAULT_QUERY + ("" if view == "live" else f"&view={view}"))
        out = sent(page.calls)
        assert [k in out for k in TAB_STORES.values()] == shown, view
        if view != "live":
            assert out[TAB_STORES[view]] == out[STORE]
        moved = sent(page.set(ids.SLIDER_BA, value=6.0))
        assert [k in moved for k in TAB_STORES.values()] == shown, view


def test_a_link_sets_the_language_and_the_tab(client):
    page = open_page(client, DEFAULT_QUERY + "&lang=ja&view=equations")
    assert [page[LANG], page[VIEW]] == ["ja", "equations"]
    assert page[f"{ids.TAB_LIVE}.label"] == tr("ja", "tab_live")    # the page translated
    page = open_page(client, DEFAULT_QUERY + "&lang=xx")
    assert [page[LANG], page[VIEW]] == ["en", "live"]
    assert any("lang = 'xx' rejected" in line for line in message_lines(page[MESSAGE]))


@pytest.mark.parametrize("data", [None, 3, "x", {}, {"params": "x"}, {"params": {"m": "heavy"}},
                                  {"params": {"m": 1e9, "zeta": float("nan")}, "lang": 5},
                                  {"params": {"m": [1, 2]}, "lang": "ja"}])
def test_the_tab_stores_are_validated_again(data):
    params, lang = params_from_store(data)
    assert params == defaults()
    assert lang == ("ja" if isinstance(data, dict) and data.get("lang") == "ja" else "en")


def test_the_tab_store_keeps_valid_values():
    p = {"zeta": 0.0, "m": 2000.0, "f_n": 0.2, "ba": 0.0, "f_in": 10.0, "Z": -3.0}
    assert params_from_store({"params": p, "lang": "ja"}) == (p, "ja")


def test_a_ba_that_is_no_exact_power_of_ten_survives_other_changes(client):
    page = open_page(client, "?zeta=0.45&m=420&fn=1.3&ba=3e4&fin=1.5&Z=20")
    out = sent(page.set(ids.SLIDER_ZETA, value=0.5))
    assert out[LINK] == "?zeta=0.5&m=420&fn=1.3&ba=30000&fin=1.5&Z=20"
    out = sent(page.set(ids.LANG_SWITCH, value="ja"))
    assert out[LINK] == "?zeta=0.5&m=420&fn=1.3&ba=30000&fin=1.5&Z=20&lang=ja"
    # moving the b/a slider itself takes the slider's value
    out = sent(page.set(ids.SLIDER_BA, value=4.5))
    assert parse_query(out[LINK])[0]["ba"] == 31622.8     # 10**4.5 to 6 digits


@pytest.mark.parametrize(("zeta", "m", "f_n", "ba", "f_in"), list(itertools.product(
    [0.0, 0.3, 2.0], [50.0, 2000.0], [0.2, 5.0], [0.0, 1e5, 1e10], [0.1, 10.0])))
def test_the_drawn_waveform_is_within_the_tolerance_of_every_sample(zeta, m, f_n, ba, f_in):
    """The tail decimation never draws a curve further than DISPLAY_TOL of its peak from
    the computed samples (straight segments between the samples kept)."""
    from suspdash.ui.figures import DISPLAY_TOL
    res = Bundle.of({"zeta": zeta, "m": m, "f_n": f_n, "ba": ba, "f_in": f_in, "Z": 1.0}).live
    step = display_step(res)
    idx = display_index(res.controlled.t, res.controlled.tau, step)
    for r in (res.controlled, res.uncontrolled):
        drawn = np.interp(r.t, r.t[idx], r.acceleration[idx])
        assert np.max(np.abs(drawn - r.acceleration)) <= DISPLAY_TOL * np.max(
            np.abs(r.acceleration))


def test_most_states_draw_a_quarter_of_the_tail():
    assert display_step(Bundle.of(defaults()).live) == 4
    assert all(display_step(Bundle.of(p).live) == 4 for p in PRESETS.values())


@pytest.mark.parametrize("lang", ["en", "ja"])
def test_the_readouts_are_each_state_s_own_tables(client, lang):
    """A first render, a link, b/a steps and a ζ step: each sends the whole readout data
    of the state its store names, and its k₁ and passive peak are the core's."""
    from suspdash.ui.readouts import readout_data
    page = open_page(client, DEFAULT_QUERY + ("&lang=ja" if lang == "ja" else ""))
    p = {"zeta": 0.0, "m": 1200.0, "f_n": 2.5, "ba": 1e9, "f_in": 4.0, "Z": -5.0}
    steps = [(ids.HISTORY, {"data": {"search": encode_query(p, lang=lang), "n": 1}}),
             (ids.SLIDER_BA, {"value": 6.5}), (ids.SLIDER_BA, {"value": 2.0}),
             (ids.SLIDER_ZETA, {"value": 0.9}), (ids.SLIDER_BA, {"value": 9.0})]
    seen = [page[READOUTS]]
    for cid, props in steps:
        out = sent(page.set(cid, **props))
        params = dict(out[STORE]["params"])
        res = Bundle.of(params).live
        assert out[READOUTS] == readout_data(res, lang)
        rows = {r[0]: r[1] for t in out[READOUTS] for r in t["rows"]}
        s = sd.Suspension(params["m"], params["f_n"], params["zeta"])
        assert rows["k₁ (3·2)"] == [fmt(float(sd.regulate(s, params["ba"]).k1))]
        passive = sd.response_metrics(sd.half_sine_response(
            s, 0.0, params["f_in"], params["Z"], res.uncontrolled.t)).peak_acceleration
        assert rows[tr(lang, "ro_peak_acc")][1] == fmt(passive)
        seen.append(out[READOUTS])
    assert len({json.dumps(d) for d in seen}) == len(seen)     # every state its own


def test_slider_moves_keep_the_design_settings_in_the_link(client):
    query = DEFAULT_QUERY + "&view=design&cost=stroke&sigma=2&wk=0"
    page = open_page(client, query)
    assert page[LINK] == query                           # a complete link is kept
    moved = sent(page.set(ids.SLIDER_BA, value=6.0))
    assert moved[LINK] == ("?zeta=0.3&m=300&fn=1&ba=1e6&fin=2&Z=29.42&view=design"
                           "&cost=stroke&sigma=2&wk=0")
    assert moved[TAB_STORES["design"]] == moved[STORE]   # the design tab gets the state


@pytest.mark.parametrize("x, text", [(5e-324, "4.941×10⁻³²⁴"), (-2.5e-7, "−2.5×10⁻⁷"),
                                     (99995.0, "99995"), (123456.0, "1.235×10⁵"),
                                     (9.9996e9, "1×10¹⁰"), (1e300, "1×10³⁰⁰")])
def test_fmt_writes_every_float_in_powers_of_ten(x, text):
    """Denormals included: 10**−324 is 0 in floats, so the mantissa is read off the
    decimal text, not divided out."""
    assert fmt(x) == text


def test_the_page_address_is_the_opened_one_with_the_current_link():
    assert page_href("http://h:1/app/?m=500#x", "?m=600&lang=ja") == "http://h:1/app/?m=600&lang=ja"
    assert page_href("http://h/?m=5", None) == "http://h/?m=5"
    assert page_href(None, "?m=6") is None


# ------------------------------------------------------------------------ the number boxes

def test_a_typed_value_commits_like_a_slider_release(client):
    page = open_page(client)
    out = sent(page.set(ids.BOXES["zeta"], value=" 0.7 "))
    assert out[LINK] == encode_query({**defaults(), "zeta": 0.7})    # the link at once
    assert page[SLIDERS["zeta"]] == 0.7 and page[BOXES["zeta"]] == "0.7"
    assert MESSAGE not in out and is_patch(out[FIGURES["locus"]])


@pytest.mark.parametrize("typed", ["3.62e6", "3.62E+06", "3620000"])
def test_the_ba_box_takes_scientific_notation_as_typed(client, typed):
    page = open_page(client, encode_query({**defaults(), "ba": 0.0}))
    out = sent(page.set(ids.BOXES["ba"], value=typed))
    assert parse_query(out[LINK])[0]["ba"] == 3.62e6 and "ba=3.62e6" in out[LINK]
    assert page[SLIDERS["ba"]] == pytest.approx(math.log10(3.62e6), rel=1e-15)
    assert page[BOXES["ba"]] == "3.62e6"
    assert out[BA_LABEL] == "= 3.62×10⁶ kg²"
    # the slider, still where the box put it, keeps the exact value on the next step
    after = sent(page.set(ids.SLIDER_ZETA, value=0.4))
    assert parse_query(after[LINK])[0]["ba"] == 3.62e6


def test_typing_a_ba_turns_the_regulator_on(client):
    page = open_page(client, encode_query({**defaults(), "ba": 0.0}))
    assert page[TOGGLE] == []
    out = sent(page.set(ids.BOXES["ba"], value="1e6"))
    assert out[TOGGLE] == ["on"] and parse_query(out[LINK])[0]["ba"] == 1e6


def test_typing_a_ba_of_0_turns_the_regulator_off_and_it_stays_off(client):
    """0 is not on the b/a slider: a typed 0 is the toggle off (the slider stays where it
    is, for the regulator on again), and the next step keeps it."""
    page = open_page(client)
    out = sent(page.set(ids.BOXES["ba"], value="0"))
    assert out[TOGGLE] == [] and out[BA_LABEL] == "= 0 kg² (regulator off)"
    assert page[SLIDERS["ba"]] == 5.0
    page.set(ids.SLIDER_ZETA, value=0.4)
    assert page[STORE]["params"]["ba"] == 0.0 and page[TOGGLE] == []
    page.set(ids.TOGGLE_CONTROL, value=["on"])         # on again at the slider's b/a
    assert page[STORE]["params"]["ba"] == 1e5 and page[BA_LABEL] == "= 1×10⁵ kg²"


@pytest.mark.parametrize(("box", "typed", "kept", "allowed"), [
    ("ba", "3,62e6", "1×10⁵ kg²", "0 (no control) or 1 to 1×10¹⁰ kg²"),
    ("ba", "", "1×10⁵ kg²", "0 (no control) or 1 to 1×10¹⁰ kg²"),
    ("zeta", "abc", "0.3", "0 to 2 (dimensionless)"),
    ("m", "0.5", "300 kg", "50 to 2000 kg"),
    ("m", "NaN", "300 kg", "50 to 2000 kg"),
    ("f_in", "1e9", "2 Hz", "0.1 to 10 Hz"),
])
def test_a_rejected_box_says_what_was_typed_and_reads_back_the_value_kept(client, box, typed,
                                                                           kept, allowed):
    page = open_page(client)
    out = sent(page.set(ids.BOXES[box], value=typed))
    (line,) = message_lines(out[MESSAGE])
    shown = f"'{typed}'" if typed else "'' (empty)"
    assert f" = {shown} rejected: allowed {allowed}; keeping {kept}" in line, line
    assert LINK not in out and SLIDERS[box] not in out
    assert page[BOXES[box]] == BOXES0[box]                 # the box reads the kept value
    for word in ("None", "nan", "inf", "null", "undefined"):
        assert word not in line.replace("NaN", "") or typed == "NaN", line


def test_a_slider_step_writes_its_box_and_a_six_digit_ba(client):
    page = open_page(client)
    out = sent(page.set(ids.SLIDER_BA, value=5.1))
    assert out[BOXES["ba"]] == "1.25893e5" and "ba=1.25893e5&" in out[LINK]
    assert out[STORE]["params"]["ba"] == 125893.0
    assert not [n for n in ("zeta", "m", "f_n", "f_in") if BOXES[n] in out]
    drag = sent(page.set(ids.SLIDER_M, drag_value=512.0))
    assert drag[BOXES["m"]] == "512" and LINK not in drag


def test_a_tiny_zeta_draws_no_kappa2_beyond_float32_and_says_so(client):
    """ζ = 1.3×10⁻¹⁹⁵ from a link: κ₂ ~ 10¹⁹⁵ is finite in float64, not in the plots'
    float32 arrays (found by tests/test_hostile.py's link fuzzing)."""
    kappa = open_page(client, "?zeta=1.3143816008519286e-195")[FIGURES["kappa"]]
    assert kappa["data"][1]["y"] == []
    notes = " ".join(a["text"] for a in kappa["layout"]["annotations"])
    assert "κ₂ not drawn" in notes and "1.314×10⁻¹⁹⁵" in notes
    lo, hi = kappa["layout"]["yaxis"]["range"]
    assert math.isfinite(lo) and math.isfinite(hi) and hi < 39


@pytest.mark.parametrize("curves", [True, False])
def test_the_locus_sets_its_x_range_and_leaves_the_y_range_to_plotly(curves):
    """The aspect is kept by narrowing the x domain, and the y range is Plotly's own
    (tests/test_browser_figures.py draws it): no y range is ever sent, and the x axis
    carries the "domain" constraint."""
    from suspdash.ui.figures import locus_base, locus_updates
    base = locus_base()["layout"]
    assert base["xaxis"]["constrain"] == "domain" and "range" not in base["yaxis"]
    assert "constrain" not in base["yaxis"] and base["yaxis"]["scaleanchor"] == "x"
    paths = [path for path, _ in locus_updates(Bundle.of(defaults()).live, curves)]
    assert ("layout", "yaxis", "range") not in paths
    assert (("layout", "xaxis", "range") in paths) == curves


# -- what one user action costs and leaves behind ------------------------------------------

@pytest.mark.parametrize("cid, props", [(ids.SLIDER_BA, {"value": 6.0}),
                                        (ids.SLIDER_M, {"value": 450.0}),
                                        (ids.SLIDER_M, {"drag_value": 450.0}),
                                        (ids.BOXES["f_in"], {"value": "3"})])
def test_a_step_on_the_live_tab_is_one_request(client, cid, props):
    """A key press, a drag move and a typed value (which moves its slider: that calls the
    live callback once more, for nothing) cost one live update."""
    page = open_page(client)
    page.idle()
    calls = page.set(cid, **props)
    assert calls[0].live and calls[0].status == 200
    assert all(c.live and c.status == 204 for c in calls[1:])
    assert len(calls) == (2 if cid == ids.BOXES["f_in"] else 1)
    # a settled step on new curves asks for their b/a family (a drag move does not)
    asked = page.idle()
    assert [c.family for c in asked] == (
        [] if "drag_value" in props or cid == ids.SLIDER_BA else [True])


@pytest.mark.parametrize("how", ["opened", "opened with a message", "preset", "Back"])
def test_the_controls_a_link_sets_call_no_second_update(client, how):
    """The sliders, boxes, Z and toggle a link (or a preset) sets call the live callback
    again; it has nothing to do (204) and keeps that update's message and link; so do the
    sliders copying their new value into drag_value."""
    opened = {"opened": "?zeta=0.7&m=450&fn=1.4&ba=3.62e6&fin=1.5&Z=40",
              "opened with a message": "?zeta=abc&m=450&ba=1e99"}.get(how, DEFAULT_QUERY)
    page = open_page(client, opened)
    calls = page.calls
    if how == "preset":
        calls = page.click(preset("Fig. 4-6"))
    elif how == "Back":
        calls = page.set(ids.HISTORY, data={"search": "?zeta=0.5&ba=1e4", "n": 1})
    out = sent(calls)
    moved = [n for n in SLIDER_ORDER if SLIDERS[n] in out]
    assert moved and {n for n in SLIDER_ORDER if BOXES[n] in out} == set(moved)
    # the sliders' call (the b/a slider's is the browser's: it finds the state shown)
    assert any(c.live and c.status == 204 for c in calls) or moved == ["ba"]
    link, message = page[LINK], page[MESSAGE]
    assert bool(message_lines(message)) == (how == "opened with a message")
    for name in moved:
        assert nothing_sent(page.set(ids.SLIDERS[name], drag_value=page[SLIDERS[name]]))
    assert (page[LINK], page[MESSAGE]) == (link, message)


@pytest.mark.parametrize("name, typed, slider", [("ba", "12345", math.log10(12345)),
                                                 ("m", "450", 450.0)])
def test_a_typed_value_is_a_step_that_moves_its_slider(client, name, typed, slider):
    page = open_page(client)
    calls = page.set(ids.BOXES[name], value=typed)
    out = sent(calls)
    assert out[SLIDERS[name]] == pytest.approx(slider, rel=1e-12)
    assert [n for n in SLIDER_ORDER if SLIDERS[n] in out] == [name]
    assert BOXES[name] not in out                      # it reads what was typed
    # the slider set: 204 (the b/a slider's is the browser's, which finds it shown)
    assert [c.changed for c in calls[1:]] == ([] if name == "ba" else [[SLIDERS[name]]])
    assert nothing_sent(page.set(ids.SLIDERS[name], drag_value=page[SLIDERS[name]]))


def test_the_toggle_a_step_ticks_calls_the_live_callback_for_nothing(client):
    page = open_page(client)
    sent(page.set(ids.TOGGLE_CONTROL, value=[]))      # the regulator off: b/a = 0
    assert page[STORE]["params"]["ba"] == 0
    calls = page.set(ids.SLIDER_BA, value=5.1)        # moving b/a turns it on
    out = sent(calls)
    assert out[TOGGLE] == ["on"] and page[STORE]["params"]["ba"] == 125893
    assert [c.changed for c in calls[1:]] == [[TOGGLE]]     # and that call: 204
    out = sent(page.set(ids.TOGGLE_CONTROL, value=[]))    # unticked by hand: b/a = 0
    assert page[STORE]["params"]["ba"] == 0 and "ba=0" in out[LINK]


@pytest.mark.parametrize("steps", [
    [(ids.SLIDER_ZETA, {"value": 0.31})],
    [(ids.SLIDER_BA, {"value": 5.1})],
    [(ids.SLIDER_M, {"value": 290.0})],
    [(ids.SLIDER_FIN, {"value": 2.05})],
    [(ids.SLIDER_BA, {"drag_value": 6.2}), (ids.SLIDER_BA, {"drag_value": 7.4}),
     (ids.SLIDER_BA, {"value": 7.4})],
    [(ids.INPUT_Z, {"value": "-12"}), (ids.TOGGLE_CONTROL, {"value": []}),
     (ids.BOXES["ba"], {"value": "3e8"})],
    [(ids.HISTORY, {"data": {"search": "?zeta=1.2&m=800&fn=3&ba=1e3&fin=0.5&Z=-40", "n": 1}}),
     (ids.SLIDER_FN, {"value": 2.5})],
    [(ids.PRESENT_BUTTON, {"n_clicks": 1}), (ids.SLIDER_BA, {"value": 8.0})],
])
def test_the_patched_page_is_the_page_its_link_opens(client, steps):
    """After any run of steps (Patches applied), the page holds the figures, readouts and
    text alternatives that a page opened at its link is given whole."""
    page = open_page(client)
    for cid, props in steps:
        sent(page.set(cid, **props))
    other = open_page(client, page[LINK])
    for name in FIGURES.values():
        assert drawn(page[name]) == drawn(other[name]), name
    for name in (READOUTS, *ALTS.values(), STORE, BA_LABEL, TOGGLE, *SLIDERS.values(),
                 *BOXES.values(), Z):
        assert page[name] == other[name], name


def drawn(figure: dict) -> dict:
    """The figure as it is drawn: the hover text of a trace with no points (the locus's
    critical b/a where there is none) shows nowhere, and a Patch leaves the last one."""
    fig = copy.deepcopy(figure)
    for trace in fig["data"]:
        if trace.get("x") == []:
            trace.pop("text", None)
    return fig


def test_a_drag_patches_and_its_release_writes_the_link(client):
    page = open_page(client)
    link = page[LINK]
    for v in (5.05, 5.1, 5.15):
        out = sent(page.set(ids.SLIDER_BA, drag_value=v))
        assert LINK not in out and is_patch(out[FIGURES["accel"]])
    out = sent(page.set(ids.SLIDER_BA, value=5.15))      # the same state, a new link
    assert out[LINK] != link and "ba=1.41254e5" in out[LINK]
    # and then nothing is left to do: the same commit again is answered with nothing
    live = page.callback(FIGURES["locus"])
    resp = client.post(UPDATE, json=page.body(live, [SLIDERS["ba"]]))
    assert resp.status_code == 204

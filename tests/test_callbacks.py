"""The one callback, called directly (no browser, no Dash server).

``update(trigger, search, values, drags, Z, toggle, store)`` returns the outputs by
name (``callbacks.OUTPUTS``): the URL's search, the five slider values, Z, the regulator
toggle, the three figures, the readouts, the message, the b/a label, the view store,
the language, the tab and the tabs' stores.
"""

from __future__ import annotations

import base64
import itertools
import json
import math
from types import SimpleNamespace

import numpy as np
import plotly.graph_objects as go
import pytest
from dash import Patch, no_update
from dash._utils import stringify_id
from dash.exceptions import PreventUpdate
from plotly.io.json import to_json_plotly

import suspdash as sd
from suspdash.ui import callbacks, ids
from suspdash.ui.callbacks import _trigger, current_link, read_controls, update
from suspdash.ui.figures import SWEEP_BA, current_points, display_index, display_step
from suspdash.ui.format import fmt
from suspdash.ui.i18n import tr
from suspdash.ui.results import Bundle
from suspdash.ui.urlstate import PRESETS, defaults, encode_query, format_number, parse_query

LAYOUT_VALUES = [0.3, 300.0, 1.0, 5.0, 2.0]   # the sliders as the layout creates them
NO_DRAG = [None] * 5
DEFAULT_QUERY = encode_query(defaults())


def first_render(search: str = DEFAULT_QUERY, trigger: str | None = "url.search"):
    return update(trigger, search, LAYOUT_VALUES, NO_DRAG, 29.42, ["on"], None)


def slider_values(p: dict) -> list[float]:
    return [p["zeta"], p["m"], p["f_n"], math.log10(p["ba"]) if p["ba"] > 0 else 5.0, p["f_in"]]


def operations(patch: Patch) -> dict[tuple, object]:
    """location → assigned value of every operation of a Patch."""
    return {tuple(op["location"]): op["params"].get("value")
            for op in patch.to_plotly_json()["operations"]}


def message_lines(message) -> list[str]:
    if not message:
        return []
    _strong, ul, _close = message
    return [li.children for li in ul.children]


def leaves(outputs) -> list:
    """Every output of a (nested) dict of outputs."""
    if isinstance(outputs, dict):
        return [x for v in outputs.values() for x in leaves(v)]
    return [outputs]


def decode(array: dict) -> np.ndarray:
    return np.frombuffer(base64.b64decode(array["bdata"]), dtype=array["dtype"])


def nonfinite(obj, path: str = "out"):
    """Paths to every NaN or ±inf in an output, typed arrays (bdata) decoded."""
    if hasattr(obj, "to_plotly_json"):        # components, Patch, no_update
        obj = obj.to_plotly_json()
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
    text = to_json_plotly(list(out))
    assert "NaN" not in text and "Infinity" not in text
    bad = nonfinite(list(out))   # to_json_plotly turns NaN into null: look at the values too
    assert not bad, f"non-finite values at {bad[:10]}"


# ------------------------------------------------------------------------------ first render

@pytest.mark.parametrize("trigger", [None, "url.search"])
def test_first_render_returns_full_figures(trigger):
    out = first_render("", trigger)
    assert out["url"] == DEFAULT_QUERY          # an empty link is completed
    assert list(out["sliders"].values()) == LAYOUT_VALUES
    assert out["Z"] == "29.42" and out["toggle"] == ["on"]
    for fig in out["figures"].values():
        assert isinstance(fig, dict) and {"data", "layout"} <= fig.keys()
        go.Figure(fig)                        # plotly accepts it (validation: tests only)
    _locus, kappa, accel = out["figures"].values()
    s = sd.Suspension(300.0, 1.0, 0.3)
    np.testing.assert_allclose(decode(kappa["data"][0]["y"]),
                               sd.regulate(s, SWEEP_BA).kappa1, rtol=1e-6)
    assert len(decode(accel["data"][1]["y"])) == len(decode(accel["data"][1]["x"])) > 100
    assert out["message"] == []
    assert out["ba_label"] == "= 1×10⁵ kg²"


def test_first_render_of_a_complete_link_keeps_it():
    """The link store gets the link as it was opened (the address bar is left as it is:
    assets/suspdash.js writes it only when it differs)."""
    out = first_render("?zeta=0.5&m=400&fn=1.5&ba=1e6&fin=3&Z=10")
    assert out["url"] == "?zeta=0.5&m=400&fn=1.5&ba=1e6&fin=3&Z=10"
    assert list(out["sliders"].values()) == [0.5, 400.0, 1.5, 6.0, 3.0] and out["Z"] == "10"
    assert out["boxes"] == {"zeta": "0.5", "m": "400", "f_n": "1.5", "ba": "1e6", "f_in": "3"}


def test_store_keys():
    store = first_render()["store"]
    assert store == {"curves": [300.0, 1.0, 0.3], "grid": [300.0, 1.0, 0.3, 2.0, 29.42, 4],
                     "lang": "en", "params": defaults(), "present": False, "msg": False}


def test_a_step_resends_only_what_it_changed():
    """A ζ step keeps the b/a label, the toggle and the (empty) message as they are; a b/a
    step changes the label, and the toggle only when it was off."""
    store = first_render()["store"]
    zeta = update("slider-zeta.value", DEFAULT_QUERY, [0.5, *LAYOUT_VALUES[1:]], [None] * 5,
                  29.42, ["on"], store)
    assert zeta["ba_label"] is no_update and zeta["toggle"] is no_update
    assert zeta["message"] is no_update
    values = [*LAYOUT_VALUES[:3], 6.0, LAYOUT_VALUES[4]]
    ba = update("slider-ba.value", DEFAULT_QUERY, values, [None] * 5, 29.42, ["on"], store)
    assert ba["ba_label"] == "= 1×10⁶ kg²" and ba["toggle"] is no_update
    off = update("toggle-control.value", DEFAULT_QUERY, LAYOUT_VALUES, [None] * 5, 29.42, [], store)
    assert off["store"]["params"]["ba"] == 0.0
    again = update("slider-ba.value", DEFAULT_QUERY, values, [None] * 5, 29.42, [],
                   off["store"])
    assert again["toggle"] == ["on"] and again["ba_label"] == "= 1×10⁶ kg²"
    # a message shown is cleared by the next good step, and only then
    bad = update("input-Z.value", DEFAULT_QUERY, LAYOUT_VALUES, [None] * 5, "x", ["on"], store)
    assert bad["message"] and bad["store"]["msg"] is True
    good = update("input-Z.value", DEFAULT_QUERY, LAYOUT_VALUES, [None] * 5, 29.42, ["on"],
                  bad["store"])
    assert good["message"] == [] and good["store"]["msg"] is False


def test_the_link_read_is_the_link_stores_after_the_first_render():
    assert current_link("slider-m.value", None, "?m=500", "?m=600", {"lang": "en"}) == \
        ("slider-m.value", "?m=600")
    assert current_link(None, None, "?m=500", None, None) == (None, "?m=500")
    # a forged history value reads as no link
    assert current_link("history-store.data", ["?m=3"], "?m=500", "?m=600", {}) == \
        ("url.search", "")


def test_a_sync_before_anything_is_rendered_renders_everything():
    """The sliders copy value into drag_value when they mount. If that call supersedes the
    first render in the browser (store still None), it must render, not PreventUpdate."""
    out = update("slider-m.drag_value", DEFAULT_QUERY, LAYOUT_VALUES, LAYOUT_VALUES, 29.42,
                 ["on"], None)
    assert all(isinstance(fig, dict) for fig in out["figures"].values())
    assert out["readouts"]


# ----------------------------------------------------------------------------- slider changes

def test_slider_change_patches_and_writes_the_url():
    store = first_render()["store"]
    values = [0.3, 300.0, 1.0, 6.0, 2.0]
    out = update("slider-ba.value", DEFAULT_QUERY, values, NO_DRAG, 29.42, ["on"], store)
    assert out["url"] == encode_query({**defaults(), "ba": 1e6})
    assert all(v is no_update for v in out["sliders"].values()) and out["Z"] is no_update
    assert out["toggle"] is no_update      # on already (b/a was 10⁵)
    assert all(isinstance(fig, Patch) for fig in out["figures"].values())
    locus = operations(out["figures"]["locus"])
    assert ("data", 0, "x") not in locus      # b/a alone moves the marker, not the branches
    poles = sd.regulate(sd.Suspension(300.0, 1.0, 0.3), 1e6).poles
    assert ("data", 3, "x") not in locus      # the markers are shapes: a layout change
    marks = current_points(locus[("layout", "shapes")])
    assert [x for x, _ in marks] == pytest.approx(poles.real.tolist(), rel=1e-12)
    assert [y for _, y in marks] == pytest.approx(poles.imag.tolist(), rel=1e-12)
    accel = operations(out["figures"]["accel"])
    assert ("data", 0, "y") not in accel      # the passive response stays
    assert out["ba_label"] == "= 1×10⁶ kg²"


def test_drag_value_change_patches_without_writing_the_url():
    store = first_render()["store"]
    drags = [0.3, 500.0, 1.0, 5.0, 2.0]
    out = update("slider-m.drag_value", DEFAULT_QUERY, LAYOUT_VALUES, drags, 29.42, ["on"],
                 store)
    assert out["url"] is no_update
    assert all(isinstance(fig, Patch) for fig in out["figures"].values())
    kappa = operations(out["figures"]["kappa"])
    expected = sd.regulate(sd.Suspension(500.0, 1.0, 0.3), SWEEP_BA).kappa1
    np.testing.assert_allclose(decode(kappa[("data", 0, "y")]), expected, rtol=1e-6)
    assert out["store"]["curves"] == [500.0, 1.0, 0.3]


@pytest.mark.parametrize("drag", [300.0, None])
def test_drag_value_equal_to_value_is_no_update(drag):
    store = first_render()["store"]
    drags = [None, drag, None, None, None]
    with pytest.raises(PreventUpdate):
        update("slider-m.drag_value", DEFAULT_QUERY, LAYOUT_VALUES, drags, 29.42, ["on"], store)


def test_read_controls_takes_the_dragged_slider_and_the_toggle():
    values, drags = [0.3, 300.0, 1.0, 6.0, 2.0], [0.3, 800.0, 1.0, 7.0, 2.0]
    p, msgs = read_controls("slider-m.drag_value", DEFAULT_QUERY, values, drags, 29.42, ["on"])
    assert p == {**defaults(), "m": 800.0, "ba": 1e6} and msgs == []
    p, _ = read_controls("slider-zeta.value", DEFAULT_QUERY, values, NO_DRAG, 29.42, [])
    assert p["ba"] == 0.0                      # regulator off
    p, _ = read_controls("slider-ba.value", DEFAULT_QUERY, values, NO_DRAG, 29.42, [])
    assert p["ba"] == 1e6                      # moving b/a turns it back on


# ---------------------------------------------------------------------------- Back / Forward

def test_back_sets_the_controls_and_the_link_store():
    """Back/Forward (the history store, read as a link change): the controls follow the
    link, and the link store holds it again (the address bar has it already)."""
    store = first_render()["store"]
    p = {"zeta": 0.7, "m": 1200.0, "f_n": 2.5, "ba": 1e8, "f_in": 4.0, "Z": -5.0}
    trigger, search = current_link("history-store.data", {"search": encode_query(p), "n": 1},
                                   "?m=5", DEFAULT_QUERY, store)
    assert (trigger, search) == ("url.search", encode_query(p))
    out = update(trigger, search, LAYOUT_VALUES, NO_DRAG, 29.42, ["on"], store)
    assert out["url"] == encode_query(p)
    assert list(out["sliders"].values()) == pytest.approx(slider_values(p), rel=1e-12)
    assert out["Z"] == "-5" and out["toggle"] == ["on"]
    assert all(isinstance(fig, Patch) for fig in out["figures"].values())
    step = out["store"]["grid"][-1]
    assert out["store"] == {"curves": [1200.0, 2.5, 0.7],
                            "grid": [1200.0, 2.5, 0.7, 4.0, -5.0, step],
                          "lang": "en", "params": p, "present": False, "msg": False}


def test_url_trigger_with_regulator_off_unticks_the_toggle():
    store = first_render()["store"]
    out = update("url.search", encode_query({**defaults(), "ba": 0.0}), LAYOUT_VALUES, NO_DRAG,
                 29.42, ["on"], store)
    assert out["toggle"] == [] and out["ba_label"] == "= 0 kg² (regulator off)"


# ------------------------------------------------------------------------------------- Z

@pytest.mark.parametrize("Z", [None, "abc", "", 2e6, -1e7, float("nan"), float("inf")])
def test_invalid_Z_is_named_and_the_url_keeps_its_Z(Z):
    query = encode_query({**defaults(), "Z": 10.0})
    store = first_render(query)["store"]
    out = update("input-Z.value", query, LAYOUT_VALUES, NO_DRAG, Z, ["on"], store)
    lines = message_lines(out["message"])
    assert len(lines) == 1, lines
    assert lines[0].startswith("Z = "), lines
    assert "−1×10⁶ to 1×10⁶ N" in lines[0], lines      # the range and the unit
    assert lines[0].endswith("; keeping 10 N"), lines
    assert out["url"] is no_update                   # the link still says Z = 10
    assert out["Z"] == "10"                          # and so does the box again
    for word in ("None", "nan", "NaN", "inf", "null", "undefined"):
        assert word not in lines[0], lines
    assert out["store"]["grid"][4] == 10.0                # Z in the grid key


def test_valid_Z_is_written_to_the_url():
    store = first_render()["store"]
    out = update("input-Z.value", DEFAULT_QUERY, LAYOUT_VALUES, NO_DRAG, -100, ["on"], store)
    assert out["url"] == encode_query({**defaults(), "Z": -100.0})
    assert out["message"] is no_update     # none shown before, none now


# ---------------------------------------------------------------------------------- presets

def preset_trigger(name: str) -> str:
    return stringify_id({"type": ids.PRESET, "index": name}) + ".n_clicks"


def test_preset_trigger_string():
    assert preset_trigger("Fig. 4-2") == '{"index":"Fig. 4-2","type":"preset"}.n_clicks'

    ctx = SimpleNamespace(triggered=[{"prop_id": preset_trigger("Fig. 4-2"), "value": 1}],
                          inputs={})
    assert _trigger(ctx) == '{"index":"Fig. 4-2","type":"preset"}.n_clicks'


def test_trigger_prefers_a_slider_commit_and_skips_mount_syncs():
    commit = SimpleNamespace(
        triggered=[{"prop_id": "slider-m.drag_value", "value": 500},
                   {"prop_id": "slider-m.value", "value": 500}],
        inputs={"slider-m.value": 500})
    assert _trigger(commit) == "slider-m.value"
    mount = SimpleNamespace(
        triggered=[{"prop_id": "slider-zeta.drag_value", "value": 0.3},
                   {"prop_id": "slider-m.drag_value", "value": 700}],
        inputs={"slider-zeta.value": 0.3, "slider-m.value": 300})
    assert _trigger(mount) == "slider-m.drag_value"
    assert _trigger(SimpleNamespace(triggered=[{"prop_id": ".", "value": None}],
                                    inputs={})) is None


@pytest.mark.parametrize("name", [*PRESETS, "defaults"])
def test_preset_sets_controls_and_url(name):
    store = first_render("?zeta=0.5&m=400&fn=1.5&ba=1e6&fin=3&Z=10")["store"]
    p = PRESETS.get(name, defaults())
    out = update(preset_trigger(name), "?zeta=0.5&m=400&fn=1.5&ba=1e6&fin=3&Z=10",
                 [0.5, 400.0, 1.5, 6.0, 3.0], NO_DRAG, 10.0, ["on"], store)
    assert out["url"] == encode_query(p)
    assert list(out["sliders"].values()) == pytest.approx(slider_values(p), rel=1e-12)
    assert out["Z"] == format_number(p["Z"])
    assert out["toggle"] == (["on"] if p["ba"] > 0 else [])
    assert out["ba_label"] == ("= 0 kg² (regulator off)" if p["ba"] == 0
                               else f"= {fmt(p['ba'])} kg²")


def test_fig_4_5_plots_the_passive_response_twice():
    store = first_render()["store"]
    out = update(preset_trigger("Fig. 4-5"), DEFAULT_QUERY, LAYOUT_VALUES, NO_DRAG, 29.42,
                 ["on"], store)
    accel = operations(out["figures"]["accel"])
    locus = operations(out["figures"]["locus"])
    t = sd.response_grid(sd.regulate(sd.Suspension(300.0, 1.0, 0.3), SWEEP_BA), 2.0)
    t = t[display_index(t, 0.25, display_step(Bundle.of(PRESETS["Fig. 4-5"]).live))]
    passive = sd.half_sine_response(sd.Suspension(300.0, 1.0, 0.3), 0.0, 2.0, 29.42, t)
    np.testing.assert_allclose(decode(accel[("data", 1, "y")]), passive.acceleration,
                               rtol=1e-6, atol=1e-6 * np.max(np.abs(passive.acceleration)))
    assert current_points(locus[("layout", "shapes")]) == []   # no current-b/a marker


# ------------------------------------------------------------------------- no NaN, no inf

CORNERS = list(itertools.product((0.0, 2.0), (50.0, 2000.0), (0.2, 5.0), (0.0, 1.0, 1e10),
                                 (0.1, 10.0), (-1e6, 1e6)))


@pytest.mark.parametrize(("zeta", "m", "f_n", "ba", "f_in", "Z"), CORNERS)
def test_outputs_are_finite_at_the_slider_extremes(zeta, m, f_n, ba, f_in, Z):
    p = {"zeta": zeta, "m": m, "f_n": f_n, "ba": ba, "f_in": f_in, "Z": Z}
    query = encode_query(p)
    assert parse_query(query) == (p, [])
    full = first_render(query)
    assert_all_finite(full)
    # and as a Patch, arriving from the defaults (Back to this link)
    patch = update("url.search", query, LAYOUT_VALUES, NO_DRAG, 29.42, ["on"],
                   first_render()["store"])
    assert_all_finite(patch)


@pytest.mark.parametrize("zeta", [0.0, 0.01, 1.0, 2.0])
def test_outputs_are_finite_when_zeta_moves(zeta):
    store = first_render()["store"]
    values = [zeta, 300.0, 1.0, 5.0, 2.0]
    out = update("slider-zeta.value", DEFAULT_QUERY, values, NO_DRAG, 29.42, ["on"], store)
    assert_all_finite(out)
    assert_all_finite(update("slider-zeta.drag_value", DEFAULT_QUERY, LAYOUT_VALUES, values,
                             29.42, ["on"], store))


# ------------------------------------------------------------------ language, tab, stores

def test_switching_the_language_redraws_everything_and_writes_lang_to_the_url():
    store = first_render()["store"]
    out = update("lang-switch.value", DEFAULT_QUERY, LAYOUT_VALUES, NO_DRAG, 29.42, ["on"],
                 store, "ja", "live")
    assert out["url"] == DEFAULT_QUERY + "&lang=ja"
    # full figures, not Patches
    assert all(isinstance(fig, dict) for fig in out["figures"].values())
    assert (out["figures"]["kappa"]["layout"]["title"]["text"]
            == "b/a に対するゲイン倍率 κ₁, κ₂ (3·3)")
    assert out["store"]["lang"] == "ja"
    # the same numbers in both languages
    en = first_render()
    for fig_ja, fig_en in zip(out["figures"].values(), en["figures"].values(), strict=True):
        for tr_ja, tr_en in zip(fig_ja["data"], fig_en["data"], strict=True):
            for key in ("x", "y"):
                assert tr_ja.get(key) == tr_en.get(key)
    # the next slider move in Japanese only patches
    out2 = update("slider-ba.value", out["url"], [0.3, 300, 1, 6.0, 2], NO_DRAG, 29.42, ["on"],
                  out["store"], "ja", "live")
    assert all(isinstance(fig, Patch) for fig in out2["figures"].values())
    assert out2["url"] == "?zeta=0.3&m=300&fn=1&ba=1e6&fin=2&Z=29.42&lang=ja"


def test_a_tab_change_only_writes_the_link():
    store = first_render()["store"]
    out = update("tabs.value", DEFAULT_QUERY, LAYOUT_VALUES, NO_DRAG, 29.42, ["on"], store,
                 "en", "paper")
    assert out["url"] == DEFAULT_QUERY + "&view=paper"
    rest = {k: v for k, v in out.items() if k not in ("url", "tab_stores")}
    assert all(o is no_update for o in leaves(rest))
    tabs = out["tab_stores"]                                          # the paper tab's state
    assert tabs["paper"] == store and (tabs["equations"], tabs["design"]) == (no_update,
                                                                              no_update)


def test_only_the_tab_shown_gets_the_state():
    for view, shown in (("live", (False, False, False)), ("paper", (True, False, False)),
                        ("equations", (False, True, False)), ("design", (False, False, True))):
        out = first_render(DEFAULT_QUERY + ("" if view == "live" else f"&view={view}"))
        assert [o is not no_update for o in out["tab_stores"].values()] == list(shown), view
        if view != "live":
            assert out["tab_stores"][view] == out["store"]
        moved = update("slider-ba.value", out["url"] if out["url"] is not no_update else
                       DEFAULT_QUERY, [0.3, 300, 1, 6.0, 2], NO_DRAG, 29.42, ["on"], out["store"],
                       "en", view)
        assert [o is not no_update for o in moved["tab_stores"].values()] == list(shown), view


def test_a_link_sets_the_language_and_the_tab():
    out = first_render(DEFAULT_QUERY + "&lang=ja&view=equations")
    assert [out["lang"], out["view"]] == ["ja", "equations"]
    out = first_render(DEFAULT_QUERY + "&lang=xx")
    assert [out["lang"], out["view"]] == ["en", "live"]
    assert any("lang = 'xx' rejected" in line for line in message_lines(out["message"]))


@pytest.mark.parametrize("data", [None, 3, "x", {}, {"params": "x"}, {"params": {"m": "heavy"}},
                                  {"params": {"m": 1e9, "zeta": float("nan")}, "lang": 5},
                                  {"params": {"m": [1, 2]}, "lang": "ja"}])
def test_the_tab_stores_are_validated_again(data):
    from suspdash.ui.callbacks import params_from_store
    params, lang = params_from_store(data)
    expected = defaults()
    assert params == expected
    assert lang == ("ja" if isinstance(data, dict) and data.get("lang") == "ja" else "en")


def test_the_tab_store_keeps_valid_values():
    from suspdash.ui.callbacks import params_from_store
    p = {"zeta": 0.0, "m": 2000.0, "f_n": 0.2, "ba": 0.0, "f_in": 10.0, "Z": -3.0}
    assert params_from_store({"params": p, "lang": "ja"}) == (p, "ja")


def test_a_ba_that_is_no_exact_power_of_ten_survives_other_changes():
    query = "?zeta=0.45&m=420&fn=1.3&ba=3e4&fin=1.5&Z=20"
    store = first_render(query)["store"]
    values = [0.45, 420.0, 1.3, math.log10(3e4), 1.5]
    out = update("slider-zeta.value", query, [0.5, *values[1:]], NO_DRAG, 20.0, ["on"], store)
    assert out["url"] == "?zeta=0.5&m=420&fn=1.3&ba=30000&fin=1.5&Z=20"
    out = update("lang-switch.value", query, values, NO_DRAG, 20.0, ["on"], store, "ja")
    assert out["url"] == "?zeta=0.45&m=420&fn=1.3&ba=30000&fin=1.5&Z=20&lang=ja"
    # moving the b/a slider itself takes the slider's value
    out = update("slider-ba.value", query, [*values[:3], 4.5, 1.5], NO_DRAG, 20.0, ["on"], store)
    assert parse_query(out["url"])[0]["ba"] == 31622.8     # 10**4.5 to 6 digits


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
def test_the_readouts_are_each_state_s_own_tables(lang):
    """A first render, a link, b/a steps and a ζ step: each sends the whole readout data
    of the state its store names, and its k₁ and passive peak are the core's."""
    from suspdash.ui.readouts import readout_data
    out = update(None, DEFAULT_QUERY + ("&lang=ja" if lang == "ja" else ""), LAYOUT_VALUES,
                 NO_DRAG, 29.42, ["on"], None)
    p = {"zeta": 0.0, "m": 1200.0, "f_n": 2.5, "ba": 1e9, "f_in": 4.0, "Z": -5.0}
    steps = [("url.search", None), ("slider-ba", [0.3, 300, 1, 6.5, 2]),
             ("slider-ba", [0.3, 300, 1, 2.0, 2]), ("slider-zeta", [0.9, 300, 1, 2.0, 2]),
             ("slider-ba", [0.9, 300, 1, 9.0, 2])]
    seen = [out["readouts"]]
    for sid, values in steps:
        if values is None:
            out = update(sid, encode_query(p, lang=lang), LAYOUT_VALUES, NO_DRAG, 29.42,
                         ["on"], out["store"], lang)
        else:
            out = update(f"{sid}.value", out["url"], values, NO_DRAG, 29.42, ["on"],
                         out["store"], lang)
        params = dict(out["store"]["params"])
        res = Bundle.of(params).live
        assert out["readouts"] == readout_data(res, lang)
        rows = {r[0]: r[1] for t in out["readouts"] for r in t["rows"]}
        s = sd.Suspension(params["m"], params["f_n"], params["zeta"])
        assert rows["k₁ (3·2)"] == [fmt(float(sd.regulate(s, params["ba"]).k1))]
        passive = sd.response_metrics(sd.half_sine_response(
            s, 0.0, params["f_in"], params["Z"], res.uncontrolled.t)).peak_acceleration
        assert rows[tr(lang, "ro_peak_acc")][1] == fmt(passive)
        seen.append(out["readouts"])
    assert len({json.dumps(d) for d in seen}) == len(seen)     # every state its own


def test_slider_moves_keep_the_design_settings_in_the_link():
    query = DEFAULT_QUERY + "&view=design&cost=stroke&sigma=2&wk=0"
    out = first_render(query)
    assert out["url"] == query                           # a complete link is kept
    moved = update("slider-ba.value", query, [0.3, 300, 1, 6.0, 2], NO_DRAG, 29.42, ["on"],
                   out["store"], "en", "design")
    assert moved["url"] == ("?zeta=0.3&m=300&fn=1&ba=1e6&fin=2&Z=29.42&view=design"
                          "&cost=stroke&sigma=2&wk=0")
    assert moved["tab_stores"]["design"] == moved["store"]     # the design tab gets the state


@pytest.mark.parametrize("x, text", [(5e-324, "4.941×10⁻³²⁴"), (-2.5e-7, "−2.5×10⁻⁷"),
                                     (99995.0, "99995"), (123456.0, "1.235×10⁵"),
                                     (9.9996e9, "1×10¹⁰"), (1e300, "1×10³⁰⁰")])
def test_fmt_writes_every_float_in_powers_of_ten(x, text):
    """Denormals included: 10**−324 is 0 in floats, so the mantissa is read off the
    decimal text, not divided out."""
    assert fmt(x) == text


def test_a_denormal_Z_is_drawn_not_a_crash():
    store = first_render()["store"]
    out = update("input-Z.value", DEFAULT_QUERY, LAYOUT_VALUES, NO_DRAG, 5e-324, ["on"], store)
    assert out["store"]["params"]["Z"] == 5e-324 and "4.941×10⁻³²⁴" in out["alt"]["accel"]


def test_the_page_address_is_the_opened_one_with_the_current_link():
    from suspdash.ui.callbacks import page_href
    assert page_href("http://h:1/app/?m=500#x", "?m=600&lang=ja") == "http://h:1/app/?m=600&lang=ja"
    assert page_href("http://h/?m=5", None) == "http://h/?m=5"
    assert page_href(None, "?m=6") is None


# ------------------------------------------------------------------------ the number boxes

BOXES0 = {"zeta": "0.3", "m": "300", "f_n": "1", "ba": "1e5", "f_in": "2"}


def test_a_typed_value_commits_like_a_slider_release():
    store = first_render()["store"]
    out = update("input-zeta.value", DEFAULT_QUERY, LAYOUT_VALUES, NO_DRAG, 29.42, ["on"],
                 store, boxes={**BOXES0, "zeta": " 0.7 "})
    assert out["url"] == encode_query({**defaults(), "zeta": 0.7})    # the link at once
    assert out["sliders"]["zeta"] == 0.7 and out["boxes"]["zeta"] == "0.7"
    assert out["message"] is no_update and isinstance(out["figures"]["locus"], Patch)


@pytest.mark.parametrize("typed", ["3.62e6", "3.62E+06", "3620000"])
def test_the_ba_box_takes_scientific_notation_as_typed(typed):
    store = first_render()["store"]
    out = update("input-ba.value", DEFAULT_QUERY, LAYOUT_VALUES, NO_DRAG, 29.42, [], store,
                 boxes={**BOXES0, "ba": typed})
    assert parse_query(out["url"])[0]["ba"] == 3.62e6 and "ba=3.62e6" in out["url"]
    assert out["sliders"]["ba"] == pytest.approx(math.log10(3.62e6), rel=1e-15)
    assert out["boxes"]["ba"] == "3.62e6"
    assert out["ba_label"] == "= 3.62×10⁶ kg²"
    # the slider, still where the box put it, keeps the exact value on the next step
    after = update("slider-zeta.value", out["url"],
                   [0.4, 300.0, 1.0, out["sliders"]["ba"], 2.0], NO_DRAG, 29.42, ["on"],
                   out["store"], boxes={**BOXES0, "ba": "3.62e6"})
    assert parse_query(after["url"])[0]["ba"] == 3.62e6


def test_typing_a_ba_turns_the_regulator_on():
    store = first_render(encode_query({**defaults(), "ba": 0.0}))["store"]
    out = update("input-ba.value", encode_query({**defaults(), "ba": 0.0}), LAYOUT_VALUES,
                 NO_DRAG, 29.42, [], store, boxes={**BOXES0, "ba": "1e6"})
    assert out["toggle"] == ["on"] and parse_query(out["url"])[0]["ba"] == 1e6


@pytest.mark.parametrize(("box", "typed", "kept", "allowed"), [
    ("ba", "3,62e6", "1×10⁵ kg²", "0 (no control) or 1 to 1×10¹⁰ kg²"),
    ("ba", "", "1×10⁵ kg²", "0 (no control) or 1 to 1×10¹⁰ kg²"),
    ("zeta", "abc", "0.3", "0 to 2 (dimensionless)"),
    ("m", "0.5", "300 kg", "50 to 2000 kg"),
    ("m", "NaN", "300 kg", "50 to 2000 kg"),
    ("f_in", "1e9", "2 Hz", "0.1 to 10 Hz"),
])
def test_a_rejected_box_says_what_was_typed_and_reads_back_the_value_kept(box, typed, kept,
                                                                           allowed):
    store = first_render()["store"]
    out = update(f"{ids.BOXES[box]}.value", DEFAULT_QUERY, LAYOUT_VALUES, NO_DRAG, 29.42,
                 ["on"], store, boxes={**BOXES0, box: typed})
    (line,) = message_lines(out["message"])
    shown = f"'{typed}'" if typed else "'' (empty)"
    assert f" = {shown} rejected: allowed {allowed}; keeping {kept}" in line, line
    assert out["url"] is no_update and out["sliders"][box] is no_update
    assert out["boxes"][box] == BOXES0[box]                 # the box reads the kept value
    for word in ("None", "nan", "inf", "null", "undefined"):
        assert word not in line.replace("NaN", "") or typed == "NaN", line


def test_a_slider_step_writes_its_box_and_a_six_digit_ba():
    store = first_render()["store"]
    values = [*LAYOUT_VALUES[:3], 5.01, LAYOUT_VALUES[4]]
    out = update("slider-ba.value", DEFAULT_QUERY, values, NO_DRAG, 29.42, ["on"], store,
                 boxes=BOXES0)
    assert out["boxes"]["ba"] == "1.02329e5" and "ba=1.02329e5&" in out["url"]
    assert out["store"]["params"]["ba"] == 102329.0
    assert all(out["boxes"][n] is no_update for n in ("zeta", "m", "f_n", "f_in"))
    drag = update("slider-m.drag_value", DEFAULT_QUERY, LAYOUT_VALUES,
                  [None, 512.0, None, None, None], 29.42, ["on"], store, boxes=BOXES0)
    assert drag["boxes"]["m"] == "512" and drag["url"] is no_update


def test_defaults_resets_the_design_settings_and_a_figure_preset_keeps_them():
    query = DEFAULT_QUERY + "&view=design&cost=stroke&sigma=2&wk=0"
    store = first_render(query)["store"]
    out = update(preset_trigger("defaults"), query, LAYOUT_VALUES, NO_DRAG, 29.42, ["on"],
                 store, "en", "design")
    assert out["url"] == DEFAULT_QUERY + "&view=design"
    out = update(preset_trigger("Fig. 4-6"), query, LAYOUT_VALUES, NO_DRAG, 29.42, ["on"],
                 store, "en", "design")
    assert out["url"].endswith("&view=design&cost=stroke&sigma=2&wk=0")


def test_a_tiny_zeta_draws_no_kappa2_beyond_float32_and_says_so():
    """ζ = 1.3×10⁻¹⁹⁵ from a link: κ₂ ~ 10¹⁹⁵ is finite in float64, not in the plots'
    float32 arrays (found by tests/test_hostile.py's link fuzzing)."""
    out = first_render("?zeta=1.3143816008519286e-195")
    kappa = out["figures"]["kappa"]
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


# -- the step callback (the sliders) and the main callback (everything else) ---------------

def browser_values(values: list[float], drags=None) -> tuple[dict, dict]:
    """The sliders' value and drag_value by name, as the callbacks get them."""
    names = callbacks.SLIDER_ORDER
    return dict(zip(names, values, strict=True)), dict(zip(names, drags or [None] * 5,
                                                           strict=True))


def wire(value) -> str:
    """``value`` as JSON, no_update, Patches and components named."""
    return json.dumps(value, sort_keys=True, default=lambda o: "<no_update>" if o is no_update
                      else o.to_plotly_json())


class Browser:
    """The controls a page holds, the outputs of each call applied to them."""

    def __init__(self, link: str = DEFAULT_QUERY) -> None:
        self.values, self.drags = browser_values(list(LAYOUT_VALUES))
        self.boxes = {n: format_number(v) for n, v in
                      zip(callbacks.SLIDER_ORDER, (0.3, 300, 1, 1e5, 2), strict=True)}
        self.Z, self.toggle, self.store, self.link = "29.42", ["on"], None, None
        self.opened = link
        self.lang, self.view, self.history = "en", "live", None

    def apply(self, out: dict) -> None:
        for name, v in out.get("sliders", {}).items():
            if v is not no_update:
                self.values[name] = v
        for name, v in out["boxes"].items():
            if v is not no_update:
                self.boxes[name] = v
        for key, attr in (("store", "store"), ("url", "link"), ("toggle", "toggle"),
                          ("Z", "Z")):
            if out.get(key, no_update) is not no_update:
                setattr(self, attr, out[key])

    def main(self, trigger: str | None, **controls) -> dict:
        for k, v in controls.items():
            setattr(self, k, v)
        out = callbacks.main_call(trigger, self.history, self.values, self.drags, self.Z,
                                  self.boxes, self.toggle, None, self.lang, self.view, None,
                                  self.store, self.opened, self.link)
        self.apply(out)
        return out

    def step(self, trigger: str) -> dict:
        out = callbacks.step_call(trigger, self.values, self.drags, self.Z, self.boxes,
                                  self.toggle, self.lang, self.view, self.store, self.opened,
                                  self.link)
        self.apply(out)
        return out


def test_the_step_callback_has_the_sliders_and_boxes_only_and_shares_the_main_outputs():
    def flat(group):
        return [o for v in group.values() for o in (flat(v) if isinstance(v, dict) else [v])]

    step_in = {f"{i.component_id}.{i.component_property}" for i in flat(callbacks.STEP_INPUTS)}
    assert step_in == {f"{sid}.{p}" for sid in ids.SLIDERS.values()
                       for p in ("value", "drag_value")} | {f"{bid}.value"
                                                            for bid in ids.BOXES.values()}
    main_in = {f"{i.component_id}.{i.component_property}" for i in flat(callbacks.INPUTS)}
    assert not main_in & step_in                       # a key press calls one callback
    for key, group in callbacks.STEP_OUTPUTS.items():
        for out, mine in zip(flat({key: callbacks.OUTPUTS[key]}), flat({key: group}),
                             strict=True):
            assert (out.component_id, out.component_property) == \
                (mine.component_id, mine.component_property) and mine.allow_duplicate


def test_the_first_render_is_the_main_callback_s():
    b = Browser()
    with pytest.raises(PreventUpdate):       # a slider's mount-time sync before it
        b.step(f"{ids.SLIDER_M}.drag_value")
    out = b.main(None)
    assert not isinstance(out["figures"]["locus"], Patch)
    # the default link leaves the sliders where the layout put them: no step follows
    assert all(v is no_update for v in out["sliders"].values())


@pytest.mark.parametrize("trigger, controls", [
    (None, {"opened": "?zeta=0.7&m=450&fn=1.4&ba=3.62e6&fin=1.5&Z=40"}),
    (None, {"opened": "?zeta=abc&m=450&ba=1e99"}),                     # with a message
    (preset_trigger("Fig. 4-6"), {}),
    (f"{ids.HISTORY}.data", {"history": {"search": "?zeta=0.5&ba=1e4", "n": 1}}),
])
def test_a_slider_the_main_callback_sets_calls_no_step(trigger, controls):
    """The sliders and boxes it sets call the step callback, which has nothing to do
    (204): it keeps the call's message and its link."""
    b = Browser()
    if trigger is not None:
        b.main(None)
    out = b.main(trigger, **controls)
    moved = [n for n, v in out["sliders"].items() if v is not no_update]
    assert moved and {n for n, v in out["boxes"].items() if v is not no_update} == set(moved)
    for name in moved:
        for changed in (f"{ids.SLIDERS[name]}.value", f"{ids.BOXES[name]}.value"):
            with pytest.raises(PreventUpdate):
                b.step(changed)
        with pytest.raises(PreventUpdate):     # the slider copying value to drag_value
            b.drags[name] = b.values[name]
            b.step(f"{ids.SLIDERS[name]}.drag_value")


@pytest.mark.parametrize("name, typed, slider", [("ba", "12345", math.log10(12345)),
                                                 ("m", "450", 450.0)])
def test_a_typed_value_is_a_step_that_moves_its_slider(name, typed, slider):
    b = Browser()
    b.main(None)
    b.boxes[name] = typed
    out = b.step(f"{ids.BOXES[name]}.value")
    assert out["sliders"][name] == pytest.approx(slider, rel=1e-12)
    assert all(v is no_update for n, v in out["sliders"].items() if n != name)
    assert out["boxes"][name] is no_update          # it reads what was typed
    with pytest.raises(PreventUpdate):               # the slider's sync after it
        b.drags[name] = b.values[name]
        b.step(f"{ids.SLIDERS[name]}.drag_value")


def test_the_toggle_the_step_ticks_calls_the_main_callback_for_nothing():
    b = Browser()
    b.main(None)
    b.main(f"{ids.TOGGLE_CONTROL}.value", toggle=[])      # the regulator off: b/a = 0
    assert b.store["params"]["ba"] == 0
    b.values["ba"] = 5.01
    out = b.step(f"{ids.SLIDER_BA}.value")           # moving b/a turns it on
    assert out["toggle"] == ["on"] and b.store["params"]["ba"] == 102329
    with pytest.raises(PreventUpdate):
        b.main(f"{ids.TOGGLE_CONTROL}.value")
    out = b.main(f"{ids.TOGGLE_CONTROL}.value", toggle=[])   # unticked by hand: b/a = 0
    assert b.store["params"]["ba"] == 0 and "ba=0" in out["url"]


@pytest.mark.parametrize("name, delta", [("zeta", 0.01), ("ba", 0.01), ("m", -10.0),
                                         ("f_in", 0.05)])
def test_a_key_press_through_the_step_callback_is_the_main_callback_s_step(name, delta):
    b = Browser()
    b.main(None)
    b.values[name] = round(b.values[name] + delta, 6)
    b.drags[name] = b.values[name]
    trigger = f"{ids.SLIDERS[name]}.value"
    before = dict(vars(b))
    out = b.step(trigger)
    assert set(out) == set(callbacks.STEP_OUTPUTS)
    full = update(trigger, before["link"], [before["values"][n] for n in callbacks.SLIDER_ORDER],
                  [before["drags"][n] for n in callbacks.SLIDER_ORDER], before["Z"],
                  before["toggle"], before["store"], "en", "live", before["boxes"])
    same = {k: wire(v) for k, v in out.items() if v is not no_update}
    assert same == {k: wire(full[k]) for k in out if full[k] is not no_update}
    assert set(same) >= {"url", "figures", "readouts", "store", "alt"}
    assert all(v is no_update for v in full["sliders"].values())
    assert all(full[k] is no_update for k in ("Z", "lang", "view", "page_class"))
    assert f"{'fn' if name == 'f_n' else 'fin' if name == 'f_in' else name}=" in out["url"]


def test_a_drag_patches_and_its_release_writes_the_link():
    b = Browser()
    b.main(None)
    link = b.link
    for v in (5.05, 5.1, 5.15):
        b.drags["ba"] = v
        out = b.step(f"{ids.SLIDER_BA}.drag_value")
        assert out["url"] is no_update and isinstance(out["figures"]["accel"], Patch)
    b.values["ba"] = 5.15
    out = b.step(f"{ids.SLIDER_BA}.value")          # the same state, a new link
    assert out["url"] != link and "ba=1.41254e5" in out["url"]
    with pytest.raises(PreventUpdate):              # and then nothing is left to do
        b.step(f"{ids.SLIDER_BA}.value")

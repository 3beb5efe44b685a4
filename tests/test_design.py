"""The Design tab's callback: every plotted number is the core's (its body called
directly), and the tab in the page (the callbacks through Dash's dispatch, as a browser
drives them) is drawn once per change."""

from __future__ import annotations

import base64
import math

import numpy as np
import pytest
from dash import no_update
from dash.exceptions import PreventUpdate

import suspdash as sd
from app import create_app
from suspdash.ui import i18n, ids
from suspdash.ui.callbacks import DESIGN_GRAPHS, design_outputs
from suspdash.ui.design import BAND_KEYS
from suspdash.ui.figures import SWEEP_BA
from suspdash.ui.format import fmt
from suspdash.ui.results import DESIGN_SAMPLES as SAMPLES
from suspdash.ui.results import FREQS
from suspdash.ui.serving import Settings
from suspdash.ui.urlstate import defaults, encode_query, parse_design
from tests.dash_page import DashPage

P = {"zeta": 0.45, "m": 420.0, "f_n": 1.3, "ba": 3e4, "f_in": 1.5, "Z": 20.0}
S = sd.Suspension(P["m"], P["f_n"], P["zeta"])


def decode(v):
    if isinstance(v, dict):
        return np.frombuffer(base64.b64decode(v["bdata"]), dtype=v["dtype"]).astype(float)
    return np.asarray(v, dtype=float)


QUERY = encode_query(P)


def run(form="true", sigma=1.0, zeta_min=0.5, t_s=1.5, wk=("on",), params=P, lang="en",
        trigger=ids.DESIGN_FORM, search=QUERY, full=False):
    out = design_outputs({"params": params, "lang": lang}, form, sigma, zeta_min, t_s,
                         list(wk), search, trigger)
    figs = out["figures"]
    assert list(figs) == list(DESIGN_GRAPHS)
    head = (figs, out["readouts"], out["message"], out["stroke_disabled"])
    return (*head, out["url"], list(out["controls"].values())) if full else head


def f32(a):
    return np.asarray(a, dtype=float).astype(np.float32).astype(float)


@pytest.mark.parametrize(("form", "sigma"), [("paper", 0.0), ("true", 0.0), ("stroke", 0.5),
                                             ("stroke", 2.0)])
def test_the_locus_is_the_chosen_costs(form, sigma):
    figs, *_ = run(form, sigma)
    chosen = sd.lq_regulate(S, SWEEP_BA, form=form, stroke=sigma if form == "stroke" else 0.0)
    data = figs["locus"]["data"]
    branches = [t for t in data if t.get("line", {}).get("color") == "#0072B2"]
    assert len(branches) == 2
    for i, tr in enumerate(branches):
        np.testing.assert_array_equal(decode(tr["x"]), f32(chosen.poles[:, i].real))
        np.testing.assert_array_equal(decode(tr["y"]), f32(chosen.poles[:, i].imag))
    faint = [t for t in data if t.get("line", {}).get("dash") == "dot"]
    assert len(faint) == (0 if form == "paper" else 2)          # the paper's, faintly
    if faint:
        paper = sd.regulate(S, SWEEP_BA)
        np.testing.assert_array_equal(decode(faint[0]["x"]), f32(paper.poles[:, 0].real))


def test_the_requirement_regions_follow_the_inputs():
    figs, *_ = run(zeta_min=0.6, t_s=2.0)
    shapes = figs["locus"]["layout"]["shapes"]
    rect = next(s for s in shapes if s["type"] == "rect")
    assert rect["x0"] == pytest.approx(-4.6 / 2.0)                # Re λ = −4.6/T_s
    ray = next(s for s in shapes if s["type"] == "line" and s["y1"] > 0 and s["x0"] == 0)
    assert -ray["x1"] / math.hypot(ray["x1"], ray["y1"]) == pytest.approx(0.6)   # cos θ = ζ


def test_the_waveforms_and_the_weighted_ones_are_the_cores():
    figs, readouts, message, disabled = run("true")
    r = sd.lq_regulate(S, P["ba"], form="true")
    acc = figs["accel"]["data"]
    t = decode(acc[0]["x"])
    assert t.size == SAMPLES
    T = float(figs["accel"]["layout"]["xaxis"]["range"][1])
    grid = np.linspace(0.0, T, SAMPLES)
    chosen = sd.gain_response(S, float(r.k1), float(r.k2), P["f_in"], P["Z"], grid)
    passive = sd.half_sine_response(S, 0.0, P["f_in"], P["Z"], grid)
    np.testing.assert_array_equal(decode(acc[-1]["y"]), f32(chosen.acceleration))
    np.testing.assert_array_equal(decode(acc[0]["y"]), f32(passive.acceleration))
    cm = sd.comfort_metrics(grid, chosen.acceleration)
    np.testing.assert_array_equal(decode(figs["weighted"]["data"][-1]["y"]), f32(cm.weighted))
    text = str(readouts)
    for value in (cm.a_w, cm.vdv, cm.mtvv, cm.crest_factor):
        assert fmt(value) in text
    assert i18n.tr("en", BAND_KEYS[cm.bands[0]]) in text
    assert message == [] and disabled is True


@pytest.mark.parametrize("wk", [(), ("on",)])
def test_the_frequency_response_is_the_cores(wk):
    figs, *_ = run("stroke", 1.5, wk=wk)
    r = sd.lq_regulate(S, P["ba"], form="stroke", stroke=1.5)
    data = {t["name"]: t for t in figs["frequency"]["data"]}
    np.testing.assert_array_equal(decode(data["passive (b/a = 0)"]["y"]),
                                  f32(np.abs(sd.acceleration_response(S, FREQS))))
    np.testing.assert_array_equal(
        decode(data["(c) true acceleration + stroke"]["y"]),
        f32(np.abs(sd.acceleration_response(S, FREQS, float(r.k1), float(r.k2)))))
    np.testing.assert_array_equal(
        decode(data["half-sine spectrum |F| (right axis)"]["y"]),
        f32(np.abs(sd.half_sine_spectrum(FREQS, P["f_in"], P["Z"]))))
    assert ("|Wk| (ISO 2631-1)" in data) == bool(wk)
    shape = figs["frequency"]["layout"]["shapes"][0]
    assert shape["x0"] == P["f_in"]                                # f_in marked


@pytest.mark.parametrize(("field", "value"), [("sigma", -1.0), ("sigma", "x"), ("zeta_min", 2),
                                              ("t_s", 0.0), ("t_s", math.nan), ("t_s", None)])
def test_a_bad_design_input_is_named_and_the_links_setting_kept(field, value):
    kw = {"form": "stroke", "sigma": 2.0, "zeta_min": 0.6, "t_s": 3.0}
    kw[field] = value
    figs, _, message, disabled, url, _ = run(
        **kw, search=QUERY + "&cost=stroke&sigma=2&zmin=0.6&ts=3", full=True)
    text = str(message)
    label, kept = {"sigma": ("σ", "2"), "zeta_min": ("ζ_min", "0.6"),
                   "t_s": ("T_s", "3 s")}[field]
    assert f"{label} = " in text and "rejected" in text and f"; keeping {kept}" in text, text
    assert disabled is False and url is no_update
    assert all(figs[k]["data"] for k in DESIGN_GRAPHS)


def test_an_unknown_cost_falls_back():
    _, _, message, _ = run(form="lqr")
    assert "cost = 'lqr' rejected" in str(message)


def test_a_control_writes_its_settings_to_the_link():
    *_, url, controls = run("stroke", 2.0, 0.6, 3.0, (), full=True)
    assert url == QUERY + "&cost=stroke&sigma=2&zmin=0.6&ts=3&wk=0"
    assert controls == [no_update] * 6
    assert parse_design(url)[0] == {"form": "stroke", "sigma": 2.0, "zeta_min": 0.6, "t_s": 3.0,
                                    "wk": False}
    # the defaults leave the link alone
    *_, url, _ = run(full=True)
    assert url is no_update


def test_the_stroke_box_commits_like_its_slider_and_says_what_was_typed():
    store = {"params": P, "lang": "en"}
    out = design_outputs(store, "stroke", 1.0, 0.5, 1.5, ["on"], QUERY, ids.INPUT_STROKE,
                         sigma_box="2.5")
    assert "sigma=2.5" in out["url"]
    assert out["controls"]["sigma"] == 2.5 and out["controls"]["sigma_box"] == "2.5"
    bad = design_outputs(store, "stroke", 1.0, 0.5, 1.5, ["on"], QUERY, ids.INPUT_STROKE,
                         sigma_box="2,5")
    text = " ".join(li.children for li in bad["message"][1].children)
    assert "σ = '2,5' rejected: allowed 0 to 4" in text, text
    moved = design_outputs(store, "stroke", 3.0, 0.5, 1.5, ["on"], QUERY, ids.SLIDER_STROKE,
                           sigma_box="1")
    assert moved["controls"]["sigma_box"] == "3" and moved["controls"]["sigma"] is no_update


def test_the_link_sets_the_controls_when_the_tab_is_shown():
    link = QUERY + "&view=design&cost=paper&zmin=0.7&ts=2.5&wk=0"
    figs, _, message, disabled, url, controls = run(
        "true", 1.0, 0.5, 1.5, ("on",), trigger=ids.DESIGN_STORE, search=link, full=True)
    assert url is no_update and message == [] and disabled is True
    assert controls == ["paper", 1.0, "1", "0.7", "2.5", []]
    rect = next(s for s in figs["locus"]["layout"]["shapes"] if s["type"] == "rect")
    assert rect["x0"] == pytest.approx(-4.6 / 2.5)
    assert not any(t.get("line", {}).get("dash") == "dot" for t in figs["locus"]["data"])


def test_a_bad_link_setting_is_named():
    *_, message, _, _, controls = run(trigger=ids.DESIGN_STORE,
                                      search=QUERY + "&cost=x&sigma=9&ts=abc&wk=2", full=True)
    text = str(message)
    for part in ("cost = 'x' rejected", "σ = '9' rejected", "T_s = 'abc' rejected",
                 "wk = '2' rejected"):
        assert part in text, (part, text)
    assert controls == ["true", 1.0, "1", "0.5", "1.5", ["on"]]


def test_no_store_no_update():
    with pytest.raises(PreventUpdate):
        design_outputs(None, "true", 1.0, 0.5, 1.5, [])


@pytest.mark.parametrize("params", [defaults(), {**defaults(), "ba": 0.0},
                                    {**defaults(), "zeta": 0.0, "ba": 1e10, "m": 50.0},
                                    {**defaults(), "zeta": 2.0, "f_n": 5.0, "f_in": 0.1}])
def test_finite_everywhere(params):
    figs, readouts, *_ = run(params=params)
    for fig in figs.values():
        for tr in fig["data"]:
            for key in ("x", "y"):
                if key in tr:
                    assert np.all(np.isfinite(decode(tr[key]))), (tr["name"], key)
    assert "nan" not in str(readouts).lower()


# -- the tab in the page --------------------------------------------------------------------

DESIGN_FIGURE = f"{ids.GRAPH_DESIGN['locus']}.figure"


def design_calls(calls) -> list:
    return [c for c in calls if DESIGN_FIGURE in c.output]


@pytest.fixture(scope="module")
def client():
    return create_app(Settings()).server.test_client()


def test_the_tab_is_drawn_once_per_change(client):
    """Shown from a link, after a live step, after Back to other settings, and for a
    control: one Design update each (the controls it sets call it for nothing)."""
    page = DashPage(client, QUERY + "&view=design")
    assert [c.status for c in design_calls(page.calls)] == [200]
    assert [c.status for c in design_calls(page.set(ids.SLIDER_BA, value=5.0))] == [200]
    other = QUERY + "&view=design&cost=stroke&sigma=2&zmin=0.6&wk=0"
    calls = page.set(ids.HISTORY, data={"search": other, "n": 1})
    assert [c.status for c in design_calls(calls)] == [200]
    assert [page[f"{cid}.{prop}"] for cid, prop in
            ((ids.DESIGN_FORM, "value"), (ids.SLIDER_STROKE, "value"),
             (ids.INPUT_STROKE, "value"), (ids.INPUT_ZETA_MIN, "value"),
             (ids.CHECK_WK, "value"), (ids.SLIDER_STROKE, "disabled"))] == \
        ["stroke", 2.0, "2", "0.6", [], False]
    calls = page.set(ids.SLIDER_STROKE, value=3.0)
    assert [c.status for c in design_calls(calls)] == [200]
    assert page[f"{ids.INPUT_STROKE}.value"] == "3" and "sigma=3" in page[f"{ids.LINK}.data"]
    calls = page.set(ids.DESIGN_FORM, value="paper")
    assert [c.status for c in design_calls(calls)] == [200]
    assert page[f"{ids.SLIDER_STROKE}.disabled"] is True


# -- a rejected setting in the page -----------------------------------------------------------

ACCEPTED = QUERY + "&view=design&cost=stroke&sigma=2&zmin=0.6&ts=3"
DESIGN_MESSAGE = f"{ids.DESIGN_MESSAGE}.children"


def message_lines(message) -> list[str]:
    if not message:
        return []
    _head, ul, _close = message
    return [li["props"]["children"] for li in ul["props"]["children"]]


def requirements(figure) -> tuple[float, float]:
    """(ζ_min, T_s) as the locus draws them: the wedge's ray at cos θ = ζ_min and the
    settling line at Re λ = −4.6/T_s."""
    shapes = figure["layout"]["shapes"]
    rect = next(s for s in shapes if s["type"] == "rect")
    ray = next(s for s in shapes if s["type"] == "line" and s["y1"] > 0 and s["x0"] == 0)
    return -ray["x1"] / math.hypot(ray["x1"], ray["y1"]), -4.6 / rect["x0"]


@pytest.mark.parametrize(("box", "typed", "line"), [
    (ids.INPUT_ZETA_MIN, "abc",
     "ζ_min = 'abc' rejected: allowed 0 to 1 (dimensionless); keeping 0.6"),
    (ids.INPUT_ZETA_MIN, "1.5",
     "ζ_min = '1.5' rejected: allowed 0 to 1 (dimensionless); keeping 0.6"),
    (ids.INPUT_TS, "abc", "T_s = 'abc' rejected: allowed 0.05 to 60 s; keeping 3 s"),
    (ids.INPUT_TS, "0", "T_s = '0' rejected: allowed 0.05 to 60 s; keeping 3 s"),
    (ids.INPUT_STROKE, "9", "σ = '9' rejected: allowed 0 to 4 (dimensionless); keeping 2"),
])
def test_a_rejected_design_box_keeps_the_last_accepted_value(client, box, typed, line):
    """As a main parameter box does: the message quotes what was typed and names the
    parameter, its range and unit and the value kept; the plots, the readouts and the
    link keep the last accepted settings, and the box reads them back."""
    page = DashPage(client, ACCEPTED)
    shown = page[DESIGN_FIGURE]
    page.set(box, value=typed)
    assert message_lines(page[DESIGN_MESSAGE]) == [line]
    assert page[f"{box}.value"] == {ids.INPUT_ZETA_MIN: "0.6", ids.INPUT_TS: "3",
                                    ids.INPUT_STROKE: "2"}[box]
    assert page[f"{ids.SLIDER_STROKE}.value"] == 2.0
    assert page[f"{ids.LINK}.data"] == ACCEPTED
    locus = page[DESIGN_FIGURE]
    assert requirements(locus) == pytest.approx((0.6, 3.0))
    chosen = sd.lq_regulate(S, SWEEP_BA, form="stroke", stroke=2.0)       # σ = 2 kept
    blue = [t for t in locus["data"] if t.get("line", {}).get("color") == "#0072B2"]
    for i, branch in enumerate(blue):
        np.testing.assert_array_equal(decode(branch["x"]), f32(chosen.poles[:, i].real))
    assert locus == shown
    now = sd.lq_regulate(S, P["ba"], form="stroke", stroke=2.0)
    assert f"'{fmt(float(now.k1))}'" in str(page[f"{ids.DESIGN_READOUTS}.children"])
    # leaving the box, as it reads now, changes nothing: the message stays
    page.set(box, n_blur=1)
    assert message_lines(page[DESIGN_MESSAGE]) == [line]
    # the next change of another setting still computes with the kept ones
    page.set(ids.CHECK_WK, value=[])
    assert page[f"{ids.LINK}.data"] == ACCEPTED + "&wk=0"
    assert requirements(page[DESIGN_FIGURE]) == pytest.approx((0.6, 3.0))
    assert message_lines(page[DESIGN_MESSAGE]) == []

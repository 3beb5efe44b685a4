"""The paper's figures (suspdash.ui.paper): plotted data = the core's values, the paper's
statements about each figure, and the English/日本語 strings."""

import base64
import math
import re
import string

import numpy as np
import pytest

import suspdash as sd
from suspdash.ui import plotkit as figures
from suspdash.ui.i18n import strings
from suspdash.ui.paper import (
    EQUATIONS,
    PAPER_KEYS,
    ZETA_SWEEP,
    PaperFigure,
    paper_figures,
)
from suspdash.ui.results import SWEEP_BA, WAVE_SAMPLES, Bundle
from suspdash.ui.urlstate import PRESETS, defaults

#: A non-default link: a student's m = 250 kg, ζ < 1/2 (so Im λ rises first), b/a above
#: the critical b/a (5.9×10⁵ kg²: the current poles are real).
PARAMS = {"zeta": 0.45, "m": 250.0, "f_n": 1.2, "ba": 3e6, "f_in": 1.5, "Z": 50.0}
S = sd.Suspension(PARAMS["m"], PARAMS["f_n"], PARAMS["zeta"])
CASES = [PARAMS, defaults(), {**PARAMS, "zeta": 0.0}, {**PARAMS, "ba": 0.0},
         {**PARAMS, "zeta": 2.0, "ba": 1.0}, {**PARAMS, "zeta": 0.02, "m": 2000.0, "ba": 1e10}]
CASE_IDS = ["student", "defaults", "zeta0", "ba0", "zeta2", "small-zeta-large-ba"]
PALETTE = set(figures.LINE_COLORS)

#: For each figure, the (x, y) columns each curve draws, in trace order.
CURVES = {
    "2-1": [("b/a [kg²]", "v [s/m²]"), ("b/a [kg²]", "w [s²/m²]")],
    "3-1": [("Re λ₁ [rad/s]", "Im λ₁ [rad/s]"), ("Re λ₂ [rad/s]", "Im λ₂ [rad/s]")],
    "3-2": [("κ₁ [–]", "f_q [Hz]"), ("κ₁ [–]", "ζ_q [–]")],
    "3-3": [("b/a [kg²]", "f_q [Hz]"), ("b/a [kg²]", "f_dq [Hz]"), ("b/a [kg²]", "ζ_q [–]")],
    "3-4": [("κ₁ [–]", "κ₂ [–]"), ("κ₁ [–]", "κ₁ + 1/(4ζ²) [–]")],
    "3-5": [("b/a [kg²]", "κ₁ [–]"), ("b/a [kg²]", "κ₂ [–]")],
    "3-6": [("b/a [kg²]", "ζ_q (ζ = 0) [–]")],
    "3-7": [("ζ [–]", "κ₂ [–]"), ("ζ [–]", "ζ_q [–]")],
}
WAVES = [("t [s]", "ẋ₂ uncontrolled [m/s²]"), ("t [s]", "ẋ₂ with regulator [m/s²]")]


@pytest.fixture(scope="module")
def figs() -> dict[str, PaperFigure]:
    return {f.key: f for f in paper_figures(Bundle.of(PARAMS))}


def decode(arr) -> np.ndarray:
    """A trace array: Plotly's typed-array JSON (float32 bdata) or a plain list."""
    if isinstance(arr, dict):
        assert arr["dtype"] == "f4"
        return np.frombuffer(base64.b64decode(arr["bdata"]), dtype="<f4").astype(float)
    return np.asarray(arr, dtype=float)


def f32(values) -> np.ndarray:
    return np.asarray(values, dtype=np.float32).astype(float)


def axis_of(fig: dict, trace: dict, letter: str) -> dict:
    ref = trace.get(f"{letter}axis", letter)
    return fig["layout"][f"{letter}axis{ref[1:]}"]


# ------------------------------------------------------------------ shape of the answer
def test_one_figure_per_paper_figure_in_order(figs):
    assert list(figs) == list(PAPER_KEYS)
    assert PAPER_KEYS == ("2-1", "3-1", "3-2", "3-3", "3-4", "3-5", "3-6", "3-7",
                          "4-2", "4-3", "4-4", "4-5", "4-6", "4-7")
    for key, f in figs.items():
        assert f.graph_id == f"graph-paper-{key}"
        assert f.figure["layout"]["title"]["text"] == figures.wrap(f.title)
        assert f.title.startswith(f"Fig. {key}  ")
        assert f.caption and f.equations
        for number in f.equations:   # the caption cites every equation it draws
            assert f"({number})" in f.caption or number in f.caption, (key, number)
        assert all(v.dtype == np.float64 for v in f.columns.values())
        assert len({v.shape for v in f.columns.values()}) == 1, key   # one table per figure


@pytest.mark.parametrize("params", CASES, ids=CASE_IDS)
def test_curves_draw_exactly_their_columns(params):
    """Each curve is its two columns as float32, minus what the axis cannot show (inf, and
    <= 0 on a log axis); all of a figure's columns have one length (a CSV table)."""
    for f in paper_figures(Bundle.of(params)):
        curves = CURVES.get(f.key, WAVES)
        for trace, (cx, cy) in zip(f.figure["data"], curves, strict=False):
            x, y = f.columns[cx], f.columns[cy]
            keep = np.isfinite(x) & np.isfinite(y)
            for arr, letter in ((x, "x"), (y, "y")):
                if axis_of(f.figure, trace, letter).get("type") == "log":
                    keep &= arr > 0
            if f.key == "3-4" and params["zeta"] == 0:
                keep[:] = False                                   # κ₂ unbounded: no curve
            np.testing.assert_array_equal(decode(trace["x"]), f32(x[keep]), err_msg=f.key)
            np.testing.assert_array_equal(decode(trace["y"]), f32(y[keep]), err_msg=f.key)
        packed = [t for t in f.figure["data"] if isinstance(t.get("x"), dict)]
        assert len(packed) == len(curves), f.key                  # no curve unaccounted for


def test_figures_are_plain_json():
    import json
    for f in paper_figures(Bundle.of(PARAMS)):
        assert json.loads(json.dumps(f.figure)) == f.figure      # no numpy, no go.Figure


# ------------------------------------------------------------------ 2-1, 3-2, 3-3, 3-5
def test_ba_sweep_is_one_core_call_over_the_slider_range(figs):
    """Figs. 2-1, 3-1, 3-2, 3-3 and 3-5 share one b/a sweep: 1…10¹⁰ kg² (the slider), plus
    the critical b/a (3·7) so that the locus reaches its double pole."""
    grid = figs["2-1"].columns["b/a [kg²]"]
    crit = sd.critical_ba(S)
    np.testing.assert_array_equal(grid, np.sort(np.append(SWEEP_BA, crit)))
    r = sd.regulate(S, grid)
    cols = {k: figs[k].columns for k in ("2-1", "3-1", "3-2", "3-3", "3-5")}
    np.testing.assert_array_equal(cols["2-1"]["v [s/m²]"], r.v)                  # (2·7)
    np.testing.assert_array_equal(cols["2-1"]["w [s²/m²]"], r.w)                 # (2·8)
    np.testing.assert_array_equal(cols["3-1"]["b/a [kg²]"], grid)
    for i in (0, 1):                                                               # (3·6)
        np.testing.assert_array_equal(cols["3-1"][f"Re λ{'₁₂'[i]} [rad/s]"], r.poles[:, i].real)
        np.testing.assert_array_equal(cols["3-1"][f"Im λ{'₁₂'[i]} [rad/s]"], r.poles[:, i].imag)
    np.testing.assert_array_equal(cols["3-2"]["κ₁ [–]"], r.kappa1)
    for key in ("3-2", "3-3"):
        np.testing.assert_array_equal(cols[key]["f_q [Hz]"], r.f_q)              # (3·8)
        np.testing.assert_array_equal(cols[key]["ζ_q [–]"], r.zeta_q)            # (3·9)
    np.testing.assert_array_equal(cols["3-3"]["f_dq [Hz]"], r.f_dq)              # (3·10)
    np.testing.assert_array_equal(cols["3-5"]["κ₁ [–]"], r.kappa1)               # (3·3)
    np.testing.assert_array_equal(cols["3-5"]["κ₂ [–]"], r.kappa2)


def test_current_point_marked_with_the_core_values(figs):
    """The markers carry the current b/a's values at full precision."""
    r = sd.regulate(S, PARAMS["ba"])
    ba = PARAMS["ba"]
    marks = {k: [t for t in figs[k].figure["data"] if not isinstance(t.get("x"), dict)]
             for k in figs}
    assert [(m["x"], m["y"]) for m in marks["2-1"]] == [([ba], [r.v]), ([ba], [r.w])]
    assert [(m["x"], m["y"]) for m in marks["3-2"]] == [([r.kappa1], [r.f_q]),
                                                        ([r.kappa1], [r.zeta_q])]
    assert [(m["x"], m["y"]) for m in marks["3-3"]] == [([ba, ba], [r.f_q, r.f_dq]),
                                                        ([ba], [r.zeta_q])]
    assert (marks["3-4"][-1]["x"], marks["3-4"][-1]["y"]) == ([r.kappa1], [r.kappa2])
    assert (marks["3-5"][-1]["x"], marks["3-5"][-1]["y"]) == ([ba, ba], [r.kappa1, r.kappa2])
    current = marks["3-1"][-1]
    assert current["x"] == list(r.poles.real) and current["y"] == list(r.poles.imag)
    passive = marks["3-1"][0]
    p0 = sd.regulate(S, 0.0).poles
    assert passive["x"] == list(p0.real) and passive["y"] == list(p0.imag)
    assert {m["marker"]["color"] for ms in marks.values() for m in ms} <= PALETTE


# ------------------------------------------------------------------ 3-1
def test_fig_3_1_im_rises_then_falls_to_zero_at_the_critical_ba(figs):
    """(3·6)–(3·7): with b/a, Im λ₁ first rises, then falls, and is 0 from the critical b/a
    on (ζ = 0.45 < 1/2). Checked on the float64 columns and on the plotted float32 trace."""
    f = figs["3-1"]
    ba, im = f.columns["b/a [kg²]"], f.columns["Im λ₁ [rad/s]"]
    crit = sd.critical_ba(S)
    ic = int(np.flatnonzero(ba == crit)[0])
    peak = int(np.argmax(im))
    assert 0 < peak < ic
    assert np.all(np.diff(im[: peak + 1]) >= 0) and np.all(np.diff(im[peak: ic + 1]) <= 0)
    assert np.all(im[:ic] > 0)
    assert im[ic] <= 1e-6 * im[peak]                           # the double pole
    assert np.all(im[ic + 1:] == 0)
    assert np.all(f.columns["Im λ₂ [rad/s]"] == -im)           # a conjugate pair, then real
    plotted = decode(f.figure["data"][0]["y"])
    assert 0 < int(np.argmax(plotted)) < ic and np.all(plotted[ic + 1:] == 0)
    # the double pole is marked where the branches meet: −ω√R₁* on the real axis
    double = next(t for t in f.figure["data"]
                  if t.get("marker", {}).get("color") == figures.GREEN)
    assert double["y"] == [0.0]
    assert double["x"][0] == pytest.approx(-float(sd.regulate(S, crit).omega_q), rel=1e-7)
    axes = f.figure["layout"]
    assert axes["yaxis"]["scaleanchor"] == "x" and axes["yaxis"]["scaleratio"] == 1


@pytest.mark.parametrize(("zeta", "rises"), [(0.1, True), (0.3, True), (0.45, True),
                                             (0.6, False), (0.9, False)])
def test_fig_3_1_rise_needs_zeta_below_one_half(zeta, rises):
    """Im λ₁ = ω√((R₁ + 1)/2 − ζ²R₁²) peaks at R₁ = 1/(4ζ²): it rises first only if ζ < 1/2
    (the paper's 'rises then falls' is stated without this condition)."""
    f = paper_figures(Bundle.of({**PARAMS, "zeta": zeta}))[1]
    im = f.columns["Im λ₁ [rad/s]"]
    assert (int(np.argmax(im)) > 0) is rises
    assert im[-1] == 0          # every ζ in (0, 1) turns real within 10¹⁰ kg² at m = 250 kg


# ------------------------------------------------------------------ 3-4
def test_fig_3_4_points_satisfy_eq_3_11(figs):
    """(3·11): (κ₁ + 1 + 1/(4ζ²))² − (κ₂ + 1)² = (1/(2ζ²))(1 + 1/(8ζ²)) at every point,
    to 1e-9 relative; the asymptote is κ₂ = κ₁ + 1/(4ζ²), 45° through (0, 1/(4ζ²))."""
    f, z, m = figs["3-4"], S.zeta, S.m
    k1, k2 = f.columns["κ₁ [–]"], f.columns["κ₂ [–]"]
    rhs = (1 / (2 * z**2)) * (1 + 1 / (8 * z**2))
    lhs = (k1 + 1 + 1 / (4 * z**2)) ** 2 - (k2 + 1) ** 2
    np.testing.assert_allclose(lhs, rhs, rtol=1e-9, atol=0)
    assert k1[0] == 0 and k2[0] == 0                                 # b/a = 0: the passive gains
    assert np.all(np.diff(k1) > 0) and np.all(np.diff(k2) > 0)
    assert k1[-1] >= float(sd.regulate(S, PARAMS["ba"]).kappa1)      # the current point in view
    r = sd.regulate(S, k1 * (k1 + 2) * m**2)                         # b/a of each κ₁ (3·3)
    np.testing.assert_allclose(k1, r.kappa1, rtol=1e-12, atol=0)
    np.testing.assert_allclose(k2, r.kappa2, rtol=1e-12, atol=1e-15)
    asym = f.columns["κ₁ + 1/(4ζ²) [–]"]
    np.testing.assert_allclose(asym - k1, 1 / (4 * z**2), rtol=1e-12)
    assert np.all(k2 < asym)                                         # below it, approaching
    assert (asym - k2)[-1] < 0.15 * (asym - k2)[0]
    layout = f.figure["layout"]
    assert layout["yaxis"]["scaleanchor"] == "x" and layout["yaxis"]["scaleratio"] == 1


def test_fig_3_4_at_zeta_zero_says_kappa2_is_unbounded():
    en, ja = (paper_figures(Bundle.of({**PARAMS, "zeta": 0.0}), lang)[4] for lang in ("en", "ja"))
    assert all(decode(t["x"]).size == 0 for t in en.figure["data"])   # no curve
    assert np.all(np.isinf(en.columns["κ₂ [–]"][1:]))
    assert any("unbounded" in a["text"] for a in en.figure["layout"]["annotations"])
    assert any("無限大" in a["text"] for a in ja.figure["layout"]["annotations"])


# ------------------------------------------------------------------ 3-6
def test_fig_3_6_undamped_zeta_q_rises_to_one_over_root_two(figs):
    """(3·12): at ζ = 0, ζ_q = √(½(1 − 1/R₁)) grows with b/a towards 1/√2 and never reaches it
    (within 1e-3 at b/a = 10¹⁰ kg² for m = 250 kg; at m = 300 kg the gap is 1.06e-3)."""
    f = figs["3-6"]
    ba, zq = f.columns["b/a [kg²]"], f.columns["ζ_q (ζ = 0) [–]"]
    np.testing.assert_array_equal(ba, SWEEP_BA)
    np.testing.assert_array_equal(zq, sd.regulate(sd.Suspension(S.m, S.f_n, 0.0), ba).zeta_q)
    limit = 1 / math.sqrt(2)
    assert np.all(np.diff(zq) > 0)
    assert np.all(zq < limit) and np.all(decode(f.figure["data"][0]["y"]) < limit)
    assert ba[-1] == 1e10 and limit - zq[-1] < 1e-3
    R1 = np.sqrt(1 + ba / S.m**2)
    np.testing.assert_allclose(zq, np.sqrt(0.5 * (1 - 1 / R1)), rtol=1e-9)
    line = f.figure["layout"]["shapes"][0]                           # the limit, drawn
    assert line["y0"] == line["y1"] == pytest.approx(limit, rel=1e-15)


# ------------------------------------------------------------------ 3-7
def test_fig_3_7_is_one_zeta_sweep_at_the_current_ba(figs):
    """(3·3), (3·9) against ζ over the slider's 0…2 at the current b/a: regulate_zeta, and
    element by element regulate(Suspension(m, f_n, ζ), b/a); ζ_q grows with ζ, κ₂ falls."""
    f = figs["3-7"]
    z, k2, zq = f.columns["ζ [–]"], f.columns["κ₂ [–]"], f.columns["ζ_q [–]"]
    np.testing.assert_array_equal(z, ZETA_SWEEP)
    assert z[0] == 0 and z[-1] == 2
    sweep = sd.regulate_zeta(S.m, S.f_n, ZETA_SWEEP, PARAMS["ba"])
    np.testing.assert_array_equal(k2, sweep.kappa2)
    np.testing.assert_array_equal(zq, sweep.zeta_q)
    for i in (0, 1, 100, 400):
        one = sd.regulate(sd.Suspension(S.m, S.f_n, z[i]), PARAMS["ba"])
        np.testing.assert_allclose([k2[i], zq[i]], [one.kappa2, one.zeta_q], rtol=1e-14)
    assert k2[0] == math.inf                                        # c = 0 at ζ = 0
    assert np.all(np.diff(zq) > 0) and np.all(np.diff(k2[1:]) < 0)
    assert np.all(zq >= z)                                          # never below no control
    r = sd.regulate(S, PARAMS["ba"])
    marks = [t for t in f.figure["data"] if not isinstance(t.get("x"), dict)]
    assert [(m["x"], m["y"]) for m in marks] == [([S.zeta], [r.kappa2]), ([S.zeta], [r.zeta_q])]


# ------------------------------------------------------------------ 4-2 … 4-7
@pytest.mark.parametrize("key", ["4-2", "4-3", "4-4", "4-5", "4-6", "4-7"])
def test_waveforms_are_the_cores_half_sine_response(figs, key):
    """(4·3): Table 4-1's b/a and f_in with the current m, f_n, ζ, Z, against the
    uncontrolled system (b/a = 0), on one grid that resolves both."""
    f, case = figs[key], PRESETS[f"Fig. {key}"]
    ba, f_in = case["ba"], case["f_in"]
    t = sd.response_grid(sd.regulate(S, np.array([0.0, ba])), f_in, WAVE_SAMPLES)
    np.testing.assert_array_equal(f.columns["t [s]"], t)
    ctrl = sd.half_sine_response(S, ba, f_in, PARAMS["Z"], t)
    unc = sd.half_sine_response(S, 0.0, f_in, PARAMS["Z"], t)
    np.testing.assert_array_equal(f.columns["ẋ₂ with regulator [m/s²]"], ctrl.acceleration)
    np.testing.assert_array_equal(f.columns["ẋ₂ uncontrolled [m/s²]"], unc.acceleration)
    assert f.columns["t [s]"][-1] >= sd.default_duration(S, ba, f_in) - 1e-12
    assert f"f_in = {f_in:g} Hz" in f.title
    assert f"Z = {PARAMS['Z']:g} N" in f.caption and "m = 250 kg" in f.caption
    shown = f.figure["layout"]["shapes"][0]                         # the pulse, 0 … τ
    assert (shown["x0"], shown["x1"]) == (0.0, 0.5 / f_in)
    assert f.figure["layout"]["yaxis"]["title"]["text"] == "acceleration ẋ₂ [m/s²]"


def test_fig_4_5_prints_ba_zero_and_says_so(figs):
    f = figs["4-5"]
    np.testing.assert_array_equal(f.columns["ẋ₂ with regulator [m/s²]"],
                                  f.columns["ẋ₂ uncontrolled [m/s²]"])
    assert "off" in f.figure["data"][1]["name"] and "errata" in f.caption


# ------------------------------------------------------------------ labels and units
@pytest.mark.parametrize("params", CASES, ids=CASE_IDS)
@pytest.mark.parametrize("lang", ["en", "ja"])
def test_every_axis_titled_with_unit_every_trace_named_with_hover(params, lang):
    for f in paper_figures(Bundle.of(params), lang):
        layout = f.figure["layout"]
        for name, axis in layout.items():
            if re.fullmatch(r"[xy]axis\d*", name):
                assert re.search(r"\[[^\]]+\]$", axis["title"]["text"]), (f.key, name)
        for trace in f.figure["data"]:
            assert trace["name"].strip(), f.key
            hover = trace["hovertemplate"]
            assert hover.endswith("<extra></extra>") and len(hover) > len("<extra></extra>")
            for letter in "xy":
                unit = re.search(r"\[([^\]]+)\]$",
                                 axis_of(f.figure, trace, letter)["title"]["text"]).group(1)
                if unit != "–" and not (letter == "x" and layout.get("hovermode") == "x unified"):
                    assert unit in hover or unit.split(", ")[0] in hover, (f.key, hover, unit)
            colors = {trace.get("line", {}).get("color"), trace.get("marker", {}).get("color")}
            assert colors - {None} <= PALETTE, (f.key, colors)


# ------------------------------------------------------------------ English / 日本語
#: Symbols (Re λ, Im λ, am² = a·m², sin), units and a name
ALLOWED_ASCII_WORDS = {"Re", "Im", "am", "sin", "rad", "kg", "Hz", "Riccati"}


def english_words(text: str) -> set[str]:
    """ASCII words of two letters or more, after removing Plotly templates, HTML tags, file
    names, subscripts (f_dq, f_in) and the allowed symbols/units."""
    text = re.sub(r"%\{[^}]*\}|<[^>]+>|\S+\.md\b", " ", text)
    text = re.sub(r"_[A-Za-z]+", "", text)
    return set(re.findall(r"[A-Za-z]{2,}", text)) - ALLOWED_ASCII_WORDS


def visible_strings(node, key=None):
    """(key, string) of every user-visible string in a plain-dict figure."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from visible_strings(v, k)
    elif isinstance(node, list):
        for v in node:
            yield from visible_strings(v, key)
    elif isinstance(node, str) and key in ("text", "name", "hovertemplate"):
        yield key, node


def test_text_has_the_same_keys_and_fields_in_both_languages():
    text = {lang: strings(lang, "p_") for lang in ("en", "ja")}
    assert text["en"].keys() == text["ja"].keys() and len(text["en"]) > 50
    fields = string.Formatter()
    for key in text["en"]:
        en = {f for _, f, _, _ in fields.parse(text["en"][key]) if f}
        ja = {f for _, f, _, _ in fields.parse(text["ja"][key]) if f}
        assert en == ja, key
    for formula in EQUATIONS.values():        # shared by both languages: symbols only
        assert not english_words(formula), formula


@pytest.mark.parametrize("params", CASES, ids=CASE_IDS)
def test_japanese_figures_leave_no_english_label(params):
    """Built with lang="ja", a figure has the English one's structure and numbers, and no
    label equal to its English counterpart unless it is symbols and numbers only; nor an
    English word anywhere."""
    b = Bundle.of(params)
    for en, ja in zip(paper_figures(b, "en"), paper_figures(b, "ja"), strict=True):
        assert (en.key, en.graph_id, en.equations) == (ja.key, ja.graph_id, ja.equations)
        pairs = list(zip(visible_strings(en.figure), visible_strings(ja.figure), strict=True))
        pairs += [(("title", en.title), ("title", ja.title)),
                  (("caption", en.caption), ("caption", ja.caption))]
        pairs += [(("column", a), ("column", b)) for a, b in zip(en.columns, ja.columns,
                                                                   strict=True)]
        for (_, e), (_, j) in pairs:
            assert not english_words(j), (en.key, j)
            if e == j:
                assert not english_words(e), (en.key, e)
        for a, b in zip(en.columns.values(), ja.columns.values(), strict=True):
            np.testing.assert_array_equal(a, b)
        strip = {"data": [{k: v for k, v in t.items() if k not in ("name", "hovertemplate")}
                          for t in en.figure["data"]]}
        strip_ja = {"data": [{k: v for k, v in t.items() if k not in ("name", "hovertemplate")}
                             for t in ja.figure["data"]]}
        assert strip == strip_ja, en.key                               # same numbers drawn


def test_japanese_uses_the_papers_terms():
    ja = {f.key: f for f in paper_figures(Bundle.of(PARAMS), "ja")}
    assert "根軌跡" in ja["3-1"].title
    assert ja["4-2"].figure["layout"]["yaxis"]["title"]["text"].startswith("ばね上加速度")
    assert ja["4-2"].figure["data"][0]["name"].startswith("制御なし")
    assert ja["3-3"].figure["layout"]["yaxis2"]["title"]["text"] == "ζ_q [–]"
    assert "減衰比" in ja["3-6"].figure["layout"]["yaxis"]["title"]["text"]
    assert ja["3-5"].figure["layout"]["xaxis"]["title"]["text"] == "重み比 b/a [kg²]"
    assert ja["2-1"].title.startswith("図2-1")


def test_unknown_language_falls_back_to_english():
    en, other = paper_figures(Bundle.of(PARAMS), "en"), paper_figures(Bundle.of(PARAMS), "fr")
    assert [(f.title, f.caption) for f in other] == [(f.title, f.caption) for f in en]
    assert [f.figure for f in other] == [f.figure for f in en]


def test_bad_parameters_raise_parameter_error():
    with pytest.raises(sd.ParameterError, match=r"m must be a finite number > 0 \[kg\]"):
        paper_figures(Bundle.of({**PARAMS, "m": -250.0}))
    with pytest.raises(sd.ParameterError, match=r"ba must be"):
        paper_figures(Bundle.of({**PARAMS, "ba": -1.0}))

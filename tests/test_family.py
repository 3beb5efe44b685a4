"""The b/a family (suspdash/ui/family.py) against the core called directly.

At every position of the b/a slider, what the browser would draw from the family
(the current poles on the locus, κ₁ and κ₂ on the κ plot, the regulated waveform, the
readouts) is what ``suspdash`` computes for that b/a; the waveforms drawn through the
family's samples stay within its tolerance of the core's on the whole grid; the family
fits its budget on the wire.
"""

from __future__ import annotations

import base64
import gzip
import json

import numpy as np
import pytest

import suspdash as sd
from suspdash.ui.family import EXPONENTS, MAX_BYTES, TOLERANCE, b_a_family
from suspdash.ui.figures import SWEEP_BA, current_points
from suspdash.ui.format import fmt
from suspdash.ui.urlstate import PRESETS, defaults

STATES = {
    "Table 4-1": defaults(),
    "Fig. 4-2 (a slow pulse)": PRESETS["Fig. 4-2"],
    "light damping, fast pulse": dict(defaults(), zeta=0.1, f_n=2.0, f_in=5.0),
    "heavy and slow": dict(defaults(), m=2000.0, f_n=0.2, zeta=1.5, f_in=0.1, Z=-500.0),
}


def floats(spec: dict) -> np.ndarray:
    return np.frombuffer(base64.b64decode(spec["bdata"]), dtype=spec["dtype"]).astype(float)


def regulated(fam: dict) -> np.ndarray:
    """The regulated waveforms, a row per position."""
    return floats(fam["y"]).reshape(fam["n"], -1)


def samples(p: dict, fam: dict) -> np.ndarray:
    """The family's times [s] as the live grid's own samples (float64): each float32 time
    must be one of them."""
    s = sd.Suspension(p["m"], p["f_n"], p["zeta"])
    grid = sd.response_grid(sd.regulate(s, SWEEP_BA), p["f_in"])
    sent = floats(fam["t"])
    pos = np.searchsorted(grid.astype(np.float32).astype(float), sent)
    assert np.array_equal(grid[pos].astype(np.float32), sent.astype(np.float32))
    return grid[pos]


def as_wire(family: dict) -> bytes:
    """The family as Dash sends it (plotly's JSON encoder), gzip-compressed."""
    from plotly.io.json import to_json_plotly
    return gzip.compress(to_json_plotly(family).encode())


@pytest.fixture(scope="module", params=list(STATES), ids=list(STATES))
def case(request):
    p = STATES[request.param]
    fam = b_a_family(p, "en")
    assert fam["n"] > 0, "a state of the classroom draws its b/a steps from its family"
    return p, fam


@pytest.mark.parametrize("p", [dict(defaults(), zeta=0.0), dict(defaults(), zeta=0.01, f_n=2.0)],
                         ids=["undamped", "nearly undamped"])
def test_too_fast_a_waveform_gets_no_positions(p):
    """Waveforms that need more samples than the family may send (an oscillation that
    does not decay over the window) leave b/a to the server."""
    fam = b_a_family(p, "en")
    assert fam["n"] == 0 and fam["key"][:5] == [p["m"], p["f_n"], p["zeta"], p["f_in"],
                                                  p["Z"]]


def test_a_familys_memo_is_what_a_fresh_computation_gives_and_forgets_no_key():
    """The memo (FAMILIES) answers a state's family as make_family computes it afresh, for
    any b/a of the state, and a family of another language, style or ζ is its own."""
    from plotly.io.json import to_json_plotly

    from suspdash.ui.family import FAMILIES, make_family

    p = dict(defaults(), zeta=0.37)
    FAMILIES.clear()
    fam = b_a_family(p, "en")
    assert b_a_family(dict(p, ba=3.0), "en") is fam and len(FAMILIES) == 1
    assert to_json_plotly(fam) == to_json_plotly(make_family(dict(p, ba=7.0), "en"))
    for other in (b_a_family(p, "ja"), b_a_family(p, "en", present=True),
                  b_a_family(dict(p, zeta=0.38), "en")):
        assert other is not fam and other["key"] != fam["key"]
    assert len(FAMILIES) == 4


def ops(items: list) -> dict:
    return {tuple(path): value for path, value in items}


def test_every_position_draws_the_core(case):
    p, fam = case
    s = sd.Suspension(p["m"], p["f_n"], p["zeta"])
    assert fam["n"] == len(EXPONENTS) == len(fam["ba"])
    bas = np.array(fam["ba"])
    np.testing.assert_allclose(bas, 10.0 ** np.array(EXPONENTS), rtol=1e-5)   # 6 digits
    t = samples(p, fam)
    rows = regulated(fam)
    assert rows.shape[1] == t.size
    for k in range(0, fam["n"], 7):
        ba = bas[k]
        reg = sd.regulate(s, ba)
        locus = current_points(ops(fam["locus"][k])[("layout", "shapes")])
        got = np.sort_complex(np.array([complex(x, y) for x, y in locus]))
        np.testing.assert_allclose(got.view(float), np.sort_complex(reg.poles).view(float),
                                   rtol=1e-9, atol=1e-12)
        kappa = current_points(ops(fam["kappa"][k])[("layout", "shapes")])
        drawable = [float(v) for v in (reg.kappa1, reg.kappa2) if np.isfinite(v)]  # ζ = 0
        np.testing.assert_allclose([y for _, y in kappa], drawable, rtol=1e-9)
        resp = sd.half_sine_response(s, ba, p["f_in"], p["Z"], t)
        peak = np.max(np.abs(resp.acceleration)) or 1.0
        np.testing.assert_allclose(rows[k], resp.acceleration, rtol=1e-6, atol=1e-7 * peak)
        cells = {row[0]: row[1] for table in fam["readouts"][k] for row in table["rows"]}
        assert cells["b/a"][0] == fmt(ba) and cells["k₁ (3·2)"][0] == fmt(float(reg.k1))
        assert fam["box"][k] and float(fam["box"][k]) == ba
    passive = sd.half_sine_response(s, 0.0, p["f_in"], p["Z"], t).acceleration
    np.testing.assert_allclose(floats(fam["passive"]), passive, rtol=1e-6,
                               atol=1e-7 * np.max(np.abs(passive)))


def test_the_drawn_waveforms_stay_close_to_the_core(case):
    """Drawn linearly through the family's samples, each waveform is within the tolerance
    of its peak on the whole live grid."""
    p, fam = case
    s = sd.Suspension(p["m"], p["f_n"], p["zeta"])
    grid = sd.response_grid(sd.regulate(s, SWEEP_BA), p["f_in"])
    t = samples(p, fam)
    assert t[0] == grid[0] and t[-1] == grid[-1]
    for k in [*range(0, fam["n"], 5), -1]:
        ba = 0.0 if k < 0 else fam["ba"][k]          # -1: the passive waveform
        y = sd.half_sine_response(s, ba, p["f_in"], p["Z"], grid).acceleration
        drawn = np.interp(grid, t, sd.half_sine_response(s, ba, p["f_in"], p["Z"],
                                                         t).acceleration)
        peak = np.max(np.abs(y))
        worst = float(np.max(np.abs(drawn - y)) / peak) if peak else 0.0
        assert worst <= TOLERANCE * (1 + 1e-9), f"b/a = {ba:g}: drawn {worst:.2%} off"


def test_the_family_fits_its_budget_on_the_wire(case):
    _, fam = case
    wire = as_wire(fam)
    assert len(wire) <= MAX_BYTES, f"{len(wire)} bytes gzip-compressed"
    assert json.loads(gzip.decompress(wire))["key"] == fam["key"]


@pytest.mark.parametrize("lang", ["en", "ja"])
def test_the_family_speaks_the_language_and_style_asked_for(lang):
    fam = b_a_family(defaults(), lang, present=True)
    assert fam["key"][-2:] == [lang, True]
    assert fam["label"][50] == ("= 1×10⁵ kg²")
    english = b_a_family(defaults(), "en")
    assert (fam["readouts"][50][0]["caption"] == english["readouts"][50][0]["caption"]) \
        == (lang == "en")
    # presentation mode: the labels on the plot in large type
    notes = ops(fam["locus"][50])[("layout", "annotations")]
    assert notes and all(n.get("font", {}).get("size", 0) >= 16 for n in notes
                         if n.get("text", " ").strip())

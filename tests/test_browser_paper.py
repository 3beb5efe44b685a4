"""The "Paper figures" tab in headless Chromium: every figure plots the core's values for a
link's parameters, and shows what the paper says about it."""

from __future__ import annotations

import base64
import math

import numpy as np
import pytest

import suspdash as sd
from suspdash.ui import ids
from suspdash.ui.paper import ZETA_SWEEP, paper_figures
from suspdash.ui.results import Bundle
from suspdash.ui.urlstate import PRESETS, parse_query
from tests.browser import (
    assert_close,
    assert_close_at_x,
    assert_console_clean,
    recorded_page,
    text,
    traces,
    wait_for_drawn,
)

pytestmark = [pytest.mark.browser]

LINK = "?zeta=0.45&m=420&fn=1.3&ba=3e4&fin=1.5&Z=20&view=paper"
PARAMS = parse_query(LINK)[0]
S = sd.Suspension(PARAMS["m"], PARAMS["f_n"], PARAMS["zeta"])
RTOL = 2e-6   # float32 on the wire

@pytest.fixture(scope="module")
def drawn(browser_context, live_server):
    """One page on the paper tab for every check here (the 14 figures take a while)."""
    with recorded_page(browser_context) as pg:
        pg.goto(live_server + "/" + LINK)
        wait_for_drawn(pg, [ids.paper_graph(k) for k in ids.PAPER_KEYS], min_x=10)
        yield pg


def plotted(pg, key: str):
    return traces(pg, ids.paper_graph(key))


def by_kappa1(f):
    """A core quantity as a function of κ₁: b/a = κ₁(κ₁ + 2)m² (3·3)."""
    return lambda k1: f(sd.regulate(S, k1 * (k1 + 2.0) * S.m**2))


def test_each_figure_draws_what_the_figure_module_built(drawn):
    figs = paper_figures(Bundle.of(PARAMS))
    assert [f.key for f in figs] == list(ids.PAPER_KEYS)
    for f in figs:
        got = plotted(drawn, f.key)
        assert len(got) == len(f.figure["data"]), f.key
        for g, e in zip(got, f.figure["data"], strict=True):
            for axis, values in (("x", g.x), ("y", g.y)):
                want = e[axis]
                if isinstance(want, dict):
                    want = np.frombuffer(base64.b64decode(want["bdata"]), dtype=want["dtype"])
                assert_close(values, np.asarray(want, float), f"{f.key} {e['name']} {axis}",
                             rtol=0)
        assert text(drawn, f"#{ids.paper_graph(f.key)}-caption") == f.caption
    assert_console_clean(drawn)


def test_2_1_v_and_w_are_the_riccati_solution(drawn):
    v, w = plotted(drawn, "2-1")[:2]
    assert_close_at_x(v, lambda x: sd.regulate(S, x).v, "v (2·7)", RTOL)
    assert_close_at_x(w, lambda x: sd.regulate(S, x).w, "w (2·8)", RTOL)


def test_3_1_the_locus_rises_then_falls_to_the_real_axis_at_the_critical_ba(drawn):
    upper, lower = plotted(drawn, "3-1")[:2]
    grid = paper_figures(Bundle.of(PARAMS))[1].columns["b/a [kg²]"]
    poles = sd.regulate(S, grid).poles
    assert_close(upper.x, poles[:, 0].real, "Re λ₁", RTOL)
    assert_close(upper.y, poles[:, 0].imag, "Im λ₁", RTOL)
    assert_close(lower.y, poles[:, 1].imag, "Im λ₂", RTOL)
    crit = sd.critical_ba(S)
    i_crit = int(np.searchsorted(grid, crit))
    assert grid[i_crit] == crit                   # the sweep passes through the double pole
    im = upper.y[: i_crit + 1]
    top = int(np.argmax(im))
    assert 0 < top < i_crit
    assert np.all(np.diff(im[: top + 1]) >= -1e-6 * im[top])       # rises …
    assert np.all(np.diff(im[top:]) <= 1e-6 * im[top])             # … then falls
    assert im[-1] == 0.0 and np.all(upper.y[i_crit:] == 0.0)       # real from the critical b/a
    double = [t for t in plotted(drawn, "3-1") if len(t.x) == 1 and t.y[0] == 0.0]
    assert double and double[0].x[0] == pytest.approx(poles[i_crit, 0].real, rel=1e-12)


def sweep_grid(key: str) -> np.ndarray:
    """The figure's b/a sweep: the slider's range, with the critical b/a inserted."""
    return paper_figures(Bundle.of(PARAMS))[ids.PAPER_KEYS.index(key)].columns["b/a [kg²]"]


def test_3_2_and_3_3_frequencies_and_damping(drawn):
    f_q, z_q = plotted(drawn, "3-2")[:2]
    assert_close_at_x(f_q, by_kappa1(lambda r: r.f_q), "f_q (3·8) against κ₁", RTOL)
    assert_close_at_x(z_q, by_kappa1(lambda r: r.zeta_q), "ζ_q (3·9) against κ₁", RTOL)
    # f_dq has a square-root corner at the critical b/a: compare on the exact sweep
    grid = sweep_grid("3-3")
    assert_close(plotted(drawn, "3-3")[0].x, grid, "b/a", RTOL)
    r = sd.regulate(S, grid)
    for trace, want, what in zip(plotted(drawn, "3-3")[:3], (r.f_q, r.f_dq, r.zeta_q),
                                 ("f_q (3·8)", "f_dq (3·10)", "ζ_q (3·9)"), strict=True):
        assert_close(trace.y, want, what, RTOL)
    i = int(np.searchsorted(grid, sd.critical_ba(S)))
    assert np.all(plotted(drawn, "3-3")[1].y[i:] == 0) and np.all(r.zeta_q[i:] >= 1)


def test_3_4_lies_on_the_hyperbola_3_11_with_its_45_degree_asymptote(drawn):
    branch, asymptote = plotted(drawn, "3-4")[:2]
    assert_close_at_x(branch, by_kappa1(lambda r: r.kappa2), "κ₂ against κ₁", RTOL)
    z = S.zeta
    k1, k2 = branch.x, branch.y
    lhs = (k1 + 1 + 1 / (4 * z * z)) ** 2 - (k2 + 1) ** 2
    rhs = (1 / (2 * z * z)) * (1 + 1 / (8 * z * z))
    # float32 points: the residual of (3·11) is rounding-sized relative to its terms
    np.testing.assert_allclose(lhs, rhs, rtol=0, atol=1e-6 * float(np.max((k1 + 1) ** 2)) + 1e-6)
    c = 1 / (4 * z * z)
    assert asymptote.y[0] == pytest.approx(c, rel=1e-6)              # through (0, 1/(4ζ²))
    slope = np.diff(asymptote.y) / np.diff(asymptote.x)
    np.testing.assert_allclose(slope, 1.0, rtol=1e-4)                # at 45°
    gap = asymptote.y - k2
    assert np.all(gap[1:] > 0) and gap[-1] < gap[1]                  # approached from below


def test_3_5_kappas_against_ba(drawn):
    k1, k2 = plotted(drawn, "3-5")[:2]
    assert_close_at_x(k1, lambda x: sd.regulate(S, x).kappa1, "κ₁ (3·3)", RTOL)
    assert_close_at_x(k2, lambda x: sd.regulate(S, x).kappa2, "κ₂ (3·3)", RTOL)


def test_3_6_the_undamped_zeta_q_tends_to_one_over_root_two(drawn):
    z_q = plotted(drawn, "3-6")[0]
    undamped = sd.Suspension(S.m, S.f_n, 0.0)
    assert_close_at_x(z_q, lambda x: sd.regulate(undamped, x).zeta_q, "ζ_q (3·12)", RTOL)
    assert np.all(np.diff(z_q.y) >= 0)
    assert np.all(z_q.y <= math.sqrt(0.5) * (1 + 1e-7))
    # the gap to 1/√2 closes like 1/(2√2 R₁) ∝ (b/a)^(-1/2): ÷10 over the last two decades
    gap = math.sqrt(0.5) - z_q.y
    i8 = int(np.argmin(np.abs(z_q.x - 1e8)))
    assert gap[-1] < 2e-3 and gap[-1] / gap[i8] == pytest.approx(0.1, rel=0.05)


def test_3_7_zeta_q_grows_with_zeta_at_fixed_ba(drawn):
    k2, z_q = plotted(drawn, "3-7")[:2]
    ba = PARAMS["ba"]
    core = lambda f: lambda zs: [f(sd.regulate(sd.Suspension(S.m, S.f_n, z), ba))  # noqa: E731
                                 for z in zs]
    assert_close(z_q.x, ZETA_SWEEP, "ζ axis", RTOL)
    assert_close_at_x(z_q, core(lambda r: float(r.zeta_q)), "ζ_q (3·9) against ζ", RTOL)
    assert_close_at_x(k2, core(lambda r: float(r.kappa2)), "κ₂ (3·3) against ζ", RTOL)
    assert np.all(np.diff(z_q.y) > 0)
    assert np.all(np.diff(k2.y) < 0)     # κ₂ falls as ζ grows (3·14)


@pytest.mark.parametrize("key", ["4-2", "4-3", "4-4", "4-5", "4-6", "4-7"])
def test_4_x_waveforms_are_the_closed_form_response(drawn, key):
    case = PRESETS[f"Fig. {key}"]
    unc, ctrl = plotted(drawn, key)[:2]
    for trace, ba in ((unc, 0.0), (ctrl, case["ba"])):
        assert_close_at_x(
            trace, lambda t, ba=ba: sd.half_sine_response(S, ba, case["f_in"], PARAMS["Z"],
                                                          t).acceleration,
            f"Fig. {key} ẋ₂ (4·3), b/a = {ba:g}", RTOL)
    if case["ba"] == 0:
        np.testing.assert_array_equal(ctrl.y, unc.y)                # Fig. 4-5: b/a = 0


def test_4_5_to_4_7_a_heavier_weight_gives_a_smaller_faster_wave(drawn):
    """The paper on Figs. 4-5…4-7 (f_in = 2 Hz): as b/a grows the wave settles sooner, and
    the heaviest weight gives the smallest wave. (That the peak shrinks at every step does
    not hold for every suspension: see docs/errata.md, "Left as printed".)"""
    peaks, settle = [], []
    for key in ("4-5", "4-6", "4-7"):
        ctrl = plotted(drawn, key)[1]
        a = np.abs(ctrl.y)
        peaks.append(a.max())
        settle.append(ctrl.x[np.flatnonzero(a > 0.02 * a.max())[-1]])
    assert peaks[2] < min(peaks[0], peaks[1])
    assert settle[0] > settle[1] > settle[2]

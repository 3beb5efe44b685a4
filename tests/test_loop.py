"""The closed loop ẍ + 2Dẋ + ω_q²x = f/m (3·5) as core API: ClosedLoop, closed_loop, the regime
and discriminant of a regulator, the one decay-window rule."""

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

import suspdash as sd
from suspdash.loop import _decay_window

TABLE_4_1 = sd.Suspension(m=300.0, f_n=1.0, zeta=0.3)
CRIT = sd.critical_ba(TABLE_4_1)

masses = st.floats(50.0, 2000.0)
frequencies = st.floats(0.2, 5.0)
zetas = st.one_of(st.just(0.0), st.just(1.0), st.floats(0.0, 3.0))
bas = st.one_of(st.just(0.0), st.floats(0.0, 10.0).map(lambda e: 10.0**e))


def poles_window(r) -> float:
    """min(6/σ, 10/f_q) from the poles and f_q: the rule as default_duration wrote it before."""
    p1, p2 = r.poles.tolist()
    slowest = -max(p1.real, p2.real)
    tail = 10.0 / float(r.f_q)
    return min(tail, 6.0 / slowest) if slowest > 0 else tail


def window_from_D_wq2(D: float, wq2: float) -> float:
    """The rule as gain_response and suspdash.ui.design._window wrote it (D > 0)."""
    j2 = wq2 - D * D
    slowest = D if j2 >= 0 else wq2 / (D + math.sqrt(-j2))
    return min(10.0 * 2.0 * math.pi / math.sqrt(wq2), 6.0 / slowest)


# ------------------------------------------------------------------ ClosedLoop
def test_closed_loop_fields_and_regimes():
    under, critical, over = (sd.ClosedLoop(D, 4.0) for D in (1.0, 2.0, 3.0))
    assert (under.j2, critical.j2, over.j2) == (3.0, 0.0, -5.0)
    assert (under.regime, critical.regime, over.regime) == ("under", "critical", "over")
    assert under.decay_window == 6.0                                  # 6/D < 10·2π/2
    assert over.decay_window == pytest.approx(6.0 * (3.0 + math.sqrt(5.0)) / 4.0, rel=1e-15)
    undamped = sd.ClosedLoop(0.0, 4.0)                                # ζ = 0, b/a = 0: never decays
    assert undamped.regime == "under" and undamped.decay_window == 10.0 * 2.0 * math.pi / 2.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        under.D = 2.0  # type: ignore[misc]


@pytest.mark.parametrize(("D", "wq2", "name"), [(-1.0, 4.0, "D"), (math.nan, 4.0, "D"),
                                                (1.0, 0.0, "wq2"), (1.0, -4.0, "wq2"),
                                                (1.0, math.inf, "wq2"), ("1", 4.0, "D")])
def test_closed_loop_rejects_bad_values(D, wq2, name):
    with pytest.raises(sd.ParameterError) as info:
        sd.ClosedLoop(D, wq2)
    assert info.value.name == name


def test_closed_loop_of_gains_is_validated_like_gain_response():
    s = TABLE_4_1
    loop = sd.closed_loop(s, 1000.0, 200.0)
    assert loop.wq2 == s.omega * s.omega + 1000.0 / s.m
    assert loop.D == s.zeta * s.omega + 0.5 * 200.0 / s.m
    for k1, k2, name in [(-s.k, 0.0, "k1"), (0.0, -s.c, "k2"), (math.nan, 0.0, "k1")]:
        with pytest.raises(sd.ParameterError) as a:
            sd.closed_loop(s, k1, k2)
        with pytest.raises(sd.ParameterError) as b:
            sd.gain_response(s, k1, k2, 2.0)
        assert a.value.name == b.value.name == name and str(a.value) == str(b.value)
    with pytest.raises(TypeError, match="s must be a Suspension, got dict"):
        sd.closed_loop({}, 0.0, 0.0)


# ------------------------------------------------------------------ the loop of a result
@given(masses, frequencies, zetas, bas)
@example(300.0, 1.0, 0.3, 1e5)
@example(300.0, 1.0, 0.0, 0.0)
@example(300.0, 1.0, 1.0, 0.0)
def test_regulator_loop_is_the_response_loop(m, f_n, zeta, ba):
    """D = ζωR₂ (4·2), ω_q² = ω²R₁ (3·4); the response runs through exactly that loop."""
    s = sd.Suspension(m, f_n, zeta)
    r = sd.regulate(s, ba)
    loop = r.loop
    assert loop.D == float(s.omega * r.zeta_R2) and loop.wq2 == float(r.omega_q) ** 2
    resp = sd.half_sine_response(s, ba, 2.0, t=np.linspace(0.0, 1.0, 11))
    assert resp.loop == loop
    # the default window is the loop's, exactly
    assert sd.default_duration(s, ba, 2.0) == 0.25 + loop.decay_window
    # and the former rule from the poles and f_q to a few ulp (measured worst 31 ulp)
    assert loop.decay_window == pytest.approx(poles_window(r), rel=1e-14)


def test_gain_response_loop_and_window():
    s, k1, k2 = TABLE_4_1, 5000.0, 900.0
    resp = sd.gain_response(s, k1, k2, 2.0)
    assert resp.loop == sd.closed_loop(s, k1, k2)
    assert resp.t[-1] == 0.25 + window_from_D_wq2(resp.loop.D, resp.loop.wq2)
    assert resp.t[-1] == 0.25 + resp.loop.decay_window


def test_sweep_has_no_single_loop():
    sweep = sd.regulate(TABLE_4_1, np.array([1e4, 1e5]))
    with pytest.raises(sd.ParameterError) as info:
        _ = sweep.loop
    assert info.value.name == "ba"


# ------------------------------------------------------------------ the one window rule
@given(st.floats(0.0, 1e4), st.floats(1e-3, 1e8))
@example(0.0, 4.0)
@example(2.0, 4.0)
@example(1e4, 1e-3)
def test_window_rule_floats_and_arrays_agree_bit_for_bit(D, wq2):
    """response_grid evaluates the rule over a sweep; each element is its loop's window."""
    one = sd.ClosedLoop(D, wq2).decay_window
    assert isinstance(one, float)
    many = _decay_window(np.array([D, 0.0, D]), np.array([wq2, wq2, 2.0 * wq2]))
    assert many[0] == one and many[1] == sd.ClosedLoop(0.0, wq2).decay_window
    assert many[2] == sd.ClosedLoop(D, 2.0 * wq2).decay_window
    if D > 0:
        assert one == window_from_D_wq2(D, wq2)


def test_response_grid_covers_every_window_of_the_sweep():
    s, f_in = TABLE_4_1, 2.0
    sweep = sd.regulate(s, np.array([0.0, 1e3, 1e5, CRIT, 1e9]))
    T = float(sd.response_grid(sweep, f_in)[-1])
    windows = [sd.regulate(s, float(ba)).loop.decay_window for ba in sweep.ba]
    assert T == pytest.approx(0.5 / f_in + max(windows), rel=1e-14)


# ------------------------------------------------------------------ discriminant, regime
def ui_numbers_disc(s, ba):
    """R₁ − (ζR₂)² as suspdash.ui.equations._numbers forms it (2026-12)."""
    r = sd.regulate(s, ba)
    R1, z = float(r.R1), s.zeta
    disc = 0.5 * (R1 + 1.0) - z * z * R1 * R1
    return disc, "under" if disc > 0 else "critical" if disc == 0 else "over"


@given(masses, frequencies, zetas, bas)
@example(300.0, 1.0, 0.3, CRIT)
@example(300.0, 1.0, 1.0, 0.0)
@example(300.0, 1.0, 0.0, 1e5)
@example(300.0, 1.0, 2.0, 0.0)
def test_discriminant_and_regime_agree_with_the_poles(m, f_n, zeta, ba):
    s = sd.Suspension(m, f_n, zeta)
    r = sd.regulate(s, ba)
    disc, regime = ui_numbers_disc(s, ba)
    assert r.discriminant == disc and np.shape(r.discriminant) == ()
    assert r.regime == regime and isinstance(r.regime, str)
    p1, p2 = complex(r.poles[0]), complex(r.poles[1])
    if regime == "under":                       # (3·6): a complex pair
        assert p1.imag > 0 and p2 == p1.conjugate()
    else:                                       # real poles; equal when critical (3·7)
        assert p1.imag == 0 and p2.imag == 0
        if regime == "critical":
            assert p1.real == pytest.approx(p2.real, rel=1e-12)
    sweep = sd.regulate(s, np.array([ba, 0.0, 2.0 * ba]))
    assert sweep.discriminant.shape == (3,) and sweep.regime.shape == (3,)
    assert sweep.regime[1] == sd.regulate(s, 0.0).regime
    assert sweep.discriminant[0] == pytest.approx(disc, rel=1e-14, abs=1e-15)


def test_regime_is_what_the_equations_panel_prints():
    from suspdash.ui.equations import _numbers
    from suspdash.ui.results import Bundle
    for zeta, ba in [(0.3, 1e5), (0.3, 1e8), (1.0, 0.0), (0.0, 1e5), (1.5, 1e5)]:
        params = dict(zeta=zeta, m=300.0, f_n=1.0, ba=ba, f_in=2.0, Z=29.42)
        n = _numbers(Bundle.of(params).equations)
        r = sd.regulate(sd.Suspension(300.0, 1.0, zeta), ba)
        assert r.regime == n.regime and float(r.discriminant) == n.values["disc"]
        assert r.loop.D == n.values["D"] and r.loop.wq2 == n.values["wq2"]


def test_regime_names_each_b_a_of_a_sweep():
    sweep = sd.regulate(TABLE_4_1, np.array([0.0, 1e5, CRIT, 1e9]))
    assert sweep.regime[0] == "under" and sweep.regime[1] == "under"
    assert sweep.regime[3] == "over"
    assert list(sweep.regime) == [sd.regulate(TABLE_4_1, float(b)).regime for b in sweep.ba]


@given(masses, frequencies, zetas, bas)
def test_loop_regime_is_the_regulators_away_from_critical(m, f_n, zeta, ba):
    """J² = ω_q² − D² and ω²(R₁ − (ζR₂)²) are one number rounded two ways."""
    s = sd.Suspension(m, f_n, zeta)
    r = sd.regulate(s, ba)
    if abs(float(r.discriminant)) > 1e-9 * float(r.R1):
        assert r.loop.regime == r.regime

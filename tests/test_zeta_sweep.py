"""regulate_zeta: the closed form (2·7)–(3·10) vectorised over ζ at one b/a (Fig. 3-7)."""

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

import suspdash as sd

FIELDS = ["q", "v", "w", "R1", "R2", "zeta_R2", "k1", "k2", "kappa1", "kappa2", "omega_q",
          "f_q", "zeta_q", "f_dq", "F"]
RTOL = 1e-14   # the same operations as regulate's scalar path; math.hypot may differ by an ulp

masses = st.floats(10.0, 5000.0)
frequencies = st.floats(0.1, 20.0)
# ζ = 0 exactly, the subnormal ζ whose ζ² underflows, and 1e-150 … 5
zetas = st.one_of(st.just(0.0), st.just(5e-324), st.floats(1e-150, 5.0))
bas = st.one_of(st.just(0.0), st.floats(-3.0, 12.0).map(lambda e: 10.0**e))
weights = st.floats(-6.0, 6.0).map(lambda e: 10.0**e)


def critical_zeta(m, ba):
    """The ζ at which the poles meet for this b/a: (ζR₂)² = R₁ (3·7) solved for ζ."""
    R1 = math.sqrt(1 + ba / m**2)
    return math.sqrt((R1 + 1) / (2 * R1**2))


@settings(max_examples=200)
@given(masses, frequencies, st.lists(zetas, min_size=1, max_size=16), bas, weights)
@example(300.0, 1.0, [0.0, 0.3, 1.0, 2.0], 1e5, 1.0)                 # Fig. 3-7 at Table 4-1
@example(300.0, 1.0, [0.0, 0.3], 0.0, 1.0)                           # b/a = 0: the passive system
@example(300.0, 1.0, [critical_zeta(300.0, 1e5), 0.0], 1e5, 1.0)     # a double pole (3·7)
@example(10.0, 20.0, [0.0, 5.0, 5e-324], 1e12, 1e-6)                 # the box's corners
def test_equals_regulate_pointwise(m, f_n, zeta, ba, a):
    """Element i of regulate_zeta is regulate(Suspension(m, f_n, ζᵢ), ba), field by field."""
    sweep = sd.regulate_zeta(m, f_n, np.array(zeta), ba, a=a)
    n = len(zeta)
    assert (sweep.m, sweep.f_n, sweep.ba, sweep.a) == (m, f_n, ba, a)
    np.testing.assert_array_equal(sweep.zeta, zeta)
    assert sweep.P.shape == (n, 2, 2) and sweep.poles.shape == (n, 2)
    for i, z in enumerate(zeta):
        one = sd.regulate(sd.Suspension(m, f_n, z), ba, a=a)
        for name in FIELDS:
            assert getattr(sweep, name).shape == (n,), name
            # assert_allclose: inf only matches inf (R₂, κ₂ at ζ = 0), 0 only matches 0
            np.testing.assert_allclose(getattr(sweep, name)[i], getattr(one, name),
                                       rtol=RTOL, atol=0, err_msg=f"{name} at ζ = {z!r}")
        np.testing.assert_allclose(sweep.P[i], one.P, rtol=RTOL, atol=0)
        np.testing.assert_allclose(sweep.poles[i], one.poles, rtol=RTOL, atol=0)


def test_zeta_zero_limits():
    """ζ = 0: R₂ = κ₂ = inf for b/a > 0 (c = 0), ζR₂ = √(κ₁/2) (2·14), ζ_q of (3·12)."""
    sweep = sd.regulate_zeta(300.0, 1.0, [0.0, 0.0], 1e5)
    assert np.all(sweep.R2 == np.inf) and np.all(sweep.kappa2 == np.inf)
    assert sweep.zeta_R2[0] == pytest.approx(math.sqrt(sweep.kappa1[0] / 2), rel=1e-15)
    assert sweep.zeta_q[0] == pytest.approx(math.sqrt(0.5 * (1 - 1 / sweep.R1[0])), rel=1e-14)
    off = sd.regulate_zeta(300.0, 1.0, [0.0, 0.5], 0.0)
    np.testing.assert_array_equal(off.R2, [1.0, 1.0])
    np.testing.assert_array_equal(off.kappa2, [0.0, 0.0])
    np.testing.assert_array_equal(off.zeta_q, [0.0, 0.5])


def test_scalar_zeta_gives_0d_fields():
    one = sd.regulate_zeta(300.0, 1.0, 0.3, 1e5)
    ref = sd.regulate(sd.Suspension(300.0, 1.0, 0.3), 1e5)
    assert np.shape(one.zeta) == () and np.shape(one.kappa2) == ()
    assert one.P.shape == (2, 2) and one.poles.shape == (2,)
    for name in FIELDS:
        assert getattr(one, name) == pytest.approx(getattr(ref, name), rel=RTOL, abs=0), name
    assert one.omega == pytest.approx(ref.suspension.omega, rel=0)


def test_zeta_independent_fields_are_constant():
    """(3·3), (3·8): κ₁, R₁, k₁, v, f_q do not depend on ζ; κ₂ falls and ζ_q rises with ζ."""
    sweep = sd.regulate_zeta(250.0, 1.2, np.linspace(0.0, 2.0, 41), 3e5)
    for name in ("kappa1", "R1", "k1", "v", "f_q", "omega_q"):
        assert np.all(getattr(sweep, name) == getattr(sweep, name)[0]), name
    assert np.all(np.diff(sweep.kappa2) < 0)
    assert np.all(np.diff(sweep.zeta_q) > 0)


# ------------------------------------------------------------------ bad input
BAD = [
    # (kwargs overriding the good call, parameter named, unit)
    ({"m": 0.0}, "m", "kg"),
    ({"m": -300.0}, "m", "kg"),
    ({"m": math.nan}, "m", "kg"),
    ({"m": "300"}, "m", "kg"),
    ({"m": np.array([300.0])}, "m", "kg"),
    ({"f_n": 0.0}, "f_n", "Hz"),
    ({"f_n": math.inf}, "f_n", "Hz"),
    ({"f_n": True}, "f_n", "Hz"),
    ({"zeta": [0.3, -0.1]}, "zeta", "-"),
    ({"zeta": [0.3, math.nan]}, "zeta", "-"),
    ({"zeta": [0.3, math.inf]}, "zeta", "-"),
    ({"zeta": -0.1}, "zeta", "-"),
    ({"zeta": []}, "zeta", "-"),
    ({"zeta": [[0.1, 0.2]]}, "zeta", "-"),
    ({"zeta": [0.1, [0.2]]}, "zeta", "-"),
    ({"zeta": ["0.1"]}, "zeta", "-"),
    ({"zeta": None}, "zeta", "-"),
    ({"ba": -1.0}, "ba", "kg²"),
    ({"ba": math.nan}, "ba", "kg²"),
    ({"ba": [1e4, 1e5]}, "ba", "kg²"),   # one b/a per call: the sweep is over ζ
    ({"a": 0.0}, "a", "1/(N²·s)"),
    ({"a": -1.0}, "a", "1/(N²·s)"),
]


@pytest.mark.parametrize(("override", "name", "unit"), BAD,
                         ids=[f"{n}={o[n]!r}"[:40] for o, n, _ in BAD])
def test_bad_input_names_parameter_unit_range_value(override, name, unit):
    kwargs = {"m": 300.0, "f_n": 1.0, "zeta": [0.0, 0.3], "ba": 1e5, "a": 1.0, **override}
    with pytest.raises(sd.ParameterError) as info:
        sd.regulate_zeta(**kwargs)
    err = info.value
    assert (err.name, err.unit) == (name, unit)
    text = str(err)
    assert text.startswith(f"{name} must be a finite number") and f"[{unit}]" in text
    assert ", got " in text

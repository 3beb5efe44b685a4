"""Frequency response of the true acceleration and the half-sine spectrum.

H(jω) = ẋ₂/f against scipy.signal.freqresp of the same state space and against the FFT of
the impulse response simulated by solve_ivp; the pulse's transform against quadrature, and
H·F against the FFT of the closed-form half-sine response of suspdash.response.
"""

import math

import numpy as np
import pytest
import scipy.signal as ss
from scipy.integrate import quad, solve_ivp

import suspdash as sd
from suspdash.frequency import (
    acceleration_response,
    acceleration_spectrum,
    acceleration_state_space,
    half_sine_spectrum,
)

TABLE_4_1 = sd.Suspension(m=300.0, f_n=1.0, zeta=0.3)


def _cases():
    """(name, suspension, k1, k2): passive, the paper's, the true acceleration's, stroke."""
    light = sd.Suspension(m=250.0, f_n=1.5, zeta=0.1)
    heavy = sd.Suspension(m=1200.0, f_n=0.6, zeta=1.4)
    out = [("passive", TABLE_4_1, 0.0, 0.0), ("passive-light", light, 0.0, 0.0),
           ("passive-overdamped", heavy, 0.0, 0.0)]
    for s in (TABLE_4_1, light):
        for form, kw in (("paper", {}), ("true", {}), ("stroke", dict(stroke=0.5))):
            r = sd.lq_regulate(s, 1e5, form, **kw)
            out.append((f"{form}-m{s.m:g}", s, float(r.k1), float(r.k2)))
    return out


CASES = _cases()
IDS = [c[0] for c in CASES]


@pytest.mark.parametrize("name, s, k1, k2", CASES, ids=IDS)
def test_matches_freqresp_of_the_state_space(name, s, k1, k2):
    """scipy.signal.freqresp of (A_cl, B, C_acc, D), 1e-12 relative from 1 mHz to 1 kHz.

    freqresp goes through a transfer function; for input f [N] its numerator
    poly(A − BC) + (D − 1)·poly(A) cancels to s²/m only up to rounding, which puts spurious
    zeros at ~±2.5e-6j rad/s (6e-8 relative error at 0.01 rad/s). The same system with the
    input measured as f/m (B·m, D·m, divided back) cancels exactly: A − (Bm)C = [[0, 1],
    [0, 0]].
    """
    A, B, C, D = acceleration_state_space(s, k1, k2)
    f = np.logspace(-3, 3, 121)
    w = 2 * np.pi * f
    _, H = ss.freqresp(ss.StateSpace(A, B * s.m, C, D * s.m), w)
    np.testing.assert_allclose(acceleration_response(s, f, k1, k2), H / s.m, rtol=1e-12)


@pytest.mark.parametrize("name, s, k1, k2", CASES, ids=IDS)
def test_is_c_resolvent_b_plus_d(name, s, k1, k2):
    """C_acc(jωI − A_cl)⁻¹B + 1/m by a complex solve, in SI units. Its two terms cancel to
    −ω²/(mW) below f_q, so its own rounding is ~eps·W/ω² relative: the tolerance."""
    A, B, C, D = acceleration_state_space(s, k1, k2)
    f = np.logspace(-2, 3, 51)
    w = 2 * np.pi * f
    want = np.array([(C @ np.linalg.solve(1j * x * np.eye(2) - A, B))[0, 0] + D[0, 0]
                     for x in w])
    got = acceleration_response(s, f, k1, k2)
    W = -A[1, 0]
    assert np.all(np.abs(got - want) <= 16 * np.finfo(float).eps * (1 + W / w**2) * np.abs(want))
    assert np.allclose(A[1], C[0], rtol=0, atol=0)      # C_acc is A_cl's second row


@pytest.mark.parametrize("name, s, k1, k2", CASES, ids=IDS)
def test_matches_fft_of_the_simulated_impulse_response(name, s, k1, k2):
    """H against the FFT of the impulse response, simulated (solve_ivp, DOP853, rtol 1e-12).

    A unit force impulse gives x(0+) = B = (0, 1/m) and ẋ₂(t) = δ(t)/m + a(t),
    a = C_acc x(t): H(jω) = 1/m + ∫₀^∞ a(t)e^{−jωt}dt. The FFT of the samples, with half
    weight on a(0), is that integral by the trapezoidal rule (h = 1 ms, T = 2¹⁷h = 131 s,
    after which the slowest mode is below e^{−80}). Its error is, by Euler–Maclaurin,
    (h²/12)·|a'(0) − jωa(0)| (a jumps from 0 to a(0) = −V/m at t = 0). Tolerance 1e-3
    relative over the band where that bound is below half of it and f <= f_s/20 = 50 Hz:
    there the remaining errors (the h⁴ term, the ODE's 1e-12, the truncation) are < 1e-7,
    and the check that the measured error follows the bound shows the band is the FFT's,
    not the transfer function's.
    """
    A, B, C, D = acceleration_state_space(s, k1, k2)
    h, n = 1e-3, 2**17
    t = np.arange(n) * h
    sol = solve_ivp(lambda _, x: A @ x, (0.0, t[-1]), B[:, 0], method="DOP853", t_eval=t,
                    rtol=1e-12, atol=1e-18)
    assert sol.success
    a = (C @ sol.y)[0]
    assert abs(a[-1]) < 1e-30 + 1e-12 * abs(a[0])
    spectrum = np.fft.rfft(a)
    f = np.fft.rfftfreq(n, h)
    H_fft = D[0, 0] + h * (spectrum - 0.5 * a[0])
    H = acceleration_response(s, f, k1, k2)
    w = 2 * np.pi * f
    da0 = (C @ A @ B)[0, 0]
    bound = h**2 / 12 * np.abs(da0 - 1j * w * a[0])
    with np.errstate(divide="ignore"):
        predicted = bound / np.abs(H)
    band = (predicted <= 0.5e-3) & (f <= 0.05 / h) & (f > 0)
    assert f[band].min() <= 0.3 and f[band].max() >= 49.0, "the band covers 0.3–49 Hz"
    rel = np.abs(H_fft[band] - H[band]) / np.abs(H[band])
    assert rel.max() <= 1e-3
    assert np.all(rel <= 1.2 * predicted[band] + 1e-7)


def test_passive_values():
    """|H(0)| = 0, |H(f_n)| = 1/(2ζm) for the passive system, |H| → 1/m at high frequency;
    ζ = 0 has |H| = inf at f_n (no warning)."""
    s = TABLE_4_1
    H = acceleration_response(s, [0.0, s.f_n, 1e6])
    assert H[0] == 0
    assert abs(H[1]) == pytest.approx(1 / (2 * s.zeta * s.m), rel=1e-14)
    assert abs(H[2]) == pytest.approx(1 / s.m, rel=1e-10)
    undamped = sd.Suspension(m=300.0, f_n=1.0, zeta=0.0)
    assert acceleration_response(undamped, 1.0) == complex(math.inf, 0.0)
    assert isinstance(acceleration_response(s, 2.0), complex)


@pytest.mark.parametrize("zeta", [0.0, 0.1, 0.3, 0.6])
def test_true_acceleration_optimum_keeps_the_peak_frequency(zeta):
    """|H| of s²/(s² + 2ζ_qω_q s + ω_q²) peaks at ω_q/√(1 − 2ζ_q²) with height
    1/(2ζ_q√(1 − ζ_q²)m). For (b), ω_q² = ω²/√(1+β) and 1 − 2ζ_q² = (1 − 2ζ²)/√(1+β) (lq), so
    the peak stays at the passive f_n/√(1 − 2ζ²) for every b/a while it flattens towards
    1/m; the paper's (a) moves it up. Checked on a grid of 1e-5 relative spacing."""
    s = sd.Suspension(m=300.0, f_n=1.0, zeta=zeta)
    f_peak = s.f_n / math.sqrt(1 - 2 * zeta**2)
    f = f_peak * (1 + np.linspace(-0.5, 0.5, 100001))
    heights = []
    for ba in (1e2, 1e4, 1e5, 1e6, 1e8):
        r = sd.lq_regulate(s, ba, "true")
        H = np.abs(acceleration_response(s, f, float(r.k1), float(r.k2)))
        assert f[H.argmax()] == pytest.approx(f_peak, rel=2e-5)
        zq = float(r.zeta_q)
        assert H.max() == pytest.approx(1 / (2 * zq * math.sqrt(1 - zq * zq) * s.m), rel=1e-9)
        heights.append(H.max())
        p = sd.lq_regulate(s, ba, "paper")
        Hp = np.abs(acceleration_response(s, 10 * f, float(p.k1), float(p.k2)))
        assert 10 * f[Hp.argmax()] > 1.001 * f_peak
    assert np.all(np.diff(heights) < 0) and heights[-1] < 1.01 / s.m


# ------------------------------------------------------------ the half-sine
@pytest.mark.parametrize("f_in", [0.5, 2.0, 7.0])
def test_half_sine_spectrum_matches_quadrature(f_in):
    """∫₀^τ Z sin(πt/τ)e^{−jωt}dt by quad, 1e-12 of |F(0)| (absolute: F has zeros).

    quad's own error is kept below 1e-14·Zτ absolute (relative targets fail at F's zeros)."""
    Z, tau = 29.42, 0.5 / f_in
    f = np.concatenate([np.linspace(0.0, 12 * f_in, 61), [f_in, 3 * f_in, 5 * f_in]])
    F = half_sine_spectrum(f, f_in, Z)
    for fi, Fi in zip(f, F, strict=True):
        w = 2 * np.pi * fi
        # QAWO: quadrature for an oscillating weight cos(ωt), sin(ωt)
        re, im = (quad(lambda t: Z * math.sin(math.pi * t / tau), 0, tau, weight=kind, wvar=w,
                       epsabs=1e-14 * Z * tau, epsrel=1e-10)[0] for kind in ("cos", "sin"))
        assert abs(Fi - complex(re, -im)) <= 1e-12 * 2 * Z * tau / math.pi


def test_half_sine_spectrum_values():
    Z, f_in = 3.0, 2.0
    tau = 0.5 / f_in
    assert half_sine_spectrum(0.0, f_in, Z) == pytest.approx(2 * Z * tau / math.pi, rel=1e-15)
    assert abs(half_sine_spectrum(f_in, f_in, Z)) == pytest.approx(Z * tau / 2, rel=1e-15)
    for j in (1, 2, 3):
        assert abs(half_sine_spectrum((2 * j + 1) * f_in, f_in, Z)) < 1e-16 * Z
    far = np.array([100.0, 1000.0])     # |F| → Z f_in |cos(πfτ)|/(πf²)
    np.testing.assert_allclose(np.abs(half_sine_spectrum(far, f_in, Z)) * far**2
                               / np.abs(np.cos(np.pi * far * tau)), Z * f_in / np.pi, rtol=1e-3)


def _pulse_response(s, f_in, Z, k1, k2, t):
    """ẋ₂ on ``t`` under the half-sine: the closed form of suspdash.response for the
    passive system, solve_ivp (DOP853, rtol 1e-12, restarted at the kink τ) otherwise."""
    if k1 == 0 and k2 == 0:
        return sd.half_sine_response(s, 0.0, f_in, Z, t=t).acceleration
    A, B, C, D = acceleration_state_space(s, k1, k2)
    tau = 0.5 / f_in
    on = t <= tau

    def rhs(tt, x):
        return A @ x + B[:, 0] * (Z * math.sin(math.pi * tt / tau) if tt < tau else 0.0)
    first = solve_ivp(rhs, (0.0, tau), [0.0, 0.0], method="DOP853", rtol=1e-12, atol=1e-18,
                      t_eval=t[on], dense_output=True)
    second = solve_ivp(rhs, (tau, t[-1]), first.sol(tau), method="DOP853", rtol=1e-12,
                       atol=1e-18, t_eval=t[~on])
    x = np.concatenate([first.y, second.y], axis=1)
    force = np.where(on, Z * np.sin(np.pi * t / tau), 0.0)
    return (C @ x)[0] + D[0, 0] * force


def test_acceleration_spectrum_matches_the_fft_of_the_half_sine_response():
    """H·F against the FFT of the response to the pulse: the closed-form ẋ₂ of
    half_sine_response (passive) and a simulation (the true-acceleration optimum,
    b/a = 1e5). Trapezoidal rule, h = 0.5 ms over 2¹⁷h = 65.5 s. ẋ₂ is continuous, its slope
    jumps by ZΩ/m at 0 and at τ, so the rule's error is about (h²/12)·2ZΩ/m: tolerance 1e-3
    of |H·F| where that is below half of it (all of 0.1–5 Hz, and up to 20 Hz but near F's
    zeros at 6, 10, 14, 18 Hz)."""
    s, f_in, Z = TABLE_4_1, 2.0, 29.42
    h, n = 0.5e-3, 2**17
    t = np.arange(n) * h
    f = np.fft.rfftfreq(n, h)
    bound = h**2 / 12 * 2 * Z * 2 * np.pi * f_in / s.m
    r = sd.lq_regulate(s, 1e5, "true")
    for k1, k2 in ((0.0, 0.0), (float(r.k1), float(r.k2))):
        acc = _pulse_response(s, f_in, Z, k1, k2, t)
        X = h * (np.fft.rfft(acc) - 0.5 * acc[0])
        want = acceleration_spectrum(s, f, f_in, Z, k1, k2)
        band = (f > 0) & (f <= 20.0) & (bound <= 0.5e-3 * np.abs(want))
        assert band[(f >= 0.1) & (f <= 5.0)].all() and band[(f >= 0.1) & (f <= 20)].mean() > 0.7
        rel = np.abs(X[band] - want[band]) / np.abs(want[band])
        assert rel.max() <= 1e-3, (k1, k2)


@pytest.mark.parametrize("call, name", [
    (lambda: acceleration_response(TABLE_4_1, -1.0), "f_hz"),
    (lambda: acceleration_response(TABLE_4_1, [1.0, math.nan]), "f_hz"),
    (lambda: acceleration_response(TABLE_4_1, 1.0, k1=-TABLE_4_1.k), "k1"),
    (lambda: acceleration_response(TABLE_4_1, 1.0, k2=-2 * TABLE_4_1.c), "k2"),
    (lambda: acceleration_response(TABLE_4_1, 1.0, k1=math.inf), "k1"),
    (lambda: half_sine_spectrum(1.0, 0.0), "f_in"),
    (lambda: half_sine_spectrum(1.0, 2.0, Z=math.nan), "Z"),
    (lambda: acceleration_state_space(TABLE_4_1, k1="1"), "k1"),
])
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(sd.ParameterError) as err:
        call()
    assert err.value.name == name


def test_not_a_suspension():
    with pytest.raises(TypeError, match="Suspension"):
        acceleration_response(None, 1.0)

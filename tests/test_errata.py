"""The paper's misprints (docs/errata.md): printed form vs corrected form vs an independent result.

Independent results come from scipy only: solve_continuous_are for P, numpy's eig of A − BK
for the poles, and solve_ivp for the time response. Each test shows the printed form
disagreeing with that result and the corrected form agreeing. Cases are the paper's
Table 4-1 system (m = 300 kg, f_n = 1 Hz, ζ = 0.3, Z = 29.42 N) and a few other dampings; all
are far from the corner where scipy's CARE loses digits (ζ = 0 with b/(am²) < 1e-6), and each
scipy solution is checked to satisfy (2·5) to 1e-13 of its terms before use.
"""

import math
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg as sla
from scipy.integrate import solve_ivp

import suspdash as sd

Z_TABLE = 29.42
TABLE_4_1 = sd.Suspension(m=300.0, f_n=1.0, zeta=0.3)
A_WEIGHT = 1.0


def scipy_care(s, ba, a=A_WEIGHT):
    """P, K = R⁻¹BᵀP and the poles eig(A − BK) from scipy, with P's residual checked."""
    A, B, C = s.A, s.B, s.C
    Q = ba * a * C.T @ C
    P = sla.solve_continuous_are(A, B, Q, np.array([[a]]))
    terms = [A.T @ P, P @ A, Q, P @ B @ B.T @ P / a]
    residual = terms[0] + terms[1] + terms[2] - terms[3]
    assert np.linalg.norm(residual) <= 1e-13 * sum(np.linalg.norm(x) for x in terms)
    K = B.T @ P / a
    return P, K, np.linalg.eigvals(A - B @ K)


def underdamped_pole(poles):
    lam = poles[np.argmax(poles.imag)]
    assert lam.imag > 0
    return lam


def differs(printed, true, rel=1e-6):
    """The printed value misses the independent one by 1000 times the corrected form's 1e-9."""
    return abs(printed - true) > rel * abs(true)


CASES = [(0.3, 1e4), (0.3, 1e5), (0.3, 1e6), (0.05, 1e5), (1.5, 1e5), (0.3, 1e8)]
CASE_IDS = [f"zeta{z}-ba{ba:g}" for z, ba in CASES]
UNDERDAMPED = [(0.3, 1e4), (0.3, 1e5), (0.3, 1e6), (0.05, 1e5), (0.05, 1e7)]  # below (3·7)
UNDERDAMPED_IDS = [f"zeta{z}-ba{ba:g}" for z, ba in UNDERDAMPED]


@pytest.mark.parametrize(("zeta", "ba"), CASES, ids=CASE_IDS)
def test_eq_2_10_R2_radical(zeta, ba):
    """(2·8), (2·10): R₂ = √(R₁² + (R₁−1)/(2ζ²)), not √(1 + β + 1/(2ζ²))·(√(1+β) − 1)."""
    s = sd.Suspension(300.0, 1.0, zeta)
    m, om, a = s.m, s.omega, A_WEIGHT
    P, _, _ = scipy_care(s, ba)
    R2_true = 1 + P[1, 1] / (2 * a * m**2 * zeta * om)          # w = 2am²ζω(R₂ − 1) (2·8)
    beta = ba / (a * m**2)
    R1 = math.sqrt(1 + beta)
    printed = math.sqrt(1 + beta + 1 / (2 * zeta**2)) * (math.sqrt(1 + beta) - 1)
    corrected = math.sqrt(R1**2 + (R1 - 1) / (2 * zeta**2))
    assert differs(printed, R2_true)
    assert corrected == pytest.approx(R2_true, rel=1e-9)
    assert float(sd.regulate(s, ba).R2) == pytest.approx(corrected, rel=1e-14)


@pytest.mark.parametrize(("zeta", "ba"), CASES, ids=CASE_IDS)
def test_eq_2_9_q_expanded(zeta, ba):
    """(2·9): the expansion misplaces R₂'s radical; the short form 2am²ζω³R₁(R₂ − R₁) holds."""
    s = sd.Suspension(300.0, 1.0, zeta)
    m, om, a = s.m, s.omega, A_WEIGHT
    P, _, _ = scipy_care(s, ba)
    beta = ba / (a * m**2)
    r1 = math.sqrt(1 + beta)
    printed = 2 * a * m**2 * zeta * om**3 * r1 * (
        math.sqrt(1 + beta + 1 / (2 * zeta**2)) * (r1 - 1) - r1)
    R2 = math.sqrt(r1**2 + (r1 - 1) / (2 * zeta**2))
    corrected = 2 * a * m**2 * zeta * om**3 * r1 * (R2 - r1)
    assert differs(printed, P[0, 0])
    assert corrected == pytest.approx(P[0, 0], rel=1e-9)
    assert float(sd.regulate(s, ba).q) == pytest.approx(P[0, 0], rel=1e-9)


def test_symbol_list_velocity_gain_is_k2():
    """The symbol list gives k₁ twice; [N·s/m] is the unit of the velocity gain k₂ = w/(am)
    (3·2), the gain on x₂: u = −k₁x₁ − k₂x₂ (3·1). Checked against scipy's gain K = R⁻¹BᵀP."""
    text = (Path(__file__).resolve().parents[2] / "shared" / "seed"
            / "000_4216bf13c7f92230.txt")
    s = sd.Suspension(300.0, 1.0, 0.3)
    _, K, _ = scipy_care(s, 1e5)
    r = sd.regulate(s, 1e5)
    assert float(r.k2) == pytest.approx(K[0, 1], rel=1e-9)    # the x₂ (velocity) entry
    assert float(r.k1) == pytest.approx(K[0, 0], rel=1e-9)
    if text.exists():    # the print, where the paper is at hand
        lines = text.read_text(encoding="utf-8").splitlines()
        gains = [ln for ln in lines if "フィードバック係数" in ln and ln.startswith("k ")]
        assert [ln.split(":")[0].strip() for ln in gains] == ["k ₁", "k ₁"]
        assert "[Ns/m]" in gains[1]


@pytest.mark.parametrize(("zeta", "ba"), CASES, ids=CASE_IDS)
def test_eq_2_13_det_uses_w(zeta, ba):
    """(2·13): F = (qw − v²)/(am²ω²)² = |P|/(am²ω²)², not (qω − v²)/(am²ω²)²."""
    s = sd.Suspension(300.0, 1.0, zeta)
    m, om, a = s.m, s.omega, A_WEIGHT
    P, _, _ = scipy_care(s, ba)
    q, v, w = P[0, 0], P[0, 1], P[1, 1]
    scale = (a * m**2 * om**2) ** 2
    F_true = np.linalg.det(P) / scale
    printed = (q * om - v**2) / scale
    corrected = (q * w - v**2) / scale
    assert differs(printed, F_true)
    assert corrected == pytest.approx(F_true, rel=1e-9)
    # and the closed form on the right of (2·13), with the corrected R₂
    R1 = math.sqrt(1 + ba / (a * m**2))
    R2 = math.sqrt(R1**2 + (R1 - 1) / (2 * zeta**2))
    closed = 4 * zeta**2 * R1 * (R2 - R1) * (R2 - 1) - (R1 - 1) ** 2
    assert closed == pytest.approx(F_true, rel=1e-8)
    assert float(sd.riccati_F(s, ba)) == pytest.approx(F_true, rel=1e-8)


@pytest.mark.parametrize(("zeta", "ba"), CASES, ids=CASE_IDS)
def test_eq_3_5_closed_loop_matrix(zeta, ba):
    """(3·5): A_q = [[0, 1], [−ω² − v/(am²), −2ζω − w/(am²)]]; the print keeps one row with
    0/(am²) and 1/(am²) in place of v/(am²) and w/(am²)."""
    s = sd.Suspension(300.0, 1.0, zeta)
    m, om, a = s.m, s.omega, A_WEIGHT
    P, K, _ = scipy_care(s, ba)
    Aq_true = s.A - s.B @ K
    v, w = P[0, 1], P[1, 1]
    printed = np.array([[-om**2 - 0 / (a * m**2), -2 * zeta * om - 1 / (a * m**2)]])
    corrected = np.array([[0.0, 1.0],
                          [-om**2 - v / (a * m**2), -2 * zeta * om - w / (a * m**2)]])
    assert printed.shape != Aq_true.shape                      # the first row is lost
    assert differs(printed[0, 0], Aq_true[1, 0]) and differs(printed[0, 1], Aq_true[1, 1])
    np.testing.assert_allclose(corrected, Aq_true, rtol=1e-12, atol=0)
    # (3·4): the same entries are ω²R₁ and 2ζωR₂
    r = sd.regulate(s, ba)
    assert -Aq_true[1, 0] == pytest.approx(om**2 * r.R1, rel=1e-12)
    assert -Aq_true[1, 1] == pytest.approx(2 * om * r.zeta_R2, rel=1e-12)


@pytest.mark.parametrize(("zeta", "ba"), UNDERDAMPED, ids=UNDERDAMPED_IDS)
def test_eq_3_9_last_form(zeta, ba):
    """(3·9): ζ_q = ζ√(1 + κ₁ + (1/(2ζ²))(1 − 1/(1+κ₁))), not … (1 − 1/κ₁).

    Compared squared: for κ₁ < 1 the printed radicand can be negative (no real ζ_q at all).
    """
    s = sd.Suspension(300.0, 1.0, zeta)
    _, _, poles = scipy_care(s, ba)
    lam = underdamped_pole(poles)
    zeta_q_true = -lam.real / abs(lam)
    kappa1 = math.sqrt(1 + ba / (A_WEIGHT * s.m**2)) - 1
    printed_sq = zeta**2 * (1 + kappa1 + (1 / (2 * zeta**2)) * (1 - 1 / kappa1))
    corrected = zeta * math.sqrt(1 + kappa1 + (1 / (2 * zeta**2)) * (1 - 1 / (1 + kappa1)))
    assert differs(printed_sq, zeta_q_true**2)
    assert corrected == pytest.approx(zeta_q_true, rel=1e-9)
    assert float(sd.regulate(s, ba).zeta_q) == pytest.approx(corrected, rel=1e-13)


@pytest.mark.parametrize("ba", [1e3, 1e5, 1e7, 1e9])
def test_eq_3_13_fdq_undamped(ba):
    """(3·13) at ζ = 0: f_dq = √((1 + R₁)/2) f_n = √(1 + κ₁/2) f_n, not √(κ₁/2) f_n."""
    s = sd.Suspension(300.0, 1.0, 0.0)
    _, _, poles = scipy_care(s, ba)
    f_dq_true = underdamped_pole(poles).imag / (2 * math.pi)
    R1 = math.sqrt(1 + ba / (A_WEIGHT * s.m**2))
    kappa1 = R1 - 1
    printed = math.sqrt(kappa1 / 2) * s.f_n
    middle = math.sqrt(0.5 * (1 + R1)) * s.f_n
    corrected = math.sqrt(1 + kappa1 / 2) * s.f_n
    assert differs(printed, f_dq_true)
    assert middle == pytest.approx(f_dq_true, rel=1e-9)
    assert corrected == pytest.approx(f_dq_true, rel=1e-9)
    assert float(sd.regulate(s, ba).f_dq) == pytest.approx(corrected, rel=1e-14)


@pytest.mark.parametrize("zeta", [0.05, 0.3, 2.0, 10.0, 100.0])
def test_eq_3_14_limit_form(zeta):
    """(3·14): κ₂/ζ_q = (√R₁/ζ)(1 − 1/R₂), not √(R₁/ζ)(1 − 1/R₂); both → 0 as ζ → ∞.

    κ₂ = k₂/c from scipy's gain, ζ_q = −(λ₁ + λ₂)/(2√(λ₁λ₂)) from scipy's poles (valid in every
    regime), R₁, R₂ from scipy's v, w via (2·7), (2·8). ζ = 1 is left out: there the two forms
    coincide.
    """
    s = sd.Suspension(300.0, 1.0, zeta)
    ba = 1e6
    m, om, a = s.m, s.omega, A_WEIGHT
    P, K, poles = scipy_care(s, ba)
    kappa2 = K[0, 1] / (2 * zeta * m * om)
    zeta_q = -(poles.sum().real) / (2 * math.sqrt(np.prod(poles).real))
    ratio_true = kappa2 / zeta_q
    R1 = 1 + P[0, 1] / (a * m**2 * om**2)
    R2 = 1 + P[1, 1] / (2 * a * m**2 * zeta * om)
    printed = math.sqrt(R1 / zeta) * (1 - 1 / R2)
    corrected = math.sqrt(R1) / zeta * (1 - 1 / R2)
    assert differs(printed, ratio_true)
    assert corrected == pytest.approx(ratio_true, rel=1e-9)


# ----------------------------------------------------------------- time domain
def integrate_loop(s, k1, k2, f_in, Z, t_end, laplace_s=(), t_eval=None):
    """ẋ = A_q x + B f (3·5) by DOP853 in two pieces (force on over [0, τ], then off), with
    extra states ∫₀ᵗ e^{−σt'}x₁dt' and ∫₀ᵗ e^{−σt'}x₂dt' for each real σ in laplace_s."""
    m, om, z = s.m, s.omega, s.zeta
    a21, a22 = -om**2 - k1 / m, -2 * z * om - k2 / m
    Om, tau = 2 * math.pi * f_in, 0.5 / f_in
    sig = np.asarray(laplace_s, dtype=float)

    def rhs(t, y, on):
        f = Z * math.sin(Om * t) if on else 0.0
        e = np.exp(-sig * t)
        return np.concatenate([[y[1], a21 * y[0] + a22 * y[1] + f / m], e * y[0], e * y[1]])

    y0 = np.zeros(2 + 2 * sig.size)
    scale = np.concatenate([[Z / (m * om**2), Z / (m * om)], np.full(2 * sig.size, Z / m)])
    kw = {"method": "DOP853", "rtol": 1e-12, "atol": 1e-16 * scale}
    t_eval = np.asarray(t_eval if t_eval is not None else [t_end], dtype=float)
    on = t_eval <= tau
    p1 = solve_ivp(rhs, (0, tau), y0, t_eval=np.append(t_eval[on], tau), args=(True,), **kw)
    p2 = solve_ivp(rhs, (tau, t_end), p1.y[:, -1], t_eval=t_eval[~on], args=(False,), **kw)
    assert p1.success and p2.success
    y = np.concatenate([p1.y[:, :-1], p2.y], axis=1)
    f = np.where(on, Z * np.sin(Om * np.where(on, t_eval, 0.0)), 0.0)
    acc = a21 * y[0] + a22 * y[1] + f / m                       # true ẋ₂ from the state
    return t_eval, y, acc


@pytest.mark.parametrize(("ba", "f_in"), [(1e5, 1.0), (1e4, 2.0), (1e6, 2.0)],
                         ids=["table4-1-fig4-3", "table4-1-fig4-6", "table4-1-fig4-7"])
def test_eq_4_1_velocity_transform(ba, f_in):
    """(4·1): X₂(s) = s·X₁(s) carries s/(s² + (π/τ)²), not s/(s + (π/τ)²).

    The Laplace integrals ∫₀^∞ e^{−σt}x(t)dt of the ODE solution are integrated as extra
    states up to T = τ + 40/σ_min, at real σ = 0.5, 2, 5 1/s; both printed rows are compared
    with them.
    """
    s = TABLE_4_1
    m, om, a = s.m, s.omega, A_WEIGHT
    P, K, poles = scipy_care(s, ba)
    v, w = P[0, 1], P[1, 1]
    Om, tau = 2 * math.pi * f_in, 0.5 / f_in
    sig = np.array([0.5, 2.0, 5.0])
    t_end = tau + 40 / min(sig.min(), -poles.real.max())
    _, y, _ = integrate_loop(s, K[0, 0], K[0, 1], f_in, Z_TABLE, t_end, laplace_s=sig)
    X1_ode, X2_ode = y[2:5, -1], y[5:8, -1]
    char = sig**2 + (2 * s.zeta * om + w / (a * m**2)) * sig + om**2 + v / (a * m**2)
    common = Z_TABLE * Om / m / char * (1 + np.exp(-tau * sig))
    X1 = common / (sig**2 + Om**2)
    X2_printed = common * sig / (sig + Om**2)
    X2_corrected = common * sig / (sig**2 + Om**2)
    np.testing.assert_allclose(X1, X1_ode, rtol=1e-8)
    assert np.all(np.abs(X2_printed - X2_ode) > 1e-6 * np.abs(X2_ode))
    np.testing.assert_allclose(X2_corrected, X2_ode, rtol=1e-8)
    np.testing.assert_allclose(X2_corrected, sig * X1, rtol=1e-15)


@pytest.mark.parametrize(("zeta", "ba", "f_in"),
                         [(0.3, 1e4, 2.0), (0.3, 1e5, 0.5), (0.3, 1e6, 2.0), (0.05, 1e5, 3.0)],
                         ids=["table4-1-fig4-6", "table4-1-fig4-2", "table4-1-fig4-7",
                              "zeta0.05"])
def test_eq_4_2_J_and_K(zeta, ba, f_in):
    """(4·2): J = √(−D² + ω² + v/(am²)) (print: v/(2am²)); K = (ω_q² − ω_in²)/(2D), and its
    last form must use ω_q², not ω_dq². Against the scipy poles λ = −D ± iJ.

    J is compared squared: at b/a = 1e6 the printed radicand is negative (no real J)."""
    s = sd.Suspension(300.0, 1.0, zeta)
    m, om, a = s.m, s.omega, A_WEIGHT
    P, _, poles = scipy_care(s, ba)
    v, w = P[0, 1], P[1, 1]
    lam = underdamped_pole(poles)
    J_true, D_true, wq2_true = lam.imag, -lam.real, abs(lam) ** 2
    D = s.zeta * om + w / (2 * a * m**2)
    assert D == pytest.approx(D_true, rel=1e-10)
    J2_printed = -(D**2) + om**2 + v / (2 * a * m**2)
    J_corrected = math.sqrt(-(D**2) + om**2 + v / (a * m**2))
    assert differs(J2_printed, J_true**2)
    assert J_corrected == pytest.approx(J_true, rel=1e-9)
    # K: the defining first form vs the printed and corrected last forms
    w_in = 2 * math.pi * f_in
    K_def = (om**2 + v / (a * m**2) - w_in**2) / (2 * s.zeta * om + w / (a * m**2))
    zeta_q, R1 = D_true / math.sqrt(wq2_true), wq2_true / om**2
    K_printed = (J_true**2 - w_in**2) / (2 * om * zeta_q * math.sqrt(R1))    # ω_dq = J
    K_corrected = (wq2_true - w_in**2) / (2 * om * zeta_q * math.sqrt(R1))
    assert differs(K_printed, K_def)
    assert K_corrected == pytest.approx(K_def, rel=1e-9)


def eq_4_3(t, D, J, K, Om, tau, Z, m, third_numerator):
    """(4·3) as printed, with the third term's numerator left open."""
    S = (t > tau).astype(float)                                          # (4·4)
    ts = t - tau
    den = K**2 + Om**2
    return Z * Om / (2 * D * m) * (
        Om**2 / den * (np.cos(Om * t) + S * np.cos(Om * ts))
        - Om * K / den * (np.sin(Om * t) + S * np.sin(Om * ts))
        - third_numerator / den * (np.exp(-D * t) * np.cos(J * t)
                                   + S * np.exp(-D * ts) * np.cos(J * ts))
        + (D + K + (D - K) * K**2 / den) / J * (np.exp(-D * t) * np.sin(J * t)
                                                + S * np.exp(-D * ts) * np.sin(J * ts)))


@pytest.mark.parametrize(("zeta", "ba", "f_in"),
                         [(0.3, 1e5, 0.5), (0.3, 1e5, 1.0), (0.3, 1e5, 3.0), (0.3, 1e4, 2.0),
                          (0.3, 1e6, 2.0), (0.0, 1e5, 2.0)],
                         ids=["table4-1-fig4-2", "table4-1-fig4-3", "table4-1-fig4-4",
                              "table4-1-fig4-6", "table4-1-fig4-7", "zeta0"])
def test_eq_4_3_third_term(zeta, ba, f_in):
    """(4·3): the third term's factor is (π/τ)²/(K² + (π/τ)²), not (π/τ)/(K² + (π/τ)²).

    With D, J, K of (4·2) from scipy's poles, the corrected (4·3) is the ODE's acceleration to
    1e-9 of its peak (measured worst 8.4e-12); the printed one misses by 0.28–1.1 of the peak
    and is not even 0 at t = 0 although f(0) = 0 and x(0) = 0.
    """
    s = sd.Suspension(300.0, 1.0, zeta)
    _, K_gain, poles = scipy_care(s, ba)
    lam = underdamped_pole(poles)
    D, J = -lam.real, lam.imag
    Om, tau = 2 * math.pi * f_in, 0.5 / f_in
    K = (abs(lam) ** 2 - Om**2) / (2 * D)
    t_end = tau + 8 / D
    t, _, acc_ode = integrate_loop(s, K_gain[0, 0], K_gain[0, 1], f_in, Z_TABLE, t_end,
                                   t_eval=np.linspace(0.0, t_end, 2001))
    peak = np.max(np.abs(acc_ode))
    args = (D, J, K, Om, tau, Z_TABLE, s.m)
    printed = eq_4_3(t, *args, third_numerator=Om)
    corrected = eq_4_3(t, *args, third_numerator=Om**2)
    assert np.max(np.abs(corrected - acc_ode)) <= 1e-9 * peak
    assert np.max(np.abs(printed - acc_ode)) > 1e-2 * peak
    assert abs(corrected[0]) <= 1e-15 * peak
    assert abs(printed[0]) > 1e-2 * peak
    resp = sd.half_sine_response(s, ba, f_in, Z=Z_TABLE, t=t)
    assert np.max(np.abs(resp.acceleration - corrected)) <= 1e-9 * peak


def test_figs_4_5_to_4_7_peak_and_settling():
    """Left as printed (§4 on Figs. 4-5…4-7): at f_in = 2 Hz the peak |ẋ₂| first grows a little
    with b/a and then falls, while the settling time falls throughout. Peaks from an
    independent ODE integration on a dense grid; settling from the core's metrics."""
    s, f_in = TABLE_4_1, 2.0
    tau = 1.0 / (2.0 * f_in)
    peaks, settling = [], []
    for ba in (0.0, 1e4, 1e5, 1e6):
        K = np.zeros((1, 2)) if ba == 0 else scipy_care(s, ba)[1]
        A_cl = s.A - s.B @ K

        def rhs(t, x, A_cl=A_cl):
            f = Z_TABLE * math.sin(math.pi * t / tau) if t <= tau else 0.0
            return A_cl @ x + s.B[:, 0] * f

        t1 = np.linspace(0.0, tau, 2001)
        t2 = np.linspace(tau, 4.0, 20001)
        a1 = solve_ivp(rhs, (0, tau), [0.0, 0.0], t_eval=t1, rtol=1e-11, atol=1e-14)
        a2 = solve_ivp(rhs, (tau, 4.0), a1.y[:, -1], t_eval=t2, rtol=1e-11, atol=1e-14)
        acc = np.concatenate([[rhs(t, x)[1] for t, x in zip(a1.t, a1.y.T, strict=True)],
                              [rhs(t, x)[1] for t, x in zip(a2.t, a2.y.T, strict=True)]])
        peaks.append(float(np.max(np.abs(acc))))
        resp = sd.half_sine_response(s, ba, f_in, Z_TABLE)
        assert sd.response_metrics(resp).peak_acceleration == pytest.approx(peaks[-1],
                                                                             rel=1e-6)
        settling.append(sd.response_metrics(resp).settling_time)
    assert peaks[0] < peaks[1] < peaks[2]          # not "smaller at every step"
    assert peaks[3] < peaks[0]                     # but the heaviest weight is the smallest
    assert settling[0] > settling[1] > settling[2] > settling[3]
    assert peaks == pytest.approx([0.07508, 0.07661, 0.07816, 0.05572], abs=5e-6)

"""Response to the half-sine axle force, closed form in every damping regime (4·1)–(4·4).

For 0 <= t <= τ the state is the response to Z·sin(Ωt) started at rest,
Ω = π/τ = 2π f_in. Its Laplace transform (4·1) is split into partial
fractions over E = Δ² + 4D²Ω², Δ = ω_q² − Ω², D = ζωR₂ (4·2), and every
difference that cancels near resonance (Ω ≈ ω_dq, D → 0) or near critical
damping (J → 0) is written in product form (sin a − sin b = 2cos·sin, sinc,
expm1). For t > τ the force is zero (S = 1 in (4·4)) and the state is the
free closed-loop motion from x(τ): x(t) = Φ(t − τ)·x(τ), with
Φ(t) = c(t)·I + s(t)·(A_q + D·I), c = e^{−Dt}cos Jt, s = e^{−Dt}sin(Jt)/J
(cosh/sinh when overdamped, t·e^{−Dt} when critically damped).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import ParameterError, check_array, check_scalar
from .model import Suspension
from .regulator import RegulatorResult, regulate

__all__ = [
    "HalfSineResponse",
    "ResponseMetrics",
    "default_duration",
    "half_sine_force",
    "half_sine_response",
    "response_metrics",
]

#: Default number of samples when ``t`` is None.
DEFAULT_SAMPLES = 2001
#: The window ends when the slowest mode has decayed by e^{−6} (≈ 0.25 %) ...
DECAY_E_FOLDS = 6.0
#: ... but after at most this many periods of f_q (an undamped system never decays).
MAX_PERIODS = 10.0
#: Settling band: |acceleration| stays within this fraction of its peak.
SETTLING_FRACTION = 0.02


@dataclass(frozen=True)
class HalfSineResponse:
    """Samples of the response to the half-sine axle force (4·1)–(4·4)."""

    suspension: Suspension
    ba: float                 #: weight ratio b/a; 0 = uncontrolled [kg²]
    f_in: float               #: input frequency, τ = 1/(2 f_in) [Hz]
    Z: float                  #: force amplitude [N]
    tau: float                #: pulse duration τ [s]
    k1: float                 #: displacement gain used [N/m]
    k2: float                 #: velocity gain used [N·s/m]
    t: np.ndarray             #: sample times [s]
    force: np.ndarray         #: axle force f(t) [N]
    control: np.ndarray       #: actuator force u = −k₁x₁ − k₂x₂ (3·1) [N]
    displacement: np.ndarray  #: x₁ [m]
    velocity: np.ndarray      #: x₂ [m/s]
    acceleration: np.ndarray  #: true sprung-mass acceleration ẋ₂ = (f + u)/m − ω²x₁ − 2ζωx₂ [m/s²]


@dataclass(frozen=True)
class ResponseMetrics:
    """Scalar measures of one response (see :func:`response_metrics`)."""

    peak_acceleration: float  #: max |ẋ₂| [m/s²]
    rms_acceleration: float   #: RMS of ẋ₂ over the sampled window [m/s²]
    peak_stroke: float        #: max |x₁| [m]
    peak_control: float       #: max |u| [N]
    settling_time: float      #: 2 % settling time of ẋ₂ [s]; inf if not settled in the window
    cost: float               #: J of (2·4) over [0, ∞) for the given a, b [unitless]


def half_sine_force(t, f_in: float, Z: float = 29.42) -> np.ndarray:
    """Half-sine axle force f(t) = Z sin(πt/τ) for 0 <= t <= τ, else 0 (4·1, 4·4). [N]

    Parameters
    ----------
    t : float or 1-D array
        Time. [s]
    f_in : float
        Input frequency f_in = 1/(2τ). [Hz], > 0
    Z : float
        Amplitude. [N]
    """
    f_in = check_scalar(f_in, "f_in", "Hz", lower=0, strict=True)
    Z = check_scalar(Z, "Z", "N")
    t = check_array(t, "t", "s")
    tau = 0.5 / f_in
    inside = (t >= 0) & (t <= tau)
    return np.where(inside, Z * np.sin(2.0 * math.pi * f_in * np.where(inside, t, 0.0)), 0.0)


def _sinc(x):
    """sin(x)/x, 1 at 0."""
    safe = np.where(x == 0, 1.0, x)
    return np.where(x == 0, 1.0, np.sin(safe) / safe)


def _expm1_ratio(x):
    """(1 − e^{−x})/x, 1 at 0 (x >= 0)."""
    safe = np.where(x == 0, 1.0, x)
    return np.where(x == 0, 1.0, -np.expm1(-safe) / safe)


def _free_basis(t, D: float, j2: float):
    """c(t) = e^{−Dt}cos(Jt) and s(t) = e^{−Dt}sin(Jt)/J, J² = j2, for t >= 0.

    Continuous through j2 = 0 (critical damping, s = t·e^{−Dt}); overdamped
    modes use the slow rate ω_q²/(D + μ) and expm1, so nothing overflows.
    """
    if j2 > 0:
        J = math.sqrt(j2)
        e = np.exp(-D * t)
        return e * np.cos(J * t), e * t * _sinc(J * t)
    mu = math.sqrt(-j2)
    slow = (D * D - mu * mu) / (D + mu) if D + mu > 0 else 0.0   # D − μ without cancellation
    es = np.exp(-slow * t)
    return es * 0.5 * (1.0 + np.exp(-2.0 * mu * t)), es * t * _expm1_ratio(2.0 * mu * t)


def _sine_onset(t, D: float, wq2: float, Om: float):
    """(x₁, x₂, ẋ₂)·m/(ZΩ) for the force Z·sin(Ωt) applied at t = 0 to ẍ + 2Dẋ + ω_q²x = f/m.

    Inverse Laplace transform of (4·1) without the delayed term; the
    acceleration is the corrected (4·3). Valid for t >= 0.
    """
    j2 = wq2 - D * D
    Delta = wq2 - Om * Om
    E = Delta * Delta + 4.0 * D * D * Om * Om
    c, s = _free_basis(t, D, j2)
    sinO, cosO = np.sin(Om * t), np.cos(Om * t)
    if j2 > 0:
        J = math.sqrt(j2)
        hs, hd = 0.5 * (Om + J) * t, 0.5 * (Om - J) * t
        sinc_hd = _sinc(hd)
        sincJ = _sinc(J * t)
        # divided difference of x·sin(xt) between x = J and x = Ω
        DD = sinO + J * t * np.cos(hs) * sinc_hd
        if D == 0.0:   # undamped: E may vanish at resonance; use the limits directly
            x1 = -t * (np.cos(hs) * sinc_hd - sincJ) / (Om * (J + Om))
            x2 = np.sin(hs) * t * sinc_hd / (J + Om)
            return x1, x2, DD / (J + Om)
        em1 = np.expm1(-D * t)
        J_minus_Om = (Delta - D * D) / (J + Om)
        Cdiff = -2.0 * np.sin(hs) * np.sin(hd) - np.cos(J * t) * em1          # cos Ωt − c
        Sdiff = (np.exp(-D * t) * (J_minus_Om * DD + D * D * t * sincJ)
                 + Om * sinO * em1)                                            # ω_q² s − Ω sin Ωt
        S1 = (-J_minus_Om * t * (np.cos(hs) * sinc_hd - sincJ) / Om
              - t * sincJ * em1)                                               # sin(Ωt)/Ω − s
    else:
        Cdiff = cosO - c
        Sdiff = wq2 * s - Om * sinO
        S1 = sinO / Om - s
    x1 = (-2.0 * D * Cdiff + Delta * S1 + 2.0 * D * D * s) / E
    x2 = (Delta * Cdiff - D * (Sdiff - Om * Om * S1)) / E
    acc = (2.0 * D * Om * Om * Cdiff + Delta * Sdiff + 2.0 * D * D * Om * Om * s) / E
    return x1, x2, acc


def _states(reg: RegulatorResult, f_in: float, Z: float, t: np.ndarray):
    """x₁, x₂ and the true acceleration ẋ₂ at times t (any order, any sign)."""
    s = reg.suspension
    D = float(s.omega * reg.zeta_R2)             # (4·2)
    wq2 = float(reg.omega_q) ** 2                # ω²R₁ (3·4)
    Om = 2.0 * math.pi * f_in                    # π/τ
    tau = 0.5 / f_in
    pref = Z * Om / s.m
    during = (t >= 0) & (t <= tau)
    after = t > tau
    x1, x2, acc = (pref * v for v in _sine_onset(np.where(during, t, 0.0), D, wq2, Om))
    # state at τ from the same formulas; then free motion with S = 1 (4·4)
    y1, y2, _ = (pref * float(v[0]) for v in _sine_onset(np.array([tau]), D, wq2, Om))
    dt = np.where(after, t - tau, 0.0)
    c, sf = _free_basis(dt, D, wq2 - D * D)
    a_tau = -wq2 * y1 - 2.0 * D * y2             # f(τ) = 0
    x1_free = c * y1 + sf * (D * y1 + y2)
    x2_free = c * y2 - sf * (wq2 * y1 + D * y2)
    acc_free = (c - D * sf) * a_tau - wq2 * sf * y2
    zero = 0.0
    x1 = np.where(during, x1, np.where(after, x1_free, zero))
    x2 = np.where(during, x2, np.where(after, x2_free, zero))
    acc = np.where(during, acc, np.where(after, acc_free, zero))
    return x1, x2, acc


def default_duration(s: Suspension, ba: float, f_in: float) -> float:
    """End of the default time window for :func:`half_sine_response`. [s]

    τ + min(6/σ, 10/f_q): the pulse, then until the slowest closed-loop mode
    (decay rate σ) has fallen by e^{−6} ≈ 0.25 %, but no longer than ten
    periods of f_q (an undamped system never decays).
    """
    f_in = check_scalar(f_in, "f_in", "Hz", lower=0, strict=True)
    reg = regulate(s, ba)
    if np.ndim(reg.ba) != 0:
        raise ParameterError("ba", "kg²", "a single finite number >= 0", ba)
    slowest = float(-np.max(reg.poles.real))
    tail = MAX_PERIODS / float(reg.f_q)
    if slowest > 0:
        tail = min(tail, DECAY_E_FOLDS / slowest)
    return 0.5 / f_in + tail


def half_sine_response(s: Suspension, ba: float, f_in: float, Z: float = 29.42,
                       t=None) -> HalfSineResponse:
    """Response of the regulated suspension to a half-sine axle force (4·1)–(4·4).

    Parameters
    ----------
    s : Suspension
        The passive system.
    ba : float
        Weight ratio b/a; 0 gives the uncontrolled (passive) system. [kg²], >= 0
    f_in : float
        Input frequency f_in = 1/(2τ) (Table 4-1). [Hz], > 0
    Z : float
        Force amplitude; Table 4-1 uses 29.42 N (3 kgf). [N]
    t : 1-D array, optional
        Sample times [s], finite; times before 0 give zero. When None, 2001
        samples on [0, :func:`default_duration`].

    Returns
    -------
    HalfSineResponse

    Notes
    -----
    The acceleration is the corrected (4·3) (third term's factor is
    (π/τ)², not π/τ) generalised to critically and overdamped loops; it is
    the true ẋ₂, including f/m and u/m. See the module docstring for how
    cancellation is avoided.
    """
    reg = regulate(s, ba)
    if np.ndim(reg.ba) != 0:
        raise ParameterError("ba", "kg²", "a single finite number >= 0", ba)
    f_in = check_scalar(f_in, "f_in", "Hz", lower=0, strict=True)
    Z = check_scalar(Z, "Z", "N")
    if t is None:
        t = np.linspace(0.0, default_duration(s, ba, f_in), DEFAULT_SAMPLES)
    else:
        t = check_array(t, "t", "s")
        t = np.atleast_1d(t)
    x1, x2, acc = _states(reg, f_in, Z, t)
    k1, k2 = float(reg.k1), float(reg.k2)
    return HalfSineResponse(
        suspension=s, ba=float(reg.ba), f_in=f_in, Z=Z, tau=0.5 / f_in, k1=k1, k2=k2,
        t=t, force=half_sine_force(t, f_in, Z), control=-(k1 * x1 + k2 * x2),
        displacement=x1, velocity=x2, acceleration=acc,
    )


def _lyapunov_companion(wq2: float, D: float, Q: np.ndarray) -> np.ndarray:
    """X with A_qᵀX + XA_q + Q = 0 for A_q = [[0, 1], [−ω_q², −2D]]; inf entries if D = 0."""
    if D <= 0:
        return np.full((2, 2), math.inf)
    y = Q[0, 0] / (2.0 * wq2)
    z = (2.0 * y + Q[1, 1]) / (4.0 * D)
    x = wq2 * z + 2.0 * D * y - Q[0, 1]
    return np.array([[x, y], [y, z]])


def _cost(resp: HalfSineResponse, ba: float, a: float) -> float:
    """J = ∫₀^∞ (b·y₂² + a·u²) dt of (2·4) along the response, b = (b/a)·a.

    [0, τ]: composite 8-point Gauss–Legendre on panels no wider than a
    fraction of the fastest period; (τ, ∞): x(τ)ᵀ X x(τ) with X from the
    closed-loop Lyapunov equation (X = P for the optimal loop).
    """
    s = resp.suspension
    reg = regulate(s, resp.ba)
    b = ba * a
    om, z = s.omega, s.zeta
    k = np.array([resp.k1, resp.k2])
    c_row = np.array([-om * om, -2.0 * z * om])
    D = float(om * reg.zeta_R2)
    wq2 = float(reg.omega_q) ** 2
    tau = resp.tau
    fastest = max(math.sqrt(wq2) + D, 2.0 * math.pi * resp.f_in)
    panels = max(1, math.ceil(tau * fastest / 2.0))
    nodes, weights = np.polynomial.legendre.leggauss(8)
    edges = np.linspace(0.0, tau, panels + 1)
    half = 0.5 * np.diff(edges)
    tt = ((edges[:-1] + half)[:, None] + half[:, None] * nodes).ravel()
    ww = (half[:, None] * weights).ravel()
    x1, x2, _ = _states(reg, resp.f_in, resp.Z, tt)
    y2 = c_row[0] * x1 + c_row[1] * x2
    u = -(k[0] * x1 + k[1] * x2)
    during = float(np.sum(ww * (b * y2 * y2 + a * u * u)))
    xt = np.array([v[0] for v in _states(reg, resp.f_in, resp.Z, np.array([tau]))[:2]])
    if not np.any(xt):
        return during
    Q = b * np.outer(c_row, c_row) + a * np.outer(k, k)
    X = _lyapunov_companion(wq2, D, Q)
    return during + float(xt @ X @ xt)


def _refined_peak(resp: HalfSineResponse, values: np.ndarray, which: str) -> float:
    """max |values| on the samples, refined between the neighbours of the largest sample."""
    i = int(np.argmax(np.abs(values)))
    peak = float(abs(values[i]))
    t = resp.t
    if t.size < 3:
        return peak
    lo, hi = t[max(i - 1, 0)], t[min(i + 1, t.size - 1)]
    reg = regulate(resp.suspension, resp.ba)
    for _ in range(2):
        tt = np.linspace(lo, hi, 65)
        x1, x2, acc = _states(reg, resp.f_in, resp.Z, tt)
        vals = {"acc": acc, "x1": x1, "u": -(resp.k1 * x1 + resp.k2 * x2)}[which]
        j = int(np.argmax(np.abs(vals)))
        peak = max(peak, float(abs(vals[j])))
        lo, hi = tt[max(j - 1, 0)], tt[min(j + 1, 64)]
    return peak


def response_metrics(resp: HalfSineResponse, ba: float | None = None,
                     a: float = 1.0) -> ResponseMetrics:
    """Peak, RMS, stroke, control force, settling time and cost of a response.

    Parameters
    ----------
    resp : HalfSineResponse
        The response (its own sampling defines RMS and settling).
    ba : float, optional
        Weight ratio b/a used for the cost J (2·4) [kg²]; defaults to the
        response's own. Pass the controlled b/a to price the passive response
        with the same weights.
    a : float
        Energy weight R = a of (2·4). [1/(N²·s)], > 0

    Returns
    -------
    ResponseMetrics

    Notes
    -----
    Peaks are max |·| of the closed form, located on the samples and refined
    between the neighbouring samples. RMS is √(∫ẋ₂²dt / (t_end − t₀)) by the
    trapezoidal rule over the sampled window. Settling time is the first
    time after which |ẋ₂| stays within 2 % of its peak for the rest of the
    window (linear interpolation at the crossing); inf if the last sample is
    still outside the band. The cost is over [0, ∞), independent of the window.
    """
    if not isinstance(resp, HalfSineResponse):
        raise TypeError(f"resp must be a HalfSineResponse, got {type(resp).__name__}")
    ba = resp.ba if ba is None else check_scalar(ba, "ba", "kg²", lower=0)
    a = check_scalar(a, "a", "1/(N²·s)", lower=0, strict=True)
    t, acc = resp.t, resp.acceleration
    peak = _refined_peak(resp, acc, "acc")
    span = float(t[-1] - t[0]) if t.size > 1 else 0.0
    rms = math.sqrt(float(np.trapezoid(acc * acc, t)) / span) if span > 0 else float(abs(acc[0]))
    outside = np.abs(acc) > SETTLING_FRACTION * peak
    if peak == 0 or not outside.any():
        settling = float(t[0])
    else:
        last = int(np.flatnonzero(outside)[-1])
        if last == t.size - 1:
            settling = math.inf
        else:
            a0, a1 = abs(acc[last]), abs(acc[last + 1])
            thr = SETTLING_FRACTION * peak
            frac = (a0 - thr) / (a0 - a1) if a0 != a1 else 0.0
            settling = float(t[last] + frac * (t[last + 1] - t[last]))
    return ResponseMetrics(
        peak_acceleration=peak,
        rms_acceleration=rms,
        peak_stroke=_refined_peak(resp, resp.displacement, "x1"),
        peak_control=_refined_peak(resp, resp.control, "u") if (resp.k1 or resp.k2) else 0.0,
        settling_time=settling,
        cost=_cost(resp, ba, a),
    )

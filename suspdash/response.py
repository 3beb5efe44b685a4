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

import cmath
import math
from dataclasses import dataclass, field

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
    "response_grid",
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
#: Growth of the step in the grid clusters after the force's kinks.
GRID_GROWTH = 1.08
_GROWTH_POWERS = GRID_GROWTH ** np.arange(1000)   # step k / first step
_GROWTH_SUMS = np.cumsum(_GROWTH_POWERS)          # offset of point k / first step


@dataclass(frozen=True)
class _Loop:
    """Scalars of one closed loop and one pulse, and the state at τ (computed once)."""

    D: float       # ζωR₂ (4·2) [1/s]
    wq2: float     # ω_q² = ω²R₁ (3·4) [1/s²]
    Om: float      # Ω = π/τ [rad/s]
    tau: float     # [s]
    pref: float    # ZΩ/m [N/(kg·s)]
    k1: float
    k2: float

    @property
    def j2(self) -> float:
        return self.wq2 - self.D * self.D


def _make_loop(reg: RegulatorResult, f_in: float, Z: float) -> _Loop:
    s = reg.suspension
    D = float(s.omega * reg.zeta_R2)
    wq2 = float(reg.omega_q) ** 2
    Om = 2.0 * math.pi * f_in
    tau = 0.5 / f_in
    return _Loop(D, wq2, Om, tau, Z * Om / s.m, float(reg.k1), float(reg.k2))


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
    regulator: RegulatorResult = field(repr=False, compare=False, default=None)  #: the loop used
    _loop: _Loop = field(repr=False, compare=False, default=None)


@dataclass(frozen=True)
class ResponseMetrics:
    """Scalar measures of one response (see :func:`response_metrics`)."""

    peak_acceleration: float  #: max |ẋ₂| in the window, located on the samples and refined [m/s²]
    rms_acceleration: float   #: RMS of ẋ₂ over the sampled window [m/s²]
    peak_stroke: float        #: max |x₁| in the window, as above [m]
    peak_control: float       #: max |u| in the window, as above [N]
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
    return _force(np.atleast_1d(t), 2.0 * math.pi * f_in, 0.5 / f_in, Z)


def _force(t: np.ndarray, Om: float, tau: float, Z: float) -> np.ndarray:
    out = np.zeros(t.size)
    inside = (t >= 0) & (t <= tau)
    out[inside] = Z * np.sin(Om * t[inside])
    return out


def _sinc(x):
    """sin(x)/x, 1 at 0."""
    safe = np.where(x == 0, 1.0, x)
    return np.where(x == 0, 1.0, np.sin(safe) / safe)


def _expm1_ratio(x):
    """(1 − e^{−x})/x, 1 at 0 (x >= 0)."""
    safe = np.where(x == 0, 1.0, x)
    return np.where(x == 0, 1.0, -np.expm1(-safe) / safe)


def _exp_on_grid(lam: complex, t: np.ndarray) -> np.ndarray:
    """e^{λt} for sorted t; the uniformly spaced tail by a running product.

    The product's relative error grows like k·ε (2e-13 after 2000 steps); it
    saves the complex exponential where grids are uniform.
    """
    n = t.size
    if n > 64:
        h = t[-1] - t[-2]
        d = np.diff(t)
        off = np.flatnonzero(np.abs(d - h) > 1e-9 * h)
        start = int(off[-1]) + 1 if off.size else 0
        k = n - start
        if h > 0 and k > 64 and abs(t[-1] - (t[start] + h * (k - 1))) <= 1e-12 * t[-1]:
            out = np.empty(n, dtype=complex)
            out[:start] = np.exp(lam * t[:start])
            tail = out[start:]
            tail.fill(cmath.exp(lam * h))
            tail[0] = cmath.exp(lam * t[start])
            np.cumprod(tail, out=tail)
            return out
    return np.exp(lam * t)


def _free_basis(t, D: float, j2: float):
    """c(t) = e^{−Dt}cos(Jt) and s(t) = e^{−Dt}sin(Jt)/J, J² = j2, for t >= 0.

    Continuous through j2 = 0 (critical damping, s = t·e^{−Dt}); overdamped
    modes use the slow rate ω_q²/(D + μ) and expm1, so nothing overflows.
    """
    if j2 > 0:
        J = math.sqrt(j2)
        z = _exp_on_grid(complex(-D, J), t)
        return z.real, z.imag / J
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
    if j2 > 0:
        J = math.sqrt(j2)
        n = t.size
        # one call per transcendental: arguments Ωt, (Ω+J)t/2, (Ω−J)t/2, Jt
        args = np.multiply.outer([Om, 0.5 * (Om + J), 0.5 * (Om - J), J], t).ravel()
        sn, cs = np.sin(args), np.cos(args[n:])
        sincs = np.divide(sn[2 * n:], args[2 * n:], out=np.ones(2 * n), where=args[2 * n:] != 0)
        sinO, sin_hs, sin_hd, sinJ = sn[:n], sn[n:2 * n], sn[2 * n:3 * n], sn[3 * n:]
        cos_hs, cosJ = cs[:n], cs[2 * n:]
        sinc_hd, sincJ = sincs[:n], sincs[n:]
        # divided difference of x·sin(xt) between x = J and x = Ω
        DD = sinO + args[3 * n:] * cos_hs * sinc_hd
        if D == 0.0:   # undamped: E may vanish at resonance; use the limits directly
            x1 = (cos_hs * sinc_hd - sincJ) * t * (-1.0 / Om)
            x2 = sin_hs * sinc_hd * t
            return np.stack([x1, x2, DD]) / (J + Om)
        mdt = -D * t
        em1, e = np.expm1(mdt), np.exp(mdt)
        tsJ = sinJ * (1.0 / J)                                      # sin(Jt)/J
        s = e * tsJ
        J_minus_Om = (Delta - D * D) / (J + Om)
        Cdiff = sin_hs * sin_hd * -2.0 - cosJ * em1                  # cos Ωt − c
        Sdiff = e * (J_minus_Om * DD + D * D * tsJ) + Om * sinO * em1  # ω_q² s − Ω sin Ωt
        S1 = (cos_hs * sinc_hd - sincJ) * t * (-J_minus_Om / Om) - tsJ * em1  # sin(Ωt)/Ω − s
    else:
        c, s = _free_basis(t, D, j2)
        sinO, cosO = np.sin(Om * t), np.cos(Om * t)
        Cdiff = cosO - c
        Sdiff = wq2 * s - Om * sinO
        S1 = sinO / Om - s
    # x₁, x₂, ẋ₂ = rows of M·(Cdiff, Sdiff, S1, s)/E: the partial fractions of (4·1)
    M = np.array([[-2.0 * D, 0.0, Delta, 2.0 * D * D],
                  [Delta, -D, D * Om * Om, 0.0],
                  [2.0 * D * Om * Om, Delta, 0.0, 2.0 * D * D * Om * Om]]) / E
    return M @ np.stack([Cdiff, Sdiff, S1, s])


def _states(loop: _Loop, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows x₁, x₂, ẋ₂ at times t (any order, any sign), and the state x(τ)."""
    out = np.zeros((3, t.size))
    if t.size > 1 and np.all(t[1:] >= t[:-1]):      # sorted: contiguous pieces
        i0, i1 = np.searchsorted(t, [0.0, loop.tau], side="left")
        i1 = int(np.searchsorted(t, loop.tau, side="right"))
        during, after = slice(int(i0), i1), slice(i1, None)
        n_after = t.size - i1
    else:
        during, after = (t >= 0) & (t <= loop.tau), t > loop.tau
        n_after = int(np.count_nonzero(after))
    # the pulse's samples and τ itself in one evaluation of the closed form
    onset = loop.pref * _sine_onset(np.append(t[during], loop.tau), loop.D, loop.wq2, loop.Om)
    out[:, during] = onset[:, :-1]
    y1, y2 = onset[0, -1], onset[1, -1]
    if n_after:
        # free motion from x(τ), S = 1 in (4·4): x = Φ(t − τ)x(τ) with
        # Φ = c·I + s·(A_q + D·I); ẋ₂ = [A_qΦ x(τ)]₂ = (c − Ds)·ẋ₂(τ) − ω_q² s·x₂(τ)
        c, s = _free_basis(t[after] - loop.tau, loop.D, loop.j2)
        D, wq2 = loop.D, loop.wq2
        a_tau = -wq2 * y1 - 2.0 * D * y2             # f(τ) = 0
        M = np.array([[y1, D * y1 + y2], [y2, -(wq2 * y1 + D * y2)],
                      [a_tau, -D * a_tau - wq2 * y2]])
        out[:, after] = M @ np.stack([c, s])
    return out, np.array([y1, y2])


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


def response_grid(sweep: RegulatorResult, f_in: float, n: int = DEFAULT_SAMPLES) -> np.ndarray:
    """A time grid [s] that resolves the response for every b/a of ``sweep``.

    Used to draw several responses (controlled and passive) on one grid that
    does not change while b/a moves within the sweep's range.

    Parameters
    ----------
    sweep : RegulatorResult
        A regulator over the b/a values to cover (scalar or 1-D).
    f_in : float
        Input frequency. [Hz], > 0
    n : int
        Number of samples, >= 101.

    Notes
    -----
    The window is [0, τ + max tail], the tail of each b/a as in
    :func:`default_duration`. Where the fastest closed-loop rate r = max|λ|
    (or Ω) is too fast for a uniform grid (r·h > 0.25), n/8 points go
    uniformly over [0, 2τ] and geometric clusters start at the two kinks of
    the force, t = 0 and t = τ, with a first step 0.05/r growing by 8 % per
    step up to that spacing, so fast transients (and their peaks) are
    sampled; the rest of the window is uniform.
    """
    if not isinstance(sweep, RegulatorResult):
        raise TypeError(f"sweep must be a RegulatorResult, got {type(sweep).__name__}")
    f_in = check_scalar(f_in, "f_in", "Hz", lower=0, strict=True)
    if isinstance(n, bool) or not isinstance(n, int) or n < 101:
        raise ParameterError("n", "samples", "an integer >= 101", n)
    tau = 0.5 / f_in
    slowest = np.atleast_1d(-np.max(sweep.poles.real, axis=-1))
    tails = MAX_PERIODS / np.atleast_1d(sweep.f_q)
    decaying = slowest > 0
    tails[decaying] = np.minimum(tails[decaying], DECAY_E_FOLDS / slowest[decaying])
    T = tau + float(np.max(tails))
    rate = max(float(np.max(np.abs(sweep.poles))), 2.0 * math.pi * f_in)
    if rate * T / (n - 1) <= 0.25:
        return np.linspace(0.0, T, n)
    # a fine uniform grid over the pulse and as long again after it, geometric clusters
    # after the kinks for transients faster than that, then a uniform tail
    t_pulse = min(2.0 * tau, T)
    # at least 40 points per period of the fastest oscillation over the pulse, within n/8..n/3
    n_pulse = int(min(max(n // 8, 40 * t_pulse * float(np.max(np.abs(sweep.poles.imag)))
                          / (2.0 * math.pi)), n // 3))
    h_p = t_pulse / (n_pulse - 1)
    first = 0.05 / rate
    cluster = first * _GROWTH_SUMS[: int(np.searchsorted(_GROWTH_POWERS, h_p / first))]
    head = np.concatenate([np.linspace(0.0, t_pulse, n_pulse), cluster, tau + cluster])
    head = np.unique(head[head <= t_pulse])
    n_tail = n - head.size + 1
    if n_tail < n // 4:
        raise ParameterError("n", "samples", f"an integer >= {head.size + n // 4}", n)
    return np.concatenate([head, np.linspace(t_pulse, T, n_tail)[1:]])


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
    loop = _make_loop(reg, f_in, Z)
    (x1, x2, acc), _ = _states(loop, t)
    k1, k2 = loop.k1, loop.k2
    return HalfSineResponse(
        suspension=s, ba=float(reg.ba), f_in=f_in, Z=Z, tau=loop.tau, k1=k1, k2=k2,
        t=t, force=_force(t, loop.Om, loop.tau, Z), control=-(k1 * x1 + k2 * x2),
        displacement=x1, velocity=x2, acceleration=acc, regulator=reg, _loop=loop,
    )


def _lyapunov_companion(wq2: float, D: float, Q: np.ndarray) -> np.ndarray:
    """X with A_qᵀX + XA_q + Q = 0 for A_q = [[0, 1], [−ω_q², −2D]]; inf entries if D = 0."""
    if D <= 0:
        return np.full((2, 2), math.inf)
    y = Q[0, 0] / (2.0 * wq2)
    z = (2.0 * y + Q[1, 1]) / (4.0 * D)
    x = wq2 * z + 2.0 * D * y - Q[0, 1]
    return np.array([[x, y], [y, z]])


#: 8-point Gauss–Legendre nodes and weights on [−1, 1].
_GL_NODES, _GL_WEIGHTS = np.polynomial.legendre.leggauss(8)


def _cost_nodes(loop: _Loop) -> tuple[np.ndarray, np.ndarray]:
    """Composite 8-point Gauss–Legendre nodes and weights on [0, τ].

    Panels are no wider than 2 over the fastest rate, so the quadrature of the
    smooth integrand is exact to rounding.
    """
    fastest = max(math.sqrt(loop.wq2) + loop.D, loop.Om)
    panels = max(1, math.ceil(loop.tau * fastest / 2.0))
    half = 0.5 * loop.tau / panels
    centres = half * (2.0 * np.arange(panels) + 1.0)
    return (centres[:, None] + half * _GL_NODES).ravel(), np.tile(half * _GL_WEIGHTS, panels)


def _cost(resp: HalfSineResponse, ba: float, a: float, x_nodes: np.ndarray,
          weights: np.ndarray, x_tau: np.ndarray) -> float:
    """J = ∫₀^∞ (b·y₂² + a·u²) dt of (2·4) along the response, b = (b/a)·a.

    [0, τ]: the quadrature of :func:`_cost_nodes` over the states ``x_nodes``;
    (τ, ∞): x(τ)ᵀ X x(τ) with X from the closed-loop Lyapunov equation
    (X = P for the optimal loop).
    """
    loop = resp._loop
    om, z = resp.suspension.omega, resp.suspension.zeta
    b = ba * a
    c0, c1 = -om * om, -2.0 * z * om               # C's second row (2·2)
    k1, k2 = loop.k1, loop.k2
    y2 = c0 * x_nodes[0] + c1 * x_nodes[1]
    u = k1 * x_nodes[0] + k2 * x_nodes[1]           # −u; squared below
    during = float(np.dot(weights, b * y2 * y2 + a * u * u))
    x1, x2 = float(x_tau[0]), float(x_tau[1])
    if (x1 == 0 and x2 == 0) or (b == 0 and k1 == 0 and k2 == 0):  # nothing left or priced
        return during
    if loop.D <= 0:              # undamped: the motion after the pulse never decays
        return math.inf
    Q = np.array([[b * c0 * c0 + a * k1 * k1, b * c0 * c1 + a * k1 * k2],
                  [b * c0 * c1 + a * k1 * k2, b * c1 * c1 + a * k2 * k2]])
    X = _lyapunov_companion(loop.wq2, loop.D, Q)
    return during + float(X[0, 0] * x1 * x1 + 2.0 * X[0, 1] * x1 * x2 + X[1, 1] * x2 * x2)


def _vertex(t0, t1, t2, y0, y1, y2):
    """(t*, y*) of the parabola through three points if it has a maximum in [t0, t2]."""
    f01, f12 = (y1 - y0) / (t1 - t0), (y2 - y1) / (t2 - t1)
    a2 = (f12 - f01) / (t2 - t0)
    if a2 < 0:
        ts = 0.5 * (t0 + t1) - 0.5 * f01 / a2
        if t0 <= ts <= t2:
            return ts, y0 + f01 * (ts - t0) + a2 * (ts - t0) * (ts - t1)
    return None


def _peak_probes(t: np.ndarray, w: np.ndarray, tau: float, lobes: int = 3) -> np.ndarray:
    """Three times closely bracketing each local maximum of |v| within 2 % of the largest.

    The first guess of each is the parabola through the sample and its neighbours; near
    the kink τ the bracket stays on one side of it. Up to three maxima, 9 times.
    ``w`` is |v| on the samples.
    """
    if lobes == 1:
        cand = [int(np.argmax(w))]
    else:
        top = float(np.max(w))
        inner = w[1:-1]
        cand = np.flatnonzero((inner >= w[:-2]) & (inner >= w[2:]) & (inner >= 0.98 * top)) + 1
        if cand.size == 0:
            cand = np.array([int(np.argmax(w))])
        cand = cand[np.argsort(w[cand])[::-1][:lobes]]
    out = []
    for i in cand:
        if not 0 < i < t.size - 1:
            out.append(np.full(3, t[i]))
            continue
        guess = _vertex(t[i - 1], t[i], t[i + 1], w[i - 1], w[i], w[i + 1])
        ts = guess[0] if guess else t[i]
        lo, hi = t[i - 1], t[i + 1]
        if lo < tau < hi:
            lo, hi = (lo, tau) if ts <= tau else (tau, hi)
        delta = 0.05 * min(ts - lo, hi - ts) if lo < ts < hi else 0.0
        out.append(np.array([ts - delta, ts, ts + delta]))
    return np.concatenate(out)


def _peak(top: float, probes: np.ndarray, at_probes: np.ndarray, at_tau: float) -> float:
    """max of the samples' largest |v| (``top``), |v(τ)| and the parabolas through each
    probe triple."""
    best = max(top, abs(at_tau), float(np.max(np.abs(at_probes))))
    y = np.abs(at_probes)
    for k in range(0, probes.size, 3):
        if probes[k + 2] - probes[k] > 1e-12 * abs(probes[k + 1]):
            vert = _vertex(*probes[k:k + 3], *y[k:k + 3])
            if vert:
                best = max(best, float(vert[1]))
    return best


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
    Peaks are max |·| over the samples and the value at the force's kink τ
    (where a peak may sit on a corner), refined by a parabola: for ẋ₂ through
    three closed-form values tightly around each sampled maximum (within 2 %
    of the largest for ẋ₂, the largest for x₁ and u). RMS is
    √(∫ẋ₂²dt / (t_end − t₀)) by the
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
    loop = resp._loop
    tau_seen = bool(t[0] <= loop.tau <= t[-1]) if t.size else False
    # one evaluation of the closed form: the cost quadrature's nodes and three probes
    # around each sampled maximum (the true peak lies between samples)
    t_cost, weights = _cost_nodes(loop)
    w_acc, w_x1, w_u = np.abs(acc), np.abs(resp.displacement), np.abs(resp.control)
    probes = (_peak_probes(t, w_acc, loop.tau), _peak_probes(t, w_x1, loop.tau, 1),
              _peak_probes(t, w_u, loop.tau, 1))
    tt = np.concatenate([t_cost, *probes])
    order = np.argsort(tt, kind="stable")       # sorted times take the fast path
    x_sorted, x_tau = _states(loop, tt[order])
    x = np.empty_like(x_sorted)
    x[:, order] = x_sorted
    nc, na, ns = t_cost.size, probes[0].size, probes[1].size
    x1p, x2p = x[0, nc + na + ns:], x[1, nc + na + ns:]
    seen = 1.0 if tau_seen else 0.0            # the kink counts only inside the window
    peak = _peak(float(w_acc.max()), probes[0], x[2, nc:nc + na],
                 seen * (-loop.wq2 * x_tau[0] - 2.0 * loop.D * x_tau[1]))
    stroke = _peak(float(w_x1.max()), probes[1], x[0, nc + na:nc + na + ns], seen * x_tau[0])
    control = _peak(float(w_u.max()), probes[2], -(loop.k1 * x1p + loop.k2 * x2p),
                    -seen * (loop.k1 * x_tau[0] + loop.k2 * x_tau[1]))
    span = float(t[-1] - t[0]) if t.size > 1 else 0.0
    sq = acc * acc
    rms = (math.sqrt(0.5 * float(np.dot(np.diff(t), sq[1:] + sq[:-1])) / span) if span > 0
           else float(abs(acc[0])))
    outside = w_acc > SETTLING_FRACTION * peak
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
        peak_stroke=stroke,
        peak_control=control if (resp.k1 or resp.k2) else 0.0,
        settling_time=settling,
        cost=_cost(resp, ba, a, x[:2, :nc], weights, x_tau),
    )

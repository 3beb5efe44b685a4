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

References
----------
.. [1] 宮部 道夫, 阿知波 重春 (Miyabe and Achiwa), "サスペンション最適化の一考察"
   [A study of suspension optimisation]; see :mod:`suspdash`.
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass, field

import numpy as np

from .errors import check_array, check_scalar
from .loop import ClosedLoop, closed_loop
from .model import Suspension, check_suspension
from .regulator import RegulatorResult, _regulate_one
from .timegrid import _default_grid

__all__ = ["HalfSineResponse", "gain_response", "half_sine_force", "half_sine_response"]

_EPS = float(np.finfo(float).eps)


@dataclass(frozen=True)
class _Pulse:
    """Scalars of one half-sine pulse Z·sin(Ωt) on [0, τ] for a mass m."""

    Om: float      # Ω = π/τ [rad/s]
    tau: float     # [s]
    pref: float    # ZΩ/m [N/(kg·s)]


def _pulse(s: Suspension, f_in: float, Z: float) -> _Pulse:
    Om = 2.0 * math.pi * f_in
    return _Pulse(Om, 0.5 / f_in, Z * Om / s.m)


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
    loop: ClosedLoop          #: the closed loop ẍ + 2Dẋ + ω_q²x = f/m the response ran through
    regulator: RegulatorResult = field(repr=False, compare=False, default=None)  #: the loop used
    _pulse: _Pulse = field(repr=False, compare=False, default=None)

def half_sine_force(t, f_in: float, Z: float = 29.42) -> np.ndarray:
    """Half-sine axle force f(t) = Z sin(πt/τ) for 0 <= t <= τ, else 0 (4·1, 4·4) [N].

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


def _force(t: np.ndarray, Om: float, tau: float, Z: float, pulse=None) -> np.ndarray:
    """f(t) on t; ``pulse`` is the slice of a sorted t on [0, τ], if known."""
    out = np.zeros(t.size)
    if pulse is None:
        pulse = (t >= 0) & (t <= tau)
    out[pulse] = Z * np.sin(Om * t[pulse])
    return out


def _expm1_ratio(x):
    """(1 − e^{−x})/x, 1 at 0 (x >= 0)."""
    safe = np.where(x == 0, 1.0, x)
    return np.where(x == 0, 1.0, -np.expm1(-safe) / safe)


#: 0.0, 1.0, 2.0, …: step counts for :func:`_is_uniform` and :func:`_exp_rows`.
_STEPS = np.arange(4096.0)
#: Samples per block of the uniform tail in :func:`_exp_rows`.
_BLOCK = 64


def _steps(n: int) -> np.ndarray:
    """0.0, 1.0, …, n − 1."""
    return _STEPS[:n] if n <= _STEPS.size else np.arange(float(n))


def _is_uniform(t: np.ndarray) -> bool:
    """Whether the sorted t (more than one point) is t[0] + j·h, h > 0, to 16 ulp of max |t|."""
    n = t.size
    t0, t1 = float(t[0]), float(t[-1])
    h = (t1 - t0) / (n - 1)
    if not h > 0:
        return False
    dev = _steps(n) * h
    dev += t0
    dev -= t
    np.abs(dev, out=dev)
    return float(dev[dev.argmax()]) <= 16.0 * _EPS * max(abs(t0), abs(t1))


def _uniform_from(t: np.ndarray) -> int:
    """Find where the uniformly spaced tail of the sorted t starts.

    t.size if that tail has <= _BLOCK points.
    """
    n = t.size
    if n <= _BLOCK:
        return n
    if _is_uniform(t):
        return 0
    d = np.diff(t)
    h = float(d[-1])
    off = np.flatnonzero(np.abs(d - h) > 1e-9 * h)
    start = int(off[-1]) + 1 if off.size else 0
    return start if n - start > _BLOCK and _is_uniform(t[start:]) else n


def _exp_rows(alpha: np.ndarray, lam: complex, t: np.ndarray, t0: float, out: np.ndarray,
              start: int | None = None) -> None:
    """out[k] = Re(α_k·e^{λ(t − t0)}) for the sorted t >= t0.

    The uniformly spaced tail t[start:] (see :func:`_uniform_from`) is taken at its ideal
    times t_s + (iB + j)h, within 32 ulp of max |t| of the samples: a relative change of
    e^{λt} of at most 32ε·|λ|·max |t|, the order of the rounding of λt itself. There
    e^{λ(t−t0)} = e^{λ(t_s−t0)}·e^{λhBi}·e^{λhj}, B = _BLOCK, j < B, so the rows are one
    real matrix product of the factors α_k e^{λ(t_s−t0)} e^{λhBi} and e^{λhj}: about
    k/B + B complex exponentials instead of k, each factor as accurate as e^{λt}.
    """
    n = t.size
    if start is None:
        start = _uniform_from(t)
    if start:
        z = np.exp(lam * (t[:start] - t0))
        out[:, :start] = np.conj(alpha).view(float).reshape(-1, 2) @ z.view(float).reshape(-1, 2).T
    k = n - start
    if k:
        ts = float(t[start])
        h = (float(t[-1]) - ts) / (k - 1)
        rows = -(-k // _BLOCK)
        inner = np.exp((lam * h) * _steps(_BLOCK))
        A = np.multiply.outer(alpha * cmath.exp(lam * (ts - t0)),
                              np.exp((lam * (h * _BLOCK)) * _steps(rows)))
        P = np.conj(A).view(float).reshape(-1, 2) @ inner.view(float).reshape(-1, 2).T
        out[:, start:] = P.reshape(alpha.size, rows * _BLOCK)[:, :k]


def _free_basis(t, D: float, j2: float):
    """c(t) and s(t) for a critically or overdamped loop (j2 = J² <= 0), t >= 0.

    c = e^{−Dt}cosh(μt), s = e^{−Dt}sinh(μt)/μ, μ² = −j2; continuous through j2 = 0
    (s = t·e^{−Dt}). The slow rate ω_q²/(D + μ) and expm1 keep everything finite.
    """
    mu = math.sqrt(-j2)
    slow = (D * D - mu * mu) / (D + mu) if D + mu > 0 else 0.0   # D − μ without cancellation
    es = np.exp(-slow * t)
    return es * 0.5 * (1.0 + np.exp(-2.0 * mu * t)), es * t * _expm1_ratio(2.0 * mu * t)


def _free_rows(M: list, t: np.ndarray, t0: float, D: float, j2: float, out: np.ndarray,
               start: int | None = None) -> None:
    """Evaluate the free motion out = M @ (c, s) at the times t − t0 >= 0.

    c, s as in the module docstring; t sorted for the uniform-tail shortcut.
    For an underdamped loop c + iJs = e^{λ(t−t0)}, λ = −D + iJ, so row k is
    Re((M[k][0] − iM[k][1]/J)·e^{λ(t−t0)}).
    """
    if j2 > 0:
        J = math.sqrt(j2)
        alpha = np.array([complex(a, -b / J) for a, b in M])
        _exp_rows(alpha, complex(-D, J), t, t0, out, start)
    else:
        c, s = _free_basis(t - t0, D, j2)
        np.matmul(np.array(M), np.stack([c, s]), out=out)


def _sine_onset(t, D: float, wq2: float, Om: float, scale: float = 1.0):
    """Return (x₁, x₂, ẋ₂)·m/(ZΩ)·``scale`` for Z·sin(Ωt) applied at t = 0.

    The loop is ẍ + 2Dẋ + ω_q²x = f/m; ``scale`` = ZΩ/m gives the state itself. Inverse
    Laplace transform of (4·1) without the delayed term; the acceleration is the corrected
    (4·3). Valid for t >= 0.
    """
    j2 = wq2 - D * D
    Delta = wq2 - Om * Om
    E = Delta * Delta + 4.0 * D * D * Om * Om
    # x₁, x₂, ẋ₂ = rows of M·(cos Ωt − c, ω_q² s − Ω sin Ωt, sin(Ωt)/Ω − s, s)/E: the
    # partial fractions of (4·1)
    M = ((-2.0 * D, 0.0, Delta, 2.0 * D * D),
         (Delta, -D, D * Om * Om, 0.0),
         (2.0 * D * Om * Om, Delta, 0.0, 2.0 * D * D * Om * Om))
    if j2 <= 0:
        c, s = _free_basis(t, D, j2)
        sinO, cosO = np.sin(Om * t), np.cos(Om * t)
        return (np.array(M) * (scale / E)) @ np.stack(
            [cosO - c, wq2 * s - Om * sinO, sinO / Om - s, s])
    # With c = e^{−Dt}cos Jt, s = e^{−Dt}sin(Jt)/J, h = ½(Ω − J), g = sin(ht) and
    # γ = 1/h (g = t, γ = 1 at h = 0), so that γg = t·sinc(ht), the product forms
    #   cos Ωt − c        = −2 sin(½(Ω+J)t)·sin(ht) − cos(Jt)·expm1(−Dt)
    #   ω_q² s − Ω sin Ωt = e^{−Dt}((J − Ω)·DD + D² sin(Jt)/J) + Ω sin(Ωt)·expm1(−Dt)
    #   sin(Ωt)/Ω − s     = (J − Ω)/Ω·(sin(Jt)/J − γ cos(½(Ω+J)t)·g) − sin(Jt)/J·expm1(−Dt)
    # with DD = sin Ωt + Jγ cos(½(Ω+J)t)·g (the divided difference of x·sin(xt) between
    # J and Ω) and J − Ω = (Δ − D²)/(J + Ω) leave nothing to cancel near resonance
    # (J → Ω, D → 0). Each is a fixed combination of sin Jt and eight products of the
    # primitives, so the rows are one coefficient matrix C times those nine functions.
    J = math.sqrt(j2)
    h = 0.5 * (Om - J)
    resonant = abs(h) < 1e-300
    gam = 1.0 if resonant else 1.0 / h
    # rows of buf: 0 cos Jt·em1, 1 sin Ωt·em1, 2 sin Jt·em1, 3 sin ½(Ω+J)t·g,
    # 4 cos ½(Ω+J)t·g, 5 e·sin Ωt, 6 e·sin Jt, 7 e·cos ½(Ω+J)t·g, then the primitives
    # 8 cos Jt, 9 sin Ωt, 10 sin Jt, 11 sin ½(Ω+J)t, 12 g, 13 cos ½(Ω+J)t, 14 e = e^{−Dt},
    # 15 em1 = expm1(−Dt)
    buf = np.empty((16, t.size))
    args = np.multiply.outer(np.array([Om, J, 0.5 * (Om + J), h, -D]), t)
    np.sin(args[:4], out=buf[9:13])
    np.cos(args[1:3], out=buf[8:14:5])
    np.exp(args[4], out=buf[14])
    np.expm1(args[4], out=buf[15])
    if resonant:
        buf[12] = t
    np.multiply(buf[8:11], buf[15], out=buf[0:3])
    np.multiply(buf[11:14:2], buf[12], out=buf[3:5])
    np.multiply(buf[9:11], buf[14], out=buf[5:7])
    np.multiply(buf[4], buf[14], out=buf[7])
    if D == 0.0:   # undamped: E may vanish at resonance; the limits directly
        r = scale / (J + Om)
        C = [[0.0, 0.0, 0.0, 0.0, -gam * r / Om, 0.0, 0.0, 0.0, 0.0, 0.0, r / (J * Om)],  # x₁
             [0.0, 0.0, 0.0, gam * r, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],                 # x₂
             [0.0, 0.0, 0.0, 0.0, J * gam * r, r, 0.0, 0.0, 0.0, 0.0, 0.0]]               # ẋ₂
        return np.array(C) @ buf[:11]
    # row k of M times the map of buf's rows to
    # (cos Ωt − c, ω_q² s − Ω sin Ωt, sin(Ωt)/Ω − s, s)
    JmO = (Delta - D * D) / (J + Om)                        # J − Ω
    f = scale / E
    sig = 0.0 if resonant else -2.0 * f                     # sin ½(Ω+J)t·sin(ht) = 0 at h = 0
    a1, a2, a3 = -f / J, -JmO * gam / Om * f, JmO / (Om * J) * f
    b5, b6, b8 = JmO * f, D * D / J * f, JmO * J * gam * f
    C = [[-f * M0, Om * f * M1, a1 * M2, sig * M0, a2 * M2, b5 * M1, b6 * M1 + f * M3 / J,
          b8 * M1, 0.0, 0.0, a3 * M2] for M0, M1, M2, M3 in M]
    return np.array(C) @ buf[:11]


def _states(loop: ClosedLoop, pulse: _Pulse,
            t: np.ndarray) -> tuple[np.ndarray, tuple[float, float], object]:
    """Return the rows x₁, x₂, ẋ₂ at times t (any order, any sign), x(τ), and the pulse's.

    The last is where the samples on [0, τ] are: a slice when t is sorted, else a mask.
    """
    n, tau = t.size, pulse.tau
    uniform = n > _BLOCK and _is_uniform(t)
    if uniform or (n > 1 and not (t[1:] < t[:-1]).any()):      # sorted: contiguous pieces
        i0 = 0 if t[0] >= 0 else int(np.searchsorted(t, 0.0, side="left"))
        i1 = int(np.searchsorted(t, tau, side="right"))
        during, after = slice(i0, i1), slice(i1, None)
        out = np.empty((3, n))
        if i0:
            out[:, :i0] = 0.0
    else:
        during, after = (t >= 0) & (t <= tau), t > tau
        out = np.zeros((3, n))
    t_after = t[after]
    # the pulse's samples and τ itself in one evaluation of the closed form
    onset = _sine_onset(np.concatenate((t[during], (tau,))), loop.D, loop.wq2, pulse.Om,
                        pulse.pref)
    out[:, during] = onset[:, :-1]
    y1, y2 = float(onset[0, -1]), float(onset[1, -1])
    if t_after.size:
        # free motion from x(τ), S = 1 in (4·4): x = Φ(t − τ)x(τ) with
        # Φ = c·I + s·(A_q + D·I); ẋ₂ = [A_qΦ x(τ)]₂ = (c − Ds)·ẋ₂(τ) − ω_q² s·x₂(τ)
        D, wq2 = loop.D, loop.wq2
        a_tau = -wq2 * y1 - 2.0 * D * y2             # f(τ) = 0
        M = [[y1, D * y1 + y2], [y2, -(wq2 * y1 + D * y2)], [a_tau, -D * a_tau - wq2 * y2]]
        if isinstance(after, slice):
            start = (0 if t_after.size > _BLOCK else t_after.size) if uniform else None
            _free_rows(M, t_after, tau, D, loop.j2, out[:, after], start)
        else:
            rows = np.empty((3, t_after.size))
            _free_rows(M, t_after, tau, D, loop.j2, rows, t_after.size)   # unsorted
            out[:, after] = rows
    return out, (y1, y2), during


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
    reg = _regulate_one(s, ba)
    f_in = check_scalar(f_in, "f_in", "Hz", lower=0, strict=True)
    Z = check_scalar(Z, "Z", "N")
    return _respond(s, reg.loop, f_in, Z, t, float(reg.k1), float(reg.k2), float(reg.ba), reg)


def _respond(s: Suspension, loop: ClosedLoop, f_in: float, Z: float, t, k1: float, k2: float,
             ba: float, reg: RegulatorResult | None) -> HalfSineResponse:
    """Respond through ``loop`` on ``t`` (None: the default grid); the input is validated."""
    pulse = _pulse(s, f_in, Z)
    if t is None:
        t = _default_grid(loop, pulse.tau)
    else:
        t = check_array(t, "t", "s")
        if t.ndim == 0:
            t = t.reshape(1)
    (x1, x2, acc), _, during = _states(loop, pulse, t)
    control = x1 * -k1          # −(k₁x₁ + k₂x₂), the same rounding
    control -= k2 * x2
    return HalfSineResponse(
        suspension=s, ba=ba, f_in=f_in, Z=Z, tau=pulse.tau, k1=k1, k2=k2, t=t,
        force=_force(t, pulse.Om, pulse.tau, Z, during), control=control, displacement=x1,
        velocity=x2, acceleration=acc, loop=loop, regulator=reg, _pulse=pulse,
    )


def gain_response(s: Suspension, k1: float, k2: float, f_in: float, Z: float = 29.42,
                  t=None) -> HalfSineResponse:
    """Response to the half-sine axle force under any state feedback u = −k₁x₁ − k₂x₂.

    The closed loop is the same second-order system as (3·5) with ω_q² = ω² + k₁/m and
    2D = 2ζω + k₂/m, so the closed form of :func:`half_sine_response` applies unchanged;
    this serves regulators that are not the paper's (e.g. :func:`suspdash.lq_regulate`).

    Parameters
    ----------
    s : Suspension
    k1 : float
        Displacement gain [N/m]; ω² + k₁/m must be > 0.
    k2 : float
        Velocity gain [N·s/m]; 2ζω + k₂/m must be > 0.
    f_in, Z, t
        As for :func:`half_sine_response`; the default window is
        τ + ``closed_loop(s, k1, k2).decay_window`` (:class:`suspdash.ClosedLoop`).

    Returns
    -------
    HalfSineResponse
        ``ba`` is NaN and ``regulator`` None: no b/a made these gains. Price it with
        ``response_metrics(resp, ba=...)``. ``loop`` is ``closed_loop(s, k1, k2)``.

    Raises
    ------
    ParameterError
        If a gain is not finite or the closed loop is not asymptotically stable.
    """
    check_suspension(s)
    k1 = check_scalar(k1, "k1", "N/m")
    k2 = check_scalar(k2, "k2", "N·s/m")
    f_in = check_scalar(f_in, "f_in", "Hz", lower=0, strict=True)
    Z = check_scalar(Z, "Z", "N")
    return _respond(s, closed_loop(s, k1, k2), f_in, Z, t, k1, k2, math.nan, None)

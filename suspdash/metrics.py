"""Scalar measures of a half-sine response: peaks, RMS, settling time and the cost J (2·4).

Peaks are refined between the samples with the closed form of :mod:`suspdash.response`;
the cost is a Gauss–Legendre quadrature over the pulse plus, after it, x(τ)ᵀX x(τ) from the
closed-loop Lyapunov equation, so it holds over [0, ∞) whatever the sampled window.

References
----------
.. [1] 宮部 道夫, 阿知波 重春 (Miyabe and Achiwa), "サスペンション最適化の一考察"
   [A study of suspension optimisation]; see :mod:`suspdash`.
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass

import numpy as np

from .errors import check_instance, check_scalar
from .loop import ClosedLoop
from .response import HalfSineResponse, _free_rows, _Pulse, _sine_onset

__all__ = ["ResponseMetrics", "response_metrics"]

#: Settling band: |acceleration| stays within this fraction of its peak.
SETTLING_FRACTION = 0.02


@dataclass(frozen=True)
class ResponseMetrics:
    """Scalar measures of one response (see :func:`response_metrics`)."""

    peak_acceleration: float  #: max |ẋ₂| in the window, located on the samples and refined [m/s²]
    rms_acceleration: float   #: RMS of ẋ₂ over the sampled window [m/s²]
    peak_stroke: float        #: max |x₁| in the window, as above [m]
    peak_control: float       #: max |u| in the window, as above [N]
    settling_time: float      #: 2 % settling time of ẋ₂ [s]; inf if not settled in the window
    cost: float               #: J of (2·4) over [0, ∞) for the given a, b [unitless]


def _lyapunov_companion(wq2: float, D: float, q00: float, q01: float,
                        q11: float) -> tuple[float, float, float]:
    """Solve the closed-loop Lyapunov equation A_qᵀX + XA_q + Q = 0 for X.

    A_q = [[0, 1], [−ω_q², −2D]], Q = [[q00, q01], [q01, q11]], D > 0; returns (x, y, z)
    of X = [[x, y], [y, z]].
    """
    y = q00 / (2.0 * wq2)
    z = (2.0 * y + q11) / (4.0 * D)
    return wq2 * z + 2.0 * D * y - q01, y, z


#: 8-point Gauss–Legendre nodes and weights on [−1, 1].
_GL_NODES, _GL_WEIGHTS = np.polynomial.legendre.leggauss(8)
#: Nodes (over the half width of a panel) and weights of the first 256 panels.
_UNIT_NODES = np.add.outer(2.0 * np.arange(256) + 1.0, _GL_NODES)
_UNIT_WEIGHTS = np.tile(_GL_WEIGHTS, 256)
#: A mode is negligible after this many of its decay times: e^−40 ≈ 4e-18.
_DECAY_TIMES = 40.0


def _panels(t0: float, t1: float, rate: float) -> tuple[np.ndarray, np.ndarray]:
    """Gauss–Legendre nodes and weights of panels no wider than 2/rate on [t0, t1]."""
    panels = max(1, math.ceil((t1 - t0) * rate / 2.0))
    half = 0.5 * (t1 - t0) / panels
    if panels <= _UNIT_NODES.shape[0]:
        nodes = _UNIT_NODES[:panels].ravel() * half
        weights = _UNIT_WEIGHTS[:panels * _GL_WEIGHTS.size] * half
    else:
        nodes = np.add.outer(2.0 * np.arange(panels) + 1.0, _GL_NODES).ravel() * half
        weights = np.tile(_GL_WEIGHTS, panels) * half
    return (nodes + t0 if t0 else nodes), weights


def _cost_nodes(loop: ClosedLoop, pulse: _Pulse) -> tuple[np.ndarray, np.ndarray]:
    """Composite 8-point Gauss–Legendre nodes and weights on [0, τ].

    The integrand is a quadratic form of x(t): products of the closed-loop modes and the
    forced sinusoid. Panels are no wider than 2 over the fastest rate while the fastest
    mode lives (40 of its decay times), then no wider than 2 over the rates that remain,
    so the quadrature is exact to rounding without 10⁶ panels for a fast, strongly damped
    loop under a long pulse.
    """
    D, wq2, Om, tau = loop.D, loop.wq2, pulse.Om, pulse.tau
    fastest = max(math.sqrt(wq2) + D, Om)
    if D <= 0:                                     # undamped: nothing ever decays
        return _panels(0.0, tau, fastest)
    j2 = wq2 - D * D
    if j2 > 0:            # a damped pair: both modes decay at D; the forced part remains
        t_fast, slow = _DECAY_TIMES / D, Om
    else:                 # a real pair: the fast mode decays at D + μ, the slow one stays
        mu = math.sqrt(-j2)
        t_fast, slow = _DECAY_TIMES / (D + mu), max(Om, wq2 / (D + mu))
    if t_fast >= tau or slow >= fastest:
        return _panels(0.0, tau, fastest)
    n1, w1 = _panels(0.0, t_fast, fastest)
    n2, w2 = _panels(t_fast, tau, slow)
    return np.concatenate([n1, n2]), np.concatenate([w1, w2])


def _cost(resp: HalfSineResponse, ba: float, a: float, x_nodes: np.ndarray,
          weights: np.ndarray, x_tau: tuple[float, float]) -> float:
    """J = ∫₀^∞ (b·y₂² + a·u²) dt of (2·4) along the response, b = (b/a)·a.

    [0, τ]: the quadrature of :func:`_cost_nodes` over the states ``x_nodes``;
    (τ, ∞): x(τ)ᵀ X x(τ) with X from the closed-loop Lyapunov equation
    (X = P for the optimal loop).
    """
    loop = resp.loop
    om, z = resp.suspension.omega, resp.suspension.zeta
    b = ba * a
    c0, c1 = -om * om, -2.0 * z * om               # C's second row (2·2)
    k1, k2 = resp.k1, resp.k2
    rb, ra = math.sqrt(b), math.sqrt(a)
    r = np.array([[rb * c0, rb * c1], [ra * k1, ra * k2]]) @ x_nodes   # √b·y₂, −√a·u
    r *= r
    during = float((r[0] + r[1]) @ weights)
    x1, x2 = x_tau
    if (x1 == 0 and x2 == 0) or (b == 0 and k1 == 0 and k2 == 0):  # nothing left or priced
        return during
    if loop.D <= 0:              # undamped: the motion after the pulse never decays
        return math.inf
    X = _lyapunov_companion(loop.wq2, loop.D, b * c0 * c0 + a * k1 * k1,
                            b * c0 * c1 + a * k1 * k2, b * c1 * c1 + a * k2 * k2)
    return during + (X[0] * x1 * x1 + 2.0 * X[1] * x1 * x2 + X[2] * x2 * x2)


def _vertex(t0, t1, t2, y0, y1, y2):
    """(t*, y*) of the parabola through three points if it has a maximum in [t0, t2]."""
    f01, f12 = (y1 - y0) / (t1 - t0), (y2 - y1) / (t2 - t1)
    a2 = (f12 - f01) / (t2 - t0)
    if a2 < 0:
        ts = 0.5 * (t0 + t1) - 0.5 * f01 / a2
        if t0 <= ts <= t2:
            return ts, y0 + f01 * (ts - t0) + a2 * (ts - t0) * (ts - t1)
    return None


def _maxima(w: np.ndarray, lobes: int) -> list[int]:
    """Find up to ``lobes`` largest local maxima of ``w`` within 2 % of its largest value.

    Returns their indices; the largest sample's if there is none or ``lobes`` is 1.
    """
    i = int(w.argmax())
    n = w.size
    if lobes == 1 or n < 3:
        return [i]
    top = float(w[i])
    near = (w >= 0.98 * top).nonzero()[0]          # usually a few samples around each lobe
    if near.size <= 8:
        cand = []
        for j in near.tolist():
            if 0 < j < n - 1:
                left, mid, right = w[j - 1:j + 2].tolist()
                if mid >= left and mid >= right:
                    cand.append((mid, j))
        cand.sort(reverse=True)
        return [j for _, j in cand[:lobes]] or [i]
    bound = np.maximum(w[:-2], w[2:])
    np.maximum(bound, 0.98 * top, out=bound)
    cand = (w[1:-1] >= bound).nonzero()[0]
    if cand.size == 0:
        return [i]
    if cand.size > lobes:
        cand = cand[np.argsort(w[cand + 1])[::-1][:lobes]]
    return (cand + 1).tolist()


def _peak_probes(t: np.ndarray, w: np.ndarray, tau: float, lobes: int = 3) -> list[float]:
    """Three times closely bracketing each local maximum of |v| within 2 % of the largest.

    The first guess of each is the parabola through the sample and its neighbours; near
    the kink τ the bracket stays on one side of it. Up to ``lobes`` maxima, 3·lobes times.
    ``w`` is |v| on the samples.
    """
    out = []
    last = t.size - 1
    for i in _maxima(w, lobes):
        if not 0 < i < last:
            ti = float(t[i])
            out += (ti, ti, ti)
            continue
        lo, ti, hi = t[i - 1:i + 2].tolist()
        guess = _vertex(lo, ti, hi, *w[i - 1:i + 2].tolist())
        ts = guess[0] if guess else ti
        if lo < tau < hi:
            lo, hi = (lo, tau) if ts <= tau else (tau, hi)
        delta = 0.05 * min(ts - lo, hi - ts) if lo < ts < hi else 0.0
        out += (ts - delta, ts, ts + delta)
    return out


def _peak(top: float, probes: list[float], at_probes: list[float], at_tau: float) -> float:
    """Refine a peak: the largest of ``top``, |v(τ)| and the parabolas through the probes.

    ``top`` is the samples' largest |v|; the probes come in triples (:func:`_peak_probes`).
    """
    y = [abs(v) for v in at_probes]
    best = max(top, abs(at_tau), *y)
    for k in range(0, len(probes), 3):
        if probes[k + 2] - probes[k] > 1e-12 * abs(probes[k + 1]):
            vert = _vertex(*probes[k:k + 3], *y[k:k + 3])
            if vert:
                best = max(best, vert[1])
    return best


def _at(loop: ClosedLoop, pulse: _Pulse, nodes: np.ndarray, probes: list[float]):
    """States at the cost nodes (in [0, τ]) and at the probes, and x(τ).

    One evaluation of the pulse's closed form takes the nodes, every probe (clipped to
    [0, τ]; the values of those after τ are discarded) and τ; the free motion from x(τ)
    then gives the probes after τ. Returns the rows x₁, x₂ at the nodes, the lists x₁, x₂,
    ẋ₂ at the probes (zero before the pulse) and x(τ).
    """
    tau = pulse.tau
    nc = nodes.size
    clipped = [min(max(p, 0.0), tau) for p in probes]
    onset = _sine_onset(np.concatenate([nodes, clipped, (tau,)]), loop.D, loop.wq2, pulse.Om,
                        pulse.pref)
    y1, y2 = float(onset[0, -1]), float(onset[1, -1])
    cols = list(zip(*onset[:, nc:-1].tolist(), strict=True))
    late = [k for k, p in enumerate(probes) if p > tau]
    if late:
        D, wq2, j2 = loop.D, loop.wq2, loop.j2
        a_tau = -wq2 * y1 - 2.0 * D * y2             # f(τ) = 0
        M = [[y1, D * y1 + y2], [y2, -(wq2 * y1 + D * y2)], [a_tau, -D * a_tau - wq2 * y2]]
        if j2 > 0:      # as in _free_rows: Re((M[k][0] − iM[k][1]/J)·e^{λ(t−τ)})
            J = math.sqrt(j2)
            lam = complex(-D, J)
            alpha = [complex(m0, -m1 / J) for m0, m1 in M]
            for k in late:
                z = cmath.exp(lam * (probes[k] - tau))
                cols[k] = tuple((al * z).real for al in alpha)
        else:
            rows = np.empty((3, len(late)))
            _free_rows(M, np.array([probes[k] for k in late]), tau, D, j2, rows, len(late))
            for k, col in zip(late, zip(*rows.tolist(), strict=True), strict=True):
                cols[k] = col
    zero = (0.0, 0.0, 0.0)
    x1p, x2p, accp = zip(*(zero if p < 0 else c for p, c in zip(probes, cols, strict=True)),
                         strict=True) if probes else ((), (), ())
    return onset[:2, :nc], (x1p, x2p, accp), (y1, y2)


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
    check_instance(resp, HalfSineResponse, "resp")
    ba = resp.ba if ba is None else check_scalar(ba, "ba", "kg²", lower=0)
    a = check_scalar(a, "a", "1/(N²·s)", lower=0, strict=True)
    t, acc = resp.t, resp.acceleration
    loop, pulse = resp.loop, resp._pulse
    n, tau = t.size, pulse.tau
    controlled = bool(resp.k1 or resp.k2)
    # one evaluation of the closed form: the cost quadrature's nodes and three probes
    # around each sampled maximum (the true peak lies between samples)
    t_cost, w_cost = _cost_nodes(loop, pulse)
    w_acc, w_x1 = np.abs(acc), np.abs(resp.displacement)
    p_acc = _peak_probes(t, w_acc, tau)
    p_x1 = _peak_probes(t, w_x1, tau, 1)
    if controlled:
        w_u = np.abs(resp.control)
        p_u = _peak_probes(t, w_u, tau, 1)
    else:
        p_u = []
    na, ns = len(p_acc), len(p_x1)
    x_nodes, (x1p, x2p, accp), (x1_tau, x2_tau) = _at(loop, pulse, t_cost, p_acc + p_x1 + p_u)
    seen = 1.0 if n and t[0] <= tau <= t[-1] else 0.0     # the kink counts only in the window
    peak = _peak(float(w_acc[w_acc.argmax()]), p_acc, accp[:na],
                 seen * (-loop.wq2 * x1_tau - 2.0 * loop.D * x2_tau))
    stroke = _peak(float(w_x1[w_x1.argmax()]), p_x1, x1p[na:na + ns], seen * x1_tau)
    control = 0.0
    if controlled:
        k1, k2 = resp.k1, resp.k2
        control = _peak(float(w_u[w_u.argmax()]), p_u,
                        [-(k1 * u1 + k2 * u2) for u1, u2 in
                         zip(x1p[na + ns:], x2p[na + ns:], strict=True)],
                        -seen * (k1 * x1_tau + k2 * x2_tau))
    span = float(t[-1] - t[0]) if n > 1 else 0.0
    if span > 0:
        # trapezoidal rule: Σ ẋ₂ᵢ²·(t_{i+1} − t_{i−1})/2, one-sided at the ends
        sq = acc * acc
        inner = float(np.dot(sq[1:-1], t[2:] - t[:-2]))
        ends = float(sq[0]) * float(t[1] - t[0]) + float(sq[-1]) * float(t[-1] - t[-2])
        rms = math.sqrt(0.5 * (inner + ends) / span)
    else:
        rms = float(abs(acc[0]))
    thr = SETTLING_FRACTION * peak
    outside = w_acc > thr
    back = int(outside[::-1].argmax())          # from the end: the last sample outside
    if peak == 0 or not outside[n - 1 - back]:
        settling = float(t[0])
    elif back == 0:
        settling = math.inf
    else:
        last = n - 1 - back
        a0, a1 = float(w_acc[last]), float(w_acc[last + 1])
        frac = (a0 - thr) / (a0 - a1) if a0 != a1 else 0.0
        settling = float(t[last] + frac * (t[last + 1] - t[last]))
    return ResponseMetrics(
        peak_acceleration=peak,
        rms_acceleration=rms,
        peak_stroke=stroke,
        peak_control=control,
        settling_time=settling,
        cost=_cost(resp, ba, a, x_nodes, w_cost, (x1_tau, x2_tau)),
    )

"""Time windows and grids for the half-sine response: the default window, a grid for a sweep.

The window after the pulse is min(6/σ, 10 periods of f_q): until the slowest closed-loop
mode (decay rate σ) has fallen by e^{−6} ≈ 0.25 %, but no longer than ten periods (an
undamped system never decays). :func:`response_grid` places the samples of several
responses (controlled and passive) on one grid that resolves the fastest of them.

References
----------
.. [1] 宮部 道夫, 阿知波 重春 (Miyabe and Achiwa), "サスペンション最適化の一考察"
   [A study of suspension optimisation]; see :mod:`suspdash`.
"""

from __future__ import annotations

import math

import numpy as np

from .errors import ParameterError, check_instance, check_scalar
from .loop import ClosedLoop, _decay_window
from .model import Suspension
from .regulator import RegulatorResult, _regulate_one

__all__ = ["default_duration", "response_grid"]

#: Default number of samples when ``t`` is None.
DEFAULT_SAMPLES = 2001
#: Growth of the step in the grid clusters after the force's kinks.
GRID_GROWTH = 1.08
_GROWTH_POWERS = GRID_GROWTH ** np.arange(1000)   # step k / first step
_GROWTH_SUMS = np.cumsum(_GROWTH_POWERS)          # offset of point k / first step


def default_duration(s: Suspension, ba: float, f_in: float) -> float:
    """End of the default time window for :func:`half_sine_response` [s].

    τ + min(6/σ, 10/f_q): the pulse, then until the slowest closed-loop mode
    (decay rate σ) has fallen by e^{−6} ≈ 0.25 %, but no longer than ten
    periods of f_q (an undamped system never decays). That is
    τ + ``regulate(s, ba).loop.decay_window`` (:attr:`suspdash.ClosedLoop.decay_window`).
    """
    f_in = check_scalar(f_in, "f_in", "Hz", lower=0, strict=True)
    return 0.5 / f_in + _regulate_one(s, ba).loop.decay_window


def _default_grid(loop: ClosedLoop, tau: float) -> np.ndarray:
    """Return the default samples of a response: [0, τ + the loop's decay window]."""
    return np.linspace(0.0, tau + loop.decay_window, DEFAULT_SAMPLES)


def response_grid(sweep: RegulatorResult, f_in: float, n: int = DEFAULT_SAMPLES) -> np.ndarray:
    """Return a time grid [s] that resolves the response for every b/a of ``sweep``.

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
    :func:`default_duration` (the rule of :attr:`suspdash.ClosedLoop.decay_window`,
    evaluated over the sweep). Where the fastest closed-loop rate r = max|λ|
    (or Ω) is too fast for a uniform grid (r·h > 0.25), n/8 points go
    uniformly over [0, 2τ] and geometric clusters start at the two kinks of
    the force, t = 0 and t = τ, with a first step 0.05/r growing by 8 % per
    step up to that spacing, so fast transients (and their peaks) are
    sampled; the rest of the window is uniform.
    """
    check_instance(sweep, RegulatorResult, "sweep")
    f_in = check_scalar(f_in, "f_in", "Hz", lower=0, strict=True)
    if isinstance(n, bool) or not isinstance(n, int) or n < 101:
        raise ParameterError("n", "samples", "an integer >= 101", n)
    tau = 0.5 / f_in
    # each b/a's ClosedLoop.decay_window, as arrays: D = ζωR₂ (4·2), ω_q² (3·4)
    tails = _decay_window(sweep.suspension.omega * sweep.zeta_R2, sweep.omega_q ** 2)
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

"""The second-order closed loop ẍ + 2Dẋ + ω_q²x = f/m of a state feedback (3·5).

With u = −k₁x₁ − k₂x₂ the suspension (2·1) moves as ẍ₁ + 2Dẋ₁ + ω_q²x₁ = f/m with
ω_q² = ω² + k₁/m and 2D = 2ζω + k₂/m; for the paper's regulator ω_q² = ω²R₁ (3·4) and
D = ζωR₂ (4·2). Two numbers say everything the response needs: the regime is the sign of
J² = ω_q² − D² (J of (4·2)), and the window after the pulse, min(6/σ, 10 periods of f_q),
is :attr:`ClosedLoop.decay_window`.

References
----------
.. [1] 宮部 道夫, 阿知波 重春 (Miyabe and Achiwa), "サスペンション最適化の一考察"
   [A study of suspension optimisation]; see :mod:`suspdash`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import ParameterError, check_scalar
from .model import Suspension, check_suspension

__all__ = ["DECAY_E_FOLDS", "MAX_PERIODS", "ClosedLoop", "closed_loop"]

#: The window ends when the slowest mode has decayed by e^{−6} (≈ 0.25 %) ...
DECAY_E_FOLDS = 6.0
#: ... but after at most this many periods of f_q (an undamped system never decays).
MAX_PERIODS = 10.0


def _decay_window(D, wq2):
    """min(6/σ, 10·2π/ω_q) [s]: the one window rule, for one loop or elementwise.

    σ = D for a complex or double pole, the slow rate ω_q²/(D + μ), μ = √(D² − ω_q²),
    for a real pair (no cancellation); an undamped loop (σ = 0) gets the ten periods.
    Python floats take the same steps as arrays, in math (no array overhead: one loop is a
    microsecond), so each element of a sweep is its loop's window bit for bit.
    """
    if isinstance(D, float) and isinstance(wq2, float):
        j2 = wq2 - D * D
        slowest = D if j2 >= 0 else wq2 / (D + math.sqrt(-j2))
        periods = MAX_PERIODS * 2.0 * math.pi / math.sqrt(wq2)
        return min(periods, DECAY_E_FOLDS / slowest) if slowest > 0 else periods
    D, wq2 = np.asarray(D, dtype=float), np.asarray(wq2, dtype=float)
    j2 = wq2 - D * D
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):  # unselected branches
        slowest = np.where(j2 >= 0, D, wq2 / (D + np.sqrt(np.maximum(-j2, 0.0))))
        periods = MAX_PERIODS * 2.0 * math.pi / np.sqrt(wq2)
        return np.where(slowest > 0, np.minimum(periods, DECAY_E_FOLDS / slowest), periods)


@dataclass(frozen=True)
class ClosedLoop:
    """The closed loop ẍ + 2Dẋ + ω_q²x = f/m: (3·5), or any state feedback.

    Parameters
    ----------
    D : float
        Decay constant, half the velocity coefficient: ζωR₂ (4·2) for the paper's
        regulator, ζω + k₂/(2m) for u = −k₁x₁ − k₂x₂. [1/s], >= 0
    wq2 : float
        ω_q², the displacement coefficient: ω²R₁ (3·4), or ω² + k₁/m. [1/s²], > 0

    Raises
    ------
    ParameterError
        If ``D`` or ``wq2`` is not a finite number in its range.

    See Also
    --------
    closed_loop : the loop of given gains, validated for asymptotic stability.
    suspdash.RegulatorResult.loop : the loop of the paper's regulator.
    suspdash.HalfSineResponse.loop : the loop a response ran through.

    Notes
    -----
    D = 0 (an undamped passive system, ζ = 0 with b/a = 0) is a loop too: it never
    decays, so its window is ten periods.

    Examples
    --------
    >>> loop = ClosedLoop(D=1.0, wq2=4.0)
    >>> loop.j2, loop.regime, round(loop.decay_window, 6)   # min(6/1, 10·2π/2)
    (3.0, 'under', 6.0)
    """

    D: float     #: ζωR₂ (4·2), or ζω + k₂/(2m) [1/s]
    wq2: float   #: ω_q² = ω²R₁ (3·4), or ω² + k₁/m [1/s²]

    def __post_init__(self):
        """Validate ``D`` and ``wq2`` and store them as floats."""
        object.__setattr__(self, "D", check_scalar(self.D, "D", "1/s", lower=0))
        object.__setattr__(self, "wq2", check_scalar(self.wq2, "wq2", "1/s²", lower=0,
                                                     strict=True))

    @property
    def j2(self) -> float:
        """J² = ω_q² − D² of (4·2), the discriminant: its sign says the regime [1/s²]."""
        return self.wq2 - self.D * self.D

    @property
    def regime(self) -> str:
        """"under" (J² > 0, complex poles), "critical" (J² = 0) or "over" (real poles).

        The branch the closed form of :func:`suspdash.half_sine_response` takes.
        """
        j2 = self.j2
        return "under" if j2 > 0 else "critical" if j2 == 0 else "over"

    @property
    def decay_window(self) -> float:
        """The window after the pulse: min(6/σ, 10 periods of f_q) [s].

        σ is the decay rate of the slowest mode (D, or ω_q²/(D + √(D² − ω_q²)) when
        overdamped): the window ends when it has fallen by e^{−6} ≈ 0.25 %, but after ten
        periods 2π/ω_q at most (an undamped loop never decays). The rule of
        :func:`suspdash.default_duration` and :func:`suspdash.response_grid`.
        """
        return _decay_window(self.D, self.wq2)


def closed_loop(s: Suspension, k1: float, k2: float) -> ClosedLoop:
    """Return the closed loop under u = −k₁x₁ − k₂x₂, if it is asymptotically stable.

    Parameters
    ----------
    s : Suspension
        The passive system.
    k1 : float
        Displacement gain; ω² + k₁/m must be > 0. [N/m]
    k2 : float
        Velocity gain; 2ζω + k₂/m must be > 0. [N·s/m]

    Returns
    -------
    ClosedLoop
        ω_q² = ω² + k₁/m, D = ζω + k₂/(2m) (3·5).

    Raises
    ------
    ParameterError
        If a gain is not finite or the closed loop is not asymptotically stable.

    Examples
    --------
    >>> s = Suspension(m=300.0, f_n=1.0, zeta=0.3)
    >>> closed_loop(s, 0.0, 0.0).regime                  # the passive system, ζ < 1
    'under'
    >>> closed_loop(s, 0.0, 1e4).regime                  # much more damping
    'over'
    """
    check_suspension(s)
    k1 = check_scalar(k1, "k1", "N/m")
    k2 = check_scalar(k2, "k2", "N·s/m")
    om = s.omega
    wq2 = om * om + k1 / s.m
    D = s.zeta * om + 0.5 * k2 / s.m
    if not wq2 > 0:
        raise ParameterError("k1", "N/m", f"> −mω² = {-s.m * om * om:.6g} (a stable loop)", k1)
    if not D > 0:
        raise ParameterError("k2", "N·s/m", f"> −2ζmω = {-2 * s.zeta * s.m * om:.6g} "
                             "(a stable loop)", k2)
    return ClosedLoop(D, wq2)

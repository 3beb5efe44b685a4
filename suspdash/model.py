"""The passive suspension: a 1-DOF sprung mass on a spring and damper (2·1)–(2·3).

References
----------
.. [1] 宮部 道夫, 阿知波 重春 (Miyabe and Achiwa), "サスペンション最適化の一考察"
   [A study of suspension optimisation]; see :mod:`suspdash`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import check_instance, check_scalar

__all__ = ["Suspension", "check_suspension"]


@dataclass(frozen=True)
class Suspension:
    """Sprung mass ``m`` with natural frequency ``f_n`` and damping ratio ``zeta``.

    Parameters
    ----------
    m : float
        Sprung mass carried by one wheel. [kg], > 0
    f_n : float
        Natural frequency of the passive system, f_n = ω/(2π). [Hz], > 0
    zeta : float
        Damping ratio of the passive system. [unitless], >= 0

    Raises
    ------
    ParameterError
        If a parameter is not a finite number in its range.

    Notes
    -----
    State x = (x₁, x₂) = (displacement [m], velocity [m/s]); axle force f and
    actuator force u [N] enter through B (2·1). The output y = Cx of (2·2) is
    the acceleration the passive spring and damper would cause.
    """

    m: float
    f_n: float
    zeta: float

    def __post_init__(self):
        """Validate the parameters and store them as floats."""
        object.__setattr__(self, "m", check_scalar(self.m, "m", "kg", lower=0, strict=True))
        object.__setattr__(self, "f_n", check_scalar(self.f_n, "f_n", "Hz", lower=0, strict=True))
        object.__setattr__(self, "zeta", check_scalar(self.zeta, "zeta", "-", lower=0))

    @property
    def omega(self) -> float:
        """Natural circular frequency ω = 2π f_n [rad/s]."""
        return 2.0 * math.pi * self.f_n

    @property
    def k(self) -> float:
        """Passive spring rate k = mω² [N/m]."""
        return self.m * self.omega**2

    @property
    def c(self) -> float:
        """Passive damping coefficient c = 2ζmω [N·s/m]."""
        return 2.0 * self.zeta * self.m * self.omega

    @property
    def A(self) -> np.ndarray:
        """System matrix of (2·3) [1/s², 1/s]."""
        w = self.omega
        return np.array([[0.0, 1.0], [-w * w, -2.0 * self.zeta * w]])

    @property
    def B(self) -> np.ndarray:
        """Control (and disturbance) input matrix of (2·3), shape (2, 1) [1/kg]."""
        return np.array([[0.0], [1.0 / self.m]])

    @property
    def C(self) -> np.ndarray:
        """Output matrix of (2·2)–(2·3): second row is the passive acceleration."""
        w = self.omega
        return np.array([[0.0, 0.0], [-w * w, -2.0 * self.zeta * w]])


def check_suspension(s) -> Suspension:
    """Return ``s`` if it is a :class:`Suspension`, else raise TypeError.

    The one check of the core's ``s`` argument: ``s must be a Suspension, got dict``.
    """
    return check_instance(s, Suspension, "s")

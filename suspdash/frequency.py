r"""Frequency response of the sprung mass's true acceleration, and the half-sine's spectrum.

With the axle force f and the control force u = −k₁x₁ − k₂x₂ the body moves as
m ẋ₂ = f + u − kx₁ − cx₂ (2·1), k = mω², c = 2ζmω. The acceleration the passenger feels is

.. math:: \dot x_2 = C_{acc}x + f/m, \quad
          C_{acc} = \left(-\frac{k+k_1}{m}, -\frac{c+k_2}{m}\right), \quad
          \dot x = A_{cl}x + Bf,

A_cl = A − BK (3·5), B = (0, 1/m)ᵀ: a state space with feedthrough 1/m, the force acting
on the mass directly. Its transfer function is

.. math:: H(s) = \frac{\dot X_2(s)}{F(s)} = C_{acc}(sI - A_{cl})^{-1}B + \frac1m
               = \frac{1}{m}\,\frac{s^2}{s^2 + Vs + W},
          \qquad W = \frac{k+k_1}{m} = ω_q^2,\ V = \frac{c+k_2}{m} = 2ζ_qω_q,

since ẋ₂ = ẍ₁ and X₁ = F/(m(s² + Vs + W)). |H| [1/kg = (m/s²)/N] rises as ω²/(mW) below
f_q and tends to 1/m above it: no suspension stops the force's own share f/m.

Fourier transforms are F(jω) = ∫ f(t) e^{−jωt} dt (a spectral density, N·s = N/Hz).

References
----------
.. [1] 宮部 道夫, 阿知波 重春 (Miyabe and Achiwa), "サスペンション最適化の一考察"
   [A study of suspension optimisation]; see :mod:`suspdash`.
"""

from __future__ import annotations

import math

import numpy as np

from .errors import ParameterError, check_array, check_scalar
from .model import Suspension, check_suspension

__all__ = ["acceleration_response", "acceleration_spectrum", "acceleration_state_space",
           "half_sine_spectrum"]


def _coefficients(s: Suspension, k1, k2) -> tuple[float, float]:
    """W = (k + k₁)/m and V = (c + k₂)/m of a stable closed loop, validated."""
    check_suspension(s)
    k1 = check_scalar(k1, "k1", "N/m")
    k2 = check_scalar(k2, "k2", "N·s/m")
    if not s.k + k1 > 0:
        raise ParameterError("k1", "N/m", f"a finite number > {-s.k:.6g} (k + k1 > 0: stable)",
                             k1)
    if not s.c + k2 >= 0:
        raise ParameterError("k2", "N·s/m", f"a finite number >= {-s.c:.6g} (c + k2 >= 0: "
                             "stable)", k2)
    return (s.k + k1) / s.m, (s.c + k2) / s.m


def _frequencies(f_hz) -> np.ndarray:
    return check_array(f_hz, "f_hz", "Hz", lower=0)


def acceleration_state_space(s: Suspension, k1: float = 0.0, k2: float = 0.0):
    """(A_cl, B, C_acc, D) of axle force f [N] → true acceleration ẋ₂ [m/s²].

    Parameters
    ----------
    s : Suspension
        The passive system.
    k1, k2 : float
        Feedback gains u = −k₁x₁ − k₂x₂; 0, 0 is the passive system. [N/m], [N·s/m]

    Returns
    -------
    A_cl : (2, 2) array [1/s², 1/s]
    B : (2, 1) array [1/kg]
    C_acc : (1, 2) array [1/s², 1/s]
    D : (1, 1) array [1/kg]

    Raises
    ------
    ParameterError
        If a gain is not finite or the closed loop is unstable (k + k₁ <= 0 or c + k₂ < 0).
    """
    W, V = _coefficients(s, k1, k2)
    A = np.array([[0.0, 1.0], [-W, -V]])
    return A, s.B, A[1:].copy(), np.array([[1.0 / s.m]])


def acceleration_response(s: Suspension, f_hz, k1: float = 0.0, k2: float = 0.0):
    """H(j2πf) = ẋ₂/f, the true acceleration per unit axle force, at each frequency.

    Parameters
    ----------
    s : Suspension
        The passive system.
    f_hz : float or 1-D array
        Frequencies. [Hz], >= 0
    k1, k2 : float
        Feedback gains u = −k₁x₁ − k₂x₂ (e.g. ``r.k1``, ``r.k2`` of :func:`regulate` or
        :func:`lq_regulate`); 0, 0 is the passive system. [N/m], [N·s/m]

    Returns
    -------
    complex or complex array
        H [1/kg = (m/s²)/N], the shape of ``f_hz``. inf at f_q when the loop is undamped
        (c + k₂ = 0).

    Raises
    ------
    ParameterError
        For bad frequencies, gains, or an unstable closed loop.

    Notes
    -----
    H(jω) = −ω²/(m(W − ω² + jVω)) with W = (k + k₁)/m, V = (c + k₂)/m (module docstring),
    equal to C_acc(jωI − A_cl)⁻¹B + 1/m.

    Examples
    --------
    >>> s = Suspension(m=300.0, f_n=1.0, zeta=0.3)
    >>> h = acceleration_response(s, [0.0, 1.0, 100.0])
    >>> [round(float(x), 6) for x in abs(h) * s.m]   # 0 at DC, 1/(2ζ) at f_n, → 1
    [0.0, 1.666667, 1.000082]
    """
    W, V = _coefficients(s, k1, k2)
    f = _frequencies(f_hz)
    w = 2.0 * math.pi * f
    den = s.m * ((W - w * w) + 1j * (V * w))
    H = np.full(f.shape, complex(math.inf, 0.0))
    np.divide(-(w * w), den, out=H, where=den != 0)
    return complex(H) if H.ndim == 0 else H


def half_sine_spectrum(f_hz, f_in: float, Z: float = 29.42):
    r"""Fourier transform F(j2πf) of the half-sine pulse f(t) = Z sin(πt/τ), 0 <= t <= τ (4·1).

    Parameters
    ----------
    f_hz : float or 1-D array
        Frequencies. [Hz], >= 0
    f_in : float
        Input frequency f_in = 1/(2τ) (Table 4-1). [Hz], > 0
    Z : float
        Force amplitude. [N]

    Returns
    -------
    complex or complex array
        F [N·s = N/Hz]; its modulus is the amplitude spectrum |F|.

    Notes
    -----
    With Ω = π/τ = 2πf_in, ∫₀^τ Z sin(Ωt) e^{−jωt} dt = ZΩ(1 + e^{−jωτ})/(Ω² − ω²)
    ((4·1) at s = jω, as corrected in docs/errata.md). Writing 1 + e^{−jωτ} =
    2e^{−jωτ/2}cos(ωτ/2) and cos(ωτ/2) = sin((Ω − ω)τ/2) gives the form with no 0/0 at
    ω = Ω that is evaluated:

    .. math:: F(jω) = e^{-jωτ/2}\,\frac{Z\,\mathrm{sinc}((f_{in} - f)τ)}{2(f_{in} + f)},
              \qquad \mathrm{sinc}\,x = \frac{\sin πx}{πx},

    so F(0) = 2Zτ/π (the pulse's area) and |F(jΩ)| = Zτ/2. Zeros at f = (2j + 1)f_in,
    j = 1, 2, …; |F| falls as 1/f² above f_in.

    Examples
    --------
    >>> F = half_sine_spectrum([0.0, 2.0], f_in=2.0, Z=1.0)
    >>> [round(abs(complex(x)), 6) for x in F]    # 2τ/π and τ/2 with τ = 0.25 s
    [0.159155, 0.125]
    """
    f = _frequencies(f_hz)
    f_in = check_scalar(f_in, "f_in", "Hz", lower=0, strict=True)
    Z = check_scalar(Z, "Z", "N")
    tau = 0.5 / f_in
    F = np.exp(-1j * math.pi * f * tau) * (Z * np.sinc((f_in - f) * tau) / (2.0 * (f_in + f)))
    return complex(F) if F.ndim == 0 else F


def acceleration_spectrum(s: Suspension, f_hz, f_in: float, Z: float = 29.42,
                          k1: float = 0.0, k2: float = 0.0):
    """ẋ₂(j2πf) = H(j2πf)·F(j2πf): the spectrum of the acceleration response to the pulse.

    Parameters
    ----------
    s : Suspension
        The passive system.
    f_hz : float or 1-D array
        Frequencies. [Hz], >= 0
    f_in : float
        Input frequency f_in = 1/(2τ). [Hz], > 0
    Z : float
        Force amplitude. [N]
    k1, k2 : float
        Feedback gains; 0, 0 is the passive system. [N/m], [N·s/m]

    Returns
    -------
    complex or complex array
        The Fourier transform of ẋ₂(t) of :func:`half_sine_response` [m/s = (m/s²)/Hz].
    """
    return (acceleration_response(s, f_hz, k1, k2)
            * half_sine_spectrum(f_hz, f_in, Z))

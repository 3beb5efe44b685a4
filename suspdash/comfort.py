"""ISO 2631-1 comfort of the vertical acceleration: Wk weighting, a_w, VDV, MTVV, crest factor.

The frequency weighting Wk (vertical, seated; ISO 2631-1:1997 Annex A) is the
product of four continuous-time sections in p = j2πf, ω_i = 2πf_i:

- band-limiting high-pass H_h = 1/(1 + ω₁/(Q₁p) + (ω₁/p)²), f₁ = 0.4 Hz, Q₁ = 1/√2;
- band-limiting low-pass H_l = 1/(1 + p/(Q₂ω₂) + (p/ω₂)²), f₂ = 100 Hz, Q₂ = 1/√2;
- acceleration–velocity transition H_t = (1 + p/ω₃)/(1 + p/(Q₄ω₄) + (p/ω₄)²),
  f₃ = f₄ = 12.5 Hz, Q₄ = 0.63;
- upward step H_s = (1 + p/(Q₅ω₅) + (p/ω₅)²)/(1 + p/(Q₆ω₆) + (p/ω₆)²)·(ω₅/ω₆)²,
  f₅ = 2.37 Hz, Q₅ = 0.91, f₆ = 3.35 Hz, Q₆ = 0.91;

and W_k = K·H_h·H_l·H_t·H_s with K = 1 (the gain ISO 8041 tabulates per weighting: 1 for
Wk). |W_k| agrees with the standard's Table 3 to ±0.001. The comfort reaction
bands are those of ISO 2631-1 Annex C.

References
----------
.. [1] 宮部 道夫, 阿知波 重春 (Miyabe and Achiwa), "サスペンション最適化の一考察"
   [A study of suspension optimisation]; see :mod:`suspdash`.
.. [2] ISO 2631-1:1997, Mechanical vibration and shock — Evaluation of human exposure to
   whole-body vibration — Part 1: General requirements.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import ParameterError, check_array, check_scalar

__all__ = ["COMFORT_BANDS", "ComfortMetrics", "comfort_bands", "comfort_metrics",
           "weighted_acceleration", "weighted_metrics", "wk_response"]

# ISO 2631-1:1997 Annex A, the parameters of weighting Wk [Hz], [-]
F1, Q1 = 0.4, 1.0 / math.sqrt(2.0)
F2, Q2 = 100.0, 1.0 / math.sqrt(2.0)
F3, F4, Q4 = 12.5, 12.5, 0.63
F5, Q5, F6, Q6 = 2.37, 0.91, 3.35, 0.91
K_WK = 1.0
#: Integration time of the running RMS behind MTVV (ISO 2631-1 6.3.1, τ = 1 s). [s]
RUNNING_RMS_TIME = 1.0

#: ISO 2631-1 Annex C: (lower, upper [m/s²], name), mildest first. The bands overlap. A name
#: is the standard's English wording with "_" for each space, an identifier for the UI to
#: word in its language.
COMFORT_BANDS: tuple[tuple[float, float, str], ...] = (
    (0.0, 0.315, "not_uncomfortable"),
    (0.315, 0.63, "a_little_uncomfortable"),
    (0.5, 1.0, "fairly_uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very_uncomfortable"),
    (2.0, math.inf, "extremely_uncomfortable"),
)


def _sections():
    """Each section as (numerator, denominator) coefficients in s, highest power first."""
    w1, w2, w3, w4, w5, w6 = (2.0 * math.pi * f for f in (F1, F2, F3, F4, F5, F6))
    return (
        ((1.0, 0.0, 0.0), (1.0, w1 / Q1, w1 * w1)),                # H_h = s²/(s² + …)
        ((w2 * w2,), (1.0, w2 / Q2, w2 * w2)),                     # H_l
        ((w4 * w4 / w3, w4 * w4), (1.0, w4 / Q4, w4 * w4)),        # H_t = (ω₄²/ω₃)(s + ω₃)/…
        ((1.0, w5 / Q5, w5 * w5), (1.0, w6 / Q6, w6 * w6)),        # H_s, (ω₅/ω₆)² cancels
    )


SECTIONS = _sections()


def _evaluate(s):
    """W_k(s) as the product of the sections (complex s, any shape)."""
    H = np.full(np.shape(s), K_WK, dtype=complex)
    for num, den in SECTIONS:
        H *= np.polyval(num, s) / np.polyval(den, s)
    return H


def _modes():
    """Upper-half-plane poles p and residues r: W_k(s) = Σ r/(s − p) + r̄/(s − p̄).

    Every section's denominator has Q > ½, so the eight poles are four distinct complex
    pairs and W_k is strictly proper (degree 5 over 8): no direct term.
    r = K·n_i(p)/(d_i'(p))·Π_{j≠i} H_j(p), with d_i'(p) = p − p̄ for a monic quadratic d_i.
    """
    poles, residues = [], []
    for i, (num, den) in enumerate(SECTIONS):
        b, c = den[1], den[2]
        p = complex(-0.5 * b, math.sqrt(c - 0.25 * b * b))
        r = K_WK * np.polyval(num, p) / (2j * p.imag)
        for j, (n_j, d_j) in enumerate(SECTIONS):
            if j != i:
                r *= np.polyval(n_j, p) / np.polyval(d_j, p)
        poles.append(p)
        residues.append(complex(r))
    return np.array(poles), np.array(residues)


POLES, RESIDUES = _modes()

# Taylor coefficients of φ₁(x) = (eˣ − 1)/x = Σ xᵏ/(k+1)! and φ₂(x) = (eˣ − 1 − x)/x² =
# Σ xᵏ/(k+2)!, highest power first for Horner; 18 terms leave < 1e-17 for |x| <= 1.
_PHI1 = np.array([1.0 / math.factorial(k + 1) for k in range(18)][::-1])
_PHI2 = np.array([1.0 / math.factorial(k + 2) for k in range(18)][::-1])


def wk_response(f_hz):
    """ISO 2631-1 frequency weighting W_k at ``f_hz`` (Annex A).

    Parameters
    ----------
    f_hz : float or 1-D array
        Frequencies. [Hz], >= 0

    Returns
    -------
    complex or complex array
        W_k(j2πf) [unitless] (multiply an acceleration by it).

    Raises
    ------
    ParameterError
        If a frequency is negative or not finite.

    Examples
    --------
    >>> [round(abs(wk_response(f)), 3) for f in (1.0, 6.3, 80.0)]   # ISO 2631-1 Table 3
    [0.482, 1.054, 0.132]
    """
    f = check_array(f_hz, "f_hz", "Hz", lower=0)
    H = _evaluate(2j * math.pi * f)
    return complex(H) if H.ndim == 0 else H


def _check_record(t, acc, name: str) -> tuple[np.ndarray, np.ndarray]:
    t = check_array(t, "t", "s")
    if t.ndim != 1 or t.size < 2 or not np.all(np.diff(t) > 0):
        raise ParameterError("t", "s", "a strictly increasing 1-D array of >= 2 finite numbers",
                             t)
    acc = check_array(acc, name, "m/s²")
    if acc.shape != t.shape:
        raise ParameterError(name, "m/s²", f"a 1-D array of {t.size} finite numbers (one per t)",
                             acc)
    return t, acc


def _phi(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """φ₁(x), φ₂(x) for complex x: Taylor series where |x| <= 1 (no cancellation), else direct."""
    small = np.abs(x) <= 1.0
    xs = np.where(small, x, 0.0)
    phi1, phi2 = np.polyval(_PHI1, xs), np.polyval(_PHI2, xs)
    if not np.all(small):
        big = ~small
        xb = x[big]
        e = np.exp(xb)
        phi1[big] = (e - 1.0) / xb
        phi2[big] = (e - 1.0 - xb) / (xb * xb)
    return phi1, phi2


def weighted_acceleration(t, acc) -> np.ndarray:
    """W_k applied to a sampled vertical acceleration, in continuous time: a_w(t) [m/s²].

    Parameters
    ----------
    t : 1-D array
        Sample times, strictly increasing; need not be uniform (e.g.
        :func:`suspdash.response_grid`). [s]
    acc : 1-D array
        Acceleration at ``t``. [m/s²]

    Returns
    -------
    1-D array
        The weighted acceleration at ``t``. [m/s²]

    Raises
    ------
    ParameterError
        If ``t`` is not strictly increasing or ``acc`` does not match it.

    Notes
    -----
    Assumptions: the filter is at rest at t[0] (the suspension's response starts from rest),
    and the acceleration is linear between samples (first-order hold). Under these the
    output is exact: in modal form z' = pz + a, a_w = Σ 2Re(r z) (the four pole pairs of
    W_k), each step h_k = t_{k+1} − t_k advances
    z_{k+1} = e^{ph}z_k + h[(φ₁ − φ₂)(ph)·a_k + φ₂(ph)·a_{k+1}],
    φ₁(x) = (eˣ − 1)/x, φ₂(x) = (eˣ − 1 − x)/x², so a non-uniform grid costs nothing extra.
    The recurrence is evaluated as a prefix scan of the affine maps (log₂ n vectorised
    steps; every |e^{ph}| < 1, so no product grows).
    """
    t, acc = _check_record(t, acc, "acc")
    h = np.diff(t)
    # the coefficients depend on h only: grids repeat a few steps (uniform stretches)
    hu, inv = np.unique(h, return_inverse=True)
    xu = hu[:, None] * POLES[None, :]                    # (distinct steps, 4)
    phi1, phi2 = _phi(xu)
    c0, c1 = (hu[:, None] * (phi1 - phi2))[inv], (hu[:, None] * phi2)[inv]
    E = np.exp(xu)[inv]
    G = c0 * acc[:-1, None] + c1 * acc[1:, None]
    # inclusive scan of z ↦ E_k z + G_k (Hillis–Steele): afterwards G_k = z_{k+1} from z_0 = 0
    n = G.shape[0]
    d = 1
    while d < n:
        G[d:] = E[d:] * G[:-d] + G[d:]
        E[d:] = E[d:] * E[:-d]
        d *= 2
    out = np.empty(t.size)
    out[0] = 0.0
    out[1:] = 2.0 * (G @ RESIDUES).real
    return out


@dataclass(frozen=True)
class ComfortMetrics:
    """ISO 2631-1 comfort values of one record (all from the W_k-weighted acceleration)."""

    a_w: float                 #: weighted RMS over the record (6.1) [m/s²]
    vdv: float                 #: vibration dose value (∫a_w⁴dt)^¼ (6.3.2) [m/s¹·⁷⁵]
    mtvv: float                #: max of the 1 s running RMS (6.3.1) [m/s²]
    crest_factor: float        #: max|a_w(t)| / a_w (6.2.1) [-]; 0 for a zero record
    duration: float            #: t[-1] − t[0] [s]
    bands: tuple[str, ...]     #: names of the Annex C reactions that apply to a_w
    t: np.ndarray              #: sample times [s]
    weighted: np.ndarray       #: a_w(t) [m/s²]
    running_rms: np.ndarray    #: 1 s running RMS at t (a_w = 0 before t[0]) [m/s²]

    @property
    def mtvv_ratio(self) -> float:
        """MTVV/a_w; ISO 2631-1 6.3.3 suggests the additional methods above 1.5 [-]."""
        return self.mtvv / self.a_w if self.a_w > 0 else 0.0

    @property
    def vdv_ratio(self) -> float:
        """VDV/(a_w·T^¼); ISO 2631-1 6.3.3 suggests the additional methods above 1.75 [-]."""
        den = self.a_w * self.duration**0.25
        return self.vdv / den if den > 0 else 0.0


def comfort_bands(a_w: float) -> tuple[str, ...]:
    """Return the ISO 2631-1 Annex C comfort reactions for a weighted RMS ``a_w`` [m/s²].

    The bands overlap; the name of every one that contains ``a_w`` is returned, mildest
    first (the names of :data:`COMFORT_BANDS`). Bounds: a_w < 0.315 is "not uncomfortable",
    a_w > 2 "extremely uncomfortable", the others include both ends.

    Examples
    --------
    >>> comfort_bands(0.9)
    ('fairly_uncomfortable', 'uncomfortable')
    """
    a = check_scalar(a_w, "a_w", "m/s²", lower=0)
    out = []
    last = len(COMFORT_BANDS) - 1
    for i, (lo, hi, name) in enumerate(COMFORT_BANDS):
        inside = a < hi if i == 0 else (a > lo if i == last else lo <= a <= hi)
        if inside:
            out.append(name)
    return tuple(out)


def weighted_metrics(t, a_w) -> ComfortMetrics:
    """a_w, VDV, MTVV, crest factor and comfort bands of an already weighted record.

    Parameters
    ----------
    t : 1-D array
        Sample times, strictly increasing. [s]
    a_w : 1-D array
        W_k-weighted acceleration at ``t`` (:func:`weighted_acceleration`). [m/s²]

    Returns
    -------
    ComfortMetrics

    Notes
    -----
    Integrals are trapezoidal over the samples (as :func:`suspdash.response_metrics`' RMS):
    a_w = √(∫a_w²dt/T), VDV = (∫a_w⁴dt)^¼, T = t[-1] − t[0]. The running RMS at t_i is
    √(∫_{t_i−1 s}^{t_i} a_w²dt / 1 s) with a_w = 0 before t[0] (the record starts at rest)
    and a_w² linear between samples, so a window edge between samples is integrated
    consistently with the trapezoidal rule; MTVV is its maximum over the samples.
    """
    t, aw = _check_record(t, a_w, "a_w")
    h = np.diff(t)
    sq = aw * aw
    cum = np.empty(t.size)
    cum[0] = 0.0
    np.cumsum(0.5 * h * (sq[:-1] + sq[1:]), out=cum[1:])
    T = float(t[-1] - t[0])
    rms = math.sqrt(cum[-1] / T)
    vdv = float(np.dot(h, 0.5 * (sq[:-1] ** 2 + sq[1:] ** 2))) ** 0.25

    start = t - RUNNING_RMS_TIME
    j = np.clip(np.searchsorted(t, start, side="right") - 1, 0, t.size - 2)
    theta = np.clip((start - t[j]) / h[j], 0.0, 1.0)
    at_start = cum[j] + h[j] * theta * (sq[j] + 0.5 * theta * (sq[j + 1] - sq[j]))
    at_start[start <= t[0]] = 0.0
    # max(·, 0): a difference of two rounded sums of positive terms, never truly negative
    running = np.sqrt(np.maximum(cum - at_start, 0.0) / RUNNING_RMS_TIME)
    peak = float(np.max(np.abs(aw)))
    return ComfortMetrics(
        a_w=rms, vdv=vdv, mtvv=float(np.max(running)),
        crest_factor=peak / rms if rms > 0 else 0.0, duration=T, bands=comfort_bands(rms),
        t=t, weighted=aw, running_rms=running,
    )


def comfort_metrics(t, acc) -> ComfortMetrics:
    """ISO 2631-1 comfort of a vertical acceleration record: W_k, then a_w, VDV, MTVV, crest.

    Parameters
    ----------
    t : 1-D array
        Sample times, strictly increasing, e.g. a response's ``t``. [s]
    acc : 1-D array
        Unweighted vertical acceleration at ``t``, e.g. a response's ``acceleration``.
        [m/s²]

    Returns
    -------
    ComfortMetrics

    Raises
    ------
    ParameterError
        If ``t`` is not strictly increasing or ``acc`` does not match it.

    Notes
    -----
    ``weighted_metrics(t, weighted_acceleration(t, acc))``: the filter starts at rest at
    t[0]. a_w is the RMS over the whole record, so for a pulse it falls as the record grows
    (1/√T); VDV does not (the standard's reason for it with shocks).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0.0, 60.0, 24001)
    >>> c = comfort_metrics(t, np.sin(2 * np.pi * 2.0 * t))      # 1 m/s² at 2 Hz
    >>> round(c.a_w, 3), c.bands                               # |W_k(2 Hz)|/√2 = 0.376
    (0.376, ('a_little_uncomfortable',))
    """
    t, acc = _check_record(t, acc, "acc")
    return weighted_metrics(t, weighted_acceleration(t, acc))

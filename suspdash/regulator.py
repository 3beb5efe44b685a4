"""Closed-form LQ regulator of the suspension: Riccati solution, gains, poles (2·7)–(3·13).

Every function is vectorised over b/a: pass a 1-D array and each field comes
back as an array of the same length (a sweep is one call). :func:`regulate_zeta`
is the same closed form vectorised over the passive damping ratio ζ at one b/a
(the sweep of Fig. 3-7).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import check_array, check_scalar
from .model import Suspension, check_suspension

__all__ = ["RegulatorResult", "ZetaSweep", "critical_ba", "regulate", "regulate_zeta",
           "riccati_F"]


@dataclass(frozen=True)
class RegulatorResult:
    """The optimal regulator for one suspension and one (or a sweep of) b/a.

    Arrays have the shape of ``ba`` (scalars give 0-d values); ``P`` adds two
    trailing axes (2, 2) and ``poles`` one trailing axis (2,).
    """

    suspension: Suspension
    ba: np.ndarray       #: weight ratio b/a [kg²]
    a: float             #: energy weight R = a [1/(N²·s)]
    P: np.ndarray        #: Riccati solution [[q, v], [v, w]] (2·6), scales with a
    q: np.ndarray        #: (2·9)
    v: np.ndarray        #: (2·7)
    w: np.ndarray        #: (2·8)
    R1: np.ndarray       #: (2·10) [-]
    R2: np.ndarray       #: (2·10) [-]; inf at ζ = 0 with b/a > 0
    zeta_R2: np.ndarray  #: ζR₂ = R₃ of (2·20), finite at ζ = 0 (2·14) [-]
    k1: np.ndarray       #: displacement feedback gain (3·2) [N/m]
    k2: np.ndarray       #: velocity feedback gain (3·2) [N·s/m]
    kappa1: np.ndarray   #: k₁/(mω²) (3·3) [-]
    kappa2: np.ndarray   #: k₂/(2ζmω) (3·3) [-]; inf at ζ = 0 with b/a > 0
    poles: np.ndarray    #: closed-loop poles λ₁, λ₂ (3·6) [rad/s], complex
    omega_q: np.ndarray  #: ω√R₁ (3·8) [rad/s]
    f_q: np.ndarray      #: controlled natural frequency (3·8) [Hz]
    zeta_q: np.ndarray   #: controlled damping ratio (3·9) [-]; > 1 when overdamped
    f_dq: np.ndarray     #: damped frequency (3·10) [Hz]; 0 when not underdamped
    F: np.ndarray        #: |P|/(am²ω²)² of (2·13) [-]

    @property
    def b(self) -> np.ndarray:
        """Output weight b = (b/a)·a."""
        return self.ba * self.a

    @property
    def decay(self) -> np.ndarray:
        """D = ζωR₂ of (4·2): the real part of −λ for an underdamped pair. [1/s]"""
        return -0.5 * (self.poles[..., 0] + self.poles[..., 1]).real


@dataclass(frozen=True)
class ZetaSweep:
    """The optimal regulator at one b/a for a sweep of the passive damping ratio ζ.

    The fields of :class:`RegulatorResult`, with ``m`` and ``f_n`` in place of
    one ``suspension`` and ``zeta`` as the swept variable: every array has the
    shape of ``zeta`` (``P`` adds two trailing axes (2, 2), ``poles`` one (2,)).
    κ₁, R₁, k₁, v, ω_q and f_q do not depend on ζ (3·3), (3·8); they are
    repeated per element so that every field indexes alike.
    """

    m: float             #: sprung mass [kg]
    f_n: float           #: natural frequency of the passive system [Hz]
    ba: float            #: weight ratio b/a [kg²]
    a: float             #: energy weight R = a [1/(N²·s)]
    zeta: np.ndarray     #: passive damping ratios swept [-]
    P: np.ndarray        #: Riccati solution [[q, v], [v, w]] (2·6), scales with a
    q: np.ndarray        #: (2·9)
    v: np.ndarray        #: (2·7)
    w: np.ndarray        #: (2·8)
    R1: np.ndarray       #: (2·10) [-]
    R2: np.ndarray       #: (2·10) [-]; inf where ζ = 0 and b/a > 0
    zeta_R2: np.ndarray  #: ζR₂ = R₃ of (2·20), finite at ζ = 0 (2·14) [-]
    k1: np.ndarray       #: displacement feedback gain (3·2) [N/m]
    k2: np.ndarray       #: velocity feedback gain (3·2) [N·s/m]
    kappa1: np.ndarray   #: k₁/(mω²) (3·3) [-]
    kappa2: np.ndarray   #: k₂/(2ζmω) (3·3) [-]; inf where ζ = 0 and b/a > 0
    poles: np.ndarray    #: closed-loop poles λ₁, λ₂ (3·6) [rad/s], complex
    omega_q: np.ndarray  #: ω√R₁ (3·8) [rad/s]
    f_q: np.ndarray      #: controlled natural frequency (3·8) [Hz]
    zeta_q: np.ndarray   #: controlled damping ratio (3·9) [-]; > 1 when overdamped
    f_dq: np.ndarray     #: damped frequency (3·10) [Hz]; 0 when not underdamped
    F: np.ndarray        #: |P|/(am²ω²)² of (2·13) [-]

    @property
    def omega(self) -> float:
        """Natural circular frequency of the passive system ω = 2π f_n. [rad/s]"""
        return 2.0 * math.pi * self.f_n


def _F(kappa1, R1, R3, z):
    """F(ζ) of (2·13), 4R₁(ζR₂−ζR₁)(ζR₂−ζ) − κ₁², in a form with no subtraction.

    Substituting ζR₂ − ζR₁ = (κ₁/2)/(R₃ + ζR₁) and ζR₂ − ζ = (ζ²β + κ₁/2)/(R₃ + ζ)
    and clearing the common κ₁² gives
    F = κ₁²(R₁+1)(ζ²(R₁+1)/2 + ¼) / ((ζ²R₁ + ½ + ζR₃)(R₃ + ζR₁)(R₃ + ζ)).
    """
    zz = z * z
    num = kappa1 * kappa1 * (R1 + 1.0) * (0.5 * zz * (R1 + 1.0) + 0.25)
    den = (zz * R1 + 0.5 + z * R3) * (R3 + z * R1) * (R3 + z)
    if isinstance(den, np.ndarray):
        return _safe_div(num, den)
    return num / den if den > 0 else 0.0      # b/a = 0 at ζ = 0: P = 0


def _safe_div(num, den):
    """num/den where den > 0, and 0 where num = den = 0 (the b/a → 0 limits)."""
    out = np.zeros(np.broadcast(num, den).shape)
    np.divide(num, den, out=out, where=den > 0)
    return out


def regulate(s: Suspension, ba, a: float = 1.0) -> RegulatorResult:
    """Optimal regulator for weight ratio ``ba`` = b/a (closed form, 2·7–3·10).

    Parameters
    ----------
    s : Suspension
        The passive system.
    ba : float or 1-D array
        Weight ratio b/a; 0 means no control. [kg²], >= 0
    a : float
        Energy weight R = a; P scales with it, gains do not. [1/(N²·s)], > 0

    Returns
    -------
    RegulatorResult

    Raises
    ------
    ParameterError
        If ``ba`` or ``a`` is not finite or out of range.

    Notes
    -----
    With β = b/(am²) the paper's constants are

    .. math:: R_1 = \\sqrt{1+\\beta}, \\quad
              R_2 = \\sqrt{R_1^2 + \\frac{R_1-1}{2\\zeta^2}}

    (2·10 as derived; the print misplaces the radical, see docs/errata.md).
    Differences that cancel are evaluated in rationalised form, e.g.
    κ₁ = β/(R₁+1) and ζR₂ − ζ = (ζ²β + κ₁/2)/(ζR₂ + ζ), so that small b/a and
    ζ = 0 (2·14) are exact. Poles of an overdamped loop are computed as
    λ_fast = −ω(ζR₂ + √((ζR₂)² − R₁)), λ_slow = ω²R₁/λ_fast (no cancellation).
    """
    check_suspension(s)
    ba_arr = check_array(ba, "ba", "kg²", lower=0)
    a = check_scalar(a, "a", "1/(N²·s)", lower=0, strict=True)
    m, om, z = s.m, s.omega, s.zeta
    if ba_arr.ndim == 0:
        return _regulate_scalar(s, float(ba_arr), a)

    fields = _closed_form(m, om, s.f_n, np.float64(z), ba_arr / (m * m), a)
    return RegulatorResult(suspension=s, ba=ba_arr[()], a=a, **fields)


def _closed_form(m: float, om: float, f_n: float, z, beta, a: float) -> dict:
    """The vectorised body of :func:`regulate` and :func:`regulate_zeta`.

    ``z`` (ζ) and ``beta`` (β = b/(am²)) broadcast against each other (one of
    them a scalar, the other a 1-D array): the fields of
    :class:`RegulatorResult` but ``suspension``, ``ba`` and ``a``, as arrays of
    the broadcast shape (0-d values for a 0-d shape).
    """
    z, beta = np.broadcast_arrays(np.asarray(z, dtype=float), np.asarray(beta, dtype=float))
    R1 = np.sqrt(1.0 + beta)
    kappa1 = beta / (1.0 + R1)                                   # R₁ − 1 (3·3)
    R3 = np.hypot(z * R1, np.sqrt(0.5 * kappa1))                 # ζR₂ (2·20), no ζ² underflow
    R3_minus_z = _safe_div(z * z * beta + 0.5 * kappa1, R3 + z)  # ζR₂ − ζ
    R3_minus_zR1 = _safe_div(0.5 * kappa1, R3 + z * R1)          # ζR₂ − ζR₁

    # ζ = 0 (c = 0): κ₂ and R₂ unbounded once b/a > 0; elsewhere R₂ = ζR₂/ζ, κ₂ = R₂ − 1 (3·3)
    R2 = np.where(beta > 0, np.inf, 1.0)
    kappa2 = np.where(beta > 0, np.inf, 0.0)
    damped = z > 0
    with np.errstate(over="ignore"):                             # tiny ζ: κ₂ → inf, rightly
        np.divide(R3, z, out=R2, where=damped)
        np.divide(R3_minus_z, z, out=kappa2, where=damped)

    k1 = m * om * om * kappa1                                    # (3·2)
    k2 = 2.0 * m * om * R3_minus_z                               # (3·2)
    v = a * m * k1                                               # (2·7)
    w = a * m * k2                                               # (2·8)
    q = 2.0 * a * m * m * om**3 * R1 * R3_minus_zR1              # (2·9)
    P = np.empty((*beta.shape, 2, 2))
    P[..., 0, 0], P[..., 0, 1], P[..., 1, 0], P[..., 1, 1] = q, v, v, w
    F = _F(kappa1, R1, R3, z)                                    # (2·13)

    # (3·6): λ = ω(−ζR₂ ± √((ζR₂)² − R₁)); the sign of the discriminant picks the regime.
    disc = 0.5 * (R1 + 1.0) - z * z * R1 * R1                    # R₁ − (ζR₂)² (3·10)
    root = om * np.sqrt(np.abs(disc))
    D = om * R3
    under = disc > 0
    poles = np.empty((*beta.shape, 2), dtype=complex)
    poles[..., 0] = poles[..., 1] = -D
    poles.imag[..., 0] = np.where(under, root, 0.0)
    poles.imag[..., 1] = -poles.imag[..., 0]
    if not np.all(under):                     # real pair: fast = −(D + root), slow = ω_q²/fast
        over = ~under
        fast = -(D + root)[over]
        poles.real[..., 1][over] = fast
        poles.real[..., 0][over] = om * om * R1[over] / fast

    sqrtR1 = np.sqrt(R1)
    return dict(
        P=P, q=q[()], v=v[()], w=w[()], R1=R1[()], R2=R2[()], zeta_R2=R3[()], k1=k1[()],
        k2=k2[()], kappa1=kappa1[()], kappa2=kappa2[()], poles=poles,
        omega_q=(om * sqrtR1)[()], f_q=(f_n * sqrtR1)[()],         # (3·8)
        zeta_q=(R3 / sqrtR1)[()],                                    # (3·9)
        f_dq=(f_n * np.sqrt(np.maximum(disc, 0.0)))[()],             # (3·10)
        F=F[()],
    )


def regulate_zeta(m: float, f_n: float, zeta, ba: float, a: float = 1.0) -> ZetaSweep:
    """Optimal regulator at one b/a for each passive damping ratio in ``zeta`` (2·7–3·10).

    The closed form of :func:`regulate`, vectorised over ζ instead of b/a: one
    call draws κ₂ and ζ_q against ζ at fixed b/a (Fig. 3-7). Element i equals
    ``regulate(Suspension(m, f_n, zeta[i]), ba)``.

    Parameters
    ----------
    m : float
        Sprung mass. [kg], > 0
    f_n : float
        Natural frequency of the passive system. [Hz], > 0
    zeta : float or 1-D array
        Damping ratios of the passive system. [unitless], >= 0
    ba : float
        Weight ratio b/a; 0 means no control. [kg²], >= 0
    a : float
        Energy weight R = a; P scales with it, gains do not. [1/(N²·s)], > 0

    Returns
    -------
    ZetaSweep

    Raises
    ------
    ParameterError
        If a parameter is not finite or out of range, or ``ba`` is not a single number.

    Notes
    -----
    Elements with ζ = 0 take the limits of :func:`regulate`: R₂ = κ₂ = inf
    when b/a > 0 (c = 2ζmω = 0), while ζR₂ = √(κ₁/2) (2·14) and everything
    computed from it (k₂, w, q, poles, ζ_q (3·12), f_dq (3·13)) stays finite.

    Examples
    --------
    >>> sw = regulate_zeta(300.0, 1.0, [0.0, 0.3, 1.0], ba=1e5)
    >>> [round(float(x), 4) for x in sw.zeta_q]   # ζ_q grows with ζ at fixed b/a (Fig. 3-7)
    [0.3948, 0.5354, 1.2684]
    >>> float(sw.kappa2[0])                      # unbounded at ζ = 0
    inf
    """
    m = check_scalar(m, "m", "kg", lower=0, strict=True)
    f_n = check_scalar(f_n, "f_n", "Hz", lower=0, strict=True)
    z = check_array(zeta, "zeta", "-", lower=0)
    ba = check_scalar(ba, "ba", "kg²", lower=0)
    a = check_scalar(a, "a", "1/(N²·s)", lower=0, strict=True)
    om = 2.0 * math.pi * f_n                     # as Suspension.omega
    fields = _closed_form(m, om, f_n, np.atleast_1d(z), np.float64(ba / (m * m)), a)
    if z.ndim == 0:                              # a scalar ζ gives 0-d fields, as in regulate
        fields = {k: (x[0] if k in ("P", "poles") else x[0][()]) for k, x in fields.items()}
    return ZetaSweep(m=m, f_n=f_n, ba=ba, a=a, zeta=z[()], **fields)


def _regulate_scalar(s: Suspension, ba: float, a: float) -> RegulatorResult:
    """:func:`regulate` for one b/a with Python floats: the same formulas, no array overhead."""
    m, om, z = s.m, s.omega, s.zeta
    beta = ba / (m * m)
    R1 = math.sqrt(1.0 + beta)
    kappa1 = beta / (1.0 + R1)                                   # R₁ − 1 (3·3)
    R3 = math.hypot(z * R1, math.sqrt(0.5 * kappa1))             # ζR₂ (2·20)
    R3_minus_z = (z * z * beta + 0.5 * kappa1) / (R3 + z) if R3 + z > 0 else 0.0
    R3_minus_zR1 = 0.5 * kappa1 / (R3 + z * R1) if R3 + z * R1 > 0 else 0.0
    if z > 0:
        R2, kappa2 = R3 / z, R3_minus_z / z
    else:
        R2, kappa2 = (math.inf, math.inf) if beta > 0 else (1.0, 0.0)
    k1 = m * om * om * kappa1                                    # (3·2)
    k2 = 2.0 * m * om * R3_minus_z                               # (3·2)
    v, w = a * m * k1, a * m * k2                                # (2·7), (2·8)
    q = 2.0 * a * m * m * om**3 * R1 * R3_minus_zR1              # (2·9)
    disc = 0.5 * (R1 + 1.0) - z * z * R1 * R1                    # R₁ − (ζR₂)² (3·10)
    root = om * math.sqrt(abs(disc))
    D = om * R3
    if disc > 0:                                                 # (3·6)
        poles = np.array([complex(-D, root), complex(-D, -root)])
    else:
        fast = -(D + root)
        poles = np.array([complex(om * om * R1 / fast, 0.0), complex(fast, -0.0)])
    sqrtR1 = math.sqrt(R1)
    f = np.float64
    return RegulatorResult(
        suspension=s, ba=f(ba), a=a, P=np.array([[q, v], [v, w]]), q=f(q), v=f(v), w=f(w),
        R1=f(R1), R2=f(R2), zeta_R2=f(R3), k1=f(k1), k2=f(k2), kappa1=f(kappa1),
        kappa2=f(kappa2), poles=poles, omega_q=f(om * sqrtR1), f_q=f(s.f_n * sqrtR1),
        zeta_q=f(R3 / sqrtR1), f_dq=f(s.f_n * math.sqrt(max(disc, 0.0))),
        F=f(_F(kappa1, R1, R3, z)),
    )


def riccati_F(s: Suspension, ba) -> np.ndarray:
    """F(ζ) = |P|/(am²ω²)² of (2·13); positive for b/a > 0 (2·23). [unitless]

    The print's ``qω − v²`` is ``qw − v²`` (docs/errata.md).
    """
    return regulate(s, ba).F


def critical_ba(s: Suspension) -> float:
    """The b/a beyond which the closed-loop poles are real (3·7). [kg²]

    Returns ``inf`` for ζ = 0 (the poles never turn real: ζ_q < 1/√2 (3·12))
    and ``0.0`` for ζ >= 1 (the passive poles are already real).

    Notes
    -----
    (ζR₂)² = R₁ gives R₁* = (1 + √(1+8ζ²))/(4ζ²) and b/a = (R₁*² − 1)m².
    It is evaluated as κ₁* = R₁* − 1 = (1 − ζ²)/(ζ²(1 + 2/(√(1+8ζ²) + 1))) and
    b/a = κ₁*(κ₁* + 2)m², which has no cancellation near ζ = 1 (where (3·7)
    subtracts nearly equal numbers) nor for small ζ.
    """
    check_suspension(s)
    z = s.zeta
    if z == 0:
        return math.inf
    if z >= 1:
        return 0.0
    if z * z == 0.0:      # ζ² underflows: b/a* ≈ m²/(4ζ⁴) is beyond any float anyway
        return math.inf
    root = math.sqrt(1.0 + 8.0 * z * z)
    # √(1+8ζ²) − 1 = 8ζ²/(√(1+8ζ²) + 1): no cancellation for small ζ
    kappa1 = (1.0 - z * z) / (z * z * (2.0 / (root + 1.0) + 1.0))
    return kappa1 * (kappa1 + 2.0) * s.m**2

"""Closed-form LQ regulator of the suspension: Riccati solution, gains, poles (2·7)–(3·13).

Every function is vectorised over b/a: pass a 1-D array and each field comes
back as an array of the same length (a sweep is one call). :func:`regulate_zeta`
is the same closed form vectorised over the passive damping ratio ζ at one b/a
(the sweep of Fig. 3-7).

References
----------
.. [1] 宮部 道夫, 阿知波 重春 (Miyabe and Achiwa), "サスペンション最適化の一考察"
   [A study of suspension optimisation]; see :mod:`suspdash`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .errors import ParameterError, check_array, check_scalar
from .loop import ClosedLoop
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
        """D = ζωR₂ of (4·2): the real part of −λ for an underdamped pair [1/s]."""
        return -0.5 * (self.poles[..., 0] + self.poles[..., 1]).real

    @property
    def discriminant(self) -> np.ndarray:
        """R₁ − (ζR₂)² = J²/ω² (3·6), (3·10), exactly as the poles were formed [unitless].

        Evaluated as ½(R₁ + 1) − ζ²R₁² (no cancellation in ζR₂); the shape of ``ba``.
        Its sign is :attr:`regime`: > 0 complex poles, 0 a double pole, < 0 a real pair.
        """
        z = self.suspension.zeta
        return 0.5 * (self.R1 + 1.0) - z * z * self.R1 * self.R1

    @property
    def regime(self):
        """"under", "critical" or "over": the sign of :attr:`discriminant` (3·6), (3·7).

        A str for one b/a, an array of str with the shape of ``ba`` for a sweep. This is
        the regime of :attr:`poles` (complex exactly when "under"). The response's
        :attr:`ClosedLoop.regime <suspdash.ClosedLoop.regime>`, from J² = ω_q² − D², is
        the same but within rounding of the critical b/a (3·7).
        """
        d = self.discriminant
        names = np.where(d > 0, "under", np.where(d == 0, "critical", "over"))
        return str(names) if names.ndim == 0 else names

    @property
    def loop(self) -> ClosedLoop:
        """The closed loop (3·5) of a single-b/a result: D = ζωR₂ (4·2), ω_q² = ω²R₁ (3·4).

        The loop :func:`suspdash.half_sine_response` runs through; its
        :attr:`~suspdash.ClosedLoop.decay_window` is the default window after the pulse.

        Raises
        ------
        ParameterError
            For a sweep over b/a (regulate one b/a for its loop).
        """
        if np.ndim(self.ba) != 0:
            raise ParameterError("ba", "kg²", "a single finite number >= 0 for .loop", self.ba)
        return ClosedLoop(float(self.suspension.omega * self.zeta_R2),
                          float(self.omega_q) ** 2)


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
        """Natural circular frequency of the passive system ω = 2π f_n [rad/s]."""
        return 2.0 * math.pi * self.f_n


def _safe_div(num, den):
    """num/den where den > 0, and 0 where num = den = 0 (the b/a → 0 limits)."""
    out = np.zeros(np.broadcast(num, den).shape)
    np.divide(num, den, out=out, where=den > 0)
    return out


def _div0(num: float, den: float) -> float:
    """:func:`_safe_div` for Python floats."""
    return num / den if den > 0 else 0.0


def _pole_pair(D: float, root: float, under: bool, W: float) -> np.ndarray:
    """λ₁, λ₂ of s² + 2Ds + W for one loop: −D ± i·root, or the real pair (3·6).

    ``root`` is |J| (underdamped) or μ; a real pair is fast = −(D + μ), slow = W/fast (no
    cancellation).
    """
    if under:
        return np.array([complex(-D, root), complex(-D, -root)])
    fast = -(D + root)
    return np.array([complex(W / fast, 0.0), complex(fast, -0.0)])


def _pole_pairs(D: np.ndarray, root: np.ndarray, under: np.ndarray,
                W: np.ndarray) -> np.ndarray:
    """:func:`_pole_pair` for arrays: shape (*D.shape, 2)."""
    poles = np.empty((*D.shape, 2), dtype=complex)
    poles[..., 0] = poles[..., 1] = -D
    poles.imag[..., 0] = np.where(under, root, 0.0)
    poles.imag[..., 1] = -poles.imag[..., 0]
    if not np.all(under):                     # real pair: fast = −(D + root), slow = W/fast
        over = ~under
        fast = -(D + root)[over]
        poles.real[..., 1][over] = fast
        poles.real[..., 0][over] = W[over] / fast
    return poles


def _zeta_ratios(z: float, beta: float, R3: float, R3_minus_z: float) -> tuple[float, float]:
    """R₂ = ζR₂/ζ and κ₂ = (ζR₂ − ζ)/ζ (3·3); at ζ = 0 (c = 0) unbounded once b/a > 0."""
    if z > 0:
        return R3 / z, R3_minus_z / z
    return (math.inf, math.inf) if beta > 0 else (1.0, 0.0)


def _zeta_ratio_arrays(z, beta, R3, R3_minus_z) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_zeta_ratios` for arrays."""
    R2 = np.where(beta > 0, np.inf, 1.0)
    kappa2 = np.where(beta > 0, np.inf, 0.0)
    damped = z > 0
    with np.errstate(over="ignore"):                             # tiny ζ: κ₂ → inf, rightly
        np.divide(R3, z, out=R2, where=damped)
        np.divide(R3_minus_z, z, out=kappa2, where=damped)
    return R2, kappa2


def _matrix(q, v, w) -> np.ndarray:
    """[[q, v], [v, w]] with the shape of q (and two trailing axes)."""
    P = np.empty((*np.shape(q), 2, 2))
    P[..., 0, 0], P[..., 0, 1], P[..., 1, 0], P[..., 1, 1] = q, v, v, w
    return P


class _Ops(NamedTuple):
    """The arithmetic of one evaluation path of the closed form.

    The formulas are written once (:func:`_companion_loop`, :func:`_paper`); ``_FLOATS``
    evaluates them in Python floats (one b/a: no array overhead, ``math.hypot``),
    ``_ARRAYS`` in numpy arrays (a sweep). Each path's results are what they were when the
    two were written out separately, bit for bit.
    """

    sqrt: Callable
    hypot: Callable
    abs: Callable
    max0: Callable        # max(x, 0)
    div0: Callable        # num/den, 0 where den = 0
    poles: Callable       # (D, root, under, W) → λ₁, λ₂
    zeta_ratios: Callable
    matrix: Callable
    out: Callable         # a result field


_FLOATS = _Ops(math.sqrt, math.hypot, abs, lambda x: max(x, 0.0), _div0, _pole_pair,
               _zeta_ratios, lambda q, v, w: np.array([[q, v], [v, w]]), np.float64)
_ARRAYS = _Ops(np.sqrt, np.hypot, np.abs, lambda x: np.maximum(x, 0.0), _safe_div,
               _pole_pairs, _zeta_ratio_arrays, _matrix, lambda x: x[()])


class _Companion(NamedTuple):
    """The closed loop s² + Vs + W of a companion-form CARE, V = 2ωR₃, W = ω²·Wn."""

    R3: object            # V/(2ω); ζR₂ of (2·20) for the paper's cost [-]
    R3_minus_z: object    # (V − a₁)/(2ω); ζR₂ − ζ for the paper's cost [-]
    Wn: object            # W/ω² [-]
    k1: object            # m(W − ω²) (3·2) [N/m]
    k2: object            # m(V − 2ζω) (3·2) [N·s/m]
    disc: object          # (4W − V²)·sf/(4ω²); R₁ − (ζR₂)² (3·10) for the paper's [-]
    poles: object         # (3·6) [rad/s]
    omega_q: object       # √W (3·8) [rad/s]
    f_q: object           # [Hz]
    zeta_q: object        # V/(2√W) (3·9) [-]
    f_dq: object          # (3·10) [Hz]


def _companion_loop(ops: _Ops, m: float, om: float, f_n: float, z, R1, R1p, kap, dW,
                    zz_beta, zz_R1, sf) -> _Companion:
    """Solve the closed loop of the CARE for Ā = [[0, 1], [−ω²/sf, −2ζω/sf]], B = (0, 1/m)ᵀ.

    The kernel that :func:`regulate` (sf = 1, R₁' = R₁, κ' = ΔW = κ₁: the paper's cost,
    (3·2)–(3·10)) and :func:`suspdash.lq_regulate` (its Notes) share. Inputs, all
    rationalised by the caller: R₁ = √(1+β), R₁' = √(1 + β + ε), κ' = R₁' − 1,
    ΔW = W/ω² − 1, ``zz_beta`` = ζ²((1+β)/sf² − 1)·sf, ``zz_R1`` = ζ²R₁²/sf. Then
    V = 2ωR₃ with R₃ = hypot(ζR₁/sf, √(κ'/(2sf))) (no ζ² underflow) and W = ω²R₁'/sf.
    """
    R3 = ops.hypot(z * R1 / sf, ops.sqrt(0.5 * kap / sf))       # ζR₂ (2·20), V/(2ω)
    R3_minus_z = ops.div0((zz_beta + 0.5 * kap) / sf, R3 + z)   # ζR₂ − ζ, (V − a₁)/(2ω)
    k1 = m * om * om * dW                                        # (3·2), m(W − a₀)
    k2 = 2.0 * m * om * R3_minus_z                               # (3·2), m(V − a₁)
    # (3·6): λ = ω(−R₃ ± √(−disc/sf)); the sign of the discriminant picks the regime
    disc = 0.5 * (R1p + 1.0) - zz_R1                             # R₁ − (ζR₂)² (3·10)
    Wn = R1p / sf                                                # W/ω²
    root = om * ops.sqrt(ops.abs(disc) / sf)
    D = om * R3
    poles = ops.poles(D, root, disc > 0, om * om * R1p / sf)
    sqrtW = ops.sqrt(Wn)
    return _Companion(
        R3=R3, R3_minus_z=R3_minus_z, Wn=Wn, k1=k1, k2=k2, disc=disc, poles=poles,
        omega_q=om * sqrtW, f_q=f_n * sqrtW,                     # (3·8)
        zeta_q=R3 / sqrtW,                                       # (3·9)
        f_dq=f_n * ops.sqrt(ops.max0(disc) / sf),                # (3·10)
    )


def _F(ops: _Ops, kappa1, R1, R3, z):
    """F(ζ) of (2·13), 4R₁(ζR₂−ζR₁)(ζR₂−ζ) − κ₁², in a form with no subtraction.

    Substituting ζR₂ − ζR₁ = (κ₁/2)/(R₃ + ζR₁) and ζR₂ − ζ = (ζ²β + κ₁/2)/(R₃ + ζ)
    and clearing the common κ₁² gives
    F = κ₁²(R₁+1)(ζ²(R₁+1)/2 + ¼) / ((ζ²R₁ + ½ + ζR₃)(R₃ + ζR₁)(R₃ + ζ)).
    At b/a = 0 with ζ = 0 the denominator vanishes with P = 0: F = 0.
    """
    zz = z * z
    num = kappa1 * kappa1 * (R1 + 1.0) * (0.5 * zz * (R1 + 1.0) + 0.25)
    den = (zz * R1 + 0.5 + z * R3) * (R3 + z * R1) * (R3 + z)
    return ops.div0(num, den)


def _paper(ops: _Ops, m: float, om: float, f_n: float, z, beta, a: float) -> dict:
    """Return the fields of :class:`RegulatorResult` but ``suspension``, ``ba`` and ``a``.

    The paper's closed form (2·7)–(3·10) in the arithmetic ``ops``; ``z`` (ζ) and ``beta``
    (β = b/(am²)) are floats, or arrays of one shape.
    """
    R1 = ops.sqrt(1.0 + beta)
    kappa1 = beta / (1.0 + R1)                                   # R₁ − 1 (3·3)
    zz = z * z
    cl = _companion_loop(ops, m, om, f_n, z, R1, R1, kappa1, kappa1, zz * beta,
                         zz * R1 * R1, 1.0)
    R3 = cl.R3
    R3_minus_zR1 = ops.div0(0.5 * kappa1, R3 + z * R1)           # ζR₂ − ζR₁
    R2, kappa2 = ops.zeta_ratios(z, beta, R3, cl.R3_minus_z)     # (3·3)
    v = a * m * cl.k1                                            # (2·7)
    w = a * m * cl.k2                                            # (2·8)
    q = 2.0 * a * m * m * om**3 * R1 * R3_minus_zR1              # (2·9)
    out = ops.out
    return dict(
        P=ops.matrix(q, v, w), q=out(q), v=out(v), w=out(w), R1=out(R1), R2=out(R2),
        zeta_R2=out(R3), k1=out(cl.k1), k2=out(cl.k2), kappa1=out(kappa1),
        kappa2=out(kappa2), poles=cl.poles, omega_q=out(cl.omega_q), f_q=out(cl.f_q),
        zeta_q=out(cl.zeta_q), f_dq=out(cl.f_dq), F=out(_F(ops, kappa1, R1, R3, z)),
    )


def regulate(s: Suspension, ba, a: float = 1.0) -> RegulatorResult:
    r"""Optimal regulator for weight ratio ``ba`` = b/a (closed form, 2·7–3·10).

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

    .. math:: R_1 = \sqrt{1+\beta}, \quad
              R_2 = \sqrt{R_1^2 + \frac{R_1-1}{2\zeta^2}}

    (2·10 as derived; the print misplaces the radical, see docs/errata.md).
    Differences that cancel are evaluated in rationalised form, e.g.
    κ₁ = β/(R₁+1) and ζR₂ − ζ = (ζ²β + κ₁/2)/(ζR₂ + ζ), so that small b/a and
    ζ = 0 (2·14) are exact. Poles of an overdamped loop are computed as
    λ_fast = −ω(ζR₂ + √((ζR₂)² − R₁)), λ_slow = ω²R₁/λ_fast (no cancellation).
    """
    check_suspension(s)
    ba_arr = check_array(ba, "ba", "kg²", lower=0)
    a = check_scalar(a, "a", "1/(N²·s)", lower=0, strict=True)
    m = s.m
    if ba_arr.ndim == 0:                         # one b/a: Python floats, no array overhead
        ba = float(ba_arr)
        fields = _paper(_FLOATS, m, s.omega, s.f_n, s.zeta, ba / (m * m), a)
        return RegulatorResult(suspension=s, ba=np.float64(ba), a=a, **fields)
    fields = _closed_form(m, s.omega, s.f_n, np.float64(s.zeta), ba_arr / (m * m), a)
    return RegulatorResult(suspension=s, ba=ba_arr[()], a=a, **fields)


def _closed_form(m: float, om: float, f_n: float, z, beta, a: float) -> dict:
    """Evaluate the vectorised body of :func:`regulate` and :func:`regulate_zeta`.

    ``z`` (ζ) and ``beta`` (β = b/(am²)) broadcast against each other (one of
    them a scalar, the other a 1-D array): the fields of
    :class:`RegulatorResult` but ``suspension``, ``ba`` and ``a``, as arrays of
    the broadcast shape (0-d values for a 0-d shape).
    """
    z, beta = np.broadcast_arrays(np.asarray(z, dtype=float), np.asarray(beta, dtype=float))
    return _paper(_ARRAYS, m, om, f_n, z, beta, a)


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


def _regulate_one(s: Suspension, ba) -> RegulatorResult:
    """:func:`regulate` for a single b/a; ParameterError for an array."""
    reg = regulate(s, ba)
    if reg.poles.ndim != 1:
        raise ParameterError("ba", "kg²", "a single finite number >= 0", ba)
    return reg


def riccati_F(s: Suspension, ba) -> np.ndarray:
    """F(ζ) = |P|/(am²ω²)² of (2·13); positive for b/a > 0 (2·23) [unitless].

    The print's ``qω − v²`` is ``qw − v²`` (docs/errata.md).
    """
    return regulate(s, ba).F


def critical_ba(s: Suspension) -> float:
    """Return the b/a beyond which the closed-loop poles are real (3·7) [kg²].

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

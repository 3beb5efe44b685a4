"""The Equations panel: the closed form (2·6)–(4·4) with the current numbers, and the errata.

One content, two renderings: :func:`equations_markdown` gives TeX inside Markdown for
``dcc.Markdown(..., mathjax=True)``; :func:`equations_text` gives plain Unicode for the
offline HTML report, where MathJax is not available. Both fill the same templates from
one table of numbers (:func:`_numbers`), which takes every value from the core results
of :class:`.results.EquationResults` (:func:`suspdash.regulate` and
:func:`suspdash.critical_ba`, or the paper's definitions applied to their fields) and
formats it with :func:`.format.fmt`.

Each erratum of docs/errata.md is shown next to the equation it corrects: the printed
form, the correct form and a short reason (:data:`ERRATA`, keyed by the table's first
column). Words are in :data:`suspdash.ui.i18n.TEXT` (keys ``eq_…``; the sections and notes
below name them without the prefix); the symbols are the same in both languages.

Markdown notes: dcc.Markdown parses ``$...$`` and ``$$...$$`` with remark-math, which
keeps the TeX raw (no emphasis inside), so display math is written as a ``$$`` fence on
its own line. Prose around it is escaped, so an ``f_q`` or ``*`` in a title stays literal.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

from .format import fmt
from .i18n import tr
from .results import Bundle, EquationResults

__all__ = ["ERRATA", "equations_markdown", "equations_text", "errata_lines"]


# ------------------------------------------------------------------------------ errata

@dataclass(frozen=True)
class Erratum:
    """One row of docs/errata.md: the printed and the correct form, and why."""

    label: str                 #: where: an i18n key
    printed_tex: str
    correct_tex: str
    printed_text: str
    correct_text: str
    why: str                   #: one short reason: an i18n key


#: The rows of docs/errata.md's table, keyed by its first column.
ERRATA: dict[str, Erratum] = {
    "(2·8), (2·10)": Erratum(
        "eq_err_R2_label",
        r"R_2 = \sqrt{1 + \frac{b}{am^2} + \frac{1}{2\zeta^2}}"
        r"\left(\sqrt{1 + \frac{b}{am^2}} - 1\right)",
        r"R_2 = \sqrt{1 + \frac{b}{am^2} + \frac{1}{2\zeta^2}"
        r"\left(\sqrt{1 + \frac{b}{am^2}} - 1\right)} = \sqrt{R_1^2 + \frac{R_1 - 1}{2\zeta^2}}",
        "R₂ = √(1 + b/(am²) + 1/(2ζ²))·(√(1 + b/(am²)) − 1)",
        "R₂ = √(1 + b/(am²) + (√(1 + b/(am²)) − 1)/(2ζ²)) = √(R₁² + (R₁ − 1)/(2ζ²))",
        "eq_err_R2_why"),
    "(2·9), expanded form": Erratum(
        "eq_err_q_label",
        r"q = 2am^2\zeta\omega^3\sqrt{1 + \tfrac{b}{am^2}}\left(\sqrt{1 + \tfrac{b}{am^2}"
        r" + \tfrac{1}{2\zeta^2}}\left(\sqrt{1 + \tfrac{b}{am^2}} - 1\right)"
        r" - \sqrt{1 + \tfrac{b}{am^2}}\right)",
        r"q = 2am^2\zeta\omega^3\sqrt{1 + \tfrac{b}{am^2}}\left(\sqrt{1 + \tfrac{b}{am^2}"
        r" + \tfrac{1}{2\zeta^2}\left(\sqrt{1 + \tfrac{b}{am^2}} - 1\right)}"
        r" - \sqrt{1 + \tfrac{b}{am^2}}\right) = 2am^2\zeta\omega^3 R_1(R_2 - R_1)",
        "q = 2am²ζω³√(1 + b/(am²))·(√(1 + b/(am²) + 1/(2ζ²))·(√(1 + b/(am²)) − 1)"
        " − √(1 + b/(am²)))",
        "q = 2am²ζω³√(1 + b/(am²))·(√(1 + b/(am²) + (√(1 + b/(am²)) − 1)/(2ζ²))"
        " − √(1 + b/(am²))) = 2am²ζω³R₁(R₂ − R₁)",
        "eq_err_q_why"),
    "(3·2), symbol list": Erratum(
        "eq_err_k2_label",
        r"k_1\ [\mathrm{N\,s/m}]",
        r"k_2\ [\mathrm{N\,s/m}]",
        "k₁ [N·s/m]",
        "k₂ [N·s/m]",
        "eq_err_k2_why"),
    "(2·13)": Erratum(
        "eq_err_F_label",
        r"F = \frac{q\omega - v^2}{(am^2\omega^2)^2}",
        r"F = \frac{qw - v^2}{(am^2\omega^2)^2} = \frac{\lvert P\rvert}{(am^2\omega^2)^2}",
        "F = (qω − v²)/(am²ω²)²",
        "F = (qw − v²)/(am²ω²)² = |P|/(am²ω²)²",
        "eq_err_F_why"),
    "(3·5)": Erratum(
        "eq_err_Aq_label",
        r"A_q = \begin{pmatrix} -\omega^2 - \frac{0}{am^2} & -2\zeta\omega - \frac{1}{am^2}"
        r"\end{pmatrix}",
        r"A_q = \begin{pmatrix} 0 & 1 \\ -\omega^2 - \frac{v}{am^2} & "
        r"-2\zeta\omega - \frac{w}{am^2} \end{pmatrix}",
        "A_q = (−ω² − 0/(am²), −2ζω − 1/(am²))",
        "A_q = [[0, 1], [−ω² − v/(am²), −2ζω − w/(am²)]]",
        "eq_err_Aq_why"),
    "(3·9), last form": Erratum(
        "eq_err_zq_label",
        r"\zeta_q = \sqrt{1 + \kappa_1 + \frac{1}{2\zeta^2}\left(1 - \frac{1}{\kappa_1}"
        r"\right)}\,\zeta",
        r"\zeta_q = \sqrt{1 + \kappa_1 + \frac{1}{2\zeta^2}\left(1 - \frac{1}{1 + \kappa_1}"
        r"\right)}\,\zeta",
        "ζ_q = √(1 + κ₁ + (1/(2ζ²))(1 − 1/κ₁))·ζ",
        "ζ_q = √(1 + κ₁ + (1/(2ζ²))(1 − 1/(1 + κ₁)))·ζ",
        "eq_err_zq_why"),
    "(3·13), last form": Erratum(
        "eq_err_fdq0_label",
        r"f_{dq} = \sqrt{\frac{\kappa_1}{2}}\,f_n",
        r"f_{dq} = \sqrt{\frac{1 + R_1}{2}}\,f_n = \sqrt{1 + \frac{\kappa_1}{2}}\,f_n",
        "f_dq = √(κ₁/2)·f_n",
        "f_dq = √((1 + R₁)/2)·f_n = √(1 + κ₁/2)·f_n",
        "eq_err_fdq0_why"),
    "(3·14)": Erratum(
        "eq_err_limit_label",
        r"\frac{\kappa_2}{\zeta_q} = \sqrt{\frac{R_1}{\zeta}}\left(1 - \frac{1}{R_2}\right)",
        r"\frac{\kappa_2}{\zeta_q} = \frac{\sqrt{R_1}}{\zeta}\left(1 - \frac{1}{R_2}\right)",
        "κ₂/ζ_q = √(R₁/ζ)·(1 − 1/R₂)",
        "κ₂/ζ_q = (√R₁/ζ)·(1 − 1/R₂)",
        "eq_err_limit_why"),
    "(4·1), 2nd row": Erratum(
        "eq_err_X2_label",
        r"X_2(s) = \cdots\frac{s}{s + (\pi/\tau)^2}\left(1 + e^{-\tau s}\right)",
        r"X_2(s) = \cdots\frac{s}{s^2 + (\pi/\tau)^2}\left(1 + e^{-\tau s}\right)",
        "X₂(s) = …·s/(s + (π/τ)²)·(1 + exp(−τs))",
        "X₂(s) = …·s/(s² + (π/τ)²)·(1 + exp(−τs))",
        "eq_err_X2_why"),
    "(4·2), J": Erratum(
        "eq_err_J_label",
        r"J = \sqrt{-\left(\zeta\omega + \frac{w}{2am^2}\right)^2 + \omega^2 + \frac{v}{2am^2}}",
        r"J = \sqrt{-\left(\zeta\omega + \frac{w}{2am^2}\right)^2 + \omega^2 + \frac{v}{am^2}}"
        r" = \sqrt{\omega^2 R_1 - D^2}",
        "J = √(−(ζω + w/(2am²))² + ω² + v/(2am²))",
        "J = √(−(ζω + w/(2am²))² + ω² + v/(am²)) = √(ω²R₁ − D²)",
        "eq_err_J_why"),
    "(4·2), K": Erratum(
        "eq_err_K_label",
        r"K = \cdots = \frac{\omega_{dq}^2 - \omega_{in}^2}{2\omega\zeta_q\sqrt{R_1}}",
        r"K = \frac{\omega^2 R_1 - \omega_{in}^2}{2\zeta\omega R_2}"
        r" = \frac{\omega_q^2 - \omega_{in}^2}{2\omega\zeta_q\sqrt{R_1}}",
        "K = … = (ω_dq² − ω_in²)/(2ωζ_q√R₁)",
        "K = (ω²R₁ − ω_in²)/(2ζωR₂) = (ω_q² − ω_in²)/(2ωζ_q√R₁)",
        "eq_err_K_why"),
    "(4·3), 3rd term": Erratum(
        "eq_err_accel_label",
        r"-\frac{\pi/\tau}{K^2 + (\pi/\tau)^2}\left\{e^{-Dt}\cos Jt"
        r" + S e^{-D(t-\tau)}\cos J(t-\tau)\right\}",
        r"-\frac{(\pi/\tau)^2}{K^2 + (\pi/\tau)^2}\left\{e^{-Dt}\cos Jt"
        r" + S e^{-D(t-\tau)}\cos J(t-\tau)\right\}",
        "−((π/τ)/(K² + (π/τ)²))·{exp(−Dt)·cos Jt + S·exp(−D(t − τ))·cos J(t − τ)}",
        "−((π/τ)²/(K² + (π/τ)²))·{exp(−Dt)·cos Jt + S·exp(−D(t − τ))·cos J(t − τ)}",
        "eq_err_accel_why"),
}


# ------------------------------------------------------------------------------ numbers

_SUPERSCRIPT = str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")


def _tex_number(text: str) -> str:
    """fmt's Unicode number as TeX: 1.234×10⁵ → 1.234\\times10^{5}, − → -, ∞ → \\infty."""
    mant, sep, exp = text.partition("×10")
    out = mant + (r"\times10^{" + exp.translate(_SUPERSCRIPT) + "}" if sep else "")
    return out.replace("−", "-").replace("∞", r"\infty")


@dataclass(frozen=True)
class _Numbers:
    """Every number the panel prints, and the cases that choose its lines."""

    values: dict[str, float]
    zeta0: bool           # ζ = 0: R₂, κ₂ unbounded (c = 0)
    off: bool             # b/a = 0: regulator off
    regime: str           # "under", "critical" or "over": the sign of R₁ − (ζR₂)² (3·6)
    critical: str         # "finite", "never" (ζ = 0) or "zero" (ζ >= 1) (3·7)
    D0: bool              # D = 0: K of (4·2) unbounded

    def text(self) -> dict[str, str]:
        return {k: fmt(v) for k, v in self.values.items()}

    def tex(self) -> dict[str, str]:
        return {k: _tex_number(fmt(v)) for k, v in self.values.items()}


def _numbers(e: EquationResults) -> _Numbers:
    """The one table of numbers behind both renderings, from regulate and critical_ba.

    Parameters
    ----------
    e : EquationResults
        The core results of one state: zeta [-], m [kg], f_n [Hz], ba = b/a [kg²]
        (0 = regulator off), f_in [Hz], Z [N].
    """
    s, p = e.s, e.params
    f_in, Z, ba = p.f_in, p.Z, p.ba
    r, r0, crit = e.reg, e.undamped, e.crit                        # r0: (3·12)–(3·13)
    m, om, z = s.m, s.omega, s.zeta
    R1, zR2, kappa1 = float(r.R1), float(r.zeta_R2), float(r.kappa1)
    disc, regime = float(r.discriminant), r.regime                  # (3·6), (3·10)
    lam1, lam2 = complex(r.poles[0]), complex(r.poles[1])
    D, wq2 = r.loop.D, r.loop.wq2                                   # ζωR₂ (4·2), ω²R₁ (3·4)
    Om = 2.0 * math.pi * f_in                                       # Ω = π/τ
    v = {
        "zeta": z, "m": m, "f_n": s.f_n, "ba": ba, "f_in": f_in, "Z": Z,
        "omega": om, "beta": ba / (m * m),                          # β = b/(am²), as regulate
        "R1": R1, "R2": float(r.R2), "zR2": zR2, "kappa1": kappa1, "kappa2": float(r.kappa2),
        # ζ(R₂ − R₁) = (κ₁/2)/(ζR₂ + ζR₁): regulate's cancellation-free form (2·9)
        "zR2mR1": 0.5 * kappa1 / (zR2 + z * R1) if zR2 + z * R1 > 0 else 0.0,
        "v": float(r.v), "w": float(r.w), "q": float(r.q), "F": float(r.F),
        "detP": float(r.F) * (r.a * m * m * om * om) ** 2,          # |P| = F·(am²ω²)² (2·13)
        "k1": float(r.k1), "k2": float(r.k2), "k": s.k, "c": s.c,
        "wq2": wq2, "twoD": 2.0 * D, "disc": disc, "mdisc": -disc,
        "m_wq2": -wq2, "m_twoD": -2.0 * D, "m_zR2": -zR2,           # printed as 0, never −0
        "lam_re": lam1.real, "lam_im": abs(lam1.imag), "lam1": lam1.real, "lam2": lam2.real,
        "ba_c": crit, "f_q": float(r.f_q), "omega_q": float(r.omega_q),
        "zeta_q": float(r.zeta_q), "f_dq": float(r.f_dq),
        "zq0": float(r0.zeta_q), "fdq0": float(r0.f_dq),
        "tau": 0.5 / f_in, "Om": Om, "pref": Z * Om / m, "D": D,
        "J": om * math.sqrt(max(disc, 0.0)), "mu": om * math.sqrt(max(-disc, 0.0)),
    }
    v["R2mR1"] = v["zR2mR1"] / z if z > 0 else 0.0
    if (rc := e.at_critical) is not None:                          # R₁ at the critical b/a
        v["R1c"], v["kappa1c"] = float(rc.R1), float(rc.kappa1)
    if z > 0:
        v["k2zq"] = v["kappa2"] / v["zeta_q"]                       # (3·14)
    if D > 0:
        K = (wq2 - Om * Om) / (2.0 * D)                             # (4·2)
        g = K * K + Om * Om
        v.update(K=K, pref2=Z * Om / (2.0 * D * m), c13=Om * Om / g, c2=Om * K / g)
    return _Numbers(values=v, zeta0=z == 0, off=ba == 0, regime=regime,
                    critical="never" if crit == math.inf else "zero" if crit == 0 else "finite",
                    D0=D == 0)


# ------------------------------------------------------------------------------ content

@dataclass(frozen=True)
class _Line:
    """One equation as TeX and as Unicode, with %(name)s placeholders for the numbers."""

    tex: str
    text: str
    tag: str = ""              #: the paper's equation number, e.g. "2·10"
    note: str | None = None    #: an i18n key without "eq_", shown after the equation


@dataclass(frozen=True)
class _Section:
    key: str
    title: str                 #: an i18n key without "eq_"
    symbolic: list[_Line]
    substituted: list[_Line]
    errata: tuple[str, ...] = field(default=())


_RAD_S, _HZ, _PER_S, _PER_S2 = (r"\ \mathrm{rad/s}", r"\ \mathrm{Hz}", r"\ \mathrm{s^{-1}}",
                                r"\ \mathrm{s^{-2}}")


def _sections(n: _Numbers) -> list[_Section]:
    """The panel's content, in the paper's order; the case flags of ``n`` pick the lines."""
    z0, off = n.zeta0, n.off
    out = []

    given = _Line(
        r"\zeta = %(zeta)s,\quad m = %(m)s\ \mathrm{kg},\quad f_n = %(f_n)s" + _HZ
        + r",\quad b/a = %(ba)s\ \mathrm{kg^2},\quad f_{in} = %(f_in)s" + _HZ
        + r",\quad Z = %(Z)s\ \mathrm{N}",
        "ζ = %(zeta)s, m = %(m)s kg, f_n = %(f_n)s Hz, b/a = %(ba)s kg², f_in = %(f_in)s Hz, "
        "Z = %(Z)s N")
    out.append(_Section("given", "t_given", [
        _Line(r"\omega = 2\pi f_n", "ω = 2π·f_n"),
        _Line(r"\beta = \frac{b}{am^2} = \frac{b/a}{m^2}", "β = b/(am²) = (b/a)/m²"),
    ], [
        given,
        _Line(r"\omega = 2\pi\cdot %(f_n)s = %(omega)s" + _RAD_S,
              "ω = 2π·%(f_n)s = %(omega)s rad/s"),
        _Line(r"\beta = \frac{%(ba)s}{%(m)s^2} = %(beta)s", "β = %(ba)s/%(m)s² = %(beta)s",
              note="n_off" if off else None),
    ]))

    # (2·10), (2·14), (2·20)
    sym = [
        _Line(r"R_1 = \sqrt{1 + \beta}", "R₁ = √(1 + β)", "2·10"),
        _Line(r"R_2 = \sqrt{R_1^2 + \frac{R_1 - 1}{2\zeta^2}}", "R₂ = √(R₁² + (R₁ − 1)/(2ζ²))",
              "2·10"),
        _Line(r"R_3 = \zeta R_2 = \sqrt{\zeta^2 R_1^2 + \frac{R_1 - 1}{2}}",
              "R₃ = ζR₂ = √(ζ²R₁² + (R₁ − 1)/2)", "2·20"),
    ]
    sub = [
        _Line(r"R_1 = \sqrt{1 + %(beta)s} = %(R1)s", "R₁ = √(1 + %(beta)s) = %(R1)s"),
        _Line(r"R_1 - 1 = \frac{\beta}{R_1 + 1} = \frac{%(beta)s}{%(R1)s + 1} = %(kappa1)s",
              "R₁ − 1 = β/(R₁ + 1) = %(beta)s/(%(R1)s + 1) = %(kappa1)s"),
    ]
    sym.append(_Line(r"\zeta R_2\big|_{\zeta=0} = \sqrt{\frac{R_1 - 1}{2}}",
                     "ζR₂|ζ=0 = √((R₁ − 1)/2)", "2·14"))
    if z0:
        sub += [
            _Line(r"R_2 = %(R2)s", "R₂ = %(R2)s", note=None if off else "n_R2_inf"),
            _Line(r"R_3 = \zeta R_2\big|_{\zeta=0} = \sqrt{\frac{%(kappa1)s}{2}} = %(zR2)s",
                  "R₃ = ζR₂|ζ=0 = √(%(kappa1)s/2) = %(zR2)s"),
        ]
    else:
        sub += [
            _Line(r"R_2 = \sqrt{%(R1)s^2 + \frac{%(kappa1)s}{2\cdot %(zeta)s^2}} = %(R2)s",
                  "R₂ = √(%(R1)s² + %(kappa1)s/(2·%(zeta)s²)) = %(R2)s"),
            _Line(r"R_2 - 1 = %(kappa2)s,\quad R_2 - R_1 = %(R2mR1)s",
                  "R₂ − 1 = %(kappa2)s, R₂ − R₁ = %(R2mR1)s"),
            _Line(r"R_3 = \sqrt{%(zeta)s^2\cdot %(R1)s^2 + \frac{%(kappa1)s}{2}} = %(zR2)s",
                  "R₃ = √(%(zeta)s²·%(R1)s² + %(kappa1)s/2) = %(zR2)s"),
        ]
    out.append(_Section("R", "t_R", sym, sub, ("(2·8), (2·10)",)))

    # (2·6)–(2·9) with a = 1
    sub = [_Line(r"v = 1\cdot %(m)s^2\cdot %(omega)s^2\cdot %(kappa1)s = %(v)s",
                 "v = 1·%(m)s²·%(omega)s²·%(kappa1)s = %(v)s")]
    if z0:
        sub += [
            _Line(r"w = 2\cdot 1\cdot %(m)s^2\cdot %(omega)s\cdot %(zR2)s = %(w)s",
                  "w = 2·1·%(m)s²·%(omega)s·%(zR2)s = %(w)s", note="n_zeta0_P"),
            _Line(r"q = 2\cdot 1\cdot %(m)s^2\cdot %(omega)s^3\cdot %(R1)s\cdot %(zR2)s = %(q)s",
                  "q = 2·1·%(m)s²·%(omega)s³·%(R1)s·%(zR2)s = %(q)s"),
        ]
    else:
        sub += [
            _Line(r"w = 2\cdot 1\cdot %(m)s^2\cdot %(zeta)s\cdot %(omega)s\cdot %(kappa2)s"
                  r" = %(w)s",
                  "w = 2·1·%(m)s²·%(zeta)s·%(omega)s·%(kappa2)s = %(w)s"),
            _Line(r"q = 2\cdot 1\cdot %(m)s^2\cdot %(zeta)s\cdot %(omega)s^3\cdot %(R1)s"
                  r"\cdot %(R2mR1)s = %(q)s",
                  "q = 2·1·%(m)s²·%(zeta)s·%(omega)s³·%(R1)s·%(R2mR1)s = %(q)s"),
        ]
    sub.append(_Line(r"P = \begin{pmatrix} %(q)s & %(v)s \\ %(v)s & %(w)s \end{pmatrix}",
                     "P = [[%(q)s, %(v)s], [%(v)s, %(w)s]]"))
    out.append(_Section("P", "t_P", [
        _Line(r"P = \begin{pmatrix} q & v \\ v & w \end{pmatrix}", "P = [[q, v], [v, w]]",
              "2·6"),
        _Line(r"v = am^2\omega^2(R_1 - 1)", "v = am²ω²(R₁ − 1)", "2·7"),
        _Line(r"w = 2am^2\zeta\omega(R_2 - 1)", "w = 2am²ζω(R₂ − 1)", "2·8"),
        _Line(r"q = 2am^2\zeta\omega^3 R_1(R_2 - R_1)", "q = 2am²ζω³R₁(R₂ − R₁)", "2·9"),
    ], sub, ("(2·9), expanded form",)))

    # (2·13), (2·23)
    out.append(_Section("det", "t_det", [
        _Line(r"F(\zeta) = \frac{\lvert P\rvert}{(am^2\omega^2)^2} = \frac{qw - v^2}"
              r"{(am^2\omega^2)^2} = 4\zeta^2 R_1(R_2 - R_1)(R_2 - 1) - (R_1 - 1)^2",
              "F(ζ) = |P|/(am²ω²)² = (qw − v²)/(am²ω²)² = 4ζ²R₁(R₂ − R₁)(R₂ − 1) − (R₁ − 1)²",
              "2·13"),
    ], [
        _Line(r"F = %(F)s", "F = %(F)s", note="n_F0" if z0 else None),
        _Line(r"\lvert P\rvert = F\,(am^2\omega^2)^2 = %(F)s\cdot(1\cdot %(m)s^2\cdot"
              r" %(omega)s^2)^2 = %(detP)s",
              "|P| = F·(am²ω²)² = %(F)s·(1·%(m)s²·%(omega)s²)² = %(detP)s",
              note="n_P_zero" if off else "n_posdef"),
    ], ("(2·13)",)))

    # (3·1)–(3·2)
    out.append(_Section("gains", "t_gains", [
        _Line(r"U_0 = -R^{-1}B^T P x = -\left(\frac{v}{am}, \frac{w}{am}\right)x"
              r" = -k_1 x_1 - k_2 x_2", "U₀ = −R⁻¹BᵀPx = −(v/(am), w/(am))·x = −k₁x₁ − k₂x₂",
              "3·1"),
        _Line(r"k_1 = \frac{v}{am} = m\omega^2(R_1 - 1),\quad"
              r" k_2 = \frac{w}{am} = 2\zeta m\omega(R_2 - 1)",
              "k₁ = v/(am) = mω²(R₁ − 1), k₂ = w/(am) = 2ζmω(R₂ − 1)", "3·2"),
    ], [
        _Line(r"k_1 = \frac{%(v)s}{1\cdot %(m)s} = %(k1)s\ \mathrm{N/m}",
              "k₁ = %(v)s/(1·%(m)s) = %(k1)s N/m"),
        _Line(r"k_2 = \frac{%(w)s}{1\cdot %(m)s} = %(k2)s\ \mathrm{N\,s/m}",
              "k₂ = %(w)s/(1·%(m)s) = %(k2)s N·s/m"),
    ], ("(3·2), symbol list",)))

    # (3·3)
    sub = [
        _Line(r"k = m\omega^2 = %(m)s\cdot %(omega)s^2 = %(k)s\ \mathrm{N/m}",
              "k = mω² = %(m)s·%(omega)s² = %(k)s N/m"),
        _Line(r"\kappa_1 = \frac{k_1}{k} = \frac{%(k1)s}{%(k)s} = %(kappa1)s",
              "κ₁ = k₁/k = %(k1)s/%(k)s = %(kappa1)s"),
        _Line(r"c = 2\zeta m\omega = 2\cdot %(zeta)s\cdot %(m)s\cdot %(omega)s = %(c)s"
              r"\ \mathrm{N\,s/m}", "c = 2ζmω = 2·%(zeta)s·%(m)s·%(omega)s = %(c)s N·s/m"),
    ]
    if z0:
        sub.append(_Line(r"\kappa_2 = %(kappa2)s", "κ₂ = %(kappa2)s",
                         note=None if off else "n_kappa2_inf"))
    else:
        sub.append(_Line(r"\kappa_2 = \frac{k_2}{c} = \frac{%(k2)s}{%(c)s} = %(kappa2)s",
                         "κ₂ = k₂/c = %(k2)s/%(c)s = %(kappa2)s"))
    out.append(_Section("kappa", "t_kappa", [
        _Line(r"\kappa_1 = \frac{k_1}{k} = R_1 - 1,\quad \kappa_2 = \frac{k_2}{c} = R_2 - 1",
              "κ₁ = k₁/k = R₁ − 1, κ₂ = k₂/c = R₂ − 1", "3·3"),
    ], sub))

    # (3·4)–(3·5)
    out.append(_Section("Aq", "t_Aq", [
        _Line(r"\omega^2 + \frac{v}{am^2} = \omega^2 R_1,\quad"
              r" 2\zeta\omega + \frac{w}{am^2} = 2\zeta\omega R_2",
              "ω² + v/(am²) = ω²R₁, 2ζω + w/(am²) = 2ζωR₂", "3·4"),
        _Line(r"A_q = A - BR^{-1}B^T P = \begin{pmatrix} 0 & 1 \\ -\omega^2 - \frac{v}{am^2} & "
              r"-2\zeta\omega - \frac{w}{am^2} \end{pmatrix} = \begin{pmatrix} 0 & 1 \\ "
              r"-\omega^2 R_1 & -2\zeta\omega R_2 \end{pmatrix}",
              "A_q = A − BR⁻¹BᵀP = [[0, 1], [−ω² − v/(am²), −2ζω − w/(am²)]] "
              "= [[0, 1], [−ω²R₁, −2ζωR₂]]", "3·5"),
    ], [
        _Line(r"\omega^2 R_1 = %(omega)s^2\cdot %(R1)s = %(wq2)s" + _PER_S2,
              "ω²R₁ = %(omega)s²·%(R1)s = %(wq2)s 1/s²"),
        _Line(r"2\zeta\omega R_2 = 2\omega\cdot\zeta R_2 = 2\cdot %(omega)s\cdot %(zR2)s"
              r" = %(twoD)s" + _PER_S, "2ζωR₂ = 2ω·ζR₂ = 2·%(omega)s·%(zR2)s = %(twoD)s 1/s"),
        _Line(r"A_q = \begin{pmatrix} 0 & 1 \\ %(m_wq2)s & %(m_twoD)s \end{pmatrix}",
              "A_q = [[0, 1], [%(m_wq2)s, %(m_twoD)s]]"),
    ], ("(3·5)",)))

    return out + _loop_sections(n)


def _loop_sections(n: _Numbers) -> list[_Section]:
    """The closed loop's sections, (3·6)–(4·4)."""
    z0 = n.zeta0
    out = []
    # (3·6)
    if n.regime == "under":
        sub = [
            _Line(r"R_1 - (\zeta R_2)^2 = \frac{1 + R_1}{2} - \zeta^2 R_1^2 = %(disc)s",
                  "R₁ − (ζR₂)² = (1 + R₁)/2 − ζ²R₁² = %(disc)s"),
            _Line(r"\lambda_{1,2} = %(omega)s\left(%(m_zR2)s \pm i\sqrt{%(disc)s}\right)"
                  r" = %(lam_re)s \pm %(lam_im)s\,i" + _RAD_S,
                  "λ₁,₂ = %(omega)s·(%(m_zR2)s ± i·√(%(disc)s)) = %(lam_re)s ± %(lam_im)si rad/s",
                  note="n_under"),
        ]
    elif n.regime == "critical":
        sub = [_Line(r"\lambda_{1,2} = -%(omega)s\cdot %(zR2)s = %(lam1)s" + _RAD_S,
                     "λ₁,₂ = −%(omega)s·%(zR2)s = %(lam1)s rad/s", note="n_critdamped")]
    else:
        sub = [
            _Line(r"(\zeta R_2)^2 - R_1 = %(mdisc)s", "(ζR₂)² − R₁ = %(mdisc)s"),
            _Line(r"\lambda_2 = %(omega)s\left(-%(zR2)s - \sqrt{%(mdisc)s}\right) = %(lam2)s"
                  + _RAD_S, "λ₂ = %(omega)s·(−%(zR2)s − √(%(mdisc)s)) = %(lam2)s rad/s"),
            _Line(r"\lambda_1 = \frac{\omega^2 R_1}{\lambda_2} = \frac{%(wq2)s}{%(lam2)s}"
                  r" = %(lam1)s" + _RAD_S,
                  "λ₁ = ω²R₁/λ₂ = %(wq2)s/(%(lam2)s) = %(lam1)s rad/s", note="n_over"),
        ]
    out.append(_Section("poles", "t_poles", [
        _Line(r"\lambda_{1,2} = \omega\left\{-\zeta R_2 \pm \sqrt{(\zeta R_2)^2 - R_1}\right\}"
              r" = \omega\left\{-\zeta R_2 \pm i\sqrt{R_1 - (\zeta R_2)^2}\right\}",
              "λ₁,₂ = ω·(−ζR₂ ± √((ζR₂)² − R₁)) = ω·(−ζR₂ ± i·√(R₁ − (ζR₂)²))", "3·6"),
    ], sub))

    # (3·7)
    if n.critical == "finite":
        sub = [
            _Line(r"R_1^* = \frac{1 + \sqrt{1 + 8\cdot %(zeta)s^2}}{4\cdot %(zeta)s^2} = %(R1c)s",
                  "R₁* = (1 + √(1 + 8·%(zeta)s²))/(4·%(zeta)s²) = %(R1c)s"),
            _Line(r"(b/a)^* = \kappa_1^*(\kappa_1^* + 2)\,m^2 = %(kappa1c)s\cdot(%(kappa1c)s + 2)"
                  r"\cdot %(m)s^2 = %(ba_c)s\ \mathrm{kg^2}",
                  "(b/a)* = κ₁*·(κ₁* + 2)·m² = %(kappa1c)s·(%(kappa1c)s + 2)·%(m)s² "
                  "= %(ba_c)s kg²"),
        ]
    else:
        sub = [_Line(r"(b/a)^* = %(ba_c)s", "(b/a)* = %(ba_c)s",
                     note="n_never" if n.critical == "never" else "n_already")]
    out.append(_Section("critical", "t_critical", [
        _Line(r"(\zeta R_2)^2 - R_1 = 0 \;\Rightarrow\; (b/a)^* = \left[\left(\frac{1 + "
              r"\sqrt{1 + 8\zeta^2}}{4\zeta^2}\right)^2 - 1\right]m^2",
              "(ζR₂)² − R₁ = 0 ⇒ (b/a)* = [((1 + √(1 + 8ζ²))/(4ζ²))² − 1]·m²", "3·7"),
        _Line(r"R_1^* = \frac{1 + \sqrt{1 + 8\zeta^2}}{4\zeta^2},\quad \kappa_1^* = R_1^* - 1,"
              r"\quad (b/a)^* = \kappa_1^*(\kappa_1^* + 2)\,m^2",
              "R₁* = (1 + √(1 + 8ζ²))/(4ζ²), κ₁* = R₁* − 1, (b/a)* = κ₁*·(κ₁* + 2)·m²"),
    ], sub))

    # (3·8)
    out.append(_Section("fq", "t_fq", [
        _Line(r"f_q = f_n\sqrt{R_1} = f_n\sqrt{1 + \kappa_1} \;\Leftrightarrow\;"
              r" \omega_q = \omega\sqrt{R_1}", "f_q = f_n·√R₁ = f_n·√(1 + κ₁) ⇔ ω_q = ω·√R₁",
              "3·8"),
    ], [
        _Line(r"f_q = %(f_n)s\cdot\sqrt{%(R1)s} = %(f_q)s" + _HZ,
              "f_q = %(f_n)s·√(%(R1)s) = %(f_q)s Hz"),
        _Line(r"\omega_q = %(omega)s\cdot\sqrt{%(R1)s} = %(omega_q)s" + _RAD_S,
              "ω_q = %(omega)s·√(%(R1)s) = %(omega_q)s rad/s"),
    ]))

    # (3·9)
    out.append(_Section("zq", "t_zq", [
        _Line(r"\zeta_q = \frac{-\mathrm{Re}(\lambda_{1,2})}{\omega_q} = \frac{R_2}{\sqrt{R_1}}"
              r"\zeta = \frac{1 + \kappa_2}{\sqrt{1 + \kappa_1}}\zeta = \sqrt{1 + \kappa_1 + "
              r"\frac{1}{2\zeta^2}\left(1 - \frac{1}{1 + \kappa_1}\right)}\,\zeta",
              "ζ_q = −Re(λ₁,₂)/ω_q = ζR₂/√R₁ = (1 + κ₂)ζ/√(1 + κ₁) "
              "= √(1 + κ₁ + (1/(2ζ²))(1 − 1/(1 + κ₁)))·ζ", "3·9"),
    ], [
        _Line(r"\zeta_q = \frac{\zeta R_2}{\sqrt{R_1}} = \frac{%(zR2)s}{\sqrt{%(R1)s}}"
              r" = %(zeta_q)s", "ζ_q = ζR₂/√R₁ = %(zR2)s/√(%(R1)s) = %(zeta_q)s"),
    ], ("(3·9), last form",)))

    # (3·10)
    if n.regime == "under":
        sub = [_Line(r"f_{dq} = \sqrt{%(disc)s}\cdot %(f_n)s = %(f_dq)s" + _HZ,
                     "f_dq = √(%(disc)s)·%(f_n)s = %(f_dq)s Hz")]
    else:
        sub = [_Line(r"f_{dq} = %(f_dq)s" + _HZ, "f_dq = %(f_dq)s Hz", note="n_no_fdq")]
    out.append(_Section("fdq", "t_fdq", [
        _Line(r"f_{dq} = \sqrt{1 - \zeta_q^2}\,f_q = \sqrt{R_1 - (\zeta R_2)^2}\,f_n"
              r" = \sqrt{\left(\frac{1}{2} - \zeta^2 R_1\right)R_1 + \frac{1}{2}}\,f_n",
              "f_dq = √(1 − ζ_q²)·f_q = √(R₁ − (ζR₂)²)·f_n = √((1/2 − ζ²R₁)R₁ + 1/2)·f_n",
              "3·10"),
    ], sub))

    # (3·12)–(3·13): numbers of regulate at ζ = 0 with the same b/a
    out.append(_Section("undamped", "t_undamped", [
        _Line(r"\zeta_q\big|_{\zeta=0} = \frac{\zeta R_2|_{\zeta=0}}{\sqrt{R_1}}"
              r" = \sqrt{\frac{1}{2}\left(1 - \frac{1}{R_1}\right)}"
              r" = \sqrt{\frac{1}{2}\left(1 - \frac{1}{1 + \kappa_1}\right)}",
              "ζ_q|ζ=0 = (ζR₂|ζ=0)/√R₁ = √((1/2)(1 − 1/R₁)) = √((1/2)(1 − 1/(1 + κ₁)))",
              "3·12"),
        _Line(r"f_{dq}\big|_{\zeta=0} = \sqrt{R_1 - (\zeta R_2|_{\zeta=0})^2}\,f_n"
              r" = \sqrt{\frac{1 + R_1}{2}}\,f_n = \sqrt{1 + \frac{\kappa_1}{2}}\,f_n",
              "f_dq|ζ=0 = √(R₁ − (ζR₂|ζ=0)²)·f_n = √((1 + R₁)/2)·f_n = √(1 + κ₁/2)·f_n",
              "3·13", note="n_undamped"),
    ], [
        _Line(r"\zeta_q\big|_{\zeta=0} = \sqrt{\frac{\kappa_1}{2R_1}}"
              r" = \sqrt{\frac{%(kappa1)s}{2\cdot %(R1)s}} = %(zq0)s",
              "ζ_q|ζ=0 = √(κ₁/(2R₁)) = √(%(kappa1)s/(2·%(R1)s)) = %(zq0)s"),
        _Line(r"f_{dq}\big|_{\zeta=0} = \sqrt{\frac{1 + %(R1)s}{2}}\cdot %(f_n)s = %(fdq0)s"
              + _HZ, "f_dq|ζ=0 = √((1 + %(R1)s)/2)·%(f_n)s = %(fdq0)s Hz"),
    ], ("(3·13), last form",)))

    # (3·14)
    out.append(_Section("limit", "t_limit", [
        _Line(r"\lim_{\zeta\to\infty}\frac{\kappa_2}{\zeta_q} = \lim_{\zeta\to\infty}"
              r"\frac{\sqrt{R_1}}{\zeta}\left(1 - \frac{1}{R_2}\right) = 0",
              "lim(ζ → ∞) κ₂/ζ_q = lim(ζ → ∞) (√R₁/ζ)·(1 − 1/R₂) = 0", "3·14",
              note="n_limit_zeta0" if z0 else None),
    ], [] if z0 else [
        _Line(r"\frac{\kappa_2}{\zeta_q} = \frac{%(kappa2)s}{%(zeta_q)s} = %(k2zq)s",
              "κ₂/ζ_q = %(kappa2)s/%(zeta_q)s = %(k2zq)s"),
    ], ("(3·14)",)))

    # (4·1)
    out.append(_Section("laplace", "t_laplace", [
        _Line(r"X_1(s) = \frac{Z\pi/\tau}{m}\cdot\frac{1}{s^2 + \left(2\zeta\omega + "
              r"\frac{w}{am^2}\right)s + \omega^2 + \frac{v}{am^2}}\cdot\frac{1}{s^2 + "
              r"(\pi/\tau)^2}\left(1 + e^{-\tau s}\right)",
              "X₁(s) = ((Zπ/τ)/m)·1/(s² + (2ζω + w/(am²))s + ω² + v/(am²))·1/(s² + (π/τ)²)"
              "·(1 + exp(−τs))", "4·1"),
        _Line(r"X_2(s) = sX_1(s) = \frac{Z\pi/\tau}{m}\cdot\frac{1}{s^2 + 2\zeta\omega R_2 s"
              r" + \omega^2 R_1}\cdot\frac{s}{s^2 + (\pi/\tau)^2}\left(1 + e^{-\tau s}\right)",
              "X₂(s) = sX₁(s) = ((Zπ/τ)/m)·1/(s² + 2ζωR₂s + ω²R₁)·s/(s² + (π/τ)²)"
              "·(1 + exp(−τs))", "4·1"),
    ], [
        _Line(r"\tau = \frac{1}{2f_{in}} = \frac{1}{2\cdot %(f_in)s} = %(tau)s\ \mathrm{s}",
              "τ = 1/(2f_in) = 1/(2·%(f_in)s) = %(tau)s s"),
        _Line(r"\Omega = \omega_{in} = \frac{\pi}{\tau} = 2\pi\cdot %(f_in)s = %(Om)s" + _RAD_S,
              "Ω = ω_in = π/τ = 2π·%(f_in)s = %(Om)s rad/s"),
        _Line(r"\frac{Z\Omega}{m} = \frac{%(Z)s\cdot %(Om)s}{%(m)s} = %(pref)s"
              r"\ \mathrm{m/s^3}", "ZΩ/m = %(Z)s·%(Om)s/%(m)s = %(pref)s m/s³"),
    ], ("(4·1), 2nd row",)))

    # (4·2)
    sub = [_Line(r"D = \omega\cdot\zeta R_2 = %(omega)s\cdot %(zR2)s = %(D)s" + _PER_S,
                 "D = ω·ζR₂ = %(omega)s·%(zR2)s = %(D)s 1/s", note="n_D0" if n.D0 else None)]
    if n.regime == "under":
        sub.append(_Line(r"J = %(omega)s\cdot\sqrt{%(disc)s} = %(J)s" + _RAD_S,
                         "J = %(omega)s·√(%(disc)s) = %(J)s rad/s"))
    elif n.regime == "critical":
        sub.append(_Line(r"J = %(J)s" + _RAD_S, "J = %(J)s rad/s", note="n_Jcrit"))
    else:
        sub.append(_Line(r"\mu = \sqrt{D^2 - \omega_q^2} = %(omega)s\cdot\sqrt{%(mdisc)s}"
                         r" = %(mu)s" + _PER_S,
                         "μ = √(D² − ω_q²) = %(omega)s·√(%(mdisc)s) = %(mu)s 1/s",
                         note="n_Jover"))
    if not n.D0:
        sub.append(_Line(r"K = \frac{%(wq2)s - %(Om)s^2}{2\cdot %(D)s} = %(K)s" + _PER_S,
                         "K = (%(wq2)s − %(Om)s²)/(2·%(D)s) = %(K)s 1/s"))
    out.append(_Section("djk", "t_djk", [
        _Line(r"D = \zeta\omega + \frac{w}{2am^2} = \zeta\omega R_2 = \sqrt{R_1}\,\omega\zeta_q",
              "D = ζω + w/(2am²) = ζωR₂ = √R₁·ω·ζ_q", "4·2"),
        _Line(r"J = \sqrt{-\left(\zeta\omega + \frac{w}{2am^2}\right)^2 + \omega^2 + "
              r"\frac{v}{am^2}} = \sqrt{\omega^2 R_1 - (\zeta\omega R_2)^2} = \omega_{dq}",
              "J = √(−(ζω + w/(2am²))² + ω² + v/(am²)) = √(ω²R₁ − (ζωR₂)²) = ω_dq", "4·2"),
        _Line(r"K = \frac{\omega^2 + \frac{v}{am^2} - (\pi/\tau)^2}{2\zeta\omega + "
              r"\frac{w}{am^2}} = \frac{\omega^2 R_1 - (\pi/\tau)^2}{2\zeta\omega R_2}"
              r" = \frac{\omega_q^2 - \omega_{in}^2}{2\omega\zeta_q\sqrt{R_1}}",
              "K = (ω² + v/(am²) − (π/τ)²)/(2ζω + w/(am²)) = (ω²R₁ − (π/τ)²)/(2ζωR₂) "
              "= (ω_q² − ω_in²)/(2ωζ_q√R₁)", "4·2"),
    ], sub, ("(4·2), J", "(4·2), K")))

    # (4·3)–(4·4)
    out.append(_Section("accel", "t_accel", [
        _Line(r"\begin{aligned}\dot x_2(t) = \frac{Z\pi/\tau}{2Dm}\Big[&\frac{(\pi/\tau)^2}"
              r"{K^2 + (\pi/\tau)^2}\Big\{\cos\frac{\pi t}{\tau} + S\cos\frac{\pi(t-\tau)}"
              r"{\tau}\Big\} - \frac{(\pi/\tau)K}{K^2 + (\pi/\tau)^2}\Big\{\sin\frac{\pi t}"
              r"{\tau} + S\sin\frac{\pi(t-\tau)}{\tau}\Big\}\\ &- \frac{(\pi/\tau)^2}{K^2 + "
              r"(\pi/\tau)^2}\Big\{e^{-Dt}\cos Jt + S e^{-D(t-\tau)}\cos J(t-\tau)\Big\}\\ "
              r"&+ \frac{1}{J}\Big\{D + K + \frac{(D-K)K^2}{K^2 + (\pi/\tau)^2}\Big\}\Big\{"
              r"e^{-Dt}\sin Jt + S e^{-D(t-\tau)}\sin J(t-\tau)\Big\}\Big]\end{aligned}",
              "ẋ₂(t) = ((Zπ/τ)/(2Dm))·[((π/τ)²/(K² + (π/τ)²))·{cos(πt/τ) + S·cos(π(t − τ)/τ)}"
              " − ((π/τ)K/(K² + (π/τ)²))·{sin(πt/τ) + S·sin(π(t − τ)/τ)}"
              " − ((π/τ)²/(K² + (π/τ)²))·{exp(−Dt)·cos Jt + S·exp(−D(t − τ))·cos J(t − τ)}"
              " + (1/J)·{D + K + (D − K)K²/(K² + (π/τ)²)}"
              "·{exp(−Dt)·sin Jt + S·exp(−D(t − τ))·sin J(t − τ)}]", "4·3", note="n_S"),
    ], [] if n.D0 else [
        _Line(r"\frac{Z\Omega}{2Dm} = \frac{%(Z)s\cdot %(Om)s}{2\cdot %(D)s\cdot %(m)s}"
              r" = %(pref2)s\ \mathrm{m/s^2}",
              "ZΩ/(2Dm) = %(Z)s·%(Om)s/(2·%(D)s·%(m)s) = %(pref2)s m/s²"),
        _Line(r"\frac{\Omega^2}{K^2 + \Omega^2} = \frac{%(Om)s^2}{(%(K)s)^2 + %(Om)s^2}"
              r" = %(c13)s", "Ω²/(K² + Ω²) = %(Om)s²/((%(K)s)² + %(Om)s²) = %(c13)s",
              note="n_coef13"),
        _Line(r"\frac{\Omega K}{K^2 + \Omega^2} = \frac{%(Om)s\cdot(%(K)s)}{(%(K)s)^2 + "
              r"%(Om)s^2} = %(c2)s",
              "ΩK/(K² + Ω²) = %(Om)s·(%(K)s)/((%(K)s)² + %(Om)s²) = %(c2)s", note="n_coef2"),
    ], ("(4·3), 3rd term",)))
    return out


# ------------------------------------------------------------------------------ rendering

_MD_SPECIAL = re.compile(r"([\\`*_\[\]<>#|$~])")


def _md(text: str) -> str:
    """Prose for Markdown: every character Markdown could act on is escaped."""
    return _MD_SPECIAL.sub(r"\\\1", text)


def _display(tex: str, tag: str = "") -> str:
    """A display-math block: ``$$`` fences on their own lines (remark-math's math flow)."""
    return "$$\n" + tex + (r" \tag{" + tag + "}" if tag else "") + "\n$$"


def _erratum_md(key: str, lang: str) -> str:
    e = ERRATA[key]
    return "> " + tr(lang, "eq_erratum_md").format(
        label=_md(tr(lang, e.label)), printed="$" + e.printed_tex + "$",
        correct="$" + e.correct_tex + "$", why=_md(tr(lang, e.why)))


def _erratum_text(key: str, lang: str) -> str:
    e = ERRATA[key]
    return tr(lang, "eq_erratum_text").format(label=tr(lang, e.label), printed=e.printed_text,
                                              correct=e.correct_text, why=tr(lang, e.why))


def errata_lines(lang: str = "en") -> list[str]:
    """Every erratum of :data:`ERRATA` as one line of plain Unicode, in the table's order:
    where, the printed form, the correct form and why (the page's and the report's list)."""
    return [_erratum_text(key, lang) for key in ERRATA]


def equations_markdown(bundle: Bundle, lang: str = "en") -> str:
    """The Equations panel as Markdown for ``dcc.Markdown(..., mathjax=True)``.

    Parameters
    ----------
    bundle : Bundle
        The state's core results; its ``equations`` part is used.
    lang : str
        "en" or "ja"; anything else reads English.

    Returns
    -------
    str
        An intro paragraph, then one ``###`` section per group of equations, (2·6)–(4·4):
        each symbolic equation as a ``$$`` block tagged with the paper's number, the same
        with the current numbers substituted, notes, and a blockquote per erratum of
        docs/errata.md next to the equation it corrects.
    """
    n = _numbers(bundle.equations)
    tex = n.tex()
    parts = [_md(tr(lang, "eq_intro"))]
    for sec in _sections(n):
        parts.append("### " + _md(tr(lang, "eq_" + sec.title)))
        for line in sec.symbolic + sec.substituted:
            parts.append(_display(line.tex % tex, line.tag))
            if line.note:
                parts.append(_md(tr(lang, "eq_" + line.note)))
        parts += [_erratum_md(key, lang) for key in sec.errata]
    return "\n\n".join(parts) + "\n"


def equations_text(bundle: Bundle, lang: str = "en") -> list[dict]:
    """The Equations panel as plain Unicode, for the offline report (no TeX, no MathJax).

    Parameters
    ----------
    bundle : Bundle
        As for :func:`equations_markdown`.
    lang : str
        "en" or "ja"; anything else reads English.

    Returns
    -------
    list of dict
        One dict per section, in the order of :func:`equations_markdown`, with keys
        ``key`` (a stable section id), ``title``, ``symbolic`` (one equation per line,
        each ending with its number, e.g. ``R₁ = √(1 + β)  (2·10)``), ``substituted`` (one
        equation per line with the current numbers, e.g. ``R₁ = √(1 + 1.111) = 1.453``; a
        note follows an equation after " — "), ``erratum`` (one line per erratum, or None)
        and ``errata`` (the docs/errata.md keys shown). The text holds no ``<``, ``>`` or
        ``&``: it can go into HTML as it is (escaping it is harmless too).
    """
    n = _numbers(bundle.equations)
    values = n.text()

    def lines(group: list[_Line]) -> str:
        out = []
        for line in group:
            text = line.text % values + (f"  ({line.tag})" if line.tag else "")
            out.append(text + (" — " + tr(lang, "eq_" + line.note) if line.note else ""))
        return "\n".join(out)

    return [{"key": sec.key, "title": tr(lang, "eq_" + sec.title),
             "symbolic": lines(sec.symbolic),
             "substituted": lines(sec.substituted),
             "erratum": "\n".join(_erratum_text(k, lang) for k in sec.errata) or None,
             "errata": list(sec.errata)}
            for sec in _sections(n)]

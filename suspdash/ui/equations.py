"""The Equations panel: the closed form (2·6)–(4·4) with the current numbers, and the errata.

Every equation is written once, as TeX (:func:`equation_sections`). The Equations tab,
the offline HTML report and the errata list at the foot of the page show it converted to
MathML (:mod:`.mathml`), which the browser draws itself: the tab from
:func:`equations_doc` (drawn by assets/mathml.js), the report as markup. The numbers come
from one table (:func:`_numbers`), which takes every value from the core results of
:class:`.results.EquationResults` (:func:`suspdash.regulate` and
:func:`suspdash.critical_ba`, or the paper's definitions applied to their fields) and
formats it with :func:`.format.fmt`.

Each erratum is shown next to the equation it corrects: the printed form, the correct form
and a short reason (:data:`ERRATA`, keyed by where it is; docs/errata.md's table is written
from it by scripts/errata_md.py). Words are in :data:`suspdash.ui.i18n.TEXT` (keys
``eq_…``; the sections and notes below name them without the prefix); the symbols are the
same in both languages.

TeX notes: the TeX is written in forms that latex2mathml draws as the paper writes them.
Units are ``\\text{…}``; an inline slash is ``\\text{/}`` and ∞ is ``\\text{∞}`` (as operators,
MathML would space them); ± is ``\\:{\\pm}\\:`` (latex2mathml writes ``\\pm`` as an
identifier); a unary minus after an operator or a fence, and ``|P|`` on the left, are
grouped, ``{-x}``, ``{\\lvert P\\rvert}`` (else MathML spaces them as binary operators);
big brackets are ``\\Bigl[ … \\Bigr]`` and braces ``\\left\\{ … \\right\\}``
(latex2mathml writes ``\\Big\\{`` as text); the lines of (4·3) are a ``split``
(latex2mathml reads no ``aligned``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from string import Formatter

from .format import fmt
from .i18n import tr
from .mathml import mathml_tree
from .results import Bundle, EquationResults

__all__ = ["ERRATA", "Equation", "Erratum", "Section", "equation_sections", "equations_doc",
           "errata_table_markdown", "erratum_parts"]


# ------------------------------------------------------------------------------ errata

@dataclass(frozen=True)
class Erratum:
    """One misprint: the printed and the correct form (TeX), why, and what shows it."""

    label: str                 #: where: an i18n key
    printed: str               #: TeX
    correct: str               #: TeX
    why: str                   #: one short reason: an i18n key
    test: str                  #: the test of tests/test_errata.py that establishes it
    detail: str = ""           #: more for docs/errata.md (English), after the reason


#: Every misprint, keyed by where it is (the first column of docs/errata.md's table).
ERRATA: dict[str, Erratum] = {
    "(2·8), (2·10)": Erratum(
        "eq_err_R2_label",
        r"R_2 = \sqrt{1 + \frac{b}{am^2} + \frac{1}{2\zeta^2}}"
        r"\left(\sqrt{1 + \frac{b}{am^2}} - 1\right)",
        r"R_2 = \sqrt{1 + \frac{b}{am^2} + \frac{1}{2\zeta^2}"
        r"\left(\sqrt{1 + \frac{b}{am^2}} - 1\right)} = \sqrt{R_1^2 + \frac{R_1 - 1}{2\zeta^2}}",
        "eq_err_R2_why",
        "test_eq_2_10_R2_radical"),
    "(2·9), expanded form": Erratum(
        "eq_err_q_label",
        r"q = 2am^2\zeta\omega^3\sqrt{1 + \tfrac{b}{am^2}}\left(\sqrt{1 + \tfrac{b}{am^2}"
        r" + \tfrac{1}{2\zeta^2}}\left(\sqrt{1 + \tfrac{b}{am^2}} - 1\right)"
        r" - \sqrt{1 + \tfrac{b}{am^2}}\right)",
        r"q = 2am^2\zeta\omega^3\sqrt{1 + \tfrac{b}{am^2}}\left(\sqrt{1 + \tfrac{b}{am^2}"
        r" + \tfrac{1}{2\zeta^2}\left(\sqrt{1 + \tfrac{b}{am^2}} - 1\right)}"
        r" - \sqrt{1 + \tfrac{b}{am^2}}\right) = 2am^2\zeta\omega^3 R_1(R_2 - R_1)",
        "eq_err_q_why",
        "test_eq_2_9_q_expanded",
        "At Table 4-1 with b/a = 10⁵ the expansion gives q = −3.87×10⁶ (P would not be "
        "positive definite) instead of 1.359×10⁷."),
    "(3·2), symbol list": Erratum(
        "eq_err_k2_label",
        r"k_1\ [\text{N}\,\text{s/m}]",
        r"k_2\ [\text{N}\,\text{s/m}]",
        "eq_err_k2_why",
        "test_symbol_list_velocity_gain_is_k2",
        "The print reads “k₁: 同変位速度のフィードバック係数 [Ns/m]”."),
    "(2·13)": Erratum(
        "eq_err_F_label",
        r"F = \frac{q\omega - v^2}{(am^2\omega^2)^2}",
        r"F = \frac{qw - v^2}{(am^2\omega^2)^2} = \frac{\lvert P\rvert}{(am^2\omega^2)^2}",
        "eq_err_F_why",
        "test_eq_2_13_det_uses_w"),
    "(3·5)": Erratum(
        "eq_err_Aq_label",
        r"A_q = \begin{pmatrix} -\omega^2 - \frac{0}{am^2} & -2\zeta\omega - \frac{1}{am^2}"
        r"\end{pmatrix}",
        r"A_q = \begin{pmatrix} 0 & 1 \\ -\omega^2 - \frac{v}{am^2} & "
        r"-2\zeta\omega - \frac{w}{am^2} \end{pmatrix}",
        "eq_err_Aq_why",
        "test_eq_3_5_closed_loop_matrix"),
    "(3·9), last form": Erratum(
        "eq_err_zq_label",
        r"\zeta_q = \sqrt{1 + \kappa_1 + \frac{1}{2\zeta^2}\left(1 - \frac{1}{\kappa_1}"
        r"\right)}\,\zeta",
        r"\zeta_q = \sqrt{1 + \kappa_1 + \frac{1}{2\zeta^2}\left(1 - \frac{1}{1 + \kappa_1}"
        r"\right)}\,\zeta",
        "eq_err_zq_why",
        "test_eq_3_9_last_form"),
    "(3·13), last form": Erratum(
        "eq_err_fdq0_label",
        r"f_{dq} = \sqrt{\frac{\kappa_1}{2}}\,f_n",
        r"f_{dq} = \sqrt{\frac{1 + R_1}{2}}\,f_n = \sqrt{1 + \frac{\kappa_1}{2}}\,f_n",
        "eq_err_fdq0_why",
        "test_eq_3_13_fdq_undamped"),
    "(3·14)": Erratum(
        "eq_err_limit_label",
        r"\frac{\kappa_2}{\zeta_q} = \sqrt{\frac{R_1}{\zeta}}\left(1 - \frac{1}{R_2}\right)",
        r"\frac{\kappa_2}{\zeta_q} = \frac{\sqrt{R_1}}{\zeta}\left(1 - \frac{1}{R_2}\right)",
        "eq_err_limit_why",
        "test_eq_3_14_limit_form"),
    "(4·1), 2nd row": Erratum(
        "eq_err_X2_label",
        r"X_2(s) = \cdots\frac{s}{s + (\pi\text{/}\tau)^2}\left(1 + e^{-\tau s}\right)",
        r"X_2(s) = \cdots\frac{s}{s^2 + (\pi\text{/}\tau)^2}\left(1 + e^{-\tau s}\right)",
        "eq_err_X2_why",
        "test_eq_4_1_velocity_transform"),
    "(4·2), J": Erratum(
        "eq_err_J_label",
        r"J = \sqrt{-\left(\zeta\omega + \frac{w}{2am^2}\right)^2 + \omega^2 + \frac{v}{2am^2}}",
        r"J = \sqrt{-\left(\zeta\omega + \frac{w}{2am^2}\right)^2 + \omega^2 + \frac{v}{am^2}}"
        r" = \sqrt{\omega^2 R_1 - D^2}",
        "eq_err_J_why",
        "test_eq_4_2_J_and_K"),
    "(4·2), K": Erratum(
        "eq_err_K_label",
        r"K = \cdots = \frac{\omega_{dq}^2 - \omega_{in}^2}{2\omega\zeta_q\sqrt{R_1}}",
        r"K = \frac{\omega^2 R_1 - \omega_{in}^2}{2\zeta\omega R_2}"
        r" = \frac{\omega_q^2 - \omega_{in}^2}{2\omega\zeta_q\sqrt{R_1}}",
        "eq_err_K_why",
        "test_eq_4_2_J_and_K"),
    "(4·3), 3rd term": Erratum(
        "eq_err_accel_label",
        r"-\frac{\pi\text{/}\tau}{K^2 + (\pi\text{/}\tau)^2}\left\{e^{-Dt}\cos Jt"
        r" + S e^{-D(t-\tau)}\cos J(t-\tau)\right\}",
        r"-\frac{(\pi\text{/}\tau)^2}{K^2 + (\pi\text{/}\tau)^2}\left\{e^{-Dt}\cos Jt"
        r" + S e^{-D(t-\tau)}\cos J(t-\tau)\right\}",
        "eq_err_accel_why",
        "test_eq_4_3_third_term"),
}


# ------------------------------------------------------------------------------ numbers

_SUPERSCRIPT = str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")


def _tex_number(text: str) -> str:
    """fmt's Unicode number as TeX: 1.234×10⁵ → 1.234\\times10^{5}, ∞ → \\text{∞} (an
    ordinary symbol: latex2mathml writes \\infty as an operator, spaced), and a negative
    one grouped, −2 → {-2} (a unary minus wherever it stands, see the notes)."""
    mant, sep, exp = text.partition("×10")
    out = mant + (r"\times10^{" + exp.translate(_SUPERSCRIPT) + "}" if sep else "")
    out = out.replace("∞", r"\text{∞}")
    return "{-" + out[1:] + "}" if out.startswith("−") else out


@dataclass(frozen=True)
class _Numbers:
    """Every number the panel prints, and the cases that choose its lines."""

    values: dict[str, float]
    zeta0: bool           # ζ = 0: R₂, κ₂ unbounded (c = 0)
    off: bool             # b/a = 0: regulator off
    regime: str           # "under", "critical" or "over": the sign of R₁ − (ζR₂)² (3·6)
    critical: str         # "finite", "never" (ζ = 0) or "zero" (ζ >= 1) (3·7)
    D0: bool              # D = 0: K of (4·2) unbounded

    def tex(self) -> dict[str, str]:
        return {k: _tex_number(fmt(v)) for k, v in self.values.items()}


def _numbers(e: EquationResults) -> _Numbers:
    """The one table of numbers behind the panel, from regulate and critical_ba.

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
    """One equation as TeX, with %(name)s placeholders for the numbers."""

    tex: str
    tag: str = ""              #: the paper's equation number, e.g. "2·10"
    note: str | None = None    #: an i18n key without "eq_", shown after the equation


@dataclass(frozen=True)
class _Section:
    key: str
    title: str                 #: an i18n key without "eq_"
    symbolic: list[_Line]
    substituted: list[_Line]
    errata: tuple[str, ...] = field(default=())


#: ± with the spacing of a binary operator (latex2mathml writes \pm as an identifier).
_PM = r"\:{\pm}\:"
_RAD_S, _HZ, _PER_S, _PER_S2 = (r"\ \text{rad/s}", r"\ \text{Hz}", r"\ \text{s}^{-1}",
                                r"\ \text{s}^{-2}")


def _sections(n: _Numbers) -> list[_Section]:
    """The panel's content, in the paper's order; the case flags of ``n`` pick the lines."""
    z0, off = n.zeta0, n.off
    out = []

    given = _Line(
        r"\zeta = %(zeta)s,\quad m = %(m)s\ \text{kg},\quad f_n = %(f_n)s" + _HZ
        + r",\quad b\text{/}a = %(ba)s\ \text{kg}^2,\quad f_{in} = %(f_in)s" + _HZ
        + r",\quad Z = %(Z)s\ \text{N}")
    out.append(_Section("given", "t_given", [
        _Line(r"\omega = 2\pi f_n"),
        _Line(r"\beta = \frac{b}{am^2} = \frac{b\text{/}a}{m^2}"),
    ], [
        given,
        _Line(r"\omega = 2\pi\cdot %(f_n)s = %(omega)s" + _RAD_S),
        _Line(r"\beta = \frac{%(ba)s}{%(m)s^2} = %(beta)s",
              note="n_off" if off else None),
    ]))

    # (2·10), (2·14), (2·20)
    sym = [
        _Line(r"R_1 = \sqrt{1 + \beta}", "2·10"),
        _Line(r"R_2 = \sqrt{R_1^2 + \frac{R_1 - 1}{2\zeta^2}}",
              "2·10"),
        _Line(r"R_3 = \zeta R_2 = \sqrt{\zeta^2 R_1^2 + \frac{R_1 - 1}{2}}", "2·20"),
    ]
    sub = [
        _Line(r"R_1 = \sqrt{1 + %(beta)s} = %(R1)s"),
        _Line(r"R_1 - 1 = \frac{\beta}{R_1 + 1} = \frac{%(beta)s}{%(R1)s + 1} = %(kappa1)s"),
    ]
    sym.append(_Line(r"\zeta R_2\big|_{\zeta=0} = \sqrt{\frac{R_1 - 1}{2}}", "2·14"))
    if z0:
        sub += [
            _Line(r"R_2 = %(R2)s", note=None if off else "n_R2_inf"),
            _Line(r"R_3 = \zeta R_2\big|_{\zeta=0} = \sqrt{\frac{%(kappa1)s}{2}} = %(zR2)s"),
        ]
    else:
        sub += [
            _Line(r"R_2 = \sqrt{%(R1)s^2 + \frac{%(kappa1)s}{2\cdot %(zeta)s^2}} = %(R2)s"),
            _Line(r"R_2 - 1 = %(kappa2)s,\quad R_2 - R_1 = %(R2mR1)s"),
            _Line(r"R_3 = \sqrt{%(zeta)s^2\cdot %(R1)s^2 + \frac{%(kappa1)s}{2}} = %(zR2)s"),
        ]
    out.append(_Section("R", "t_R", sym, sub, ("(2·8), (2·10)",)))

    # (2·6)–(2·9) with a = 1
    sub = [_Line(r"v = 1\cdot %(m)s^2\cdot %(omega)s^2\cdot %(kappa1)s = %(v)s")]
    if z0:
        sub += [
            _Line(r"w = 2\cdot 1\cdot %(m)s^2\cdot %(omega)s\cdot %(zR2)s = %(w)s",
                  note="n_zeta0_P"),
            _Line(r"q = 2\cdot 1\cdot %(m)s^2\cdot %(omega)s^3\cdot %(R1)s\cdot %(zR2)s = %(q)s"),
        ]
    else:
        sub += [
            _Line(r"w = 2\cdot 1\cdot %(m)s^2\cdot %(zeta)s\cdot %(omega)s\cdot %(kappa2)s"
                  r" = %(w)s"),
            _Line(r"q = 2\cdot 1\cdot %(m)s^2\cdot %(zeta)s\cdot %(omega)s^3\cdot %(R1)s"
                  r"\cdot %(R2mR1)s = %(q)s"),
        ]
    sub.append(_Line(r"P = \begin{pmatrix} %(q)s & %(v)s \\ %(v)s & %(w)s \end{pmatrix}"))
    out.append(_Section("P", "t_P", [
        _Line(r"P = \begin{pmatrix} q & v \\ v & w \end{pmatrix}",
              "2·6"),
        _Line(r"v = am^2\omega^2(R_1 - 1)", "2·7"),
        _Line(r"w = 2am^2\zeta\omega(R_2 - 1)", "2·8"),
        _Line(r"q = 2am^2\zeta\omega^3 R_1(R_2 - R_1)", "2·9"),
    ], sub, ("(2·9), expanded form",)))

    # (2·13), (2·23)
    out.append(_Section("det", "t_det", [
        _Line(r"F(\zeta) = \frac{\lvert P\rvert}{(am^2\omega^2)^2} = \frac{qw - v^2}"
              r"{(am^2\omega^2)^2} = 4\zeta^2 R_1(R_2 - R_1)(R_2 - 1) - (R_1 - 1)^2",
              "2·13"),
    ], [
        _Line(r"F = %(F)s", note="n_F0" if z0 else None),
        _Line(r"{\lvert P\rvert} = F\,(am^2\omega^2)^2 = %(F)s\cdot(1\cdot %(m)s^2\cdot"
              r" %(omega)s^2)^2 = %(detP)s",
              note="n_P_zero" if off else "n_posdef"),
    ], ("(2·13)",)))

    # (3·1)–(3·2)
    out.append(_Section("gains", "t_gains", [
        _Line(r"U_0 = {-R^{-1}B^T P x} = {-\left(\frac{v}{am}, \frac{w}{am}\right)x}"
              r" = {-k_1 x_1} - k_2 x_2",
              "3·1"),
        _Line(r"k_1 = \frac{v}{am} = m\omega^2(R_1 - 1),\quad"
              r" k_2 = \frac{w}{am} = 2\zeta m\omega(R_2 - 1)", "3·2"),
    ], [
        _Line(r"k_1 = \frac{%(v)s}{1\cdot %(m)s} = %(k1)s\ \text{N/m}"),
        _Line(r"k_2 = \frac{%(w)s}{1\cdot %(m)s} = %(k2)s\ \text{N}\,\text{s/m}"),
    ], ("(3·2), symbol list",)))

    # (3·3)
    sub = [
        _Line(r"k = m\omega^2 = %(m)s\cdot %(omega)s^2 = %(k)s\ \text{N/m}"),
        _Line(r"\kappa_1 = \frac{k_1}{k} = \frac{%(k1)s}{%(k)s} = %(kappa1)s"),
        _Line(r"c = 2\zeta m\omega = 2\cdot %(zeta)s\cdot %(m)s\cdot %(omega)s = %(c)s"
              r"\ \text{N}\,\text{s/m}"),
    ]
    if z0:
        sub.append(_Line(r"\kappa_2 = %(kappa2)s",
                         note=None if off else "n_kappa2_inf"))
    else:
        sub.append(_Line(r"\kappa_2 = \frac{k_2}{c} = \frac{%(k2)s}{%(c)s} = %(kappa2)s"))
    out.append(_Section("kappa", "t_kappa", [
        _Line(r"\kappa_1 = \frac{k_1}{k} = R_1 - 1,\quad \kappa_2 = \frac{k_2}{c} = R_2 - 1",
              "3·3"),
    ], sub))

    # (3·4)–(3·5)
    out.append(_Section("Aq", "t_Aq", [
        _Line(r"\omega^2 + \frac{v}{am^2} = \omega^2 R_1,\quad"
              r" 2\zeta\omega + \frac{w}{am^2} = 2\zeta\omega R_2", "3·4"),
        _Line(r"A_q = A - BR^{-1}B^T P = \begin{pmatrix} 0 & 1 \\ -\omega^2 - \frac{v}{am^2} & "
              r"-2\zeta\omega - \frac{w}{am^2} \end{pmatrix} = \begin{pmatrix} 0 & 1 \\ "
              r"-\omega^2 R_1 & -2\zeta\omega R_2 \end{pmatrix}", "3·5"),
    ], [
        _Line(r"\omega^2 R_1 = %(omega)s^2\cdot %(R1)s = %(wq2)s" + _PER_S2),
        _Line(r"2\zeta\omega R_2 = 2\omega\cdot\zeta R_2 = 2\cdot %(omega)s\cdot %(zR2)s"
              r" = %(twoD)s" + _PER_S),
        _Line(r"A_q = \begin{pmatrix} 0 & 1 \\ %(m_wq2)s & %(m_twoD)s \end{pmatrix}"),
    ], ("(3·5)",)))

    return out + _loop_sections(n)


def _loop_sections(n: _Numbers) -> list[_Section]:
    """The closed loop's sections, (3·6)–(4·4)."""
    z0 = n.zeta0
    out = []
    # (3·6)
    if n.regime == "under":
        sub = [
            _Line(r"R_1 - (\zeta R_2)^2 = \frac{1 + R_1}{2} - \zeta^2 R_1^2 = %(disc)s"),
            _Line(r"\lambda_{1,2} = %(omega)s\left(%(m_zR2)s" + _PM + r"i\sqrt{%(disc)s}\right)"
                  r" = %(lam_re)s" + _PM + r"%(lam_im)s\,i" + _RAD_S,
                  note="n_under"),
        ]
    elif n.regime == "critical":
        sub = [_Line(r"\lambda_{1,2} = {-%(omega)s}\cdot %(zR2)s = %(lam1)s" + _RAD_S,
                     note="n_critdamped")]
    else:
        sub = [
            _Line(r"(\zeta R_2)^2 - R_1 = %(mdisc)s"),
            _Line(r"\lambda_2 = %(omega)s\left({-%(zR2)s} - \sqrt{%(mdisc)s}\right) = %(lam2)s"
                  + _RAD_S),
            _Line(r"\lambda_1 = \frac{\omega^2 R_1}{\lambda_2} = \frac{%(wq2)s}{%(lam2)s}"
                  r" = %(lam1)s" + _RAD_S, note="n_over"),
        ]
    out.append(_Section("poles", "t_poles", [
        _Line(r"\lambda_{1,2} = \omega\left\{{-\zeta R_2}" + _PM + r"\sqrt{(\zeta R_2)^2 - R_1}"
              r"\right\} = \omega\left\{{-\zeta R_2}" + _PM + r"i\sqrt{R_1 - (\zeta R_2)^2}"
              r"\right\}", "3·6"),
    ], sub))

    # (3·7)
    if n.critical == "finite":
        sub = [
            _Line(r"R_1^* = \frac{1 + \sqrt{1 + 8\cdot %(zeta)s^2}}{4\cdot %(zeta)s^2} = %(R1c)s"),
            _Line(r"(b\text{/}a)^* = \kappa_1^*(\kappa_1^* + 2)\,m^2"
                  r" = %(kappa1c)s\cdot(%(kappa1c)s + 2)\cdot %(m)s^2 = %(ba_c)s\ \text{kg}^2"),
        ]
    else:
        sub = [_Line(r"(b\text{/}a)^* = %(ba_c)s",
                     note="n_never" if n.critical == "never" else "n_already")]
    out.append(_Section("critical", "t_critical", [
        _Line(r"(\zeta R_2)^2 - R_1 = 0 \;\Rightarrow\; (b\text{/}a)^* = \left[\left(\frac{1 + "
              r"\sqrt{1 + 8\zeta^2}}{4\zeta^2}\right)^2 - 1\right]m^2", "3·7"),
        _Line(r"R_1^* = \frac{1 + \sqrt{1 + 8\zeta^2}}{4\zeta^2},\quad \kappa_1^* = R_1^* - 1,"
              r"\quad (b\text{/}a)^* = \kappa_1^*(\kappa_1^* + 2)\,m^2"),
    ], sub))

    # (3·8)
    out.append(_Section("fq", "t_fq", [
        _Line(r"f_q = f_n\sqrt{R_1} = f_n\sqrt{1 + \kappa_1} \;\Leftrightarrow\;"
              r" \omega_q = \omega\sqrt{R_1}",
              "3·8"),
    ], [
        _Line(r"f_q = %(f_n)s\cdot\sqrt{%(R1)s} = %(f_q)s" + _HZ),
        _Line(r"\omega_q = %(omega)s\cdot\sqrt{%(R1)s} = %(omega_q)s" + _RAD_S),
    ]))

    # (3·9)
    out.append(_Section("zq", "t_zq", [
        _Line(r"\zeta_q = \frac{-\mathrm{Re}(\lambda_{1,2})}{\omega_q} = \frac{R_2}{\sqrt{R_1}}"
              r"\zeta = \frac{1 + \kappa_2}{\sqrt{1 + \kappa_1}}\zeta = \sqrt{1 + \kappa_1 + "
              r"\frac{1}{2\zeta^2}\left(1 - \frac{1}{1 + \kappa_1}\right)}\,\zeta", "3·9"),
    ], [
        _Line(r"\zeta_q = \frac{\zeta R_2}{\sqrt{R_1}} = \frac{%(zR2)s}{\sqrt{%(R1)s}}"
              r" = %(zeta_q)s"),
    ], ("(3·9), last form",)))

    # (3·10)
    if n.regime == "under":
        sub = [_Line(r"f_{dq} = \sqrt{%(disc)s}\cdot %(f_n)s = %(f_dq)s" + _HZ)]
    else:
        sub = [_Line(r"f_{dq} = %(f_dq)s" + _HZ, note="n_no_fdq")]
    out.append(_Section("fdq", "t_fdq", [
        _Line(r"f_{dq} = \sqrt{1 - \zeta_q^2}\,f_q = \sqrt{R_1 - (\zeta R_2)^2}\,f_n"
              r" = \sqrt{\left(\frac{1}{2} - \zeta^2 R_1\right)R_1 + \frac{1}{2}}\,f_n",
              "3·10"),
    ], sub))

    # (3·12)–(3·13): numbers of regulate at ζ = 0 with the same b/a
    out.append(_Section("undamped", "t_undamped", [
        _Line(r"\zeta_q\big|_{\zeta=0} = \frac{\zeta R_2|_{\zeta=0}}{\sqrt{R_1}}"
              r" = \sqrt{\frac{1}{2}\left(1 - \frac{1}{R_1}\right)}"
              r" = \sqrt{\frac{1}{2}\left(1 - \frac{1}{1 + \kappa_1}\right)}",
              "3·12"),
        _Line(r"f_{dq}\big|_{\zeta=0} = \sqrt{R_1 - (\zeta R_2|_{\zeta=0})^2}\,f_n"
              r" = \sqrt{\frac{1 + R_1}{2}}\,f_n = \sqrt{1 + \frac{\kappa_1}{2}}\,f_n",
              "3·13", note="n_undamped"),
    ], [
        _Line(r"\zeta_q\big|_{\zeta=0} = \sqrt{\frac{\kappa_1}{2R_1}}"
              r" = \sqrt{\frac{%(kappa1)s}{2\cdot %(R1)s}} = %(zq0)s"),
        _Line(r"f_{dq}\big|_{\zeta=0} = \sqrt{\frac{1 + %(R1)s}{2}}\cdot %(f_n)s = %(fdq0)s"
              + _HZ),
    ], ("(3·13), last form",)))

    # (3·14)
    out.append(_Section("limit", "t_limit", [
        _Line(r"\lim\limits_{\zeta\to\infty}\frac{\kappa_2}{\zeta_q} = \lim\limits_{\zeta\to\infty}"
              r"\frac{\sqrt{R_1}}{\zeta}\left(1 - \frac{1}{R_2}\right) = 0", "3·14",
              note="n_limit_zeta0" if z0 else None),
    ], [] if z0 else [
        _Line(r"\frac{\kappa_2}{\zeta_q} = \frac{%(kappa2)s}{%(zeta_q)s} = %(k2zq)s"),
    ], ("(3·14)",)))

    # (4·1)
    out.append(_Section("laplace", "t_laplace", [
        _Line(r"X_1(s) = \frac{Z\pi\text{/}\tau}{m}\cdot\frac{1}{s^2 + \left(2\zeta\omega + "
              r"\frac{w}{am^2}\right)s + \omega^2 + \frac{v}{am^2}}\cdot\frac{1}{s^2 + "
              r"(\pi\text{/}\tau)^2}\left(1 + e^{-\tau s}\right)", "4·1"),
        _Line(r"X_2(s) = sX_1(s) = \frac{Z\pi\text{/}\tau}{m}\cdot\frac{1}{s^2 + 2\zeta\omega"
              r" R_2 s + \omega^2 R_1}\cdot\frac{s}{s^2 + (\pi\text{/}\tau)^2}"
              r"\left(1 + e^{-\tau s}\right)", "4·1"),
    ], [
        _Line(r"\tau = \frac{1}{2f_{in}} = \frac{1}{2\cdot %(f_in)s} = %(tau)s\ \text{s}"),
        _Line(r"\Omega = \omega_{in} = \frac{\pi}{\tau} = 2\pi\cdot %(f_in)s = %(Om)s" + _RAD_S),
        _Line(r"\frac{Z\Omega}{m} = \frac{%(Z)s\cdot %(Om)s}{%(m)s} = %(pref)s"
              r"\ \text{m/s}^3"),
    ], ("(4·1), 2nd row",)))

    # (4·2)
    sub = [_Line(r"D = \omega\cdot\zeta R_2 = %(omega)s\cdot %(zR2)s = %(D)s" + _PER_S,
                 note="n_D0" if n.D0 else None)]
    if n.regime == "under":
        sub.append(_Line(r"J = %(omega)s\cdot\sqrt{%(disc)s} = %(J)s" + _RAD_S))
    elif n.regime == "critical":
        sub.append(_Line(r"J = %(J)s" + _RAD_S, note="n_Jcrit"))
    else:
        sub.append(_Line(r"\mu = \sqrt{D^2 - \omega_q^2} = %(omega)s\cdot\sqrt{%(mdisc)s}"
                         r" = %(mu)s" + _PER_S,
                         note="n_Jover"))
    if not n.D0:
        sub.append(_Line(r"K = \frac{%(wq2)s - %(Om)s^2}{2\cdot %(D)s} = %(K)s" + _PER_S))
    out.append(_Section("djk", "t_djk", [
        _Line(r"D = \zeta\omega + \frac{w}{2am^2} = \zeta\omega R_2 = \sqrt{R_1}\,\omega\zeta_q",
              "4·2"),
        _Line(r"J = \sqrt{-\left(\zeta\omega + \frac{w}{2am^2}\right)^2 + \omega^2 + "
              r"\frac{v}{am^2}} = \sqrt{\omega^2 R_1 - (\zeta\omega R_2)^2} = \omega_{dq}", "4·2"),
        _Line(r"K = \frac{\omega^2 + \frac{v}{am^2} - (\pi\text{/}\tau)^2}{2\zeta\omega + "
              r"\frac{w}{am^2}} = \frac{\omega^2 R_1 - (\pi\text{/}\tau)^2}{2\zeta\omega R_2}"
              r" = \frac{\omega_q^2 - \omega_{in}^2}{2\omega\zeta_q\sqrt{R_1}}", "4·2"),
    ], sub, ("(4·2), J", "(4·2), K")))

    # (4·3)–(4·4)
    out.append(_Section("accel", "t_accel", [
        _Line(r"\begin{split}\dot x_2(t) = \frac{Z\pi\text{/}\tau}{2Dm}\Bigl[&"
              r"\frac{(\pi\text{/}\tau)^2}{K^2 + (\pi\text{/}\tau)^2}\left\{\cos\frac{\pi t}{\tau}"
              r" + S\cos\frac{\pi(t-\tau)}{\tau}\right\} - \frac{(\pi\text{/}\tau)K}{K^2 + "
              r"(\pi\text{/}\tau)^2}\left\{\sin\frac{\pi t}{\tau} + S\sin\frac{\pi(t-\tau)}{\tau}"
              r"\right\}\\ &- \frac{(\pi\text{/}\tau)^2}{K^2 + (\pi\text{/}\tau)^2}\left\{e^{-Dt}"
              r"\cos Jt + S e^{-D(t-\tau)}\cos J(t-\tau)\right\}\\ &+ \frac{1}{J}\left\{D + K + "
              r"\frac{(D-K)K^2}{K^2 + (\pi\text{/}\tau)^2}\right\}\left\{e^{-Dt}\sin Jt + "
              r"S e^{-D(t-\tau)}\sin J(t-\tau)\right\}\Bigr]\end{split}", "4·3", note="n_S"),
    ], [] if n.D0 else [
        _Line(r"\frac{Z\Omega}{2Dm} = \frac{%(Z)s\cdot %(Om)s}{2\cdot %(D)s\cdot %(m)s}"
              r" = %(pref2)s\ \text{m/s}^2"),
        _Line(r"\frac{\Omega^2}{K^2 + \Omega^2} = \frac{%(Om)s^2}{(%(K)s)^2 + %(Om)s^2}"
              r" = %(c13)s",
              note="n_coef13"),
        _Line(r"\frac{\Omega K}{K^2 + \Omega^2} = \frac{%(Om)s\cdot(%(K)s)}{(%(K)s)^2 + "
              r"%(Om)s^2} = %(c2)s", note="n_coef2"),
    ], ("(4·3), 3rd term",)))
    return out


# ------------------------------------------------------------------------------ rendering

@dataclass(frozen=True)
class Equation:
    """One equation of the panel with the current numbers: what every rendering shows."""

    tex: str                   #: TeX, the numbers substituted, without the tag
    tag: str = ""              #: the paper's equation number, e.g. "2·10"
    note: str | None = None    #: words shown after it, in the language asked for


@dataclass(frozen=True)
class Section:
    """One group of equations: the symbolic ones, the same with the numbers, the errata."""

    key: str                   #: a stable id
    title: str                 #: in the language asked for
    symbolic: tuple[Equation, ...]
    substituted: tuple[Equation, ...]
    errata: tuple[str, ...]    #: keys of :data:`ERRATA`, shown after the equations


def equation_sections(bundle: Bundle, lang: str = "en") -> list[Section]:
    """The Equations panel's content, (2·6)–(4·4), in the paper's order.

    Parameters
    ----------
    bundle : Bundle
        The state's core results; its ``equations`` part is used.
    lang : str
        "en" or "ja" (titles and notes); anything else reads English.

    Returns
    -------
    list of Section
        One per group of equations, each equation's TeX with the current numbers.
    """
    n = _numbers(bundle.equations)
    tex = n.tex()

    def equations(lines: list[_Line]) -> tuple[Equation, ...]:
        return tuple(Equation(line.tex % tex, line.tag,
                              tr(lang, "eq_" + line.note) if line.note else None)
                     for line in lines)

    return [Section(sec.key, tr(lang, "eq_" + sec.title), equations(sec.symbolic),
                    equations(sec.substituted), sec.errata)
            for sec in _sections(n)]


def erratum_parts(key: str, lang: str = "en") -> list[tuple[str, str]]:
    """The erratum ``key`` as one sentence in ``lang`` (i18n ``eq_erratum_text``): where,
    the printed form, the correct form and why, as ``("text", words)`` and ``("tex", TeX)``
    pairs in reading order (for renderings that draw the TeX as MathML)."""
    e = ERRATA[key]
    fill = {"label": ("text", tr(lang, e.label)), "printed": ("tex", e.printed),
            "correct": ("tex", e.correct), "why": ("text", tr(lang, e.why))}
    out: list[tuple[str, str]] = []
    for literal, name, _, _ in Formatter().parse(tr(lang, "eq_erratum_text")):
        for part in ([("text", literal)] if literal else []) + ([fill[name]] if name else []):
            if out and part[0] == "text" == out[-1][0]:
                out[-1] = ("text", out[-1][1] + part[1])
            else:
                out.append(part)
    return out


def equations_doc(bundle: Bundle, lang: str = "en") -> dict:
    """The Equations panel as the page draws it (assets/mathml.js): every equation of
    :func:`equation_sections` as MathML elements (:func:`.mathml.mathml_tree`).

    Parameters
    ----------
    bundle : Bundle
        The state's core results; its ``equations`` part is used.
    lang : str
        "en" or "ja"; anything else reads English.

    Returns
    -------
    dict
        ``intro`` (words) and ``sections``: per :class:`Section` its ``key``, ``title``
        and ``items`` in reading order, each ``{"math": elements, "tag": "2·10"}`` (a
        display equation and the paper's number, "" where it has none), ``{"note":
        words}`` after its equation, or ``{"erratum": [words or elements, ...]}`` (the
        sentence of :func:`erratum_parts`) after the equations it corrects.
    """
    sections = []
    for sec in equation_sections(bundle, lang):
        items: list[dict] = []
        for eq in sec.symbolic + sec.substituted:
            items.append({"math": mathml_tree(eq.tex, "block"), "tag": eq.tag})
            if eq.note:
                items.append({"note": eq.note})
        items += [{"erratum": [mathml_tree(value) if kind == "tex" else value
                               for kind, value in erratum_parts(key, lang)]}
                  for key in sec.errata]
        sections.append({"key": sec.key, "title": sec.title, "items": items})
    return {"intro": tr(lang, "eq_intro"), "sections": sections}


# ------------------------------------------------------------------------------ docs/errata.md

#: The lines around the table of docs/errata.md that :func:`errata_doc` writes.
ERRATA_DOC_BEGIN = ("<!-- The table is written from ERRATA in suspdash/ui/equations.py by "
                    "scripts/errata_md.py: edit it there. -->")
ERRATA_DOC_END = "<!-- End of the table written by scripts/errata_md.py. -->"


def _cell(text: str) -> str:
    return text.replace("|", r"\|")     # a pipe ends a cell, in a code span too (GFM)


def errata_table_markdown() -> str:
    """docs/errata.md's table of :data:`ERRATA`: where, the printed and the corrected form
    (TeX as GitHub's ``$`…`$`` math), why (the English of the page, and more) and the test
    of tests/test_errata.py that establishes it."""
    rows = ["| eq. | printed | corrected | why | test |", "|---|---|---|---|---|"]
    for key, e in ERRATA.items():
        why = tr("en", e.why) + (" " + e.detail if e.detail else "")
        rows.append(f"| {_cell(key)} | $`{_cell(e.printed)}`$ | $`{_cell(e.correct)}`$ "
                    f"| {_cell(why)} | `{e.test}` |")
    return "\n".join(rows) + "\n"


def errata_doc(text: str) -> str:
    """``text`` (docs/errata.md) with the table between its two marker lines written anew
    by :func:`errata_table_markdown`; ValueError if a marker is missing."""
    head, begin, rest = text.partition(ERRATA_DOC_BEGIN)
    _, end, tail = rest.partition(ERRATA_DOC_END)
    if not begin or not end:
        raise ValueError("docs/errata.md has lost the marker lines around its table: "
                         f"{ERRATA_DOC_BEGIN!r} and {ERRATA_DOC_END!r}")
    # blank lines around the table: an HTML comment next to it would end or start a block
    return head + begin + "\n\n" + errata_table_markdown() + "\n" + end + tail

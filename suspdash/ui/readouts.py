"""Live results → the readout panel (plain Dash components)."""

from __future__ import annotations

import math

from dash import html

from .format import fmt, fmt_pole
from .i18n import tr
from .results import LiveResults

#: The readout's word for each damping regime of the closed loop (RegulatorResult.regime).
READOUT_REGIME = {"under": "ro_under", "critical": "ro_critdamped", "over": "ro_over"}


def _row(label, unit, *cells):
    return html.Tr([html.Th(label, scope="row"), *[html.Td(c) for c in cells],
                    html.Td(unit, className="unit")])


def _change(new: float, old: float) -> str:
    if not (math.isfinite(new) and math.isfinite(old)) or old == 0:
        return "–"
    pct = 100.0 * (new - old) / old
    return f"{pct:+.1f} %".replace("-", "−")


def _rows(res: LiveResults, lang: str) -> tuple[list, list]:
    """(label, unit, value cells) of the regulator table and of the comparison table."""
    r, ba = res.reg, res.params.ba
    crit = res.critical_ba
    if math.isinf(crit):
        crit_text = tr(lang, "ro_crit_never")
    elif crit == 0:
        crit_text = tr(lang, "ro_crit_zero")
    else:
        crit_text = fmt(crit)
    regime = tr(lang, READOUT_REGIME[r.regime])         # the sign of (3·6)'s discriminant
    lam1, lam2 = complex(r.poles[0]), complex(r.poles[1])
    reg_rows = [
        ("b/a", "kg²", [tr(lang, "ro_off") if ba == 0 else fmt(ba)]),
        ("k₁ (3·2)", "N/m", [fmt(float(r.k1))]),
        ("k₂ (3·2)", "N·s/m", [fmt(float(r.k2))]),
        ("κ₁ = k₁/(mω²) (3·3)", "–", [fmt(float(r.kappa1))]),
        ("κ₂ = k₂/(2ζmω) (3·3)", "–", [fmt(float(r.kappa2))]),
        ("f_q (3·8)", "Hz", [fmt(float(r.f_q))]),
        ("ζ_q (3·9)", "–", [fmt(float(r.zeta_q))]),
        ("f_dq (3·10)", "Hz", [fmt(float(r.f_dq))]),
        (tr(lang, "ro_poles"), "rad/s", [f"{fmt_pole(lam1)},  {fmt_pole(lam2)}  ({regime})"]),
        (tr(lang, "ro_critical"), "kg²", [crit_text]),
    ]
    mc, mu = res.m_controlled, res.m_uncontrolled
    pairs = [
        (tr(lang, "ro_peak_acc"), "m/s²", mc.peak_acceleration, mu.peak_acceleration),
        (tr(lang, "ro_rms_acc"), "m/s²", mc.rms_acceleration, mu.rms_acceleration),
        (tr(lang, "ro_stroke"), "mm", 1e3 * mc.peak_stroke, 1e3 * mu.peak_stroke),
        (tr(lang, "ro_peak_u"), "N", mc.peak_control, mu.peak_control),
        (tr(lang, "ro_settling"), "s", mc.settling_time, mu.settling_time),
    ]
    window = tr(lang, "ro_window")      # a settling time beyond the plotted window
    cmp_rows = [(name, unit, [window if math.isinf(c) else fmt(c),
                              window if math.isinf(p) else fmt(p), _change(c, p)])
                for name, unit, c, p in pairs]
    return reg_rows, cmp_rows


def readouts(res: LiveResults, lang: str = "en") -> list:
    """Regulator values and the controlled-vs-passive comparison tables, in ``lang``."""
    reg_rows, cmp_rows = _rows(res, lang)
    return [
        html.Table(className="readout-table", id="readout-regulator", children=[
            html.Caption(tr(lang, "ro_regulator")),
            html.Tbody([_row(label, unit, *cells) for label, unit, cells in reg_rows])]),
        html.Table(className="readout-table", id="readout-compare", children=[
            html.Caption(tr(lang, "ro_response")),
            html.Thead(html.Tr([html.Th(""), html.Th(tr(lang, "ro_regulated")),
                                html.Th(tr(lang, "ro_passive")), html.Th(tr(lang, "ro_change")),
                                html.Th("")])),
            html.Tbody([_row(label, unit, *cells) for label, unit, cells in cmp_rows])]),
    ]


#: The cells a b/a step leaves as they are: (table, row, cell) of the critical b/a and
#: of the passive column (they follow m, f_n, ζ, f_in and Z only).
PASSIVE_CELLS = frozenset({(0, 9, 0)} | {(1, i, 1) for i in range(5)})


def readout_updates(res: LiveResults, lang: str = "en",
                    passive: bool = True) -> list[tuple[tuple, str]]:
    """(location, text) of the value cells of :func:`readouts`, for a ``dash.Patch``;
    without :data:`PASSIVE_CELLS` when ``passive`` is False (the passive system and
    the pulse are unchanged, so those cells already say what they would).

    The tables' shape depends on the language only, so after the first render a change
    resends the values (about half the bytes, and React touches only the text). The
    locations follow :func:`readouts`: table → Tbody (after Caption, and Thead in the
    second) → row → value cell (after the row's label).
    """
    out = []
    for table, (rows, body) in enumerate(zip(_rows(res, lang), (1, 2), strict=True)):
        for i, (_, _, cells) in enumerate(rows):
            for j, text in enumerate(cells):
                if passive or (table, i, j) not in PASSIVE_CELLS:
                    out.append(((table, "props", "children", body, "props", "children", i,
                                 "props", "children", 1 + j, "props", "children"), text))
    return out

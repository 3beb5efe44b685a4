"""Results → the readout panel (plain Dash components)."""

from __future__ import annotations

import math

from dash import html

from .figures import Results
from .format import fmt, fmt_pole


def _row(label, unit, *cells, cls=None):
    return html.Tr([html.Th(label, scope="row"), *[html.Td(c) for c in cells],
                    html.Td(unit, className="unit")], className=cls)


def _change(new: float, old: float) -> str:
    if not (math.isfinite(new) and math.isfinite(old)) or old == 0:
        return "–"
    pct = 100.0 * (new - old) / old
    return f"{pct:+.1f} %".replace("-", "−")


def readouts(res: Results) -> list:
    """Regulator values and the controlled-vs-passive comparison tables."""
    r, ba = res.reg, res.params["ba"]
    crit = res.critical_ba
    if math.isinf(crit):
        crit_text = "never (ζ = 0: ζ_q < 1/√2)"
    elif crit == 0:
        crit_text = "0 (ζ ≥ 1: passive poles already real)"
    else:
        crit_text = fmt(crit)
    regime = ("underdamped" if float(r.f_dq) > 0 else
              "critically damped" if float(r.zeta_q) == 1 else "overdamped")
    lam1, lam2 = complex(r.poles[0]), complex(r.poles[1])
    reg_rows = [
        _row("b/a", "kg²", "0 (regulator off)" if ba == 0 else fmt(ba)),
        _row("k₁ (3·2)", "N/m", fmt(float(r.k1))),
        _row("k₂ (3·2)", "N·s/m", fmt(float(r.k2))),
        _row("κ₁ = k₁/(mω²) (3·3)", "–", fmt(float(r.kappa1))),
        _row("κ₂ = k₂/(2ζmω) (3·3)", "–", fmt(float(r.kappa2))),
        _row("f_q (3·8)", "Hz", fmt(float(r.f_q))),
        _row("ζ_q (3·9)", "–", fmt(float(r.zeta_q))),
        _row("f_dq (3·10)", "Hz", fmt(float(r.f_dq))),
        _row("λ₁, λ₂ (3·6)", "rad/s", f"{fmt_pole(lam1)},  {fmt_pole(lam2)}  ({regime})"),
        _row("critical b/a (3·7)", "kg²", crit_text),
    ]
    mc, mu = res.m_controlled, res.m_uncontrolled
    pairs = [
        ("peak |ẋ₂|", "m/s²", mc.peak_acceleration, mu.peak_acceleration),
        ("RMS ẋ₂ (over the plotted window)", "m/s²", mc.rms_acceleration, mu.rms_acceleration),
        ("stroke, peak |x₁|", "mm", 1e3 * mc.peak_stroke, 1e3 * mu.peak_stroke),
        ("peak control force |u|", "N", mc.peak_control, mu.peak_control),
        ("settling time (2 % of peak ẋ₂)", "s", mc.settling_time, mu.settling_time),
    ]
    cmp_rows = [_row(name, unit, fmt(c), fmt(p), _change(c, p)) for name, unit, c, p in pairs]
    for row, (_, _, c, _) in zip(cmp_rows[-1:], pairs[-1:], strict=True):
        if math.isinf(c):
            row.children[1].children = "> window"
    if math.isinf(mu.settling_time):
        cmp_rows[-1].children[2].children = "> window"
    return [
        html.Table(className="readout-table", id="readout-regulator", children=[
            html.Caption("Regulator at the current b/a"),
            html.Tbody(reg_rows)]),
        html.Table(className="readout-table", id="readout-compare", children=[
            html.Caption("Response to the half-sine force"),
            html.Thead(html.Tr([html.Th(""), html.Th("regulated"), html.Th("passive"),
                                html.Th("change"), html.Th("")])),
            html.Tbody(cmp_rows)]),
    ]

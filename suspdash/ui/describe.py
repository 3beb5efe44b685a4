"""Text alternatives of the plots: what each graph shows and its key numbers, in words.

Pure functions of the results step's bundle parts (:class:`.results.LiveResults`,
:class:`.results.DesignResults`): they call no core function. The callbacks send the
strings to the ``aria-label`` of each graph's box (a ``role="figure"``), so a screen
reader user hears the numbers a sighted one reads off the plot.
"""

from __future__ import annotations

import math

import numpy as np

from .design import FORM_NAMES
from .format import fmt, fmt_pole
from .i18n import tr
from .readouts import _change
from .results import FREQS, SWEEP_BA, DesignResults, LiveResults

__all__ = ["DESIGN_GRAPHS", "LIVE_GRAPHS", "design_alts", "live_alts"]

LIVE_GRAPHS = ("locus", "kappa", "accel")
DESIGN_GRAPHS = ("locus", "accel", "weighted", "frequency")
#: The b/a range the locus and κ plots sweep, as every b/a is written.
SWEPT = {"lo": fmt(float(SWEEP_BA[0])), "hi": fmt(float(SWEEP_BA[-1]))}


def _poles(poles) -> str:
    """λ₁, λ₂ as read in the readouts: '−1.885 + 5.993i, −1.885 − 5.993i'."""
    return ", ".join(fmt_pole(complex(p)) for p in np.ravel(poles))


def critical_text(crit: float, lang: str) -> str:
    """The sentence on the critical b/a (3·7): where the poles meet, or why they never do."""
    if crit == 0:
        return tr(lang, "alt_critical_none", text=tr(lang, "ro_crit_zero"))
    if not math.isfinite(crit):
        return tr(lang, "alt_critical_none", text=tr(lang, "ro_crit_never"))
    return tr(lang, "alt_critical", ba=fmt(crit))


def locus_alt(res: LiveResults, lang: str = "en") -> str:
    ba = res.params.ba
    now = (tr(lang, "alt_off") if ba == 0
           else tr(lang, "alt_locus_now", ba=fmt(ba), poles=_poles(res.reg.poles)))
    return tr(lang, "alt_locus", title=tr(lang, "locus_title"), now=now, **SWEPT,
              passive=_poles(res.passive.poles),
              critical=critical_text(res.critical_ba, lang))


def kappa_alt(res: LiveResults, lang: str = "en") -> str:
    return tr(lang, "alt_kappa", title=tr(lang, "kappa_title"), ba=fmt(res.params.ba), **SWEPT,
              k1=fmt(float(res.reg.kappa1)), k2=fmt(float(res.reg.kappa2)))


def accel_alt(res: LiveResults, lang: str = "en") -> str:
    p, mc, mu = res.params, res.m_controlled, res.m_uncontrolled
    head = dict(title=tr(lang, "accel_title"), f_in=fmt(p.f_in), Z=fmt(p.Z))
    if p.ba == 0:
        return tr(lang, "alt_accel_off", **head, passive=fmt(mu.peak_acceleration))
    return tr(lang, "alt_accel", **head, ctrl=fmt(mc.peak_acceleration),
              passive=fmt(mu.peak_acceleration),
              change=_change(mc.peak_acceleration, mu.peak_acceleration))


def live_alts(res: LiveResults, lang: str = "en") -> dict[str, str]:
    """The live tab's text alternatives, by graph (:data:`LIVE_GRAPHS`)."""
    return {"locus": locus_alt(res, lang), "kappa": kappa_alt(res, lang),
            "accel": accel_alt(res, lang)}


def _peak(h: np.ndarray) -> tuple[str, str]:
    """The largest finite |H| over FREQS and its frequency, formatted."""
    finite = np.isfinite(h)
    if not finite.any():
        return "∞", "–"
    i = int(np.argmax(np.where(finite, h, -np.inf)))
    return fmt(float(h[i])), fmt(float(FREQS[i]))


def design_alts(d: DesignResults, lang: str = "en") -> dict[str, str]:
    """The Design tab's text alternatives, by graph (:data:`DESIGN_GRAPHS`): the chosen
    formulation against the paper's regulator and the passive system."""
    form = tr(lang, FORM_NAMES[d.settings.form])
    three = lambda values: dict(zip(("chosen", "paper", "passive"),  # noqa: E731
                                    (fmt(float(v)) for v in values), strict=True))
    (hc, fc), (hp, fp), (hq, fq) = _peak(d.h_chosen), _peak(d.h_paper), _peak(d.h_passive)
    return {
        "locus": tr(lang, "d_alt_locus", title=tr(lang, "d_locus_title"), form=form,
                    ba=fmt(d.params.ba), chosen=_poles(d.chosen.poles),
                    paper=_poles(d.paper.poles), passive=_poles(d.passive.poles)),
        "accel": tr(lang, "d_alt_accel", title=tr(lang, "d_accel_title"), form=form,
                    **three(m.peak_acceleration for m in d.metrics)),
        "weighted": tr(lang, "d_alt_weighted", title=tr(lang, "d_weighted_title"), form=form,
                       **three(c.a_w for c in d.comfort)),
        "frequency": tr(lang, "d_alt_frequency", title=tr(lang, "d_freq_title"), form=form,
                        chosen=hc, f_chosen=fc, paper=hp, f_paper=fp, passive=hq,
                        f_passive=fq),
    }

"""The b/a family: what the live tab shows at each position of the b/a slider.

When ζ, m, f_n, f_in or Z settle, the server computes, with the same functions that draw
a server step, everything a b/a step changes at each of the slider's :data:`EXPONENTS`
(101 positions, 0.1 decade apart): the locus' and the κ plot's current markers and
labels, the regulated waveform on one shared time grid, the readouts, the text
alternatives, the b/a label and box. The browser then draws a b/a key press, drag move
or sweep frame on a position by selecting that position (assets/family.js): no request,
and no number of its own. A b/a off the positions (typed in the box), or a step before
the family has arrived, is the server's.

The waveforms are drawn on the samples of the live grid (:func:`.results.response_grid`)
that :func:`decimate` keeps: every position's regulated waveform and the passive one,
drawn through them, stay within :data:`TOLERANCE` of their peak; the values are float32,
as a server step sends them (a hover shows them). At most :data:`MAX_SAMPLES` samples
keep the family under :data:`MAX_BYTES` on the wire: a state whose waveforms need more
(a fast oscillation over a long window) gets a family without positions, and its b/a
steps stay the server's, drawn exactly, rather than drawn wrong.
"""

from __future__ import annotations

import numpy as np

from . import present as present_style
from .describe import live_alts
from .figures import kappa_updates, locus_updates
from .i18n import tr
from .memo import Memo
from .plotkit import pack, pack2
from .readouts import readout_data
from .results import Bundle
from .state import BA_SLIDER_STEP, ba_from_exponent, ba_label
from .urlstate import format_number

__all__ = ["EXPONENTS", "FAMILIES", "MAX_BYTES", "MAX_SAMPLES", "TOLERANCE",
           "b_a_family", "decimate", "family_key", "make_family"]

#: The b/a slider's positions, log₁₀(b/a / kg²).
STEP = BA_SLIDER_STEP
EXPONENTS = tuple(round(k * STEP, 10) for k in range(round(10 / STEP) + 1))
#: The waveforms' drawn error the samples aim at, as a share of each waveform's peak.
TOLERANCE = 5e-3
#: At most this many samples per waveform (101 × 280 × 4 bytes of float32).
MAX_SAMPLES = 280
#: The family's budget on the wire (compressed), per settle [bytes].
MAX_BYTES = 150_000


def family_key(params: dict, lang: str, present: bool) -> list:
    """What a family depends on: every parameter but b/a, the language and the style."""
    return [params["m"], params["f_n"], params["zeta"], params["f_in"], params["Z"], lang,
            bool(present)]


def decimate(t: np.ndarray, curves: np.ndarray, tol: float = TOLERANCE,
             limit: int = MAX_SAMPLES) -> np.ndarray | None:
    """Indices of ``t`` to draw ``curves`` (rows) through: the two ends, then, gap by gap,
    the sample of largest error, until every curve, drawn linearly through the kept
    samples, is within ``tol`` of its peak; None if that takes more than ``limit``."""
    peak = np.max(np.abs(curves), axis=1, keepdims=True)
    scaled = curves / np.where(peak > 0, peak, 1.0)
    keep = np.zeros(t.size, bool)
    keep[[0, -1]] = True
    while True:
        idx = np.flatnonzero(keep)
        gap = np.clip(np.searchsorted(idx, np.arange(t.size), side="right") - 1, 0,
                      idx.size - 2)
        a, b = idx[gap], idx[gap + 1]
        w = (t - t[a]) / (t[b] - t[a])
        err = np.max(np.abs(scaled[:, a] * (1 - w) + scaled[:, b] * w - scaled), axis=0)
        room = limit - idx.size
        if err.max() <= tol:
            return idx
        if room <= 0:
            return None
        order = np.lexsort((-err, gap))                 # by gap, the worst first
        first = np.ones(order.size, bool)
        first[1:] = gap[order][1:] != gap[order][:-1]
        worst = order[first]
        worst = worst[err[worst] > tol]
        worst = worst[np.argsort(-err[worst])][:room]    # the worst gaps first
        keep[worst] = True


def _ops(items: list, present: bool) -> list:
    """(path, value) updates as JSON pairs, restyled for presentation mode."""
    if present:
        items = present_style.updates(items)
    return [[list(path), value] for path, value in items]


def b_a_family(params: dict, lang: str = "en", present: bool = False) -> dict:
    """The b/a family of a state (its b/a is not used), as the browser selects from it
    (:func:`make_family`, once per worker process and state: :data:`FAMILIES`)."""
    return FAMILIES.get(tuple(family_key(params, lang, present)))


def _make_from_key(key: tuple) -> dict:
    m, f_n, zeta, f_in, Z, lang, present = key
    return make_family({"m": m, "f_n": f_n, "zeta": zeta, "f_in": f_in, "Z": Z}, lang, present)


#: The b/a families made, per worker process (about 2 MB a family): every page that opens
#: one link (a class following its teacher, each visit of the default state) asks for the
#: same; a family is only read once made (the callback's answer is written from it).
FAMILIES: Memo[dict] = Memo(_make_from_key, maxsize=4)


def make_family(params: dict, lang: str = "en", present: bool = False) -> dict:
    """The b/a family of a state (its b/a is not used), as the browser selects from it.

    Returns a JSON-ready dict: ``key`` (:func:`family_key`), the positions (``x0``,
    ``dx``, ``n``), per position the b/a [kg²], its box text and label, the locus' and
    the κ plot's updates, the waveform's name, the readouts and the text alternatives;
    the drawn samples' times ``t`` [s] and the passive waveform ``passive`` there
    and the regulated ones ``y`` (rows: positions) [m/s²], float32. ``n`` is 0 (no
    positions) where :func:`decimate` finds no samples.
    """
    bas = [ba_from_exponent(x) for x in EXPONENTS]
    results = [Bundle.of(dict(params, ba=ba)).live for ba in bas]
    first = results[0]
    t = first.controlled.t
    waves = np.array([r.controlled.acceleration for r in results])
    idx = decimate(t, np.vstack([waves, first.uncontrolled.acceleration]))
    key = family_key(params, lang, present)
    if idx is None:        # too fast a waveform to draw from samples: the server draws
        return {"key": key, "x0": EXPONENTS[0], "dx": STEP, "n": 0}
    return {
        "key": key,
        "x0": EXPONENTS[0], "dx": STEP, "n": len(EXPONENTS),
        "ba": bas, "box": [format_number(ba) for ba in bas],
        "label": [ba_label(ba, lang) for ba in bas],
        "locus": [_ops(locus_updates(r, False, lang), present) for r in results],
        "kappa": [_ops(kappa_updates(r, False, lang), present) for r in results],
        "name": tr(lang, "with_regulator"),
        "readouts": [readout_data(r, lang) for r in results],
        "alts": [live_alts(r, lang) for r in results],
        "t": pack(t[idx]), "passive": pack(first.uncontrolled.acceleration[idx]),
        "y": pack2(waves[:, idx]),
    }

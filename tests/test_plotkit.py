"""The plot kit's layout pieces: titles wrapped to a phone's width, the decade axes."""

from __future__ import annotations

import itertools
import re

import numpy as np
import pytest

from suspdash.ui import plotkit as pk
from suspdash.ui.design import SPECTRUM_DECADES, spectrum_range
from suspdash.ui.paper import paper_figures
from suspdash.ui.results import Bundle
from suspdash.ui.urlstate import defaults


def lines(text):
    return text.split("<br>")


@pytest.mark.parametrize("title", [
    "Fig. 4-2  Acceleration ẋ₂: b/a = 1×10⁵ kg², f_in = 0.5 Hz (4·3)",
    "図4-6  ばね上加速度 ẋ₂: b/a = 10000 kg², f_in = 2 Hz (4·3)",
    "Frequency response |ẋ₂/f| and the pulse's spectrum",
    "図3-7  b/a = 1×10⁵ kg² での ζ に対する κ₂, ζ_q (3·3), (3·9)",
])
def test_a_long_title_breaks_into_lines_that_fit_at_sensible_places(title):
    wrapped = pk.wrap(title)
    assert len(lines(wrapped)) >= 2
    assert all(pk.text_em(line) <= pk.TITLE_EM for line in lines(wrapped)), wrapped
    assert " ".join(" ".join(lines(wrapped)).split()) == " ".join(title.split())
    for line in lines(wrapped):                  # never "=" or a unit at an end
        assert not line.endswith(("=", "10⁵", "10000")), wrapped
        assert not line.startswith(("=", "kg", "Hz", "に")), wrapped


def test_a_short_title_is_left_alone():
    assert pk.wrap("Pole locus over b/a (3·6)") == "Pole locus over b/a (3·6)"


def test_equation_numbers_stay_together():
    assert pk.wrap("Fig. 2-1  v, w against b/a (2·7), (2·8)").endswith("<br>(2·7), (2·8)")


def test_every_paper_title_fits_a_phone_in_both_languages():
    bundle = Bundle.of(defaults())
    for lang in ("en", "ja"):
        for f in paper_figures(bundle, lang):
            text = f.figure["layout"]["title"]["text"]
            assert all(pk.text_em(line) <= pk.TITLE_EM for line in lines(text)), text


def test_the_spectrum_axis_shows_decades_below_its_peak_whatever_its_zeros():
    spectrum = np.array([0.0, 3e-17, 2.0, 1.0, 0.0, 1e-3])
    lo, hi = spectrum_range(spectrum)
    assert hi - lo == pytest.approx(SPECTRUM_DECADES + 0.2)
    assert lo < np.log10(1e-3) and hi > np.log10(2.0)


# Machado, Oliveira & Fernandes (2009), severity 1: linear-RGB simulation matrices.
CVD = {
    "protanopia": [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216],
                   [-0.003882, -0.048116, 1.051998]],
    "deuteranopia": [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413],
                     [-0.011820, 0.042940, 0.968881]],
    "tritanopia": [[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602],
                   [0.004733, 0.691367, 0.303900]],
    "none": np.eye(3).tolist(),
}


def _lab(linear_rgb):
    """CIELAB (D65) of a linear-RGB colour."""
    xyz = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722],
                    [0.0193, 0.1192, 0.9505]]) @ np.clip(linear_rgb, 0, 1)
    t = xyz / np.array([0.9505, 1.0, 1.089])
    f = np.where(t > 0.008856, np.cbrt(t), 7.787 * t + 16 / 116)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


def _linear(color: str):
    from plotly.colors import hex_to_rgb, unlabel_rgb

    c = np.asarray(unlabel_rgb(color) if color.startswith("rgb") else hex_to_rgb(color)) / 255
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


@pytest.mark.parametrize("deficiency", list(CVD))
def test_the_locus_decade_colours_are_never_the_critical_green(deficiency):
    from suspdash.ui import figures

    sim = np.asarray(CVD[deficiency])
    green = _lab(sim @ _linear(figures.GREEN))
    marks = [_lab(sim @ _linear(c)) for c in figures.MARK_COLORS]
    assert min(float(np.linalg.norm(green - m)) for m in marks) > 30
    # the key's decades stay in order of lightness, so they read as a scale
    chips = re.findall(r"color:([^']+)'", figures.COLOR_KEYS["en"]["text"])
    key = [_lab(sim @ _linear(c)) for c in chips]
    assert len(key) == 6 and all(b[0] > a[0] for a, b in itertools.pairwise(key))


def test_updates_on_a_patch_are_the_operations_dash_s_proxy_records():
    """apply_updates writes a Patch's Assign operations itself: they must be what
    ``patch[a][b] = value`` records, also under a Patch of a sub-location."""
    from dash import Patch

    updates = [(("data", 1, "y"), {"dtype": "f4", "bdata": "AAAA"}),
               (("layout", "shapes"), [{"type": "path"}]), (("layout", "title", "text"), "x")]
    for location in ([], ["figure"]):
        ours = pk.apply_updates(Patch(location=list(location)), updates)
        theirs = Patch(location=list(location))
        for path, value in updates:
            node = theirs
            for key in path[:-1]:
                node = node[key]
            node[path[-1]] = value
        assert ours.to_plotly_json() == theirs.to_plotly_json()
    plain = pk.apply_updates({"data": [{}, {"y": 0}], "layout": {"title": {}}}, updates)
    assert plain["data"][1]["y"]["bdata"] == "AAAA" and plain["layout"]["title"]["text"] == "x"


@pytest.mark.parametrize("deficiency", list(CVD))
def test_the_line_colours_stay_apart_with_every_colour_vision_deficiency(deficiency):
    """Curves told apart by colour (and dash): every two line colours at least ΔE 10
    apart (CIELAB) as a protan-, deutan- or tritanope sees them, and as everyone does."""
    sim = np.asarray(CVD[deficiency])
    labs = {c: _lab(sim @ _linear(c)) for c in pk.LINE_COLORS}
    gaps = {(a, b): float(np.linalg.norm(labs[a] - labs[b]))
            for a, b in itertools.combinations(pk.LINE_COLORS, 2)}
    assert min(gaps.values()) >= 10, sorted(gaps.items(), key=lambda kv: kv[1])[:3]

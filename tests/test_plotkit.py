"""The plot kit's layout pieces: titles wrapped to a phone's width, the decade axes."""

from __future__ import annotations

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
    "Frequency response |ẍ₂/f| and the pulse's spectrum",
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

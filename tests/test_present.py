"""Presentation mode's restyling: large type and thick lines, the data untouched."""

from __future__ import annotations

import copy

from suspdash.ui import present
from suspdash.ui.callbacks import update
from suspdash.ui.figures import accel_base, kappa_base, locus_base
from suspdash.ui.urlstate import defaults, encode_query

LAYOUT_VALUES = [0.3, 300.0, 1.0, 5.0, 2.0]


def test_fonts_and_lines_grow_and_the_figure_is_a_copy():
    for base in (locus_base("en"), kappa_base("ja"), accel_base("en")):
        before = copy.deepcopy(base)
        fig = present.figure(base)
        assert base == before                                     # not modified
        layout = fig["layout"]
        assert layout["font"]["size"] >= present.BASE
        assert layout["title"]["font"]["size"] == present.TITLE >= 20
        for key, ax in layout.items():
            if key.startswith(("xaxis", "yaxis")):
                assert ax["tickfont"]["size"] >= 16, key
        for old, new in zip(base["data"], fig["data"], strict=True):
            assert {k: v for k, v in new.items() if k not in ("line", "marker")} == \
                {k: v for k, v in old.items() if k not in ("line", "marker")}
            if "width" in old.get("line", {}):
                assert new["line"]["width"] == old["line"]["width"] * present.LINE_SCALE
        flat = layout["title"]["text"].replace("<br>", " ")           # rewrapped, same words
        assert flat == base["layout"]["title"]["text"].replace("<br>", " ")


def test_the_patches_labels_are_restyled_too():
    notes = [{"text": "current", "font": {"color": "red", "size": 13}}]
    (path, value), = present.updates([(("layout", "annotations"), notes)])
    assert path == ("layout", "annotations") and value[0]["font"] == {"color": "red",
                                                                       "size": 16}
    assert notes[0]["font"]["size"] == 13                          # not modified
    data = [(("data", 1, "y"), [1.0, 2.0])]
    assert present.updates(data) == data


def test_present_in_the_link_styles_the_first_render_and_the_link_keeps_it():
    query = encode_query(defaults(), present="1")
    assert query.endswith("&present=1")
    out = update("url.search", query, LAYOUT_VALUES, [None] * 5, 29.42, ["on"], None)
    assert out["page_class"] == "page present" and out["present_pressed"] == "true"
    assert out["figures"]["kappa"]["layout"]["title"]["font"]["size"] == present.TITLE
    assert out["store"]["present"] is True
    # the button turns it off: the link loses present=1 and the figures are redrawn plain
    off = update("present-button.n_clicks", query, LAYOUT_VALUES, [None] * 5, 29.42, ["on"],
                 out["store"])
    assert off["url"] == encode_query(defaults()) and off["page_class"] == "page"
    assert off["figures"]["kappa"]["layout"]["title"]["font"]["size"] < present.TITLE

"""English/日本語: every string exists in both languages, and the Japanese has no English left."""

from __future__ import annotations

import re
import string

import pytest

from suspdash.ui import ids
from suspdash.ui.callbacks import translate, update
from suspdash.ui.i18n import TEXT, tr
from suspdash.ui.layout import build_layout
from suspdash.ui.urlstate import PRESETS, defaults, encode_query, parse_choices, parse_query

#: ASCII words that are names, units or symbols in both languages.
ALLOWED_WORDS = {"suspdash", "CSV", "JSON", "HTML", "zip", "Fig", "docs", "errata", "RMS", "ISO",
                 "VDV", "MTVV",
                 "rad", "Hz", "kg", "N", "s", "m",
                 "sin", "cos", "sinh", "cosh"}
ENGLISH_WORD = re.compile(r"[A-Za-z]{3,}")


def english_words(text: str) -> set[str]:
    text = re.sub(r"docs/errata\.md|\{\w+\}", "", text)   # paths and placeholders
    return {w for w in ENGLISH_WORD.findall(text) if w not in ALLOWED_WORDS}


def placeholders(text: str) -> set[str]:
    return {name for _, name, _, _ in string.Formatter().parse(text) if name}


@pytest.mark.parametrize("key", sorted(TEXT))
def test_every_string_has_both_languages_with_the_same_placeholders(key):
    en, ja = TEXT[key]
    assert en.strip() and ja.strip()
    assert placeholders(en) == placeholders(ja), key


@pytest.mark.parametrize("key", sorted(TEXT))
def test_the_japanese_has_no_english_word_left(key):
    assert not english_words(TEXT[key][1]), (key, TEXT[key][1])


def test_unknown_language_falls_back_to_english():
    assert tr("fr", "parameters") == "Parameters"
    assert tr("ja", "parameters") == "パラメータ"


def _i18n_keys(node) -> list[str]:
    found = []
    if isinstance(node, (list, tuple)):
        for child in node:
            found += _i18n_keys(child)
        return found
    if not hasattr(node, "to_plotly_json"):
        return found
    nid = getattr(node, "id", None)
    if isinstance(nid, dict) and nid.get("type") == ids.I18N:
        found.append(nid["key"])
    return found + _i18n_keys(getattr(node, "children", None))


def test_the_language_callback_translates_every_span_of_the_layout():
    keys = _i18n_keys(build_layout())
    assert len(keys) >= 15 and len(set(keys)) == len(keys)
    for lang in ("en", "ja"):
        texts, labels, titles, *tabs, toggle, speeds, forms, wk = translate(
            lang, keys, [*PRESETS, "defaults"])
        assert texts == [tr(lang, k) for k in keys]
        assert len(labels) == len(titles) == len(PRESETS) + 1
        everything = " ".join([*texts, *labels, *titles, *tabs,
                               *[o["label"] for o in toggle + speeds + forms + wk]])
        if lang == "ja":
            assert not english_words(everything), english_words(everything)
        else:
            assert "Parameters" in everything and "Fig. 4-2" in labels


def test_choices_in_the_link():
    assert parse_choices("?lang=ja&view=paper") == ({"lang": "ja", "view": "paper"}, [])
    assert parse_choices("") == ({"lang": "en", "view": "live"}, [])
    choices, messages = parse_choices("?lang=fr&view=3d")
    assert choices == {"lang": "en", "view": "live"}
    assert messages == ["lang = 'fr' rejected: allowed en, ja; using en",
                        "view = '3d' rejected: allowed live, paper, equations, design; using live"]
    _, messages_ja = parse_choices("?lang=ja&view=3d")
    assert messages_ja[0].startswith("view = '3d' は無効です")
    # only the non-default choices are written, after the numbers
    assert encode_query(defaults(), lang="ja", view="paper").endswith("&lang=ja&view=paper")
    assert encode_query(defaults(), lang="en", view="live") == encode_query(defaults())
    # a link that holds only choices takes the default numbers silently
    assert parse_query("?lang=ja") == (defaults(), [])


def test_rejected_values_are_named_in_japanese():
    _, messages = parse_query("?zeta=abc&m=300&fn=1&ba=1e5&fin=2&Z=29.42", "ja")
    assert messages == ["ζ = 'abc' は範囲外または無効です: 許容範囲 0 〜 2 (無次元); "
                        "初期値 0.3 を使います"]


def test_the_callback_speaks_the_links_language():
    out = update(None, "?zeta=abc&m=300&fn=1&ba=1e5&fin=2&Z=29.42&lang=ja",
                 [0.3, 300, 1, 5, 2], [None] * 5, 29.42, ["on"], None)
    readouts, message, _ba_label, store, lang, view = out[11:17]
    assert lang == "ja" and view == "live" and store["lang"] == "ja"
    assert "受け付けられなかった値があります" in str(message)
    assert "現在の b/a のレギュレータ" in str(readouts)
    figure = out[8]
    assert figure["layout"]["title"]["text"] == tr("ja", "locus_title")


@pytest.mark.parametrize("key", sorted(TEXT))
def test_both_languages_hold_the_same_numbers(key):
    """A number in only one language would change what a class reads when it switches."""
    en, ja = TEXT[key]
    numbers = lambda s: sorted(re.findall(r"\d+(?:\.\d+)?", s))  # noqa: E731
    assert numbers(en) == numbers(ja), key

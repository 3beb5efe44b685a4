"""English/日本語: every string exists in both languages, and the Japanese has no English left;
one table and one tr(), every key of it read somewhere and every key read defined."""

from __future__ import annotations

import ast
import re
import string
from pathlib import Path

import pytest

from app import create_app
from suspdash.ui import design, i18n, ids, layout
from suspdash.ui.callbacks import translate
from suspdash.ui.i18n import TEXT, strings, tr
from suspdash.ui.layout import build_layout
from suspdash.ui.serving import Settings
from suspdash.ui.urlstate import PRESETS, defaults, encode_query, parse_choices, parse_query
from tests.dash_page import DashPage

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
        out = translate(lang, keys, [*PRESETS, "defaults"])
        texts, labels, titles = out["texts"], out["preset_labels"], out["preset_titles"]
        tabs = list(out["tabs"].values())
        toggle, speeds, forms, wk = out["toggle"], out["speed"], out["form"], out["wk"]
        assert texts == [tr(lang, k) for k in keys]
        assert len(labels) == len(titles) == len(PRESETS) + 1
        everything = " ".join([*texts, *labels, *titles, *tabs,
                               *[o["label"] for o in toggle + speeds + forms + wk]])
        if lang == "ja":
            assert not english_words(everything), english_words(everything)
        else:
            assert "Parameters" in everything and "Fig. 4-2" in labels


def _nodes(tree):
    """Every component of a layout as Dash sends it (JSON), through every property."""
    if isinstance(tree, list):
        for item in tree:
            yield from _nodes(item)
    elif isinstance(tree, dict):
        if "props" in tree and "type" in tree:
            yield tree
        for value in tree.values():
            yield from _nodes(value)


@pytest.mark.parametrize("present", [False, True], ids=["page", "present"])
def test_the_layout_a_japanese_link_asks_for_is_in_japanese(present):
    client = create_app(Settings()).server.test_client()
    link = "https://class.example/?lang=ja&ba=1e3" + ("&present=1" if present else "")
    answer = client.get("/_dash-layout", headers={"Referer": link})
    assert "Referer" in answer.headers["Vary"]
    nodes = list(_nodes(answer.get_json()))
    by_id = {n["props"]["id"]: n["props"] for n in nodes
             if isinstance(n["props"].get("id"), str)}
    spans = [n["props"] for n in nodes
             if isinstance(n["props"].get("id"), dict) and n["props"]["id"]["type"] == ids.I18N]
    keys = [p["id"]["key"] for p in spans]
    presets = [n["props"]["id"]["index"] for n in nodes
               if isinstance(n["props"].get("id"), dict)
               and n["props"]["id"]["type"] == ids.PRESET]
    # what the language callback would write, already written
    out = translate("ja", keys, presets)
    assert len(spans) >= 15 and [p["children"] for p in spans] == out["texts"]
    assert [by_id[t]["label"] for t in (ids.TAB_LIVE, ids.TAB_PAPER, ids.TAB_EQUATIONS,
                                        ids.TAB_DESIGN)] == list(out["tabs"].values())
    assert by_id[ids.TOGGLE_CONTROL]["options"] == out["toggle"]
    assert by_id[ids.PRESENT_BUTTON]["title"] == out["present_title"]
    assert by_id[ids.LANG_SWITCH]["value"] == "ja"
    assert by_id[ids.PAGE]["className"] == ("page present" if present else "page")
    assert by_id[ids.PRESENT_BUTTON]["aria-pressed"] == ("true" if present else "false")
    # without a page that asks (or from an English one): English, as the callback's default
    for headers in ({}, {"Referer": "https://class.example/?zeta=0.4"}):
        plain = list(_nodes(client.get("/_dash-layout", headers=headers).get_json()))
        texts = [n["props"]["children"] for n in plain
                 if isinstance(n["props"].get("id"), dict)
                 and n["props"]["id"]["type"] == ids.I18N]
        assert texts == [tr("en", k) for k in keys]


def test_choices_in_the_link():
    assert parse_choices("?lang=ja&view=paper&present=1") == (
        {"lang": "ja", "view": "paper", "present": "1"}, [])
    assert parse_choices("") == ({"lang": "en", "view": "live", "present": "0"}, [])
    choices, messages = parse_choices("?lang=fr&view=3d")
    assert choices == {"lang": "en", "view": "live", "present": "0"}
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
    page = DashPage(create_app(Settings()).server.test_client(),
                    "?zeta=abc&m=300&fn=1&ba=1e5&fin=2&Z=29.42&lang=ja")
    store = page[f"{ids.VIEW_STORE}.data"]
    assert page[f"{ids.LANG_SWITCH}.value"] == "ja" and page[f"{ids.TABS}.value"] == "live"
    assert store["lang"] == "ja"
    assert "受け付けられなかった値があります" in str(page[f"{ids.MESSAGE}.children"])
    assert "現在の b/a のレギュレータ" in str(page[f"{ids.READOUTS}.data"])
    figure = page[f"{ids.GRAPH_LOCUS}.figure"]
    assert figure["layout"]["title"]["text"] == tr("ja", "locus_title")
    # and the page's own texts follow (the language callback, called by the switch)
    assert page[f"{ids.TAB_LIVE}.label"] == tr("ja", "tab_live")


@pytest.mark.parametrize("view", ["live", "paper", "design"])
def test_every_plots_toolbar_speaks_the_language_of_its_figure(view):
    """Each graph drawn gets the config of its figure's language (plotly.js names the
    toolbar's buttons in it), opened in Japanese and switched to English."""
    page = DashPage(create_app(Settings()).server.test_client(), f"?lang=ja&view={view}")
    drawn = lambda: {cid: p["config"] for cid, p in page.props.items()  # noqa: E731
                     if isinstance(p.get("figure"), dict) and p["figure"].get("data")}
    assert len(drawn()) >= 3
    assert {c["locale"] for c in drawn().values()} == {"ja"}, drawn()
    page.set(ids.LANG_SWITCH, value="en")
    assert {c["locale"] for c in drawn().values()} == {"en"}, drawn()
    assert all(sum(map(len, c["modeBarButtons"])) <= 4 for c in drawn().values())


@pytest.mark.parametrize("key", sorted(TEXT))
def test_both_languages_hold_the_same_numbers(key):
    """A number in only one language would change what a class reads when it switches."""
    en, ja = TEXT[key]
    numbers = lambda s: sorted(re.findall(r"\d+(?:\.\d+)?", s))  # noqa: E731
    assert numbers(en) == numbers(ja), key


# ---------------------------------------------------------------- one table, one tr

ROOT = Path(__file__).resolve().parent.parent
TABLE = ROOT / "suspdash" / "ui" / "i18n.py"
#: Every module of the app but the table itself.
SOURCES = [p for p in sorted((ROOT / "suspdash").rglob("*.py")) if p != TABLE] + [ROOT / "app.py"]
#: Modules that name the keys of one section without its prefix (paper.py's
#: T = strings(lang, "p_"); equations.py's tr(lang, "eq_" + …) of its sections and notes).
SHORT_NAMES = {ROOT / "suspdash" / "ui" / "paper.py": "p_",
               ROOT / "suspdash" / "ui" / "equations.py": "eq_"}
_JS_STRING = re.compile(r'"((?:[^"\\\n]|\\.)*)"|\'((?:[^\'\\\n]|\\.)*)\'')
_JS_COMMENT = re.compile(r"^\s*//.*$|/\*.*?\*/", re.MULTILINE | re.DOTALL)


def _tree(path: Path) -> ast.Module:
    return ast.parse(path.read_text(encoding="utf-8"), filename=str(path))


def _literals(tree: ast.AST) -> set[str]:
    return {n.value for n in ast.walk(tree) if isinstance(n, ast.Constant)
            and isinstance(n.value, str)}


def _constant_keys(node: ast.AST) -> list[str]:
    """The keys a key expression can take if it is spelled out (a literal, or a choice of
    literals); [] when it is computed."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return [node.value]
    if isinstance(node, ast.IfExp):
        return _constant_keys(node.body) + _constant_keys(node.orelse)
    return []


def _keys_read() -> set[str]:
    """Every string that could be a key where it is read: the string literals of the app's
    modules (with the section's prefix in the modules of SHORT_NAMES) and of assets/*.js."""
    found = set()
    for path in SOURCES:
        literals = _literals(_tree(path))
        found |= literals
        if path in SHORT_NAMES:
            found |= {SHORT_NAMES[path] + s for s in literals}
    for path in sorted((ROOT / "assets").glob("*.js")):
        code = _JS_COMMENT.sub("", path.read_text(encoding="utf-8"))
        found |= {a or b for a, b in _JS_STRING.findall(code)}
    return found


def test_every_key_is_read_somewhere():
    """A key built at run time is spelled out where it is chosen (design.FORM_NAMES,
    design.BAND_KEYS, layout.FORM_LABELS …), so a key no literal names is dead."""
    read = _keys_read()
    dead = sorted(key for key in TEXT if key not in read)
    assert not dead, f"keys of i18n.TEXT that nothing reads: {dead}"


def test_every_key_read_is_defined():
    missing = []
    for path in SOURCES:
        tree = _tree(path)
        where = path.relative_to(ROOT)
        for node in ast.walk(tree):
            keys = []
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
                if node.func.id == "tr" and len(node.args) >= 2:
                    keys = _constant_keys(node.args[1])
                elif node.func.id == "strings" and len(node.args) >= 2:
                    prefix = _constant_keys(node.args[1])
                    assert prefix and any(k.startswith(prefix[0]) for k in TEXT), where
            if path in SHORT_NAMES:
                prefix = SHORT_NAMES[path]
                if (isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name)
                        and node.value.id == "T"):                      # paper: T["…"]
                    keys = [prefix + k for k in _constant_keys(node.slice)]
                elif isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
                    if node.func.id == "_Section" and len(node.args) >= 2:   # its title
                        keys = [prefix + k for k in _constant_keys(node.args[1])]
                    elif node.func.id == "_Line":                       # its note
                        keys = [prefix + k for kw in node.keywords if kw.arg == "note"
                                for k in _constant_keys(kw.value)]
            missing += [(str(where), node.lineno, k) for k in keys if k not in TEXT]
    missing += [("design/layout", 0, k) for k in (*design.FORM_NAMES.values(),
                                                  *design.BAND_KEYS.values(),
                                                  *layout.FORM_LABELS.values()) if k not in TEXT]
    assert not missing, missing


def test_the_spelled_out_key_families_cover_their_choices():
    from suspdash.comfort import COMFORT_BANDS
    assert set(design.FORM_NAMES) == set(layout.FORM_LABELS) == set(design.FORMS)
    assert set(design.BAND_KEYS) == {name for _, _, name in COMFORT_BANDS}


def test_the_sections_are_merged_into_one_table_without_collisions():
    sections = i18n._SECTIONS
    assert [prefix for prefix, _ in sections] == ["", "p_", "eq_"]
    assert len(TEXT) == sum(len(table) for _, table in sections)
    for prefix, table in sections:
        assert all(key.startswith(prefix) for key in table), prefix
    # the live view's keys take neither prefix, so no key can be in two sections
    assert not [k for k in sections[0][1] if k.startswith(("p_", "eq_"))]
    with pytest.raises(ValueError, match="twice"):
        i18n._merge((("", {"x": ("a", "b")}), ("", {"x": ("c", "d")})))
    with pytest.raises(ValueError, match="prefix"):
        i18n._merge((("", {"p_x": ("a", "b")}), ("p_", {"p_y": ("c", "d")})))


def test_a_section_read_without_its_prefix_is_the_same_table():
    for lang in ("en", "ja", "fr"):
        paper = strings(lang, "p_")
        assert paper["fig"] == tr(lang, "p_fig")
        assert len(paper) == sum(k.startswith("p_") for k in TEXT)
        assert strings(lang, "eq_")["intro"] == tr(lang, "eq_intro")


def test_no_other_string_table_or_tr():
    """Only i18n defines a string table, a tr, or picks a language's half of a pair."""
    found = []
    for path in SOURCES:
        for node in ast.walk(_tree(path)):
            if isinstance(node, ast.FunctionDef) and node.name in ("tr", "_tr"):
                found.append((path.name, node.lineno, node.name))
            elif isinstance(node, (ast.Assign, ast.AnnAssign)):
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                found += [(path.name, node.lineno, t.id) for t in targets
                          if isinstance(t, ast.Name) and t.id == "TEXT"]
            elif (isinstance(node, ast.Compare) and len(node.comparators) == 1
                  and isinstance(node.comparators[0], ast.Constant)
                  and node.comparators[0].value == "ja"):
                found.append((path.name, node.lineno, "== 'ja'"))
    assert not found, found


def test_the_page_title_in_assets_is_the_tables():
    """assets/suspdash.js sets document.title per language with the strings of page_title."""
    js = (ROOT / "assets" / "suspdash.js").read_text(encoding="utf-8")
    en, ja = TEXT["page_title"]
    assert f'"{en}"' in js and f'"{ja}"' in js

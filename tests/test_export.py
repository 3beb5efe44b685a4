"""Exports: CSV and JSON hold exactly the plotted numbers (live, Design, paper), in float64,
each column one quantity with its unit, each file's parameters stated once and right, and
they read back; the report links back to the same state and shows the Equations tab's TeX
as MathML."""

from __future__ import annotations

import base64
import csv
import io
import json
import math
import re
import zipfile
from html import escape
from urllib.parse import urlsplit
from xml.etree import ElementTree

import numpy as np
import pytest
from latex2mathml.converter import convert

import suspdash as sd
from suspdash.ui.callbacks import export_download
from suspdash.ui.equations import ERRATA, equations_doc
from suspdash.ui.export import (
    csv_text,
    design_tables,
    export_file,
    json_text,
    read_csv,
    report_html,
    state_link,
    tables,
)
from suspdash.ui.figures import (
    accel_base,
    accel_updates,
    apply_updates,
    current_points,
    kappa_base,
    kappa_updates,
    locus_base,
    locus_updates,
)
from suspdash.ui.format import fmt
from suspdash.ui.i18n import tr
from suspdash.ui.results import FREQS, SWEEP_BA, Bundle, DesignSettings
from suspdash.ui.urlstate import (
    PARAMS,
    PRESETS,
    defaults,
    encode_query,
    parse_choices,
    parse_design,
    parse_query,
)

CASES = [
    defaults(),
    {"zeta": 0.45, "m": 420.0, "f_n": 1.3, "ba": 3e4, "f_in": 1.5, "Z": 20.0},
    {"zeta": 0.0, "m": 50.0, "f_n": 5.0, "ba": 1e10, "f_in": 10.0, "Z": -1e6},   # κ₂ = inf
    {"zeta": 2.0, "m": 2000.0, "f_n": 0.2, "ba": 0.0, "f_in": 0.1, "Z": 1.0},    # passive
    {"zeta": 0.3, "m": 300.0, "f_n": 1.0, "ba": 10 ** 4.99, "f_in": 2.0, "Z": 29.42},  # a drag
]
SETTINGS = [DesignSettings(), DesignSettings("stroke", 2.0, 0.6, 3.0, False),
            DesignSettings("paper")]
TABLE_41 = {name.removeprefix("Fig. "): case for name, case in PRESETS.items()}
BOM = b"\xef\xbb\xbf"
_SUP = str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")


def decode(value) -> np.ndarray:
    if isinstance(value, dict):
        return np.frombuffer(base64.b64decode(value["bdata"]), dtype=value["dtype"]).astype(float)
    return np.asarray(value, dtype=float)


def read_number(text: str) -> float:
    """A header's number as people read it (1.5×10⁵, −2) back to a float: written here
    independently of the app's formatter."""
    text = text.replace("−", "-")
    mant, times, exp = text.partition("×10")
    return float(mant + ("e" + exp.translate(_SUP) if times else ""))


def header_values(head: str) -> dict[str, str]:
    """label → value text of the parameter line (the second # line)."""
    line = head.splitlines()[1].removeprefix("# ")
    pairs = [part.split(" = ", 1) for part in line.split(", ")]
    labels = [label for label, _ in pairs]
    assert len(labels) == len(set(labels)), f"a parameter stated twice: {line}"
    return dict(pairs)


def live_figures(params: dict) -> list[dict]:
    res = Bundle.of(params).live
    return [apply_updates(locus_base(), locus_updates(res, True)),
            apply_updates(kappa_base(), kappa_updates(res, True)),
            apply_updates(accel_base(), accel_updates(res, True))]


def unzip(content: bytes) -> dict[str, bytes]:
    with zipfile.ZipFile(io.BytesIO(content)) as zf:
        return {n: zf.read(n) for n in zf.namelist()}


# ---------------------------------------------------------------- every file, every table

@pytest.mark.parametrize("params", CASES)
@pytest.mark.parametrize("settings", SETTINGS)
def test_csv_reads_back_bit_for_bit(params, settings):
    for table in tables(Bundle.of(params, settings)):
        head, cols = read_csv(csv_text(table))
        assert head.startswith("# suspdash: ")
        assert list(cols) == list(table.columns)
        for name, values in table.columns.items():
            if isinstance(values, list):             # a name column: its words
                assert cols[name] == values, name
                continue
            np.testing.assert_array_equal(cols[name], np.asarray(values, float).ravel(),
                                          err_msg=f"{table.name}: {name}")


@pytest.mark.parametrize("lang", ["en", "ja"])
def test_every_csv_file_starts_with_a_byte_order_mark(lang):
    files = unzip(export_file("csv", Bundle.of(CASES[1]), lang)[1])
    assert len(files) == 3 + 5 + 14
    for fname, data in files.items():
        assert data.startswith(BOM), fname
        head, _ = read_csv(data.decode("utf-8"))          # the mark is skipped on reading
        assert head.startswith("# suspdash: ")


@pytest.mark.parametrize("lang", ["en", "ja"])
def test_a_csv_reader_reads_each_title_and_parameter_line_as_one_field(lang):
    """The two # lines hold commas (the parameters; a title's): a CSV reader (Python's,
    a spreadsheet's) gets each as one cell, the header and every row as many as the
    columns."""
    files = unzip(export_file("csv", Bundle.of(CASES[1]), lang)[1])
    for fname, data in files.items():
        rows = list(csv.reader(io.StringIO(data.decode("utf-8-sig"))))
        title, params, header = rows[0], rows[1], rows[2]
        assert len(title) == 1 and title[0].startswith("# suspdash: "), (fname, title)
        assert len(params) == 1 and params[0].startswith("# ") and "," in params[0], fname
        assert {len(r) for r in rows[3:]} <= {len(header)}, fname


def test_json_writes_units_as_the_csv_and_the_page_do():
    doc = json.loads(export_file("json", Bundle.of(CASES[1]), "en")[1])

    def keys(node):
        if isinstance(node, dict):
            for k, v in node.items():
                yield k
                yield from keys(v)
    ascii_units = [k for k in keys(doc) if re.search(r"\[[^\]]*[*^][^\]]*\]", k)]
    assert not ascii_units, ascii_units
    assert "k2 [N·s/m]" in doc["regulator"] and "critical b/a [kg²]" in doc["regulator"]


UNIT = re.compile(r"^\S.* \[([^\[\]]+)\]$")


@pytest.mark.parametrize("lang", ["en", "ja"])
@pytest.mark.parametrize("params", [CASES[1], CASES[2]])
def test_headers_are_unique_each_with_its_unit_and_no_e_notation(lang, params):
    for settings in SETTINGS:
        for table in tables(Bundle.of(params, settings), lang):
            names = list(table.columns)
            assert len(names) == len(set(names)), (table.name, names)
            for name in names:
                assert UNIT.match(name), (table.name, name)      # "[–]": no unit
            text = csv_text(table, lang)
            head, header_row = "\n".join(text.splitlines()[:2]), text.splitlines()[2]
            # powers of ten as ×10ⁿ for people; only the values are machine-readable
            assert not re.search(r"\d[eE][+-]?\d", head + header_row), (table.name, head)
            assert "^" not in head + header_row, (table.name, head + header_row)


def expected_parameters(table_name: str, params: dict) -> dict[str, float]:
    """The values a file must state: the state's, but Table 4-1's b/a and f_in for
    Figs. 4-2…4-7 and ζ = 0 for Fig. 3-6 (the undamped system)."""
    key = table_name.removeprefix("paper-")
    if key in TABLE_41:
        return {**params, "ba": TABLE_41[key]["ba"], "f_in": TABLE_41[key]["f_in"]}
    if key == "3-6":
        return {**params, "zeta": 0.0}
    return params


@pytest.mark.parametrize("params", CASES)
@pytest.mark.parametrize("lang", ["en", "ja"])
def test_each_file_states_its_parameters_once_and_as_the_state_has_them(params, lang):
    settings = SETTINGS[1]
    for table in tables(Bundle.of(params, settings), lang):
        head, _ = read_csv(csv_text(table, lang))
        title = head.splitlines()[0]
        stated = header_values(head)
        want = expected_parameters(table.name, params)
        for p in PARAMS:
            assert f"{p.label} = " not in title, (table.name, title)    # once: not in both
            if p.label in stated:
                value, _, unit = stated[p.label].partition(" ")
                assert read_number(value) == want[p.name], (table.name, p.name, stated)
                assert unit == p.unit, (table.name, p.name, stated)
                assert table.params[p.name] == want[p.name]
            else:
                assert p.name not in table.params
        if table.name.startswith("design-"):
            assert stated[tr(lang, "d_form")].startswith("(c)")           # the stroke cost
            assert read_number(stated["σ"]) == settings.sigma
        if table.name == "design-locus":
            assert read_number(stated["ζ_min"]) == settings.zeta_min
            assert stated["T_s"] == f"{settings.t_s:g} s"


def _same_columns(a, b) -> bool:
    if list(a.columns) != list(b.columns):
        return False
    for name, values in a.columns.items():
        other = b.columns[name]
        if isinstance(values, list) or isinstance(other, list):
            if values != other:
                return False
        elif not np.array_equal(np.asarray(values, float), np.asarray(other, float),
                                equal_nan=True):
            return False
    return True


@pytest.mark.parametrize("settings", SETTINGS[:2])
def test_a_parameter_a_file_does_not_state_does_not_change_it(settings):
    """The stated set is complete: change any other parameter and every number (and name)
    of the file stays as it was."""
    base = CASES[1]
    moved = {"zeta": 0.5, "m": 430.0, "f_n": 1.4, "ba": 4e4, "f_in": 1.7, "Z": 25.0}
    before = {t.name: t for t in tables(Bundle.of(base, settings))}
    for name, value in moved.items():
        after = {t.name: t for t in tables(Bundle.of({**base, name: value}, settings))}
        changed = {key for key, table in before.items()
                   if not _same_columns(table, after[key])}
        assert "live-accel" in changed and "design-readouts" in changed, name   # it moved
        unstated = {key for key, table in before.items() if name not in table.params}
        assert not changed & unstated, (name, sorted(changed & unstated))


@pytest.mark.parametrize("lang", ["en", "ja"])
def test_file_names_carry_the_language_and_the_parameters(lang):
    params = CASES[1]
    names = {kind: export_file(kind, Bundle.of(params), lang)[0]
             for kind in ("csv", "json", "html")}
    other = "ja" if lang == "en" else "en"
    for kind, name in names.items():
        stem, ext = name.rsplit(".", 1)
        assert ext == {"csv": "zip", "json": "json", "html": "html"}[kind]
        prefix, *fields = stem.split("_")
        assert prefix == f"suspdash-{lang}"
        got = dict(f.split("-", 1) for f in fields)
        assert {p.key for p in PARAMS} == got.keys()
        assert {p.name: float(got[p.key]) for p in PARAMS} == params
        assert name != export_file(kind, Bundle.of(params), other)[0]


# ------------------------------------------------------------------------------ live tables

@pytest.mark.parametrize("params", CASES)
def test_the_live_tables_are_what_the_live_plots_draw(params):
    """Each plotted array is the float32 of a table column (the lines' traces in order)."""
    locus, kappa, accel = live_figures(params)
    t_locus, t_kappa, t_accel = tables(Bundle.of(params))[:3]
    f32 = lambda a: np.asarray(a, float).astype(np.float32).astype(float)  # noqa: E731
    c = t_locus.columns
    np.testing.assert_array_equal(decode(locus["data"][0]["x"]), f32(c["Re λ₁ [rad/s]"]))
    np.testing.assert_array_equal(decode(locus["data"][0]["y"]), f32(c["Im λ₁ [rad/s]"]))
    np.testing.assert_array_equal(decode(locus["data"][1]["x"]), f32(c["Re λ₂ [rad/s]"]))
    np.testing.assert_array_equal(decode(locus["data"][1]["y"]), f32(c["Im λ₂ [rad/s]"]))
    np.testing.assert_array_equal(decode(locus["data"][2]["x"]),
                                  c["passive poles: Re λ [rad/s]"])
    marks = current_points(locus["layout"]["shapes"])
    np.testing.assert_array_equal([x for x, _ in marks], c["current b/a: Re λ [rad/s]"])
    np.testing.assert_array_equal([y for _, y in marks], c["current b/a: Im λ [rad/s]"])
    np.testing.assert_array_equal(decode(locus["data"][4]["x"]),
                                  c["critical b/a (3·7): Re λ [rad/s]"])
    c = t_kappa.columns
    np.testing.assert_array_equal(decode(kappa["data"][0]["x"]), f32(c["b/a [kg²]"]))
    np.testing.assert_array_equal(decode(kappa["data"][0]["y"]), f32(c["κ₁ [–]"]))
    np.testing.assert_array_equal(decode(kappa["data"][1]["y"]), f32(c["κ₂ [–]"]))
    # the current point's marks (layout shapes): κ₁ and κ₂, each in a column of its own
    marks = current_points(kappa["layout"]["shapes"])
    np.testing.assert_array_equal([y for _, y in marks], np.concatenate(
        [c["current b/a: κ₁ [–]"], c["current b/a: κ₂ [–]"]]))
    assert all(x == params["ba"] for x, _ in marks)
    assert all(len(c[n]) == (1 if params["ba"] > 0 else 0) for n in
               ("current b/a: κ₁ [–]",)), c
    c = t_accel.columns
    assert [n for n in c if n.startswith("t ")] == ["t [s]"]     # one time column
    np.testing.assert_array_equal(decode(accel["data"][0]["x"]), f32(c["t [s]"]))
    np.testing.assert_array_equal(decode(accel["data"][0]["y"]),
                                  f32(c["uncontrolled (b/a = 0): ẋ₂ [m/s²]"]))
    np.testing.assert_array_equal(decode(accel["data"][1]["y"]),
                                  f32(c["with regulator: ẋ₂ [m/s²]"]))
    # the force at the same times: the half-sine (4·1) the plot draws
    np.testing.assert_array_equal(c["axle force f [N]"],
                                  sd.half_sine_force(c["t [s]"], params["f_in"], params["Z"]))
    tf = decode(accel["data"][2]["x"])
    np.testing.assert_allclose(decode(accel["data"][2]["y"]),
                               sd.half_sine_force(tf, params["f_in"], params["Z"]),
                               rtol=0, atol=1e-6 * abs(params["Z"]))


def test_the_tables_hold_the_cores_numbers():
    p = CASES[1]
    s = sd.Suspension(p["m"], p["f_n"], p["zeta"])
    t_locus, t_kappa, t_accel = tables(Bundle.of(p))[:3]
    sweep = sd.regulate(s, t_locus.columns["b/a [kg²]"])
    np.testing.assert_array_equal(t_locus.columns["Im λ₁ [rad/s]"], sweep.poles[:, 0].imag)
    np.testing.assert_array_equal(t_kappa.columns["κ₁ [–]"], sweep.kappa1)
    now = sd.regulate(s, p["ba"])
    assert t_kappa.columns["current b/a: κ₁ [–]"].tolist() == [float(now.kappa1)]
    assert t_kappa.columns["current b/a: κ₂ [–]"].tolist() == [float(now.kappa2)]
    t = t_accel.columns["t [s]"]
    want = sd.half_sine_response(s, p["ba"], p["f_in"], p["Z"], t).acceleration
    np.testing.assert_allclose(t_accel.columns["with regulator: ẋ₂ [m/s²]"], want,
                               rtol=0, atol=1e-12 * np.max(np.abs(want)))


# ---------------------------------------------------------------------------- Design tables

@pytest.mark.parametrize("settings", SETTINGS)
@pytest.mark.parametrize("params", CASES[:4])
def test_the_design_tables_hold_the_cores_numbers(params, settings):
    """Every Design column against the core called here: lq_regulate, gain_response,
    comfort_metrics, acceleration_response, half_sine_spectrum, wk_response."""
    s = sd.Suspension(params["m"], params["f_n"], params["zeta"])
    sigma = settings.sigma if settings.form == "stroke" else 0.0
    locus, accel, weighted, freq, ro = design_tables(Bundle.of(params, settings))
    chosen_name = tr("en", {"paper": "d_chosen_paper", "true": "d_chosen_true",
                            "stroke": "d_chosen_stroke"}[settings.form])
    sweep = sd.lq_regulate(s, SWEEP_BA, form=settings.form, stroke=sigma)
    for i, sub in enumerate("₁₂"):
        np.testing.assert_array_equal(locus.columns[f"{chosen_name}: Re λ{sub} [rad/s]"],
                                      sweep.poles[:, i].real)
        np.testing.assert_array_equal(locus.columns[f"{chosen_name}: Im λ{sub} [rad/s]"],
                                      sweep.poles[:, i].imag)
    # the paper's regulator drawn faintly beside another cost (it is the chosen one at (a))
    branches = [n for n in locus.columns if "Re λ₁" in n]
    assert branches == [f"{chosen_name}: Re λ₁ [rad/s]"] + (
        [] if settings.form == "paper" else [f"{tr('en', 'd_paper')}: Re λ₁ [rad/s]"])
    now = sd.lq_regulate(s, params["ba"], form=settings.form, stroke=sigma)
    t = accel.columns["t [s]"]
    np.testing.assert_array_equal(t, weighted.columns["t [s]"])
    resp = sd.gain_response(s, float(now.k1), float(now.k2), params["f_in"], params["Z"], t)
    np.testing.assert_array_equal(accel.columns[f"{chosen_name}: ẋ₂ [m/s²]"],
                                  resp.acceleration)
    passive = sd.half_sine_response(s, 0.0, params["f_in"], params["Z"], t)
    np.testing.assert_array_equal(accel.columns["passive (b/a = 0): ẋ₂ [m/s²]"],
                                  passive.acceleration)
    cm = sd.comfort_metrics(t, resp.acceleration)
    np.testing.assert_array_equal(weighted.columns[f"{chosen_name}: a_w(t) [m/s²]"],
                                  cm.weighted)
    np.testing.assert_array_equal(freq.columns["f [Hz]"], FREQS)
    np.testing.assert_array_equal(
        freq.columns[f"{chosen_name}: |ẋ₂/f| [1/kg]"],
        np.abs(sd.acceleration_response(s, FREQS, float(now.k1), float(now.k2))))
    np.testing.assert_array_equal(freq.columns["|F| [N·s]"],
                                  np.abs(sd.half_sine_spectrum(FREQS, params["f_in"],
                                                               params["Z"])))
    assert ("|Wk| [–]" in freq.columns) == settings.wk
    if settings.wk:
        np.testing.assert_array_equal(freq.columns["|Wk| [–]"], np.abs(sd.wk_response(FREQS)))
    # the readouts: one row per regulator (chosen, the paper's, passive)
    c = ro.columns
    assert c["regulator [–]"] == [chosen_name, tr("en", "d_paper"), tr("en", "d_passive")]
    assert c["k₁ [N/m]"][0] == float(now.k1) and c["k₂ [N·s/m]"][0] == float(now.k2)
    assert c["k₁ [N/m]"][1] == float(sd.regulate(s, params["ba"]).k1)
    assert c["k₁ [N/m]"][2] == 0.0
    assert c["T [s]"].tolist() == [float(t[-1] - t[0])] * 3
    assert c["a_w over T [m/s²]"][0] == cm.a_w
    assert c["VDV over T [m/s¹·⁷⁵]"][0] == cm.vdv
    assert c["MTVV (1 s) [m/s²]"][0] == cm.mtvv
    metrics = sd.response_metrics(resp, ba=params["ba"])
    assert c["stroke, peak |x₁| [m]"][0] == metrics.peak_stroke
    assert c["peak |ẋ₂| [m/s²]"][0] == metrics.peak_acceleration
    assert c["ISO 2631-1 comfort reaction [–]"][0] == " / ".join(
        tr("en", "band_" + b) for b in sd.comfort_bands(cm.a_w))


def test_the_design_settings_come_from_the_link_the_export_is_given():
    href = "http://class.example:8050/suspdash/?" + encode_query(
        CASES[1], {"form": "stroke", "sigma": 2.0, "zeta_min": 0.6, "t_s": 3.0, "wk": False},
        view="design").lstrip("?")
    out = export_download("json", {"params": CASES[1], "lang": "en"}, href)
    doc = json.loads(base64.b64decode(out["content"]))
    assert doc["design settings"] == {"form": "stroke", "sigma": 2.0, "zeta_min": 0.6,
                                      "t_s [s]": 3.0, "wk": False}
    assert doc["plots"]["design-locus"]["design settings"] == {
        "form": "stroke", "sigma": 2.0, "zeta_min": 0.6, "t_s": 3.0}
    assert "|Wk| [–]" not in doc["plots"]["design-frequency"]["columns"]
    assert doc["link"] == href
    # no link (an old page, a forged request): the defaults, and a query-only link
    doc = json.loads(base64.b64decode(export_download("json", {"params": CASES[1]}, 7)
                                      ["content"]))
    assert doc["design settings"]["form"] == "true" and doc["link"] == encode_query(CASES[1])


# ------------------------------------------------------------------------------------- JSON

@pytest.mark.parametrize("params", CASES)
def test_json_holds_the_same_columns_and_no_nan(params):
    doc = json.loads(json_text(Bundle.of(params)))
    assert {k: v["value"] for k, v in doc["parameters"].items()} == params
    for table in tables(Bundle.of(params)):
        entry = doc["plots"][table.name]
        want = expected_parameters(table.name, params)
        assert entry["parameters"] == {k: want[k] for k in table.params} == table.params
        got = entry["columns"]
        assert list(got) == list(table.columns)
        for name, values in table.columns.items():
            if isinstance(values, list):
                assert got[name] == values
                continue
            v = np.asarray(values, float).ravel()
            back = np.array([math.inf if x is None else x for x in got[name]], dtype=float)
            finite = np.isfinite(v)
            np.testing.assert_array_equal(back[finite], v[finite], err_msg=name)
            assert all(x is None for x, f in zip(got[name], finite, strict=True) if not f)
    r = sd.regulate(sd.Suspension(params["m"], params["f_n"], params["zeta"]), params["ba"])
    assert doc["regulator"]["k1 [N/m]"] == float(r.k1)


# ------------------------------------------------------------------------------ the link

@pytest.mark.parametrize("params", CASES)
@pytest.mark.parametrize("settings", SETTINGS)
def test_the_link_reopens_the_exported_state(params, settings):
    bundle = Bundle.of(params, settings)
    href = "https://uni.example/suspdash/?zeta=0.1&view=design&present=1#x"
    link = state_link(bundle, href, "ja")
    parts = urlsplit(link)
    assert (parts.scheme, parts.netloc, parts.path, parts.fragment) == (
        "https", "uni.example", "/suspdash/", "")
    query = "?" + parts.query
    values, messages = parse_query(query)
    assert values == params and not messages              # the exported numbers, exactly
    design, messages = parse_design(query)
    assert DesignSettings.of(design) == settings and not messages
    assert parse_choices(query)[0] == {"lang": "ja", "view": "design", "present": "1"}


@pytest.mark.parametrize("href", [None, 5, "", "javascript:alert(1)//?zeta=1",
                                  "file:///etc/passwd", "http://", "x" * 5000])
def test_an_unusable_page_address_gives_the_query_alone(href):
    link = state_link(Bundle.of(CASES[1]), href)
    assert link == encode_query(CASES[1])


def test_the_report_holds_a_clickable_link_to_the_state():
    href = 'http://127.0.0.1:8050/?zeta=0.45&view=design&x="><script>'
    html = report_html(Bundle.of(CASES[1], SETTINGS[1]), "en", href)
    m = re.search(r"<a id='state-link' href=\"([^\"]+)\">([^<]+)</a>", html)
    assert m, "no link"
    link = m.group(1).replace("&amp;", "&")
    assert link == m.group(2).replace("&amp;", "&")
    assert link.startswith("http://127.0.0.1:8050/?")
    # the state's own query, nothing carried over from the address (x=…)
    assert "?" + urlsplit(link).query == encode_query(CASES[1], {
        "form": "stroke", "sigma": 2.0, "zeta_min": 0.6, "t_s": 3.0, "wk": False},
        view="design")
    assert '"><script>' not in html


# ----------------------------------------------------------------------------- the files

def test_export_files():
    p = CASES[1]
    name, content, mime = export_file("csv", Bundle.of(p))
    assert name.endswith(".zip") and mime == "application/zip"
    names = unzip(content)
    assert len(names) == 3 + 5 + 14 and all(n.endswith(".csv") for n in names)
    assert {"design-locus.csv", "design-accel.csv", "design-weighted.csv",
            "design-frequency.csv", "design-readouts.csv"} <= names.keys()
    name, content, mime = export_file("json", Bundle.of(p), "ja")
    assert name.endswith(".json") and json.loads(content)["link"].endswith("&lang=ja")
    name, content, mime = export_file("html", Bundle.of(p))
    assert name.endswith(".html") and mime == "text/html"
    with pytest.raises(ValueError, match="unknown export kind"):
        export_file("pdf", Bundle.of(p))


def test_the_report_is_one_self_contained_file_with_the_design_tab():
    bundle = Bundle.of(CASES[1], SETTINGS[1])
    html = report_html(bundle, "ja")
    assert html.count("Plotly.newPlot(") == 3 + 4 + 14
    for key in ("locus", "frequency", "accel", "weighted"):
        assert f'Plotly.newPlot("design-{key}"' in html
    assert "<script src" not in html and "<link" not in html
    assert "https://" not in html.split("</script>", 1)[1]   # nothing fetched after plotly.js
    assert "現在の b/a のレギュレータ" in html and "(3·7)" in html
    # the Design readouts, with the comfort duration and VDV in its unit
    d = bundle.design
    assert "id=\"design-readout\"" in html and "m/s¹·⁷⁵" in html
    assert tr("ja", "d_vdv") in html and f"T = {fmt(d.comfort[0].duration)} s" in html
    assert tr("ja", "errata_title") in html
    # a file a phone downloads and opens: the partial plotly.js bundle, not the whole
    # (with it a report was 5.4 MB)
    assert len(html.encode("utf-8")) < 2_500_000


# ------------------------------------------------------------------------------ equations

MATHML = "{http://www.w3.org/1998/Math/MathML}"


def report_parts(html: str, lang: str) -> tuple[str, str]:
    """The report's Equations section and its errata list."""
    _, found, rest = html.partition(f"<h2>{escape(tr(lang, 'tab_equations'))}</h2>")
    equations, found_too, rest = rest.partition(f"<h2>{escape(tr(lang, 'errata_title'))}</h2>")
    assert found and found_too
    return equations, rest.partition("</ul>")[0]


def as_tree(markup: str) -> list:
    """A <math> element's markup as suspdash.ui.mathml.mathml_tree gives the page its
    elements: [tag, attributes, *children], no namespace."""
    def walk(el):
        out = [el.tag.rpartition("}")[2], dict(el.attrib)]
        if el.text:
            out.append(el.text)
        for child in el:
            out.append(walk(child))
            if child.tail:
                out.append(child.tail)
        return out
    return walk(ElementTree.fromstring(markup))


@pytest.mark.parametrize("case", [0, 2, 3])
@pytest.mark.parametrize("lang", ["en", "ja"])
def test_the_reports_mathml_is_the_equations_tabs(case, lang):
    """Every equation of the report is the MathML the Equations tab draws (latex2mathml's,
    of the same TeX with the same numbers substituted), with the same tag, in the same
    order; so is every erratum, next to its equation; the errata list's are the table's."""
    bundle = Bundle.of(CASES[case])
    equations, errata = report_parts(report_html(bundle, lang), lang)
    items = [it for sec in equations_doc(bundle, lang)["sections"] for it in sec["items"]]
    blocks = [(it["math"], it["tag"]) for it in items if "math" in it]
    inline = [p for it in items for p in it.get("erratum", []) if not isinstance(p, str)]
    assert len(blocks) > 40 and len(inline) == 2 * len(ERRATA)
    shown = re.findall(r"<div class='math'>(<math .*?</math>)</div>(?:<span class='tag'>"
                       r"\((.*?)\)</span>)?", equations)
    assert [(as_tree(m), tag) for m, tag in shown] == blocks
    beside = re.findall(r"<span class='m'>(<math .*?</math>)</span>", equations)
    assert [as_tree(m) for m in beside] == inline
    listed = re.findall(r"<span class='m'>(<math .*?</math>)</span>", errata)
    assert listed == [convert(tex) for e in ERRATA.values() for tex in (e.printed, e.correct)]
    assert errata.count("<li>") == len(ERRATA)
    assert tr(lang, "eq_t_poles") in equations and tr(lang, ERRATA["(2·13)"].why) in errata


def test_the_reports_mathml_is_well_formed():
    """Each <math> of the report parses as XML in the MathML namespace, holds no merror
    (latex2mathml's mark of a TeX it could not read) and says how it is displayed."""
    for case in (0, 2, 4):
        html = report_html(Bundle.of(CASES[case]), "en")
        maths = re.findall(r"<math .*?</math>", html)
        assert len(maths) > 60
        for markup in maths:
            root = ElementTree.fromstring(markup)
            assert root.tag == MATHML + "math" and root.get("display") in ("block", "inline")
            assert not [el for el in root.iter() if el.tag == MATHML + "merror"], markup
            assert "\\" not in "".join(root.itertext()), markup     # no TeX left over


# ------------------------------------------------------------------------------- notation

def _strings(node) -> list[str]:
    if isinstance(node, str):
        return [node]
    if isinstance(node, dict):
        return [s for v in node.values() for s in _strings(v)]
    if isinstance(node, (list, tuple)):
        return [s for v in node for s in _strings(v)]
    if hasattr(node, "to_plotly_json"):
        return _strings(node.to_plotly_json())
    return []


@pytest.mark.parametrize("lang", ["en", "ja"])
def test_no_jerk_for_the_acceleration_and_no_caret_in_the_vdv_unit(lang):
    """ẋ₂ is the body's acceleration everywhere; VDV is in m/s¹·⁷⁵ (the b/a hover's 10^x is
    another matter: the notation of powers of ten)."""
    from suspdash.ui.design import design_view
    from suspdash.ui.i18n import TEXT
    from suspdash.ui.layout import build_layout

    bundle = Bundle.of(CASES[1])
    view = design_view(bundle, lang)
    shown = (_strings([view.locus, view.accel, view.weighted, view.frequency, view.readouts])
             + _strings(build_layout()) + [pair[lang == "ja"] for pair in TEXT.values()]
             + [export_file(k, bundle, lang)[1].decode("utf-8") for k in ("json", "html")])
    for text in shown:
        assert "ẍ" not in text and "s^1.75" not in text, text[:200]
    assert any("|ẋ₂/f|" in s for s in _strings(view.frequency))
    assert any("m/s¹·⁷⁵" in s for s in _strings(view.readouts))


@pytest.mark.parametrize("lang", ["en", "ja"])
def test_the_reports_toolbars_speak_its_language(lang):
    """The report's plots carry the page's toolbar in the report's language, with
    plotly.js's locale inlined (it opens offline)."""
    from suspdash.ui import plotlyjs
    from tests.drawn import report_plots

    html = report_html(Bundle.of(defaults()), lang)
    configs = [p["config"] for p in report_plots(html).values()]
    assert len(configs) == 3 + 4 + 14
    assert {c["locale"] for c in configs} == {lang}
    assert all(sum(map(len, c["modeBarButtons"])) <= 4 for c in configs)
    assert (plotlyjs.locale_source("ja") in html) == (lang == "ja")

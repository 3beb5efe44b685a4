"""Exports: CSV and JSON hold exactly the plotted numbers, in float64, and read back."""

from __future__ import annotations

import base64
import io
import json
import math
import zipfile

import numpy as np
import pytest

import suspdash as sd
from suspdash.ui.export import csv_text, export_file, json_text, read_csv, report_html, tables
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
from suspdash.ui.results import Bundle, Params
from suspdash.ui.urlstate import PARAMS, defaults

CASES = [
    defaults(),
    {"zeta": 0.45, "m": 420.0, "f_n": 1.3, "ba": 3e4, "f_in": 1.5, "Z": 20.0},
    {"zeta": 0.0, "m": 50.0, "f_n": 5.0, "ba": 1e10, "f_in": 10.0, "Z": -1e6},   # κ₂ = inf
    {"zeta": 2.0, "m": 2000.0, "f_n": 0.2, "ba": 0.0, "f_in": 0.1, "Z": 1.0},    # passive
]


def decode(value) -> np.ndarray:
    if isinstance(value, dict):
        return np.frombuffer(base64.b64decode(value["bdata"]), dtype=value["dtype"]).astype(float)
    return np.asarray(value, dtype=float)


def live_figures(params: dict) -> list[dict]:
    res = Bundle.of(params).live
    return [apply_updates(locus_base(), locus_updates(res, True)),
            apply_updates(kappa_base(), kappa_updates(res, True)),
            apply_updates(accel_base(), accel_updates(res, True))]


@pytest.mark.parametrize("params", CASES)
def test_csv_reads_back_bit_for_bit(params):
    for table in tables(Bundle.of(params)):
        head, cols = read_csv(csv_text(table, Params.of(params)))
        assert head.startswith("# suspdash ")
        assert list(cols) == list(table.columns)
        for name, values in table.columns.items():
            np.testing.assert_array_equal(cols[name], np.asarray(values, float).ravel(),
                                          err_msg=f"{table.name}: {name}")


@pytest.mark.parametrize("params", CASES)
def test_the_header_line_holds_every_parameter_with_its_unit(params):
    head, _ = read_csv(csv_text(tables(Bundle.of(params))[0], Params.of(params)))
    for p in PARAMS:
        assert f"{p.label} = " in head
        if p.unit:
            assert p.unit in head
    assert "m = " + format(params["m"], "g") in head.replace(".0 ", " ")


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
    marks = current_points(kappa["layout"]["shapes"])
    np.testing.assert_array_equal([y for _, y in marks], c["current b/a: κ [–]"])
    np.testing.assert_array_equal([x for x, _ in marks], c["current b/a: b/a [kg²]"])
    c = t_accel.columns
    np.testing.assert_array_equal(decode(accel["data"][0]["x"]), f32(c["t [s]"]))
    np.testing.assert_array_equal(decode(accel["data"][0]["y"]),
                                  f32(c["uncontrolled (b/a = 0): ẋ₂ [m/s²]"]))
    np.testing.assert_array_equal(decode(accel["data"][1]["y"]),
                                  f32(c["with regulator: ẋ₂ [m/s²]"]))
    np.testing.assert_array_equal(decode(accel["data"][2]["y"]), f32(c["axle force f: f [N]"]))


def test_the_tables_hold_the_cores_numbers():
    p = CASES[1]
    s = sd.Suspension(p["m"], p["f_n"], p["zeta"])
    t_locus, t_kappa, t_accel = tables(Bundle.of(p))[:3]
    sweep = sd.regulate(s, t_locus.columns["b/a [kg²]"])
    np.testing.assert_array_equal(t_locus.columns["Im λ₁ [rad/s]"], sweep.poles[:, 0].imag)
    np.testing.assert_array_equal(t_kappa.columns["κ₁ [–]"], sweep.kappa1)
    t = t_accel.columns["t [s]"]
    want = sd.half_sine_response(s, p["ba"], p["f_in"], p["Z"], t).acceleration
    np.testing.assert_allclose(t_accel.columns["with regulator: ẋ₂ [m/s²]"], want,
                               rtol=0, atol=1e-12 * np.max(np.abs(want)))


@pytest.mark.parametrize("params", CASES)
def test_json_holds_the_same_columns_and_no_nan(params):
    doc = json.loads(json_text(Bundle.of(params)))
    assert {k: v["value"] for k, v in doc["parameters"].items()} == params
    for table in tables(Bundle.of(params)):
        got = doc["plots"][table.name]["columns"]
        assert list(got) == list(table.columns)
        for name, values in table.columns.items():
            v = np.asarray(values, float).ravel()
            back = np.array([math.inf if x is None else x for x in got[name]], dtype=float)
            finite = np.isfinite(v)
            np.testing.assert_array_equal(back[finite], v[finite], err_msg=name)
            assert all(x is None for x, f in zip(got[name], finite, strict=True) if not f)
    r = sd.regulate(sd.Suspension(params["m"], params["f_n"], params["zeta"]), params["ba"])
    assert doc["regulator"]["k1 [N/m]"] == float(r.k1)


def test_export_files():
    p = CASES[1]
    name, content, mime = export_file("csv", Bundle.of(p))
    assert name.endswith(".zip") and mime == "application/zip"
    with zipfile.ZipFile(io.BytesIO(content)) as zf:
        names = zf.namelist()
    assert len(names) == 3 + 14 and all(n.endswith(".csv") for n in names)
    name, content, mime = export_file("json", Bundle.of(p), "ja")
    assert name.endswith(".json") and json.loads(content)["link"].endswith("&lang=ja")
    name, content, mime = export_file("html", Bundle.of(p))
    assert name.endswith(".html") and mime == "text/html"
    with pytest.raises(ValueError, match="unknown export kind"):
        export_file("pdf", Bundle.of(p))


def test_the_report_is_one_self_contained_file():
    html = report_html(Bundle.of(CASES[1]), "ja")
    assert html.count("Plotly.newPlot(") == 3 + 14
    assert "<script src" not in html and "<link" not in html
    assert "https://" not in html.split("</script>", 1)[1]   # nothing fetched after plotly.js
    assert "現在の b/a のレギュレータ" in html and "(3·7)" in html

"""The component tree. Registers no callbacks."""

from __future__ import annotations

from dash import dcc, html

from . import ids
from .figures import accel_base, kappa_base, locus_base
from .urlstate import BY_NAME, PRESETS, defaults, format_number

_SUP = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")
GRAPH_CONFIG = {"displaylogo": False, "responsive": True,
                "toImageButtonOptions": {"format": "png", "scale": 2}}

# (parameter, slider id, min, max, step, marks)
SLIDER_SPECS = (
    ("zeta", ids.SLIDER_ZETA, 0.0, 2.0, 0.01, {v: f"{v:g}" for v in (0, 0.5, 1, 1.5, 2)}),
    ("m", ids.SLIDER_M, 50.0, 2000.0, 1.0, {v: f"{v:g}" for v in (50, 500, 1000, 1500, 2000)}),
    ("f_n", ids.SLIDER_FN, 0.2, 5.0, 0.01, {v: f"{v:g}" for v in (0.2, 1, 2, 3, 4, 5)}),
    ("ba", ids.SLIDER_BA, 0.0, 10.0, 0.01,
     {k: (f"10{str(k).translate(_SUP)}" if k % 2 == 0 else " ") for k in range(0, 11)}),
    ("f_in", ids.SLIDER_FIN, 0.1, 10.0, 0.01, {v: f"{v:g}" for v in (0.1, 2, 4, 6, 8, 10)}),
)

LABELS = {
    "zeta": ("ζ", "damping ratio of the passive system", "–"),
    "m": ("m", "sprung mass", "kg"),
    "f_n": ("f_n", "natural frequency of the passive system", "Hz"),
    "ba": ("b/a", "weight ratio: output (acceleration) over control energy", "kg²"),
    "f_in": ("f_in", "half-sine input frequency, τ = 1/(2 f_in)", "Hz"),
}


def _slider(name: str, sid: str, lo: float, hi: float, step: float, marks: dict) -> html.Div:
    sym, what, unit = LABELS[name]
    d = defaults()
    is_ba = name == "ba"
    value = 5.0 if is_ba else d[name]
    label = [html.Span(sym, className="sym"), html.Span(f" [{unit}]", className="unit"),
             html.Span(f" {what}", className="what")]
    if is_ba:
        label.append(html.Span(f"= {format_number(d['ba'])} kg²", id=ids.BA_VALUE,
                               className="ba-value"))
    return html.Div(className="control", children=[
        html.Label(label, htmlFor=sid, id=f"{sid}-label"),
        dcc.Slider(
            id=sid, min=lo, max=hi, step=step, value=value, marks=marks,
            updatemode="mouseup", included=False,
            allow_direct_input=not is_ba,
            tooltip={"placement": "bottom", "always_visible": False,
                     **({"transform": "pow10"} if is_ba else {})},
        ),
    ])


def build_layout() -> html.Div:
    """The page: controls on the left, three live plots and the readouts on the right."""
    z = BY_NAME["Z"]
    controls = html.Section(className="panel controls", children=[
        html.H2("Parameters"),
        *[_slider(*spec) for spec in SLIDER_SPECS],
        dcc.Checklist(id=ids.TOGGLE_CONTROL, className="toggle",
                      options=[{"label": " regulator on (off = b/a = 0, the passive system)",
                                "value": "on"}], value=["on"]),
        html.Div(className="control", children=[
            html.Label([html.Span("Z", className="sym"), html.Span(" [N]", className="unit"),
                        html.Span(" half-sine force amplitude", className="what")],
                       htmlFor=ids.INPUT_Z),
            dcc.Input(id=ids.INPUT_Z, type="number", value=z.default, step="any",
                      min=z.lo, max=z.hi, debounce=True, inputMode="decimal",
                      className="number-input"),
        ]),
        html.H3("Presets: the paper's Table 4-1"),
        html.Div(className="presets", children=[
            html.Button(name, id={"type": ids.PRESET, "index": name}, n_clicks=0,
                        title=_preset_title(values), className="preset")
            for name, values in PRESETS.items()
        ] + [html.Button("Defaults", id={"type": ids.PRESET, "index": "defaults"}, n_clicks=0,
                         title="ζ = 0.3, m = 300 kg, f_n = 1 Hz, b/a = 10⁵ kg², f_in = 2 Hz, "
                               "Z = 29.42 N", className="preset")]),
    ])
    graph = {"config": GRAPH_CONFIG, "className": "graph"}
    plots = html.Section(className="plots", children=[
        html.Div(className="panel", children=[
            dcc.Graph(id=ids.GRAPH_LOCUS, figure=locus_base(), **graph)]),
        html.Div(className="panel", children=[
            dcc.Graph(id=ids.GRAPH_KAPPA, figure=kappa_base(), **graph)]),
        html.Div(className="panel wide", children=[
            dcc.Graph(id=ids.GRAPH_ACCEL, figure=accel_base(), **graph)]),
        html.Div(className="panel wide", children=[
            html.H2("Readouts"), html.Div(id=ids.READOUTS, className="readouts")]),
    ])
    return html.Div(className="page", children=[
        dcc.Location(id=ids.URL, refresh=False),
        dcc.Store(id=ids.VIEW_STORE, storage_type="memory"),
        html.Header(className="header", children=[
            html.H1("suspdash: LQ optimal regulator of a vehicle suspension"),
            html.P("A 1-DOF sprung mass under a half-sine axle force, with the optimal "
                   "regulator minimising J = ∫(yᵀWy + uᵀRu)dt, R = a, W = b·I. "
                   "Drag a slider: every plot follows."),
        ]),
        html.Div(id=ids.MESSAGE, className="message", role="alert", **{"aria-live": "polite"}),
        html.Main(className="layout", children=[controls, plots]),
        html.Footer(className="footer", children=[
            "Equations (2·1)–(4·4) as derived, with the paper's misprints corrected: "
            "see docs/errata.md."]),
    ])


def _preset_title(v: dict) -> str:
    ba = "0 (no control)" if v["ba"] == 0 else f"{format_number(v['ba'])} kg²"
    return f"b/a = {ba}, f_in = {v['f_in']:g} Hz (m = 300 kg, f_n = 1 Hz, ζ = 0.3, Z = 29.42 N)"

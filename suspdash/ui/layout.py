"""The component tree. Registers no callbacks."""

from __future__ import annotations

from dash import dcc, html

from . import ids
from .classroom import panel as class_panel
from .design import DESIGN_DEFAULTS, FORMS
from .equations import ERRATA, erratum_parts
from .format import fmt
from .i18n import LANG_NAMES, tr
from .mathml import mathml_tree
from .plotkit import graph_config
from .readouts import live_tables
from .state import BA_SLIDER_STEP
from .urlstate import BY_NAME, PRESETS, defaults, format_number

_SUP = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")
#: The graphs' config in English (the callbacks that draw a graph send it in the page's
#: language with its figure).
GRAPH_CONFIG = graph_config()
PAPER_GRAPH_CONFIG = graph_config(paper=True)

# (parameter, slider id, min, max, step, marks)
SLIDER_SPECS = (
    ("zeta", ids.SLIDER_ZETA, 0.0, 2.0, 0.01, {v: f"{v:g}" for v in (0, 0.5, 1, 1.5, 2)}),
    ("m", ids.SLIDER_M, 50.0, 2000.0, 1.0, {v: f"{v:g}" for v in (50, 500, 1000, 1500, 2000)}),
    ("f_n", ids.SLIDER_FN, 0.2, 5.0, 0.01, {v: f"{v:g}" for v in (0.2, 1, 2, 3, 4, 5)}),
    ("ba", ids.SLIDER_BA, 0.0, 10.0, BA_SLIDER_STEP,
     {k: (f"10{str(k).translate(_SUP)}" if k % 2 == 0 else " ") for k in range(0, 11)}),
    ("f_in", ids.SLIDER_FIN, 0.1, 10.0, 0.01, {v: f"{v:g}" for v in (0.1, 2, 4, 6, 8, 10)}),
)

#: (symbol, i18n key of the description, unit) of each slider's label.
LABELS = {
    "zeta": ("ζ", "what_zeta", "–"),
    "m": ("m", "what_m", "kg"),
    "f_n": ("f_n", "what_f_n", "Hz"),
    "ba": ("b/a", "what_ba", "kg²"),
    "f_in": ("f_in", "what_f_in", "Hz"),
}
#: b/a exponent steps per sweep tick [decades per 200 ms]: a full pass takes 40, 20, 10 s.
#: Decades per sweep tick: each a whole number of the b/a slider's steps (a family's
#: positions, which the browser draws on its own).
SWEEP_SPEEDS = (("speed_slow", 0.1), ("speed_normal", 0.2), ("speed_fast", 0.5))
SWEEP_TICK_MS = 200
EXPORT_KINDS = (("csv", "export_csv"), ("json", "export_json"), ("html", "export_html"))
#: The i18n key of each cost's choice label (design.FORMS).
FORM_LABELS = {"paper": "d_form_paper", "true": "d_form_true", "stroke": "d_form_stroke"}


def text(key: str, lang: str = "en", **props) -> html.Span:
    """A translatable string: the language callback rewrites every such span."""
    return html.Span(tr(lang, key), id={"type": ids.I18N, "key": key}, **props)


def toggle_options(lang: str) -> list[dict]:
    return [{"label": tr(lang, "toggle"), "value": "on"}]


def speed_options(lang: str) -> list[dict]:
    return [{"label": tr(lang, key), "value": step} for key, step in SWEEP_SPEEDS]


def preset_label(name: str, lang: str) -> str:
    if name == "defaults":
        return tr(lang, "defaults")
    return tr(lang, "preset_name", fig=name.removeprefix("Fig. "))


def preset_title(name: str, lang: str) -> str:
    if name == "defaults":
        return tr(lang, "defaults_title", ba=f"{fmt(defaults()['ba'])} kg²")
    v = PRESETS[name]
    ba = tr(lang, "preset_no_control") if v["ba"] == 0 else f"{fmt(v['ba'])} kg²"
    return tr(lang, "preset_title", ba=ba, f_in=f"{v['f_in']:g}")


def _slider(name: str, sid: str, lo: float, hi: float, step: float, marks: dict) -> html.Div:
    sym, what, unit = LABELS[name]
    d = defaults()
    is_ba = name == "ba"
    value = 5.0 if is_ba else d[name]
    label = [html.Span(sym, className="sym"), html.Span(f" [{unit}]", className="unit"),
             " ", text(what, className="what")]
    if is_ba:
        label.append(html.Span(f"= {fmt(d['ba'])} kg²", id=ids.BA_VALUE,
                               className="ba-value"))
    extra = {"id": ids.BA_CONTROL, "className": "control control-ba"} if is_ba else {
        "className": "control"}
    box = ids.BOXES[name]
    return html.Div(**extra, children=[
        # the label is the number box's (a slider's div is no labelable element); the
        # slider's thumb is named by it too (assets/a11y.js)
        html.Label(label, htmlFor=box, id=f"{sid}-label"),
        html.Div(className="slider-row", children=[
            dcc.Slider(
                id=sid, min=lo, max=hi, step=step, value=value, marks=marks,
                updatemode="mouseup", included=False, allow_direct_input=False,
                tooltip={"placement": "bottom", "always_visible": False,
                         **({"transform": "pow10"} if is_ba else {})},
                className="slider"),
            number_box(box, format_number(d[name])),
        ]),
        *([_sweep_controls(),
           # the phone's: every parameter in a sheet over the lower half, a plot above
           html.Button(text("more_controls_bar"), id=ids.MORE_CONTROLS_BAR, n_clicks=0,
                       className="more-controls-bar",
                       **{"aria-expanded": "false", "aria-controls": ids.CONTROLS})]
          if is_ba else []),
    ])


def number_box(bid: str, value: str, **extra) -> dcc.Input:
    """A text box for a number: Enter or leaving it commits what was typed, exactly as
    typed (a ``type=number`` box drops letters and commas before the app sees them, so no
    message could say what was typed); ``inputmode`` brings up a phone's number keys.

    The callbacks take its text as a state and fire on ``n_submit``/``n_blur``, so the box
    sends its text as it is typed (``debounce=False``: no request, as nothing takes it as
    an input). dcc.Input's debounced mode puts the caret back where it was one key ago
    after each key, which reorders what is typed fast."""
    return dcc.Input(id=bid, type="text", value=value, debounce=False, inputMode="decimal",
                     autoComplete="off", spellCheck=False, className="number-input", **extra)


def _sweep_controls() -> html.Div:
    """Play/pause of the b/a sweep (driven in the browser, see assets/sweep.js)."""
    return html.Div(className="sweep", children=[
        html.Button(id=ids.SWEEP_BUTTON, className="sweep-button", n_clicks=0,
                    **{"aria-pressed": "false"},
                    children=[text("play", className="when-paused"),
                              text("pause", className="when-playing")]),
        html.Span(className="sweep-speed", children=[
            html.Label(text("speed"), htmlFor=ids.SWEEP_SPEED, id=ids.SWEEP_SPEED + "-label"),
            " ",
            dcc.RadioItems(id=ids.SWEEP_SPEED, options=speed_options("en"), value=0.2,
                           inline=True, className="speed-options"),
        ]),
        dcc.Interval(id=ids.SWEEP_INTERVAL, interval=SWEEP_TICK_MS, disabled=True),
        dcc.Store(id=ids.SWEEP_STORE, storage_type="memory", data=1),
    ])


def _controls() -> html.Section:
    z = BY_NAME["Z"]
    names = [*PRESETS, "defaults"]
    return html.Section(id=ids.CONTROLS, className="panel controls", children=[
        # a class at the head of the controls column: the plots start under the header
        class_panel(),
        html.H2(text("parameters")),
        html.Button(text("more_controls"), id=ids.MORE_CONTROLS, n_clicks=0,
                    className="more-controls", **{"aria-expanded": "false",
                                                  "aria-controls": ids.CONTROLS}),
        *[_slider(*spec) for spec in SLIDER_SPECS],
        dcc.Checklist(id=ids.TOGGLE_CONTROL, className="toggle",
                      options=toggle_options("en"), value=["on"]),
        html.Div(className="control", children=[
            html.Label([html.Span("Z", className="sym"), html.Span(" [N]", className="unit"),
                        " ", text("what_Z", className="what")], htmlFor=ids.INPUT_Z),
            number_box(ids.INPUT_Z, format_number(z.default)),
        ]),
        html.H3(text("presets")),
        html.Div(className="presets", children=[
            html.Button(preset_label(name, "en"), id={"type": ids.PRESET, "index": name},
                        n_clicks=0, title=preset_title(name, "en"), className="preset")
            for name in names]),
        html.H3(text("export")),
        html.Div(className="exports", children=[
            html.Button(text(key), id={"type": ids.EXPORT, "index": kind}, n_clicks=0,
                        className="preset export")
            for kind, key in EXPORT_KINDS]),
        dcc.Download(id=ids.DOWNLOAD),
    ])


#: A graph's figure until its callback draws it whole: a blank area of its box's size (a
#: frame of titles and axes drawn first would cost each page load a second drawing).
BLANK = {"data": [], "layout": {"xaxis": {"visible": False}, "yaxis": {"visible": False}}}


def graph(gid: str, figure: dict = BLANK, config: dict = GRAPH_CONFIG,
          named: bool = True) -> html.Div:
    """A graph in a box of fixed height: a responsive dcc.Graph fills its parent
    (``height: 100%``), so the box, not the graph, sets the height (assets/style.css).

    ``named``: the box is a ``role="figure"`` whose aria-label, the graph's text
    alternative, the callbacks write (describe.py); a paper figure is named by its
    caption instead."""
    a11y = {"role": "figure"} if named else {}
    return html.Div(className="graph-box", id=ids.graph_box(gid), **a11y, children=[
        dcc.Graph(id=gid, figure=figure, config=config, className="graph")])


def _live_tab() -> list:
    return [html.Div(className="plots", children=[
        html.Div(className="panel", children=[graph(ids.GRAPH_LOCUS)]),
        html.Div(className="panel", children=[graph(ids.GRAPH_KAPPA)]),
        html.Div(className="panel wide", children=[graph(ids.GRAPH_ACCEL)]),
        html.Div(className="panel wide", children=[
            html.H2(text("readouts")), *live_tables()]),
    ])]


def _paper_tab() -> list:
    """One panel per paper figure; the paper callbacks (one a figure) fill them while the tab
    is shown."""
    return [html.Div(className="plots paper", children=[
        html.Figure(className="panel", **{"aria-labelledby": ids.paper_graph(key) + "-caption"},
                    children=[
                        graph(ids.paper_graph(key), config=PAPER_GRAPH_CONFIG, named=False),
                        html.Figcaption(id=ids.paper_graph(key) + "-caption",
                                        className="caption"),
                    ]) for key in ids.PAPER_KEYS])]


def _equations_tab() -> list:
    return [html.Div(className="panel equations", children=[
        dcc.Store(id=ids.EQUATIONS_DOC),
        html.Div(id=ids.EQUATIONS)])]


def _design_tab() -> list:
    """The Design tab: its own controls, four graphs and a readout table (filled by the
    design callback while the tab is shown)."""
    d = DESIGN_DEFAULTS
    controls = html.Div(className="panel design-controls", children=[
        html.P(text("d_intro"), className="caption"),
        html.Div(className="control", children=[
            html.Label(text("d_form"), htmlFor=ids.DESIGN_FORM, id=ids.DESIGN_FORM + "-label"),
            dcc.RadioItems(id=ids.DESIGN_FORM, value=d["form"], options=form_options("en"),
                           className="form-options")]),
        html.Div(className="control", children=[
            html.Label([html.Span("σ", className="sym"), html.Span(" [–]", className="unit"),
                        " ", text("d_sigma", className="what")], htmlFor=ids.INPUT_STROKE,
                       id=ids.SLIDER_STROKE + "-label"),
            html.Div(className="slider-row", children=[
                dcc.Slider(id=ids.SLIDER_STROKE, min=0.0, max=4.0, step=0.05, value=d["sigma"],
                           marks={v: f"{v:g}" for v in (0, 1, 2, 3, 4)}, updatemode="mouseup",
                           included=False, disabled=d["form"] != "stroke",
                           allow_direct_input=False, className="slider",
                           tooltip={"placement": "bottom", "always_visible": False}),
                number_box(ids.INPUT_STROKE, format_number(d["sigma"]),
                           disabled=d["form"] != "stroke")])]),
        html.Div(className="control inline", children=[
            html.Label([html.Span("ζ_min", className="sym"), html.Span(" [–]", className="unit"),
                        " ", text("d_zeta_min", className="what")], htmlFor=ids.INPUT_ZETA_MIN),
            number_box(ids.INPUT_ZETA_MIN, format_number(d["zeta_min"]))]),
        html.Div(className="control inline", children=[
            html.Label([html.Span("T_s", className="sym"), html.Span(" [s]", className="unit"),
                        " ", text("d_ts", className="what")], htmlFor=ids.INPUT_TS),
            number_box(ids.INPUT_TS, format_number(d["t_s"]))]),
        dcc.Checklist(id=ids.CHECK_WK, options=wk_options("en"),
                      value=["on"] if d["wk"] else [], className="toggle"),
    ])
    return [html.Div(className="plots design", children=[
        controls,
        html.Div(className="panel", children=[graph(ids.GRAPH_DESIGN["locus"])]),
        html.Div(className="panel", children=[graph(ids.GRAPH_DESIGN["frequency"])]),
        html.Div(className="panel", children=[graph(ids.GRAPH_DESIGN["accel"])]),
        html.Div(className="panel", children=[graph(ids.GRAPH_DESIGN["weighted"])]),
        html.Div(className="panel wide", children=[
            # focusable: on a phone the table scrolls sideways, from the keyboard too
            html.Div(id=ids.DESIGN_READOUTS, className="readouts", tabIndex=0)]),
    ])]


def form_options(lang: str) -> list[dict]:
    return [{"label": tr(lang, FORM_LABELS[f]), "value": f} for f in FORMS]


def wk_options(lang: str) -> list[dict]:
    return [{"label": tr(lang, "d_wk"), "value": "on"}]


def errata_items(lang: str) -> list[list]:
    """The errata list's items in ``lang`` (the language callback rewrites them), as its
    store holds them: each a sentence of words and of the printed and correct forms as
    MathML elements of the Equations tab's TeX (:func:`.mathml.mathml_tree`), drawn by
    assets/mathml.js."""
    return [[mathml_tree(value) if kind == "tex" else value
             for kind, value in erratum_parts(key, lang)] for key in ERRATA]


def _errata() -> html.Details:
    """Every misprint of the paper, closed until asked for: what the captions cite."""
    return html.Details(id=ids.ERRATA, className="errata", children=[
        html.Summary(text("errata_title")),
        html.P(text("errata_intro")),
        dcc.Store(id=ids.ERRATA_STORE, data=errata_items("en")),
        html.Ul(id=ids.ERRATA_LIST, className="errata-list"),
    ])


def _messages() -> html.Div:
    """The one place for messages: the main one (the parameters and the link), the
    Design tab's and a preset's notice, one below the other (assets/style.css), none
    covering another."""
    return html.Div(className="messages", children=[
        html.Div(id=ids.MESSAGE, className="message", role="alert", **{"aria-live": "polite"}),
        html.Div(id=ids.DESIGN_MESSAGE, className="message", role="alert"),
        html.Div(id=ids.NOTICE, className="message notice", role="status",
                 **{"aria-live": "polite"}),
    ])


def build_layout() -> html.Div:
    """The page: controls on the left; live plots, paper figures and equations in tabs."""
    # mobile_breakpoint=0: the tabs stay in one row on a phone (stacked they fill a screen)
    tabs = dcc.Tabs(id=ids.TABS, value="live", className="tabs", mobile_breakpoint=0, children=[
        dcc.Tab(label=tr("en", "tab_live"), value="live", id=ids.TAB_LIVE,
                children=_live_tab()),
        dcc.Tab(label=tr("en", "tab_paper"), value="paper", id=ids.TAB_PAPER,
                children=_paper_tab()),
        dcc.Tab(label=tr("en", "tab_equations"), value="equations", id=ids.TAB_EQUATIONS,
                children=_equations_tab()),
        dcc.Tab(label=tr("en", "tab_design"), value="design", id=ids.TAB_DESIGN,
                children=_design_tab()),
    ])
    return html.Div(id=ids.PAGE, className="page", children=[
        dcc.Location(id=ids.URL, refresh=False),
        dcc.Store(id=ids.LINK, storage_type="memory"),
        dcc.Store(id=ids.HISTORY, storage_type="memory"),
        dcc.Store(id=ids.VIEW_STORE, storage_type="memory"),
        dcc.Store(id=ids.BA_STEP, storage_type="memory"),
        dcc.Store(id=ids.FAMILY, storage_type="memory"),
        dcc.Store(id=ids.FAMILY_REQUEST, storage_type="memory"),
        dcc.Store(id=ids.FAMILY_ASK, storage_type="memory"),
        dcc.Store(id=ids.PAPER_STORE, storage_type="memory"),
        dcc.Store(id=ids.EQUATIONS_STORE, storage_type="memory"),
        dcc.Store(id=ids.DESIGN_STORE, storage_type="memory"),
        html.Header(className="header", children=[
            html.Div(className="header-text", children=[
                html.H1(text("title")), html.P(text("intro"))]),
            html.Div(className="lang", children=[
                html.Button(text("present"), id=ids.PRESENT_BUTTON, n_clicks=0,
                            className="present-button", title=tr("en", "present_title"),
                            **{"aria-pressed": "false"}),
                html.Label(text("language"), htmlFor=ids.LANG_SWITCH,
                           id=ids.LANG_SWITCH + "-label"),
                dcc.RadioItems(id=ids.LANG_SWITCH, inline=True, value="en",
                               options=[{"label": name, "value": code}
                                        for code, name in LANG_NAMES.items()]),
            ]),
        ]),
        _messages(),
        html.Main(className="layout", children=[_controls(), html.Div(className="views",
                                                                      children=[tabs])]),
        html.Footer(className="footer", children=[text("footer"), _errata()]),
    ])

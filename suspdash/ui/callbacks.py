"""The callbacks, by concern; each body is a line or two that delegates.

- **the live plots** (:data:`OUTPUTS`, :data:`INPUTS`): the sliders, their number boxes,
  Z and the regulator toggle, Back/Forward and the presets (the history store), the
  language, the tab and presentation mode → the three live plots, the readouts, the
  text alternatives, the b/a label, the message, the link and the view store.
  :mod:`.state` resolves what fired, :mod:`.live` draws it; the controls it moves are
  set with Dash's ``set_props``.
- **presets and defaults**: a preset button → the history store (a link to apply).
- **language**: every translated text, label and option list.
- **the tabs**: the paper figures, the equations, the Design tab (its settings too).
- **exports**: the CSV, JSON and HTML report of the state shown.
- **in the browser** (assets/suspdash.js): the b/a sweep, the link into the address bar
  (one history entry per run of steps), Back/Forward into the history store, the page
  title, full screen, the presentation mode's parameter panel, closing a message.

State lives in the browser (the link and the view store), never in this process, so
any number of gunicorn workers can answer any request. Inputs and outputs are named
(Dash's dictionary signatures).
"""

from __future__ import annotations

import base64
import functools
from urllib.parse import urlsplit, urlunsplit

from dash import ALL, ClientsideFunction, Input, Output, State, ctx, no_update, set_props
from dash.exceptions import PreventUpdate

from . import ids
from . import present as present_style
from .describe import DESIGN_GRAPHS, LIVE_GRAPHS, design_alts
from .design import design_view
from .equations import equations_doc
from .export import export_file
from .family import b_a_family
from .i18n import LANGS, tr
from .layout import (
    errata_items,
    form_options,
    preset_label,
    preset_title,
    speed_options,
    toggle_options,
    wk_options,
)
from .live import TAB_VIEWS, live_update, message, mode_props
from .paper import paper_figures
from .plotkit import graph_config
from .results import Bundle, DesignSettings
from .state import (
    SLIDER_ORDER,
    Controls,
    Page,
    live_trigger,
    preset_link,
    preset_name,
    resolve,
)
from .urlstate import (
    PARAMS,
    Search,
    check_design,
    defaults,
    encode_query,
    format_number,
    parse_choices,
    parse_design,
    parse_query,
    validate,
)

GRAPHS = (ids.GRAPH_LOCUS, ids.GRAPH_KAPPA, ids.GRAPH_ACCEL)    # in describe.LIVE_GRAPHS' order

# -- the live plots ---------------------------------------------------------------------------

#: The live callback's outputs, by name (15).
OUTPUTS = {
    "figures": {"locus": Output(ids.GRAPH_LOCUS, "figure"),
                "kappa": Output(ids.GRAPH_KAPPA, "figure"),
                "accel": Output(ids.GRAPH_ACCEL, "figure")},
    # the graphs' text alternatives (describe.py), on each graph's box
    "alt": {name: Output(ids.graph_box(gid), "aria-label")
            for name, gid in zip(LIVE_GRAPHS, GRAPHS, strict=True)},
    "readouts": Output(ids.READOUTS, "data"),
    "message": Output(ids.MESSAGE, "children"),
    "link": Output(ids.LINK, "data"),
    "store": Output(ids.VIEW_STORE, "data"),
    "boxes": {n: Output(ids.BOXES[n], "value") for n in SLIDER_ORDER},
}
#: The live callback's inputs, by name. The link the page was opened with is read on the
#: first render (a state: dcc.Location's search does not change after it).
INPUTS = {
    "controls": {
        # the b/a slider is the browser's (assets/suspdash.js draws its steps from the b/a
        # family): a step it cannot draw comes as the b/a step store
        "values": {n: Input(ids.SLIDERS[n], "value") for n in SLIDER_ORDER if n != "ba"},
        "drags": {n: Input(ids.SLIDERS[n], "drag_value") for n in SLIDER_ORDER if n != "ba"},
        # a box commits on Enter or on leaving it (its text is a state: the text the
        # app writes into it, e.g. the browser's b/a step, is no commit)
        "submits": {n: Input(ids.BOXES[n], "n_submit") for n in SLIDER_ORDER},
        "blurs": {n: Input(ids.BOXES[n], "n_blur") for n in SLIDER_ORDER},
        "Z_submit": Input(ids.INPUT_Z, "n_submit"),
        "Z_blur": Input(ids.INPUT_Z, "n_blur"),
        "toggle": Input(ids.TOGGLE_CONTROL, "value"),
    },
    "apply": Input(ids.HISTORY, "data"),
    "ba_step": Input(ids.BA_STEP, "data"),
    "lang": Input(ids.LANG_SWITCH, "value"),
    "view": Input(ids.TABS, "value"),
    "present": Input(ids.PRESENT_BUTTON, "n_clicks"),
}
STATES = {"store": State(ids.VIEW_STORE, "data"), "link": State(ids.LINK, "data"),
          "opened": State(ids.URL, "search"),
          "ba": {"value": State(ids.SLIDER_BA, "value"),
                 "drag": State(ids.SLIDER_BA, "drag_value")},
          "boxes": {n: State(ids.BOXES[n], "value") for n in SLIDER_ORDER},
          "Z": State(ids.INPUT_Z, "value")}


def live_call(fired: list, controls: dict, apply, ba_step, lang, view, store, link, opened,
              ba: dict, boxes: dict, Z=None) -> dict:
    """The live callback: ``fired`` is Dash's ``ctx.triggered_prop_ids``; the rest are
    its named inputs and states (``ba``: the b/a slider's value and drag_value;
    ``boxes``: the number boxes' text; ``Z``: Z's box's text). Returns the outputs by
    name; sets the controls it moves with ``set_props``."""
    group = dict(controls) if isinstance(controls, dict) else {}
    group["boxes"], group["Z"] = boxes, Z
    ba = ba if isinstance(ba, dict) else {}
    for key, prop in (("values", "value"), ("drags", "drag")):
        group[key] = {**(group.get(key) or {}), "ba": ba.get(prop)}
    values = Controls.of(group)
    trigger = live_trigger(fired, values)
    step = resolve(trigger, values, Page.of(link, store, lang, view), opened, apply, ba_step)
    if step.settled and not step.from_link:
        raise PreventUpdate
    update = live_update(step, values)
    for cid, props in update.controls.items():
        set_props(cid, props)
    return update.outputs


def family_call(request) -> dict:
    """The family callback: the b/a family (family.py) of the state a settled step asked
    for. The request comes back from the browser: it is validated as a view store is."""
    params, lang = params_from_store(request)
    present = isinstance(request, dict) and request.get("present") is True
    return b_a_family(params, lang, present)


def _register_live(app) -> None:
    @app.callback(output=OUTPUTS, inputs=INPUTS, state=STATES)
    def on_live(controls, apply, ba_step, lang, view, present, store, link, opened, ba,
                boxes, Z):
        return live_call(list(ctx.triggered_prop_ids), controls, apply, ba_step, lang, view,
                         store, link, opened, ba, boxes, Z)

    # after a settled step (the live callback asks for it, the browser passes it on once
    # the state has stayed a moment: a key held down asks for one family, not one a press)
    app.clientside_callback(
        ClientsideFunction("family", "ask"),
        Output(ids.FAMILY_ASK, "data"), Input(ids.FAMILY_REQUEST, "data"),
        prevent_initial_call=True)
    app.callback(Output(ids.FAMILY, "data"), Input(ids.FAMILY_ASK, "data"),
                 prevent_initial_call=True)(family_call)

    @app.callback(Output(ids.HISTORY, "data"),
                  Input({"type": ids.PRESET, "index": ALL}, "n_clicks"),
                  State(ids.LINK, "data"), State(ids.HISTORY, "data"),
                  prevent_initial_call=True)
    def on_preset(clicks, link, history):
        if not any(clicks or []):
            raise PreventUpdate
        return preset_apply(ctx.triggered_id, link, history)


def preset_apply(component_id, link, history) -> dict:
    """The history store's new value for a click on preset button ``component_id``: the
    preset's link, to apply as Back/Forward does, and the preset's name (a paper figure
    says what else it set)."""
    n = history.get("n") if isinstance(history, dict) else None
    n = n + 1 if isinstance(n, int) and not isinstance(n, bool) and abs(n) < 2**31 else 1
    name = preset_name(component_id)
    return {"search": preset_link(name, link), "n": n, "preset": name}



#: The language callback's outputs, by name (:func:`translate` gives their values).
LANGUAGE_OUTPUTS = {
    "texts": Output({"type": ids.I18N, "key": ALL}, "children"),
    "preset_labels": Output({"type": ids.PRESET, "index": ALL}, "children"),
    "preset_titles": Output({"type": ids.PRESET, "index": ALL}, "title"),
    "tabs": {"live": Output(ids.TAB_LIVE, "label"), "paper": Output(ids.TAB_PAPER, "label"),
             "equations": Output(ids.TAB_EQUATIONS, "label"),
             "design": Output(ids.TAB_DESIGN, "label")},
    "toggle": Output(ids.TOGGLE_CONTROL, "options"),
    "speed": Output(ids.SWEEP_SPEED, "options"),
    "form": Output(ids.DESIGN_FORM, "options"), "wk": Output(ids.CHECK_WK, "options"),
    "present_title": Output(ids.PRESENT_BUTTON, "title"),
    "errata": Output(ids.ERRATA_STORE, "data"),
}


def _components(node):
    """``node`` and every component under it (through ``children``)."""
    if isinstance(node, (list, tuple)):
        for item in node:
            yield from _components(item)
    elif hasattr(node, "to_plotly_json"):
        yield node
        yield from _components(getattr(node, "children", None))


def _index(page) -> tuple[dict, dict]:
    """The components of ``page`` by string id, and those of a dictionary id by its type
    (in the page's order)."""
    by_id, by_type = {}, {}
    for node in _components(page):
        cid = getattr(node, "id", None)
        if isinstance(cid, dict):
            by_type.setdefault(cid.get("type"), []).append(node)
        elif isinstance(cid, str):
            by_id[cid] = node
    return by_id, by_type


def localize(page, lang: str, present: bool = False):
    """``page`` (:func:`.layout.build_layout`'s, in English) as the first callbacks of a
    link in ``lang`` and presentation mode leave it: the language callback's outputs
    (:data:`LANGUAGE_OUTPUTS`, :func:`translate`), the language switch, the page's class
    and the presentation button. A link's page is then drawn in its language from Dash's
    first render. Returns ``page``, changed in place."""
    by_id, by_type = _index(page)
    texts, presets = by_type.get(ids.I18N, []), by_type.get(ids.PRESET, [])
    values = translate(lang, [n.id["key"] for n in texts], [n.id["index"] for n in presets])

    def put(spec, value):
        if isinstance(spec, dict):
            for name, inner in spec.items():
                put(inner, value[name])
        elif isinstance(spec.component_id, dict):      # a wildcard: its nodes, in order
            for node, v in zip(by_type[spec.component_id["type"]], value, strict=True):
                setattr(node, spec.component_property, v)
        else:
            setattr(by_id[spec.component_id], spec.component_property, value)

    put(LANGUAGE_OUTPUTS, values)
    for cid, props in {ids.LANG_SWITCH: {"value": lang}, **mode_props(present)}.items():
        for name, value in props.items():
            setattr(by_id[cid], name, value)
    return page


def translate(lang: str, keys: list[str], presets: list[str]) -> dict:
    """The language callback's outputs, by name: every translatable span, the preset
    buttons' labels and tooltips, the tab labels, and the option labels of the toggle,
    the sweep speed, the cost formulation and the Wk check box, and the errata list."""
    return {"texts": [tr(lang, k) for k in keys],
            "preset_labels": [preset_label(n, lang) for n in presets],
            "preset_titles": [preset_title(n, lang) for n in presets],
            "tabs": {v: tr(lang, "tab_" + v) for v in ("live", *TAB_VIEWS)},
            "toggle": toggle_options(lang), "speed": speed_options(lang),
            "form": form_options(lang), "wk": wk_options(lang),
            "present_title": tr(lang, "present_title"), "errata": errata_items(lang)}


def params_from_store(data) -> tuple[dict, str]:
    """Parameters and language from the view store. It comes back from the browser, so
    every value is validated again; anything unusable falls back to its default."""
    params = defaults()
    stored = data.get("params") if isinstance(data, dict) else None
    if isinstance(stored, dict):
        for p in PARAMS:
            x, _ = validate(p.name, stored.get(p.name))
            if x is not None:
                params[p.name] = x
    lang = data.get("lang") if isinstance(data, dict) else None
    return params, lang if lang in LANGS else "en"


#: The paper figures, each in a callback of its own (its figure and its caption): the
#: browser draws each as it comes, in a task of its own, so the page answers a tap or a
#: scroll between figures (two groups of seven were two main-thread tasks of 0.7–0.8 s
#: on a desk CPU); the core's part is computed once for all (results.PAPERS).
PAPER_GROUPS = tuple((k,) for k in ids.PAPER_KEYS)


def paper_outputs(data, keys: tuple[str, ...] = ids.PAPER_KEYS) -> dict:
    """Figure and caption of each paper figure of ``keys``, by figure key; in
    presentation mode the figures in its style (large type, thick lines)."""
    params, lang = params_from_store(data)
    present = isinstance(data, dict) and data.get("present") is True
    style = present_style.figure if present else (lambda fig: fig)
    figs = {f.key: f for f in paper_figures(Bundle.of(params), lang, keys)}
    return {key: {"figure": style(figs[key].figure), "caption": figs[key].caption}
            for key in keys}


def paper_call(data, keys: tuple[str, ...]) -> dict:
    """The paper callback: :func:`paper_outputs`, each graph's config (its toolbar in the
    figures' language) set with them (dcc.Graph takes it with the figure that follows)."""
    config = graph_config(params_from_store(data)[1], paper=True)
    for key in keys:
        set_props(ids.paper_graph(key), {"config": config})
    return paper_outputs(data, keys)


def equations_output(data) -> dict:
    """The Equations tab's MathML (equations.equations_doc) for the state in the view
    store."""
    params, lang = params_from_store(data)
    return equations_doc(Bundle.of(params), lang)


DESIGN_CONTROLS = {"form": (ids.DESIGN_FORM, "value"), "sigma": (ids.SLIDER_STROKE, "value"),
                   "sigma_box": (ids.INPUT_STROKE, "value"),
                   "zeta_min": (ids.INPUT_ZETA_MIN, "value"), "t_s": (ids.INPUT_TS, "value"),
                   "wk": (ids.CHECK_WK, "value")}


def design_outputs(data, form, sigma, zeta_min, t_s, wk, search=None, trigger=None,
                   sigma_box=None) -> dict:
    """The Design tab's outputs, by name: four figures and their text alternatives, the
    readout table, a message for rejected settings, whether the stroke slider (and its
    number box ``sigma_box``) is unused, the link (with the settings in it) and the
    controls.

    Triggered by the state (the tab shown, a slider moved, Back): the link's settings
    win and are copied to the controls. Triggered by a control: its settings win and
    are written to the link.
    """
    if not isinstance(data, dict):
        raise PreventUpdate
    params, lang = params_from_store(data)
    search = Search(search if isinstance(search, str) else "")
    from_link = trigger in (None, ids.DESIGN_STORE)
    if from_link:
        design, messages = parse_design(search, lang)
    else:     # a rejected value keeps the link's, the last accepted
        typed_sigma = trigger == ids.INPUT_STROKE
        kept = parse_design(search)[0]
        design, messages = check_design(
            {"form": form, "sigma": sigma_box if typed_sigma else sigma, "zeta_min": zeta_min,
             "t_s": t_s, "wk": isinstance(wk, list) and "on" in wk}, lang, kept)
        if trigger in ids.NUMBER_BOXES and not messages and design == kept:
            raise PreventUpdate     # a box left as it reads: no change, a message stays
    bundle = Bundle.of(params, DesignSettings.of(design))
    view = design_view(bundle, lang)
    url_out = no_update
    if not from_link:
        base, _ = parse_query(search)
        choices, _ = parse_choices(search)
        query = encode_query(base, design, **choices)
        url_out = query if query != search else no_update
    controls = {"form": design["form"], "sigma": design["sigma"],
                **{k: format_number(design[src]) for k, src in
                   (("sigma_box", "sigma"), ("zeta_min", "zeta_min"), ("t_s", "t_s"))},
                "wk": ["on"] if design["wk"] else []}
    if not from_link:
        # the control used and what follows it: a box reads back the value taken (the
        # one kept, when its text was rejected: the message quotes the text)
        moved = {ids.SLIDER_STROKE: ("sigma_box",), ids.INPUT_STROKE: ("sigma", "sigma_box"),
                 ids.INPUT_ZETA_MIN: ("zeta_min",), ids.INPUT_TS: ("t_s",)}.get(trigger, ())
        controls = {k: v if k in moved else no_update for k, v in controls.items()}
    return {"figures": {k: getattr(view, k) for k in DESIGN_GRAPHS},
            "configs": dict.fromkeys(DESIGN_GRAPHS, graph_config(lang)),
            "alt": design_alts(bundle.design, lang),
            "readouts": view.readouts, "message": message(messages, lang),
            "stroke_disabled": design["form"] != "stroke",
            "stroke_box_disabled": design["form"] != "stroke", "url": url_out,
            "controls": controls}


def export_download(kind: str, data, href=None) -> dict:
    """The file of one export button, as dcc.Download data: the state in the view store,
    with the Design settings of the page's link ``href`` (which the file's own link
    reopens)."""
    params, lang = params_from_store(data)
    href = href if isinstance(href, str) else None
    design, _ = parse_design(Search("?" + urlsplit(href).query if href else ""))
    name, content, mime = export_file(kind, Bundle.of(params, DesignSettings.of(design)), lang,
                                      href)
    return {"content": base64.b64encode(content).decode("ascii"), "filename": name,
            "type": mime, "base64": True}


def page_href(opened_href, link) -> str | None:
    """The page's address now: the one it was opened with (dcc.Location's href, which
    the steps do not update) with the link store's query."""
    if not isinstance(opened_href, str):
        return None
    if not isinstance(link, str) or not link.startswith("?"):
        return opened_href
    parts = urlsplit(opened_href)
    return urlunsplit((parts.scheme, parts.netloc, parts.path, link[1:], ""))


def _register_language(app) -> None:
    @app.callback(output=LANGUAGE_OUTPUTS, inputs={"lang": Input(ids.LANG_SWITCH, "value")},
                  prevent_initial_call=True)
    def on_language(lang):
        outs = ctx.outputs_grouping
        return translate(lang if lang in LANGS else "en",
                         [o["id"]["key"] for o in outs["texts"]],
                         [o["id"]["index"] for o in outs["preset_labels"]])


def _register_tabs(app) -> None:
    # The tabs' own callbacks run only while their tab is shown (see live.tab_stores).
    for keys in PAPER_GROUPS:
        paper_out = {k: {"figure": Output(ids.paper_graph(k), "figure"),
                         "caption": Output(ids.paper_graph(k) + "-caption", "children")}
                     for k in keys}
        app.callback(output=paper_out, inputs={"data": Input(ids.PAPER_STORE, "data")},
                     prevent_initial_call=True)(functools.partial(paper_call, keys=keys))
    app.callback(Output(ids.EQUATIONS_DOC, "data"), Input(ids.EQUATIONS_STORE, "data"),
                 prevent_initial_call=True)(equations_output)
    # drawn in the browser with the DOM's own MathML (assets/mathml.js)
    app.clientside_callback(ClientsideFunction("mathml", "equations"),
                            Input(ids.EQUATIONS_DOC, "data"), State(ids.EQUATIONS, "id"),
                            prevent_initial_call=True)

    output = {
        "figures": {k: Output(ids.GRAPH_DESIGN[k], "figure") for k in DESIGN_GRAPHS},
        "alt": {k: Output(ids.graph_box(ids.GRAPH_DESIGN[k]), "aria-label")
                for k in DESIGN_GRAPHS},
        # the settings' controls read back what the tab took: outputs, so that setting
        # them does not call this callback again (they are its inputs too)
        "controls": {k: Output(cid, prop) for k, (cid, prop) in DESIGN_CONTROLS.items()},
    }
    #: what no callback reads: set (the readouts, the message, the link, the stroke
    #: controls' state)
    sets = {"readouts": (ids.DESIGN_READOUTS, "children"),
            "message": (ids.DESIGN_MESSAGE, "children"), "url": (ids.LINK, "data"),
            "stroke_disabled": (ids.SLIDER_STROKE, "disabled"),
            "stroke_box_disabled": (ids.INPUT_STROKE, "disabled")}
    # a number box commits on Enter or on leaving it: its text is a state
    boxes = {k for k, (cid, _) in DESIGN_CONTROLS.items() if cid in ids.NUMBER_BOXES}
    inputs = {"data": Input(ids.DESIGN_STORE, "data"),
              **{k: Input(cid, prop) for k, (cid, prop) in DESIGN_CONTROLS.items()
                 if k not in boxes},
              "commits": [Input(DESIGN_CONTROLS[k][0], event) for k in sorted(boxes)
                          for event in ("n_submit", "n_blur")]}
    state = {"search": State(ids.LINK, "data"),
             "typed": {k: State(*DESIGN_CONTROLS[k]) for k in sorted(boxes)}}

    @app.callback(output=output, inputs=inputs, state=state, prevent_initial_call=True)
    def on_design(data, form, sigma, wk, commits, search, typed):
        out = design_outputs(data, form, sigma, typed["zeta_min"], typed["t_s"], wk, search,
                             ctx.triggered_id, typed["sigma_box"])
        for key, (cid, prop) in sets.items():
            if out[key] is not no_update:
                set_props(cid, {prop: out[key]})
        for k, config in out["configs"].items():   # taken with the figure that follows
            set_props(ids.GRAPH_DESIGN[k], {"config": config})
        return {k: out[k] for k in output}


def _register_exports(app) -> None:
    @app.callback(Output(ids.DOWNLOAD, "data"),
                  Input({"type": ids.EXPORT, "index": ALL}, "n_clicks"),
                  State(ids.VIEW_STORE, "data"), State(ids.URL, "href"),
                  State(ids.LINK, "data"), prevent_initial_call=True)
    def on_export(clicks, data, href, link):
        fired = ctx.triggered_id
        if not isinstance(fired, dict) or not any(clicks):
            raise PreventUpdate
        return export_download(fired.get("index"), data, page_href(href, link))


def _register_clientside(app) -> None:
    # the b/a sweep animation runs in the browser: no round trip per tick for the slider
    app.clientside_callback(
        ClientsideFunction("suspdash", "sweepToggle"),
        Output(ids.SWEEP_INTERVAL, "disabled"), Output(ids.SWEEP_BUTTON, "className"),
        Output(ids.SWEEP_BUTTON, "aria-pressed"),
        Input(ids.SWEEP_BUTTON, "n_clicks"), State(ids.SWEEP_INTERVAL, "disabled"),
        prevent_initial_call=True)
    app.clientside_callback(
        ClientsideFunction("suspdash", "sweepTick"),
        Output(ids.SLIDER_BA, "value"), Output(ids.SWEEP_STORE, "data"),
        Input(ids.SWEEP_INTERVAL, "n_intervals"), State(ids.SLIDER_BA, "value"),
        State(ids.SWEEP_STORE, "data"), State(ids.SWEEP_SPEED, "value"),
        State(ids.SWEEP_INTERVAL, "disabled"), prevent_initial_call=True)
    # a b/a step on the family's positions: drawn in the browser (assets/family.js)
    app.clientside_callback(
        ClientsideFunction("family", "baStep"),
        Input(ids.SLIDER_BA, "value"), Input(ids.SLIDER_BA, "drag_value"),
        State(ids.FAMILY, "data"), State(ids.VIEW_STORE, "data"), State(ids.LINK, "data"),
        State(ids.TOGGLE_CONTROL, "value"), State(ids.TABS, "value"),
        prevent_initial_call=True)
    # the errata list's MathML, drawn from its store (the words of the language shown)
    app.clientside_callback(
        ClientsideFunction("mathml", "draw"),
        Input(ids.ERRATA_STORE, "data"), State(ids.ERRATA_LIST, "id"))
    # the link into the address bar: at once, one history entry per settled value
    app.clientside_callback(
        ClientsideFunction("suspdash", "writeLink"),
        Input(ids.LINK, "data"), prevent_initial_call=True)
    app.clientside_callback(
        ClientsideFunction("suspdash", "setTitle"),
        Input(ids.LANG_SWITCH, "value"), prevent_initial_call=True)
    # presentation mode: the browser's full screen needs the click (the server restyles)
    app.clientside_callback(
        ClientsideFunction("suspdash", "fullScreen"),
        Input(ids.PRESENT_BUTTON, "n_clicks"), prevent_initial_call=True)
    app.clientside_callback(
        ClientsideFunction("suspdash", "moreControls"),
        Output(ids.CONTROLS, "className"), Output(ids.MORE_CONTROLS, "aria-expanded"),
        Output(ids.MORE_CONTROLS_BAR, "aria-expanded"),
        Input(ids.MORE_CONTROLS, "n_clicks"), Input(ids.MORE_CONTROLS_BAR, "n_clicks"),
        State(ids.CONTROLS, "className"), prevent_initial_call=True)


def register(app) -> None:
    """Attach the callbacks to ``app``."""
    _register_live(app)
    _register_language(app)
    _register_tabs(app)
    _register_exports(app)
    _register_clientside(app)


__all__ = [
    "INPUTS",
    "OUTPUTS",
    "STATES",
    "design_outputs",
    "equations_output",
    "export_download",
    "live_call",
    "localize",
    "page_href",
    "paper_outputs",
    "params_from_store",
    "preset_apply",
    "register",
    "translate",
]

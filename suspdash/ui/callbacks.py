"""The one callback: parse the inputs → run the core → figures (full, then Patch).

State lives in the browser (the URL and a small dcc.Store), never in this
process, so any number of gunicorn workers can answer any request.
"""

from __future__ import annotations

import base64
import json
import math

from dash import (
    ALL,
    ClientsideFunction,
    Input,
    Output,
    Patch,
    State,
    callback_context,
    html,
    no_update,
)
from dash.exceptions import PreventUpdate

from .. import ParameterError
from . import ids
from .design import design_view
from .equations import equations_markdown
from .export import export_file
from .figures import (
    accel_base,
    accel_updates,
    apply_updates,
    compute,
    display_step,
    kappa_base,
    kappa_updates,
    locus_base,
    locus_updates,
)
from .i18n import LANGS, tr
from .layout import (
    form_options,
    preset_label,
    preset_title,
    speed_options,
    toggle_options,
    wk_options,
)
from .paper import paper_figures
from .readouts import fmt, readout_updates, readouts
from .urlstate import (
    CHOICES,
    PARAMS,
    PRESETS,
    check_design,
    defaults,
    encode_query,
    parse_choices,
    parse_design,
    parse_query,
    validate,
)

SLIDER_ORDER = ("zeta", "m", "f_n", "ba", "f_in")
SLIDER_IDS = tuple(ids.SLIDERS[name] for name in SLIDER_ORDER)


def ba_from_exponent(exponent: float) -> float:
    """b/a [kg²] from the b/a slider's value, log₁₀(b/a)."""
    return float(10.0 ** exponent)


def ba_to_exponent(ba: float) -> float:
    return math.log10(ba) if ba > 0 else 5.0


def ba_label(ba: float, lang: str = "en") -> str:
    return tr(lang, "ba_off") if ba == 0 else f"= {fmt(ba)} kg²"


def _ba_from_slider(exponent, link_ba: float):
    """b/a [kg²] from the slider's exponent, for :func:`validate` to check.

    The slider still where the link put it keeps the link's exact b/a
    (10**log10(3e4) is 30000.00000000001). Anything but a plain finite number, or an
    exponent whose power leaves the floats, comes back as text such as '10^400', so that
    validate rejects it by name instead of overflowing or reading '5' as 5 kg².
    """
    if isinstance(exponent, bool) or not isinstance(exponent, (int, float)):
        return exponent if exponent is None else f"10^{exponent!s:.40}"
    if not math.isfinite(exponent) or not -300.0 <= exponent <= 300.0:
        return f"10^{exponent:g}"
    if link_ba > 0 and exponent == ba_to_exponent(link_ba):
        return link_ba
    return ba_from_exponent(exponent)


def read_controls(trigger, search, values, drags, Z, toggle, lang: str = "en"):
    """Parameters from the controls (falling back to the URL's), and messages.

    ``values``/``drags``: the five sliders' value and drag_value in SLIDER_ORDER.
    The slider being dragged contributes its drag_value.
    """
    base, _ = parse_query(search)
    params, messages = {}, []
    for name, sid, value, drag in zip(SLIDER_ORDER, SLIDER_IDS, values, drags, strict=True):
        raw = drag if (trigger == sid + ".drag_value" and drag is not None) else value
        if name == "ba":
            raw = _ba_from_slider(raw, base["ba"])
        x, msg = validate(name, raw, lang)
        if msg:
            messages.append(msg + tr(lang, "msg_keep"))
        params[name] = base[name] if x is None else x
    if trigger not in (ids.SLIDER_BA + ".value", ids.SLIDER_BA + ".drag_value") \
            and "on" not in (toggle if isinstance(toggle, list) else []):
        params["ba"] = 0.0
    x, msg = validate("Z", Z, lang)
    if msg:
        messages.append(msg + tr(lang, "msg_keep"))
    params["Z"] = base["Z"] if x is None else x
    return params, messages


def update(trigger: str | None, search, values, drags, Z, toggle, store,
           lang_value: str | None = "en", view_value: str | None = "live"):
    """The callback body, callable without Dash (tests call it directly).

    Returns the outputs in the order of :func:`register`'s Output list.
    ``lang_value``/``view_value``: the language switch and the tab shown.
    """
    messages = []
    set_controls = False
    write_url = True
    # what comes back from the browser is checked for shape first (a forged request may
    # send anything): a search that is no string reads as none, a store that is no dict
    # as a first render
    search = search if isinstance(search, str) else ""
    store = store if isinstance(store, dict) else None
    if trigger is not None and trigger.endswith(".drag_value"):
        i = SLIDER_IDS.index(trigger.split(".")[0])
        if drags[i] is None or drags[i] == values[i]:
            if store is not None:
                raise PreventUpdate  # a slider syncing drag_value to value, not a drag
            # the sliders' mount-time sync can overtake (and cancel) the first render:
            # then this call is the first render
            trigger = None
    from_url = trigger is None or trigger == ids.URL + ".search"
    if from_url or store is None:         # the link says which language and tab
        choices, _ = parse_choices(search)
        lang, view = choices["lang"], choices["view"]
    else:
        lang = lang_value if lang_value in LANGS else "en"
        view = view_value if view_value in CHOICES["view"][0] else "live"
    if trigger == ids.TABS + ".value" and store is not None:
        # the link changes, and the tab shown gets the state: its own callback draws it
        params, _ = parse_query(search)
        query = encode_query(params, parse_design(search)[0], lang=lang, view=view)
        return (query if query != (search or "") else no_update,
                *[no_update] * (N_OUTPUTS - 1 - len(TAB_VIEWS)), *_tab_stores(view, store))
    if from_url:
        params, messages = parse_query(search, lang)
        messages += parse_choices(search, lang)[1]
        set_controls = True
        # on the first load complete the link; on Back/Forward the URL already is the state
        write_url = store is None
    elif trigger.startswith("{"):
        name = _preset_name(trigger)
        params = dict(PRESETS.get(name, defaults()))
        set_controls = True
    else:
        params, messages = read_controls(trigger, search, values, drags, Z, toggle, lang)
        write_url = not trigger.endswith(".drag_value")

    try:
        res = compute(params)
    except ParameterError as err:  # validated above; kept so a gap can never crash a page
        params, res = defaults(), compute(defaults())
        messages.append(str(err))

    first = store is None or store.get("lang") != lang    # a new language redraws all
    curves_key = [params["m"], params["f_n"], params["zeta"]]
    step = display_step(res)                  # the waveforms' tail decimation
    grid_key = [*curves_key, params["f_in"], params["Z"], step]
    curves = first or store.get("curves") != curves_key
    grid = first or store.get("grid") != grid_key
    figs = []
    for base, updates in ((locus_base, locus_updates(res, curves, lang)),
                          (kappa_base, kappa_updates(res, curves, lang)),
                          (accel_base, accel_updates(res, grid, lang, step))):
        figs.append(apply_updates(base(lang), updates) if first
                    else apply_updates(Patch(), updates))

    query = encode_query(params, parse_design(search)[0], lang=lang, view=view)
    url_out = query if (write_url and query != (search or "")) else no_update
    if set_controls:
        ctrl = [params["zeta"], params["m"], params["f_n"], ba_to_exponent(params["ba"]),
                params["f_in"], params["Z"], ["on"] if params["ba"] > 0 else []]
    else:
        ctrl = [no_update] * 6 + [["on"] if params["ba"] > 0 else no_update]
        if trigger and trigger.startswith(ids.SLIDER_BA):
            ctrl[6] = ["on"]
    choice_out = [lang, view] if (from_url or store is None) else [no_update, no_update]
    store_out = {"curves": curves_key, "grid": grid_key, "lang": lang, "params": params}
    ro = readouts(res, lang) if first else apply_updates(Patch(), readout_updates(res, lang))
    return (url_out, *ctrl, *figs, ro, _message(messages, lang),
            ba_label(params["ba"], lang), store_out, *choice_out, *_tab_stores(view, store_out))


def _tab_stores(view: str, store: dict) -> list:
    """The state for the tabs' own stores: only the tab shown gets it, so the other tabs'
    callbacks do not run (a browser-side gate here cost ~25 ms a step)."""
    return [store if view == v else no_update for v in TAB_VIEWS]


def _message(messages: list[str], lang: str = "en") -> list:
    if not messages:
        return []
    return [html.Strong(tr(lang, "msg_head")), html.Ul([html.Li(m) for m in messages])]


def _preset_name(trigger: str) -> str:
    try:
        return json.loads(trigger.rsplit(".", 1)[0])["index"]
    except (ValueError, KeyError, TypeError):
        return "defaults"


OUTPUTS = (
    Output(ids.URL, "search"),
    *[Output(sid, "value") for sid in SLIDER_IDS],
    Output(ids.INPUT_Z, "value"), Output(ids.TOGGLE_CONTROL, "value"),
    Output(ids.GRAPH_LOCUS, "figure"), Output(ids.GRAPH_KAPPA, "figure"),
    Output(ids.GRAPH_ACCEL, "figure"), Output(ids.READOUTS, "children"),
    Output(ids.MESSAGE, "children"), Output(ids.BA_VALUE, "children"),
    Output(ids.VIEW_STORE, "data"), Output(ids.LANG_SWITCH, "value"), Output(ids.TABS, "value"),
    Output(ids.PAPER_STORE, "data"), Output(ids.EQUATIONS_STORE, "data"),
    Output(ids.DESIGN_STORE, "data"),
)
#: The views whose tab has a store of its own (see _tab_stores), in OUTPUTS order.
TAB_VIEWS = ("paper", "equations", "design")
N_OUTPUTS = len(OUTPUTS)


def translate(lang: str, keys: list[str], presets: list[str]) -> tuple:
    """The language callback's outputs: every translatable span, the preset buttons'
    labels and tooltips, the tab labels, and the option labels of the toggle and speed."""
    return ([tr(lang, k) for k in keys], [preset_label(n, lang) for n in presets],
            [preset_title(n, lang) for n in presets],
            tr(lang, "tab_live"), tr(lang, "tab_paper"), tr(lang, "tab_equations"),
            tr(lang, "tab_design"), toggle_options(lang), speed_options(lang),
            form_options(lang), wk_options(lang))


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


def paper_outputs(data) -> list:
    """Figure and caption of each paper figure, in ids.PAPER_KEYS order."""
    params, lang = params_from_store(data)
    figs = {f.key: f for f in paper_figures(params, lang)}
    out = []
    for key in ids.PAPER_KEYS:
        f = figs[key]
        out += [f.figure, f.caption]
    return out


def equations_output(data) -> str:
    params, lang = params_from_store(data)
    return equations_markdown(params, lang)


DESIGN_GRAPHS = ("locus", "accel", "weighted", "frequency")


def design_outputs(data, form, sigma, zeta_min, t_s, wk, search=None, trigger=None) -> list:
    """The Design tab, in the order of its callback's outputs: four figures, the readout
    table, a message for rejected settings, whether the stroke slider is unused, the
    link (with the settings in it) and the five controls.

    Triggered by the state (the tab shown, a slider moved, Back): the link's settings
    win and are copied to the controls. Triggered by a control: its settings win and
    are written to the link.
    """
    if not isinstance(data, dict):
        raise PreventUpdate
    params, lang = params_from_store(data)
    search = search if isinstance(search, str) else ""
    from_link = trigger in (None, ids.DESIGN_STORE + ".data")
    if from_link:
        design, messages = parse_design(search, lang)
    else:
        design, messages = check_design(
            {"form": form, "sigma": sigma, "zeta_min": zeta_min, "t_s": t_s,
             "wk": isinstance(wk, list) and "on" in wk}, lang)
    view = design_view(params, design["form"], design["sigma"], design["zeta_min"],
                       design["t_s"], design["wk"], lang)
    url_out = no_update
    if not from_link:
        base, _ = parse_query(search)
        choices, _ = parse_choices(search)
        query = encode_query(base, design, **choices)
        url_out = query if query != search else no_update
    controls = [design["form"], design["sigma"], design["zeta_min"], design["t_s"],
                ["on"] if design["wk"] else []]
    if not from_link:     # keep what the user typed (a rejected value stays visible)
        controls = [no_update] * 5
    return [*(getattr(view, k) for k in DESIGN_GRAPHS), view.readouts,
            _message(messages, lang), design["form"] != "stroke", url_out, *controls]


def export_download(kind: str, data) -> dict:
    """The file of one export button, as dcc.Download data."""
    params, lang = params_from_store(data)
    name, content, mime = export_file(kind, params, lang)
    return {"content": base64.b64encode(content).decode("ascii"), "filename": name,
            "type": mime, "base64": True}


def register(app) -> None:
    """Attach the callbacks to ``app``."""
    inputs = [Input(ids.URL, "search"),
              *[Input(sid, "value") for sid in SLIDER_IDS],
              *[Input(sid, "drag_value") for sid in SLIDER_IDS],
              Input(ids.INPUT_Z, "value"), Input(ids.TOGGLE_CONTROL, "value"),
              Input({"type": ids.PRESET, "index": ALL}, "n_clicks"),
              Input(ids.LANG_SWITCH, "value"), Input(ids.TABS, "value")]

    @app.callback(*OUTPUTS, *inputs, State(ids.VIEW_STORE, "data"))
    def on_change(search, *args):
        values, drags = args[0:5], args[5:10]
        Z, toggle, _clicks, lang, view, store = args[10:16]
        trigger = _trigger(callback_context)
        return update(trigger, search, values, drags, Z, toggle, store, lang, view)

    @app.callback(
        Output({"type": ids.I18N, "key": ALL}, "children"),
        Output({"type": ids.PRESET, "index": ALL}, "children"),
        Output({"type": ids.PRESET, "index": ALL}, "title"),
        Output(ids.TAB_LIVE, "label"), Output(ids.TAB_PAPER, "label"),
        Output(ids.TAB_EQUATIONS, "label"), Output(ids.TAB_DESIGN, "label"),
        Output(ids.TOGGLE_CONTROL, "options"), Output(ids.SWEEP_SPEED, "options"),
        Output(ids.DESIGN_FORM, "options"), Output(ids.CHECK_WK, "options"),
        Input(ids.LANG_SWITCH, "value"), prevent_initial_call=True)
    def on_language(lang):
        outs = callback_context.outputs_list
        return translate(lang if lang in LANGS else "en",
                         [o["id"]["key"] for o in outs[0]],
                         [o["id"]["index"] for o in outs[1]])

    # The tabs' own callbacks run only while their tab is shown (see _tab_stores).
    paper_out = [Output(ids.paper_graph(k) + suffix, prop) for k in ids.PAPER_KEYS
                 for suffix, prop in (("", "figure"), ("-caption", "children"))]
    app.callback(*paper_out, Input(ids.PAPER_STORE, "data"),
                 prevent_initial_call=True)(paper_outputs)
    app.callback(Output(ids.EQUATIONS, "children"), Input(ids.EQUATIONS_STORE, "data"),
                 prevent_initial_call=True)(equations_output)

    design_controls = [(ids.DESIGN_FORM, "value"), (ids.SLIDER_STROKE, "value"),
                       (ids.INPUT_ZETA_MIN, "value"), (ids.INPUT_TS, "value"),
                       (ids.CHECK_WK, "value")]

    @app.callback(
        *[Output(ids.GRAPH_DESIGN[k], "figure") for k in DESIGN_GRAPHS],
        Output(ids.DESIGN_READOUTS, "children"), Output(ids.DESIGN_MESSAGE, "children"),
        Output(ids.SLIDER_STROKE, "disabled"),
        Output(ids.URL, "search", allow_duplicate=True),
        *[Output(cid, prop) for cid, prop in design_controls],
        Input(ids.DESIGN_STORE, "data"), *[Input(cid, prop) for cid, prop in design_controls],
        State(ids.URL, "search"), prevent_initial_call=True)
    def on_design(data, form, sigma, zeta_min, t_s, wk, search):
        return design_outputs(data, form, sigma, zeta_min, t_s, wk, search,
                              _trigger(callback_context))

    @app.callback(Output(ids.DOWNLOAD, "data"),
                  Input({"type": ids.EXPORT, "index": ALL}, "n_clicks"),
                  State(ids.VIEW_STORE, "data"), prevent_initial_call=True)
    def on_export(clicks, data):
        fired = callback_context.triggered_id
        if not isinstance(fired, dict) or not any(clicks):
            raise PreventUpdate
        return export_download(fired.get("index"), data)

    # the b/a sweep animation runs in the browser: no round trip per tick for the slider
    app.clientside_callback(
        ClientsideFunction("suspdash", "sweepToggle"),
        Output(ids.SWEEP_INTERVAL, "disabled"), Output(ids.SWEEP_BUTTON, "className"),
        Output(ids.SWEEP_BUTTON, "aria-pressed"),
        Input(ids.SWEEP_BUTTON, "n_clicks"), State(ids.SWEEP_INTERVAL, "disabled"),
        prevent_initial_call=True)
    app.clientside_callback(
        ClientsideFunction("suspdash", "sweepTick"),
        Output(ids.SLIDER_BA, "value", allow_duplicate=True), Output(ids.SWEEP_STORE, "data"),
        Input(ids.SWEEP_INTERVAL, "n_intervals"), State(ids.SLIDER_BA, "value"),
        State(ids.SWEEP_STORE, "data"), State(ids.SWEEP_SPEED, "value"),
        prevent_initial_call=True)
    app.clientside_callback(
        ClientsideFunction("suspdash", "setTitle"),
        Input(ids.LANG_SWITCH, "value"), prevent_initial_call=True)


def _trigger(ctx) -> str | None:
    """'<id>.<prop>' of the input that fired, or None on the first render."""
    fired = [t["prop_id"] for t in ctx.triggered if t.get("prop_id") not in (None, ".")]
    if not fired:
        return None
    if any(p.startswith("{") and p.endswith(".n_clicks") for p in fired):
        return next(p for p in fired if p.startswith("{"))
    # a slider commit fires value (and maybe drag_value): prefer value; of several
    # drag_values (sliders mounting) take one that really differs from its value
    values = {t["prop_id"]: t.get("value") for t in ctx.triggered}
    for p in sorted(fired, key=lambda p: (not p.endswith(".value"), p)):
        if p.endswith(".drag_value"):
            sid = p.split(".")[0]
            if values.get(p) == ctx.inputs.get(sid + ".value"):
                continue
        return p
    return fired[0]


__all__ = ["OUTPUTS", "params_from_store", "read_controls", "register", "translate", "update"]

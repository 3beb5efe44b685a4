"""The callbacks: resolve the state from the inputs → results → figures (full, then Patch).

Two callbacks share the live outputs: the step callback (:func:`step_call`) takes the
five sliders and their number boxes only, so a key press or a drag sends and applies
little; the main callback (:func:`main_call`) takes every other control (the link, Back,
Z, the toggle, the presets, the language, the tabs, presentation mode) and reads the
sliders and boxes as states. Both resolve and produce the state the same way
(:func:`resolve`, :func:`produce`).

State lives in the browser (the URL and a small dcc.Store), never in this
process, so any number of gunicorn workers can answer any request. Inputs and
outputs are named (Dash's dictionary signatures): :data:`INPUTS`, :data:`OUTPUTS`.

The link: the page is opened with dcc.Location's (read once); each step writes the link
of its state to the link store, and assets/suspdash.js puts it in the address bar at once
(``history.replaceState``, one history entry per settled value) and sets the history
store on Back/Forward, which is a link change here.
"""

from __future__ import annotations

import base64
import json
import math
from dataclasses import dataclass, field
from urllib.parse import urlsplit, urlunsplit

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
from . import ids, present
from .describe import DESIGN_GRAPHS, LIVE_GRAPHS, design_alts, live_alts
from .design import design_view
from .direct import Direct
from .equations import equations_markdown
from .export import export_file
from .figures import (
    accel_base,
    accel_updates,
    apply_updates,
    display_step,
    kappa_base,
    kappa_updates,
    locus_base,
    locus_updates,
)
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
from .paper import paper_figures
from .readouts import fmt, readout_data
from .results import Bundle, DesignSettings
from .urlstate import (
    BY_NAME,
    CHOICES,
    PARAMS,
    PRESETS,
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

SLIDER_ORDER = ("zeta", "m", "f_n", "ba", "f_in")
SLIDER_IDS = tuple(ids.SLIDERS[name] for name in SLIDER_ORDER)
GRAPHS = (ids.GRAPH_LOCUS, ids.GRAPH_KAPPA, ids.GRAPH_ACCEL)    # in describe.LIVE_GRAPHS' order
#: The views whose tab has a store of its own (see _tab_stores).
TAB_VIEWS = ("paper", "equations", "design")

#: The main callback's outputs, by name (the order is the request's output order).
OUTPUTS = {
    "url": Output(ids.LINK, "data"),
    "sliders": {name: Output(sid, "value") for name, sid in zip(SLIDER_ORDER, SLIDER_IDS,
                                                                 strict=True)},
    "Z": Output(ids.INPUT_Z, "value"),
    "boxes": {name: Output(ids.BOXES[name], "value") for name in SLIDER_ORDER},
    "toggle": Output(ids.TOGGLE_CONTROL, "value"),
    "figures": {"locus": Output(ids.GRAPH_LOCUS, "figure"),
                "kappa": Output(ids.GRAPH_KAPPA, "figure"),
                "accel": Output(ids.GRAPH_ACCEL, "figure")},
    "readouts": Output(ids.READOUTS, "data"),
    "message": Output(ids.MESSAGE, "children"),
    "ba_label": Output(ids.BA_VALUE, "children"),
    "store": Output(ids.VIEW_STORE, "data"),
    "lang": Output(ids.LANG_SWITCH, "value"),
    "view": Output(ids.TABS, "value"),
    "tab_stores": {"paper": Output(ids.PAPER_STORE, "data"),
                   "equations": Output(ids.EQUATIONS_STORE, "data"),
                   "design": Output(ids.DESIGN_STORE, "data")},
    "page_class": Output(ids.PAGE, "className"),
    "present_pressed": Output(ids.PRESENT_BUTTON, "aria-pressed"),
    # the graphs' text alternatives (describe.py), on each graph's box
    "alt": {name: Output(ids.graph_box(gid), "aria-label")
            for name, gid in zip(LIVE_GRAPHS, GRAPHS, strict=True)},
}
#: The main callback's inputs, by name. The sliders and their number boxes are the step
#: callback's (:data:`STEP_INPUTS`): a key press sends the few values a step needs.
INPUTS = {
    "history": Input(ids.HISTORY, "data"),
    "Z": Input(ids.INPUT_Z, "value"),
    "toggle": Input(ids.TOGGLE_CONTROL, "value"),
    "presets": Input({"type": ids.PRESET, "index": ALL}, "n_clicks"),
    "lang": Input(ids.LANG_SWITCH, "value"),
    "view": Input(ids.TABS, "value"),
    "present": Input(ids.PRESENT_BUTTON, "n_clicks"),
}
#: The sliders and their boxes, by name: the step callback's inputs and the main
#: callback's states. (A box is the step's: the step writes it, and a callback's own
#: outputs do not call it again.)
SLIDER_VALUES = {
    "values": {name: Input(sid, "value") for name, sid in zip(SLIDER_ORDER, SLIDER_IDS,
                                                               strict=True)},
    "drags": {name: Input(sid, "drag_value") for name, sid in zip(SLIDER_ORDER, SLIDER_IDS,
                                                                  strict=True)},
    "boxes": {name: Input(ids.BOXES[name], "value") for name in SLIDER_ORDER},
}


#: Significant digits of a b/a from the log slider: its link stays short and reopens the
#: same state (10**5.01 = 102329.29922807537 → 102329).
BA_DIGITS = 6


def ba_from_exponent(exponent: float) -> float:
    """b/a [kg²] from the b/a slider's value, log₁₀(b/a), to BA_DIGITS digits."""
    return float(f"{10.0 ** exponent:.{BA_DIGITS}g}")


def ba_to_exponent(ba: float) -> float:
    """The b/a slider's value, log₁₀(b/a), for b/a [kg²]; the default 5 for b/a = 0.

    A b/a that the slider's own step gives (102329 from 10**5.01, to BA_DIGITS digits)
    puts the slider back on that step, not at log₁₀(102329) = 5.0099987."""
    if ba <= 0:
        return 5.0
    x = math.log10(ba)
    on_step = round(x, 2)
    return on_step if ba_from_exponent(on_step) == ba else x


def ba_label(ba: float, lang: str = "en") -> str:
    """The text beside the b/a slider."""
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


#: The number box id → its parameter.
BOX_NAMES = {bid: name for name, bid in ids.BOXES.items()}
#: What moves b/a (and so turns the regulator on).
BA_TRIGGERS = (ids.SLIDER_BA + ".value", ids.SLIDER_BA + ".drag_value", ids.BOXES["ba"] + ".value")


def _keep(name: str, base: dict, lang: str) -> str:
    p = BY_NAME[name]
    return tr(lang, "msg_keep", value=f"{fmt(base[name])} {p.unit}".rstrip())


def read_controls(trigger, search, values, drags, Z, toggle, lang: str = "en", boxes=None):
    """Parameters from the controls (falling back to the URL's), and messages.

    ``values``/``drags``: the five sliders' value and drag_value in SLIDER_ORDER;
    ``boxes``: their number boxes' text by name. The slider being dragged contributes
    its drag_value, the box that was committed its text (b/a itself, not its exponent).
    """
    base, _ = parse_query(search)
    params, messages = {}, []
    typed = BOX_NAMES.get((trigger or "").rsplit(".", 1)[0])
    for name, sid, value, drag in zip(SLIDER_ORDER, SLIDER_IDS, values, drags, strict=True):
        raw = drag if (trigger == sid + ".drag_value" and drag is not None) else value
        if name == typed:
            raw = (boxes or {}).get(name)
        elif name == "ba":
            raw = _ba_from_slider(raw, base["ba"])
        x, msg = validate(name, raw, lang)
        if msg:
            messages.append(msg + _keep(name, base, lang))
        params[name] = base[name] if x is None else x
    if trigger not in BA_TRIGGERS and "on" not in (toggle if isinstance(toggle, list) else []):
        params["ba"] = 0.0
    x, msg = validate("Z", Z, lang)
    if msg:
        messages.append(msg + _keep("Z", base, lang))
    params["Z"] = base["Z"] if x is None else x
    return params, messages


# -- the main callback: 1. resolve the state ------------------------------------------------

@dataclass
class Step:
    """What one call of the main callback is about, before any result is computed."""

    trigger: str | None
    search: str
    store: dict | None
    lang: str
    view: str
    params: dict = field(default_factory=dict)
    messages: list = field(default_factory=list)
    set_controls: bool = False    # copy the state to the controls (a link, a preset)
    write_url: bool = True        # write the state to the link
    tab_only: bool = False        # the tab changed: only the link and the tab's store
    present: bool = False         # presentation mode (large type, one screen)
    boxes: dict = field(default_factory=dict)   # the number boxes' text, by name
    keep_design: bool = True      # the link keeps the Design tab's settings


def _sync_trigger(trigger, values, drags, store):
    """The trigger, or None when a drag_value sync is the first render; PreventUpdate
    when it is a slider syncing drag_value to value (not a drag)."""
    if trigger is None or not trigger.endswith(".drag_value"):
        return trigger
    i = SLIDER_IDS.index(trigger.split(".")[0])
    if drags[i] is not None and drags[i] != values[i]:
        return trigger
    if store is not None:
        raise PreventUpdate
    # the sliders' mount-time sync can overtake (and cancel) the first render
    return None


def _language_and_view(step: Step, lang_value, view_value) -> None:
    """The link says which language and tab on a first render or a link change; later
    the switch and the tabs do."""
    choices, _ = parse_choices(step.search)
    step.present = choices["present"] == "1"          # the link holds it in either case
    if step.trigger == ids.PRESENT_BUTTON + ".n_clicks":
        step.present = not step.present
    if step.trigger in (None, ids.URL + ".search") or step.store is None:
        step.lang, step.view = choices["lang"], choices["view"]
    else:
        step.lang = lang_value if lang_value in LANGS else "en"
        step.view = view_value if view_value in CHOICES["view"][0] else "live"


def resolve(trigger, search, values, drags, Z, toggle, store, lang_value="en",
            view_value="live", boxes=None) -> Step:
    """The state of one call: parameters, messages, language, view, what to write."""
    # what comes back from the browser is checked for shape first (a forged request may
    # send anything): a search that is no string reads as none, a store that is no dict
    # as a first render
    search = Search(search if isinstance(search, str) else "")    # parsed once, read thrice
    store = store if isinstance(store, dict) else None
    trigger = _sync_trigger(trigger, values, drags, store)
    step = Step(trigger, search, store, "en", "live",
                boxes=boxes if isinstance(boxes, dict) else {})
    _language_and_view(step, lang_value, view_value)
    if trigger == ids.TABS + ".value" and store is not None:
        step.params, _ = parse_query(search)
        step.tab_only = True
    elif trigger is None or trigger == ids.URL + ".search":
        step.params, step.messages = parse_query(search, step.lang)
        step.messages += parse_choices(search, step.lang)[1]
        step.set_controls = True
    elif trigger.startswith("{"):
        name = _preset_name(trigger)
        step.params = dict(PRESETS.get(name, defaults()))
        step.set_controls = True
        step.keep_design = name in PRESETS       # "Defaults" resets the Design tab too
    else:
        step.params, step.messages = read_controls(trigger, search, values, drags, Z, toggle,
                                                   step.lang, boxes)
        step.write_url = not trigger.endswith(".drag_value")
    return step


# -- the main callback: 2. produce the outputs ----------------------------------------------

def _no_outputs() -> dict:
    """Every output of the main callback left as it is."""
    return {"url": no_update, "sliders": dict.fromkeys(SLIDER_ORDER, no_update),
            "Z": no_update, "toggle": no_update, "boxes": dict.fromkeys(SLIDER_ORDER, no_update),
            "figures": dict.fromkeys(("locus", "kappa", "accel"), no_update),
            "readouts": no_update, "message": no_update, "ba_label": no_update,
            "store": no_update, "lang": no_update, "view": no_update,
            "tab_stores": dict.fromkeys(TAB_VIEWS, no_update),
            "page_class": no_update, "present_pressed": no_update,
            "alt": dict.fromkeys(LIVE_GRAPHS, no_update)}


def _query(step: Step, params: dict) -> str:
    design = parse_design(step.search)[0] if step.keep_design else None
    return encode_query(params, design, lang=step.lang, view=step.view,
                        present="1" if step.present else "0")


def _tab_switch(step: Step) -> dict:
    """The link changes, and the tab shown gets the state: its own callback draws it."""
    out = _no_outputs()
    query = _query(step, step.params)
    out["url"] = query if query != step.search else no_update
    out["tab_stores"] = _tab_stores(step.view, step.store)
    return out


def _bundle(step: Step) -> Bundle:
    try:
        return Bundle.of(step.params)
    except ParameterError as err:  # validated above; kept so a gap can never crash a page
        step.params = defaults()
        step.messages.append(str(err))
        return Bundle.of(step.params)


def _figures(step: Step, res, first: bool) -> tuple[dict, list, list]:
    """The three live figures (full on a first render, else Patches of what changed) and
    the store's keys of the curves and the waveform grid."""
    p, lang = step.params, step.lang
    curves_key = [p["m"], p["f_n"], p["zeta"]]
    step_ = display_step(res)                  # the waveforms' tail decimation
    grid_key = [*curves_key, p["f_in"], p["Z"], step_]
    curves = first or step.store.get("curves") != curves_key
    grid = first or step.store.get("grid") != grid_key
    figs = {}
    for name, base, updates in (("locus", locus_base, locus_updates(res, curves, lang)),
                                ("kappa", kappa_base, kappa_updates(res, curves, lang)),
                                ("accel", accel_base, accel_updates(res, grid, lang, step_))):
        if step.present:
            updates = present.updates(updates)
        full = (present.figure if step.present else dict)(base(lang)) if first else Patch()
        figs[name] = apply_updates(full, updates)
    return figs, curves_key, grid_key


def _controls(step: Step, before: dict) -> dict:
    """The sliders, Z and the regulator toggle: set from a link or a preset, else kept
    (the toggle turns on when b/a moves, unless it is on: the last b/a was not 0)."""
    p = step.params
    on = ["on"] if p["ba"] > 0 else []
    if step.set_controls:
        values = [p["zeta"], p["m"], p["f_n"], ba_to_exponent(p["ba"]), p["f_in"]]
        return {"sliders": dict(zip(SLIDER_ORDER, values, strict=True)),
                "Z": format_number(p["Z"]), "toggle": on,
                "boxes": {n: format_number(p[n]) for n in SLIDER_ORDER}}
    # any other control leaves the toggle as the user set it (b/a is 0 when it is off)
    moved_ba = step.trigger in BA_TRIGGERS
    was_on = before.get("ba", 0) != 0
    out = {"sliders": dict.fromkeys(SLIDER_ORDER, no_update), "Z": no_update,
           "toggle": ["on"] if moved_ba and not was_on else no_update,
           "boxes": dict.fromkeys(SLIDER_ORDER, no_update)}
    cid = (step.trigger or "").rsplit(".", 1)[0]
    if cid in SLIDER_IDS:         # the box beside a slider follows it (its drag too)
        name = SLIDER_ORDER[SLIDER_IDS.index(cid)]
        out["boxes"][name] = format_number(p[name])
    elif cid in BOX_NAMES:        # a typed value: the slider moves to it, the box reads
        name = BOX_NAMES[cid]     # it back as the app took it (or the value kept)
        out["boxes"][name] = format_number(p[name])
        accepted = validate(name, step.boxes.get(name))[0] is not None
        if accepted and not (name == "ba" and p["ba"] == 0):
            out["sliders"][name] = ba_to_exponent(p["ba"]) if name == "ba" else p[name]
    elif cid == ids.INPUT_Z:
        out["Z"] = format_number(p["Z"])
    return out


def _before(store: dict | None) -> dict:
    """The parameters of the last step, from the store (a dict, or {} on a first render)."""
    params = store.get("params") if store else None
    return params if isinstance(params, dict) else {}


def produce(step: Step) -> dict:
    """The main callback's outputs, by name, for a resolved state."""
    if step.tab_only:
        return _tab_switch(step)
    res = _bundle(step).live
    lang, store = step.lang, step.store
    # a new language or presentation style redraws all
    first = store is None or store.get("lang") != lang or store.get("present") != step.present
    figs, curves_key, grid_key = _figures(step, res, first)
    query = _query(step, step.params)
    store_out = {"curves": curves_key, "grid": grid_key, "lang": lang, "params": step.params,
                 "present": step.present, "msg": bool(step.messages)}
    from_link = step.trigger in (None, ids.URL + ".search") or store is None
    before = {} if first else _before(store)
    # what this step did not change is not resent (each output costs the browser a render)
    return {
        # the link store always holds the link shown: set on a first render and on Back
        # (the address bar has it already), then on each change (a drag: on release)
        "url": query if from_link or (step.write_url and query != step.search) else no_update,
        **_controls(step, before),
        "figures": figs,
        "readouts": readout_data(res, lang),
        "message": _message(step.messages, lang)
        if step.messages or first or store.get("msg", True) else no_update,
        "ba_label": ba_label(step.params["ba"], lang)
        if step.set_controls or before.get("ba") != step.params["ba"] else no_update,
        "store": store_out,
        "lang": lang if from_link else no_update,
        "view": step.view if from_link else no_update,
        "tab_stores": _tab_stores(step.view, store_out),
        # only a first render or a change of style restyles the page (no resend per step)
        "page_class": ("page present" if step.present else "page") if first else no_update,
        "present_pressed": ("true" if step.present else "false") if first else no_update,
        "alt": live_alts(res, lang),
    }


def update(trigger: str | None, search, values, drags, Z, toggle, store,
           lang_value: str | None = "en", view_value: str | None = "live",
           boxes: dict | None = None) -> dict:
    """The main callback's body, callable without Dash (tests call it directly).

    ``values``/``drags``: the five sliders' value and drag_value in SLIDER_ORDER;
    ``lang_value``/``view_value``: the language switch and the tab shown; ``boxes``: the
    sliders' number boxes' text by name. Returns the outputs by name, as :data:`OUTPUTS`
    names them.
    """
    return produce(resolve(trigger, search, values, drags, Z, toggle, store, lang_value,
                           view_value, boxes))


def _tab_stores(view: str, store: dict) -> dict:
    """The state for the tabs' own stores: only the tab shown gets it, so the other tabs'
    callbacks do not run (a browser-side gate here cost ~25 ms a step)."""
    return {v: store if view == v else no_update for v in TAB_VIEWS}


def _message(messages: list[str], lang: str = "en") -> list:
    if not messages:
        return []
    return [html.Strong(tr(lang, "msg_head")), html.Ul([html.Li(m) for m in messages]),
            html.Button("×", className="message-close", type="button",
                        title=tr(lang, "msg_close"), **{"aria-label": tr(lang, "msg_close")})]


def _preset_name(trigger: str) -> str:
    try:
        return json.loads(trigger.rsplit(".", 1)[0])["index"]
    except (ValueError, KeyError, TypeError):
        return "defaults"


# -- the other callbacks --------------------------------------------------------------------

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


def paper_outputs(data) -> dict:
    """Figure and caption of each paper figure, by figure key (ids.PAPER_KEYS)."""
    params, lang = params_from_store(data)
    figs = {f.key: f for f in paper_figures(Bundle.of(params), lang)}
    return {key: {"figure": figs[key].figure, "caption": figs[key].caption}
            for key in ids.PAPER_KEYS}


def equations_output(data) -> str:
    """The Equations tab's Markdown for the state in the view store."""
    params, lang = params_from_store(data)
    return equations_markdown(Bundle.of(params), lang)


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
    from_link = trigger in (None, ids.DESIGN_STORE + ".data")
    if from_link:
        design, messages = parse_design(search, lang)
    else:
        typed_sigma = trigger == ids.INPUT_STROKE + ".value"
        design, messages = check_design(
            {"form": form, "sigma": sigma_box if typed_sigma else sigma, "zeta_min": zeta_min,
             "t_s": t_s, "wk": isinstance(wk, list) and "on" in wk}, lang)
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
    if not from_link:     # keep what the user typed (a rejected value stays visible)
        moved = {ids.SLIDER_STROKE + ".value": ("sigma_box",),
                 ids.INPUT_STROKE + ".value": ("sigma", "sigma_box")}.get(trigger, ())
        controls = {k: v if k in moved else no_update for k, v in controls.items()}
    return {"figures": {k: getattr(view, k) for k in DESIGN_GRAPHS},
            "alt": design_alts(bundle.design, lang),
            "readouts": view.readouts, "message": _message(messages, lang),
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


def _states(group):
    """``group`` (nested dictionaries of Input) as States."""
    if isinstance(group, dict):
        return {k: _states(v) for k, v in group.items()}
    return State(group.component_id, group.component_property)


#: The main callback's states, by name.
STATES = {**_states(SLIDER_VALUES), "store": State(ids.VIEW_STORE, "data"),
          "opened": State(ids.URL, "search"), "link": State(ids.LINK, "data")}


def current_link(trigger, history, opened, link, store) -> tuple[str | None, object]:
    """The trigger and the link a call reads: Back/Forward's (a link change), else the
    link store's, else the link the page was opened with (the first render)."""
    if trigger == ids.HISTORY + ".data":
        return ids.URL + ".search", history.get("search") if isinstance(history, dict) else ""
    return trigger, link if isinstance(link, str) and store is not None else opened


def main_call(trigger, history, values, drags, Z, boxes, toggle, presets, lang, view,
              present, store, opened, link) -> dict:
    """The main callback, from its trigger and its named inputs and states (Dash's
    dispatch and :mod:`.direct` both call it).

    A slider or box it would set to the value it has is left alone: setting one calls
    the step callback (:func:`step_call`). The toggle the step callback ticks (b/a moved
    from 0) calls this one with nothing to do: PreventUpdate.
    """
    step = _resolve_call(trigger, history, values, drags, Z, boxes, toggle, lang, view,
                         store, opened, link)
    if step.trigger == ids.TOGGLE_CONTROL + ".value" and _settled(step):
        raise PreventUpdate
    return _produce_call(step, values, boxes)


def _resolve_call(trigger, history, values, drags, Z, boxes, toggle, lang, view, store,
                  opened, link) -> Step:
    """:func:`resolve` from a callback's named inputs and states."""
    trigger, search = current_link(trigger, history, opened, link, store)
    return resolve(trigger, search, [values[n] for n in SLIDER_ORDER],
                   [drags[n] for n in SLIDER_ORDER], Z, toggle, store, lang, view, boxes)


def _produce_call(step: Step, values: dict, boxes: dict) -> dict:
    """:func:`produce`, a slider or box left alone where it has the value already."""
    out = produce(step)
    for group, now in (("sliders", values), ("boxes", boxes)):
        out[group] = {n: no_update if v == now.get(n) else v for n, v in out[group].items()}
    return out


def _settled(step: Step) -> bool:
    """Whether a call finds the state the store and the link hold already (no message)."""
    return isinstance(step.store, dict) and not step.messages and \
        step.params == _before(step.store) and _query(step, step.params) == step.search


# -- the step callback: a slider moved -----------------------------------------------------

def _duplicate(group):
    """``group`` (nested dictionaries of Output) shared with the main callback."""
    if isinstance(group, dict):
        return {k: _duplicate(v) for k, v in group.items()}
    return Output(group.component_id, group.component_property, allow_duplicate=True)


#: What a step can change: the main callback's outputs but Z, the language, the tab and
#: the page's style (which only a link, a preset or a click sets). A typed value moves
#: its slider.
STEP_OUTPUTS = {k: _duplicate(OUTPUTS[k]) for k in
                ("url", "sliders", "boxes", "toggle", "figures", "readouts", "message", "ba_label",
                 "store", "tab_stores", "alt")}
STEP_INPUTS = SLIDER_VALUES
STEP_STATES = {"Z": State(ids.INPUT_Z, "value"),
               "toggle": State(ids.TOGGLE_CONTROL, "value"),
               "lang": State(ids.LANG_SWITCH, "value"), "view": State(ids.TABS, "value"),
               "store": State(ids.VIEW_STORE, "data"), "opened": State(ids.URL, "search"),
               "link": State(ids.LINK, "data")}


def step_call(trigger, values, drags, Z, boxes, toggle, lang, view, store, opened,
              link) -> dict:
    """The step callback: a slider's value or drag_value changed (a key press, a drag, a
    release, the sweep) or a value was typed in a slider's box, or the main callback set
    one of them.

    Its inputs are the five sliders and their boxes only, so the browser sends and
    applies little per step. The first render is the main callback's (no store yet:
    PreventUpdate), and so is a control set to the state that the store and the link
    hold already (a link, a preset, Back): PreventUpdate, which keeps that call's
    message.
    """
    if not isinstance(store, dict):
        raise PreventUpdate
    step = _resolve_call(trigger, None, values, drags, Z, boxes, toggle, lang, view, store,
                         opened, link)
    if _settled(step):     # (a drag's release has the state, not its link: it writes it)
        raise PreventUpdate
    out = _produce_call(step, values, boxes)
    return {k: out[k] for k in STEP_OUTPUTS}


def _register_main(app) -> None:
    @app.callback(output=OUTPUTS, inputs=INPUTS, state=STATES)
    def on_change(history, Z, toggle, presets, lang, view, present, values, drags, boxes,
                  store, opened, link):
        return main_call(_trigger(callback_context), history, values, drags, Z, boxes,
                         toggle, presets, lang, view, present, store, opened, link)

    @app.callback(output=STEP_OUTPUTS, inputs=STEP_INPUTS, state=STEP_STATES,
                  prevent_initial_call=True)
    def on_step(values, drags, boxes, Z, toggle, lang, view, store, opened, link):
        return step_call(_trigger(callback_context), values, drags, Z, boxes, toggle, lang,
                         view, store, opened, link)


def _register_language(app) -> None:
    output = {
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
        "errata": Output(ids.ERRATA_LIST, "children"),
    }

    @app.callback(output=output, inputs={"lang": Input(ids.LANG_SWITCH, "value")},
                  prevent_initial_call=True)
    def on_language(lang):
        outs = callback_context.outputs_grouping
        return translate(lang if lang in LANGS else "en",
                         [o["id"]["key"] for o in outs["texts"]],
                         [o["id"]["index"] for o in outs["preset_labels"]])


def _register_tabs(app) -> None:
    # The tabs' own callbacks run only while their tab is shown (see _tab_stores).
    paper_out = {k: {"figure": Output(ids.paper_graph(k), "figure"),
                     "caption": Output(ids.paper_graph(k) + "-caption", "children")}
                 for k in ids.PAPER_KEYS}
    app.callback(output=paper_out, inputs={"data": Input(ids.PAPER_STORE, "data")},
                 prevent_initial_call=True)(paper_outputs)
    app.callback(Output(ids.EQUATIONS, "children"), Input(ids.EQUATIONS_STORE, "data"),
                 prevent_initial_call=True)(equations_output)

    output = {
        "figures": {k: Output(ids.GRAPH_DESIGN[k], "figure") for k in DESIGN_GRAPHS},
        "alt": {k: Output(ids.graph_box(ids.GRAPH_DESIGN[k]), "aria-label")
                for k in DESIGN_GRAPHS},
        "readouts": Output(ids.DESIGN_READOUTS, "children"),
        "message": Output(ids.DESIGN_MESSAGE, "children"),
        "stroke_disabled": Output(ids.SLIDER_STROKE, "disabled"),
        "stroke_box_disabled": Output(ids.INPUT_STROKE, "disabled"),
        "url": Output(ids.LINK, "data", allow_duplicate=True),
        "controls": {k: Output(cid, prop) for k, (cid, prop) in DESIGN_CONTROLS.items()},
    }
    inputs = {"data": Input(ids.DESIGN_STORE, "data"),
              **{k: Input(cid, prop) for k, (cid, prop) in DESIGN_CONTROLS.items()}}

    @app.callback(output=output, inputs=inputs, state={"search": State(ids.LINK, "data")},
                  prevent_initial_call=True)
    def on_design(data, form, sigma, sigma_box, zeta_min, t_s, wk, search):
        return design_outputs(data, form, sigma, zeta_min, t_s, wk, search,
                              _trigger(callback_context), sigma_box)

    @app.callback(Output(ids.DOWNLOAD, "data"),
                  Input({"type": ids.EXPORT, "index": ALL}, "n_clicks"),
                  State(ids.VIEW_STORE, "data"), State(ids.URL, "href"),
                  State(ids.LINK, "data"), prevent_initial_call=True)
    def on_export(clicks, data, href, link):
        fired = callback_context.triggered_id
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
        Output(ids.SLIDER_BA, "value", allow_duplicate=True), Output(ids.SWEEP_STORE, "data"),
        Input(ids.SWEEP_INTERVAL, "n_intervals"), State(ids.SLIDER_BA, "value"),
        State(ids.SWEEP_STORE, "data"), State(ids.SWEEP_SPEED, "value"),
        prevent_initial_call=True)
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
        Input(ids.MORE_CONTROLS, "n_clicks"), State(ids.CONTROLS, "className"),
        prevent_initial_call=True)


def register(app) -> None:
    """Attach the callbacks to ``app``."""
    _register_main(app)
    _register_language(app)
    _register_tabs(app)
    _register_clientside(app)


def trigger_of(changed: list, values: dict) -> str | None:
    """'<id>.<prop>' of the input that fired, or None on the first render.

    ``changed``: the request's changedPropIds; ``values``: the inputs' values by
    '<id>.<prop>' (pattern-matching inputs may be left out)."""
    fired = [p for p in changed if isinstance(p, str) and p not in ("", ".")]
    if not fired:
        return None
    if any(p.startswith("{") and p.endswith(".n_clicks") for p in fired):
        return next(p for p in fired if p.startswith("{"))
    # a slider commit fires value (and maybe drag_value): prefer value; of several
    # drag_values (sliders mounting) take one that really differs from its value
    for p in sorted(fired, key=lambda p: (not p.endswith(".value"), p)):
        if p.endswith(".drag_value"):
            sid = p.split(".")[0]
            if values.get(p) == values.get(sid + ".value"):
                continue
        return p
    return fired[0]


def _trigger(ctx) -> str | None:
    """:func:`trigger_of` for Dash's callback context."""
    values = dict(ctx.inputs)
    values.update({t["prop_id"]: t.get("value") for t in ctx.triggered})
    return trigger_of([t.get("prop_id") for t in ctx.triggered], values)


#: The main and the step callback as :mod:`.direct` answers them (app.py installs them
#: after the guard).
MAIN = Direct(OUTPUTS, INPUTS, STATES, main_call, trigger_of)
STEP = Direct(STEP_OUTPUTS, STEP_INPUTS, STEP_STATES, step_call, trigger_of)

__all__ = [
    "INPUTS",
    "MAIN",
    "OUTPUTS",
    "STATES",
    "STEP",
    "STEP_OUTPUTS",
    "Step",
    "current_link",
    "main_call",
    "params_from_store",
    "produce",
    "read_controls",
    "register",
    "resolve",
    "step_call",
    "translate",
    "trigger_of",
    "update",
]

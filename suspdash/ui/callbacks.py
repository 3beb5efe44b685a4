"""The one callback: parse the inputs → run the core → figures (full, then Patch).

State lives in the browser (the URL and a small dcc.Store), never in this
process, so any number of gunicorn workers can answer any request.
"""

from __future__ import annotations

import json
import math

from dash import ALL, Input, Output, Patch, State, callback_context, html, no_update
from dash.exceptions import PreventUpdate

from .. import ParameterError
from . import ids
from .figures import (
    accel_base,
    accel_updates,
    apply_updates,
    compute,
    kappa_base,
    kappa_updates,
    locus_base,
    locus_updates,
)
from .readouts import fmt, readouts
from .urlstate import PRESETS, defaults, encode_query, parse_query, validate

SLIDER_ORDER = ("zeta", "m", "f_n", "ba", "f_in")
SLIDER_IDS = tuple(ids.SLIDERS[name] for name in SLIDER_ORDER)


def ba_from_exponent(exponent: float) -> float:
    """b/a [kg²] from the b/a slider's value, log₁₀(b/a)."""
    return float(10.0 ** exponent)


def ba_to_exponent(ba: float) -> float:
    return math.log10(ba) if ba > 0 else 5.0


def ba_label(ba: float) -> str:
    return "= 0 kg² (regulator off)" if ba == 0 else f"= {fmt(ba)} kg²"


def read_controls(trigger, search, values, drags, Z, toggle):
    """Parameters from the controls (falling back to the URL's), and messages.

    ``values``/``drags``: the five sliders' value and drag_value in SLIDER_ORDER.
    The slider being dragged contributes its drag_value.
    """
    base, _ = parse_query(search)
    params, messages = {}, []
    for name, sid, value, drag in zip(SLIDER_ORDER, SLIDER_IDS, values, drags, strict=True):
        raw = drag if (trigger == sid + ".drag_value" and drag is not None) else value
        if name == "ba":
            raw = ba_from_exponent(raw) if isinstance(raw, (int, float)) and \
                math.isfinite(raw) else raw
        x, msg = validate(name, raw)
        if msg:
            messages.append(msg + "; keeping the previous value")
        params[name] = base[name] if x is None else x
    if trigger not in (ids.SLIDER_BA + ".value", ids.SLIDER_BA + ".drag_value") \
            and "on" not in (toggle or []):
        params["ba"] = 0.0
    x, msg = validate("Z", Z)
    if msg:
        messages.append(msg + "; keeping the previous value")
    params["Z"] = base["Z"] if x is None else x
    return params, messages


def update(trigger: str | None, search, values, drags, Z, toggle, store):
    """The callback body, callable without Dash (tests call it directly).

    Returns the outputs in the order of :func:`register`'s Output list.
    """
    messages = []
    set_controls = False
    write_url = True
    if trigger is not None and trigger.endswith(".drag_value"):
        i = SLIDER_IDS.index(trigger.split(".")[0])
        if drags[i] is None or drags[i] == values[i]:
            if store is not None:
                raise PreventUpdate  # a slider syncing drag_value to value, not a drag
            # the sliders' mount-time sync can overtake (and cancel) the first render:
            # then this call is the first render
            trigger = None
    if trigger is None or trigger == ids.URL + ".search":
        params, messages = parse_query(search)
        set_controls = True
        # on the first load complete the link; on Back/Forward the URL already is the state
        write_url = store is None
    elif trigger.startswith("{"):
        name = _preset_name(trigger)
        params = dict(PRESETS.get(name, defaults()))
        set_controls = True
    else:
        params, messages = read_controls(trigger, search, values, drags, Z, toggle)
        write_url = not trigger.endswith(".drag_value")

    try:
        res = compute(params)
    except ParameterError as err:  # validated above; kept so a gap can never crash a page
        params, res = defaults(), compute(defaults())
        messages.append(str(err))

    first = store is None
    curves_key = [params["m"], params["f_n"], params["zeta"]]
    grid_key = [*curves_key, params["f_in"], params["Z"]]
    curves = first or store.get("curves") != curves_key
    grid = first or store.get("grid") != grid_key
    figs = []
    for base, updates in ((locus_base, locus_updates(res, curves)),
                          (kappa_base, kappa_updates(res, curves)),
                          (accel_base, accel_updates(res, grid))):
        figs.append(apply_updates(base(), updates) if first else apply_updates(Patch(), updates))

    query = encode_query(params)
    url_out = query if (write_url and query != (search or "")) else no_update
    if set_controls:
        ctrl = [params["zeta"], params["m"], params["f_n"], ba_to_exponent(params["ba"]),
                params["f_in"], params["Z"], ["on"] if params["ba"] > 0 else []]
    else:
        ctrl = [no_update] * 6 + [["on"] if params["ba"] > 0 else no_update]
        if trigger and trigger.startswith(ids.SLIDER_BA):
            ctrl[6] = ["on"]
    return (url_out, *ctrl, *figs, readouts(res), _message(messages), ba_label(params["ba"]),
            {"curves": curves_key, "grid": grid_key})


def _message(messages: list[str]) -> list:
    if not messages:
        return []
    return [html.Strong("Some values were not accepted:"), html.Ul([html.Li(m) for m in messages])]


def _preset_name(trigger: str) -> str:
    try:
        return json.loads(trigger.rsplit(".", 1)[0])["index"]
    except (ValueError, KeyError, TypeError):
        return "defaults"


def register(app) -> None:
    """Attach the callback to ``app``."""
    outputs = [Output(ids.URL, "search"),
               *[Output(sid, "value") for sid in SLIDER_IDS],
               Output(ids.INPUT_Z, "value"), Output(ids.TOGGLE_CONTROL, "value"),
               Output(ids.GRAPH_LOCUS, "figure"), Output(ids.GRAPH_KAPPA, "figure"),
               Output(ids.GRAPH_ACCEL, "figure"), Output(ids.READOUTS, "children"),
               Output(ids.MESSAGE, "children"), Output(ids.BA_VALUE, "children"),
               Output(ids.VIEW_STORE, "data")]
    inputs = [Input(ids.URL, "search"),
              *[Input(sid, "value") for sid in SLIDER_IDS],
              *[Input(sid, "drag_value") for sid in SLIDER_IDS],
              Input(ids.INPUT_Z, "value"), Input(ids.TOGGLE_CONTROL, "value"),
              Input({"type": ids.PRESET, "index": ALL}, "n_clicks")]

    @app.callback(*outputs, *inputs, State(ids.VIEW_STORE, "data"))
    def on_change(search, *args):
        values, drags = args[0:5], args[5:10]
        Z, toggle, _clicks, store = args[10:14]
        trigger = _trigger(callback_context)
        return update(trigger, search, values, drags, Z, toggle, store)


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


__all__ = ["read_controls", "register", "update"]

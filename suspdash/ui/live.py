"""The live tab's update for a resolved :class:`.state.Step`: results → outputs.

:func:`live_update` returns the live callback's outputs by name (:data:`OUTPUTS` of
:mod:`.callbacks`) and the controls it moves (:class:`Update.controls`: component id →
props, which the callback hands to Dash's ``set_props``). What a step did not change is
not resent: each output costs the browser a render.
"""

from __future__ import annotations

from dataclasses import dataclass

from dash import Patch, html, no_update

from .. import ParameterError
from . import ids, present
from .describe import live_alts
from .family import family_key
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
from .i18n import tr
from .plotkit import graph_config
from .readouts import readout_data
from .results import Bundle
from .state import SLIDER_ORDER, Controls, Step, ba_label, ba_off_text, ba_to_exponent
from .urlstate import defaults, format_number, validate

__all__ = ["TAB_VIEWS", "Update", "live_update", "message", "mode_props", "notice", "tab_stores"]

#: The views whose tab has a store of its own (see :func:`tab_stores`).
TAB_VIEWS = ("paper", "equations", "design")


@dataclass(frozen=True)
class Update:
    """The live callback's outputs by name, and the controls to set (id → props)."""

    outputs: dict
    controls: dict


def tab_stores(view: str, store) -> dict:
    """The state for the tabs' own stores: only the tab shown gets it, so the other tabs'
    callbacks do not run."""
    return {v: store if view == v else no_update for v in TAB_VIEWS}


def message(messages, lang: str = "en") -> list:
    """The message box's content: what was rejected, and a close button."""
    if not messages:
        return []
    return [html.Strong(tr(lang, "msg_head")), html.Ul([html.Li(m) for m in messages]),
            html.Button("×", className="message-close", type="button",
                        title=tr(lang, "msg_close"), **{"aria-label": tr(lang, "msg_close")})]


def notice(notes, lang: str = "en") -> list:
    """The notice box's content: what else a step set (no error), and a close button."""
    if not notes:
        return []
    return [html.Span(" ".join(notes)),
            html.Button("×", className="message-close", type="button",
                        title=tr(lang, "notice_close"),
                        **{"aria-label": tr(lang, "notice_close")})]


LIVE_GRAPH_IDS = (ids.GRAPH_LOCUS, ids.GRAPH_KAPPA, ids.GRAPH_ACCEL)


def _unchanged() -> dict:
    return {"figures": dict.fromkeys(("locus", "kappa", "accel"), no_update),
            "alt": dict.fromkeys(("locus", "kappa", "accel"), no_update),
            "readouts": no_update, "message": no_update, "link": no_update,
            "store": no_update, "boxes": dict.fromkeys(SLIDER_ORDER, no_update)}


def _bundle(step: Step) -> tuple[Bundle, dict, tuple]:
    """The core results of the step's parameters, the parameters and the messages."""
    try:
        return Bundle.of(step.params), step.params, step.messages
    except ParameterError as err:   # validated before; a gap must never crash a page
        return Bundle.of(defaults()), defaults(), (*step.messages, str(err))


def _figures(step: Step, p: dict, res, first: bool) -> tuple[dict, list, list]:
    """The three live figures (whole on a first render, else Patches of what changed)
    and the store's keys of the curves and of the waveform grid."""
    lang, store = step.lang, step.page.store or {}
    curves_key = [p["m"], p["f_n"], p["zeta"]]
    decimation = display_step(res)              # the waveforms' tail decimation
    grid_key = [*curves_key, p["f_in"], p["Z"], decimation]
    curves = first or store.get("curves") != curves_key
    grid = first or store.get("grid") != grid_key
    figs = {}
    for name, base, updates in (
            ("locus", locus_base, locus_updates(res, curves, lang)),
            ("kappa", kappa_base, kappa_updates(res, curves, lang)),
            ("accel", accel_base, accel_updates(res, grid, lang, decimation))):
        if step.present:
            updates = present.updates(updates)
        full = (present.figure if step.present else dict)(base(lang)) if first else Patch()
        figs[name] = apply_updates(full, updates)
    return figs, curves_key, grid_key


def _controls(step: Step, params: dict, controls: Controls, before: dict) -> dict:
    """The controls this update moves (id → props), each only where it differs from what
    the browser has: a link or a preset sets them all; a slider's box follows it; a typed
    value moves its slider and the box reads back what the app took; b/a moved from 0
    turns the regulator on, a typed 0 turns it off. (The boxes are the live callback's
    outputs, the rest is set: see :func:`live_update`.)"""
    want: dict = {}
    if step.set_controls:
        for name in SLIDER_ORDER:
            value = ba_to_exponent(params["ba"]) if name == "ba" else params[name]
            want[ids.SLIDERS[name]] = {"value": value}
            want[ids.BOXES[name]] = {"value": format_number(params[name])}
        want[ids.INPUT_Z] = {"value": format_number(params["Z"])}
        want[ids.TOGGLE_CONTROL] = {"value": ["on"] if params["ba"] > 0 else []}
    else:
        t = step.trigger
        if t.moves_ba and before.get("ba", 0) == 0 and not controls.regulator_on:
            want[ids.TOGGLE_CONTROL] = {"value": ["on"]}
        if t.kind in ("value", "drag"):
            want[ids.BOXES[t.name]] = {"value": format_number(params[t.name])}
        elif t.kind == "box":
            want[ids.BOXES[t.name]] = {"value": format_number(params[t.name])}
            if t.name == "ba" and params["ba"] == 0:     # 0 is not on the slider
                want[ids.TOGGLE_CONTROL] = {"value": []}
            if validate(t.name, controls.boxes[t.name])[0] is not None and \
                    not (t.name == "ba" and params["ba"] == 0):
                want[ids.SLIDERS[t.name]] = {
                    "value": ba_to_exponent(params["ba"]) if t.name == "ba" else params[t.name]}
        elif t.kind == "Z":
            want[ids.INPUT_Z] = {"value": format_number(params["Z"])}
    have = {**{ids.SLIDERS[n]: controls.values[n] for n in SLIDER_ORDER},
            **{ids.BOXES[n]: controls.boxes[n] for n in SLIDER_ORDER},
            ids.INPUT_Z: controls.Z, ids.TOGGLE_CONTROL: controls.toggle}
    return {cid: props for cid, props in want.items() if props["value"] != have[cid]}


def mode_props(present: bool) -> dict:
    """The page's class and the presentation button's state in presentation mode or not,
    by component id (the first step sets them; a page sent in that mode has them)."""
    return {ids.PAGE: {"className": "page present" if present else "page"},
            ids.PRESENT_BUTTON: {"aria-pressed": "true" if present else "false"}}


def live_update(step: Step, controls: Controls) -> Update:
    """The live callback's outputs and the other components it sets, for a resolved
    state.

    The number boxes are outputs (a callback's own outputs do not call it again, so a box
    that follows a drag is no new step); the sliders, Z and the toggle are set (setting
    one calls the live callback again, which finds the state settled); so are the
    components the live callback does not read (the b/a label, the tabs' stores, the
    language switch and the tab after a link, the page's style).
    """
    page = step.page
    if step.tab_only:
        out = _unchanged()
        query = step.query()
        out["link"] = query if query != page.link else no_update
        return Update(out, _stores(tab_stores(step.view, page.store)))
    bundle, params, messages = _bundle(step)
    res = bundle.live
    store = page.store
    # a new language or presentation style redraws all
    first = store is None or store.get("lang") != step.lang or \
        store.get("present") != step.present
    figs, curves_key, grid_key = _figures(step, params, res, first)
    query = step.query()
    fkey = family_key(params, step.lang, step.present)
    requested = (store or {}).get("family")
    store_out = {"curves": curves_key, "grid": grid_key, "lang": step.lang, "params": params,
                 "present": step.present, "msg": bool(messages), "notice": bool(step.notes),
                 # the b/a slider's position for this state, and the family it draws from
                 "x": ba_to_exponent(params["ba"]), "fkey": fkey, "family": requested,
                 # a drag move: its release still has the link to write
                 "dragged": not step.write_link}
    before = {} if first else page.before()
    moved = _controls(step, params, controls, page.before())
    boxes = {n: moved.pop(ids.BOXES[n])["value"] if ids.BOXES[n] in moved else no_update
             for n in SLIDER_ORDER}
    sets = {**moved, **_stores(tab_stores(step.view, store_out))}
    if step.write_link and requested != fkey:    # settled on a new family: ask for it
        sets[ids.FAMILY_REQUEST] = {"data": {"params": params, "lang": step.lang,
                                             "present": step.present}}
        store_out["family"] = fkey
    if step.notes:         # until the next step
        sets[ids.NOTICE] = {"children": notice(step.notes, step.lang)}
    elif (store or {}).get("notice"):
        sets[ids.NOTICE] = {"children": []}
    if first or step.set_controls or before.get("ba") != params["ba"]:
        sets[ids.BA_VALUE] = {"children": ba_label(params["ba"], step.lang)}
        # the thumb, where it stays, is marked off and says so (assets/shims/a11y.js)
        sets[ids.BA_CONTROL] = {"data-off": ba_off_text(params["ba"], step.lang)}
    if step.from_link:     # the link says which language and tab
        if page.lang != step.lang:
            sets[ids.LANG_SWITCH] = {"value": step.lang}
        if page.view != step.view:
            sets[ids.TABS] = {"value": step.view}
    if first:              # only a change of style restyles the page
        sets.update(mode_props(step.present))
        # the toolbars in the language (dcc.Graph takes it with the whole figure)
        sets.update({gid: {"config": graph_config(step.lang)} for gid in LIVE_GRAPH_IDS})
    out = {
        "figures": figs,
        "alt": live_alts(res, step.lang),
        "readouts": readout_data(res, step.lang),
        "message": message(messages, step.lang)
        if messages or first or store.get("msg", True) else no_update,
        # the link store always holds the link shown: set on a first render and on Back
        # (the address bar has it already), then on each change (a drag: on release)
        "link": query if step.from_link or (step.write_link and query != page.link)
        else no_update,
        "store": store_out,
        "boxes": boxes,
    }
    return Update(out, sets)


#: The tabs' stores by view.
_TAB_STORES = {"paper": ids.PAPER_STORE, "equations": ids.EQUATIONS_STORE,
               "design": ids.DESIGN_STORE}


def _stores(by_view: dict) -> dict:
    return {_TAB_STORES[v]: {"data": data} for v, data in by_view.items()
            if data is not no_update}

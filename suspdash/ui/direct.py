"""The live callbacks' requests answered in one pass: one parse, one serialisation.

The main and the step callback are registered with Dash as usual (their
/_dash-dependencies entries and everything the browser does with them are Dash's). Their
POSTs, once the request guard
(:func:`.serving.harden`) has parsed and checked them, are answered here instead of by
Dash's generic dispatch, with the reply Dash would give: the same outputs, the same JSON
(tests/test_direct.py compares both, request by request). What this leaves out is
what a step does not need: the callback context, the grouping validation and a
serialisation that walks every value of the reply in Python (plotly's
``clean_to_json_compatible``), the larger part of what a step cost beyond its own
computation (docs/operations.md, "Server CPU per callback"). The figures' arrays are
already packed (base64 float32, :func:`.plotkit.pack`), so orjson writes the reply at
C speed.
"""

from __future__ import annotations

import orjson
from dash import no_update
from dash._grouping import flatten_grouping, make_grouping_by_index
from dash._patch import Patch
from dash.development.base_component import Component
from dash.exceptions import PreventUpdate

__all__ = ["Direct", "dumps", "install"]

#: Where the request guard leaves the parsed body of a callback POST (flask.g).
BODY = "suspdash_callback_body"


def _default(obj):
    """Dash's own objects in a reply: components and Patches, as Dash writes them."""
    if isinstance(obj, (Component, Patch)):
        return obj.to_plotly_json()
    raise TypeError(f"{type(obj).__name__} is not JSON serialisable")


def dumps(value) -> bytes:
    """``value`` as compact JSON, as Dash writes it (NaN as null, numpy arrays as lists)."""
    return orjson.dumps(value, default=_default, option=orjson.OPT_SERIALIZE_NUMPY)


def _name(spec) -> str:
    return f"{spec.component_id}.{spec.component_property}"


class Direct:
    """One callback answered directly: ``func(trigger, **named inputs and states)``.

    ``outputs``/``inputs``/``state``: the groupings the callback was registered with
    (dictionaries of Output/Input/State); ``trigger_of(changed, values)`` reads the
    trigger ('<id>.<prop>' or None) from the request's ``changedPropIds`` and the
    inputs' values by '<id>.<prop>'; ``func`` gets it and the named values and returns
    the outputs by name.
    """

    def __init__(self, outputs: dict, inputs: dict, state: dict, func, trigger_of) -> None:
        self.outputs = outputs
        self.out_specs = flatten_grouping(outputs)
        self.in_schema = {**inputs, **state}
        self.in_specs = flatten_grouping(self.in_schema)
        self.func = func
        self.trigger_of = trigger_of

    def matches(self, registered: dict) -> bool:
        """Whether Dash's callback_map entry is this callback, spec for spec."""
        outs = registered.get("output")
        outs = outs if isinstance(outs, list) else [outs]
        names = [f"{o.component_id}.{o.component_property}" for o in outs]
        ins = [f"{i['id']}.{i['property']}" for i in registered.get("inputs", [])
               + registered.get("state", [])]
        want_in = [f"{s.component_id_str()}.{s.component_property}" for s in self.in_specs]
        return names == [_name(o) for o in self.out_specs] and ins == want_in

    def answer(self, body: dict) -> bytes | None:
        """The reply to a checked request body (the guard has matched its shape to the
        callback), or None for Dash's 204 (PreventUpdate, or nothing to update)."""
        items = body.get("inputs", []) + body.get("state", [])
        flat, seen = [], {}
        for item, spec in zip(items, self.in_specs, strict=True):
            if isinstance(item, list):           # a pattern-matching input: every match
                flat.append([e.get("value") for e in item])
            else:
                flat.append(item.get("value"))
                seen[_name(spec)] = item.get("value")
        trigger = self.trigger_of(body.get("changedPropIds") or [], seen)
        try:
            out = self.func(trigger, **make_grouping_by_index(self.in_schema, flat))
        except PreventUpdate:
            return None
        response: dict = {}
        for value, spec in zip(flatten_grouping(out, self.outputs), self.out_specs,
                               strict=True):
            if value is not no_update:
                response.setdefault(spec.component_id, {})[spec.component_property] = value
        return dumps({"multi": True, "response": response}) if response else None


def install(app, direct: Direct) -> None:
    """Answer ``direct``'s POSTs before Dash's view (after the request guard, which
    registered its own check first and left the parsed body in flask.g)."""
    from flask import Response, g, request

    path = app.config.routes_pathname_prefix + "_dash-update-component"
    key = next((k for k, cb in app.callback_map.items() if direct.matches(cb)), None)
    if key is None:
        raise RuntimeError("the callback to answer directly is not registered with Dash")

    @app.server.before_request
    def _answer_directly():
        if request.path != path or request.method != "POST":
            return None
        body = g.get(BODY)
        if not isinstance(body, dict) or body.get("output") != key:
            return None
        data = direct.answer(body)
        if data is None:
            return Response(b"", status=204)   # as Dash answers PreventUpdate
        return Response(data, mimetype="application/json")

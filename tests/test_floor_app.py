"""The bare app of bench/floor.py sends the app's own figure Patches.

bench/floor.py reads the bare app (bench/floor_app.py) as a lower bound of what the app's
step can cost: that holds only if its step redraws the same figures with the same
Patches. Here a key press on the b/a and on the ζ slider, from the defaults, goes to the
app (through its test client, as a browser's session sends it) and to the bare app; the
three graphs' Patches must be the same JSON, operation for operation.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import orjson
import pytest

from app import create_app
from suspdash.testing.dash_client import Page, apply_response, decode
from suspdash.ui import ids
from suspdash.ui.serving import Settings
from suspdash.ui.urlstate import defaults

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "bench"))
import floor_app

HEADERS = {"Content-Type": "application/json", "Accept-Encoding": "gzip, deflate, br, zstd"}
GRAPHS = (ids.GRAPH_LOCUS, ids.GRAPH_KAPPA, ids.GRAPH_ACCEL)


def _reply(client, path: str, body: dict) -> dict:
    r = client.post(path, data=json.dumps(body), headers=HEADERS)
    assert r.status_code == 200, r.get_data(as_text=True)
    return json.loads(decode(r.get_data(), r.headers.get("Content-Encoding")))


def _app_step(sid: str, value: float) -> dict:
    """The app's reply to a key press that sets ``sid`` to ``value`` after the first render."""
    client = create_app(Settings(secret_key="test")).server.test_client()
    html = client.get("/").get_data(as_text=True)
    page = Page.from_responses(html, client.get("/_dash-layout").get_json(),
                               client.get("/_dash-dependencies").get_json())
    values = page.initial("")
    apply_response(values, _reply(client, page.path, page.body(values, [])))
    values[f"{sid}.value"] = values[f"{sid}.drag_value"] = value
    return _reply(client, page.path, page.body(values, [f"{sid}.value", f"{sid}.drag_value"]))


def _bare_step(sid: str, value: float) -> dict:
    client = floor_app.create_app().server.test_client()
    deps = client.get("/_dash-dependencies").get_json()
    assert len(deps) == 1
    spec = deps[0]
    values = {**{f"{k}.drag_value": v for k, v in floor_app.START.items()},
              f"{floor_app.MASS}.data": defaults()["m"], f"{sid}.drag_value": value}
    items = [{"id": i["id"], "property": i["property"],
              "value": values[f"{i['id']}.{i['property']}"]} for i in spec["inputs"]]
    state = [{"id": i["id"], "property": i["property"],
              "value": values[f"{i['id']}.{i['property']}"]} for i in spec["state"]]
    outputs = [dict(zip(("id", "property"), o.split("."), strict=True))
               for o in spec["output"].strip(".").split("...")]
    return _reply(client, "/_dash-update-component",
                  {"output": spec["output"], "outputs": outputs, "inputs": items,
                   "state": state, "changedPropIds": [f"{sid}.drag_value"]})


@pytest.mark.parametrize(("sid", "value"), [(ids.SLIDER_BA, 5.01), (ids.SLIDER_ZETA, 0.31)])
def test_the_bare_step_sends_the_app_s_figure_patches(sid, value):
    app = _app_step(sid, value)["response"]
    bare = _bare_step(sid, value)["response"]
    for gid in GRAPHS:
        ops = app[gid]["figure"]["operations"]
        assert ops, f"{gid}: the app's step changed nothing"
        assert orjson.dumps(bare[gid]["figure"]) == orjson.dumps(app[gid]["figure"]), gid


def test_the_bare_page_starts_where_the_app_starts():
    client = create_app(Settings(secret_key="test")).server.test_client()
    html = client.get("/").get_data(as_text=True)
    page = Page.from_responses(html, client.get("/_dash-layout").get_json(),
                               client.get("/_dash-dependencies").get_json())
    values = page.initial("")
    for sid, start in floor_app.START.items():
        assert values[f"{sid}.value"] == start

"""The live callbacks answered directly (suspdash/ui/direct.py) give Dash's own replies.

Two apps, one answering the main and the step callback directly and one leaving them to
Dash's dispatch, get the same requests: a browser's session built from their own
/_dash-dependencies and /_dash-layout (``suspdash.testing.dash_client.Page``), each
answer applied to the inputs as the browser applies it. Every answer must be the same:
the status and, decoded, the same JSON, output for output. The session walks every
kind of trigger the callbacks have (a browser's body goes to the callback that its
changed input calls): a first render from a mangled link, key presses on
every slider, drags, typed (and rejected) values, the regulator toggle, the presets,
the language, the tabs, presentation mode, Back, and the sliders' mount-time sync
(PreventUpdate: 204).
"""

from __future__ import annotations

import json

import pytest

from app import create_app
from suspdash.testing.dash_client import Page, apply_response, decode
from suspdash.ui import ids
from suspdash.ui.callbacks import MAIN, STEP
from suspdash.ui.serving import Settings

HEADERS = {"Content-Type": "application/json", "Accept-Encoding": "gzip, deflate, br, zstd"}


class Session:
    """One browser session, sent to both apps."""

    def __init__(self, link: str = "") -> None:
        settings = Settings(secret_key="test")   # the same endId for both
        self.clients = [create_app(settings).server.test_client(),
                        create_app(settings, answer_directly=False).server.test_client()]
        html = self.clients[0].get("/" + link).get_data(as_text=True)
        layout = self.clients[0].get("/_dash-layout").get_json()
        deps = self.clients[0].get("/_dash-dependencies").get_json()
        self.page = Page.from_responses(html, layout, deps)
        self.values = self.page.initial(link)
        self.compared = 0

    def send(self, changed: list[str], edit=None) -> tuple[int, dict | None]:
        """Both apps' answer to the body for ``changed`` (``edit`` may change the body
        first); asserts they agree and applies the answer."""
        body = self.page.body(self.values, changed)
        if edit:
            edit(body)
        data = json.dumps(body).encode()
        replies = []
        for client in self.clients:
            r = client.post(self.page.path, data=data, headers=HEADERS)
            raw = decode(r.get_data(), r.headers.get("Content-Encoding"))
            replies.append((r.status_code, json.loads(raw) if raw else None,
                            r.headers.get("Content-Type")))
        direct, dash = replies
        assert direct[0] == dash[0], changed
        assert direct[1] == dash[1], changed
        if direct[0] == 200:
            assert direct[2] == dash[2] == "application/json"
            apply_response(self.values, direct[1])
        self.compared += 1
        return direct[0], direct[1]

    def key(self, sid: str, step: float) -> int:
        v = round(float(self.values[f"{sid}.value"]) + step, 6)
        self.values[f"{sid}.value"] = self.values[f"{sid}.drag_value"] = v
        return self.send([f"{sid}.value", f"{sid}.drag_value"])[0]

    def drag(self, sid: str, step: float) -> int:
        base = self.values.get(f"{sid}.drag_value") or self.values[f"{sid}.value"]
        self.values[f"{sid}.drag_value"] = round(float(base) + step, 6)
        return self.send([f"{sid}.drag_value"])[0]

    def set(self, cid: str, prop: str, value) -> tuple[int, dict | None]:
        self.values[f"{cid}.{prop}"] = value
        return self.send([f"{cid}.{prop}"])


def _click_preset(name: str):
    pid = json.dumps({"index": name, "type": ids.PRESET}, separators=(",", ":"))

    def edit(body):
        for item in body["inputs"]:
            if isinstance(item, list):
                for entry in item:
                    if entry["id"].get("index") == name:
                        entry["value"] = 1
        body["changedPropIds"] = body["parsedChangedPropsIds"] = [pid + ".n_clicks"]
    return edit


@pytest.mark.parametrize("link", ["", "?zeta=0.7&m=450&fn=1.4&ba=3.62e6&fin=1.5&Z=40",
                                  "?zeta=abc&m=-5&ba=1e99&lang=ja&view=paper&present=1",
                                  "?ba=0&fin=0.25"])
def test_a_session_gets_dash_s_own_replies(link):
    s = Session(link)
    status, first = s.send([])
    assert status == 200 and ids.READOUTS in first["response"]
    sync = [f"{sid}.drag_value" for sid in ids.SLIDERS.values()]
    for sid in ids.SLIDERS.values():
        s.values[f"{sid}.drag_value"] = s.values[f"{sid}.value"]
    assert s.send(sync)[0] == 204                      # the sliders' mount-time sync
    for sid in ids.SLIDERS.values():                  # a key press on each slider, both ways
        assert s.key(sid, s.page.slider_ranges()[sid][2]) == 200
        assert s.key(sid, -s.page.slider_ranges()[sid][2]) == 200
    for _ in range(3):                                 # a drag, then its release
        s.drag(ids.SLIDER_BA, 0.05)
    s.values[f"{ids.SLIDER_BA}.value"] = s.values[f"{ids.SLIDER_BA}.drag_value"]
    assert s.send([f"{ids.SLIDER_BA}.value"])[0] == 200
    for typed in ("3.62e6", "3,62e6", "", "NaN", "1e999"):     # typed, some rejected
        s.set(ids.BOXES["ba"], "value", typed)
    s.set(ids.BOXES["m"], "value", "450")
    s.set(ids.INPUT_Z, "value", "-3")
    s.set(ids.TOGGLE_CONTROL, "value", [])
    s.set(ids.TOGGLE_CONTROL, "value", ["on"])
    s.send([], _click_preset("Fig. 4-6"))
    s.send([], _click_preset("defaults"))
    s.set(ids.LANG_SWITCH, "value", "ja")
    for view in ("paper", "design", "live"):
        s.set(ids.TABS, "value", view)
    s.set(ids.PRESENT_BUTTON, "n_clicks", 1)
    s.set(ids.HISTORY, "data", {"search": "?zeta=0.5&ba=1e4", "n": 1})
    s.set(ids.HISTORY, "data", "not a dict")
    assert s.compared == 34


def _requests(page: Page) -> list[bytes]:
    """A first render (the main callback) and a key press on ζ after it (the step
    callback's), as a browser sends them."""
    values = page.initial("")
    bodies = [json.dumps(page.body(values, []))]
    client = create_app(Settings(secret_key="test")).server.test_client()
    reply = client.post(page.path, data=bodies[0], headers=HEADERS)
    apply_response(values, json.loads(decode(reply.get_data(),
                                             reply.headers.get("Content-Encoding"))))
    values[f"{ids.SLIDER_ZETA}.value"] = values[f"{ids.SLIDER_ZETA}.drag_value"] = 0.31
    bodies.append(json.dumps(page.body(values, [f"{ids.SLIDER_ZETA}.value"])))
    return bodies


@pytest.mark.parametrize("which", ["main", "step"])
def test_the_direct_answer_does_not_go_through_dash(which):
    """With the lane installed, Dash's own function for the callback never runs."""
    callback, n = (MAIN, 0) if which == "main" else (STEP, 1)
    app = create_app(Settings(secret_key="test"))
    key = next(k for k, cb in app.callback_map.items() if callback.matches(cb))

    def refuse(*args, **kwargs):
        raise AssertionError(f"Dash's dispatch ran the {which} callback")

    app.callback_map[key]["callback"] = refuse
    client = app.server.test_client()
    page = Page.from_responses(client.get("/").get_data(as_text=True),
                               client.get("/_dash-layout").get_json(),
                               client.get("/_dash-dependencies").get_json())
    body = _requests(page)[n]
    assert json.loads(body)["output"] == key
    r = client.post(page.path, data=body, headers={"Content-Type": "application/json"})
    assert r.status_code == 200 and ids.READOUTS in r.get_json()["response"]
    # without the lane the same request reaches Dash's (refusing) function
    app2 = create_app(Settings(secret_key="test"), answer_directly=False)
    app2.callback_map[key]["callback"] = refuse
    r = app2.server.test_client().post(page.path, data=body,
                                       headers={"Content-Type": "application/json"})
    assert r.status_code == 500      # Flask answers the refusing function's error


def test_a_malformed_body_is_refused_before_the_lane():
    client = create_app(Settings(secret_key="test")).server.test_client()
    page = Page.from_responses(client.get("/").get_data(as_text=True),
                               client.get("/_dash-layout").get_json(),
                               client.get("/_dash-dependencies").get_json())
    body = page.body(page.initial(""), [])
    body["inputs"] = body["inputs"][:-1]
    r = client.post(page.path, data=json.dumps(body), headers={"Content-Type": "application/json"})
    assert r.status_code == 400 and b"'inputs' must hold" in r.get_data()
    raw = json.dumps(page.body(page.initial(""), [])).replace('"value": 0.3', '"value": NaN', 1)
    r = client.post(page.path, data=raw, headers={"Content-Type": "application/json"})
    assert r.status_code == 400 and b"NaN and Infinity" in r.get_data()


@pytest.mark.parametrize("depth", [1, 2, 63, 64, 65, 66, 200])
@pytest.mark.parametrize("kind", ["list", "dict", "mixed"])
def test_the_depth_check_after_orjson_agrees_with_the_full_scan(depth, kind):
    """An orjson-parsed body is checked for depth only: the same verdict as the scan of
    a body Python's json parsed, at the limit and around it, nested in a wide body."""
    from suspdash.ui.serving import _scan

    value = 0
    for i in range(depth):
        as_dict = kind == "dict" or (kind == "mixed" and i % 2)
        value = {"k": value, "n": 1.5} if as_dict else [1, value, "x"]
    body = {"inputs": [{"id": "a", "value": [1, 2]}] * 5, "state": value}
    assert _scan(body, numbers=False) == _scan(body, numbers=True)
    assert (_scan(body, numbers=False) is None) == (depth + 1 <= 64)

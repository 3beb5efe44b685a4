"""The shared harness (harness) without a server or a browser: the server command
is the Dockerfile's, and the callback bodies it builds are ones the app's guard accepts."""

from __future__ import annotations

import gzip
import json
import re
import shlex
import sys

import pytest

from harness import dash_client, server
from harness.dash_client import UNSET, Page
from suspdash.ui import ids
from suspdash.ui.serving import callback_body_problem


def dockerfile() -> str:
    """The Dockerfile, its continuation lines joined."""
    return (server.ROOT / "Dockerfile").read_text().replace("\\\n", " ")


def test_the_server_command_is_the_dockerfiles_cmd():
    cmd = re.search(r"^CMD (\[.*\])$", dockerfile(), re.M).group(1)
    assert tuple(json.loads(cmd)) == server.DOCKER_CMD
    assert re.search(r"^WORKDIR /app$", dockerfile(), re.M)
    assert server.command() == [sys.executable, "-m", "gunicorn", "--config",
                                str(server.ROOT / "gunicorn.conf.py"), "--no-control-socket",
                                "app:server"]


def test_the_server_environment_is_the_dockerfiles_env():
    env = {}
    for line in re.findall(r"^ENV (.*)$", dockerfile(), re.M):
        env.update(word.split("=", 1) for word in shlex.split(line))
    for name, value in server.DOCKER_ENV.items():
        assert env[name] == value, name
    # the image's /app is the checkout served
    assert env["SUSPDASH_PRECOMPRESSED_DIR"] == "/app/" + server.PRECOMPRESSED
    assert server.Gunicorn().env["SUSPDASH_PRECOMPRESSED_DIR"] == \
        str(server.ROOT / server.PRECOMPRESSED)
    # what the harness does not take over: the image's own paths, pip, the address
    left = set(env) - set(server.DOCKER_ENV)
    assert left == {"PATH", "PIP_NO_CACHE_DIR", "PIP_DISABLE_PIP_VERSION_CHECK",
                    "SUSPDASH_BIND_HOST", "SUSPDASH_PORT", "SUSPDASH_PRECOMPRESSED_DIR"}, left


def test_the_server_environment_is_clean(monkeypatch):
    monkeypatch.setenv("SUSPDASH_URL_PREFIX", "/x/")
    monkeypatch.setenv("GUNICORN_CMD_ARGS", "--workers 9")
    gunicorn = server.Gunicorn({"SUSPDASH_LOG_LEVEL": "warning"}, workers=1)
    try:
        env = gunicorn.env
        assert "SUSPDASH_URL_PREFIX" not in env and "GUNICORN_CMD_ARGS" not in env
        assert env["SUSPDASH_BIND_HOST"] == "127.0.0.1"
        assert env["SUSPDASH_PORT"] == str(gunicorn.port)
        assert env["SUSPDASH_WORKERS"] == "1" and env["SUSPDASH_LOG_LEVEL"] == "warning"
        assert gunicorn.prefix == "/" and gunicorn.expected_workers() == 1
    finally:
        assert gunicorn.stop() is None   # never started: nothing to stop


@pytest.mark.parametrize(("env", "prefix"), [({}, "/"), ({"SUSPDASH_URL_PREFIX": " "}, "/"),
                                             ({"SUSPDASH_URL_PREFIX": "/a"}, "/a/"),
                                             ({"SUSPDASH_URL_PREFIX": "/a/b/"}, "/a/b/")])
def test_url_prefix_as_the_healthcheck_reads_it(env, prefix):
    assert server.url_prefix(env) == prefix


@pytest.fixture(scope="module")
def app_page():
    """The Page a browser builds from the app's own answers (Flask's test client, no
    socket), and the app's callback map."""
    from app import app

    client = app.server.test_client()
    html = client.get("/").get_data(as_text=True)
    page = Page.from_responses(html, client.get("/_dash-layout").get_json(),
                               client.get("/_dash-dependencies").get_json())
    return page, app.callback_map


def test_page_bodies_pass_the_apps_request_guard(app_page):
    page, callback_map = app_page
    assert page.end_id and page.path == f"{dash_client.UPDATE_PATH}?endId={page.end_id}"
    values = page.initial("?m=400")
    assert values[f"{ids.URL}.search"] == "?m=400"
    assert values[f"{ids.SLIDER_M}.drag_value"] is UNSET   # the browser has none yet
    first = page.body(values, [])       # a first render names no changed input
    assert callback_body_problem(first, callback_map) is None
    assert first["output"] == page.spec["output"]        # the live callback's
    item = next(i for i in first["inputs"] if isinstance(i, dict)
                and i["id"] == ids.SLIDER_M and i["property"] == "drag_value")
    assert "value" not in item
    values[f"{ids.SLIDER_M}.value"] = 1200.0
    for changed in (f"{ids.SLIDER_M}.value", f"{ids.BOXES['m']}.value",
                    f"{ids.TOGGLE_CONTROL}.value"):
        body = page.body(values, [changed])
        assert body["output"] == page.spec["output"]      # every control: the live one's
        assert callback_body_problem(body, callback_map) is None
        assert body["changedPropIds"] == body["parsedChangedPropsIds"] == [changed]
    moved = page.body(values, [f"{ids.SLIDER_M}.value"])
    assert {"id": ids.SLIDER_M, "property": "value", "value": 1200.0} in moved["inputs"]
    assert set(page.slider_ranges()) == set(ids.SLIDERS.values())


def test_answers_are_read_as_the_browser_reads_them():
    values = {"a.b": 1, "c.d": 2}
    dash_client.apply_response(values, {"response": {"a": {"b": 5, "x": 0}}})
    assert values == {"a.b": 5, "c.d": 2}
    dash_client.apply_response(values, {"response": {}, "sideUpdate": {"c": {"d": 7}}})
    assert values == {"a.b": 5, "c.d": 7}            # set_props updates too
    raw = json.dumps({"response": {"a": {"b": 5}, "c": {"d": 6}}}).encode()
    assert dash_client.outputs(raw) == {"a.b": 5, "c.d": 6}
    assert dash_client.decode(gzip.compress(raw), "gzip") == raw
    assert dash_client.decode(raw, None) == raw
    with pytest.raises(dash_client.ProtocolError):
        dash_client.decode(raw, "compress")
    base = {"rows": [{"v": 1}, {"v": 2}]}
    patch = {"__dash_patch_update": "__dash_patch_update", "operations": [
        {"operation": "Assign", "location": ["rows", 1, "v"], "params": {"value": 9}}]}
    assert dash_client.apply_patch(base, patch) == {"rows": [{"v": 1}, {"v": 9}]}
    assert base == {"rows": [{"v": 1}, {"v": 2}]}
    assert dash_client.apply_patch(base, [1]) == [1]   # a whole value replaces
    with pytest.raises(dash_client.ProtocolError):
        dash_client.apply_patch(base, {"__dash_patch_update": "__dash_patch_update",
                                       "operations": [{"operation": "Delete"}]})


def test_urls_are_split_as_given():
    assert dash_client._split("http://127.0.0.1:8050") == ("127.0.0.1", 8050, "/")
    assert dash_client._split("http://h:1/a/b?x=%zz&y") == ("h", 1, "/a/b?x=%zz&y")
    assert dash_client.basic_auth("u", "p") == "Basic dTpw"


def test_a_revision_without_precompressed_scripts_is_served_as_it_was(tmp_path):
    """A baseline checkout from before ``suspdash.ui.static``: nothing to precompress,
    and no error (its image had no such step)."""
    (tmp_path / "suspdash" / "ui").mkdir(parents=True)
    server.precompress(tmp_path)
    assert not (tmp_path / server.PRECOMPRESSED).exists()

"""Identical callback requests answered once (suspdash/ui/replies.py): the first computes,
the identical ones that come while it computes or after get its bytes; a reply the app
does not mark as shareable, or a request that differs in what its bytes depend on, is
never shared.

The middleware's contract is checked around a counting WSGI app (how many answers it
computed is the behaviour under test); the real app's through its production stack
(Flask's test client and a threaded werkzeug server)."""

from __future__ import annotations

import http.client
import io
import json
import threading
from urllib.parse import urlsplit

import pytest

from app import create_app
from harness.server import serve_in_thread
from suspdash.ui.replies import LocalReplies, Reply, SharedReplies
from suspdash.ui.serving import MAX_BODY_BYTES, Settings
from tests.dash_page import DashPage

PATH = "/_dash-update-component"


class Counting:
    """A WSGI app that answers each request after ``release`` is set, marking its reply
    shareable for ``ttl`` seconds (none when 0); ``calls`` counts what it computed."""

    def __init__(self, ttl: int = 10, status: str = "200 OK") -> None:
        self.ttl, self.status = ttl, status
        self.calls = 0
        self.lock = threading.Lock()
        self.release = threading.Event()
        self.release.set()

    def __call__(self, environ, start_response):
        with self.lock:
            self.calls += 1
            n = self.calls
        self.release.wait(10)
        body = environ["wsgi.input"].read()
        headers = [("Content-Type", "application/json")]
        if self.ttl:
            headers.append(("X-Accel-Expires", str(self.ttl)))
        start_response(self.status, headers)
        return [b'{"answer": %d, "body": ' % n, body, b"}"]


def call(app, body: bytes = b'{"x": 1}', path: str = PATH, method: str = "POST",
         **headers) -> tuple[str, dict, bytes]:
    environ = {"REQUEST_METHOD": method, "PATH_INFO": path, "QUERY_STRING": "",
               "CONTENT_LENGTH": str(len(body)), "CONTENT_TYPE": "application/json",
               "wsgi.input": io.BytesIO(body)}
    environ.update({"HTTP_" + k.upper(): v for k, v in headers.items()})
    got = {}

    def start(status, hdrs, exc_info=None):
        got["status"], got["headers"] = status, dict(hdrs)
        return lambda data: None

    out = b"".join(app(environ, start))
    return got["status"], got["headers"], out


def concurrently(n: int, fn) -> list:
    out = [None] * n
    threads = [threading.Thread(target=lambda i=i: out.__setitem__(i, fn(i))) for i in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(30)
    return out


# ---------------------------------------------------------------------- one process

def test_identical_requests_while_one_computes_get_its_bytes_and_cost_one_answer():
    inner = Counting()
    inner.release.clear()
    app = SharedReplies(inner, LocalReplies(), PATH, MAX_BODY_BYTES)
    started = threading.Barrier(9)

    def one(i):
        started.wait(10)
        return call(app)

    results = []
    runner = threading.Thread(target=lambda: results.extend(concurrently(8, one)))
    runner.start()
    started.wait(10)                 # all eight sent; the first is computing
    inner.release.set()
    runner.join(30)
    assert inner.calls == 1
    assert len({r[2] for r in results}) == 1 and results[0][0] == "200 OK"
    # and one that comes later, within the reply's lifetime
    assert call(app)[2] == results[0][2] and inner.calls == 1


def test_a_request_differing_in_body_encoding_or_credentials_is_answered_on_its_own():
    inner = Counting()
    app = SharedReplies(inner, LocalReplies(), PATH, MAX_BODY_BYTES)
    first = call(app)[2]
    assert call(app, b'{"x": 2}')[2] != first
    call(app, accept_encoding="br")
    call(app, authorization="Basic YTpi")
    assert inner.calls == 4
    assert call(app, accept_encoding="br")[2] == call(app, accept_encoding="br")[2]
    assert inner.calls == 4


@pytest.mark.parametrize("inner", [Counting(ttl=0), Counting(status="400 BAD REQUEST", ttl=0)],
                         ids=["unmarked", "refused"])
def test_a_reply_the_app_does_not_mark_is_never_shared(inner):
    app = SharedReplies(inner, LocalReplies(), PATH, MAX_BODY_BYTES)
    a, b = call(app), call(app)
    assert a[2] != b[2] and inner.calls == 2
    assert a[0] == inner.status


def test_other_paths_methods_and_oversized_bodies_pass_through():
    inner = Counting()
    app = SharedReplies(inner, LocalReplies(), PATH, max_body=100)
    call(app, path="/_class/ABCDEF")
    call(app, path="/_class/ABCDEF")
    call(app, method="GET")
    call(app, method="GET")
    call(app, b"x" * 101)
    call(app, b"x" * 101)
    assert inner.calls == 6


def test_a_kept_reply_expires_and_the_memo_stays_within_its_bytes():
    now = [0.0]
    store = LocalReplies(max_bytes=250, clock=lambda: now[0])
    reply = Reply("200 OK", (("X-Accel-Expires", "10"),), b"x" * 100)
    for key in "abc":
        assert store.claim(key, 0) is None
        store.put(key, reply, 10)
    assert store.claim("a", 0) is None            # the oldest made room
    store.drop("a")
    assert store.claim("c", 0) == reply
    now[0] = 10.0
    assert store.claim("c", 0) is None            # expired


def test_a_request_whose_computation_fails_lets_the_next_compute():
    inner = Counting()
    broken = [True]

    def flaky(environ, start_response):
        if broken.pop() if broken else False:
            raise RuntimeError("the worker failed")
        return inner(environ, start_response)

    app = SharedReplies(flaky, LocalReplies(), PATH, MAX_BODY_BYTES)
    with pytest.raises(RuntimeError):
        call(app)
    assert call(app)[0] == "200 OK" and inner.calls == 1


# --------------------------------------------------------------- the app, in production

def _live_body(client) -> bytes:
    page = DashPage(client, "?zeta=0.45&m=350&fn=1.2&ba=1e6&fin=2&Z=29.42", initial=False)
    cb = page.callback("graph-locus.figure")
    return json.dumps(page.body(cb, [])).encode()     # the first render


def _post(base: str, body: bytes, encoding: str = "br") -> tuple[int, bytes]:
    url = urlsplit(base)
    conn = http.client.HTTPConnection(url.hostname, url.port, timeout=30)
    try:
        conn.request("POST", PATH, body=body, headers={
            "Content-Type": "application/json", "Accept-Encoding": encoding})
        resp = conn.getresponse()
        return resp.status, resp.read()
    finally:
        conn.close()


@pytest.mark.server
def test_the_apps_followers_of_one_state_get_one_replys_bytes():
    """Ten pages ask the real app, on a threaded server, for the same state at once:
    one reply's bytes for all, and the same bytes as a fresh app computes (Brotli's:
    gzip's hold the second they were made in)."""
    client = create_app(Settings()).server.test_client()
    body = _live_body(client)
    fresh = client.post(PATH, data=body, content_type="application/json",
                        headers={"Accept-Encoding": "br"})
    with serve_in_thread(create_app(Settings()).server) as base:
        got = concurrently(10, lambda i: _post(base, body))
    assert {status for status, _ in got} == {200}
    assert len({data for _, data in got}) == 1
    assert got[0][1] == fresh.data

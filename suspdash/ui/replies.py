"""Identical callback requests answered once: the followers of one state share its reply.

A callback's answer depends on its request alone (the state lives in the browser), and
the app marks each such answer with ``X-Accel-Expires`` (:func:`suspdash.ui.serving.harden`).
The pages of a class send the same requests for each of the teacher's states at nearly
the same moment. :class:`SharedReplies`, a WSGI middleware around the app, keys each
callback request on what its reply's bytes depend on (path, query, body, the encodings
and credentials) and answers it from this process's :class:`LocalReplies`: the first
request computes, the others get the same bytes, whether they come while it computes
(they wait for it, woken the moment it is stored) or later (within the reply's
``X-Accel-Expires`` seconds).

In front of replicas, the shipped nginx shares the same replies across all of them
(deploy/nginx.conf); this shares them where no such cache is (one server, a Kubernetes
Ingress): one answer per process and state, not one per follower. The memo stays in the
process, bounded (:data:`MAX_BYTES`): a solo user's replies, each asked for once, would
cost a shared store their bytes and save nothing.
"""

from __future__ import annotations

import hashlib
import io
import threading
import time
from collections import OrderedDict
from dataclasses import dataclass

__all__ = ["LocalReplies", "Reply", "SharedReplies", "share_replies"]

#: The longest a request waits for an identical one's reply before computing its own;
#: as long as a callback may take under load (nginx's cache lock waited 3 s). [s]
WAIT_S = 3.0
#: A reply's bytes kept in one process, at most (~100 class states' replies). [bytes]
MAX_BYTES = 16 * 1024 * 1024
#: The request headers a callback reply's bytes depend on besides its body: the encoding
#: it is compressed in, the credentials it was given to (Basic auth), how the body is read.
KEY_HEADERS = ("HTTP_ACCEPT_ENCODING", "HTTP_AUTHORIZATION", "CONTENT_TYPE",
               "HTTP_CONTENT_ENCODING")


@dataclass(frozen=True)
class Reply:
    """A whole WSGI answer: its status line, headers and body."""

    status: str
    headers: tuple[tuple[str, str], ...]
    body: bytes


class LocalReplies:
    """Replies shared by the threads of this process: a memo bounded by
    :data:`MAX_BYTES` whose entries expire, and the keys being computed (one event each,
    set when the reply is put or dropped).

    ``claim`` gives the reply for a key, waiting up to ``wait`` seconds while another
    request computes it; None means the caller computes it and then calls ``put`` (a
    reply to share, kept ``ttl`` seconds) or ``drop``."""

    def __init__(self, max_bytes: int = MAX_BYTES, clock=time.monotonic) -> None:
        self.max_bytes, self.clock = max_bytes, clock
        self._lock = threading.Lock()
        self._kept: OrderedDict[str, tuple[float, Reply]] = OrderedDict()
        self._bytes = 0
        self._computing: dict[str, threading.Event] = {}

    def _get(self, key: str) -> Reply | None:
        entry = self._kept.get(key)
        if entry is None:
            return None
        if entry[0] <= self.clock():
            self._forget(key)
            return None
        return entry[1]

    def _forget(self, key: str) -> None:
        _, reply = self._kept.pop(key)
        self._bytes -= len(reply.body)

    def claim(self, key: str, wait: float) -> Reply | None:
        with self._lock:
            reply = self._get(key)
            if reply is not None:
                return reply
            event = self._computing.get(key)
            if event is None:
                self._computing[key] = threading.Event()
                return None
        event.wait(wait)
        with self._lock:
            return self._get(key)

    def put(self, key: str, reply: Reply, ttl: float) -> None:
        with self._lock:
            if key in self._kept:
                self._forget(key)
            if len(reply.body) <= self.max_bytes:
                self._kept[key] = (self.clock() + ttl, reply)
                self._bytes += len(reply.body)
                while self._bytes > self.max_bytes:
                    self._forget(next(iter(self._kept)))
            event = self._computing.pop(key, None)
        if event is not None:
            event.set()

    def drop(self, key: str) -> None:
        with self._lock:
            event = self._computing.pop(key, None)
        if event is not None:
            event.set()


class SharedReplies:
    """WSGI middleware: answers a POST to ``path`` from ``store`` when an identical
    request's reply is there or being computed; else lets ``app`` answer and shares the
    reply if the app marked it (``X-Accel-Expires``: its lifetime in seconds)."""

    def __init__(self, app, store: LocalReplies, path: str, max_body: int,
                 wait: float = WAIT_S) -> None:
        self.app, self.store, self.path = app, store, path
        self.max_body, self.wait = max_body, wait

    def key(self, environ, body: bytes) -> str:
        h = hashlib.sha256()
        for part in (environ.get("PATH_INFO", ""), environ.get("QUERY_STRING", ""),
                     *(environ.get(k, "") for k in KEY_HEADERS)):
            h.update(part.encode("utf-8", "surrogateescape") + b"\0")
        h.update(body)
        return h.hexdigest()

    def __call__(self, environ, start_response):
        if environ.get("REQUEST_METHOD") != "POST" or environ.get("PATH_INFO") != self.path:
            return self.app(environ, start_response)
        try:
            length = int(environ.get("CONTENT_LENGTH") or -1)
        except ValueError:
            length = -1
        if not 0 <= length <= self.max_body:      # chunked or too large: the app says so
            return self.app(environ, start_response)
        body = environ["wsgi.input"].read(length)
        environ["wsgi.input"] = io.BytesIO(body)
        key = self.key(environ, body)
        reply = self.store.claim(key, self.wait)
        if reply is not None:
            start_response(reply.status, list(reply.headers))
            return [reply.body]
        try:
            got, chunks = self._answer(environ)
        except BaseException:
            self.store.drop(key)
            raise
        status, headers = got
        ttl = next((v for k, v in headers if k.lower() == "x-accel-expires"), None)
        if ttl is not None and ttl.isdigit() and int(ttl) > 0:
            self.store.put(key, Reply(status, tuple(headers), b"".join(chunks)), int(ttl))
        else:
            self.store.drop(key)
        start_response(status, headers)
        return chunks

    def _answer(self, environ) -> tuple[tuple[str, list], list[bytes]]:
        """The app's whole answer, held (a callback's reply is at most a few hundred kB)."""
        got: list = []

        def start(status, headers, exc_info=None):
            got[:] = [status, list(headers)]
            return lambda data: chunks.append(data)

        chunks: list[bytes] = []
        body = self.app(environ, start)
        try:
            chunks.extend(body)
        finally:
            if hasattr(body, "close"):
                body.close()
        return (got[0], got[1]), chunks


def share_replies(server, path: str, max_body: int) -> None:
    """Wrap the Flask ``server``'s WSGI app in :class:`SharedReplies` for ``path``, with a
    memo of this process's own."""
    server.wsgi_app = SharedReplies(server.wsgi_app, LocalReplies(), path, max_body)

"""gunicorn settings for suspdash, read from the environment (README "Deploy").

    gunicorn -c gunicorn.conf.py app:server

Settings (environment variable, default, meaning):

    SUSPDASH_BIND_HOST         127.0.0.1   address to listen on (the image sets 0.0.0.0)
    SUSPDASH_PORT              8050        port to listen on
    SUSPDASH_WORKERS           2           worker processes (about one per core)
    SUSPDASH_THREADS           4           threads per worker
    SUSPDASH_LOG_LEVEL         info        debug, info, warning, error or critical
    SUSPDASH_ACCESS_LOG        1           0 turns the one-line-per-request log off
    SUSPDASH_TIMEOUT           30          seconds before a silent worker is restarted
    SUSPDASH_GRACEFUL_TIMEOUT  8           seconds the workers get to finish on SIGTERM

Logs go to stdout (access) and stderr (errors), as a container expects. The
app itself (URL prefix, authentication, secret key) reads its own variables:
see suspdash/ui/serving.py. A bad value stops the server at start-up with a
message naming the variable.
"""

from __future__ import annotations

import os
import sys

from gunicorn import util
from gunicorn.http import wsgi

_LEVELS = ("debug", "info", "warning", "error", "critical")


def _fail(message: str):
    print(f"gunicorn.conf.py: {message}", file=sys.stderr)
    raise SystemExit(2)


def _int(name: str, default: int, lo: int, hi: int) -> int:
    raw = os.environ.get(name, "").strip()
    if not raw:
        return default
    try:
        value = int(raw)
    except ValueError:
        _fail(f"{name} must be an integer from {lo} to {hi}, got {raw!r}")
    if not lo <= value <= hi:
        _fail(f"{name} must be an integer from {lo} to {hi}, got {raw!r}")
    return value


def _choice(name: str, default: str, allowed: tuple[str, ...]) -> str:
    raw = os.environ.get(name, "").strip().lower() or default
    if raw not in allowed:
        _fail(f"{name} must be one of {', '.join(allowed)}, got {raw!r}")
    return raw


def _flag(name: str, default: bool) -> bool:
    raw = os.environ.get(name, "").strip().lower()
    if not raw:
        return default
    if raw in ("1", "true", "yes", "on"):
        return True
    if raw in ("0", "false", "no", "off"):
        return False
    return _fail(f"{name} must be 1 or 0 (true/false), got {raw!r}")


_host = os.environ.get("SUSPDASH_BIND_HOST", "").strip() or "127.0.0.1"
_port = _int("SUSPDASH_PORT", 8050, 1, 65535)
bind = [f"[{_host}]:{_port}" if ":" in _host else f"{_host}:{_port}"]

workers = _int("SUSPDASH_WORKERS", 2, 1, 64)
threads = _int("SUSPDASH_THREADS", 4, 1, 64)
worker_class = "gthread"
# Load the app once in the master, then fork: faster start, less memory, and one
# SUSPDASH_SECRET_KEY fallback (generated at start-up) shared by every worker.
preload_app = True

timeout = _int("SUSPDASH_TIMEOUT", 30, 5, 3600)
graceful_timeout = _int("SUSPDASH_GRACEFUL_TIMEOUT", 8, 1, 3600)
keepalive = 5

loglevel = _choice("SUSPDASH_LOG_LEVEL", "info", _LEVELS)
errorlog = "-"
accesslog = "-" if _flag("SUSPDASH_ACCESS_LOG", True) else None
# One line a request, duration in ms; %(u)s is the Basic-auth user name (never the password).
access_log_format = '%(h)s "%(r)s" %(s)s %(b)s %(M)sms "%(a)s" user=%(u)s'

# No $HOME/.gunicorn/gunicorn.ctl (fails as a non-root user without a home).
control_socket_disable = True
# Worker heartbeat files in memory: works on a read-only root file system.
if os.path.isdir("/dev/shm") and os.access("/dev/shm", os.W_OK):
    worker_tmp_dir = "/dev/shm"

# Requests are small (the app caps bodies at 256 kB); keep header limits tight.
limit_request_line = 8190
limit_request_fields = 100
limit_request_field_size = 8190


class _Held:
    """A socket that keeps what is sent to it."""

    def __init__(self) -> None:
        self.parts: list[bytes] = []

    def sendall(self, data) -> None:
        self.parts.append(data)


def _hold_headers(self, send_headers):
    """gunicorn's send_headers, its bytes kept for the body's first write."""
    if self.headers_sent:
        return
    sock, self.sock = self.sock, _Held()
    try:
        send_headers(self)
        self.suspdash_head = b"".join(self.sock.parts)
    finally:
        self.sock = sock


def _flush(self, data=b""):
    head, self.suspdash_head = getattr(self, "suspdash_head", b""), b""
    if head or data:
        util.write(self.sock, head + data)


def _whole_responses() -> None:
    """Write a response's head together with its first body bytes, in one sendall.

    gunicorn writes the head, then the body. A replica killed between the two leaves
    nginx with a head it has already passed on to the browser and no body: a request it
    can no longer send to another replica ("upstream prematurely closed connection while
    reading upstream"), which the user sees fail. In one write on loopback (a callback
    reply is 1–60 kB) nginx gets all of it or nothing, and nothing it passes on
    (deploy/nginx.conf, proxy_next_upstream). tests/test_gunicorn_wire.py checks the bytes.
    """
    cls = wsgi.Response
    if getattr(cls, "suspdash_whole", False):
        return
    send_headers, close, sendfile = cls.send_headers, cls.close, cls.sendfile

    def emit_body(self, data):
        if self.chunked:
            _flush(self)
            util.write(self.sock, data, True)
        else:
            _flush(self, data)

    def close_whole(self):
        _hold_headers(self, send_headers)
        _flush(self)
        close(self)

    def sendfile_whole(self, respiter):
        _hold_headers(self, send_headers)
        _flush(self)
        return sendfile(self, respiter)

    cls.send_headers = lambda self: _hold_headers(self, send_headers)
    cls._emit_body, cls.close, cls.sendfile = emit_body, close_whole, sendfile_whole
    cls.suspdash_whole = True


_whole_responses()

"""Production settings from the environment, security headers and optional Basic auth.

Every setting is read once when the app is created; a bad value stops the
server at start-up with a message naming the variable (never a silent default).
"""

from __future__ import annotations

import functools
import hmac
import json
import math
import os
import secrets
import sys
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import orjson
from flask import request
from werkzeug.middleware.proxy_fix import ProxyFix
from werkzeug.security import check_password_hash

from .state import UnknownTrigger

__all__ = ["CSP_BASE", "MAX_BODY_BYTES", "MAX_BODY_DEPTH", "Settings", "SettingsError",
           "callback_body_problem", "harden", "load_users"]

#: The Content-Security-Policy, less the script hashes of Dash's inline bootstrap.
CSP_BASE = {
    "default-src": "'self'",
    "style-src": "'self' 'unsafe-inline'",   # Dash and Plotly set inline styles
    "img-src": "'self' data: blob:",       # the toolbar's PNG download draws from a blob
    "connect-src": "'self'",
    "font-src": "'self' data:",
    "object-src": "'none'",
    "base-uri": "'self'",
    "form-action": "'self'",
    "frame-ancestors": "'none'",
}
#: Largest request body accepted; a larger one gets 413. [bytes]
MAX_BODY_BYTES = 256 * 1024
#: Deepest nesting of arrays and objects accepted in a callback request (the browser's
#: bodies nest about 5 deep); deeper ones get 400 before any code recurses into them.
MAX_BODY_DEPTH = 64
_MAX_INT = int(sys.float_info.max)   # a JSON integer a browser could have sent
YEAR_S = 365 * 24 * 3600   #: how long a versioned URL may be cached [s]
#: How long a proxy in front (the shipped nginx) may give a callback's answer to an
#: identical request [s]: the pages of a class ask within a second of each other; short,
#: so a new version of the app answers for itself soon after a rolling update.
SHARED_S = 10
#: Most proxies SUSPDASH_PROXIES may name (a chain longer than this is a mistake).
MAX_PROXIES = 5


class SettingsError(RuntimeError):
    """An environment variable holds a value the server cannot use."""


@dataclass(frozen=True)
class Settings:
    """What the environment says (names and defaults documented in the README)."""

    url_prefix: str = "/"
    users: dict = field(default_factory=dict, repr=False)
    secret_key: str = field(default="", repr=False)
    #: where the class rooms live: Redis at this URL, else a SQLite file in data_dir
    redis_url: str = field(default="", repr=False)
    data_dir: str = ""
    #: where the page's scripts at Brotli 11 are (suspdash/ui/static.py); "": none
    precompressed_dir: str = ""
    #: how many proxies in front (nginx, an Ingress) add the client's address to
    #: X-Forwarded-For; 0: the peer's address is the client's (a header could be forged)
    proxies: int = 0

    @classmethod
    def from_env(cls, env=None) -> Settings:
        env = os.environ if env is None else env
        prefix = env.get("SUSPDASH_URL_PREFIX", "/").strip() or "/"
        if not prefix.startswith("/") or any(c in prefix for c in "?#\\ "):
            raise SettingsError("SUSPDASH_URL_PREFIX must be a path like /suspdash/, "
                                f"got {prefix!r}")
        prefix = prefix.rstrip("/") + "/"
        users = {}
        if env.get("SUSPDASH_AUTH_USERS"):
            users.update(_parse_users(env["SUSPDASH_AUTH_USERS"].replace(",", "\n"),
                                      "SUSPDASH_AUTH_USERS"))
        if env.get("SUSPDASH_AUTH_FILE"):
            path = Path(env["SUSPDASH_AUTH_FILE"])
            try:
                text = path.read_text(encoding="utf-8")
            except OSError as err:
                raise SettingsError(f"SUSPDASH_AUTH_FILE {str(path)!r} cannot be read: "
                                    f"{err.strerror}") from None
            users.update(_parse_users(text, "SUSPDASH_AUTH_FILE"))
        secret = env.get("SUSPDASH_SECRET_KEY") or secrets.token_hex(32)
        redis_url = env.get("SUSPDASH_REDIS_URL", "").strip()
        if redis_url and not redis_url.startswith(("redis://", "rediss://", "unix://")):
            raise SettingsError("SUSPDASH_REDIS_URL must be a redis://, rediss:// or unix:// "
                                f"URL, got {redis_url[:40]!r}")
        data_dir = env.get("SUSPDASH_DATA_DIR", "").strip()    # "": the temporary directory
        precompressed_dir = env.get("SUSPDASH_PRECOMPRESSED_DIR", "").strip()
        proxies = env.get("SUSPDASH_PROXIES", "0").strip() or "0"
        if not (proxies.isascii() and proxies.isdigit() and int(proxies) <= MAX_PROXIES):
            raise SettingsError(f"SUSPDASH_PROXIES must be a whole number of proxies from 0 "
                                f"to {MAX_PROXIES}, got {proxies[:20]!r}")
        return cls(url_prefix=prefix, users=users, secret_key=secret, redis_url=redis_url,
                   data_dir=data_dir, precompressed_dir=precompressed_dir,
                   proxies=int(proxies))


def _parse_users(text: str, source: str) -> dict:
    """``user:password`` per line (or werkzeug hashes such as ``user:scrypt:…``)."""
    users = {}
    for n, line in enumerate(text.splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        user, sep, secret = line.partition(":")
        if not sep or not user or not secret:
            raise SettingsError(f"{source} line {n}: expected user:password")
        users[user] = secret
    return users


@functools.lru_cache(maxsize=64)
def _check_hash(stored: str, password: str) -> bool:
    """A pure function memoised: scrypt costs ~65 ms and runs on every request."""
    return check_password_hash(stored, password)


def load_users(settings: Settings):
    """An auth function for dash-auth that accepts plain or werkzeug-hashed passwords."""
    table = dict(settings.users)

    def check(username: str, password: str) -> bool:
        stored = table.get(username)
        if stored is None or password is None:
            return False
        if stored.startswith(("scrypt:", "pbkdf2:")):
            return _check_hash(stored, password)
        return hmac.compare_digest(stored.encode(), password.encode())

    return check


# ------------------------------------------------------------------ callback requests

def _kind(value) -> str:
    """The JSON type of a parsed value, for messages."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return "a number"
    if isinstance(value, str):
        return "a string"
    return "an array" if isinstance(value, list) else "an object"


def _deeper_than(value, levels: int) -> bool:
    """Whether arrays/objects nest more than ``levels`` deep in ``value`` (a container);
    containers only, so the recursion stops after ``levels`` + 1 calls."""
    if levels <= 0:
        return True
    for v in (value.values() if type(value) is dict else value):
        if (type(v) is dict or type(v) is list) and _deeper_than(v, levels - 1):
            return True
    return False


def _scan(body, numbers: bool = True) -> str | None:
    """What Python's json accepts but a browser never sends: deep nesting (later code
    would recurse into it), NaN/Infinity, integers beyond a double. None if clean.
    ``numbers=False``: the depth only (orjson has refused the rest already)."""
    if isinstance(body, (list, dict)) and _deeper_than(body, MAX_BODY_DEPTH):
        return f"the body nests arrays/objects deeper than {MAX_BODY_DEPTH} levels"
    stack = [body] if numbers else []
    while stack:   # the depth is bounded now: the values, without recursion
        value = stack.pop()
        if isinstance(value, (list, dict)):
            stack.extend(value.values() if isinstance(value, dict) else value)
        elif isinstance(value, float) and not math.isfinite(value):
            return "NaN and Infinity are not JSON numbers"
        elif isinstance(value, int) and not isinstance(value, bool) and abs(value) > _MAX_INT:
            return "a number is outside the range of a double"
    return None


def _entry_problem(entry, pattern: bool) -> str | None:
    """One entry of inputs/state/outputs: an object with a string "property" and an id
    (an object for a pattern-matching one, then as an array of such entries)."""
    if pattern:
        ok = isinstance(entry, list) and all(
            isinstance(e, dict) and isinstance(e.get("id"), dict)
            and isinstance(e.get("property"), str) for e in entry)
        return None if ok else "must be an array of {\"id\": {...}, \"property\": ...}"
    ok = isinstance(entry, dict) and isinstance(entry.get("id"), str) and \
        isinstance(entry.get("property"), str)
    return None if ok else "must be {\"id\": \"...\", \"property\": \"...\", ...}"


def _list_problem(key: str, items, specs: list) -> str | None:
    """``items`` (the body's inputs, state or outputs) against the registered ``specs``:
    as many entries, each of the registered kind (plain, or pattern-matching)."""
    if not isinstance(items, list):
        return f"'{key}' must be an array of {len(specs)} entries, got {_kind(items)}"
    if len(items) != len(specs):
        return f"'{key}' must hold {len(specs)} entr{'y' if len(specs) == 1 else 'ies'}, " \
            f"got {len(items)}"
    for i, (item, spec) in enumerate(zip(items, specs, strict=True)):
        problem = _entry_problem(item, str(spec["id"]).startswith("{"))
        if problem:
            return f"'{key}'[{i}] {problem}"
    return None


def _output_problem(entry, spec: dict) -> str | None:
    """An entry of outputs: the registered output (Dash's reply is keyed by it); one
    shared with another callback is sent as "property@hash"."""
    if str(spec["id"]).startswith("{"):
        return _entry_problem(entry, True)
    sent = entry.get("property") if isinstance(entry, dict) else None
    if isinstance(sent, str) and entry.get("id") == spec["id"] and \
            sent.split("@", 1)[0] == spec["property"]:
        return None
    return f"must be {{\"id\": \"{spec['id']}\", \"property\": \"{spec['property']}\"}}"


def _outputs_problem(outputs, registered) -> str | None:
    if not isinstance(registered, list):
        problem = _output_problem(outputs, registered.to_dict())
        return problem and f"'outputs' {problem}"
    specs = [o.to_dict() for o in registered]
    problem = _list_problem("outputs", outputs, specs)
    if problem:
        return problem
    for i, (entry, spec) in enumerate(zip(outputs, specs, strict=True)):
        problem = _output_problem(entry, spec)
        if problem:
            return f"'outputs'[{i}] {problem}"
    return None


def callback_body_problem(body, callback_map: dict, numbers: bool = True) -> str | None:
    """Why ``body`` (parsed JSON) is no request for one of the app's callbacks, or None.

    What a guard is for, before Dash reads the body: its depth and numbers, that it is an
    object naming a registered callback, with as many outputs, inputs and states as that
    callback has and ``changedPropIds`` an array of strings. What the entries name and
    hold is Dash's and the callbacks' to judge (a callback answers a bad value with a
    message, an input it has no concern for with 400: :class:`.state.UnknownTrigger`).
    ``numbers=False`` when orjson parsed the body (it refuses NaN, Infinity and numbers
    beyond a double itself).
    """
    problem = _scan(body, numbers)
    if problem:
        return problem
    if not isinstance(body, dict):
        return f"the body must be a JSON object, got {_kind(body)}"
    output = body.get("output")
    if not isinstance(output, str):
        return f"'output' must be a string naming a callback, got {_kind(output)}"
    cb = callback_map.get(output)
    if cb is None:
        return "'output' names no callback of this app"
    problem = None if cb.get("no_output") else _outputs_problem(body.get("outputs"),
                                                                  cb["output"])
    if problem:
        return problem
    for key in ("inputs", "state"):
        specs = cb.get(key, [])
        problem = _list_problem(key, body.get(key, [] if not specs else None), specs)
        if problem:
            return problem
    changed = body.get("changedPropIds", [])
    if not isinstance(changed, list) or not all(isinstance(c, str) for c in changed):
        return "'changedPropIds' must be an array of strings"
    return None


def _gunzip_json(data: bytes):
    """A gzip-compressed JSON body, inflated to at most MAX_BODY_BYTES (a small body must
    not inflate to megabytes), or raise ValueError / RequestEntityTooLarge."""
    from werkzeug.exceptions import RequestEntityTooLarge

    inflater = zlib.decompressobj(zlib.MAX_WBITS | 16)
    try:
        text = inflater.decompress(data, MAX_BODY_BYTES + 1)
    except zlib.error as err:
        raise ValueError(f"the gzip body cannot be inflated ({err})") from None
    if len(text) > MAX_BODY_BYTES:
        raise RequestEntityTooLarge(f"the gzip body inflates to more than {MAX_BODY_BYTES} "
                                    "bytes")
    if not inflater.eof:
        raise ValueError("the gzip body is truncated")
    try:
        return json.loads(text)
    except ValueError:
        raise ValueError("the inflated body is not JSON") from None


def _guard_callbacks(app) -> None:
    """Answer a malformed callback request with 4xx and a short plain-text reason.

    Without this Dash answers most of them with 500 (an AttributeError or KeyError
    on the body), which logs a traceback per request and reads as a server fault.
    """
    from flask import Response, request
    from werkzeug.exceptions import RequestEntityTooLarge

    path = app.config.routes_pathname_prefix + "_dash-update-component"

    def refuse(status: int, reason: str) -> Response:
        return Response(f"callback request refused: {reason}\n", status=status,
                        mimetype="text/plain")

    @app.server.before_request
    def _check_callback_request():
        if request.path != path or request.method != "POST":
            return None
        if not request.is_json:
            return refuse(415, "Content-Type must be application/json")
        body, refusal, strict = _request_body(request, RequestEntityTooLarge)
        if refusal:
            return refuse(*refusal)
        if isinstance(body, dict) and (body.get("streamDownlink") is not None
                                       or body.get("streamCancel") is not None):
            return None   # Dash's stream control messages: Dash answers them (403 here)
        problem = callback_body_problem(body, app.callback_map, numbers=not strict)
        if problem:
            return refuse(400, problem)
        return None

    @app.server.errorhandler(UnknownTrigger)
    def _unknown_trigger(err):
        return refuse(400, str(err))


def _request_body(request, too_large) -> tuple[object, tuple[int, str] | None, bool]:
    """(the parsed JSON body, None, strict), or (None, (status, reason), False) to refuse
    it; ``strict``: orjson parsed it (no NaN, Infinity or number beyond a double)."""
    encoding = request.headers.get("Content-Encoding", "").strip().lower()
    if request.content_length is None and len(request.get_data()) >= MAX_BODY_BYTES:
        # chunked: werkzeug stops reading at the limit and returns what it has; the
        # rest is still unread, so the body is at least too large
        raise too_large(f"the body reaches {MAX_BODY_BYTES} bytes")
    try:
        if encoding in ("", "identity"):
            try:
                return orjson.loads(request.get_data()), None, True
            except orjson.JSONDecodeError:
                pass     # Python's json says why (or accepts what _scan then names)
            body = request.get_json(silent=True)
            if body is None:
                return None, (400, "the body is not JSON (or is null)"), False
            return body, None, False
        if encoding == "gzip":                     # Dash's compressed payloads
            return _gunzip_json(request.get_data()), None, False
        return None, (415, "Content-Encoding must be gzip or none"), False
    except ValueError as err:
        return None, (400, str(err)), False
    except RecursionError:
        return None, (400, "the body nests arrays/objects too deeply"), False


def harden(app, settings: Settings) -> None:
    """Security headers, request size limit, the client's address behind trusted proxies,
    (when users are set) Basic auth and a 4xx answer naming what is wrong for a malformed
    callback request.

    Call after every clientside callback is defined: the CSP lists the hashes
    of Dash's inline scripts.
    """
    server = app.server
    server.config["MAX_CONTENT_LENGTH"] = MAX_BODY_BYTES
    if settings.proxies:
        # the client's address (the class rooms count join attempts by it) from the
        # X-Forwarded-For that this many proxies in front added; werkzeug's middleware
        server.wsgi_app = ProxyFix(server.wsgi_app, x_for=settings.proxies)
    policy = dict(CSP_BASE, **{"script-src": " ".join(["'self'", *app.csp_hashes()])})
    csp = "; ".join(f"{k} {v}" for k, v in policy.items())

    favicon = f"{settings.url_prefix}_favicon.ico"
    callback = f"{settings.url_prefix}_dash-update-component"
    layout = f"{settings.url_prefix}_dash-layout"

    @server.after_request
    def _headers(response):
        # Dash's favicon URL carries its version (?v=): cacheable for good. Uncached, the
        # browser asks for it again at every change of the link (each b/a step).
        if request.path == favicon and request.args.get("v") and response.status_code == 200:
            response.headers["Cache-Control"] = f"public, max-age={YEAR_S}, immutable"
        # A callback's answer depends on its body alone (the state lives in the
        # browser): a proxy may give it to every identical request for a while
        # (nginx's header; nginx does not pass it on)
        if request.path == callback and response.status_code in (200, 204):
            response.headers["X-Accel-Expires"] = str(SHARED_S)
        # the layout is the asking page's language (app.page_layout): no cache may give
        # one link's to another
        if request.path == layout:
            response.vary.add("Referer")
        response.headers.setdefault("Content-Security-Policy", csp)
        response.headers.setdefault("X-Content-Type-Options", "nosniff")
        response.headers.setdefault("X-Frame-Options", "DENY")
        # the page's own requests name it (the layout is drawn in the link's language:
        # app.page_layout); no other site learns an address of this one
        response.headers.setdefault("Referrer-Policy", "same-origin")
        response.headers.setdefault("Cross-Origin-Opener-Policy", "same-origin")
        return response

    if settings.users:
        import dash_auth

        health = f"{settings.url_prefix}health"

        # Answer the health check before dash-auth runs. Its own public_routes would
        # also open Dash's layout and let a callback through whose input claims a
        # public pathname, so it gets none.
        @server.before_request
        def _health_is_public():
            if request.path == health:
                return app.serve_health()
            return None

        dash_auth.BasicAuth(app, auth_func=load_users(settings),
                            secret_key=settings.secret_key)

    # after authentication: a stranger learns nothing about the callbacks' shape
    _guard_callbacks(app)

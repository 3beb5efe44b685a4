"""Production settings from the environment, security headers and optional Basic auth.

Every setting is read once when the app is created; a bad value stops the
server at start-up with a message naming the variable (never a silent default).
"""

from __future__ import annotations

import functools
import hmac
import os
import secrets
from dataclasses import dataclass, field
from pathlib import Path

from werkzeug.security import check_password_hash

__all__ = ["CSP_BASE", "Settings", "SettingsError", "harden", "load_users"]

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
#: Largest request body accepted; a larger one gets 413.
MAX_BODY_BYTES = 256 * 1024


class SettingsError(RuntimeError):
    """An environment variable holds a value the server cannot use."""


@dataclass(frozen=True)
class Settings:
    """What the environment says (names and defaults documented in the README)."""

    url_prefix: str = "/"
    users: dict = field(default_factory=dict, repr=False)
    secret_key: str = field(default="", repr=False)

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
        return cls(url_prefix=prefix, users=users, secret_key=secret)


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


def harden(app, settings: Settings) -> None:
    """Security headers, request size limit and (when users are set) Basic auth.

    Call after every clientside callback is defined: the CSP lists the hashes
    of Dash's inline scripts.
    """
    server = app.server
    server.config["MAX_CONTENT_LENGTH"] = MAX_BODY_BYTES
    policy = dict(CSP_BASE, **{"script-src": " ".join(["'self'", *app.csp_hashes()])})
    csp = "; ".join(f"{k} {v}" for k, v in policy.items())

    @server.after_request
    def _headers(response):
        response.headers.setdefault("Content-Security-Policy", csp)
        response.headers.setdefault("X-Content-Type-Options", "nosniff")
        response.headers.setdefault("X-Frame-Options", "DENY")
        response.headers.setdefault("Referrer-Policy", "no-referrer")
        response.headers.setdefault("Cross-Origin-Opener-Policy", "same-origin")
        return response

    if settings.users:
        import dash_auth
        from flask import request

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

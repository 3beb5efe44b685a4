"""The page's static files go compressed, as the rest of the page does, and the ones the
page loads go at Brotli's highest quality.

``Dash(compress=True)`` hands every response to flask-compress, which compresses a
buffered one (zstd, Brotli or gzip, as the browser accepts) at one level for every
response, a level fast enough for a callback's answer. Flask serves /assets/ with
``send_file``: a stream of the file, which flask-compress leaves uncompressed while
``COMPRESS_STREAMS`` is off, and which it compresses but never closes while it is on.
So streams stay off and :func:`compress_assets` buffers an asset first, with werkzeug's
``Response.make_sequence`` (the file is then closed with the response). The assets are
small enough to hold (the largest, plotly.js's bundle, 1.2 MB); a partial (206) or
conditional (304) answer is left as Flask made it.

Brotli at quality 11 makes the page's scripts 15–20 % smaller than flask-compress's
level (plotly.js's bundle 400 → 328 kB) but takes seconds a file, so those copies are
made once, ahead of serving (:func:`build`; ``python -m suspdash.ui.static DIR``, run
when the image is built), into a folder the app is told of (``SUSPDASH_PRECOMPRESSED_DIR``)
of files named by the SHA-256 of what the app serves (:class:`Precompressed`): a file
that changed is never answered with an old copy, and one without a copy goes through
flask-compress as before.
"""

from __future__ import annotations

import hashlib
import os
import re
import sys
import tempfile
from pathlib import Path

import brotli
from flask import Flask, Response, request

__all__ = ["DEFAULT_DIR", "Precompressed", "accepts_brotli", "build", "compress_assets",
           "page_files"]

#: Where ``python -m suspdash.ui.static`` puts the copies without a DIR: beside app.py.
DEFAULT_DIR = Path(__file__).resolve().parents[2] / ".precompressed"
_COMPONENT_SUITES = "_dash-component-suites/"


class Precompressed:
    """The Brotli copies in ``directory``, read once each and kept (the page's scripts:
    about 0.8 MB); a copy is looked up by the SHA-256 of the bytes it replaces."""

    def __init__(self, directory: Path) -> None:
        self.directory = Path(directory)
        self._held: dict[str, bytes | None] = {}

    @staticmethod
    def name(body: bytes) -> str:
        return hashlib.sha256(body).hexdigest() + ".br"

    def get(self, body: bytes) -> bytes | None:
        """The copy of ``body``, or None when there is none."""
        key = self.name(body)
        if key not in self._held:
            try:
                self._held[key] = (self.directory / key).read_bytes()
            except OSError:
                self._held[key] = None
        return self._held[key]

    def add(self, body: bytes) -> bool:
        """Write the copy of ``body`` unless it exists (atomically: a server reading the
        folder meanwhile sees the whole file or none). True when it was written."""
        target = self.directory / self.name(body)
        if target.exists():
            return False
        self.directory.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=self.directory, suffix=".tmp")
        with os.fdopen(fd, "wb") as f:
            f.write(brotli.compress(body, quality=11))
        os.chmod(tmp, 0o644)        # readable by the server's user (the image builds as root)
        os.replace(tmp, target)
        return True


def accepts_brotli(accept_encoding: str) -> bool:
    """Whether an Accept-Encoding header takes ``br`` (not with q=0)."""
    for part in accept_encoding.split(","):
        coding, *params = (p.strip() for p in part.split(";"))
        if coding.lower() == "br":
            q = next((p[2:] for p in params if p.lower().startswith("q=")), "1")
            try:
                return float(q) > 0
            except ValueError:
                return False
    return False


def _is_asset() -> bool:
    """Whether the request is for a file Flask serves (/assets/)."""
    endpoint = request.endpoint or ""
    return endpoint == "static" or endpoint.endswith(".static")


def _is_static(url_prefix: str) -> bool:
    """An asset, or a file of Dash's own packages."""
    return _is_asset() or request.path.startswith(url_prefix + _COMPONENT_SUITES)


def compress_assets(server: Flask, url_prefix: str = "/",
                    directory: Path | None = None) -> None:
    """Buffer each static file flask-compress is about to see, and answer one that has a
    copy in ``directory`` (if given) with it, to a browser that takes Brotli. Call after
    the Dash app is created: Flask runs ``after_request`` hooks last registered first, so
    these run before flask-compress's (the buffering first)."""
    server.config["COMPRESS_STREAMS"] = False
    copies = Precompressed(directory) if directory is not None else None

    @server.after_request
    def _precompressed(response: Response) -> Response:
        if (copies is None or request.method != "GET" or response.status_code != 200
                or response.is_streamed or "Content-Encoding" in response.headers
                or not _is_static(url_prefix)
                or not accepts_brotli(request.headers.get("Accept-Encoding", ""))):
            return response
        copy = copies.get(response.get_data())
        if copy is None:
            return response
        response.set_data(copy)
        response.headers["Content-Encoding"] = "br"
        vary = response.headers.get("Vary", "")
        if "accept-encoding" not in vary.lower():
            response.headers["Vary"] = f"{vary}, Accept-Encoding" if vary else "Accept-Encoding"
        etag, weak = response.get_etag()
        if etag and not weak:            # a strong validator names its encoding
            response.set_etag(f"{etag}:br")
        return response.make_conditional(request)   # 304 to a browser holding this copy

    @server.after_request
    def _buffer_static_file(response: Response) -> Response:
        if response.status_code == 200 and response.is_streamed and _is_asset():
            response.direct_passthrough = False
            response.make_sequence()
        return response


def page_files(client, url_prefix: str = "/") -> list[str]:
    """The addresses of the static files a page loads: its scripts and style sheets, and
    the chunks dcc loads on demand (its ``async-*.js``)."""
    from dash import dcc

    page = client.get(url_prefix).get_data(as_text=True)
    found = re.findall(r'<script src="([^"]+)"', page) + \
        re.findall(r'<link rel="stylesheet" href="([^"]+)"', page)
    chunks = sorted(p.name for p in Path(dcc.__file__).parent.glob("async-*.js"))
    found += [f"{url_prefix}{_COMPONENT_SUITES}dash/dcc/{name}" for name in chunks]
    return list(dict.fromkeys(found))


def build(client, directory: Path = DEFAULT_DIR, urls: list[str] | None = None) -> dict:
    """Make the copy of each of ``urls`` (default: :func:`page_files`) the app serves
    through ``client`` (a Flask test client), unless it has one. Returns url → whether it
    was written."""
    copies = Precompressed(directory)
    done = {}
    for url in urls if urls is not None else page_files(client):
        with client.get(url, headers={"Accept-Encoding": "identity"}) as served:
            if served.status_code != 200:
                raise RuntimeError(f"{url}: {served.status_code}")
            done[url] = copies.add(served.get_data())
    return done


def main(argv: list[str]) -> int:
    """``python -m suspdash.ui.static [DIR]``: the copies of the app beside this package
    (its class rooms in a temporary directory, removed after)."""
    sys.path.insert(0, str(DEFAULT_DIR.parent))
    from app import create_app
    from suspdash.ui.serving import Settings

    out = Path(argv[0]) if argv else DEFAULT_DIR
    with tempfile.TemporaryDirectory() as data:
        written = build(create_app(Settings(data_dir=data)).server.test_client(), out)
    print(f"{sum(written.values())} of {len(written)} files compressed into {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

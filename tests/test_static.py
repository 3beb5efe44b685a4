"""Every text file under /assets/ goes compressed, as the browser negotiates it
(suspdash/ui/static.py), and its file is closed once served."""

from __future__ import annotations

import gc
import gzip
import warnings

import brotli
import pytest

from app import create_app
from harness.dash_client import decode
from suspdash.ui import plotlyjs
from suspdash.ui.serving import Settings

ASSETS = plotlyjs.ASSETS
TEXT = sorted(p.relative_to(ASSETS).as_posix() for p in ASSETS.rglob("*")
              if p.suffix in (".js", ".css") and p.stat().st_size >= 500)
CHROMIUM = "gzip, deflate, br, zstd"


@pytest.fixture(scope="module")
def client():
    return create_app(Settings()).server.test_client()


def get(client, path: str, **headers):
    response = client.get(path, headers=headers)
    body = response.get_data()
    response.close()
    return response, body


def test_the_assets_are_found():
    assert {"style.css", plotlyjs.BUNDLE_PATH} <= set(TEXT), TEXT


@pytest.mark.parametrize("asset", TEXT)
@pytest.mark.parametrize(("accept", "expected"), [(CHROMIUM, "zstd"), ("gzip, br", "br"),
                                                  ("gzip", "gzip")])
def test_an_asset_goes_compressed(client, asset, accept, expected):
    raw = (ASSETS / asset).read_bytes()
    response, body = get(client, f"/assets/{asset}", **{"Accept-Encoding": accept})
    assert response.status_code == 200
    assert response.headers.get("Content-Encoding") == expected
    assert "Accept-Encoding" in response.headers.get("Vary", "")
    assert int(response.headers["Content-Length"]) == len(body) < len(raw)
    assert decode(body, expected) == raw


def test_brotli_and_gzip_decode_to_the_file(client):
    """What curl -H 'Accept-Encoding: gzip, br' gets (decoded here without the harness)."""
    raw = plotlyjs.BUNDLE.read_bytes()
    _, body = get(client, f"/assets/{plotlyjs.BUNDLE_PATH}", **{"Accept-Encoding": "br"})
    assert brotli.decompress(body) == raw
    _, body = get(client, f"/assets/{plotlyjs.BUNDLE_PATH}", **{"Accept-Encoding": "gzip"})
    assert gzip.decompress(body) == raw


def test_without_accept_encoding_an_asset_goes_as_it_is(client):
    response, body = get(client, "/assets/style.css")
    assert "Content-Encoding" not in response.headers
    assert body == (ASSETS / "style.css").read_bytes()


def test_a_revalidated_asset_is_not_sent_again(client):
    """The browser's cache asks again with the ETag it holds: 304, no body."""
    response, _ = get(client, "/assets/style.css", **{"Accept-Encoding": CHROMIUM})
    etag = response.headers["ETag"]
    again, body = get(client, "/assets/style.css",
                      **{"Accept-Encoding": CHROMIUM, "If-None-Match": etag})
    assert again.status_code == 304 and body == b""


def test_a_served_asset_closes_its_file(client):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", ResourceWarning)
        for asset in TEXT:
            for accept in (CHROMIUM, "identity"):
                get(client, f"/assets/{asset}", **{"Accept-Encoding": accept})
        gc.collect()
    leaks = [str(w.message) for w in caught if issubclass(w.category, ResourceWarning)]
    assert not leaks, leaks


def test_the_versioned_favicon_is_cached_for_good(client):
    """The browser asks for the favicon again at each change of the link (each b/a
    step): the URL Dash writes carries its version, so the answer may be kept."""
    response, body = get(client, "/_favicon.ico?v=1")
    assert response.status_code == 200 and body
    assert response.headers["Cache-Control"] == "public, max-age=31536000, immutable"
    unversioned, _ = get(client, "/_favicon.ico")
    assert "immutable" not in unversioned.headers.get("Cache-Control", "")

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
from suspdash.ui import plotlyjs, static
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


# ----------------------------------------- the page's scripts at Brotli 11, made ahead of serving

@pytest.fixture(scope="module")
def precompressed(tmp_path_factory):
    """An app told of a folder of copies, and the page's files (one of each kind) copied
    into it by :func:`suspdash.ui.static.build` through that app."""
    folder = tmp_path_factory.mktemp("precompressed")
    client = create_app(Settings(precompressed_dir=str(folder))).server.test_client()
    files = static.page_files(client)
    # an asset (a vendored one: plotly.js's bundle takes seconds at quality 11)
    chosen = [next(u for u in files if "/vendor/regenerator-runtime.js" in u),
              next(u for u in files if "/dash_renderer." in u),              # Dash's
              next(u for u in files if u.endswith("/async-graph.js")),       # dcc's chunk
              next(u for u in files if "/style.css" in u)]
    assert static.build(client, folder, chosen) == dict.fromkeys(chosen, True)
    assert static.build(client, folder, chosen) == dict.fromkeys(chosen, False)  # kept
    return client, chosen, folder


def test_the_page_files_are_its_scripts_style_and_dccs_chunks(client):
    files = static.page_files(client)
    page = client.get("/").get_data(as_text=True)
    assert all(u in page for u in files if "/async-" not in u)
    assert any(plotlyjs.BUNDLE_PATH in u for u in files)
    assert any(u.endswith("/async-slider.js") for u in files)


def test_a_copied_file_goes_at_brotli_11_and_decodes_to_the_file(precompressed, client):
    """``client``: the app told of no copies, as flask-compress answers."""
    copied, chosen, _ = precompressed
    for url in chosen:
        _, plain = get(copied, url, **{"Accept-Encoding": "identity"})
        _, usual = get(client, url, **{"Accept-Encoding": "br"})
        served, body = get(copied, url, **{"Accept-Encoding": CHROMIUM})
        assert served.status_code == 200 and served.headers["Content-Encoding"] == "br", url
        assert "accept-encoding" in served.headers["Vary"].lower(), url
        assert brotli.decompress(body) == plain, url
        assert len(body) < len(usual), (url, len(body), len(usual))   # smaller than usual


def test_without_brotli_a_copied_file_goes_as_the_browser_asks(precompressed):
    client, chosen, _ = precompressed
    _, plain = get(client, chosen[0], **{"Accept-Encoding": "identity"})
    for accept, expected in (("gzip", "gzip"), ("br;q=0, gzip", "gzip"), ("identity", None)):
        served, body = get(client, chosen[0], **{"Accept-Encoding": accept})
        assert served.headers.get("Content-Encoding") == expected, accept
        assert decode(body, expected) == plain, accept


def test_a_copy_is_revalidated_by_its_own_etag(precompressed):
    client, chosen, _ = precompressed
    first, _ = get(client, chosen[0], **{"Accept-Encoding": "br"})
    etag = first.headers["ETag"]
    assert etag.endswith(':br"'), etag
    again, body = get(client, chosen[0], **{"Accept-Encoding": "br", "If-None-Match": etag})
    assert again.status_code == 304 and body == b""


def test_a_file_without_its_copy_goes_compressed_as_before(precompressed):
    """A file that changed has another hash, so no copy: flask-compress answers it."""
    client, chosen, folder = precompressed
    style = next(u for u in static.page_files(client) if "classroom.css" in u)
    assert style not in chosen
    served, body = get(client, style, **{"Accept-Encoding": CHROMIUM})
    assert served.headers["Content-Encoding"] == "zstd"
    plain = decode(body, "zstd")
    assert not (folder / static.Precompressed.name(plain)).exists()


@pytest.mark.parametrize(("header", "takes"), [
    ("br", True), ("gzip, deflate, br, zstd", True), ("BR;q=0.5", True), ("br;q=0", False),
    ("gzip", False), ("", False), ("brotli", False), ("br;q=x", False)])
def test_accepts_brotli(header, takes):
    assert static.accepts_brotli(header) is takes


def test_the_page_carries_no_second_copy_of_the_layout(client):
    """The layout comes once, by its own request: the page's Dash configuration holds no
    copy of it for the browser to check the callbacks against (the browser checks them
    against the layout it is sent)."""
    import json
    import re

    page = client.get("/").get_data(as_text=True)
    config = json.loads(re.search(r'<script id="_dash-config" type="application/json">'
                                  r'(.*?)</script>', page, re.S).group(1))
    assert "validation_layout" not in config
    assert len(page.encode()) < 16_000          # the layout alone is about 65 kB
    assert len(client.get("/_dash-layout").data) > 40_000

"""The plotly.js of the page and of the HTML report: a partial bundle, vendored.

``assets/vendor/plotly-basic.min.js`` is npm's ``plotly.js-basic-dist-min`` at the
plotly.js version plotly.py ships (its header names it; tests/test_plotlyjs.py checks it
against ``plotly.offline.get_plotlyjs_version()`` and that every trace type the app draws
is registered in it): the trace types scatter, bar and pie, 1.2 MB instead of the full
bundle's 4.8 MB. The page loads it as a script before Dash's own (``external_scripts``),
so dcc.Graph finds ``window.Plotly`` defined and never fetches plotly.py's full bundle
(it does only when ``window.Plotly`` is undefined, and Dash's ``eager_loading`` stays
off). The folder is left out of Dash's automatic inclusion of assets
(``assets_path_ignore``) and served as any asset.

``assets/vendor/plotly-locale-ja.js`` is plotly.js's own Japanese (``dist/`` of npm's
``plotly.js`` at the same version), loaded after the bundle, which it registers with: a
graph whose config says ``locale: "ja"`` names its toolbar's buttons in Japanese.
"""

from __future__ import annotations

import functools
import re
from pathlib import Path

__all__ = ["ASSETS_PATH_IGNORE", "BUNDLE", "LOCALES", "locale_source", "script", "scripts",
           "source", "version"]

#: The app's assets folder (beside app.py) and the bundle in it.
ASSETS = Path(__file__).resolve().parents[2] / "assets"
BUNDLE_PATH = "vendor/plotly-basic.min.js"
BUNDLE = ASSETS / BUNDLE_PATH
#: plotly.js's locales of the page's languages but English (its own), by language.
LOCALES = {"ja": "vendor/plotly-locale-ja.js"}
#: Dash's ``assets_path_ignore``: the vendor folder is loaded as a script of its own.
ASSETS_PATH_IGNORE = ["^vendor$"]


@functools.lru_cache(maxsize=1)
def source() -> str:
    """The bundle's text (inlined into the report)."""
    return BUNDLE.read_text(encoding="utf-8")


@functools.lru_cache(maxsize=1)
def version() -> str:
    """The plotly.js version its licence header states, e.g. "4.1.1"."""
    with BUNDLE.open(encoding="utf-8") as f:
        head = f.read(200)
    found = re.search(r"plotly\.js \(basic - minified\) v(\d+\.\d+\.\d+)", head)
    if not found:
        raise RuntimeError(f"{BUNDLE} does not start with plotly.js's basic bundle header")
    return found.group(1)


@functools.lru_cache(maxsize=4)
def locale_source(lang: str) -> str:
    """The text of plotly.js's locale ``lang`` (inlined into a report), "" for English."""
    return (ASSETS / LOCALES[lang]).read_text(encoding="utf-8") if lang in LOCALES else ""


def script(url_prefix: str, path: str = BUNDLE_PATH) -> dict:
    """The ``external_scripts`` entry of the bundle (or of another file of the folder) for
    an app served under ``url_prefix`` (e.g. "/" or "/suspdash/"); the version in the
    query makes a new bundle a new address for the browser's cache."""
    return {"src": f"{url_prefix}assets/{path}?v={version()}"}


def scripts(url_prefix: str) -> list[dict]:
    """The bundle, then its locales (each registers itself with the bundle)."""
    return [script(url_prefix), *(script(url_prefix, path) for path in LOCALES.values())]

"""SHIM over dash 4.5.2: the page loads regenerator-runtime instead of Dash's polyfill.

The condition: Dash's renderer scripts begin with ``deps/polyfill@7.12.1.min.js``
(@babel/polyfill: core-js 2 and regenerator-runtime, 99 kB, 37 kB on the wire). Every
browser React 18 runs in has what core-js 2 adds, yet the polyfill re-checks and wraps
built-ins on each page load (it replaces ``String.prototype.trim``, which plotly.js
calls for every label it measures). What dash-renderer and dcc of this version need from
it is the global ``regeneratorRuntime`` their compiled async functions call.

The fix: :func:`page_scripts` puts ``assets/vendor/regenerator-runtime.js``
(npm's ``regenerator-runtime@0.13.11``, the runtime @babel/polyfill 7.12 bundles; MIT)
in the polyfill's place, before React and Dash's renderer.

Saves, per page load in headless Chromium on a 2-core machine (a CPU profile of the
page's main thread, warm HTTP cache): the polyfill's 260 ms of script of 2.2 s, and
28 kB of the first load on the wire (its 37 kB less the runtime's 8 kB).
tests/test_shims.py pins the Dash version and fails when Dash's scripts no longer start
with this polyfill or its code no longer calls ``regeneratorRuntime`` (then remove this
module).
"""

from __future__ import annotations

import re

__all__ = ["POLYFILL", "RUNTIME_PATH", "page_scripts", "runtime_script"]

#: Dash's polyfill in the scripts Dash hands ``Dash.interpolate_index``.
POLYFILL = re.compile(r'<script src="[^"]*_dash-component-suites/dash/deps/'
                      r'polyfill@7\.[^"]*\.min\.js"></script>')
#: The runtime, in the app's assets folder (left out of Dash's automatic inclusion).
RUNTIME_PATH = "vendor/regenerator-runtime.js"
RUNTIME_VERSION = "0.13.11"


def runtime_script(url_prefix: str) -> str:
    return (f'<script src="{url_prefix}assets/{RUNTIME_PATH}?v={RUNTIME_VERSION}">'
            "</script>")


def page_scripts(scripts: str, url_prefix: str) -> str:
    """Dash's script tags with its polyfill replaced by the runtime. Raises RuntimeError
    when the scripts hold no such polyfill (Dash changed: see the module's docstring)."""
    tag = runtime_script(url_prefix)
    out, found = POLYFILL.subn(lambda _: tag, scripts, count=1)
    if not found:
        raise RuntimeError("Dash's scripts hold no deps/polyfill@7: "
                           "suspdash/ui/polyfill.py is written for dash 4.5.2")
    return out

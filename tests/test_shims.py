"""The shims over libraries (assets/shims/) pinned to the library versions they were
written and measured for.

Each shim works around a library's behaviour at one version and says so in its header,
with what it saves (bench/shims.py) or fixes. After an upgrade of one of these libraries:
re-measure with ``bench/shims.py``, run tests/test_browser_shims.py (does the library
still need the shim?), then update the shim's header and its pin here, or remove it.
"""

from __future__ import annotations

import re
from importlib import metadata
from pathlib import Path

import pytest
from dash import dcc
from plotly.offline import get_plotlyjs_version

from suspdash.ui import polyfill

SHIMS = Path(__file__).resolve().parents[1] / "assets" / "shims"

#: The versions each shim was written and measured for (dash ships dash-renderer and dcc).
PINNED = {
    "decode_once.js": {"plotly.js": "4.1.1", "dash": "4.5.2"},
    "a11y.js": {"dash": "4.5.2", "dcc": "4.5.5"},
}


def installed() -> dict[str, str]:
    return {"dash": metadata.version("dash"), "dcc": dcc.__version__,
            "plotly.js": get_plotlyjs_version()}


def test_every_shim_is_pinned():
    assert sorted(p.name for p in SHIMS.iterdir()) == sorted(PINNED), \
        "each file of assets/shims/ needs its pinned versions here"


@pytest.mark.parametrize("shim", sorted(PINNED))
def test_the_libraries_are_those_the_shim_was_measured_for(shim):
    now = installed()
    moved = {lib: f"{pinned} → {now[lib]}" for lib, pinned in PINNED[shim].items()
             if now[lib] != pinned}
    assert not moved, (
        f"assets/shims/{shim} was written and measured for other versions ({moved}): "
        "re-measure it (bench/shims.py), check that the library still needs it "
        "(tests/test_browser_shims.py), then update its header and PINNED, or remove it")


# ------------------------------------------- suspdash/ui/polyfill.py: Dash's polyfill left out

POLYFILL_PINNED = {"dash": "4.5.2"}


def test_dash_is_the_version_the_polyfill_shim_was_written_for():
    assert metadata.version("dash") == POLYFILL_PINNED["dash"], (
        "suspdash/ui/polyfill.py was written for dash "
        f"{POLYFILL_PINNED['dash']}: check that Dash still loads @babel/polyfill and "
        "that its code still calls regeneratorRuntime, then update it and this pin, or "
        "remove it")


def test_a_plain_dash_page_still_loads_the_polyfill_the_shim_replaces():
    from dash import Dash

    plain = Dash(__name__, serve_locally=True)
    plain.layout = dcc.Store(id="x")
    page = plain.server.test_client().get("/").get_data(as_text=True)
    assert len(polyfill.POLYFILL.findall(page)) == 1, \
        "Dash no longer loads deps/polyfill@7: remove suspdash/ui/polyfill.py"


def test_dashs_code_still_calls_regenerator_runtime():
    """What the page still needs of the polyfill: the runtime of Dash's compiled async
    functions (when no script of Dash calls it, the runtime can go too)."""
    import dash

    root = Path(dash.__file__).parent
    calling = [p.relative_to(root).as_posix() for p in (
        root / "dash-renderer" / "build" / "dash_renderer.min.js",
        root / "dcc" / "dash_core_components.js")
        if "regeneratorRuntime" in p.read_text(encoding="utf-8")]
    assert calling, "Dash's code no longer calls regeneratorRuntime: load no runtime"


def test_the_page_loads_the_runtime_in_the_polyfills_place():
    from app import create_app
    from suspdash.ui.serving import Settings

    client = create_app(Settings()).server.test_client()
    page = client.get("/").get_data(as_text=True)
    assert not polyfill.POLYFILL.search(page)
    srcs = re.findall(r'<script src="([^"]+)"', page)
    runtime = [i for i, s in enumerate(srcs) if polyfill.RUNTIME_PATH in s]
    react = [i for i, s in enumerate(srcs) if "/deps/react@" in s]
    assert len(runtime) == 1 and react and runtime[0] < react[0], srcs
    with client.get(srcs[runtime[0]]) as served:
        assert served.status_code == 200
        assert "regeneratorRuntime = runtime" in served.get_data(as_text=True)


def test_a_page_without_dashs_polyfill_is_refused_loudly():
    with pytest.raises(RuntimeError, match="deps/polyfill@7"):
        polyfill.page_scripts('<script src="/other.js"></script>', "/")

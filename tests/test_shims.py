"""The shims over libraries (assets/shims/) pinned to the library versions they were
written and measured for.

Each shim works around a library's behaviour at one version and says so in its header,
with what it saves (bench/shims.py) or fixes. After an upgrade of one of these libraries:
re-measure with ``bench/shims.py``, run tests/test_browser_shims.py (does the library
still need the shim?), then update the shim's header and its pin here, or remove it.
"""

from __future__ import annotations

from importlib import metadata
from pathlib import Path

import pytest
from dash import dcc
from plotly.offline import get_plotlyjs_version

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

"""Debian's headless Chromium through Playwright: its path, its flags, what a page logs.

Chromium is never downloaded (no ``playwright install``): the browser is Debian's
``chromium`` package at /usr/bin/chromium. Playwright is imported by :func:`launch` only.
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
import time
from dataclasses import dataclass, field

from suspdash.ui import ids

from . import HarnessError

#: Debian's browser; CHROMIUM in the environment points elsewhere (as for
#: scripts/system-packages.sh, which installs it for `make test`).
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
#: The flags it runs with here (as root, in a container, without a GPU or the network).
ARGS = ("--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu",
        "--disable-background-networking", "--disable-component-update", "--disable-sync",
        "--no-first-run", "--disable-quic")
VIEWPORT = {"width": 1280, "height": 720}
#: The live tab's graphs.
GRAPHS = (ids.GRAPH_LOCUS, ids.GRAPH_KAPPA, ids.GRAPH_ACCEL)
#: The element holding the live readouts: the app's tables, or the element with the id
#: "readouts" (bench/floor_app.py's mark, a baseline revision's tables).
READOUTS = f"#{ids.READOUT_TABLES}, #readouts"


class ChromiumMissing(HarnessError):
    """Debian's Chromium is not installed."""


class RenderTimeout(HarnessError):
    """The page never drew its graphs and readouts."""


def missing() -> str | None:
    """Why Chromium cannot run here, or None."""
    if os.access(CHROMIUM, os.X_OK):
        return None
    return (f"Debian's Chromium is missing at {CHROMIUM} (`make test` installs it as root "
            "on Debian: scripts/system-packages.sh); never `playwright install` here")


def ready() -> bool:
    """Whether a benchmark can drive Chromium here; if not, it says why on stderr."""
    why = missing()
    if why:
        print(why, file=sys.stderr)
    return why is None


def version() -> str:
    """``chromium --version``, or "unknown"."""
    try:
        out = subprocess.run([CHROMIUM, "--version"], capture_output=True, text=True,
                             timeout=30, check=False).stdout
    except (OSError, subprocess.TimeoutExpired):
        return "unknown"
    return out.strip() or "unknown"


#: The test suite's pages of one origin share one renderer process (Chromium's own
#: process model switch): a page opened beside a live one of its site starts in that
#: process, whose scripts are compiled already, instead of a new one (half a page load's
#: time here). What a page runs and draws is the same.
SHARED_PROCESS = ("--process-per-site",)


@contextlib.contextmanager
def launch(extra_args: tuple = (), **options):
    """A headless Chromium (Playwright's ``Browser``) with :data:`ARGS` and ``extra_args``,
    closed with the ``with`` block.

    Raises :class:`ChromiumMissing` without it."""
    why = missing()
    if why:
        raise ChromiumMissing(why)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=[*ARGS, *extra_args],
                                     headless=True, **options)
        try:
            yield browser
        finally:
            browser.close()


@dataclass
class ConsoleLog:
    """Console messages of ``levels``, uncaught page errors, HTTP errors and failed
    requests seen by one page (see :func:`record`)."""

    levels: tuple = ("error", "warning")
    problems: list[str] = field(default_factory=list)
    callbacks: list[int] = field(default_factory=list)   # HTTP status of each callback

    def on_console(self, msg) -> None:
        if msg.type in self.levels:
            self.problems.append(f"console.{msg.type}: {msg.text} ({msg.location})")

    def on_page_error(self, err) -> None:
        self.problems.append(f"page error: {err}")

    def on_response(self, response) -> None:
        if "/_dash-update-component" in response.url:
            self.callbacks.append(response.status)
        if response.status >= 400:
            self.problems.append(f"HTTP {response.status}: {response.request.method} "
                                 f"{response.url}")

    def on_request_failed(self, request) -> None:
        self.problems.append(f"request failed: {request.method} {request.url} "
                             f"({request.failure})")


def record(page, levels: tuple = ("error", "warning")) -> ConsoleLog:
    """Start recording what ``page`` logs; the returned log fills as the page runs."""
    log = ConsoleLog(levels)
    page.on("console", log.on_console)
    page.on("pageerror", log.on_page_error)
    page.on("response", log.on_response)
    page.on("requestfailed", log.on_request_failed)
    return log


# Every graph holds more than ``minPoints - 1`` points in a trace (decoded, in _fullData)
# and the readouts have text.
_READY_JS = """
([graphs, minPoints, readouts]) => {
  const ok = graphs.every((id) => {
    const gd = document.querySelector('#' + id + ' .js-plotly-plot');
    return gd && gd._fullData && gd._fullData.some((t) => (t._length || 0) >= minPoints);
  });
  const ro = document.querySelector(readouts);
  return ok && !!ro && ro.textContent.trim().length > 0;
}
"""

# What is there (for the message when the page never gets ready).
_STATE_JS = """
([graphs, readouts]) => graphs.map((id) => {
  const gd = document.querySelector('#' + id + ' .js-plotly-plot');
  if (!gd) return id + ': no plot';
  return id + ': ' + (gd._fullData ? gd._fullData.map((t) => t._length || 0).join('/') : '-');
}).concat(['readouts: ' + ((document.querySelector(readouts) || {}).textContent || '')
           .trim().length + ' characters', 'Plotly: ' + typeof window.Plotly])
"""


def wait_for_graphs(page, graphs=GRAPHS, timeout: float = 30.0, min_points: int = 1,
                    problems: list[str] = (), poll: float = 0.05) -> None:
    """Until every one of ``graphs`` plots a trace of ``min_points`` points and the readouts
    are filled, polled from here (a CSP without 'unsafe-eval' blocks string functions in
    ``page.wait_for_function``). :class:`RenderTimeout` after ``timeout`` seconds, naming
    what is drawn and the first ``problems`` (what the page logged); polled every ``poll``
    seconds."""
    deadline = time.monotonic() + timeout
    while not page.evaluate(_READY_JS, [list(graphs), min_points, READOUTS]):
        if time.monotonic() > deadline:
            state = page.evaluate(_STATE_JS, [list(graphs), READOUTS])
            raise RenderTimeout(f"the page never rendered its graphs and readouts within "
                                f"{timeout:g} s: {', '.join(state)}; "
                                + ("; ".join(problems[:10]) or "no console error"))
        time.sleep(poll)

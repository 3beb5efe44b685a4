"""Produce docs/screenshot.png: the dashboard at Table 4-1's defaults, full page, 1280×720.

The app (``app.server``) is served by werkzeug on 127.0.0.1 (a free port) in a thread;
Debian's headless Chromium (/usr/bin/chromium, through Playwright; never
``playwright install``) opens ``/?zeta=0.3&m=300&fn=1&ba=1e5&fin=2&Z=29.42``, waits until
the three graphs have data and the readouts are filled, lets the plots settle and saves a
full-page screenshot. The exit status is 1 if the page logs a console error or an uncaught
exception, a request fails, or it never renders (nothing is written then); 0 otherwise.

Run::

    cd /work/main && .venv/bin/python scripts/screenshot.py
"""

from __future__ import annotations

import sys
import threading
import time
from pathlib import Path

from werkzeug.serving import WSGIRequestHandler, make_server

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

OUT = ROOT / "docs" / "screenshot.png"
QUERY = "/?zeta=0.3&m=300&fn=1&ba=1e5&fin=2&Z=29.42"
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run", "--disable-quic"]
VIEWPORT = {"width": 1280, "height": 720}
GRAPHS = ("graph-locus", "graph-kappa", "graph-accel")
RENDER_TIMEOUT_S = 30.0

# All three graphs hold data (decoded, in _fullData) and the readouts have text.
READY_JS = """
(graphs) => {
  const ok = graphs.every((id) => {
    const gd = document.querySelector('#' + id + ' .js-plotly-plot');
    return gd && gd._fullData && gd._fullData.some((t) => (t._length || 0) > 1);
  });
  const ro = document.getElementById('readouts');
  return ok && !!ro && ro.textContent.trim().length > 0;
}
"""

# Fonts loaded and two frames drawn after the last change.
SETTLE_JS = """
() => document.fonts.ready.then(() => new Promise((r) =>
  requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 100)))))
"""

STATE_JS = """
(graphs) => graphs.map((id) => {
  const gd = document.querySelector('#' + id + ' .js-plotly-plot');
  if (!gd) return id + ': no plot';
  return id + ': ' + (gd._fullData ? gd._fullData.map((t) => t._length || 0).join('/') : '-');
}).join(', ') + '; readouts: '
  + ((document.getElementById('readouts') || {}).textContent || '').trim().length + ' characters'
"""


class _QuietHandler(WSGIRequestHandler):
    def log_request(self, code="-", size="-"):
        pass


def main() -> int:
    from playwright.sync_api import sync_playwright

    from app import app

    if not Path(CHROMIUM).exists():
        print(f"Debian's Chromium is missing at {CHROMIUM} (apt-get install chromium)",
              file=sys.stderr)
        return 1
    server = make_server("127.0.0.1", 0, app.server, threaded=True,
                         request_handler=_QuietHandler)
    thread = threading.Thread(target=server.serve_forever, name="screenshot-server",
                              daemon=True)
    thread.start()
    base = f"http://127.0.0.1:{server.server_port}"
    errors: list[str] = []
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS,
                                         headless=True)
            try:
                page = browser.new_page(viewport=VIEWPORT)
                page.on("console", lambda m: errors.append(f"console.error: {m.text}")
                        if m.type == "error" else None)
                page.on("pageerror", lambda e: errors.append(f"page error: {e}"))
                page.on("requestfailed", lambda r: errors.append(
                    f"request failed: {r.method} {r.url} ({r.failure})"))
                page.on("response", lambda r: errors.append(
                    f"HTTP {r.status}: {r.request.method} {r.url}") if r.status >= 400 else None)
                page.goto(base + QUERY)
                deadline = time.monotonic() + RENDER_TIMEOUT_S
                while not page.evaluate(READY_JS, list(GRAPHS)):
                    if time.monotonic() > deadline:
                        state = page.evaluate(STATE_JS, list(GRAPHS))
                        print(f"the page never rendered within {RENDER_TIMEOUT_S:g} s ({state})"
                              "; no screenshot written", file=sys.stderr)
                        for e in errors:
                            print("  " + e, file=sys.stderr)
                        return 1
                    time.sleep(0.05)
                page.wait_for_load_state("networkidle")
                page.mouse.move(0, 0)
                page.evaluate(SETTLE_JS)
                if errors:
                    print("the page logged errors; no screenshot written:", file=sys.stderr)
                    for e in errors:
                        print("  " + e, file=sys.stderr)
                    return 1
                OUT.parent.mkdir(parents=True, exist_ok=True)
                page.screenshot(path=str(OUT), full_page=True, animations="disabled",
                                caret="hide")
                size = page.evaluate("() => [document.documentElement.scrollWidth, "
                                     "document.documentElement.scrollHeight]")
            finally:
                browser.close()
    finally:
        server.shutdown()
        thread.join(timeout=10)
        server.server_close()
    print(f"wrote {OUT.relative_to(ROOT)}: {size[0]}×{size[1]} CSS px, "
          f"{OUT.stat().st_size} bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main())

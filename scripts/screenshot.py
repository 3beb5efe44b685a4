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
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from suspdash.testing import chromium  # noqa: E402  (the checkout's harness)
from suspdash.testing.server import serve_in_thread  # noqa: E402

OUT = ROOT / "docs" / "screenshot.png"
QUERY = "/?zeta=0.3&m=300&fn=1&ba=1e5&fin=2&Z=29.42"
RENDER_TIMEOUT_S = 30.0

# Fonts loaded and two frames drawn after the last change.
SETTLE_JS = """
() => document.fonts.ready.then(() => new Promise((r) =>
  requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 100)))))
"""


def main() -> int:
    from app import app

    if chromium.missing():
        print(chromium.missing(), file=sys.stderr)
        return 1
    with serve_in_thread(app.server, name="screenshot-server") as base, \
            chromium.launch() as browser:
        page = browser.new_page(viewport=chromium.VIEWPORT)
        errors = chromium.record(page, levels=("error",)).problems
        page.goto(base + QUERY)
        try:   # all three graphs hold data and the readouts have text
            chromium.wait_for_graphs(page, timeout=RENDER_TIMEOUT_S, min_points=2,
                                     problems=errors)
        except chromium.RenderTimeout as err:
            print(f"{err}; no screenshot written", file=sys.stderr)
            return 1
        page.wait_for_load_state("networkidle")
        page.mouse.move(0, 0)
        page.evaluate(SETTLE_JS)
        if errors:
            print("the page logged errors; no screenshot written:", file=sys.stderr)
            for e in errors:
                print("  " + e, file=sys.stderr)
            return 1
        OUT.parent.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(OUT), full_page=True, animations="disabled", caret="hide")
        size = page.evaluate("() => [document.documentElement.scrollWidth, "
                             "document.documentElement.scrollHeight]")
    print(f"wrote {OUT.relative_to(ROOT)}: {size[0]}×{size[1]} CSS px, "
          f"{OUT.stat().st_size} bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main())

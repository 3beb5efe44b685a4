"""Benchmark: a visit to the Equations tab, in headless Chromium, beside a baseline revision.

The production server (``harness.server.Gunicorn``, the image's command, 2 workers × 4
threads) of this checkout and, with ``--baseline REV``, of REV checked out (``git
archive``), each started the same way. For --rounds rounds, interleaved (the order
alternates from round to round), a page of each server opens the Live tab and waits until
its plots are drawn; then the Equations tab is clicked and timed until its equations are
drawn (``#equations math``, or MathJax's ``mjx-container`` on a revision that typeset
them) and the page has received nothing for 0.5 s. Printed per server, as medians:
Chromium's CPU time for the visit (every Chromium process, from /proc), the time from the
click to the first equation drawn, and the bytes on the wire; then the ratio baseline ÷
current (> 1: the current code is cheaper).

Run from the checkout (the directory holding app.py)::

    .venv/bin/python bench/equations.py --baseline 3146913
"""

from __future__ import annotations

import argparse
import contextlib
import glob
import os
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from harness import chromium
from harness.report import machine
from harness.revision import baseline_argument, side_by_side

DRAWN_JS = "() => !!document.querySelector('#equations math, #equations mjx-container')"


def chromium_cpu() -> float:
    """CPU time of every Chromium process [s]."""
    total = 0
    for stat in glob.glob("/proc/[0-9]*/stat"):
        try:
            text = Path(stat).read_text()
        except OSError:
            continue
        if "chrom" in text[text.find("(") + 1:text.rfind(")")]:
            total += sum(int(x) for x in text[text.rfind(")") + 2:].split()[11:15])
    return total / os.sysconf("SC_CLK_TCK")


def visit(browser, base: str) -> tuple[float, float, float]:
    """(Chromium CPU [s] until the page is quiet, click → first equation drawn [s],
    bytes on the wire [kB]) of one Equations tab visit."""
    page = browser.new_page(viewport=chromium.VIEWPORT)
    cdp = page.context.new_cdp_session(page)
    cdp.send("Network.enable")
    sizes, last = [], [time.monotonic()]

    def finished(event):
        sizes.append(event["encodedDataLength"])
        last[0] = time.monotonic()
    cdp.on("Network.loadingFinished", finished)
    try:
        page.goto(base + "/")
        chromium.wait_for_graphs(page)
        page.wait_for_timeout(1000)          # the b/a family asked for and come
        sizes.clear()
        cpu0, t0 = chromium_cpu(), time.monotonic()
        page.click("#tab-equations")
        while not page.evaluate(DRAWN_JS):
            page.wait_for_timeout(10)
        drawn = time.monotonic() - t0
        while time.monotonic() - last[0] < 0.5:
            page.wait_for_timeout(50)
        return chromium_cpu() - cpu0, drawn, sum(sizes) / 1000
    finally:
        page.close()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    ap.add_argument("--baseline", metavar="REV", default=None,
                    help="a git revision to measure beside this checkout")
    ap.add_argument("--rounds", type=int, default=5, help="interleaved rounds (5)")
    args = ap.parse_args(argv)
    baseline_argument(ap, args.baseline)
    print(f"machine: {machine()}")
    with contextlib.ExitStack() as stack, chromium.launch() as browser:
        servers = side_by_side(stack, args.baseline, "equations")
        runs: dict[str, list[tuple[float, float, float]]] = {name: [] for name, _ in servers}
        for _, server in servers:                           # warm: imports, first compile
            visit(browser, f"http://127.0.0.1:{server.port}")
        for r in range(args.rounds):
            for name, server in (servers if r % 2 == 0 else servers[::-1]):
                runs[name].append(visit(browser, f"http://127.0.0.1:{server.port}"))
    medians = {}
    for name, samples in runs.items():
        cpu, wall, kb = (statistics.median(s[i] for s in samples) for i in range(3))
        medians[name] = (cpu, wall, kb)
        print(f"{name}: Equations tab visit, medians of {len(samples)}: Chromium CPU "
              f"{cpu:.2f} s, click → first equation {wall:.2f} s, {kb:.1f} kB on the wire")
    if len(medians) == 2:
        (_, now), (name, then) = medians.items()
        print(f"ratio {name} ÷ current: CPU {then[0] / now[0]:.2f}×, first equation "
              f"{then[1] / now[1]:.2f}×, bytes {then[2] / max(now[2], 0.1):.1f}×")
    return 0


if __name__ == "__main__":
    sys.exit(main())

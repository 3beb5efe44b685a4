"""Benchmark: the paper tab opened in a real browser, as a user clicks it.

Its fourteen figures come from the server and plotly.js draws them in the page: the
click is answered when they are drawn, and while they are drawn the page answers no
tap or scroll for as long as the main thread's task runs. This prints, per revision,
the median over --repeats clicks of

- the time from the click to the first figure drawn and to every figure drawn [ms];
- the longest main-thread task while they are drawn, and the blocking time (each task's
  time over 50 ms, summed, as Lighthouse's TBT counts it) [ms].

Each click is on a fresh page, opened at the Table 4-1 link and at rest. With
``--baseline REV`` the same is measured on REV's app, page by page in turn (one
interleaved run); ``--cpu-throttle N`` slows the pages' CPU N times (CDP, as
Lighthouse's mobile run does with 4).

Run from the checkout: ``.venv/bin/python bench/tabs.py [--baseline REV] [--cpu-throttle 4]``.
"""

from __future__ import annotations

import argparse
import contextlib
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))   # this checkout's harness
sys.path.insert(0, str(Path(__file__).resolve().parent))       # bench/latency.py

from latency import SETTLE_JS, add_cpu_throttle, new_page

from harness import HarnessError, chromium, revision
from harness.server import exit_on_signals

#: Every paper figure drawn: its graph holds data (the empty panels the tab mounts
#: first hold none).
DRAWN_JS = """
() => { const gds = document.querySelectorAll('.paper .js-plotly-plot');
  return gds.length === 14 && Array.from(gds).every((gd) => gd._fullData
    && gd._fullData.some((t) => (t._length || 0) > 0)); }
"""

# Long tasks and each figure's first draw with data, from the click on.
ARM_JS = """
() => {
  const rec = window.__tab = {t0: performance.now(), long: [], drawn: {}};
  new PerformanceObserver((list) => list.getEntries().forEach(
    (e) => rec.long.push([e.startTime, e.duration]))).observe({type: 'longtask'});
  const hook = () => document.querySelectorAll('.paper .js-plotly-plot').forEach((gd) => {
    if (gd.__benchHooked || !gd.on) return;
    gd.__benchHooked = true;
    const key = gd.closest('[id]').id;     // the dcc.Graph's id (plotly's div has none)
    gd.on('plotly_afterplot', () => {
      if (!(key in rec.drawn) && gd._fullData.some((t) => (t._length || 0) > 0))
        rec.drawn[key] = performance.now();
    });
  });
  new MutationObserver(hook).observe(document.body, {childList: true, subtree: true});
  hook();
  return true;
}
"""

READ_JS = "() => window.__tab"


def open_paper(browser, base: str, throttle: float) -> dict:
    """One click on the paper tab of a page at rest: times from the click [ms]."""
    page = new_page(browser, throttle)
    try:
        page.goto(base + "/?zeta=0.3&m=300&fn=1&ba=1e5&fin=2&Z=29.42")
        page.wait_for_function("() => document.querySelectorAll("
                               "'#graph-accel .js-plotly-plot .main-svg').length > 0")
        page.wait_for_load_state("networkidle")
        page.evaluate(SETTLE_JS)
        page.evaluate(ARM_JS)
        page.locator("#tab-paper").click()
        page.wait_for_function(DRAWN_JS, polling=20)
        page.wait_for_load_state("networkidle")
        page.evaluate(SETTLE_JS)
        rec = page.evaluate(READ_JS)
    finally:
        page.close()
    t0 = rec["t0"]
    drawn = sorted(t - t0 for t in rec["drawn"].values())
    end = drawn[-1] if drawn else 0.0
    tasks = [d for start, d in rec["long"] if start >= t0 - 1 and start <= t0 + end]
    return {"first": drawn[0] if drawn else float("nan"), "all": end,
            "longest": max(tasks, default=0.0),
            "blocking": sum(max(0.0, d - 50.0) for d in tasks)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    ap.add_argument("--repeats", type=int, default=5, help="clicks per revision (default 5)")
    ap.add_argument("--baseline", metavar="REV", default=None,
                    help="also measure REV (a git branch, tag or commit), interleaved")
    add_cpu_throttle(ap)
    args = ap.parse_args(argv)
    if args.repeats < 1:
        ap.error("--repeats must be at least 1")
    revision.baseline_argument(ap, args.baseline)
    if not chromium.ready():
        return 1
    exit_on_signals()
    servers: list = []
    try:
        with contextlib.ExitStack() as stack:
            servers = revision.side_by_side(stack, args.baseline, "tabs")
            browser = stack.enter_context(chromium.launch())
            return run(servers, browser, args.repeats, args.cpu_throttle)
    except HarnessError as err:
        return revision.failed(err, servers)


def run(servers, browser, repeats: int, throttle: float) -> int:
    print("suspdash benchmark: the paper tab opened (bench/tabs.py)")
    print(f"  {chromium.version()}, headless, 1280×720"
          + (f", CPU slowed {throttle:g}×" if throttle != 1.0 else ""))
    runs: dict[str, list[dict]] = {name: [] for name, _ in servers}
    for _name, server in servers:          # a warm-up click each, not counted
        open_paper(browser, server.base, throttle)
    for _ in range(repeats):
        for name, server in servers:       # interleaved: one click each in turn
            runs[name].append(open_paper(browser, server.base, throttle))
    print(f"  median of {repeats} clicks [ms]:")
    print(f"    {'':16} {'first drawn':>12} {'all drawn':>10} {'longest task':>13} "
          f"{'blocking':>9}")
    med = {name: {k: statistics.median(r[k] for r in rs) for k in rs[0]}
           for name, rs in runs.items()}
    for name, m in med.items():
        print(f"    {name:16} {m['first']:12.0f} {m['all']:10.0f} {m['longest']:13.0f} "
              f"{m['blocking']:9.0f}")
    if len(servers) > 1:
        (a, now), (b, base) = list(med.items())[:2]
        print(f"  {b} / {a}: first drawn {base['first'] / now['first']:.2f}×, all drawn "
              f"{base['all'] / now['all']:.2f}×, longest task "
              f"{base['longest'] / max(now['longest'], 1e-9):.2f}×, blocking "
              f"{base['blocking'] / max(now['blocking'], 1e-9):.2f}×")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

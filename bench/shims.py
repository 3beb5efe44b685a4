"""Benchmark: what each shim over a library saves, the app with and without it.

Each shim of assets/shims/ is left out of the page in turn (Dash's ``assets_ignore``,
bench/shims_app.py): the app with every shim and the app without one are served side by
side, each by the production gunicorn (gunicorn.conf.py, 2 workers × 4 threads). In
headless Chromium, --rounds interleaved rounds (the order flipped each round) open a fresh
page of each server and press ArrowRight --steps times on the b/a thumb, then on a fresh
page as many times on the ζ thumb, timed as bench/latency.py times them: key press → the
three graphs' ``plotly_afterplot`` and the readouts changed, and the CPU time of the
page's main thread over those steps (CDP ``Performance.getMetrics``, ThreadTime: what the
page computes, hardly changed by other work on the machine, unlike the time to redraw).
Printed per slider and server: the medians over the rounds of each round's median step
and its CPU per step, and the ratios without ÷ with (> 1: the shim saves): the median,
the range and the count above 1 of the rounds' ratios (a saving is measured when every
round shows it).

Run::

    .venv/bin/python bench/shims.py                          # about 5 min
    .venv/bin/python bench/shims.py --rounds 6 --steps 20
    .venv/bin/python bench/shims.py --without natives.js     # one shim only
"""

from __future__ import annotations

import argparse
import contextlib
import re
import statistics
import sys
from dataclasses import dataclass, field
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))   # this checkout's suspdash
sys.path.insert(0, str(Path(__file__).resolve().parent))       # bench/latency.py

import latency

from harness import HarnessError, chromium
from harness.report import load_average, machine, version
from harness.server import ROOT, Gunicorn, exit_on_signals
from suspdash.ui import ids

SLIDERS = (("b/a", ids.SLIDER_BA), ("ζ", ids.SLIDER_ZETA))
SHIMS = ROOT / "assets" / "shims"


class Served(Gunicorn):
    """The app (bench/shims_app.py) with the asset files ``ignore`` matches left out."""

    def __init__(self, ignore: str, name: str) -> None:
        super().__init__({"SHIMS_BENCH_IGNORE": ignore}, workers=2, threads=4,
                         log_prefix=f"shims-{name}-")
        self.cmd = [*self.cmd[:-1], "--pythonpath", str(ROOT / "bench"), "shims_app:server"]


@dataclass
class Variant:
    name: str
    server: Served
    wall: dict = field(default_factory=dict)     # slider → per round: [ms] key press → drawn
    cpu: dict = field(default_factory=dict)      # slider → per round: main thread [ms] a step


def thread_ms(cdp) -> float:
    """CPU time of the page's main thread so far [ms] (CDP Performance.getMetrics)."""
    metrics = cdp.send("Performance.getMetrics")["metrics"]
    return 1000 * next(m["value"] for m in metrics if m["name"] == "ThreadTime")


def round_of(browser, v: Variant, n_steps: int, warm: int) -> None:
    for label, sid in SLIDERS:
        page = latency.open_page(browser, v.server.base)
        try:
            cdp = page.context.new_cdp_session(page)
            cdp.send("Performance.enable")
            latency.browser_steps(page, label, sid, 0, warm)
            before = thread_ms(cdp)
            st = latency.browser_steps(page, label, sid, n_steps, 0)
            cpu = (thread_ms(cdp) - before) / n_steps
        finally:
            page.close()
        if st.timeouts:
            raise latency.Failure(f"{v.name}, {label}: {len(st.timeouts)} step(s) timed out")
        v.wall.setdefault(label, []).append(statistics.median(st.total))
        v.cpu.setdefault(label, []).append(cpu)


def ratios(v: Variant, base: Variant, what: str, label: str) -> list[float]:
    """Per round: v's figure ÷ base's (> 1: base, with the shim, is faster)."""
    return [x / b for x, b in zip(getattr(v, what)[label], getattr(base, what)[label],
                                  strict=True)]


def report(variants: list[Variant]) -> None:
    base = variants[0]
    print()
    print("per step, median over rounds: key press → three graphs redrawn and readouts "
          "changed [ms], the page's main thread CPU [ms]; ratios without ÷ with "
          "(> 1: the shim saves), median [lowest … highest] of the rounds, rounds above 1")
    for label, _ in SLIDERS:
        wall, cpu = statistics.median(base.wall[label]), statistics.median(base.cpu[label])
        print(f"  {label} step, {base.name}: {wall:.1f} ms, CPU {cpu:.1f} ms")
        for v in variants[1:]:
            line = f"    {v.name:<24}"
            for what, unit in (("wall", ""), ("cpu", "CPU ")):
                r = ratios(v, base, what, label)
                x = statistics.median(getattr(v, what)[label])
                line += (f"  {unit}{x:6.1f} ms  {statistics.median(r):5.3f} "
                         f"[{min(r):.3f} … {max(r):.3f}] {sum(q > 1 for q in r)}/{len(r)}")
            print(line)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    ap.add_argument("--rounds", type=int, default=4, help="interleaved rounds (default 4)")
    ap.add_argument("--steps", type=int, default=15,
                    help="key presses per slider, page and round (default 15, after 2 warm-up)")
    ap.add_argument("--without", action="append", metavar="FILE",
                    help="an asset file name to leave out (repeatable; default: each file "
                         "of assets/shims/ in turn)")
    args = ap.parse_args(argv)
    if min(args.rounds, args.steps) < 1:
        ap.error("--rounds and --steps must be at least 1")
    names = args.without or sorted(p.name for p in SHIMS.glob("*.js"))
    if not names:
        ap.error(f"no shim in {SHIMS} and no --without")
    if not chromium.ready():
        return 1
    exit_on_signals()
    started: list[Served] = []
    try:
        with contextlib.ExitStack() as stack:
            variants = []
            for name, ignore in [("with every shim", ""),
                                 *[(f"without {n}", f"^{re.escape(n)}$") for n in names]]:
                server = Served(ignore, name.split()[-1])
                stack.callback(server.stop)
                started.append(server)
                server.start()
                variants.append(Variant(name, server))
            print("suspdash: what each shim saves (bench/shims.py)")
            print(f"  {machine()}")
            print(f"  dash {version('dash')}, plotly {version('plotly')}, "
                  f"{chromium.version()}")
            browser = stack.enter_context(chromium.launch())
            for r in range(args.rounds):
                for v in variants if r % 2 == 0 else variants[::-1]:
                    round_of(browser, v, args.steps, 2)
                print(f"  round {r + 1}/{args.rounds} done; load average {load_average()}",
                      flush=True)
            report(variants)
            return 0
    except HarnessError as err:
        logs = "\n".join(f"{s.tail(15)}" for s in started)
        print(f"\nFAILED: {err}\n{logs}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())

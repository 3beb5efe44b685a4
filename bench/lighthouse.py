"""Benchmark: the page as the web measures it, with Lighthouse (npm ``lighthouse@12.2.3``).

It starts the production server as the image runs it (``harness.server.Gunicorn``:
the Dockerfile's CMD from the repository root, 2 workers × 4 threads) on a free 127.0.0.1
port, loads the page once in headless Chromium (so every worker process has started and
imported the app), then runs Lighthouse against it with Debian's Chromium
(``CHROME_PATH=/usr/bin/chromium``, ``--chrome-flags="--headless=new --no-sandbox"``):
the mobile run (Lighthouse's default: a phone's screen, 4× CPU slowdown and a slow 4G
network, simulated) and the desktop run (``--preset=desktop``), --runs times each.

Printed per run and as the median of the runs, for each form factor: the performance and
accessibility scores, First Contentful Paint, Largest Contentful Paint, Total Blocking
Time, Cumulative Layout Shift, Time to Interactive and the total bytes on the wire
(Lighthouse's ``total-byte-weight``); then the largest requests and the unused JavaScript
Lighthouse found. With ``--baseline REV`` a second server runs REV (checked out with
``git archive``) and is measured the same way, runs interleaved; a table gives both.

Targets (PASS/MISS printed; missing one does not change the exit status, 0): performance
≥ 90 on mobile and ≥ 95 on desktop, CLS ≤ 0.1, accessibility 100, total bytes ≤ 700 kB.
The scores depend on this machine's speed (Lighthouse times the CPU work here and scales
it): read them with the load average printed first.

Lighthouse is a dev-only tool kept in bench/node/ (package.json and package-lock.json,
its node_modules ignored by git); this script runs ``npm ci`` there when it is missing.
It needs Node ≥ 18.16 and npm. Run from the checkout::

    .venv/bin/python bench/lighthouse.py                      # about 2 min
    .venv/bin/python bench/lighthouse.py --runs 3 --baseline main
    .venv/bin/python bench/lighthouse.py --form-factor mobile --json-dir /tmp/lh
    .venv/bin/python bench/lighthouse.py --block '*plotly*'   # the page without plotly.js
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))   # this checkout's suspdash

from harness import HarnessError, chromium, revision
from harness.chromium import GRAPHS, wait_for_graphs
from harness.report import machine, verdict
from harness.server import exit_on_signals

NODE_DIR = Path(__file__).resolve().parent / "node"
LIGHTHOUSE = NODE_DIR / "node_modules" / ".bin" / "lighthouse"
LIGHTHOUSE_VERSION = "12.2.3"
CHROME_FLAGS = "--headless=new --no-sandbox --disable-dev-shm-usage"
FORM_FACTORS = ("mobile", "desktop")
RUN_TIMEOUT_S = 240

TARGET_PERFORMANCE = {"mobile": 90, "desktop": 95}
TARGET_CLS = 0.1
TARGET_ACCESSIBILITY = 100
TARGET_BYTES = 700_000

# (column, audit id, how the audit's numericValue is shown)
METRICS = (("FCP", "first-contentful-paint", "ms"), ("LCP", "largest-contentful-paint", "ms"),
           ("TBT", "total-blocking-time", "ms"), ("CLS", "cumulative-layout-shift", "cls"),
           ("TTI", "interactive", "ms"), ("bytes", "total-byte-weight", "kB"))


class Failure(HarnessError):
    """Lighthouse could not be installed or run, or wrote no report."""


@dataclass
class Run:
    performance: float
    accessibility: float
    metrics: dict
    requests: list = field(default_factory=list)   # (bytes on the wire, url)
    unused_js: list = field(default_factory=list)  # (unused bytes, url)


def ensure_lighthouse() -> str:
    """The lighthouse command, after ``npm ci`` in bench/node when it is not installed."""
    if not LIGHTHOUSE.exists():
        npm = shutil.which("npm")
        if npm is None:
            raise Failure("Lighthouse needs Node ≥ 18.16 and npm (Debian: apt-get install "
                          "nodejs npm)")
        print(f"installing lighthouse@{LIGHTHOUSE_VERSION} into {NODE_DIR} (npm ci)",
              flush=True)
        done = subprocess.run([npm, "ci", "--no-audit", "--no-fund"], cwd=NODE_DIR,
                              capture_output=True, text=True)
        if done.returncode or not LIGHTHOUSE.exists():
            raise Failure(f"npm ci in {NODE_DIR} failed:\n{done.stdout[-1500:]}"
                          f"{done.stderr[-1500:]}")
    out = subprocess.run([str(LIGHTHOUSE), "--version"], capture_output=True, text=True)
    if out.stdout.strip() != LIGHTHOUSE_VERSION:
        raise Failure(f"{LIGHTHOUSE} is {out.stdout.strip() or out.stderr.strip()!r}, "
                      f"expected {LIGHTHOUSE_VERSION}: run npm ci in {NODE_DIR}")
    return str(LIGHTHOUSE)


def warm_up(browser, base: str) -> None:
    """One page load to three plots drawn (each worker's first request costs more)."""
    page = browser.new_page()
    try:
        page.goto(base + "/")
        wait_for_graphs(page, GRAPHS, timeout=60.0)
        page.wait_for_load_state("networkidle")
    finally:
        page.close()


def lighthouse(cmd: str, url: str, form_factor: str, out: Path, attempts: int = 2,
               blocked: tuple = ()) -> Run:
    """One Lighthouse run (the requests matching a pattern of ``blocked`` refused); one
    that fails (Lighthouse's own words: "Something went wrong with recording the trace
    over your page load. Please run Lighthouse again") is run again, up to ``attempts``
    times."""
    for _ in range(attempts - 1):
        try:
            return lighthouse_once(cmd, url, form_factor, out, blocked)
        except Failure as err:
            print(f"    (the run failed, run again: {str(err).splitlines()[-1][:160]})",
                  flush=True)
    return lighthouse_once(cmd, url, form_factor, out, blocked)


def lighthouse_once(cmd: str, url: str, form_factor: str, out: Path,
                    blocked: tuple = ()) -> Run:
    out.unlink(missing_ok=True)
    args = [cmd, url, "--output=json", f"--output-path={out}", "--quiet",
            "--only-categories=performance,accessibility", f"--chrome-flags={CHROME_FLAGS}",
            *(f"--blocked-url-patterns={pattern}" for pattern in blocked)]
    if form_factor == "desktop":
        args.append("--preset=desktop")
    env = dict(os.environ, CHROME_PATH=chromium.CHROMIUM)
    try:
        done = subprocess.run(args, env=env, capture_output=True, text=True,
                              timeout=RUN_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        raise Failure(f"lighthouse ({form_factor}) did not finish within {RUN_TIMEOUT_S} s") \
            from None
    if done.returncode or not out.exists():
        raise Failure(f"lighthouse ({form_factor}) failed ({done.returncode}):\n"
                      f"{done.stderr[-2000:]}")
    return parse(json.loads(out.read_text()))


def parse(report: dict) -> Run:
    if report.get("runtimeError"):
        raise Failure(f"lighthouse: {report['runtimeError']}")
    audits, cats = report["audits"], report["categories"]
    metrics = {name: audits[audit].get("numericValue") for name, audit, _ in METRICS}
    items = audits.get("network-requests", {}).get("details", {}).get("items", [])
    requests = sorted(((it.get("transferSize") or 0, it["url"]) for it in items), reverse=True)
    unused = audits.get("unused-javascript", {}).get("details", {}).get("items", [])
    unused_js = sorted(((it.get("wastedBytes") or 0, it["url"]) for it in unused),
                       reverse=True)

    def score(key: str) -> float:
        value = cats.get(key, {}).get("score")
        return float("nan") if value is None else 100 * value

    return Run(score("performance"), score("accessibility"), metrics, requests, unused_js)


def shown(value, kind: str) -> str:
    if value is None:
        return "–"
    if kind == "ms":
        return f"{value / 1000:.2f} s"
    if kind == "kB":
        return f"{value / 1000:.0f} kB"
    return f"{value:.3f}"


def row(label: str, run_or_median: Run) -> str:
    cells = "  ".join(f"{name} {shown(run_or_median.metrics[name], kind):>8}"
                      for name, _, kind in METRICS)
    return (f"    {label:<10} performance {run_or_median.performance:5.0f}  accessibility "
            f"{run_or_median.accessibility:5.0f}  {cells}")


def median_run(runs: list[Run]) -> Run:
    def med(xs):
        xs = [x for x in xs if x is not None]
        return statistics.median(xs) if xs else None

    return Run(med([r.performance for r in runs]), med([r.accessibility for r in runs]),
               {name: med([r.metrics[name] for r in runs]) for name, _, _ in METRICS},
               runs[len(runs) // 2].requests, runs[len(runs) // 2].unused_js)


def short(url: str, base: str) -> str:
    return url.replace(base, "").split("?", 1)[0] or "/"


def report_targets(form_factor: str, m: Run) -> None:
    perf_target = TARGET_PERFORMANCE[form_factor]
    cls, total = m.metrics["CLS"], m.metrics["bytes"]
    print(f"    targets: performance ≥ {perf_target}: {verdict(m.performance >= perf_target)}; "
          f"CLS ≤ {TARGET_CLS}: {verdict(cls is not None and cls <= TARGET_CLS)}; "
          f"accessibility {TARGET_ACCESSIBILITY}: "
          f"{verdict(m.accessibility >= TARGET_ACCESSIBILITY)}; total bytes ≤ "
          f"{TARGET_BYTES // 1000} kB: {verdict(total is not None and total <= TARGET_BYTES)}")


def print_details(m: Run, base: str) -> None:
    print("    largest requests (bytes on the wire): " + ", ".join(
        f"{short(u, base)} {n / 1000:.0f} kB" for n, u in m.requests[:6]))
    if m.unused_js:
        print("    unused JavaScript (Lighthouse's estimate): " + ", ".join(
            f"{short(u, base)} {n / 1000:.0f} kB" for n, u in m.unused_js[:6]))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    ap.add_argument("--runs", type=int, default=1, help="runs per form factor (default 1)")
    ap.add_argument("--form-factor", choices=(*FORM_FACTORS, "both"), default="both")
    ap.add_argument("--baseline", metavar="REV", default=None,
                    help="also measure REV (a git branch, tag or commit, e.g. main)")
    ap.add_argument("--query", default="", help="appended to the page's URL, e.g. '?lang=ja'")
    ap.add_argument("--json-dir", type=Path, default=None,
                    help="keep Lighthouse's JSON reports there")
    ap.add_argument("--block", metavar="PATTERN", action="append", default=[],
                    help="refuse the requests whose URL matches PATTERN (Lighthouse's "
                         "--blocked-url-patterns, * a wildcard; repeatable): what the "
                         "rest of the page costs without, e.g., '*plotly*'")
    args = ap.parse_args(argv)
    if args.runs < 1:
        ap.error("--runs must be at least 1")
    revision.baseline_argument(ap, args.baseline)
    if not chromium.ready():
        return 1
    exit_on_signals()
    factors = FORM_FACTORS if args.form_factor == "both" else (args.form_factor,)
    servers: list = []
    try:
        cmd = ensure_lighthouse()
        with contextlib.ExitStack() as stack:
            servers = revision.side_by_side(stack, args.baseline, "lighthouse")
            with chromium.launch() as browser:
                for _, server in servers:
                    warm_up(browser, server.base + server.prefix.rstrip("/"))
            out_dir = args.json_dir or Path(stack.enter_context(
                tempfile.TemporaryDirectory(prefix="suspdash-lighthouse-")))
            out_dir.mkdir(parents=True, exist_ok=True)
            return run(cmd, servers, factors, args.runs, args.query, out_dir,
                       tuple(args.block))
    except HarnessError as err:
        return revision.failed(err, servers)


def run(cmd: str, servers: list, factors: tuple, runs: int, query: str, out_dir: Path,
        blocked: tuple = ()) -> int:
    print(f"suspdash Lighthouse benchmark (bench/lighthouse.py): lighthouse {LIGHTHOUSE_VERSION}"
          f", {chromium.version()}")
    print(f"  {machine()}")
    print(f"  server: {' '.join(['python', *servers[0][1].cmd[1:]])}, 2 workers × 4 threads"
          + "".join(f"; {name}: served from {s.root} the same way" for name, s in servers[1:]))
    print(f"  lighthouse URL --only-categories=performance,accessibility "
          f"--chrome-flags=\"{CHROME_FLAGS}\" [--preset=desktop], CHROME_PATH={chromium.CHROMIUM}"
          + "".join(f" --blocked-url-patterns={p}" for p in blocked))
    if blocked:
        print("  requests refused (--block): the page measured without them, not as users "
              "get it")
    results: dict = {}
    for factor in factors:
        print(f"\n{factor}" + (" (--preset=desktop)" if factor == "desktop" else
                               " (Lighthouse's default: simulated slow 4G, 4× CPU slowdown)"))
        for i in range(runs):
            order = servers if i % 2 == 0 else servers[::-1]
            for name, server in order:
                url = server.base + server.prefix + query
                r = lighthouse(cmd, url, factor,
                               out_dir / f"{factor}-{name.split()[0]}-{i}.json",
                               blocked=blocked)
                results.setdefault((factor, name), []).append(r)
                print(row(f"{name.split()[0]} #{i + 1}", r), flush=True)
        for name, server in servers:
            m = median_run(results[(factor, name)])
            print(f"  {name}: median of {runs}")
            print(row("median", m))
            report_targets(factor, m)
            print_details(m, server.base)
    if len(servers) > 1:
        print(f"\nside by side (medians of {runs})")
        for factor in factors:
            for name, _ in servers:
                print(row(f"{factor[:3]} {name.split()[0]}", median_run(results[(factor, name)])))
    print("\nMissing a target does not change the exit status (0): this is a benchmark, "
          "not a test.")
    return 0


if __name__ == "__main__":
    sys.exit(main())

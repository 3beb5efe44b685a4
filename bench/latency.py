"""Benchmark: the latency of one slider step, on the server and in a real browser.

It starts the production server exactly as the image runs it (the Dockerfile's CMD,
``gunicorn --config gunicorn.conf.py --no-control-socket app:server``, from the repository
root, through ``harness.server.Gunicorn``; SUSPDASH_WORKERS=2, SUSPDASH_THREADS=4,
no other SUSPDASH_* variable) on a free 127.0.0.1 port and waits for ``GET /health`` ==
200. The environment is printed first: CPUs, load average, the versions of dash, plotly (and
plotly.js), gunicorn, orjson, flask-compress, playwright and Chromium.

(a) Server round trip. Headless Chromium (Debian's /usr/bin/chromium through Playwright)
    opens the page; the POST body of ``/_dash-update-component`` that the browser sends
    when ArrowRight is pressed on the b/a slider thumb is recorded, then the one for the
    ζ slider (which also moves the locus and κ curves). Each body is replayed --requests
    times (after a warm-up) with ``http.client`` over one keep-alive connection, with the
    browser's headers, once per Accept-Encoding: ``identity``, ``gzip`` and Chromium's own
    ``gzip, deflate, br, zstd``. Every request carries a new value of the slider that fired
    (``value`` and ``drag_value`` edited in the JSON body), so no cache could help. Printed
    per slider and encoding: median and p95 round trip, the response bytes on the wire
    (and uncompressed), and the Patch operations per graph. Every reply must be 200 (else
    exit status 1); a graph sent as a full figure instead of a Patch is reported as MISS.

(b) Browser. Against the same server, in headless Chromium at 1280×720, --steps ArrowRight
    presses on the b/a thumb, then on the ζ thumb. Before each press the page arms
    ``plotly_afterplot`` listeners on the three graphs and a MutationObserver on the readouts;
    the time from the keydown (``performance.now()`` in a capture listener) to the last of
    those four is one sample. A b/a step patches all three graphs (the locus gets its
    current-b/a markers), so every step waits for all three redraws. Printed: median and
    p95, the share of it that is the server round trip from (a), and a breakdown: when the
    request left and its response arrived (resource timing), when the readouts changed,
    how long each ``Plotly.react`` call took (the page's Plotly.react is wrapped to time it)
    and how many points each trace has; and the phases around the plots: when the key
    press was handled (the slider's own update), when the task that made the first
    ``Plotly.react`` call began and what invoked it (the Long Animation Frames API, for
    the steps whose frame was longer than 50 ms: a timer of Dash's, or a server's
    response), and when the next frame began (it paints the new plots).

(c) With ``--baseline REV``: REV is checked out to a temporary directory (``git archive``)
    and served by a second gunicorn started the same way from there. The browser part (b)
    then runs against both, interleaved: --rounds rounds, each opening a fresh page of each
    server in turn (the order alternates from round to round) and taking the same steps.
    Each round also times a first load (navigation → three plots drawn and readouts
    filled, polled every 10 ms) and its bytes on the wire. Printed per server: the
    breakdown of (b), over all rounds; then a table of the medians with the ratio
    baseline ÷ current (> 1: the current code is faster).

With ``--cpu-throttle N`` every page the browser parts time (the steps of (b) and the first
loads of (c)) runs with its CPU slowed N times (CDP ``Emulation.setCPUThrottlingRate``, as
Lighthouse's mobile run assumes 4 for a mid-range phone); the server is not slowed.

Targets (PASS/MISS printed; missing one does not change the exit status, 0):
server round trip median ≤ 5 ms (judged with Chromium's Accept-Encoding, and over every
encoding), response ≤ 60 kB uncompressed (the bytes on the wire are printed beside it),
key press → all graphs redrawn ≤ 50 ms median. The machine is shared: read the load
average printed with the figures.

gunicorn and Chromium are stopped at the end in every case (also on an error, Ctrl-C or
SIGTERM; gunicorn also gets SIGTERM if this script is killed outright). Chromium is never
downloaded (no ``playwright install``).

Run from the checkout (the directory holding app.py)::

    .venv/bin/python bench/latency.py              # about 35 s
    .venv/bin/python bench/latency.py --quick      # fewer requests and steps
    .venv/bin/python bench/latency.py --requests 1000 --steps 100
    .venv/bin/python bench/latency.py --baseline main --rounds 5   # against a revision
    .venv/bin/python bench/latency.py --quick --cpu-throttle 4     # a phone's CPU
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import json
import statistics
import sys
from dataclasses import dataclass, field
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))   # this checkout's suspdash

from harness import HarnessError, chromium, revision
from harness.chromium import GRAPHS, READOUTS, VIEWPORT, record, wait_for_graphs
from harness.dash_client import (
    CHROMIUM_ENCODING,
    UPDATE_PATH,
    KeepAlive,
    is_patch,
)
from harness.report import machine, verdict, version
from harness.server import Gunicorn, exit_on_signals

ENCODINGS = ("identity", "gzip", CHROMIUM_ENCODING)

# (label, slider id, the range the replayed values are drawn from)
SLIDERS = (("b/a", "slider-ba", (3.0, 7.0)), ("ζ", "slider-zeta", (0.2, 0.8)))

TARGET_RTT_MS = 5.0
TARGET_BYTES = 60_000
TARGET_REDRAW_MS = 50.0
STEP_TIMEOUT_MS = 10_000
GOLDEN = 0.6180339887498949   # successive fractional parts never repeat

# -------------------------------------------------------------------------------- in the page

# Wraps Plotly.react once per page, to time each call (synchronous part and until resolved).
WRAP_JS = """
() => {
  if (window.__benchWrapped) return true;
  if (!window.Plotly || !window.Plotly.react) return false;
  const react0 = window.Plotly.react;
  window.Plotly.react = function (gd, ...rest) {
    const start = performance.now();
    const holder = gd && gd.closest ? gd.closest('[id^="graph-"]') : null;
    const rec = {id: holder ? holder.id : '?', start, sync: null, resolved: null};
    const bench = window.__bench;
    if (bench) bench.reacts.push(rec);
    const out = react0.call(this, gd, ...rest);
    rec.sync = performance.now() - start;
    Promise.resolve(out).then(() => { rec.resolved = performance.now() - start; });
    return out;
  };
  window.__benchWrapped = true;
  return true;
}
"""

# Arms the listeners for one step; the result is awaited with DONE_JS after the key press,
# the frames with FRAMES_JS once the page has settled.
ARM_JS = """
([graphs, timeoutMs, readouts]) => {
  const bench = {t0: null, keyDone: null, marks: {}, reacts: [], frame: null, frames: []};
  window.__bench = bench;
  performance.clearResourceTimings();
  const pending = new Set([...graphs, 'readouts']);
  const offs = [];
  // the long animation frames (over 50 ms) with their scripts: which task ran the step
  try {
    const po = new PerformanceObserver((list) => list.getEntries().forEach((e) =>
      bench.frames.push({start: e.startTime, duration: e.duration,
                         scripts: e.scripts.map((x) => ({invoker: x.invoker,
                           start: x.startTime, duration: x.duration}))})));
    po.observe({type: 'long-animation-frame'});
    bench.stopFrames = () => po.disconnect();
  } catch (err) { bench.stopFrames = () => {}; }   // no Long Animation Frames API
  bench.done = new Promise((resolve) => {
    let timer = null;
    const finish = () => {
      offs.forEach((off) => off());
      clearTimeout(timer);
      // the next frame begins: it paints what was drawn
      requestAnimationFrame(() => { bench.frame = performance.now(); });
      const net = performance.getEntriesByType('resource')
        .filter((e) => e.name.includes('/_dash-update-component'))
        .map((e) => ({start: e.startTime, responseEnd: e.responseEnd}));
      resolve({t0: bench.t0, keyDone: bench.keyDone, marks: bench.marks,
               missing: [...pending], net, reacts: bench.reacts.map((r) => ({...r}))});
    };
    const mark = (k) => {
      if (bench.t0 === null || !pending.has(k)) return;
      pending.delete(k);
      bench.marks[k] = performance.now();
      if (!pending.size) finish();
    };
    for (const id of graphs) {
      const gd = document.querySelector('#' + id + ' .js-plotly-plot');
      const h = () => mark(id);
      gd.on('plotly_afterplot', h);
      offs.push(() => gd.removeListener('plotly_afterplot', h));
    }
    const mo = new MutationObserver(() => mark('readouts'));
    mo.observe(document.querySelector(readouts),
               {childList: true, subtree: true, characterData: true});
    offs.push(() => mo.disconnect());
    const kd = () => { if (bench.t0 === null) bench.t0 = performance.now(); };
    // on window, bubbling: after the handlers React delegates to its root (the slider's)
    const handled = () => { if (bench.keyDone === null) bench.keyDone = performance.now(); };
    window.addEventListener('keydown', kd, {capture: true});
    window.addEventListener('keydown', handled);
    offs.push(() => window.removeEventListener('keydown', kd, {capture: true}));
    offs.push(() => window.removeEventListener('keydown', handled));
    timer = setTimeout(finish, timeoutMs);
  });
  return true;
}
"""

# After the settle: the next frame's start and the long frames seen since the key press.
FRAMES_JS = """
() => { const b = window.__bench; b.stopFrames();
        return {frame: b.frame, frames: b.frames}; }
"""

DONE_JS = "() => window.__bench.done"

# Two frames and a macrotask: lets Dash finish the step (URL, store) before the next press.
SETTLE_JS = """
() => new Promise((r) => requestAnimationFrame(
  () => requestAnimationFrame(() => setTimeout(r, 20))))
"""

# Bytes on the wire of the page and everything it fetched (headers included).
LOAD_BYTES_JS = """
() => performance.getEntriesByType('navigation').concat(
        performance.getEntriesByType('resource'))
      .reduce((n, e) => n + (e.transferSize || 0), 0)
"""

# Points of every trace and SVG elements of every graph, as drawn.
POINTS_JS = """
(graphs) => graphs.map((id) => {
  const gd = document.querySelector('#' + id + ' .js-plotly-plot');
  return {id, nodes: gd.querySelectorAll('*').length,
          markers: gd.querySelectorAll('path.point').length,
          traces: gd._fullData.map((t) => ({mode: t.mode, n: t._length || 0}))};
})
"""


# -------------------------------------------------------------------------------- helpers

class Failure(HarnessError):
    """The benchmark cannot measure what it claims (a bad reply, a request not sent, ...)."""


def median(xs) -> float:
    return statistics.median(xs)


def p95(xs) -> float:
    xs = sorted(xs)
    if len(xs) == 1:
        return xs[0]
    return statistics.quantiles(xs, n=20, method="inclusive")[18]


def kb(n: float) -> str:
    return f"{n / 1000:.1f} kB"   # kB = 1000 B


# ------------------------------------------------------------------------ (a) capture, replay

@dataclass
class Captured:
    label: str
    slider: str
    path: str
    headers: dict
    body: dict
    changed: list


@dataclass
class Replay:
    encoding: str
    rtt_ms: list = field(default_factory=list)
    wire_bytes: list = field(default_factory=list)
    raw_bytes: list = field(default_factory=list)
    content_encoding: set = field(default_factory=set)
    ops: dict = field(default_factory=dict)       # graph → set of operation counts
    full_figures: int = 0
    largest: bytes = b""                          # the largest reply, uncompressed


def new_page(browser, throttle: float):
    """A page at VIEWPORT, its CPU slowed ``throttle`` times (CDP; 1: not slowed), its
    timeouts 30 s × ``throttle``."""
    page = browser.new_page(viewport=VIEWPORT)
    page.set_default_timeout(30_000 * throttle)
    if throttle != 1.0:
        cdp = page.context.new_cdp_session(page)
        cdp.send("Emulation.setCPUThrottlingRate", {"rate": throttle})
    return page


def _is_family(response) -> bool:
    return UPDATE_PATH in response.url and "family-store" in (response.request.post_data or "")


def open_page(browser, base: str, throttle: float = 1.0):
    """The page opened and at rest: its plots drawn and, where the revision has one, its
    b/a family come (the browser asks for it once the page has stayed a moment)."""
    from playwright.sync_api import TimeoutError as PlaywrightTimeout

    page = new_page(browser, throttle)
    log = record(page, levels=("error",))
    try:
        with page.expect_response(_is_family, timeout=8_000 * throttle):
            page.goto(base + "/")
            wait_for_graphs(page, GRAPHS, timeout=30.0 * throttle, problems=log.problems)
    except PlaywrightTimeout:
        pass                     # a revision without the b/a family
    page.wait_for_load_state("networkidle")
    page.evaluate(SETTLE_JS)
    return page


def capture(page, label: str, slider: str) -> Captured | None:
    """The POST the browser sends for one ArrowRight on the slider's thumb; None when it
    sends none (a b/a step drawn in the browser from the b/a family)."""
    from playwright.sync_api import TimeoutError as PlaywrightTimeout

    thumb = page.locator(f"#{slider} [role=slider]")
    thumb.focus()
    try:
        with page.expect_request(lambda r: UPDATE_PATH in r.url and r.method == "POST",
                                 timeout=NO_REQUEST_MS) as info:
            page.keyboard.press("ArrowRight")
    except PlaywrightTimeout:
        page.evaluate(SETTLE_JS)
        return None
    request = info.value
    response = request.response()
    if response is None or response.status != 200:
        raise Failure(f"the browser's {label} request got "
                      f"{'no response' if response is None else response.status}")
    page.wait_for_load_state("networkidle")
    page.evaluate(SETTLE_JS)
    body = json.loads(request.post_data)
    changed = list(body.get("changedPropIds") or [])
    if not any(p.startswith(slider + ".") for p in changed):
        raise Failure(f"the {label} request did not name {slider} as changed: {changed}")
    skip = {"host", "content-length", "connection", "accept-encoding"}
    headers = {k: v for k, v in request.all_headers().items()
               if k.lower() not in skip and not k.startswith(":")}
    path = request.url.split("://", 1)[1]
    path = path[path.index("/"):]
    return Captured(label, slider, path, headers, body, changed)


#: A key press that sends no request within this long is drawn in the browser [ms].
NO_REQUEST_MS = 3000


def with_value(cap: Captured, value: float) -> bytes:
    """The captured body with the triggering slider's value and drag_value set to ``value``."""
    body = copy.deepcopy(cap.body)
    props = {p.split(".", 1)[1] for p in cap.changed if p.startswith(cap.slider + ".")}
    n = 0
    for item in body["inputs"]:
        if isinstance(item, dict) and item.get("id") == cap.slider \
                and item.get("property") in props:
            item["value"] = value
            n += 1
    if not n:
        raise Failure(f"{cap.slider} not found among the inputs of the captured body")
    return json.dumps(body, separators=(",", ":")).encode()


def check_reply(status: int, raw: bytes, rep: Replay, label: str) -> None:
    if status != 200:
        raise Failure(f"{label}: reply {status} (expected 200): {raw[:300]!r}")
    try:
        reply = json.loads(raw)["response"]
    except (ValueError, KeyError, TypeError) as err:
        raise Failure(f"{label}: the reply is not a Dash callback response: {err}") from None
    for g in GRAPHS:
        fig = reply.get(g, {}).get("figure")
        if fig is None:
            rep.ops.setdefault(g, set()).add(0)
        elif is_patch(fig):
            rep.ops.setdefault(g, set()).add(len(fig.get("operations", [])))
        else:
            rep.full_figures += 1
            rep.ops.setdefault(g, set()).add(-1)


def replay(server: Gunicorn, cap: Captured, encoding: str, n: int, warmup: int,
           counter: list) -> Replay:
    lo, hi = next(r for lab, _, r in SLIDERS if lab == cap.label)
    rep = Replay(encoding)
    headers = {k: v for k, v in cap.headers.items()
               if k.lower() not in ("accept-encoding", "content-type")}
    headers.update({"Accept-Encoding": encoding, "Content-Type": "application/json"})
    # one keep-alive connection; a request the server cut is sent once more on a new one
    with KeepAlive(server.port, timeout=30) as conn:
        for i in range(warmup + n):
            counter[0] += 1
            value = round(lo + (hi - lo) * ((counter[0] * GOLDEN) % 1.0), 9)
            answer = conn.request("POST", cap.path, with_value(cap, value), headers)
            raw = answer.body()
            check_reply(answer.status, raw, rep, f"{cap.label} ({encoding})")
            if i >= warmup:
                rep.rtt_ms.append(answer.seconds * 1000)
                rep.wire_bytes.append(len(answer.data))
                rep.raw_bytes.append(len(raw))
                rep.content_encoding.add(answer.encoding or "identity")
                if len(raw) > len(rep.largest):
                    rep.largest = raw
    return rep


def ops_text(rep: Replay) -> str:
    parts = []
    for g in GRAPHS:
        counts = sorted(rep.ops.get(g, set()))
        if -1 in counts:
            parts.append(f"{g[6:]} FULL FIGURE")
        else:
            txt = "–".join(str(c) for c in (counts[0], counts[-1])) if len(counts) > 1 \
                else str(counts[0])
            parts.append(f"{g[6:]} {txt}")
    return ", ".join(parts)


def where_bytes(raw: bytes) -> str:
    """Bytes per output of a reply (JSON as sent) and its largest Patch operations."""
    reply = json.loads(raw)["response"]
    size = {k: len(json.dumps(v, separators=(",", ":"), ensure_ascii=False).encode())
            for k, v in reply.items()}
    ops = []
    for g in GRAPHS:
        fig = reply.get(g, {}).get("figure") or {}
        for op in fig.get("operations", []):
            loc = ".".join(str(x) for x in op.get("location", []))
            ops.append((len(json.dumps(op, separators=(",", ":")).encode()), f"{g[6:]} {loc}"))
    ops.sort(reverse=True)
    outputs = ", ".join(f"{k.replace('graph-', '')} {kb(v)}"
                        for k, v in sorted(size.items(), key=lambda kv: -kv[1])[:5])
    top = ", ".join(f"{name} {kb(n)}" for n, name in ops[:5])
    return f"by output: {outputs}; largest operations: {top}"


def total_ops(rep: Replay) -> str:
    lo = sum(min(rep.ops.get(g, {0})) for g in GRAPHS)
    hi = sum(max(rep.ops.get(g, {0})) for g in GRAPHS)
    return str(lo) if lo == hi else f"{lo}–{hi}"


# ------------------------------------------------------------------------------ (b) browser

@dataclass
class Steps:
    label: str
    total: list = field(default_factory=list)
    sent: list = field(default_factory=list)
    arrived: list = field(default_factory=list)
    readouts: list = field(default_factory=list)
    graph_done: dict = field(default_factory=dict)     # graph → ms after keydown
    react_sync: dict = field(default_factory=dict)     # graph → ms in Plotly.react (sync)
    react_start: dict = field(default_factory=dict)    # graph → ms after keydown
    key_done: list = field(default_factory=list)       # the key press handled
    script: list = field(default_factory=list)         # the first react's task begins
    invokers: list = field(default_factory=list)       # ... and what invoked it
    frame: list = field(default_factory=list)          # the next frame begins
    timeouts: list = field(default_factory=list)


def browser_steps(page, label: str, slider: str, steps: int, warmup: int) -> Steps:
    out = Steps(label)
    if not page.evaluate(WRAP_JS):
        raise Failure("window.Plotly.react not found in the page")
    page.locator(f"#{slider} [role=slider]").focus()
    for i in range(warmup + steps):
        page.evaluate(ARM_JS, [list(GRAPHS), STEP_TIMEOUT_MS, READOUTS])
        page.keyboard.press("ArrowRight")
        r = page.evaluate(DONE_JS)
        page.evaluate(SETTLE_JS)
        seen = page.evaluate(FRAMES_JS)
        if i < warmup:
            continue
        t0 = r["t0"]
        if t0 is None or r["missing"]:
            out.timeouts.append(r["missing"] or ["keydown"])
            continue
        marks = r["marks"]
        out.total.append(max(marks.values()) - t0)
        out.readouts.append(marks["readouts"] - t0)
        for g in GRAPHS:
            out.graph_done.setdefault(g, []).append(marks[g] - t0)
        if r["net"]:
            out.sent.append(r["net"][0]["start"] - t0)
            out.arrived.append(r["net"][-1]["responseEnd"] - t0)
        for rec in r["reacts"]:
            if rec["sync"] is None:
                continue
            out.react_sync.setdefault(rec["id"], []).append(rec["sync"])
            out.react_start.setdefault(rec["id"], []).append(rec["start"] - t0)
        add_phases(out, r, seen)
    return out


def add_phases(out: Steps, r: dict, seen: dict) -> None:
    """The step's phases after its keydown: the key press handled, the task (a script
    of a long animation frame) that made the first Plotly.react call, the next frame."""
    t0 = r["t0"]
    if r["keyDone"] is not None:
        out.key_done.append(r["keyDone"] - t0)
    if seen.get("frame") is not None:
        out.frame.append(seen["frame"] - t0)
    starts = [rec["start"] for rec in r["reacts"]]
    if not starts:
        return
    first = min(starts)
    script = next((x for f in seen.get("frames") or [] for x in f["scripts"]
                   if x["start"] <= first <= x["start"] + x["duration"]), None)
    if script is not None:
        out.script.append(script["start"] - t0)
        out.invokers.append(script["invoker"])


def merge(into: Steps | None, more: Steps) -> Steps:
    """The samples of both (rounds of the same steps)."""
    if into is None:
        return more
    for name, value in vars(more).items():
        if isinstance(value, list):
            getattr(into, name).extend(value)
        elif isinstance(value, dict):
            for k, xs in value.items():
                getattr(into, name).setdefault(k, []).extend(xs)
    return into


@dataclass
class Variant:
    """One server measured in (b): the current code or a baseline revision."""

    name: str
    server: Gunicorn
    steps: dict = field(default_factory=dict)       # slider label → Steps
    load_ms: list = field(default_factory=list)     # first load → three plots drawn
    load_bytes: list = field(default_factory=list)  # first load's bytes on the wire
    drawn_bytes: list = field(default_factory=list)  # ... until three plots were drawn
    points: list = field(default_factory=list)


def first_load(browser, variant: Variant, throttle: float) -> None:
    page = new_page(browser, throttle)
    try:
        log = record(page, levels=("error",))
        page.goto(variant.server.base + "/")
        wait_for_graphs(page, GRAPHS, timeout=30.0 * throttle, problems=log.problems,
                        poll=0.01)
        variant.load_ms.append(page.evaluate("() => performance.now()"))
        variant.drawn_bytes.append(page.evaluate(LOAD_BYTES_JS))
        page.wait_for_load_state("networkidle")
        variant.load_bytes.append(page.evaluate(LOAD_BYTES_JS))
    finally:
        page.close()


def measure_round(browser, variant: Variant, n_steps: int, warm_steps: int,
                  throttle: float) -> None:
    first_load(browser, variant, throttle)
    for label, sid, _ in SLIDERS:
        page = open_page(browser, variant.server.base, throttle)
        try:
            st = browser_steps(page, label, sid, n_steps, warm_steps)
            variant.steps[label] = merge(variant.steps.get(label), st)
            variant.points = page.evaluate(POINTS_JS, list(GRAPHS))
        finally:
            page.close()


# -------------------------------------------------------------------------------- reporting

def print_environment(browser_version: str, plotly_js: str, throttle: float) -> None:
    print("environment")
    print(f"  {machine()}")
    print(f"  dash {version('dash')}, plotly {version('plotly')} (plotly.js {plotly_js}), "
          f"gunicorn {version('gunicorn')}, orjson {version('orjson')}, "
          f"flask-compress {version('flask-compress')}, playwright {version('playwright')}")
    print(f"  {chromium.version()} (Playwright reports {browser_version}), headless, "
          f"{VIEWPORT['width']}×{VIEWPORT['height']}"
          + (f"; the timed pages' CPU slowed {throttle:g}× (Emulation.setCPUThrottlingRate)"
             if throttle != 1.0 else ""))


def print_replays(cap: Captured, reps: list[Replay]) -> None:
    print(f"  {cap.label} slider: body {len(json.dumps(cap.body))} B captured from Chromium, "
          f"changed {', '.join(cap.changed)}")
    print(f"    {'Accept-Encoding':<24} {'median':>8} {'p95':>8}   {'on the wire':<20} "
          f"{'uncompressed':>12}   Patch operations")
    for rep in reps:
        enc = "/".join(sorted(rep.content_encoding))
        print(f"    {rep.encoding:<24} {median(rep.rtt_ms):6.2f}ms {p95(rep.rtt_ms):6.2f}ms   "
              f"{kb(median(rep.wire_bytes)) + ' ' + enc:<20} {kb(median(rep.raw_bytes)):>12}   "
              f"{total_ops(rep)} ({ops_text(rep)})")
    largest = max((r.largest for r in reps), key=len)
    print(f"    largest reply ({kb(len(largest))}) {where_bytes(largest)}")


def _throttle_rate(text: str) -> float:
    try:
        rate = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"a number at least 1, not {text!r}") from None
    if not rate >= 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {text}")
    return rate


def add_cpu_throttle(ap: argparse.ArgumentParser) -> None:
    """``--cpu-throttle N``: the timed pages' CPU slowed N ≥ 1 times (:func:`new_page`)."""
    ap.add_argument("--cpu-throttle", type=_throttle_rate, default=1.0, metavar="N",
                    help="slow the timed pages' CPU N times (CDP "
                         "Emulation.setCPUThrottlingRate; 4 is Lighthouse's mobile; "
                         "default 1: not slowed)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    ap.add_argument("--requests", type=int, default=None,
                    help="replays per slider and Accept-Encoding (default 300)")
    ap.add_argument("--steps", type=int, default=None,
                    help="key presses per slider in the browser (default 50)")
    ap.add_argument("--quick", action="store_true",
                    help="50 requests and 10 steps (unless given), shorter warm-ups")
    ap.add_argument("--baseline", metavar="REV", default=None,
                    help="also measure the browser steps of REV (a git branch, tag or "
                         "commit, e.g. main), interleaved")
    add_cpu_throttle(ap)
    ap.add_argument("--rounds", type=int, default=None,
                    help="interleaved rounds of the browser steps (default 3 with --baseline, "
                         "else 1)")
    args = ap.parse_args(argv)
    rounds = args.rounds if args.rounds is not None else (3 if args.baseline else 1)
    if rounds < 1:
        ap.error("--rounds must be at least 1")
    n_req = args.requests if args.requests is not None else (50 if args.quick else 300)
    n_steps = args.steps if args.steps is not None else (10 if args.quick else 50)
    if n_req < 1 or n_steps < 1:
        ap.error("--requests and --steps must be at least 1")
    revision.baseline_argument(ap, args.baseline)
    warm_req = 10 if args.quick else 30
    warm_steps = 2 if args.quick else 5

    if not chromium.ready():
        return 1
    exit_on_signals()

    servers: list = []
    try:
        with contextlib.ExitStack() as stack:
            servers = revision.side_by_side(stack, args.baseline, "latency")
            variants = [Variant(name, server) for name, server in servers]
            browser = stack.enter_context(chromium.launch())
            return run(variants, browser, n_req, warm_req, n_steps, warm_steps, rounds,
                       args.cpu_throttle)
    except HarnessError as err:
        return revision.failed(err, servers)

def run(variants: list[Variant], browser, n_req: int, warm_req: int, n_steps: int,
        warm_steps: int, rounds: int, throttle: float = 1.0) -> int:
    server = variants[0].server
    print("suspdash latency benchmark: one slider step (bench/latency.py)")
    page = open_page(browser, server.base)
    plotly_js = page.evaluate("() => window.Plotly ? window.Plotly.version : '?'")
    print_environment(browser.version, plotly_js, throttle)
    print(f"  server: {' '.join(['python', *server.cmd[1:]])}, {server.env['SUSPDASH_WORKERS']} "
          f"workers × {server.env['SUSPDASH_THREADS']} threads")
    for v in variants[1:]:
        print(f"  {v.name}: served from {v.server.root} the same way")
    print()

    # (a) capture the browser's bodies, then replay them (the current code only)
    caps = [capture(page, label, sid) for label, sid, _ in SLIDERS]
    page.close()
    for (label, _sid, _), cap in zip(SLIDERS, caps, strict=True):
        if cap is None:
            print(f"  {label}: no request (drawn in the browser from the b/a family)")
    caps = [cap for cap in caps if cap is not None]
    print(f"(a) server round trip: {n_req} requests per row after {warm_req} warm-up, "
          "http.client keep-alive, a new slider value each request")
    counter = [0]
    results: dict[str, list[Replay]] = {}
    for cap in caps:
        reps = [replay(server, cap, enc, n_req, warm_req, counter) for enc in ENCODINGS]
        results[cap.label] = reps
        print_replays(cap, reps)
    worst_rtt = max((median(r.rtt_ms), lab, r.encoding)
                    for lab, reps in results.items() for r in reps)
    worst_raw = max((max(r.raw_bytes), lab) for lab, reps in results.items() for r in reps)
    chromium_rep = {lab: reps[-1] for lab, reps in results.items()}
    worst_wire = max((max(r.wire_bytes), lab, "/".join(sorted(r.content_encoding)))
                     for lab, r in chromium_rep.items())
    fulls = sum(r.full_figures for reps in results.values() for r in reps)
    worst_chromium = max((median(r.rtt_ms), lab) for lab, r in chromium_rep.items())
    print(f"  target: server round trip median ≤ {TARGET_RTT_MS:g} ms: "
          f"{verdict(worst_chromium[0] <= TARGET_RTT_MS)} as Chromium asks (slowest median "
          f"{worst_chromium[0]:.2f} ms, {worst_chromium[1]}); every encoding: "
          f"{verdict(worst_rtt[0] <= TARGET_RTT_MS)} (slowest {worst_rtt[0]:.2f} ms, "
          f"{worst_rtt[1]}, {worst_rtt[2]})")
    print(f"  target: response ≤ {TARGET_BYTES // 1000} kB: "
          f"{verdict(worst_raw[0] <= TARGET_BYTES)} (largest {kb(worst_raw[0])} uncompressed, "
          f"{worst_raw[1]}; on the wire to Chromium ≤ {kb(worst_wire[0])} {worst_wire[2]})")
    print(f"  check: every reply 200 and every graph a Patch: "
          f"{verdict(fulls == 0)} ({fulls} full figures)")
    print()

    # (b) key press → every graph redrawn, (c) interleaved with the baseline
    print(f"(b) browser: ArrowRight → 3 graphs redrawn (plotly_afterplot) and readouts "
          f"changed, {n_steps} steps per slider after {warm_steps} warm-up, {rounds} round(s)"
          + (", interleaved: " + " / ".join(v.name for v in variants)
             if len(variants) > 1 else ""))
    for r in range(rounds):
        for v in (variants if r % 2 == 0 else variants[::-1]):
            measure_round(browser, v, n_steps, warm_steps, throttle)
    for v in variants:
        if len(variants) > 1:
            print(f" {v.name}:")
        print_steps(v, chromium_rep if v is variants[0] else None)
    if len(variants) > 1:
        print_ratios(variants)
    print()
    print("Missing a target does not change the exit status (0): this is a benchmark, "
          "not a test.")
    return 0


def print_steps(v: Variant, chromium_rep: dict | None) -> None:
    """The breakdown of (b) for one server (the server's share only where (a) ran)."""
    for label, _sid, _ in SLIDERS:
        st = v.steps[label]
        if not st.total:
            print(f"  {st.label}: no step completed ({len(st.timeouts)} timed out: "
                  f"{st.timeouts[:3]})")
            continue
        tot = median(st.total)
        print(f"  {st.label}: key press → all redrawn median {tot:.1f} ms, p95 {p95(st.total):.1f}"
              f" ms  {verdict(tot <= TARGET_REDRAW_MS)} (target ≤ {TARGET_REDRAW_MS:g} ms)"
              + (f", {len(st.timeouts)} steps timed out" if st.timeouts else ""))
        if chromium_rep is not None and st.label in chromium_rep:
            server_ms = median(chromium_rep[st.label].rtt_ms)
            share = 100 * server_ms / tot
            print(f"      server round trip {server_ms:.2f} ms = {share:.1f} % of it; "
                  f"browser {tot - server_ms:.1f} ms = {100 - share:.1f} %; "
                  f"ratio browser/server {(tot - server_ms) / server_ms:.0f}×")
        if st.sent:
            print(f"      medians after keydown: request sent {median(st.sent):.1f} ms, "
                  f"response in {median(st.arrived):.1f} ms "
                  f"(in flight {median(st.arrived) - median(st.sent):.1f} ms), "
                  f"readouts {median(st.readouts):.1f} ms, last afterplot {tot:.1f} ms")
        print_phases(st)
        react = ", ".join(
            f"{g[6:]} starts {median(st.react_start[g]):.1f} ms, takes "
            f"{median(st.react_sync[g]):.1f} ms" for g in GRAPHS if g in st.react_sync)
        if react:
            busy = sum(median(st.react_sync[g]) for g in GRAPHS if g in st.react_sync)
            print(f"      Plotly.react (synchronous part, median): {react}; "
                  f"sum {busy:.1f} ms = {100 * busy / tot:.0f} %")
    print("  points per trace (as drawn): " + "; ".join(
        f"{p['id'][6:]} [{', '.join(str(t['n']) for t in p['traces'])}] "
        f"({p['nodes']} SVG elements, {p['markers']} markers)" for p in v.points))
    print(f"  first load: three plots drawn {median(v.load_ms):.0f} ms after navigation "
          f"(median of {len(v.load_ms)}), {kb(median(v.drawn_bytes))} on the wire by then, "
          f"{kb(median(v.load_bytes))} once the network is idle")


def print_phases(st: Steps) -> None:
    """Where the browser's time goes before and after the plots (medians after keydown)."""
    parts = []
    if st.key_done:
        parts.append(f"key press handled {median(st.key_done):.1f} ms")
    if st.script:
        invoker = max(set(st.invokers), key=st.invokers.count)
        parts.append(f"the task of the first Plotly.react begins {median(st.script):.1f} ms "
                     f"({invoker}; {len(st.script)} of {len(st.total)} steps in a long "
                     "animation frame)")
    if st.frame:
        parts.append(f"the next frame begins {median(st.frame):.1f} ms")
    if parts:
        print("      phases after keydown: " + ", ".join(parts))


def print_ratios(variants: list[Variant]) -> None:
    """Medians side by side, and baseline ÷ current (> 1: the current code is faster)."""
    cur, base = variants[0], variants[1]
    rows = [(f"{label} step: key press → all redrawn [ms]", median(base.steps[label].total),
             median(cur.steps[label].total)) for label, _, _ in SLIDERS if
            base.steps[label].total and cur.steps[label].total]
    rows += [(f"{label} step: response in [ms]", median(base.steps[label].arrived),
              median(cur.steps[label].arrived)) for label, _, _ in SLIDERS if
             base.steps[label].arrived and cur.steps[label].arrived]
    rows += [("first load: three plots drawn [ms]", median(base.load_ms), median(cur.load_ms)),
             ("first load: bytes to three plots drawn [kB]", median(base.drawn_bytes) / 1000,
              median(cur.drawn_bytes) / 1000),
             ("first load: bytes on the wire [kB]", median(base.load_bytes) / 1000,
              median(cur.load_bytes) / 1000)]
    print()
    print(f"(c) side by side (medians over {len(cur.load_ms)} interleaved rounds)")
    print(f"    {'':<42} {base.name:>18} {cur.name:>10} {'ratio':>7}")
    for name, b, c in rows:
        print(f"    {name:<42} {b:>18.1f} {c:>10.1f} {b / c:>6.2f}×")


if __name__ == "__main__":
    sys.exit(main())

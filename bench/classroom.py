"""Benchmark: a class follows its teacher through nginx to 3 replicas sharing one Redis.

Debian's nginx runs the shipped deploy/nginx.conf (ports and paths adapted, as for
bench/scale.py) in front of 3 production servers (``harness.server.Gunicorn``, the image's
command, 2 workers × 4 threads each), all with ``SUSPDASH_REDIS_URL`` set to one local
``redis-server`` (``harness.redis``: nothing on disk).

The teacher is a real page (headless Chromium): it presses ArrowRight on the ζ slider
``--rate`` times a second (2); its page draws each step (the live callback, then the b/a
family once the state has stayed 0.4 s) and writes the room, as in class.

1. **One user's step.** Before the class starts, the teacher steps alone ``--solo``
   times (10): the servers' CPU per step is what one user's ζ step costs.
2. **The class.** The teacher starts a class; ``--pages`` (1) real follower pages join
   by its link; ``--followers`` (200) in all follow, the rest simulated, each two
   threads on a keep-alive connection to nginx each, as a browser polls and draws on
   connections of their own: one polls the room as assets/classroom.js does (every
   0.4 s; its read names the server's tenth of a second; every 25th poll tells who
   follows); when a poll brings a new version, the other sends what the real follower
   pages sent to draw that version (the same bodies, with Chromium's headers): the live
   callback, then, 0.4 s later unless a newer version came, the b/a family. The teacher
   steps for ``--duration`` seconds (30).

Measured: teacher's write sent → a follower's poll brings the new state, and → the
answer that draws its plots has come (median/p95/max; the target is on the plots);
errors (a poll or a drawing request not answered 200, a write that failed); the servers'
CPU per teacher step for everything the class adds (the run's CPU less the teacher's own
steps, from 1), and its ratio to one user's step; how many of the class's requests nginx
answered itself (a shared answer, HIT in its log); nginx's own CPU. With ``--kill``,
replica 0 gets SIGKILL at ``--kill-at`` (10 s) and the longest time any simulated follower
then went without a fresh state (target ≤ 5 s).

Targets (PASS/MISS; a MISS exits 1): p95 (plots) ≤ 1 s, no errors, the class's CPU per teacher
step ≤ 10 × one user's step; with --kill every follower back within 5 s.

Run (take the lock the other benchmarks take)::

    flock /tmp/suspdash-bench.lock .venv/bin/python bench/classroom.py
    flock /tmp/suspdash-bench.lock .venv/bin/python bench/classroom.py --kill
"""

from __future__ import annotations

import argparse
import http.client
import json
import random
import sys
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from harness import chromium
from harness.nginx import access_log
from harness.redis import RedisServer
from harness.replicas import Replicas
from harness.report import machine, verdict
from suspdash.ui import ids

POLL_S = 0.4            # assets/classroom.js: POLL_MS
REPORT_EVERY = 25       # assets/classroom.js: REPORT_EVERY
SHARE_S = 0.1            # assets/classroom.js: SHARE_MS
ASK_AFTER_S = 0.4       # assets/family.js: ASK_AFTER_MS
TARGET_P95_S = 1.0
TARGET_BACK_S = 5.0
TARGET_RATIO = 10.0
CALLBACK = "/_dash-update-component"
#: The headers of a callback request that its answer's bytes depend on (nginx's key).
HEADERS = ("content-type", "accept", "accept-encoding")


class Drawings:
    """What the real follower pages sent to draw each room version: the live callback's
    body (its history store names the version) and then the b/a family's."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.live: dict[int, str] = {}
        self.family: dict[int, str] = {}
        self.headers: dict[str, str] = {}
        self.last: dict[int, int] = {}      # page → the version it drew last

    def watch(self, page) -> None:
        def sent(request):
            if request.method != "POST" or CALLBACK not in request.url:
                return
            body = request.post_data or ""
            data = json.loads(body)
            with self.lock:
                if not self.headers:
                    self.headers = {k: v for k, v in request.headers.items() if k in HEADERS}
                applied = [i.get("value") for i in data.get("inputs", [])
                           if isinstance(i, dict) and i.get("id") == ids.HISTORY]
                if applied and isinstance(applied[0], dict) and \
                        isinstance(applied[0].get("n"), int):
                    v = applied[0]["n"]
                    self.last[id(page)] = v
                    self.live.setdefault(v, body)
                elif data.get("output", "").startswith(ids.FAMILY) and id(page) in self.last:
                    self.family.setdefault(self.last[id(page)], body)
        page.on("request", sent)

    def get(self, kind: str, v: int) -> str | None:
        with self.lock:
            return (self.live if kind == "live" else self.family).get(v)


def request(conn, method: str, path: str, body=None, headers=None):
    """(status, raw reply); (0, b"") when the connection failed."""
    try:
        data = body.encode() if isinstance(body, str) else body
        conn.request(method, path, body=data, headers=headers or {})
        response = conn.getresponse()
        return response.status, response.read()
    except (OSError, http.client.HTTPException):
        conn.close()
        return 0, b""


class Follower(threading.Thread):
    """One student's page: polls the room, and (as the page's drawing goes on its own
    connection, beside the polls) a :class:`Drawer` draws each new version it sees."""

    def __init__(self, port: int, code: str, drawings: Drawings, stop: threading.Event):
        super().__init__(daemon=True)
        self.port, self.code, self.drawings, self.stop = port, code, drawings, stop
        self.client = "bench" + "".join(random.choices("abcdefghijkmnpqrstuvwxyz", k=12))
        self.ticket = ""
        self.skew: float | None = None      # the server's clock less this one's [s]
        self.seen: dict[int, float] = {}    # version → when a poll first brought it
        self.fresh: list[float] = []        # when each poll answered 200
        self.errors: list[tuple[float, str, int]] = []
        self.drawer = Drawer(self)

    @property
    def drawn(self) -> int:
        return self.drawer.sent

    def poll_path(self, n: int) -> str:
        if n % REPORT_EVERY == 0 or not self.ticket:
            return f"/_class/{self.code}?client={self.client}&following=1" + \
                (f"&ticket={self.ticket}" if self.ticket else "")
        path = f"/_class/{self.code}?following=0&ticket={self.ticket}"
        if self.skew is not None:
            path += f"&at={int((time.time() + self.skew) // SHARE_S)}"
        return path

    def run(self) -> None:
        self.drawer.start()
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=10)
        time.sleep(random.random() * POLL_S)     # the pages opened at different moments
        n = 0
        while not self.stop.is_set():
            status, raw = request(conn, "GET", self.poll_path(n))
            n += 1
            got = time.time()
            room = json.loads(raw) if status == 200 and raw else None
            if room and "v" in room:
                self.fresh.append(got)
                self.ticket = room.get("ticket", self.ticket)
                if "now" in room:
                    skew = room["now"] / 1000 - got
                    self.skew = skew if self.skew is None else max(self.skew, skew)
                self.seen.setdefault(room["v"], got)
                self.drawer.show(room["v"])
            else:
                self.errors.append((got, "poll", status))
            self.stop.wait(max(0.0, got + POLL_S - time.time()))
        self.drawer.join(timeout=15)


class Drawer(threading.Thread):
    """What a follower's page sends to draw the newest version its polls brought: the
    live callback, then, :data:`ASK_AFTER_S` later unless a newer version came, the b/a
    family (the bodies the real follower pages sent). ``drawn``: version → when its
    plots' answer came."""

    def __init__(self, follower: Follower) -> None:
        super().__init__(daemon=True)
        self.f = follower
        self.cond = threading.Condition()
        self.latest = 0
        self.drawn: dict[int, float] = {}
        self.sent = 0

    def show(self, v: int) -> None:
        with self.cond:
            if v > self.latest:
                self.latest = v
                self.cond.notify()

    def run(self) -> None:
        f = self.f
        conn = http.client.HTTPConnection("127.0.0.1", f.port, timeout=10)
        done = 0
        while not f.stop.is_set():
            with self.cond:
                self.cond.wait_for(lambda d=done: self.latest > d or f.stop.is_set(), 0.5)
                v = self.latest
            if v <= done:
                continue
            body = f.drawings.get("live", v)
            # the real page not there yet (it skips a version a newer one overtook)
            while body is None and self.latest == v and not f.stop.wait(0.05):
                body = f.drawings.get("live", v)
            if body is None:
                continue
            if self.draw(conn, body):
                self.drawn.setdefault(v, time.time())
            done = v
            with self.cond:        # the family once the state has stayed ASK_AFTER_S
                if self.cond.wait_for(lambda v=v: self.latest != v or f.stop.is_set(),
                                      ASK_AFTER_S):
                    continue
            body = f.drawings.get("family", v)
            while body is None and not f.stop.wait(0.05) and self.latest == v:
                body = f.drawings.get("family", v)
            if body is not None and self.latest == v:
                self.draw(conn, body)

    def draw(self, conn, body: str) -> bool:
        status, _ = request(conn, "POST", CALLBACK, body, self.f.drawings.headers)
        self.sent += 1
        if status != 200:
            self.f.errors.append((time.time(), "draw", status))
        return status == 200


def quantile(values: list[float], q: float) -> float:
    values = sorted(values)
    return values[min(len(values) - 1, int(q * len(values)))] if values else float("nan")


class Teacher:
    """The teacher's page: ArrowRight on the ζ slider, its room writes timed."""

    def __init__(self, browser, base: str) -> None:
        self.page = browser.new_page(viewport=chromium.VIEWPORT)
        self.page.set_default_timeout(30_000)
        self.writes: dict[int, float] = {}      # version → when its write was sent
        self.write_errors = 0
        self.sent_at: dict[int, float] = {}
        self.last_callback = time.time()
        self.page.on("request", self._request)
        self.page.on("response", self._response)
        self.page.goto(base + "/?zeta=0.3")
        chromium.wait_for_graphs(self.page)
        self.settle()

    def settle(self, quiet_s: float = 1.0) -> None:
        """Until the page has sent no callback for ``quiet_s`` (its family has come)."""
        while time.time() - self.last_callback < quiet_s:
            self.page.wait_for_timeout(100)

    def _request(self, r) -> None:
        if CALLBACK in r.url:
            self.last_callback = time.time()
        if r.method == "POST" and "/_class/" in r.url:
            self.sent_at[id(r)] = time.time()

    def _response(self, r) -> None:
        if r.request.method == "POST" and "/_class/" in r.url:
            try:
                v = r.json()["v"] if r.status == 200 else None
            except (ValueError, KeyError):
                v = None
            if v is None:
                self.write_errors += 1
            else:
                self.writes[v] = self.sent_at.get(id(r.request), time.time())

    def step(self) -> None:
        self.page.locator(f"#{ids.SLIDERS['zeta']} [role=slider]").focus()
        self.page.keyboard.press("ArrowRight")

    def steps(self, n: int, rate: float, at=None) -> None:
        """``n`` steps, ``rate`` a second; ``at(t)`` before each (t: seconds in)."""
        t0 = time.time()
        for k in range(n):
            due = t0 + k / rate
            self.page.wait_for_timeout(max(0.0, due - time.time()) * 1000)
            if at is not None:
                at(due - t0)
            self.step()
        self.settle()

    def start_class(self) -> tuple[str, str]:
        self.page.click("#" + ids.CLASS_START)
        deadline = time.time() + 15
        while len(self.page.inner_text("#" + ids.CLASS_CODE).strip()) != 6:
            if time.time() > deadline:
                raise RuntimeError("the teacher's class never showed its code")
            self.page.wait_for_timeout(50)
        return (self.page.inner_text("#" + ids.CLASS_CODE).strip(),
                self.page.inner_text("#" + ids.CLASS_LINK).strip())


def run(followers: int, pages: int, duration: float, rate: float, solo: int,
        kill_at: float | None) -> int:
    with RedisServer() as redis, Replicas(3, redis_url=redis.url) as replicas, \
            chromium.launch() as browser:
        port = replicas.nginx.port
        base = f"http://127.0.0.1:{port}"
        teacher = Teacher(browser, base)

        cpu0, _ = replicas.cpu_seconds()
        teacher.steps(solo, rate)
        cpu1, _ = replicas.cpu_seconds()
        one_step = (cpu1 - cpu0) / solo

        code, link = teacher.start_class()
        drawings = Drawings()
        real = []
        for _ in range(pages):
            pg = browser.new_page(viewport=chromium.VIEWPORT)
            drawings.watch(pg)
            pg.goto(link)
            chromium.wait_for_graphs(pg)
            real.append(pg)
        teacher.settle()
        stop = threading.Event()
        crowd = [Follower(port, code, drawings, stop) for _ in range(followers - pages)]
        for f in crowd:
            f.start()
        teacher.page.wait_for_timeout(3 * POLL_S * 1000)   # every follower has polled
        logged = len(access_log(replicas.nginx.access_log_text()))
        cpu2, proxy2 = replicas.cpu_seconds()
        t0 = time.time()
        killed: list[float] = []

        def fault(t: float) -> None:
            if kill_at is not None and not killed and t >= kill_at:
                replicas.kill(0)
                killed.append(time.time())
        first_v = max(teacher.writes, default=0)
        teacher.steps(int(duration * rate), rate, fault)
        teacher.page.wait_for_timeout(3 * POLL_S * 1000)   # the last step reaches everyone
        cpu3, proxy3 = replicas.cpu_seconds()
        stop.set()
        for f in crowd:
            f.join(timeout=15)
        lines = access_log(replicas.nginx.access_log_text())[logged:]
        elapsed = time.time() - t0

    written = {v: t for v, t in teacher.writes.items() if v > first_v}
    steps = len(written)
    latencies, plotted, missed = [], [], 0
    for f in crowd:
        seen, drawn = sorted(f.seen.items()), sorted(f.drawer.drawn.items())
        for v, t in written.items():
            later = [at for w, at in seen if w >= v]
            if later:
                latencies.append(min(later) - t)
            else:
                missed += 1
            # its plots show it, or a later state that replaced it
            later = [at for w, at in drawn if w >= v]
            plotted.append(min(later) - t if later else float("inf"))
    errors = sum(len(f.errors) for f in crowd) + teacher.write_errors
    p95 = quantile(plotted, 0.95)
    class_cpu = (cpu3 - cpu2) / max(steps, 1) - one_step   # the teacher's own step less
    ratio = class_cpu / one_step if one_step > 0 else float("inf")
    hits = sum(x.cache == "HIT" for x in lines)
    asked = sum(x.path.startswith(("/_class/", CALLBACK)) for x in lines)
    drawn = sum(f.drawn for f in crowd)
    print(f"machine: {machine()}")
    print(f"{followers} followers ({pages} real pages, {len(crowd)} simulated) polling every "
          f"{POLL_S:g} s; the teacher's page stepping ζ {rate:g}/s for {duration:g} s; 3 "
          f"replicas behind nginx, one redis-server")
    print(f"one user's ζ step (the teacher alone, {solo} steps): {one_step * 1000:.1f} ms "
          f"of the servers' CPU")
    print(f"teacher steps written: {steps}, follower-steps reached: {len(latencies)}, "
          f"never reached: {missed}; drawing requests sent: {drawn}")
    print(f"teacher step -> a follower's poll brings it: median "
          f"{quantile(latencies, 0.5):.3f} s, p95 {quantile(latencies, 0.95):.3f} s, "
          f"max {max(latencies, default=float('nan')):.3f} s")
    print(f"teacher step -> the follower's plots show it: median "
          f"{quantile(plotted, 0.5):.3f} s, p95 {p95:.3f} s, "
          f"max {max(plotted, default=float('nan')):.3f} s")
    kinds: dict[str, int] = {}
    for f in crowd:
        for _, kind, status in f.errors:
            kinds[f"{kind} {status or 'failed'}"] = kinds.get(f"{kind} {status or 'failed'}", 0) + 1
    print(f"errors: {errors} (simulated followers {errors - teacher.write_errors}"
          f"{': ' if kinds else ''}{', '.join(f'{k} ×{n}' for k, n in sorted(kinds.items()))};"
          f" teacher writes {teacher.write_errors})")
    print(f"the class's requests answered by nginx itself (shared answers): {hits} of "
          f"{asked}; nginx's CPU: {(proxy3 - proxy2) / elapsed * 100:.0f} % of a core")
    print(f"servers' CPU per teacher step for the class (its polls and drawing): "
          f"{class_cpu * 1000:.1f} ms = {ratio:.1f} × one user's step")
    ok = p95 <= TARGET_P95_S and errors == 0 and missed == 0 and ratio <= TARGET_RATIO
    print(f"{verdict(p95 <= TARGET_P95_S)} p95 (plots) <= {TARGET_P95_S:g} s")
    print(f"{verdict(errors == 0)} no errors")
    print(f"{verdict(ratio <= TARGET_RATIO)} the class costs <= {TARGET_RATIO:g} × one "
          f"user's step")
    if killed:
        gaps = []
        for f in crowd:
            after = [t for t in f.fresh if t > killed[0]]
            before = [t for t in f.fresh if t <= killed[0]]
            if after and before:
                gaps.append(after[0] - before[-1])
        back = max(gaps, default=float("inf"))
        print(f"replica 0 SIGKILLed at {killed[0] - t0:.1f} s: the longest a follower went "
              f"without a fresh state then: {back:.2f} s")
        print(f"{verdict(back <= TARGET_BACK_S)} every follower back within "
              f"{TARGET_BACK_S:g} s")
        ok = ok and back <= TARGET_BACK_S
    return 0 if ok else 1


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    ap.add_argument("--followers", type=int, default=200, help="followers in all (200)")
    ap.add_argument("--pages", type=int, default=1, help="of them real pages (1)")
    ap.add_argument("--duration", type=float, default=30.0, help="seconds of steps (30)")
    ap.add_argument("--rate", type=float, default=2.0, help="teacher steps a second (2)")
    ap.add_argument("--solo", type=int, default=10, help="the teacher's steps alone (10)")
    ap.add_argument("--kill", action="store_true", help="SIGKILL replica 0 at --kill-at")
    ap.add_argument("--kill-at", type=float, default=10.0, help="seconds into the run (10)")
    args = ap.parse_args(argv)
    return run(args.followers, args.pages, args.duration, args.rate, args.solo,
               args.kill_at if args.kill else None)


if __name__ == "__main__":
    sys.exit(main())

"""Replicas behind nginx on this machine: the scale runs of bench/scale.py and tests/test_scale.py.

:class:`Replicas` starts N production servers (``Gunicorn``, as the image runs them) on
127.0.0.1 ports and Debian's nginx in front of them with the shipped deploy/nginx.conf
(:mod:`harness.nginx`: only ports and paths adapted). :func:`run_scale` sends
simulated students (:mod:`harness.students`) through nginx and, when asked,
stops one replica as its container would be stopped: SIGKILL to the master and workers
at once (the container dying, out of memory) or SIGTERM to the master alone (``docker
stop``, a rolling update, a scale-down); later it starts it again on the same port. The
requests each replica answered or held, and when, come from nginx's access log
(``upstream=``, ``$upstream_response_time``, ``$msec``).

Times are in seconds from the end of the users' arrival (``t = 0``).
"""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

from .nginx import LogLine, Nginx, access_log
from .server import (
    Gunicorn,
    Managed,
    ServerError,
    children,
    cpu_seconds,
    machine_busy_seconds,
    read_file,
)
from .students import Crowd, Sample


class Replicas(Managed):
    """N gunicorn instances and nginx in front of them; a context manager."""

    def __init__(self, n: int = 3, *, workers: int | None = None,
                 threads: int | None = None, redis_url: str | None = None) -> None:
        self.workers, self.threads, self.redis_url = workers, threads, redis_url
        self.instances = [self._server(i) for i in range(n)]
        self.retired: list[Gunicorn] = []   # stopped instances, their logs
        self.killed_cpu = 0.0               # [s] their CPU time, up to their end
        self.nginx: Nginx | None = None

    def _server(self, i: int, port: int | None = None) -> Gunicorn:
        # as deploy/compose.yaml runs them: nginx in front (and the class rooms in one
        # Redis, when given)
        env = {"SUSPDASH_PROXIES": "1"}
        if self.redis_url:
            env["SUSPDASH_REDIS_URL"] = self.redis_url
        return Gunicorn(env, workers=self.workers, threads=self.threads, port=port,
                        log_prefix=f"replica{i}-")

    def start(self) -> None:
        for server in self.instances:   # all at once: the start-up is mostly imports
            server.launch()
        for server in self.instances:
            server.wait_ready()
        self.nginx = Nginx([server.port for server in self.instances])
        self.nginx.start()

    def addresses(self) -> list[str]:
        """host:port of each instance, as nginx's ``$upstream_addr`` writes it."""
        return [f"127.0.0.1:{server.port}" for server in self.instances]

    def busy(self, i: int) -> bool:
        """Whether a thread of a worker of instance i is running (computing an answer)
        right now: the requests run in the workers' threads, not their main thread."""
        for pid in self.instances[i].workers():
            try:
                tasks = os.listdir(f"/proc/{pid}/task")
            except OSError:
                continue
            if any(read_file(f"/proc/{pid}/task/{tid}/stat").rpartition(")")[2].split()[:1]
                   == ["R"] for tid in tasks):
                return True
        return False

    def wait_busy(self, i: int, busy_within: float) -> bool:
        """Waits up to ``busy_within`` [s] for a moment when a worker of instance i is
        computing; whether one is."""
        deadline = time.monotonic() + busy_within
        while not (busy := self.busy(i)) and time.monotonic() < deadline:
            time.sleep(0.001)
        return busy

    def kill(self, i: int) -> float:
        """SIGKILL to instance i's process group: the master and its workers at once.
        Returns when it was sent [s, monotonic]."""
        server = self.instances[i]
        self.killed_cpu += server.cpu_seconds()
        sent = time.monotonic()
        os.killpg(server.proc.pid, signal.SIGKILL)
        server.stop()                   # reaps it, keeps its log
        self.retired.append(server)
        return sent

    def terminate(self, i: int) -> float:
        """SIGTERM to instance i's master alone, as ``docker stop`` and Kubernetes send it
        to a container's first process; returns at once (:meth:`wait_exit` waits for the
        exit), with when it was sent [s, monotonic]."""
        sent = time.monotonic()
        os.kill(self.instances[i].proc.pid, signal.SIGTERM)
        return sent

    def wait_exit(self, i: int, timeout: float = 60.0) -> int | None:
        """Until instance i's master has exited (after ``timeout`` [s], stopped as
        :meth:`Gunicorn.stop` stops it); its CPU time counted up to then, its log kept.
        Its exit status."""
        server, cpu = self.instances[i], 0.0
        deadline = time.monotonic() + timeout
        while server.proc.poll() is None and time.monotonic() < deadline:
            cpu = server.cpu_seconds() or cpu   # /proc is gone once it is reaped
            with contextlib.suppress(subprocess.TimeoutExpired):
                server.proc.wait(timeout=0.02)
        self.killed_cpu += cpu
        code = server.stop()
        self.retired.append(server)
        return code

    def freeze(self, i: int, frozen: bool = True) -> None:
        """SIGSTOP (or, with ``frozen=False``, SIGCONT) to instance i's process group: a
        request sent to it meanwhile waits in its sockets, where :meth:`holding` sees it."""
        os.killpg(self.instances[i].proc.pid, signal.SIGSTOP if frozen else signal.SIGCONT)

    def holding(self) -> list[int]:
        """The instances with a request waiting unread in one of their connections
        (/proc/net/tcp: a connection to the instance's port with bytes in its receive
        queue), e.g. while frozen."""
        ports = {server.port: i for i, server in enumerate(self.instances)}
        found = set()
        for row in read_file("/proc/net/tcp").splitlines()[1:]:
            fields = row.split()
            local, state, queues = fields[1], fields[3], fields[4]
            port = int(local.rpartition(":")[2], 16)
            if port in ports and state == "01" and int(queues.partition(":")[2], 16) > 0:
                found.add(ports[port])
        return sorted(found)

    def restart(self, i: int) -> Gunicorn:
        """A new instance on the port of instance i (killed before); returns at once."""
        server = self._server(i, port=self.instances[i].port)
        server.launch()
        self.instances[i] = server
        return server

    def cpu_seconds(self) -> tuple[float, float]:
        """CPU time of the instances (the killed ones' until their kill), and of nginx [s]."""
        servers = self.killed_cpu + sum(server.cpu_seconds() for server in self.instances)
        proxy = 0.0
        if self.nginx is not None and self.nginx.proc is not None:
            pid = self.nginx.proc.pid
            proxy = cpu_seconds(pid, reaped=True) + sum(cpu_seconds(p) for p in children(pid))
        return servers, proxy

    def stop(self) -> None:
        if self.nginx is not None:
            self.nginx.stop()
        for server in self.instances:
            server.stop()


#: [s] how far apart nginx's clock ($msec, milliseconds, cached per event loop turn) and
#: the moment a signal was sent may be when telling whether a request spanned it
CLOCK_SLACK = 0.01


@dataclass
class ScaleRun:
    """What one run saw: the users' samples, nginx's log, the fault and the restart."""

    users: int
    interval: float            # [s] between a user's requests
    duration: float            # [s] of load after the users' arrival, at most
    addresses: list[str]       # host:port of each instance
    samples: list[Sample]
    log: list[LogLine]
    t0: float                  # [s, monotonic] the users have arrived: t = 0
    wall0: float               # [s since the epoch] at t0 (nginx's $msec)
    t_end: float               # [s, monotonic] the users were told to stop
    ticks: int
    late: int
    failures: list[str]
    killed: int | None = None  # the instance stopped (and perhaps restarted)
    signal: str = ""           # what stopped it: "SIGKILL" or "SIGTERM"
    # "kill" (the signal sent), "exit" (SIGTERM: the master exited), "restart", "ready",
    # "back" (the restarted one answered through nginx) → t [s]; "busy at the kill":
    # whether a worker was computing; "exit status"
    events: dict = field(default_factory=dict)
    # [s] "servers", "nginx", "client" (this process), "machine" (all), "seconds" (wall)
    cpu: dict = field(default_factory=dict)
    nginx_errors: str = ""

    # ------------------------------------------------------------------ the users' side
    def window(self) -> list[Sample]:
        """The slider callbacks sent in the measured window (after the arrival)."""
        return [s for s in self.samples if s.kind == "callback" and self.t0 <= s.t0 < self.t_end]

    def errors(self) -> list[Sample]:
        """Every request of the run a user saw fail: no answer, or not the app's answer."""
        return [s for s in self.samples if not s.ok]

    def retried(self) -> list[Sample]:
        """Requests the users had to send again (a connection nginx cut)."""
        return [s for s in self.samples if s.retried]

    def failed(self) -> list[Sample]:
        """Requests a browser would have seen fail: errors, and those sent again (a cut
        answer, which a browser does not send again)."""
        return [s for s in self.samples if not s.ok or s.retried]

    # -------------------------------------------------------------------- nginx's side
    def t_of(self, line: LogLine) -> float:
        """A log line's time on the run's clock [s]."""
        return line.msec - self.wall0

    def window_log(self, start: float = 0.0, end: float | None = None) -> list[LogLine]:
        """The lines of answers completed from ``start`` to ``end`` [s] (by default the
        measured window)."""
        end = self.t_end - self.t0 if end is None else end
        return [x for x in self.log if start <= self.t_of(x) < end]

    def served(self, start: float = 0.0, end: float | None = None) -> list[int]:
        """Requests answered by each instance (the last replica tried), from ``start`` to
        ``end`` [s] (by default the measured window)."""
        counts = dict.fromkeys(self.addresses, 0)
        for line in self.window_log(start, end):
            if line.answered_by in counts:
                counts[line.answered_by] += 1
        return [counts[a] for a in self.addresses]

    def shares(self, start: float = 0.0, end: float | None = None) -> list[float]:
        served = self.served(start, end)
        return [n / max(sum(served), 1) for n in served]

    def passed_on(self) -> int:
        """Requests nginx sent to a second replica after the first failed."""
        return sum(len(x.upstreams) > 1 for x in self.log)

    def held(self) -> list[LogLine]:
        """The requests the stopped instance held when the signal came: nginx had sent
        them to it (its attempt had begun) and had not had their whole answer."""
        if self.killed is None or "kill" not in self.events:
            return []
        address, t = self.addresses[self.killed], self.wall0 + self.events["kill"]
        return [x for x in self.log if any(
            a == address and start <= t + CLOCK_SLACK and end >= t - CLOCK_SLACK
            for a, start, end in x.attempts())]

    def answered_by_after(self, t: float) -> list[LogLine]:
        """Answers the stopped instance gave to requests that came after t [s] (an answer
        it gave before can reach a slow reader later)."""
        address = self.addresses[self.killed]
        return [x for x in self.log if x.answered_by == address and x.began - self.wall0 > t]

    def statuses(self) -> dict[int, int]:
        out: dict[int, int] = {}
        for line in self.log:
            out[line.status] = out.get(line.status, 0) + 1
        return dict(sorted(out.items()))

    def served_again(self) -> float | None:
        """Seconds from the restart to the first answer of the restarted instance."""
        if self.killed is None or "restart" not in self.events:
            return None
        address, t_restart = self.addresses[self.killed], self.events["restart"]
        times = [self.t_of(x) for x in self.log if x.answered_by == address
                 and x.status == 200 and self.t_of(x) >= t_restart]
        return min(times) - t_restart if times else None


class _Fault:
    """Instance 0 stopped by ``sig`` at t0 + kill_at and started again at t0 + restart_at,
    in a thread of its own; the times [s from t0] go into :attr:`events`."""

    def __init__(self, replicas: Replicas, t0: float, wall0: float, kill_at: float | None,
                 restart_at: float | None, sig: int) -> None:
        self.replicas, self.t0, self.wall0 = replicas, t0, wall0
        self.kill_at, self.restart_at, self.sig = kill_at, restart_at, sig
        self.events: dict = {}
        self.done = threading.Event()   # the run is over: stop watching
        self.thread = threading.Thread(target=self.run, name="fault", daemon=True)

    def now(self) -> float:
        return time.monotonic() - self.t0

    def wait_until(self, t: float) -> bool:
        """Until t0 + t [s]; False when the run ended first."""
        return not self.done.wait(max(0.0, self.t0 + t - time.monotonic()))

    def run(self) -> None:
        ev, replicas = self.events, self.replicas
        if self.kill_at is None or not self.wait_until(self.kill_at):
            return
        # at a moment when it is computing: the signal finds a request in flight
        ev["busy at the kill"] = replicas.wait_busy(0, busy_within=1.0)
        if self.sig == signal.SIGKILL:
            ev["kill"] = replicas.kill(0) - self.t0
        else:
            ev["kill"] = replicas.terminate(0) - self.t0
            ev["exit status"] = replicas.wait_exit(0)
            ev["exit"] = self.now()
        if self.restart_at is None or not self.wait_until(self.restart_at):
            return
        server = replicas.restart(0)
        ev["restart"] = self.now()
        try:
            server.wait_ready()
        except ServerError as err:
            ev["restart failed"] = str(err)
            return
        ev["ready"] = self.now()
        self.watch_back(f"127.0.0.1:{server.port}")

    def watch_back(self, address: str) -> None:
        """Until nginx's log shows an answer of ``address`` since the restart: "back"."""
        since, offset = self.wall0 + self.events["restart"], 0
        while not self.done.is_set():
            text = self.replicas.nginx.access_log_text()
            complete = text.rfind("\n", offset) + 1
            lines, offset = access_log(text[offset:complete]), max(offset, complete)
            if any(x.answered_by == address and x.status == 200 and x.msec >= since
                   for x in lines):
                self.events["back"] = self.now()
                return
            self.done.wait(0.05)


def run_scale(users: int, *, duration: float, interval: float = 0.2, ramp: float = 2.0,
              kill_at: float | None = None, sig: int = signal.SIGKILL,
              restart_at: float | None = None,
              until: Callable[[dict, float], bool] | None = None,
              instances: int = 3, sources: list[str] | None = None,
              workers: int | None = None, threads: int | None = None) -> ScaleRun:
    """``users`` simulated students through nginx to ``instances`` replicas for
    ``duration`` seconds after their arrival (over ``ramp`` s).

    With ``kill_at``, instance 0 gets ``sig`` then (at the first moment within 1 s when
    it is computing an answer): SIGKILL to its master and workers, or SIGTERM to its
    master (then the run waits for its exit); with ``restart_at``, it is started again
    then (after its exit). With ``until``, the load ends as soon as ``until(events, t)``
    is true (``events`` as :attr:`ScaleRun.events`, ``t`` the run's time), at the latest
    after ``duration``."""
    if restart_at is not None and (kill_at is None or restart_at <= kill_at):
        raise ValueError(f"restart_at must come after kill_at, got {kill_at}, {restart_at}")
    if sig not in (signal.SIGKILL, signal.SIGTERM):
        raise ValueError(f"sig must be SIGKILL or SIGTERM, got {sig!r}")
    with Replicas(instances, workers=workers, threads=threads) as replicas:
        addresses = replicas.addresses()
        crowd = Crowd(replicas.nginx.port, users, interval, ramp, sources=sources)
        crowd.start()
        fault = None
        try:
            time.sleep(ramp + 1.0)          # every user has opened its page
            t0, wall0 = time.monotonic(), time.time()
            cpu0, client0 = replicas.cpu_seconds(), time.process_time()
            machine0 = machine_busy_seconds()
            fault = _Fault(replicas, t0, wall0, kill_at, restart_at, sig)
            fault.thread.start()
            while (t := time.monotonic()) < t0 + duration:
                if until is not None and until(dict(fault.events), t - t0):
                    break
                time.sleep(min(0.05, t0 + duration - t))
            t_end = time.monotonic()
        finally:
            crowd.finish()
            if fault is not None:
                fault.done.set()
                fault.thread.join(timeout=90)
        servers, proxy = replicas.cpu_seconds()
        cpu = {"servers": servers - cpu0[0], "nginx": proxy - cpu0[1],
               "client": time.process_time() - client0,
               "machine": machine_busy_seconds() - machine0,
               "seconds": time.monotonic() - t0}
        replicas.nginx.stop()           # the whole access log, flushed
        log = access_log(replicas.nginx.final_access_log)
        nginx_errors = replicas.nginx.final_error_log
    return ScaleRun(users, interval, duration, addresses, crowd.samples(), log, t0, wall0,
                    t_end, sum(u.ticks for u in crowd.users), sum(u.late for u in crowd.users),
                    crowd.failures(), 0 if kill_at is not None else None,
                    signal.Signals(sig).name if kill_at is not None else "", fault.events,
                    cpu, nginx_errors)

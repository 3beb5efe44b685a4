"""The servers the tests, benchmarks and checks talk to.

:class:`Gunicorn` runs the production server exactly as the image does: the Dockerfile's
CMD (``gunicorn --config /app/gunicorn.conf.py --no-control-socket app:server``) from the
repository root (the image's WORKDIR /app), with the ENV lines of the Dockerfile that
matter outside the image, on a free 127.0.0.1 port instead of 0.0.0.0:8050.
tests/test_harness.py checks the command against the Dockerfile.

:func:`serve_in_thread` serves a WSGI app (``app.server``) with werkzeug in a thread of
this process: what the browser tests and the screenshot use.
"""

from __future__ import annotations

import contextlib
import http.client
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from . import HarnessError

#: The repository: app.py, gunicorn.conf.py and the Dockerfile are here (the image's /app).
ROOT = Path(__file__).resolve().parents[1]
#: The Dockerfile's CMD, word for word (its WORKDIR is /app).
DOCKER_CMD = ("gunicorn", "--config", "/app/gunicorn.conf.py", "--no-control-socket",
              "app:server")
#: The Dockerfile's ENV that still matters here (PATH and PIP_* are the image's own; the
#: address and port are set per server).
DOCKER_ENV = {"PYTHONDONTWRITEBYTECODE": "1", "PYTHONUNBUFFERED": "1"}
#: The image's precompressed scripts (ENV SUSPDASH_PRECOMPRESSED_DIR=/app/.precompressed),
#: in the checkout served: made by :func:`precompress` (the image makes them when built).
PRECOMPRESSED = ".precompressed"
#: Inherited variables that would change the app or gunicorn: never passed on (a caller
#: sets what it wants through ``env``).
UNINHERITED_PREFIX = "SUSPDASH_"
UNINHERITED = ("DASH_DEBUG", "GUNICORN_CMD_ARGS")


class ServerError(HarnessError):
    """The server did not start, or exited when it should not have."""


def command(root: Path = ROOT) -> list[str]:
    """DOCKER_CMD for a checkout (this one by default): this Python's gunicorn, /app → root."""
    cmd = [sys.executable, "-m", "gunicorn"]
    for word in DOCKER_CMD[1:]:
        cmd.append(str(root / word[len("/app/"):]) if word.startswith("/app/") else word)
    return cmd


def precompress(root: Path = ROOT) -> None:
    """The Dockerfile's ``RUN python3 -m suspdash.ui.static``, in the checkout ``root``:
    the page's scripts at Brotli 11 where :class:`Gunicorn` tells the app they are (a file
    compressed before is kept: its name is its content's hash). A revision without that
    module (its image had no such step) is served as it was."""
    if not (Path(root) / "suspdash" / "ui" / "static.py").exists():
        return
    subprocess.run([sys.executable, "-m", "suspdash.ui.static", str(Path(root) / PRECOMPRESSED)],
                   cwd=root, check=True, capture_output=True, timeout=600)


def free_port() -> int:
    """A TCP port free on 127.0.0.1 right now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def url_prefix(env: dict) -> str:
    """The path the app is served under, as the image's HEALTHCHECK reads it: '/' or '/x/'."""
    return (env.get("SUSPDASH_URL_PREFIX", "/").strip() or "/").rstrip("/") + "/"


def _die_with_parent() -> None:
    """In the child before exec (Linux): SIGTERM when the parent dies, even by SIGKILL."""
    try:
        import ctypes
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)   # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def _raise_exit(signum, frame):
    raise SystemExit(128 + signum)   # runs every `finally`: the servers are stopped


def exit_on_signals(signals=(signal.SIGTERM, signal.SIGHUP)) -> None:
    """Turn SIGTERM and SIGHUP into SystemExit, so every ``finally`` (server.stop()) runs.

    For scripts; pytest handles its own signals."""
    for sig in signals:
        signal.signal(sig, _raise_exit)


def read_file(path: str) -> str:
    """The text of a file; "" when it is unreadable (a /proc entry of a process now gone)."""
    try:
        with open(path) as f:
            return f.read()
    except OSError:
        return ""


def children(pid: int) -> list[int]:
    """Processes whose parent is ``pid`` (gunicorn's workers), from /proc."""
    out = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            stat = read_file(f"/proc/{entry}/stat")
            # the command may hold spaces and parentheses: fields follow the last ')'
            fields = stat.rpartition(")")[2].split()
            if len(fields) > 1 and fields[1] == str(pid):
                out.append(int(entry))
    return sorted(out)


def cpu_seconds(pid: int, reaped: bool = False) -> float:
    """User + system CPU time of a process [s] (with ``reaped``: and of its reaped
    children, e.g. a killed worker)."""
    fields = read_file(f"/proc/{pid}/stat").rpartition(")")[2].split()
    if len(fields) < 15:
        return 0.0
    ticks = int(fields[11]) + int(fields[12])
    if reaped:
        ticks += int(fields[13]) + int(fields[14])
    return ticks / os.sysconf("SC_CLK_TCK")


def machine_busy_seconds() -> float:
    """CPU time the whole machine has been busy since boot, all cores [s] (/proc/stat)."""
    fields = [int(x) for x in read_file("/proc/stat").split("\n", 1)[0].split()[1:]]
    idle = fields[3] + (fields[4] if len(fields) > 4 else 0)   # idle + iowait
    guest = sum(fields[8:10])   # already counted in user and nice
    return (sum(fields) - idle - guest) / os.sysconf("SC_CLK_TCK")


def stop_group(proc: subprocess.Popen, sig: int, timeout: float) -> int | None:
    """``sig`` to the process group of ``proc`` (a session leader), SIGKILL to the group
    if it has not exited after ``timeout`` s; SIGKILL at once if ``proc`` had already died
    (its children may live on). Returns its exit status."""
    try:
        if proc.poll() is not None:
            os.killpg(proc.pid, signal.SIGKILL)   # workers of a master that died
        else:
            os.killpg(proc.pid, sig)
            try:
                proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait(timeout=5)
    except (ProcessLookupError, PermissionError):
        pass
    return proc.poll()


class Managed:
    """A server started on entering a ``with`` block and stopped on leaving it, also when
    its start fails half-way (``start``/``stop`` are the subclass's)."""

    def __enter__(self):
        try:
            self.start()
        except BaseException:
            self.stop()
            raise
        return self

    def __exit__(self, *exc) -> None:
        self.stop()


class Gunicorn(Managed):
    """The production server, in its own process group, its output in a temporary file.

    ``env`` is added to the inherited environment, from which SUSPDASH_*, DASH_DEBUG
    and GUNICORN_CMD_ARGS are removed first; ``workers``/``threads`` set
    SUSPDASH_WORKERS/SUSPDASH_THREADS (else gunicorn.conf.py's defaults, 2 × 4); ``port``
    (else a free one) is where it listens on 127.0.0.1, e.g. the port of a replica that
    was killed, restarted; ``root`` is the checkout served (another revision's, for a
    benchmark's baseline).
    :meth:`start` returns once ``GET <prefix>health`` answers 200 and every worker is up
    (:meth:`launch` and :meth:`wait_ready` are its two halves, to start several at once);
    :meth:`stop` stops it (SIGTERM, then SIGKILL), also a master that died, and keeps the
    whole log in :attr:`final_log` and the exit status in :attr:`returncode`. As a context
    manager it starts and stops.
    """

    def __init__(self, env: dict | None = None, *, workers: int | None = None,
                 threads: int | None = None, log_prefix: str = "gunicorn-",
                 port: int | None = None, root: Path = ROOT) -> None:
        self.port = port or free_port()
        self.root = Path(root)
        self.cmd = command(self.root)
        self.env = {k: v for k, v in os.environ.items()
                    if not k.startswith(UNINHERITED_PREFIX) and k not in UNINHERITED}
        self.env.update(DOCKER_ENV, SUSPDASH_BIND_HOST="127.0.0.1",
                        SUSPDASH_PORT=str(self.port),
                        SUSPDASH_PRECOMPRESSED_DIR=str(self.root / PRECOMPRESSED))
        if workers is not None:
            self.env["SUSPDASH_WORKERS"] = str(workers)
        if threads is not None:
            self.env["SUSPDASH_THREADS"] = str(threads)
        self.env.update(env or {})
        self.log = tempfile.NamedTemporaryFile(prefix=log_prefix, suffix=".log")
        self.final_log = ""
        self.proc: subprocess.Popen | None = None
        self.returncode: int | None = None

    @property
    def base(self) -> str:
        """http://127.0.0.1:PORT (without the URL prefix)."""
        return f"http://127.0.0.1:{self.port}"

    @property
    def prefix(self) -> str:
        return url_prefix(self.env)

    def start(self, timeout: float = 60.0) -> None:
        self.launch()
        self.wait_ready(timeout)

    def launch(self) -> None:
        """Start the master (it then forks its workers); returns at once."""
        self.proc = subprocess.Popen(self.cmd, cwd=self.root, env=self.env, stdout=self.log,
                                     stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                     start_new_session=True, preexec_fn=_die_with_parent)

    def wait_ready(self, timeout: float = 60.0) -> None:
        """Until ``GET <prefix>health`` answers 200 and every worker is up (ServerError
        if the master exits or ``timeout`` passes first)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise ServerError(f"gunicorn exited with status {self.proc.returncode} at "
                                  "start-up:\n" + self.tail())
            try:
                conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=2)
                conn.request("GET", self.prefix + "health")
                status = conn.getresponse().status
                conn.close()
                if status == 200 and len(self.workers()) >= self.expected_workers():
                    return
            except OSError:
                pass
            time.sleep(0.1)
        raise ServerError(f"GET {self.prefix}health did not answer 200 within {timeout:.0f} s:"
                          "\n" + self.tail())

    def expected_workers(self) -> int:
        return int(self.env.get("SUSPDASH_WORKERS", "2"))

    def workers(self) -> list[int]:
        """The worker processes' ids (the master's children)."""
        return children(self.proc.pid) if self.proc else []

    def cpu_seconds(self) -> float:
        """CPU time of the master (and its reaped workers) and of the live workers [s];
        0 once it has stopped."""
        if self.proc is None or self.returncode is not None:
            return 0.0
        return cpu_seconds(self.proc.pid, reaped=True) + sum(
            cpu_seconds(p) for p in self.workers())

    def log_text(self) -> str:
        if self.log.closed:
            return self.final_log
        self.log.flush()
        return Path(self.log.name).read_text(errors="replace")

    def tail(self, n: int = 30) -> str:
        return "\n".join(self.log_text().splitlines()[-n:])

    def stop(self, timeout: float = 15.0) -> int | None:
        """SIGTERM to the process group (master and workers), SIGKILL if it lingers.

        The group is the one :meth:`start` created (start_new_session): its id is the
        master's pid, and a group id is not reused while any of its members lives.
        Returns the master's exit status (None if it never ran); a second call does
        nothing more.
        """
        if self.proc is not None and self.returncode is None:
            self.returncode = stop_group(self.proc, signal.SIGTERM, timeout)
        if not self.log.closed:
            self.final_log = self.log_text()   # the whole log, shutdown included
            self.log.close()
        return self.returncode


@contextlib.contextmanager
def serve_in_thread(wsgi_app, name: str = "dash-test-server"):
    """``http://127.0.0.1:PORT`` of ``wsgi_app`` served by werkzeug in a thread (threaded,
    no access log: errors are still logged) for as long as the ``with`` block lasts."""
    from werkzeug.serving import WSGIRequestHandler, make_server

    class QuietHandler(WSGIRequestHandler):
        def log_request(self, code="-", size="-"):
            pass

    server = make_server("127.0.0.1", 0, wsgi_app, threaded=True, request_handler=QuietHandler)
    thread = threading.Thread(target=server.serve_forever, name=name, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_port}"
    finally:
        server.shutdown()
        thread.join(timeout=10)
        server.server_close()


def main(argv=None) -> int:
    import argparse

    ap = argparse.ArgumentParser(description="Helpers of the harness for shell scripts.")
    ap.add_argument("--free-port", action="store_true",
                    help="print a TCP port free on 127.0.0.1 right now")
    args = ap.parse_args(argv)
    if args.free_port:
        print(free_port())
    return 0


if __name__ == "__main__":
    sys.exit(main())

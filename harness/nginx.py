"""Debian's nginx running the shipped deploy/nginx.conf, adapted in ports and paths only.

:func:`adapt` rewrites exactly these lines of the shipped file and nothing else:

- ``listen 8080;`` → ``listen 127.0.0.1:PORT;`` (a free port, loopback only);
- the upstream's ``server suspdash:8050 <parameters>;`` → one such line per local
  replica, ``server 127.0.0.1:PORT <the same parameters>;``;
- the files nginx writes (``pid``, ``error_log``, ``access_log``, the ``*_temp_path``
  and ``proxy_cache_path`` directories) → the same names in a run directory:
  ``/tmp/x`` → ``RUN/x``, ``/dev/stdout`` and ``/dev/stderr`` → ``RUN/access.log``,
  ``RUN/error.log`` (their other parameters, e.g. the log format, stay).

tests/test_scale.py checks that against the shipped file with a tokenizer of its own.
:class:`Nginx` runs it as the nginx image does (``nginx -g 'daemon off;'``), and
:func:`access_log` reads its log format back.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from . import HarnessError
from .server import ROOT, Managed, _die_with_parent, free_port, stop_group

SHIPPED = ROOT / "deploy" / "nginx.conf"
#: Debian's nginx (scripts/system-packages.sh installs it for make test).
NGINX = "/usr/sbin/nginx"
#: Directives whose first parameter is a file or directory nginx writes.
PATH_DIRECTIVES = ("pid", "error_log", "access_log", "client_body_temp_path",
                   "proxy_temp_path", "fastcgi_temp_path", "uwsgi_temp_path", "scgi_temp_path",
                   "proxy_cache_path")
#: Where the container's logs go, and the file each becomes here.
STREAMS = {"/dev/stdout": "access.log", "/dev/stderr": "error.log"}

_DIRECTIVE = re.compile(r"^(?P<indent>\s*)(?P<name>[a-z_]+)\s+(?P<args>[^;{}#]*?)\s*;"
                        r"(?P<rest>\s*(#.*)?)$")


class NginxError(HarnessError):
    """nginx did not start, or the shipped config no longer has a line the adaptation
    rewrites."""


def nginx_path() -> str | None:
    """Debian's nginx binary, or None when it is not installed."""
    return NGINX if os.access(NGINX, os.X_OK) else shutil.which("nginx")


def _moved(path: str, run_dir: Path) -> str:
    if path in STREAMS:
        return str(run_dir / STREAMS[path])
    if path.startswith("/tmp/"):
        return str(run_dir / path[len("/tmp/"):])
    raise NginxError(f"deploy/nginx.conf writes {path!r}: not under /tmp nor a stream, so "
                     "the adaptation does not know where to move it")


def adapt(text: str, *, listen: int, upstreams: list[int], run_dir: Path) -> str:
    """The shipped config ``text`` with nginx on 127.0.0.1:``listen``, the upstream on
    127.0.0.1:``upstreams`` and its files in ``run_dir`` (see the module's docstring)."""
    out, seen = [], {"listen": 0, "upstream server": 0}
    in_upstream = False
    for line in text.splitlines():
        stripped = line.split("#", 1)[0].strip()
        if re.match(r"upstream\s+\S+\s*\{", stripped):
            in_upstream = True
        elif in_upstream and stripped == "}":
            in_upstream = False
        m = _DIRECTIVE.match(line)
        if m is None:
            out.append(line)
            continue
        indent, name, args, rest = m["indent"], m["name"], m["args"].split(), m["rest"]
        if name == "listen":
            seen["listen"] += 1
            out.append(f"{indent}listen {' '.join([f'127.0.0.1:{listen}', *args[1:]])};{rest}")
        elif name == "server" and in_upstream:
            seen["upstream server"] += 1
            out.extend(f"{indent}server {' '.join([f'127.0.0.1:{port}', *args[1:]])};{rest}"
                       for port in upstreams)
        elif name in PATH_DIRECTIVES:
            seen[name] = seen.get(name, 0) + 1
            moved = [_moved(args[0], run_dir), *args[1:]]
            out.append(f"{indent}{name} {' '.join(moved)};{rest}")
        else:
            out.append(line)
    missing = [k for k in ("listen", "upstream server", *PATH_DIRECTIVES) if not seen.get(k)]
    twice = [k for k in ("listen", "upstream server") if seen[k] > 1]
    if missing or twice:
        raise NginxError(f"deploy/nginx.conf: expected one listen and one upstream server line "
                         f"and each of {', '.join(PATH_DIRECTIVES)}; missing {missing}, more "
                         f"than one {twice}")
    return "\n".join(out) + "\n"


@dataclass(frozen=True)
class LogLine:
    """One line of the shipped ``suspdash`` log format."""

    msec: float                  # [s since the epoch] when the answer was complete
    method: str
    path: str
    status: int
    upstreams: tuple[str, ...]   # the replicas tried, in order (the last one answered)
    upstream_statuses: tuple[str, ...]
    upstream_times: tuple[float, ...] = ()   # [s] spent on each of them
    cache: str = "-"             # HIT: a shared answer given; MISS: asked for; "-": neither
    request_time: float = 0.0    # [s] from the request's first byte to the answer's last

    @property
    def began(self) -> float:
        """When the request came [s since the epoch] (``$msec`` less ``$request_time``)."""
        return self.msec - self.request_time

    @property
    def answered_by(self) -> str | None:
        return self.upstreams[-1] if self.upstreams else None

    def attempts(self) -> list[tuple[str, float, float]]:
        """(replica, start, end) [s since the epoch] of each replica tried, counted back
        from the end of the last one (``$msec``), each as long as its
        ``$upstream_response_time`` (nginx moves to the next at once)."""
        out, end = [], self.msec
        times = self.upstream_times or (0.0,) * len(self.upstreams)
        for address, seconds in reversed(list(zip(self.upstreams, times, strict=True))):
            out.append((address, end - seconds, end))
            end -= seconds
        return out[::-1]


_LOG = re.compile(r'^\S+ \[\S+\] (?P<msec>[\d.]+) "(?P<method>\S+) (?P<path>\S+) [^"]*" '
                  r"(?P<status>\d{3}) \d+ rt=(?P<rt>[\d.]+) upstream=(?P<up>.*?) us=(?P<us>.*?) "
                  r"ut=(?P<ut>.*?) cache=(?P<cache>\S+)$")


def _list(text: str) -> tuple[str, ...]:
    """The entries of an upstream variable: "a, b" when nginx tried two; "a : b" when an
    internal redirect took it on; "-" when it tried none."""
    return tuple(u for u in re.split(r",\s*|\s+:\s+", text.strip()) if u and u != "-")


def access_log(text: str) -> list[LogLine]:
    """The lines of an access log in the shipped format (NginxError on any other line)."""
    out = []
    for line in text.splitlines():
        m = _LOG.match(line)
        if m is None:
            raise NginxError(f"not a line of the shipped log format: {line[:200]!r}")
        ups = _list(m["up"])
        times = tuple(float(t) for t in _list(m["ut"]))
        out.append(LogLine(float(m["msec"]), m["method"], m["path"], int(m["status"]), ups,
                           _list(m["us"]), times if len(times) == len(ups) else (),
                           m["cache"], float(m["rt"])))
    return out


class Nginx(Managed):
    """Debian's nginx with the shipped config adapted to 127.0.0.1 ports and a run
    directory of its own; the image's command (``nginx -g 'daemon off;'``) in the
    foreground, in its own process group. A context manager, like ``Gunicorn``."""

    def __init__(self, upstreams: list[int], config: Path = SHIPPED) -> None:
        binary = nginx_path()
        if binary is None:
            raise NginxError("nginx is not installed: scripts/system-packages.sh nginx")
        self.port = free_port()
        self.upstreams = list(upstreams)
        # workers run as nobody when started as root: they must reach their temp dirs
        self.dir = Path(tempfile.mkdtemp(prefix="suspdash-nginx-"))
        self.dir.chmod(0o755)
        self.conf = self.dir / "nginx.conf"
        self.conf.write_text(adapt(config.read_text(), listen=self.port,
                                   upstreams=self.upstreams, run_dir=self.dir))
        self.cmd = [binary, "-p", str(self.dir), "-c", str(self.conf), "-g", "daemon off;"]
        self.proc: subprocess.Popen | None = None
        self.returncode: int | None = None
        self.final_access_log = ""
        self.final_error_log = ""

    def _read(self, name: str) -> str:
        path = self.dir / name
        return path.read_text(errors="replace") if path.exists() else ""

    def access_log_text(self) -> str:
        return self._read("access.log") if self.dir.exists() else self.final_access_log

    def error_log_text(self) -> str:
        return self._read("error.log") if self.dir.exists() else self.final_error_log

    def start(self, timeout: float = 20.0) -> None:
        """Start nginx; returns once it accepts connections on its port."""
        import socket

        with open(self.dir / "stderr.log", "wb") as err:
            self.proc = subprocess.Popen(self.cmd, stdin=subprocess.DEVNULL, stdout=err,
                                         stderr=subprocess.STDOUT, start_new_session=True,
                                         preexec_fn=_die_with_parent)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise NginxError(f"nginx exited with status {self.proc.returncode} at start-up:"
                                 f"\n{self._read('stderr.log')}{self._read('error.log')}")
            try:
                socket.create_connection(("127.0.0.1", self.port), timeout=1).close()
                return
            except OSError:
                time.sleep(0.05)
        raise NginxError(f"nginx did not listen on 127.0.0.1:{self.port} within {timeout:.0f} s")

    def stop(self, timeout: float = 10.0) -> int | None:
        """SIGQUIT (finish what is in flight, then exit), SIGKILL to the group if it
        lingers; the logs are kept (:attr:`final_access_log`, :attr:`final_error_log`)
        and the run directory removed. A second call does nothing more."""
        if self.proc is not None and self.returncode is None:
            self.returncode = stop_group(self.proc, signal.SIGQUIT, timeout)
        if self.dir.exists():
            self.final_access_log = self._read("access.log")
            self.final_error_log = self._read("error.log") + self._read("stderr.log")
            shutil.rmtree(self.dir, ignore_errors=True)
        return self.returncode

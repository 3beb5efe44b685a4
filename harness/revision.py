"""Another revision of this repository, checked out to a temporary directory.

For benchmarks that compare the current code with a baseline in the same run
(``--baseline REV``): the baseline's own app.py, suspdash/ and gunicorn.conf.py are
served from there (:class:`harness.server.Gunicorn` with ``root=``), beside the
current code's server (:func:`side_by_side`).
"""

from __future__ import annotations

import contextlib
import subprocess
import sys
import tempfile
from pathlib import Path

from . import HarnessError
from .server import ROOT, Gunicorn, precompress


class RevisionError(HarnessError):
    """The revision is not in this repository (or git failed)."""


def resolve(rev: str) -> str:
    """The full commit id of ``rev``."""
    run = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--verify", rev + "^{commit}"],
                         capture_output=True, text=True)
    if run.returncode:
        raise RevisionError(f"no revision {rev!r} in {ROOT}: {run.stderr.strip()}")
    return run.stdout.strip()


@contextlib.contextmanager
def checkout(rev: str):
    """The tree of ``rev`` in a temporary directory (``git archive``), removed afterwards."""
    commit = resolve(rev)
    with tempfile.TemporaryDirectory(prefix=f"suspdash-{commit[:7]}-") as tmp:
        archive = subprocess.Popen(["git", "-C", str(ROOT), "archive", commit],
                                   stdout=subprocess.PIPE)
        untar = subprocess.run(["tar", "-x", "-C", tmp], stdin=archive.stdout,
                               capture_output=True)
        archive.stdout.close()
        if archive.wait() or untar.returncode:
            raise RevisionError(f"git archive {commit[:7]} failed: {untar.stderr[-300:]!r}")
        yield Path(tmp)


def side_by_side(stack: contextlib.ExitStack, baseline: str | None,
                 log_prefix: str) -> list[tuple[str, Gunicorn]]:
    """("current", server) of this checkout and, with ``baseline``, ("baseline <commit>",
    server) of that revision checked out, each as the image runs it (2 workers × 4
    threads, its scripts precompressed as the image's build does), started; ``stack``
    stops them (and removes the checkout) on leaving."""
    servers = [("current", Gunicorn(workers=2, threads=4, log_prefix=f"{log_prefix}-gunicorn-"))]
    stack.callback(servers[0][1].stop)
    if baseline:
        commit = resolve(baseline)
        root = stack.enter_context(checkout(commit))
        server = Gunicorn(workers=2, threads=4, root=root, log_prefix=f"{log_prefix}-baseline-")
        stack.callback(server.stop)
        servers.append((f"baseline {commit[:7]}", server))
    for _, server in servers:
        precompress(server.root)
        server.start()
    return servers


def baseline_argument(parser, rev: str | None) -> None:
    """``parser.error`` (exit status 2) unless ``rev`` is None or names a commit here."""
    if rev is not None:
        try:
            resolve(rev)
        except RevisionError as err:
            parser.error(f"--baseline: {err}")


def failed(err: HarnessError, servers: list[tuple[str, Gunicorn]]) -> int:
    """Say why a benchmark failed, with the last lines of each server's log; exit status 1."""
    logs = "\n".join(f"last lines of {s.root}'s gunicorn log:\n{s.tail(15)}"
                     for _, s in servers)
    print(f"\nFAILED: {err}\n{logs}", file=sys.stderr)
    return 1

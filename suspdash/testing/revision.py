"""Another revision of this repository, checked out to a temporary directory.

For benchmarks that compare the current code with a baseline in the same run
(``--baseline REV``): the baseline's own app.py, suspdash/ and gunicorn.conf.py are
served from there (:class:`suspdash.testing.server.Gunicorn` with ``root=``).
"""

from __future__ import annotations

import contextlib
import subprocess
import tempfile
from pathlib import Path

from . import HarnessError
from .server import ROOT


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

"""The benchmarks' command lines and the baseline checkout they serve.

Every bench script answers --help (run as a user runs it: its own process).
bench/cpu.py, bench/latency.py and bench/lighthouse.py take a baseline revision when
asked; one that is not in the repository is an argument error, before any server starts.
harness.revision checks a revision out to a temporary directory holding that
revision's own app, and removes it afterwards.
"""

from __future__ import annotations

import subprocess
import sys

import pytest

from harness import revision
from harness.server import ROOT

BENCHES = ("core", "cpu", "family", "latency", "lighthouse", "load", "scale", "classroom",
           "equations", "tabs")
WITH_BASELINE = ("cpu", "latency", "lighthouse", "equations", "tabs")


def _git(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True, text=True)


def _bench(name: str, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(ROOT / "bench" / f"{name}.py"), *args],
                          capture_output=True, text=True, cwd=ROOT, timeout=120)


needs_git = pytest.mark.skipif(_git("rev-parse", "HEAD").returncode != 0,
                               reason="not a git checkout")


@pytest.mark.parametrize("bench", BENCHES)
def test_every_bench_answers_help(bench):
    run = _bench(bench, "--help")
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("usage:")
    assert ("--baseline" in run.stdout) == (bench in WITH_BASELINE)


@needs_git
@pytest.mark.parametrize("bench", WITH_BASELINE)
def test_an_unknown_baseline_is_an_argument_error(bench):
    run = _bench(bench, "--baseline", "no-such-revision")
    assert run.returncode == 2
    assert "--baseline" in run.stderr and "no-such-revision" in run.stderr


@needs_git
def test_a_revision_is_checked_out_with_its_own_app():
    with revision.checkout("HEAD") as root:
        for name in ("app.py", "gunicorn.conf.py", "suspdash/ui/serving.py"):
            assert (root / name).read_text() == _git("show", f"HEAD:{name}").stdout, name
    assert not root.exists()


@pytest.mark.parametrize("bench", ["latency", "tabs"])
def test_a_cpu_throttle_below_one_is_an_argument_error(bench):
    run = _bench(bench, "--cpu-throttle", "0.5")
    assert run.returncode == 2 and "--cpu-throttle" in run.stderr


def test_a_steps_phases_come_from_its_key_press_first_react_and_frames():
    sys.path.insert(0, str(ROOT / "bench"))
    from latency import Steps, add_phases

    st = Steps("b/a")
    timer = {"invoker": "TimerHandler:setTimeout", "start": 112.0, "duration": 50.0}
    r = {"t0": 100.0, "keyDone": 106.0, "reacts": [{"start": 140.0}, {"start": 125.0}]}
    frames = [{"start": 95.0, "duration": 80.0,
               "scripts": [{"invoker": "keydown", "start": 100.0, "duration": 6.0}, timer]}]
    add_phases(st, r, {"frame": 170.0, "frames": frames})
    assert (st.key_done, st.script, st.invokers, st.frame) == (
        [6.0], [12.0], ["TimerHandler:setTimeout"], [70.0])
    # a step in frames too short to be listed: no task, the rest still read
    add_phases(st, {**r, "reacts": [{"start": 300.0}]}, {"frame": 330.0, "frames": frames})
    assert (st.key_done, st.script, st.frame) == ([6.0, 6.0], [12.0], [70.0, 230.0])

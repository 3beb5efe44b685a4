"""Benchmark: the server's cost of one b/a family, and its size on the wire.

A settled step (a release of ζ, m, f_n, f_in or Z, a link, a preset, Back) asks for the
b/a family of the new state (suspdash/ui/family.py); from then on a class dragging b/a
costs the server nothing. This prints, for the Table 4-1 state and the paper's
presets, the CPU time of one family (process time, the median of --repeats runs, each
on a fresh passive part: the memo does not help a new state), the samples a waveform
keeps and the bytes on the wire (gzip, as Dash's compression sends it).

Run from the checkout: ``.venv/bin/python bench/family.py [--repeats 5]``.
"""

from __future__ import annotations

import argparse
import gzip
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))   # this checkout's suspdash

from plotly.io.json import to_json_plotly

from suspdash.ui.family import MAX_BYTES, make_family
from suspdash.ui.results import PASSIVE
from suspdash.ui.urlstate import PRESETS, defaults


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5, help="runs per state (default 5)")
    args = ap.parse_args(argv)
    states = {"Table 4-1": defaults(), **PRESETS,
              "ζ = 0.1, f_n = 2 Hz, f_in = 5 Hz": dict(defaults(), zeta=0.1, f_n=2.0, f_in=5.0)}
    print(f"{'state':34} {'CPU ms':>8} {'samples':>8} {'kB gzip':>8}")
    worst = 0
    for name, p in states.items():
        times = []
        for _ in range(args.repeats):
            PASSIVE.clear()
            t0 = time.process_time()
            fam = make_family(p, "en")   # made afresh: b_a_family would answer from its memo
            times.append(1e3 * (time.process_time() - t0))
        wire = len(gzip.compress(to_json_plotly(fam).encode()))
        worst = max(worst, wire)
        samples = fam["y"]["shape"].split(",")[1].strip() if fam["n"] else "none"
        print(f"{name:34} {statistics.median(times):8.1f} {samples:>8} {wire / 1e3:8.1f}")
    print(f"largest family {worst / 1e3:.1f} kB on the wire (budget {MAX_BYTES / 1e3:.0f} kB): "
          + ("PASS" if worst <= MAX_BYTES else "MISS"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

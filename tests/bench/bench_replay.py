"""Whole-replay memory: `replay_to_session` (reader, parser, stability detector, controller,
session file) on recordings of the same 48 positions held a short and a long time, as a table.

    python tests/bench/bench_replay.py            # holds of 3 and 24 s (about 3 min)

Measured 2026-12-14 on the 2-core CI machine under load: peak 3.03 MB for a 0.5 MB
recording, 2.78 MB for a 1.8 MB one (48 positions, 0.13 MB of captured frames each time):
the peak does not follow the file. Smaller differences between the two files drown in the
~0.1 MB run-to-run spread of the peak, so there is no quicker variant.

Target (issue 12 point 5): the peak memory of a replay (tracemalloc) depends on what is
captured (48 positions' frames, the plot ring, the plan), not on the length of the file: the
extra peak of the longer recording, per byte of extra file, must stay under 0.05 (a reader
that loads the file holds several bytes per byte: the issue measured 2.8 GB for 200 MB).
Exit status 1 if the target is missed.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.abspath(os.path.join(HERE, "..", "..")))
sys.path.insert(0, os.path.abspath(os.path.join(HERE, "..", "workflow")))
os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

from simrec import make_recording  # noqa: E402

from app.probe.recording import read_recording  # noqa: E402
from app.workflow.replay import replay_to_session  # noqa: E402

SLOPE_LIMIT = 0.05  # extra peak bytes per extra file byte


def measure(hold_s: float, tmp: Path) -> dict:
    rec_path = make_recording(tmp / f"hold{hold_s:g}.inclrec", seed=3, hold_s=hold_s)
    from PySide6.QtCore import QCoreApplication

    _app = QCoreApplication.instance() or QCoreApplication([])
    tracemalloc.start()
    t0 = time.perf_counter()
    c, where = replay_to_session(read_recording(rec_path), tmp / f"hold{hold_s:g}.session.json")
    took = time.perf_counter() - t0
    _cur, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert where is None, where
    assert c.session is not None
    frames = sum(p.samples.nbytes for p in c.session.positions)
    n = len(c.session.positions)
    c.shutdown()
    return {
        "hold": hold_s,
        "file": rec_path.stat().st_size,
        "peak": peak,
        "frames": frames,
        "positions": n,
        "seconds": took,
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.parse_args()
    holds = (3.0, 24.0)
    with tempfile.TemporaryDirectory() as d:
        short, long = (measure(h, Path(d)) for h in holds)
    slope = max(0, long["peak"] - short["peak"]) / (long["file"] - short["file"])
    rows = []
    for r in (short, long):
        what = (
            f"replay, {r['positions']} positions held {r['hold']:g} s "
            f"({r['file'] / 1e6:.1f} MB file, {r['seconds']:.0f} s)"
        )
        rows.append((what, f"peak {r['peak'] / 1e6:.2f} MB", f"captured frames {r['frames'] / 1e6:.2f} MB"))
    ok = slope <= SLOPE_LIMIT
    rows.append(("extra peak per extra file byte", f"{slope:.4f}", f"< {SLOPE_LIMIT} {'ok' if ok else 'MISSED'}"))
    w = max(len(r[0]) for r in rows)
    for r in rows:
        print(f"{r[0]:<{w}}  {r[1]:>18}  {r[2]}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

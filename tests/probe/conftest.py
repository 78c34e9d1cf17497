"""Probe-layer test fixtures: every reader/simulator thread must be joined by its test.

The root conftest already fails a test that leaves a thread running (with a grace period);
this one is stricter for the probe layer, whose owners join in `stop()`: no thread of the
probe layer may still exist when the test returns, and no simulated-pty directory may be
left behind.
"""

from __future__ import annotations

import glob
import os
import tempfile
import threading

import pytest

PROBE_THREADS = ("probe-link", "probe-sim", "probe-simport", "probe-replay", "probe-source")


def _sim_dirs() -> set[str]:
    return set(glob.glob(os.path.join(tempfile.gettempdir(), "inclical-sim-*")))


@pytest.fixture(autouse=True)
def probe_threads_joined():
    before = set(threading.enumerate())
    dirs = _sim_dirs()
    yield
    extra = [t for t in threading.enumerate() if t not in before and t.is_alive()]
    ours = [t.name for t in extra if t.name.startswith(PROBE_THREADS) or not t.daemon]
    assert not ours, f"threads still running after the test: {ours}"
    leaked = _sim_dirs() - dirs
    assert not leaked, f"simulated pty directories left behind: {sorted(leaked)}"


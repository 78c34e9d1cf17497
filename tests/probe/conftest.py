"""Probe-layer test fixtures: every reader/simulator thread must be joined by its test.

The root conftest already fails a test that leaves a thread running (with a grace period);
this one is stricter for the probe layer, whose owners join in `stop()`: no thread of the
probe layer may still exist when the test returns, and every SimPort the test started
(a pty or a TCP server) must have been stopped.
"""

from __future__ import annotations

import threading

import pytest

from app.probe import simport

PROBE_THREADS = ("probe-link", "probe-sim", "probe-simport", "probe-replay", "probe-source")


@pytest.fixture(autouse=True)
def probe_threads_joined():
    before = set(threading.enumerate())
    ports = set(simport.LIVE)
    yield
    extra = [t for t in threading.enumerate() if t not in before and t.is_alive()]
    ours = [t.name for t in extra if t.name.startswith(PROBE_THREADS) or not t.daemon]
    assert not ours, f"threads still running after the test: {ours}"
    leaked = simport.LIVE - ports
    assert not leaked, f"simulated ports left serving: {[p.url for p in leaked]}"

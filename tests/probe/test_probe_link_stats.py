"""The two live links, the serial port and the built-in simulator, report the same counters
and link state (what `inclical probe` prints and the GUI's status shows), the port its reopen
count besides."""

from __future__ import annotations

from app.probe.link import SerialLink
from app.probe.simprobe import SimulatedProbeSource


def test_both_live_links_report_the_same_counters_and_state() -> None:
    port, sim = SerialLink("/dev/inclical-no-such-port").stats(), SimulatedProbeSource(seed=1).stats()
    assert set(port) - set(sim) == {"reconnects"} and set(sim) <= set(port)
    for stats in (port, sim):
        assert stats["state"] == "closed" and stats["last_error"] == ""
        assert stats["queued"] == stats["overflow"] == stats["disconnects"] == stats["frames"] == 0

"""SerialLink on the real path: a pty pair driven by the simulator, read through pyserial."""

from __future__ import annotations

import os
import shutil
import subprocess

import pytest
import serial
from probe_helpers import Drain, wait_for

from app.core.errors import InclicalError
from app.probe.frames import LinkState
from app.probe.link import PortError, PortInfo, SerialLink, list_ports, open_port
from app.probe.protocol import IncAsciiV1
from app.probe.simport import SimPort
from app.probe.simprobe import SimulatedProbe


@pytest.fixture
def sim_pty():
    """A simulated probe at 50 frames/s on a pty; yields the SimPort and the seqs it wrote."""
    written: list[int] = []
    port = SimPort(
        SimulatedProbe(seed=3, rate_hz=50.0), "pty", on_write=lambda e, t: written.append(e.seq) if e.valid else None
    )
    port.start()
    try:
        yield port, written
    finally:
        port.stop()


def open_link(url: str, **kw) -> SerialLink:
    link = SerialLink(url, **kw)
    link.open()
    link.start()
    return link


def test_frames_arrive_from_a_pty_without_loss(sim_pty):
    port, written = sim_pty
    link = open_link(port.path)
    try:
        d = Drain(link)
        assert wait_for(lambda: len(d.frames) >= 60, poll=d)
        assert link.state is LinkState.STREAMING
        seqs = d.seqs
        assert seqs == list(range(seqs[0], seqs[0] + len(seqs)))  # contiguous: nothing lost
        port.stop()  # joins the writer, so `written` is complete
        assert set(seqs) <= set(written)
        st = link.stats()
        assert st["lost"] == 0 and st["rejected_total"] == 0
        assert st["frames"] >= 60
        assert st["rate_hz"] > 0
    finally:
        link.stop()
    assert link.state is LinkState.CLOSED
    assert not link.running


def test_reconnects_after_the_device_side_closes_and_reopens(sim_pty):
    port, _ = sim_pty
    link = open_link(port.path, backoff=(0.02, 0.1))
    try:
        d = Drain(link)
        assert wait_for(lambda: len(d.frames) >= 10, poll=d)
        old_device = port.device
        port.unplug(0.5)  # the cable is pulled…
        assert not os.path.exists(port.path)
        assert wait_for(lambda: link.disconnects == 1, poll=d)
        n_before = len(d.frames)
        assert wait_for(lambda: len(d.frames) >= n_before + 20, poll=d)  # …and plugged again
        states = [s for _, s in link.state_changes]
        i = states.index(LinkState.DISCONNECTED)
        assert LinkState.RECONNECTING in states[i:]
        assert states[-1] is LinkState.STREAMING
        assert link.reconnects == 1
        assert link.stats()["lost"] > 0  # the frames of the pull are counted as lost
        assert port.device  # a fresh pty behind the same path
        assert old_device != "" and os.path.exists(port.path)
    finally:
        link.stop()


def test_a_stall_is_reported_and_ends_when_frames_return(sim_pty):
    port, _ = sim_pty
    link = open_link(port.path, stall_timeout=0.3)
    try:
        d = Drain(link)
        assert wait_for(lambda: len(d.frames) >= 5, poll=d)
        port.probe.inject("stall", duration_s=1.0)
        assert wait_for(lambda: link.state is LinkState.STALLED, poll=d)
        assert wait_for(lambda: link.state is LinkState.STREAMING, poll=d)
        assert link.stats()["lost"] == 0  # a stall sends nothing, loses nothing
    finally:
        link.stop()


def test_a_noisy_line_keeps_every_good_frame_and_counts_the_rest(sim_pty):
    port, written = sim_pty
    link = open_link(port.path)
    try:
        d = Drain(link)
        assert wait_for(lambda: len(d.frames) >= 5, poll=d)
        probe = port.probe
        probe.inject("noise", duration_s=1.0)
        probe.inject("bad_checksum", count=4)
        probe.inject("drop", count=3)
        assert wait_for(lambda: len(d.frames) >= 120, poll=d)
    finally:
        link.stop()
    port.stop()  # joins the writer: every on_write has run before we compare
    d()
    got = set(d.seqs)
    first = d.seqs[0]
    intact = [s for s in written if s >= first and s <= d.seqs[-1]]
    assert set(intact) <= got  # every intact sentence became a frame
    assert got <= set(written)  # and nothing else did
    st = link.stats()
    assert st["rejected"]["checksum"] >= 4
    assert st["rejected_total"] > 4
    assert st["lost"] >= 3


def test_a_port_that_does_not_exist_is_a_one_line_error(tmp_path):
    missing = str(tmp_path / "ttyNOPE")
    with pytest.raises(PortError) as e:
        SerialLink(missing).open()
    assert isinstance(e.value, InclicalError) and e.value.exit_code == 2
    msg = str(e.value)
    assert missing in msg and "\n" not in msg
    with pytest.raises(PortError, match="protocol 'nope' not known"):
        open_port("nope://x")


def test_started_on_a_missing_port_it_waits_and_connects_when_it_appears(tmp_path):
    path = str(tmp_path / "probe")
    link = SerialLink(path, backoff=(0.02, 0.05))
    link.start()  # no open(): the GUI case, the device may be plugged in later
    port = SimPort(SimulatedProbe(seed=1, rate_hz=50.0), "pty", link_path=path)
    try:
        d = Drain(link)
        assert wait_for(lambda: link.state is LinkState.RECONNECTING and link.open_attempts >= 2, poll=d)
        assert path in link.last_error
        port.start()
        assert wait_for(lambda: len(d.frames) >= 5, poll=d)
        assert link.state is LinkState.STREAMING
    finally:
        link.stop()
        port.stop()


def test_the_same_link_reads_tcp_and_loop_urls():
    port = SimPort(SimulatedProbe(seed=2, rate_hz=50.0), "tcp")
    port.start()
    try:
        link = open_link(port.url)
        try:
            d = Drain(link)
            assert wait_for(lambda: len(d.frames) >= 10, poll=d)
            assert d.seqs == list(range(d.seqs[0], d.seqs[0] + len(d.seqs)))
        finally:
            link.stop()
    finally:
        port.stop()
    # loop:// echoes what is written: the parser sees it like any port
    link = SerialLink("loop://")
    link.open()
    assert link._preopened is not None
    link._preopened.write(b"".join(IncAsciiV1().encode(k, (1, 2, 3, 4, 5, 6), 20.0) for k in range(3)))
    link.start()
    try:
        d = Drain(link)
        assert wait_for(lambda: len(d.frames) == 3, poll=d)
    finally:
        link.stop()


def test_tcp_server_vanishing_mid_stream_reconnects():
    port = SimPort(SimulatedProbe(seed=2, rate_hz=50.0), "tcp")
    port.start()
    link = open_link(port.url, backoff=(0.02, 0.1))
    try:
        d = Drain(link)
        assert wait_for(lambda: len(d.frames) >= 5, poll=d)
        port.probe.inject("disconnect", duration_s=0.4)
        assert wait_for(lambda: link.disconnects >= 1, poll=d)
        n = len(d.frames)
        assert wait_for(lambda: len(d.frames) > n + 10, poll=d)
        assert link.state is LinkState.STREAMING
    finally:
        link.stop()
        port.stop()


def test_a_consumer_that_falls_behind_loses_only_the_oldest_frames(sim_pty):
    port, _ = sim_pty
    link = open_link(port.path, queue_max=20)
    try:
        assert wait_for(lambda: link.overflow > 0, timeout=10)
        frames = link.poll()
        assert len(frames) <= 20
        seqs = [f.seq for f in frames]
        assert seqs == sorted(seqs)
    finally:
        link.stop()


def test_stop_joins_the_reader_even_while_waiting_for_a_missing_port(tmp_path):
    link = SerialLink(str(tmp_path / "none"), backoff=(5.0, 5.0))
    link.start()
    assert wait_for(lambda: link.open_attempts >= 1)
    link.stop(timeout=2.0)
    assert not link.running and link.state is LinkState.CLOSED


def test_list_ports_returns_port_infos():
    ports = list_ports()
    assert isinstance(ports, list)
    assert all(isinstance(p, PortInfo) and p.device for p in ports)


def test_pyserial_read_errors_become_disconnects(monkeypatch, sim_pty):
    port, _ = sim_pty
    link = open_link(port.path, backoff=(0.02, 0.05))
    try:
        d = Drain(link)
        assert wait_for(lambda: len(d.frames) >= 3, poll=d)
        ser = link._ser
        assert ser is not None

        def broken(*a, **k):
            raise serial.SerialException("device reports readiness to read but returned no data")

        monkeypatch.setattr(ser, "read", broken)
        assert wait_for(lambda: link.disconnects == 1, poll=d)
        n = len(d.frames)
        assert wait_for(lambda: len(d.frames) > n + 5, poll=d)  # reopened: a fresh Serial
    finally:
        link.stop()


@pytest.mark.skipif(shutil.which("socat") is None, reason="socat not installed")
def test_a_pty_made_by_socat_from_the_tcp_simulator(tmp_path):
    """An external pty producer (socat bridging the TCP simulator) reads the same."""
    port = SimPort(SimulatedProbe(seed=9, rate_hz=50.0), "tcp")
    port.start()
    link_path = str(tmp_path / "ttySOCAT")
    socat = subprocess.Popen(
        ["socat", f"pty,link={link_path},raw,echo=0", f"tcp:127.0.0.1:{port.tcp_port}"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        assert wait_for(lambda: os.path.exists(link_path))
        link = open_link(link_path)
        try:
            d = Drain(link)
            assert wait_for(lambda: len(d.frames) >= 20, poll=d)
            assert d.seqs == list(range(d.seqs[0], d.seqs[0] + len(d.seqs)))
            assert link.stats()["rejected_total"] == 0
        finally:
            link.stop()
    finally:
        socat.terminate()
        socat.wait(5)
        port.stop()

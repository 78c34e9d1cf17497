"""Probe-layer benchmark: parser throughput and pty latency, printed as a table.

    python tests/bench/bench_probe.py            # full: 60 s latency run at 50 frames/s
    python tests/bench/bench_probe.py --quick    # a 10 s latency run, smaller parser load

Targets (issue 3): parser ≥ 100,000 sentences/s on one core; from the last byte of a
sentence written to a pty to its frame at the consumer: median < 5 ms, p99 < 20 ms at
50 frames/s, with no frame lost. The simulator writes on the pty's master side in its own
thread, the SerialLink reads the slave through pyserial in another, and the consumer waits
on `poll(timeout=…)` in the main thread — all in one process, so they also contend for the
interpreter, which is the harder case. The replay streams its recording (issue 12 point
5): its peak memory (tracemalloc) stays the same for a file twice as long, under 256 kB.
Exit status 1 if a target is missed.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

import numpy as np

sys.path.insert(0, os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))

from app.probe.link import SerialLink  # noqa: E402
from app.probe.protocol import IncAsciiV1  # noqa: E402
from app.probe.simport import SimPort  # noqa: E402
from app.probe.simprobe import Emission, SimulatedProbe  # noqa: E402


def make_stream(n: int, seed: int = 1, garbage_every: int = 0) -> bytes:
    """n realistic sentences (values like a probe's), optionally with noise between some."""
    rng = np.random.default_rng(seed)
    base = np.array([-1203, -18344, 13020, -7712, -10874, 12601])
    raw = base + rng.normal(0, 4, (n, 6)).round().astype(int)
    temp = 23.0 + rng.normal(0, 0.02, n)
    enc = IncAsciiV1()
    parts = []
    for k in range(n):
        parts.append(enc.encode(k, tuple(raw[k]), float(temp[k])))
        if garbage_every and k % garbage_every == 0:
            parts.append(bytes(rng.integers(0, 256, 20).astype(np.uint8)).replace(b"$", b"") + b"\r\n")
    return b"".join(parts)


def bench_parser(n: int, chunk: int = 4096, repeats: int = 3, garbage_every: int = 0) -> tuple[float, int]:
    """Best-of-`repeats` sentences/s for feeding the stream in `chunk`-byte reads."""
    data = make_stream(n, garbage_every=garbage_every)
    chunks = [data[i : i + chunk] for i in range(0, len(data), chunk)]
    best = 0.0
    frames = 0
    for _ in range(repeats):
        p = IncAsciiV1()
        t0 = time.perf_counter()
        frames = 0
        for c in chunks:
            frames += len(p.feed(c, 0.0))
        dt = time.perf_counter() - t0
        best = max(best, n / dt)
    return best, frames


def bench_latency(seconds: float, rate_hz: float = 50.0) -> dict:
    """Latency from the pty write to the consumer's poll, per frame, over `seconds`."""
    written: dict[int, float] = {}

    def on_write(e: Emission, t: float) -> None:
        if e.valid and e.seq is not None:
            written[e.seq] = t

    port = SimPort(SimulatedProbe(seed=1, rate_hz=rate_hz), "pty", on_write=on_write)
    port.start()
    link = SerialLink(port.path)
    link.open()
    link.start()
    arrivals: list[tuple[int, float]] = []
    received: list[int] = []
    first_seq: int | None = None
    end = time.monotonic() + seconds
    try:
        while time.monotonic() < end:
            frames = link.poll(timeout=0.1)
            now = time.monotonic()
            for f in frames:
                if first_seq is None:
                    first_seq = f.seq
                received.append(f.seq)
                arrivals.append((f.seq, now))  # matched to write times at the end: no race
    finally:
        port.stop()  # stop writing first: everything written can still arrive
        time.sleep(0.1)
        link_stats = link.stats()
        tail = link.poll()
        link.stop()
    for f in tail:
        received.append(f.seq)
    lat = [now - written[seq] for seq, now in arrivals if seq in written]
    expected = sorted(s for s in written if first_seq is not None and s >= first_seq)
    missing = sorted(set(expected) - set(received))
    lat_ms = sorted(x * 1000 for x in lat)
    return {
        "frames_written": len(expected),
        "frames_received": len(received),
        "lost": len(missing) + link_stats["lost"],
        "rejected": link_stats["rejected_total"],
        "median_ms": statistics.median(lat_ms) if lat_ms else float("nan"),
        "p99_ms": lat_ms[min(len(lat_ms) - 1, int(0.99 * len(lat_ms)))] if lat_ms else float("nan"),
        "max_ms": lat_ms[-1] if lat_ms else float("nan"),
        "rate_hz": len(received) / seconds,
    }


def bench_replay_memory(n: int, tmp: str) -> dict:
    """Peak Python memory while replaying recordings of n and 2n sentences through the parser."""
    import tracemalloc

    from app.probe.recording import RecordingWriter, read_recording, replay_items

    enc = IncAsciiV1()
    out = {}
    for k in (n, 2 * n):
        path = os.path.join(tmp, f"r{k}.inclrec")
        with RecordingWriter(path) as w:
            for i in range(k):
                w.write_sentence(i / 50.0, enc.encode(i, (1, -2, 3, -4, 5, -6), 22.0))
        tracemalloc.start()
        frames = sum(1 for _ in replay_items(read_recording(path)))
        _cur, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        out[k] = (peak, os.path.getsize(path), frames)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="short run (10 s latency, 50k sentences)")
    ap.add_argument("--seconds", type=float, help="latency run length (default 60, quick 10)")
    ap.add_argument("--rate", type=float, default=50.0, help="frames/s for the latency run")
    a = ap.parse_args(argv)
    n = 50_000 if a.quick else 200_000
    seconds = a.seconds or (10.0 if a.quick else 60.0)

    rate, frames = bench_parser(n)
    assert frames == n, f"parser lost sentences: {frames} of {n}"
    mixed, _ = bench_parser(n, garbage_every=10)
    lat = bench_latency(seconds, a.rate)
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        mem = bench_replay_memory(20_000 if a.quick else 100_000, tmp)
    (n1, (p1, s1, f1)), (n2, (p2, s2, f2)) = sorted(mem.items())
    # one position is a few seconds of frames (≈ 150 at 50 frames/s, ≈ 30 kB of Frames):
    # the replay may hold a small multiple of that, never the file

    rows = [
        ("parser, clean stream", f"{rate:,.0f} sentences/s", "≥ 100,000", rate >= 100_000),
        ("parser, 10% noise lines", f"{mixed:,.0f} sentences/s", "(info)", None),
        (
            f"pty latency median ({a.rate:g} Hz, {seconds:g} s)",
            f"{lat['median_ms']:.2f} ms",
            "< 5 ms",
            lat["median_ms"] < 5.0,
        ),
        ("pty latency p99", f"{lat['p99_ms']:.2f} ms", "< 20 ms", lat["p99_ms"] < 20.0),
        ("pty latency max", f"{lat['max_ms']:.2f} ms", "(info)", None),
        ("frames written / received", f"{lat['frames_written']} / {lat['frames_received']}", "(info)", None),
        ("frames lost", f"{lat['lost']}", "0", lat["lost"] == 0),
        ("rejected sentences", f"{lat['rejected']}", "0", lat["rejected"] == 0),
        (
            f"replay peak memory, {n1:,} lines ({s1 / 1e6:.1f} MB file)",
            f"{p1 / 1e3:,.0f} kB",
            "< 256 kB",
            p1 < 256e3 and f1 == n1,
        ),
        (
            f"replay peak memory, {n2:,} lines ({s2 / 1e6:.1f} MB file)",
            f"{p2 / 1e3:,.0f} kB",
            "< 256 kB",
            p2 < 256e3 and f2 == n2,
        ),
    ]
    w0 = max(len(r[0]) for r in rows)
    w1 = max(len(r[1]) for r in rows)
    print(f"{'measure':<{w0}}  {'result':>{w1}}  {'target':<10}  ok")
    print("-" * (w0 + w1 + 18))
    ok = True
    for name, val, target, passed in rows:
        mark = "" if passed is None else ("PASS" if passed else "FAIL")
        ok = ok and passed is not False
        print(f"{name:<{w0}}  {val:>{w1}}  {target:<10}  {mark}")
    print(f"python {sys.version.split()[0]}, {os.cpu_count()} cpus; parser single-threaded, best of 3")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

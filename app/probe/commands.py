"""`inclical record` and `inclical probe-sim`: a few calls into the probe layer each."""

from __future__ import annotations

import argparse
import logging
import math
import os
import queue
import signal
import sys
import time
from collections.abc import Callable
from types import FrameType

from ..core.errors import InclicalError
from ..core.fileio import OutputError, english_strerror
from ..core.messages import text, word
from .frames import LinkState
from .link import SerialLink
from .recording import RecordingWriter
from .simport import SimPort
from .simprobe import FAULT_KINDS, Fault, SimulatedProbe

log = logging.getLogger(__name__)


class UsageError(InclicalError):
    """A command-line value that cannot be used."""


def _sigterm_as_interrupt() -> Callable[[], None]:
    """SIGTERM ends the command as Ctrl-C does, until the returned function puts the previous
    handler back: the handler is process-wide, and an in-process caller (the tests, a program
    embedding the command) must get its own back when the command returns."""

    def handler(signum: int, frame: FrameType | None) -> None:
        raise KeyboardInterrupt

    try:
        previous = signal.signal(signal.SIGTERM, handler)
    except ValueError:  # not the main thread (embedded use): Ctrl-C handling is the caller's
        log.debug("SIGTERM not handled here: not the main thread")
        return lambda: None

    def restore() -> None:
        signal.signal(signal.SIGTERM, signal.SIG_DFL if previous is None else previous)

    return restore


def _probe_of(args) -> dict:
    """The header's probe object from --model/--serial (what replay names the session after)."""
    return {k: v for k, v in (("model", getattr(args, "model", None)), ("serial", getattr(args, "serial", None))) if v}


#: What `record` writes at most: lines per second (a probe sends 10–50 frames/s) and, of
#: those, rejected sentences per second. Beyond that (a flood of noise on the line) the
#: sentences are counted, not recorded, and a "dropped" event says how many.
RECORD_MAX_LINES_PER_S = 1000
RECORD_MAX_REJECTED_PER_S = 100
#: Lines waiting between the reader thread and the writer; beyond, dropped and counted.
RECORD_QUEUE_MAX = 20_000
#: Longest the writer works at a time before looking at the clock again (s).
DRAIN_SLICE_S = 0.05


class RateBudget:
    """At most `per_second` items in any one-second slot of the clock; the rest are counted."""

    def __init__(self, per_second: int) -> None:
        self.per_second = per_second
        self._slot = -1
        self._used = 0
        self.over = 0

    def take(self, t: float) -> bool:
        slot = int(t)
        if slot != self._slot:
            self._slot, self._used = slot, 0
        if self._used >= self.per_second:
            self.over += 1
            return False
        self._used += 1
        return True


class _RecordFeed:
    """The reader thread's side of `record`: budgets, then a bounded queue to the writer."""

    def __init__(self) -> None:
        self.lines: queue.Queue = queue.Queue(maxsize=RECORD_QUEUE_MAX)
        self.all_lines = RateBudget(RECORD_MAX_LINES_PER_S)
        self.rejected = RateBudget(RECORD_MAX_REJECTED_PER_S)
        self.queue_full = 0
        self._reported = 0

    def sentence(self, t: float, s: bytes, frame: object) -> None:
        if frame is None and not self.rejected.take(t):
            return
        if not self.all_lines.take(t):
            return
        self.put((t, s))

    def put(self, item: tuple[float, bytes | dict]) -> None:
        try:
            self.lines.put_nowait(item)
        except queue.Full:
            self.queue_full += 1

    @property
    def unrecorded(self) -> int:
        return self.all_lines.over + self.rejected.over + self.queue_full

    def new_unrecorded(self) -> int:
        """Sentences left out since the last call (for a "dropped" event)."""
        n = self.unrecorded - self._reported
        self._reported += n
        return n


def cmd_record(args: argparse.Namespace) -> int:
    """Capture a live stream to a recording until --seconds elapse or Ctrl-C / SIGTERM."""
    seconds = args.seconds
    if seconds is not None and not (math.isfinite(seconds) and seconds > 0):
        raise UsageError.said("record_bad_seconds", got=f"{seconds:g}")
    out_dir = os.path.dirname(os.path.abspath(args.output))
    if not os.path.isdir(out_dir):
        raise OutputError.coded(args.output, "record_no_folder", folder=out_dir)
    if os.path.lexists(args.output):
        raise OutputError.coded(args.output, "record_exists")
    link = SerialLink(args.port, args.baud, stall_timeout=1.0)
    link.open()  # a missing port is the user's mistake: say so now (PortError, exit 2)
    feed = _RecordFeed()
    link.protocol.sentence_sink = feed.sentence
    trouble = {LinkState.DISCONNECTED, LinkState.STALLED}
    seen_trouble = [False]

    def on_state(state: LinkState, detail: str) -> None:
        if state in trouble or (seen_trouble[0] and state is LinkState.STREAMING):
            seen_trouble[0] = True
            feed.put((time.monotonic(), {"event": "link", "state": state.value, "detail": detail}))

    link.add_state_listener(on_state)
    try:
        writer = RecordingWriter(
            args.output, probe=_probe_of(args), extra={"port": args.port, "baud": args.baud}, autoflush=False
        )
    except InclicalError:
        link.stop()  # closes the port opened above
        raise
    deadline = math.inf if seconds is None else writer.t0 + seconds
    restore_sigterm = _sigterm_as_interrupt()

    last_note = [0.0]
    lang = getattr(args, "lang", "en")
    down_since: list[float | None] = [None]  # recording time the link went down, None while streaming

    def say_link(t: float, event: dict) -> None:
        """Tell the operator at once that the stream stopped or came back (it is in the file too)."""
        state = event.get("state")
        if state == LinkState.STREAMING.value:
            if down_since[0] is not None:
                log.info("%s: link back at t=%.1f s", args.output, t)
                print("inclical record: " + text("record_link_back", {"t": t}, lang), file=sys.stderr, flush=True)
            down_since[0] = None
            return
        if down_since[0] is not None:
            return  # still down (disconnected, then stalled, …): said once
        down_since[0] = t
        log.warning("%s: link %s at t=%.1f s: %s", args.output, state, t, event.get("detail", ""))
        code = "record_link_stalled" if state == LinkState.STALLED.value else "record_link_lost"
        params = {"t": t, "detail": event.get("detail", ""), "seconds": link.stall_timeout}
        print("inclical record: " + text(code, params, lang), file=sys.stderr, flush=True)

    def drain(until: float) -> None:
        """Write queued lines (those before the deadline) until the queue is empty or `until`."""
        n = 0
        while True:
            try:
                t, item = feed.lines.get_nowait()
            except queue.Empty:
                break
            if t < deadline:
                if isinstance(item, dict):
                    writer.write_event(writer.clock(t), item)
                    say_link(writer.clock(t), item)
                else:
                    writer.write_sentence(writer.clock(t), item)
            n += 1
            if n % 256 == 0 and time.monotonic() >= until:
                break
        now = time.monotonic()
        lost = feed.new_unrecorded() if now - last_note[0] >= 1.0 or until >= deadline else 0
        if lost:
            last_note[0] = now
            writer.write_event(
                writer.clock(min(time.monotonic(), deadline)),
                {
                    "event": "dropped",
                    "sentences": lost,
                    "reason": f"more than {RECORD_MAX_REJECTED_PER_S} rejected or "
                    f"{RECORD_MAX_LINES_PER_S} sentences per second, or the writer fell behind",
                },
            )
        writer.flush()

    interrupted = False
    failure: OutputError | None = None
    try:
        link.start()
        while (now := time.monotonic()) < deadline:
            link.poll(timeout=min(0.05, max(0.0, deadline - now)))  # frames are not needed here: keep the queue empty
            drain(min(deadline, time.monotonic() + DRAIN_SLICE_S))
    except KeyboardInterrupt:
        interrupted = True
    except OutputError as e:
        failure = e
    finally:
        link.stop()
        try:
            if failure is None:
                deadline = min(deadline, time.monotonic())
                drain(deadline + 0.5)  # what the reader queued before the stop, bounded
            writer.close()
        except OutputError as e:
            failure = failure or e
        finally:
            restore_sigterm()
    took = time.monotonic() - writer.t0  # from the recording's start to its file closed
    if failure is not None:
        raise OutputError.coded(failure.file, "record_stops", problem=failure, n=writer.sentences)
    st = link.stats()
    rej = ", ".join(f"{word(k, lang)} {v}" for k, v in st["rejected"].items() if v)
    rej = rej or text("record_none_rejected", {}, lang)
    extra = ""
    if feed.unrecorded:
        extra += text(
            "record_unrecorded",
            {
                "n": feed.unrecorded,
                "rejected": RECORD_MAX_REJECTED_PER_S,
                "lines": RECORD_MAX_LINES_PER_S,
                "behind": feed.queue_full,
            },
            lang,
        )
    if st["overflow"]:
        extra += text("record_overflow", {"n": st["overflow"]}, lang)
    if down_since[0] is not None:
        extra += text("record_link_not_back", {"t": down_since[0]}, lang)
    if interrupted:
        extra += text("record_interrupted", {}, lang)
    summary = {
        "n": writer.sentences,
        "frames": st["frames"],
        "rejected": rej,
        "lost": st["lost"],
        "disconnects": st["disconnects"],
        "file": args.output,
        "seconds": took,
        "extra": extra,
    }
    print("inclical record: " + text("record_done", summary, lang), file=sys.stderr)
    return 0


def _sim_help(lang: str) -> str:
    return text("sim_help", {"kinds": ", ".join(FAULT_KINDS)}, lang)


def _sim_command(line: str, probe: SimulatedProbe, lang: str = "en") -> str | None:
    """Run one stdin command; returns a reply line in `lang`, or None to quit."""
    words = line.split()
    if not words:
        return ""
    cmd, rest = words[0].lower(), words[1:]
    try:
        if cmd in ("quit", "exit"):
            return None
        if cmd == "goto" and len(rest) == 3:
            z, a, t = (float(w) for w in rest)
            settled = probe.command_attitude(z, a, t)
            moved = {"zenith": z, "azimuth": a, "toolface": t, "seconds": settled - probe.t}
            return text("sim_moving", moved, lang)
        if cmd == "fault" and 1 <= len(rest) <= 2:
            kind = rest[0]
            if kind not in FAULT_KINDS:
                return text("sim_unknown_fault", {"kind": repr(kind), "help": _sim_help(lang)}, lang)
            if len(rest) == 2:
                v = float(rest[1])
                f = Fault(kind, count=int(v)) if kind in ("bad_checksum", "drop") else Fault(kind, duration_s=v)
            else:
                f = Fault(kind)
            probe.inject(f)
            return text("sim_injected", {"kind": kind}, lang)
    except ValueError as e:
        log.info("simulated probe: bad command %r: %s", line.strip(), e)
        return text("sim_bad_command", {"line": repr(line.strip()), "reason": str(e)}, lang)
    return _sim_help(lang)


def cmd_probe_sim(args: argparse.Namespace) -> int:
    """Serve the simulated probe on a pty (prints its path) or a loopback TCP port (prints the URL)."""
    rate = float(args.rate)
    if not (math.isfinite(rate) and 0 < rate <= 1000):
        raise UsageError.said("sim_bad_rate", got=f"{rate:g}")
    probe = SimulatedProbe(args.seed, rate)
    lang = getattr(args, "lang", "en")
    if args.pty:
        port = SimPort(probe, "pty")
    else:
        if not 0 <= args.tcp <= 65535:
            raise UsageError.said("sim_bad_tcp", got=args.tcp)
        port = SimPort(probe, "tcp", tcp_port=args.tcp)
    try:
        port.start()
    except OSError as e:
        raise UsageError.said("sim_cannot_serve", reason=english_strerror(e.errno) if e.errno else str(e)) from None
    restore_sigterm = _sigterm_as_interrupt()
    try:
        print(port.url, flush=True)
        where = f" ({port.device})" if port.kind == "pty" else ""
        serving = {
            "model": probe.truth.model,
            "serial": probe.truth.serial,
            "seed": args.seed,
            "rate": rate,
            "url": port.url,
            "where": where,
            "help": _sim_help(lang),
        }
        print("inclical probe-sim: " + text("sim_serving", serving, lang), file=sys.stderr, flush=True)
        for line in sys.stdin:
            reply = _sim_command(line, probe, lang)
            if reply is None:
                return 0
            if reply:
                print(reply, file=sys.stderr, flush=True)
        while True:  # stdin closed (run in the background): serve until a signal
            time.sleep(3600)
    except KeyboardInterrupt:
        return 0
    finally:
        port.stop()
        restore_sigterm()

"""`inclical replay REC --headless -o OUT`: a recording drives the wizard controller.

The recorded sentences go through the parser, the stability detector and the same
controller as a live port, as fast as possible. Capture events replay the operator's
choices (position, reference, override reason); a recording without them runs in auto
mode: plan order, each position captured at the first still window after the probe has
moved to it, with the plan's limb reading. The end is the solve and the export of
app.export, as `inclical solve`. A recording that ends before the calibration positions are
captured says where, and the command exits 3.

The recording is streamed (app.probe.recording): one pass checks it whole and looks for
capture events, the second drives the controller, a few frames at a time; what is held is
the controller's windows, never the file.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from ..core import messages
from ..core.errors import SessionError
from ..core.fileio import OutputError, describe_os_error, refuse_existing
from ..export import export
from ..probe.frames import Frame, LinkState
from ..probe.recording import RecordedEvent, Recording, read_recording, replay_items
from .capture import CALIBRATION_STAGES
from .controller import CaptureRefused, SessionDetails, Step, WorkflowController
from .text import install_catalogue

# frames fed to the controller at a time in auto mode (a quarter second at 20 frames/s)
BATCH = 5


class _ReplayLink:
    """A FrameSource whose frames the replay pushes itself; always streaming."""

    state = LinkState.STREAMING

    def start(self) -> None:
        pass

    def stop(self) -> None:
        pass

    def poll(self, max_frames: int | None = None) -> list[Frame]:
        return []


def _details(rec: Recording, verification: bool) -> SessionDetails:
    probe = rec.header.get("probe") or {}
    site = rec.header.get("site") or {}
    return SessionDetails(
        probe_model=str(probe.get("model") or "unknown"),
        probe_serial=str(probe.get("serial") or "unknown"),
        operator=str(rec.header.get("operator") or "replay"),
        stand=str(site.get("stand", "")),
        site_name=str(site.get("name", "")),
        latitude_deg=site.get("latitude_deg"),
        longitude_deg=site.get("longitude_deg"),
        total_field_nt=site.get("total_field_nt"),
        dip_deg=site.get("dip_deg"),
        verification=verification,
        date=str(rec.header.get("started_utc", ""))[:10] or SessionDetails().date,
    )


def replay_to_session(
    rec: Recording, session_path: Path, controller: WorkflowController | None = None
) -> tuple[WorkflowController, str | None]:
    """Drive a controller through the recording; returns it and, if it ended early, where."""
    c = controller or WorkflowController()
    auto = sum(ev.kind == "capture" for ev in rec.events()) == 0  # reads (and checks) every line
    details = _details(rec, verification=not auto)
    c.attach_source(_ReplayLink(), timer=False)
    c.connection_done()
    c.new_session(details, session_path, started_utc=rec.header.get("started_utc") or None, t_offset=0.0)
    c.auto_capture = auto
    c.bench.synchronous = True  # headless: the bench calibration is solved in line, before the next frames
    batch: list[Frame] = []
    last_t = 0.0
    link_down: RecordedEvent | None = None  # a pulled cable `inclical record` noted, not yet back
    for item in replay_items(rec):
        if c.step != Step.CAPTURE:
            break
        if isinstance(item, Frame):
            batch.append(item)
            last_t = item.t
            if len(batch) >= BATCH:
                c.feed(batch)
                batch = []
            continue
        c.feed(batch)
        batch = []
        if item.kind == "link":
            down = item.data.get("state") in ("disconnected", "stalled")
            link_down = (link_down or item) if down else None
        elif item.kind == "note":
            c.logMessage.emit(str(item.data.get("text", "")))
        elif item.kind == "capture":
            _replay_capture(c, rec, item)
    c.feed(batch)
    missing = c.missing(CALIBRATION_STAGES)
    if missing:
        total = len([p for p in c.plan if p.stage in CALIBRATION_STAGES])
        where = f"{rec.path}: " + messages.text(
            "replay_short",
            {"t": last_t, "line": rec.lines_read, "have": total - len(missing), "total": total, "next": missing[0]},
            c.lang,
        )
        if link_down is not None:
            where += messages.text("replay_link_lost", {"t": link_down.t, "line": link_down.line}, c.lang)
        return c, where
    return c, None


def _replay_capture(c: WorkflowController, rec: Recording, ev: RecordedEvent) -> None:
    pid = ev.data.get("position")
    line = ev.line
    try:
        c.planned(str(pid))
    except KeyError:
        raise SessionError.coded(str(rec.path), f"line {line}", "rec_unknown_position", id=repr(pid)) from None
    ref = ev.data.get("reference")
    if ref is not None and not isinstance(ref, dict):
        raise SessionError.coded(str(rec.path), f"line {line}.reference", "expected_object")
    if c.current is None or c.current.id != pid or c.step != Step.CAPTURE:
        c.goto(str(pid))
    if ref and ref.get("zenith_deg") is not None:
        c.set_quadrant(float(ref["zenith_deg"]))
    try:
        c.capture(override_reason=ev.data.get("override_reason"), reference=ref, replayed=True)
    except CaptureRefused as e:
        raise SessionError.coded(
            str(rec.path), f"line {line}", "replay_capture_refused", id=pid, refusal=str(e)
        ) from None


def cmd_replay(args: argparse.Namespace) -> int:
    """The CLI entry: exit 0 accepted, 2 bad recording, 3 gates failed or recording short."""
    if not args.headless:
        lang = getattr(args, "lang", "en") or "en"
        print("inclical replay: " + messages.text("replay_headless_only", {}, lang), file=sys.stderr)
        return 2
    # the export renders the certificate, which needs a QGuiApplication (offscreen headless)
    from ..report.qtapp import ensure_gui_app

    _app: Any = ensure_gui_app()
    rec = read_recording(args.recording)
    out = Path(args.output)
    refuse_existing(
        [out / "session.json", out / "calibration.json", out / "certificate.pdf"],
        "hint_replay_new_folder",
    )
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise OutputError.coded(out, "output_cannot_create", reason=describe_os_error(e)) from None
    lang = getattr(args, "lang", "en") or "en"
    catalogue = install_catalogue(_app, lang)  # the workflow's sentences in the chosen language
    c = WorkflowController(lang=lang)
    try:
        c, where = replay_to_session(rec, out / "session.json", c)
        if where:
            print(f"inclical replay: {where}", file=sys.stderr)
            return 3
        solved = c.solve_blocking()
        # a gate that stopped the solve still gets its calibration.json, as `inclical solve` writes it
        code = c.export_blocking(out) if c.solved is not None else export(solved, out, c.lang)
    finally:
        c.shutdown()
        _app.removeTranslator(catalogue)  # in-process callers (tests) keep their own language
    n = len(c.session.positions) if c.session else 0
    print(
        messages.text(
            "replay_done",
            {
                "file": rec.path,
                "n": n,
                "session": out / "session.json",
                "calibration": out / "calibration.json",
                "verdict": messages.text("accepted" if code == 0 else "gates_failed", {}, lang),
            },
            lang,
        )
    )
    return code

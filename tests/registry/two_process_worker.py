"""One workstation of the two-process test: registers and approves its own calibrations and
races the other process for the shared ones. Run as a script: URL TAG N READY GO."""

from __future__ import annotations

import dataclasses
import functools
import json
import os
import sys
import time
from pathlib import Path

from app.core.session import Session, read_session
from app.registry import Registry
from app.registry.records import Registration

#: a real calibration.json (the demo session's), written by the test for its workers
TEMPLATE_ENV = "INCLICAL_TEST_CALIBRATION"
DEMO = Path(__file__).resolve().parents[2] / "resources" / "demo" / "demo.session.json"


@functools.lru_cache(maxsize=1)
def _template() -> tuple[dict, Session]:
    path = os.environ.get(TEMPLATE_ENV)
    if path:
        doc = json.loads(Path(path).read_text(encoding="utf-8"))
    else:  # in the test's own process: the fixture's solve of the demo session
        from calibration_fixture import calibration_doc

        doc = calibration_doc()
    return doc, read_session(DEMO)


def registration(tag: str, i: int) -> Registration:
    """The demo calibration as probe `tag-(i % 3)` calibrated at its own minute: distinct bytes."""
    doc, session = _template()
    doc = {
        **doc,
        "probe": {"model": "BI-33", "serial": f"{tag}-{i % 3}"},
        "created_utc": f"2026-12-14T10:{i // 60:02d}:{i % 60:02d}Z",
    }
    return Registration.from_bytes(
        json.dumps(doc).encode(),
        f"session {tag} {i}".encode(),
        dataclasses.replace(session, operator=f"op {tag}"),
        f"/bench-{tag}/{i}",
        "session.json",
    )


def main(url: str, tag: str, n: int, ready: str, go: str) -> None:
    with Registry(url) as r:
        Path(ready).write_text("ready")
        deadline = time.monotonic() + 60
        while not Path(go).exists():
            if time.monotonic() > deadline:
                raise SystemExit("no go signal")
            time.sleep(0.005)
        numbers = []
        started = time.time()
        for i in range(n):
            own = registration(tag, i)
            r.register(own)
            numbers.append(r.approve(own.calibration_sha256, f"supervisor {tag}", None)[0].label)
            shared = registration("shared", i)
            numbers.append(r.approve(shared.calibration_sha256, f"supervisor {tag}", None)[0].label)
            # a workstation does other work between approvals (here 20 ms); without it one
            # process can take SQLite's lock back every time before the other's busy wait wakes
            time.sleep(0.02)
        ended = time.time()
    print(json.dumps({"numbers": numbers, "started": started, "ended": ended}))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5])

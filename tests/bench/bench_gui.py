"""Benchmark of the workstation's start-up and responsiveness, and of the headless replay.

    python tests/bench/bench_gui.py [--quick] [--seconds S] [--startup-only] [--runs N]

0. start-up: the time from launching `python -m app gui` to its first window being visible,
   against the floor of our stack in the same run: a bare PySide6 window in a process that
   imports numpy, scipy.optimize and pyqtgraph. Both are fresh processes, launched
   alternately N times after one warm-up each (the first-run column is a cold start only
   when the files are not in the page cache); the median of each is compared.
   Target (issue 10): ours within 1.4x of the floor.
1. streaming: the main window on the in-process simulated probe at 50 frames/s, the
   positions page with its live plots showing, the stand moved every few seconds;
2. solving: the same, while the real solver runs in its worker on a complete session;
3. replay: `inclical replay --headless` of a full recorded calibration in auto mode
   (recording made from the probe layer's simulated probe), wall time through export;
4. with --probe-sim (about 7 minutes, real time): `inclical probe-sim --tcp` driven through
   the plan by a simulated operator over its stdin, `inclical record` capturing it, then
   `inclical replay` of that recording against `inclical solve` on the equivalent
   `inclical simulate` session, both judged on 300 attitudes neither has seen.

The event loop is measured by a timer probe in the same process: a 5 ms QTimer whose
callback records the time since its previous call; a stall is that gap minus the 5 ms.
Targets (issue 4): no stall over 50 ms in 1 and 2; replay under 10 s.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "workflow"))

import numpy as np  # noqa: E402
from PySide6.QtCore import QTimer  # noqa: E402
from PySide6.QtWidgets import QApplication  # noqa: E402

PROBE_MS = 5


class TimerProbe:
    """Records the gaps between the callbacks of a short timer on the GUI thread."""

    def __init__(self) -> None:
        self.gaps: list[float] = []
        self._last = 0.0
        self.timer = QTimer()
        self.timer.setInterval(PROBE_MS)
        self.timer.timeout.connect(self._tick)

    def start(self) -> None:
        self.gaps = []
        self._last = time.perf_counter()
        self.timer.start()

    def stop(self) -> None:
        self.timer.stop()

    def _tick(self) -> None:
        now = time.perf_counter()
        self.gaps.append(now - self._last)
        self._last = now

    def stalls_ms(self) -> np.ndarray:
        return np.maximum(0.0, np.array(self.gaps) * 1000.0 - PROBE_MS)


# Run in each launched process before anything else: make QApplication.exec return as soon as
# a top-level window is visible and exposed, printing "shown". The program itself is unchanged.
_SHOWN_HOOK = """
import sys, time
from PySide6.QtWidgets import QApplication
def _exec(self=None):
    app = QApplication.instance()
    end = time.monotonic() + 60
    while time.monotonic() < end:
        app.processEvents()
        w = [w for w in app.topLevelWidgets() if w.isVisible() and w.windowHandle() is not None
             and w.windowHandle().isExposed()]
        if w:
            print("shown", flush=True)
            app.closeAllWindows()
            return 0
        time.sleep(0.001)
    print("never shown", flush=True)
    return 1
QApplication.exec = _exec
"""

STARTUP_OURS = (
    _SHOWN_HOOK
    + """
from app.cli import main
sys.exit(main(["gui", "--lang", "en"]))
"""
)

STARTUP_FLOOR = (
    _SHOWN_HOOK
    + """
import numpy, scipy.optimize, pyqtgraph
from PySide6.QtWidgets import QMainWindow, QLabel
app = QApplication(sys.argv[:1])
win = QMainWindow()
win.setCentralWidget(QLabel("floor"))
win.resize(1280, 900)
win.show()
sys.exit(app.exec())
"""
)

STARTUP_TARGET = 1.4


def _launch_to_window(code: str, cwd: Path) -> float:
    """Seconds from starting a fresh interpreter on `code` to its "shown" line."""
    import subprocess

    env = {**os.environ, "QT_QPA_PLATFORM": os.environ.get("QT_QPA_PLATFORM", "offscreen")}
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        [sys.executable, "-c", code], cwd=cwd, env=env, text=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE
    )
    line = proc.stdout.readline().strip()
    el = time.perf_counter() - t0
    _, err = proc.communicate(timeout=60)
    if line != "shown" or proc.returncode != 0:
        raise RuntimeError(f"start-up run failed (exit {proc.returncode}, {line!r}): {err[-2000:]}")
    return el


def bench_startup(tmp: Path, runs: int = 5) -> dict:
    first = {"floor": _launch_to_window(STARTUP_FLOOR, tmp), "ours": _launch_to_window(STARTUP_OURS, tmp)}
    times: dict[str, list[float]] = {"floor": [], "ours": []}
    for _ in range(runs):
        times["floor"].append(_launch_to_window(STARTUP_FLOOR, tmp))
        times["ours"].append(_launch_to_window(STARTUP_OURS, tmp))
    med = {k: float(np.median(v)) for k, v in times.items()}
    return {"first": first, "times": times, "median": med, "ratio": med["ours"] / med["floor"]}


def print_startup(r: dict) -> bool:
    ok = r["ratio"] <= STARTUP_TARGET
    print(
        f"{'start-up: launch to first visible window':48} {'median s':>8} {'min s':>6} {'max s':>6} {'first run s':>11}"
    )
    names = {"floor": "bare PySide6 + numpy, scipy.optimize, pyqtgraph", "ours": "inclical gui"}
    for k in ("floor", "ours"):
        t = r["times"][k]
        print(f"{names[k]:48} {r['median'][k]:8.2f} {min(t):6.2f} {max(t):6.2f} {r['first'][k]:11.2f}")
    print(
        f"{'ratio inclical / floor (medians)':48} {r['ratio']:8.2f}  target ≤{STARTUP_TARGET}  "
        f"{'PASS' if ok else 'FAIL'}   ({len(r['times']['ours'])} runs each, alternating)"
    )
    return ok


def pump(app: QApplication, seconds: float, until=None) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        app.processEvents()
        if until is not None and until():
            return
        time.sleep(0.001)


def streaming_window(app: QApplication, tmp: Path):
    from app.gui.main_window import MainWindow
    from app.probe.simprobe import SimulatedProbeSource
    from app.workflow.controller import SessionDetails, WorkflowController
    from app.workflow.sources import StandOperator

    src = SimulatedProbeSource(seed=2, rate_hz=50.0)
    ctl = WorkflowController()
    win = MainWindow(ctl, source_factory=lambda k, p, b: (src, StandOperator(src)), work_dir=str(tmp))
    win.ask_before_quit = False  # closed mid-session at the end of the measurement
    win.resize(1280, 900)
    win.show()
    win.open_source("simulator", None, 115200)
    ctl.connection_done()
    ctl.new_session(
        SessionDetails(probe_model="SIM-33", probe_serial="0002", operator="bench"), tmp / "bench.session.json"
    )
    return win, ctl, src


def bench_streaming(app: QApplication, seconds: float, tmp: Path) -> dict:
    win, ctl, src = streaming_window(app, tmp)
    probe = TimerProbe()
    pump(app, 1.0)
    n0 = ctl.live.frames
    r0 = win.capture_page.plots.repaints
    f0 = len(ctl.ring)
    seq0 = src.probe.seq
    probe.start()
    t0 = time.monotonic()
    next_move = t0
    while time.monotonic() - t0 < seconds:
        if time.monotonic() >= next_move:
            ctl.move_stand()
            next_move += 4.0
        pump(app, 0.1)
    probe.stop()
    el = time.monotonic() - t0
    frames_seen = (src.probe.seq - seq0) % 65536
    repaints = win.capture_page.plots.repaints - r0
    ctl.shutdown()
    win.close()
    s = probe.stalls_ms()
    return {
        "case": "streaming 50 frames/s + live plots",
        "seconds": el,
        "max_stall_ms": float(s.max()),
        "p99_stall_ms": float(np.percentile(s, 99)),
        "ticks": len(s),
        "note": f"{frames_seen / el if el else 0:.0f} frames/s sent, {repaints / el:.1f} plot repaints/s, "
        f"drains {ctl.live.frames - n0}, ring {f0}→{len(ctl.ring)}",
    }


def bench_solving(app: QApplication, tmp: Path, solves: int = 5) -> dict:
    from app.core.session import write_session
    from app.core.simulate import simulate_session

    win, ctl, src = streaming_window(app, tmp)
    session, _ = simulate_session(3, verification=True)
    path = tmp / "complete.session.json"
    write_session(session, path)
    ctl.open_session(path)  # complete: the wizard is on the solve page
    pump(app, 1.0)
    probe = TimerProbe()
    probe.start()
    t0 = time.monotonic()
    done = 0
    for _ in range(solves):  # back to back, streaming all along, results page shown each time
        ctl.solved = None
        ctl.start_solve()
        pump(app, 300.0, until=lambda: not ctl.solve_running and ctl.calibration is not None)
        done += ctl.calibration is not None
    el = time.monotonic() - t0
    probe.stop()
    ctl.shutdown()
    win.close()
    s = probe.stalls_ms()
    return {
        "case": "streaming 50 frames/s while the solver runs",
        "seconds": el,
        "max_stall_ms": float(s.max()),
        "p99_stall_ms": float(np.percentile(s, 99)),
        "ticks": len(s),
        "complete": done == solves,
        "note": f"{done} of {solves} solves finished, {el / solves:.1f} s each (worker thread)",
    }


def bench_replay(tmp: Path) -> dict:
    from simrec import make_recording

    from app import cli

    rec = make_recording(tmp / "full.inclrec", seed=4)
    t0 = time.perf_counter()
    code = cli.main(["replay", str(rec), "--headless", "-o", str(tmp / "replay-out")])
    el = time.perf_counter() - t0
    lines = sum(1 for _ in rec.open())
    return {
        "case": "replay --headless, auto mode, full calibration",
        "seconds": el,
        "max_stall_ms": float("nan"),
        "p99_stall_ms": float("nan"),
        "ticks": 0,
        "note": f"exit {code}; {lines} recorded lines; through solve and certificate",
    }


class _GotoOverStdin:
    """The StandOperator's target: `goto Z A T` on probe-sim's stdin; returns the settle wait."""

    def __init__(self, proc) -> None:
        self.proc = proc
        self.wait_s = 0.0

    def command_attitude(self, z: float, a: float, t: float) -> None:
        self.proc.stdin.write(f"goto {z:.3f} {a:.3f} {t:.3f}\n")
        self.proc.stdin.flush()
        reply = self.proc.stderr.readline()  # "moving to …, settled in X s"
        self.wait_s = float(reply.rsplit("settled in", 1)[1].split()[0])


def bench_probe_sim(tmp: Path, seed: int = 4) -> dict:
    import signal
    import subprocess

    from test_wf_replay import _held_out_errors

    from app import cli
    from app.core.plan import calibration_plan
    from app.core.session import read_session
    from app.core.simulate import Bench, simulate_session
    from app.core.solver import solve
    from app.workflow.sources import StandOperator

    py = [sys.executable, "-m", "app.cli"]
    sim = subprocess.Popen(
        py + ["probe-sim", "--tcp", "0", "--seed", str(seed)],
        cwd=ROOT,
        text=True,
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    url = sim.stdout.readline().strip()
    sim.stderr.readline()  # its banner
    rec_path = tmp / "probe-sim.inclrec"
    rec = subprocess.Popen(
        py + ["record", "--port", url, "-o", str(rec_path)], cwd=ROOT, text=True, stderr=subprocess.PIPE
    )
    t0 = time.monotonic()
    try:
        time.sleep(3.0)
        target = _GotoOverStdin(sim)
        op = StandOperator(target, seed=104)
        for p in calibration_plan():
            op.move_to(p)
            time.sleep(target.wait_s + 3.5)
    finally:
        rec.send_signal(signal.SIGINT)
        rec.wait(30)
        sim.stdin.write("quit\n")
        sim.stdin.close()
        sim.wait(30)
    recorded = time.monotonic() - t0
    t1 = time.perf_counter()
    code = cli.main(["replay", str(rec_path), "--headless", "-o", str(tmp / "ps-out")])
    el = time.perf_counter() - t1
    note = f"exit {code}; recorded {recorded:.0f} s"
    if code == 0:
        cal_r = solve(read_session(tmp / "ps-out" / "session.json"))
        session, _ = simulate_session(seed)
        cal_s = solve(session)
        bench = Bench.random(seed)
        ez_r, ea_r = _held_out_errors(cal_r, bench.probe, bench.field)
        ez_s, ea_s = _held_out_errors(cal_s, bench.probe, bench.field)
        note += f"; held-out max error zenith/azimuth: replay {ez_r:.3f}°/{ea_r:.3f}°, solve {ez_s:.3f}°/{ea_s:.3f}°"
    return {
        "case": "probe-sim → record → replay --headless",
        "seconds": el,
        "max_stall_ms": float("nan"),
        "p99_stall_ms": float("nan"),
        "ticks": 0,
        "note": note,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="5 s of streaming instead of 20")
    ap.add_argument("--seconds", type=float, help="streaming duration")
    ap.add_argument("--probe-sim", action="store_true", help="also the real probe-sim → record → replay path")
    ap.add_argument("--startup-only", action="store_true", help="only the start-up comparison")
    ap.add_argument("--runs", type=int, default=5, help="start-up launches of each kind (after one warm-up)")
    args = ap.parse_args(argv)
    secs = args.seconds or (5.0 if args.quick else 20.0)
    with tempfile.TemporaryDirectory() as d:
        startup = bench_startup(Path(d), args.runs)
    print()
    startup_ok = print_startup(startup)
    if args.startup_only:
        return 0 if startup_ok else 1
    app = QApplication.instance() or QApplication(sys.argv[:1])
    rows = []
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        rows.append(bench_streaming(app, secs, tmp))
        rows.append(bench_solving(app, tmp))
        rows.append(bench_replay(tmp))
        if args.probe_sim:
            rows.append(bench_probe_sim(tmp))
    print()
    print(f"{'case':48} {'wall s':>7} {'max stall ms':>13} {'p99 ms':>7}  target   result  note")
    ok_all = True
    for r in rows:
        if r["ticks"]:
            ok = r["max_stall_ms"] <= 50.0 and r.get("complete", True)
            target = "≤50 ms"
        else:
            ok = r["seconds"] < 10.0 and "exit 0" in r["note"]
            target = "<10 s "
        ok_all &= ok
        print(
            f"{r['case']:48} {r['seconds']:7.1f} {r['max_stall_ms']:13.1f} {r['p99_stall_ms']:7.1f}  {target}  "
            f"{'PASS' if ok else 'FAIL'}    {r['note']}"
        )
    print(
        f"\n(timer probe: {PROBE_MS} ms QTimer on the GUI thread; stall = gap − {PROBE_MS} ms; {os.cpu_count()} cores)"
    )
    return 0 if ok_all and startup_ok else 1


if __name__ == "__main__":
    sys.exit(main())

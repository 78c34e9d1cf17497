"""The `inclical` command line: argument parsing only; each command calls the layers.

Exit status (formats.md): 0 done; 2 bad input or usage; 3 quality gates failed.
"""

from __future__ import annotations

import argparse
import logging
import math
import signal
import sys
from collections.abc import Callable

from . import __version__
from .core.errors import InclicalError
from .core.families import DEFAULT_FAMILY, FAMILIES
from .core.messages import error_text
from .logs import setup_logging

log = logging.getLogger(__name__)


REGISTRY_HELP = (
    "registry database URL (sqlite:///PATH or postgresql://USER@HOST:PORT/DB); "
    "default: $INCLICAL_REGISTRY, the settings, or an SQLite file in the user's data folder"
)


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (formats.md: exit 2, one line naming what was wrong)."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(2, f"{self.prog}: {message} (see {self.prog} --help)\n")


def _int_in(lo: int, hi: int, what: str) -> Callable[[str], int]:
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what} (an integer), got {text!r}") from None
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"expected {what} within {lo}…{hi}, got {v}")
        return v

    return parse


def _float_in(lo: float, hi: float, what: str) -> Callable[[str], float]:
    """A finite number in (lo, hi]."""

    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what} (a number), got {text!r}") from None
        if not (math.isfinite(v) and lo < v <= hi):
            raise argparse.ArgumentTypeError(f"expected {what} above {lo:g} and at most {hi:g}, got {text}")
        return v

    return parse


_seed = _int_in(0, 2**63 - 1, "a seed")
_baud = _int_in(50, 20_000_000, "a baud rate")
_port = _int_in(0, 65535, "a TCP port")


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="inclical", description="Inclinometer calibration workstation (hybrid method).")
    p.add_argument("--version", action="version", version=f"inclical {__version__}")
    sub = p.add_subparsers(dest="command")

    g = sub.add_parser("gui", help="the workstation")
    src = g.add_mutually_exclusive_group()
    src.add_argument("--simulator", action="store_true", help="use the built-in simulated probe")
    src.add_argument("--port", help="serial port or pyserial URL")
    g.add_argument("--baud", type=_baud, default=115200)
    g.add_argument("--lang", choices=["ru", "en"])
    g.add_argument("--session", help="resume or start this session file")
    g.add_argument(
        "--screenshot",
        metavar="PNG",
        help="save a picture of the first window to PNG, then quit (smoke tests, manuals)",
    )

    s = sub.add_parser("simulate", help="write a session from the simulated probe and stand")
    s.add_argument("-o", "--output", required=True)
    s.add_argument("--seed", type=_seed, default=1)
    s.add_argument("--verification", action="store_true", help="add verification positions")
    s.add_argument(
        "--family",
        choices=FAMILIES,
        default=DEFAULT_FAMILY,
        help="simulated probe and stand family (see app/core/simulate.py; default standard)",
    )

    v = sub.add_parser("solve", help="calibrate a session: calibration.json and certificate.pdf")
    v.add_argument("session")
    v.add_argument("-o", "--output", required=True)
    v.add_argument("--lang", choices=["ru", "en"], default="en")
    v.add_argument(
        "--solver",
        choices=["hybrid", "gradient"],
        default="hybrid",
        help="hybrid (ours, default) or gradient (the paper's gradient descent)",
    )
    v.add_argument("--registry", metavar="URL", help=REGISTRY_HELP)
    v.add_argument(
        "--replace", action="store_true", help="replace the calibration of another session that OUTPUT already holds"
    )

    a = sub.add_parser("apply", help="angles for raw frames (CSV on stdout)")
    a.add_argument("calibration")
    a.add_argument("frames")
    a.add_argument(
        "--uncertainty",
        action="store_true",
        help="add u_zenith_deg,u_azimuth_deg,u_toolface_deg: expanded uncertainty (k = 2) of each angle",
    )
    a.add_argument(
        "--allow-rejected",
        action="store_true",
        help="apply a calibration that failed its quality gates (refused otherwise, exit 3)",
    )

    r = sub.add_parser("replay", help="drive the wizard from a recording")
    r.add_argument("recording")
    r.add_argument("--headless", action="store_true")
    r.add_argument("-o", "--output", required=True)
    r.add_argument("--lang", choices=["ru", "en"], default="en")

    rec = sub.add_parser("record", help="capture a live stream to a recording")
    rec.add_argument("--port", required=True)
    rec.add_argument("--baud", type=_baud, default=115200)
    rec.add_argument("-o", "--output", required=True)
    rec.add_argument("--seconds", type=_float_in(0.0, 1e7, "a duration in seconds"))
    rec.add_argument("--model", help="probe model, written to the recording's header")
    rec.add_argument("--serial", help="probe serial number, written to the recording's header")

    dk = sub.add_parser("desk", help="the supervisor's desk: review page and registry browser (GUI)")
    dk.add_argument("outdir", nargs="?", metavar="OUTDIR", help="a calibration folder to open for review")
    dk.add_argument("--lang", choices=["ru", "en"])
    dk.add_argument("--registry", metavar="URL", help=REGISTRY_HELP)

    rv = sub.add_parser("review", help="the supervisor's decision on a solved calibration folder")
    rv.add_argument("outdir", metavar="OUTDIR")
    what = rv.add_mutually_exclusive_group(required=True)
    what.add_argument("--approve", action="store_true", help="number the certificate and render it final")
    what.add_argument("--reject", action="store_true", help="record a rejection (needs --comment)")
    what.add_argument("--reissue", action="store_true", help="a new number for an approved one (needs --reason)")
    rv.add_argument("--by", required=True, metavar="NAME", help="who decides")
    rv.add_argument("--comment", metavar="TEXT")
    rv.add_argument("--reason", metavar="TEXT", help="why a certificate is re-issued")
    rv.add_argument("--lang", choices=["ru", "en"], default="en", help="language of the re-rendered certificate")
    rv.add_argument("--registry", metavar="URL", help=REGISTRY_HELP)

    rg = sub.add_parser("registry", help="the lab registry: list, show, sync")
    rsub = rg.add_subparsers(dest="registry_command", required=True)
    rl = rsub.add_parser("list", help="calibrations and certificates")
    rl.add_argument("--serial")
    rl.add_argument("--status", choices=["pending", "approved", "rejected", "superseded"])
    rl.add_argument("--json", action="store_true")
    rs = rsub.add_parser("show", help="one probe's calibrations, coefficients and drift")
    rs.add_argument("serial", metavar="SERIAL")
    rs.add_argument("--json", action="store_true")
    ry = rsub.add_parser("sync", help="register solved folders whose registration is pending")
    ry.add_argument("outdirs", nargs="+", metavar="OUTDIR")
    for x in (rl, rs, ry):
        x.add_argument("--registry", metavar="URL", help=REGISTRY_HELP)

    fl = sub.add_parser("field", help="the geomagnetic model's total field, dip and declination for a site and date")
    fl.add_argument("--lat", type=float, required=True, metavar="DEG", help="latitude, degrees north")
    fl.add_argument("--lon", type=float, required=True, metavar="DEG", help="longitude, degrees east")
    fl.add_argument("--date", metavar="YYYY-MM-DD", help="default: today")
    fl.add_argument("--altitude-km", type=float, default=0.0, metavar="KM")

    ps = sub.add_parser("probe-sim", help="the simulated probe as a serial device")
    where = ps.add_mutually_exclusive_group(required=True)
    where.add_argument("--pty", action="store_true")
    where.add_argument("--tcp", type=_port, metavar="PORT")
    ps.add_argument("--seed", type=_seed, default=1)
    ps.add_argument("--rate", type=_float_in(0.0, 1000.0, "frames per second"), default=20.0, help="frames per second")
    return p


class Terminated(BaseException):
    """SIGTERM in a headless command: unwinds like Ctrl-C, so no half-made file is left."""


def _terminate(signum: int, frame: object) -> None:
    raise Terminated


def main(argv: list[str] | None = None) -> int:
    try:
        args = _parser().parse_args(argv)
    except SystemExit as e:  # usage errors (2), --help and --version (0): a status, in-process too
        return e.code if isinstance(e.code, int) else 2
    cmd = args.command or "gui"
    setup_logging()
    log.info("inclical %s: %s", __version__, " ".join(sys.argv[1:] if argv is None else argv) or cmd)
    old_term = None
    if cmd in ("simulate", "solve", "apply", "replay", "review", "registry"):  # gui, record, probe-sim: their own
        try:
            old_term = signal.signal(signal.SIGTERM, _terminate)
        except ValueError:  # not the main thread (embedded use)
            pass
    try:
        if cmd == "gui":
            from .gui.main import run_gui

            return run_gui(args)
        if cmd == "simulate":
            from .commands import cmd_simulate

            return cmd_simulate(args)
        if cmd == "solve":
            from .commands import cmd_solve

            return cmd_solve(args)
        if cmd == "desk":
            from .gui.main import run_desk

            return run_desk(args)
        if cmd == "review":
            from .desk import cmd_review

            return cmd_review(args)
        if cmd == "registry":
            from .desk import cmd_registry

            return cmd_registry(args)
        if cmd == "apply":
            from .commands import cmd_apply

            return cmd_apply(args)
        if cmd == "replay":
            from .workflow.replay import cmd_replay

            return cmd_replay(args)
        if cmd == "record":
            from .probe.commands import cmd_record

            return cmd_record(args)
        if cmd == "field":
            from .commands import cmd_field

            return cmd_field(args)
        if cmd == "probe-sim":
            from .probe.commands import cmd_probe_sim

            return cmd_probe_sim(args)
    except InclicalError as e:
        log.warning("%s: %s (exit status %d)", cmd, e, e.exit_code)
        print(f"inclical {cmd}: {error_text(e, getattr(args, 'lang', None) or 'en')}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        log.info("%s: interrupted", cmd)
        return 130
    except OSError as e:  # a path the program may not read or write, a full disk: one line, not a traceback
        where = f"{e.filename}: " if e.filename else ""
        print(f"inclical {cmd}: {where}{e.strerror or e}", file=sys.stderr)
        return 2
    except Terminated:
        print(f"inclical {cmd}: terminated; files being written were left as they were before", file=sys.stderr)
        return 143
    finally:
        if old_term is not None:
            signal.signal(signal.SIGTERM, old_term)
    return 2


if __name__ == "__main__":
    # `python -m app.cli`: run the module under its package name, so its logger is app.cli
    from app.cli import main as _main

    sys.exit(_main())

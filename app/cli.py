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
from .cli_lang import LANGS, choose, lang_in_argv
from .cli_text import argparse_speaks, help_text
from .core import messages
from .core.errors import InclicalError
from .core.families import DEFAULT_FAMILY, FAMILIES
from .core.messages import error_text
from .logs import setup_logging

log = logging.getLogger(__name__)


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (formats.md: exit 2, one line naming what was wrong)."""

    lang = "en"

    def error(self, message: str):  # type: ignore[override]
        self.exit(2, messages.text("cli_usage_error", {"prog": self.prog, "message": message}, self.lang) + "\n")


def _int_in(lo: int, hi: int, what: str, lang: str) -> Callable[[str], int]:
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                messages.text("cli_expected_integer", {"what": what, "got": repr(text)}, lang)
            ) from None
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(
                messages.text("cli_integer_range", {"what": what, "lo": lo, "hi": hi, "got": v}, lang)
            )
        return v

    return parse


def _float_in(lo: float, hi: float, what: str, lang: str, low_included: bool = False) -> Callable[[str], float]:
    """A finite number in (lo, hi], or [lo, hi] with low_included."""

    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                messages.text("cli_expected_number", {"what": what, "got": repr(text)}, lang)
            ) from None
        if not (math.isfinite(v) and (lo <= v if low_included else lo < v) and v <= hi):
            code = "cli_number_range_closed" if low_included else "cli_number_range"
            raise argparse.ArgumentTypeError(messages.text(code, {"what": what, "lo": lo, "hi": hi, "got": text}, lang))
        return v

    return parse


def _parser(lang: str = "en") -> argparse.ArgumentParser:
    """The whole command line with its help in `lang` (build it inside `argparse_speaks(lang)`)."""

    def h(key: str) -> str:
        return help_text(key, lang)

    def what(key: str) -> str:
        return messages.word(key, lang)

    seed = _int_in(0, 2**63 - 1, what("a seed"), lang)
    baud = _int_in(50, 20_000_000, what("a baud rate"), lang)
    tcp_port = _int_in(0, 65535, what("a TCP port"), lang)
    _Parser.lang = lang
    common = _Parser(add_help=False)
    common.add_argument("--lang", choices=list(LANGS), help=h("lang"))
    registry = _Parser(add_help=False)
    registry.add_argument("--registry", metavar="URL", help=h("registry"))

    p = _Parser(prog="inclical", description=h("description"), epilog=h("epilog"), parents=[common])
    p.add_argument("--version", action="version", version=f"inclical {__version__}", help=h("version"))
    sub = p.add_subparsers(dest="command", metavar="COMMAND", title=h("commands"), parser_class=_Parser)

    def command(name: str, key: str, *parents: _Parser) -> _Parser:
        return sub.add_parser(name, help=h(key), description=h(key), parents=[common, *parents])

    g = command("gui", "gui")
    src = g.add_mutually_exclusive_group()
    src.add_argument("--simulator", action="store_true", help=h("gui.simulator"))
    src.add_argument("--port", help=h("gui.port"))
    g.add_argument("--baud", type=baud, default=115200, help=h("baud"))
    g.add_argument("--session", help=h("gui.session"))
    g.add_argument("--screenshot", metavar="PNG", help=h("gui.screenshot"))

    s = command("simulate", "simulate")
    s.add_argument("-o", "--output", required=True, help=h("output.session"))
    s.add_argument("--seed", type=seed, default=1, help=h("seed"))
    s.add_argument("--verification", action="store_true", help=h("simulate.verification"))
    s.add_argument("--family", choices=FAMILIES, default=DEFAULT_FAMILY, help=h("simulate.family"))
    s.add_argument("--replace", action="store_true", help=h("simulate.replace"))

    v = command("solve", "solve", registry)
    v.add_argument("session", metavar="SESSION", help=h("solve.session"))
    v.add_argument("-o", "--output", required=True, help=h("output.folder"))
    v.add_argument("--solver", choices=["hybrid", "gradient"], default="hybrid", help=h("solve.solver"))
    v.add_argument("--replace", action="store_true", help=h("solve.replace"))

    a = command("apply", "apply")
    a.add_argument("calibration", metavar="CALIBRATION", help=h("apply.calibration"))
    a.add_argument("frames", metavar="FRAMES", help=h("apply.frames"))
    a.add_argument("--uncertainty", action="store_true", help=h("apply.uncertainty"))
    a.add_argument("--allow-rejected", action="store_true", help=h("apply.allow_rejected"))

    r = command("replay", "replay")
    r.add_argument("recording", metavar="RECORDING", help=h("replay.recording"))
    r.add_argument("--headless", action="store_true", help=h("replay.headless"))
    r.add_argument("-o", "--output", required=True, help=h("output.folder"))

    rec = command("record", "record")
    rec.add_argument("--port", required=True, help=h("record.port"))
    rec.add_argument("--baud", type=baud, default=115200, help=h("baud"))
    rec.add_argument("-o", "--output", required=True, help=h("record.output"))
    rec.add_argument(
        "--seconds", type=_float_in(0.0, 1e7, what("a duration in seconds"), lang), help=h("record.seconds")
    )
    rec.add_argument("--model", help=h("record.model"))
    rec.add_argument("--serial", help=h("record.serial"))

    dk = command("desk", "desk", registry)
    dk.add_argument("outdir", nargs="?", metavar="OUTDIR", help=h("desk.outdir"))

    rv = sub.add_parser("review", help=h("review"), description=h("review"), parents=[registry])
    rv.add_argument("outdir", metavar="OUTDIR", help=h("review.outdir"))
    decision = rv.add_mutually_exclusive_group(required=True)
    decision.add_argument("--approve", action="store_true", help=h("review.approve"))
    decision.add_argument("--reject", action="store_true", help=h("review.reject"))
    decision.add_argument("--reissue", action="store_true", help=h("review.reissue"))
    rv.add_argument("--by", required=True, metavar="NAME", help=h("review.by"))
    rv.add_argument("--comment", metavar="TEXT", help=h("review.comment"))
    rv.add_argument("--reason", metavar="TEXT", help=h("review.reason"))
    rv.add_argument("--lang", choices=list(LANGS), help=h("review.lang"))

    rg = command("registry", "registry_cmd")
    rsub = rg.add_subparsers(
        dest="registry_command", metavar="COMMAND", required=True, title=h("commands"), parser_class=_Parser
    )
    rl = rsub.add_parser("list", help=h("registry.list"), description=h("registry.list"), parents=[common, registry])
    rl.add_argument("--serial", help=h("registry.serial"))
    rl.add_argument("--status", choices=["pending", "approved", "rejected", "superseded"], help=h("registry.status"))
    rl.add_argument("--json", action="store_true", help=h("registry.json"))
    rs = rsub.add_parser("show", help=h("registry.show"), description=h("registry.show"), parents=[common, registry])
    rs.add_argument("serial", metavar="SERIAL", help=h("registry.show_serial"))
    rs.add_argument("--json", action="store_true", help=h("registry.json"))
    ry = rsub.add_parser("sync", help=h("registry.sync"), description=h("registry.sync"), parents=[common, registry])
    ry.add_argument("outdirs", nargs="+", metavar="OUTDIR", help=h("registry.outdirs"))

    fl = command("field", "field")
    lat = _float_in(-90.0, 90.0, what("a latitude in degrees"), lang, low_included=True)
    lon = _float_in(-180.0, 360.0, what("a longitude in degrees"), lang, low_included=True)
    fl.add_argument("--lat", type=lat, required=True, metavar="DEG", help=h("field.lat"))
    fl.add_argument("--lon", type=lon, required=True, metavar="DEG", help=h("field.lon"))
    fl.add_argument("--date", metavar="YYYY-MM-DD", help=h("field.date"))
    altitude = _float_in(-10.0, 1000.0, what("an altitude in km"), lang, low_included=True)
    fl.add_argument("--altitude-km", type=altitude, default=0.0, metavar="KM", help=h("field.altitude"))

    ps = command("probe-sim", "probe_sim")
    where = ps.add_mutually_exclusive_group(required=True)
    where.add_argument("--pty", action="store_true", help=h("probe_sim.pty"))
    where.add_argument("--tcp", type=tcp_port, metavar="PORT", help=h("probe_sim.tcp"))
    ps.add_argument("--seed", type=seed, default=1, help=h("seed"))
    rate = _float_in(0.0, 1000.0, what("frames per second"), lang)
    ps.add_argument("--rate", type=rate, default=20.0, help=h("probe_sim.rate"))
    return p


def parse(argv: list[str], lang: str) -> argparse.Namespace:
    """argv parsed with help, usage and errors in `lang` (SystemExit for --help, --version, errors)."""
    with argparse_speaks(lang):
        return _parser(lang).parse_args(argv)


class Terminated(BaseException):
    """SIGTERM in a headless command: unwinds like Ctrl-C, so no half-made file is left."""


def _terminate(signum: int, frame: object) -> None:
    raise Terminated


def main(argv: list[str] | None = None) -> int:
    args_in = sys.argv[1:] if argv is None else list(argv)
    lang, source = choose(lang_in_argv(args_in))
    try:
        args = parse(args_in, lang)
    except SystemExit as e:  # usage errors (2), --help and --version (0): a status, in-process too
        return e.code if isinstance(e.code, int) else 2
    args.lang = lang  # every command speaks the one language chosen (cli_lang.py)
    cmd = args.command or "gui"
    setup_logging()
    log.info("inclical %s: %s (language %s from %s)", __version__, " ".join(args_in) or cmd, lang, source)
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
        print(f"inclical {cmd}: {error_text(e, lang)}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        log.info("%s: interrupted", cmd)
        return 130
    except OSError as e:  # a path the program may not read or write, a full disk: one line, not a traceback
        where = f"{e.filename}: " if e.filename else ""
        print(f"inclical {cmd}: {where}{messages.os_error(e, lang)}", file=sys.stderr)
        return 2
    except Terminated:
        print(f"inclical {cmd}: {messages.text('terminated', {}, lang)}", file=sys.stderr)
        return 143
    finally:
        if old_term is not None:
            signal.signal(signal.SIGTERM, old_term)
    return 2


if __name__ == "__main__":
    # `python -m app.cli`: run the module under its package name, so its logger is app.cli
    from app.cli import main as _main

    sys.exit(_main())

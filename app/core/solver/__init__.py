"""The solvers: ours (hybrid.py) and the paper's gradient descent (gradient.py).

`solve(session)` is the one entry point for the CLI, the workflow controller and tests;
progress is reported through a callback and a cancel callable stops it between steps.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ..calibration import Calibration
from ..diagnose import diagnose
from ..errors import SensorFault
from ..probe_model import ProbeModelProfile, load_profile
from ..session import Session, data_time
from ..site import check_site
from ..stand import StandProfile
from .data import prepare


@dataclass
class SolveOptions:
    solver: str = "hybrid"  # "hybrid" (ours) or "gradient" (the paper's procedure)
    coupled: bool | None = None  # None: keep the coupled refinement only if validation prefers it
    nonlinearity: bool = True  # False: the linear model only (for comparisons)
    #: the stand's Type B uncertainties; None: the default profile overridden by the lab's copy
    stand_profile: StandProfile | None = None
    #: the probe model's profile (tolerances, temperature coefficients' spread); None: the
    #: shipped one of the session's probe model (probe_model.load_profile)
    probe_profile: ProbeModelProfile | None = None


def solve(
    session: Session,
    options: SolveOptions | None = None,
    progress: Callable[[float, str], None] | None = None,
    cancel: Callable[[], bool] | None = None,
    file: str = "<session>",
    *,
    created_utc: str | None = None,
) -> Calibration:
    """Calibrate a session. Raises SessionError (unusable data), SolveError, SolveCancelled.

    A solve is a pure function of the session and the options: the same session gives a
    byte-identical calibration.json, in one process or in two (tests/core/test_repeatable).
    That is why `created_utc` is not the clock: None takes the session's data time, the
    newest capture (session.data_time), so the calibration is dated by the measurements it
    is made of; a caller that must stamp another time passes it. `session_sha256` is set
    by whoever read the file (app.export.solve_file hashes the very bytes it parsed).

    Each triad is checked on its own first (app.core.diagnose): a dead, stuck, clipped or
    swapped channel is a SensorFault naming the sensor, not a failed fit downstream.
    """
    opts = options or SolveOptions()
    prog = progress or (lambda f, m: None)
    site_warnings = check_site(session.site, session.started_utc, file, simulated="simulated" in session.extra)
    d = prepare(session, file)
    findings = diagnose(session, d.dip_deg)
    faults = [f.to_json() for f in findings if f.fatal]
    if faults:
        raise SensorFault(faults)
    site_warnings += [f.notice() for f in findings if not f.fatal]
    probe = dict(session.probe)
    # a malformed profile is an error before any work
    prof = opts.probe_profile or load_profile(probe.get("model"))
    if opts.solver == "gradient":
        from .gradient import solve_gradient

        cal = solve_gradient(d, probe, prog, cancel)
    elif opts.solver == "hybrid":
        from . import select
        from .hybrid import solve_hybrid

        ac = select.ACCEL_CANDIDATES if opts.nonlinearity else select.ACCEL_CANDIDATES[:1]
        mc = select.MAG_CANDIDATES if opts.nonlinearity else select.MAG_CANDIDATES[:1]
        cal = solve_hybrid(d, probe, prog, cancel, opts.coupled, ac, mc, opts.stand_profile, prof)
    else:
        raise ValueError(f"unknown solver {opts.solver!r}")
    cal.notices = tuple(site_warnings) + tuple(cal.notices)
    cal.session = {
        "operator": session.operator,
        "customer": str(session.extra.get("customer") or ""),
        "site": session.site,
        "started_utc": session.started_utc,
        "positions": len(session.positions),
    }
    cal.created_utc = created_utc if created_utc is not None else data_time(session)
    return cal


__all__ = ["solve", "SolveOptions", "Calibration"]

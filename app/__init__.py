"""inclical — calibration workstation for downhole inclinometer probes."""

import os as _os

# The solver's matrices are small (hundreds × tens): BLAS threads only add start-up and,
# on a loaded two-core bench PC, contention that made one SVD 60× slower. Set before numpy
# is first imported; a caller's own setting wins.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    _os.environ.setdefault(_var, "1")

SOFTWARE_NAME = "inclical"


def _version() -> str:
    """The installed distribution's version: pyproject.toml is its one source."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(SOFTWARE_NAME)
    except PackageNotFoundError:  # run from a source tree that was never installed (pip install -e .)
        return "0+unknown"


__version__ = _version()

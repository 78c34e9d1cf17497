"""The names of the simulator's probe families (app/core/simulate.py documents each).

Kept apart from the simulator so the command line can offer them without importing numpy.
"""

FAMILIES = ("standard", "large-offset", "nonlinear", "rough-stand", "drifting")
DEFAULT_FAMILY = "standard"

"""inclical — calibration workstation for downhole inclinometer probes."""

__version__ = "0.1.0"
SOFTWARE_NAME = "inclical"

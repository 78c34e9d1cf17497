"""The keys formats.md says calibration.json always holds, written out from the doc (not
taken from the program, so a key the program drops is caught)."""

ALWAYS_HELD = (
    "format",
    "version",
    "probe",
    "method",
    "accelerometer",
    "magnetometer",
    "azimuth_offset_deg",
    "fit",
    "uncertainty",
    "verification",
    "session_sha256",
    "software",
)

"""The calibration.json schema: what `apply`, the workstation and the report may rely on.

formats.md: every triad holds bias (3), scale (3, none zero), nonorthogonality (6) and a
`nonlinearity` section {form, degree, coefficients (3 rows of the layout's term count)};
a linear triad says so explicitly (form "none", degree 0). A triad with temperature terms
has a `temperature` section {model, reference_c, bias_per_c (3), scale_per_c (3)}; one
without has none (files written before the terms never do). A missing section, a null or
boolean coefficient, NaN, a degree beyond MAX_DEGREE, or counts that do not match the
layout are refused with the file, the JSON path and what was expected.

Only the envelope (format, version, accepted, gate_failures) is required of a rejected
calibration written after a failed gate; its coefficients, when present, are checked too.
"""

from __future__ import annotations

from typing import Any

from . import validate as V
from .errors import check_format
from .model import FORMS, TEMPERATURE_FORMS, Layout

FORMAT = "inclical.calibration"
VERSION = 1
#: highest nonlinearity degree any solver here fits is 5 (the paper's baseline); more is
#: refused before a basis of that size is built
MAX_DEGREE = 12
#: generous physical bounds: counts of a 32-bit ADC, cross-axis terms below 1 (45°)
MAX_BIAS = 2.0**31
SCALE_RANGE = (1e-6, 2.0**31)
MAX_NONORTHOGONALITY = 1.0
MAX_NL_COEFFICIENT = 1e3
MAX_GATE_FAILURES = 1000
#: counts per °C of a bias, relative scale per °C, and a board temperature (°C)
MAX_BIAS_PER_C = 1e6
MAX_SCALE_PER_C = 0.1
TEMPERATURE_RANGE_C = (-100.0, 300.0)


def _numbers(v: Any, file: str, path: str, n: int, bound: float) -> list[float]:
    V.array(v, file, path, f"a list of {n} finite numbers", length=n)
    out: list[float] = []
    for i, x in enumerate(v):
        num = V.number(x, file, f"{path}[{i}]", -bound, bound)
        assert num is not None  # not nullable: V.number raises on None
        out.append(num)
    return out


def validate_triad(t: Any, file: str, key: str) -> Layout:
    """One triad's coefficients; returns its nonlinearity layout."""
    V.obj(t, file, key, "an object with the triad's coefficients")
    _numbers(t.get("bias"), file, f"{key}.bias", 3, MAX_BIAS)
    scale = _numbers(t.get("scale"), file, f"{key}.scale", 3, SCALE_RANGE[1])
    for i, s in enumerate(scale):
        if abs(s) < SCALE_RANGE[0]:
            raise V.expected(file, f"{key}.scale[{i}]", "scale_too_small", scale=s, least=SCALE_RANGE[0])
    _numbers(t.get("nonorthogonality"), file, f"{key}.nonorthogonality", 6, MAX_NONORTHOGONALITY)
    nl_path = f"{key}.nonlinearity"
    if "nonlinearity" not in t:
        raise V.expected(file, nl_path, "nonlinearity_missing")
    nl = V.obj(t["nonlinearity"], file, nl_path, "an object {form, degree, coefficients}")
    form = nl.get("form")
    if not isinstance(form, str) or form not in FORMS:
        raise V.expected(file, f"{nl_path}.form", "expected_one_of", choices=", ".join(FORMS), got=V.show(form))
    degree = V.integer(nl.get("degree"), file, f"{nl_path}.degree", 0, MAX_DEGREE)
    temperature = _temperature(t, file, key)
    layout = Layout(form, degree)  # the nonlinearity's; the temperature terms are checked above
    n = layout.n_terms
    coef = V.array(
        nl.get("coefficients"),
        file,
        f"{nl_path}.coefficients",
        f"3 rows of {n} coefficients each ({layout.describe()})",
        length=3,
    )
    for i, row in enumerate(coef):
        _numbers(row, file, f"{nl_path}.coefficients[{i}]", n, MAX_NL_COEFFICIENT)
    if "terms" in nl:
        terms = V.array(nl["terms"], file, f"{nl_path}.terms", "a list of term names", max_len=n + 1)
        if terms != layout.term_names:
            raise V.expected(
                file,
                f"{nl_path}.terms",
                "expected_terms",
                terms=", ".join(layout.term_names),
                layout=layout.describe(),
                got=V.show(terms, 80),
            )
    return Layout(form, degree, temperature)


def _temperature(t: dict[str, Any], file: str, key: str) -> str:
    """The triad's temperature model ("none" where the section is absent), its section checked."""
    if "temperature" not in t:
        return "none"
    path = f"{key}.temperature"
    tc = V.obj(t["temperature"], file, path, "an object {model, reference_c, bias_per_c, scale_per_c}")
    model = tc.get("model")
    if not isinstance(model, str) or model not in TEMPERATURE_FORMS[1:]:
        raise V.expected(
            file, f"{path}.model", "expected_one_of", choices=", ".join(TEMPERATURE_FORMS[1:]), got=V.show(model)
        )
    V.number(tc.get("reference_c"), file, f"{path}.reference_c", *TEMPERATURE_RANGE_C, "°C")
    _numbers(tc.get("bias_per_c"), file, f"{path}.bias_per_c", 3, MAX_BIAS_PER_C)
    _numbers(tc.get("scale_per_c"), file, f"{path}.scale_per_c", 3, MAX_SCALE_PER_C)
    return model


def _code(d: dict[str, Any], file: str, path: str) -> None:
    """A message code and its parameters (core/messages.py)."""
    V.string(d.get("code"), file, f"{path}.code", 64, "a message code")
    V.obj(d.get("params"), file, f"{path}.params", "an object of named parameters")


def validate_calibration(d: Any, file: str, require_coefficients: bool = True) -> dict[str, Any]:
    """Check a decoded calibration document; returns it. SessionError on anything malformed."""
    doc = V.obj(d, file, "$")
    check_format(d, FORMAT, VERSION, file)
    accepted = d.get("accepted")
    if not isinstance(accepted, bool):
        raise V.expected(file, "accepted", "expected_flag", got=V.show(accepted))
    failures = V.array(
        d.get("gate_failures", []), file, "gate_failures", "a list of gate failures", max_len=MAX_GATE_FAILURES
    )
    for i, f in enumerate(failures):
        V.obj(f, file, f"gate_failures[{i}]", "an object {gate, message, positions}")
        V.string(f.get("gate"), file, f"gate_failures[{i}].gate")
        V.string(f.get("message"), file, f"gate_failures[{i}].message", V.MAX_TEXT_CHARS)
        for j, p in enumerate(V.array(f.get("positions", []), file, f"gate_failures[{i}].positions", max_len=1000)):
            V.string(p, file, f"gate_failures[{i}].positions[{j}]", 16, "a position id")
        if "code" in f:
            _code(f, file, f"gate_failures[{i}]")
    if accepted and failures:
        raise V.expected(file, "accepted", "accepted_with_failures", n=len(failures))
    for i, w in enumerate(V.array(d.get("warnings", []), file, "warnings", max_len=1000)):
        V.string(w, file, f"warnings[{i}]", V.MAX_TEXT_CHARS)
    for i, n in enumerate(V.array(d.get("warning_codes", []), file, "warning_codes", max_len=1000)):
        V.obj(n, file, f"warning_codes[{i}]", "an object {code, params}")
        _code(n, file, f"warning_codes[{i}]")
    probe = V.obj(d.get("probe", {}), file, "probe")
    for key in ("model", "serial"):
        if key in probe:
            V.string(probe[key], file, f"probe.{key}")
    for key in ("method", "fit", "uncertainty", "temperature", "noise", "session", "software", "curves"):
        if d.get(key) is not None:  # null: a solve stopped before the fit (formats.md's keys)
            V.obj(d[key], file, key)
    if "verification" in d:
        V.array(d["verification"], file, "verification")
    if "session_sha256" in d:
        V.string(d["session_sha256"], file, "session_sha256", 64, "a SHA-256 in hex")
    has_triads = d.get("accelerometer") is not None or d.get("magnetometer") is not None
    if require_coefficients or accepted or has_triads:
        for key in ("accelerometer", "magnetometer"):
            validate_triad(d.get(key), file, key)
        V.number(d.get("azimuth_offset_deg"), file, "azimuth_offset_deg", -360, 360, "°")
        V.number(d.get("dip_deg"), file, "dip_deg", -90, 90, "°", nullable=True)
    return doc

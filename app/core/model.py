"""The calibration model of one triad: bias, scale, non-orthogonality, nonlinearity.

Normalised projections (method.md eq. 2):
    u = (raw − bias) / scale,   v = M u,  M = [[1, g0, g1], [g2, 1, g3], [g4, g5, 1]]
then the nonlinearity correction (eq. 5) v' = v + N(v). N has one of these forms:

- ``none``      no correction;
- ``own-sign``  each axis corrected as a function of its own projection, a separate
                polynomial for each sign: terms |v|, v^k·H(±v) for k = 2…n (the k = 0 and
                the common k = 1 terms duplicate bias and scale and are left out);
- ``printed``   the paper's switching: x on the sign of y, y and z on the sign of x;
                terms sgn(w), v·sgn(w) (the identifiable k = 0, 1 jumps) and v^k·H(±w);
- ``blend``     the printed switching with H smoothed over a band of ±BLEND_BAND;
- ``paper``     the printed form exactly, every k = 0…n in both half-spaces (the
                gradient-descent baseline, which starts from zero and is not identifiable).

Optionally (``Layout.temperature``) the triad's bias and scale follow the board temperature
about a reference T₀ the calibration records: bias + k_b·(T − T₀) per axis ("bias"), and
scale·(1 + k_s·(T − T₀)) as well ("bias+scale") — the first-order drift a board that warms
during the session shows (simulate.py's ``drifting`` family). A frame without a temperature
is taken at T₀ (no correction).

All evaluation is vectorised over a batch of parameter vectors (B, P) so that Jacobians
and gradients cost one numpy call.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

FORMS = ("none", "own-sign", "printed", "blend", "paper")
BLEND_BAND = 0.02
#: the axis whose sign picks the half-space in the printed form: x←y, y←x, z←x
PRINTED_SWITCH = (1, 0, 0)
N_LINEAR = 12  # bias 3, scale 3, non-orthogonality 6
#: temperature terms per axis: none, the bias's (counts/°C), the bias's and the scale's (1/°C)
TEMPERATURE_FORMS = ("none", "bias", "bias+scale")


@dataclass(frozen=True)
class Layout:
    """Which nonlinearity terms a triad model carries."""

    form: str = "none"
    degree: int = 0
    temperature: str = "none"  # TEMPERATURE_FORMS

    def __post_init__(self) -> None:
        if self.form not in FORMS:
            raise ValueError(f"unknown nonlinearity form {self.form!r}")
        if self.temperature not in TEMPERATURE_FORMS:
            raise ValueError(f"unknown temperature model {self.temperature!r}")

    @property
    def term_names(self) -> list[str]:
        f, n = self.form, self.degree
        if f == "none" or n < 1:
            return []
        if f == "own-sign":
            return ["|v|"] + [f"v^{k}·H({s}v)" for k in range(2, n + 1) for s in ("+", "-")]
        if f in ("printed", "blend"):
            return ["sgn(w)", "v·sgn(w)"] + [f"v^{k}·H({s}w)" for k in range(2, n + 1) for s in ("+", "-")]
        return [f"v^{k}·H({s}w)" for k in range(0, n + 1) for s in ("+", "-")]

    @property
    def n_terms(self) -> int:
        return _n_terms(self.form, self.degree)

    @property
    def n_temp(self) -> int:
        """Temperature coefficients per axis (after the nonlinearity's in the vector)."""
        return TEMPERATURE_FORMS.index(self.temperature)

    @property
    def n_params(self) -> int:
        return N_LINEAR + 3 * self.n_terms + 3 * self.n_temp

    def describe(self) -> str:
        base = "linear" if self.n_terms == 0 else f"{self.form}, degree {self.degree}"
        return base if self.n_temp == 0 else f"{base}, temperature {self.temperature}"

    def with_temperature(self, temperature: str) -> Layout:
        return Layout(self.form, self.degree, temperature)


@functools.cache
def _n_terms(form: str, degree: int) -> int:
    """Layout.n_terms, remembered: the fits ask for it at every residual evaluation."""
    return len(Layout(form, degree).term_names)


def _heaviside(w: np.ndarray, smooth: bool) -> tuple[np.ndarray, np.ndarray]:
    if smooth:
        hp = 0.5 * (1.0 + np.tanh(w / BLEND_BAND))
    else:
        hp = np.where(w > 0, 1.0, np.where(w < 0, 0.0, 0.5))
    return hp, 1.0 - hp


def _columns(v: np.ndarray, layout: Layout) -> list[np.ndarray]:
    """The basis terms, each shaped like v (…, 3), in term_names order."""
    f, n = layout.form, layout.degree
    if layout.n_terms == 0:
        return []
    if f == "own-sign":
        # v^k·H(v) = max(v, 0)^k and v^k·H(−v) = min(v, 0)^k (both vanish at v = 0)
        vp, vn = np.maximum(v, 0.0), np.minimum(v, 0.0)
        cols = [vp - vn]
        pp, pn = vp, vn
        for _ in range(2, n + 1):
            pp, pn = pp * vp, pn * vn
            cols += [pp, pn]
        return cols
    w = v[..., list(PRINTED_SWITCH)]
    hp, hn = _heaviside(w, f == "blend")
    cols = []
    if f in ("printed", "blend"):
        sg = hp - hn
        cols += [sg, v * sg]
        vk = v
        k0 = 2
    else:
        vk = np.ones_like(v)
        cols += [hp, hn]
        k0 = 1
    for _ in range(k0, n + 1):
        vk = vk * v
        cols += [vk * hp, vk * hn]
    return cols


def basis(v: np.ndarray, layout: Layout) -> np.ndarray:
    """Nonlinearity basis (…, 3, T) for normalised projections v (…, 3)."""
    cols = _columns(v, layout)
    if not cols:
        return np.zeros(v.shape + (0,))
    return np.stack(cols, -1)


def apply_batch(
    params: np.ndarray, raw: np.ndarray, layout: Layout, dt: np.ndarray | None = None
) -> NDArray[np.float64]:
    """Calibrated vectors (B, N, 3) for parameter vectors (B, P) and raw counts (N, 3).

    dt (N,): each frame's temperature minus the reference (0 where unknown); None: all at
    the reference. Only a layout with temperature terms uses it.
    """
    p = np.atleast_2d(params)
    bias, scale, g = p[:, None, 0:3], p[:, None, 3:6], p[:, 6:12]
    t = layout.n_terms
    if layout.n_temp and dt is not None:
        h = np.asarray(dt, float)[None, :, None]
        k0 = N_LINEAR + 3 * t
        bias = bias + p[:, None, k0 : k0 + 3] * h
        if layout.n_temp > 1:
            scale = scale * (1.0 + p[:, None, k0 + 3 : k0 + 6] * h)
    u = (raw[None, :, :] - bias) / scale
    u0, u1, u2 = u[..., 0], u[..., 1], u[..., 2]
    v: NDArray[np.float64] = np.empty_like(u)
    v[..., 0] = u0 + g[:, 0, None] * u1 + g[:, 1, None] * u2
    v[..., 1] = g[:, 2, None] * u0 + u1 + g[:, 3, None] * u2
    v[..., 2] = g[:, 4, None] * u0 + g[:, 5, None] * u1 + u2
    if t:
        c = p[:, N_LINEAR : N_LINEAR + 3 * t].reshape(-1, 1, 3, t)
        out = v.copy()
        for k, col in enumerate(_columns(v, layout)):
            out += col * c[..., k]
        v = out
    return v


@dataclass
class TriadModel:
    """A fitted triad: the parameter vector and its layout, with JSON I/O.

    reference_c: the board temperature its bias and scale hold at (the temperature terms'
    T₀); None where the layout has no temperature terms.
    """

    layout: Layout
    params: np.ndarray
    covariance: np.ndarray | None = field(default=None, repr=False)
    reference_c: float | None = None

    @classmethod
    def nominal(cls, scale: float, layout: Layout = Layout()) -> TriadModel:
        p = np.zeros(layout.n_params)
        p[3:6] = scale
        return cls(layout, p)

    @property
    def bias(self) -> np.ndarray:
        return self.params[0:3]

    @property
    def scale(self) -> np.ndarray:
        return self.params[3:6]

    @property
    def nonorthogonality(self) -> np.ndarray:
        return self.params[6:12]

    @property
    def nl_coefficients(self) -> np.ndarray:
        t = self.layout.n_terms
        return self.params[N_LINEAR : N_LINEAR + 3 * t].reshape(3, t)

    @property
    def bias_per_c(self) -> np.ndarray:
        """d bias / dT per axis, counts/°C (zeros without temperature terms)."""
        k0 = N_LINEAR + 3 * self.layout.n_terms
        return self.params[k0 : k0 + 3] if self.layout.n_temp else np.zeros(3)

    @property
    def scale_per_c(self) -> np.ndarray:
        """Relative scale change per °C per axis (zeros unless the layout has it)."""
        k0 = N_LINEAR + 3 * self.layout.n_terms + 3
        return self.params[k0 : k0 + 3] if self.layout.n_temp > 1 else np.zeros(3)

    def temperature_offsets(self, temp_c: np.ndarray | float | None, n: int) -> np.ndarray | None:
        """T − T₀ of n frames (0 where the temperature is unknown); None without temperature terms."""
        if not self.layout.n_temp or temp_c is None:
            return None
        t = np.broadcast_to(np.asarray(temp_c, float), (n,))
        dt: NDArray[np.float64] = np.where(np.isfinite(t), t - float(self.reference_c or 0.0), 0.0)
        return dt

    def apply(self, raw: np.ndarray, temp_c: np.ndarray | float | None = None) -> np.ndarray:
        """Normalised projections (N, 3) of raw counts (N, 3) at board temperatures temp_c
        (°C, NaN or None: unknown, taken at the reference — no temperature correction)."""
        raw = np.atleast_2d(np.asarray(raw, float))
        dt = self.temperature_offsets(temp_c, len(raw))
        v: NDArray[np.float64] = apply_batch(self.params, raw, self.layout, dt)[0]
        return v

    def nonlinearity_curves(self, n: int = 101) -> dict[str, Any]:
        """N(v) of each axis along its own projection, per half-space of the switching axis.

        For the printed forms the switching axis is set to ±0.5 (a representative point in
        each half-space); for own-sign the halves are v > 0 and v < 0.
        """
        out: dict[str, Any] = {}
        s = np.linspace(-1, 1, n)
        for ax, name in enumerate("xyz"):
            curves = {}
            for half, sgn in (("positive", 1.0), ("negative", -1.0)):
                v = np.zeros((n, 3))
                v[:, ax] = s
                if self.layout.form == "own-sign":
                    keep = s * sgn >= 0
                else:
                    v[:, PRINTED_SWITCH[ax]] = 0.5 * sgn if PRINTED_SWITCH[ax] != ax else v[:, ax]
                    keep = np.ones(n, bool)
                corr = (
                    np.sum(basis(v, self.layout) * self.nl_coefficients[None], -1)[:, ax]
                    if self.layout.n_terms
                    else np.zeros(n)
                )
                curves[half] = (s[keep].tolist(), corr[keep].tolist())
            out[name] = curves
        return out

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "bias": self.bias.tolist(),
            "scale": self.scale.tolist(),
            "nonorthogonality": self.nonorthogonality.tolist(),
            "nonlinearity": {
                "form": self.layout.form,
                "degree": self.layout.degree,
                "terms": self.layout.term_names,
                "coefficients": self.nl_coefficients.tolist(),
            },
        }
        if self.layout.n_temp:
            # absent for a triad without temperature terms (and in files written before them)
            out["temperature"] = {
                "model": self.layout.temperature,
                "reference_c": self.reference_c,
                "bias_per_c": self.bias_per_c.tolist(),
                "scale_per_c": self.scale_per_c.tolist(),
            }
        return out

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> TriadModel:
        nl = d.get("nonlinearity", {}) or {}
        tc = d.get("temperature") or {}
        layout = Layout(nl.get("form", "none"), int(nl.get("degree", 0)), tc.get("model", "none"))
        coef = np.asarray(nl.get("coefficients", []), float).reshape(3, layout.n_terms)
        temp = [np.asarray(tc[k], float) for k in ("bias_per_c", "scale_per_c")[: layout.n_temp]]
        p = np.concatenate(
            [
                np.asarray(d["bias"], float),
                np.asarray(d["scale"], float),
                np.asarray(d["nonorthogonality"], float),
                coef.ravel(),
                *temp,
            ]
        )
        if p.shape != (layout.n_params,):
            raise ValueError("coefficient counts do not match the nonlinearity layout")
        return cls(layout, p, reference_c=float(tc["reference_c"]) if layout.n_temp else None)

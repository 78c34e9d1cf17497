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


@dataclass(frozen=True)
class Layout:
    """Which nonlinearity terms a triad model carries."""

    form: str = "none"
    degree: int = 0

    def __post_init__(self) -> None:
        if self.form not in FORMS:
            raise ValueError(f"unknown nonlinearity form {self.form!r}")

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
    def n_params(self) -> int:
        return N_LINEAR + 3 * self.n_terms

    def describe(self) -> str:
        return "linear" if self.n_terms == 0 else f"{self.form}, degree {self.degree}"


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


def apply_batch(params: np.ndarray, raw: np.ndarray, layout: Layout) -> NDArray[np.float64]:
    """Calibrated vectors (B, N, 3) for parameter vectors (B, P) and raw counts (N, 3)."""
    p = np.atleast_2d(params)
    bias, scale, g = p[:, None, 0:3], p[:, None, 3:6], p[:, 6:12]
    u = (raw[None, :, :] - bias) / scale
    u0, u1, u2 = u[..., 0], u[..., 1], u[..., 2]
    v: NDArray[np.float64] = np.empty_like(u)
    v[..., 0] = u0 + g[:, 0, None] * u1 + g[:, 1, None] * u2
    v[..., 1] = g[:, 2, None] * u0 + u1 + g[:, 3, None] * u2
    v[..., 2] = g[:, 4, None] * u0 + g[:, 5, None] * u1 + u2
    t = layout.n_terms
    if t:
        c = p[:, N_LINEAR:].reshape(-1, 1, 3, t)
        out = v.copy()
        for k, col in enumerate(_columns(v, layout)):
            out += col * c[..., k]
        v = out
    return v


@dataclass
class TriadModel:
    """A fitted triad: the parameter vector and its layout, with JSON I/O."""

    layout: Layout
    params: np.ndarray
    covariance: np.ndarray | None = field(default=None, repr=False)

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
        return self.params[N_LINEAR:].reshape(3, self.layout.n_terms)

    def apply(self, raw: np.ndarray) -> np.ndarray:
        """Normalised projections (N, 3) of raw counts (N, 3)."""
        raw = np.atleast_2d(np.asarray(raw, float))
        v: NDArray[np.float64] = apply_batch(self.params, raw, self.layout)[0]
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
        return {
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

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> TriadModel:
        nl = d.get("nonlinearity", {}) or {}
        layout = Layout(nl.get("form", "none"), int(nl.get("degree", 0)))
        coef = np.asarray(nl.get("coefficients", []), float).reshape(3, layout.n_terms)
        p = np.concatenate(
            [
                np.asarray(d["bias"], float),
                np.asarray(d["scale"], float),
                np.asarray(d["nonorthogonality"], float),
                coef.ravel(),
            ]
        )
        if p.shape != (layout.n_params,):
            raise ValueError("coefficient counts do not match the nonlinearity layout")
        return cls(layout, p)

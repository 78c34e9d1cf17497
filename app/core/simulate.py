"""The simulated probe and stand — the truth model behind tests, demos and benchmarks.

A probe is two triads (accelerometers, magnetometers). Each sensor axis has a sensitivity
direction (a small rotation of the sensor frame plus non-orthogonality), an asymmetric
nonlinear response of its own projection (a different polynomial for each sign — the
physically plausible reading of the paper's half-spaces), scale, bias, a residual
temperature coefficient, white noise and 16-bit quantisation. The stand adds what a real
bench adds: levelling error of the sweep axes, the error of the 90° toolface mark, an
azimuth zero offset Δα, limb reading noise and an operator who lands a few degrees from a
nominal zenith or toolface. The field has a slow diurnal variation of direction and size.

Everything is drawn from one seed, so a session is reproducible bit for bit.

Families (``FAMILIES``; ``Bench.random(seed, family=...)``, ``inclical simulate --family``)
span the probes and benches a lab meets. ``standard`` is the probe above and stays bit for
bit what it was; the others change one thing each, so a miss points at its cause:

=============  ==============================================================================
family         what differs from ``standard``
=============  ==============================================================================
standard       offsets ≤ 1.9 % g / 4 % of the field, misalignment ~0.5°, nonlinearity after
               the axes mix (own projection, 2nd–5th order), a quiet field, 1.5 °C warm-up
large-offset   raw offsets up to 25 % of the field per magnetometer axis and 5 % g per
               accelerometer axis; scales differing by up to 10 % between axes; every
               sensor axis 0.5–2° off its tool axis
nonlinear      nonlinearity before the axes mix (per channel, on the tool-frame component) as
               well as after it, of a different order in each half-space; a little cross-axis
               coupling (s_i += κ_i·s_j·s_k, |κ| ≤ 3e-4)
rough-stand    levelling errors of the quadrant and the sweep axis σ 0.03°, toolface marks
               σ 0.05° (the 90° between them σ 0.03°), operator scatter 3°
drifting       a field whose declination drifts 0.1–0.3°/h, dip 0.02–0.05°/h and total
               field 10–30 nT/h during the session; a board that warms by 5–8 °C, with
               temperature coefficients of bias (accelerometers ≤ 31 µg/°C, magnetometers
               ≤ 0.01 % of the field/°C) and of scale (≤ 30 / 50 ppm/°C) on every axis
=============  ==============================================================================
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from . import angles as ang
from .families import FAMILIES
from .plan import STAGE_ACCEL, PlannedPosition, full_plan
from .session import ADC_LIMIT, COLUMNS, Position, Session

NL_POWERS = (2, 3, 4, 5)


def _rot(axis: np.ndarray, angle_rad: float) -> NDArray[np.float64]:
    """Rotation matrix about a unit axis (Rodrigues)."""
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    r: NDArray[np.float64] = np.eye(3) + np.sin(angle_rad) * k + (1 - np.cos(angle_rad)) * (k @ k)
    return r


@dataclass
class TriadTruth:
    """One sensor triad: raw counts = bias + scale · p(axes · q(e)) (+ coupling, temperature, noise).

    q is the optional nonlinearity of each channel before the axes mix (on the tool-frame
    component), p the nonlinearity of each sensor's own projection after it.
    """

    bias: np.ndarray  # (3,) counts
    scale: np.ndarray  # (3,) counts per normalised unit
    axes: np.ndarray  # (3, 3) rows: sensitivity directions in the tool frame
    nl_pos: np.ndarray  # (3, len(NL_POWERS)) coefficients for a positive projection
    nl_neg: np.ndarray  # (3, len(NL_POWERS)) for a negative projection
    noise_counts: float  # white noise σ per sample
    tempco: np.ndarray  # (3,) counts per °C of residual bias drift about 20 °C
    pre_nl_pos: np.ndarray | None = None  # (3, P) q for a positive tool-frame component
    pre_nl_neg: np.ndarray | None = None  # (3, P) q for a negative one
    coupling: np.ndarray | None = None  # (3,) κ: s_i += κ_i · s_j · s_k (cross-axis coupling)
    tempco_scale: np.ndarray | None = None  # (3,) relative scale change per °C about 20 °C

    @staticmethod
    def _halves(s: np.ndarray, pos: np.ndarray, neg: np.ndarray) -> np.ndarray:
        pw = np.stack([s**k for k in NL_POWERS], -1)  # (…, 3, P)
        c = np.where((s >= 0)[..., None], pos, neg)
        p: NDArray[np.float64] = s + np.sum(pw * c, -1)
        return p

    def response(self, s: np.ndarray) -> np.ndarray:
        """Nonlinear response p(s) of each axis to its projection s (…, 3)."""
        return self._halves(np.asarray(s, float), self.nl_pos, self.nl_neg)

    def sensed(self, e: np.ndarray) -> np.ndarray:
        """Normalised sensor outputs before bias, scale and temperature, for vectors e (…, 3)."""
        e = np.asarray(e, float)
        if self.pre_nl_pos is not None and self.pre_nl_neg is not None:
            e = self._halves(e, self.pre_nl_pos, self.pre_nl_neg)
        p = self.response(np.einsum("ij,...j->...i", self.axes, e))
        if self.coupling is not None:
            p = p + self.coupling * p[..., [1, 2, 0]] * p[..., [2, 0, 1]]
        return p

    def counts(self, e: np.ndarray, temp_c: np.ndarray | float = 20.0) -> np.ndarray:
        """Noise-free counts (float) for field vectors e (…, 3) in normalised units."""
        dt = np.asarray(temp_c, float)[..., None] - 20.0
        scale = self.scale if self.tempco_scale is None else self.scale * (1.0 + self.tempco_scale * dt)
        counts: NDArray[np.float64] = self.bias + scale * self.sensed(e) + self.tempco * dt
        return counts

    def nonlinearity_max(self) -> float:
        """Largest deviation of the sensed output from the linear map along each axis."""
        s = np.linspace(-1, 1, 401)
        e = np.zeros((401 * 3, 3))
        for ax in range(3):
            e[ax * 401 : (ax + 1) * 401, ax] = s
        lin = e @ self.axes.T
        return float(np.max(np.abs(self.sensed(e) - lin)))

    @classmethod
    def random(
        cls,
        rng: np.random.Generator,
        *,
        scale: float,
        scale_spread: float,
        bias: float,
        misalign_deg: float,
        nl_range: tuple[float, float],
        asymmetry: float,
        noise: float,
        tempco: float,
    ) -> TriadTruth:
        rot = _rot(rng.normal(size=3), np.radians(rng.normal(0, misalign_deg)))
        axes = np.eye(3) + np.radians(misalign_deg) * rng.normal(size=(3, 3)) * (1 - np.eye(3))
        axes = (axes / np.linalg.norm(axes, axis=1, keepdims=True)) @ rot.T
        nl = []
        for _half in range(2):
            c = rng.normal(size=(3, len(NL_POWERS))) * np.array([1.0, 0.8, 0.5, 0.3])
            nl.append(c)
        # asymmetry: the negative half differs from the positive by a controlled share
        nl[1] = (1 - asymmetry) * nl[0] + asymmetry * nl[1]
        s = np.linspace(0, 1, 201)
        for ax in range(3):
            target = rng.uniform(*nl_range)
            dev = max(
                np.max(np.abs(sum(nl[h][ax, i] * (sgn * s) ** k for i, k in enumerate(NL_POWERS))))
                for h, sgn in ((0, 1), (1, -1))
            )
            for h in range(2):
                nl[h][ax] *= target / dev
        return cls(
            bias=rng.uniform(-bias, bias, 3),
            scale=scale * (1 + rng.uniform(-scale_spread, scale_spread, 3)),
            axes=axes,
            nl_pos=nl[0],
            nl_neg=nl[1],
            noise_counts=noise,
            tempco=rng.uniform(-tempco, tempco, 3),
        )


def _cone_axes(rng: np.random.Generator, lo_deg: float, hi_deg: float) -> np.ndarray:
    """Sensitivity directions (rows), each tilted from its tool axis by lo…hi degrees."""
    axes = np.empty((3, 3))
    for k in range(3):
        e = np.eye(3)[k]
        perp = np.cross(e, rng.normal(size=3))
        axes[k] = _rot(perp, np.radians(rng.uniform(lo_deg, hi_deg))) @ e
    return axes


def _half_space_nl(rng: np.random.Generator, nl_range: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """Nonlinearity per half-space whose highest power differs between the halves.

    For each axis one half gets a polynomial up to a low order (2 or 3) and the other up
    to a high one (4 or 5), both scaled so the larger peak over [0, 1] is in nl_range.
    """
    pos, neg = np.zeros((3, len(NL_POWERS))), np.zeros((3, len(NL_POWERS)))
    s = np.linspace(0, 1, 201)
    for ax in range(3):
        low, high = int(rng.integers(2, 4)), int(rng.integers(4, 6))
        orders = (low, high) if rng.uniform() < 0.5 else (high, low)
        for half, order in zip((pos, neg), orders, strict=True):
            c = rng.normal(size=len(NL_POWERS)) * np.array([1.0, 0.8, 0.5, 0.3])
            c[[k > order for k in NL_POWERS]] = 0.0
            c[NL_POWERS.index(order)] = np.sign(c[NL_POWERS.index(order)]) * max(
                abs(c[NL_POWERS.index(order)]), 0.5
            )  # the top power is really there
            half[ax] = c
        target = rng.uniform(*nl_range)
        dev = max(
            np.max(np.abs(sum(h[ax, i] * (sgn * s) ** k for i, k in enumerate(NL_POWERS))))
            for h, sgn in ((pos, 1), (neg, -1))
        )
        pos[ax] *= target / dev
        neg[ax] *= target / dev
    return pos, neg


@dataclass
class ProbeTruth:
    """A simulated probe: the truth of both triads."""

    accel: TriadTruth
    mag: TriadTruth
    model: str = "SIM-33"
    serial: str = "0001"

    @classmethod
    def random(cls, rng: np.random.Generator, serial: str = "0001") -> ProbeTruth:
        accel = TriadTruth.random(
            rng,
            scale=16000.0,
            scale_spread=0.04,
            bias=300.0,
            misalign_deg=0.4,
            nl_range=(0.002, 0.005),
            asymmetry=0.5,
            noise=3.0,
            tempco=0.3,
        )
        mag = TriadTruth.random(
            rng,
            scale=20000.0,
            scale_spread=0.06,
            bias=800.0,
            misalign_deg=0.5,
            nl_range=(0.001, 0.002),
            asymmetry=0.8,
            noise=4.0,
            tempco=0.5,
        )
        return cls(accel=accel, mag=mag, serial=serial)

    @classmethod
    def large_offset(cls, rng: np.random.Generator, serial: str = "0001") -> ProbeTruth:
        """Offsets up to 5 % g / 25 % of the field per axis, scales ±5 %, axes 0.5–2° off."""
        probe = cls.random(rng, serial)
        for triad, full, frac in ((probe.accel, 16000.0, 0.05), (probe.mag, 20000.0, 0.25)):
            lim = frac * full
            triad.bias = rng.uniform(0.3, 1.0, 3) * lim * rng.choice([-1.0, 1.0], 3)
            triad.scale = full * (1 + rng.uniform(-0.05, 0.05, 3))
            triad.axes = _cone_axes(rng, 0.5, 2.0)
        return probe

    @classmethod
    def nonlinear(cls, rng: np.random.Generator, serial: str = "0001") -> ProbeTruth:
        """Nonlinearity before and after the axes mix, different orders per half; coupling."""
        probe = cls.random(rng, serial)
        for triad, post, pre in (
            (probe.accel, (0.002, 0.005), (0.001, 0.003)),
            (probe.mag, (0.001, 0.003), (0.0005, 0.0015)),
        ):
            triad.nl_pos, triad.nl_neg = _half_space_nl(rng, post)
            triad.pre_nl_pos, triad.pre_nl_neg = _half_space_nl(rng, pre)
            triad.coupling = rng.uniform(-3e-4, 3e-4, 3)
        return probe

    @classmethod
    def warming(cls, rng: np.random.Generator, serial: str = "0001") -> ProbeTruth:
        """Temperature coefficients of bias (≈30 µg/°C, ≈0.01 % of the field/°C) and of scale."""
        probe = cls.random(rng, serial)
        probe.accel.tempco = rng.uniform(-0.5, 0.5, 3)  # counts/°C; 16000 counts = 1 g
        probe.accel.tempco_scale = rng.uniform(-3e-5, 3e-5, 3)  # 30 ppm/°C
        probe.mag.tempco = rng.uniform(-2.0, 2.0, 3)  # 20000 counts = the field
        probe.mag.tempco_scale = rng.uniform(-5e-5, 5e-5, 3)
        return probe

    def frames(self, g: np.ndarray, b: np.ndarray, temp_c: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """Raw integer frames (n, 6) for per-sample unit g and normalised b (n, 3)."""
        a = self.accel.counts(g, temp_c)
        m = self.mag.counts(b, temp_c)
        raw = np.concatenate(
            [a + rng.normal(0, self.accel.noise_counts, a.shape), m + rng.normal(0, self.mag.noise_counts, m.shape)], -1
        )
        frames: NDArray[np.float64] = np.clip(np.rint(raw), -ADC_LIMIT, ADC_LIMIT)
        return frames


@dataclass
class FieldTruth:
    """Local geomagnetic field with a slow diurnal variation about its daily mean."""

    dip_deg: float = 72.0
    total_nt: float = 52400.0
    dec_var_deg: float = 0.03  # amplitude of the declination variation
    dip_var_deg: float = 0.01
    total_var_nt: float = 15.0
    phase: float = 0.0
    period_s: float = 86400.0
    dec_drift_deg_h: float = 0.0  # steady drift during the session (a disturbed day)
    dip_drift_deg_h: float = 0.0
    total_drift_nt_h: float = 0.0

    def b_ned(self, t_s: np.ndarray | float) -> np.ndarray:
        """Field in NED in units of the daily-mean total field, relative to mean magnetic north."""
        t = np.asarray(t_s, float)
        w = 2 * np.pi * t / self.period_s + self.phase
        h = t / 3600.0
        dec = self.dec_var_deg * np.sin(w) + self.dec_drift_deg_h * h
        dip = self.dip_deg + self.dip_var_deg * np.sin(w + 1.0) + self.dip_drift_deg_h * h
        tot = 1.0 + (self.total_var_nt * np.sin(w + 2.0) + self.total_drift_nt_h * h) / self.total_nt
        return ang.field_ned(dip, dec, tot)

    @classmethod
    def random(cls, rng: np.random.Generator) -> FieldTruth:
        return cls(
            dip_deg=rng.uniform(65, 78),
            total_nt=rng.uniform(48000, 58000),
            dec_var_deg=rng.uniform(0.01, 0.05),
            dip_var_deg=rng.uniform(0.003, 0.015),
            total_var_nt=rng.uniform(5, 25),
            phase=rng.uniform(0, 2 * np.pi),
        )

    @classmethod
    def drifting(cls, rng: np.random.Generator) -> FieldTruth:
        f = cls.random(rng)
        sign = rng.choice([-1.0, 1.0], 3)
        f.dec_drift_deg_h = float(sign[0] * rng.uniform(0.1, 0.3))
        f.dip_drift_deg_h = float(sign[1] * rng.uniform(0.02, 0.05))
        f.total_drift_nt_h = float(sign[2] * rng.uniform(10.0, 30.0))
        return f


#: the rough stand's toolface marks: σ of the 90° mark's error, and of the 180° mark's
#: error beyond it (the error of the 90° between them). Their common error, the mean of the
#: two, turns the calibrated toolface zero and no session shows it (tests/core/test_toolface_zero.py)
ROUGH_MARK_DEG = 0.05
ROUGH_MARKS_90_DEG = 0.03


@dataclass
class StandTruth:
    """The calibration stand and the operator at it."""

    delta_alpha_deg: float = 0.0  # limb zero offset to magnetic north (Δα)
    level_horizontal_deg: float = 0.0  # quadrant levelling of the tool for plane 0
    level_sweep_deg: float = 0.0  # tilt of the zenith sweep axis (planes 1, 2 and stage 2)
    mark90_deg: float = 0.0  # toolface error of the 90° mark
    mark180_deg: float = 0.0  # toolface error of the 180° mark
    limb_noise_deg: float = 0.01
    operator_deg: float = 2.0  # how far from a nominal zenith/toolface the operator lands
    quadrant_noise_deg: float = 0.01

    @classmethod
    def random(cls, rng: np.random.Generator) -> StandTruth:
        m90 = rng.normal(0, 0.005)
        return cls(
            delta_alpha_deg=rng.uniform(-3, 3),
            level_horizontal_deg=rng.normal(0, 0.003),
            level_sweep_deg=rng.normal(0, 0.003),
            mark90_deg=m90,
            mark180_deg=m90 + rng.normal(0, 0.005),
        )

    @classmethod
    def rough(cls, rng: np.random.Generator) -> StandTruth:
        """A worn stand: levelling σ 0.03°, toolface marks σ 0.05° (their 90° σ 0.03°)."""
        m90 = rng.normal(0, ROUGH_MARK_DEG)
        return cls(
            delta_alpha_deg=rng.uniform(-3, 3),
            level_horizontal_deg=rng.normal(0, 0.03),
            level_sweep_deg=rng.normal(0, 0.03),
            mark90_deg=m90,
            mark180_deg=m90 + rng.normal(0, ROUGH_MARKS_90_DEG),
            operator_deg=3.0,
        )

    def exact(self) -> StandTruth:
        """The same stand with exact levelling and marks (the limb, Δα and operator as they are)."""
        return dataclasses.replace(self, level_horizontal_deg=0.0, level_sweep_deg=0.0, mark90_deg=0.0, mark180_deg=0.0)

    def operator_error(self, rng: np.random.Generator) -> float:
        return float(np.clip(rng.normal(0, self.operator_deg), -2.5 * self.operator_deg, 2.5 * self.operator_deg))

    def attitude(self, p: PlannedPosition, rng: np.random.Generator) -> tuple[np.ndarray, float]:
        """True tool→NED rotation for a planned position, and the limb reading taken."""
        limb = p.dials.get("azimuth_limb_deg", p.azimuth_deg)
        a_true = limb + self.delta_alpha_deg + rng.normal(0, self.limb_noise_deg)
        if p.stage == STAGE_ACCEL and p.plane == 0:
            c = ang.tool_to_ned(
                90.0 + self.level_horizontal_deg, a_true, p.dials["sweep_deg"] + self.operator_error(rng)
            )
            return c, p.azimuth_deg
        if p.stage == STAGE_ACCEL:
            mark = p.dials["toolface_mark_deg"] + (self.mark90_deg if p.plane == 1 else self.mark180_deg)
            psi = p.dials["sweep_deg"] + self.operator_error(rng)
            c = ang.tool_to_ned(psi, a_true, mark)
        else:
            c = ang.tool_to_ned(
                p.zenith_deg + self.operator_error(rng),
                p.azimuth_deg + a_true - limb,
                p.toolface_deg + self.operator_error(rng),
            )
        ua = np.array([np.cos(np.radians(a_true)), np.sin(np.radians(a_true)), 0.0])
        return _rot(ua, np.radians(self.level_sweep_deg)) @ c, p.azimuth_deg


SLIP_KINDS = ("zenith", "toolface", "tilt", "limb")


@dataclass(frozen=True)
class OperatorSlip:
    """A position the operator set wrong, for tests of the quality gates.

    - ``zenith``: the tool axis tilted by `deg` in its vertical plane (plane 0: not horizontal);
    - ``toolface``: the tool turned by `deg` about its own axis (a wrong toolface mark);
    - ``tilt``: gravity moved `deg` out of the stage-1 rotation plane (any point, vertical ones too);
    - ``limb``: the azimuth limb `deg` away from the setting the plan asked (and recorded).
    """

    kind: str
    deg: float

    def __post_init__(self) -> None:
        if self.kind not in SLIP_KINDS:
            raise ValueError(f"unknown slip {self.kind!r} (known: {', '.join(SLIP_KINDS)})")

    def apply(self, c: NDArray[np.float64], plane: int) -> NDArray[np.float64]:
        """The attitude the slip gives instead of c (tool→NED)."""
        a = np.radians(self.deg)
        if self.kind == "toolface":
            return c @ _rot(np.array([0.0, 0.0, 1.0]), a).T
        if self.kind == "limb":
            return _rot(np.array([0.0, 0.0, 1.0]), a) @ c
        if self.kind == "zenith":
            axis = np.cross(c[:, 2], [0.0, 0.0, 1.0])
            if np.linalg.norm(axis) < 1e-6:
                axis = c[:, 0]
            return _rot(axis, a) @ c
        g = c.T @ np.array([0.0, 0.0, 1.0])
        perp = np.eye(3)[{0: 2, 1: 1, 2: 0}[plane]]
        return c @ _rot(np.cross(g, perp), a).T


@dataclass
class SimTruth:
    """What the simulation knows and the solver must not: for tests and the oracle."""

    probe: ProbeTruth
    field: FieldTruth
    stand: StandTruth
    #: position id -> (C (3,3), t_mid_s); dataclasses.field, as `field` in here is the FieldTruth
    attitudes: dict[str, tuple[NDArray[np.float64], float]] = dataclasses.field(default_factory=dict)


@dataclass
class Bench:
    """A probe on a stand in a field: captures positions like an operator would."""

    probe: ProbeTruth
    field: FieldTruth
    stand: StandTruth
    rng: np.random.Generator
    rate_hz: float = 20.0
    window_s: float = 2.0
    temp0_c: float = 22.0
    temp_rise_c: float = 1.5  # the board warms by this much, approached with time constant
    temp_tau_s: float = 1800.0
    family: str = "standard"

    @classmethod
    def random(cls, seed: int, family: str = "standard") -> Bench:
        """A seeded probe of a family (FAMILIES) on a stand in a field."""
        if family not in FAMILIES:
            raise ValueError(f"unknown simulator family {family!r} (known: {', '.join(FAMILIES)})")
        rng = np.random.default_rng(seed)
        serial = f"{seed % 10000:04d}"
        if family == "standard":  # the draws of the original simulator, unchanged
            probe = ProbeTruth.random(rng, serial=serial)
            return cls(probe=probe, field=FieldTruth.random(rng), stand=StandTruth.random(rng), rng=rng)
        # the other families draw from their own stream so the standard one stays as it was
        rng = np.random.default_rng([seed, FAMILIES.index(family)])
        makers = {
            "large-offset": ProbeTruth.large_offset,
            "nonlinear": ProbeTruth.nonlinear,
            "drifting": ProbeTruth.warming,
        }
        probe = makers.get(family, ProbeTruth.random)(rng, serial)
        fld = FieldTruth.drifting(rng) if family == "drifting" else FieldTruth.random(rng)
        stand = StandTruth.rough(rng) if family == "rough-stand" else StandTruth.random(rng)
        bench = cls(probe=probe, field=fld, stand=stand, rng=rng, family=family)
        if family == "drifting":
            bench.temp_rise_c, bench.temp_tau_s = float(rng.uniform(5.0, 8.0)), 1500.0
        return bench

    def temperature(self, t_s: np.ndarray) -> np.ndarray:
        """Board temperature: warms by temp_rise_c (1.5 °C by default) over the first hour."""
        return self.temp0_c + self.temp_rise_c * (1 - np.exp(-np.asarray(t_s) / self.temp_tau_s))

    def capture(self, c: np.ndarray, t0_s: float) -> np.ndarray:
        """A still window at attitude c: (n, 8) samples in session column order."""
        n = max(1, int(round(self.window_s * self.rate_hz)))
        t = t0_s + np.arange(n) / self.rate_hz
        g = np.broadcast_to(c.T @ np.array([0.0, 0.0, 1.0]), (n, 3))
        b = np.einsum("ji,nj->ni", c, self.field.b_ned(t))
        temp = self.temperature(t) + self.rng.normal(0, 0.02, n)
        raw = self.probe.frames(g, b, temp, self.rng)
        return np.column_stack([raw, np.round(temp, 2), np.round(t, 3)])

    def measure(self, c: np.ndarray, t_s: float = 0.0) -> np.ndarray:
        """Mean raw frame (6,) of a still window at attitude c — a held-out measurement."""
        frame: NDArray[np.float64] = self.capture(c, t_s)[:, :6].mean(axis=0)
        return frame

    def true_vectors(self, c: np.ndarray, t_s: float) -> tuple[np.ndarray, np.ndarray]:
        """Unit g and the field b (daily-mean units) in the tool frame at time t."""
        return c.T @ np.array([0.0, 0.0, 1.0]), c.T @ self.field.b_ned(t_s)


def simulate_session(
    seed: int = 1,
    verification: bool = False,
    *,
    step_s: float = 60.0,
    bench: Bench | None = None,
    family: str = "standard",
    slips: dict[str, OperatorSlip] | None = None,
) -> tuple[Session, SimTruth]:
    """A complete session (48 positions, plus verification ones) and the truth behind it.

    slips: positions the operator set wrong (by id); their recorded settings are the plan's.
    """
    bench = bench or Bench.random(seed, family)
    truth = SimTruth(probe=bench.probe, field=bench.field, stand=bench.stand)
    started = _dt.datetime(2026, 12, 12, 8, 0, 0, tzinfo=_dt.UTC)
    session = Session(
        probe={"model": bench.probe.model, "serial": bench.probe.serial},
        operator="Simulated operator",
        site={
            "name": "Simulated stand",
            "latitude_deg": 56.86,
            "longitude_deg": 35.90,
            "total_field_nt": round(bench.field.total_nt, 1),
            "dip_deg": round(bench.field.dip_deg, 3),
        },
        started_utc=started.strftime("%Y-%m-%dT%H:%M:%SZ"),
        columns=list(COLUMNS),
        # the standard family's sessions stay byte for byte as before (the shipped demo is one)
        extra={"simulated": {"seed": seed} if bench.family == "standard" else {"seed": seed, "family": bench.family}},
    )
    for k, p in enumerate(full_plan(verification=verification)):
        c, limb = bench.stand.attitude(p, bench.rng)
        if slips and p.id in slips:
            c = slips[p.id].apply(c, p.plane if p.plane is not None else -1)
        t0 = k * step_s
        samples = bench.capture(c, t0)
        ref: dict[str, Any] = {"azimuth_deg": limb, "zenith_deg": None}
        if p.stage == "verification":
            inc = float(ang.inclination(c.T @ np.array([0.0, 0.0, 1.0])))
            ref["zenith_deg"] = round(inc + bench.rng.normal(0, bench.stand.quadrant_noise_deg), 3)
        session.positions.append(
            Position(
                id=p.id, stage=p.stage, plane=p.plane, step=p.step, nominal=p.nominal, reference=ref, samples=samples
            )
        )
        truth.attitudes[p.id] = (c, t0 + bench.window_s / 2)
    return session, truth


def random_attitudes(
    rng: np.random.Generator, n: int, band_deg: tuple[float, float] = ang.AZIMUTH_BAND_DEG
) -> np.ndarray:
    """n rotations uniform over the sphere of tool axes within the inclination band."""
    lo, hi = np.cos(np.radians(band_deg[0])), np.cos(np.radians(band_deg[1]))
    inc = np.degrees(np.arccos(rng.uniform(hi, lo, n)))
    return ang.tool_to_ned(inc, rng.uniform(0, 360, n), rng.uniform(0, 360, n))

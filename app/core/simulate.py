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
"""

from __future__ import annotations

import datetime as _dt
from dataclasses import dataclass, field

import numpy as np

from . import angles as ang
from .plan import STAGE_ACCEL, PlannedPosition, full_plan
from .session import ADC_LIMIT, COLUMNS, Position, Session

NL_POWERS = (2, 3, 4, 5)


def _rot(axis: np.ndarray, angle_rad: float) -> np.ndarray:
    """Rotation matrix about a unit axis (Rodrigues)."""
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle_rad) * k + (1 - np.cos(angle_rad)) * (k @ k)


@dataclass
class TriadTruth:
    """One sensor triad: raw counts = bias + scale · p(axes · e) (+ temperature, noise)."""

    bias: np.ndarray        # (3,) counts
    scale: np.ndarray       # (3,) counts per normalised unit
    axes: np.ndarray        # (3, 3) rows: sensitivity directions in the tool frame
    nl_pos: np.ndarray      # (3, len(NL_POWERS)) coefficients for a positive projection
    nl_neg: np.ndarray      # (3, len(NL_POWERS)) for a negative projection
    noise_counts: float     # white noise σ per sample
    tempco: np.ndarray      # (3,) counts per °C of residual bias drift about 20 °C

    def response(self, s: np.ndarray) -> np.ndarray:
        """Nonlinear response p(s) of each axis to its projection s (…, 3)."""
        s = np.asarray(s, float)
        pw = np.stack([s**k for k in NL_POWERS], -1)          # (…, 3, P)
        c = np.where((s >= 0)[..., None], self.nl_pos, self.nl_neg)
        return s + np.sum(pw * c, -1)

    def counts(self, e: np.ndarray, temp_c: np.ndarray | float = 20.0) -> np.ndarray:
        """Noise-free counts (float) for field vectors e (…, 3) in normalised units."""
        s = np.einsum("ij,...j->...i", self.axes, np.asarray(e, float))
        t = np.asarray(temp_c, float)[..., None]
        return self.bias + self.scale * self.response(s) + self.tempco * (t - 20.0)

    def nonlinearity_max(self) -> float:
        s = np.linspace(-1, 1, 401)[:, None].repeat(3, 1)
        return float(np.max(np.abs(self.response(s) - s)))

    @classmethod
    def random(cls, rng: np.random.Generator, *, scale: float, scale_spread: float, bias: float,
               misalign_deg: float, nl_range: tuple[float, float], asymmetry: float,
               noise: float, tempco: float) -> "TriadTruth":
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
            dev = max(np.max(np.abs(sum(nl[h][ax, i] * (sgn * s) ** k for i, k in enumerate(NL_POWERS))))
                      for h, sgn in ((0, 1), (1, -1)))
            for h in range(2):
                nl[h][ax] *= target / dev
        return cls(
            bias=rng.uniform(-bias, bias, 3),
            scale=scale * (1 + rng.uniform(-scale_spread, scale_spread, 3)),
            axes=axes, nl_pos=nl[0], nl_neg=nl[1], noise_counts=noise,
            tempco=rng.uniform(-tempco, tempco, 3),
        )


@dataclass
class ProbeTruth:
    """A simulated probe: the truth of both triads."""

    accel: TriadTruth
    mag: TriadTruth
    model: str = "SIM-33"
    serial: str = "0001"

    @classmethod
    def random(cls, rng: np.random.Generator, serial: str = "0001") -> "ProbeTruth":
        accel = TriadTruth.random(rng, scale=16000.0, scale_spread=0.04, bias=300.0, misalign_deg=0.4,
                                  nl_range=(0.002, 0.005), asymmetry=0.5, noise=3.0, tempco=0.3)
        mag = TriadTruth.random(rng, scale=20000.0, scale_spread=0.06, bias=800.0, misalign_deg=0.5,
                                nl_range=(0.001, 0.002), asymmetry=0.8, noise=4.0, tempco=0.5)
        return cls(accel=accel, mag=mag, serial=serial)

    def frames(self, g: np.ndarray, b: np.ndarray, temp_c: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """Raw integer frames (n, 6) for per-sample unit g and normalised b (n, 3)."""
        a = self.accel.counts(g, temp_c)
        m = self.mag.counts(b, temp_c)
        raw = np.concatenate([a + rng.normal(0, self.accel.noise_counts, a.shape),
                              m + rng.normal(0, self.mag.noise_counts, m.shape)], -1)
        return np.clip(np.rint(raw), -ADC_LIMIT, ADC_LIMIT)


@dataclass
class FieldTruth:
    """Local geomagnetic field with a slow diurnal variation about its daily mean."""

    dip_deg: float = 72.0
    total_nt: float = 52400.0
    dec_var_deg: float = 0.03     # amplitude of the declination variation
    dip_var_deg: float = 0.01
    total_var_nt: float = 15.0
    phase: float = 0.0
    period_s: float = 86400.0

    def b_ned(self, t_s: np.ndarray | float) -> np.ndarray:
        """Field in NED in units of the daily-mean total field, relative to mean magnetic north."""
        w = 2 * np.pi * np.asarray(t_s, float) / self.period_s + self.phase
        dec = self.dec_var_deg * np.sin(w)
        dip = self.dip_deg + self.dip_var_deg * np.sin(w + 1.0)
        tot = 1.0 + self.total_var_nt / self.total_nt * np.sin(w + 2.0)
        return ang.field_ned(dip, dec, tot)

    @classmethod
    def random(cls, rng: np.random.Generator) -> "FieldTruth":
        return cls(dip_deg=rng.uniform(65, 78), total_nt=rng.uniform(48000, 58000),
                   dec_var_deg=rng.uniform(0.01, 0.05), dip_var_deg=rng.uniform(0.003, 0.015),
                   total_var_nt=rng.uniform(5, 25), phase=rng.uniform(0, 2 * np.pi))


@dataclass
class StandTruth:
    """The calibration stand and the operator at it."""

    delta_alpha_deg: float = 0.0      # limb zero offset to magnetic north (Δα)
    level_horizontal_deg: float = 0.0  # quadrant levelling of the tool for plane 0
    level_sweep_deg: float = 0.0      # tilt of the zenith sweep axis (planes 1, 2 and stage 2)
    mark90_deg: float = 0.0           # toolface error of the 90° mark
    mark180_deg: float = 0.0          # toolface error of the 180° mark
    limb_noise_deg: float = 0.01
    operator_deg: float = 2.0         # how far from a nominal zenith/toolface the operator lands
    quadrant_noise_deg: float = 0.01

    @classmethod
    def random(cls, rng: np.random.Generator) -> "StandTruth":
        m90 = rng.normal(0, 0.005)
        return cls(delta_alpha_deg=rng.uniform(-3, 3), level_horizontal_deg=rng.normal(0, 0.003),
                   level_sweep_deg=rng.normal(0, 0.003), mark90_deg=m90,
                   mark180_deg=m90 + rng.normal(0, 0.005))

    def operator_error(self, rng: np.random.Generator) -> float:
        return float(np.clip(rng.normal(0, self.operator_deg), -2.5 * self.operator_deg, 2.5 * self.operator_deg))

    def attitude(self, p: PlannedPosition, rng: np.random.Generator) -> tuple[np.ndarray, float]:
        """True tool→NED rotation for a planned position, and the limb reading taken."""
        limb = p.dials.get("azimuth_limb_deg", p.azimuth_deg)
        a_true = limb + self.delta_alpha_deg + rng.normal(0, self.limb_noise_deg)
        if p.stage == STAGE_ACCEL and p.plane == 0:
            c = ang.tool_to_ned(90.0 + self.level_horizontal_deg, a_true,
                                p.dials["sweep_deg"] + self.operator_error(rng))
            return c, p.azimuth_deg
        if p.stage == STAGE_ACCEL:
            mark = p.dials["toolface_mark_deg"] + (self.mark90_deg if p.plane == 1 else self.mark180_deg)
            psi = p.dials["sweep_deg"] + self.operator_error(rng)
            c = ang.tool_to_ned(psi, a_true, mark)
        else:
            c = ang.tool_to_ned(p.zenith_deg + self.operator_error(rng), p.azimuth_deg + a_true - limb,
                                p.toolface_deg + self.operator_error(rng))
        ua = np.array([np.cos(np.radians(a_true)), np.sin(np.radians(a_true)), 0.0])
        return _rot(ua, np.radians(self.level_sweep_deg)) @ c, p.azimuth_deg


@dataclass
class SimTruth:
    """What the simulation knows and the solver must not: for tests and the oracle."""

    probe: ProbeTruth
    field: FieldTruth
    stand: StandTruth
    attitudes: dict = field(default_factory=dict)  # position id -> (C (3,3), t_mid_s)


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

    @classmethod
    def random(cls, seed: int) -> "Bench":
        rng = np.random.default_rng(seed)
        probe = ProbeTruth.random(rng, serial=f"{seed % 10000:04d}")
        return cls(probe=probe, field=FieldTruth.random(rng), stand=StandTruth.random(rng), rng=rng)

    def temperature(self, t_s: np.ndarray) -> np.ndarray:
        """Board temperature: warms by ~1.5 °C over the first hour."""
        return self.temp0_c + 1.5 * (1 - np.exp(-np.asarray(t_s) / 1800.0))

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
        return self.capture(c, t_s)[:, :6].mean(axis=0)

    def true_vectors(self, c: np.ndarray, t_s: float) -> tuple[np.ndarray, np.ndarray]:
        """Unit g and the field b (daily-mean units) in the tool frame at time t."""
        return c.T @ np.array([0.0, 0.0, 1.0]), c.T @ self.field.b_ned(t_s)


def simulate_session(seed: int = 1, verification: bool = False, *, step_s: float = 60.0,
                     bench: Bench | None = None) -> tuple[Session, SimTruth]:
    """A complete session (48 positions, plus verification ones) and the truth behind it."""
    bench = bench or Bench.random(seed)
    truth = SimTruth(probe=bench.probe, field=bench.field, stand=bench.stand)
    started = _dt.datetime(2026, 12, 12, 8, 0, 0, tzinfo=_dt.timezone.utc)
    session = Session(
        probe={"model": bench.probe.model, "serial": bench.probe.serial},
        operator="Simulated operator",
        site={"name": "Simulated stand", "latitude_deg": 56.86, "longitude_deg": 35.90,
              "total_field_nt": round(bench.field.total_nt, 1), "dip_deg": round(bench.field.dip_deg, 3)},
        started_utc=started.strftime("%Y-%m-%dT%H:%M:%SZ"),
        columns=list(COLUMNS),
        extra={"simulated": {"seed": seed}},
    )
    for k, p in enumerate(full_plan(verification=verification)):
        c, limb = bench.stand.attitude(p, bench.rng)
        t0 = k * step_s
        samples = bench.capture(c, t0)
        ref: dict = {"azimuth_deg": limb, "zenith_deg": None}
        if p.stage == "verification":
            inc = float(ang.inclination(c.T @ np.array([0.0, 0.0, 1.0])))
            ref["zenith_deg"] = round(inc + bench.rng.normal(0, bench.stand.quadrant_noise_deg), 3)
        session.positions.append(Position(id=p.id, stage=p.stage, plane=p.plane,
                                          step=p.step, nominal=p.nominal, reference=ref, samples=samples))
        truth.attitudes[p.id] = (c, t0 + bench.window_s / 2)
    return session, truth


def random_attitudes(rng: np.random.Generator, n: int, band_deg: tuple[float, float] = ang.AZIMUTH_BAND_DEG
                     ) -> np.ndarray:
    """n rotations uniform over the sphere of tool axes within the inclination band."""
    lo, hi = np.cos(np.radians(band_deg[0])), np.cos(np.radians(band_deg[1]))
    inc = np.degrees(np.arccos(rng.uniform(hi, lo, n)))
    return ang.tool_to_ned(inc, rng.uniform(0, 360, n), rng.uniform(0, 360, n))

"""Attitude ↔ sensor vectors, exactly as conventions.md defines them.

Tool frame: z along the tool axis downhole, y to the high side at toolface 0.
Earth frame: NED. All functions accept scalars or arrays (broadcast, last axis = xyz).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

#: Inclinations closer than this to vertical leave azimuth and toolface undefined.
VERTICAL_LIMIT_DEG = 0.05
#: The azimuth statistics of the paper, and our azimuth residuals, exclude I outside this band.
AZIMUTH_BAND_DEG = (6.5, 173.5)


def in_azimuth_band(inclination_deg: ArrayLike) -> NDArray[np.bool_]:
    """True where the inclination lies strictly inside AZIMUTH_BAND_DEG (NaN: False)."""
    i = np.asarray(inclination_deg, float)
    return (i > AZIMUTH_BAND_DEG[0]) & (i < AZIMUTH_BAND_DEG[1])


def tool_to_ned(inclination_deg: ArrayLike, azimuth_deg: ArrayLike, toolface_deg: ArrayLike) -> NDArray[np.float64]:
    """Rotation matrix C (…, 3, 3) with v_ned = C @ v_tool; columns are the tool axes in NED."""
    i = np.radians(np.asarray(inclination_deg, float))
    a = np.radians(np.asarray(azimuth_deg, float))
    t = np.radians(np.asarray(toolface_deg, float))
    i, a, t = np.broadcast_arrays(i, a, t)
    si, ci, sa, ca, st, ct = np.sin(i), np.cos(i), np.sin(a), np.cos(a), np.sin(t), np.cos(t)
    z = np.stack([si * ca, si * sa, ci], -1)
    h = np.stack([ci * ca, ci * sa, -si], -1)  # high side, perpendicular to the axis
    x0 = np.cross(h, z)
    y = ct[..., None] * h - st[..., None] * x0
    x = ct[..., None] * x0 + st[..., None] * h
    return np.stack([x, y, z], -1)


def field_ned(dip_deg: ArrayLike, declination_deg: ArrayLike = 0.0, total: ArrayLike = 1.0) -> NDArray[np.float64]:
    """Geomagnetic field in NED (magnetic north when declination is 0)."""
    d = np.radians(np.asarray(dip_deg, float))
    e = np.radians(np.asarray(declination_deg, float))
    d, e, tot = np.broadcast_arrays(d, e, np.asarray(total, float))
    out: NDArray[np.float64] = tot[..., None] * np.stack([np.cos(d) * np.cos(e), np.cos(d) * np.sin(e), np.sin(d)], -1)
    return out


def vectors_from_angles(
    inclination_deg: ArrayLike,
    azimuth_deg: ArrayLike,
    toolface_deg: ArrayLike,
    dip_deg: ArrayLike = 72.0,
    declination_deg: ArrayLike = 0.0,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Unit gravity and field vectors in the tool frame for an attitude (magnetic azimuth)."""
    c = tool_to_ned(inclination_deg, azimuth_deg, toolface_deg)
    down = np.array([0.0, 0.0, 1.0])
    g = np.einsum("...ji,j->...i", c, down)
    bn = field_ned(dip_deg, declination_deg)
    b = np.einsum("...ji,...j->...i", c, np.broadcast_to(bn, c.shape[:-1]))
    return g, b


def inclination(g: ArrayLike) -> NDArray[np.float64]:
    """Zenith angle, degrees, from a gravity vector of any length."""
    g = np.asarray(g, float)
    deg: NDArray[np.float64] = np.degrees(np.arctan2(np.hypot(g[..., 0], g[..., 1]), g[..., 2]))
    return deg


def toolface(g: ArrayLike) -> NDArray[np.float64]:
    """Gravity toolface, degrees in [0, 360)."""
    g = np.asarray(g, float)
    deg: NDArray[np.float64] = np.degrees(np.arctan2(-g[..., 0], -g[..., 1])) % 360.0
    return deg


def azimuth(g: ArrayLike, b: ArrayLike) -> NDArray[np.float64]:
    """Magnetic azimuth, degrees in [0, 360), by the ISCWSA form of conventions.md."""
    g = np.asarray(g, float)
    b = np.asarray(b, float)
    gx, gy, gz = g[..., 0], g[..., 1], g[..., 2]
    bx, by, bz = b[..., 0], b[..., 1], b[..., 2]
    gn = np.sqrt(gx * gx + gy * gy + gz * gz)
    num = (gx * by - gy * bx) * gn
    den = bz * (gx * gx + gy * gy) - gz * (gx * bx + gy * by)
    deg: NDArray[np.float64] = np.degrees(np.arctan2(num, den)) % 360.0
    return deg


def angles(g: ArrayLike, b: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """(inclination, azimuth, toolface) in degrees; azimuth/toolface NaN where vertical."""
    inc = inclination(g)
    az = azimuth(g, b)
    tf = toolface(g)
    vertical = (inc < VERTICAL_LIMIT_DEG) | (inc > 180.0 - VERTICAL_LIMIT_DEG)
    az = np.where(vertical, np.nan, az)
    tf = np.where(vertical, np.nan, tf)
    return inc, az, tf


def dip(g: ArrayLike, b: ArrayLike) -> NDArray[np.float64]:
    """Dip angle, degrees, seen by the probe: angle of b below the horizontal plane."""
    g = np.asarray(g, float)
    b = np.asarray(b, float)
    s = np.sum(g * b, -1) / (np.linalg.norm(g, axis=-1) * np.linalg.norm(b, axis=-1))
    deg: NDArray[np.float64] = np.degrees(np.arcsin(np.clip(s, -1.0, 1.0)))
    return deg


def wrap180(deg: ArrayLike) -> NDArray[np.float64]:
    """An angle difference folded into [-180, 180)."""
    return (np.asarray(deg, float) + 180.0) % 360.0 - 180.0

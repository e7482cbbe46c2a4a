"""Rigid-body equations of motion over a spherical, ellipsoidal or flat Earth (report chapter 2).

Pure functions of arrays batched over a leading aircraft axis.  Velocities are
inertial, in body axes (ft/s); rates inertial, body axes (rad/s).
"""
from __future__ import annotations

import numpy as np

from .compiled import kernel
from .earth import Earth
from .frames import guarded_cos, to_local


def earth_rate_body(t_bv_m, lat, omega_rps) -> np.ndarray:
    """Earth rotation in body axes [p_b^E q_b^E r_b^E], eq. [RH 2.1] (rad/s)."""
    local = np.stack([np.cos(lat), np.zeros_like(lat), -np.sin(lat)], axis=-1) * omega_rps
    return np.einsum("...ij,...j->...i", t_bv_m, local)


def inertial_mass_matrix(mass_slug, inertia_slugft2) -> np.ndarray:
    """[M]_I of eq. [RH 2.13] from the mass and the 3x3 inertia tensor; shape (..., 6, 6)."""
    shape = np.shape(mass_slug)
    m = np.zeros(shape + (6, 6))
    m[..., 0, 0] = m[..., 1, 1] = m[..., 2, 2] = mass_slug
    m[..., 3:, 3:] = inertia_slugft2
    return m


def generalized_accelerations(vel, rates, mass_slug, inertia_slugft2, f_applied, m_inertial, m_apparent,
                              accel_correction, earth_rates_body=None):
    """{V_dot} = [u_dot v_dot w_dot p_dot q_dot r_dot] from eq. [RH 2.29], and the total [M]; (n, 6), (n, 6, 6).

    ([M]_I + [M]_A) {V_dot} = {F}_I + {F}_applied - [M]_A {correction}: the inertial
    force [RH 2.14], [RH 2.26] is -[Omega][M]_I {V}; ``f_applied`` (n, 6) is every other
    force and moment at the CG (gravity, aerodynamic, propulsive); the apparent mass
    [M]_A acts on {V_dot} + ``accel_correction`` (the air-relative acceleration).
    ``earth_rates_body`` adds the Earth rate to the translational rows as eq. [RH 2.3]
    prints it; ``None`` for the inertial-velocity form (see
    :class:`hsct_sim.vehicle.model.AircraftModel` for why that is the default).
    One compiled kernel, over the aircraft.
    """
    n = np.shape(vel)[0]

    def batch(value, shape):
        out = np.empty((n,) + shape)
        out[...] = value
        return out

    earth = np.zeros((n, 3)) if earth_rates_body is None else batch(earth_rates_body, (3,))
    vdot, m_total = np.empty((n, 6)), np.empty((n, 6, 6))
    _accelerations_kernel(batch(vel, (3,)), batch(rates, (3,)), batch(mass_slug, ()), batch(inertia_slugft2, (3, 3)),
                          batch(f_applied, (6,)),
                          batch(m_inertial, (6, 6)), batch(m_apparent, (6, 6)), batch(accel_correction, (6,)), earth,
                          vdot, m_total)
    return vdot, m_total


@kernel("void(float64[:], float64[:], float64, float64[:, :], float64[:], float64[:, :], float64[:, :], float64[:], "
        "float64[:], float64[:], float64[:, :])")
def accelerations_one(vel, rates, m, inertia, f_applied, m_inertial, m_apparent, correction, earth, vdot, m_total):
    """One aircraft of :func:`generalized_accelerations`: {V_dot} into ``vdot`` (6), [M] into ``m_total`` (6, 6)."""
    rhs = np.empty(6)
    a = np.empty((6, 6))
    u, v, w = vel[0], vel[1], vel[2]
    p, q, r = rates[0], rates[1], rates[2]
    pt, qt, rt = p + earth[0], q + earth[1], r + earth[2]
    hx = inertia[0, 0] * p + inertia[0, 1] * q + inertia[0, 2] * r
    hy = inertia[1, 0] * p + inertia[1, 1] * q + inertia[1, 2] * r
    hz = inertia[2, 0] * p + inertia[2, 1] * q + inertia[2, 2] * r
    rhs[0] = -m * (qt * w - rt * v)                                              # [RH 2.14]
    rhs[1] = -m * (rt * u - pt * w)
    rhs[2] = -m * (pt * v - qt * u)
    rhs[3] = -(q * hz - r * hy)
    rhs[4] = -(r * hx - p * hz)
    rhs[5] = -(p * hy - q * hx)
    for i in range(6):
        rhs[i] += f_applied[i]
        for j in range(6):
            rhs[i] -= m_apparent[i, j] * correction[j]
            a[i, j] = m_inertial[i, j] + m_apparent[i, j]                       # [RH 2.28]
            m_total[i, j] = a[i, j]
    if np.all(np.isfinite(a)) and np.all(np.isfinite(rhs)):
        vdot[:] = np.linalg.solve(a, rhs)                                        # [RH 2.29], LAPACK gesv
    else:   # as numpy's solve does: a non-finite input gives non-finite accelerations, for the caller to see
        vdot[:] = np.nan


@kernel("void(float64[:, :], float64[:, :], float64[:], float64[:, :, :], float64[:, :], float64[:, :, :], "
        "float64[:, :, :], float64[:, :], float64[:, :], float64[:, :], float64[:, :, :])")
def _accelerations_kernel(vel, rates, mass, inertia, f_applied, m_inertial, m_apparent, correction, earth, vdot,
                          m_total):
    for k in range(vel.shape[0]):
        accelerations_one(vel[k], rates[k], mass[k], inertia[k], f_applied[k], m_inertial[k], m_apparent[k],
                          correction[k], earth[k], vdot[k], m_total[k])


def gravity_force_body(mass_slug, g_ned_fps2, phi, theta, t_bv_m) -> np.ndarray:
    """Gravity in body axes (lbf): eq. [RH 2.5] for the down component of ``g_ned_fps2`` (..., 3).

    The north component (the WGS-84 Earth's) enters through the first column
    of [T_BV]; on the sphere it is zero and [RH 2.5] is evaluated exactly as printed.
    """
    w = mass_slug * g_ned_fps2[..., 2]
    ct = np.cos(theta)
    down = np.stack([-w * np.sin(theta), w * ct * np.sin(phi), w * ct * np.cos(phi)], axis=-1)
    return down + (mass_slug * g_ned_fps2[..., 0])[..., None] * t_bv_m[..., :, 0]


def position_rates(earth: Earth, v_ned, lat, h_ft):
    """(lon_dot, lat_dot, h_dot) from eqs. [RH 2.31-2.33], plus V_Ec of [RH 2.32].

    On the ellipsoid the radii are the meridian radius M (north) and the
    prime-vertical radius N (east): lat_dot = V_N / (M + h), lon_dot = V_Ec /
    ((N + h) cos(lat)), and the ground moves east at omega (N + h) cos(lat);
    on the sphere M = N = RE and these are [RH 2.31-2.32].  On a flat Earth
    there is no curvature: latitude and longitude are north and east distance
    over the fixed radius, so the same state serves every kind.
    """
    vn, ve, vd = v_ned[..., 0], v_ned[..., 1], v_ned[..., 2]
    if earth.curved:
        m_r, n_r = earth.radii_ft(lat)
        cos_lat = guarded_cos(lat)
        vec = ve - earth.omega_effective_rps * (n_r + h_ft) * np.cos(lat)     # [RH 2.32]
        return vec / ((n_r + h_ft) * cos_lat), vn / (m_r + h_ft), -vd, vec
    radius = earth.radius_ft
    return ve / radius, vn / radius, -vd, ve


def rates_relative_to_local(earth: Earth, t_bv_m, rates, lat, lon_dot, lat_dot) -> np.ndarray:
    """[P Q R]: body rates relative to the local horizontal frame, eq. [RH 2.35] (rad/s).

    The local frame turns at [(omega + lon_dot) cos(lat), -lat_dot,
    -(omega + lon_dot) sin(lat)] in NED axes on the sphere and, with geodetic
    latitude, on the ellipsoid alike.
    """
    if not earth.curved:
        return rates
    wt = earth.omega_effective_rps + lon_dot
    local = np.stack([wt * np.cos(lat), -lat_dot, -wt * np.sin(lat)], axis=-1)
    return rates - np.einsum("...ij,...j->...i", t_bv_m, local)


def euler_rates(rel_rates, phi, theta) -> np.ndarray:
    """Euler angle rates from [P Q R] of [RH 2.35], eqs. [RH 2.34], [RH 2.36] (rad/s)."""
    p_, q_, r_ = rel_rates[..., 0], rel_rates[..., 1], rel_rates[..., 2]
    sf, cf = np.sin(phi), np.cos(phi)
    ct = guarded_cos(theta)                                              # [RH 2.36]
    st = np.sin(theta)
    phi_dot = p_ + (q_ * sf * st + r_ * cf * st) / ct
    theta_dot = q_ * cf - r_ * sf
    psi_dot = (q_ * sf + r_ * cf) / ct
    return np.stack([phi_dot, theta_dot, psi_dot], axis=-1)


def flight_path_angles(v_ned, vec):
    """Horizontal and vertical flight-path angles gamma_h, gamma_v, eqs. [RH 2.37-2.38] (rad).

    ``vec`` is the Earth-relative east velocity V_Ec of [RH 2.32].
    """
    vn, vd = v_ned[..., 0], v_ned[..., 2]
    return np.arctan2(vec, vn), np.arctan2(-vd, np.hypot(vec, vn))


def ned_velocity(t_bv_m, vel) -> np.ndarray:
    """Inertial velocity in the local frame, eq. [RH 2.30]."""
    return to_local(t_bv_m, vel)

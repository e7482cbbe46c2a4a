"""Initial conditions: from user quantities to the state vector (eqs. [RH 2.1], [RH 2.30-2.32]).

Velocity may be given inertial or Earth-relative, in body or local NED axes;
the state holds inertial body-axis velocity.  On a rotating Earth the ground
moves east at omega_E R cos(lat) in inertial space (omega_E (N + h) cos(lat)
on the WGS-84 ellipsoid, geodetic latitude), which is the difference.
"""
from __future__ import annotations

import numpy as np

from . import state as S
from .earth import Earth
from .frames import t_bv, to_body, to_local
from .rigid_body import earth_rate_body


def check_latitude(lat_rad: float, what: str = "latitude") -> float:
    """``lat_rad`` if it is a latitude (|lat| <= 90 deg); a value beyond a pole raises ValueError naming ``what``.

    At a pole itself the longitude rate of eq. [RH 2.31] divides by cos(lat): the equations hold it with a guarded
    cosine, so a run there is flown, but longitude and heading lose their meaning.
    """
    lat = float(lat_rad)
    if not np.isfinite(lat) or abs(lat) > np.pi / 2 + 1e-12:
        raise ValueError(f"{what} {np.degrees(lat):g} deg ({lat:g} rad) is not a latitude: give -90 to 90 deg "
                         f"(-pi/2 to pi/2 rad)")
    return lat


def rigid_state(earth: Earth, *, h_ft: float, lat_rad: float = 0.0, lon_rad: float = 0.0,
                phi_rad: float = 0.0, theta_rad: float = 0.0, psi_rad: float = 0.0,
                velocity_fps=(0.0, 0.0, 0.0), velocity_axes: str = "body", velocity_reference: str = "inertial",
                rates_rps=(0.0, 0.0, 0.0), rates_reference: str = "inertial") -> np.ndarray:
    """The 12 rigid-body states ``[u v w p q r h lat lon phi theta psi]`` (ft/s, rad/s, ft, rad)."""
    if velocity_axes not in ("body", "ned"):
        raise ValueError(f"velocity_axes must be 'body' or 'ned', got {velocity_axes!r}")
    for name, ref in (("velocity_reference", velocity_reference), ("rates_reference", rates_reference)):
        if ref not in ("inertial", "earth"):
            raise ValueError(f"{name} must be 'inertial' or 'earth', got {ref!r}")
    values = dict(h_ft=h_ft, lat_rad=lat_rad, lon_rad=lon_rad, phi_rad=phi_rad, theta_rad=theta_rad, psi_rad=psi_rad)
    for k, v in values.items():
        if not np.isfinite(v):
            raise ValueError(f"initial condition {k} = {v} is not finite")
    check_latitude(lat_rad, "initial latitude")
    vel = np.asarray(velocity_fps, dtype=float)
    rates = np.asarray(rates_rps, dtype=float)
    if vel.shape != (3,) or rates.shape != (3,) or not (np.all(np.isfinite(vel)) and np.all(np.isfinite(rates))):
        raise ValueError(f"velocity_fps and rates_rps must be 3 finite numbers, got {velocity_fps!r}, {rates_rps!r}")
    tbv = t_bv(np.array(phi_rad), np.array(theta_rad), np.array(psi_rad))
    v_ned = vel if velocity_axes == "ned" else to_local(tbv, vel)
    omega = earth.omega_effective_rps
    if velocity_reference == "earth" and omega:
        v_ned = v_ned + np.array([0.0, omega * float(earth.axis_distance_ft(h_ft, lat_rad)), 0.0])
    if rates_reference == "earth" and omega:
        rates = rates + earth_rate_body(tbv, np.array(lat_rad), omega)
    x = np.zeros(S.N_RIGID)
    x[S.VEL] = to_body(tbv, v_ned)
    x[S.RATES] = rates
    x[S.H], x[S.LAT], x[S.LON] = h_ft, lat_rad, lon_rad
    x[S.PHI], x[S.THETA], x[S.PSI] = phi_rad, theta_rad, psi_rad
    return x


def full_state(model, rigid: np.ndarray, u0) -> np.ndarray:
    """Rigid states plus the vehicle's engine states in equilibrium at the initial PLA (section 4.4 bias)."""
    x = np.zeros(model.n_states)
    x[:S.N_RIGID] = rigid
    if model.engines:
        pla = np.asarray(u0, dtype=float)[model.n_surfaces:]
        x[S.N_RIGID:] = model.engine_steady_states(pla[None, :])[0]
    return x

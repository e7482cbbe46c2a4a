"""A pitch-attitude and wings-level hold with rate damping, written once as a Python law and as a compiled law
(:mod:`hsct_sim.control.interface`); the two are the same arithmetic, so they fly the same trajectory::

    delta_e = k_theta (theta - theta_0) + k_q q           deg; theta, theta_0 in deg, q in deg/s
    delta_a = k_phi (phi - phi_cmd) + k_p p                deg; phi in deg, p in deg/s
    delta_r = k_r r                                        deg; r in deg/s
    u_elev = u0 + delta_e (each input of ``elevator`` times its gain), u_ail = u0 + delta_a (``aileron``),
    u_rud = u0 + delta_r (``rudder``)

theta_0 and the base inputs u0 are taken at engagement (its states).  Signs follow the Reference H data:
trailing edge down elevator and stabilizer pitch the nose down, so positive gains hold the attitude and damp;
trailing edge down on the right flaperons (DTE5..8) rolls left; trailing edge left rudders yaw left.
"""
from __future__ import annotations

import numba
import numpy as np

from ..core.units import DEG_PER_RAD
from .interface import CompiledLaw, LawSetup

SIGNALS = ("theta_rad", "q_rps", "phi_rad", "p_rps", "r_rps")
#: The Reference H's inputs and gains of each channel (input units per deg of the channel's command).
ELEVATOR = {"DELEV": 1.0, "DSTAB": 0.5}
AILERON = {"DTE1": -1.0, "DTE2": -1.0, "DTE3": -1.0, "DTE4": -1.0, "DTE5": 1.0, "DTE6": 1.0, "DTE7": 1.0,
           "DTE8": 1.0}
RUDDER = {"DRUD1": 1.0, "DRUD2": 1.0, "DRUD3": 1.0}
#: Parameter order of the compiled law.
PARAMS = ("k_theta_deg_per_deg", "k_q_deg_per_dps", "k_phi_deg_per_deg", "k_p_deg_per_dps", "k_r_deg_per_dps",
          "phi_cmd_deg")
DEFAULTS = (2.0, 1.0, 0.5, 0.2, 1.0, 0.0)


def _channels(setup: LawSetup):
    names, gains, chan = [], [], []
    for c, table in enumerate((ELEVATOR, AILERON, RUDDER)):
        for name, g in table.items():
            if name in setup.input_names:
                names.append(name)
                gains.append(g)
                chan.append(c)
    if not names:
        raise ValueError(f"the attitude hold drives {list(ELEVATOR) + list(AILERON) + list(RUDDER)}; this vehicle "
                         f"has {setup.input_names}")
    return tuple(names), np.array(gains), np.array(chan, dtype=np.int64)


def _params(kw) -> np.ndarray:
    unknown = set(kw) - set(PARAMS)
    if unknown:
        raise ValueError(f"unknown parameters {sorted(unknown)}; known: {list(PARAMS)}")
    return np.array([float(kw.get(k, d)) for k, d in zip(PARAMS, DEFAULTS)])


class AttitudeHold:
    """The law in Python (numpy over aircraft).  Parameters by name (:data:`PARAMS`)."""

    name = "hsct_sim.control.attitude_hold:AttitudeHold"
    signals = SIGNALS

    def __init__(self, setup: LawSetup, **params):
        self.inputs, self.gains, self.chan = _channels(setup)
        self.p = _params(params)
        self.state_names = ("theta0_deg",) + tuple(f"u0_{n}" for n in self.inputs)

    def reset(self, t_s, y, u):
        state = {"theta0_deg": np.asarray(y["theta_rad"], float) * DEG_PER_RAD}
        state.update({f"u0_{n}": np.array(u[n], float) for n in self.inputs})
        return state

    def __call__(self, t_s, y, state):
        kth, kq, kphi, kp, kr, phi_cmd = self.p
        d = np.column_stack([kth * (y["theta_rad"] * DEG_PER_RAD - state["theta0_deg"]) + kq * (y["q_rps"] * DEG_PER_RAD),
                             kphi * (y["phi_rad"] * DEG_PER_RAD - phi_cmd) + kp * (y["p_rps"] * DEG_PER_RAD),
                             kr * (y["r_rps"] * DEG_PER_RAD)])
        u0 = np.column_stack([state[f"u0_{n}"] for n in self.inputs])
        return u0 + d[:, self.chan] * self.gains


def _make_kernels(gains, chan):
    # Cached on disk (numba keys them by the gains and channels they hold), so the closed loop that calls them is
    # too (hsct_sim.sim.closed_loop).
    @numba.njit(nogil=True, error_model="numpy", cache=True)
    def init(t, y, u, p, s):
        s[0] = y[0] * DEG_PER_RAD
        for i in range(u.size):
            s[1 + i] = u[i]

    @numba.njit(nogil=True, error_model="numpy", cache=True)
    def step(t, y, p, s, cmd):
        d0 = p[0] * (y[0] * DEG_PER_RAD - s[0]) + p[1] * (y[1] * DEG_PER_RAD)
        d1 = p[2] * (y[2] * DEG_PER_RAD - p[5]) + p[3] * (y[3] * DEG_PER_RAD)
        d2 = p[4] * (y[4] * DEG_PER_RAD)
        for i in range(cmd.size):
            d = d0 if chan[i] == 0 else (d1 if chan[i] == 1 else d2)
            cmd[i] = s[1 + i] + d * gains[i]
    return init, step


_KERNELS: dict = {}


def attitude_hold_compiled(setup: LawSetup, params=None, **kw) -> CompiledLaw:
    """The same law as a :class:`CompiledLaw`; ``params`` (n, len(PARAMS)) gives each aircraft its own gains
    (a Monte Carlo), else the named parameters ``kw``."""
    names, gains, chan = _channels(setup)
    key = (names, tuple(gains))
    if key not in _KERNELS:            # one compiled pair per vehicle's channel layout, reused by every run
        _KERNELS[key] = _make_kernels(gains, chan)
    init, step = _KERNELS[key]
    p = _params(kw) if params is None else np.asarray(params, dtype=float)
    return CompiledLaw("hsct_sim.control.attitude_hold:attitude_hold_compiled", SIGNALS, names,
                       ("theta0_deg",) + tuple(f"u0_{n}" for n in names), init, step, p)

"""The example controller's laws: scripted maneuvers plus simple loops (no ROS import).

u(t) = clamp( u_base + maneuvers(t - t_engage) + loops(state) )

* ``u_base``: the trimmed controls (from the Trim service) or the inputs the
  dynamics node holds when the controller engages.
* maneuvers: :class:`hsct_sim.control.maneuvers.Maneuver` (doublet, step, pulse,
  ramp on any input), read from a YAML file (``maneuvers:`` list, the scenario
  file format).
* loops (each optional, gains in degrees of surface or PLA per unit of the named signal):
  - pitch damper:  DELEV += Kq q (and DSTAB += gearing Kq q), q in deg/s;
  - yaw damper:    DRUD1..3 += Kr r_washout, r washed out with time constant tau (deg/s);
  - altitude hold: pitch-attitude command theta_ref = theta_trim + Kh (h_ref - h) - Khdot hdot
                   (deg, ft, ft/s), followed by DELEV += Ktheta (theta - theta_ref) plus an integral on
                   the altitude error;
  - Mach hold (autothrottle): PLA1..4 += Kp (M_ref - M) + Ki integral (M_ref - M) dt.
  References (h_ref, M_ref, theta_trim) are the state at engagement.  These four loops drive the
  Reference H's inputs by name; enabling one on a vehicle without them is an error (:func:`check_loops`).
* pitch program (optional, any vehicle): theta_cmd(t - t_engage) from a table, flown by
  delta_e = K_theta (theta - theta_cmd) + K_q q on the inputs its ``elevator`` names
  (:mod:`hsct_sim.control.pitch_program`, the one definition the library's scenario runner uses too),
  read from the ``pitch_program:`` section of the maneuver file (a scenario file has one).
Signs follow the data: trailing edge down elevator pitches the nose down, trailing edge left rudder
yaws it left, so positive gains damp.  Commands are clamped to the vehicle's limits (published by
the dynamics node), so the controller never sends a value the node would reject.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..core.config_io import parse_yaml
from ..core.limits import clamp
from ..core.units import DEG_PER_RAD
from .maneuvers import InputSchedule, parse_maneuvers
from .pitch_program import PitchProgram


@dataclass
class Loops:
    pitch_damper: bool = False
    kq_deg_per_dps: float = 1.0          # DELEV per pitch rate
    stab_gearing: float = 0.5            # DSTAB = gearing * DELEV increment (the report's DELEV = 2 DSTAB)
    yaw_damper: bool = False
    kr_deg_per_dps: float = 2.0          # each rudder segment per washed-out yaw rate
    yaw_washout_s: float = 2.0
    altitude_hold: bool = False
    kh_deg_per_ft: float = 0.01          # theta_ref per ft of altitude error
    khdot_deg_per_fps: float = 0.05      # theta_ref per ft/s of climb rate
    ktheta_deg_per_deg: float = 2.0      # DELEV per deg of theta error
    kih_deg_per_fts: float = 0.0005      # DELEV per ft s of integrated altitude error
    mach_hold: bool = False
    kp_pla_per_mach: float = 400.0       # PLA deg per unit Mach error
    ki_pla_per_mach_s: float = 80.0      # PLA deg per Mach s

    # The Reference H inputs each loop drives (the controller checks the vehicle has them).
    INPUTS = {"pitch_damper": ("DELEV", "DSTAB"), "altitude_hold": ("DELEV", "DSTAB"),
              "yaw_damper": ("DRUD1", "DRUD2", "DRUD3"), "mach_hold": ("PLA1", "PLA2", "PLA3", "PLA4")}

    def check_inputs(self, input_names) -> None:
        """Raise ValueError if an enabled loop drives none of its inputs on this vehicle (it would do nothing)."""
        for loop, names in self.INPUTS.items():
            if getattr(self, loop) and not any(n in input_names for n in names):
                raise ValueError(f"loops.{loop} drives {', '.join(names)}, which this vehicle does not have "
                                 f"(inputs {', '.join(input_names)}); fly a pitch_program for a vehicle's own elevator")

    @classmethod
    def from_params(cls, params: dict) -> "Loops":
        loops = cls()
        for key, value in params.items():
            if key not in loops.__dataclass_fields__:
                raise ValueError(f"unknown loop parameter {key!r}; known: {', '.join(loops.__dataclass_fields__)}")
            default = getattr(loops, key)
            if isinstance(default, bool):
                if not isinstance(value, bool):
                    raise ValueError(f"loops.{key} must be true or false, got {value!r}")
            else:
                if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                    raise ValueError(f"loops.{key} must be a finite number, got {value!r}")
                value = float(value)
            setattr(loops, key, value)
        return loops


def _read(path):
    # The one strict reading of data files (YAML 1.2 numbers, duplicate keys refused).
    return parse_yaml(Path(path).read_text(encoding="utf-8"), str(path)) or {}


def load_pitch_program(path, input_names) -> PitchProgram | None:
    """The ``pitch_program:`` section of a maneuver (or scenario) file, None if it has none or path is empty."""
    if not path:
        return None
    data = _read(path)
    if not isinstance(data, dict) or data.get("pitch_program") is None:
        return None
    return PitchProgram.from_dict(data["pitch_program"], input_names, str(path))


def load_maneuvers(path, input_names) -> list:
    """Maneuvers from a YAML file with a ``maneuvers:`` list (the scenario format); [] if path is empty.

    A maneuver's ``amplitude`` (or ``amplitude_deg``) is in its inputs' unit (deg; % for a rocket's TAU).
    """
    if not path:
        return []
    data = _read(path)
    return parse_maneuvers(data.get("maneuvers") if isinstance(data, dict) else data, input_names, str(path))


@dataclass
class ControlLaw:
    input_names: tuple
    u_base: np.ndarray
    maneuvers: list
    input_min: np.ndarray
    input_max: np.ndarray
    loops: Loops = field(default_factory=Loops)
    pitch_program: PitchProgram | None = None

    def __post_init__(self):
        self.input_names = tuple(self.input_names)
        self.loops.check_inputs(self.input_names)
        self.schedule = InputSchedule(self.input_names, self.u_base, self.maneuvers)
        self._idx = {n: i for i, n in enumerate(self.input_names)}
        self.t_engage = None
        self._t_last = None
        self._r_washout_state = 0.0
        self._h_int = 0.0
        self._m_int = 0.0
        self.h_ref = self.mach_ref = self.theta_ref0 = None

    def _i(self, names):
        return [self._idx[n] for n in names if n in self._idx]

    def engage(self, t: float, state: dict) -> None:
        """Start the maneuver clock and take the loop references from the current state."""
        self.t_engage = t
        self._t_last = t
        self.h_ref = state["altitude_ft"]
        self.mach_ref = state["mach"]
        self.theta_ref0 = state["theta_rad"] * DEG_PER_RAD
        self._r_washout_state = state["r_rps"] * DEG_PER_RAD
        self._h_int = self._m_int = 0.0

    def command(self, t: float, state: dict) -> np.ndarray:
        """Inputs (model order, each in its unit: deg, % for TAU) for simulation time t and the state
        (FlightState fields)."""
        if self.t_engage is None:
            self.engage(t, state)
        dt = max(0.0, t - self._t_last)
        self._t_last = t
        u = self.schedule(t - self.t_engage)
        lp = self.loops
        elev = self._i(["DELEV"])
        stab = self._i(["DSTAB"])
        d_elev = 0.0
        if lp.pitch_damper:
            d_elev += lp.kq_deg_per_dps * state["q_rps"] * DEG_PER_RAD
        if lp.altitude_hold:
            err_h = self.h_ref - state["altitude_ft"]
            self._h_int += err_h * dt
            theta_ref = self.theta_ref0 + lp.kh_deg_per_ft * err_h - lp.khdot_deg_per_fps * state["h_dot_fps"]
            d_elev += (lp.ktheta_deg_per_deg * (state["theta_rad"] * DEG_PER_RAD - theta_ref)
                       - lp.kih_deg_per_fts * self._h_int)
        if d_elev:
            u[elev] += d_elev
            u[stab] += lp.stab_gearing * d_elev
        if lp.yaw_damper:
            r = state["r_rps"] * DEG_PER_RAD
            # first-order washout: r_hp = r - r_lp, r_lp' = (r - r_lp) / tau (exact step for held r)
            a = math.exp(-dt / lp.yaw_washout_s) if lp.yaw_washout_s > 0 else 0.0
            self._r_washout_state = a * self._r_washout_state + (1 - a) * r
            u[self._i(["DRUD1", "DRUD2", "DRUD3"])] += lp.kr_deg_per_dps * (r - self._r_washout_state)
        if lp.mach_hold:
            err_m = self.mach_ref - state["mach"]
            self._m_int += err_m * dt
            u[self._i(["PLA1", "PLA2", "PLA3", "PLA4"])] += lp.kp_pla_per_mach * err_m + lp.ki_pla_per_mach_s * self._m_int
        if self.pitch_program is not None:
            u = self.pitch_program.add_to(u, t - self.t_engage, state["theta_rad"], state["q_rps"], self.input_names)
        return clamp(u, self.input_min, self.input_max)

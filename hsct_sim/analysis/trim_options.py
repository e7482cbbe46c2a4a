"""The analysis-point options: which variables a trim solves for and which constraints it meets.

Each option is LINEAR's (TP-2835, "Analysis point definition" and appendix E)
or the Reference H report's (section 9.2).  An option turns a request's
targets into a :class:`Problem`: the fixed part of the flight condition (see
:mod:`hsct_sim.analysis.trim_condition`), the unknowns, and the constraints with their
target values.  Every trimmed option zeroes LINEAR's acceleration-like terms
V_dot, alpha_dot, beta_dot, p_dot, q_dot, r_dot (except specific power, which
prescribes V_dot); the rest is kinematics.

LINEAR names a suboption after the variable it SOLVES for: straight-and-level
"alpha-trim" takes the Mach number and finds alpha, "Mach-trim" takes alpha and
finds the speed; pull-up and turn "alpha-trim" take the load factor and find
alpha, "load-factor-trim" take alpha and find the load factor (appendix F's
WINDUP TURN: ALPHA, AN 3.0).  Here the suboption follows from which targets are
given, and is reported in LINEAR's naming.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..core.atmosphere import atmosphere
from ..core.initial_conditions import check_latitude

OPTIONS = ("report_level", "notrim", "straight_level", "pushover_pullup", "level_turn",
           "thrust_stabilized_turn", "beta", "specific_power")    # each built by a registered builder below

TARGET_KEYS = {"mach", "vt_fps", "h_ft", "gamma_deg", "psi_deg", "alpha_deg", "beta_deg", "nz_g", "h_dot_fps",
               "turn_rate_dps", "specific_power_fps", "direction", "phi_deg", "theta_deg", "lat_deg", "lon_deg",
               "thrust", "suboption"}

# name: (unit, default tolerance).  Tolerances are tight because Newton converges quadratically:
# 1e-7 rad/s of alpha_dot at Mach 2.4 is 2e-4 ft/s^2 of w_dot.
CONSTRAINTS = {
    "vt_dot_fps2": ("ft/s^2", 1e-4), "alpha_dot_rps": ("rad/s", 1e-7), "beta_dot_rps": ("rad/s", 1e-7),
    "p_dot_rps2": ("rad/s^2", 1e-7), "q_dot_rps2": ("rad/s^2", 1e-7), "r_dot_rps2": ("rad/s^2", 1e-7),
    "mach": ("-", 1e-7), "gamma_rad": ("rad", 1e-7), "h_dot_fps": ("ft/s", 1e-4), "ny_g": ("g", 1e-7),
    "specific_power_fps": ("ft/s", 1e-4), "n_lift_g": ("g", 1e-9),
}

# name: (interface name, factor to interface unit, unit, finite-difference step, default bounds internal)
VARIABLES = {
    "vt_fps": ("vt_fps", 1.0, "ft/s", 1e-2, (50.0, 5000.0)),
    "u_fps": ("u_fps", 1.0, "ft/s", 1e-2, (0.0, 5000.0)),
    "w_fps": ("w_fps", 1.0, "ft/s", 1e-3, (-500.0, 500.0)),
    "alpha_rad": ("alpha_deg", np.degrees(1.0), "deg", 1e-6, tuple(np.radians([-6.0, 20.0]))),
    "beta_rad": ("beta_deg", np.degrees(1.0), "deg", 1e-6, tuple(np.radians([-20.0, 20.0]))),
    "phi_rad": ("phi_deg", np.degrees(1.0), "deg", 1e-6, tuple(np.radians([-85.0, 85.0]))),
    "theta_rad": ("theta_deg", np.degrees(1.0), "deg", 1e-6, tuple(np.radians([-60.0, 60.0]))),
    "theta_dot_rps": ("theta_dot_dps", np.degrees(1.0), "deg/s", 1e-7, (-0.5, 0.5)),
    "psi_dot_rps": ("psi_dot_dps", np.degrees(1.0), "deg/s", 1e-7, (-0.5, 0.5)),
}
PARAMETER_STEP_DEG = 1e-4

LATERAL_UNKNOWNS = ("beta_rad", "lateral", "directional")
LATERAL_CONSTRAINTS = ("beta_dot_rps", "p_dot_rps2", "r_dot_rps2")


@dataclass
class Problem:
    option: str
    suboption: str
    base: dict                         # fixed condition values (internal units)
    unknowns: list                     # condition keys and/or gearing parameter names
    constraints: list                  # (name, target) pairs
    fixed_parameters: dict = field(default_factory=dict)   # gearing parameter -> value (deg)
    velocity_mode: str = "wind"
    rates_mode: str = "euler"
    bounds: dict = field(default_factory=dict)              # unknown -> (lo, hi) overrides, internal units
    guess: dict = field(default_factory=dict)               # unknown -> initial value, internal units
    failure: str = ""                                       # set when the request is impossible as posed
    lift_defined: bool = False                              # nz_g is LINEAR's L / W (see setup's load_factor)


def target_speed_fps(t: dict, h: float):
    """The true airspeed a request's targets give (mach or vt_fps at altitude h ft), or None."""
    if "mach" in t and "vt_fps" in t:
        raise ValueError("give either mach or vt_fps, not both")
    if "mach" in t:
        if not t["mach"] > 0:
            raise ValueError(f"mach must be positive, got {t['mach']}")
        return float(t["mach"]) * float(atmosphere(np.array([h])).speed_of_sound_fps[0])
    if "vt_fps" in t:
        if not t["vt_fps"] > 0:
            raise ValueError(f"vt_fps must be positive, got {t['vt_fps']}")
        return float(t["vt_fps"])
    return None


def _vertical(t: dict):
    """The flight-path constraint: h_dot if given, else gamma (default 0)."""
    if "h_dot_fps" in t and "gamma_deg" in t:
        raise ValueError("give either gamma_deg or h_dot_fps, not both")
    if "h_dot_fps" in t:
        return ("h_dot_fps", float(t["h_dot_fps"]))
    return ("gamma_rad", np.radians(float(t.get("gamma_deg", 0.0))))


def _sign(t: dict) -> float:
    d = str(t.get("direction", "right")).lower()
    if d not in ("left", "right"):
        raise ValueError(f"direction must be 'left' or 'right', got {d!r}")
    return 1.0 if d == "right" else -1.0


def _need(t: dict, key: str, option: str):
    if key not in t:
        raise ValueError(f"option {option!r} needs target {key!r}")
    return float(t[key])


def _lateral(unknowns, constraints, gearing_names):
    """Add the sideslip/roll/yaw block when the gearing can trim those axes."""
    if "lateral" in gearing_names and "directional" in gearing_names:
        unknowns += list(LATERAL_UNKNOWNS)
        constraints += [(c, 0.0) for c in LATERAL_CONSTRAINTS]


# Targets every option takes: where and heading (position), and a thrust parameter (held, or the first guess).
_COMMON_TARGETS = {"h_ft", "psi_deg", "lat_deg", "lon_deg", "thrust", "suboption"}
# Targets that seed an unknown: used when the option solves for that variable, ignored (so refused) otherwise.
_GUESSES = {"alpha_deg": "alpha_rad", "beta_deg": "beta_rad", "phi_deg": "phi_rad", "theta_deg": "theta_rad"}
_SPEED, _VERTICAL = {"mach", "vt_fps"}, {"gamma_deg", "h_dot_fps"}


@dataclass(frozen=True)
class _Option:
    build: object          # (prob, targets, vt_fps or None, cond0, gearing names) -> None, fills prob
    targets: frozenset     # the targets the option reads (beyond _COMMON_TARGETS and seeds of its unknowns)


_OPTIONS: dict = {}
_G0_FPS2 = 32.174      # only for first guesses (bank angle, pull-up rate)


def _option(name: str, targets):
    def register(fn):
        _OPTIONS[name] = _Option(fn, frozenset(targets))
        return fn
    return register


def setup(option: str, targets: dict, cond0: dict, gearing_names, param0: dict,
          load_factor: str = "flight_path_normal") -> Problem:
    """The problem an option poses; ``cond0`` supplies position, heading and initial guesses.

    ``load_factor`` is the vehicle's definition of a requested ``nz_g``.
    ``flight_path_normal``: the kinematics of the turn or pull-up follow from
    it directly (see :mod:`hsct_sim.analysis.trim_condition`).  ``lift``
    (NASA LINEAR, TP-2835): the request is n = L / W, the aerodynamic lift
    over the weight at altitude.  The turn's tilt-angle and turn-rate
    equations (Chen and Jeske 1981; the manual's scan lost them) are rebuilt
    from coordinated-turn kinematics: in a steady helical turn at speed V,
    flight-path angle gamma and turn rate psi_dot about the vertical, the
    acceleration normal to the path is V psi_dot cos(gamma), horizontal;
    the specific force normal to the path, n_f g, balances that and gravity's
    normal component g cos(gamma), so the tilt angle of n_f from the vertical
    plane is cos(phi_L) = cos(gamma) / n_f and psi_dot = +-g tan(phi_L) / V.
    n_f is the whole non-gravitational force normal to the path, lift plus
    the thrust's component, so with LINEAR's n = L / W the turn rate is not
    known before the thrust is: psi_dot becomes an unknown and L / W = n a
    constraint, and the zero-acceleration constraints then hold the two
    kinematic equations with n_f = n + T_normal / W.  The pull-up alike:
    LINEAR's q from the alpha_dot equation with L = n W (TP-2835
    "Pushover-Pullup") is theta_dot unknown with L / W = n.

    A target the option does not read is refused (it would otherwise be silently ignored).
    """
    if load_factor not in ("flight_path_normal", "lift"):
        raise ValueError(f"load_factor must be 'flight_path_normal' or 'lift', got {load_factor!r}")
    lift_defined = load_factor == "lift"
    t = dict(targets)
    unknown_keys = set(t) - TARGET_KEYS
    if unknown_keys:
        raise ValueError(f"unknown target(s) {sorted(unknown_keys)}; known: {sorted(TARGET_KEYS)}")
    if option not in OPTIONS:
        raise ValueError(f"unknown trim option {option!r}; options are {OPTIONS}")
    base = dict(cond0)
    h = float(t.get("h_ft", base.get("h_ft", np.nan)))
    if not np.isfinite(h):
        raise ValueError("trim target h_ft (altitude, ft) is missing: give it among the targets (--h-ft, a case's "
                         "trim.targets.h_ft) or give a first guess of the state (x_guess)")
    base["h_ft"] = h
    for key in ("psi", "lat", "lon", "phi", "theta", "alpha", "beta"):
        if f"{key}_deg" in t:
            base[f"{key}_rad"] = np.radians(float(t[f"{key}_deg"]))
    check_latitude(base.get("lat_rad", 0.0), "target lat_deg")
    for key in ("phi_dot_rps", "theta_dot_rps", "psi_dot_rps"):
        base.setdefault(key, 0.0)
    vt = target_speed_fps(t, h)
    if vt is not None:
        base["vt_fps"] = vt
    gearing_names = tuple(gearing_names)
    for p in ("longitudinal", "thrust"):
        if p not in gearing_names and option not in ("notrim",):
            raise ValueError(f"the vehicle's gearing has no {p!r} trim parameter; option {option!r} needs it")
    fixed = {p: param0.get(p, 0.0) for p in gearing_names}
    if "thrust" in t:
        fixed["thrust"] = float(t["thrust"])
    prob = Problem(option, "", base, [], [], fixed)
    prob.lift_defined = lift_defined
    spec = _OPTIONS[option]
    if option not in ("notrim", "report_level"):
        base["phi_rad"] = base.get("phi_rad", 0.0) if option in ("beta",) else 0.0
        if vt is None and not (option == "straight_level" and "alpha_deg" in t):
            raise ValueError(f"option {option!r} needs target mach or vt_fps")
    spec.build(prob, t, vt, cond0, gearing_names)
    unused = sorted(k for k in t if k not in _COMMON_TARGETS | spec.targets
                    and not (k in _GUESSES and _GUESSES[k] in prob.unknowns))
    if unused:
        raise ValueError(f"target(s) {unused} have no effect on option {option!r}: it reads "
                         f"{sorted(_COMMON_TARGETS | spec.targets)} and seeds of the variables it solves for "
                         f"({', '.join(u for u in prob.unknowns if u in _GUESSES.values()) or 'none'})")
    return prob


@_option("notrim", TARGET_KEYS)       # the point as given: every target places it
def _notrim(prob, t, vt, cond0, gearing_names):
    prob.suboption = "none"


@_option("report_level", _SPEED | _VERTICAL | {"phi_deg"})
def _report_level(prob, t, vt, cond0, gearing_names):
    # Report eqs. [RH 9.3-9.4]: X = [DSTAB PLA u w theta], G = [M-Mdes, gamma-gdes, VT_dot, alpha_dot, q_dot].
    base, unk, cons = prob.base, prob.unknowns, prob.constraints
    prob.velocity_mode, prob.rates_mode = "body", "body"
    mach = _need(t, "mach", prob.option)
    vert = _vertical(t)
    for k in ("v_fps", "p_rps", "q_rps", "r_rps"):
        base.setdefault(k, 0.0)
    base["phi_rad"] = np.radians(float(t.get("phi_deg", 0.0)))
    unk += ["longitudinal", "thrust", "u_fps", "w_fps", "theta_rad"]
    cons += [("mach", mach), vert, ("vt_dot_fps2", 0.0), ("alpha_dot_rps", 0.0), ("q_dot_rps2", 0.0)]
    # Figure 9.2: Xstart = [3 deg, PLA 50, 900 ft/s, 65 ft/s, 2 deg]; lower bounds [-15, 0, 0, -500, -15 deg]
    # as legible there; the upper bounds are illegible, the surface/PLA limits and 5000 ft/s, 500 ft/s, 30 deg
    # are used instead [E].
    prob.guess = {"longitudinal": 3.0, "thrust": 50.0, "u_fps": 900.0, "w_fps": 65.0, "theta_rad": np.radians(2.0)}
    prob.bounds = {"u_fps": (0.0, 5000.0), "w_fps": (-500.0, 500.0),
                   "theta_rad": (np.radians(-15.0), np.radians(30.0))}
    prob.suboption = "none"


@_option("straight_level", _SPEED | _VERTICAL | {"alpha_deg"})
def _straight_level(prob, t, vt, cond0, gearing_names):
    base, unk, cons = prob.base, prob.unknowns, prob.constraints
    base["phi_rad"] = 0.0
    if vt is None:
        prob.suboption = "mach"            # alpha given, speed solved
        base["alpha_rad"] = np.radians(float(t["alpha_deg"]))
        base.setdefault("vt_fps", cond0.get("vt_fps", 800.0))
        unk.append("vt_fps")
    else:
        if "alpha_deg" in t:
            raise ValueError("straight_level takes mach/vt_fps (alpha-trim) or alpha_deg (Mach-trim), not both")
        prob.suboption = "alpha"
        unk.append("alpha_rad")
    unk += ["theta_rad", "longitudinal", "thrust"]
    cons += [("vt_dot_fps2", 0.0), ("alpha_dot_rps", 0.0), ("q_dot_rps2", 0.0), _vertical(t)]
    _lateral(unk, cons, gearing_names)


@_option("pushover_pullup", _SPEED | _VERTICAL | {"nz_g", "alpha_deg"})
def _pushover_pullup(prob, t, vt, cond0, gearing_names):
    base, unk, cons = prob.base, prob.unknowns, prob.constraints
    vert = _vertical(t)
    gamma = vert[1] if vert[0] == "gamma_rad" else np.arcsin(np.clip(vert[1] / vt, -1, 1))
    if "nz_g" in t:
        if "alpha_deg" in t:
            raise ValueError("pushover_pullup takes nz_g (alpha-trim) or alpha_deg (load-factor-trim), not both")
        prob.suboption = "alpha"
        unk.append("alpha_rad")
        if prob.lift_defined:
            unk.append("theta_dot_rps")
            cons.append(("n_lift_g", float(t["nz_g"])))
            prob.guess["theta_dot_rps"] = _G0_FPS2 * (float(t["nz_g"]) - np.cos(gamma)) / vt
        else:
            base["pullup_load_g"] = float(t["nz_g"])
    elif "alpha_deg" in t:
        prob.suboption = "load"
        unk.append("theta_dot_rps")
    else:
        raise ValueError("pushover_pullup needs nz_g or alpha_deg")
    prob.guess["theta_rad"] = gamma + base.get("alpha_rad", np.radians(3.0))
    unk += ["theta_rad", "longitudinal", "thrust"]
    cons += [("vt_dot_fps2", 0.0), ("alpha_dot_rps", 0.0), ("q_dot_rps2", 0.0), vert]
    _lateral(unk, cons, gearing_names)


def _turn_load(prob, t, vt, sign, gamma):
    """A turn's load-factor block: given nz_g, turn_rate_dps or alpha_deg (LINEAR's alpha- or load-factor-trim)."""
    base, unk = prob.base, prob.unknowns
    given = [k for k in ("nz_g", "turn_rate_dps", "alpha_deg") if k in t]
    if len(given) != 1:
        raise ValueError(f"{prob.option} needs exactly one of nz_g, turn_rate_dps, alpha_deg; got {given}")
    if "nz_g" in t:
        n = float(t["nz_g"])
        if not n > np.cos(gamma):
            prob.failure = (f"impossible request: a turn needs a load factor above cos(gamma) = "
                            f"{np.cos(gamma):.4f} g, got nz_g = {n:g}")
        prob.suboption = "alpha"
        unk.append("alpha_rad")
        tilt = np.arccos(np.clip(np.cos(gamma) / max(n, 1e-9), -1, 1))
        prob.guess["phi_rad"] = sign * tilt
        if prob.lift_defined:
            unk.append("psi_dot_rps")
            prob.constraints.append(("n_lift_g", n))
            prob.guess["psi_dot_rps"] = sign * _G0_FPS2 * np.tan(tilt) / vt
            prob.bounds["psi_dot_rps"] = (0.0, 0.5) if sign > 0 else (-0.5, 0.0)
        else:
            base["turn_load_g"], base["turn_sign"] = n, sign
    elif "turn_rate_dps" in t:
        rate = np.radians(abs(float(t["turn_rate_dps"])))
        base["psi_dot_rps"] = sign * rate
        prob.suboption = "alpha"
        unk.append("alpha_rad")
        prob.guess["phi_rad"] = sign * np.arctan(rate * vt / _G0_FPS2)
    else:
        prob.suboption = "load"
        _turn_rate_unknown(prob, vt, sign)


def _turn_rate_unknown(prob, vt, sign):
    prob.unknowns.append("psi_dot_rps")
    prob.bounds["psi_dot_rps"] = (0.0, 0.5) if sign > 0 else (-0.5, 0.0)
    prob.guess["psi_dot_rps"] = sign * 0.02
    prob.guess["phi_rad"] = sign * np.arctan(0.02 * vt / _G0_FPS2)


_TURN = {"direction", "nz_g", "turn_rate_dps", "alpha_deg"}


@_option("level_turn", _SPEED | _VERTICAL | _TURN)
@_option("thrust_stabilized_turn", _SPEED | _TURN)
@_option("specific_power", _SPEED | {"direction", "specific_power_fps"})
def _turn(prob, t, vt, cond0, gearing_names):
    option, base, unk, cons = prob.option, prob.base, prob.unknowns, prob.constraints
    sign = _sign(t)
    if option == "specific_power":
        ps = _need(t, "specific_power_fps", option)
        prob.suboption = "none"
        vert = ("h_dot_fps", 0.0)
        gamma = 0.0
        _turn_rate_unknown(prob, vt, sign)
        unk.append("alpha_rad")
    else:
        vert = _vertical(t) if option == "level_turn" else None
        if option == "thrust_stabilized_turn" and ("gamma_deg" in t or "h_dot_fps" in t):
            raise ValueError("a thrust-stabilized turn solves for the flight-path angle; do not give gamma/h_dot")
        gamma = 0.0 if vert is None else (vert[1] if vert[0] == "gamma_rad" else np.arcsin(np.clip(vert[1] / vt, -1, 1)))
        _turn_load(prob, t, vt, sign, gamma)
    unk += ["phi_rad", "theta_rad", "longitudinal"]
    if option == "level_turn":
        unk.append("thrust")
    # Specific power replaces V_dot = 0: Ps = h_dot + V V_dot / g (TP-2835 "Specific power").
    cons += [("specific_power_fps", ps) if option == "specific_power" else ("vt_dot_fps2", 0.0),
             ("alpha_dot_rps", 0.0), ("q_dot_rps2", 0.0)]
    if vert is not None:
        cons.append(vert)
    _lateral(unk, cons, gearing_names)
    cons.append(("ny_g", 0.0))
    prob.guess.setdefault("theta_rad", gamma + base.get("alpha_rad", np.radians(3.0)) if option != "specific_power"
                          else base.get("alpha_rad", np.radians(3.0)))
    if "lateral" not in gearing_names:
        raise ValueError(f"{option} needs lateral and directional trim parameters in the vehicle's gearing")


@_option("beta", _SPEED | _VERTICAL | {"beta_deg"})
def _beta(prob, t, vt, cond0, gearing_names):
    # Wings not level, horizontal, psi_dot = 0, user sideslip; theta from gamma = 0 (TP-2835 "Beta trim").
    base, unk, cons = prob.base, prob.unknowns, prob.constraints
    base["beta_rad"] = np.radians(_need(t, "beta_deg", prob.option))
    base["phi_rad"] = 0.0
    prob.suboption = "none"
    unk += ["alpha_rad", "phi_rad", "theta_rad", "longitudinal", "thrust"]
    if "lateral" not in gearing_names or "directional" not in gearing_names:
        raise ValueError("beta trim needs lateral and directional trim parameters in the vehicle's gearing")
    unk += ["lateral", "directional"]
    cons += [("vt_dot_fps2", 0.0), ("alpha_dot_rps", 0.0), ("beta_dot_rps", 0.0), ("p_dot_rps2", 0.0),
             ("q_dot_rps2", 0.0), ("r_dot_rps2", 0.0), _vertical(t)]

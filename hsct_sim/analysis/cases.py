"""Trim / linear-model case files (``config/cases/*.yaml``): a model, a trim request, linear-model options.

A case names either a ``scenario`` (its vehicle, mass, flags, sensors, and its
state and controls as the initial guess) or a ``vehicle`` with ``mass``,
``flags`` and ``sensors`` as in a scenario file; then::

    trim:
      option: report_level            # see hsct_sim.analysis.trim
      targets: {mach: 0.8, h_ft: 30000, gamma_deg: 0, psi_deg: -140}
      surfaces_deg: {DLE1: 10}        # base settings of the surfaces (the gearing's reference)
      fixed_inputs: {DVF: 0}          # inputs held (deg); report_level holds every surface_deg
      limits: {alpha_deg: [-6, 20]}
      tolerance: {vt_dot_fps2: 1.0e-4}
      max_iterations: 100
    linmod: {preferred: true, degrees: true, states: [...], inputs: [...], outputs: [...],
             formulation: standard}
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..core.config_io import check_keys, config_file, english_keys, flag, load_yaml, number, require
from ..core.tables import DataFileError
from ..vehicle.model import AircraftModel
from ..vehicle.model_config import build_model
from .trim import TrimRequest
from .trim_options import TARGET_KEYS

# Targets that are words, not numbers (a turn's direction, a LINEAR suboption): no unit conversion applies.
_WORD_TARGETS = {"direction", "suboption"}

_TOP = {"name", "description", "provenance", "scenario", "vehicle", "mass", "flags", "sensors", "trim", "linmod"}
_TRIM = {"option", "targets", "surfaces_deg", "fixed_inputs", "limits", "tolerance", "max_iterations", "gearing"}
_LINMOD = {"preferred", "degrees", "states", "inputs", "outputs", "formulation", "steps"}


@dataclass
class Case:
    name: str
    description: str
    model: AircraftModel
    request: TrimRequest | None
    x_guess: np.ndarray | None
    u_guess: np.ndarray
    linmod: dict = field(default_factory=dict)
    source: str = ""


def trim_request(spec: dict, model, u_base, src="") -> tuple:
    """(TrimRequest, u_guess) from a case's ``trim`` mapping."""
    check_keys(spec, _TRIM, src, "trim")
    u = np.array(u_base, dtype=float)
    surfaces = dict(spec.get("surfaces_deg") or {})
    for k in surfaces:
        if k not in model.input_names:
            raise DataFileError(src, f"trim.surfaces_deg.{k}", f"unknown input; inputs are {model.input_names}")
        u[model.input_index(k)] = number(surfaces, k, src, "trim.surfaces_deg")
    option = str(require(spec, "option", src, "trim"))
    fixed_spec = _mapping(spec, "fixed_inputs", src)
    fixed = {k: number(fixed_spec, k, src, "trim.fixed_inputs") for k in fixed_spec}
    if option == "report_level":
        # The report's trim varies only DSTAB/DELEV and PLA: every other listed surface is held (figure 9.2).
        varied = {"DSTAB", "DELEV"} | {n for n in model.input_names if n.startswith("PLA")}   # X of eq. [RH 9.3]
        fixed = {**{k: v for k, v in surfaces.items() if k not in varied}, **fixed}
    limits = {}
    for k, v in _mapping(spec, "limits", src).items():
        if not isinstance(v, (list, tuple)) or len(v) != 2:
            raise DataFileError(src, f"trim.limits.{k}", f"must be [min, max], got {v!r}")
        limits[k] = tuple(number({"min": v[0], "max": v[1]}, m, src, f"trim.limits.{k}") for m in ("min", "max"))
    targets = dict(require(spec, "targets", src, "trim"))
    check_keys(targets, TARGET_KEYS, src, "trim.targets")
    for k in _WORD_TARGETS & set(targets):
        if not isinstance(targets[k], str):
            raise DataFileError(src, f"trim.targets.{k}", f"must be a word, got {targets[k]!r}")
    numeric = english_keys(targets, TARGET_KEYS - _WORD_TARGETS, src, "trim.targets")
    iterations = spec.get("max_iterations", 100)
    if isinstance(iterations, bool) or not isinstance(iterations, int):     # its range: hsct_sim.analysis.trim
        raise DataFileError(src, "trim.max_iterations", f"must be a whole number, got {iterations!r}")
    tolerance = spec.get("tolerance")
    if tolerance is not None:
        tolerance = {k: number(_mapping(spec, "tolerance", src), k, src, "trim.tolerance") for k in tolerance}
    req = TrimRequest(option, numeric, fixed, limits, spec.get("gearing"), tolerance, iterations)
    return req, u


def _mapping(spec: dict, key: str, src: str) -> dict:
    value = spec.get(key) or {}
    if not isinstance(value, dict):
        raise DataFileError(src, f"trim.{key}", f"must be a mapping of name -> value, got {value!r}")
    return value


def request_spec(request: TrimRequest) -> dict:
    """A case's request as the ``trim`` mapping :func:`trim_request` reads, for a command to override fields of."""
    return {"option": request.option, "targets": dict(request.targets), "fixed_inputs": dict(request.fixed_inputs),
            "limits": {k: list(v) for k, v in request.limits.items()}, "gearing": request.gearing,
            "tolerance": None if request.tolerance is None else dict(request.tolerance),
            "max_iterations": request.max_iterations}


def load_case(name_or_path) -> Case:
    path = config_file(name_or_path, "cases", "case")
    src = str(path)
    data = load_yaml(path)
    check_keys(data, _TOP, src)
    require(data, "provenance", src)
    x_guess = None
    if "scenario" in data:
        from ..sim.scenario import load_scenario
        sc = load_scenario(data["scenario"])
        model, x_guess, u_base = sc.model, sc.x0, sc.u0
    else:
        model, _ = build_model(require(data, "vehicle", src), data.get("mass"), data.get("flags"), data.get("sensors"), src)
        u_base = np.zeros(model.n_inputs)
    request = None
    if data.get("trim") is not None:
        request, u_base = trim_request(data["trim"], model, u_base, src)
    lin = dict(data.get("linmod") or {})
    check_keys(lin, _LINMOD, src, "linmod")
    for key in ("preferred", "degrees"):
        if key in lin:
            flag(lin, key, src, "linmod", False)
    return Case(str(data.get("name", path.stem)), str(data.get("description", "")), model, request, x_guess, u_base,
                lin, src)

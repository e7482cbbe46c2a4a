"""A vehicle's mass from a DAVE-ML inertia file: ``mass: {model: daveml, file: ..., inputs: {...}}``.

The file is evaluated once, at load, with the ``inputs`` given (by name, in the file's units; the F-16's
``vrsPositionOfCM`` in % MAC), and its AIAA-named outputs become one mass set: ``totalMass`` (weight =
mass x g0 of the vehicle's Earth, as the mass sets store it), ``bodyMomentOfInertia_Roll/_Pitch/_Yaw``,
``bodyProductOfInertia_ZX`` (the core's Ixz, entering the tensor as -Ixz), and the CG from
``bodyPositionOfCmWrtMrc_X/_Y/_Z`` (ft, x forward, y right, z down, from the moment reference centre, which
is the vehicle's ARC).  Products XY and YZ must be zero: the core's mass sets have Ixz only.
"""
from __future__ import annotations

from pathlib import Path

from ..core.config_io import check_keys, require
from .daveml import DaveMLError, read_daveml

_OUTPUTS = {"totalMass": "slug", "bodyMomentOfInertia_Roll": "slugft2", "bodyMomentOfInertia_Pitch": "slugft2",
            "bodyMomentOfInertia_Yaw": "slugft2", "bodyProductOfInertia_ZX": "slugft2",
            "bodyProductOfInertia_XY": "slugft2", "bodyProductOfInertia_YZ": "slugft2",
            "bodyPositionOfCmWrtMrc_X": "ft", "bodyPositionOfCmWrtMrc_Y": "ft", "bodyPositionOfCmWrtMrc_Z": "ft"}


def daveml_mass_data(spec: dict, geometry, g0_fps2: float, src: str, base: Path, files: list) -> dict:
    """The mass data (as a vehicle's ``mass`` mapping: provenance and one mass set) the file gives."""
    check_keys(spec, {"model", "file", "inputs", "names", "provenance", "set_name"}, src, "mass")
    provenance = require(spec, "provenance", src, "mass")
    path = base / str(require(spec, "file", src, "mass"))
    files.append(path)
    model = read_daveml(path)
    names = dict(spec.get("names") or {})
    inputs = {}
    for name, value in (spec.get("inputs") or {}).items():
        if not model.has(name):
            raise DaveMLError(path, "variableDef", 0, f"{src}: mass.inputs: the file has no variable {name!r}")
        inputs[name] = float(value)
    values = model.evaluate(inputs)
    got = {}
    for std, units in _OUTPUTS.items():
        if model.has(names.get(std, std)):
            v, k = model.quantity(names.get(std, std), units, f"{src}: mass")
            got[std] = values[v.var_id] / k
        elif std not in ("bodyProductOfInertia_XY", "bodyProductOfInertia_YZ", "bodyPositionOfCmWrtMrc_Y",
                         "bodyPositionOfCmWrtMrc_Z"):
            raise DaveMLError(path, "DAVEfunc", 1, f"{src}: mass: the file has no {std!r}")
    for std in ("bodyProductOfInertia_XY", "bodyProductOfInertia_YZ"):
        if got.get(std, 0.0) != 0.0:
            raise DaveMLError(path, "variableDef", model.variable(names.get(std, std)).line,
                              f"{src}: mass: {std} = {got[std]} is not zero; the core's mass sets take Ixz only")
    x_bs = geometry.arc_bs_in - 12.0 * got["bodyPositionOfCmWrtMrc_X"]           # BS is positive aft
    mass_set = {"description": f"{model.title} ({path.name}) at {inputs}",
                "weight_lbf": got["totalMass"] * g0_fps2, "xcg_bs_in": x_bs,
                "ycg_bl_in": geometry.arc_bl_in + 12.0 * got.get("bodyPositionOfCmWrtMrc_Y", 0.0),
                "zcg_wl_in": geometry.arc_wl_in - 12.0 * got.get("bodyPositionOfCmWrtMrc_Z", 0.0),
                "ixx_slugft2": got["bodyMomentOfInertia_Roll"], "iyy_slugft2": got["bodyMomentOfInertia_Pitch"],
                "izz_slugft2": got["bodyMomentOfInertia_Yaw"], "ixz_slugft2": got["bodyProductOfInertia_ZX"]}
    return {"provenance": provenance, "mass_sets": {str(spec.get("set_name", "daveml")): mass_set}}

"""Vehicles: data files plus model components behind one interface.

A vehicle file (``config/vehicles/<name>.yaml``) names its components; each is
either a path (relative to the vehicle file) or an inline mapping::

    name: refh
    description: Boeing Reference H HSCT, surrogate data set
    provenance: what the data set is and where its numbers come from
    geometry: ../refh/geometry.yaml
    aero: {model: refh_tabular, file: ../refh/aero.yaml}   # or {model: data_defined, ...}
    engines: ../refh/engine.yaml                           # or omit: no engines
    mass: ../refh/mass.yaml
    earth: ../refh/earth.yaml
    units: english                                         # or SI: CSV files, plots, summaries in SI
    mesh: arrow_wing                                       # the viewer's 3D shape, or rocket
    load_factor: flight_path_normal                        # or lift: NASA LINEAR's n = L / W (TP-2835)

An aerodynamic component follows :class:`hsct_sim.vehicle.aero.coefficients.AeroModel`;
:data:`AERO_MODELS` maps the ``model`` key to the code that reads it.  An engine
component (:data:`ENGINE_MODELS`) follows
:class:`hsct_sim.vehicle.propulsion.engine_set.EngineSet`.
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..core.config_io import check_keys, config_file, load_yaml, require
from ..core.earth import Earth
from ..core.tables import DataFileError
from .aero.coefficients import AeroModel
from .aero.data_defined import DataDefinedAero
from .geometry import Geometry, parse_geometry
from .mass import parse_mass_sets
from .propulsion.engine_set import EngineSet
from .propulsion.refh_engines import Engines


def _refh_tabular(spec: dict, geometry: Geometry, src: str, base: Path, files: list):
    from .aero.refh import RefHAero
    check_keys(spec, {"model", "file"}, src, "aero")
    path = base / str(require(spec, "file", src, "aero"))
    files.append(path)
    aero = RefHAero.from_file(path)
    if tuple(aero.surface_names) != geometry.surface_names:
        raise DataFileError(src, "geometry.surfaces", f"surface list {geometry.surface_names} differs from the aero "
                                                      f"data's {tuple(aero.surface_names)}")
    # The coefficients are referred to the aero file's S, b and cbar; the kernels multiply by the geometry's.
    for key, mine in (("S_ft2", geometry.s_ft2), ("b_ft", geometry.b_ft), ("cbar_ft", geometry.cbar_ft)):
        theirs = getattr(aero, key)
        if not np.isclose(theirs, mine, rtol=1e-6, atol=0.0):
            raise DataFileError(str(path), f"reference.{key}", f"{theirs:g} differs from the geometry's "
                                f"{key.lower()} {mine:g} ({src}): the coefficients are referred to this value, the "
                                "forces use the geometry's; make them equal")
    return aero


def _data_defined(spec: dict, geometry: Geometry, src: str, base: Path, files: list):
    return DataDefinedAero.from_dict(spec, geometry.surface_names, geometry.b_ft, geometry.cbar_ft, src)


def _linear_derivatives(spec: dict, geometry: Geometry, src: str, base: Path, files: list):
    from .aero.derivative_aero import load_linear_derivatives
    return load_linear_derivatives(spec, geometry, src, base, files)


def _daveml_aero(spec: dict, geometry: Geometry, src: str, base: Path, files: list):
    from .aero.daveml_aero import DaveMLAero
    return DaveMLAero.from_spec(spec, geometry, src, base, files)


def _rocket_tabular(spec: dict, geometry: Geometry, src: str, base: Path, files: list):
    from .aero.rocket import RocketAero
    check_keys(spec, {"model", "file"}, src, "aero")
    path = base / str(require(spec, "file", src, "aero"))
    files.append(path)
    return RocketAero.from_file(path, geometry)


# "linear" is the older spelling of "data_defined" in vehicle files, still read so those files keep loading.
AERO_MODELS = {"refh_tabular": _refh_tabular, "data_defined": _data_defined, "linear": _data_defined,
               "linear_derivatives": _linear_derivatives, "rocket_tabular": _rocket_tabular, "daveml": _daveml_aero}


def _component_data(spec: dict, src: str, base: Path, files: list) -> tuple:
    """A component's data: in ``file`` (relative to the vehicle file) or inline; (mapping, source name)."""
    if "file" not in spec:
        return dict(spec), src
    path = base / str(spec["file"])
    files.append(path)
    return {**load_yaml(path), "model": spec.get("model")}, str(path)


def _throttle_engines(spec: dict, geometry: Geometry, src: str, base: Path, files: list):
    from .propulsion.throttle_engine import ThrottleEngines
    data, where = _component_data(spec, src, base, files)
    return ThrottleEngines.from_dict(data, geometry.arc_bs_bl_wl_in, where)


def _rocket_motor(spec: dict, geometry: Geometry, src: str, base: Path, files: list):
    from .propulsion.rocket_motor import RocketMotor
    data, where = _component_data(spec, src, base, files)
    return RocketMotor.from_dict(data, geometry.arc_bs_bl_wl_in, where)


def _daveml_engines(spec: dict, geometry: Geometry, src: str, base: Path, files: list):
    from .propulsion.daveml_engine import DaveMLEngines
    files.append(base / str(spec.get("file")))
    return DaveMLEngines.from_spec(spec, geometry.arc_bs_bl_wl_in, src, base)


# ``engines: {model: <name>, ...}`` selects an engine component other than the core's
# (a path, the usual form, is the core's Engines data file).
ENGINE_MODELS = {"throttle": _throttle_engines, "rocket": _rocket_motor, "daveml": _daveml_engines}


MESHES = ("arrow_wing", "rocket")      # shapes hsct_sim.recording.rerun_export can draw
# flight_path_normal: force normal to the flight path over weight (the report, kinematics);
# lift: aerodynamic lift over the weight at altitude (NASA TP-2835).
LOAD_FACTORS = ("flight_path_normal", "lift")


@dataclass
class Vehicle:
    name: str
    description: str
    geometry: Geometry
    aero: AeroModel
    engines: EngineSet | None
    mass_sets: dict
    earth: Earth
    source: Path
    files: list = field(default_factory=list)
    gearing_file: Path | None = None     # optional trim-parameter gearing (hsct_sim.analysis.gearing)
    dry_mass_set: str | None = None      # the mass set without propellant: mass follows the engines' propellant
    display_units: str = "english"       # "english" | "SI": the units of the vehicle's CSV files, plots and summaries
    mesh: str = "arrow_wing"             # the viewer's 3D shape: "arrow_wing" | "rocket"
    load_factor: str = "flight_path_normal"  # what a load factor means: see hsct_sim.analysis.trim.load_factor

    @property
    def surface_names(self) -> tuple:
        return self.geometry.surface_names

    def data_hash(self) -> str:
        """SHA-256 over the vehicle's data files, so a run records exactly which data it used."""
        h = hashlib.sha256()
        for f in sorted(set(self.files)):
            h.update(f.name.encode())
            h.update(f.read_bytes())
        return h.hexdigest()


def _section(data: dict, key: str, src: str, base: Path, files: list):
    """A component given inline (mapping) or as a file path; returns (mapping, source name)."""
    spec = require(data, key, src)
    if isinstance(spec, str):
        path = base / spec
        files.append(path)
        return load_yaml(path), str(path)
    if isinstance(spec, dict):
        return spec, f"{src}:{key}"
    raise DataFileError(src, key, "must be a file path or a mapping")


def load_vehicle(name_or_path) -> Vehicle:
    """Load a vehicle by name (``config/vehicles/<name>.yaml``) or by path to its file."""
    path = config_file(name_or_path, "vehicles", "vehicle")
    src = str(path)
    data = load_yaml(path)
    check_keys(data, {"name", "description", "provenance", "geometry", "aero", "engines", "mass", "earth", "gearing",
                      "units", "mesh", "load_factor"}, src)
    units, mesh = data.get("units", "english"), data.get("mesh", "arrow_wing")
    if units not in ("english", "SI"):
        raise DataFileError(src, "units", f"must be 'english' or 'SI', got {units!r}")
    if mesh not in MESHES:
        raise DataFileError(src, "mesh", f"must be one of {MESHES}, got {mesh!r}")
    load_factor = data.get("load_factor", "flight_path_normal")
    if load_factor not in LOAD_FACTORS:
        raise DataFileError(src, "load_factor", f"must be one of {LOAD_FACTORS}, got {load_factor!r}")
    require(data, "provenance", src)
    base = path.parent
    files = [path]
    geo_data, geo_src = _section(data, "geometry", src, base, files)
    geometry = parse_geometry(geo_data, geo_src)
    aero_spec = require(data, "aero", src)
    if not isinstance(aero_spec, dict) or aero_spec.get("model") not in AERO_MODELS:
        raise DataFileError(src, "aero.model", f"must be one of {sorted(AERO_MODELS)}")
    aero = AERO_MODELS[aero_spec["model"]](aero_spec, geometry, src, base, files)
    engines = None
    if isinstance(data.get("engines"), dict):
        eng_spec = data["engines"]
        if eng_spec.get("model") not in ENGINE_MODELS:
            raise DataFileError(src, "engines.model", f"must be one of {sorted(ENGINE_MODELS)}")
        engines = ENGINE_MODELS[eng_spec["model"]](eng_spec, geometry, src, base, files)
    elif data.get("engines") is not None:
        eng_path = base / str(data["engines"])
        files.append(eng_path)
        engines = Engines.from_file(eng_path, geometry.arc_bs_bl_wl_in)
    earth_data, earth_src = _section(data, "earth", src, base, files)
    earth = Earth.from_dict(earth_data, earth_src)
    mass_data, mass_src = _section(data, "mass", src, base, files)
    if mass_data.get("model") == "daveml":      # evaluated once: one mass set from the file's outputs
        from .daveml_mass import daveml_mass_data
        mass_data = daveml_mass_data(mass_data, geometry, earth.g0_fps2, mass_src, base, files)
    mass_sets, dry_mass_set = parse_mass_sets(mass_data, mass_src, geometry)
    gearing_file = None
    if data.get("gearing") is not None:
        gearing_file = base / str(data["gearing"])
        files.append(gearing_file)
    return Vehicle(str(data.get("name", path.stem)), str(data.get("description", "")), geometry, aero, engines,
                   mass_sets, earth, path, files, gearing_file, dry_mass_set, units, mesh, load_factor)

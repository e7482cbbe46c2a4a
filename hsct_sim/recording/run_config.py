"""What a log must hold to be re-run from the file alone: the run's configuration and its vehicle data.

The configuration goes in one MCAP metadata record (``hsct_sim.run``, string
values; structured ones as JSON).  The vehicle's data files go in as MCAP
attachments named by their path below the config folder, with their SHA-256,
so :func:`reproduce` rebuilds the exact vehicle even where the installed data
has changed since -- and says so.
"""
from __future__ import annotations

import hashlib
import json
import platform
import subprocess
import tempfile
from importlib import metadata as importlib_metadata
from pathlib import Path

import numpy as np

METADATA_NAME = "hsct_sim.run"
_REPO = Path(__file__).resolve().parents[2]


def software_version() -> str:
    """hsct_sim's version, plus the git commit (and '+dirty') when run from a checkout."""
    try:
        version = importlib_metadata.version("hsct_sim")
    except importlib_metadata.PackageNotFoundError:
        version = "unknown"
    try:
        commit = subprocess.run(["git", "-C", str(_REPO), "rev-parse", "--short=12", "HEAD"], capture_output=True,
                                text=True, timeout=5).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(_REPO), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=5).stdout.strip()
        if commit:
            version += f" git {commit}{'+dirty' if dirty else ''}"
    except (OSError, subprocess.SubprocessError):
        pass
    return version


def _config_relative(path: Path, vehicle_path: Path) -> str:
    """A data file's name below the config folder (e.g. 'refh/aero.yaml'), keeping the vehicle's relative links."""
    root = Path(vehicle_path).resolve().parent.parent      # config/vehicles/<v>.yaml -> config/
    p = Path(path).resolve()
    try:
        return p.relative_to(root).as_posix()
    except ValueError:
        return p.name


def vehicle_files(vehicle) -> list:
    """[(name below config/, bytes, sha256)] of every data file the vehicle was built from."""
    out, seen = [], set()
    for f in [vehicle.source] + list(vehicle.files):
        p = Path(f).resolve()
        if p in seen or not p.is_file():
            continue
        seen.add(p)
        data = p.read_bytes()
        out.append((_config_relative(p, vehicle.source), data, hashlib.sha256(data).hexdigest()))
    return out


def run_metadata(scenario, method: str | None = None, dt_s: float | None = None, duration_s: float | None = None,
                 x0=None, u0=None, extra: dict | None = None) -> dict:
    """The run's configuration as MCAP metadata (str -> str)."""
    v = scenario.vehicle
    files = vehicle_files(v)
    meta = {
        "format": "hsct_sim run 1",
        "software_version": software_version(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "scenario_name": scenario.name,
        "scenario_source": str(scenario.source),
        "scenario_yaml": json.dumps(scenario.raw, sort_keys=True),
        "vehicle": v.name,
        "vehicle_path": _config_relative(v.source, v.source),
        "vehicle_data_hash": v.data_hash(),
        "vehicle_files": json.dumps({name: sha for name, _, sha in files}, sort_keys=True),
        "integrator": method or scenario.method,
        "dt_s": repr(float(dt_s if dt_s is not None else scenario.dt_s)),
        "duration_s": repr(float(duration_s if duration_s is not None else scenario.duration_s)),
        "initial_state": json.dumps([float(a) for a in np.asarray(scenario.x0 if x0 is None else x0).ravel()]),
        "initial_inputs_deg": json.dumps([float(a) for a in np.asarray(scenario.u0 if u0 is None else u0).ravel()]),
        "state_names": json.dumps(list(scenario.model.state_names)),
        "input_names": json.dumps(list(scenario.model.input_names)),
        # NamedInputs.values_deg and VehicleInfo.input_min_deg carry each input in THIS unit (% for a rocket's TAU).
        "input_units": json.dumps(list(scenario.model.input_units)),
        "engine_inputs": json.dumps(list(scenario.model.input_names[scenario.model.n_surfaces:])),
        "initial_condition": json.dumps(scenario.raw.get("initial_state", {}), sort_keys=True),
        "trim_request": json.dumps(scenario.raw.get("trim")) if "trim" in scenario.raw else "",
        "turbulence": "dryden" if scenario.dryden else "off",
        "turbulence_seed": str(int(scenario.turbulence_seed)),
        "wind_ned_fps": json.dumps(None if scenario.wind_ned_fps is None else [float(w) for w in scenario.wind_ned_fps]),
    }
    for k, val in (extra or {}).items():
        meta[str(k)] = val if isinstance(val, str) else json.dumps(val)
    return meta


def reproduce(log, work_dir=None):
    """Re-run a logged batch run from its MCAP alone: returns (Scenario, TimeHistory, notes).

    The vehicle is rebuilt from the attached data files (checked against their
    recorded hashes), the scenario from the recorded YAML, and the run uses the
    recorded integrator, step and duration.  ``notes`` lists anything that
    differs from the recording's set-up (e.g. the installed data changed).
    """
    from ..run import run_scenario
    from ..scenario import load_scenario
    from .reader import read_log

    data = read_log(log) if not hasattr(log, "metadata") else log
    meta = data.metadata.get(METADATA_NAME)
    if not meta:
        raise ValueError(f"{data.path}: no {METADATA_NAME} metadata record; not a log hsct_sim wrote")
    notes = []
    work = Path(work_dir or tempfile.mkdtemp(prefix="hsct_reproduce_"))
    expected = json.loads(meta["vehicle_files"])
    for name, sha in expected.items():
        blob = data.attachments.get(name)
        if blob is None:
            raise ValueError(f"{data.path}: vehicle data file {name} is not attached")
        if hashlib.sha256(blob).hexdigest() != sha:
            raise ValueError(f"{data.path}: attached {name} does not match its recorded SHA-256")
        target = work / "config" / name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(blob)
    raw = json.loads(meta["scenario_yaml"])
    raw["vehicle"] = str(work / "config" / meta["vehicle_path"])
    import yaml
    scen_path = work / "config" / "scenarios" / "reproduced.yaml"
    scen_path.parent.mkdir(parents=True, exist_ok=True)
    scen_path.write_text(yaml.safe_dump(raw, sort_keys=False))
    scenario = load_scenario(scen_path)
    if scenario.vehicle.data_hash() != meta["vehicle_data_hash"]:
        notes.append("vehicle data hash of the rebuilt vehicle differs from the recorded one "
                     "(file paths enter the hash); the attached files matched their SHA-256")
    scenario.duration_s = float(meta["duration_s"])
    scenario.dt_s = float(meta["dt_s"])
    x0 = np.array(json.loads(meta["initial_state"]))
    if x0.shape == scenario.x0.shape and not np.array_equal(x0, scenario.x0):
        notes.append("initial state rebuilt from the scenario differs from the recorded one; using the recorded one")
        scenario.x0 = x0
    th = run_scenario(scenario, meta["integrator"])
    return scenario, th, notes

"""Steady wind that varies with geodetic height: a scenario's ``wind_profile``, linear between its rows.

::

    wind_profile:
      provenance: "where the profile comes from"
      altitude_ft: [0.0, 30000.0]       # geodetic height (ft), increasing
      north_fps: [0.0, 0.0]             # wind velocity (the air's motion over the ground), local NED, ft/s
      east_fps: [-20.0, 70.0]
      down_fps: [0.0, 0.0]

The profile adds to a constant ``wind_ned_fps``.  Outside its rows the end rows hold (the lookups outside
are counted and reported with every other table's).  It is a table stack of the core
(:class:`hsct_sim.core.tables.TableStack`): the compiled model evaluation looks it up at each aircraft's
height, so it costs no Python per step.
"""
from __future__ import annotations

from .config_io import check_keys
from .tables import DataFileError, Table, TableStack

WIND_COMPONENTS = ("north_fps", "east_fps", "down_fps")


def wind_profile_from_dict(data, src: str) -> TableStack:
    """The N/E/D wind tables over geodetic height (ft) of a ``wind_profile`` mapping; DataFileError naming the field."""
    if not isinstance(data, dict):
        raise DataFileError(src, "wind_profile", "must be a mapping with provenance, altitude_ft, north_fps, "
                                                 "east_fps, down_fps")
    check_keys(data, {"provenance", "altitude_ft", *WIND_COMPONENTS, "notes"}, src, "wind_profile")
    if "altitude_ft" not in data:
        raise DataFileError(src, "wind_profile.altitude_ft", "missing")
    tables = []
    for name in WIND_COMPONENTS:
        values = data.get(name, [0.0] * len(data["altitude_ft"]) if isinstance(data["altitude_ft"], list) else None)
        tables.append(Table.from_dict(f"wind_{name}", {"provenance": data.get("provenance"),
                                                       "axes": {"h_ft": data["altitude_ft"]}, "values": values,
                                                       "units": "ft/s"}, f"{src}: wind_profile"))
    return TableStack(tables)

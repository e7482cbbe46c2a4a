# NESC check case 8: the sphere dropped into a linear wind shear (NASA/TM-2015-218675).
name: nesc_08
description: "NESC check case 8: sphere dropped from 30,000 ft over lat 0, lon 0 into an east wind shear, 30 s"
provenance: "Case definition: /work/shared/daveml/README.md (issue 24) and the simupy-flight case script nesc_case08.py: at t = 0 the sphere is at rest relative to the Earth (V_NED 0), level, heading 0, body rates 0, at geodetic height 30,000 ft over lat 0, lon 0; the wind blows east, +70 ft/s at 30,000 ft and -20 ft/s at 0 ft, linear in geodetic height between; WGS-84 rotating Earth with J2, 1976 atmosphere (the vehicle's Earth); 30 s."
vehicle: nesc_sphere
mass: {mass_set: default}
sensors:
  - {name: centre, bs_in: 0.0, bl_in: 0.0, wl_in: 0.0}
initial_state:
  h_ft: 30000.0
  lat_deg: 0.0
  lon_deg: 0.0
  velocity_axes: ned
  velocity_reference: earth
wind_profile:
  provenance: "NESC case 8: east wind 70 ft/s at 30,000 ft, -20 ft/s at 0 ft, linear in geodetic height"
  altitude_ft: [0.0, 30000.0]
  east_fps: [-20.0, 70.0]
integration: {method: rk4, rate_hz: 100.0, duration_s: 30.0}

# The rocket paper's trim point: straight and level flight of the fin-controlled rocket, launch mass (SI targets).
name: rocket_level
description: "Fin-controlled rocket, straight and level at 300 m/s (about Mach 0.89), 1,000 m, launch mass"
provenance: "The state-space paper trims 'straight and level' in the longitudinal plane with zero sideslip (eqs. 18-21); its speed and altitude are not given, so a representative subsonic point of the project's rocket is used [E]: 300 m/s at 1,000 m, within the aero data's Mach range and well inside the motor's 5-100 % throttle range, at launch mass (propellant full)."
vehicle: rocket
mass: {mass_set: launch, autowt: true, autocg: true}
trim:
  option: straight_level
  targets: {vt_mps: 300.0, h_m: 1000.0, gamma_deg: 0.0}

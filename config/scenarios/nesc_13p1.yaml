# NESC F-16 check case 13.1: Altitude change of a subsonic aircraft: +100 ft at 5 s
# Written by tools/nesc_cases.py from the case definition and this model's trim; do not edit by hand.
name: nesc_13p1
description: 'NESC F-16 check case 13.1: Altitude change of a subsonic aircraft: +100 ft at 5 s'
provenance: 'NASA/TM-2015-218675 case definition as /work/shared/daveml/README.md gives it (simupy-flight case scripts):
  position, Earth-relative V_NED [400.0, 400.0, 0.0] ft/s, heading 45.0 deg, configuration, commands and duration.
  Initial state (inertial body-axis velocity and rates) and controls are this model''s trim at that condition (tools/nesc_cases.py;
  tests/test_nesc_cases.py re-trims and compares).'
vehicle: f16_nesc
mass:
  mass_set: nesc_cg25
initial_state:
  u_fps: 1438.2969911919345
  v_fps: 874.1384883407976
  w_fps: 66.29228016941013
  p_rps: 4.421479641939665e-05
  q_rps: -6.875360966116473e-05
  r_rps: -5.4779189994147787e-05
  h_ft: 10013.0
  lat_deg: 36.01916667
  lon_deg: -75.67444444
  phi_deg: 0.0
  theta_deg: 2.638941526550151
  psi_deg: 45.0
controls:
  elevator: -3.2327576910456473
  aileron: 0.0
  rudder: 0.0
  PLA1: 13.873823282183245
sensors:
- name: cg
  bs_in: 33.96
  bl_in: 0.0
  wl_in: 0.0
daveml_law:
  file: ../daveml/F16/F16_control.dml
  commands:
    pilotControl_throttle: 0.0
    pilotControl_long: 0.0
    pilotControl_lat: 0.0
    pilotControl_yaw: 0.0
    stabilityAugmentationOn_disc: 1.0
    autopilotOn_disc: 1.0
    trimmedPilotControl_throttle: 0.13873823282183245
    trimmedPilotControl_long: 0.1293103076418259
    equivalentAirspeedCommand: 287.98158203347975
    altitudeMslCommand:
    - - 0.0
      - 10013.0
    - - 5.0
      - 10113.0
    trueBaseCourseCommand: 45.0
    lateralDeviationError: 0.0
  outputs:
    elevatorDeflection: elevator
    aileronDeflection: aileron
    rudderDeflection: rudder
    powerLeverAngle: PLA1
integration:
  method: rk4
  rate_hz: 100.0
  duration_s: 20.0

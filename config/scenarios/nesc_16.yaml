# NESC F-16 check case 16: Circular F-16 flight around the equator/dateline intersection
# Written by tools/nesc_cases.py from the case definition and this model's trim; do not edit by hand.
name: nesc_16
description: 'NESC F-16 check case 16: Circular F-16 flight around the equator/dateline intersection'
provenance: 'NASA/TM-2015-218675 case definition as /work/shared/daveml/README.md gives it (simupy-flight case scripts):
  position, Earth-relative V_NED [563.643, 0.0, 0.0] ft/s, heading 0.0 deg, configuration, commands and duration.
  Initial state (inertial body-axis velocity and rates) and controls are this model''s trim at that condition (tools/nesc_cases.py;
  tests/test_nesc_cases.py re-trims and compares).'
vehicle: f16_nesc
mass:
  mass_set: nesc_cg25
initial_state:
  u_fps: 563.0332144839329
  v_fps: 1526.6514060457675
  w_fps: 26.211273087923566
  p_rps: 7.2842259175338e-05
  q_rps: -2.7104004083159605e-05
  r_rps: 3.391075869895371e-06
  h_ft: 10000.0
  lat_deg: 0.0
  lon_deg: -179.95
  phi_deg: 0.0
  theta_deg: 2.6654054745747
  psi_deg: 0.0
controls:
  elevator: -3.2469640120229792
  aileron: 0.0
  rudder: 0.0
  PLA1: 13.819598554426719
sensors:
- name: cg
  bs_in: 33.96
  bl_in: 0.0
  wl_in: 0.0
daveml_law:
  file: ../daveml/F16/F16_gnc.dml
  commands:
    pilotControl_throttle: 0.0
    pilotControl_long: 0.0
    pilotControl_lat: 0.0
    pilotControl_yaw: 0.0
    stabilityAugmentationOn_disc: 1.0
    autopilotOn_disc: 1.0
    trimmedPilotControl_throttle: 0.13819598554426718
    trimmedPilotControl_long: 0.12987856048091917
    equivalentAirspeedCommand: 287.0003720526422
    altitudeMslCommand: 10000.0
    selectCircumnavigator_disc: 0.0
  outputs:
    elevatorDeflection: elevator
    aileronDeflection: aileron
    rudderDeflection: rudder
    powerLeverAngle: PLA1
integration:
  method: rk4
  rate_hz: 100.0
  duration_s: 180.0

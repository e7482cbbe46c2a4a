# NESC F-16 check case 15: Circular F-16 flight around the North Pole
# Written by tools/nesc_cases.py from the case definition and this model's trim; do not edit by hand.
name: nesc_15
description: 'NESC F-16 check case 15: Circular F-16 flight around the North Pole'
provenance: 'NASA/TM-2015-218675 case definition as /work/shared/daveml/README.md gives it (simupy-flight case scripts):
  position, Earth-relative V_NED [0.0, 563.643, 0.0] ft/s, heading 90.0 deg, configuration, commands and duration.
  Initial state (inertial body-axis velocity and rates) and controls are this model''s trim at that condition (tools/nesc_cases.py;
  tests/test_nesc_cases.py re-trims and compares).'
vehicle: f16_nesc
mass:
  mass_set: nesc_cg25
initial_state:
  u_fps: 564.3584539280583
  v_fps: 8.185136228322785e-17
  w_fps: 26.488403576196877
  p_rps: 0.0014449874411023179
  q_rps: -2.689605845338276e-05
  r_rps: -0.030786712980271316
  h_ft: 10000.0
  lat_deg: 89.95
  lon_deg: -45.0
  phi_deg: 0.0
  theta_deg: 2.6872296251784724
  psi_deg: 90.0
controls:
  elevator: -3.258831809325365
  aileron: 0.0
  rudder: 0.0
  PLA1: 13.858969313305385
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
    trimmedPilotControl_throttle: 0.13858969313305386
    trimmedPilotControl_long: 0.1303532723730146
    equivalentAirspeedCommand: 287.0003720526422
    altitudeMslCommand: 10000.0
    selectCircumnavigator_disc: 1.0
  outputs:
    elevatorDeflection: elevator
    aileronDeflection: aileron
    rudderDeflection: rudder
    powerLeverAngle: PLA1
integration:
  method: rk4
  rate_hz: 100.0
  duration_s: 180.0

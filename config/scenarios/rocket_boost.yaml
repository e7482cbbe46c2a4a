# The fin-controlled rocket (config/vehicles/rocket.yaml) boosting from a near-vertical launch on a pitch program.
#   hsct-sim run rocket_boost          (library)        hsct-sim launch rocket_boost      (ROS 2 nodes)
name: rocket_boost
description: "Rocket boost: near-vertical launch at full thrust, pitch program 85 -> 45 deg flown on the elevator, through burnout"
provenance: "Project scenario for the rocket of the state-space paper (seed rocket-state-space-trim-linearization.txt): the paper trims and linearizes, it flies no boost, so launch state, program and gains are this project's choices. Launch mass set and propellant from config/rocket/mass.yaml (mass falls by eq. (10) until the dry set is reached); thrust per eq. (4) with the motor of config/rocket/motor.yaml."
notes:
  launch: "Leaves the rail (~10 m up, 35 m/s along the body axis, just above the aero tables' lowest Mach 0.1, 85 deg pitch, wings-level, heading north) at full thrust command TAU = 100 %; burnout after propellant_mass * Isp / F_ref (eq. 10 at constant F_pref)."
  program: "theta_cmd 85 deg for 2 s, then linearly down to 45 deg at 15 s, held; delta_e = K_theta (theta - theta_cmd) + K_q q on fins 1 and 3 together (the elevator of config/rocket/gearing.yaml). Positive delta_e (positive effective pitch deflection) pitches the nose down, so positive gains track and damp."
vehicle: rocket
mass: {mass_set: launch, autowt: true, autocg: true}
flags: {rigid: true, tlimit: true, rotation: false, dryden: false}
initial_state:
  h_m: 10.0
  u_mps: 35.0
  theta_deg: 85.0
  psi_deg: 0.0
controls:           # each input in its own unit: fins deg, TAU % of reference thrust
  TAU: 100.0
pitch_program:
  time_s:    [0.0, 2.0, 15.0]
  theta_deg: [85.0, 85.0, 45.0]
  k_theta_deg_per_deg: 3.0
  k_q_deg_per_dps: 0.15
  elevator: {fin1: 1.0, fin3: 1.0}
  elevator_limit_deg: 10.0
integration: {method: rk4, rate_hz: 100.0, duration_s: 40.0}

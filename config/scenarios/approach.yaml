# An approach in the landing configuration with the baseline FCS engaged: a pilot pitch-rate doublet on a 3 deg
# glide path.
name: approach_fcs_pitch_doublet
description: "Reference H approach, landing configuration (gear down), MFC (384,862 lb), Mach 0.26 at 1,500 ft on a 3 deg glide path, baseline FCS engaged with a 2 deg/s pitch-rate doublet"
provenance: "Landing configuration as the report defines its inputs (table 3.3): DGEAR, the landing gear extension,
  at 90 deg (down; config/refh/geometry.yaml), the other surfaces at figure 9.2's settings (DLE1, DLE4 10 deg; DTE1,
  2, 7, 8 3 deg). Condition: refh-public-facts.md 6.3's approach case (384,862 lb, CL 0.55, about 288 ft/s), at
  1,500 ft on a -3 deg flight path [E]. Initial state and controls: `hsct-sim trim --scenario approach --mach 0.26
  --h-ft 1500 --gamma-deg -3 --psi-deg 0` (report_level trim; CL 0.553, alpha 11.49 deg). The law's weight is the
  aircraft's; the doublet (2 deg/s, 1 s each way from t = 1 s) is an engineering choice (a 3 deg/s one, which
  drove the attitude hold into a limit cycle before the law's pitch command model, settles too: README, baseline
  FCS)."
vehicle: refh
mass: {mass_set: MFC, autowt: true, autocg: true}
flags: {rigid: false, tlimit: true, rotation: false, dryden: false}
initial_state:
  u_fps: 282.9863031761991
  v_fps: 0.0
  w_fps: 57.53772742843281
  p_rps: 0.0
  q_rps: 0.0
  r_rps: 0.0
  h_ft: 1500.0
  lat_deg: 0.0
  lon_deg: 0.0
  phi_deg: 0.0
  theta_deg: 8.492906057635494
  psi_deg: 0.0
controls_deg:
  DLE1: 10.0
  DLE4: 10.0
  DTE1: 3.0
  DTE2: 3.0
  DTE7: 3.0
  DTE8: 3.0
  DSTAB: -2.5027412937896263
  DELEV: -5.005482587579253
  DGEAR: 90.0
  PLA1: 38.97909736425615
  PLA2: 38.97909736425615
  PLA3: 38.97909736425615
  PLA4: 38.97909736425615
sensors:
  - {name: pilot, bs_in: 150.0, bl_in: 0.0, wl_in: -36.0}
controller:
  law: hsct_sim.control.baseline_fcs:baseline_fcs
  params:
    weight_lbf: 384862.0
    pitch_command: doublet
    pitch_amplitude_dps: 2.0
    pitch_start_s: 1.0
    pitch_width_s: 1.0
integration: {method: euler, rate_hz: 40.0, duration_s: 20.0}

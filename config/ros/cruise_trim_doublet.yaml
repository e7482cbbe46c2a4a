# Supersonic cruise: the controller trims through the Trim service (straight and level at the
# scenario's Mach and altitude, applied to the running simulation), then flies the report's
# stabilizer/elevator doublet (section 10.7) with the pitch and yaw dampers on. Needs hsct_sim.analysis.trim.
#   hsct-sim launch cruise_trim_doublet
/hsct/dynamics:
  ros__parameters:
    scenario: supersonic_cruise
    real_time_factor: 2.0
    lockstep: true
    stop_at_s: 20.0
/hsct/controller:
  ros__parameters:
    use_sim_time: true             # its clock follows /clock (the dynamics node owns it; the recorder logs receive time)
    trim.option: straight_level
    trim.targets.mach: 2.4
    trim.targets.h_ft: 57794.0
    trim.targets.gamma_deg: 0.0
    trim.targets.psi_deg: -90.0
    maneuver_file: ros/maneuvers/stab_elev_doublet.yaml
    loops.pitch_damper: false
    loops.yaw_damper: true
    exit_after_s: 20.0
/hsct/recorder:
  ros__parameters:
    scenario: supersonic_cruise          # names the results: supersonic_cruise_ros_bag/, supersonic_cruise_ros.csv, .png, .rrd
    out_dir: results

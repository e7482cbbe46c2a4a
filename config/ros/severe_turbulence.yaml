# Severe Dryden turbulence (report table 7.1) at the check case's flight condition, with the example
# controller's loops closed: pitch and yaw dampers, altitude hold and Mach-hold autothrottle keep the
# aircraft near its initial condition. Runs 60 s at four times real time.
#   hsct-sim launch severe_turbulence
/hsct/dynamics:
  ros__parameters:
    scenario: yaw_doublet
    turbulence: true
    turbulence_seed: 7
    real_time_factor: 4.0
    lockstep: true
    stop_at_s: 60.0
/hsct/controller:
  ros__parameters:
    use_sim_time: true             # its clock follows /clock (the dynamics node owns it; the recorder logs receive time)
    trim.option: none
    maneuver_file: ""              # no scripted maneuver: regulation only
    loops.pitch_damper: true
    loops.yaw_damper: true
    loops.altitude_hold: true
    loops.mach_hold: true
    exit_after_s: 60.0
/hsct/recorder:
  ros__parameters:
    scenario: ""
    out_dir: results

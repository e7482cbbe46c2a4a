# The report's yaw-doublet check case (config/scenarios/yaw_doublet.yaml) on the ROS 2 nodes.
#   hsct-sim launch yaw_doublet
# The dynamics node starts from the scenario's initial condition; the controller resets it, takes the
# held controls as its base and plays the scenario's own doublet (one definition of the maneuver).
# Lockstep: each 40 Hz step waits for the controller's command stamped for it, so the run equals the
# library's (hsct-sim run yaw_doublet) step for step, while still paced at real time.
/hsct/dynamics:
  ros__parameters:
    scenario: yaw_doublet
    initial_condition: scenario
    real_time_factor: 1.0          # 0: free-run
    lockstep: true
    lockstep_timeout_s: 1.0
    command_timeout_s: 0.5
    stop_at_s: 20.0                # the scenario's duration; the node pauses there
/hsct/controller:
  ros__parameters:
    use_sim_time: true             # its clock follows /clock (the dynamics node owns it; the recorder logs receive time)
    trim.option: none              # the check case starts from the report's given state, not a new trim
    maneuver_file: scenarios/yaw_doublet.yaml
    exit_after_s: 20.0
/hsct/recorder:
  ros__parameters:
    scenario: yaw_doublet
    out_dir: results
    compare_with_library: true

# The rocket boost (config/scenarios/rocket_boost.yaml) on the ROS 2 nodes.
#   hsct-sim launch rocket_boost            (add --free-run to go as fast as the model steps)
# The dynamics node starts from the scenario's launch state (full thrust command, launch mass set); the
# controller resets it, takes the held controls as its base and flies the scenario's own pitch program
# (one definition: the pitch_program section of the scenario file, hsct_sim.control.pitch_program) on fins 1 and 3,
# commanding by name on controls/named (the rocket's fins and TAU are not SurfaceCommand/ThrottleCommand
# fields). Lockstep: each 100 Hz step waits for the command computed from its own state, so the run
# equals the library's (hsct-sim run rocket_boost) step for step. The recorder logs every topic to MCAP,
# mass and thrust included (topics mass and engines), and writes CSV, PNG and a Rerun recording.
/hsct/dynamics:
  ros__parameters:
    scenario: rocket_boost
    initial_condition: scenario
    real_time_factor: 1.0          # 0: free-run
    lockstep: true
    lockstep_timeout_s: 1.0
    command_timeout_s: 0.5
    stop_at_s: 40.0                # the scenario's duration (burnout is at about 24 s); the node pauses there
/hsct/controller:
  ros__parameters:
    use_sim_time: true             # its clock follows /clock (the dynamics node owns it; the recorder logs receive time)
    trim.option: none              # a launch, not a trim: the scenario's own initial state
    maneuver_file: scenarios/rocket_boost.yaml
    exit_after_s: 40.0
/hsct/recorder:
  ros__parameters:
    scenario: rocket_boost
    out_dir: results
    compare_with_library: true

"""hsct-sim launch: run a scenario on the ROS 2 nodes (dynamics, controller, recorder)."""
from __future__ import annotations

HELP = "start, watch and cleanly stop the ROS 2 nodes of a scenario (needs the ROS 2 set-up: tools/setup_env.sh --ros)"


def add_arguments(parser) -> None:
    parser.add_argument("scenario", nargs="?", default="yaw_doublet",
                        help="launch configuration in config/ros (yaw_doublet, severe_turbulence, ...), a ROS 2 "
                             "parameter file, or a scenario name: the dynamics node only, for your own controller; "
                             "it records nothing unless --record or --out (default: yaw_doublet)")
    speed = parser.add_mutually_exclusive_group()
    speed.add_argument("--rtf", type=float, help="real-time factor of the dynamics node (overrides the file)")
    speed.add_argument("--free-run", action="store_true", help="run as fast as possible (real-time factor 0)")
    parser.add_argument("--out", help="recorder output folder (overrides the file; default results); starts the "
                                     "recorder if the configuration has none")
    parser.add_argument("--record", action="store_true",
                        help="start the recorder too, whatever the form (files in results unless --out)")
    parser.add_argument("--dynamics-only", action="store_true",
                        help="start only the dynamics node of the configuration (no controller; no recorder "
                             "unless --record, --out or --foxglove): for an external controller")
    lock = parser.add_mutually_exclusive_group()
    lock.add_argument("--lockstep", dest="lockstep", action="store_true", default=None,
                      help="each step waits for your controller's commands stamped for it (SurfaceCommand.msg)")
    lock.add_argument("--no-lockstep", dest="lockstep", action="store_false",
                      help="run on whatever commands are held (overrides the file)")
    parser.add_argument("--no-controller", action="store_true", help="do not start the controller node")
    parser.add_argument("--no-recorder", action="store_true", help="do not start the recorder node")
    parser.add_argument("--domain-id", type=int, help="ROS_DOMAIN_ID for the nodes (default: the environment's)")
    parser.add_argument("--timeout", type=float, default=0.0,
                        help="stop after this many wall seconds (default: when the controller finishes, or Ctrl-C)")
    parser.add_argument("--list", action="store_true", help="list the launch configurations and exit")
    parser.add_argument("--foxglove", nargs="?", type=int, const=8765, default=None, metavar="PORT",
                        help="serve every topic live to Foxglove (ws://HOST:PORT, default port 8765); the recorder "
                             "serves it, so it starts the recorder too")
    parser.add_argument("--foxglove-host", default="127.0.0.1",
                        help="address the Foxglove server listens on (default 127.0.0.1: this machine only)")


def run(args) -> int:
    from ...ros.launcher import Launch, LaunchError, Options, launch_configs, plan, resolve
    if args.list:
        print("\n".join(launch_configs()))
        return 0
    try:
        if not 0 <= args.timeout < float("inf"):
            raise LaunchError(f"--timeout {args.timeout:g}: give seconds >= 0 (0: no time-out)")
        config = resolve(args.scenario)
        rtf = 0.0 if args.free_run else args.rtf
        if args.rtf is not None and not args.rtf > 0:
            raise LaunchError("--rtf must be positive (use --free-run for as fast as possible)")
        nodes, overrides = plan(config, Options(
            record=args.record, out=args.out, foxglove_port=args.foxglove, foxglove_host=args.foxglove_host,
            dynamics_only=args.dynamics_only, no_controller=args.no_controller, no_recorder=args.no_recorder,
            lockstep=args.lockstep, real_time_factor=rtf))
        launch = Launch(config, nodes, overrides, domain_id=args.domain_id, timeout_s=args.timeout)
    except LaunchError as exc:
        print(f"hsct-sim launch: error: {exc}")
        return 2
    return launch.run()

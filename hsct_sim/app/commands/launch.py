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
    parser.add_argument("--out", help="recorder output folder (overrides the file; default results); with a "
                                     "scenario name or --dynamics-only it also starts the recorder")
    parser.add_argument("--record", action="store_true",
                        help="with a scenario name or --dynamics-only: start the recorder too (files in results)")
    parser.add_argument("--dynamics-only", action="store_true",
                        help="start only the dynamics node of the configuration (no controller; no recorder "
                             "unless --record or --out): for an external controller")
    parser.add_argument("--no-controller", action="store_true", help="do not start the controller node")
    parser.add_argument("--no-recorder", action="store_true", help="do not start the recorder node")
    parser.add_argument("--domain-id", type=int, help="ROS_DOMAIN_ID for the nodes (default: the environment's)")
    parser.add_argument("--timeout", type=float, default=0.0,
                        help="stop after this many wall seconds (default: when the controller finishes, or Ctrl-C)")
    parser.add_argument("--list", action="store_true", help="list the launch configurations and exit")
    parser.add_argument("--foxglove", nargs="?", type=int, const=8765, default=None, metavar="PORT",
                        help="serve every topic live to Foxglove (ws://HOST:PORT, default port 8765)")
    parser.add_argument("--foxglove-host", default="127.0.0.1",
                        help="address the Foxglove server listens on (default 127.0.0.1: this machine only)")


def run(args) -> int:
    from ...ros.launcher import Launch, LaunchError, launch_configs, resolve
    if args.list:
        print("\n".join(launch_configs()))
        return 0
    try:
        if not 0 <= args.timeout < float("inf"):
            raise LaunchError(f"--timeout {args.timeout:g}: give seconds >= 0 (0: no time-out)")
        record = bool(args.record or args.out)
        config = resolve(args.scenario, record=record)
        overrides = {"dynamics": {}, "recorder": {}}
        if args.free_run:
            overrides["dynamics"]["real_time_factor"] = 0.0
        elif args.rtf is not None:
            if not args.rtf > 0:
                raise LaunchError("--rtf must be positive (use --free-run for as fast as possible)")
            overrides["dynamics"]["real_time_factor"] = float(args.rtf)
        if args.out:
            overrides["recorder"]["out_dir"] = args.out
        if args.foxglove is not None:
            # The recorder subscribes to every topic already: it serves them (hsct_sim.recording.foxglove_live).
            overrides["recorder"].update(foxglove_port=int(args.foxglove), foxglove_host=args.foxglove_host)
        skip = tuple(n for n, off in (("controller", args.no_controller or args.dynamics_only),
                                      ("recorder", args.no_recorder or (args.dynamics_only and not record))) if off)
        launch = Launch(config, overrides, skip=skip, domain_id=args.domain_id, timeout_s=args.timeout)
    except LaunchError as exc:
        print(f"hsct-sim launch: error: {exc}")
        return 2
    return launch.run()

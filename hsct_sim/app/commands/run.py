"""hsct-sim run: simulate a scenario file."""
from __future__ import annotations

import sys
import time

HELP = "simulate a scenario; write CSV time histories, MCAP logs, Rerun recordings and a PNG plot, print a summary"


def add_arguments(parser) -> None:
    parser.add_argument("scenario", nargs="?", default="yaw_doublet",
                        help="scenario name in config/scenarios or a path to a scenario YAML (default: yaw_doublet)")
    parser.add_argument("--method", action="append", choices=("euler", "rk4", "adaptive"),
                        help="integrator; repeat to compare (default: the scenario's, Euler for the check case)")
    parser.add_argument("--out", default="results", help="output folder (default: results)")
    parser.add_argument("--rerun", metavar="spawn|URL",
                        help="also show the run live: 'spawn' starts a Rerun viewer, a URL sends to a running one")
    parser.add_argument("--record-every", type=int, default=1, metavar="N",
                        help="record every N-th step only (long runs: 2e7 steps recorded whole need ~10 GB)")
    parser.add_argument("--progress", action="store_true",
                        help="show a progress bar on stderr even when it is not a terminal (a terminal gets one)")
    parser.add_argument("--from-campaign", metavar="RESULT",
                        help="re-run one run of a Monte Carlo campaign exactly (its folder or results.parquet)")
    parser.add_argument("--index", type=int, help="with --from-campaign: the run's index")
    parser.add_argument("--from-log", metavar="BAG",
                        help="re-fly a logged run from the file alone (a bag of hsct-sim run, the recorder node or "
                             "hsct-sim launch; a node's run from its last reset or applied trim) and compare its "
                             "states with the logged ones")
    parser.add_argument("--controller", metavar="MODULE:FACTORY",
                        help="fly this control law (hsct_sim.control.interface), e.g. "
                             "hsct_sim.control.attitude_hold:AttitudeHold, instead of the scenario's own")
    parser.add_argument("--param", action="append", default=[], metavar="K=V",
                        help="a parameter of --controller, or of the scenario's own law without it (repeat; values "
                             "read as YAML: 1.5, true, [1, 2])")
    parser.add_argument("--foxglove", nargs="?", type=int, const=8765, default=None, metavar="PORT",
                        help="then stream the run's bag to Foxglove in real time (ws://HOST:PORT, default 8765)")
    parser.add_argument("--foxglove-host", default="127.0.0.1",
                        help="address the Foxglove server listens on (default 127.0.0.1: this machine only)")


class ProgressBar:
    """A one-line progress bar on a stream: ``bar(step, n_steps)``."""

    def __init__(self, label: str, stream=None, width: int = 30):
        self.label, self.stream, self.width = label, stream or sys.stderr, width
        self.start = time.monotonic()

    def __call__(self, step: int, n_steps: int) -> None:
        frac = step / n_steps if n_steps else 1.0
        elapsed = time.monotonic() - self.start
        eta = f", {elapsed * (1 - frac) / frac:.0f} s left" if 0 < frac < 1 else ""
        done = int(frac * self.width)
        self.stream.write(f"\r{self.label} [{'#' * done}{'.' * (self.width - done)}] {100 * frac:5.1f} % "
                          f"step {step}/{n_steps}{eta}   ")
        if step >= n_steps:
            self.stream.write("\n")
        self.stream.flush()


def check_listen_address(host: str, port: int, option: str) -> None:
    """A server's host and port, checked before a run whose results it would serve: in range, resolvable, free."""
    import socket
    if not 0 < port < 65536:
        raise ValueError(f"{option} {port}: a port is 1 to 65535")
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
    except socket.gaierror as exc:
        raise ValueError(f"{option}-host {host!r}: cannot be resolved ({exc.strerror})") from None
    family, kind, proto, _, address = infos[0]
    with socket.socket(family, kind, proto) as probe:
        try:
            probe.bind(address)
        except OSError as exc:
            raise ValueError(f"{option} {port} on {host}: cannot listen there ({exc.strerror}); give another "
                             "port") from None


def law_params(pairs) -> dict:
    """``--param k=v`` pairs as a law's parameters (each value read as YAML 1.2 by the files' strict loader, so
    ``020000`` or ``yes`` are refused as they are in a file, not read as octal or true)."""
    from ...core.config_io import parse_yaml
    out = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key:
            raise ValueError(f"--param takes K=V, got {pair!r}")
        out[key.strip()] = parse_yaml(value, f"--param {key.strip()}")
    return out


def run(args) -> int:
    if args.from_campaign is not None and args.from_log is not None:
        raise ValueError("--from-campaign and --from-log each name the run to re-fly: give one or the other")
    if args.index is not None and args.from_campaign is None:
        raise ValueError(f"--index {args.index} picks a run of a campaign: give --from-campaign RESULT too")
    if args.from_campaign is not None:
        from ...campaign.single_run import rerun_text
        print(rerun_text(args.from_campaign, args.index, args.out))
        return 0
    if args.from_log is not None:
        from ..workflows import reproduce_text
        print(reproduce_text(args.from_log))
        return 0
    from ..workflows import run_and_report
    if args.rerun and args.rerun != "spawn":
        from ...recording.rerun_export import check_viewer
        check_viewer(args.rerun)                 # before the run: its files would be written, then a hang
    if args.foxglove is not None:
        check_listen_address(args.foxglove_host, args.foxglove, "--foxglove")
    show = args.progress or sys.stderr.isatty()
    if args.record_every < 1:
        raise ValueError(f"--record-every must be at least 1, got {args.record_every}")
    report = run_and_report(args.scenario, args.out, tuple(args.method) if args.method else None, args.rerun,
                            progress=(lambda m: ProgressBar(f"run {m}")) if show else None,
                            record_every=args.record_every,
                            controller=(args.controller, law_params(args.param)) if args.controller else None,
                            params=None if args.controller else law_params(args.param))
    if report.stopped and show:
        sys.stderr.write("\n")
    print(report.text)
    if report.stopped:
        what = "interrupted" if report.interrupted else "error"
        print(f"hsct-sim run: {what}: {report.stopped}\n(the output up to there is written above)", file=sys.stderr)
        return 130 if report.interrupted else 1
    if args.foxglove is not None:
        from pathlib import Path

        from ...recording.foxglove_live import serve_log
        bags = sorted(Path(args.out).glob("*_bag"), key=lambda p: p.stat().st_mtime)
        if bags:
            serve_log(bags[-1], args.foxglove, args.foxglove_host)
    return 0

"""SIGINT and SIGTERM at random moments stop every node cleanly: exit 0 within 2 s, bags readable.

The reproduction of issue 14's measured failures (before: SIGINT aborted the dynamics node with
"terminate called without an active exception", exit 134, in about half the tries; SIGTERM in
lockstep hung in rcl_wait): each node, in each mode, is signalled at spread or random moments (TRIALS), SIGINT
and SIGTERM alternately, each trial in its own ROS domain (a small pool of ids no other test uses,
so trials can run side by side).  Nodes are started as ``hsct-sim launch`` starts them (stop
signals blocked until the node takes them over, :func:`hsct_sim.ros.shutdown.block_stop_signals`),
so "start-up" covers the process from its first instruction; in the other modes the node is forked
from node_zygote.py with its imports done (its main, run and exit unchanged), which makes 160 trials
take about a minute instead of six.
"""
from __future__ import annotations

import os
import queue
import random
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
import yaml
from node_zygote import Zygote
from ros_e2e_support import ROS_MISSING

from hsct_sim.ros.environment import ros_environment
from hsct_sim.ros.shutdown import block_stop_signals

if ROS_MISSING:
    pytest.skip(ROS_MISSING, allow_module_level=True)

pytestmark = pytest.mark.slow

# Trials per mode: in a start-up mode the moments are spread over the window (one in each of TRIALS equal parts,
# at random within it), SIGINT and SIGTERM alternately, so each signal meets its early, middle and late part; a
# running mode's moments (just after it is ready) are random.  HSCT_SIGNAL_TRIALS sets one count for every mode
# (a soak: 100 a mode).
STARTUP_TRIALS, RUNNING_TRIALS = 6, 4
TRIALS = int(os.environ.get("HSCT_SIGNAL_TRIALS") or 0)
EXIT_WITHIN_S = 2.0             # every node, every mode (the recorder only closes its bag: hsct-sim launch writes
                                # the results from it afterwards, hsct_sim.ros.run_results)
HUNG_AFTER_S = 10.0             # a node not gone by then is killed and reported as hung
DOMAINS = range(226, 233)        # above the fixtures' blocks (10 .. 225); Fast DDS allows up to 232
PARALLEL = 3
READY = {"dynamics": "initial condition", "recorder": "recorder: ready", "client": "trim answered"}
DYNAMICS = {"scenario": "yaw_doublet", "real_time_factor": 1.0}
MODES = {   # (node, its parameters, what runs beside it, what it must have reached before the signal)
    "dynamics start-up": ("dynamics", dict(DYNAMICS, initial_condition="trim", **{
        "trim.option": "straight_level", "trim.targets.mach": 0.9, "trim.targets.h_ft": 30000.0}), None, None),
    "dynamics free-running": ("dynamics", dict(DYNAMICS, real_time_factor=0.0), None, "dynamics"),
    "dynamics lockstep": ("dynamics", dict(DYNAMICS, lockstep=True, lockstep_timeout_s=0.2), None, "dynamics"),
    "dynamics paused": ("dynamics", dict(DYNAMICS, lockstep=True, start_paused=True), None, "dynamics"),
    "dynamics mid-trim": ("dynamics", dict(DYNAMICS, lockstep=True), "client", "client"),
    "controller start-up": ("controller", {"trim.option": "none", "service_timeout_s": 60.0}, None, None),
    "recorder start-up": ("recorder", {"scenario": "", "out_dir": "OUT"}, None, None),
    "recorder recording": ("recorder", {"scenario": "", "out_dir": "OUT"}, "dynamics", "recorder"),
}
# Started as `ros2 run` starts them: the node executable (scripts/*_node, installed in the environment's bin/ or a
# colcon install's lib/hsct_sim; HSCT_NODE_EXECUTABLES names another folder), signals not blocked, from a shell's
# environment (no _ROS_WHEELS_BOOTSTRAP_COMPLETE: the ROS wheels' .pth re-executes Python).  Issue 27: as console
# scripts, a signal before the interpreter's start and site were done (0.2-0.75 s; 1.3-1.5 s with the re-exec) was
# "Fatal Python error: init_import_site" (status 1), a KeyboardInterrupt traceback (-2) or -15: 15 of 36 trials
# over the first 1.5 s.  Now the executable blocks them before Python starts; the trials begin once it has (the
# shell's first milliseconds are not the node's).  Such a signal waits until the node takes it (up to 2.5 s at load 17,
# the interpreter starting twice): the exit is timed from then.
STARTUP_S = 1.5                 # wall s from the start: the start-up window a start-up mode's signals fall in
SCRIPT_MODES = {"dynamics ros2-run start-up": ("dynamics", MODES["dynamics start-up"][1]),
                "controller ros2-run start-up": ("controller", MODES["controller start-up"][1]),
                "recorder ros2-run start-up": ("recorder", MODES["recorder start-up"][1])}
REPO = Path(__file__).resolve().parents[2]


def _node_executable(node: str) -> Path:
    """The installed executable of ``node``: this checkout's scripts/<node>_node (else the install is stale)."""
    exe = Path(os.environ.get("HSCT_NODE_EXECUTABLES") or Path(sys.executable).parent) / f"{node}_node"
    assert exe.is_file() and exe.read_bytes() == (REPO / "scripts" / exe.name).read_bytes(), (
        f"{exe} is not this checkout's scripts/{exe.name}: reinstall the package (pip install -e .)")
    return exe


def _users_environment(domain=None) -> dict:
    """The nodes' environment with their start-up as a user has it (tests/conftest.py shortens the duplicate look)."""
    env = ros_environment(domain_id=domain)
    env.pop("HSCT_DUPLICATE_WAIT_S", None)
    return env


def _params(node, params, tmp, tag) -> Path:
    path = tmp / f"{tag}_{node}.yaml"
    path.write_text(yaml.safe_dump({f"/hsct/{node}": {"ros__parameters": params}}))
    return path


def _exec(node: str, params: dict, tmp: Path, domain: int, tag: str, script: bool = False):
    """The node as hsct-sim launch starts it: a new interpreter, stop signals blocked until it takes them;
    ``script``: as ros2 run starts it, its console script with the signals as they are."""
    log = tmp / f"{tag}_{node}.log"
    start = [str(_node_executable(node))] if script else [sys.executable, "-m", f"hsct_sim.ros.{node}_node"]
    cmd = start + ["--ros-args", "--params-file", str(_params(node, params, tmp, tag))]
    env = dict(_users_environment(domain), PYTHONPATH=str(REPO))
    if script:
        env.pop("_ROS_WHEELS_BOOTSTRAP_COMPLETE", None)
    return subprocess.Popen(cmd, env=env, stdout=log.open("w"), stderr=subprocess.STDOUT, text=True,
                            preexec_fn=None if script else block_stop_signals), log


def _wait_masks(pid: int, blocked: bool = True, timeout: float = 30.0):
    """Until process ``pid`` catches SIGINT and SIGTERM (its SigCgt mask in /proc), or, ``blocked``, blocks them."""
    both = 1 << (signal.SIGINT - 1) | 1 << (signal.SIGTERM - 1)
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        try:
            status = Path(f"/proc/{pid}/status").read_text()
        except OSError:
            return                                            # gone: the trial sees its status
        fields = dict(ln.split(":", 1) for ln in status.splitlines() if ":" in ln)
        if fields["State"].split()[0] in "ZX":
            return                                            # exited, not yet waited for
        caught, blocked_now = (int(fields[k], 16) & both == both for k in ("SigCgt", "SigBlk"))
        if caught or (blocked and blocked_now):
            return
        time.sleep(0.001)
    raise AssertionError(f"process {pid} did not {'block or ' * blocked}catch SIGINT and SIGTERM within {timeout} s")


def _wait_line(log: Path, text: str, timeout: float = 60.0):
    end = time.monotonic() + timeout
    while not (log.exists() and text in log.read_text()):
        assert time.monotonic() < end, f"no {text!r} in {log.name} after {timeout} s:\n{log.read_text()[-2000:]}"
        time.sleep(0.02)


def _stop(proc):
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(5)


def _trial(mode: str, i: int, n: int, tmp: Path, domains: queue.Queue, rng: random.Random, zygote: Zygote):
    script = mode in SCRIPT_MODES
    node, params, beside, ready = (*SCRIPT_MODES[mode], None, None) if script else MODES[mode]
    sig = (signal.SIGINT, signal.SIGTERM)[i % 2]
    tag = f"{mode.replace(' ', '_')}_{i}"
    out = tmp / tag
    params = {k: (str(out) if v == "OUT" else v) for k, v in params.items()}
    domain = domains.get()
    others, proc = [], None
    try:
        if beside == "dynamics":
            beside_params = _params("dynamics", dict(DYNAMICS, real_time_factor=4.0), tmp, tag + "_beside")
            others.append(zygote.fork(tmp / f"{tag}_dynamics.log", "dynamics", ["--ros-args", "--params-file",
                                      beside_params], _users_environment(domain)))
        if ready is None:       # anywhere in the start-up: from the first instruction to about when it is up
            proc, log = _exec(node, params, tmp, domain, tag, script)
            if script:
                _wait_masks(proc.pid)
            time.sleep((i + rng.random()) / n * STARTUP_S)     # the i-th of n parts of the window
        else:
            log = tmp / f"{tag}_{node}.log"
            proc = zygote.fork(log, node, ["--ros-args", "--params-file", _params(node, params, tmp, tag)],
                               _users_environment(domain))
            if beside == "client":
                others.append(zygote.fork(tmp / f"{tag}_client.log", "client", (), _users_environment(domain)))
            _wait_line(log if ready == node else tmp / f"{tag}_{ready}.log", READY[ready])
            time.sleep(rng.uniform(0.0, 0.3))
        t0 = time.monotonic()
        proc.send_signal(sig)
        if script:      # a signal the executable blocked waits for the interpreter's start: timed from the node's take
            _wait_masks(proc.pid, blocked=False)
            t0 = time.monotonic()
        try:
            rc = proc.wait(HUNG_AFTER_S)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(5)
            rc = "hung"
        took = time.monotonic() - t0
        bag_ok = True
        for bag in (out.glob("*_bag") if out.exists() else ()):
            from hsct_sim.recording import read_log
            try:
                read_log(bag)
            except Exception as exc:  # the finding is the message
                bag_ok = f"{type(exc).__name__}: {exc}"
        return mode, sig.name, rc, took, bag_ok, log
    finally:
        for p in others + ([proc] if proc is not None else []):
            _stop(p)       # a node left running by a failed trial would run on after the test
        domains.put(domain)


def test_every_node_stops_cleanly_on_signals_at_random_moments(tmp_path):
    rng = random.Random(14)
    domains = queue.Queue()
    for d in DOMAINS:
        domains.put(d)
    wanted = os.environ.get("HSCT_SIGNAL_MODES", "")       # e.g. "controller start-up": the modes it names only
    modes = [m for m in list(MODES) + list(SCRIPT_MODES) if wanted in m]
    counts = {m: TRIALS or (STARTUP_TRIALS if m in SCRIPT_MODES or MODES[m][3] is None else RUNNING_TRIALS)
              for m in modes}
    jobs = [(mode, i, counts[mode], random.Random(rng.random())) for i in range(max(counts.values()))
            for mode in modes if i < counts[mode]]
    t0 = time.monotonic()
    zygote = Zygote(_users_environment())
    try:
        with ThreadPoolExecutor(PARALLEL) as pool:
            results = list(pool.map(lambda job: _trial(*job[:3], tmp_path, domains, job[3], zygote), jobs))
    finally:
        zygote.close()
    bad = [(mode, sig, rc, round(took, 2), bag, log.read_text()[-1500:]) for mode, sig, rc, took, bag, log in results
           if rc != 0 or took > EXIT_WITHIN_S or bag is not True]
    print(f"{len(results)} trials in {time.monotonic() - t0:.1f} s; exit after the signal, s (median / slowest):")
    for mode in modes:
        took = sorted(r[3] for r in results if r[0] == mode)
        print(f"  {mode:24s} {took[len(took) // 2]:.2f} / {took[-1]:.2f}")
    assert not bad, (f"{len(bad)} of {len(results)} trials failed: " + "; ".join(str(b[:5]) for b in bad)
                     + "\n\n" + "\n\n".join(b[5] for b in bad[:3]))


def _children_on(domain: int) -> list:
    """Processes whose environment names ROS domain ``domain`` (a launch's nodes, wherever they were re-parented)."""
    found = []
    for proc in Path("/proc").iterdir():
        if proc.name.isdigit():
            try:
                env = (proc / "environ").read_bytes().split(b"\0")
            except OSError:
                continue
            if f"ROS_DOMAIN_ID={domain}".encode() in env:
                found.append(int(proc.name))
    return found


def _ignore_sigint():
    signal.signal(signal.SIGINT, signal.SIG_IGN)        # what a script's `&` leaves a background job


def _hsct_sim(args, domain, log: Path):
    env = dict(ros_environment(domain_id=domain), PYTHONPATH=str(REPO))
    return subprocess.Popen([str(Path(sys.executable).with_name("hsct-sim"))] + args, env=env, stdout=log.open("w"),
                            stderr=subprocess.STDOUT, text=True, preexec_fn=_ignore_sigint)


@pytest.mark.parametrize("sig, after_s", [(signal.SIGINT, 0.5), (signal.SIGTERM, 1.3), (signal.SIGINT, 1.6),
                                          (signal.SIGTERM, 4.0)])
def test_launch_in_the_background_stops_and_leaves_no_node(tmp_path, sig, after_s):
    """Issue 25/27: `hsct-sim launch ... &` ignored SIGINT (inherited SIG_IGN, ran 10 minutes); a SIGINT at 1.5 s
    left its recorder running as an orphan in 1 of ~7.  Exit status 130 on either signal (README "Bad input")."""
    domain = DOMAINS[-1]
    log = tmp_path / "launch.log"
    proc = _hsct_sim(["launch", "yaw_doublet", "--out", str(tmp_path / "out")], domain, log)
    time.sleep(after_s)
    proc.send_signal(sig)
    try:
        rc = proc.wait(60)
    finally:
        if proc.poll() is None:
            proc.kill()
    left = _children_on(domain)
    for pid in left:
        os.kill(pid, signal.SIGKILL)
    assert rc == 130, log.read_text()[-3000:]
    assert not left, log.read_text()[-3000:]


def test_replay_in_the_background_stops_with_status_0(tmp_path):
    """Issue 25: `hsct-sim replay --loop` as a background job exited 1 with "RCLError: Failed to publish:
    publisher's context is invalid" on SIGTERM and SIGINT."""
    from hsct_sim.recording import record_time_history
    from hsct_sim.sim.scenario import load_scenario, run_scenario
    scenario = load_scenario("yaw_doublet")
    scenario.duration_s = 2.0
    bag = tmp_path / "run_bag"
    record_time_history(run_scenario(scenario), scenario, bag)
    domain = DOMAINS[-2]
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGINT):
        log = tmp_path / f"replay_{sig.name}.log"
        proc = _hsct_sim(["replay", str(bag), "--loop", "--rate", "4"], domain, log)
        _wait_line(log, "replaying", 60)
        time.sleep(random.uniform(0.0, 1.0))
        proc.send_signal(sig)
        t0 = time.monotonic()
        try:
            rc = proc.wait(10)
        finally:
            if proc.poll() is None:
                proc.kill()
        took = time.monotonic() - t0
        text = log.read_text()
        assert rc == 0 and took < EXIT_WITHIN_S, (rc, took, text[-2000:])
        assert "Traceback" not in text and "RCLError" not in text and "published" in text

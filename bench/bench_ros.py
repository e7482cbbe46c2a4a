"""Benchmark of the ROS 2 layer (real node processes, DDS on loopback only).

    python bench/bench_ros.py [--seconds 10] [--json out.json]

1. real time at 100 Hz: period jitter of /clock as a subscriber in another process sees it;
2. free-run at 40 Hz with every topic published every step and recorded by the recorder node:
   real-time factor, and the fraction of steps the recorder got (also without any subscriber, and with a
   second subscriber in this process taking every state message as well);
   its floor, measured alongside: an rclpy publisher of the same messages (bench_recorder.py's, CDR
   encoded up front) doing nothing else, flat out, to the recorder node: what rclpy and DDS allow here;
3. service latency (client to answer) of trim and linearize.
Needs the ROS 2 set-up (tools/setup_env.sh VENV --ros).
"""
from __future__ import annotations

import argparse
import json
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import ros_bench_options

from hsct_sim.ros.environment import apply_defaults, ros_environment

apply_defaults()

import rclpy  # noqa: E402
from hsct_msgs.msg import FlightState  # noqa: E402
from hsct_msgs.srv import Linearize, Trim  # noqa: E402
from rclpy.executors import SingleThreadedExecutor  # noqa: E402
from rclpy.qos import QoSProfile, ReliabilityPolicy  # noqa: E402
from rosgraph_msgs.msg import Clock  # noqa: E402

QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
CRUISE = {"mach": 2.4, "h_ft": 57794.0, "gamma_deg": 0.0, "psi_deg": -90.0}


class Bench:
    def __init__(self, domain_id, tmp):
        self.domain_id = domain_id
        self.tmp = Path(tmp)
        self.env = ros_environment(domain_id=domain_id)
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx, domain_id=domain_id)
        self.node = rclpy.create_node("bench", namespace="hsct", context=self.ctx)
        self.ex = SingleThreadedExecutor(context=self.ctx)
        self.ex.add_node(self.node)

    def start(self, node, params):
        import yaml
        path = self.tmp / f"{node}_{time.monotonic_ns()}.yaml"
        path.write_text(yaml.safe_dump({f"/hsct/{node}": {"ros__parameters": params}}))
        with open(path.with_suffix(".log"), "w") as log:
            proc = subprocess.Popen([sys.executable, "-m", f"hsct_sim.ros.{node}_node", "--ros-args", "--params-file",
                                     str(path)], env=self.env, stdout=log, stderr=subprocess.STDOUT, text=True)
        proc.log_path = path.with_suffix(".log")
        return proc

    @staticmethod
    def wait_for_line(proc, text: str, timeout_s: float = 60.0) -> None:
        """Until the node's output has the line ``text`` (RuntimeError with its output after ``timeout_s``)."""
        end = time.monotonic() + timeout_s
        while text not in proc.log_path.read_text():
            if time.monotonic() > end or proc.poll() is not None:
                raise RuntimeError(f"no {text!r} from the node:\n{proc.log_path.read_text()[-2000:]}")
            time.sleep(0.05)

    @staticmethod
    def stop(proc):
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()

    def spin(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.ex.spin_once(timeout_sec=0.02)

    def wait(self, pred, timeout=30):
        end = time.monotonic() + timeout
        while not pred():
            if time.monotonic() > end:
                raise RuntimeError("timed out")
            self.ex.spin_once(timeout_sec=0.02)

    def close(self):
        self.ex.shutdown()
        self.node.destroy_node()
        rclpy.shutdown(context=self.ctx)


def real_time_jitter(b: Bench, seconds: float) -> dict:
    arrivals = []
    sub = b.node.create_subscription(
        Clock, "/clock", lambda m: arrivals.append((time.perf_counter(), m.clock.sec + m.clock.nanosec * 1e-9)), QOS)
    proc = b.start("dynamics", {"scenario": "yaw_doublet", "rate_hz": 100.0, "real_time_factor": 1.0})
    b.wait(lambda: len(arrivals) > 50)
    arrivals.clear()
    b.spin(seconds)
    b.stop(proc)
    b.node.destroy_subscription(sub)
    a = np.array(arrivals)
    period_ms = np.diff(a[:, 0]) * 1e3
    err = np.abs(period_ms - 10.0)
    return {"samples": int(len(period_ms)), "period_ms_p50": float(np.percentile(period_ms, 50)),
            "period_ms_p1": float(np.percentile(period_ms, 1)), "period_ms_p99": float(np.percentile(period_ms, 99)),
            "abs_jitter_ms_p50": float(np.percentile(err, 50)), "abs_jitter_ms_p90": float(np.percentile(err, 90)),
            "abs_jitter_ms_p99": float(np.percentile(err, 99)), "abs_jitter_ms_p999": float(np.percentile(err, 99.9)),
            "abs_jitter_ms_max": float(err.max()),
            "real_time_factor": float((a[-1, 1] - a[0, 1]) / (a[-1, 0] - a[0, 0]))}


def _trigger(b: Bench, name: str) -> str:
    from std_srvs.srv import Trigger
    client = b.node.create_client(Trigger, name)
    assert client.wait_for_service(timeout_sec=30), name
    fut = client.call_async(Trigger.Request())
    b.wait(fut.done)
    return fut.result().message


def free_run(b: Bench, seconds: float, second_subscriber: bool = False) -> dict:
    """Free-run at 40 Hz, every topic every step, the recorder node recording (as the floor's publisher is);
    ``second_subscriber``: this process also takes every state message (as FlightState objects, in Python), which
    on two cores competes with the node and the recorder for them."""
    states = []
    sub = (b.node.create_subscription(FlightState, "state", lambda m: states.append(m.sim_time_s), QOS)
           if second_subscriber else None)
    proc = b.start("dynamics", {"scenario": "yaw_doublet", "real_time_factor": 0.0, "start_paused": True})
    rec = b.start("recorder", {"scenario": "", "out_dir": str(b.tmp / "rec")})
    b.wait_for_line(rec, "recorder: ready")      # it has heard every stream of the paused node: matched
    from bench_recorder import cpu_s
    cpu0 = cpu_s(proc.pid), cpu_s(rec.pid)
    _trigger(b, "sim/resume")
    t0 = time.perf_counter()
    b.spin(seconds)
    msg = _trigger(b, "sim/pause")
    wall = time.perf_counter() - t0
    cpu = cpu_s(proc.pid) - cpu0[0], cpu_s(rec.pid) - cpu0[1]
    t_end = float(re.search(r"t = ([\d.]+)", msg).group(1))
    b.spin(1.0)
    b.stop(rec)
    b.stop(proc)
    if sub is not None:
        b.node.destroy_subscription(sub)
    from hsct_sim.recording import read_log
    bag = read_log(next((b.tmp / "rec").glob("*_bag")))
    recorded = sum(1 for m in bag.messages if m.topic == "/hsct/state")
    published = int(round(t_end / 0.025)) + 1
    # CPU time (all threads, DDS's too) per step: what the machine's load does not change much.
    return {"wall_s": wall, "sim_s": t_end, "real_time_factor": t_end / wall,
            "published_steps": published, "recorded_fraction": recorded / published,
            "bench_subscriber_fraction": len(set(states)) / published if second_subscriber else None,
            "node_cpu_us_per_step": cpu[0] / published * 1e6, "recorder_cpu_us_per_step": cpu[1] / published * 1e6}


def free_run_unobserved(b: Bench, seconds: float) -> dict:
    """Free-run with nobody subscribed: the stepping plus message building alone."""
    proc = b.start("dynamics", {"scenario": "yaw_doublet", "real_time_factor": 0.0, "start_paused": True})
    _trigger(b, "sim/resume")
    t0 = time.perf_counter()
    time.sleep(seconds)
    msg = _trigger(b, "sim/pause")
    wall = time.perf_counter() - t0
    b.stop(proc)
    t = float(re.search(r"t = ([\d.]+)", msg).group(1))
    return {"wall_s": wall, "sim_s": t, "real_time_factor": t / wall}


def publisher_floor(b: Bench, seconds: float) -> dict:
    """The same topics from a publisher doing nothing else, flat out, recorded (bench_recorder.one_run)."""
    from bench_recorder import encoded_topics, one_run
    steps = max(2, int(round(seconds * 4000)))
    r = one_run(encoded_topics(steps), b.domain_id, b.tmp, 0.0, 1.0)
    return {"steps": steps, "steps_per_s": r["offered_steps_per_s"], "real_time_factor": r["offered_steps_per_s"] / 40.0,
            "recorded_fraction": r["recorded_fraction"], "publish_retries": r["publish_retries"]}


def service_latency(b: Bench, n: int) -> dict:
    proc = b.start("dynamics", {"scenario": "supersonic_cruise", "start_paused": True})
    trim = b.node.create_client(Trim, "trim")
    lin = b.node.create_client(Linearize, "linearize")
    trim.wait_for_service(timeout_sec=30)
    lin.wait_for_service(timeout_sec=30)
    out = {}
    for name, client, req in (
            ("trim_straight_level", trim, Trim.Request(option="straight_level", target_names=list(CRUISE),
                                                       target_values=list(CRUISE.values()))),
            ("linearize_full", lin, Linearize.Request()),
            ("linearize_preferred_deg", lin, Linearize.Request(preferred=True, degrees=True))):
        lat = []
        for _ in range(n + 2):
            t0 = time.perf_counter()
            fut = client.call_async(req)
            b.wait(fut.done)
            lat.append(time.perf_counter() - t0)
            assert fut.result().success, fut.result().message
        lat = np.array(lat[2:]) * 1e3
        out[name] = {"n": n, "ms_p50": float(np.percentile(lat, 50)), "ms_p95": float(np.percentile(lat, 95)),
                     "ms_max": float(lat.max())}
    b.stop(proc)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=10.0, help="wall seconds per timing run (default 10)")
    ap.add_argument("--calls", type=int, default=20, help="service calls per service (default 20)")
    ros_bench_options.add_options(ap)
    args = ap.parse_args(argv)
    if args.quick:
        args.seconds, args.calls = 1.0, 2
    with tempfile.TemporaryDirectory(prefix="hsct_bench_ros_") as tmp:
        b = Bench(args.domain_id, tmp)
        try:
            results = {"real_time_100hz": real_time_jitter(b, args.seconds),
                       "free_run_40hz_recorded": free_run(b, args.seconds),
                       # the quick run checks that the script starts: the same function, once
                       "free_run_40hz_recorded_and_subscribed": None if args.quick else free_run(b, args.seconds, True),
                       "free_run_40hz_unobserved": free_run_unobserved(b, args.seconds),
                       "publisher_floor_recorded": publisher_floor(b, args.seconds),
                       "service_latency": service_latency(b, args.calls)}
        finally:
            b.close()
    rt = results["real_time_100hz"]
    fr = results["free_run_40hz_recorded"]
    fu = results["free_run_40hz_unobserved"]
    print(f"real time, 100 Hz: {rt['samples']} periods; period p1/p50/p99 {rt['period_ms_p1']:.3f}/"
          f"{rt['period_ms_p50']:.3f}/{rt['period_ms_p99']:.3f} ms; |jitter| p50 {rt['abs_jitter_ms_p50']:.3f}, "
          f"p90 {rt['abs_jitter_ms_p90']:.3f}, p99 {rt['abs_jitter_ms_p99']:.3f}, p99.9 {rt['abs_jitter_ms_p999']:.3f}, "
          f"max {rt['abs_jitter_ms_max']:.3f} ms; real-time factor {rt['real_time_factor']:.4f}")
    print(f"free-run, 40 Hz, every topic every step, recorded: real-time factor {fr['real_time_factor']:.1f}x "
          f"({fr['sim_s']:.1f} sim s in {fr['wall_s']:.1f} wall s); recorder got {fr['recorded_fraction']:.1%} of the "
          f"steps; CPU a step: node {fr['node_cpu_us_per_step']:.0f} us, recorder {fr['recorder_cpu_us_per_step']:.0f} us")
    fs = results["free_run_40hz_recorded_and_subscribed"]
    if fs:
        print(f"  the same with this process also taking every state message in Python: {fs['real_time_factor']:.1f}x; "
              f"recorder got {fs['recorded_fraction']:.1%}, this subscriber {fs['bench_subscriber_fraction']:.1%}; CPU "
              f"a step: node {fs['node_cpu_us_per_step']:.0f} us, recorder {fs['recorder_cpu_us_per_step']:.0f} us")
    print(f"free-run, 40 Hz, no subscriber: real-time factor {fu['real_time_factor']:.1f}x "
          f"({fu['sim_s']:.1f} sim s in {fu['wall_s']:.1f} wall s)")
    fl = results["publisher_floor_recorded"]
    print(f"floor: a publisher of the same messages doing nothing else, recorded: {fl['real_time_factor']:.1f}x at 40 Hz "
          f"({fl['steps_per_s']:,.0f} steps/s, recorder got {fl['recorded_fraction']:.1%}, "
          f"{fl['publish_retries']} publishes sent again); the node recorded reaches "
          f"{fr['real_time_factor'] / fl['real_time_factor']:.2f} of it")
    for name, s in results["service_latency"].items():
        print(f"service {name}: p50 {s['ms_p50']:.1f} ms, p95 {s['ms_p95']:.1f} ms, max {s['ms_max']:.1f} ms "
              f"({s['n']} calls)")
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Benchmark of the recorder node alone: how many messages/s it takes in and writes to its bag, complete.

    python bench/bench_recorder.py [--steps-per-s 4000] [--seconds 3] [--repeat 2] [--json out.json]

The dynamics node's topics (the yaw doublet flown on by the library, every topic every step: /clock, state,
accelerometers, engines, controls/applied, mass, two IMUs, odometry, /tf; vehicle info and /tf_static latched)
are encoded to CDR up front and published from this process, as raw bytes with the node's QoS, at
``--steps-per-s`` steps/s (0: as fast as this process can; 4,000 steps/s is a 40 Hz node at 100x real time), to
a real recorder node process.  Each run then counts the bag (``hsct_sim.recording.read_log``) against what was
sent: complete means every message, once.

* ``settled``: the recorder is stopped (SIGINT) 1 s after the last message;
* ``stopped at once``: it is stopped the moment the last message is sent, with whatever DDS still holds for it
  (it must take that in before it closes the bag).

Also the recorder's CPU time per message (its process's user + system time over the run, /proc), the figure
the machine's load does not change: 1 / that is what one core would sustain.
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import ros_bench_options

from hsct_sim.ros.environment import apply_defaults, ros_environment

apply_defaults()

import rclpy  # noqa: E402
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy  # noqa: E402

from hsct_sim.recording import read_log  # noqa: E402
from hsct_sim.recording.cdr import layout, parse_schema  # noqa: E402
from hsct_sim.recording.messages import time_history_tables  # noqa: E402
from hsct_sim.recording.msgdefs import schema_text  # noqa: E402
from hsct_sim.ros.qos import LATCHED_QOS, STREAM_QOS  # noqa: E402
from hsct_sim.ros.replay_node import message_class  # noqa: E402
from hsct_sim.sim.scenario import load_scenario, run_scenario  # noqa: E402

READY_TIMEOUT_S = 30.0


def encoded_topics(steps: int):
    """[(topic, msgtype, [CDR bytes per step])]: the yaw doublet's topics, as the node would publish them."""
    s = load_scenario("yaw_doublet")
    th = run_scenario(dataclasses.replace(s, duration_s=(steps - 1) * s.dt_s))
    out = []
    for table in time_history_tables(th, s, clock=True):
        lay = layout(parse_schema(table.msgtype, schema_text(table.msgtype)), table.msgtype, table.message(0))
        out.append((table.topic, table.msgtype, [bytes(r) for r in lay.fill(table.columns, len(table))]))
    return out


def cpu_s(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


class Publisher:
    """The bench's publishing node: one rclpy publisher per topic, the dynamics node's QoS."""

    def __init__(self, domain_id: int, topics):
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx, domain_id=domain_id)
        self.node = rclpy.create_node("bench_publisher", context=self.ctx)
        self.topics = topics
        self.retries = 0            # publishes that failed and were sent again
        self.steps_sent = 0
        self.pubs = [self.node.create_publisher(message_class(t), name, LATCHED_QOS if len(rows) == 1 else STREAM_QOS)
                     for name, t, rows in topics]

    def wait_matched(self, timeout=READY_TIMEOUT_S):
        end = time.monotonic() + timeout
        while any(p.get_subscription_count() == 0 for p in self.pubs):
            if time.monotonic() > end:
                raise RuntimeError("the recorder did not subscribe to every topic")
            time.sleep(0.05)

    def publish(self, steps_per_s: float, stop=None) -> float:
        """Latched topics once, then every step's messages, paced at ``steps_per_s`` (until the event ``stop`` is set,
        if given; :attr:`steps_sent` counts the steps sent); returns the wall s taken."""
        streams = []
        for pub, (_, _, rows) in zip(self.pubs, self.topics):
            if len(rows) == 1:
                pub.publish(rows[0])
            else:
                streams.append((pub.handle.publish_raw, rows))       # as the dynamics node publishes them
        steps = len(streams[0][1])
        t0 = time.perf_counter()
        for k in range(steps):
            if stop is not None and stop.is_set():
                break
            if steps_per_s > 0:
                ahead = k / steps_per_s - (time.perf_counter() - t0)
                if ahead > 0.001:
                    time.sleep(ahead)
            for publish, rows in streams:
                while True:
                    try:
                        publish(rows[k])
                        break
                    except _rclpy.RCLError:
                        # Seen flat out at a load of 7: a reliable writer whose history is full of samples the
                        # lagging recorder has not acknowledged fails after Fast DDS's 100 ms wait; send it again.
                        self.retries += 1
            self.steps_sent = k + 1
        return time.perf_counter() - t0

    def close(self):
        self.node.destroy_node()
        rclpy.shutdown(context=self.ctx)


def one_run(topics, domain_id: int, tmp: Path, steps_per_s: float, settle_s: float) -> dict:
    out_dir = tmp / f"rec_{time.monotonic_ns()}"
    params = tmp / "recorder.yaml"
    params.write_text(f"/hsct/recorder:\n  ros__parameters:\n    out_dir: {str(out_dir)!r}\n    scenario: ''\n")
    rec = subprocess.Popen([sys.executable, "-m", "hsct_sim.ros.recorder_node", "--ros-args", "--params-file",
                            str(params)], env=ros_environment(domain_id=domain_id), stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
    pub = Publisher(domain_id, topics)
    try:
        pub.wait_matched()
        time.sleep(0.3)
        cpu0 = cpu_s(rec.pid)
        wall = pub.publish(steps_per_s)
        time.sleep(settle_s)
        cpu = cpu_s(rec.pid) - cpu0
        rec.send_signal(signal.SIGINT)
        t_stop = time.perf_counter()
        log, _ = rec.communicate(timeout=30)
        stop_s = time.perf_counter() - t_stop
    finally:
        if rec.poll() is None:
            rec.kill()
            log, _ = rec.communicate()
            print(log[-3000:], file=sys.stderr)
        pub.close()
    sent = sum(len(rows) for _, _, rows in topics)
    got = Counter(m.topic for m in read_log(next(out_dir.glob("*_bag"))).messages)
    want = {name: len(rows) for name, _, rows in topics}
    recorded = sum(min(got[t], n) for t, n in want.items())
    extra = sum(max(got[t] - n, 0) for t, n in want.items())
    return {"sent_msgs": sent, "publish_wall_s": wall, "offered_msgs_per_s": sent / wall,
            "offered_steps_per_s": len(topics[-1][2]) / wall, "recorded_fraction": recorded / sent,
            "duplicates": extra, "stop_s": stop_s, "exit": rec.returncode,
            "recorder_cpu_us_per_msg": cpu / sent * 1e6, "publish_retries": pub.retries,
            "missing_by_topic": {t: n - got[t] for t, n in want.items() if got[t] < n},
            "log_tail": log[-600:] if rec.returncode else ""}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps-per-s", type=float, default=4000.0, help="publishing rate, steps/s (0: flat out)")
    ap.add_argument("--seconds", type=float, default=3.0, help="publishing time at that rate (default 3)")
    ap.add_argument("--repeat", type=int, default=2, help="runs of each kind (default 2)")
    ros_bench_options.add_options(ap)
    args = ap.parse_args(argv)
    if args.quick:
        args.seconds, args.repeat, args.steps_per_s = 0.25, 1, 2000.0
    steps = max(2, int(round(args.seconds * (args.steps_per_s or 4000.0))))
    topics = encoded_topics(steps)
    results = {"steps": steps, "settled": [], "stopped_at_once": []}
    with tempfile.TemporaryDirectory(prefix="hsct_bench_rec_") as tmp:
        for _ in range(args.repeat):
            for kind, settle in (("settled", 1.0), ("stopped_at_once", 0.0)):
                results[kind].append(one_run(topics, args.domain_id, Path(tmp), args.steps_per_s, settle))
    per_step = sum(len(rows) > 1 for _, _, rows in topics)      # messages per step
    for kind in ("settled", "stopped_at_once"):
        for r in results[kind]:
            print(f"{kind:16s}: {r['sent_msgs']} msgs sent at {r['offered_msgs_per_s']:,.0f} msgs/s "
                  f"({r['offered_steps_per_s']:,.0f} steps/s); recorded {r['recorded_fraction']:.2%}, "
                  f"{r['duplicates']} duplicates; recorder CPU {r['recorder_cpu_us_per_msg']:.1f} us/msg before the stop "
                  f"(one core: {1e6 / r['recorder_cpu_us_per_msg'] / per_step:,.0f} steps/s); "
                  f"stop took {r['stop_s']:.2f} s, exit {r['exit']}"
                  + (f"; missing {r['missing_by_topic']}" if r["missing_by_topic"] else "") + r["log_tail"])
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))
    bad = [r for k in ("settled", "stopped_at_once") for r in results[k] if r["exit"] != 0]
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

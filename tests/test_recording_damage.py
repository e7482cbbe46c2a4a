"""Issue 5: a log survives kill -9 up to its last flushed chunk; damaged logs read up to the damage."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest
from _recording_fixtures import logged, run  # noqa: F401  (pytest fixtures)

from hsct_sim.recording import read_log
from hsct_sim.recording.bag import find_mcap

# A stand-in for the dynamics node: writes FlightState at 200 Hz of wall time and reports each count.
_CHILD = textwrap.dedent("""
    import sys, time
    from hsct_sim.recording import Recorder
    from hsct_sim.recording import topics as T
    rec = Recorder(sys.argv[1], {"format": "kill test"}, flush_interval_s=float(sys.argv[2]))
    k = 0
    while True:
        t_ns = k * 5_000_000
        rec.write(T.FLIGHT_STATE, T.TYPES[T.FLIGHT_STATE],
                  {"header": {"stamp": {"sec": t_ns // 10**9, "nanosec": t_ns % 10**9}, "frame_id": "base_link_frd"},
                   "sim_time_s": t_ns / 1e9, "step": k, "state_vector": [float(k)] * 20}, t_ns)
        k += 1
        print(k, flush=True)
        time.sleep(0.005)
""")


@pytest.mark.slow
def test_sigkill_mid_run_leaves_a_log_readable_up_to_the_last_flush(tmp_path):
    flush_s = 0.5
    bag = tmp_path / "killed"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    child = subprocess.Popen([sys.executable, "-c", _CHILD, str(bag), str(flush_s)], stdout=subprocess.PIPE,
                             text=True, env=env)
    written, first = 0, None
    start = time.monotonic()
    while time.monotonic() - start < 2.5:
        line = child.stdout.readline()
        if not line:
            break
        written = int(line)
        if first is None:           # the writing rate from the first message: the child's start-up writes none
            first = (time.monotonic(), written)
    os.kill(child.pid, signal.SIGKILL)
    child.wait()
    tail = child.stdout.read().split()
    written = int(tail[-1]) if tail else written
    assert child.returncode == -signal.SIGKILL and written > 100

    log = read_log(bag)
    assert not log.complete and log.stopped_at and "stopped at byte" in log.stopped_at
    got = [m.sequence for m in log.messages]
    assert got == list(range(len(got)))                  # every message before the kill, in order, none damaged
    per_s = (written - first[1]) / (time.monotonic() - first[0])
    assert len(got) >= written - per_s * (flush_s + 0.5)  # lost at most the last flush interval (plus slack)
    assert log.metadata["hsct_sim.run"]["format"] == "kill test"
    assert (bag / "metadata.yaml").is_file()


def _prefix_equal(part, full):
    n = len(part.messages)
    assert n > 0
    assert [(m.topic, m.log_ns, m.data) for m in part.messages] == [(m.topic, m.log_ns, m.data) for m in full.messages[:n]]


def test_truncated_log_reads_what_is_there_and_says_where_it_stopped(logged, tmp_path):
    _, _, path = logged
    data = find_mcap(path).read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: int(len(data) * 0.8)])
    full, part = read_log(path), read_log(cut)
    assert not part.complete and f"of {int(len(data) * 0.8)}" in part.stopped_at
    assert len(part.messages) < len(full.messages)
    _prefix_equal(part, full)
    assert "time_s" in part.time_histories()


def _chunk_spans(path):
    """(start, end) byte offsets of every chunk record of an MCAP."""
    from mcap.records import Chunk
    from mcap.stream_reader import StreamReader

    class Counting:
        def __init__(self, f):
            self.f, self.pos = f, 0

        def read(self, n=-1):
            d = self.f.read(n)
            self.pos += len(d)
            return d

    spans = []
    with open(path, "rb") as f:
        c = Counting(f)
        before = c.pos
        for r in StreamReader(c, emit_chunks=True).records:
            if isinstance(r, Chunk):
                spans.append((before, c.pos))
            before = c.pos
    return spans


def test_byte_corrupted_log_reads_up_to_the_damaged_chunk(logged, tmp_path):
    _, _, path = logged
    src = find_mcap(path)
    spans = _chunk_spans(src)
    assert len(spans) >= 3
    start, end = spans[len(spans) // 2]
    data = bytearray(src.read_bytes())
    pos = (start + end) // 2                           # inside the compressed data of a middle chunk
    data[pos:pos + 16] = bytes(b ^ 0xFF for b in data[pos:pos + 16])
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(bytes(data))
    full, part = read_log(path), read_log(bad)
    assert not part.complete and part.stopped_at.startswith(f"stopped at byte {start} ")
    assert 0 < len(part.messages) < len(full.messages)
    _prefix_equal(part, full)

"""ROS domain ids for a test session: a block of its own per pytest-xdist worker, so tests running at the same
time never share a DDS graph.

Fast DDS accepts ids 0 to 232.  Blocks of 50 start at 10 (at most four workers, up to 209); 226 to 232 belong
to the signal test (tests/ros/test_ros_signals.py), which only one worker runs.  A session without xdist takes
a block from its process id, so two sessions started by hand rarely meet; HSCT_TEST_DOMAIN_BLOCK (0 to 3) names the
block of a session without xdist instead, for sessions run side by side on one machine that must never meet.
"""
import os

BLOCK = 50
BENCH = BLOCK - 2       # the block's last two ids: the ROS benchmark's start-up check, then the replay test
REPLAY = BLOCK - 1


def block_start() -> int:
    """The first domain id of this session's block."""
    worker = os.environ.get("PYTEST_XDIST_WORKER", "")      # "gw0", "gw1", ... under xdist
    if worker.startswith("gw"):
        index = int(worker[2:])
    else:
        index = int(os.environ.get("HSCT_TEST_DOMAIN_BLOCK") or os.getpid())
    return 10 + BLOCK * (index % 4)

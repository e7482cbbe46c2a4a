"""The suite's set-up: the physics kernels of every shipped vehicle's kinds compiled (or loaded) once, before
any test, a process per kind and one kind per core at a time (hsct_sim.sim.kernels.compile_at_once).

The ROS tests start node processes at the same time; on a cold kernel cache each would compile the
same kernels at once (see hsct_sim.sim.kernels).
"""
import os

from hsct_sim.sim.kernels import compile_at_once

# Each ROS test has a domain of its own (tests/domains.py): no node of another test's can share a node's name there,
# so the nodes the suite starts look for one for 0.5 s, not a user's 2 s (node_base.DUPLICATE_WAIT_S).  The tests
# of that look set it themselves, and the start-up signal trials (tests/ros/test_ros_signals.py) use the default.
os.environ.setdefault("HSCT_DUPLICATE_WAIT_S", "0.5")


def pytest_sessionstart(session):
    if not hasattr(session.config, "workerinput"):     # under pytest-xdist, once in the controller before the workers
        compile_at_once()


# The longest files (measured, slowest first): each runs whole on one worker, so started last they would end
# the run alone on one core while the other idles.
LONGEST_FIRST = ("tests/ros/test_colcon.py", "tests/ros/test_ros_signals.py", "tests/test_shipped_files.py",
                 "tests/ros/test_ros_end_to_end.py", "tests/ros/test_ros_boost.py")


def pytest_collection_modifyitems(items):
    def rank(item):
        path = item.nodeid.split("::", 1)[0]
        return LONGEST_FIRST.index(path) if path in LONGEST_FIRST else len(LONGEST_FIRST)
    items.sort(key=rank)        # stable: the rest keep their order


"""The suite's set-up: the physics kernels compiled (or loaded) once, in this process, before any test.

The ROS tests start node processes at the same time; on a cold kernel cache each would compile the
same kernels at once (see hsct_sim.sim.kernels).
"""
from hsct_sim.sim.kernels import compile_all


def pytest_sessionstart(session):
    if not hasattr(session.config, "workerinput"):     # under pytest-xdist, once in the controller before the workers
        compile_all()

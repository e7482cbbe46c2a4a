"""Every exception the package defines derives from one base, so ``except HsctSimError`` catches the package's
own errors and nothing else (a programming error, a KeyError from a bug, passes through)."""
import importlib
import inspect
import pkgutil

import hsct_sim
from hsct_sim.core.errors import HsctSimError


def test_every_exception_of_the_package_derives_from_the_common_base():
    found = []
    for info in pkgutil.walk_packages(hsct_sim.__path__, "hsct_sim."):
        try:
            module = importlib.import_module(info.name)
        except ImportError:                 # a ROS node module without rclpy here
            continue
        for _, obj in inspect.getmembers(module, inspect.isclass):
            if (issubclass(obj, Exception) and not issubclass(obj, Warning) and obj.__module__ == info.name):
                found.append(obj)
    assert len(found) >= 10
    assert [c.__qualname__ for c in found if not issubclass(c, HsctSimError)] == []

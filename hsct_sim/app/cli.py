"""The ``hsct-sim`` command line: one subcommand per module of :mod:`hsct_sim.app.commands`.

Each command module defines ``HELP`` (one line), ``add_arguments(parser)`` and
``run(args) -> int``; adding a command is adding a module.
"""
from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import sys
import warnings

from ..core.tables import DataFileError
from ..sim.simulation import SimulationError
from . import commands


def _command_modules():
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda i: i.name):
        if not info.name.startswith("_"):
            yield info.name.replace("_", "-"), importlib.import_module(f"{commands.__name__}.{info.name}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="hsct-sim", description="flight simulator of the Reference H HSCT, and of other "
                                     "vehicles on the same core (the rocket of the state-space paper)")
    sub = parser.add_subparsers(dest="command", required=True)
    for name, module in _command_modules():
        p = sub.add_parser(name, help=module.HELP, description=module.HELP)
        module.add_arguments(p)
        p.set_defaults(handler=module.run)
    args = parser.parse_args(argv)

    package = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

    def show(message, category, filename, lineno, file=None, line=None):
        # A library's deprecation notice about its own imports (sre_parse, from the ROS wheels) is not ours to say.
        if issubclass(category, DeprecationWarning) and not os.path.abspath(filename).startswith(package):
            return
        print(f"hsct-sim {args.command}: warning: {message}", file=sys.stderr)
    with warnings.catch_warnings():
        warnings.simplefilter("always")
        warnings.showwarning = show
        try:
            return int(args.handler(args) or 0)
        except (DataFileError, FileNotFoundError, KeyError, ValueError, SimulationError) as exc:
            print(f"hsct-sim {args.command}: error: {exc}", file=sys.stderr)
            return 2
        except KeyboardInterrupt:
            print(f"hsct-sim {args.command}: interrupted", file=sys.stderr)
            return 130


if __name__ == "__main__":
    sys.exit(main())

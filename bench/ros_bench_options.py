"""Command-line options every ROS 2 benchmark takes (bench_ros.py, bench_recorder.py)."""
from __future__ import annotations

import argparse
import os


def add_options(ap: argparse.ArgumentParser) -> None:
    """--json, --quick and --domain-id (the suite runs each benchmark --quick in a domain of its own)."""
    ap.add_argument("--json", help="also write the results here")
    ap.add_argument("--quick", action="store_true", help="a short run: checks that it starts (the suite runs it)")
    ap.add_argument("--domain-id", type=int, default=100 + os.getpid() % 100,
                    help="ROS domain id of the run, 1 to 232 (default: 100 + pid mod 100)")

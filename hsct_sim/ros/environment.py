"""ROS environment defaults shared by the nodes, the launchers, the tests and the benchmark (no rclpy import).

By default every node listens on loopback only.  ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` alone limits
discovery, not the sockets (measured with Kilted's Fast DDS 3.2: its participant still binds 0.0.0.0 and the
host's outward address), so the nodes load the Fast DDS participant profile shipped in
``config/dds/fastdds_loopback.xml`` (shared memory and UDPv4 on 127.0.0.1, discovery by unicast to the local
participants' ports, no multicast) through ``FASTDDS_DEFAULT_PROFILES_FILE``.  With that profile the range is
given to Fast DDS as ``SYSTEM_DEFAULT`` (rmw's own LOCALHOST set-up is what opens the other sockets); processes
started without the profile (RViz, a user's rclpy node) still meet the nodes, by the same unicast ports.

A user who wants a network chooses it (README "DDS on loopback"): their own ``FASTDDS_DEFAULT_PROFILES_FILE``,
or ``ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET`` (or ``OFF``/``SYSTEM_DEFAULT``) is left as it is and no profile is
applied.
"""
from __future__ import annotations

import os

#: The discovery range variable (Kilted ignores ROS_LOCALHOST_ONLY) and the choice this project makes when unset.
DISCOVERY_VARIABLE = "ROS_AUTOMATIC_DISCOVERY_RANGE"
DISCOVERY_DEFAULT = "LOCALHOST"
#: Fast DDS's variable naming a participant profile file.
PROFILE_VARIABLE = "FASTDDS_DEFAULT_PROFILES_FILE"
#: rmw_fastrtps loads XML QoS for publishers and subscriptions only when told; the participant profile needs none.
LOOPBACK_RANGE = "SYSTEM_DEFAULT"


def loopback_profile() -> str:
    """Path of the shipped loopback-only Fast DDS profile."""
    # Imported here: the nodes call apply_defaults before numpy is imported.
    from ..core.config_io import config_dir
    return str(config_dir() / "dds" / "fastdds_loopback.xml")


def discovery_settings(env) -> dict:
    """The variables to set in ``env`` (a mapping) so that the nodes listen on loopback unless the user chose
    otherwise (see the module docstring); {} when the user's choice stands."""
    wanted = env.get(DISCOVERY_VARIABLE) or DISCOVERY_DEFAULT
    if env.get(PROFILE_VARIABLE) or wanted != DISCOVERY_DEFAULT:
        return {} if env.get(DISCOVERY_VARIABLE) else {DISCOVERY_VARIABLE: wanted}
    return {PROFILE_VARIABLE: loopback_profile(), DISCOVERY_VARIABLE: LOOPBACK_RANGE}


def describe(env) -> str:
    """One line saying how the nodes started with ``env`` discover each other and where they listen."""
    if env.get(PROFILE_VARIABLE) == loopback_profile():
        return "discovery and sockets on loopback (config/dds/fastdds_loopback.xml)"
    return (f"discovery {env.get(DISCOVERY_VARIABLE, 'SUBNET')}"
            + (f", Fast DDS profile {env[PROFILE_VARIABLE]}" if env.get(PROFILE_VARIABLE) else ""))


def ros_environment(base=None, domain_id=None) -> dict:
    """A copy of ``base`` (default ``os.environ``) with loopback-only DDS unless the user chose otherwise.

    ``domain_id`` (int) sets ROS_DOMAIN_ID; tests give every test its own.
    """
    env = dict(os.environ if base is None else base)
    env.update(discovery_settings(env))
    if domain_id is not None:
        env["ROS_DOMAIN_ID"] = str(int(domain_id))
    # Python children print their logs as they happen.
    env.setdefault("PYTHONUNBUFFERED", "1")
    return env


def restore_interrupt() -> None:
    """Take SIGINT back if this process inherited it ignored (a background job of a script): the
    launcher and the tests stop nodes with SIGINT, and rclpy turns it into a clean shutdown."""
    import signal
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)


def apply_defaults() -> None:
    """Loopback-only DDS in this process's environment unless the user chose otherwise (before rclpy.init)."""
    os.environ.update(discovery_settings(os.environ))

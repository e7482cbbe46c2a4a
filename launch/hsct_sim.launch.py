"""ROS 2 launch file (full ROS 2 installations): ros2 launch hsct_sim hsct_sim.launch.py [config:=FILE]
[discovery:=LOCALHOST|SUBNET|OFF|SYSTEM_DEFAULT] [fastdds_profile:=FILE]

Starts the nodes that have a section in the launch configuration (a ROS 2 parameter file, default: the
yaw-doublet check case, share/hsct_sim/config/ros/yaw_doublet.yaml), in namespace /hsct, like
``hsct-sim launch`` does where ``ros2 launch`` is not available, and gives the same results: the recorder
writes them when the controller reports the run complete, the controller exits once they are written, and
the launch then shuts down (its OnProcessExit handler).  DDS: the ``discovery`` and ``fastdds_profile``
arguments (defaults: the environment's); with LOCALHOST and no profile every node listens on loopback only
(hsct_sim.ros.environment: the shipped Fast DDS profile).
"""
import os

import yaml
from ament_index_python.packages import get_package_share_directory
from launch.actions import (
    DeclareLaunchArgument,
    EmitEvent,
    LogInfo,
    OpaqueFunction,
    RegisterEventHandler,
    SetEnvironmentVariable,
)
from launch.event_handlers import OnProcessExit
from launch.events import Shutdown
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

from hsct_sim.ros.environment import DISCOVERY_DEFAULT, DISCOVERY_VARIABLE, PROFILE_VARIABLE, describe, discovery_settings
from launch import LaunchDescription

NODES = ("dynamics", "recorder", "controller")


def _environment(context):
    chosen = {DISCOVERY_VARIABLE: LaunchConfiguration("discovery").perform(context),
              PROFILE_VARIABLE: LaunchConfiguration("fastdds_profile").perform(context)}
    env = {k: v for k, v in chosen.items() if v}
    env.update(discovery_settings(env))
    return [SetEnvironmentVariable(k, v) for k, v in env.items()] + [LogInfo(msg=f"hsct_sim: {describe(env)}")]


def _nodes(context):
    path = LaunchConfiguration("config").perform(context)
    with open(path) as f:
        sections = {str(k).strip("/").split("/")[-1] for k in (yaml.safe_load(f) or {})}
    nodes = {name: Node(package="hsct_sim", executable=f"{name}_node", name=name, namespace="hsct",
                        parameters=[path], output="screen", emulate_tty=True)
             for name in NODES if name in sections}
    actions = list(nodes.values())
    if "controller" in nodes:
        # The run is complete when the controller exits (after the recorder wrote the results): end the launch.
        actions.append(RegisterEventHandler(OnProcessExit(
            target_action=nodes["controller"],
            on_exit=[EmitEvent(event=Shutdown(reason="hsct_sim: the controller finished the run"))])))
    return actions


def generate_launch_description():
    default = os.path.join(get_package_share_directory("hsct_sim"), "config", "ros", "yaw_doublet.yaml")
    return LaunchDescription([
        DeclareLaunchArgument("config", default_value=default,
                              description="launch configuration: a ROS 2 parameter file with a section per node"),
        DeclareLaunchArgument("discovery", default_value=os.environ.get(DISCOVERY_VARIABLE) or DISCOVERY_DEFAULT,
                              choices=["LOCALHOST", "SUBNET", "OFF", "SYSTEM_DEFAULT"],
                              description="ROS_AUTOMATIC_DISCOVERY_RANGE of the nodes; LOCALHOST (without a "
                                          "fastdds_profile): every socket on 127.0.0.1 (the shipped profile)"),
        DeclareLaunchArgument("fastdds_profile", default_value=os.environ.get(PROFILE_VARIABLE, ""),
                              description="a Fast DDS XML profile of your own (FASTDDS_DEFAULT_PROFILES_FILE)"),
        OpaqueFunction(function=_environment),
        OpaqueFunction(function=_nodes),
    ])

<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hsct_sim</name>
  <version>0.1.0</version>
  <description>Flight simulator of the Boeing Reference H High Speed Civil Transport: nonlinear 6-DoF core, trim and linear models, ROS 2 nodes.</description>
  <maintainer email="founders@hsct-sim.invalid">hsct_sim founders</maintainer>
  <license>Apache-2.0</license>

  <!-- Every key below resolves in rosdistro (checked offline: tests/test_packaging.py against the snapshot in
       tests/data/rosdistro/).  Python requirements of setup.py without a rosdep key are pip-only (README,
       "rosdep"): rerun-sdk==0.41.* (required), and the optional extras foxglove (foxglove-sdk) and campaign
       (ray, pyarrow, control); optional ones are not dependencies here, as they are extras in setup.py. -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-numba</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- pip: mcap-ros2-support, and mcap with it -->
  <exec_depend>mcap-ros2-support</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>rmw_fastrtps_cpp</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>hsct_msgs</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-pytest-xdist</test_depend>
  <test_depend>python3-rosbags-pip</test_depend>
  <test_depend>python3-websockets</test_depend>
  <test_depend>python3-psutil</test_depend>
  <test_depend>python3-pymap3d</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>

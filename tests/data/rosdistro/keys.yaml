# The part of the rosdistro database tests/test_packaging.py checks the package.xml files against: the entry of
# every key package.xml and hsct_msgs_py/package.xml name, from three files of github.com/ros/rosdistro at
# commit 8468e88ccd (2026-08-22), BSD 3-Clause (LICENSE beside this file), taken from the project's shared
# rosdistro snapshot:
#   python.yaml, base.yaml -- rosdep/python.yaml, rosdep/base.yaml: each key's install rules, unchanged;
#   kilted-distribution.yaml -- kilted/distribution.yaml: each ROS package's release repository and version.
# A key added to a package.xml fails that test until its entry is copied here from rosdistro; the test
# compares every entry here with a full snapshot when HSCT_ROSDISTRO names one.
base.yaml: {}
kilted-distribution.yaml:
  ament_cmake:
    release_version: 2.7.5-1
    repository: ament_cmake
  ament_index_python:
    release_version: 1.11.4-1
    repository: ament_index
  builtin_interfaces:
    release_version: 2.3.2-1
    repository: rcl_interfaces
  geometry_msgs:
    release_version: 5.5.3-1
    repository: common_interfaces
  launch:
    release_version: 3.8.8-1
    repository: launch
  launch_ros:
    release_version: 0.28.6-1
    repository: launch_ros
  nav_msgs:
    release_version: 5.5.3-1
    repository: common_interfaces
  rcl_interfaces:
    release_version: 2.3.2-1
    repository: rcl_interfaces
  rclpy:
    release_version: 9.1.6-1
    repository: rclpy
  rmw_fastrtps_cpp:
    release_version: 9.3.5-1
    repository: rmw_fastrtps
  rosgraph_msgs:
    release_version: 2.3.2-1
    repository: rcl_interfaces
  rosidl_default_generators:
    release_version: 1.7.2-1
    repository: rosidl_defaults
  rosidl_default_runtime:
    release_version: 1.7.2-1
    repository: rosidl_defaults
  sensor_msgs:
    release_version: 5.5.3-1
    repository: common_interfaces
  std_msgs:
    release_version: 5.5.3-1
    repository: common_interfaces
  std_srvs:
    release_version: 5.5.3-1
    repository: common_interfaces
  tf2_msgs:
    release_version: 0.41.9-1
    repository: geometry2
python.yaml:
  mcap-ros2-support:
    debian:
      pip:
        packages:
        - mcap-ros2-support
    fedora:
      pip:
        packages:
        - mcap-ros2-support
    gentoo:
      pip:
        packages:
        - mcap-ros2-support
    nixos:
      pip:
        packages:
        - mcap-ros2-support
    osx:
      pip:
        packages:
        - mcap-ros2-support
    ubuntu:
      pip:
        packages:
        - mcap-ros2-support
  python3-matplotlib:
    alpine:
    - py3-matplotlib
    arch:
    - python-matplotlib
    debian:
    - python3-matplotlib
    fedora:
    - python3-matplotlib
    freebsd:
    - math/py-matplotlib
    gentoo:
    - dev-python/matplotlib
    nixos:
    - python3Packages.matplotlib
    openembedded:
    - python3-matplotlib@meta-python
    opensuse:
    - python3-matplotlib
    osx:
      pip:
        depends:
        - pkg-config
        - freetype
        - libpng12-dev
        packages:
        - matplotlib
    rhel:
      '*':
      - python%{python3_pkgversion}-matplotlib
      '7': null
    slackware:
    - python3-matplotlib
    ubuntu:
    - python3-matplotlib
  python3-numba:
    debian:
    - python3-numba
    ubuntu:
    - python3-numba
  python3-numpy:
    alpine:
    - py3-numpy
    arch:
    - python-numpy
    debian:
    - python3-numpy
    fedora:
    - python3-numpy
    freebsd:
    - math/py-numpy
    gentoo:
    - dev-python/numpy
    nixos:
    - python3Packages.numpy
    openembedded:
    - python3-numpy@openembedded-core
    opensuse:
    - python3-numpy
    rhel:
    - python%{python3_pkgversion}-numpy
    ubuntu:
    - python3-numpy
  python3-psutil:
    alpine:
    - py3-psutil
    arch:
    - python-psutil
    debian:
    - python3-psutil
    fedora:
    - python3-psutil
    freebsd:
    - sysutils/py-psutil
    gentoo:
    - dev-python/psutil
    macports:
    - py36-psutil
    nixos:
    - python3Packages.psutil
    openembedded:
    - python3-psutil@openembedded-core
    opensuse:
    - python3-psutil
    osx:
      pip:
        packages:
        - psutil
    rhel:
    - python%{python3_pkgversion}-psutil
    slackware:
    - psutil
    ubuntu:
    - python3-psutil
  python3-pymap3d:
    debian:
      '*':
      - python3-pymap3d
      buster: null
      stretch: null
    gentoo:
    - sci-geosciences/pymap3d
    openembedded:
    - python3-pymap3d@meta-ros2
    ubuntu:
      '*':
      - python3-pymap3d
      bionic: null
      focal: null
  python3-pytest:
    alpine:
    - py3-pytest
    arch:
    - python-pytest
    debian:
    - python3-pytest
    fedora:
    - python3-pytest
    freebsd:
    - devel/py-pytest
    gentoo:
    - dev-python/pytest
    nixos:
    - python3Packages.pytest
    openembedded:
    - python3-pytest@openembedded-core
    opensuse:
    - python3-pytest
    osx:
      pip:
        packages:
        - pytest
    rhel:
    - python%{python3_pkgversion}-pytest
    ubuntu:
    - python3-pytest
  python3-pytest-xdist:
    arch:
    - python-pytest-xdist
    debian:
    - python3-pytest-xdist
    fedora:
    - python3-pytest-xdist
    gentoo:
    - dev-python/pytest-xdist
    nixos:
    - python3Packages.pytest-xdist
    opensuse:
    - python3-pytest-xdist
    rhel:
      '*':
      - python3-pytest-xdist
      '7':
      - python%{python3_pkgversion}-pytest-xdist
    ubuntu:
    - python3-pytest-xdist
  python3-rosbags-pip:
    debian:
      pip:
        packages:
        - rosbags
    osx:
      pip:
        packages:
        - rosbags
    ubuntu:
      pip:
        packages:
        - rosbags
  python3-scipy:
    arch:
    - python-scipy
    debian:
    - python3-scipy
    fedora:
    - python3-scipy
    freebsd:
    - py37-scipy
    gentoo:
    - sci-libs/scipy
    macports:
    - py37-scipy
    nixos:
    - python3Packages.scipy
    openembedded:
    - python3-scipy@meta-scipy
    opensuse:
    - python3-scipy
    osx:
      pip:
        depends:
        - gfortran
        packages:
        - scipy
    rhel:
    - python%{python3_pkgversion}-scipy
    ubuntu:
    - python3-scipy
  python3-websockets:
    arch:
    - python-websockets
    debian:
    - python3-websockets
    fedora:
    - python3-websockets
    gentoo:
    - dev-python/websockets
    nixos:
    - python3Packages.websockets
    openembedded:
    - python3-websockets@openembedded-core
    rhel:
    - python3-websockets
    ubuntu:
    - python3-websockets
  python3-yaml:
    alpine:
    - py3-yaml
    arch:
    - python-yaml
    debian:
    - python3-yaml
    fedora:
    - python3-PyYAML
    freebsd:
    - devel/py-pyyaml
    gentoo:
    - dev-python/pyyaml
    nixos:
    - python3Packages.pyyaml
    openembedded:
    - python3-pyyaml@openembedded-core
    opensuse:
    - python3-PyYAML
    osx:
      pip:
        packages:
        - pyyaml
    rhel:
    - python%{python3_pkgversion}-yaml
    ubuntu:
    - python3-yaml

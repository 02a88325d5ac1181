<?xml version="1.0"?>
<package format="3">
  <name>roam</name>
  <version>0.1.0</version>
  <description>
    ROAM: distributed multi-robot active semantic octree mapping. Semantic OcTree
    mapping, semantic Shannon mutual information exploration, SE(3) viewpoint
    optimisation and distributed Riemannian consensus for teams of ground robots.
  </description>
  <maintainer email="roam-dev@example.org">ROAM developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>pkg-config</buildtool_depend>

  <depend>diagnostic_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>message_filters</depend>
  <depend>nav_msgs</depend>
  <depend>nodelet</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>liboctomap-dev</depend>
  <depend>zstd</depend>
  <depend>eigen</depend>
  <depend>bzip2</depend>
  <depend>apriltag</depend>
  <depend>opencv</depend>
  <depend>yaml-cpp</depend>
  <!-- scripts/report.py -->
  <exec_depend>python3-matplotlib</exec_depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <!-- test/: the bag generator and the mapping rostest -->
  <build_depend>rosbag</build_depend>
  <build_depend>tf2_msgs</build_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>

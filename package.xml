<?xml version="1.0"?>
<package format="2">
  <name>flyaware</name>
  <version>0.1.0</version>
  <description>
    FlyAware: inertia-aware aerial manipulation. Vision-based pre-sensing of an object's mass
    and inertia, post-grasp adaptation, and inertia-aware gain scheduling of the rate loop,
    with a MuJoCo 2.2 simulator of the quadrotor, the delta arm and the RGB-D camera.
  </description>
  <maintainer email="dev@flyaware.invalid">FlyAware developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rosbag</exec_depend>  <!-- rosbag record: the experiments' bag option -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>

  <test_depend>rostest</test_depend>
  <test_depend>topic_tools</test_depend>
  <test_depend>urdf</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>

cmake_minimum_required(VERSION 3.16)
project(flyaware CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS
  roscpp std_msgs geometry_msgs sensor_msgs nav_msgs rosgraph_msgs tf2_ros urdf visualization_msgs message_generation
  nodelet pluginlib)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(benchmark QUIET)
find_package(mujoco REQUIRED)
# PCL without its CMake config: that config drags in VTK (and VTK's MPI targets, which fail to
# resolve in a CXX-only project); we need a few PCL libraries and no VTK, so find them directly.
find_path(PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.13 pcl-1.12 pcl-1.11 REQUIRED)
set(PCL_LIBRARIES)
foreach(c common io search kdtree octree sample_consensus segmentation)
  find_library(PCL_${c}_LIBRARY pcl_${c} REQUIRED)
  list(APPEND PCL_LIBRARIES ${PCL_${c}_LIBRARY})
endforeach()
find_path(FLANN_INCLUDE_DIR flann/flann.hpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(CURL REQUIRED)
find_package(Threads REQUIRED)

add_message_files(DIRECTORY msg)
add_service_files(DIRECTORY srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES flyaware_core flyaware_config flyaware_perception flyaware_ros flyaware_perception_ros
  CATKIN_DEPENDS roscpp std_msgs geometry_msgs sensor_msgs nav_msgs rosgraph_msgs tf2_ros visualization_msgs
    message_runtime
  DEPENDS EIGEN3)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})

# --- Core: ROS-free, Eigen only -------------------------------------------------------------
add_library(flyaware_core
  src/core/delta_kinematics.cpp
  src/core/inertia_model.cpp
  src/core/platform_params.cpp
  src/core/rate_controller.cpp
  src/core/attitude_controller.cpp
  src/core/position_controller.cpp
  src/core/mixer.cpp
  src/core/rate_augmentation.cpp
  src/core/robustness.cpp
  src/core/rate_loop.cpp
  src/core/post_grasp.cpp
  src/core/post_grasp_estimator.cpp
  src/core/grasp_mission.cpp
  src/core/hover_thrust_estimator.cpp
  src/core/sensor_failsafe.cpp
  src/core/latency_estimator.cpp
  src/core/low_pass_2p.cpp
  src/core/speed_governor.cpp
  src/core/thrust_loss.cpp)
target_link_libraries(flyaware_core PUBLIC Eigen3::Eigen)

# --- Config loaders: ROS-free, yaml-cpp kept out of public headers ---------------------------
add_library(flyaware_config
  src/config/yaml_fields.cpp
  src/config/platform_yaml.cpp
  src/config/control_yaml.cpp)
target_compile_definitions(flyaware_config PRIVATE FLYAWARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(flyaware_config PUBLIC flyaware_core PRIVATE yaml-cpp)

# --- Pre-sensing: PCL, OpenCV and libcurl stay inside src/perception (public headers are Eigen) --
add_library(flyaware_perception src/perception/http_post.cpp src/perception/mask_client.cpp
  src/perception/point_cloud.cpp
  src/perception/segmentation.cpp
  src/perception/box_fit.cpp
  src/perception/prompt_grounding.cpp
  src/perception/physical_prior.cpp
  src/perception/knowledge_base.cpp
  src/perception/description.cpp
  src/perception/presense.cpp
  src/perception/cloud_io.cpp)
target_include_directories(flyaware_perception PRIVATE src/config)
target_include_directories(flyaware_perception SYSTEM PRIVATE ${PCL_INCLUDE_DIR} ${FLANN_INCLUDE_DIR}
  ${OpenCV_INCLUDE_DIRS})
target_link_libraries(flyaware_perception PUBLIC flyaware_config
  PRIVATE ${PCL_LIBRARIES} ${OpenCV_LIBS} CURL::libcurl nlohmann_json::nlohmann_json yaml-cpp
  Threads::Threads)

# --- Simulator core: ROS-free MuJoCo 2.2 (headless EGL rendering, OSMesa fallback) --------------
add_library(flyaware_sim
  sim/src/simulator.cpp
  sim/src/offscreen_renderer.cpp
  sim/src/sim_config_yaml.cpp
  sim/src/hover_controller.cpp
  sim/src/inprocess_flight.cpp
  sim/src/presense_views.cpp
  sim/src/clutter_views.cpp
  sim/src/render_worker.cpp
  sim/src/faults.cpp
  sim/src/fidelity.cpp)
target_include_directories(flyaware_sim PUBLIC sim/include PRIVATE src/config)
target_compile_definitions(flyaware_sim PRIVATE FLYAWARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# No GL library is linked: the renderer opens EGL (or, failing that, OSMesa) at run time and
# makes exactly that one visible to MuJoCo's GL loader.
target_link_libraries(flyaware_sim PUBLIC flyaware_config flyaware_perception PRIVATE mujoco::mujoco yaml-cpp ${CMAKE_DL_LIBS})

# --- ROS glue shared by the nodes -------------------------------------------------------------
add_library(flyaware_ros src/ros/params_ros.cpp src/ros/tf_wait.cpp src/ros/message_conversions.cpp)
target_link_libraries(flyaware_ros PUBLIC flyaware_config ${catkin_LIBRARIES})
add_dependencies(flyaware_ros ${PROJECT_NAME}_generate_messages_cpp)

# --- Simulator nodes -------------------------------------------------------------------------------
add_library(flyaware_sim_ros sim/src/ros/sim_ros.cpp)
target_link_libraries(flyaware_sim_ros PUBLIC flyaware_sim flyaware_ros ${catkin_LIBRARIES})
add_dependencies(flyaware_sim_ros ${PROJECT_NAME}_generate_messages_cpp)
add_executable(mujoco_sim sim/src/nodes/mujoco_sim_node.cpp)
target_link_libraries(mujoco_sim flyaware_sim_ros ${catkin_LIBRARIES})
add_executable(flyaware_sysid sim/tools/sysid_main.cpp)
target_link_libraries(flyaware_sysid flyaware_sim)
add_executable(flyaware_presense_eval sim/tools/presense_eval_main.cpp)
target_link_libraries(flyaware_presense_eval flyaware_sim flyaware_perception nlohmann_json::nlohmann_json)
add_executable(px4_sitl sim/src/nodes/px4_sitl_node.cpp)
target_link_libraries(px4_sitl flyaware_ros flyaware_mavlink ${catkin_LIBRARIES})
add_dependencies(px4_sitl ${PROJECT_NAME}_generate_messages_cpp)
add_executable(sim_hover_harness sim/src/nodes/sim_hover_harness_node.cpp)
target_link_libraries(sim_hover_harness flyaware_sim flyaware_ros ${catkin_LIBRARIES})

# --- Onboard nodes -------------------------------------------------------------------------------------
foreach(node rate_controller flight_controller delta_arm inertia_aggregator mission)
  add_executable(${node} src/nodes/${node}_node.cpp)
  target_link_libraries(${node} flyaware_ros ${catkin_LIBRARIES})
endforeach()

# --- Pre-sensing nodes (paper Sec. III-A) ----------------------------------------------------------
add_library(flyaware_perception_ros src/ros/perception_conversions.cpp src/ros/rgbd_frames.cpp
  src/ros/presensing_ros.cpp)
target_link_libraries(flyaware_perception_ros PUBLIC flyaware_perception flyaware_ros ${catkin_LIBRARIES})
add_dependencies(flyaware_perception_ros ${PROJECT_NAME}_generate_messages_cpp)
foreach(node presensing physical_prior_server)
  add_executable(${node} src/nodes/${node}_node.cpp)
  target_link_libraries(${node} flyaware_perception_ros ${catkin_LIBRARIES})
  target_compile_definitions(${node} PRIVATE FLYAWARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${node} ${PROJECT_NAME}_generate_messages_cpp)
endforeach()

# --- The onboard nodes as nodelets (nodelet_plugins.xml): the same sources, FLYAWARE_NODELET ----
add_library(flyaware_nodelets
  src/nodes/flight_controller_node.cpp src/nodes/rate_controller_node.cpp src/nodes/delta_arm_node.cpp
  src/nodes/inertia_aggregator_node.cpp src/nodes/mission_node.cpp src/nodes/presensing_node.cpp
  src/nodes/physical_prior_server_node.cpp bench/loop_latency_node.cpp)
target_compile_definitions(flyaware_nodelets PRIVATE FLYAWARE_NODELET
  FLYAWARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(flyaware_nodelets flyaware_perception_ros ${catkin_LIBRARIES})
add_dependencies(flyaware_nodelets ${PROJECT_NAME}_generate_messages_cpp)

add_library(flyaware_px4_ros src/ros/px4_ros.cpp)
target_link_libraries(flyaware_px4_ros PUBLIC flyaware_ros flyaware_mavlink ${catkin_LIBRARIES})
add_dependencies(flyaware_px4_ros ${PROJECT_NAME}_generate_messages_cpp)
add_executable(px4_bridge src/nodes/px4_bridge_node.cpp)
target_link_libraries(px4_bridge flyaware_px4_ros ${catkin_LIBRARIES})
add_dependencies(px4_bridge ${PROJECT_NAME}_generate_messages_cpp)

add_executable(loop_latency bench/loop_latency_node.cpp)
target_link_libraries(loop_latency flyaware_ros ${catkin_LIBRARIES})
add_dependencies(loop_latency ${PROJECT_NAME}_generate_messages_cpp)

# --- The `flyaware` command-line tool (no ROS master) -------------------------------------------
# MAVLink 2 codec (ROS-free) and its stdin/stdout tool for cross-checks (test/mavlink).
add_library(flyaware_mavlink src/mavlink/mavlink.cpp src/mavlink/px4_link.cpp src/mavlink/px4_vehicle.cpp
  src/mavlink/transport.cpp src/mavlink/offboard_rates.cpp)
target_link_libraries(flyaware_mavlink PUBLIC flyaware_core Eigen3::Eigen)
add_executable(flyaware_mavlink_tool src/tools/mavlink_tool.cpp)
set_target_properties(flyaware_mavlink_tool PROPERTIES OUTPUT_NAME flyaware_mavlink)
target_link_libraries(flyaware_mavlink_tool flyaware_mavlink nlohmann_json::nlohmann_json)
add_executable(flyaware_cli src/tools/flyaware_cli.cpp src/tools/cli_args.cpp src/tools/presense_cmd.cpp)
target_compile_definitions(flyaware_cli PRIVATE FLYAWARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(flyaware_cli flyaware_perception flyaware_config nlohmann_json::nlohmann_json)

# Real sensor clouds (../shared/data, see its README): PCL's own test scans.
if(NOT FLYAWARE_SHARED_DATA_DIR)
  foreach(dir "${PROJECT_SOURCE_DIR}/../shared/data" "/work/shared/data")
    if(EXISTS "${dir}/pcl/table_scene_mug_stereo_textured.pcd" AND NOT FLYAWARE_SHARED_DATA_DIR)
      get_filename_component(FLYAWARE_SHARED_DATA_DIR "${dir}" ABSOLUTE)
    endif()
  endforeach()
endif()
if(NOT FLYAWARE_SHARED_DATA_DIR)
  message(WARNING "FLYAWARE_SHARED_DATA_DIR not found: the real-cloud tests will fail")
  set(FLYAWARE_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")
endif()

# --- Benchmarks (make bench) --------------------------------------------------------------------
if(benchmark_FOUND)
  add_executable(flyaware_core_bench bench/core_bench.cpp)
  target_link_libraries(flyaware_core_bench flyaware_core benchmark::benchmark)
  add_executable(flyaware_perception_bench bench/perception_bench.cpp)
  target_link_libraries(flyaware_perception_bench flyaware_sim flyaware_perception benchmark::benchmark
    nlohmann_json::nlohmann_json)
  target_compile_definitions(flyaware_perception_bench PRIVATE FLYAWARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLYAWARE_SHARED_DATA_DIR="${FLYAWARE_SHARED_DATA_DIR}")
endif()
add_executable(flyaware_sim_bench bench/sim_bench.cpp)
target_link_libraries(flyaware_sim_bench flyaware_sim)

# --- Tests ---------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  foreach(name delta_kinematics inertia_model platform_params platform_yaml rate_controller
      attitude_controller position_controller mixer rate_augmentation robustness
      external_force_observer grasp_detector mass_observer thrust_calibrator control_yaml
      hover_thrust_estimator post_grasp_estimator
      grasp_mission onboard_yaml rate_loop sensor_failsafe latency_estimator low_pass_2p speed_governor
      thrust_loss
      deadline_call parallel_for)
    catkin_add_gtest(test_${name} test/core/test_${name}.cpp)
    target_link_libraries(test_${name} flyaware_config gtest_main)
    target_compile_definitions(test_${name} PRIVATE
      FLYAWARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
  target_link_libraries(test_onboard_yaml yaml-cpp)
  foreach(name segmentation instance_segmentation real_frames prompt_grounding physical_prior
      knowledge_base mask_client point_cloud box_fit detection cloud_io)
    catkin_add_gtest(test_${name} test/perception/test_${name}.cpp)
    target_link_libraries(test_${name} flyaware_perception nlohmann_json::nlohmann_json gtest_main)
    target_compile_definitions(test_${name} PRIVATE FLYAWARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      FLYAWARE_SHARED_DATA_DIR="${FLYAWARE_SHARED_DATA_DIR}")
  endforeach()
  target_link_libraries(test_physical_prior Threads::Threads)
  target_link_libraries(test_knowledge_base yaml-cpp)
  target_link_libraries(test_mask_client Threads::Threads)
  target_include_directories(test_cloud_io SYSTEM PRIVATE ${PCL_INCLUDE_DIR} ${FLANN_INCLUDE_DIR})
  target_link_libraries(test_cloud_io ${PCL_LIBRARIES})
  catkin_add_gtest(test_presense_render sim/test/test_presense_render.cpp)
  target_link_libraries(test_presense_render flyaware_sim flyaware_perception gtest_main)
  target_compile_definitions(test_presense_render PRIVATE FLYAWARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catkin_add_gtest(test_simulator sim/test/test_simulator.cpp)
  target_link_libraries(test_simulator flyaware_sim yaml-cpp gtest_main)
  target_compile_definitions(test_simulator PRIVATE FLYAWARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catkin_add_gtest(test_faults sim/test/test_faults.cpp)
  target_link_libraries(test_faults flyaware_sim gtest_main)
  catkin_add_gtest(test_fidelity sim/test/test_fidelity.cpp)
  target_link_libraries(test_fidelity flyaware_sim gtest_main)
  catkin_add_gtest(test_closed_loop sim/test/test_closed_loop.cpp)
  target_link_libraries(test_closed_loop flyaware_sim gtest_main)
  target_compile_definitions(test_closed_loop PRIVATE FLYAWARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catkin_add_gtest(test_urdf sim/test/test_urdf.cpp)
  target_link_libraries(test_urdf flyaware_sim ${catkin_LIBRARIES} gtest_main)
  target_compile_definitions(test_urdf PRIVATE FLYAWARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catkin_add_gtest(test_tf_wait test/ros/test_tf_wait.cpp)
  target_link_libraries(test_tf_wait flyaware_ros ${catkin_LIBRARIES} gtest_main)
  catkin_add_gtest(test_stamped_queue test/ros/test_stamped_queue.cpp)
  target_link_libraries(test_stamped_queue ${catkin_LIBRARIES} gtest_main)
  catkin_add_gtest(test_log_throttle test/ros/test_log_throttle.cpp)
  target_link_libraries(test_log_throttle ${catkin_LIBRARIES} gtest_main)
  add_rostest_gtest(test_platform_ros test/ros/platform_ros.test test/ros/test_platform_ros.cpp)
  target_link_libraries(test_platform_ros flyaware_ros)
  add_rostest_gtest(test_sim_node test/ros/sim_node.test test/ros/test_sim_node.cpp)
  target_link_libraries(test_sim_node ${catkin_LIBRARIES})
  add_dependencies(test_sim_node ${PROJECT_NAME}_generate_messages_cpp mujoco_sim sim_hover_harness)
  add_rostest_gtest(test_flight test/ros/flight.test test/ros/test_flight.cpp)
  target_link_libraries(test_flight Eigen3::Eigen ${catkin_LIBRARIES})
  add_dependencies(test_flight ${PROJECT_NAME}_generate_messages_cpp mujoco_sim rate_controller flight_controller delta_arm)
  add_rostest_gtest(test_adaptation test/ros/adaptation.test test/ros/test_adaptation.cpp)
  target_link_libraries(test_adaptation ${catkin_LIBRARIES})
  add_dependencies(test_adaptation ${PROJECT_NAME}_generate_messages_cpp mujoco_sim rate_controller flight_controller
    delta_arm inertia_aggregator)
  add_rostest_gtest(test_sim_lockstep test/ros/sim_lockstep.test test/ros/test_sim_lockstep.cpp)
  target_link_libraries(test_sim_lockstep ${catkin_LIBRARIES})
  add_dependencies(test_sim_lockstep ${PROJECT_NAME}_generate_messages_cpp mujoco_sim)
  add_rostest_gtest(test_presensing test/ros/presensing.test test/ros/test_presensing.cpp)
  target_link_libraries(test_presensing ${catkin_LIBRARIES})
  add_dependencies(test_presensing ${PROJECT_NAME}_generate_messages_cpp mujoco_sim rate_controller
    flight_controller delta_arm inertia_aggregator presensing physical_prior_server)
  add_rostest_gtest(test_mission test/ros/mission.test test/ros/test_mission.cpp)
  target_link_libraries(test_mission ${catkin_LIBRARIES})
  add_dependencies(test_mission ${PROJECT_NAME}_generate_messages_cpp mujoco_sim rate_controller
    flight_controller delta_arm inertia_aggregator presensing physical_prior_server mission)
  add_rostest_gtest(test_mission_tracking test/ros/mission_tracking.test
    test/ros/test_mission_tracking.cpp)
  target_link_libraries(test_mission_tracking ${catkin_LIBRARIES} Eigen3::Eigen)
  add_dependencies(test_mission_tracking ${PROJECT_NAME}_generate_messages_cpp mujoco_sim
    rate_controller flight_controller delta_arm inertia_aggregator presensing
    physical_prior_server mission)
  catkin_add_nosetests(test/cli/test_cli.py DEPENDENCIES flyaware_cli flyaware_presense_eval)
  catkin_add_nosetests(test/cli/test_render_fallback.py DEPENDENCIES test_simulator)
  catkin_add_nosetests(test/ros/test_api_key.py DEPENDENCIES physical_prior_server)
  catkin_add_nosetests(test/ros/test_tls.py DEPENDENCIES physical_prior_server)
  catkin_add_nosetests(test/ros/test_bad_config.py DEPENDENCIES inertia_aggregator mission
    rate_controller flight_controller delta_arm physical_prior_server presensing px4_bridge)
  catkin_add_gtest(test_message_conversions test/ros/test_message_conversions.cpp)
  target_link_libraries(test_message_conversions flyaware_ros gtest_main)
  catkin_add_gtest(test_px4_ros test/ros/test_px4_ros.cpp)
  target_link_libraries(test_px4_ros flyaware_px4_ros gtest_main)
  catkin_add_gtest(test_mavlink test/mavlink/test_mavlink.cpp)
  target_link_libraries(test_mavlink flyaware_mavlink gtest_main)
  add_rostest(test/mavlink/px4_bridge.test DEPENDENCIES px4_bridge)
  target_link_libraries(test_onboard_yaml flyaware_mavlink)
  catkin_add_gtest(test_px4_link test/mavlink/test_px4_link.cpp)
  target_link_libraries(test_px4_link flyaware_mavlink gtest_main)
  catkin_add_nosetests(test/mavlink/test_node_mavlink.py DEPENDENCIES flyaware_mavlink_tool)
  catkin_add_nosetests(test/rviz/test_rviz_screenshot.py)
  catkin_add_nosetests(test/rviz/test_rviz_mission.py DEPENDENCIES mujoco_sim rate_controller
    flight_controller delta_arm inertia_aggregator presensing physical_prior_server mission)
  catkin_add_nosetests(test/experiments/test_sweep.py DEPENDENCIES mujoco_sim rate_controller
    flight_controller delta_arm inertia_aggregator presensing physical_prior_server mission)
  catkin_add_nosetests(test/experiments/test_results_scripts.py)
  catkin_add_nosetests(test/experiments/test_inertia_error_split.py)
  catkin_add_nosetests(test/experiments/test_repeatable.py DEPENDENCIES mujoco_sim rate_controller
    flight_controller delta_arm inertia_aggregator presensing physical_prior_server mission)
  catkin_add_nosetests(test/experiments/test_soak.py DEPENDENCIES mujoco_sim rate_controller
    flight_controller delta_arm inertia_aggregator presensing physical_prior_server mission)
  catkin_add_nosetests(test/experiments/test_faults.py DEPENDENCIES mujoco_sim rate_controller
    flight_controller delta_arm inertia_aggregator presensing physical_prior_server mission)
  catkin_add_nosetests(test/experiments/test_px4_path.py DEPENDENCIES mujoco_sim rate_controller
    flight_controller delta_arm inertia_aggregator presensing physical_prior_server mission px4_bridge
    px4_sitl)
  catkin_add_nosetests(test/experiments/test_release.py DEPENDENCIES mujoco_sim rate_controller
    flight_controller delta_arm inertia_aggregator presensing physical_prior_server mission)
endif()

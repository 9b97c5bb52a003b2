# libFuzzer harnesses of every parser of outside input (`make fuzz`, scripts/fuzz.sh). A CMake
# project of its own, built with Debian's clang: the parsers' sources are compiled here with
# -fsanitize=fuzzer-no-link (coverage) and ASan + UBSan, the harnesses linked with libFuzzer.
cmake_minimum_required(VERSION 3.16)
project(flyaware_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(CURL REQUIRED)
find_package(Threads REQUIRED)
find_path(PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.13 pcl-1.12 pcl-1.11 REQUIRED)
find_path(FLANN_INCLUDE_DIR flann/flann.hpp REQUIRED)
set(PCL_LIBRARIES)
foreach(c common io search kdtree octree sample_consensus segmentation)
  find_library(PCL_${c}_LIBRARY pcl_${c} REQUIRED)
  list(APPEND PCL_LIBRARIES ${PCL_${c}_LIBRARY})
endforeach()

set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
file(GLOB CORE_SOURCES ${ROOT}/src/core/*.cpp)
file(GLOB CONFIG_SOURCES ${ROOT}/src/config/*.cpp)
file(GLOB PERCEPTION_SOURCES ${ROOT}/src/perception/*.cpp)
add_library(fuzz_parsers STATIC ${CORE_SOURCES} ${CONFIG_SOURCES} ${PERCEPTION_SOURCES}
  ${ROOT}/sim/src/sim_config_yaml.cpp ${ROOT}/sim/src/fidelity.cpp ${ROOT}/sim/src/faults.cpp ${ROOT}/src/tools/cli_args.cpp ${ROOT}/src/mavlink/mavlink.cpp
  ${ROOT}/src/mavlink/px4_link.cpp ${ROOT}/src/mavlink/px4_vehicle.cpp)
target_include_directories(fuzz_parsers PUBLIC ${ROOT}/include ${ROOT}/sim/include
  ${ROOT}/src/config ${ROOT}/src/tools)
target_include_directories(fuzz_parsers SYSTEM PRIVATE ${PCL_INCLUDE_DIR} ${FLANN_INCLUDE_DIR}
  ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(fuzz_parsers PRIVATE FLYAWARE_SOURCE_DIR="${ROOT}")
target_compile_options(fuzz_parsers PRIVATE -fsanitize=fuzzer-no-link ${SANITIZE} -g -O1)
target_link_libraries(fuzz_parsers PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json
  ${PCL_LIBRARIES} ${OpenCV_LIBS} CURL::libcurl Threads::Threads)

foreach(t platform_yaml control_yaml sim_yaml presensing_yaml knowledge_base description prompt
    vlm_reply mask_reply pcd png cli_args mavlink faults)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE FLYAWARE_SOURCE_DIR="${ROOT}")
  target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer ${SANITIZE} -g -O1)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer ${SANITIZE})
  target_link_libraries(fuzz_${t} fuzz_parsers)
endforeach()

// The ROS parameter boundary: nodes find the platform through ~platform_file and refuse bad
// config with a message that names the parameter and the key.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "flyaware/ros/params_ros.h"

namespace flyaware {
namespace {

TEST(PlatformRosTest, LoadsTheFileNamedByThePrivateParameter) {
  Result<LoadedPlatform> r = loadPlatformFromRos(ros::NodeHandle("~"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_DOUBLE_EQ(r->params.mass_kg, 1.379);
  EXPECT_DOUBLE_EQ(r->params.kk_bounds.x(), 3.52);
}

TEST(PlatformRosTest, MissingParameterIsNamed) {
  Result<LoadedPlatform> r = loadPlatformFromRos(ros::NodeHandle("~no_such_ns"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("no_such_ns/platform_file"), std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("required"), std::string::npos);
}

TEST(PlatformRosTest, EmptyParameterIsNamed) {
  Result<LoadedPlatform> r = loadPlatformFromRos(ros::NodeHandle("~empty"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("empty/platform_file"), std::string::npos);
}

TEST(PlatformRosTest, BadValueInTheFileNamesParameterAndKey) {
  Result<LoadedPlatform> r = loadPlatformFromRos(ros::NodeHandle("~bad"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("bad/platform_file"), std::string::npos);
  EXPECT_NE(r.error().message.find("mass_kg"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace flyaware

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_platform_ros");
  return RUN_ALL_TESTS();
}

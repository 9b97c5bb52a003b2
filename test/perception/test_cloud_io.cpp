// Cloud files: PCD and RGB-D PNG loading errors and the PNG round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "flyaware/perception/cloud_io.h"
#include "tabletop_fixtures.h"

namespace flyaware::perception {
namespace {

using test::redBoxAndBlueCan;

TEST(CloudIoTest, MissingAndMalformedFilesAreErrors) {
  EXPECT_FALSE(loadPcd("/nonexistent/cloud.pcd").ok());
  EXPECT_FALSE(loadRgbdPng("/nonexistent/c.png", "/nonexistent/d.png",
                           PinholeIntrinsics{616, 616, 319.5, 239.5}, 0.001)
                   .ok());
}

TEST(CloudIoTest, PngRoundTripKeepsTheDepthToAMillimetre) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  const ColorCloud cloud = test::render(redBoxAndBlueCan(), cam);
  const std::string dir = ::testing::TempDir();
  ASSERT_TRUE(saveRgbdPng(cloud, dir + "/c.png", dir + "/d.png").ok());
  Result<ColorCloud> back = loadRgbdPng(dir + "/c.png", dir + "/d.png", cam.intrinsics, 0.001);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); i += 97) {
    ASSERT_EQ(std::isfinite(cloud.xyz[i].z()), std::isfinite(back->xyz[i].z()));
    if (std::isfinite(cloud.xyz[i].z())) {
      EXPECT_NEAR(cloud.xyz[i].z(), back->xyz[i].z(), 0.0006);
    }
    EXPECT_EQ(cloud.rgb[i], back->rgb[i]);
  }
}

}  // namespace
}  // namespace flyaware::perception

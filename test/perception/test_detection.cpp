// detectObject: grounding colour and shape words, ambiguous and unmatched prompts, the bad
// inputs (empty depth, holes, no plane, an empty table, NaN), and the real mug cloud.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "flyaware/perception/cloud_io.h"
#include "flyaware/perception/presense.h"
#include "flyaware/perception/segmentation.h"
#include "tabletop_fixtures.h"

namespace flyaware::perception {
namespace {

using test::defaults;
using test::redBoxAndBlueCan;
using test::Scene;
using test::sizeError;

TEST(DetectionTest, GroundsColourAndShapeWords) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  const ColorCloud cloud = test::render(redBoxAndBlueCan(), cam, 0.0025, 8);
  const PresenseParams p = defaults();
  const Detection can = detectObject(cloud, "the blue can", p, cam.up());
  ASSERT_TRUE(can.found) << can.reason;
  EXPECT_EQ(can.fit.shape, ShapeClass::kCylinder);
  EXPECT_EQ(can.candidates, 2);
  EXPECT_GT(can.confidence, 0.8);
  const Detection box = detectObject(cloud, "red box", p, cam.up());
  ASSERT_TRUE(box.found) << box.reason;
  EXPECT_EQ(box.fit.shape, ShapeClass::kBox);
  EXPECT_LT(sizeError(box.fit.box.size_m, Eigen::Vector3d(0.16, 0.10, 0.10)), 0.06)
      << box.fit.box.size_m.transpose();
  // Spatial words: the box is on the image's left (world -x is image left).
  EXPECT_EQ(detectObject(cloud, "the object on the left", p, cam.up()).color_name, "red");
  EXPECT_EQ(detectObject(cloud, "the object on the right", p, cam.up()).color_name, "blue");
  EXPECT_EQ(detectObject(cloud, "the tallest object", p, cam.up()).color_name, "blue");
}

TEST(DetectionTest, AnAmbiguousPromptGivesAlternativesAndLowConfidence) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  const ColorCloud cloud = test::render(redBoxAndBlueCan(), cam, 0.0025, 9);
  const Detection d = detectObject(cloud, "the thing", defaults(), cam.up());
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_LT(d.confidence, 0.8);
  EXPECT_EQ(d.alternatives.size(), 1u);
  EXPECT_EQ(d.all.size(), 2u);
}

TEST(DetectionTest, NothingMatchingThePromptIsNotFound) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  const ColorCloud cloud = test::render(redBoxAndBlueCan(), cam, 0.0025, 10);
  const Detection d = detectObject(cloud, "the yellow ball", defaults(), cam.up());
  EXPECT_FALSE(d.found);
  EXPECT_FALSE(d.reason.empty());
}

TEST(BadInputTest, EmptyDepthImage) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  std::vector<std::uint8_t> rgb(640 * 480 * 3, 100);
  std::vector<std::uint16_t> depth(640 * 480, 0);
  Result<ColorCloud> cloud = cloudFromRgbd(640, 480, rgb, depth, 0.001, cam.intrinsics);
  ASSERT_TRUE(cloud.ok());
  const Detection d = detectObject(*cloud, "the red box", defaults(), cam.up());
  EXPECT_FALSE(d.found);
  EXPECT_NE(d.reason.find("empty depth"), std::string::npos) << d.reason;
}

TEST(BadInputTest, DepthFullOfHoles) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  ColorCloud cloud = test::render(redBoxAndBlueCan(), cam);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (i % 37 != 0)
      cloud.xyz[i] = Eigen::Vector3f::Constant(nan);
  const Detection d = detectObject(cloud, "the red box", defaults(), cam.up());
  EXPECT_FALSE(d.found);
  EXPECT_NE(d.reason.find("holes"), std::string::npos)
      << d.reason << " valid " << cloud.validCount();
}

TEST(BadInputTest, NoSupportPlane) {
  Scene s;
  s.table = false;  // objects floating in front of nothing
  s.boxes.push_back(
      {Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d(0.6, 0.6, 0.5), 0.2, {200, 30, 30}});
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.5, 0.0);
  const ColorCloud cloud = test::render(s, cam, 0.0025, 11);
  const Detection d = detectObject(cloud, "the red box", defaults());
  EXPECT_FALSE(d.found);
  EXPECT_FALSE(d.reason.empty());
}

TEST(BadInputTest, AnEmptyTableHasNoObject) {
  Scene s;
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.0), 1.0);
  const Detection d =
      detectObject(test::render(s, cam, 0.0025, 12), "the red box", defaults(), cam.up());
  EXPECT_FALSE(d.found);
  EXPECT_NE(d.reason.find("no object"), std::string::npos) << d.reason;
}

TEST(BadInputTest, NaNAndInfinitePixelsAreIgnored) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  ColorCloud cloud = test::render(redBoxAndBlueCan(), cam, 0.0025, 13);
  for (std::size_t i = 0; i < cloud.size(); i += 11)
    cloud.xyz[i] = Eigen::Vector3f::Constant(i % 2 ? std::numeric_limits<float>::quiet_NaN()
                                                   : std::numeric_limits<float>::infinity());
  const Detection d = detectObject(cloud, "the red box", defaults(), cam.up());
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_TRUE(d.fit.box.size_m.allFinite());
  EXPECT_TRUE(d.fit.box.center_m.allFinite());
  EXPECT_LT(sizeError(d.fit.box.size_m, Eigen::Vector3d(0.16, 0.10, 0.10)), 0.08);
}

TEST(BadInputTest, MalformedCloudAndParameters) {
  ColorCloud c;
  c.width = 10;
  c.height = 10;
  c.xyz.resize(5);
  EXPECT_FALSE(segmentTabletop(c, SegmentationParams{}).reason.empty());
  SegmentationParams bad;
  bad.cluster_tolerance_m = std::nan("");
  EXPECT_FALSE(bad.validate().empty());
  SegmentationParams seeds;
  seeds.lccp_seed_m = seeds.lccp_voxel_m;  // seeds no larger than the voxels
  EXPECT_NE(seeds.validate().find("lccp_seed_m"), std::string::npos) << seeds.validate();
  std::vector<std::uint8_t> rgb(12, 0);
  std::vector<std::uint16_t> depth(3, 1000);  // too few
  EXPECT_FALSE(cloudFromRgbd(2, 2, rgb, depth, 0.001, PinholeIntrinsics{500, 500, 1, 1}).ok());
  EXPECT_FALSE(cloudFromRgbd(2, 2, rgb, std::vector<std::uint16_t>(4, 1000), -1.0,
                             PinholeIntrinsics{500, 500, 1, 1})
                   .ok());
}

TEST(RealCloudTest, MugRadiusFromTheStereoTabletopScene) {
  Result<ColorCloud> cloud =
      loadPcd(FLYAWARE_SHARED_DATA_DIR "/pcl/table_scene_mug_stereo_textured.pcd");
  ASSERT_TRUE(cloud.ok()) << cloud.error().message;
  const Detection d = detectObject(*cloud, "the mug", defaults());
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_EQ(d.fit.shape, ShapeClass::kCylinder);
  EXPECT_NEAR(d.fit.cylinder_radius_m, 0.0396, 0.003);  // the target
}

// fuzz_presensing_yaml's finding: an integer key beyond int's range was cast (undefined
// behaviour); it is an error naming the key.
TEST(PresenseParamsTest, IntegersOutOfRangeAreErrors) {
  const std::string path = ::testing::TempDir() + "/presensing_big.yaml";
  for (const char* value : {"3e113", "-1e12", "2.5"}) {
    std::ofstream(path) << "segmentation:\n  plane_subsample_px: " << value << "\n";
    Result<PresenseParams> p = loadPresenseParams(path);
    ASSERT_FALSE(p.ok()) << value;
    EXPECT_NE(p.error().message.find("plane_subsample_px"), std::string::npos) << p.error().message;
  }
  std::ofstream(path) << "segmentation:\n  plane_subsample_px: 3000\n";
  EXPECT_TRUE(loadPresenseParams(path).ok());
}

}  // namespace
}  // namespace flyaware::perception

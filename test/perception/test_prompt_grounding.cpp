// Colour names (HSV, red wrapping around, orange its own colour), RGB-D back-projection, and
// grounding a prompt's colour, shape, size and spatial words to a candidate.
#include <gtest/gtest.h>

#include <cmath>

#include "flyaware/perception/point_cloud.h"
#include "flyaware/perception/prompt_grounding.h"

namespace flyaware::perception {
namespace {

std::string name(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return colorName(rgbToHsv({r, g, b}));
}

TEST(ColorNameTest, HsvNamesWithRedWrappingAround) {
  EXPECT_EQ(name(220, 20, 20), "red");
  EXPECT_EQ(name(220, 20, 40), "red");  // hue ~354 deg: wraps
  EXPECT_EQ(name(220, 40, 20), "red");  // hue ~6 deg
  EXPECT_EQ(name(240, 130, 20), "orange");
  EXPECT_EQ(name(230, 210, 30), "yellow");
  EXPECT_EQ(name(30, 180, 40), "green");
  EXPECT_EQ(name(30, 60, 200), "blue");
  EXPECT_EQ(name(120, 70, 30), "brown");  // a dark orange
  EXPECT_EQ(name(15, 15, 15), "black");
  EXPECT_EQ(name(240, 240, 235), "white");
  EXPECT_EQ(name(128, 128, 128), "gray");
  const HsvColor h = rgbToHsv({0, 0, 255});
  EXPECT_NEAR(h.hue_deg, 240.0, 1e-9);
  EXPECT_NEAR(h.saturation, 1.0, 1e-12);
  EXPECT_NEAR(h.value, 1.0, 1e-12);
}

TEST(PointCloudTest, BackProjectionThroughThePinhole) {
  const PinholeIntrinsics k{500.0, 400.0, 1.0, 1.0};
  std::vector<std::uint8_t> rgb(3 * 9, 7);
  std::vector<std::uint16_t> depth(9, 2000);
  depth[4] = 0;  // a hole
  Result<ColorCloud> c = cloudFromRgbd(3, 3, rgb, depth, 0.001, k);
  ASSERT_TRUE(c.ok());
  EXPECT_TRUE(c->organized());
  EXPECT_EQ(c->validCount(), 8u);
  EXPECT_FALSE(c->xyz[4].allFinite());
  // Pixel (u=2, v=0): x = (2-1)/500*2, y = (0-1)/400*2.
  EXPECT_NEAR(c->xyz[2].x(), 0.004, 1e-7);
  EXPECT_NEAR(c->xyz[2].y(), -0.005, 1e-7);
  EXPECT_NEAR(c->xyz[2].z(), 2.0, 1e-6);
  EXPECT_FALSE(cloudFromRgbd(3, 3, rgb, depth, 0.001, PinholeIntrinsics{0, 0, 0, 0}).ok());
  std::vector<float> dm(9, std::nanf(""));
  Result<ColorCloud> nan = cloudFromRgbdMeters(3, 3, rgb, dm, k);
  ASSERT_TRUE(nan.ok());
  EXPECT_EQ(nan->validCount(), 0u);
}

TEST(ParsePromptTest, ColourShapeSizeAndSpatialWords) {
  const PromptQuery q = parsePrompt("The small RED can of coffee beans, on the left!");
  ASSERT_EQ(q.colors.size(), 1u);
  EXPECT_EQ(q.colors[0], "red");
  ASSERT_TRUE(q.shape.has_value());
  EXPECT_EQ(*q.shape, ShapeClass::kCylinder);
  EXPECT_EQ(q.size_word, "small");
  EXPECT_EQ(q.spatial_word, "left");
  EXPECT_EQ(parsePrompt("two boxes").shape, std::optional<ShapeClass>(ShapeClass::kBox));  // plural
  EXPECT_EQ(parsePrompt("a bottle").shape, std::optional<ShapeClass>(ShapeClass::kCylinder));
  EXPECT_EQ(parsePrompt("the ball").shape, std::optional<ShapeClass>(ShapeClass::kSphere));
  EXPECT_EQ(parsePrompt("the tallest one").size_word, "tallest");
  EXPECT_EQ(parsePrompt("the one in front").spatial_word, "nearest");
  EXPECT_EQ(parsePrompt("the box behind").spatial_word, "behind");
  EXPECT_EQ(parsePrompt("the orange box").colors[0], "orange");
  EXPECT_FALSE(parsePrompt("").shape.has_value());
}

std::vector<GroundingCandidate> scene() {
  // red box left-near, blue can right, large brown box behind.
  return {{"red", ShapeClass::kBox, {0.16, 0.1, 0.1}, {-0.2, 0.0, 1.0}, 900, {}, {}},
          {"blue", ShapeClass::kCylinder, {0.08, 0.08, 0.14}, {0.2, 0.0, 1.1}, 700, {}, {}},
          {"brown", ShapeClass::kBox, {0.4, 0.3, 0.3}, {0.0, -0.1, 1.8}, 1200, {}, {}}};
}

int best(const std::string& prompt) {
  return groundPrompt(parsePrompt(prompt), scene()).best;
}

TEST(GroundingTest, EachKindOfWordPicksItsCandidate) {
  EXPECT_EQ(best("the red object"), 0);
  EXPECT_EQ(best("the can"), 1);
  EXPECT_EQ(best("the cylinder"), 1);
  EXPECT_EQ(best("the brown carton"), 2);
  EXPECT_EQ(best("the largest box"), 2);
  EXPECT_EQ(best("the small box"), 0);
  EXPECT_EQ(best("the tallest box"), 2);
  EXPECT_EQ(best("the box on the right"), 2);  // among boxes, x = 0 beats x = -0.2
  EXPECT_EQ(best("the object on the right"), 1);
  EXPECT_EQ(best("the leftmost thing"), 0);
  EXPECT_EQ(best("the nearest object"), 0);
  EXPECT_EQ(best("the box behind"), 2);
}

TEST(GroundingTest, ConfidenceAndProbabilities) {
  const Grounding clear = groundPrompt(parsePrompt("the blue can"), scene());
  ASSERT_EQ(clear.best, 1);
  EXPECT_GT(clear.confidence, 0.8);
  double sum = 0.0;
  for (double p : clear.probability)
    sum += p;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_EQ(clear.ranking.front(), 1);
  const Grounding vague = groundPrompt(parsePrompt("the box"), scene());
  EXPECT_LT(vague.confidence, 0.6);  // two boxes
}

TEST(GroundingTest, NothingMatchesOrNothingSeen) {
  const Grounding g = groundPrompt(parsePrompt("the green ball"), scene());
  EXPECT_EQ(g.best, -1);
  EXPECT_NE(g.reason.find("nothing matches"), std::string::npos);
  const Grounding none = groundPrompt(parsePrompt("the red box"), {});
  EXPECT_EQ(none.best, -1);
  EXPECT_FALSE(none.reason.empty());
}

// Two standing cylinders of one colour and size, side by side 20 cm apart at 1 m.
std::vector<GroundingCandidate> twoCylinders(const std::string& colour,
                                             const Eigen::Vector3d& size) {
  std::vector<GroundingCandidate> c(2);
  for (int i = 0; i < 2; ++i) {
    c[i].color_name = colour;
    c[i].shape = ShapeClass::kCylinder;
    c[i].size_m = size;
    c[i].center_m = Eigen::Vector3d(-0.1 + 0.2 * i, 0.0, 1.0);
    c[i].points = 900;
  }
  return c;
}

TEST(GroundingTest, AHandleTellsTheMugFromTheCanAndTheCup) {
  // Two green cylinders of one size; the second shows a handle off its side.
  std::vector<GroundingCandidate> c = twoCylinders("green", Eigen::Vector3d(0.08, 0.08, 0.09));
  c[1].handle_share = 0.08;
  EXPECT_EQ(groundPrompt(parsePrompt("the green mug"), c).best, 1);
  EXPECT_EQ(groundPrompt(parsePrompt("the green can"), c).best, 0);
  // Without a handle in view, the mug may have it behind: still a mug, at lower odds.
  c[1].handle_share = 0.0;
  const Grounding g = groundPrompt(parsePrompt("the green mug"), c);
  ASSERT_GE(g.best, 0);
  EXPECT_NEAR(g.probability[0], g.probability[1], 1e-9);
}

TEST(GroundingTest, AnOpenTopSpeaksAgainstAClosedNounOnly) {
  // Two red cylinders of a can's and a cup's size; the second shows an open top.
  std::vector<GroundingCandidate> c = twoCylinders("red", Eigen::Vector3d(0.08, 0.08, 0.10));
  c[1].open_share = 0.7;
  EXPECT_EQ(groundPrompt(parsePrompt("the red can"), c).best, 0);
  EXPECT_EQ(groundPrompt(parsePrompt("the red box"), c).best, 0);
  // A cup's inside may be out of view: an open top and a closed one weigh the same for "cup".
  const Grounding g = groundPrompt(parsePrompt("the red cup"), c);
  ASSERT_GE(g.best, 0);
  EXPECT_NEAR(g.probability[0], g.probability[1], 1e-9);
}

}  // namespace
}  // namespace flyaware::perception

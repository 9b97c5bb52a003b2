// Pre-sensing on the real RealSense frames of ../shared/data/real_rgbd (cluttered tabletops, no
// gravity given): each annotated prompt must ground to its object, the centre of the estimated
// box projecting into the annotated pixel box, and the boxes must have an everyday object's size.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "flyaware/perception/cloud_io.h"
#include "flyaware/perception/presense.h"

namespace flyaware::perception {
namespace {

const std::string kDir = FLYAWARE_SHARED_DATA_DIR "/real_rgbd/";

nlohmann::json cases() {
  std::ifstream in(kDir + "prompts.json");
  EXPECT_TRUE(in.good()) << "missing " << kDir << "prompts.json";
  return in ? nlohmann::json::parse(in) : nlohmann::json::object();
}

TEST(RealFramesTest, AtLeast19Of20PromptsFindTheirObject) {
  const nlohmann::json d = cases();
  ASSERT_TRUE(d.contains("cases"));
  const nlohmann::json& k = d["intrinsics"];
  const PinholeIntrinsics K{k["fx"], k["fy"], k["cx"], k["cy"]};
  const PresenseParams params =
      loadPresenseParams(FLYAWARE_SOURCE_DIR "/config/presensing.yaml").value();
  std::map<std::string, ColorCloud> frames;
  int grounded = 0, plausible = 0;
  const int n = static_cast<int>(d["cases"].size());
  ASSERT_EQ(n, 20);
  for (const nlohmann::json& c : d["cases"]) {
    const std::string f = c["frame"], prompt = c["prompt"];
    if (!frames.count(f)) {
      Result<ColorCloud> cloud = loadRgbdPng(kDir + f + "-color.png", kDir + f + "-depth.png", K,
                                             d["depth_unit_m"].get<double>());
      ASSERT_TRUE(cloud.ok()) << cloud.error().message;
      frames[f] = std::move(cloud).value();
    }
    const Detection det = detectObject(frames[f], prompt, params);
    if (!det.found) {
      ADD_FAILURE() << f << " '" << prompt << "': not found: " << det.reason;
      continue;
    }
    const Eigen::Vector3d& p = det.fit.box.center_m;
    const double u = K.fx * p.x() / p.z() + K.cx, v = K.fy * p.y() / p.z() + K.cy;
    const bool hit = u >= c["box"][0].get<double>() && u <= c["box"][2].get<double>() &&
                     v >= c["box"][1].get<double>() && v <= c["box"][3].get<double>();
    grounded += hit ? 1 : 0;
    // Everyday tabletop objects: 1.5 cm to 45 cm in every dimension.
    const Eigen::Vector3d& s = det.fit.box.size_m;
    plausible += hit && s.minCoeff() >= 0.015 && s.maxCoeff() <= 0.45 ? 1 : 0;
    if (!hit)
      std::printf("[%s] '%s': box centre at (%.0f, %.0f), outside the annotation (%s)\n", f.c_str(),
                  prompt.c_str(), u, v, det.label.c_str());
  }
  EXPECT_GE(grounded, 19) << grounded << " of " << n << " grounded";
  EXPECT_GE(plausible, grounded - 1) << plausible << " of the grounded boxes have a plausible size";
}

TEST(RealFramesTest, TheSupportIsTheTableNotTheFloorOrALid) {
  const nlohmann::json d = cases();
  ASSERT_TRUE(d.contains("intrinsics"));
  const nlohmann::json& k = d["intrinsics"];
  const PinholeIntrinsics K{k["fx"], k["fy"], k["cx"], k["cy"]};
  // Frame 000005: a coffee table over a carpet, two lidded boxes on it. The table is 0.3-0.6 m
  // from the camera; the floor further; a lid is no support, being smaller than the 0.6 m limit.
  Result<ColorCloud> cloud = loadRgbdPng(kDir + "000005-color.png", kDir + "000005-depth.png", K,
                                         d["depth_unit_m"].get<double>());
  ASSERT_TRUE(cloud.ok()) << cloud.error().message;
  const PresenseParams params =
      loadPresenseParams(FLYAWARE_SOURCE_DIR "/config/presensing.yaml").value();
  const Segmentation seg = segmentTabletop(*cloud, params.segmentation);
  ASSERT_FALSE(seg.planes.empty()) << seg.reason;
  EXPECT_GT(seg.planes[0].offset, 0.3);
  EXPECT_LT(seg.planes[0].offset, 0.6);
  EXPECT_GT(seg.planes[0].span_m, params.segmentation.max_object_extent_m);
  for (std::size_t i = 1; i < seg.planes.size(); ++i)
    EXPECT_GT(seg.planes[i].offset, seg.planes[0].offset + 0.2);  // the floor, farther
}

}  // namespace
}  // namespace flyaware::perception

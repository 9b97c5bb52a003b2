// Pre-sensing on simulator renders (MuJoCo, EGL) with exact ground truth: a box and a can of the
// object set, near and far, with sensor noise. The full sweep (8 objects x 6 distances x 3 yaws)
// is `flyaware_presense_eval`, run by `make bench`.
#include <gtest/gtest.h>

#include <cmath>

#include "flyaware/perception/presense.h"
#include "flyaware/sim/presense_views.h"

namespace flyaware {
namespace {

struct Case {
  const char* object;
  double distance_m;
  double yaw_deg;
};

class PresenseRenderTest : public ::testing::TestWithParam<Case> {};

TEST_P(PresenseRenderTest, SizeShapeMassAndPoseAgainstTruth) {
  const Case c = GetParam();
  sim::ViewSpec spec;
  spec.object = c.object;
  spec.distance_m = c.distance_m;
  spec.object_yaw_rad = c.yaw_deg * M_PI / 180.0;
  spec.seed = 7;
  Result<sim::RenderedView> v = sim::renderObjectView(spec);
  ASSERT_TRUE(v.ok()) << v.error().message;
  Result<perception::PresenseParams> params =
      perception::loadPresenseParams(FLYAWARE_SOURCE_DIR "/config/presensing.yaml");
  Result<perception::KnowledgeBase> kb =
      perception::KnowledgeBase::load(FLYAWARE_SOURCE_DIR "/config/knowledge_base.yaml");
  ASSERT_TRUE(params.ok() && kb.ok());
  const perception::PhysicalPriorEstimator est(std::move(kb).value(), nullptr);
  const perception::ObjectEstimateData r =
      perception::presense(v->cloud, v->description, *params, est, v->up_optical);
  ASSERT_TRUE(r.detection.found) << r.detection.reason;
  Eigen::Vector3d truth = v->truth.size_m;
  if (truth.x() < truth.y())
    std::swap(truth.x(), truth.y());
  double acc = 0.0;
  for (int k = 0; k < 3; ++k)
    acc += (1.0 - std::fabs(r.detection.fit.box.size_m[k] - truth[k]) / truth[k]) / 3.0;
  EXPECT_GT(acc, 0.906) << "size " << r.detection.fit.box.size_m.transpose() << " truth "
                        << truth.transpose();
  EXPECT_EQ(std::string(shapeName(r.detection.fit.shape)), v->truth.shape);
  const Eigen::Vector3d c_world = v->T_world_optical * r.detection.fit.box.center_m;
  EXPECT_LT((c_world - v->center_world_m).norm(), 0.02);
  // The box's z axis is world up.
  const Eigen::Vector3d z_world = v->T_world_optical.linear() * r.detection.fit.box.rotation.col(2);
  EXPECT_GT(std::fabs(z_world.z()), 0.99);
  EXPECT_LT(std::fabs(r.mass_properties.mass_kg - v->truth.mass_kg) / v->truth.mass_kg, 0.25);
  EXPECT_EQ(r.prior.backend, "knowledge_base");
}

INSTANTIATE_TEST_SUITE_P(Objects, PresenseRenderTest,
                         ::testing::Values(Case{"coffee_can", 1.0, 0.0},
                                           Case{"tissue_box", 2.5, 30.0},
                                           Case{"cardboard_box", 1.5, 60.0},
                                           Case{"coke_can", 3.0, 0.0}),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           return std::string(i.param.object) + "_" +
                                  std::to_string(static_cast<int>(10 * i.param.distance_m));
                         });

TEST(PresenseRenderBadInputTest, UnknownObjectIsAnError) {
  sim::ViewSpec spec;
  spec.object = "no_such_object";
  EXPECT_FALSE(sim::renderObjectView(spec).ok());
}

}  // namespace
}  // namespace flyaware

// The inertia aggregator in the loop: grasp detection, DOBm mass adaptation within a second,
// a scheduled K_k above 1, and the unloaded inertia again after the release.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <cmath>

#include "flyaware/MassEstimate.h"
#include "flyaware/SystemInertia.h"
#include "wait_for.h"

namespace {

using flyaware::test::waitFor;

TEST(AdaptationTest, AdaptsTheMassAfterTheGraspAndUnloadsOnRelease) {
  ros::NodeHandle nh;
  flyaware::MassEstimateConstPtr mass;
  flyaware::SystemInertiaConstPtr inertia, truth;
  double first_within_4pct = -1.0;
  const double m_true = 0.219, m_a = 1.379;
  ros::Subscriber s1 = nh.subscribe<flyaware::MassEstimate>(
      "mass_estimate", 100, [&](const flyaware::MassEstimateConstPtr& m) {
        mass = m;
        if (first_within_4pct < 0.0 && m->grasp_state == flyaware::MassEstimate::GRASPED &&
            std::abs(m->mass_kg - m_true) < 0.04 * m_true) {
          first_within_4pct = m->header.stamp.toSec();
        }
      });
  ros::Subscriber s2 = nh.subscribe<flyaware::SystemInertia>(
      "system_inertia", 100, [&](const flyaware::SystemInertiaConstPtr& m) { inertia = m; });
  ros::Subscriber s3 = nh.subscribe<flyaware::SystemInertia>(
      "ground_truth/system_inertia", 100,
      [&](const flyaware::SystemInertiaConstPtr& m) { truth = m; });
  ros::Publisher suction = nh.advertise<std_msgs::Bool>("gripper/suction", 1, true);

  // Held from the start: the grasp is confirmed after the 0.5 s hold, the mass converges.
  ASSERT_TRUE(waitFor([&] { return mass && mass->header.stamp.toSec() > 3.0; }, 180.0));
  EXPECT_EQ(mass->grasp_state, flyaware::MassEstimate::GRASPED);
  ASSERT_GT(first_within_4pct, 0.0);
  EXPECT_LT(first_within_4pct, 1.0);  // within 4 % (the paper's criterion) within 1 s of contact
  EXPECT_LT(std::abs(mass->mass_kg - m_true) / m_true, 0.05);
  ASSERT_TRUE(inertia && truth);
  EXPECT_EQ(inertia->stage, flyaware::SystemInertia::ADAPTED);
  EXPECT_NEAR(inertia->mass_kg, truth->mass_kg, 0.05 * m_true);
  EXPECT_GT(inertia->K_k_diag.x, 1.5);
  // The estimated system MoI about roll within 10 % of the truth.
  EXPECT_NEAR(inertia->inertia_kg_m2[0], truth->inertia_kg_m2[0], 0.1 * truth->inertia_kg_m2[0]);

  // Release: back to the unloaded vehicle once the drop has persisted.
  std_msgs::Bool off;
  off.data = false;
  suction.publish(off);
  ASSERT_TRUE(waitFor(
      [&] {
        return inertia && inertia->stage != flyaware::SystemInertia::ADAPTED &&
               inertia->stage != flyaware::SystemInertia::GRASPED;
      },
      120.0));
  EXPECT_NEAR(inertia->mass_kg, m_a, 1e-9);
  EXPECT_NEAR(inertia->K_k_diag.x, 1.0, 1e-9);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_adaptation");
  return RUN_ALL_TESTS();
}

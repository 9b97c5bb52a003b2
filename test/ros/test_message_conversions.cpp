// What the mission reads of a MassEstimate (message_conversions.h).
#include "flyaware/ros/message_conversions.h"

#include <gtest/gtest.h>

namespace flyaware {
namespace {

TEST(MessageConversions, TheMissionTakesGraspStateForceFaultAndValidity) {
  MassEstimate m;
  m.grasp_state = MassEstimate::GRASPED;
  m.external_force_n.z = -2.1;
  m.actuator_fault = "rotor 1 short of thrust: about 70 % of its modelled thrust";
  m.inputs_valid = false;
  MissionInputs in;
  takeMassEstimate(m, &in);
  EXPECT_EQ(in.grasp_state, GraspState::kGrasped);
  EXPECT_EQ(in.external_force_z_n, -2.1);
  EXPECT_EQ(in.actuator_fault, m.actuator_fault);
  EXPECT_FALSE(in.estimate_valid);
  m.grasp_state = MassEstimate::CONTACT;
  m.inputs_valid = true;
  takeMassEstimate(m, &in);
  EXPECT_EQ(in.grasp_state, GraspState::kContact);
  EXPECT_TRUE(in.estimate_valid);
}

}  // namespace
}  // namespace flyaware

// Shared fixtures of the pre-sensing tests: the shipped parameters, a two-object scene and a
// size error.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <utility>

#include "flyaware/perception/presense.h"
#include "synthetic_scene.h"

namespace flyaware::perception::test {

inline PresenseParams defaults() {
  Result<PresenseParams> p = loadPresenseParams(FLYAWARE_SOURCE_DIR "/config/presensing.yaml");
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error().message);
  return p.ok() ? p.value() : PresenseParams{};
}

inline Scene redBoxAndBlueCan() {
  Scene s;
  s.boxes.push_back(
      {Eigen::Vector3d(-0.12, 0.0, 0.05), Eigen::Vector3d(0.16, 0.10, 0.10), 0.3, {200, 30, 30}});
  s.cylinders.push_back({Eigen::Vector2d(0.12, 0.02), 0.04, 0.14, {30, 40, 190}});
  return s;
}

// Size error of l, w, h against truth (l >= w), relative.
inline double sizeError(const Eigen::Vector3d& est, Eigen::Vector3d truth) {
  if (truth.x() < truth.y())
    std::swap(truth.x(), truth.y());
  return ((est - truth).array().abs() / truth.array()).maxCoeff();
}

}  // namespace flyaware::perception::test

#include "flyaware/config/platform_yaml.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace flyaware {
namespace {

const char* kMinimal = R"(
mass_kg: 1.5
inertia_kg_m2: [0.01, 0.02, 0.03]
p_MB_m: [0.0, 0.0, 0.05]
)";

std::string errorOf(const std::string& yaml) {
  Result<LoadedPlatform> r = parsePlatformYaml(yaml, "test.yaml");
  return r.ok() ? std::string() : r.error().message;
}

TEST(PlatformYamlTest, ShippedFileHoldsThePapersValues) {
  Result<LoadedPlatform> r =
      loadPlatformFile(std::string(FLYAWARE_SOURCE_DIR) + "/config/platform.yaml");
  ASSERT_TRUE(r.ok()) << r.error().message;
  const PlatformParams& p = r->params;
  const PlatformParams defaults;
  EXPECT_DOUBLE_EQ(p.mass_kg, defaults.mass_kg);
  EXPECT_EQ(p.inertia_kg_m2, defaults.inertia_kg_m2);
  EXPECT_EQ(p.p_mb_m, defaults.p_mb_m);
  EXPECT_EQ(p.kk_bounds, defaults.kk_bounds);
  EXPECT_DOUBLE_EQ(p.delta.forearm_m, 0.160);
  EXPECT_DOUBLE_EQ(p.delta.theta_max_rad, 1.5);
  EXPECT_TRUE(r->defaulted_keys.empty());
}

TEST(PlatformYamlTest, OptionalKeysFallBackToDefaultsAndAreReported) {
  Result<LoadedPlatform> r = parsePlatformYaml(kMinimal, "test.yaml");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_DOUBLE_EQ(r->params.mass_kg, 1.5);
  EXPECT_DOUBLE_EQ(r->params.delta.upper_arm_m, DeltaGeometry().upper_arm_m);
  const auto& d = r->defaulted_keys;
  EXPECT_NE(std::find(d.begin(), d.end(), "kk_bounds"), d.end());
  EXPECT_NE(std::find(d.begin(), d.end(), "delta.forearm_m"), d.end());
}

TEST(PlatformYamlTest, NestedInertiaAndExtraKeysAreAccepted) {
  Result<LoadedPlatform> r = parsePlatformYaml(R"(
mass_kg: 1.2
inertia_kg_m2: [[0.01, 0.001, 0.0], [0.001, 0.02, 0.0], [0.0, 0.0, 0.03]]
p_MB_m: [0.0, 0.0, 0.05]
rotor: {c_T: 1.0e-5}
)",
                                               "test.yaml");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_DOUBLE_EQ(r->params.inertia_kg_m2(0, 1), 0.001);
  EXPECT_DOUBLE_EQ(r->params.inertia_kg_m2(1, 0), 0.001);
}

TEST(PlatformYamlTest, ErrorsNameTheKey) {
  EXPECT_NE(errorOf("inertia_kg_m2: [1, 2, 3]\np_MB_m: [0, 0, 0]\n").find("'mass_kg': missing"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kMinimal) + "delta: {forearm_m: abc}\n").find("delta.forearm_m"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kMinimal) + "kk_bounds: [1, 2]\n").find("kk_bounds"),
            std::string::npos);
  EXPECT_NE(errorOf("mass_kg: .nan\ninertia_kg_m2: [1, 2, 3]\np_MB_m: [0, 0, 0]\n").find("mass_kg"),
            std::string::npos);
  EXPECT_NE(errorOf("mass_kg: -2\ninertia_kg_m2: [1, 2, 3]\np_MB_m: [0, 0, 0]\n").find("mass_kg"),
            std::string::npos);
  EXPECT_NE(
      errorOf("mass_kg: 1\ninertia_kg_m2: [1, -2, 3]\np_MB_m: [0, 0, 0]\n").find("inertia_kg_m2"),
      std::string::npos);
  EXPECT_NE(errorOf("mass_kg: 1\ninertia_kg_m2: [[1, 0], [0, 1], [0, 0]]\np_MB_m: [0, 0, 0]\n")
                .find("inertia_kg_m2"),
            std::string::npos);
  EXPECT_NE(
      errorOf(std::string(kMinimal) + "arm_mass: {include: maybe}\n").find("arm_mass.include"),
      std::string::npos);
}

TEST(PlatformYamlTest, MalformedOrMissingFilesAreErrors) {
  EXPECT_NE(errorOf("mass_kg: [1, 2\n").find("malformed YAML"), std::string::npos);
  EXPECT_NE(errorOf("- just\n- a list\n").find("mapping"), std::string::npos);
  Result<LoadedPlatform> r = loadPlatformFile("/nonexistent/platform.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("/nonexistent/platform.yaml"), std::string::npos);
}

}  // namespace
}  // namespace flyaware

#include "flyaware/config/control_yaml.h"

#include <gtest/gtest.h>

namespace flyaware {
namespace {

TEST(ControlYamlTest, ShippedFileLoadsEverySection) {
  Result<ControlParams> c =
      loadControlFile(std::string(FLYAWARE_SOURCE_DIR) + "/config/control.yaml", PlatformParams{});
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->mode, RateMode::kIags);
  EXPECT_DOUBLE_EQ(c->rate.P.x(), 0.15);
  EXPECT_DOUBLE_EQ(c->position.K_vel.y(), 3.4);
  EXPECT_DOUBLE_EQ(c->l1.cutoff2_rad_s, 10.0);
}

TEST(ControlYamlTest, ValuesAreReadAndErrorsNameTheKey) {
  Result<ControlParams> c =
      parseControlYaml("mode: px4\nplant: {K_m: 0.9, tau_m_s: 0.02}\nrate: {P: [0.1, 0.1, 0.1]}\n",
                       "c.yaml", PlatformParams{});
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->mode, RateMode::kPx4);
  EXPECT_DOUBLE_EQ(c->plant.K_m, 0.9);
  EXPECT_DOUBLE_EQ(c->plant.tau_m_s, 0.02);
  EXPECT_DOUBLE_EQ(c->rate.P.z(), 0.1);
  EXPECT_NE(parseControlYaml("mode: pid\n", "c.yaml", {}).error().message.find("'mode'"),
            std::string::npos);
  EXPECT_NE(parseControlYaml("rate: {I: [1, 2]}\n", "c.yaml", {}).error().message.find("rate.I"),
            std::string::npos);
  EXPECT_NE(parseControlYaml("plant: {K_m: -1}\n", "c.yaml", {}).error().message.find("plant"),
            std::string::npos);
  EXPECT_FALSE(loadControlFile("/nonexistent/control.yaml", {}).ok());
}

TEST(ControlYamlTest, RateLoopOptionsAreReadAndAnUnknownValueNamesTheKey) {
  Result<ControlParams> shipped =
      loadControlFile(std::string(FLYAWARE_SOURCE_DIR) + "/config/control.yaml", PlatformParams{});
  ASSERT_TRUE(shipped.ok()) << shipped.error().message;
  EXPECT_EQ(shipped->rate.iags_form, IagsForm::kPaper);
  EXPECT_EQ(shipped->rate.dt_handling, DtHandling::kHold);
  Result<ControlParams> c = parseControlYaml(
      "rate: {iags_form: px4_param, dt_handling: px4_clamp, nan_handling: px4_per_axis,\n"
      "       derivative: px4, startup: px4_zero, gyro_rate_hz: 400}\n",
      "c.yaml", PlatformParams{});
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->rate.iags_form, IagsForm::kPx4Param);
  EXPECT_EQ(c->rate.dt_handling, DtHandling::kPx4Clamp);
  EXPECT_EQ(c->rate.nan_handling, NanHandling::kPx4PerAxis);
  EXPECT_EQ(c->rate.derivative, DerivativeFilter::kPx4);
  EXPECT_EQ(c->rate.startup, Startup::kPx4Zero);
  EXPECT_DOUBLE_EQ(c->rate.gyro_rate_hz, 400.0);
  const std::string e = parseControlYaml("rate: {iags_form: px4}\n", "c.yaml", {}).error().message;
  EXPECT_NE(e.find("'rate.iags_form'"), std::string::npos) << e;
  EXPECT_NE(e.find("paper or px4_param"), std::string::npos) << e;
  EXPECT_NE(parseControlYaml("rate: {gyro_rate_hz: 0}\n", "c.yaml", {})
                .error()
                .message.find("gyro_rate_hz"),
            std::string::npos);
}

TEST(ControlYamlTest, TheMixersThrustCoefficientIsThePlatforms) {
  PlatformParams platform;
  platform.thrust_coefficient = 2.0e-6;
  Result<ControlParams> c = parseControlYaml("mode: px4\n", "c.yaml", platform);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->mixer.thrust_coefficient, 2.0e-6);
  // Written in the control file it would be a second source: refused, naming where it goes.
  Result<ControlParams> bad =
      parseControlYaml("mixer: {thrust_coefficient: 1.9e-6}\n", "c.yaml", platform);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("platform.yaml"), std::string::npos) << bad.error().message;
}

// fuzz_control_yaml's finding: a section given as a scalar made the thrust-coefficient check
// throw out of the parser; it is an error naming the section.
TEST(ControlYamlTest, ASectionThatIsNotAMappingIsAnError) {
  const PlatformParams platform;
  for (const char* text : {"mixer: 3\n", "mixer: [1, 2]\n", "rate: fast\n", "position: 4\n"}) {
    Result<ControlParams> c = parseControlYaml(text, "c.yaml", platform);
    ASSERT_FALSE(c.ok()) << text;
    EXPECT_NE(c.error().message.find("c.yaml"), std::string::npos) << c.error().message;
  }
}

}  // namespace

TEST(ControlYamlTest, RateModesIncludingIagsOnTheDobBaseline) {
  for (const char* name : {"px4", "l1", "dob", "iags", "iags_dob"}) {
    Result<RateMode> m = parseRateMode(name);
    ASSERT_TRUE(m.ok()) << name;
    EXPECT_STREQ(rateModeName(*m), name);
  }
  EXPECT_TRUE(schedulesInertia(RateMode::kIagsDob) && usesDob(RateMode::kIagsDob));
  EXPECT_FALSE(schedulesInertia(RateMode::kDob) || usesDob(RateMode::kIags));
  EXPECT_FALSE(parseRateMode("iags+px4").ok());
}

}  // namespace flyaware

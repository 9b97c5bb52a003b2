// The external segmentation backend: the mask-server client against a local test server that
// answers with masks of a ray-cast scene (and malformed, mis-sized and slow answers), and
// detection from those masks.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "flyaware/perception/mask_client.h"
#include "flyaware/perception/presense.h"
#include "local_http_server.h"
#include "synthetic_scene.h"

namespace flyaware::perception {
namespace {

using nlohmann::json;
using test::LocalHttpServer;

struct SceneFixture {
  test::Scene scene;
  test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  ColorCloud cloud;
  SceneFixture() {
    scene.boxes.push_back(
        {Eigen::Vector3d(-0.12, 0.0, 0.05), Eigen::Vector3d(0.16, 0.10, 0.10), 0.3, {200, 30, 30}});
    scene.cylinders.push_back({Eigen::Vector2d(0.12, 0.02), 0.04, 0.14, {30, 40, 190}});
    cloud = test::render(scene, cam, 0.0025, 21);
  }
  RgbImage image() const {
    RgbImage img{cloud.width, cloud.height, {}};
    for (const auto& c : cloud.rgb)
      img.rgb.insert(img.rgb.end(), c.begin(), c.end());
    return img;
  }
  // A base64 PNG mask of the pixels of one colour (what a segmentation model would return).
  std::string maskOf(const std::array<std::uint8_t, 3>& rgb, int width = 0) const {
    RgbImage m{width ? width : cloud.width, cloud.height, {}};
    for (int v = 0; v < m.height; ++v)
      for (int u = 0; u < m.width; ++u) {
        const bool on = u < cloud.width && cloud.rgb[v * cloud.width + u] == rgb;
        m.rgb.insert(m.rgb.end(), 3, on ? 255 : 0);
      }
    return base64Encode(encodePng(m));
  }
};

TEST(Base64DecodeTest, RoundTripAndBadInput) {
  const std::vector<std::uint8_t> data = {0, 1, 2, 250, 251, 252, 253};
  bool ok = false;
  EXPECT_EQ(base64Decode(base64Encode(data), &ok), data);
  EXPECT_TRUE(ok);
  base64Decode("ab$d", &ok);
  EXPECT_FALSE(ok);
}

TEST(MaskClientTest, MasksFromTheServerDriveTheDetection) {
  SceneFixture f;
  LocalHttpServer server;
  const json answer = {
      {"masks",
       {{{"mask", f.maskOf({30, 40, 190})}, {"score", 0.35}, {"label", "can"}},
        {{"mask", f.maskOf({200, 30, 30})}, {"score", 0.9}, {"label", "coffee box"}}}}};
  server.push({200, answer.dump()});
  Result<MaskClient> c = MaskClient::create({server.baseUrl(), 2.0, 0});
  ASSERT_TRUE(c.ok()) << c.error().message;
  Result<std::vector<ObjectMask>> masks = c->segment(f.image(), "the coffee thing");
  ASSERT_TRUE(masks.ok()) << masks.error().message;
  ASSERT_EQ(masks->size(), 2u);
  EXPECT_EQ((*masks)[0].label, "coffee box");  // best first
  // The request: prompt and a decodable PNG of the image.
  const json req = json::parse(server.requests().at(0).body);
  EXPECT_EQ(server.requests()[0].head.rfind("POST /v1/segment", 0), 0u);
  EXPECT_EQ(req["prompt"], "the coffee thing");
  EXPECT_EQ(req["image"]["width"], 640);
  EXPECT_FALSE(base64Decode(req["image"]["data"].get<std::string>()).empty());

  Result<PresenseParams> p = loadPresenseParams(FLYAWARE_SOURCE_DIR "/config/presensing.yaml");
  ASSERT_TRUE(p.ok());
  const Detection d = detectObjectWithMasks(f.cloud, "the coffee thing", *p, f.cam.up(), *masks);
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_EQ(d.color_name, "red");
  EXPECT_NEAR(d.confidence, 0.9, 1e-9);
  EXPECT_NE(d.label.find("coffee box"), std::string::npos);
  EXPECT_EQ(d.fit.shape, ShapeClass::kBox);
  EXPECT_NEAR(d.fit.box.size_m.x(), 0.16, 0.01);
  EXPECT_EQ(d.alternatives.size(), 1u);
}

TEST(MaskClientTest, BadAnswersAreErrors) {
  SceneFixture f;
  LocalHttpServer server;
  Result<MaskClient> c = MaskClient::create({server.baseUrl(), 0.5, 0});
  ASSERT_TRUE(c.ok());
  auto fails = [&](LocalHttpServer::Reply r, const std::string& what) {
    server.push(r);
    Result<std::vector<ObjectMask>> m = c->segment(f.image(), "x");
    EXPECT_FALSE(m.ok()) << what;
    return m.ok() ? std::string() : m.error().message;
  };
  EXPECT_NE(fails({200, "<html>"}, "not json").find("not JSON"), std::string::npos);
  EXPECT_NE(fails({200, R"({"mask": []})"}, "no list").find("masks"), std::string::npos);
  EXPECT_NE(
      fails(
          {200, json{{"masks", {{{"mask", f.maskOf({200, 30, 30}, 320)}, {"score", 0.5}}}}}.dump()},
          "wrong size")
          .find("320x480"),
      std::string::npos);
  EXPECT_NE(
      fails({200, json{{"masks", {{{"mask", "bm90IGEgcG5n"}, {"score", 0.5}}}}}.dump()}, "not png")
          .find("PNG"),
      std::string::npos);
  EXPECT_NE(
      fails({200, json{{"masks", {{{"mask", f.maskOf({200, 30, 30})}, {"score", 7}}}}}.dump()},
            "score")
          .find("score"),
      std::string::npos);
  // A label that is not a string is an error, not an exception out of the parser
  // (fuzz/corpus/mask_reply/regression-label-number).
  EXPECT_NE(
      fails({200,
             json{{"masks", {{{"mask", f.maskOf({200, 30, 30})}, {"score", 0.8}, {"label", 0.8}}}}}
                 .dump()},
            "label")
          .find("label must be a string"),
      std::string::npos);
  EXPECT_NE(fails({503, "{}"}, "status").find("503"), std::string::npos);
  EXPECT_NE(fails({200, R"({"masks": []})", 3.0}, "slow").find("request failed"),
            std::string::npos);
  EXPECT_FALSE(MaskClient::create({"gpu-server:8000", 1.0, 0}).ok());
  EXPECT_FALSE(MaskClient::create({"http://x", -1.0, 0}).ok());
}

TEST(MaskDetectionTest, EmptyOrUselessMasksAreNotFound) {
  SceneFixture f;
  Result<PresenseParams> p = loadPresenseParams(FLYAWARE_SOURCE_DIR "/config/presensing.yaml");
  ASSERT_TRUE(p.ok());
  EXPECT_FALSE(detectObjectWithMasks(f.cloud, "x", *p, f.cam.up(), {}).found);
  ObjectMask table;  // the whole table: nothing stands out of the plane inside it
  table.score = 0.8;
  for (const auto& c : f.cloud.rgb)
    table.mask.push_back(c == std::array<std::uint8_t, 3>{150, 150, 150} ? 255 : 0);
  const Detection d = detectObjectWithMasks(f.cloud, "x", *p, f.cam.up(), {table});
  EXPECT_FALSE(d.found);
  EXPECT_FALSE(d.reason.empty());
  ObjectMask wrong;
  wrong.mask.assign(10, 1);
  EXPECT_FALSE(detectObjectWithMasks(f.cloud, "x", *p, f.cam.up(), {wrong}).found);
}

TEST(MaskFallbackTest, TheMaskServerAnswersOnlyWhenTheGroundingIsUnsure) {
  SceneFixture f;
  LocalHttpServer server;
  Result<MaskClient> c = MaskClient::create({server.baseUrl(), 2.0, 0});
  ASSERT_TRUE(c.ok()) << c.error().message;
  const MaskSource masks = [&](const RgbImage& img, const std::string& prompt) {
    return c->segment(img, prompt);
  };
  Result<PresenseParams> p = loadPresenseParams(FLYAWARE_SOURCE_DIR "/config/presensing.yaml");
  ASSERT_TRUE(p.ok());
  const PriorSource prior = [](const PriorQuery&) {
    PhysicalPrior pp;
    pp.density_kg_m3 = pp.density_min_kg_m3 = pp.density_max_kg_m3 = 500.0;
    pp.beta = 1.0;
    pp.alpha = Eigen::Vector3d::Ones();
    pp.backend = "test";
    return pp;
  };
  // A clear prompt: the classical grounding answers and the server is not asked.
  const ObjectEstimateData sure = presense(f.cloud, "the blue can", *p, prior, f.cam.up(), masks);
  ASSERT_TRUE(sure.detection.found) << sure.detection.reason;
  EXPECT_EQ(sure.answered_by, "classical");
  EXPECT_TRUE(server.requests().empty());
  // A name only a learned model can ground: the classical confidence is low, the server answers.
  server.push(
      {200, json{{"masks",
                  {{{"mask", f.maskOf({200, 30, 30})}, {"score", 0.8}, {"label", "cereal box"}}}}}
                .dump()});
  const ObjectEstimateData named =
      presense(f.cloud, "the Brand-X cereal", *p, prior, f.cam.up(), masks);
  ASSERT_EQ(server.requests().size(), 1u);
  ASSERT_TRUE(named.detection.found) << named.detection.reason;
  EXPECT_EQ(named.answered_by, "mask_server");
  EXPECT_EQ(named.detection.color_name, "red");
  EXPECT_NE(named.detection.label.find("cereal box"), std::string::npos);
  // A failing server leaves the classical answer and says why.
  server.push({503, "{}"});
  const ObjectEstimateData down = presense(f.cloud, "the thing", *p, prior, f.cam.up(), masks);
  EXPECT_EQ(down.answered_by, "classical");
  EXPECT_TRUE(down.detection.found);
  EXPECT_NE(down.mask_server_error.find("503"), std::string::npos);
}

}  // namespace
}  // namespace flyaware::perception

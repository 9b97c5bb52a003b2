// The physical-prior service's backends: the offline knowledge base (config/knowledge_base.yaml)
// and the VLM client against a local OpenAI-compatible test server that also answers
// malformed, out-of-range, failing and slow.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "flyaware/perception/physical_prior.h"
#include "local_http_server.h"

namespace flyaware::perception {
namespace {

using nlohmann::json;
using test::LocalHttpServer;

const char* const kKbPath = FLYAWARE_SOURCE_DIR "/config/knowledge_base.yaml";
const char* const kTemplate = FLYAWARE_SOURCE_DIR "/config/prompts/physical_prior_v1.txt";

KnowledgeBase kb() {
  Result<KnowledgeBase> k = KnowledgeBase::load(kKbPath);
  EXPECT_TRUE(k.ok()) << (k.ok() ? "" : k.error().message);
  return k.ok() ? k.value() : KnowledgeBase{};
}

PriorQuery coffeeCan() {
  PriorQuery q;
  q.description = "the red can of coffee beans";
  q.shape = ShapeClass::kCylinder;
  q.size_m = Eigen::Vector3d(0.083, 0.083, 0.12);
  return q;
}

// An OpenAI chat-completions reply whose message content is `content`.
std::string completion(const std::string& content) {
  return json{{"id", "x"},
              {"object", "chat.completion"},
              {"choices", json::array({{{"index", 0},
                                        {"message", {{"role", "assistant"}, {"content", content}}},
                                        {"finish_reason", "stop"}}})}}
      .dump();
}

const char* const kGoodAnswer =
    R"({"beta": 0.785, "alpha": [0.9, 0.9, 0.75], "density_kg_m3": 350, "rationale": "beans"})";

TEST(KnowledgeBaseTest, ContentsWordsSetTheDensity) {
  const KnowledgeBase k = kb();
  Result<PhysicalPrior> p = k.query(coffeeCan());
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->backend, "knowledge_base");
  EXPECT_GE(p->density_kg_m3, 280.0);
  EXPECT_LE(p->density_kg_m3, 420.0);
  EXPECT_LE(p->density_min_kg_m3, p->density_kg_m3);
  EXPECT_GE(p->density_max_kg_m3, p->density_kg_m3);
  EXPECT_NE(p->rationale.find("coffee"), std::string::npos);
  // Cylinder: beta = pi/4 of the box.
  EXPECT_NEAR(p->beta, M_PI / 4.0, 1e-9);
  EXPECT_GT(p->confidence, 0.5);
  EXPECT_TRUE(checkPhysicalBounds(*p).empty());
}

TEST(KnowledgeBaseTest, PluralsAndPriorities) {
  const KnowledgeBase k = kb();
  PriorQuery q;
  q.size_m = Eigen::Vector3d(0.2, 0.1, 0.1);
  q.description = "a cardboard box of tissues";
  Result<PhysicalPrior> tissue = k.query(q);
  ASSERT_TRUE(tissue.ok());
  EXPECT_LT(tissue->density_kg_m3, 120.0);  // the contents, not the cardboard
  q.description = "an iron block";
  Result<PhysicalPrior> iron = k.query(q);
  ASSERT_TRUE(iron.ok());
  EXPECT_GT(iron->density_kg_m3, 5000.0);
}

TEST(KnowledgeBaseTest, UnknownWordsFallBackToTheDefaultWithLowConfidence) {
  PriorQuery q;
  q.description = "the zorblax";
  q.size_m = Eigen::Vector3d(0.1, 0.1, 0.1);
  Result<PhysicalPrior> p = kb().query(q);
  ASSERT_TRUE(p.ok());
  EXPECT_LE(p->confidence, 0.25);
  EXPECT_NE(p->rationale.find("default"), std::string::npos);
}

TEST(KnowledgeBaseTest, BadSizeIsAnError) {
  PriorQuery q = coffeeCan();
  q.size_m.x() = std::nan("");
  EXPECT_FALSE(kb().query(q).ok());
}

TEST(KnowledgeBaseTest, ParseErrorsNameTheKey) {
  auto err = [](const std::string& text) {
    Result<KnowledgeBase> k = KnowledgeBase::parse(text, "kb.yaml");
    return k.ok() ? std::string() : k.error().message;
  };
  EXPECT_NE(err("version: 3\n").find("version"), std::string::npos);
  EXPECT_NE(err("version: 1\nentries: []\n").find("default"), std::string::npos);
  const std::string head = "version: 1\ndefault: {density_kg_m3: [100, 1000], source: s}\n";
  EXPECT_NE(err(head + "entries: []\n").find("entries"), std::string::npos);
  EXPECT_NE(
      err(head + "entries:\n  - {name: a, density_kg_m3: [1, 2], source: s}\n").find("keywords"),
      std::string::npos);
  EXPECT_NE(err(head + "entries:\n  - {name: a, keywords: [a], density_kg_m3: [500, 100], "
                       "source: s}\n")
                .find("density_kg_m3"),
            std::string::npos);
  EXPECT_NE(err(head + "entries:\n  - {name: a, keywords: [a], density_kg_m3: [100, 500]}\n")
                .find("source"),
            std::string::npos);
  EXPECT_NE(err("version: 1\ndefault: [unclosed\n").find("kb.yaml"), std::string::npos);
  EXPECT_FALSE(KnowledgeBase::load("/nonexistent/kb.yaml").ok());
}

TEST(PhysicalBoundsTest, TheIssueBounds) {
  PhysicalPrior p;
  p.density_kg_m3 = 500;
  EXPECT_TRUE(checkPhysicalBounds(p).empty());
  p.density_kg_m3 = 9.0;
  EXPECT_FALSE(checkPhysicalBounds(p).empty());
  p.density_kg_m3 = 22001.0;
  EXPECT_FALSE(checkPhysicalBounds(p).empty());
  p.density_kg_m3 = 500;
  p.beta = 0.0;
  EXPECT_FALSE(checkPhysicalBounds(p).empty());
  p.beta = 1.0;
  p.alpha.y() = 2.01;
  EXPECT_FALSE(checkPhysicalBounds(p).empty());
  p.alpha.y() = std::nan("");
  EXPECT_FALSE(checkPhysicalBounds(p).empty());
}

TEST(ChoosePriorTest, ARemoteAnswerIsUsedOnlyWhenPlausible) {
  const PhysicalPriorEstimator local(kb(), nullptr);
  PriorQuery q;
  q.description = "a red can of coffee beans";
  q.size_m = Eigen::Vector3d(0.1, 0.1, 0.15);
  q.shape = ShapeClass::kCylinder;
  std::string why;
  // No service: the local knowledge base, and nothing to say.
  const PhysicalPrior kb_only = choosePrior(std::nullopt, local, q, &why);
  EXPECT_EQ(kb_only.backend, "knowledge_base");
  EXPECT_TRUE(why.empty());
  PhysicalPrior remote = kb_only;
  remote.backend = "vlm";
  remote.density_kg_m3 = 640.0;
  EXPECT_EQ(choosePrior(Result<PhysicalPrior>(remote), local, q, &why).backend, "vlm");
  EXPECT_TRUE(why.empty());
  // Physically absurd (a can denser than osmium): the local prior, and why.
  remote.density_kg_m3 = 1e6;
  EXPECT_EQ(choosePrior(Result<PhysicalPrior>(remote), local, q, &why).backend, "knowledge_base");
  EXPECT_NE(why.find("implausible"), std::string::npos) << why;
  // The service failed.
  const Result<PhysicalPrior> failed = makeError(ErrorCode::kInvalidArgument, "timed out");
  EXPECT_EQ(choosePrior(failed, local, q, &why).backend, "knowledge_base");
  EXPECT_NE(why.find("timed out"), std::string::npos) << why;
}

TEST(VlmResponseTest, StrictParsing) {
  Result<PhysicalPrior> ok = parseVlmResponse(completion(kGoodAnswer));
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_DOUBLE_EQ(ok->density_kg_m3, 350.0);
  EXPECT_DOUBLE_EQ(ok->alpha.z(), 0.75);
  EXPECT_EQ(ok->backend, "vlm");
  EXPECT_TRUE(parseVlmResponse(completion(std::string("```json\n") + kGoodAnswer + "\n```")).ok());
  EXPECT_FALSE(parseVlmResponse("not json").ok());
  EXPECT_FALSE(parseVlmResponse(R"({"choices": []})").ok());
  EXPECT_FALSE(parseVlmResponse(completion("The density is about 350.")).ok());
  EXPECT_FALSE(
      parseVlmResponse(
          completion(R"({"beta": 0.8, "alpha": [1, 1], "density_kg_m3": 3, "rationale": ""})"))
          .ok());
  EXPECT_FALSE(
      parseVlmResponse(
          completion(
              R"({"beta": "0.8", "alpha": [1, 1, 1], "density_kg_m3": 300, "rationale": ""})"))
          .ok());
  EXPECT_FALSE(
      parseVlmResponse(
          completion(
              R"({"beta": 0.8, "alpha": [1, 1, 1], "density_kg_m3": 300, "rationale": "", "mass": 2})"))
          .ok());
  Result<PhysicalPrior> absurd = parseVlmResponse(completion(
      R"({"beta": 0.8, "alpha": [1, 1, 1], "density_kg_m3": 90000, "rationale": "osmium+"})"));
  ASSERT_FALSE(absurd.ok());
  EXPECT_NE(absurd.error().message.find("implausible"), std::string::npos);
  Result<PhysicalPrior> limited = parseVlmResponse(R"({"error": {"message": "rate limited"}})");
  ASSERT_FALSE(limited.ok());
  EXPECT_NE(limited.error().message.find("rate limited"), std::string::npos);
  // An error of another shape is an error, not an exception out of the parser.
  for (const char* odd :
       {R"({"error": "quota"})", R"({"error": {"message": 429}})", R"({"error": null})"}) {
    Result<PhysicalPrior> r = parseVlmResponse(odd);
    ASSERT_FALSE(r.ok()) << odd;
    EXPECT_NE(r.error().message.find("VLM API error"), std::string::npos) << odd;
  }
}

TEST(PromptTemplateTest, PlaceholdersAndCommentsAreRendered) {
  std::ifstream f(kTemplate);
  ASSERT_TRUE(f.good());
  const std::string tmpl((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const std::string out = renderPromptTemplate(tmpl, coffeeCan());
  EXPECT_NE(out.find("the red can of coffee beans"), std::string::npos);
  EXPECT_NE(out.find("cylinder"), std::string::npos);
  EXPECT_NE(out.find("0.083"), std::string::npos);
  EXPECT_EQ(out.find("{description}"), std::string::npos);
  EXPECT_EQ(out.find("# physical_prior_v1"), std::string::npos);
}

TEST(Base64Test, Rfc4648Vectors) {
  auto b = [](const std::string& s) { return base64Encode({s.begin(), s.end()}); };
  EXPECT_EQ(b(""), "");
  EXPECT_EQ(b("f"), "Zg==");
  EXPECT_EQ(b("fo"), "Zm8=");
  EXPECT_EQ(b("foo"), "Zm9v");
  EXPECT_EQ(b("foobar"), "Zm9vYmFy");
}

class VlmClientTest : public ::testing::Test {
 protected:
  void SetUp() override { ::setenv("FLYAWARE_TEST_VLM_KEY", "sk-test-secret-123", 1); }
  VlmParams params(double timeout_s = 2.0, int retries = 1) const {
    VlmParams p;
    p.base_url = server.baseUrl();
    p.model = "test-model";
    p.api_key_env = "FLYAWARE_TEST_VLM_KEY";
    p.prompt_template_file = kTemplate;
    p.timeout_s = timeout_s;
    p.retries = retries;
    return p;
  }
  LocalHttpServer server;
};

TEST_F(VlmClientTest, SendsTheOpenAiRequestAndParsesTheAnswer) {
  server.push({200, completion(kGoodAnswer)});
  Result<VlmClient> c = VlmClient::create(params());
  ASSERT_TRUE(c.ok()) << c.error().message;
  PriorQuery q = coffeeCan();
  q.crop_png = {0x89, 'P', 'N', 'G'};
  Result<PhysicalPrior> p = c->query(q);
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_DOUBLE_EQ(p->density_kg_m3, 350.0);
  EXPECT_EQ(c->attempts(), 1);
  const std::vector<LocalHttpServer::Request> reqs = server.requests();
  ASSERT_EQ(reqs.size(), 1u);
  EXPECT_EQ(reqs[0].head.rfind("POST /v1/chat/completions", 0), 0u) << reqs[0].head;
  EXPECT_NE(reqs[0].head.find("Authorization: Bearer sk-test-secret-123"), std::string::npos);
  const json body = json::parse(reqs[0].body);
  EXPECT_EQ(body["model"], "test-model");
  ASSERT_EQ(body["messages"].size(), 2u);
  EXPECT_EQ(body["messages"][0]["role"], "system");
  const json& user = body["messages"][1]["content"];
  ASSERT_EQ(user.size(), 2u);
  EXPECT_NE(user[0]["text"].get<std::string>().find("coffee beans"), std::string::npos);
  EXPECT_EQ(user[1]["image_url"]["url"], "data:image/png;base64,iVBORw==");
}

TEST_F(VlmClientTest, MalformedThenGoodIsRetried) {
  server.push({200, completion("sure! the density is 350")});
  server.push({200, completion(kGoodAnswer)});
  Result<VlmClient> c = VlmClient::create(params(2.0, 1));
  ASSERT_TRUE(c.ok());
  Result<PhysicalPrior> p = c->query(coffeeCan());
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(c->attempts(), 2);
}

TEST_F(VlmClientTest, ServerErrorIsRetriedClientErrorIsNot) {
  server.push({500, R"({"error": {"message": "overloaded"}})"});
  server.push({200, completion(kGoodAnswer)});
  Result<VlmClient> c = VlmClient::create(params(2.0, 1));
  ASSERT_TRUE(c.ok());
  EXPECT_TRUE(c->query(coffeeCan()).ok());
  EXPECT_EQ(c->attempts(), 2);
  server.push({401, R"({"error": {"message": "bad key"}})"});
  server.push({200, completion(kGoodAnswer)});
  Result<PhysicalPrior> p = c->query(coffeeCan());
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message.find("401"), std::string::npos);
  EXPECT_EQ(c->attempts(), 3);  // no retry on 401
}

TEST_F(VlmClientTest, OutOfRangeAnswersFallBackToTheKnowledgeBase) {
  const std::string absurd =
      R"({"beta": 0.8, "alpha": [1, 1, 1], "density_kg_m3": 150000, "rationale": "neutron star"})";
  server.push({200, completion(absurd)});
  server.push({200, completion(absurd)});
  Result<VlmClient> c = VlmClient::create(params(2.0, 1));
  ASSERT_TRUE(c.ok());
  const PhysicalPriorEstimator est(kb(), std::make_unique<VlmClient>(std::move(c).value()));
  std::string why;
  const PhysicalPrior p = est.estimate(coffeeCan(), &why);
  EXPECT_EQ(p.backend, "knowledge_base");
  EXPECT_GE(p.density_kg_m3, 280.0);
  EXPECT_LE(p.density_kg_m3, 420.0);
  EXPECT_NE(why.find("implausible"), std::string::npos) << why;
  EXPECT_NE(p.rationale.find("VLM failed"), std::string::npos);
}

TEST_F(VlmClientTest, ASlowServerTimesOutAndFallsBack) {
  server.push({200, completion(kGoodAnswer), 3.0});
  Result<VlmClient> c = VlmClient::create(params(0.3, 0));
  ASSERT_TRUE(c.ok());
  const PhysicalPriorEstimator est(kb(), std::make_unique<VlmClient>(std::move(c).value()));
  std::string why;
  const PhysicalPrior p = est.estimate(coffeeCan(), &why);
  EXPECT_EQ(p.backend, "knowledge_base");
  EXPECT_NE(why.find("request failed"), std::string::npos) << why;
}

TEST_F(VlmClientTest, AnOverlongReplyIsRefusedAndFallsBack) {
  // A well-formed answer padded past the reply limit: refused before it is parsed.
  const std::string padded =
      completion(kGoodAnswer).insert(1, "\"pad\": \"" + std::string(4096, 'x') + "\", ");
  server.push({200, padded});
  VlmParams pr = params(2.0, 0);
  pr.max_reply_bytes = 2048;
  Result<VlmClient> c = VlmClient::create(pr);
  ASSERT_TRUE(c.ok());
  const PhysicalPriorEstimator est(kb(), std::make_unique<VlmClient>(std::move(c).value()));
  std::string why;
  const PhysicalPrior p = est.estimate(coffeeCan(), &why);
  EXPECT_EQ(p.backend, "knowledge_base");
  EXPECT_NE(why.find("longer than 2048 bytes"), std::string::npos) << why;
  // Under the limit the same answer is taken.
  server.push({200, padded});
  pr.max_reply_bytes = 1u << 20;
  Result<VlmClient> big = VlmClient::create(pr);
  ASSERT_TRUE(big.ok());
  EXPECT_TRUE(big->query(coffeeCan()).ok());
  pr.max_reply_bytes = 10;
  EXPECT_FALSE(VlmClient::create(pr).ok());
}

TEST_F(VlmClientTest, HttpsSpeaksTlsOrFails) {
  // https:// to a peer that speaks no TLS (this plain-HTTP server) fails: no answer is taken.
  server.push({200, completion(kGoodAnswer)});
  VlmParams pr = params(2.0, 0);
  pr.base_url = "https" + server.baseUrl().substr(4);
  Result<VlmClient> c = VlmClient::create(pr);
  ASSERT_TRUE(c.ok());
  Result<PhysicalPrior> p = c->query(coffeeCan());
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message.find("request failed"), std::string::npos) << p.error().message;
}

TEST_F(VlmClientTest, UnreachableServerFallsBack) {
  VlmParams pr = params(0.5, 0);
  pr.base_url = "http://127.0.0.1:1/v1";
  Result<VlmClient> c = VlmClient::create(pr);
  ASSERT_TRUE(c.ok());
  const PhysicalPriorEstimator est(kb(), std::make_unique<VlmClient>(std::move(c).value()));
  EXPECT_EQ(est.estimate(coffeeCan()).backend, "knowledge_base");
}

TEST_F(VlmClientTest, TheKeyIsRequiredAndNeverInAnError) {
  VlmParams pr = params();
  pr.api_key_env = "FLYAWARE_TEST_UNSET_KEY_VAR";
  ::unsetenv("FLYAWARE_TEST_UNSET_KEY_VAR");
  Result<VlmClient> none = VlmClient::create(pr);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("FLYAWARE_TEST_UNSET_KEY_VAR"), std::string::npos);
  // From a file.
  const std::string key_file = ::testing::TempDir() + "/vlm_key";
  std::ofstream(key_file) << "sk-from-file-456\n";
  pr.api_key_file = key_file;
  Result<VlmClient> c = VlmClient::create(pr);
  ASSERT_TRUE(c.ok()) << c.error().message;
  server.push({403, R"({"error": {"message": "forbidden"}})"});
  Result<PhysicalPrior> p = c->query(coffeeCan());
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().message.find("sk-from-file-456"), std::string::npos);
  EXPECT_NE(server.requests().back().head.find("Bearer sk-from-file-456"), std::string::npos);
  // A server that echoes the key in its error (as real APIs do for a wrong key): redacted.
  for (int attempt = 0; attempt < 2; ++attempt)  // the first answer and its retry
    server.push({200, R"({"error": {"message": "Incorrect API key provided: sk-from-file-456"}})"});
  Result<PhysicalPrior> echoed = c->query(coffeeCan());
  ASSERT_FALSE(echoed.ok());
  EXPECT_EQ(echoed.error().message.find("sk-from-file-456"), std::string::npos)
      << echoed.error().message;
  EXPECT_NE(echoed.error().message.find("Incorrect API key provided: ***"), std::string::npos)
      << echoed.error().message;
  pr.api_key_file = "/nonexistent/key";
  Result<VlmClient> missing = VlmClient::create(pr);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("api_key_file"), std::string::npos);
}

TEST(VlmParamsTest, BadConfigNamesTheKey) {
  VlmParams p;
  p.prompt_template_file = kTemplate;
  EXPECT_TRUE(p.validate().empty());
  p.base_url = "ftp://x";
  EXPECT_NE(p.validate().find("base_url"), std::string::npos);
  p.base_url = "http://x";
  p.timeout_s = -1;
  EXPECT_NE(p.validate().find("timeout_s"), std::string::npos);
  p.timeout_s = 1;
  p.retries = 9;
  EXPECT_NE(p.validate().find("retries"), std::string::npos);
}

}  // namespace
}  // namespace flyaware::perception

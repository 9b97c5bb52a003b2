// physical_prior_server: the EstimatePhysicalPrior service (paper Sec. III-A-3). Two backends:
//   ~backend knowledge_base (default): config/knowledge_base.yaml, offline;
//   ~backend vlm: an OpenAI-compatible chat-completions API (~base_url, ~model, the key from the
//     environment variable ~api_key_env or the file ~api_key_file, ~timeout_s, ~retries, the
//     prompt template ~prompt_template_file), falling back to the knowledge base on a failed,
//     malformed or physically absurd answer.
// Bad required config refuses to start with a message that names the parameter. The API key is
// never logged.
#include <ros/ros.h>

#include <memory>

#include "flyaware/EstimatePhysicalPrior.h"
#include "flyaware/perception/physical_prior.h"
#include "flyaware/perception/presense.h"
#include "flyaware/ros/conversions.h"
#include "flyaware/ros/node_nodelet.h"
#include "flyaware/ros/perception_conversions.h"

namespace flyaware {
namespace {

using perception::KnowledgeBase;
using perception::PhysicalPrior;
using perception::PhysicalPriorEstimator;
using perception::PriorQuery;
using perception::VlmClient;
using perception::VlmParams;

Result<std::unique_ptr<PhysicalPriorEstimator>> fromParams(const ros::NodeHandle& pnh);

class PriorServer {
 public:
  PriorServer(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : PriorServer(nh, orConfigError(fromParams(pnh))) {}
  PriorServer(ros::NodeHandle& nh, std::unique_ptr<PhysicalPriorEstimator> est)
      : est_(std::move(est)) {
    srv_ = nh.advertiseService("estimate_physical_prior", &PriorServer::onRequest, this);
  }

 private:
  bool onRequest(EstimatePhysicalPrior::Request& req, EstimatePhysicalPrior::Response& res) {
    PriorQuery q;
    q.description = req.description;
    q.size_m = toEigen(req.size_m);
    if (!req.shape_hint.empty()) {
      Result<ShapeClass> s = parseShape(req.shape_hint);
      if (!s) {
        res.success = false;
        res.message = "shape_hint: " + s.error().message;
        return true;
      }
      q.shape = *s;
    }
    if (!q.size_m.allFinite() || (q.size_m.array() <= 0.0).any()) {
      res.success = false;
      res.message = "size_m must be three positive finite extents";
      return true;
    }
    if (req.crop.encoding == "rgb8" || req.crop.encoding == "bgr8") {
      perception::RgbImage img;
      img.width = static_cast<int>(req.crop.width);
      img.height = static_cast<int>(req.crop.height);
      if (req.crop.step == 3 * req.crop.width &&
          req.crop.data.size() == static_cast<std::size_t>(req.crop.step) * req.crop.height) {
        img.rgb = req.crop.data;
        if (req.crop.encoding == "bgr8")
          for (std::size_t i = 0; i + 2 < img.rgb.size(); i += 3)
            std::swap(img.rgb[i], img.rgb[i + 2]);
        q.crop_png = perception::encodePng(img);
      }
    }
    std::string why;
    toPriorResponse(est_->estimate(q, &why), &res);
    res.message = why;
    if (!why.empty())
      ROS_WARN("physical_prior_server: %s", why.c_str());
    return true;
  }

  std::unique_ptr<PhysicalPriorEstimator> est_;
  ros::ServiceServer srv_;
};

// The estimator from the private parameters, or an error naming the parameter.
Result<std::unique_ptr<PhysicalPriorEstimator>> fromParams(const ros::NodeHandle& pnh) {
  const std::string root = FLYAWARE_SOURCE_DIR;
  std::string kb_file = root + "/config/knowledge_base.yaml";
  pnh.param("knowledge_base_file", kb_file, kb_file);
  Result<KnowledgeBase> kb = KnowledgeBase::load(kb_file);
  if (!kb)
    return makeError(
        ErrorCode::kInvalidArgument,
        "parameter '" + pnh.resolveName("knowledge_base_file") + "': " + kb.error().message);
  std::string backend = "knowledge_base";
  pnh.param("backend", backend, backend);
  std::unique_ptr<VlmClient> vlm;
  if (backend == "vlm") {
    VlmParams v;
    v.prompt_template_file = root + "/config/prompts/physical_prior_v1.txt";
    pnh.param("base_url", v.base_url, v.base_url);
    pnh.param("model", v.model, v.model);
    pnh.param("api_key_env", v.api_key_env, v.api_key_env);
    pnh.param("api_key_file", v.api_key_file, v.api_key_file);
    pnh.param("prompt_template_file", v.prompt_template_file, v.prompt_template_file);
    pnh.param("timeout_s", v.timeout_s, v.timeout_s);
    pnh.param("retries", v.retries, v.retries);
    if (const std::string e = v.validate(); !e.empty()) {
      const std::string key = e.substr(0, e.find(' '));
      return makeError(ErrorCode::kInvalidArgument,
                       "parameter '" + pnh.resolveName(key) + "': " + e);
    }
    Result<VlmClient> c = VlmClient::create(v);
    if (!c)
      return makeError(ErrorCode::kInvalidArgument, c.error().message);
    vlm = std::make_unique<VlmClient>(std::move(c).value());
    ROS_INFO("physical_prior_server: VLM backend %s (model %s), knowledge-base fallback",
             v.base_url.c_str(), v.model.c_str());
  } else if (backend != "knowledge_base") {
    return makeError(ErrorCode::kInvalidArgument, "parameter '" + pnh.resolveName("backend") +
                                                      "' must be knowledge_base or vlm, not '" +
                                                      backend + "'");
  }
  return std::make_unique<PhysicalPriorEstimator>(std::move(kb).value(), std::move(vlm));
}

}  // namespace
}  // namespace flyaware

FLYAWARE_NODE(flyaware::PriorServer, PhysicalPriorServer, "physical_prior_server", 1)

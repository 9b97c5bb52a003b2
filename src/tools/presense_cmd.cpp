#include "presense_cmd.h"

#include <cmath>

#include "flyaware/perception/cloud_io.h"
#include "flyaware/perception/presense.h"

#ifndef FLYAWARE_SOURCE_DIR
#define FLYAWARE_SOURCE_DIR "."
#endif

namespace flyaware::cli {

using nlohmann::json;
using namespace flyaware::perception;

namespace {

json vec(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

json mat(const Eigen::Matrix3d& m) {
  json rows = json::array();
  for (int i = 0; i < 3; ++i)
    rows.push_back(json::array({m(i, 0), m(i, 1), m(i, 2)}));
  return rows;
}

template <typename T>
T need(Result<T> r) {
  if (!r)
    throw InputError(r.error().message);
  return std::move(r).value();
}

}  // namespace

json presenseCmd(const Args& args) {
  args.allowOnly({"color", "depth", "intrinsics", "depth-scale", "cloud", "prompt", "up", "config",
                  "knowledge-base", "mask-server", "mask-server-timeout"});
  const std::string prompt = args.text("prompt");
  ColorCloud cloud;
  if (args.has("cloud")) {
    if (args.has("color") || args.has("depth"))
      throw InputError("give either --cloud or --color/--depth, not both");
    cloud = need(loadPcd(args.text("cloud")));
  } else {
    if (!args.has("color") || !args.has("depth") || !args.has("intrinsics"))
      throw InputError(
          "presense needs --color PNG --depth PNG --intrinsics fx,fy,cx,cy (or --cloud PCD)");
    const std::vector<double> k = args.numbers("intrinsics", 4);
    const double scale = args.has("depth-scale") ? args.number("depth-scale") : 0.001;
    cloud = need(loadRgbdPng(args.text("color"), args.text("depth"),
                             PinholeIntrinsics{k[0], k[1], k[2], k[3]}, scale));
  }
  const std::string root = FLYAWARE_SOURCE_DIR;
  const PresenseParams params = need(loadPresenseParams(
      args.has("config") ? args.text("config") : root + "/config/presensing.yaml"));
  KnowledgeBase kb =
      need(KnowledgeBase::load(args.has("knowledge-base") ? args.text("knowledge-base")
                                                          : root + "/config/knowledge_base.yaml"));
  const PhysicalPriorEstimator estimator(std::move(kb), nullptr);
  std::optional<Eigen::Vector3d> up;
  if (args.has("up")) {
    up = args.vector3("up");
    if (up->norm() < 1e-9)
      throw InputError("--up must be a non-zero direction");
  }
  MaskSource mask_server;
  if (args.has("mask-server")) {
    MaskServerParams mp;
    mp.base_url = args.text("mask-server");
    if (args.has("mask-server-timeout"))
      mp.timeout_s = args.number("mask-server-timeout");
    Result<MaskClient> client = MaskClient::create(mp);
    if (!client)
      throw InputError("--mask-server: " + client.error().message);
    mask_server = [c = std::move(client).value()](const RgbImage& img, const std::string& p) {
      return c.segment(img, p);
    };
  }
  const ObjectEstimateData r = presense(
      cloud, prompt, params, [&](const PriorQuery& q) { return estimator.estimate(q); }, up,
      mask_server);
  const Detection& d = r.detection;
  json out;
  out["found"] = d.found;
  out["prompt"] = prompt;
  out["answered_by"] = r.answered_by;
  if (!r.mask_server_error.empty())
    out["mask_server_error"] = r.mask_server_error;
  out["latency_ms"] = r.latency_ms;
  out["candidates"] = d.candidates;
  out["all_candidates"] = json::array();
  for (const CandidateSummary& c : d.all) {
    json colors = json::object();
    for (const auto& [name, share] : c.color_shares)
      colors[name] = share;
    out["all_candidates"].push_back({{"label", c.label},
                                     {"center", vec(c.center_m)},
                                     {"size", vec(c.size_m)},
                                     {"probability", c.probability},
                                     {"points", c.points},
                                     {"colors", colors}});
  }
  if (!d.found) {
    out["reason"] = d.reason;
    return out;
  }
  const OrientedBox& b = d.fit.box;
  out["box"] = {{"center", vec(b.center_m)},
                {"size", vec(b.size_m)},
                {"rotation", mat(b.rotation)},
                {"frame", "camera_optical"}};
  out["shape"] = shapeName(d.fit.shape);
  out["shape_scores"] = {
      {"box", d.fit.scores.box},       {"cylinder", d.fit.scores.cylinder},
      {"sphere", d.fit.scores.sphere}, {"rectangularity", d.fit.scores.rectangularity},
      {"handle", d.fit.scores.handle}, {"open", d.fit.scores.open}};
  out["cylinder_radius"] = d.fit.cylinder_radius_m;
  out["top_face"] = d.fit.top_face;
  out["lying"] = d.fit.lying;
  out["label"] = d.label;
  out["confidence"] = d.confidence;
  out["alternatives"] = json::array();
  for (std::size_t k = 0; k < d.alternatives.size(); ++k)
    out["alternatives"].push_back(
        {{"label", d.alternatives[k]}, {"confidence", d.alternative_confidences[k]}});
  out["support_plane"] = {{"normal", vec(d.plane.normal)}, {"offset", d.plane.offset}};
  out["prior"] = {
      {"density", r.prior.density_kg_m3},
      {"density_range", json::array({r.prior.density_min_kg_m3, r.prior.density_max_kg_m3})},
      {"beta", r.prior.beta},
      {"alpha", vec(r.prior.alpha)},
      {"confidence", r.prior.confidence},
      {"rationale", r.prior.rationale},
      {"source", r.prior.backend}};
  out["volume"] = r.mass_properties.volume_m3;
  out["mass"] = r.mass_properties.mass_kg;
  out["mass_stddev"] = r.mass_stddev_kg;
  out["inertia"] = mat(r.mass_properties.inertia_kg_m2);
  return out;
}

json physicalPriorCmd(const Args& args) {
  args.allowOnly({"description", "size", "shape", "knowledge-base"});
  const std::string description = args.text("description");
  if (description.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError("--description must name the object");
  const Eigen::Vector3d size = args.vector3("size");
  if ((size.array() <= 0.0).any())
    throw InputError("--size must be three positive extents l,w,h [m]");
  if (!args.has("shape"))
    throw InputError("physical-prior needs --shape box|cylinder|sphere");
  const std::string root = FLYAWARE_SOURCE_DIR;
  KnowledgeBase kb =
      need(KnowledgeBase::load(args.has("knowledge-base") ? args.text("knowledge-base")
                                                          : root + "/config/knowledge_base.yaml"));
  PriorQuery q;
  q.description = description;
  q.shape = need(parseShape(args.text("shape")));
  q.size_m = size;
  // The physical_prior_server's estimator, without a VLM.
  const PhysicalPriorEstimator estimator(std::move(kb), nullptr);
  std::string error;
  const PhysicalPrior p = estimator.estimate(q, &error);
  if (!error.empty())
    throw InputError(error);
  const ObjectPrior eq3 = need(objectPrior(q.size_m, p.density_kg_m3, p.beta, p.alpha));  // Eq. (3)
  json matched = json::array();
  for (const PriorMatch& m : p.matched)
    matched.push_back({{"entry", m.entry}, {"words", m.words}, {"role", m.role}});
  return {{"density_kg_m3", p.density_kg_m3},
          {"density_range_kg_m3", json::array({p.density_min_kg_m3, p.density_max_kg_m3})},
          {"beta", p.beta},
          {"alpha", vec(p.alpha)},
          {"volume_m3", eq3.volume_m3},
          {"mass_kg", eq3.mass_kg},
          {"mass_stddev_kg", priorMassStddevKg(p, eq3.volume_m3)},
          {"inertia_kg_m2", mat(eq3.inertia_kg_m2)},
          {"matched", matched},
          {"confidence", p.confidence},
          {"rationale", p.rationale},
          {"source", p.source}};
}

}  // namespace flyaware::cli

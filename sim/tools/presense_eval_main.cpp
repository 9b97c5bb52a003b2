// flyaware_presense_eval: pre-sensing against exact ground truth on simulator renders of the
// object set (the evaluation): each object on the table, seen from 0.5 to 3 m at several
// yaw angles, with sensor noise. Size accuracy per view is the mean over l, w, h of
// 1 - |estimate - truth| / truth (0 when not found); mass uses the offline knowledge base.
// With --scenes clutter, cluttered tabletops instead (sim/include/flyaware/sim/clutter_views.h):
// per view, each object an unambiguous attribute prompt names (at most two per view) is a target;
// it is grounded when the estimated box's centre lies within the target's footprint (grown by
// 2 cm); size and shape accuracy are taken on the grounded ones. A target missed carries the
// object the estimate landed on (`picked`) and the ranked candidates. Prints one JSON object.
// Usage:
//   flyaware_presense_eval [--objects a,b] [--distances 0.5,1] [--yaws 0,30] [--seed N]
//                          [--save-dir DIR] [--config FILE]
//   flyaware_presense_eval --scenes clutter [--views 300] [--seed N] [--save-dir DIR]
//                          [--config FILE]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "flyaware/perception/cloud_io.h"
#include "flyaware/perception/presense.h"
#include "flyaware/sim/clutter_views.h"
#include "flyaware/sim/presense_views.h"
#include "flyaware/sim/sim_config_yaml.h"

using nlohmann::json;
using namespace flyaware;

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string t; std::getline(ss, t, ',');)
    if (!t.empty())
      out.push_back(t);
  return out;
}

double median(std::vector<double> v) {
  if (v.empty())
    return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v)
    s += x;
  return v.empty() ? NAN : s / v.size();
}

// Size accuracy: the mean over l, w, h of 1 - |estimate - truth| / truth (l >= w).
double sizeAccuracy(const Eigen::Vector3d& est, Eigen::Vector3d truth) {
  if (truth.x() < truth.y())
    std::swap(truth.x(), truth.y());
  double acc = 0.0;
  for (int k = 0; k < 3; ++k)
    acc += std::max(0.0, 1.0 - std::fabs(est[k] - truth[k]) / truth[k]) / 3.0;
  return acc;
}

// "red and white can", "blue can lying": an object's colours, noun and pose.
std::string describe(const sim::ClutterObject& o) {
  return (o.colors.size() > 1 ? o.colors[0] + " and " + o.colors[1] : o.colors[0]) + " " + o.noun +
         (o.lying ? " lying" : "");
}

// Whether a world point lies within an object's footprint grown by `margin` [m].
bool inFootprint(const sim::ClutterObject& o, const Eigen::Vector3d& p, double margin) {
  const Eigen::Vector2d d = p.head<2>() - o.center_world_m.head<2>();
  if (o.shape == ShapeClass::kCylinder && !o.lying)
    return d.norm() <= 0.5 * o.size_m.x() + margin;
  // A box's length, and a lying cylinder's axis, lie along its yaw.
  const Eigen::Vector2d a(std::cos(o.yaw_rad), std::sin(o.yaw_rad)), b(-a.y(), a.x());
  return std::fabs(a.dot(d)) <= 0.5 * o.size_m.x() + margin &&
         std::fabs(b.dot(d)) <= 0.5 * o.size_m.y() + margin;
}

// The object whose box holds a world point (its footprint, its height + 2 cm), or -1.
int objectAt(const sim::ClutterView& view, const Eigen::Vector3d& p) {
  for (int j = 0; j < static_cast<int>(view.objects.size()); ++j) {
    const sim::ClutterObject& q = view.objects[j];
    if (inFootprint(q, p, 0.0) &&
        std::fabs(p.z() - q.center_world_m.z()) <= 0.5 * q.size_m.z() + 0.02)
      return j;
  }
  return -1;
}

int clutterEval(std::uint64_t seed, int views, const perception::PresenseParams& params,
                const perception::PhysicalPriorEstimator& estimator, const std::string& save_dir) {
  struct Tally {
    int targets = 0, grounded = 0, shape_ok = 0;
    std::vector<double> size;
  };
  std::map<std::string, Tally> per_type;
  Tally all;
  std::vector<double> latency;
  json detail = json::array();
  for (int v = 0; v < views; ++v) {
    Result<sim::ClutterView> view = sim::renderClutterView(seed + v);
    if (!view) {
      std::fprintf(stderr, "error: %s\n", view.error().message.c_str());
      return 1;
    }
    if (!save_dir.empty()) {
      const std::string base = save_dir + "/clutter_" + std::to_string(v);
      perception::saveRgbdPng(view->cloud, base + "_color.png", base + "_depth.png");
    }
    int asked = 0;
    for (int t = 0; t < static_cast<int>(view->objects.size()) && asked < 2; ++t) {
      const std::string prompt = sim::clutterPrompt(*view, t);
      if (prompt.empty())
        continue;
      ++asked;
      const sim::ClutterObject& o = view->objects[t];
      const perception::ObjectEstimateData r =
          perception::presense(view->cloud, prompt, params, estimator, view->up_optical);
      latency.push_back(r.latency_ms);
      json rec = {{"view", v},
                  {"scene_type", view->scene_type},
                  {"prompt", prompt},
                  {"objects", view->objects.size()},
                  {"found", r.detection.found},
                  {"target", describe(o) + (o.on_other ? " on another" : "")},
                  {"target_size", {o.size_m.x(), o.size_m.y(), o.size_m.z()}},
                  {"target_visible_px", o.visible_px}};
      bool hit = false;
      Tally& tt = per_type[view->scene_type];
      ++tt.targets;
      ++all.targets;
      if (r.detection.found) {
        const Eigen::Vector3d c = view->T_world_optical * r.detection.fit.box.center_m;
        hit = inFootprint(o, c, 0.02);
        // The object the estimate landed on, when it is not the target: the failure's kind.
        if (const int j = objectAt(*view, c); !hit && j >= 0)
          rec["picked"] = describe(view->objects[j]);
        rec["label"] = r.detection.label;
        rec["size"] = {r.detection.fit.box.size_m.x(), r.detection.fit.box.size_m.y(),
                       r.detection.fit.box.size_m.z()};
        rec["top_face"] = r.detection.fit.top_face;
        rec["open_share"] = std::round(100 * r.detection.fit.scores.open) / 100;
        if (hit) {
          const double acc = sizeAccuracy(r.detection.fit.box.size_m, o.size_m);
          const bool shape = r.detection.fit.shape == o.shape;
          for (Tally* x : {&tt, &all}) {
            ++x->grounded;
            x->size.push_back(acc);
            x->shape_ok += shape ? 1 : 0;
          }
          rec["size_accuracy"] = acc;
        }
      } else {
        rec["reason"] = r.detection.reason;
      }
      rec["grounded"] = hit;
      if (!hit) {
        // The candidates as the grounding ranked them, and the object each lies on.
        json cands = json::array();
        for (const perception::CandidateSummary& cs : r.detection.all) {
          const int j = objectAt(*view, view->T_world_optical * cs.center_m);
          const std::string on = j >= 0 ? describe(view->objects[j]) : "";
          json shares = json::object();
          for (const auto& [name, f] : cs.color_shares)
            if (f >= 0.05)
              shares[name] = std::round(100 * f) / 100;
          cands.push_back({{"label", cs.label},
                           {"p", std::round(1000 * cs.probability) / 1000},
                           {"size", {cs.size_m.x(), cs.size_m.y(), cs.size_m.z()}},
                           {"colors", shares},
                           {"on", on}});
        }
        rec["candidates"] = cands;
      }
      detail.push_back(rec);
    }
  }
  auto summary = [](const Tally& t) {
    return json{{"targets", t.targets},
                {"grounding_accuracy", t.targets ? double(t.grounded) / t.targets : 0.0},
                {"size_accuracy", t.size.empty() ? 0.0 : mean(t.size)},
                {"shape_accuracy", t.grounded ? double(t.shape_ok) / t.grounded : 0.0}};
  };
  json types = json::object();
  for (const auto& [k, t] : per_type)
    types[k] = summary(t);
  json out = summary(all);
  out["scenes"] = "clutter";
  out["views"] = views;
  out["seed"] = seed;
  out["latency_ms_median"] = median(latency);
  out["per_scene_type"] = types;
  out["detail"] = detail;
  std::cout << out.dump() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> objects = {"solid_plastic_box", "tissue_box", "mouse_box",
                                      "cardboard_box",     "coffee_can", "candy_can",
                                      "extinguisher_box",  "coke_can"};
  std::vector<double> distances = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0};
  std::vector<double> yaws_deg = {0.0, 30.0, 60.0};
  std::uint64_t seed = 1;
  std::string save_dir, config, scenes;
  int clutter_views = 300;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--objects") {
      objects = split(v);
    } else if (k == "--distances") {
      distances.clear();
      for (const std::string& t : split(v))
        distances.push_back(std::stod(t));
    } else if (k == "--yaws") {
      yaws_deg.clear();
      for (const std::string& t : split(v))
        yaws_deg.push_back(std::stod(t));
    } else if (k == "--seed") {
      seed = std::stoull(v);
    } else if (k == "--save-dir") {
      save_dir = v;
    } else if (k == "--config") {
      config = v;
    } else if (k == "--scenes") {
      scenes = v;
    } else if (k == "--views") {
      clutter_views = std::stoi(v);
    } else {
      std::fprintf(stderr, "error: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  const std::string root = sim::packageRoot();
  Result<perception::PresenseParams> params =
      perception::loadPresenseParams(config.empty() ? root + "/config/presensing.yaml" : config);
  Result<perception::KnowledgeBase> kb =
      perception::KnowledgeBase::load(root + "/config/knowledge_base.yaml");
  if (!params || !kb) {
    std::fprintf(stderr, "error: %s\n", (!params ? params.error() : kb.error()).message.c_str());
    return 2;
  }
  const perception::PhysicalPriorEstimator estimator(std::move(kb).value(), nullptr);
  if (!scenes.empty()) {
    if (scenes != "clutter" || clutter_views < 1) {
      std::fprintf(stderr, "error: --scenes takes clutter, --views a positive count\n");
      return 2;
    }
    return clutterEval(seed, clutter_views, *params, estimator, save_dir);
  }
  json views = json::array();
  std::vector<double> acc_all, mass_err, latency;
  std::map<std::string, std::vector<double>> acc_obj, mass_obj;
  std::map<double, std::vector<double>> acc_dist;
  int shape_ok = 0, found = 0, n = 0;
  std::uint64_t view_seed = seed;
  for (const std::string& obj : objects) {
    for (double d : distances) {
      for (double yaw : yaws_deg) {
        sim::ViewSpec spec;
        spec.object = obj;
        spec.distance_m = d;
        spec.object_yaw_rad = yaw * M_PI / 180.0;
        spec.seed = view_seed++;
        Result<sim::RenderedView> v = sim::renderObjectView(spec);
        if (!v) {
          std::fprintf(stderr, "error: %s\n", v.error().message.c_str());
          return 1;
        }
        if (!save_dir.empty()) {
          std::ostringstream base;
          base << save_dir << "/" << obj << "_" << d << "m_" << yaw << "deg";
          perception::saveRgbdPng(v->cloud, base.str() + "_color.png", base.str() + "_depth.png");
        }
        const perception::ObjectEstimateData r =
            perception::presense(v->cloud, v->description, *params, estimator, v->up_optical);
        Eigen::Vector3d truth = v->truth.size_m;
        if (truth.x() < truth.y())
          std::swap(truth.x(), truth.y());
        const double true_mass = v->truth.mass_kg;
        double acc = 0.0, m_err = NAN, c_err = NAN;
        json rec = {{"object", obj},
                    {"distance_m", d},
                    {"yaw_deg", yaw},
                    {"found", r.detection.found},
                    {"truth_size", {truth.x(), truth.y(), truth.z()}}};
        if (r.detection.found) {
          const Eigen::Vector3d est = r.detection.fit.box.size_m;
          for (int k = 0; k < 3; ++k)
            acc += std::max(0.0, 1.0 - std::fabs(est[k] - truth[k]) / truth[k]) / 3.0;
          m_err = (r.mass_properties.mass_kg - true_mass) / true_mass;
          const Eigen::Vector3d c_world = v->T_world_optical * r.detection.fit.box.center_m;
          c_err = (c_world - v->center_world_m).norm();
          const bool shape =
              std::string(flyaware::shapeName(r.detection.fit.shape)) == v->truth.shape;
          shape_ok += shape ? 1 : 0;
          ++found;
          rec["size"] = {est.x(), est.y(), est.z()};
          rec["shape"] = flyaware::shapeName(r.detection.fit.shape);
          rec["shape_correct"] = shape;
          rec["label"] = r.detection.label;
          rec["confidence"] = r.detection.confidence;
          rec["mass_kg"] = r.mass_properties.mass_kg;
          rec["mass_error"] = m_err;
          rec["center_error_m"] = c_err;
          rec["rectangularity"] = r.detection.fit.scores.rectangularity;
          mass_err.push_back(std::fabs(m_err));
          mass_obj[obj].push_back(std::fabs(m_err));
        } else {
          rec["reason"] = r.detection.reason;
        }
        rec["size_accuracy"] = acc;
        rec["latency_ms"] = r.latency_ms;
        acc_all.push_back(acc);
        acc_obj[obj].push_back(acc);
        acc_dist[d].push_back(acc);
        latency.push_back(r.latency_ms);
        views.push_back(rec);
        ++n;
      }
    }
  }
  json per_obj = json::object(), per_dist = json::object();
  std::vector<double> obj_means;
  for (const auto& [o, a] : acc_obj) {
    per_obj[o] = {{"size_accuracy", mean(a)}, {"mass_error_median", median(mass_obj[o])}};
    obj_means.push_back(mean(a));
  }
  for (const auto& [dd, a] : acc_dist) {
    std::ostringstream k;
    k << dd;
    per_dist[k.str()] = mean(a);
  }
  json out = {{"views", n},
              {"found_rate", static_cast<double>(found) / std::max(1, n)},
              {"size_accuracy", mean(obj_means)},
              {"shape_accuracy", found ? static_cast<double>(shape_ok) / found : 0.0},
              {"mass_error_median", median(mass_err)},
              {"latency_ms_median", median(latency)},
              {"seed", seed},
              {"per_object", per_obj},
              {"per_distance", per_dist},
              {"paper_size_accuracy", 0.906},
              {"detail", views}};
  std::cout << out.dump() << std::endl;
  return 0;
}

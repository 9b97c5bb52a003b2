// Pre-sensing latency (make bench): segmentation plus box fit of one 640x480 RGB-D frame, on
// simulator renders of the coffee can at 1 m and 3 m and on the real PCL mug scan, and the full
// pre-sensing (with the knowledge-base prior and Eq. 3) on a render and on each real RealSense
// frame of ../shared/data/real_rgbd (its annotated prompts in turn). The budget is 100 ms per
// real frame on this 2-core machine. The baseline, measured in the same run, is the
// back-projection of the frame to a cloud: the least any pipeline pays per frame.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flyaware/perception/cloud_io.h"
#include "flyaware/perception/presense.h"
#include "flyaware/sim/presense_views.h"

namespace {

using namespace flyaware;

struct Frames {
  perception::PresenseParams params;
  sim::RenderedView near, far;
  perception::ColorCloud mug;
  std::vector<std::uint16_t> depth_mm;
  std::vector<std::uint8_t> rgb;
};

const Frames& frames() {
  static const Frames f = [] {
    Frames f;
    f.params =
        perception::loadPresenseParams(FLYAWARE_SOURCE_DIR "/config/presensing.yaml").value();
    for (auto [view, d] : {std::pair{&f.near, 1.0}, std::pair{&f.far, 3.0}}) {
      sim::ViewSpec s;
      s.object = "coffee_can";
      s.distance_m = d;
      Result<sim::RenderedView> v = sim::renderObjectView(s);
      if (!v) {
        std::fprintf(stderr, "render failed: %s\n", v.error().message.c_str());
        std::exit(1);
      }
      *view = std::move(v).value();
    }
    Result<perception::ColorCloud> mug =
        perception::loadPcd(FLYAWARE_SHARED_DATA_DIR "/pcl/table_scene_mug_stereo_textured.pcd");
    if (mug)
      f.mug = std::move(mug).value();
    for (std::size_t i = 0; i < f.near.cloud.size(); ++i) {
      const float z = f.near.cloud.xyz[i].z();
      f.depth_mm.push_back(std::isfinite(z) ? static_cast<std::uint16_t>(1000.0f * z) : 0);
      f.rgb.insert(f.rgb.end(), f.near.cloud.rgb[i].begin(), f.near.cloud.rgb[i].end());
    }
    return f;
  }();
  return f;
}

void BM_Baseline_BackProject(benchmark::State& state) {
  const Frames& f = frames();
  for (auto _ : state)
    benchmark::DoNotOptimize(
        perception::cloudFromRgbd(640, 480, f.rgb, f.depth_mm, 0.001, f.near.cloud.intrinsics));
}
BENCHMARK(BM_Baseline_BackProject)->Unit(benchmark::kMillisecond);

void detect(benchmark::State& state, const perception::ColorCloud& cloud,
            const std::optional<Eigen::Vector3d>& up, const char* prompt) {
  for (auto _ : state) {
    const perception::Detection d = perception::detectObject(cloud, prompt, frames().params, up);
    if (!d.found)
      state.SkipWithError(d.reason.c_str());
    benchmark::DoNotOptimize(d.fit.box.size_m);
  }
}

void BM_SegmentAndFit_Sim1m(benchmark::State& state) {
  detect(state, frames().near.cloud, frames().near.up_optical, "the red can");
}
BENCHMARK(BM_SegmentAndFit_Sim1m)->Unit(benchmark::kMillisecond);

void BM_SegmentAndFit_Sim3m(benchmark::State& state) {
  detect(state, frames().far.cloud, frames().far.up_optical, "the red can");
}
BENCHMARK(BM_SegmentAndFit_Sim3m)->Unit(benchmark::kMillisecond);

void BM_SegmentAndFit_RealMugNoGravity(benchmark::State& state) {
  if (frames().mug.size() == 0) {
    state.SkipWithError("mug PCD not found");
    return;
  }
  detect(state, frames().mug, std::nullopt, "the mug");
}
BENCHMARK(BM_SegmentAndFit_RealMugNoGravity)->Unit(benchmark::kMillisecond);

const perception::PhysicalPriorEstimator& estimator();

void BM_PresenseWithPrior_Sim1m(benchmark::State& state) {
  const perception::PhysicalPriorEstimator& est = estimator();
  const Frames& f = frames();
  for (auto _ : state)
    benchmark::DoNotOptimize(perception::presense(f.near.cloud, "the red can of coffee beans",
                                                  f.params, est, f.near.up_optical));
}
BENCHMARK(BM_PresenseWithPrior_Sim1m)->Unit(benchmark::kMillisecond);

const perception::PhysicalPriorEstimator& estimator() {
  static const perception::PhysicalPriorEstimator est(
      perception::KnowledgeBase::load(FLYAWARE_SOURCE_DIR "/config/knowledge_base.yaml").value(),
      nullptr);
  return est;
}

struct RealFrame {
  perception::ColorCloud cloud;
  std::vector<std::string> prompts;
};

// The real frames and their prompts (empty when ../shared/data/real_rgbd is missing).
const std::map<std::string, RealFrame>& realFrames() {
  static const std::map<std::string, RealFrame> frames = [] {
    std::map<std::string, RealFrame> out;
    const std::string dir = FLYAWARE_SHARED_DATA_DIR "/real_rgbd/";
    std::ifstream in(dir + "prompts.json");
    if (!in)
      return out;
    const nlohmann::json d = nlohmann::json::parse(in, nullptr, false);
    if (d.is_discarded())
      return out;
    const nlohmann::json& k = d["intrinsics"];
    const perception::PinholeIntrinsics K{k["fx"], k["fy"], k["cx"], k["cy"]};
    for (const nlohmann::json& c : d["cases"]) {
      const std::string f = c["frame"];
      if (!out.count(f)) {
        Result<perception::ColorCloud> cloud = perception::loadRgbdPng(
            dir + f + "-color.png", dir + f + "-depth.png", K, d["depth_unit_m"]);
        if (!cloud)
          continue;
        out[f].cloud = std::move(cloud).value();
      }
      out[f].prompts.push_back(c["prompt"]);
    }
    return out;
  }();
  return frames;
}

void presenseReal(benchmark::State& state, const std::string& frame) {
  const auto it = realFrames().find(frame);
  if (it == realFrames().end()) {
    state.SkipWithError("real frame not found");
    return;
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const std::string& prompt = it->second.prompts[k++ % it->second.prompts.size()];
    benchmark::DoNotOptimize(
        perception::presense(it->second.cloud, prompt, frames().params, estimator()));
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (const char* f : {"000004", "000005", "000006", "000007", "000008"})
    benchmark::RegisterBenchmark((std::string("BM_PresenseReal_") + f).c_str(), presenseReal,
                                 std::string(f))
        ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

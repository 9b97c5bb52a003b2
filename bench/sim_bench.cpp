// Simulator performance (make bench): real-time factor with 1 kHz physics and the 30 Hz
// 640x480 RGB-D camera, render time per frame and physics time per step, headless.
// Prints one JSON object with medians over repetitions; the baseline in the same run is the
// same flight with the camera off (physics + sensors only).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "flyaware/config/platform_yaml.h"
#include "flyaware/sim/hover_controller.h"
#include "flyaware/sim/sim_config_yaml.h"
#include "flyaware/sim/simulator.h"

namespace {

using Clock = std::chrono::steady_clock;
using flyaware::sim::Simulator;

struct Run {
  double rtf = 0, render_ms = 0, physics_us = 0, frames = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Run fly(bool camera, double seconds) {
  const std::string root = flyaware::sim::packageRoot();
  const flyaware::PlatformParams platform =
      flyaware::loadPlatformFile(root + "/config/platform.yaml").value().params;
  flyaware::sim::SimConfig c = flyaware::sim::loadSimConfigFile(root + "/config/sim.yaml").value();
  c.camera.enabled = camera;
  c.initial_position_m = Eigen::Vector3d(2.0, 0.0, 1.2);  // looking at the table and the can
  auto sim = Simulator::create(c, platform).value();
  const flyaware::sim::HoverController ctl(platform.mass_kg, platform.inertia_kg_m2, c.motor);
  Run r;
  double render_s = 0.0, physics_s = 0.0;
  const auto start = Clock::now();
  while (sim->time() < seconds) {
    const auto t0 = Clock::now();
    const flyaware::sim::MocapSample m = sim->mocap();
    const flyaware::sim::ImuSample imu = sim->imu();
    sim->setMotorCommand(ctl.update(m.position_m, m.velocity_m_s, m.orientation, imu.gyro_rad_s,
                                    Eigen::Vector3d(2.0, 0.0, 1.2), 0.0));
    sim->stepTick();
    const auto t1 = Clock::now();
    physics_s += std::chrono::duration<double>(t1 - t0).count();
    if (sim->cameraDue()) {
      auto frame = sim->renderCamera();
      if (!frame) {
        std::fprintf(stderr, "render failed: %s\n", frame.error().message.c_str());
        std::exit(1);
      }
      render_s += std::chrono::duration<double>(Clock::now() - t1).count();
      ++r.frames;
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  r.rtf = sim->time() / wall;
  r.render_ms = r.frames > 0 ? 1e3 * render_s / r.frames : 0.0;
  r.physics_us = 1e6 * physics_s / (sim->time() / sim->physicsTimestep());
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const double seconds = argc > 2 ? std::atof(argv[2]) : 5.0;
  std::vector<double> rtf, render_ms, physics_us, rtf_nocam, physics_us_nocam;
  for (int i = 0; i < reps; ++i) {
    const Run with = fly(true, seconds);
    const Run without = fly(false, seconds);
    rtf.push_back(with.rtf);
    render_ms.push_back(with.render_ms);
    physics_us.push_back(with.physics_us);
    rtf_nocam.push_back(without.rtf);
    physics_us_nocam.push_back(without.physics_us);
  }
  std::printf(
      "{\"repetitions\": %d, \"sim_seconds\": %.1f, \"rtf\": %.3f, \"render_ms_per_frame\": %.2f, "
      "\"physics_us_per_step\": %.2f, \"baseline_rtf_camera_off\": %.3f, "
      "\"baseline_physics_us_per_step\": %.2f, \"rtf_ratio_to_baseline\": %.3f}\n",
      reps, seconds, median(rtf), median(render_ms), median(physics_us), median(rtf_nocam),
      median(physics_us_nocam), median(rtf) / median(rtf_nocam));
  return 0;
}

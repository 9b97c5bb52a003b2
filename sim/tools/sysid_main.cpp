// flyaware_sysid: frequency-domain identification of the rate loop's actuator (Eq. 12) from a
// chirp flown in the simulator. While the in-process flight stack hovers the unloaded vehicle,
// a torque chirp is added to the rate loop's demand on one axis; the response is the torque the
// vehicle really got, J w_dot + w x J w from the simulator's state. G_m(jw) = S_uy / S_uu from
// Welch cross-spectra; K_m and tau_m by least squares. Prints one JSON object.
#include <cmath>
#include <cstdio>
#include <string>

#include "flyaware/config/control_yaml.h"
#include "flyaware/config/platform_yaml.h"
#include "flyaware/core/robustness.h"
#include "flyaware/sim/inprocess_flight.h"
#include "flyaware/sim/sim_config_yaml.h"

int main(int argc, char** argv) {
  using namespace flyaware;
  const int axis = argc > 1 ? std::atoi(argv[1]) : 0;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1u;
  if (axis < 0 || axis > 2) {
    std::fprintf(stderr, "error: axis must be 0, 1 or 2\n");
    return 2;
  }
  const std::string root = sim::packageRoot();
  const PlatformParams platform = loadPlatformFile(root + "/config/platform.yaml").value().params;
  ControlParams control = loadControlFile(root + "/config/control.yaml", platform).value();
  control.mode = RateMode::kPx4;
  sim::SimConfig c = sim::loadSimConfigFile(root + "/config/sim.yaml").value();
  c.model_file = root + "/sim/models/scene_hover.xml";
  c.object = "";
  c.camera.enabled = false;
  c.seed = seed;
  c.initial_position_m = Eigen::Vector3d(0.0, 0.0, 2.0);
  c.initial_rotor_speed_rad_s =
      std::sqrt(platform.mass_kg * 9.81 / (4.0 * c.motor.thrust_coefficient));
  auto s = sim::Simulator::create(c, platform);
  if (!s) {
    std::fprintf(stderr, "error: %s\n", s.error().message.c_str());
    return 1;
  }
  sim::Simulator& simulator = **s;
  sim::InProcessFlight flight(simulator, platform, control);
  const double amplitude = axis == 2 ? 0.02 : 0.06;  // [N m], within the mixer's authority
  const double f0 = 0.5, f1 = 30.0, duration = 60.0, settle = 2.0;  // chirp [Hz], [s]
  const double dt = simulator.tickPeriod();
  const Eigen::Matrix3d J = platform.inertia_kg_m2;
  std::vector<double> u, y;
  Eigen::Vector3d w_prev = simulator.groundTruth().angular_velocity_rad_s;
  while (simulator.time() < settle + duration) {
    const double t = simulator.time() - settle;
    Eigen::Vector3d inj = Eigen::Vector3d::Zero();
    if (t >= 0.0)
      inj[axis] = amplitude * std::sin(2.0 * M_PI * (f0 * t + 0.5 * (f1 - f0) * t * t / duration));
    flight.setTorqueInjection(inj);
    flight.tick();
    const Eigen::Vector3d w = simulator.groundTruth().angular_velocity_rad_s;
    if (t >= 0.0) {
      const Eigen::Vector3d torque = J * (w - w_prev) / dt + w.cross(J * w);
      u.push_back(flight.torqueDemand()[axis]);
      y.push_back(torque[axis]);
    }
    w_prev = w;
  }
  std::vector<double> freqs;
  for (double w = 2.0 * M_PI * 1.0; w < 2.0 * M_PI * 25.0; w *= 1.12)
    freqs.push_back(w);
  const auto G = estimateFrequencyResponse(u, y, dt, freqs, 2048);
  const ActuatorModel fit = fitFirstOrder(freqs, G);
  std::printf(
      "{\"axis\": %d, \"K_m\": %.4f, \"tau_m_s\": %.4f, \"chirp_hz\": [%.1f, %.1f], "
      "\"amplitude_nm\": %.3f, "
      "\"frequency_response\": [",
      axis, fit.K_m, fit.tau_m_s, f0, f1, amplitude);
  for (std::size_t i = 0; i < freqs.size(); ++i) {
    std::printf("%s{\"w\": %.3f, \"mag\": %.4f, \"phase_deg\": %.2f}", i ? ", " : "", freqs[i],
                std::abs(G[i]), std::arg(G[i]) * 180.0 / M_PI);
  }
  std::printf("]}\n");
  return 0;
}

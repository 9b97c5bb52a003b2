#include "flyaware/sim/inprocess_flight.h"

#include "flyaware/core/inertia_model.h"

namespace flyaware::sim {

InProcessFlight::InProcessFlight(Simulator& sim, const PlatformParams& platform,
                                 const ControlParams& control)
    : sim_(sim),
      platform_(platform),
      control_(control),
      pos_(control.position),
      loop_(control.mode, platform.inertia_kg_m2, control.attitude, control.rate, control.mixer,
            control.l1, control.dob) {
  ref_.p = sim.groundTruth().position_m;
}

void InProcessFlight::tick() {
  const double dt = sim_.tickPeriod();
  const GroundTruth truth = sim_.groundTruth();
  const ImuSample imu = sim_.imu();
  if (sim_.tick() % 5 == 0) {  // the position loop at 100 Hz, on mocap
    const MocapSample m = sim_.mocap();
    target_ = pos_.update(m.position_m, m.velocity_m_s, m.orientation, ref_, truth.system_mass_kg,
                          5.0 * dt);
  }
  if (schedulesInertia(control_.mode)) {
    kk_ = inertiaAwareGain(platform_.inertia_kg_m2, truth.system_inertia_kg_m2, platform_.kk_bounds)
              .diag;  // Eq. (14)
  }
  const RateLoopOutput out =
      loop_.update(truth.orientation, target_.q_des, target_.thrust_n, imu.gyro_rad_s, kk_, dt,
                   false, injection_, target_.rate_ff);
  demand_ = out.torque_demand_nm;
  sim_.setMotorCommand(out.mixer.speed_rad_s);
  sim_.stepTick();
}

}  // namespace flyaware::sim

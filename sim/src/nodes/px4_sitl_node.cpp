// px4_sitl: the simulator's stand-in for a PX4 v1.14 flight controller on the far end of the
// MAVLink link (`grasp_mission.launch px4:=true`, `hover_benchmark.launch px4:=true`). It answers
// px4_bridge on UDP (~url) as flyaware::px4::Px4Vehicle: it takes SET_ATTITUDE_TARGET, the motion
// capture's ODOMETRY and the PARAM_SETs of MC_*RATE_K, and flies PX4's attitude and rate loops on
// the vehicle's side of the link (the rate loop alone for a body-rate setpoint): the rate PID with
// PX4 v1.14's semantics (iags_form px4_param, dt clamp, per-axis NaN, derivative filter, start-up)
// and K = MC_*RATE_K, then the mixer. It
// answers every IMU tick of the simulator with a MotorCommand (lockstep), and streams HIGHRES_IMU
// every tick, ESC_STATUS at 100 Hz and its estimate (ATTITUDE_QUATERNION, ODOMETRY: the motion
// capture it fused) at 50 Hz, through a link with ~link_delay_s and ~link_loss (each frame lost
// with that probability, seeded by ~seed).
//
// Lockstep (~lockstep, with no delay or loss): a tick is answered with the setpoint and the
// motion capture of the latest simulated mocap sample before it, waited for up to
// ~target_timeout_s (wall), as rate_controller waits for its attitude target. px4_sitl/gains
// (Vector3Stamped) gives MC_*RATE_K from the tick a change is first flown.
#include <geometry_msgs/Vector3Stamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include <chrono>
#include <deque>
#include <random>
#include <thread>

#include "flyaware/MotorCommand.h"
#include "flyaware/MotorSpeeds.h"
#include "flyaware/core/rate_loop.h"
#include "flyaware/mavlink/px4_vehicle.h"
#include "flyaware/mavlink/transport.h"
#include "flyaware/ros/conversions.h"
#include "flyaware/ros/log_throttle.h"
#include "flyaware/ros/node_main.h"
#include "flyaware/ros/params_ros.h"
#include "flyaware/ros/stamped_queue.h"

namespace flyaware {
namespace {

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// PX4 v1.14's rate loop: its semantics and MC_*RATE_K on the gains.
ControlParams px4RateLoop(ControlParams c) {
  c.mode = RateMode::kIags;  // K from MC_*RATE_K (1 until the bridge writes them)
  c.rate.iags_form = IagsForm::kPx4Param;
  c.rate.usePx4Semantics();
  return c;
}

class Px4SitlNode {
 public:
  Px4SitlNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : Px4SitlNode(nh, pnh, orConfigError(loadPlatformFromRos(pnh)).params) {}
  Px4SitlNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const PlatformParams& platform)
      : Px4SitlNode(nh, pnh, platform,
                    px4RateLoop(orConfigError(loadControlFromRos(pnh, platform)))) {}
  Px4SitlNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const PlatformParams& platform,
              const ControlParams& c)
      : platform_(platform),
        loop_(c.mode, platform.inertia_kg_m2, c.attitude, c.rate, c.mixer, c.l1, c.dob),
        vehicle_(vehicleConfig(pnh, c)) {
    std::string url = "udp://127.0.0.1:14580@127.0.0.1:14540";
    pnh.param("url", url, url);
    auto t = mavlink::openTransport(url);
    if (!t)
      throw ConfigError(pnh.resolveName("url") + ": " + t.error().message);
    transport_ = std::move(t).value();
    pnh.param("target_timeout_s", target_timeout_s_, 1.0);
    pnh.param("link_delay_s", delay_s_, 0.0);
    pnh.param("link_loss", loss_, 0.0);
    int seed = 1;
    pnh.param("seed", seed, seed);
    rng_.seed(static_cast<std::uint32_t>(seed));
    pnh.param("lockstep", lockstep_, true);
    if (!(delay_s_ >= 0.0 && delay_s_ < 1.0))
      throw ConfigError(pnh.resolveName("link_delay_s") + " must be in [0, 1) s");
    if (!(loss_ >= 0.0 && loss_ < 1.0))
      throw ConfigError(pnh.resolveName("link_loss") + " must be in [0, 1)");
    if (!(target_timeout_s_ > 0.0))
      throw ConfigError(pnh.resolveName("target_timeout_s") + " must be positive");
    lockstep_ = lockstep_ && delay_s_ == 0.0 && loss_ == 0.0;
    motor_pub_ = nh.advertise<MotorCommand>("motor_command", 10);
    gains_pub_ = nh.advertise<geometry_msgs::Vector3Stamped>("px4_sitl/gains", 10, true);
    const auto nodelay = ros::TransportHints().tcpNoDelay();
    odom_sub_ = nh.subscribe<nav_msgs::Odometry>(
        "mocap/odom", 20, [this](const nav_msgs::OdometryConstPtr& m) { odom_q_.push_back(*m); },
        {}, nodelay);
    esc_sub_ = nh.subscribe<MotorSpeeds>("esc/rotor_speeds", 20,
                                         [this](const MotorSpeedsConstPtr& m) { esc_ = *m; });
    imu_sub_ = nh.subscribe("imu/data_raw", 20, &Px4SitlNode::onImu, this, nodelay);
    ROS_INFO("px4_sitl: PX4 v1.14 rate loop (MC_*RATE_K) on %s, link delay %.3f s, loss %.3f%s",
             transport_->describe().c_str(), delay_s_, loss_, lockstep_ ? ", lockstep" : "");
  }

 private:
  static px4::VehicleConfig vehicleConfig(const ros::NodeHandle& pnh, const ControlParams& c) {
    px4::VehicleConfig v;
    const double w = c.mixer.max_speed_rad_s;
    v.max_thrust_n = 4.0 * c.mixer.thrust_coefficient * w * w;  // as px4_bridge's default
    pnh.param("armed_at_start", v.armed_at_start, true);        // the simulation starts in flight
    pnh.param("offboard_at_start", v.offboard_at_start, true);
    return v;
  }

  // The link: frames in, the vehicle's answers out through the delayed, lossy link.
  void exchange() {
    const double now = wallNow();
    const auto in = transport_->read();
    if (!in)
      FLYAWARE_WARN_THROTTLE(1.0, "px4_sitl: %s", in.error().message.c_str());
    else if (!in.value().empty())
      vehicle_.receive(in.value(), now);
    send(vehicle_.poll(now));
    while (!outbox_.empty() && outbox_.front().first <= now) {
      const Result<bool> r = transport_->write(outbox_.front().second);
      if (!r)
        FLYAWARE_WARN_THROTTLE(1.0, "px4_sitl: %s", r.error().message.c_str());
      outbox_.pop_front();
    }
  }
  void send(std::vector<std::uint8_t> frame) {
    if (frame.empty() || (loss_ > 0.0 && std::uniform_real_distribution<>(0.0, 1.0)(rng_) < loss_))
      return;
    outbox_.emplace_back(wallNow() + delay_s_, std::move(frame));
  }

  // The setpoint and motion capture of mocap sample `expected` have come over the link
  // (time_boot_ms has a resolution of 1 ms).
  bool inputsOf(const ros::Time& expected) const {
    const double t = expected.toSec();
    return vehicle_.setpoint().valid && vehicle_.setpoint().t_s >= t - 5e-4 &&
           vehicle_.haveMocap() && vehicle_.mocap().t_s >= t - 5e-7;
  }

  void onImu(const sensor_msgs::Imu& imu) {
    const ros::Time t = imu.header.stamp;
    if (have_answered_ && t <= last_t_) {
      if (t == last_t_)
        motor_pub_.publish(last_cmd_);  // a repeated first tick: the same answer
      return;
    }
    // The tick's telemetry, as PX4 streams it.
    send(vehicle_.imu(t.toSec(), toEigen(imu.linear_acceleration), toEigen(imu.angular_velocity)));
    const std::uint64_t tick = ticks_++;
    if (tick % 5 == 0 && esc_.speed_rad_s.size() == 4) {
      std::array<double, 4> w{};
      std::copy(esc_.speed_rad_s.begin(), esc_.speed_rad_s.end(), w.begin());
      send(vehicle_.esc(esc_.header.stamp.toSec(), w));
    }
    if (tick % 10 == 0 && vehicle_.haveMocap()) {
      const px4::Odometry& m = vehicle_.mocap();
      send(vehicle_.attitude(t.toSec(), m.q_enu_flu, toEigen(imu.angular_velocity)));
      send(vehicle_.odometry(m));
    }
    have_odom_ |= absorbBefore(odom_q_, t, &odom_, !have_answered_);
    const ros::Time expected = have_odom_ ? odom_.header.stamp : t;
    const double deadline = wallNow() + (have_answered_ ? target_timeout_s_ : kFirstTickWaitS);
    for (exchange(); lockstep_ && !inputsOf(expected) && ros::ok(); exchange()) {
      if (wallNow() > deadline) {
        if (!have_answered_)
          return;  // nothing from the bridge yet: the simulator repeats the first tick
        FLYAWARE_WARN_THROTTLE(
            1.0,
            "px4_sitl: no setpoint or motion capture over MAVLink for t = %.3f s "
            "(latest: setpoint %.3f s, mocap %.3f s); using the latest",
            expected.toSec(), vehicle_.setpoint().t_s, vehicle_.mocap().t_s);
        break;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));  // polling the UDP socket
    }
    const px4::VehicleSetpoint& sp = vehicle_.setpoint();
    if (!have_answered_ && (!sp.valid || !vehicle_.haveMocap()))
      return;
    const double dt = have_answered_ ? (t - last_t_).toSec() : 0.002;
    last_t_ = t;
    const Eigen::Vector3d kk = vehicle_.rateGains();
    MotorCommand cmd;
    cmd.header.stamp = t;
    if (vehicle_.armed() && sp.valid && vehicle_.haveMocap()) {
      const bool landed = sp.thrust_n < 0.3 * platform_.mass_kg * 9.81;
      const Eigen::Vector3d gyro = toEigen(imu.angular_velocity);
      const RateLoopOutput r =
          sp.rates ? loop_.updateRates(sp.rates_flu, sp.thrust_n, gyro, kk, dt, landed)
                   : loop_.update(vehicle_.mocap().q_enu_flu, sp.q_enu_flu, sp.thrust_n, gyro, kk,
                                  dt, landed);
      cmd.speed_rad_s.assign(r.mixer.speed_rad_s.begin(), r.mixer.speed_rad_s.end());
    } else {
      cmd.speed_rad_s.assign(4, 0.0);  // disarmed: motors stopped
    }
    motor_pub_.publish(cmd);
    last_cmd_ = cmd;
    have_answered_ = true;
    if (!(kk.array() == last_gains_.array()).all()) {
      geometry_msgs::Vector3Stamped g;
      g.header.stamp = t;
      g.vector = toVector3Msg(kk);
      gains_pub_.publish(g);
      last_gains_ = kk;
    }
  }

  PlatformParams platform_;
  RateLoop loop_;
  px4::Px4Vehicle vehicle_;
  std::unique_ptr<mavlink::Transport> transport_;
  std::deque<std::pair<double, std::vector<std::uint8_t>>> outbox_;
  double target_timeout_s_ = 1.0, delay_s_ = 0.0, loss_ = 0.0;
  bool lockstep_ = true;
  std::mt19937 rng_;
  std::deque<nav_msgs::Odometry> odom_q_;
  nav_msgs::Odometry odom_;
  MotorSpeeds esc_;
  MotorCommand last_cmd_;
  Eigen::Vector3d last_gains_ = Eigen::Vector3d::Constant(-1.0);
  bool have_answered_ = false, have_odom_ = false;
  std::uint64_t ticks_ = 0;
  ros::Time last_t_;
  ros::Publisher motor_pub_, gains_pub_;
  ros::Subscriber odom_sub_, esc_sub_, imu_sub_;
};

}  // namespace
}  // namespace flyaware

int main(int argc, char** argv) {
  return flyaware::runNode<flyaware::Px4SitlNode>(argc, argv, "px4_sitl");
}

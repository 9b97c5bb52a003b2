// loop_latency: the latency of the inner loop from an IMU sample to its MotorCommand. It stands
// in for the flight controller's sensors: IMU at ~imu_rate_hz and odometry (a hover at 1 m) at
// a tenth of it, both stamped with the wall clock, and it times each MotorCommand against the
// IMU sample it answers (the same stamp). After ~samples answers (the first ~warmup_samples
// dropped) it writes {median_us, p99_us, ...} to ~output and shuts ROS down. Run it as a node
// beside separate processes, or as a nodelet in their manager (bench/loop_latency.launch).
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <mutex>
#include <vector>

#include "flyaware/MotorCommand.h"
#include "flyaware/ros/node_nodelet.h"

namespace flyaware {
namespace {

class LoopLatency {
 public:
  LoopLatency(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    pnh.param("imu_rate_hz", rate_hz_, 1000.0);
    pnh.param("samples", samples_, 10000);
    pnh.param("warmup_samples", warmup_, 1000);
    pnh.param("output", output_, output_);
    pnh.param("mode", mode_, mode_);
    if (!(rate_hz_ > 0.0 && samples_ > 0 && warmup_ >= 0))
      throw ConfigError("~imu_rate_hz and ~samples must be positive, ~warmup_samples not negative");
    imu_pub_ = nh.advertise<sensor_msgs::Imu>("imu/data_raw", 50);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>("mocap/odom", 20);
    motor_sub_ = nh.subscribe("motor_command", 50, &LoopLatency::onMotor, this,
                              ros::TransportHints().tcpNoDelay());
    timer_ = nh.createWallTimer(ros::WallDuration(1.0 / rate_hz_), &LoopLatency::tick, this);
  }

 private:
  void tick(const ros::WallTimerEvent&) {
    if (imu_pub_.getNumSubscribers() == 0 || motor_sub_.getNumPublishers() == 0)
      return;  // the controllers are not connected yet
    const ros::Time stamp = ros::Time::now();
    if (n_++ % 10 == 0) {
      auto odom = boost::make_shared<nav_msgs::Odometry>();
      odom->header.stamp = stamp;
      odom->header.frame_id = "world";
      odom->child_frame_id = "base_link";
      odom->pose.pose.position.z = 1.0;
      odom->pose.pose.orientation.w = 1.0;
      odom_pub_.publish(odom);
    }
    auto imu = boost::make_shared<sensor_msgs::Imu>();
    imu->header.stamp = stamp;
    imu->header.frame_id = "base_link";
    imu->linear_acceleration.z = 9.81;
    {
      std::lock_guard<std::mutex> l(mutex_);
      sent_[stamp] = ros::WallTime::now();
    }
    imu_pub_.publish(imu);
  }

  void onMotor(const MotorCommand& m) {
    const ros::WallTime now = ros::WallTime::now();
    std::lock_guard<std::mutex> l(mutex_);
    const auto it = sent_.find(m.header.stamp);
    if (it == sent_.end())
      return;
    if (++answered_ > warmup_)
      latency_us_.push_back((now - it->second).toSec() * 1e6);
    sent_.erase(sent_.begin(), std::next(it));
    if (static_cast<int>(latency_us_.size()) >= samples_ && !done_) {
      done_ = true;
      write();
      ros::shutdown();
    }
  }

  void write() const {
    std::vector<double> v = latency_us_;
    std::sort(v.begin(), v.end());
    const auto q = [&](double p) { return v[std::min(v.size() - 1, std::size_t(p * v.size()))]; };
    std::ofstream out(output_);
    out << "{\"mode\": \"" << mode_ << "\", \"imu_rate_hz\": " << rate_hz_
        << ", \"samples\": " << v.size() << ", \"median_us\": " << q(0.5)
        << ", \"p99_us\": " << q(0.99) << ", \"max_us\": " << v.back() << "}\n";
    ROS_INFO("loop_latency (%s): median %.1f us, p99 %.1f us over %zu samples", mode_.c_str(),
             q(0.5), q(0.99), v.size());
  }

  double rate_hz_ = 1000.0;
  int samples_ = 10000, warmup_ = 1000;
  std::string output_ = "loop_latency.json", mode_ = "processes";
  std::uint64_t n_ = 0;
  int answered_ = 0;
  bool done_ = false;
  std::mutex mutex_;
  std::map<ros::Time, ros::WallTime> sent_;
  std::vector<double> latency_us_;
  ros::Publisher imu_pub_, odom_pub_;
  ros::Subscriber motor_sub_;
  ros::WallTimer timer_;
};

}  // namespace
}  // namespace flyaware

FLYAWARE_NODE(flyaware::LoopLatency, LoopLatency, "loop_latency", 1)

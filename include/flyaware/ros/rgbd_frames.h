// The recent RGB-D frames of a camera driver (colour, aligned depth, camera info), and the pair a
// request taken at time t uses: the first pair stamped at or after t, so that the same frame
// answers the same request however late it is served (repeatable runs). Thread-safe: frames
// come in on the spinner's threads while a request waits.
#pragma once

#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>

namespace flyaware {

class RgbdFrames {
 public:
  struct Selection {
    sensor_msgs::ImageConstPtr color, depth;
    sensor_msgs::CameraInfoConstPtr info;
    std::string warning;  ///< non-empty: a dropped frame, or no pair after t (the latest used)
  };

  /// history: frames kept per stream (1 s at the D435i's 30 Hz for 30).
  explicit RgbdFrames(std::size_t history = 30) : history_(history) {}

  void addColor(const sensor_msgs::ImageConstPtr& m);
  void addDepth(const sensor_msgs::ImageConstPtr& m);
  void setInfo(const sensor_msgs::CameraInfoConstPtr& m);
  /// Forgets the frames (a later request is answered from frames taken after it).
  void clear();
  /// The latest colour and depth are within max_skew_s of each other, with camera info.
  bool pairReady(double max_skew_s) const;

  /// first_after: the first pair stamped at or after t, waited for up to timeout_s of wall time
  /// (then the latest, with a warning); else the latest pair (waited for when there is none).
  Selection select(const ros::Time& t, bool first_after, double timeout_s);

 private:
  std::string droppedWarning(const ros::Time& t, const ros::Time& taken) const;
  void keep(std::deque<sensor_msgs::ImageConstPtr>& q, const sensor_msgs::ImageConstPtr& m);

  std::size_t history_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  sensor_msgs::ImageConstPtr color_, depth_;
  std::deque<sensor_msgs::ImageConstPtr> colors_, depths_;
  sensor_msgs::CameraInfoConstPtr info_;
};

}  // namespace flyaware

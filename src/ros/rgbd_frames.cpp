#include "flyaware/ros/rgbd_frames.h"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace flyaware {

void RgbdFrames::keep(std::deque<sensor_msgs::ImageConstPtr>& q,
                      const sensor_msgs::ImageConstPtr& m) {
  q.push_back(m);
  while (q.size() > history_)
    q.pop_front();
}

void RgbdFrames::addColor(const sensor_msgs::ImageConstPtr& m) {
  {
    std::lock_guard<std::mutex> l(mutex_);
    color_ = m;
    keep(colors_, m);
  }
  cv_.notify_all();
}

void RgbdFrames::addDepth(const sensor_msgs::ImageConstPtr& m) {
  {
    std::lock_guard<std::mutex> l(mutex_);
    depth_ = m;
    keep(depths_, m);
  }
  cv_.notify_all();
}

void RgbdFrames::setInfo(const sensor_msgs::CameraInfoConstPtr& m) {
  std::lock_guard<std::mutex> l(mutex_);
  info_ = m;
}

void RgbdFrames::clear() {
  std::lock_guard<std::mutex> l(mutex_);
  colors_.clear();
  depths_.clear();
  color_.reset();
  depth_.reset();
}

bool RgbdFrames::pairReady(double max_skew_s) const {
  std::lock_guard<std::mutex> l(mutex_);
  return color_ && depth_ && info_ &&
         std::fabs((color_->header.stamp - depth_->header.stamp).toSec()) <= max_skew_s;
}

RgbdFrames::Selection RgbdFrames::select(const ros::Time& t, bool first_after, double timeout_s) {
  std::unique_lock<std::mutex> l(mutex_);
  Selection s;
  const auto wait = std::chrono::duration<double>(timeout_s);
  if (first_after) {
    const auto find = [&] {
      for (const auto& c : colors_) {
        if (c->header.stamp < t)
          continue;
        for (const auto& d : depths_)
          if (d->header.stamp == c->header.stamp) {
            s.color = c;
            s.depth = d;
            return true;
          }
      }
      return false;
    };
    if (cv_.wait_for(l, wait, find)) {
      s.info = info_;
      s.warning = droppedWarning(t, s.color->header.stamp);
      return s;
    }
    char text[120];
    std::snprintf(text, sizeof(text),
                  "no RGB-D pair at or after t = %.3f s within %.1f s; using "
                  "the latest",
                  t.toSec(), timeout_s);
    s.warning = text;
  } else {
    // The latest pair; just after the camera was taken again, the first one to come.
    cv_.wait_for(l, wait, [&] { return color_ && depth_; });
  }
  s.color = color_;
  s.depth = depth_;
  s.info = info_;
  return s;
}

// The pair taken for t should be the first after it; if the colour frames before it show a gap
// (a frame of the pair was dropped: the node fell behind), a later one was taken, and the run
// depends on the machine's load: say so (a lockstep stall for the experiment probes).
std::string RgbdFrames::droppedWarning(const ros::Time& t, const ros::Time& taken) const {
  ros::Time before;
  double period = 0.0;
  for (std::size_t i = 0; i < colors_.size(); ++i) {
    const ros::Time s = colors_[i]->header.stamp;
    if (i > 0) {
      const double d = (s - colors_[i - 1]->header.stamp).toSec();
      if (d > 0.0 && (period == 0.0 || d < period))
        period = d;
    }
    if (s < t)
      before = s;
  }
  if (!(period > 0.0 && !before.isZero() && (taken - before).toSec() > 1.5 * period))
    return {};
  char text[200];
  std::snprintf(text, sizeof(text),
                "the RGB-D pair after t = %.3f s was dropped (the node fell behind); took the one "
                "at t = %.3f s, a frame that came in late",
                t.toSec(), taken.toSec());
  return text;
}

}  // namespace flyaware

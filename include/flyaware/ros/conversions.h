// Eigen to and from geometry_msgs: the one place nodes convert vectors, points and quaternions.
#pragma once

#include <geometry_msgs/Point.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Vector3.h>
#include <ros/time.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace flyaware {

/// An x, y, z message (Vector3, Point) as a vector.
inline Eigen::Vector3d toEigen(const geometry_msgs::Vector3& v) {
  return Eigen::Vector3d(v.x, v.y, v.z);
}
inline Eigen::Vector3d toEigen(const geometry_msgs::Point& p) {
  return Eigen::Vector3d(p.x, p.y, p.z);
}
inline Eigen::Quaterniond toEigen(const geometry_msgs::Quaternion& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z);
}
/// A row-major float64[9] message field (boost::array) as a 3x3 matrix.
template <typename Array9>
Eigen::Matrix3d matrixOf(const Array9& a) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 9; ++i)
    m(i / 3, i % 3) = a[i];
  return m;
}

/// An x, y, z message (Vector3, Point) of v.
template <typename Msg>
Msg toXyzMsg(const Eigen::Vector3d& v) {
  Msg m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}
inline geometry_msgs::Vector3 toVector3Msg(const Eigen::Vector3d& v) {
  return toXyzMsg<geometry_msgs::Vector3>(v);
}
inline geometry_msgs::Point toPointMsg(const Eigen::Vector3d& v) {
  return toXyzMsg<geometry_msgs::Point>(v);
}
inline geometry_msgs::Quaternion toQuaternionMsg(const Eigen::Quaterniond& q) {
  geometry_msgs::Quaternion m;
  m.w = q.w();
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  return m;
}
/// A 3x3 matrix as a row-major float64[9] message field.
template <typename Array9>
void toArray9(const Eigen::Matrix3d& m, Array9* a) {
  for (int i = 0; i < 9; ++i)
    (*a)[i] = m(i / 3, i % 3);
}

/// ROS time in integer nanoseconds (the core's StampNs).
inline std::int64_t toNs(const ros::Time& t) {
  return static_cast<std::int64_t>(t.toNSec());
}
inline ros::Time fromNs(std::int64_t ns) {
  ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(ns));
  return t;
}

}  // namespace flyaware

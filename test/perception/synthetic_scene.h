// A ray-cast RGB-D scene for the perception tests: a horizontal table (world z = 0) with boxes
// and cylinders (standing or lying) on it, seen by a pinhole camera looking down at a target. The
// depth is exact (optionally with sigma(z) = s z^2 Gaussian noise), so box sizes can be asserted.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "flyaware/perception/point_cloud.h"

namespace flyaware::perception::test {

struct SceneBox {
  Eigen::Vector3d center;  ///< world [m]; z is half the height for a box on the table
  Eigen::Vector3d size;    ///< l, w, h [m]
  double yaw = 0.0;        ///< about world z [rad]
  std::array<std::uint8_t, 3> rgb{200, 30, 30};
};

struct SceneCylinder {
  Eigen::Vector2d center_xy;
  double radius = 0.04;
  double height = 0.12;  ///< standing: its height; lying: its length along yaw
  std::array<std::uint8_t, 3> rgb{30, 30, 200};
  bool lying = false;  ///< on its side, its axis horizontal along `yaw`, resting on the table
  double yaw = 0.0;    ///< [rad]
  bool open = false;   ///< standing, without a cap: a cup (a 4 mm rim, a bottom 5 mm up)
};

struct Scene {
  bool table = true;
  double table_half_size = 0.8;  ///< the table is a square of this half size [m]
  std::array<std::uint8_t, 3> table_rgb{150, 150, 150};
  std::vector<SceneBox> boxes;
  std::vector<SceneCylinder> cylinders;
};

struct SceneCamera {
  int width = 640, height = 480;
  PinholeIntrinsics intrinsics{616.1, 616.1, 319.5, 239.5};
  Eigen::Isometry3d T_world_optical = Eigen::Isometry3d::Identity();
  /// World +z in the optical frame.
  Eigen::Vector3d up() const {
    return T_world_optical.linear().transpose() * Eigen::Vector3d::UnitZ();
  }
};

/// A camera `distance` from `target`, its optical axis `pitch_deg` below the horizon, looking
/// along world +y.
inline SceneCamera lookAt(const Eigen::Vector3d& target, double distance, double pitch_deg = 40.0) {
  const double p = pitch_deg * M_PI / 180.0;
  const Eigen::Vector3d z(0.0, std::cos(p), -std::sin(p));  // optical axis
  const Eigen::Vector3d x(1.0, 0.0, 0.0);                   // image right
  const Eigen::Vector3d y = z.cross(x);                     // image down
  SceneCamera cam;
  cam.T_world_optical.linear() << x, y, z;
  cam.T_world_optical.translation() = target - distance * z;
  return cam;
}

namespace detail {
inline bool slab(double o, double d, double lo, double hi, double& t0, double& t1) {
  if (std::fabs(d) < 1e-12)
    return o >= lo && o <= hi;
  double a = (lo - o) / d, b = (hi - o) / d;
  if (a > b)
    std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}
}  // namespace detail

/// Renders the scene; depth_sigma_at_1m > 0 adds noise with the given seed.
inline ColorCloud render(const Scene& scene, const SceneCamera& cam, double depth_sigma_at_1m = 0.0,
                         unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<std::uint8_t> rgb(3 * cam.width * cam.height, 0);
  std::vector<float> depth(cam.width * cam.height, std::numeric_limits<float>::quiet_NaN());
  const Eigen::Matrix3d R = cam.T_world_optical.linear();
  const Eigen::Vector3d o = cam.T_world_optical.translation();
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3d ray_c((u - cam.intrinsics.cx) / cam.intrinsics.fx,
                                  (v - cam.intrinsics.cy) / cam.intrinsics.fy, 1.0);
      const Eigen::Vector3d d = R * ray_c;  // z-depth = t for this unnormalised ray
      double best = std::numeric_limits<double>::infinity();
      std::array<std::uint8_t, 3> col{0, 0, 0};
      if (scene.table && d.z() < 0.0) {
        const double t = -o.z() / d.z();
        const Eigen::Vector3d p = o + t * d;
        if (std::fabs(p.x()) < scene.table_half_size && std::fabs(p.y()) < scene.table_half_size &&
            t < best) {
          best = t;
          col = scene.table_rgb;
        }
      }
      for (const SceneBox& b : scene.boxes) {
        const Eigen::Matrix3d Rb = Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()).matrix();
        const Eigen::Vector3d ol = Rb.transpose() * (o - b.center), dl = Rb.transpose() * d;
        double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
        bool hit = true;
        for (int k = 0; k < 3 && hit; ++k)
          hit = detail::slab(ol[k], dl[k], -0.5 * b.size[k], 0.5 * b.size[k], t0, t1);
        if (hit && t0 > 0.0 && t0 < best) {
          best = t0;
          col = b.rgb;
        }
      }
      for (const SceneCylinder& c : scene.cylinders) {
        if (c.lying) {
          // In the cylinder's frame: axis along x through (0, 0), side y^2 + z^2 = r^2.
          const Eigen::Matrix3d Rc = Eigen::AngleAxisd(c.yaw, Eigen::Vector3d::UnitZ()).matrix();
          const Eigen::Vector3d ol =
              Rc.transpose() * (o - Eigen::Vector3d(c.center_xy.x(), c.center_xy.y(), c.radius));
          const Eigen::Vector3d dl = Rc.transpose() * d;
          const double A = dl.y() * dl.y() + dl.z() * dl.z(),
                       B = 2.0 * (ol.y() * dl.y() + ol.z() * dl.z()),
                       C = ol.y() * ol.y() + ol.z() * ol.z() - c.radius * c.radius;
          const double disc = B * B - 4 * A * C;
          if (disc >= 0.0 && A > 1e-12) {
            const double t = (-B - std::sqrt(disc)) / (2 * A);
            if (t > 0.0 && std::fabs(ol.x() + t * dl.x()) <= 0.5 * c.height && t < best) {
              best = t;
              col = c.rgb;
            }
          }
          for (const double end : {-0.5 * c.height, 0.5 * c.height}) {  // the two end discs
            if (std::fabs(dl.x()) < 1e-12)
              continue;
            const double t = (end - ol.x()) / dl.x();
            const Eigen::Vector3d q = ol + t * dl;
            if (t > 0.0 && q.y() * q.y() + q.z() * q.z() <= c.radius * c.radius && t < best) {
              best = t;
              col = c.rgb;
            }
          }
          continue;
        }
        const Eigen::Vector2d oc(o.x() - c.center_xy.x(), o.y() - c.center_xy.y());
        const Eigen::Vector2d dc(d.x(), d.y());
        const double A = dc.squaredNorm(), B = 2.0 * oc.dot(dc),
                     C = oc.squaredNorm() - c.radius * c.radius;
        const double disc = B * B - 4 * A * C;
        if (disc >= 0.0 && A > 1e-12) {
          const double t = (-B - std::sqrt(disc)) / (2 * A);
          const double z = o.z() + t * d.z();
          if (t > 0.0 && z >= 0.0 && z <= c.height && t < best) {
            best = t;
            col = c.rgb;
          }
        }
        if (c.open && disc >= 0.0 && A > 1e-12) {  // the inside of the far wall, the bottom
          constexpr double kBottom = 0.005;
          const double t = (-B + std::sqrt(disc)) / (2 * A);
          const double z = o.z() + t * d.z();
          if (t > 0.0 && z >= kBottom && z <= c.height && t < best) {
            best = t;
            col = c.rgb;
          }
          if (d.z() < 0.0) {
            constexpr double kWall = 0.004;  // the rim: a ring of the wall's thickness on top
            const double tr = (c.height - o.z()) / d.z();
            const double rr = ((o + tr * d).head<2>() - c.center_xy).norm();
            if (tr > 0.0 && rr <= c.radius && rr >= c.radius - kWall && tr < best) {
              best = tr;
              col = c.rgb;
            }
            const double tb = (kBottom - o.z()) / d.z();
            const Eigen::Vector3d p = o + tb * d;
            if (tb > 0.0 && (p.head<2>() - c.center_xy).norm() <= c.radius && tb < best) {
              best = tb;
              col = c.rgb;
            }
          }
        } else if (d.z() < 0.0) {  // top cap
          const double t = (c.height - o.z()) / d.z();
          const Eigen::Vector3d p = o + t * d;
          if (t > 0.0 && (p.head<2>() - c.center_xy).norm() <= c.radius && t < best) {
            best = t;
            col = c.rgb;
          }
        }
      }
      if (std::isfinite(best)) {
        double z = best;
        if (depth_sigma_at_1m > 0.0)
          z += depth_sigma_at_1m * z * z * n01(rng);
        depth[v * cam.width + u] = static_cast<float>(z);
        for (int k = 0; k < 3; ++k)
          rgb[3 * (v * cam.width + u) + k] = col[k];
      }
    }
  }
  return cloudFromRgbdMeters(cam.width, cam.height, rgb, depth, cam.intrinsics).value();
}

}  // namespace flyaware::perception::test

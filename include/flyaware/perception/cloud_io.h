// Loading pre-sensing input from files: a PNG colour image with a uint16 PNG depth image, or a
// PCD cloud (organized or not). Errors name the file and what is wrong.
#pragma once

#include <string>

#include "flyaware/perception/point_cloud.h"

namespace flyaware::perception {

/// An aligned colour PNG (8-bit, RGB or grey) and depth PNG (16-bit, raw * depth_scale = m).
Result<ColorCloud> loadRgbdPng(const std::string& color_path, const std::string& depth_path,
                               const PinholeIntrinsics& intrinsics, double depth_scale);

/// A PCD with x y z and rgb/rgba fields. Organized clouds get their intrinsics estimated from
/// the points (least squares of u = fx x/z + cx, v = fy y/z + cy).
Result<ColorCloud> loadPcd(const std::string& path);

/// Writes an organized cloud's colour and depth as PNGs (16-bit depth in mm), for tests and the
/// evaluation's saved frames.
Result<bool> saveRgbdPng(const ColorCloud& cloud, const std::string& color_path,
                         const std::string& depth_path);

/// Least-squares pinhole intrinsics of an organized cloud; fails with too few valid points.
Result<PinholeIntrinsics> estimateIntrinsics(const ColorCloud& cloud);

}  // namespace flyaware::perception

// The colour point cloud the pre-sensing stage works on (paper Sec. III-A), in the camera
// optical frame (x right, y down, z forward). ROS-, PCL- and OpenCV-free so that nodes, the CLI
// and tests can include it cheaply; the heavy libraries stay in src/perception.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "flyaware/core/result.h"

namespace flyaware::perception {

/// Pinhole intrinsics [px].
struct PinholeIntrinsics {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  /// Empty when valid, else what is wrong.
  std::string validate() const;
};

/// Points with colour. Organized (height > 1) clouds keep the image layout, row-major, and may
/// hold invalid points (NaN); unorganized clouds have height 1.
struct ColorCloud {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> xyz;              ///< [m], NaN = no return
  std::vector<std::array<std::uint8_t, 3>> rgb;  ///< same size as xyz
  /// Intrinsics of an organized cloud made from a depth image (fx = 0 when unknown).
  PinholeIntrinsics intrinsics;

  bool organized() const { return height > 1; }
  std::size_t size() const { return xyz.size(); }
  /// Number of finite points.
  std::size_t validCount() const;
};

/// Back-projects an aligned RGB-D frame. rgb: width*height*3 bytes (RGB8, top row first);
/// depth: width*height raw units, 0 = no return, metres = raw * depth_scale. Fails on a size
/// mismatch, bad intrinsics or a non-positive scale.
Result<ColorCloud> cloudFromRgbd(int width, int height, const std::vector<std::uint8_t>& rgb,
                                 const std::vector<std::uint16_t>& depth, double depth_scale,
                                 const PinholeIntrinsics& intrinsics);

/// Same, from float depth in metres (NaN or <= 0 = no return; sensor_msgs 32FC1).
Result<ColorCloud> cloudFromRgbdMeters(int width, int height, const std::vector<std::uint8_t>& rgb,
                                       const std::vector<float>& depth_m,
                                       const PinholeIntrinsics& intrinsics);

/// An image as a camera driver sends it (sensor_msgs/Image's fields), not owned.
struct ImageView {
  int width = 0, height = 0;
  std::size_t step = 0;  ///< bytes per row
  std::string encoding;  ///< rgb8, bgr8 (colour); 16UC1, mono16, 32FC1 (depth)
  bool big_endian = false;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;  ///< bytes at data
};

/// Back-projects an aligned colour (rgb8 or bgr8) and depth (16UC1 or mono16 raw units of
/// depth_scale metres, or 32FC1 metres) image pair. Fails, saying why, on a size, step or
/// encoding the pair does not match.
Result<ColorCloud> cloudFromImages(const ImageView& color, const ImageView& depth,
                                   double depth_scale, const PinholeIntrinsics& intrinsics);

/// Colour of a point set in HSV: hue [deg, 0..360), saturation and value [0, 1].
/// An 8-bit RGB image, row-major.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

struct HsvColor {
  double hue_deg = 0.0;
  double saturation = 0.0;
  double value = 0.0;
};

/// Converts one RGB8 colour to HSV.
HsvColor rgbToHsv(const std::array<std::uint8_t, 3>& rgb);
/// A colour name for an HSV colour: red (hue wraps around 0), orange, yellow, green, cyan, blue,
/// purple, pink, brown, black, white or gray.
std::string colorName(const HsvColor& hsv);

}  // namespace flyaware::perception

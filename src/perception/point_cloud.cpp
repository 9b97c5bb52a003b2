#include "flyaware/perception/point_cloud.h"

#include <cstring>

#include <algorithm>
#include <cmath>
#include <limits>

namespace flyaware::perception {

std::string PinholeIntrinsics::validate() const {
  if (!(std::isfinite(fx) && fx > 0.0 && std::isfinite(fy) && fy > 0.0))
    return "intrinsics: fx and fy must be positive and finite";
  if (!(std::isfinite(cx) && std::isfinite(cy)))
    return "intrinsics: cx and cy must be finite";
  return {};
}

std::size_t ColorCloud::validCount() const {
  return static_cast<std::size_t>(std::count_if(
      xyz.begin(), xyz.end(), [](const Eigen::Vector3f& p) { return p.allFinite(); }));
}

namespace {

template <typename DepthToMeters>
Result<ColorCloud> backProject(int width, int height, const std::vector<std::uint8_t>& rgb,
                               std::size_t depth_size, const PinholeIntrinsics& k,
                               DepthToMeters depth_m) {
  if (width <= 0 || height <= 0)
    return makeError(ErrorCode::kInvalidArgument, "image size must be positive");
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (depth_size != n)
    return makeError(ErrorCode::kInvalidArgument, "depth image has " + std::to_string(depth_size) +
                                                      " pixels, expected " + std::to_string(n));
  if (rgb.size() != 3 * n)
    return makeError(ErrorCode::kInvalidArgument, "colour image has " + std::to_string(rgb.size()) +
                                                      " bytes, expected " + std::to_string(3 * n) +
                                                      " (RGB8, aligned to the depth)");
  if (const std::string e = k.validate(); !e.empty())
    return makeError(ErrorCode::kInvalidArgument, e);
  ColorCloud c;
  c.width = width;
  c.height = height;
  c.intrinsics = k;
  c.xyz.resize(n);
  c.rgb.resize(n);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      const float z = depth_m(i);
      c.rgb[i] = {rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]};
      if (!(std::isfinite(z) && z > 0.0f)) {
        c.xyz[i] = Eigen::Vector3f::Constant(nan);
        continue;
      }
      c.xyz[i] = Eigen::Vector3f(static_cast<float>((u - k.cx) / k.fx) * z,
                                 static_cast<float>((v - k.cy) / k.fy) * z, z);
    }
  }
  return c;
}

}  // namespace

Result<ColorCloud> cloudFromRgbd(int width, int height, const std::vector<std::uint8_t>& rgb,
                                 const std::vector<std::uint16_t>& depth, double depth_scale,
                                 const PinholeIntrinsics& intrinsics) {
  if (!(std::isfinite(depth_scale) && depth_scale > 0.0))
    return makeError(ErrorCode::kInvalidArgument, "depth scale must be positive and finite");
  const float s = static_cast<float>(depth_scale);
  return backProject(width, height, rgb, depth.size(), intrinsics,
                     [&](std::size_t i) { return depth[i] == 0 ? 0.0f : depth[i] * s; });
}

Result<ColorCloud> cloudFromRgbdMeters(int width, int height, const std::vector<std::uint8_t>& rgb,
                                       const std::vector<float>& depth_m,
                                       const PinholeIntrinsics& intrinsics) {
  return backProject(width, height, rgb, depth_m.size(), intrinsics,
                     [&](std::size_t i) { return depth_m[i]; });
}

Result<ColorCloud> cloudFromImages(const ImageView& c, const ImageView& d, double depth_scale,
                                   const PinholeIntrinsics& k) {
  if (c.width != d.width || c.height != d.height)
    return makeError(ErrorCode::kInvalidArgument, "colour and depth sizes differ");
  if (c.encoding != "rgb8" && c.encoding != "bgr8")
    return makeError(ErrorCode::kInvalidArgument,
                     "colour encoding " + c.encoding + " (need rgb8 or bgr8)");
  if (c.width <= 0 || c.height <= 0)
    return makeError(ErrorCode::kInvalidArgument, "empty colour image");
  const std::size_t n = static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height);
  if (c.step != 3 * static_cast<std::size_t>(c.width) || c.size != 3 * n || !c.data)
    return makeError(ErrorCode::kInvalidArgument, "malformed colour image");
  std::vector<std::uint8_t> rgb(c.data, c.data + c.size);
  if (c.encoding == "bgr8")
    for (std::size_t i = 0; i < n; ++i)
      std::swap(rgb[3 * i], rgb[3 * i + 2]);
  if (d.encoding == "16UC1" || d.encoding == "mono16") {
    if (d.step != 2 * static_cast<std::size_t>(d.width) || d.size != 2 * n || d.big_endian ||
        !d.data)
      return makeError(ErrorCode::kInvalidArgument, "malformed 16UC1 depth image");
    std::vector<std::uint16_t> depth(n);
    std::memcpy(depth.data(), d.data, 2 * n);
    return cloudFromRgbd(c.width, c.height, rgb, depth, depth_scale, k);
  }
  if (d.encoding == "32FC1") {
    if (d.step != 4 * static_cast<std::size_t>(d.width) || d.size != 4 * n || d.big_endian ||
        !d.data)
      return makeError(ErrorCode::kInvalidArgument, "malformed 32FC1 depth image");
    std::vector<float> depth(n);
    std::memcpy(depth.data(), d.data, 4 * n);
    return cloudFromRgbdMeters(c.width, c.height, rgb, depth, k);
  }
  return makeError(ErrorCode::kInvalidArgument,
                   "depth encoding " + d.encoding + " (need 16UC1 or 32FC1)");
}

HsvColor rgbToHsv(const std::array<std::uint8_t, 3>& rgb) {
  const double r = rgb[0] / 255.0, g = rgb[1] / 255.0, b = rgb[2] / 255.0;
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), c = mx - mn;
  HsvColor hsv;
  hsv.value = mx;
  hsv.saturation = mx > 0.0 ? c / mx : 0.0;
  if (c <= 0.0)
    return hsv;
  double h = 0.0;
  if (mx == r)
    h = std::fmod((g - b) / c, 6.0);
  else if (mx == g)
    h = (b - r) / c + 2.0;
  else
    h = (r - g) / c + 4.0;
  h *= 60.0;
  hsv.hue_deg = h < 0.0 ? h + 360.0 : h;
  return hsv;
}

std::string colorName(const HsvColor& c) {
  if (c.value < 0.22)
    return "black";
  if (c.saturation < 0.22)
    return c.value > 0.7 ? "white" : "gray";
  const double h = c.hue_deg;
  // Brown is a dark, saturated orange or red-orange.
  if (h >= 10.0 && h < 45.0 && c.value < 0.68)
    return "brown";
  if (h < 12.0 || h >= 340.0)
    return "red";  // red wraps around 0 deg
  if (h < 40.0)
    return "orange";
  if (h < 70.0)
    return "yellow";
  if (h < 165.0)
    return "green";
  if (h < 195.0)
    return "cyan";
  if (h < 255.0)
    return "blue";
  if (h < 290.0)
    return "purple";
  return "pink";
}

}  // namespace flyaware::perception

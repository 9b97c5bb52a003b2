#include "flyaware/perception/cloud_io.h"

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <vector>

namespace flyaware::perception {

Result<ColorCloud> loadRgbdPng(const std::string& color_path, const std::string& depth_path,
                               const PinholeIntrinsics& k, double depth_scale) {
  for (const std::string& p : {color_path, depth_path})
    if (!std::ifstream(p))
      return makeError(ErrorCode::kInvalidArgument, "cannot read " + p);
  const cv::Mat color = cv::imread(color_path, cv::IMREAD_COLOR);
  if (color.empty())
    return makeError(ErrorCode::kInvalidArgument, color_path + ": not a readable image");
  const cv::Mat depth = cv::imread(depth_path, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
  if (depth.empty())
    return makeError(ErrorCode::kInvalidArgument, depth_path + ": not a readable image");
  if (depth.type() != CV_16UC1)
    return makeError(ErrorCode::kInvalidArgument,
                     depth_path + ": depth must be a single-channel 16-bit PNG");
  if (depth.size() != color.size())
    return makeError(ErrorCode::kInvalidArgument,
                     "colour " + std::to_string(color.cols) + "x" + std::to_string(color.rows) +
                         " and depth " + std::to_string(depth.cols) + "x" +
                         std::to_string(depth.rows) + " differ in size (must be aligned)");
  const int W = color.cols, H = color.rows;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(W) * H * 3);
  std::vector<std::uint16_t> d(static_cast<std::size_t>(W) * H);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      const cv::Vec3b c = color.at<cv::Vec3b>(v, u);
      rgb[3 * i] = c[2];
      rgb[3 * i + 1] = c[1];
      rgb[3 * i + 2] = c[0];
      d[i] = depth.at<std::uint16_t>(v, u);
    }
  return cloudFromRgbd(W, H, rgb, d, depth_scale, k);
}

Result<PinholeIntrinsics> estimateIntrinsics(const ColorCloud& c) {
  if (!c.organized())
    return makeError(ErrorCode::kInvalidArgument, "intrinsics need an organized cloud");
  Eigen::Matrix2d au = Eigen::Matrix2d::Zero(), av = Eigen::Matrix2d::Zero();
  Eigen::Vector2d bu = Eigen::Vector2d::Zero(), bv = Eigen::Vector2d::Zero();
  std::size_t n = 0;
  for (int v = 0; v < c.height; v += 2)
    for (int u = 0; u < c.width; u += 2) {
      const Eigen::Vector3f& p = c.xyz[static_cast<std::size_t>(v) * c.width + u];
      if (!p.allFinite() || p.z() <= 0.0f)
        continue;
      const Eigen::Vector2d xu(p.x() / p.z(), 1.0), xv(p.y() / p.z(), 1.0);
      au += xu * xu.transpose();
      bu += xu * u;
      av += xv * xv.transpose();
      bv += xv * v;
      ++n;
    }
  if (n < 100)
    return makeError(ErrorCode::kInvalidArgument, "too few valid points to estimate intrinsics");
  const Eigen::Vector2d su = au.ldlt().solve(bu), sv = av.ldlt().solve(bv);
  PinholeIntrinsics k{su.x(), sv.x(), su.y(), sv.y()};
  if (!k.validate().empty())
    return makeError(ErrorCode::kInvalidArgument, "the cloud is not a pinhole projection");
  return k;
}

namespace {

// The PCD v0.7 header: FIELDS with x y z, positive WIDTH and POINTS, a known DATA kind, and (for
// uncompressed binary) enough bytes for the points. Returns what is wrong, or "".
std::string checkPcdHeader(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::map<std::string, std::vector<std::string>> h;
  std::string line;
  std::size_t header_bytes = 0;
  while (std::getline(f, line)) {
    header_bytes += line.size() + 1;
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    std::vector<std::string> vals;
    for (std::string v; ss >> v;)
      vals.push_back(v);
    h[key] = vals;
    if (key == "DATA")
      break;
    if (header_bytes > 4096 || h.size() > 16)
      return "no PCD header";
  }
  for (const char* k : {"FIELDS", "SIZE", "TYPE", "WIDTH", "POINTS", "DATA"})
    if (!h.count(k) || h[k].empty())
      return std::string("header lacks ") + k;
  const std::vector<std::string>& fields = h["FIELDS"];
  for (const char* k : {"x", "y", "z"})
    if (std::find(fields.begin(), fields.end(), k) == fields.end())
      return "no x y z fields";
  if (h["SIZE"].size() != fields.size() || h["TYPE"].size() != fields.size())
    return "SIZE and TYPE do not match FIELDS";
  long width = 0, points = 0;
  try {
    width = std::stol(h["WIDTH"][0]);
    points = std::stol(h["POINTS"][0]);
  } catch (const std::exception&) {
    return "WIDTH and POINTS must be integers";
  }
  if (width <= 0 || points <= 0)
    return "no points";
  const std::string data = h["DATA"][0];
  if (data != "ascii" && data != "binary" && data != "binary_compressed")
    return "unknown DATA " + data;
  if (data == "binary") {
    std::size_t point_bytes = 0;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const std::size_t count =
          h.count("COUNT") && h["COUNT"].size() == fields.size() ? std::stoul(h["COUNT"][k]) : 1;
      point_bytes += std::stoul(h["SIZE"][k]) * count;
    }
    f.seekg(0, std::ios::end);
    const std::size_t total = static_cast<std::size_t>(f.tellg());
    if (total < header_bytes + point_bytes * static_cast<std::size_t>(points))
      return "truncated: " + std::to_string(total) + " bytes";
  }
  return {};
}

}  // namespace

Result<ColorCloud> loadPcd(const std::string& path) {
  if (!std::ifstream(path))
    return makeError(ErrorCode::kInvalidArgument, "cannot read " + path);
  // PCL's reader dereferences a header it could not parse (it crashes on a file that is not a
  // PCD at all), so check the header first.
  if (const std::string e = checkPcdHeader(path); !e.empty())
    return makeError(ErrorCode::kInvalidArgument, path + ": not a valid PCD file: " + e);
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  if (reader.read(path, blob) < 0)
    return makeError(ErrorCode::kInvalidArgument, path + ": not a valid PCD file");
  bool has_xyz = false, has_rgb = false;
  int fx = 0;
  for (const pcl::PCLPointField& f : blob.fields) {
    fx += (f.name == "x" || f.name == "y" || f.name == "z") ? 1 : 0;
    has_rgb |= f.name == "rgb" || f.name == "rgba";
  }
  has_xyz = fx == 3;
  if (!has_xyz)
    return makeError(ErrorCode::kInvalidArgument, path + ": PCD has no x y z fields");
  pcl::PointCloud<pcl::PointXYZRGBA> pc;
  pcl::fromPCLPointCloud2(blob, pc);
  ColorCloud c;
  c.width = static_cast<int>(pc.width);
  c.height = static_cast<int>(pc.height);
  if (static_cast<std::size_t>(c.width) * c.height != pc.size()) {
    c.width = static_cast<int>(pc.size());
    c.height = 1;
  }
  c.xyz.resize(pc.size());
  c.rgb.resize(pc.size());
  for (std::size_t i = 0; i < pc.size(); ++i) {
    const pcl::PointXYZRGBA& p = pc[i];
    c.xyz[i] = Eigen::Vector3f(p.x, p.y, p.z);
    if (has_rgb)
      c.rgb[i] = {p.r, p.g, p.b};
    else
      c.rgb[i] = {128, 128, 128};
  }
  if (c.organized()) {
    Result<PinholeIntrinsics> k = estimateIntrinsics(c);
    if (k)
      c.intrinsics = *k;
  }
  return c;
}

Result<bool> saveRgbdPng(const ColorCloud& c, const std::string& color_path,
                         const std::string& depth_path) {
  if (!c.organized())
    return makeError(ErrorCode::kInvalidArgument, "only organized clouds are images");
  cv::Mat bgr(c.height, c.width, CV_8UC3), depth(c.height, c.width, CV_16UC1);
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * c.width + u;
      bgr.at<cv::Vec3b>(v, u) = cv::Vec3b(c.rgb[i][2], c.rgb[i][1], c.rgb[i][0]);
      const float z = c.xyz[i].z();
      depth.at<std::uint16_t>(v, u) =
          std::isfinite(z) && z > 0.0f ? static_cast<std::uint16_t>(std::lround(z * 1000.0f)) : 0;
    }
  if (!cv::imwrite(color_path, bgr))
    return makeError(ErrorCode::kInvalidArgument, "cannot write " + color_path);
  if (!cv::imwrite(depth_path, depth))
    return makeError(ErrorCode::kInvalidArgument, "cannot write " + depth_path);
  return true;
}

}  // namespace flyaware::perception

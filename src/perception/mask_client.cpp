#include "flyaware/perception/mask_client.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "flyaware/perception/physical_prior.h"
#include "flyaware/perception/presense.h"
#include "http_post.h"

namespace flyaware::perception {

using nlohmann::json;

std::string MaskServerParams::validate() const {
  if (base_url.rfind("http://", 0) != 0 && base_url.rfind("https://", 0) != 0)
    return "base_url must start with http:// or https://";
  if (!(std::isfinite(timeout_s) && timeout_s > 0.0 && timeout_s <= 60.0))
    return "timeout_s must be in (0, 60]";
  if (retries < 0 || retries > 5)
    return "retries must be in [0, 5]";
  if (max_reply_bytes < 1024 || max_reply_bytes > (256u << 20))
    return "max_reply_bytes must be in [1 KiB, 256 MiB]";
  return {};
}

std::vector<std::uint8_t> base64Decode(const std::string& text, bool* ok) {
  auto val = [](char c) -> int {
    if (c >= 'A' && c <= 'Z')
      return c - 'A';
    if (c >= 'a' && c <= 'z')
      return c - 'a' + 26;
    if (c >= '0' && c <= '9')
      return c - '0' + 52;
    if (c == '+' || c == '-')
      return 62;
    if (c == '/' || c == '_')
      return 63;
    return -1;
  };
  std::vector<std::uint8_t> out;
  out.reserve(text.size() * 3 / 4);
  std::uint32_t acc = 0;
  int bits = 0;
  bool good = true;
  for (char c : text) {
    if (c == '=' || c == '\n' || c == '\r')
      continue;
    const int v = val(c);
    if (v < 0) {
      good = false;
      break;
    }
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>((acc >> bits) & 0xFF));
    }
  }
  if (ok)
    *ok = good;
  return good ? out : std::vector<std::uint8_t>{};
}

Result<std::vector<ObjectMask>> parseMaskResponse(const std::string& body, int width, int height) {
  json r;
  try {
    r = json::parse(body);
  } catch (const json::exception&) {
    return makeError(ErrorCode::kInvalidArgument, "mask server: answer is not JSON");
  }
  if (!r.is_object() || !r.contains("masks") || !r["masks"].is_array())
    return makeError(ErrorCode::kInvalidArgument, "mask server: answer has no masks list");
  std::vector<ObjectMask> out;
  for (std::size_t k = 0; k < r["masks"].size(); ++k) {
    const json& m = r["masks"][k];
    const std::string where = "mask server: masks[" + std::to_string(k) + "]";
    if (!m.is_object() || !m.contains("mask") || !m["mask"].is_string() || !m.contains("score") ||
        !m["score"].is_number())
      return makeError(ErrorCode::kInvalidArgument, where + " needs mask (string) and score");
    ObjectMask om;
    om.score = m["score"].get<double>();
    if (!(std::isfinite(om.score) && om.score >= 0.0 && om.score <= 1.0))
      return makeError(ErrorCode::kInvalidArgument, where + ": score must be in [0, 1]");
    if (m.contains("label") && !m["label"].is_string())
      return makeError(ErrorCode::kInvalidArgument, where + ": label must be a string");
    om.label = m.value("label", std::string());
    bool ok = false;
    const std::vector<std::uint8_t> png = base64Decode(m["mask"].get<std::string>(), &ok);
    if (!ok || png.empty())
      return makeError(ErrorCode::kInvalidArgument, where + ": mask is not base64");
    const cv::Mat img = cv::imdecode(png, cv::IMREAD_GRAYSCALE);
    if (img.empty())
      return makeError(ErrorCode::kInvalidArgument, where + ": mask is not a PNG image");
    if (img.cols != width || img.rows != height)
      return makeError(ErrorCode::kInvalidArgument,
                       where + ": mask is " + std::to_string(img.cols) + "x" +
                           std::to_string(img.rows) + ", the image " + std::to_string(width) + "x" +
                           std::to_string(height));
    om.mask.assign(img.begin<std::uint8_t>(), img.end<std::uint8_t>());
    out.push_back(std::move(om));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const ObjectMask& a, const ObjectMask& b) { return a.score > b.score; });
  return out;
}

Result<MaskClient> MaskClient::create(const MaskServerParams& params) {
  if (const std::string e = params.validate(); !e.empty())
    return makeError(ErrorCode::kInvalidArgument, "mask server: " + e);
  return MaskClient(params);
}

Result<std::vector<ObjectMask>> MaskClient::segment(const RgbImage& image,
                                                    const std::string& prompt) const {
  const std::vector<std::uint8_t> png = encodePng(image);
  if (png.empty())
    return makeError(ErrorCode::kInvalidArgument, "mask server: empty or malformed image");
  const json req = {{"prompt", prompt},
                    {"image",
                     {{"format", "png"},
                      {"width", image.width},
                      {"height", image.height},
                      {"data", base64Encode(png)}}}};
  std::string url = params_.base_url;
  if (!url.empty() && url.back() == '/')
    url.pop_back();
  url += "/segment";
  Error last = makeError(ErrorCode::kInvalidArgument, "mask server: no attempt made");
  for (int attempt = 0; attempt <= params_.retries; ++attempt) {
    const HttpReply r =
        httpPostJson(url, req.dump(), {}, params_.timeout_s, params_.max_reply_bytes);
    if (!r.transport_error.empty()) {
      last = makeError(ErrorCode::kInvalidArgument,
                       "mask server: request failed: " + r.transport_error);
      continue;
    }
    if (r.status != 200) {
      last = makeError(ErrorCode::kInvalidArgument,
                       "mask server: HTTP status " + std::to_string(r.status));
      if (r.status >= 400 && r.status < 500 && r.status != 429)
        break;
      continue;
    }
    Result<std::vector<ObjectMask>> m = parseMaskResponse(r.body, image.width, image.height);
    if (m)
      return m;
    last = m.error();
  }
  return last;
}

}  // namespace flyaware::perception

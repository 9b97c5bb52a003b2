// Physical-prior backends (paper Sec. III-A-3): the offline knowledge base and the VLM client.
#include "flyaware/perception/physical_prior.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "http_post.h"
#include "yaml_fields.h"

namespace flyaware::perception {

using nlohmann::json;

std::string checkPhysicalBounds(const PhysicalPrior& p) {
  if (!(std::isfinite(p.density_kg_m3) && p.density_kg_m3 >= 10.0 && p.density_kg_m3 <= 22000.0))
    return "density_kg_m3 " + std::to_string(p.density_kg_m3) + " outside [10, 22000]";
  if (!(std::isfinite(p.beta) && p.beta > 0.0 && p.beta <= 1.0))
    return "beta " + std::to_string(p.beta) + " outside (0, 1]";
  for (int k = 0; k < 3; ++k)
    if (!(std::isfinite(p.alpha[k]) && p.alpha[k] > 0.0 && p.alpha[k] <= 2.0))
      return "alpha[" + std::to_string(k) + "] " + std::to_string(p.alpha[k]) + " outside (0, 2]";
  return {};
}

std::string VlmParams::validate() const {
  if (base_url.rfind("http://", 0) != 0 && base_url.rfind("https://", 0) != 0)
    return "base_url must start with http:// or https://";
  if (model.empty())
    return "model must not be empty";
  if (api_key_env.empty() && api_key_file.empty())
    return "api_key_env or api_key_file must name where the key is";
  if (prompt_template_file.empty())
    return "prompt_template_file is required";
  if (!(std::isfinite(timeout_s) && timeout_s > 0.0 && timeout_s <= 120.0))
    return "timeout_s must be in (0, 120]";
  if (retries < 0 || retries > 5)
    return "retries must be in [0, 5]";
  if (max_reply_bytes < 1024 || max_reply_bytes > (64u << 20))
    return "max_reply_bytes must be in [1 KiB, 64 MiB]";
  return {};
}

Result<PhysicalPrior> parseVlmResponse(const std::string& body) {
  json reply;
  try {
    reply = json::parse(body);
  } catch (const json::exception&) {
    return makeError(ErrorCode::kInvalidArgument, "VLM response is not JSON");
  }
  if (reply.contains("error")) {
    // OpenAI-style {"error": {"message": ...}}; any other shape is reported without its text.
    const json& e = reply["error"];
    const bool text = e.is_object() && e.contains("message") && e["message"].is_string();
    return makeError(
        ErrorCode::kInvalidArgument,
        "VLM API error: " + (text ? e["message"].get<std::string>() : std::string("?")));
  }
  if (!reply.contains("choices") || !reply["choices"].is_array() || reply["choices"].empty() ||
      !reply["choices"][0].contains("message") ||
      !reply["choices"][0]["message"].contains("content") ||
      !reply["choices"][0]["message"]["content"].is_string())
    return makeError(ErrorCode::kInvalidArgument, "VLM response has no choices[0].message.content");
  std::string content = reply["choices"][0]["message"]["content"].get<std::string>();
  // Tolerate a Markdown code fence around the object, nothing else.
  if (content.rfind("```", 0) == 0) {
    const std::size_t a = content.find('\n'), b = content.rfind("```");
    if (a != std::string::npos && b != std::string::npos && b > a)
      content = content.substr(a + 1, b - a - 1);
  }
  json ans;
  try {
    ans = json::parse(content);
  } catch (const json::exception&) {
    return makeError(ErrorCode::kInvalidArgument, "VLM answer is not a JSON object");
  }
  if (!ans.is_object())
    return makeError(ErrorCode::kInvalidArgument, "VLM answer is not a JSON object");
  static const char* const kKeys[] = {"beta", "alpha", "density_kg_m3", "rationale"};
  for (const char* k : kKeys)
    if (!ans.contains(k))
      return makeError(ErrorCode::kInvalidArgument, std::string("VLM answer lacks key ") + k);
  for (auto it = ans.begin(); it != ans.end(); ++it)
    if (std::find_if(std::begin(kKeys), std::end(kKeys),
                     [&](const char* k) { return it.key() == k; }) == std::end(kKeys))
      return makeError(ErrorCode::kInvalidArgument, "VLM answer has unexpected key " + it.key());
  if (!ans["beta"].is_number() || !ans["density_kg_m3"].is_number() ||
      !ans["rationale"].is_string() || !ans["alpha"].is_array() || ans["alpha"].size() != 3)
    return makeError(ErrorCode::kInvalidArgument,
                     "VLM answer has wrong types (beta, density_kg_m3 numbers, alpha [3], "
                     "rationale string)");
  PhysicalPrior p;
  p.beta = ans["beta"].get<double>();
  p.density_kg_m3 = ans["density_kg_m3"].get<double>();
  for (int k = 0; k < 3; ++k) {
    if (!ans["alpha"][k].is_number())
      return makeError(ErrorCode::kInvalidArgument, "VLM answer: alpha must hold 3 numbers");
    p.alpha[k] = ans["alpha"][k].get<double>();
  }
  p.rationale = ans["rationale"].get<std::string>();
  if (const std::string e = checkPhysicalBounds(p); !e.empty())
    return makeError(ErrorCode::kInvalidArgument, "VLM answer physically implausible: " + e);
  p.density_min_kg_m3 = 0.8 * p.density_kg_m3;  // the VLM gives no range: +-20 %
  p.density_max_kg_m3 = 1.2 * p.density_kg_m3;
  p.confidence = 0.7f;
  p.backend = "vlm";
  return p;
}

std::string renderPromptTemplate(const std::string& tmpl, const PriorQuery& q) {
  auto fmt = [](double v) {
    std::ostringstream s;
    s.precision(3);
    s << std::fixed << v;
    return s.str();
  };
  const std::pair<std::string, std::string> subs[] = {{"{description}", q.description},
                                                      {"{shape}", shapeName(q.shape)},
                                                      {"{l}", fmt(q.size_m.x())},
                                                      {"{w}", fmt(q.size_m.y())},
                                                      {"{h}", fmt(q.size_m.z())}};
  std::string out;
  std::istringstream in(tmpl);
  for (std::string line; std::getline(in, line);)
    if (line.rfind('#', 0) != 0)
      out += line + "\n";
  for (const auto& [key, value] : subs)
    for (std::size_t pos = 0; (pos = out.find(key, pos)) != std::string::npos; pos += value.size())
      out.replace(pos, key.size(), value);
  return out;
}

std::string base64Encode(const std::vector<std::uint8_t>& d) {
  static const char* const t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((d.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < d.size(); i += 3) {
    const std::uint32_t v = (static_cast<std::uint32_t>(d[i]) << 16) |
                            (i + 1 < d.size() ? static_cast<std::uint32_t>(d[i + 1]) << 8 : 0) |
                            (i + 2 < d.size() ? d[i + 2] : 0);
    out.push_back(t[(v >> 18) & 63]);
    out.push_back(t[(v >> 12) & 63]);
    out.push_back(i + 1 < d.size() ? t[(v >> 6) & 63] : '=');
    out.push_back(i + 2 < d.size() ? t[v & 63] : '=');
  }
  return out;
}

struct VlmClient::Impl {
  VlmParams params;
  std::string system_text, user_template;
  std::string api_key;  // never logged
  mutable int attempts = 0;
};

VlmClient::VlmClient(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VlmClient::~VlmClient() = default;
VlmClient::VlmClient(VlmClient&&) noexcept = default;
VlmClient& VlmClient::operator=(VlmClient&&) noexcept = default;
int VlmClient::attempts() const {
  return impl_->attempts;
}

Result<VlmClient> VlmClient::create(const VlmParams& params) {
  if (const std::string e = params.validate(); !e.empty())
    return makeError(ErrorCode::kInvalidArgument, "vlm: " + e);
  auto impl = std::make_unique<Impl>();
  impl->params = params;
  Result<std::string> tmpl = readTextFile(params.prompt_template_file, "vlm prompt template");
  if (!tmpl)
    return makeError(ErrorCode::kInvalidArgument,
                     "vlm: prompt_template_file: " + tmpl.error().message);
  const std::size_t sep = tmpl->find("\n---\n");
  if (sep == std::string::npos)
    return makeError(ErrorCode::kInvalidArgument,
                     "vlm prompt template " + params.prompt_template_file +
                         ": needs a line '---' between the system and the user message");
  impl->system_text = tmpl->substr(0, sep + 1);
  impl->user_template = tmpl->substr(sep + 5);
  if (!params.api_key_file.empty()) {
    std::ifstream f(params.api_key_file);
    if (!f || !std::getline(f, impl->api_key) || impl->api_key.empty())
      return makeError(ErrorCode::kInvalidArgument,
                       "vlm: api_key_file " + params.api_key_file + " is unreadable or empty");
  } else {
    const char* k = std::getenv(params.api_key_env.c_str());
    if (!k || !*k)
      return makeError(
          ErrorCode::kInvalidArgument,
          "vlm: environment variable " + params.api_key_env + " (api_key_env) is unset");
    impl->api_key = k;
  }
  return VlmClient(std::move(impl));
}

Result<PhysicalPrior> VlmClient::query(const PriorQuery& q) const {
  const Impl& s = *impl_;
  json user_content = json::array();
  user_content.push_back({{"type", "text"}, {"text", renderPromptTemplate(s.user_template, q)}});
  if (!q.crop_png.empty())
    user_content.push_back(
        {{"type", "image_url"},
         {"image_url", {{"url", "data:image/png;base64," + base64Encode(q.crop_png)}}}});
  const json request = {
      {"model", s.params.model},
      {"temperature", 0},
      {"response_format", {{"type", "json_object"}}},
      {"messages",
       json::array({{{"role", "system"}, {"content", renderPromptTemplate(s.system_text, q)}},
                    {{"role", "user"}, {"content", user_content}}})}};
  const std::string payload = request.dump();
  std::string url = s.params.base_url;
  if (!url.empty() && url.back() == '/')
    url.pop_back();
  url += "/chat/completions";
  Error last = makeError(ErrorCode::kInvalidArgument, "vlm: no attempt made");
  // An error may quote the server, and a server may quote the key: it never leaves redacted.
  auto redacted = [&](Error e) {
    for (std::size_t pos = 0;
         !s.api_key.empty() && (pos = e.message.find(s.api_key, pos)) != std::string::npos;)
      e.message.replace(pos, s.api_key.size(), "***");
    return e;
  };
  for (int attempt = 0; attempt <= s.params.retries; ++attempt) {
    ++s.attempts;
    const HttpReply r = httpPostJson(url, payload, {"Authorization: Bearer " + s.api_key},
                                     s.params.timeout_s, s.params.max_reply_bytes);
    if (!r.transport_error.empty()) {
      last = makeError(ErrorCode::kInvalidArgument, "vlm: request failed: " + r.transport_error);
      continue;
    }
    const long status = r.status;
    const std::string& body = r.body;
    if (status != 200) {
      last = makeError(ErrorCode::kInvalidArgument, "vlm: HTTP status " + std::to_string(status));
      if (status >= 400 && status < 500 && status != 429)
        break;  // a client error will not improve on retry
      continue;
    }
    Result<PhysicalPrior> p = parseVlmResponse(body);
    if (p)
      return p;
    last = p.error();  // malformed or absurd: ask again, then fall back
  }
  return redacted(last);
}

PhysicalPriorEstimator::PhysicalPriorEstimator(KnowledgeBase kb, std::unique_ptr<VlmClient> vlm)
    : kb_(std::move(kb)), vlm_(std::move(vlm)) {}

PhysicalPrior PhysicalPriorEstimator::estimate(const PriorQuery& q, std::string* error) const {
  std::string why;
  if (vlm_) {
    Result<PhysicalPrior> p = vlm_->query(q);
    if (p)
      return *p;
    why = p.error().message;
  }
  Result<PhysicalPrior> kb = kb_.query(q);
  if (!kb) {
    if (error)
      *error = kb.error().message;
    PhysicalPrior none;
    none.backend = "none";
    none.rationale = kb.error().message;
    return none;
  }
  PhysicalPrior p = *kb;
  if (!why.empty())
    p.rationale = "VLM failed (" + why + "); knowledge base: " + p.rationale;
  if (error)
    *error = why;
  return p;
}

PhysicalPrior choosePrior(const std::optional<Result<PhysicalPrior>>& remote,
                          const PhysicalPriorEstimator& local, const PriorQuery& q,
                          std::string* why_local) {
  why_local->clear();
  if (remote && remote->ok()) {
    const std::string e = checkPhysicalBounds(remote->value());
    if (e.empty())
      return remote->value();
    *why_local = "answered an implausible prior (" + e + ")";
  } else if (remote) {
    *why_local = "failed (" + remote->error().message + ")";
  }
  return local.estimate(q);
}

}  // namespace flyaware::perception

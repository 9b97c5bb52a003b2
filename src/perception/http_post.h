// One HTTP POST of a JSON body with libcurl (internal to flyaware_perception): the VLM and the
// mask-server clients share it.
#pragma once

#include <string>
#include <vector>

namespace flyaware::perception {

struct HttpReply {
  std::string transport_error;  ///< non-empty when no HTTP answer came (timeout, refused, ...)
  long status = 0;
  std::string body;
};

/// POSTs `payload` (application/json) to `url` with the extra `headers` ("Name: value"). The
/// timeout covers the whole request; connecting gets at most min(5 s, timeout).
HttpReply httpPostJson(const std::string& url, const std::string& payload,
                       const std::vector<std::string>& headers, double timeout_s);

}  // namespace flyaware::perception

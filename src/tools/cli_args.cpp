#include "cli_args.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace flyaware::cli {

double parseNumber(const std::string& s, const std::string& what) {
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (s.empty() || end == begin || *end != '\0' || errno == ERANGE) {
    throw InputError(what + ": '" + s + "' is not a number");
  }
  if (!std::isfinite(v))
    throw InputError(what + ": '" + s + "' is not a finite number");
  return v;
}

Args::Args(int argc, char** argv) {
  if (argc < 2)
    throw InputError("missing subcommand (try 'flyaware help')");
  command_ = argv[1];
  for (int i = 2; i < argc; ++i) {
    std::string key = argv[i];
    if (key == "--help" || key == "-h") {
      help_ = true;
      continue;
    }
    if (key.rfind("--", 0) != 0 || key.size() < 3) {
      throw InputError("unexpected argument '" + key + "' (options are --key value)");
    }
    key = key.substr(2);
    std::string value;
    const std::size_t eq = key.find('=');
    if (eq != std::string::npos) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
    } else {
      if (i + 1 >= argc)
        throw InputError("option --" + key + " needs a value");
      value = argv[++i];
    }
    if (!options_.emplace(key, value).second)
      throw InputError("option --" + key + " repeated");
  }
}

std::string Args::text(const std::string& key) const {
  const auto it = options_.find(key);
  if (it == options_.end())
    throw InputError("missing option --" + key);
  return it->second;
}

double Args::number(const std::string& key) const {
  return parseNumber(text(key), "--" + key);
}

std::vector<double> Args::numbers(const std::string& key, std::size_t n) const {
  const std::string s = text(key);
  std::vector<double> out;
  std::stringstream parts(s);
  std::string part;
  while (std::getline(parts, part, ','))
    out.push_back(parseNumber(part, "--" + key));
  if (!s.empty() && s.back() == ',')
    out.push_back(parseNumber("", "--" + key));
  if (out.size() != n) {
    throw InputError("--" + key + " needs " + std::to_string(n) +
                     " comma-separated numbers, got '" + s + "'");
  }
  return out;
}

Eigen::Vector3d Args::vector3(const std::string& key) const {
  const std::vector<double> v = numbers(key, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

void Args::allowOnly(const std::vector<std::string>& allowed) const {
  for (const auto& [key, value] : options_) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      throw InputError("unknown option --" + key + " for '" + command_ + "'");
    }
  }
}

}  // namespace flyaware::cli

// Argument parsing for the `flyaware` CLI: `SUBCOMMAND --key value ...`, strict numbers.
#pragma once

#include <Eigen/Core>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace flyaware::cli {

/// Bad user input: the CLI prints "error: <what>" and exits 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Parsed command line: the subcommand and its `--key value` options.
class Args {
 public:
  /// Parses argv[1..]; throws InputError on a dangling or repeated option.
  Args(int argc, char** argv);

  const std::string& command() const { return command_; }
  /// --help (or -h) was given: the subcommand's usage is wanted, not its result.
  bool help() const { return help_; }
  bool has(const std::string& key) const { return options_.count(key) > 0; }
  /// The raw value of --key; throws InputError when missing.
  std::string text(const std::string& key) const;
  /// --key as one finite number.
  double number(const std::string& key) const;
  /// --key as a comma-separated list of exactly n finite numbers.
  std::vector<double> numbers(const std::string& key, std::size_t n) const;
  /// --key as three finite numbers.
  Eigen::Vector3d vector3(const std::string& key) const;
  /// Throws InputError if an option outside `allowed` was given.
  void allowOnly(const std::vector<std::string>& allowed) const;

 private:
  std::string command_;
  bool help_ = false;
  std::map<std::string, std::string> options_;
};

/// Parses one finite number from the whole of `s`; throws InputError naming `what`.
double parseNumber(const std::string& s, const std::string& what);

}  // namespace flyaware::cli

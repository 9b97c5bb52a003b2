// Error reporting for the core: functions that can fail on their input return a
// Result<T> instead of throwing, so control loops can hold their last good output.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace flyaware {

/// Why a core function refused its input.
enum class ErrorCode {
  kInvalidArgument,  ///< non-finite, negative or malformed input
  kUnreachable,      ///< a pose outside the arm's workspace
  kJointLimit,       ///< a joint angle outside its configured range
  kSingular,         ///< a configuration where the Jacobian cannot be inverted
  kNotPositiveDefinite,
};

/// A failed computation: a machine-readable code and a message for a person.
struct Error {
  ErrorCode code = ErrorCode::kInvalidArgument;
  std::string message;
};

/// Either a value or an Error. Cheap to construct; never throws on access misuse
/// checks beyond the std::variant ones (call ok() first).
template <typename T>
class Result {
 public:
  Result(T value) : data_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : data_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  /// True when a value is held.
  bool ok() const { return std::holds_alternative<T>(data_); }
  explicit operator bool() const { return ok(); }
  /// The value; only valid when ok().
  const T& value() const& { return std::get<T>(data_); }
  T& value() & { return std::get<T>(data_); }
  T&& value() && { return std::get<T>(std::move(data_)); }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }
  /// The error; only valid when !ok().
  const Error& error() const { return std::get<Error>(data_); }

 private:
  std::variant<T, Error> data_;
};

/// Builds an Error result in one expression.
inline Error makeError(ErrorCode code, std::string message) {
  return Error{code, std::move(message)};
}

}  // namespace flyaware

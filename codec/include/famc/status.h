// famc/status.h: the error type of the whole public API (no exceptions cross it).
//
// A Status is either OK or carries a code and a human-readable message that names what is wrong
// (file, line, field). StatusOr<T> holds either a T or a non-OK Status. Both are cheap to move,
// value types, and safe to use from any thread (no shared state).
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace famc {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,    // a parameter or option is out of range
  kNotFound,           // a file or folder does not exist
  kIoError,            // reading or writing failed
  kParseError,         // an input file is malformed
  kCorruptData,        // a bitstream is truncated, fails its CRC, or is inconsistent
  kUnsupported,        // a valid but unsupported feature or version
  kResourceExhausted,  // a size exceeds the configured limits
  kCancelled,          // the operation was cancelled through its token
  kInternal,           // a bug: an invariant of the library did not hold
};

const char* StatusCodeName(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  static Status Ok() { return Status(); }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // "CodeName: message", or "OK".
  std::string ToString() const;

  // Returns a copy whose message is prefixed by `context` ("context: message").
  Status WithContext(const std::string& context) const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status InvalidArgumentError(std::string m) {
  return {StatusCode::kInvalidArgument, std::move(m)};
}
inline Status NotFoundError(std::string m) { return {StatusCode::kNotFound, std::move(m)}; }
inline Status IoError(std::string m) { return {StatusCode::kIoError, std::move(m)}; }
inline Status ParseError(std::string m) { return {StatusCode::kParseError, std::move(m)}; }
inline Status CorruptDataError(std::string m) { return {StatusCode::kCorruptData, std::move(m)}; }
inline Status UnsupportedError(std::string m) { return {StatusCode::kUnsupported, std::move(m)}; }
inline Status ResourceExhaustedError(std::string m) {
  return {StatusCode::kResourceExhausted, std::move(m)};
}
inline Status CancelledError(std::string m) { return {StatusCode::kCancelled, std::move(m)}; }
inline Status InternalError(std::string m) { return {StatusCode::kInternal, std::move(m)}; }

template <typename T>
class [[nodiscard]] StatusOr {
 public:
  StatusOr(T value) : data_(std::move(value)) {}        // NOLINT: implicit by design
  StatusOr(Status status) : data_(std::move(status)) {  // NOLINT: implicit by design
    assert(!std::get<Status>(data_).ok() && "StatusOr built from an OK status");
    if (std::get<Status>(data_).ok()) data_ = InternalError("StatusOr built from an OK status");
  }

  bool ok() const { return std::holds_alternative<T>(data_); }
  Status status() const { return ok() ? Status::Ok() : std::get<Status>(data_); }

  // Precondition: ok().
  T& value() & { return std::get<T>(data_); }
  const T& value() const& { return std::get<T>(data_); }
  T&& value() && { return std::get<T>(std::move(data_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

 private:
  std::variant<T, Status> data_;
};

}  // namespace famc

#define FAMC_CONCAT_INNER_(a, b) a##b
#define FAMC_CONCAT_(a, b) FAMC_CONCAT_INNER_(a, b)

// Returns from the current function when `expr` (a Status) is not OK.
#define FAMC_RETURN_IF_ERROR(expr)               \
  do {                                           \
    ::famc::Status famc_status_ = (expr);        \
    if (!famc_status_.ok()) return famc_status_; \
  } while (0)

// `lhs = value of expr` (a StatusOr), or returns its Status when not OK.
#define FAMC_ASSIGN_OR_RETURN(lhs, expr) \
  FAMC_ASSIGN_OR_RETURN_IMPL_(FAMC_CONCAT_(famc_statusor_, __LINE__), lhs, expr)
#define FAMC_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, expr) \
  auto tmp = (expr);                                \
  if (!tmp.ok()) return tmp.status();               \
  lhs = std::move(tmp).value()

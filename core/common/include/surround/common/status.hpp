// Recoverable errors as values: Status and Result<T>. Nothing in core/ throws these
// across a module boundary; the server maps them to grpc::Status at its edge.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace surround {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,     // the caller's input is wrong (a value out of range, NaN, a bad key)
  kNotFound,            // a file, key or session that does not exist
  kOutOfRange,          // e.g. a timestamp that goes backwards
  kFailedPrecondition,  // the operation is not allowed in the current state
  kDataLoss,            // a file exists but cannot be parsed or decoded
  kUnavailable,         // a transient condition: try again
  kInternal,            // a bug: an invariant did not hold
};

const char* status_code_name(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status ok_status() { return {}; }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // "INVALID_ARGUMENT: message" (or "OK").
  std::string to_string() const;

  // Prefixes the message with context, e.g. "reading can.jsonl line 12: ".
  Status with_context(const std::string& context) const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status invalid_argument(std::string m) { return {StatusCode::kInvalidArgument, std::move(m)}; }
inline Status not_found(std::string m) { return {StatusCode::kNotFound, std::move(m)}; }
inline Status out_of_range(std::string m) { return {StatusCode::kOutOfRange, std::move(m)}; }
inline Status failed_precondition(std::string m) { return {StatusCode::kFailedPrecondition, std::move(m)}; }
inline Status data_loss(std::string m) { return {StatusCode::kDataLoss, std::move(m)}; }
inline Status internal_error(std::string m) { return {StatusCode::kInternal, std::move(m)}; }

// A value or the Status that says why there is none.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Status status) : data_(std::move(status)) {  // NOLINT: implicit by design
    assert(!std::get<Status>(data_).ok() && "Result needs a value or an error status");
  }

  bool ok() const { return std::holds_alternative<T>(data_); }
  explicit operator bool() const { return ok(); }

  const Status& status() const {
    static const Status kOk;
    return ok() ? kOk : std::get<Status>(data_);
  }
  T& value() & { return std::get<T>(data_); }
  const T& value() const& { return std::get<T>(data_); }
  T&& value() && { return std::get<T>(std::move(data_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

 private:
  std::variant<T, Status> data_;
};

}  // namespace surround

// Returns early from a function returning Status or Result<T> when expr is an error.
#define SURROUND_RETURN_IF_ERROR(expr)           \
  do {                                           \
    ::surround::Status _surround_st = (expr);    \
    if (!_surround_st.ok()) return _surround_st; \
  } while (0)

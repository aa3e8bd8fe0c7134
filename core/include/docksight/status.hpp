#pragma once
// Status and Result: how every fallible DockSight call reports failure. A failure carries a
// message meant for an operator (what failed and why), never an exception across a plugin
// boundary.
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

namespace docksight::core {

enum class StatusCode {
  Ok = 1,
  Error,
  EndOfStream,  // a finite source (file, sequence) has no more frames
  Timeout,      // nothing arrived in time; trying again may succeed
  // A live source lost its device (it stopped answering); the source keeps trying to reopen
  // it, so grabbing again may succeed once the device is back.
  Disconnected,
};

class [[nodiscard]] Status final {
 public:
  static Status ok() { return Status{StatusCode::Ok, {}}; }
  static Status error(std::string message) { return Status{StatusCode::Error, std::move(message)}; }
  static Status endOfStream() { return Status{StatusCode::EndOfStream, "end of stream"}; }
  static Status timeout(std::string message) { return Status{StatusCode::Timeout, std::move(message)}; }
  static Status disconnected(std::string message) { return Status{StatusCode::Disconnected, std::move(message)}; }

  bool isOk() const { return code_ == StatusCode::Ok; }
  explicit operator bool() const { return isOk(); }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

 private:
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  StatusCode code_ = StatusCode::Ok;
  std::string message_;
};

// A number as a message shows it: short, with an exponent when very large or small (1e+308,
// not three hundred digits).
inline std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

// A value or the Status saying why there is none.
template <typename T>
class [[nodiscard]] Result final {
 public:
  Result(T value) : value_(std::move(value)), status_(Status::ok()) {}  // NOLINT: implicit by design
  Result(Status failure) : status_(std::move(failure)) {}                // NOLINT: implicit by design

  bool isOk() const { return value_.has_value(); }
  explicit operator bool() const { return isOk(); }
  const Status& status() const { return status_; }
  const std::string& error() const { return status_.message(); }
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace docksight::core

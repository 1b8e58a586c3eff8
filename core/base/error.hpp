#pragma once
// The one error type of the core. The C ABI maps each code to an e2e_status_t and the message to
// e2e_last_error(), so messages must say what was wrong and where (file, line, field).
#include <stdexcept>
#include <string>

namespace e2e {

enum class ErrorCode {
  kInvalidArg,
  kIo,
  kFormat,
  kBufferTooSmall,
  kBadState,
  kAbiMismatch,
  kRender,
  kOutOfMemory,
  kInternal,
};

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

[[noreturn]] inline void fail(ErrorCode code, const std::string& message) {
  throw Error(code, message);
}

// Checks an argument; the message names the parameter and what it must be.
inline void require(bool ok, const std::string& message) {
  if (!ok) fail(ErrorCode::kInvalidArg, message);
}

}  // namespace e2e

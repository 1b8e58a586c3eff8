#pragma once
// The code of the e2e::Error a call throws, for the env layer's tests; nullopt when none is thrown.
#include <functional>
#include <optional>
#include <string>

#include "core/base/error.hpp"

namespace e2e::env::testing {

inline std::optional<ErrorCode> code_of(const std::function<void()>& f,
                                        std::string* message = nullptr) {
  try {
    f();
  } catch (const Error& e) {
    if (message) *message = e.what();
    return e.code();
  }
  return std::nullopt;
}

}  // namespace e2e::env::testing

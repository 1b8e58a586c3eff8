#include <cstring>
#include <string>

#include "capi/src/api_guard.hpp"
#include "e2e/e2e.h"

namespace e2e::capi {
namespace {
thread_local std::string g_last_error;
thread_local std::string g_last_result;  // the last job's text result (copy_job_result_out)
}  // namespace

void set_last_error(const std::string& message) {
  g_last_error = message;
}
void clear_last_error() {
  g_last_error.clear();
}
const char* last_error_cstr() {
  return g_last_error.c_str();
}

e2e_status_t to_status(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArg:
      return E2E_ERR_INVALID_ARG;
    case ErrorCode::kIo:
      return E2E_ERR_IO;
    case ErrorCode::kFormat:
      return E2E_ERR_FORMAT;
    case ErrorCode::kBufferTooSmall:
      return E2E_ERR_BUFFER_TOO_SMALL;
    case ErrorCode::kBadState:
      return E2E_ERR_BAD_STATE;
    case ErrorCode::kAbiMismatch:
      return E2E_ERR_ABI_MISMATCH;
    case ErrorCode::kRender:
      return E2E_ERR_RENDER;
    case ErrorCode::kOutOfMemory:
      return E2E_ERR_OUT_OF_MEMORY;
    case ErrorCode::kInternal:
      return E2E_ERR_INTERNAL;
  }
  return E2E_ERR_INTERNAL;
}

void copy_string_out(const std::string& s, char* buf, size_t cap, size_t* needed) {
  if (needed) *needed = s.size() + 1;
  if (buf == nullptr) {
    if (needed == nullptr) fail(ErrorCode::kInvalidArg, "both buffer and size pointer are NULL");
    return;
  }
  if (cap < s.size() + 1)
    fail(ErrorCode::kBufferTooSmall,
         "buffer of " + std::to_string(cap) + " bytes, need " + std::to_string(s.size() + 1));
  std::memcpy(buf, s.c_str(), s.size() + 1);
}

void copy_job_result_out(const std::string& s, char* buf, size_t cap, size_t* needed) {
  g_last_result = s;
  copy_string_out(s, buf, cap, needed);
}

void clear_last_result() {
  g_last_result.clear();
}

void keep_job_result(std::string json) {
  g_last_result = std::move(json);
}

const std::string& last_result() {
  return g_last_result;
}

ProgressFn progress_bridge(e2e_progress_fn fn, void* user) {
  if (fn == nullptr) return {};
  return [fn, user](const Progress& pr) {
    e2e_progress_t c{};
    c.struct_size = sizeof(e2e_progress_t);
    c.stage = pr.stage.c_str();
    c.done = pr.done;
    c.total = pr.total;
    c.elapsed_s = pr.elapsed_s;
    c.message = pr.message.c_str();
    return fn(user, &c) == 0;
  };
}

}  // namespace e2e::capi

extern "C" {

E2E_API const char* e2e_status_string(e2e_status_t status) {
  switch (status) {
    case E2E_OK:
      return "E2E_OK";
    case E2E_ERR_INVALID_ARG:
      return "E2E_ERR_INVALID_ARG";
    case E2E_ERR_IO:
      return "E2E_ERR_IO";
    case E2E_ERR_FORMAT:
      return "E2E_ERR_FORMAT";
    case E2E_ERR_BUFFER_TOO_SMALL:
      return "E2E_ERR_BUFFER_TOO_SMALL";
    case E2E_ERR_BAD_STATE:
      return "E2E_ERR_BAD_STATE";
    case E2E_ERR_ABI_MISMATCH:
      return "E2E_ERR_ABI_MISMATCH";
    case E2E_ERR_RENDER:
      return "E2E_ERR_RENDER";
    case E2E_ERR_OUT_OF_MEMORY:
      return "E2E_ERR_OUT_OF_MEMORY";
    case E2E_ERR_INTERNAL:
      return "E2E_ERR_INTERNAL";
  }
  return "E2E_ERR_UNKNOWN";
}

E2E_API const char* e2e_last_error(void) {
  return e2e::capi::last_error_cstr();
}

E2E_API e2e_status_t e2e_last_result(char* buf, size_t cap, size_t* needed) {
  return e2e::capi::api_call("e2e_last_result", [&] {
    e2e::capi::copy_string_out(e2e::capi::last_result(), buf, cap, needed);
  });
}

#define E2E_STR2(x) #x
#define E2E_STR(x) E2E_STR2(x)
E2E_API const char* e2e_version_string(void) {
  return E2E_STR(E2E_VERSION_MAJOR) "." E2E_STR(E2E_VERSION_MINOR) "." E2E_STR(E2E_VERSION_PATCH);
}

E2E_API uint32_t e2e_abi_version(void) {
  return E2E_ABI_VERSION;
}
}

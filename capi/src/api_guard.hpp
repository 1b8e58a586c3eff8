#pragma once
// Every exported function runs its body through api_call(): C++ exceptions never cross the ABI,
// each becomes a status and a thread-local message for e2e_last_error().
#include <algorithm>
#include <cstring>
#include <new>
#include <string>

#include "core/base/error.hpp"
#include "core/base/progress.hpp"
#include "e2e/e2e_base.h"

namespace e2e::capi {

void set_last_error(const std::string& message);
void clear_last_error();
const char* last_error_cstr();
e2e_status_t to_status(ErrorCode code);

template <typename Body>
e2e_status_t api_call(const char* function, Body&& body) noexcept {
  try {
    clear_last_error();
    body();
    return E2E_OK;
  } catch (const Error& e) {
    set_last_error(std::string(function) + ": " + e.what());
    return to_status(e.code());
  } catch (const std::bad_alloc&) {
    set_last_error(std::string(function) + ": out of memory");
    return E2E_ERR_OUT_OF_MEMORY;
  } catch (const std::exception& e) {
    set_last_error(std::string(function) + ": internal error: " + e.what());
    return E2E_ERR_INTERNAL;
  } catch (...) {
    set_last_error(std::string(function) + ": internal error (unknown exception)");
    return E2E_ERR_INTERNAL;
  }
}

// Checks an out-pointer or handle argument.
inline void require_arg(const void* p, const char* name) {
  if (p == nullptr) fail(ErrorCode::kInvalidArg, std::string(name) + " is NULL");
}

// Checks a parameter struct: a struct_size larger than this build knows is a newer caller.
template <typename Params>
void require_params(const Params* p, const char* name) {
  require_arg(p, name);
  if (p->struct_size > sizeof(Params))
    fail(ErrorCode::kAbiMismatch,
         std::string(name) + ".struct_size " + std::to_string(p->struct_size) +
             " is larger than this library's " + std::to_string(sizeof(Params)));
  if (p->struct_size < sizeof(uint32_t))
    fail(ErrorCode::kInvalidArg, std::string(name) + ".struct_size is not set (use the " +
                                     "matching e2e_*_default_params)");
}

// A caller's parameter struct read over the defaults: only its struct_size bytes are its own, so
// an older caller's shorter struct leaves the fields appended since at their defaults. NULL is
// kInvalidArg, or the defaults with read_optional_params. The result keeps the caller's
// struct_size.
template <typename Params>
Params read_params(const Params* params, Params defaults, const char* name) {
  require_params(params, name);
  std::memcpy(static_cast<void*>(&defaults), params, params->struct_size);
  return defaults;
}
template <typename Params>
Params read_optional_params(const Params* params, Params defaults, const char* name) {
  return params == nullptr ? defaults : read_params(params, defaults, name);
}

// Fills a caller's parameter struct of `size` bytes with the defaults: the current struct or an
// older, shorter one (fields are only ever appended), whose struct_size becomes `size`; only those
// bytes are written. A larger size than this library knows is a newer caller.
template <typename Params>
void fill_defaults(Params* out, std::size_t size, const Params& defaults) {
  require_arg(out, "params");
  if (size > sizeof(Params))
    fail(ErrorCode::kAbiMismatch, "size " + std::to_string(size) +
                                      " is larger than this library's parameter struct (" +
                                      std::to_string(sizeof(Params)) + " bytes)");
  if (size < sizeof(uint32_t))
    fail(ErrorCode::kInvalidArg, "size " + std::to_string(size) + " cannot hold struct_size");
  Params v = defaults;
  v.struct_size = static_cast<uint32_t>(size);
  std::memcpy(out, &v, size);
}

// Copies a string into a caller buffer with the size-query convention: *needed always gets the
// size including the terminating NUL; a NULL or short buffer is E2E_ERR_BUFFER_TOO_SMALL unless
// buf is NULL (a pure query, which succeeds).
void copy_string_out(const std::string& s, char* buf, size_t cap, size_t* needed);
// The same for the text result of a job (prepare, statistics): the text is also kept as this
// thread's last result (e2e_last_result), so that a caller whose buffer was short reads it there
// instead of running the job again.
void copy_job_result_out(const std::string& s, char* buf, size_t cap, size_t* needed);
const std::string& last_result();
// At the start of every job: a failed job leaves no older text behind.
void clear_last_result();
// A job that returns a result struct or a handle (collect, train, test_loss, evaluation) keeps its
// result's JSON as the last result too: every job's result can be read one way.
void keep_job_result(std::string json);

// Writes a result struct into the caller's, which may be an older, shorter version of it (fields
// are only ever appended): only the caller's struct_size bytes are written.
template <typename T>
void write_sized(const T& value, T* out) {
  std::memcpy(out, &value, std::min<std::size_t>(out->struct_size, sizeof(T)));
}

// The core's progress callback over a C one; NULL gives none. The C callback returns non-zero to
// cancel, the core's returns false.
ProgressFn progress_bridge(e2e_progress_fn fn, void* user);

}  // namespace e2e::capi

// Defines `fn` (the struct of this library's size: for FFI callers built against the same
// headers) and `fn`_sized (a struct of the caller's size: what the headers' `fn` macro calls) from
// one expression giving the defaults. `(fn)` keeps the headers' function-like macro from expanding.
#define E2E_DEFINE_DEFAULT_PARAMS(fn, Params, defaults)                                      \
  E2E_API e2e_status_t(fn)(Params * params) {                                                \
    return e2e::capi::api_call(                                                              \
        #fn, [&] { e2e::capi::fill_defaults(params, sizeof(Params), (defaults)); });         \
  }                                                                                          \
  E2E_API e2e_status_t fn##_sized(Params* params, size_t size) {                             \
    return e2e::capi::api_call(#fn "_sized",                                                 \
                               [&] { e2e::capi::fill_defaults(params, size, (defaults)); }); \
  }

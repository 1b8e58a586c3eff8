#pragma once
// The use-after-destroy checks of the C ABI's handles. With E2E_CHECK_HANDLES (CMake option, on
// in Debug and sanitizer builds) a registry holds every live handle with its type: a create or
// load registers the new object, a destroy unregisters it, and every function that takes a handle
// looks it up first, so that a handle destroyed twice, used after its destroy or never made by
// the library is E2E_ERR_INVALID_ARG naming the function and the type, and nothing is touched.
// Without it (Release) the registry calls are inline no-ops: a handle's lifetime is then the
// caller's responsibility alone, and a bad handle is undefined behaviour (e2e_base.h).
#include <memory>

#include "capi/src/api_guard.hpp"
#include "e2e/e2e.h"

#ifndef E2E_CHECK_HANDLES
#define E2E_CHECK_HANDLES 0
#endif

namespace e2e::capi {

enum class HandleKind : unsigned char {
  kWorld,
  kMap,
  kRoute,
  kRouteFollower,
  kEval,
  kModel,
  kDataset,
};

// The kind of each handle type, by overload: some of the structs are complete only in their own
// .cpp file, and a pointer to an incomplete type is enough here.
constexpr HandleKind handle_kind(const e2e_world*) {
  return HandleKind::kWorld;
}
constexpr HandleKind handle_kind(const e2e_map*) {
  return HandleKind::kMap;
}
constexpr HandleKind handle_kind(const e2e_route*) {
  return HandleKind::kRoute;
}
constexpr HandleKind handle_kind(const e2e_route_follower*) {
  return HandleKind::kRouteFollower;
}
constexpr HandleKind handle_kind(const e2e_eval*) {
  return HandleKind::kEval;
}
constexpr HandleKind handle_kind(const e2e_model*) {
  return HandleKind::kModel;
}
constexpr HandleKind handle_kind(const e2e_dataset*) {
  return HandleKind::kDataset;
}

#if E2E_CHECK_HANDLES
// Records a new, non-NULL object as a live handle of `kind` (may throw std::bad_alloc).
void register_handle(const void* handle, HandleKind kind);
// Forgets a live handle before it is freed; kInvalidArg, naming `name`, when it is not one of
// `kind` (then nothing is forgotten, and the caller frees nothing).
void unregister_handle(const void* handle, HandleKind kind, const char* name);
// kInvalidArg, naming `name`, when `handle` is not a live handle of `kind`. Takes the registry's
// lock for the lookup only: handles of different worlds are used from many threads at once.
void require_live_handle(const void* handle, HandleKind kind, const char* name);
#else
inline void register_handle(const void*, HandleKind) {}
inline void unregister_handle(const void*, HandleKind, const char*) {}
inline void require_live_handle(const void*, HandleKind, const char*) {}
#endif

// Checks a handle argument before it is touched: NULL is "name is NULL", and in check builds a
// pointer that is not a live handle of its type is refused as well.
template <typename T>
void require_handle(const T* handle, const char* name) {
  require_arg(handle, name);
  require_live_handle(handle, handle_kind(handle), name);
}

// Hands a new object to the caller as a handle. Registered before it is released, so that a
// failure to register frees it instead of leaking it.
template <typename T>
T* adopt_handle(std::unique_ptr<T> object) {
  register_handle(object.get(), handle_kind(object.get()));
  return object.release();
}

// The body of every e2e_*_destroy: NULL is a no-op; a pointer that is not live (destroyed
// already, or not made here) fails in check builds before anything is freed.
template <typename T>
void destroy_handle(T* handle, const char* name) {
  if (handle == nullptr) return;
  unregister_handle(handle, handle_kind(handle), name);
  delete handle;
}

}  // namespace e2e::capi

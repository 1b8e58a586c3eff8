#include "capi/src/handle_registry.hpp"

#if E2E_CHECK_HANDLES

#include <cstdio>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <string>
#include <unordered_map>

#include "core/base/error.hpp"

namespace e2e::capi {
namespace {

const char* type_name(HandleKind kind) {
  switch (kind) {
    case HandleKind::kWorld:
      return "e2e_world_t";
    case HandleKind::kMap:
      return "e2e_map_t";
    case HandleKind::kRoute:
      return "e2e_route_t";
    case HandleKind::kRouteFollower:
      return "e2e_route_follower_t";
    case HandleKind::kEval:
      return "e2e_eval_t";
    case HandleKind::kModel:
      return "e2e_model_t";
    case HandleKind::kDataset:
      return "e2e_dataset_t";
  }
  return "handle";
}

// Live handles and their kinds. A shared_mutex: the lookups of every call (many threads: step_many,
// VecEnv) share it, only creates and destroys take it alone, and no one holds it during the work.
class Registry {
 public:
  void add(const void* handle, HandleKind kind) {
    std::unique_lock lock(mutex_);
    // The allocator hands out an address again only after its object was freed (unregistered),
    // so a live entry is never overwritten.
    live_[handle] = kind;
  }

  // The kind `handle` is live as, if any.
  std::optional<HandleKind> find(const void* handle) const {
    std::shared_lock lock(mutex_);
    const auto it = live_.find(handle);
    if (it == live_.end()) return std::nullopt;
    return it->second;
  }

  // Removes `handle` if it is live as `kind`; else leaves it and answers what it is live as.
  bool remove(const void* handle, HandleKind kind, std::optional<HandleKind>& found) {
    std::unique_lock lock(mutex_);
    const auto it = live_.find(handle);
    if (it == live_.end()) {
      found = std::nullopt;
      return false;
    }
    found = it->second;
    if (it->second != kind) return false;
    live_.erase(it);
    return true;
  }

 private:
  mutable std::shared_mutex mutex_;
  std::unordered_map<const void*, HandleKind> live_;
};

Registry& registry() {
  // Never destroyed: a caller may destroy its handles from a static destructor or an atexit
  // handler (Python's finalisers at interpreter exit), after this file's statics would be gone.
  static Registry* const r = new Registry();
  return *r;
}

[[noreturn]] void not_live(const void* handle, HandleKind kind, const char* name,
                           const std::optional<HandleKind>& found) {
  char address[2 * sizeof(void*) + 8];
  std::snprintf(address, sizeof address, "%p", handle);
  // A live handle of another type is the FFI mistake of passing one void* for another.
  const std::string why = found ? std::string("it is a live ") + type_name(*found)
                                : std::string("destroyed already, or not made by this library");
  fail(ErrorCode::kInvalidArg,
       std::string(name) + " " + address + " is not a live " + type_name(kind) + " (" + why + ")");
}

}  // namespace

void register_handle(const void* handle, HandleKind kind) {
  registry().add(handle, kind);
}

void unregister_handle(const void* handle, HandleKind kind, const char* name) {
  std::optional<HandleKind> found;
  if (!registry().remove(handle, kind, found)) not_live(handle, kind, name, found);
}

void require_live_handle(const void* handle, HandleKind kind, const char* name) {
  const std::optional<HandleKind> found = registry().find(handle);
  if (found != kind) not_live(handle, kind, name, found);
}

}  // namespace e2e::capi

#endif  // E2E_CHECK_HANDLES

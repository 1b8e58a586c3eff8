#pragma once
// The infraction events of a world or of an evaluation's run as e2e_infraction_event_t, with the
// ABI's one buffer rule: one translation for e2e_world_events and e2e_eval_get_events.
#include <cstddef>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/world/infraction.hpp"
#include "e2e/e2e.h"

namespace e2e::capi {

inline e2e_infraction_event_t to_c_event(const world::InfractionEvent& e) {
  e2e_infraction_event_t v{};
  v.kind = static_cast<int32_t>(e.kind);
  v.severity = static_cast<int32_t>(e.severity);
  v.time_s = e.time_s;
  v.step = e.step;
  v.x = e.x;
  v.y = e.y;
  v.ego_speed_kmh = e.ego_speed_kmh;
  v.other = e.other;
  v.collision = static_cast<int32_t>(e.collision);
  v.impulse = e.impulse;
  v.mark_type = static_cast<int32_t>(e.mark_type);
  v.lane = e.lane;
  return v;
}

// Events from index `first` on: their count into *n_out; buf NULL is a size query; a short buffer
// is kBufferTooSmall and gets nothing (e2e_base.h).
inline void copy_events_out(const std::vector<world::InfractionEvent>& events, std::size_t first,
                            e2e_infraction_event_t* buf, std::size_t cap, std::size_t* n_out) {
  const std::size_t n = first < events.size() ? events.size() - first : 0;
  if (n_out) *n_out = n;
  if (buf == nullptr) {
    if (n_out == nullptr) fail(ErrorCode::kInvalidArg, "both buf and n_out are NULL");
    return;
  }
  if (cap < n) {
    fail(ErrorCode::kBufferTooSmall, "buf holds " + std::to_string(cap) + " events, there are " +
                                         std::to_string(n) + " from index " +
                                         std::to_string(first));
  }
  for (std::size_t i = 0; i < n; ++i) buf[i] = to_c_event(events[first + i]);
}

}  // namespace e2e::capi

// e2e_map_*, e2e_route_*, e2e_route_follower_*: the road network over the C ABI (loading, with
// its parameters and warnings, is in map_load_api.cpp).
#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "capi/src/api_guard.hpp"
#include "capi/src/handle_registry.hpp"
#include "capi/src/map_handles.hpp"
#include "core/map/default_route.hpp"
#include "core/map/map_drawer.hpp"
#include "core/map/odr_writer.hpp"
#include "core/map/random_route.hpp"
#include "core/map/route_planner.hpp"
#include "e2e/e2e.h"

using e2e::ErrorCode;
using e2e::fail;
using e2e::capi::api_call;
using e2e::capi::require_arg;
using e2e::capi::require_handle;
using e2e::capi::require_params;
using e2e::capi::write_sized;

namespace {

void require_finite(double v, const char* name) {
  if (!std::isfinite(v)) fail(ErrorCode::kInvalidArg, std::string(name) + " is not finite");
}

void fill_location(const e2e::map::Location& loc, e2e_location_t* out) {
  require_params(out, "out");
  e2e_location_t v{};
  v.struct_size = out->struct_size;
  v.found = loc.lane != e2e::map::kNoLane;
  if (v.found) {
    v.lane_index = loc.lane;
    v.road_index = loc.road;
    v.lane_id = loc.odr_lane;
    v.s = loc.s;
    v.offset_m = loc.offset;
    v.heading_error = loc.heading_error;
    v.in_junction = loc.in_junction;
    v.speed_limit_kmh = loc.speed_limit_kmh;
    v.z = loc.z;
  } else {
    v.lane_index = -1;
    v.road_index = -1;
  }
  write_sized(v, out);
}

e2e::map::Location locate(const e2e::map::RoadNetwork& net, double x, double y, double yaw) {
  require_finite(x, "x");
  require_finite(y, "y");
  // A NaN yaw means "no heading known": the nearest lane wins.
  return std::isnan(yaw) ? net.locate(x, y) : net.locate(x, y, yaw);
}

// The same at a height: only lanes at the query's level count.
e2e::map::Location locate_3d(const e2e::map::RoadNetwork& net, double x, double y, double z,
                             double yaw) {
  require_finite(x, "x");
  require_finite(y, "y");
  require_finite(z, "z");
  return std::isnan(yaw) ? net.locate_3d(x, y, z, e2e::map::LaneSet::kDrivable)
                         : net.locate_3d(x, y, z, yaw);
}

e2e_route_t* new_route(e2e::map::Route route) {
  return e2e::capi::adopt_handle(std::make_unique<e2e_route>(e2e_route{std::move(route)}));
}

}  // namespace

extern "C" {

E2E_API e2e_status_t e2e_map_destroy(e2e_map_t* map) {
  return api_call("e2e_map_destroy", [&] { e2e::capi::destroy_handle(map, "map"); });
}

E2E_API e2e_status_t e2e_map_get_info(const e2e_map_t* map, e2e_map_info_t* out) {
  return api_call("e2e_map_get_info", [&] {
    require_handle(map, "map");
    require_params(out, "out");
    const auto& st = map->network.stats();
    e2e_map_info_t v{};
    v.struct_size = out->struct_size;
    v.roads = static_cast<uint32_t>(st.roads);
    v.junctions = static_cast<uint32_t>(st.junctions);
    v.driving_lanes = static_cast<uint32_t>(st.driving_lanes);
    v.traffic_lights = static_cast<uint32_t>(st.traffic_lights);
    v.speed_signs = static_cast<uint32_t>(st.speed_signs);
    v.lane_length_m = st.lane_length_m;
    v.min_x = st.bounds.min_x;
    v.min_y = st.bounds.min_y;
    v.max_x = st.bounds.max_x;
    v.max_y = st.bounds.max_y;
    v.warnings = static_cast<uint32_t>(map->network.warnings().size());
    write_sized(v, out);
  });
}

E2E_API e2e_status_t e2e_map_locate(const e2e_map_t* map, double x, double y, double yaw,
                                    e2e_location_t* out) {
  return api_call("e2e_map_locate", [&] {
    require_handle(map, "map");
    fill_location(locate(map->network, x, y, yaw), out);
  });
}

E2E_API e2e_status_t e2e_map_locate_3d(const e2e_map_t* map, double x, double y, double z,
                                       double yaw, e2e_location_t* out) {
  return api_call("e2e_map_locate_3d", [&] {
    require_handle(map, "map");
    fill_location(locate_3d(map->network, x, y, z, yaw), out);
  });
}

E2E_API e2e_status_t e2e_map_locate_many(const e2e_map_t* map, const double* xyyaw, size_t n,
                                         e2e_location_t* out) {
  return api_call("e2e_map_locate_many", [&] {
    require_handle(map, "map");
    if (n == 0) return;
    require_arg(xyyaw, "xyyaw");
    require_arg(out, "out");
    // The caller's array is of its own struct size (an older caller's is shorter than ours):
    // step through it at that stride, each element carrying the same size.
    require_params(out, "out[0]");
    const size_t stride = out->struct_size;
    auto* bytes = reinterpret_cast<unsigned char*>(out);
    for (size_t i = 0; i < n; ++i) {
      auto* element = reinterpret_cast<e2e_location_t*>(bytes + i * stride);
      uint32_t size = 0;
      std::memcpy(&size, element, sizeof(size));
      if (size != stride)
        fail(ErrorCode::kInvalidArg, "out[" + std::to_string(i) + "].struct_size " +
                                         std::to_string(size) + " differs from out[0]'s " +
                                         std::to_string(stride));
      const double* p = xyyaw + 3 * i;
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
        fail(ErrorCode::kInvalidArg, "point " + std::to_string(i) + " is not finite");
      fill_location(locate(map->network, p[0], p[1], p[2]), element);
    }
  });
}

E2E_API e2e_status_t e2e_map_road_id(const e2e_map_t* map, int32_t road_index, char* buf,
                                     size_t cap, size_t* needed) {
  return api_call("e2e_map_road_id", [&] {
    require_handle(map, "map");
    const auto& roads = map->network.document().roads;
    if (road_index < 0 || static_cast<size_t>(road_index) >= roads.size())
      fail(ErrorCode::kInvalidArg, "road_index " + std::to_string(road_index) + " outside [0, " +
                                       std::to_string(roads.size()) + ")");
    e2e::capi::copy_string_out(roads[static_cast<size_t>(road_index)].id, buf, cap, needed);
  });
}

E2E_API e2e_status_t e2e_map_export_xodr(const e2e_map_t* map, const char* path) {
  return api_call("e2e_map_export_xodr", [&] {
    require_handle(map, "map");
    require_arg(path, "path");
    e2e::map::write_opendrive_file(map->network.document(), path);
  });
}

namespace {

e2e_map_draw_params_t default_draw_params() {
  const e2e::map::DrawOptions d;
  e2e_map_draw_params_t v{};
  v.struct_size = sizeof(e2e_map_draw_params_t);
  v.pixels_per_m = d.pixels_per_m;
  v.show_lights = d.show_lights;
  v.show_signs = d.show_signs;
  return v;
}

}  // namespace

E2E_DEFINE_DEFAULT_PARAMS(e2e_map_draw_default_params, e2e_map_draw_params_t, default_draw_params())

// ABI 1 names.
E2E_API e2e_status_t(e2e_draw_default_params)(e2e_draw_params_t* params) {
  return e2e_map_draw_default_params_sized(params, sizeof(e2e_map_draw_params_t));
}
E2E_API e2e_status_t e2e_draw_default_params_sized(e2e_draw_params_t* params, size_t size) {
  return e2e_map_draw_default_params_sized(params, size);
}

E2E_API e2e_status_t e2e_map_draw_png(const e2e_map_t* map, const e2e_route_t* route,
                                      const e2e_map_draw_params_t* params, const char* path) {
  return api_call("e2e_map_draw_png", [&] {
    require_handle(map, "map");
    require_arg(path, "path");
    e2e::map::DrawOptions o;
    if (params) {
      const e2e_map_draw_params_t v =
          e2e::capi::read_params(params, default_draw_params(), "params");
      require_finite(v.pixels_per_m, "params.pixels_per_m");
      o.pixels_per_m = v.pixels_per_m;
      o.show_lights = v.show_lights != 0;
      o.show_signs = v.show_signs != 0;
    }
    if (route) require_handle(route, "route");  // optional: NULL draws no route
    e2e::map::write_map_png(map->network, route ? &route->route : nullptr, o, path);
  });
}

E2E_API e2e_status_t e2e_route_plan(const e2e_map_t* map, double x0, double y0, double yaw0,
                                    double x1, double y1, e2e_route_t** out) {
  return api_call("e2e_route_plan", [&] {
    require_handle(map, "map");
    require_arg(out, "out");
    *out = nullptr;
    require_finite(x0, "x0");
    require_finite(y0, "y0");
    require_finite(x1, "x1");
    require_finite(y1, "y1");
    if (std::isnan(yaw0)) {
      // Without a heading, start in the direction of the nearest lane.
      const auto loc = map->network.locate(x0, y0);
      if (loc.lane == e2e::map::kNoLane)
        fail(ErrorCode::kInvalidArg, "start (" + std::to_string(x0) + ", " + std::to_string(y0) +
                                         ") is not near a driving lane");
      yaw0 = map->network.lane_point(loc.lane, loc.dist).heading;
    }
    *out = new_route(e2e::map::plan_route(map->network, x0, y0, yaw0, x1, y1));
  });
}

E2E_API e2e_status_t e2e_route_default(const e2e_map_t* map, e2e_route_t** out) {
  return api_call("e2e_route_default", [&] {
    require_handle(map, "map");
    require_arg(out, "out");
    *out = nullptr;
    *out = new_route(e2e::map::default_route(map->network));
  });
}

E2E_API e2e_status_t e2e_route_random(const e2e_map_t* map, uint64_t seed, double min_length_m,
                                      e2e_route_t** out) {
  return api_call("e2e_route_random", [&] {
    require_handle(map, "map");
    require_arg(out, "out");
    *out = nullptr;
    require_finite(min_length_m, "min_length_m");
    *out = new_route(e2e::map::random_route(map->network, seed, min_length_m));
  });
}

E2E_API e2e_status_t e2e_route_destroy(e2e_route_t* route) {
  return api_call("e2e_route_destroy", [&] { e2e::capi::destroy_handle(route, "route"); });
}

E2E_API e2e_status_t e2e_route_length(const e2e_route_t* route, double* length_m) {
  return api_call("e2e_route_length", [&] {
    require_handle(route, "route");
    require_arg(length_m, "length_m");
    *length_m = route->route.length();
  });
}

E2E_API e2e_status_t e2e_route_maneuvers(const e2e_route_t* route, e2e_maneuver_t* buf, size_t cap,
                                         size_t* n_out) {
  return api_call("e2e_route_maneuvers", [&] {
    require_handle(route, "route");
    require_arg(n_out, "n_out");
    const auto& ms = route->route.maneuvers();
    *n_out = ms.size();
    if (buf == nullptr) return;
    if (cap < ms.size())
      fail(ErrorCode::kBufferTooSmall,
           "room for " + std::to_string(cap) + " manoeuvres, need " + std::to_string(ms.size()));
    for (size_t i = 0; i < ms.size(); ++i) {
      buf[i].command = static_cast<int32_t>(ms[i].command);
      buf[i].distance_m = ms[i].entry_m;
      buf[i].x = ms[i].entry.x;
      buf[i].y = ms[i].entry.y;
      buf[i].turn_rad = ms[i].turn_rad;
    }
  });
}

E2E_API e2e_status_t e2e_route_start(const e2e_route_t* route, double* x, double* y, double* yaw) {
  return api_call("e2e_route_start", [&] {
    require_handle(route, "route");
    require_arg(x, "x");
    require_arg(y, "y");
    require_arg(yaw, "yaw");
    const auto p = route->route.start();
    *x = p.position.x;
    *y = p.position.y;
    *yaw = p.heading;
  });
}

E2E_API e2e_status_t e2e_route_polyline(const e2e_route_t* route, double step_m, double* buf,
                                        size_t cap_points, size_t* n_points) {
  return api_call("e2e_route_polyline", [&] {
    require_handle(route, "route");
    require_arg(n_points, "n_points");
    if (!(step_m >= 0.05) || !std::isfinite(step_m))
      fail(ErrorCode::kInvalidArg, "step_m must be at least 0.05, got " + std::to_string(step_m));
    const auto pts = route->route.polyline(step_m);
    *n_points = pts.size();
    if (buf == nullptr) return;
    if (cap_points < pts.size())
      fail(ErrorCode::kBufferTooSmall, "room for " + std::to_string(cap_points) + " points, need " +
                                           std::to_string(pts.size()));
    for (size_t i = 0; i < pts.size(); ++i) {
      buf[2 * i] = pts[i].position.x;
      buf[2 * i + 1] = pts[i].position.y;
    }
  });
}

namespace {

e2e_route_follower_params_t default_follower_params() {
  const e2e::map::FollowerParams d;
  e2e_route_follower_params_t v{};
  v.struct_size = sizeof(e2e_route_follower_params_t);
  v.command_distance_m = d.command_distance_m;
  v.max_deviation_m = d.max_deviation_m;
  return v;
}

}  // namespace

E2E_DEFINE_DEFAULT_PARAMS(e2e_route_follower_default_params, e2e_route_follower_params_t,
                          default_follower_params())

// ABI 1 names.
E2E_API e2e_status_t(e2e_follower_default_params)(e2e_follower_params_t* params) {
  return e2e_route_follower_default_params_sized(params, sizeof(e2e_route_follower_params_t));
}
E2E_API e2e_status_t e2e_follower_default_params_sized(e2e_follower_params_t* params, size_t size) {
  return e2e_route_follower_default_params_sized(params, size);
}

E2E_API e2e_status_t e2e_route_follower_create(const e2e_route_t* route,
                                               const e2e_route_follower_params_t* params,
                                               e2e_route_follower_t** out) {
  return api_call("e2e_route_follower_create", [&] {
    require_handle(route, "route");
    require_arg(out, "out");
    *out = nullptr;
    e2e::map::FollowerParams p;
    if (params) {
      const e2e_route_follower_params_t v =
          e2e::capi::read_params(params, default_follower_params(), "params");
      require_finite(v.command_distance_m, "params.command_distance_m");
      require_finite(v.max_deviation_m, "params.max_deviation_m");
      p.command_distance_m = v.command_distance_m;
      p.max_deviation_m = v.max_deviation_m;
    }
    *out = e2e::capi::adopt_handle(std::make_unique<e2e_route_follower>(
        e2e_route_follower{e2e::map::RouteFollower(route->route, p)}));
  });
}

E2E_API e2e_status_t e2e_route_follower_destroy(e2e_route_follower_t* follower) {
  return api_call("e2e_route_follower_destroy",
                  [&] { e2e::capi::destroy_handle(follower, "follower"); });
}

E2E_API e2e_status_t e2e_route_follower_update(e2e_route_follower_t* follower, double x, double y,
                                               double yaw, e2e_route_state_t* out) {
  return api_call("e2e_route_follower_update", [&] {
    require_handle(follower, "follower");
    require_params(out, "out");
    require_finite(x, "x");
    require_finite(y, "y");
    require_finite(yaw, "yaw");
    const auto& st = follower->follower.update(x, y, yaw);
    e2e_route_state_t v{};
    v.struct_size = out->struct_size;
    v.progress_m = st.progress_m;
    v.progress = st.progress;
    v.command = static_cast<int32_t>(st.command);
    v.distance_to_junction_m = st.distance_to_junction_m;
    v.off_route = st.off_route;
    v.wrong_turn = st.wrong_turn;
    v.completed = st.completed;
    write_sized(v, out);
  });
}

}  // extern "C"

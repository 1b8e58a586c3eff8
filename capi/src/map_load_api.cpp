// e2e_map_load*, the load parameters and e2e_map_warning: making a map, and what the loader
// repaired on the way.
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "capi/src/api_guard.hpp"
#include "capi/src/handle_registry.hpp"
#include "capi/src/map_handles.hpp"
#include "core/map/opendrive_loader.hpp"
#include "core/map/town_catalog.hpp"
#include "e2e/e2e.h"

using e2e::ErrorCode;
using e2e::fail;
using e2e::capi::api_call;
using e2e::capi::require_arg;
using e2e::capi::require_params;

namespace {

e2e_map_load_params_t default_load_params() {
  const e2e::map::LoadOptions d;
  e2e_map_load_params_t v{};
  v.struct_size = sizeof(e2e_map_load_params_t);
  v.strict = d.strict;
  return v;
}

e2e::map::LoadOptions load_options(const e2e_map_load_params_t* params) {
  const e2e_map_load_params_t v =
      e2e::capi::read_optional_params(params, default_load_params(), "params");
  e2e::map::LoadOptions o;
  o.strict = v.strict != 0;
  return o;
}

e2e_map_t* load_town(const char* town, const e2e_map_load_params_t* params) {
  require_arg(town, "town");
  return e2e::capi::adopt_handle(
      std::make_unique<e2e_map>(e2e_map{e2e::map::open_town(town, load_options(params))}));
}

e2e_map_t* load_string(const char* xml, size_t len, const char* source_name,
                       const e2e_map_load_params_t* params) {
  require_arg(xml, "xml");
  const std::string name = source_name ? source_name : "<string>";
  std::vector<std::string> warnings;
  e2e::map::odr::Document doc =
      e2e::map::parse_opendrive({xml, len}, name, load_options(params), &warnings);
  return e2e::capi::adopt_handle(std::make_unique<e2e_map>(
      e2e_map{e2e::map::RoadNetwork(std::move(doc), name, std::move(warnings))}));
}

}  // namespace

extern "C" {

E2E_DEFINE_DEFAULT_PARAMS(e2e_map_load_default_params, e2e_map_load_params_t, default_load_params())

E2E_API e2e_status_t e2e_map_load(const char* town, e2e_map_t** out) {
  return api_call("e2e_map_load", [&] {
    require_arg(out, "out");
    *out = nullptr;
    *out = load_town(town, nullptr);
  });
}

E2E_API e2e_status_t e2e_map_load_with_params(const char* town, const e2e_map_load_params_t* params,
                                              e2e_map_t** out) {
  return api_call("e2e_map_load_with_params", [&] {
    require_arg(out, "out");
    *out = nullptr;
    *out = load_town(town, params);
  });
}

E2E_API e2e_status_t e2e_map_load_xodr_string(const char* xml, size_t len, const char* source_name,
                                              e2e_map_t** out) {
  return api_call("e2e_map_load_xodr_string", [&] {
    require_arg(out, "out");
    *out = nullptr;
    *out = load_string(xml, len, source_name, nullptr);
  });
}

E2E_API e2e_status_t e2e_map_load_xodr_string_with_params(const char* xml, size_t len,
                                                          const char* source_name,
                                                          const e2e_map_load_params_t* params,
                                                          e2e_map_t** out) {
  return api_call("e2e_map_load_xodr_string_with_params", [&] {
    require_arg(out, "out");
    *out = nullptr;
    *out = load_string(xml, len, source_name, params);
  });
}

E2E_API e2e_status_t e2e_map_warning(const e2e_map_t* map, uint32_t index, char* buf, size_t cap,
                                     size_t* needed) {
  return api_call("e2e_map_warning", [&] {
    e2e::capi::require_handle(map, "map");
    const auto& warnings = map->network.warnings();
    if (index >= warnings.size())
      fail(ErrorCode::kInvalidArg, "index " + std::to_string(index) + " outside [0, " +
                                       std::to_string(warnings.size()) + ")");
    e2e::capi::copy_string_out(warnings[index], buf, cap, needed);
  });
}

}  // extern "C"

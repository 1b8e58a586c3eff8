"""Every C function of capi/include/e2e/*.h, declared once (argtypes/restype), with its C
declaration beside it. Sections follow the headers: base, map, model."""
import ctypes as C

c_status = C.c_int
c_progress_fn = None  # set in declare(); CFUNCTYPE of the progress callback


class Progress(C.Structure):
    # typedef struct e2e_progress {...} e2e_progress_t;
    _fields_ = [('struct_size', C.c_uint32), ('stage', C.c_char_p), ('done', C.c_uint64),
                ('total', C.c_uint64), ('elapsed_s', C.c_double), ('message', C.c_char_p)]


# int (*e2e_progress_fn)(void* user, const e2e_progress_t* progress);
PROGRESS_FN = C.CFUNCTYPE(C.c_int, C.c_void_p, C.POINTER(Progress))


def _fn(lib, name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)


def declare(lib):
    # ---- base (e2e_base.h) ----
    _fn(lib, 'e2e_status_string', C.c_char_p, C.c_int)  # const char* e2e_status_string(e2e_status_t);
    _fn(lib, 'e2e_last_error', C.c_char_p)              # const char* e2e_last_error(void);
    _fn(lib, 'e2e_version_string', C.c_char_p)          # const char* e2e_version_string(void);
    _fn(lib, 'e2e_abi_version', C.c_uint32)             # uint32_t e2e_abi_version(void);
    # ---- map (e2e_map.h) ----
    _declare_map(lib)
    # ---- model (e2e_model.h) ----
    _declare_model(lib)


class MapInfo(C.Structure):
    # typedef struct e2e_map_info {...} e2e_map_info_t;
    _fields_ = [('struct_size', C.c_uint32), ('roads', C.c_uint32), ('junctions', C.c_uint32),
                ('driving_lanes', C.c_uint32), ('traffic_lights', C.c_uint32),
                ('speed_signs', C.c_uint32), ('lane_length_m', C.c_double),
                ('min_x', C.c_double), ('min_y', C.c_double), ('max_x', C.c_double),
                ('max_y', C.c_double)]


class Location(C.Structure):
    # typedef struct e2e_location {...} e2e_location_t;
    _fields_ = [('struct_size', C.c_uint32), ('found', C.c_int32), ('lane_index', C.c_int32),
                ('road_index', C.c_int32), ('lane_id', C.c_int32), ('s', C.c_double),
                ('offset_m', C.c_double), ('heading_error', C.c_double),
                ('in_junction', C.c_int32), ('speed_limit_kmh', C.c_double)]


class DrawParams(C.Structure):
    # typedef struct e2e_draw_params {...} e2e_draw_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('pixels_per_m', C.c_double),
                ('show_lights', C.c_int32), ('show_signs', C.c_int32)]


class Maneuver(C.Structure):
    # typedef struct e2e_maneuver {...} e2e_maneuver_t;
    _fields_ = [('command', C.c_int32), ('distance_m', C.c_double), ('x', C.c_double),
                ('y', C.c_double), ('turn_rad', C.c_double)]


class FollowerParams(C.Structure):
    # typedef struct e2e_follower_params {...} e2e_follower_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('command_distance_m', C.c_double),
                ('max_deviation_m', C.c_double)]


class RouteState(C.Structure):
    # typedef struct e2e_route_state {...} e2e_route_state_t;
    _fields_ = [('struct_size', C.c_uint32), ('progress_m', C.c_double),
                ('progress', C.c_double), ('command', C.c_int32),
                ('distance_to_junction_m', C.c_double), ('off_route', C.c_int32),
                ('wrong_turn', C.c_int32), ('completed', C.c_int32)]


def _declare_map(lib):
    P, D, S, VP = C.POINTER, C.c_double, C.c_size_t, C.c_void_p
    # e2e_status_t e2e_map_load(const char* town, e2e_map_t** out);
    _fn(lib, 'e2e_map_load', c_status, C.c_char_p, P(VP))
    # e2e_status_t e2e_map_load_xodr_string(const char* xml, size_t len, const char* source_name, e2e_map_t** out);
    _fn(lib, 'e2e_map_load_xodr_string', c_status, C.c_char_p, S, C.c_char_p, P(VP))
    # e2e_status_t e2e_map_destroy(e2e_map_t* map);
    _fn(lib, 'e2e_map_destroy', c_status, VP)
    # e2e_status_t e2e_map_get_info(const e2e_map_t* map, e2e_map_info_t* out);
    _fn(lib, 'e2e_map_get_info', c_status, VP, P(MapInfo))
    # e2e_status_t e2e_map_locate(const e2e_map_t* map, double x, double y, double yaw, e2e_location_t* out);
    _fn(lib, 'e2e_map_locate', c_status, VP, D, D, D, P(Location))
    # e2e_status_t e2e_map_locate_many(const e2e_map_t* map, const double* xyyaw, size_t n, e2e_location_t* out);
    _fn(lib, 'e2e_map_locate_many', c_status, VP, P(D), S, P(Location))
    # e2e_status_t e2e_map_road_id(const e2e_map_t* map, int32_t road_index, char* buf, size_t cap, size_t* needed);
    _fn(lib, 'e2e_map_road_id', c_status, VP, C.c_int32, C.c_char_p, S, P(S))
    # e2e_status_t e2e_map_export_xodr(const e2e_map_t* map, const char* path);
    _fn(lib, 'e2e_map_export_xodr', c_status, VP, C.c_char_p)
    # e2e_status_t e2e_draw_default_params(e2e_draw_params_t* params);
    _fn(lib, 'e2e_draw_default_params', c_status, P(DrawParams))
    # e2e_status_t e2e_map_draw_png(const e2e_map_t* map, const e2e_route_t* route, const e2e_draw_params_t* params, const char* path);
    _fn(lib, 'e2e_map_draw_png', c_status, VP, VP, P(DrawParams), C.c_char_p)
    # e2e_status_t e2e_route_plan(const e2e_map_t* map, double x0, double y0, double yaw0, double x1, double y1, e2e_route_t** out);
    _fn(lib, 'e2e_route_plan', c_status, VP, D, D, D, D, D, P(VP))
    # e2e_status_t e2e_route_default(const e2e_map_t* map, e2e_route_t** out);
    _fn(lib, 'e2e_route_default', c_status, VP, P(VP))
    # e2e_status_t e2e_route_random(const e2e_map_t* map, uint64_t seed, double min_length_m, e2e_route_t** out);
    _fn(lib, 'e2e_route_random', c_status, VP, C.c_uint64, D, P(VP))
    # e2e_status_t e2e_route_destroy(e2e_route_t* route);
    _fn(lib, 'e2e_route_destroy', c_status, VP)
    # e2e_status_t e2e_route_length(const e2e_route_t* route, double* length_m);
    _fn(lib, 'e2e_route_length', c_status, VP, P(D))
    # e2e_status_t e2e_route_maneuvers(const e2e_route_t* route, e2e_maneuver_t* buf, size_t cap, size_t* n_out);
    _fn(lib, 'e2e_route_maneuvers', c_status, VP, P(Maneuver), S, P(S))
    # e2e_status_t e2e_route_start(const e2e_route_t* route, double* x, double* y, double* yaw);
    _fn(lib, 'e2e_route_start', c_status, VP, P(D), P(D), P(D))
    # e2e_status_t e2e_route_polyline(const e2e_route_t* route, double step_m, double* buf, size_t cap_points, size_t* n_points);
    _fn(lib, 'e2e_route_polyline', c_status, VP, D, P(D), S, P(S))
    # e2e_status_t e2e_follower_default_params(e2e_follower_params_t* params);
    _fn(lib, 'e2e_follower_default_params', c_status, P(FollowerParams))
    # e2e_status_t e2e_route_follower_create(const e2e_route_t* route, const e2e_follower_params_t* params, e2e_route_follower_t** out);
    _fn(lib, 'e2e_route_follower_create', c_status, VP, P(FollowerParams), P(VP))
    # e2e_status_t e2e_route_follower_destroy(e2e_route_follower_t* follower);
    _fn(lib, 'e2e_route_follower_destroy', c_status, VP)
    # e2e_status_t e2e_route_follower_update(e2e_route_follower_t* follower, double x, double y, double yaw, e2e_route_state_t* out);
    _fn(lib, 'e2e_route_follower_update', c_status, VP, D, D, D, P(RouteState))


def _declare_model(lib):
    pass

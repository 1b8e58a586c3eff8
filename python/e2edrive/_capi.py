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


def _fn_defaults(lib, name, cls):
    """lib.<name>(byref(params)) fills params with the defaults through <name>_sized and the
    size of this wrapper's structure, so that a library newer than the wrapper (whose struct has
    grown) writes only the bytes the wrapper's structure has (e2e_base.h: ..._sized)."""
    sized = getattr(lib, name + '_sized')
    sized.restype = c_status
    sized.argtypes = [C.POINTER(cls), C.c_size_t]
    size = C.sizeof(cls)
    setattr(lib, name, lambda params: sized(params, size))


def declare(lib):
    # ---- base (e2e_base.h) ----
    _fn(lib, 'e2e_status_string', C.c_char_p, C.c_int)  # const char* e2e_status_string(e2e_status_t);
    _fn(lib, 'e2e_last_error', C.c_char_p)              # const char* e2e_last_error(void);
    # e2e_status_t e2e_last_result(char* buf, size_t cap, size_t* needed);
    _fn(lib, 'e2e_last_result', c_status, C.c_char_p, C.c_size_t, C.POINTER(C.c_size_t))
    _fn(lib, 'e2e_version_string', C.c_char_p)          # const char* e2e_version_string(void);
    _fn(lib, 'e2e_model_isa_name', C.c_char_p)             # const char* e2e_model_isa_name(void);
    _fn(lib, 'e2e_abi_version', C.c_uint32)             # uint32_t e2e_abi_version(void);
    # ---- map (e2e_map.h) ----
    _declare_map(lib)
    # ---- model (e2e_model.h) ----
    _declare_model(lib)
    # ---- world (e2e_world.h) ----
    _declare_world(lib)
    # ---- data (e2e_data.h) ----
    _declare_data(lib)
    # ---- eval (e2e_eval.h) ----
    _declare_eval(lib)
    # ---- render (e2e_render.h) ----
    _declare_render(lib)
    # ---- train (e2e_train.h) ----
    _declare_train(lib)


class MapInfo(C.Structure):
    # typedef struct e2e_map_info {...} e2e_map_info_t;
    _fields_ = [('struct_size', C.c_uint32), ('roads', C.c_uint32), ('junctions', C.c_uint32),
                ('driving_lanes', C.c_uint32), ('traffic_lights', C.c_uint32),
                ('speed_signs', C.c_uint32), ('lane_length_m', C.c_double),
                ('min_x', C.c_double), ('min_y', C.c_double), ('max_x', C.c_double),
                ('max_y', C.c_double), ('warnings', C.c_uint32)]


class MapLoadParams(C.Structure):
    # typedef struct e2e_map_load_params {...} e2e_map_load_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('strict', C.c_int32)]


class Location(C.Structure):
    # typedef struct e2e_location {...} e2e_location_t;
    _fields_ = [('struct_size', C.c_uint32), ('found', C.c_int32), ('lane_index', C.c_int32),
                ('road_index', C.c_int32), ('lane_id', C.c_int32), ('s', C.c_double),
                ('offset_m', C.c_double), ('heading_error', C.c_double),
                ('in_junction', C.c_int32), ('speed_limit_kmh', C.c_double),
                ('z', C.c_double)]


class DrawParams(C.Structure):
    # typedef struct e2e_map_draw_params {...} e2e_map_draw_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('pixels_per_m', C.c_double),
                ('show_lights', C.c_int32), ('show_signs', C.c_int32)]


class Maneuver(C.Structure):
    # typedef struct e2e_maneuver {...} e2e_maneuver_t;
    _fields_ = [('command', C.c_int32), ('distance_m', C.c_double), ('x', C.c_double),
                ('y', C.c_double), ('turn_rad', C.c_double)]


class FollowerParams(C.Structure):
    # typedef struct e2e_route_follower_params {...} e2e_route_follower_params_t;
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
    # e2e_status_t e2e_map_load_default_params(e2e_map_load_params_t* params);
    _fn_defaults(lib, 'e2e_map_load_default_params', MapLoadParams)
    # e2e_status_t e2e_map_load_with_params(const char* town, const e2e_map_load_params_t* params, e2e_map_t** out);
    _fn(lib, 'e2e_map_load_with_params', c_status, C.c_char_p, P(MapLoadParams), P(VP))
    # e2e_status_t e2e_map_load_xodr_string_with_params(const char* xml, size_t len, const char* source_name, const e2e_map_load_params_t* params, e2e_map_t** out);
    _fn(lib, 'e2e_map_load_xodr_string_with_params', c_status, C.c_char_p, S, C.c_char_p,
        P(MapLoadParams), P(VP))
    # e2e_status_t e2e_map_destroy(e2e_map_t* map);
    _fn(lib, 'e2e_map_destroy', c_status, VP)
    # e2e_status_t e2e_map_get_info(const e2e_map_t* map, e2e_map_info_t* out);
    _fn(lib, 'e2e_map_get_info', c_status, VP, P(MapInfo))
    # e2e_status_t e2e_map_warning(const e2e_map_t* map, uint32_t index, char* buf, size_t cap, size_t* needed);
    _fn(lib, 'e2e_map_warning', c_status, VP, C.c_uint32, C.c_char_p, S, P(S))
    # e2e_status_t e2e_map_locate(const e2e_map_t* map, double x, double y, double yaw, e2e_location_t* out);
    _fn(lib, 'e2e_map_locate', c_status, VP, D, D, D, P(Location))
    # e2e_status_t e2e_map_locate_3d(const e2e_map_t* map, double x, double y, double z, double yaw, e2e_location_t* out);
    _fn(lib, 'e2e_map_locate_3d', c_status, VP, D, D, D, D, P(Location))
    # e2e_status_t e2e_map_locate_many(const e2e_map_t* map, const double* xyyaw, size_t n, e2e_location_t* out);
    _fn(lib, 'e2e_map_locate_many', c_status, VP, P(D), S, P(Location))
    # e2e_status_t e2e_map_road_id(const e2e_map_t* map, int32_t road_index, char* buf, size_t cap, size_t* needed);
    _fn(lib, 'e2e_map_road_id', c_status, VP, C.c_int32, C.c_char_p, S, P(S))
    # e2e_status_t e2e_map_export_xodr(const e2e_map_t* map, const char* path);
    _fn(lib, 'e2e_map_export_xodr', c_status, VP, C.c_char_p)
    # e2e_status_t e2e_map_draw_default_params(e2e_map_draw_params_t* params);
    _fn_defaults(lib, 'e2e_map_draw_default_params', DrawParams)
    # e2e_status_t e2e_map_draw_png(const e2e_map_t* map, const e2e_route_t* route, const e2e_map_draw_params_t* params, const char* path);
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
    # e2e_status_t e2e_route_follower_default_params(e2e_route_follower_params_t* params);
    _fn_defaults(lib, 'e2e_route_follower_default_params', FollowerParams)
    # e2e_status_t e2e_route_follower_create(const e2e_route_t* route, const e2e_route_follower_params_t* params, e2e_route_follower_t** out);
    _fn(lib, 'e2e_route_follower_create', c_status, VP, P(FollowerParams), P(VP))
    # e2e_status_t e2e_route_follower_destroy(e2e_route_follower_t* follower);
    _fn(lib, 'e2e_route_follower_destroy', c_status, VP)
    # e2e_status_t e2e_route_follower_update(e2e_route_follower_t* follower, double x, double y, double yaw, e2e_route_state_t* out);
    _fn(lib, 'e2e_route_follower_update', c_status, VP, D, D, D, P(RouteState))


class ModelParams(C.Structure):
    # typedef struct e2e_model_params {...} e2e_model_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('threads', C.c_uint32), ('seed', C.c_uint64),
                ('learning_rate', C.c_double), ('beta1', C.c_double), ('beta2', C.c_double),
                ('epsilon', C.c_double), ('clip_norm', C.c_double)]


class ModelInfo(C.Structure):
    # typedef struct e2e_model_info {...} e2e_model_info_t;
    _fields_ = [('struct_size', C.c_uint32), ('sequence_length', C.c_uint32),
                ('image_height', C.c_uint32), ('image_width', C.c_uint32),
                ('image_channels', C.c_uint32), ('features_per_step', C.c_uint32),
                ('outputs', C.c_uint32), ('threads', C.c_uint32),
                ('parameter_count', C.c_uint64), ('optimizer_steps', C.c_uint64)]


class LayerProfile(C.Structure):
    # typedef struct e2e_layer_profile {...} e2e_layer_profile_t;
    _fields_ = [('struct_size', C.c_uint32), ('name', C.c_char * 32), ('forward_s', C.c_double),
                ('backward_s', C.c_double), ('forward_flops', C.c_double),
                ('backward_flops', C.c_double)]


def _declare_model(lib):
    P, S, VP, F = C.POINTER, C.c_size_t, C.c_void_p, C.c_float
    U8, CS = C.POINTER(C.c_uint8), C.c_char_p
    # e2e_status_t e2e_model_default_params(e2e_model_params_t* params);
    _fn_defaults(lib, 'e2e_model_default_params', ModelParams)
    # e2e_status_t e2e_model_create(const char* spec, const e2e_model_params_t* params, e2e_model_t** out);
    _fn(lib, 'e2e_model_create', c_status, CS, P(ModelParams), P(VP))
    # e2e_status_t e2e_model_load(const char* path, const e2e_model_params_t* params, e2e_model_t** out);
    _fn(lib, 'e2e_model_load', c_status, CS, P(ModelParams), P(VP))
    # e2e_status_t e2e_model_destroy(e2e_model_t* model);
    _fn(lib, 'e2e_model_destroy', c_status, VP)
    # e2e_status_t e2e_model_save(const e2e_model_t* model, const char* path);
    _fn(lib, 'e2e_model_save', c_status, VP, CS)
    # e2e_status_t e2e_model_load_weights(e2e_model_t* model, const char* path);
    _fn(lib, 'e2e_model_load_weights', c_status, VP, CS)
    # e2e_status_t e2e_model_export_npz(const e2e_model_t* model, const char* path);
    _fn(lib, 'e2e_model_export_npz', c_status, VP, CS)
    # e2e_status_t e2e_model_import_npz(e2e_model_t* model, const char* path);
    _fn(lib, 'e2e_model_import_npz', c_status, VP, CS)
    # e2e_status_t e2e_model_get_info(const e2e_model_t* model, e2e_model_info_t* out);
    _fn(lib, 'e2e_model_get_info', c_status, VP, P(ModelInfo))
    # e2e_status_t e2e_model_spec(const e2e_model_t* model, char* buf, size_t cap, size_t* needed);
    _fn(lib, 'e2e_model_spec', c_status, VP, CS, S, P(S))
    # e2e_status_t e2e_model_input_sizes(const e2e_model_t* model, size_t samples, size_t* image_bytes, size_t* feature_count, size_t* output_count);
    _fn(lib, 'e2e_model_input_sizes', c_status, VP, S, P(S), P(S), P(S))
    # e2e_status_t e2e_model_predict(e2e_model_t* model, size_t samples, const uint8_t* images, size_t image_bytes, const float* features, size_t feature_count, float* out, size_t out_count, size_t* out_needed);
    _fn(lib, 'e2e_model_predict', c_status, VP, S, U8, S, P(F), S, P(F), S, P(S))
    # e2e_status_t e2e_model_train_step(e2e_model_t* model, size_t samples, const uint8_t* images, size_t image_bytes, const float* features, size_t feature_count, const float* targets, size_t target_count, float* loss);
    _fn(lib, 'e2e_model_train_step', c_status, VP, S, U8, S, P(F), S, P(F), S, P(F))
    # e2e_status_t e2e_model_train_step_shared(e2e_model_t* model, size_t samples, size_t frames, const uint8_t* images, size_t image_bytes, const float* features, size_t feature_count, const int32_t* frame_of, size_t frame_of_count, const float* targets, size_t target_count, float* loss);
    _fn(lib, 'e2e_model_train_step_shared', c_status, VP, S, S, U8, S, P(F), S, P(C.c_int32), S,
        P(F), S, P(F))
    # e2e_status_t e2e_model_evaluate_loss(e2e_model_t* model, size_t samples, const uint8_t* images, size_t image_bytes, const float* features, size_t feature_count, const float* targets, size_t target_count, float* loss);
    _fn(lib, 'e2e_model_evaluate_loss', c_status, VP, S, U8, S, P(F), S, P(F), S, P(F))
    # e2e_status_t e2e_model_set_loss_weights(e2e_model_t* model, const float* weights, size_t count);
    _fn(lib, 'e2e_model_set_loss_weights', c_status, VP, P(F), S)
    # e2e_status_t e2e_model_set_profiling(e2e_model_t* model, int on);
    _fn(lib, 'e2e_model_set_profiling', c_status, VP, C.c_int)
    # e2e_status_t e2e_model_layer_profile(const e2e_model_t* model, e2e_layer_profile_t* out, size_t cap, size_t elem_size, size_t* count);
    _fn(lib, 'e2e_model_layer_profile', c_status, VP, P(LayerProfile), S, S, P(S))


# ---- world (e2e_world.h) ----
OBS_SIZE = 25  # E2E_OBS_SIZE
INFRACTION_KIND_CAPACITY = 32  # E2E_INFRACTION_KIND_CAPACITY


class WorldParams(C.Structure):
    # typedef struct e2e_world_params {...} e2e_world_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('seed', C.c_uint64), ('town', C.c_char_p),
                ('route', C.c_int32), ('random_route_length_m', C.c_double),
                ('weather', C.c_char_p), ('vehicles', C.c_int32), ('recovery', C.c_int32),
                ('noise', C.c_int32), ('noise_max_steer', C.c_double),
                ('noise_max_throttle', C.c_double), ('noise_min_gap_s', C.c_double),
                ('noise_max_gap_s', C.c_double), ('noise_min_burst_s', C.c_double),
                ('noise_max_burst_s', C.c_double), ('time_limit_s', C.c_double),
                ('stuck_after_s', C.c_double), ('end_on_collision', C.c_int32),
                ('control_dt', C.c_double), ('physics_substeps', C.c_int32),
                ('penalty_minor', C.c_double), ('penalty_moderate', C.c_double),
                ('penalty_severe', C.c_double), ('penalty_catastrophic', C.c_double),
                ('cameras', C.c_int32), ('camera_width', C.c_int32),
                ('camera_height', C.c_int32), ('camera_fov_deg', C.c_double),
                ('egl_device', C.c_int32)]


class Control(C.Structure):
    # typedef struct e2e_control {...} e2e_control_t;
    _fields_ = [('steer', C.c_double), ('throttle', C.c_double), ('brake', C.c_double),
                ('reverse', C.c_int32), ('hand_brake', C.c_int32)]


class Measurements(C.Structure):
    # typedef struct e2e_measurements {...} e2e_measurements_t;
    _fields_ = [('struct_size', C.c_uint32), ('time_s', C.c_double), ('step', C.c_uint64),
                ('x', C.c_double), ('y', C.c_double), ('z', C.c_double), ('yaw', C.c_double),
                ('speed_kmh', C.c_double), ('speed_limit_kmh', C.c_double),
                ('light_state', C.c_int32), ('light_index', C.c_int32),
                ('light_distance_m', C.c_double), ('command', C.c_int32),
                ('route_progress', C.c_double), ('route_progress_m', C.c_double),
                ('route_length_m', C.c_double), ('distance_to_junction_m', C.c_double),
                ('route_lateral_m', C.c_double), ('lane_offset_m', C.c_double),
                ('heading_error_rad', C.c_double), ('on_lane', C.c_int32),
                ('in_junction', C.c_int32), ('yaw_rate', C.c_double), ('control', Control)]


class WorldStatus(C.Structure):
    # typedef struct e2e_world_status {...} e2e_world_status_t;
    _fields_ = [('struct_size', C.c_uint32), ('status', C.c_int32), ('done', C.c_int32),
                ('terminated', C.c_int32), ('truncated', C.c_int32), ('reward', C.c_double),
                ('episode_return', C.c_double), ('time_limit_s', C.c_double),
                ('events', C.c_uint64)]


class WorldCounters(C.Structure):
    # typedef struct e2e_world_counters {...} e2e_world_counters_t;
    _fields_ = [('struct_size', C.c_uint32), ('by_kind', C.c_int32 * INFRACTION_KIND_CAPACITY),
                ('minor', C.c_int32), ('moderate', C.c_int32), ('severe', C.c_int32),
                ('catastrophic', C.c_int32)]


class InfractionEvent(C.Structure):
    # typedef struct e2e_infraction_event {...} e2e_infraction_event_t;
    _fields_ = [('kind', C.c_int32), ('severity', C.c_int32), ('time_s', C.c_double),
                ('step', C.c_uint64), ('x', C.c_double), ('y', C.c_double),
                ('ego_speed_kmh', C.c_double), ('other', C.c_int32), ('collision', C.c_int32),
                ('impulse', C.c_double), ('mark_type', C.c_int32), ('lane', C.c_int32)]


class WorldScore(C.Structure):
    # typedef struct e2e_world_score {...} e2e_world_score_t;
    _fields_ = [('struct_size', C.c_uint32), ('completed', C.c_int32),
                ('route_completion', C.c_double), ('penalty', C.c_double),
                ('route_score', C.c_double)]


class VehiclePose(C.Structure):
    # typedef struct e2e_vehicle_pose {...} e2e_vehicle_pose_t;
    _fields_ = [('id', C.c_int32), ('ego', C.c_int32), ('x', C.c_double), ('y', C.c_double),
                ('z', C.c_double), ('yaw', C.c_double), ('length', C.c_double),
                ('width', C.c_double), ('height', C.c_double), ('speed_mps', C.c_double),
                ('braking', C.c_int32), ('r', C.c_uint8), ('g', C.c_uint8), ('b', C.c_uint8),
                ('pad', C.c_uint8)]


class Light(C.Structure):
    # typedef struct e2e_light {...} e2e_light_t;
    _fields_ = [('state', C.c_int32), ('x', C.c_double), ('y', C.c_double)]


class StepManyParams(C.Structure):
    # typedef struct e2e_step_many_params {...} e2e_step_many_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('threads', C.c_int32), ('auto_reset', C.c_int32),
                ('observations', C.POINTER(C.c_float)),
                ('final_observations', C.POINTER(C.c_float)),
                ('rewards', C.POINTER(C.c_double)), ('terminated', C.POINTER(C.c_uint8)),
                ('truncated', C.POINTER(C.c_uint8)), ('ended', C.POINTER(C.c_uint8)),
                ('images', C.POINTER(C.c_uint8)), ('final_images', C.POINTER(C.c_uint8)),
                ('image_bytes', C.c_size_t)]


def _declare_world(lib):
    P, S, VP, F = C.POINTER, C.c_size_t, C.c_void_p, C.c_float
    # e2e_status_t e2e_world_default_params(e2e_world_params_t* params);
    _fn_defaults(lib, 'e2e_world_default_params', WorldParams)
    # e2e_status_t e2e_world_create(e2e_world_t** out);
    _fn(lib, 'e2e_world_create', c_status, P(VP))
    # e2e_status_t e2e_world_destroy(e2e_world_t* world);
    _fn(lib, 'e2e_world_destroy', c_status, VP)
    # e2e_status_t e2e_world_reset(e2e_world_t* world, const e2e_world_params_t* params);
    _fn(lib, 'e2e_world_reset', c_status, VP, P(WorldParams))
    # e2e_status_t e2e_world_step(e2e_world_t* world, const e2e_control_t* control);
    _fn(lib, 'e2e_world_step', c_status, VP, P(Control))
    # e2e_status_t e2e_world_step_expert(e2e_world_t* world, e2e_control_t* expert_label_out, int32_t* noisy_out);
    _fn(lib, 'e2e_world_step_expert', c_status, VP, P(Control), P(C.c_int32))
    # e2e_status_t e2e_world_expert_label(e2e_world_t* world, e2e_control_t* label_out, e2e_control_t* applied_out, int32_t* noisy_out);
    _fn(lib, 'e2e_world_expert_label', c_status, VP, P(Control), P(Control), P(C.c_int32))
    # e2e_status_t e2e_world_get_measurements(const e2e_world_t* world, e2e_measurements_t* out);
    _fn(lib, 'e2e_world_get_measurements', c_status, VP, P(Measurements))
    # e2e_status_t e2e_world_observation(const e2e_world_t* world, float* buf, size_t cap, size_t* needed);
    _fn(lib, 'e2e_world_observation', c_status, VP, P(F), S, P(S))
    # e2e_status_t e2e_world_observation_bounds(float* low, float* high, size_t cap, size_t* needed);
    _fn(lib, 'e2e_world_observation_bounds', c_status, P(F), P(F), S, P(S))
    # const char* e2e_episode_status_name(int32_t status);
    _fn(lib, 'e2e_episode_status_name', C.c_char_p, C.c_int32)
    # e2e_status_t e2e_world_get_status(const e2e_world_t* world, e2e_world_status_t* out);
    _fn(lib, 'e2e_world_get_status', c_status, VP, P(WorldStatus))
    # const char* e2e_infraction_name(int32_t kind);
    _fn(lib, 'e2e_infraction_name', C.c_char_p, C.c_int32)
    # const char* e2e_severity_name(int32_t severity);
    _fn(lib, 'e2e_severity_name', C.c_char_p, C.c_int32)
    # e2e_status_t e2e_world_get_counters(const e2e_world_t* world, e2e_world_counters_t* out);
    _fn(lib, 'e2e_world_get_counters', c_status, VP, P(WorldCounters))
    # e2e_status_t e2e_world_events(const e2e_world_t* world, size_t first, e2e_infraction_event_t* buf, size_t cap, size_t* n_out);
    _fn(lib, 'e2e_world_events', c_status, VP, S, P(InfractionEvent), S, P(S))
    # e2e_status_t e2e_world_get_score(const e2e_world_t* world, e2e_world_score_t* out);
    _fn(lib, 'e2e_world_get_score', c_status, VP, P(WorldScore))
    # e2e_status_t e2e_world_state_hash(const e2e_world_t* world, uint64_t* out);
    _fn(lib, 'e2e_world_state_hash', c_status, VP, P(C.c_uint64))
    # e2e_status_t e2e_world_vehicles(const e2e_world_t* world, e2e_vehicle_pose_t* buf, size_t cap, size_t* n_out);
    _fn(lib, 'e2e_world_vehicles', c_status, VP, P(VehiclePose), S, P(S))
    # e2e_status_t e2e_world_lights(const e2e_world_t* world, e2e_light_t* buf, size_t cap, size_t* n_out);
    _fn(lib, 'e2e_world_lights', c_status, VP, P(Light), S, P(S))
    # e2e_status_t e2e_world_draw_topdown(e2e_world_t* world, double pixels_per_m, uint8_t* buf, size_t cap, size_t* needed, int32_t* width, int32_t* height);
    _fn(lib, 'e2e_world_draw_topdown', c_status, VP, C.c_double, P(C.c_uint8), S, P(S),
        P(C.c_int32), P(C.c_int32))
    # e2e_status_t e2e_step_many_default_params(e2e_step_many_params_t* params);
    _fn_defaults(lib, 'e2e_step_many_default_params', StepManyParams)
    # e2e_status_t e2e_world_step_many(e2e_world_t* const* worlds, const e2e_control_t* controls, size_t n, const e2e_step_many_params_t* params);
    _fn(lib, 'e2e_world_step_many', c_status, P(VP), VP, S, P(StepManyParams))
    # e2e_status_t e2e_world_next_seed(uint64_t seed, uint64_t* out);
    _fn(lib, 'e2e_world_next_seed', c_status, C.c_uint64, P(C.c_uint64))


# ---- render (e2e_render.h) ----
MAX_FRAMES_IN_FLIGHT = 2  # E2E_MAX_FRAMES_IN_FLIGHT


def _declare_render(lib):
    P, S, VP, U8 = C.POINTER, C.c_size_t, C.c_void_p, C.c_uint8
    # e2e_status_t e2e_world_camera_layout(const e2e_world_t* world, int32_t* count, int32_t* height, int32_t* width, size_t* frame_bytes);
    _fn(lib, 'e2e_world_camera_layout', c_status, VP, P(C.c_int32), P(C.c_int32), P(C.c_int32),
        P(S))
    # e2e_status_t e2e_world_render_begin(e2e_world_t* world);
    _fn(lib, 'e2e_world_render_begin', c_status, VP)
    # e2e_status_t e2e_world_render_finish(e2e_world_t* world, uint8_t* buf, size_t cap, size_t* needed);
    _fn(lib, 'e2e_world_render_finish', c_status, VP, P(U8), S, P(S))
    # e2e_status_t e2e_world_render_frames_in_flight(const e2e_world_t* world, int32_t* out);
    _fn(lib, 'e2e_world_render_frames_in_flight', c_status, VP, P(C.c_int32))
    # e2e_status_t e2e_world_render_chase(e2e_world_t* world, int32_t width, int32_t height, uint8_t* buf, size_t cap, size_t* needed);
    _fn(lib, 'e2e_world_render_chase', c_status, VP, C.c_int32, C.c_int32, P(U8), S, P(S))
    # e2e_status_t e2e_world_set_render_pose(e2e_world_t* world, int32_t enabled, double x, double y, double yaw);
    _fn(lib, 'e2e_world_set_render_pose', c_status, VP, C.c_int32, C.c_double, C.c_double,
        C.c_double)
    # e2e_status_t e2e_world_render_device(const e2e_world_t* world, char* buf, size_t cap, size_t* needed);
    _fn(lib, 'e2e_world_render_device', c_status, VP, C.c_char_p, S, P(S))


# ---- eval (e2e_eval.h) ----
class EvalParams(C.Structure):
    # typedef struct e2e_eval_params {...} e2e_eval_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('agent', C.c_char_p), ('town', C.c_char_p),
                ('route', C.c_int32), ('random_route_length_m', C.c_double),
                ('runs', C.c_int32), ('vehicles', C.c_int32), ('seed', C.c_uint64),
                ('weathers', C.c_char_p), ('time_limit_s', C.c_double),
                ('stuck_after_s', C.c_double), ('end_on_collision', C.c_int32),
                ('video_path', C.c_char_p), ('video_pixels_per_m', C.c_double),
                ('video_frame_every', C.c_int32), ('progress', PROGRESS_FN),
                ('progress_user', C.c_void_p), ('brake_threshold', C.c_double),
                ('sequence_interval', C.c_int32), ('model_threads', C.c_int32)]


class EvalRunResult(C.Structure):
    # typedef struct e2e_eval_run_result {...} e2e_eval_run_result_t;
    _fields_ = [('struct_size', C.c_uint32), ('index', C.c_int32), ('seed', C.c_uint64),
                ('weather', C.c_char * 32), ('status', C.c_int32), ('completed', C.c_int32),
                ('route_completion', C.c_double), ('route_length_m', C.c_double),
                ('penalty', C.c_double), ('driving_score', C.c_double),
                ('duration_s', C.c_double), ('steps', C.c_uint64), ('minor', C.c_int32),
                ('moderate', C.c_int32), ('severe', C.c_int32), ('catastrophic', C.c_int32),
                ('infractions', C.c_int32 * INFRACTION_KIND_CAPACITY)]


class EvalSummary(C.Structure):
    # typedef struct e2e_eval_summary {...} e2e_eval_summary_t;
    _fields_ = [('struct_size', C.c_uint32), ('runs', C.c_int32), ('completions', C.c_int32),
                ('route_completion_mean', C.c_double), ('route_completion_std', C.c_double),
                ('minor_mean', C.c_double), ('minor_std', C.c_double),
                ('moderate_mean', C.c_double), ('moderate_std', C.c_double),
                ('severe_mean', C.c_double), ('severe_std', C.c_double),
                ('catastrophic_mean', C.c_double), ('catastrophic_std', C.c_double),
                ('driving_score_mean', C.c_double),
                ('infractions_per_run', C.c_double * INFRACTION_KIND_CAPACITY),
                ('video_frames', C.c_int32)]


def _declare_eval(lib):
    P, VP = C.POINTER, C.c_void_p
    # e2e_status_t e2e_eval_default_params(e2e_eval_params_t* params);
    _fn_defaults(lib, 'e2e_eval_default_params', EvalParams)
    # e2e_status_t e2e_eval_run(const e2e_eval_params_t* params, e2e_eval_t** out);
    _fn(lib, 'e2e_eval_run', c_status, P(EvalParams), P(VP))
    # e2e_status_t e2e_eval_destroy(e2e_eval_t* eval);
    _fn(lib, 'e2e_eval_destroy', c_status, VP)
    # e2e_status_t e2e_eval_get_summary(const e2e_eval_t* eval, e2e_eval_summary_t* out);
    _fn(lib, 'e2e_eval_get_summary', c_status, VP, P(EvalSummary))
    # e2e_status_t e2e_eval_get_run(const e2e_eval_t* eval, int32_t index, e2e_eval_run_result_t* out);
    _fn(lib, 'e2e_eval_get_run', c_status, VP, C.c_int32, P(EvalRunResult))
    # e2e_status_t e2e_eval_get_trajectory(const e2e_eval_t* eval, int32_t index, float* xy, size_t cap_floats, size_t* needed_floats);
    _fn(lib, 'e2e_eval_get_trajectory', c_status, VP, C.c_int32, P(C.c_float), C.c_size_t,
        P(C.c_size_t))
    # e2e_status_t e2e_eval_get_events(const e2e_eval_t* eval, int32_t index, size_t first, e2e_infraction_event_t* buf, size_t cap, size_t* n_out);
    _fn(lib, 'e2e_eval_get_events', c_status, VP, C.c_int32, C.c_size_t, P(InfractionEvent),
        C.c_size_t, P(C.c_size_t))
    # e2e_status_t e2e_eval_draw_trajectories(const e2e_eval_t* eval, const char* path, double pixels_per_m);
    _fn(lib, 'e2e_eval_draw_trajectories', c_status, VP, C.c_char_p, C.c_double)


# ---- data (e2e_data.h) ----
class CollectParams(C.Structure):
    # typedef struct e2e_collect_params {...} e2e_collect_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('town', C.c_char_p), ('observations', C.c_int64),
                ('weathers', C.c_char_p), ('vehicles', C.c_char_p), ('noise_share', C.c_double),
                ('recovery_share', C.c_double), ('seed', C.c_uint64),
                ('frame_stride', C.c_int32), ('episode_frames', C.c_int32),
                ('route_length_m', C.c_double), ('out', C.c_char_p), ('jobs', C.c_int32),
                ('png_threads', C.c_int32), ('png_compression', C.c_int32),
                ('shadow_map_size', C.c_int32), ('progress', PROGRESS_FN),
                ('progress_user', C.c_void_p), ('smooth_stops', C.c_int32),
                ('learner', C.c_char_p), ('expert_share', C.c_double),
                ('learner_sequence_interval', C.c_int32), ('learner_brake_threshold', C.c_double)]


class CollectResult(C.Structure):
    # typedef struct e2e_collect_result {...} e2e_collect_result_t;
    _fields_ = [('struct_size', C.c_uint32), ('episodes', C.c_int32),
                ('observations', C.c_int64), ('recorded_episodes', C.c_int32),
                ('recorded_observations', C.c_int64), ('kept_episodes', C.c_int32),
                ('removed_temporaries', C.c_int32), ('elapsed_s', C.c_double),
                ('observations_per_s', C.c_double)]


class DataReadParams(C.Structure):
    # typedef struct e2e_data_read_params {...} e2e_data_read_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('skip_bad', C.c_int32),
                ('check_images', C.c_int32), ('steer_bins', C.c_int32), ('threads', C.c_int32)]


class PrepareParams(C.Structure):
    # typedef struct e2e_prepare_params {...} e2e_prepare_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('out', C.c_char_p), ('side_cameras', C.c_int32),
                ('side_steer_shift', C.c_double), ('augment', C.c_int32),
                ('include_noisy', C.c_int32), ('small_steer', C.c_double),
                ('small_steer_keep', C.c_double), ('large_steer', C.c_double),
                ('large_steer_copies', C.c_int32), ('balance_hlc', C.c_int32),
                ('stationary_keep', C.c_double), ('train_share', C.c_double),
                ('sequence_length', C.c_int32), ('sequence_interval', C.c_int32),
                ('seed', C.c_uint64), ('skip_bad', C.c_int32), ('threads', C.c_int32),
                ('red_light_horizon_m', C.c_double), ('per_camera_balance', C.c_int32),
                ('start_windows', C.c_int32), ('keyframe_copies', C.c_int32),
                ('keyframe_change', C.c_double), ('light_input', C.c_int32),
                ('brake_copies', C.c_int32)]


class DatasetParams(C.Structure):
    # typedef struct e2e_dataset_params {...} e2e_dataset_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('split', C.c_char_p), ('sequences', C.c_int32),
                ('batch_size', C.c_int32), ('shuffle', C.c_int32), ('seed', C.c_uint64),
                ('threads', C.c_int32), ('prefetch', C.c_int32), ('skip_bad', C.c_int32)]


class DatasetInfo(C.Structure):
    # typedef struct e2e_dataset_info {...} e2e_dataset_info_t;
    _fields_ = [('struct_size', C.c_uint32), ('items', C.c_int64), ('steps', C.c_int32),
                ('height', C.c_int32), ('width', C.c_int32), ('channels', C.c_int32),
                ('measurements', C.c_int32), ('targets', C.c_int32), ('batch_size', C.c_int32),
                ('skipped_items', C.c_int64), ('skipped_at_open', C.c_int64)]


def _declare_data(lib):
    P, VP, S, CP = C.POINTER, C.c_void_p, C.c_size_t, C.c_char_p
    # e2e_status_t e2e_collect_default_params(e2e_collect_params_t* params);
    _fn_defaults(lib, 'e2e_collect_default_params', CollectParams)
    # e2e_status_t e2e_collect_run(const e2e_collect_params_t* params, e2e_collect_result_t* out);
    _fn(lib, 'e2e_collect_run', c_status, P(CollectParams), P(CollectResult))
    # e2e_status_t e2e_data_read_default_params(e2e_data_read_params_t* params);
    _fn_defaults(lib, 'e2e_data_read_default_params', DataReadParams)
    # e2e_status_t e2e_data_stats(const char* recording_dir, const e2e_data_read_params_t* params,
    #                             char* json, size_t cap, size_t* needed);
    _fn(lib, 'e2e_data_stats', c_status, CP, P(DataReadParams), CP, S, P(S))
    # e2e_status_t e2e_prepare_default_params(e2e_prepare_params_t* params);
    _fn_defaults(lib, 'e2e_prepare_default_params', PrepareParams)
    # e2e_status_t e2e_prepare_run(const char* recording_dir, const e2e_prepare_params_t* params,
    #                              char* json, size_t cap, size_t* needed);
    _fn(lib, 'e2e_prepare_run', c_status, CP, P(PrepareParams), CP, S, P(S))
    # e2e_status_t e2e_dataset_default_params(e2e_dataset_params_t* params);
    _fn_defaults(lib, 'e2e_dataset_default_params', DatasetParams)
    # e2e_status_t e2e_dataset_create(const char* set_dir, const e2e_dataset_params_t* params,
    #                               e2e_dataset_t** out);
    _fn(lib, 'e2e_dataset_create', c_status, CP, P(DatasetParams), P(VP))
    # e2e_status_t e2e_dataset_destroy(e2e_dataset_t* dataset);
    _fn(lib, 'e2e_dataset_destroy', c_status, VP)
    # e2e_status_t e2e_dataset_get_info(const e2e_dataset_t* dataset, e2e_dataset_info_t* out);
    _fn(lib, 'e2e_dataset_get_info', c_status, VP, P(DatasetInfo))
    # e2e_status_t e2e_dataset_next(e2e_dataset_t* dataset, uint8_t* images, size_t images_bytes,
    #     float* measurements, size_t measurements_count, int32_t* hlc, size_t hlc_count,
    #     float* targets, size_t targets_count, int32_t* count, int32_t* epoch);
    _fn(lib, 'e2e_dataset_next', c_status, VP, VP, S, VP, S, VP, S, VP, S, P(C.c_int32),
        P(C.c_int32))


# ---- train (e2e_train.h) ----
MAX_OUTPUTS = 16        # E2E_MAX_OUTPUTS
OUTPUT_NAME_SIZE = 32   # E2E_OUTPUT_NAME_SIZE


class TrainParams(C.Structure):
    # typedef struct e2e_train_params {...} e2e_train_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('set_dir', C.c_char_p), ('model', C.c_char_p),
                ('out', C.c_char_p), ('epochs', C.c_int32), ('batch_size', C.c_int32),
                ('seed', C.c_uint64), ('threads', C.c_int32), ('reader_threads', C.c_int32),
                ('resume', C.c_int32), ('patience', C.c_int32), ('learning_rate', C.c_double),
                ('clip_norm', C.c_double), ('max_batches', C.c_int64),
                ('progress', PROGRESS_FN), ('progress_user', C.c_void_p),
                ('init_from', C.c_char_p), ('shared_frames', C.c_int32),
                ('pixel_cache', C.c_int32), ('init_all', C.c_int32),
                ('freeze_features', C.c_int32), ('exact_validation', C.c_int32)]


class TrainResult(C.Structure):
    # typedef struct e2e_train_result {...} e2e_train_result_t;
    _fields_ = [('struct_size', C.c_uint32), ('epochs_completed', C.c_int32),
                ('epochs_run', C.c_int32), ('best_epoch', C.c_int32),
                ('stopped_early', C.c_int32), ('finished', C.c_int32), ('resumed', C.c_int32),
                ('best_val_loss', C.c_double), ('train_items', C.c_int64),
                ('val_items', C.c_int64), ('items_per_s', C.c_double), ('elapsed_s', C.c_double),
                ('data_s', C.c_double), ('forward_s', C.c_double), ('backward_s', C.c_double),
                ('optimizer_s', C.c_double), ('validation_s', C.c_double)]


class TestLossParams(C.Structure):
    # typedef struct e2e_test_loss_params {...} e2e_test_loss_params_t;
    _fields_ = [('struct_size', C.c_uint32), ('split', C.c_char_p), ('batch_size', C.c_int32),
                ('threads', C.c_int32), ('reader_threads', C.c_int32),
                ('progress', PROGRESS_FN), ('progress_user', C.c_void_p)]


class TestLossResult(C.Structure):
    # typedef struct e2e_test_loss_result {...} e2e_test_loss_result_t;
    _fields_ = [('struct_size', C.c_uint32), ('loss', C.c_double), ('outputs', C.c_int32),
                ('per_output', C.c_double * MAX_OUTPUTS),
                ('output_names', (C.c_char * OUTPUT_NAME_SIZE) * MAX_OUTPUTS),
                ('items', C.c_int64)]


def _declare_train(lib):
    P, CP = C.POINTER, C.c_char_p
    # e2e_status_t e2e_train_default_params(e2e_train_params_t* params);
    _fn_defaults(lib, 'e2e_train_default_params', TrainParams)
    # e2e_status_t e2e_train_run(const e2e_train_params_t* params, e2e_train_result_t* out);
    _fn(lib, 'e2e_train_run', c_status, P(TrainParams), P(TrainResult))
    # e2e_status_t e2e_test_loss_default_params(e2e_test_loss_params_t* params);
    _fn_defaults(lib, 'e2e_test_loss_default_params', TestLossParams)
    # e2e_status_t e2e_test_loss_run(const char* checkpoint_path, const char* set_dir,
    #                                const e2e_test_loss_params_t* params,
    #                                e2e_test_loss_result_t* out);
    _fn(lib, 'e2e_test_loss_run', c_status, CP, CP, P(TestLossParams), P(TestLossResult))

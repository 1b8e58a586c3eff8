/* Road networks: loading or generating a town, querying it, routes and high-level commands. */
#ifndef E2E_E2E_MAP_H
#define E2E_E2E_MAP_H

#include "e2e/e2e_base.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A road network. Immutable once loaded, so one map may be used from several threads at once. */
typedef struct e2e_map e2e_map_t;
/* A route over a map's driving lanes. It keeps its map alive: destroying the map first is safe. */
typedef struct e2e_route e2e_route_t;
/* Tracks a vehicle along a route: progress, current high-level command, deviation. */
typedef struct e2e_route_follower e2e_route_follower_t;

/* High-level commands (HLC), numbered as in the recorded data. */
typedef enum e2e_hlc {
  E2E_HLC_FOLLOW_LANE = 0,
  E2E_HLC_LEFT = 1,
  E2E_HLC_RIGHT = 2,
  E2E_HLC_STRAIGHT = 3
} e2e_hlc_t;

/* town: "town1" (training), "town2" (testing), "gen:<seed>" (a generated town) or a path to an
 * OpenDRIVE file. A malformed file is E2E_ERR_FORMAT with file, line and element in the message.
 * The faults that real maps carry and other loaders (libOpenDRIVE, esmini) read past are repaired
 * instead, each with a warning (e2e_map_warning): a lane link naming a lane that the linked lane
 * section or road does not have is dropped, and of signals (or objects) of one road sharing an id
 * only the first is kept. A map whose driving lanes would keep no lane link is still an error. */
E2E_API e2e_status_t e2e_map_load(const char* town, e2e_map_t** out);
/* OpenDRIVE text in memory; source_name is used in error messages (may be NULL). */
E2E_API e2e_status_t e2e_map_load_xodr_string(const char* xml, size_t len, const char* source_name,
                                              e2e_map_t** out);
E2E_API e2e_status_t e2e_map_destroy(e2e_map_t* map);

typedef struct e2e_map_load_params {
  uint32_t struct_size;
  int32_t strict; /* default 0; 1: the faults repaired by default are E2E_ERR_FORMAT instead */
} e2e_map_load_params_t;

E2E_API e2e_status_t e2e_map_load_default_params(e2e_map_load_params_t* params);
E2E_API e2e_status_t e2e_map_load_default_params_sized(e2e_map_load_params_t* params, size_t size);
#define e2e_map_load_default_params(params) \
  e2e_map_load_default_params_sized((params), sizeof(*(params)))
/* e2e_map_load and e2e_map_load_xodr_string with load parameters (NULL: the defaults). */
E2E_API e2e_status_t e2e_map_load_with_params(const char* town, const e2e_map_load_params_t* params,
                                              e2e_map_t** out);
E2E_API e2e_status_t e2e_map_load_xodr_string_with_params(const char* xml, size_t len,
                                                          const char* source_name,
                                                          const e2e_map_load_params_t* params,
                                                          e2e_map_t** out);

typedef struct e2e_map_info {
  uint32_t struct_size;
  uint32_t roads;
  uint32_t junctions;
  uint32_t driving_lanes;  /* lane segments of type driving, junction lanes included */
  uint32_t traffic_lights; /* dynamic traffic-light signals */
  uint32_t speed_signs;    /* speed-limit signs and objects */
  double lane_length_m;    /* total centre-line length of driving lanes, junction lanes included */
  double min_x, min_y, max_x, max_y;
  uint32_t warnings; /* faults the loader repaired; e2e_map_warning reads each */
} e2e_map_info_t;

/* out->struct_size must be set by the caller (sizeof(e2e_map_info_t)). */
E2E_API e2e_status_t e2e_map_get_info(const e2e_map_t* map, e2e_map_info_t* out);
/* Warning `index` (below info.warnings, in the order found) into buf (size query: buf NULL): one
 * line "<file>:<line>: <the fault, naming road, lane or id>; <what was done>", the fault worded as
 * strict loading refuses it. An index beyond them is E2E_ERR_INVALID_ARG. */
E2E_API e2e_status_t e2e_map_warning(const e2e_map_t* map, uint32_t index, char* buf, size_t cap,
                                     size_t* needed);

/* Where a pose is on the map. */
typedef struct e2e_location {
  uint32_t struct_size;
  int32_t found;        /* 0 when no lane is near the point; then the fields below are unset */
  int32_t lane_index;   /* dense index of the lane segment in this map */
  int32_t road_index;   /* index of the road; e2e_map_road_id() gives the id as in the file */
  int32_t lane_id;      /* OpenDRIVE lane id (negative: right of the reference line) */
  double s;             /* road s at the point, m */
  double offset_m;      /* lateral offset from the lane centre, + to the left of travel */
  double heading_error; /* yaw minus lane heading, wrapped to [-pi, pi] */
  int32_t in_junction;
  double speed_limit_kmh;
  double z; /* height of the lane's surface at the point, m (0 on a map without elevation) */
} e2e_location_t;

/* Locates a pose among the driving lanes. yaw (radians) resolves overlapping junction lanes. */
E2E_API e2e_status_t e2e_map_locate(const e2e_map_t* map, double x, double y, double yaw,
                                    e2e_location_t* out);
/* As e2e_map_locate with the height z of the query point (a vehicle's ground point): where lanes
 * overlap at different heights (a bridge over a road), only lanes within 2 m of z contain it, and
 * off every lane the nearest is nearest in 3D. On a map without elevation it answers as
 * e2e_map_locate. */
E2E_API e2e_status_t e2e_map_locate_3d(const e2e_map_t* map, double x, double y, double z,
                                       double yaw, e2e_location_t* out);
/* n poses as x, y, yaw triples; out holds n locations, each with struct_size set by the caller to
 * the same value, and the elements are that many bytes apart (an older caller's shorter struct
 * is stepped through at its own size). */
E2E_API e2e_status_t e2e_map_locate_many(const e2e_map_t* map, const double* xyyaw, size_t n,
                                         e2e_location_t* out);
/* The id of road road_index as written in the file, into buf (size query: buf NULL). */
E2E_API e2e_status_t e2e_map_road_id(const e2e_map_t* map, int32_t road_index, char* buf,
                                     size_t cap, size_t* needed);

/* Writes the map as OpenDRIVE 1.4 (atomically). */
E2E_API e2e_status_t e2e_map_export_xodr(const e2e_map_t* map, const char* path);

typedef struct e2e_map_draw_params {
  uint32_t struct_size;
  double pixels_per_m; /* default 4 */
  int32_t show_lights; /* default 1 */
  int32_t show_signs;  /* default 1 */
} e2e_map_draw_params_t;

E2E_API e2e_status_t e2e_map_draw_default_params(e2e_map_draw_params_t* params);
E2E_API e2e_status_t e2e_map_draw_default_params_sized(e2e_map_draw_params_t* params, size_t size);
#define e2e_map_draw_default_params(params) \
  e2e_map_draw_default_params_sized((params), sizeof(*(params)))
/* Draws the map top-down to a PNG; route may be NULL. */
E2E_API e2e_status_t e2e_map_draw_png(const e2e_map_t* map, const e2e_route_t* route,
                                      const e2e_map_draw_params_t* params, const char* path);

/* ABI 1 names (aliases for the whole of ABI 2). */
typedef e2e_map_draw_params_t e2e_draw_params_t;
E2E_API E2E_DEPRECATED(e2e_map_draw_default_params) e2e_status_t
    e2e_draw_default_params(e2e_draw_params_t* params);
E2E_API E2E_DEPRECATED(e2e_map_draw_default_params_sized) e2e_status_t
    e2e_draw_default_params_sized(e2e_draw_params_t* params, size_t size);

/* ---- routes ---- */

/* Shortest route over the driving lanes from (x0, y0, yaw0) to (x1, y1). */
E2E_API e2e_status_t e2e_route_plan(const e2e_map_t* map, double x0, double y0, double yaw0,
                                    double x1, double y1, e2e_route_t** out);
/* The town's evaluation route: a loop or tour of at least 1 km with left, right and straight
 * junction manoeuvres. Deterministic for a map. */
E2E_API e2e_status_t e2e_route_default(const e2e_map_t* map, e2e_route_t** out);
/* A seeded random route of at least min_length_m, for data collection. */
E2E_API e2e_status_t e2e_route_random(const e2e_map_t* map, uint64_t seed, double min_length_m,
                                      e2e_route_t** out);
E2E_API e2e_status_t e2e_route_destroy(e2e_route_t* route);

E2E_API e2e_status_t e2e_route_length(const e2e_route_t* route, double* length_m);

/* A junction manoeuvre on a route. */
typedef struct e2e_maneuver {
  int32_t command;   /* e2e_hlc_t: LEFT, RIGHT or STRAIGHT */
  double distance_m; /* along the route to the junction entry */
  double x, y;       /* junction entry point */
  double turn_rad;   /* heading change across the junction, + left */
} e2e_maneuver_t;

/* The route's manoeuvres in order; n_out gets the count (size query: buf NULL). */
E2E_API e2e_status_t e2e_route_maneuvers(const e2e_route_t* route, e2e_maneuver_t* buf, size_t cap,
                                         size_t* n_out);
/* Route start pose. */
E2E_API e2e_status_t e2e_route_start(const e2e_route_t* route, double* x, double* y, double* yaw);
/* Points of the route's centre line every step_m, as x, y pairs (size query: buf NULL; count is
 * the number of points, the buffer holds 2 doubles each). */
E2E_API e2e_status_t e2e_route_polyline(const e2e_route_t* route, double step_m, double* buf,
                                        size_t cap_points, size_t* n_points);

typedef struct e2e_route_follower_params {
  uint32_t struct_size;
  double command_distance_m; /* the junction command becomes active this far before the junction */
  double max_deviation_m;    /* farther than this from the route counts as having left it */
} e2e_route_follower_params_t;

E2E_API e2e_status_t e2e_route_follower_default_params(e2e_route_follower_params_t* params);
E2E_API e2e_status_t e2e_route_follower_default_params_sized(e2e_route_follower_params_t* params,
                                                             size_t size);
#define e2e_route_follower_default_params(params) \
  e2e_route_follower_default_params_sized((params), sizeof(*(params)))
E2E_API e2e_status_t e2e_route_follower_create(const e2e_route_t* route,
                                               const e2e_route_follower_params_t* params,
                                               e2e_route_follower_t** out);
/* ABI 1 names (aliases for the whole of ABI 2). */
typedef e2e_route_follower_params_t e2e_follower_params_t;
E2E_API E2E_DEPRECATED(e2e_route_follower_default_params) e2e_status_t
    e2e_follower_default_params(e2e_follower_params_t* params);
E2E_API E2E_DEPRECATED(e2e_route_follower_default_params_sized) e2e_status_t
    e2e_follower_default_params_sized(e2e_follower_params_t* params, size_t size);
E2E_API e2e_status_t e2e_route_follower_destroy(e2e_route_follower_t* follower);

typedef struct e2e_route_state {
  uint32_t struct_size;
  double progress_m;
  double progress;               /* 0..1 */
  int32_t command;               /* e2e_hlc_t in force now */
  double distance_to_junction_m; /* to the next junction entry on the route; -1 when none */
  int32_t off_route;             /* left the route: wrong turn (ignored HLC) or too far off */
  int32_t wrong_turn;
  int32_t completed;
} e2e_route_state_t;

/* Feeds the vehicle's pose; out gets the state after it. */
E2E_API e2e_status_t e2e_route_follower_update(e2e_route_follower_t* follower, double x, double y,
                                               double yaw, e2e_route_state_t* out);

#ifdef __cplusplus
}
#endif

#endif

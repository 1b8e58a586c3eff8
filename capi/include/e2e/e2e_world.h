/* The simulated world: episodes of a town with traffic and lights, the ego driven by the caller or
 * by the expert autopilot, measurements, an observation vector for learning, infractions, scores
 * and a top-down view. See docs/WORLD.md for the rules behind every field. */
#ifndef E2E_E2E_WORLD_H
#define E2E_E2E_WORLD_H

#include "e2e/e2e_base.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One world: one episode at a time, reset any number of times (towns once loaded are kept). One
 * handle from one thread at a time; distinct handles from distinct threads at once. */
typedef struct e2e_world e2e_world_t;

typedef enum e2e_route_choice { E2E_ROUTE_DEFAULT = 0, E2E_ROUTE_RANDOM = 1 } e2e_route_choice_t;

/* How the ego starts: on the lane centre, or in a state the expert recovers from. */
typedef enum e2e_recovery_start {
  E2E_RECOVERY_NONE = 0,
  E2E_RECOVERY_OFF_CENTRE = 1,         /* 0.6..1.1 m beside the lane centre */
  E2E_RECOVERY_HEADING_ERROR = 2,      /* 12..25 degrees off the lane heading */
  E2E_RECOVERY_ACROSS_CENTRE_LINE = 3, /* 0.4..0.8 m across the left lane border */
  E2E_RECOVERY_AT_CURB = 4,            /* right wheels 0.1..0.3 m from the right border */
  E2E_RECOVERY_RANDOM = 5              /* one of the above, drawn from the seed */
} e2e_recovery_start_t;

typedef struct e2e_world_params {
  uint32_t struct_size;
  uint64_t seed;                /* traffic, lights, recovery start, random route, noise */
  const char* town;             /* "town1", "town2", "gen:<seed>" or an .xodr path; copied */
  int32_t route;                /* e2e_route_choice_t; default E2E_ROUTE_DEFAULT */
  double random_route_length_m; /* E2E_ROUTE_RANDOM: at least this long; default 1000 */
  const char* weather;          /* a CARLA 0.8 name, default "ClearNoon"; copied */
  int32_t vehicles;             /* traffic vehicles; -1 (default): 20 in town1, 15 in town2 */
  int32_t recovery;             /* e2e_recovery_start_t; default E2E_RECOVERY_NONE */
  /* Noise bursts added to the expert's command by e2e_world_step_expert (off by default). */
  int32_t noise;
  double noise_max_steer;                      /* default 0.4 */
  double noise_max_throttle;                   /* default 0.4, only above 10 km/h */
  double noise_min_gap_s, noise_max_gap_s;     /* quiet time between bursts: 4..10 s */
  double noise_min_burst_s, noise_max_burst_s; /* burst length: 0.5..1.5 s */
  double time_limit_s;  /* 0 (default): route length at 10 km/h + 10 s + 30 s per lit junction */
  double stuck_after_s; /* no route progress this long ends the episode; default 90 */
  int32_t end_on_collision; /* a vehicle or static collision ends the episode; default 0 */
  double control_dt;        /* seconds per step; default 0.05 */
  int32_t physics_substeps; /* per step, control_dt / substeps <= 0.01 s; default 5 */
  /* Reward (docs/WORLD.md): route progress in metres per step minus these per new infraction. */
  double penalty_minor;        /* default 1 */
  double penalty_moderate;     /* default 10 */
  double penalty_severe;       /* default 25 */
  double penalty_catastrophic; /* default 50 */
  /* Cameras (e2e_render.h). 0 (default): no rendering; 1: the centre camera; 3: the paper's
   * left, centre and right cameras (2.0 m forward, 1.4 m up, 1 m apart, looking ahead). */
  int32_t cameras;
  int32_t camera_width, camera_height; /* pixels, 1..4096; default 300 x 180 */
  double camera_fov_deg;               /* horizontal, (1, 170); default 90 */
  int32_t egl_device; /* EGL device; -1 (default): E2E_EGL_DEVICE, else the first that works */
} e2e_world_params_t;

E2E_API e2e_status_t e2e_world_default_params(e2e_world_params_t* params);
E2E_API e2e_status_t e2e_world_default_params_sized(e2e_world_params_t* params, size_t size);
#define e2e_world_default_params(params) e2e_world_default_params_sized((params), sizeof(*(params)))

E2E_API e2e_status_t e2e_world_create(e2e_world_t** out);
E2E_API e2e_status_t e2e_world_destroy(e2e_world_t* world);

/* Starts an episode. An unknown town or weather is E2E_ERR_INVALID_ARG (the message lists the
 * valid names); a failed reset leaves the world without an episode (stepping is E2E_ERR_BAD_STATE).
 */
E2E_API e2e_status_t e2e_world_reset(e2e_world_t* world, const e2e_world_params_t* params);

/* A driver's command, CARLA's units. A plain value type, never extended. A NaN or infinite field is
 * E2E_ERR_INVALID_ARG naming it ("control.steer"); finite values outside their range are clamped
 * (steer to [-1, 1], throttle and brake to [0, 1]) and the clamped command is applied and reported.
 * reverse and hand_brake: non-zero means on. */
typedef struct e2e_control {
  double steer; /* -1 full left .. +1 full right */
  double throttle;
  double brake;
  int32_t reverse;
  int32_t hand_brake;
} e2e_control_t;

/* One step with the caller's command. E2E_ERR_BAD_STATE before a reset or once the episode is done.
 */
E2E_API e2e_status_t e2e_world_step(e2e_world_t* world, const e2e_control_t* control);
/* One step with the expert autopilot driving (plus noise bursts when params.noise).
 * expert_label_out gets the expert's own clean command (the label to learn), noisy_out 1 when noise
 * changed what was applied; either may be NULL. */
E2E_API e2e_status_t e2e_world_step_expert(e2e_world_t* world, e2e_control_t* expert_label_out,
                                           int32_t* noisy_out);
/* The expert as a labeller (DAgger): its clean command for the state the car is in now, whoever
 * drove it there, without stepping (label_out), and what it would apply there with its noise
 * (applied_out, noisy_out); any may be NULL. The expert is asked once per step whoever drives, so
 * the label for a state is the same after e2e_world_step as after e2e_world_step_expert, and
 * asking twice in one step gives the same answer. E2E_ERR_BAD_STATE before a reset or once the
 * episode is over (off route, stuck, ...): there the expert cannot say how to rejoin the route. */
E2E_API e2e_status_t e2e_world_expert_label(e2e_world_t* world, e2e_control_t* label_out,
                                            e2e_control_t* applied_out, int32_t* noisy_out);

/* Light state ahead, as in measurements and observations. */
typedef enum e2e_light_state {
  E2E_LIGHT_NONE = 0,
  E2E_LIGHT_GREEN = 1,
  E2E_LIGHT_YELLOW = 2,
  E2E_LIGHT_RED = 3
} e2e_light_state_t;

typedef struct e2e_measurements {
  uint32_t struct_size;
  double time_s;
  uint64_t step;
  double x, y, z, yaw; /* bounding-box centre on the ground; yaw in radians, 0 = east, + left */
  double speed_kmh;    /* signed along the heading */
  double speed_limit_kmh;
  int32_t light_state;     /* e2e_light_state_t of the light governing the route ahead (60 m) */
  int32_t light_index;     /* that light, -1 when none */
  double light_distance_m; /* to its stop line along the route; -1 when none */
  int32_t command;         /* e2e_hlc_t in force */
  double route_progress;   /* 0..1 */
  double route_progress_m;
  double route_length_m;
  double distance_to_junction_m; /* next junction entry on the route; -1 when none */
  double route_lateral_m;        /* from the route's centre line, + left */
  double lane_offset_m;          /* from the centre of the lane the ego is on, + left */
  double heading_error_rad;      /* yaw minus that lane's heading */
  int32_t on_lane, in_junction;
  double yaw_rate;       /* rad/s, + left */
  e2e_control_t control; /* as applied (clamped) in the last step */
} e2e_measurements_t;

/* out->struct_size must be set; a smaller (older) struct gets only the fields it has. */
E2E_API e2e_status_t e2e_world_get_measurements(const e2e_world_t* world, e2e_measurements_t* out);

/* The observation vector for learning: E2E_OBS_SIZE floats, laid out as E2E_OBS_* below, each
 * clipped to [low, high] of e2e_world_observation_bounds (docs/WORLD.md). */
#define E2E_OBS_SPEED 0              /* speed_kmh / 100 */
#define E2E_OBS_SPEED_LIMIT 1        /* speed_limit_kmh / 100 */
#define E2E_OBS_LIGHT 2              /* 4: one-hot none, green, yellow, red */
#define E2E_OBS_LIGHT_DISTANCE 6     /* light_distance_m / 60; 1 when none */
#define E2E_OBS_COMMAND 7            /* 4: one-hot follow lane, left, right, straight */
#define E2E_OBS_JUNCTION_DISTANCE 11 /* distance_to_junction_m / 100, at most 1; 1 when none */
#define E2E_OBS_LANE_OFFSET 12       /* lane_offset_m / 2 */
#define E2E_OBS_HEADING 13           /* 2: sin, cos of heading_error_rad */
#define E2E_OBS_ROUTE_LATERAL 15     /* route_lateral_m / 2 */
#define E2E_OBS_ROUTE_PROGRESS 16    /* 0..1 */
#define E2E_OBS_ON_LANE 17           /* 0 or 1 */
#define E2E_OBS_IN_JUNCTION 18       /* 0 or 1 */
#define E2E_OBS_YAW_RATE 19          /* rad/s */
#define E2E_OBS_CONTROL 20           /* 3: applied steer, throttle, brake */
#define E2E_OBS_LEAD_DISTANCE                                        \
  23 /* nearest vehicle ahead in the ego's path, m / 50; 1 when none \
      */
#define E2E_OBS_LEAD_CLOSING \
  24 /* its closing speed (ego minus its speed along the heading), m/s / 10 */
#define E2E_OBS_SIZE 25

/* Writes the observation into buf (cap floats). *needed gets E2E_OBS_SIZE; buf NULL is a size
 * query. E2E_ERR_BAD_STATE before the first reset. */
E2E_API e2e_status_t e2e_world_observation(const e2e_world_t* world, float* buf, size_t cap,
                                           size_t* needed);
/* The bounds of every observation entry, low and high (each cap floats; size query: NULL). */
E2E_API e2e_status_t e2e_world_observation_bounds(float* low, float* high, size_t cap,
                                                  size_t* needed);
/* ABI 1 name (an alias for the whole of ABI 2). */
E2E_API E2E_DEPRECATED(e2e_world_observation_bounds) e2e_status_t
    e2e_observation_bounds(float* low, float* high, size_t cap, size_t* needed);

typedef enum e2e_episode_status {
  E2E_EPISODE_RUNNING = 0,
  E2E_EPISODE_COMPLETED = 1,
  E2E_EPISODE_OFF_ROUTE = 2, /* more than 30 m off the route, or a wrong turn */
  E2E_EPISODE_STUCK = 3,     /* no route progress for stuck_after_s */
  E2E_EPISODE_COLLISION = 4, /* only with end_on_collision */
  E2E_EPISODE_TIME_LIMIT = 5
} e2e_episode_status_t;

/* "running", "completed", "off_route", "stuck", "collision", "time_limit"; "unknown" otherwise. */
E2E_API const char* e2e_episode_status_name(int32_t status);

typedef struct e2e_world_status {
  uint32_t struct_size;
  int32_t status;     /* e2e_episode_status_t */
  int32_t done;       /* status != RUNNING: step is E2E_ERR_BAD_STATE until the next reset */
  int32_t terminated; /* completed, off route, stuck or collision */
  int32_t truncated;  /* time limit */
  double reward;      /* of the last step (0 after reset) */
  double episode_return;
  double time_limit_s; /* in force for this episode */
  uint64_t events;     /* infraction events so far */
} e2e_world_status_t;

E2E_API e2e_status_t e2e_world_get_status(const e2e_world_t* world, e2e_world_status_t* out);

/* Infraction kinds and severities, numbered as the engine's. */
typedef enum e2e_infraction_kind {
  E2E_INFRACTION_LANE_LINE_TOUCH = 0,
  E2E_INFRACTION_CURB_TOUCH = 1,
  E2E_INFRACTION_OPPOSITE_LANE = 2,
  E2E_INFRACTION_OFF_ROAD = 3,
  E2E_INFRACTION_VEHICLE_COLLISION = 4,
  E2E_INFRACTION_STATIC_COLLISION = 5,
  E2E_INFRACTION_STATIC_NO_RECOVERY = 6,
  E2E_INFRACTION_STUCK = 7,
  E2E_INFRACTION_RED_LIGHT_RUN = 8,
  E2E_INFRACTION_ROUTE_DEVIATION = 9,
  E2E_INFRACTION_IGNORED_COMMAND = 10,
  E2E_INFRACTION_ROUTE_COMPLETED = 11
} e2e_infraction_kind_t;
#define E2E_INFRACTION_KINDS 12
/* Room in by_kind for kinds added later without changing the struct's layout. */
#define E2E_INFRACTION_KIND_CAPACITY 32

typedef enum e2e_severity {
  E2E_SEVERITY_NONE = 0,
  E2E_SEVERITY_MINOR = 1,
  E2E_SEVERITY_MODERATE = 2,
  E2E_SEVERITY_SEVERE = 3,
  E2E_SEVERITY_CATASTROPHIC = 4
} e2e_severity_t;

/* "lane_line_touch", ..., "route_completed"; "unknown" for another value. */
E2E_API const char* e2e_infraction_name(int32_t kind);
/* "none", "minor", "moderate", "severe", "catastrophic"; "unknown" for another value. */
E2E_API const char* e2e_severity_name(int32_t severity);

typedef struct e2e_world_counters {
  uint32_t struct_size;
  int32_t by_kind[E2E_INFRACTION_KIND_CAPACITY]; /* events per e2e_infraction_kind_t */
  int32_t minor, moderate, severe, catastrophic; /* failures per severity (the paper's) */
} e2e_world_counters_t;

E2E_API e2e_status_t e2e_world_get_counters(const e2e_world_t* world, e2e_world_counters_t* out);

typedef struct e2e_infraction_event {
  int32_t kind;     /* e2e_infraction_kind_t */
  int32_t severity; /* e2e_severity_t */
  double time_s;
  uint64_t step;
  double x, y; /* contact point for collisions, else the ego's centre */
  double ego_speed_kmh;
  int32_t other;     /* mark, curb, vehicle id, static object or light, by kind; -1 if none */
  int32_t collision; /* 0 none, 1 rear-end, 2 rear-ended, 3 oncoming, 4 side */
  double impulse;    /* N s, collisions */
  int32_t mark_type; /* lane-line touch: the OpenDRIVE mark type, as the engine numbers it */
  int32_t lane;      /* lane index where it happened, -1 when none */
} e2e_infraction_event_t;

/* Events from index `first` on, in order; *n_out gets how many there are from `first` (size query:
 * buf NULL); a short buffer is E2E_ERR_BUFFER_TOO_SMALL and gets nothing (before ABI 1.x: the
 * first cap of them). */
E2E_API e2e_status_t e2e_world_events(const e2e_world_t* world, size_t first,
                                      e2e_infraction_event_t* buf, size_t cap, size_t* n_out);

typedef struct e2e_world_score {
  uint32_t struct_size;
  int32_t completed;
  double route_completion; /* 0..1; 1 once completed */
  double penalty;          /* CARLA leaderboard: product of the infractions' factors */
  double route_score;      /* route_completion x penalty (the run's driving score) */
} e2e_world_score_t;

E2E_API e2e_status_t e2e_world_get_score(const e2e_world_t* world, e2e_world_score_t* out);

/* A hash of the dynamic state (ego, traffic, lights, time): equal seeds and controls give equal
 * hashes, step by step. */
E2E_API e2e_status_t e2e_world_state_hash(const e2e_world_t* world, uint64_t* out);

/* A vehicle for a top-down view. */
typedef struct e2e_vehicle_pose {
  int32_t id; /* 0 is the ego; traffic 1..N */
  int32_t ego;
  double x, y, z, yaw; /* bounding-box centre on the ground */
  double length, width, height;
  double speed_mps;
  int32_t braking;
  uint8_t r, g, b, pad;
} e2e_vehicle_pose_t;

/* Every vehicle, the ego first; *n_out gets the count (size query: buf NULL). */
E2E_API e2e_status_t e2e_world_vehicles(const e2e_world_t* world, e2e_vehicle_pose_t* buf,
                                        size_t cap, size_t* n_out);

typedef struct e2e_light {
  int32_t state; /* e2e_light_state_t: green, yellow or red */
  double x, y;   /* the light's position */
} e2e_light_t;

/* Every traffic light of the town in map order; *n_out gets the count (size query: buf NULL). */
E2E_API e2e_status_t e2e_world_lights(const e2e_world_t* world, e2e_light_t* buf, size_t cap,
                                      size_t* n_out);

/* A top-down RGB picture (north up) of the town, the route, every vehicle as an oriented box (the
 * ego blue) and each light as a coloured dot, pixels_per_m (e.g. 2) in (0, 20]. The picture is
 * *height x *width x 3 bytes, row-major; size query: buf NULL (with needed, width or height). The
 * town's background is drawn once per route and kept. */
E2E_API e2e_status_t e2e_world_draw_topdown(e2e_world_t* world, double pixels_per_m, uint8_t* buf,
                                            size_t cap, size_t* needed, int32_t* width,
                                            int32_t* height);

/* Steps n worlds at once on `threads` native threads (0 = all cores), each with controls[i] (or,
 * with controls NULL, the expert driving every world). Any output array may be NULL; arrays hold n
 * entries, observations n x E2E_OBS_SIZE floats. With auto_reset, a world whose episode ended in
 * this step writes its last observation to final_observations[i] and is reset with the params of
 * its last reset and the next seed (the SplitMix64 successor of the last seed, docs/WORLD.md), so
 * observations[i] is the new episode's first; ended[i] marks those worlds. An error in one world
 * (message prefixed "worlds[i]") leaves the others stepped. */
typedef struct e2e_step_many_params {
  uint32_t struct_size;
  int32_t threads;
  int32_t auto_reset;
  float* observations;
  float* final_observations;
  double* rewards;
  uint8_t* terminated;
  uint8_t* truncated;
  uint8_t* ended;
  /* Worlds with cameras (e2e_render.h): world i's frame of the state after the step goes to
   * images + i * image_bytes, and with auto_reset the frame of an ended episode's last state to
   * final_images + i * image_bytes. image_bytes must hold every world's frame. The frames are
   * rendered on the stepping threads, each world's renderer in its own thread. */
  uint8_t* images;
  uint8_t* final_images;
  size_t image_bytes;
} e2e_step_many_params_t;

E2E_API e2e_status_t e2e_step_many_default_params(e2e_step_many_params_t* params);
E2E_API e2e_status_t e2e_step_many_default_params_sized(e2e_step_many_params_t* params, size_t size);
#define e2e_step_many_default_params(params) e2e_step_many_default_params_sized((params), sizeof(*(params)))
E2E_API e2e_status_t e2e_world_step_many(e2e_world_t* const* worlds, const e2e_control_t* controls,
                                         size_t n, const e2e_step_many_params_t* params);

/* The seed an auto-reset (and the Python Env's reset() without a seed) uses after `seed`. */
E2E_API e2e_status_t e2e_world_next_seed(uint64_t seed, uint64_t* out);
/* ABI 1 name (an alias for the whole of ABI 2). */
E2E_API E2E_DEPRECATED(e2e_world_next_seed) e2e_status_t
    e2e_seed_next(uint64_t seed, uint64_t* out);

#ifdef __cplusplus
}
#endif

#endif

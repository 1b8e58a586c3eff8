/* The closed-loop route benchmark: N runs of an agent (the autopilot or a trained model
 * checkpoint) on a town's route, cycling weathers, with the paper's failure counts and CARLA's
 * driving score, each run's trajectory, a plot of them on the map and an optional video. */
#ifndef E2E_E2E_EVAL_H
#define E2E_E2E_EVAL_H

#include "e2e/e2e_base.h"
#include "e2e/e2e_world.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The results of one benchmark. Immutable; any thread may read it. */
typedef struct e2e_eval e2e_eval_t;

typedef struct e2e_eval_params {
  uint32_t struct_size;
  const char* agent;            /* "autopilot", or a model checkpoint: a path ending in .e2e or an
                                   existing file (RUN/best.e2e), driven from the centre camera */
  const char* town;             /* default "town2" */
  int32_t route;                /* e2e_route_choice_t; RANDOM: a new route per run */
  double random_route_length_m; /* default 1000 */
  int32_t runs;                 /* default 10 */
  int32_t vehicles;             /* -1 (default): the town's regular traffic */
  uint64_t seed;                /* base seed; run i's seed is derived from it and i */
  const char* weathers;         /* comma-separated, run i gets the (i mod n)-th; NULL or "": the
                                   paper's ClearNoon,CloudyNoon,ClearSunset,CloudySunset */
  double time_limit_s;          /* 0 (default): the world's automatic limit */
  double stuck_after_s;         /* default 90 */
  int32_t end_on_collision;     /* default 0 */
  const char* video_path;       /* NULL (default): no video; else an mp4 of the first run, top-down
                                   (a model agent: its camera view beside the top-down view) */
  double video_pixels_per_m;    /* default 2.5 */
  int32_t video_frame_every;    /* default 4; played at 20 fps: 4x real time at 20 Hz */
  e2e_progress_fn progress;     /* optional; stage "evaluate", done/total in runs */
  void* progress_user;
  /* A model agent's driver (ignored for the autopilot); see docs/EVALUATE.md. */
  double brake_threshold;    /* default 0.4: brake only when the predicted brake is above it */
  int32_t sequence_interval; /* default 3: steps between a sequence model's frames */
  int32_t model_threads;     /* default 0: automatic, 1 thread (fastest beside a software
                                renderer; docs/EVALUATE.md); or a thread count */
} e2e_eval_params_t;

E2E_API e2e_status_t e2e_eval_default_params(e2e_eval_params_t* params);
E2E_API e2e_status_t e2e_eval_default_params_sized(e2e_eval_params_t* params, size_t size);
#define e2e_eval_default_params(params) e2e_eval_default_params_sized((params), sizeof(*(params)))
/* Runs the benchmark (blocking). Unknown agent, town or weather: E2E_ERR_INVALID_ARG naming the
 * valid ones; a checkpoint agent that is missing: E2E_ERR_IO, corrupt or not a checkpoint:
 * E2E_ERR_FORMAT, whose image input is not the camera's 180x300x3: E2E_ERR_INVALID_ARG, each
 * naming the file; a cancel from the callback: E2E_ERR_BAD_STATE "cancelled". */
E2E_API e2e_status_t e2e_eval_run(const e2e_eval_params_t* params, e2e_eval_t** out);
E2E_API e2e_status_t e2e_eval_destroy(e2e_eval_t* eval);

typedef struct e2e_eval_run_result {
  uint32_t struct_size;
  int32_t index;
  uint64_t seed;
  char weather[32];
  int32_t status; /* e2e_episode_status_t how the run ended */
  int32_t completed;
  double route_completion; /* 0..1 */
  double route_length_m;
  double penalty;       /* leaderboard factor of its infractions */
  double driving_score; /* route_completion x penalty */
  double duration_s;    /* simulated */
  uint64_t steps;
  int32_t minor, moderate, severe, catastrophic;     /* failures by severity */
  int32_t infractions[E2E_INFRACTION_KIND_CAPACITY]; /* by e2e_infraction_kind_t */
} e2e_eval_run_result_t;

typedef struct e2e_eval_summary {
  uint32_t struct_size;
  int32_t runs, completions;
  double route_completion_mean, route_completion_std;        /* std over runs (population) */
  double minor_mean, minor_std, moderate_mean, moderate_std; /* failures per run */
  double severe_mean, severe_std, catastrophic_mean, catastrophic_std;
  double driving_score_mean;
  double infractions_per_run[E2E_INFRACTION_KIND_CAPACITY];
  int32_t video_frames; /* written to video_path; 0 without a video */
} e2e_eval_summary_t;

E2E_API e2e_status_t e2e_eval_get_summary(const e2e_eval_t* eval, e2e_eval_summary_t* out);
/* Run `index` (0-based, below summary.runs). */
E2E_API e2e_status_t e2e_eval_get_run(const e2e_eval_t* eval, int32_t index,
                                      e2e_eval_run_result_t* out);

/* Run `index`'s trajectory: x, y (metres, map frame) of the ego at the start, every 0.5 s of
 * simulated time and at the end, as x0, y0, x1, y1, ... into xy (cap_floats floats). *needed_floats
 * always gets the count (2 per point); xy NULL is a size query, a short buffer
 * E2E_ERR_BUFFER_TOO_SMALL. */
E2E_API e2e_status_t e2e_eval_get_trajectory(const e2e_eval_t* eval, int32_t index, float* xy,
                                             size_t cap_floats, size_t* needed_floats);
/* Run `index`'s infraction events (every failure, in order: kind, severity, time, where, speed)
 * from index `first` on, as e2e_world_events gives a world's: *n_out gets how many there are
 * from `first`; buf NULL is a size query, a short buffer E2E_ERR_BUFFER_TOO_SMALL. */
E2E_API e2e_status_t e2e_eval_get_events(const e2e_eval_t* eval, int32_t index, size_t first,
                                         e2e_infraction_event_t* buf, size_t cap, size_t* n_out);
/* Every run's trajectory on the town map (with the route when all runs share it, and a legend)
 * as a PNG at `path`, written atomically; pixels_per_m in (0, 20] (0: 3). E2E_ERR_IO naming the
 * path if it cannot be written. */
E2E_API e2e_status_t e2e_eval_draw_trajectories(const e2e_eval_t* eval, const char* path,
                                                double pixels_per_m);

#ifdef __cplusplus
}
#endif

#endif

/* Driving data: collection campaigns (expert episodes recorded with three cameras), statistics of a
 * recording, preparation of a training set (paper section 4.2) and a batch reader for training.
 *
 * A recording is a folder of episodes DIR/epNNNNN/{log.csv, meta.json, images/...}; a training set
 * is an index (SET/set.json, samples.csv, sequences.csv) that points at a recording's images. */
#ifndef E2E_E2E_DATA_H
#define E2E_E2E_DATA_H

#include "e2e/e2e_base.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct e2e_collect_params {
  uint32_t struct_size;
  const char* town;         /* default "town1" */
  int64_t observations;     /* recorded frames in all; default 1000 */
  const char* weathers;     /* comma-separated; NULL or "": the paper's four */
  const char* vehicles;     /* comma-separated traffic settings; NULL or "": "0,20" */
  double noise_share;       /* of the episodes; default 0.2 */
  double recovery_share;    /* of the episodes; default 0.2 */
  uint64_t seed;            /* default 0 */
  int32_t frame_stride;     /* world steps (0.05 s) per recorded frame; default 1 */
  int32_t episode_frames;   /* recorded frames per episode at most; default 400 */
  double route_length_m;    /* random route length; 0 (default): fitted to episode_frames */
  const char* out;          /* the recording folder (required) */
  int32_t jobs;             /* parallel workers; 0 (default): all cores */
  int32_t png_threads;      /* PNG encoders; 0 (default): as many as jobs */
  int32_t png_compression;  /* deflate level of the PNG files (libdeflate): 0 stored, 1 (default)
                               fastest .. 9 smallest */
  int32_t shadow_map_size;  /* -1 (default): the renderer's; 0: no shadows */
  e2e_progress_fn progress; /* optional; stage "collect", done/total in observations */
  void* progress_user;
  /* Appended in ABI 1.x (older callers' shorter structs get the defaults): */
  int32_t smooth_stops; /* default 0: the expert stops decisively (brake >= 0.6); 1: as before */
  /* DAgger (docs/DATA.md): a trained model's checkpoint drives from the centre camera and the
   * expert's command replaces its own with probability expert_share at each step; every frame is
   * labelled with the expert's command. NULL or "" (default): the expert drives alone. */
  const char* learner;
  double expert_share;               /* 0..1; default 0 */
  int32_t learner_sequence_interval; /* steps between a sequence model's frames; default 3 */
  double learner_brake_threshold;    /* the learner brakes above this; default 0.4 */
} e2e_collect_params_t;

typedef struct e2e_collect_result {
  uint32_t struct_size;
  int32_t episodes;              /* complete episodes in the folder */
  int64_t observations;          /* their frames */
  int32_t recorded_episodes;     /* by this call */
  int64_t recorded_observations; /* by this call */
  int32_t kept_episodes;         /* found complete and kept (a resumed campaign) */
  int32_t removed_temporaries;   /* stale temporary episode folders deleted */
  double elapsed_s;
  double observations_per_s; /* recorded_observations / elapsed_s */
} e2e_collect_result_t;

E2E_API e2e_status_t e2e_collect_default_params(e2e_collect_params_t* params);
E2E_API e2e_status_t e2e_collect_default_params_sized(e2e_collect_params_t* params, size_t size);
#define e2e_collect_default_params(params) e2e_collect_default_params_sized((params), sizeof(*(params)))
/* Records (or resumes) a campaign; blocking. A folder that holds a campaign with other settings:
 * E2E_ERR_INVALID_ARG; a cancel from the callback: E2E_ERR_BAD_STATE "cancelled" (complete
 * episodes stay, the ones in flight are removed). */
E2E_API e2e_status_t e2e_collect_run(const e2e_collect_params_t* params, e2e_collect_result_t* out);

typedef struct e2e_data_read_params {
  uint32_t struct_size;
  int32_t skip_bad;     /* default 0: bad data is an error naming file and line */
  int32_t check_images; /* default 0 for stats; check every image is there and whole */
  int32_t steer_bins;   /* steering histogram bins over [-1, 1]; default 20 */
  int32_t threads;      /* 0 (default): all cores */
} e2e_data_read_params_t;

E2E_API e2e_status_t e2e_data_read_default_params(e2e_data_read_params_t* params);
E2E_API e2e_status_t e2e_data_read_default_params_sized(e2e_data_read_params_t* params, size_t size);
#define e2e_data_read_default_params(params) e2e_data_read_default_params_sized((params), sizeof(*(params)))
/* Statistics of a recording as JSON (see docs/DATA.md) into a caller buffer with the size query
 * convention (json NULL: *needed gets the size; short: E2E_ERR_BUFFER_TOO_SMALL, the JSON then in
 * e2e_last_result). Bad data: E2E_ERR_IO / E2E_ERR_FORMAT naming the
 * file and line, or counted under "skipped" with skip_bad. */
E2E_API e2e_status_t e2e_data_stats(const char* recording_dir, const e2e_data_read_params_t* params,
                                    char* json, size_t cap, size_t* needed);

typedef struct e2e_prepare_params {
  uint32_t struct_size;
  const char* out;            /* the training set folder (required) */
  int32_t side_cameras;       /* default 1: left/right samples with shifted steering */
  double side_steer_shift;    /* default 0.2 (the paper's 0.1 in CARLA's units): left +, right - */
  int32_t augment;            /* default 1: one augmented copy per sample */
  int32_t include_noisy;      /* default 0: frames under noise are left out */
  double small_steer;         /* |steer| below this is "small"; default 0.1 */
  double small_steer_keep;    /* share of small-steer samples kept; default 0.3 */
  double large_steer;         /* |steer| above this is "large"; default 0.4 */
  int32_t large_steer_copies; /* extra copies of each large-steer sample; default 1 */
  int32_t balance_hlc;        /* default 1: junction HLCs downsampled to the rarest one */
  double stationary_keep;     /* share of stationary samples kept; default 0.2 */
  double train_share;         /* of the episodes; default 0.7 */
  int32_t sequence_length;    /* CNN-LSTM; default 5 */
  int32_t sequence_interval;  /* frames between steps; default 3 */
  uint64_t seed;              /* default 0 */
  int32_t skip_bad;           /* default 0 */
  int32_t threads;            /* 0 (default): all cores */
  /* Appended in ABI 1.x (older callers' shorter structs get the defaults): */
  double red_light_horizon_m; /* red light input within this of the stop line; default 12; 0: 60 m */
  int32_t per_camera_balance; /* default 0: balance per observation on the expert's label */
  int32_t start_windows;      /* default 1: CNN-LSTM windows from an episode's first frame */
  /* Appended in ABI 2.x: */
  int32_t keyframe_copies; /* default 0: extra copies of CNN-LSTM windows whose label changes */
  double keyframe_change;  /* default 0.1: the change in steer, throttle or brake that counts */
  /* Appended later in ABI 2.x: */
  int32_t light_input; /* lights the red-light input marks: 0 (default) red, the paper's;
                          1 red and yellow (the expert stops on both); stored in set.json */
  int32_t brake_copies; /* default 0: extra copies of observations where the expert brakes past
                           0.4 while moving (kept whatever their steering) */
} e2e_prepare_params_t;

E2E_API e2e_status_t e2e_prepare_default_params(e2e_prepare_params_t* params);
E2E_API e2e_status_t e2e_prepare_default_params_sized(e2e_prepare_params_t* params, size_t size);
#define e2e_prepare_default_params(params) e2e_prepare_default_params_sized((params), sizeof(*(params)))
/* Makes the training set; its summary {"train_samples", "val_samples", "train_sequences",
 * "val_sequences", ...} as JSON into json (size query convention; a short buffer leaves it in
 * e2e_last_result: the set is made once), also in SET/set.json. */
E2E_API e2e_status_t e2e_prepare_run(const char* recording_dir, const e2e_prepare_params_t* params,
                                     char* json, size_t cap, size_t* needed);

/* A reader of a training set's split: shuffled batches of decoded (and augmented) images with
 * their inputs and targets, decoded on threads ahead of the caller. */
typedef struct e2e_dataset e2e_dataset_t;

typedef struct e2e_dataset_params {
  uint32_t struct_size;
  const char* split;  /* "train" (default) or "val" */
  int32_t sequences;  /* default 0: single samples; 1: CNN-LSTM sequences */
  int32_t batch_size; /* default 32 */
  int32_t shuffle;    /* default 1; reshuffled every epoch */
  uint64_t seed;      /* default 0 */
  int32_t threads;    /* decoders; 0 (default): all cores */
  int32_t prefetch;   /* batches decoded ahead; default 2 */
  int32_t skip_bad;   /* default 0; 1: items whose image went missing or does not decode are
                         left out and counted (e2e_dataset_info_t.skipped_items), so a batch
                         may come out shorter than batch_size; bad index lines and log rows of
                         the set are left out too (info.skipped_at_open) */
} e2e_dataset_params_t;

typedef struct e2e_dataset_info {
  uint32_t struct_size;
  int64_t items; /* samples or sequences in the split */
  int32_t steps; /* images per item: 1, or the sequence length */
  int32_t height, width, channels;
  int32_t measurements; /* per image: speed/100, speed_limit/100, red light (0/1) */
  int32_t targets;      /* per item: steer, throttle, brake */
  int32_t batch_size;
  int64_t skipped_items;   /* skip_bad: items left out as bad so far (each counted once; they
                              stay out of later epochs) */
  int64_t skipped_at_open; /* skip_bad: episodes, log rows and index lines left out on open */
} e2e_dataset_info_t;

E2E_API e2e_status_t e2e_dataset_default_params(e2e_dataset_params_t* params);
E2E_API e2e_status_t e2e_dataset_default_params_sized(e2e_dataset_params_t* params, size_t size);
#define e2e_dataset_default_params(params) e2e_dataset_default_params_sized((params), sizeof(*(params)))
E2E_API e2e_status_t e2e_dataset_create(const char* set_dir, const e2e_dataset_params_t* params,
                                        e2e_dataset_t** out);
/* ABI 1 name (an alias for the whole of ABI 2). */
E2E_API E2E_DEPRECATED(e2e_dataset_create) e2e_status_t
    e2e_dataset_open(const char* set_dir, const e2e_dataset_params_t* params, e2e_dataset_t** out);
E2E_API e2e_status_t e2e_dataset_destroy(e2e_dataset_t* dataset);
E2E_API e2e_status_t e2e_dataset_get_info(const e2e_dataset_t* dataset, e2e_dataset_info_t* out);
/* The next batch, in caller buffers sized for batch_size items: images batch x steps x H x W x 3
 * uint8 (RGB), measurements batch x steps x 3 float, hlc batch x steps int32, targets batch x 3
 * float. *count gets the items filled (fewer than batch_size at the end of an epoch, or with
 * skip_bad when bad items were left out; never 0), *epoch the epoch they belong to (from 0). A
 * missing or corrupt image: E2E_ERR_IO / E2E_ERR_FORMAT naming it (with skip_bad only once every
 * item of the split has turned out bad). */
E2E_API e2e_status_t e2e_dataset_next(e2e_dataset_t* dataset, uint8_t* images, size_t images_bytes,
                                      float* measurements, size_t measurements_count, int32_t* hlc,
                                      size_t hlc_count, float* targets, size_t targets_count,
                                      int32_t* count, int32_t* epoch);

#ifdef __cplusplus
}
#endif

#endif

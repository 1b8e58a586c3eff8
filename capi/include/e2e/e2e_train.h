/* Training and offline test loss (docs/TRAIN.md).
 *
 * e2e_train_run trains a model on a prepared training set (e2e_prepare_run) into a run folder
 * RUN/: history.csv (per-epoch training and validation loss, total and per output),
 * epochs/epoch_NNN.e2e (a checkpoint per epoch), best.e2e (the lowest validation loss), last.e2e
 * and train.json (the commit point). An interrupted run resumed with resume = 1 ends with the
 * same bytes as an uninterrupted one (for the same thread count).
 *
 * e2e_test_loss_run computes a checkpoint's mean squared error over a set's split (the paper's
 * Table 2): samples for a model of sequence 1, sequences for a longer one. */
#ifndef E2E_E2E_TRAIN_H
#define E2E_E2E_TRAIN_H

#include "e2e/e2e_base.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Outputs a result can describe; the built-in models have 3 (steer, throttle, brake). */
#define E2E_MAX_OUTPUTS 16
/* Bytes of an output name, NUL included. */
#define E2E_OUTPUT_NAME_SIZE 32

typedef struct e2e_train_params {
  uint32_t struct_size;
  const char* set_dir;      /* the training set folder (required) */
  const char* model;        /* "cnn" (default), "cnn_lstm" or a model spec text */
  const char* out;          /* the run folder (required) */
  int32_t epochs;           /* default 100 (the paper's) */
  int32_t batch_size;       /* default 32 (the paper's) */
  uint64_t seed;            /* weights, dropout and every epoch's shuffle; default 0 */
  int32_t threads;          /* the model's kernels; 0 (default): all cores */
  int32_t reader_threads;   /* image decoders; 0 (default): all cores */
  int32_t resume;           /* default 0; 1: continue RUN after its last completed epoch */
  int32_t patience;         /* early stopping after this many epochs without a better
                               validation loss; 0 (default): off */
  double learning_rate;     /* Adam; default 1e-3 */
  double clip_norm;         /* global L2 gradient clipping; 0 (default): off */
  int64_t max_batches;      /* per epoch and split, for quick runs; 0 (default): all */
  e2e_progress_fn progress; /* optional; stage "train" per batch (done/total in training
                               and validation batches of the run), "train_epoch" per committed epoch
                               (done/total in epochs, the message its summary) */
  void* progress_user;
  /* Appended in ABI 1.x (older callers' shorter structs get the default): */
  const char* init_from; /* NULL (default): none; a checkpoint whose convolutional layers a new
                            run starts from (the CNN-LSTM's extractor from a trained CNN) */
  int32_t shared_frames; /* default 1: a sequence model trains (and validates) on runs of
                            neighbouring windows, each distinct frame through the convolutions
                            once; 0: every window on its own (before ABI 1.x's default) */
  int32_t pixel_cache;   /* default 0; 1: decode the set's images once into SET/pixels.cache and
                            read them from there (the same batches; docs/TRAIN.md) */
  int32_t init_all;      /* default 0; 1: with init_from, every parameter of the same name and
                            shape starts from the checkpoint (a fine-tune: DAgger's rounds) */
  int32_t freeze_features; /* default 0; 1: the feature extractor (the layers before the first
                              concat, dense or lstm) keeps its starting weights (init_from's)
                              and only the head trains */
  int32_t exact_validation; /* default 0: with shared_frames, the augmented windows of a run of
                               neighbours validate with the run's first window's augmentation and
                               share their frames (about a third of a validation pass less); 1: each
                               with its own (the plain pass's loss). A run begun before this field
                               keeps the exact validation it began with (docs/TRAIN.md) */
} e2e_train_params_t;

typedef struct e2e_train_result {
  uint32_t struct_size;
  int32_t epochs_completed; /* committed in RUN, by this call and earlier ones */
  int32_t epochs_run;       /* by this call (0: a finished run was resumed) */
  int32_t best_epoch;       /* from 1 */
  int32_t stopped_early;
  int32_t finished;
  int32_t resumed; /* RUN held a run that this call continued (or found finished) */
  double best_val_loss;
  int64_t train_items; /* samples (or sequences) in the train split */
  int64_t val_items;
  double items_per_s; /* training items of this call per second, reading included */
  double elapsed_s;   /* of this call */
  /* Appended in ABI 1.x: where this call's time went (s): waiting for batches, the model's
   * forward (with the loss), backward and optimiser, and validation. */
  double data_s, forward_s, backward_s, optimizer_s, validation_s;
} e2e_train_result_t;

E2E_API e2e_status_t e2e_train_default_params(e2e_train_params_t* params);
E2E_API e2e_status_t e2e_train_default_params_sized(e2e_train_params_t* params, size_t size);
#define e2e_train_default_params(params) e2e_train_default_params_sized((params), sizeof(*(params)))
/* Trains (or resumes); blocking. Bad settings, a model that does not fit the set (image size,
 * inputs, sequence length), a RUN that already holds a run when resume is 0, or one made with
 * other settings (the message names the first difference): E2E_ERR_INVALID_ARG. A cancel from
 * the callback: E2E_ERR_BAD_STATE "cancelled" (RUN keeps its last completed epoch). */
E2E_API e2e_status_t e2e_train_run(const e2e_train_params_t* params, e2e_train_result_t* out);

typedef struct e2e_test_loss_params {
  uint32_t struct_size;
  const char* split;        /* "all" (default), "train" or "val" */
  int32_t batch_size;       /* default 64 */
  int32_t threads;          /* the model's kernels; 0 (default): all cores */
  int32_t reader_threads;   /* image decoders; 0 (default): all cores */
  e2e_progress_fn progress; /* optional; stage "test_loss", done/total in batches */
  void* progress_user;
} e2e_test_loss_params_t;

typedef struct e2e_test_loss_result {
  uint32_t struct_size;
  double loss;     /* the mean over outputs of each output's mean squared error */
  int32_t outputs; /* entries of per_output and output_names used */
  double per_output[E2E_MAX_OUTPUTS];
  char output_names[E2E_MAX_OUTPUTS][E2E_OUTPUT_NAME_SIZE]; /* from the model spec */
  int64_t items;                                            /* samples or sequences evaluated */
} e2e_test_loss_result_t;

E2E_API e2e_status_t e2e_test_loss_default_params(e2e_test_loss_params_t* params);
E2E_API e2e_status_t e2e_test_loss_default_params_sized(e2e_test_loss_params_t* params, size_t size);
#define e2e_test_loss_default_params(params) e2e_test_loss_default_params_sized((params), sizeof(*(params)))
/* A missing checkpoint or set: E2E_ERR_IO; a corrupt one: E2E_ERR_FORMAT; a bad split, an
 * empty split or a model that does not fit the set: E2E_ERR_INVALID_ARG. params may be NULL. */
E2E_API e2e_status_t e2e_test_loss_run(const char* checkpoint_path, const char* set_dir,
                                       const e2e_test_loss_params_t* params,
                                       e2e_test_loss_result_t* out);

#ifdef __cplusplus
}
#endif

#endif

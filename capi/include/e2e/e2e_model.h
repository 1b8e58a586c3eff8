/* Neural network models: the paper's CNN and CNN-LSTM, or any model written in the spec
 * language (docs/NN.md), trained with Adam on a mean squared error and predicting one vector per
 * sample (steer, throttle, brake for the built-in models).
 *
 * Buffers, for a batch of `samples` samples of a model with S time steps (1 for the CNN):
 *   images    samples x S x H x W x C bytes (uint8, channels last, e.g. 180 x 300 x 3)
 *   features  samples x S x F floats: the spec's vector inputs of each step, concatenated in
 *             declaration order (built-in models: speed / 100, speed limit / 100, red light,
 *             then the HLC one-hot follow, left, right, straight: F = 7)
 *   targets   samples x O floats (O outputs), as the predictions
 * e2e_model_input_sizes() gives the exact counts; a count that differs is E2E_ERR_INVALID_ARG,
 * and so is a NaN or infinite feature or target (the message names the sample and element).
 *
 * A model is used by one thread at a time; its kernels run on `threads` threads of their own. */
#ifndef E2E_E2E_MODEL_H
#define E2E_E2E_MODEL_H

#include "e2e/e2e_base.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct e2e_model e2e_model_t;

typedef struct e2e_model_params {
  uint32_t struct_size;
  uint32_t threads;     /* kernel threads; 0 (default): every core */
  uint64_t seed;        /* weight initialisation and dropout masks; default 1 */
  double learning_rate; /* Adam with Keras's defaults: 1e-3 */
  double beta1;         /* 0.9 */
  double beta2;         /* 0.999 */
  double epsilon;       /* 1e-7, added to sqrt(v) before bias correction, as Keras does */
  double clip_norm;     /* clip gradients to this global L2 norm; 0 (default): no clipping */
} e2e_model_params_t;

/* The instruction set the float kernels run on in this process: "avx512", "avx2" or "portable"
 * (the best the CPU has, or E2E_NN_ISA). Benchmarks name it beside their figures. */
E2E_API const char* e2e_model_isa_name(void);
/* ABI 1 name (an alias for the whole of ABI 2). */
E2E_API E2E_DEPRECATED(e2e_model_isa_name) const char* e2e_nn_isa_name(void);

E2E_API e2e_status_t e2e_model_default_params(e2e_model_params_t* params);
E2E_API e2e_status_t e2e_model_default_params_sized(e2e_model_params_t* params, size_t size);
#define e2e_model_default_params(params) e2e_model_default_params_sized((params), sizeof(*(params)))

/* spec: "cnn", "cnn_lstm" or the text of a model spec. A spec error is E2E_ERR_FORMAT naming
 * the line. params may be NULL for the defaults. */
E2E_API e2e_status_t e2e_model_create(const char* spec, const e2e_model_params_t* params,
                                      e2e_model_t** out);
/* A model from a checkpoint written by e2e_model_save: spec, weights, Adam state and seed (the
 * params' seed is not used). A file that is not a checkpoint, of another version, truncated,
 * corrupt or whose tensors do not fit its spec is E2E_ERR_FORMAT saying which; a missing file
 * is E2E_ERR_IO. */
E2E_API e2e_status_t e2e_model_load(const char* path, const e2e_model_params_t* params,
                                    e2e_model_t** out);
E2E_API e2e_status_t e2e_model_destroy(e2e_model_t* model);

/* Writes a checkpoint atomically (a reader sees the old file or the whole new one). */
E2E_API e2e_status_t e2e_model_save(const e2e_model_t* model, const char* path);
/* Restores weights and Adam state from a checkpoint of the same spec (E2E_ERR_FORMAT,
 * "mismatched", otherwise; the model is then unchanged). */
E2E_API e2e_status_t e2e_model_load_weights(e2e_model_t* model, const char* path);

/* Weights as a NumPy .npz archive in PyTorch's names and layouts (docs/NN.md). */
E2E_API e2e_status_t e2e_model_export_npz(const e2e_model_t* model, const char* path);
/* Every weight must be present with its exact shape (float32 or float64, stored entries as
 * numpy.savez writes them); Adam's state is reset. On error the model is unchanged. */
E2E_API e2e_status_t e2e_model_import_npz(e2e_model_t* model, const char* path);

typedef struct e2e_model_info {
  uint32_t struct_size;
  uint32_t sequence_length; /* S */
  uint32_t image_height;
  uint32_t image_width;
  uint32_t image_channels;
  uint32_t features_per_step; /* F */
  uint32_t outputs;           /* O */
  uint32_t threads;           /* resolved: never 0 */
  uint64_t parameter_count;
  uint64_t optimizer_steps;
} e2e_model_info_t;

/* out->struct_size must be set by the caller (sizeof(e2e_model_info_t)). */
E2E_API e2e_status_t e2e_model_get_info(const e2e_model_t* model, e2e_model_info_t* out);
/* The model's spec in canonical form (size query: buf NULL). */
E2E_API e2e_status_t e2e_model_spec(const e2e_model_t* model, char* buf, size_t cap,
                                    size_t* needed);
/* The element counts of each buffer for `samples` samples; any pointer may be NULL. */
E2E_API e2e_status_t e2e_model_input_sizes(const e2e_model_t* model, size_t samples,
                                           size_t* image_bytes, size_t* feature_count,
                                           size_t* output_count);

/* Predictions for a batch into out (samples x O floats). out NULL: only *out_needed is set. */
E2E_API e2e_status_t e2e_model_predict(e2e_model_t* model, size_t samples, const uint8_t* images,
                                       size_t image_bytes, const float* features,
                                       size_t feature_count, float* out, size_t out_count,
                                       size_t* out_needed);
/* One Adam step on the batch's mean squared error; *loss (may be NULL) gets the loss before the
 * step. A batch size seen before allocates nothing. */
E2E_API e2e_status_t e2e_model_train_step(e2e_model_t* model, size_t samples, const uint8_t* images,
                                          size_t image_bytes, const float* features,
                                          size_t feature_count, const float* targets,
                                          size_t target_count, float* loss);
/* The same step for a sequence model on shared frames: `frames` distinct frames (images
 * frames x H x W x C bytes, features frames x per-step floats) and frame_of (samples x sequence
 * int32 indices < frames): each frame goes through the per-step layers once and the gradients of
 * the steps that share it add up there; equal to train_step on the batch with every step's frame
 * copied out. */
E2E_API e2e_status_t e2e_model_train_step_shared(e2e_model_t* model, size_t samples, size_t frames,
                                                 const uint8_t* images, size_t image_bytes,
                                                 const float* features, size_t feature_count,
                                                 const int32_t* frame_of, size_t frame_of_count,
                                                 const float* targets, size_t target_count,
                                                 float* loss);
/* The loss without training (dropout off). */
E2E_API e2e_status_t e2e_model_evaluate_loss(e2e_model_t* model, size_t samples,
                                             const uint8_t* images, size_t image_bytes,
                                             const float* features, size_t feature_count,
                                             const float* targets, size_t target_count,
                                             float* loss);
/* One weight per output in the loss (default all 1): sum_o w_o (y_o - t_o)^2 / (samples x O). */
E2E_API e2e_status_t e2e_model_set_loss_weights(e2e_model_t* model, const float* weights,
                                                size_t count);

/* Per-layer profile of the passes that follow (docs/NN.md, `./e2e bench train --profile`): on
 * non-zero clears it and starts gathering each layer's wall time and FLOPs in every predict,
 * train and loss pass; 0 stops gathering and keeps what was gathered. */
E2E_API e2e_status_t e2e_model_set_profiling(e2e_model_t* model, int on);

typedef struct e2e_layer_profile {
  uint32_t struct_size;
  char name[32];         /* the layer's name ("conv1", "dense2", ...), cut to 31 bytes */
  double forward_s;      /* wall time of its forward passes */
  double backward_s;     /* and of its backward passes */
  double forward_flops;  /* floating-point operations of its GEMMs (2 per multiply-add) */
  double backward_flops; /* weight gradient, and input gradient where one is needed */
} e2e_layer_profile_t;

/* The profile, one entry per layer in order, summed over the profiled passes. Entries are
 * elem_size bytes apart (sizeof(e2e_layer_profile_t) as the caller was built: an older, shorter
 * struct gets only its own fields); each entry's struct_size is set to elem_size. *count (may be
 * NULL) gets the number of layers. out NULL: only the count (a size query); cap below the count:
 * E2E_ERR_BUFFER_TOO_SMALL and nothing written. */
E2E_API e2e_status_t e2e_model_layer_profile(const e2e_model_t* model, e2e_layer_profile_t* out,
                                             size_t cap, size_t elem_size, size_t* count);

#ifdef __cplusplus
}
#endif

#endif

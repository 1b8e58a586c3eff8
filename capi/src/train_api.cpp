// e2e_train_*, e2e_test_loss_*: the training loop and the offline test loss over the C ABI.
#include <cstring>
#include <string>

#include "capi/src/api_guard.hpp"
#include "core/train/result_json.hpp"
#include "core/train/test_loss.hpp"
#include "core/train/trainer.hpp"
#include "e2e/e2e.h"

using e2e::ErrorCode;
using e2e::fail;
using e2e::capi::api_call;
using e2e::capi::require_arg;
using e2e::capi::require_params;
using e2e::capi::write_sized;

namespace {

e2e_train_params_t default_train_params() {
  const e2e::train::TrainConfig c;
  e2e_train_params_t p{};
  p.struct_size = sizeof(p);
  p.model = "cnn";
  p.epochs = c.epochs;
  p.batch_size = c.batch_size;
  p.seed = c.seed;
  p.threads = c.threads;
  p.reader_threads = c.reader_threads;
  p.resume = c.resume;
  p.patience = c.patience;
  p.learning_rate = c.learning_rate;
  p.clip_norm = c.clip_norm;
  p.max_batches = c.max_batches;
  p.shared_frames = c.shared_frames;
  p.pixel_cache = c.pixel_cache;
  p.init_all = c.init_all;
  p.freeze_features = c.freeze_features;
  p.exact_validation = c.exact_validation;
  return p;
}

e2e_test_loss_params_t default_test_loss_params() {
  const e2e::train::TestLossOptions o;
  e2e_test_loss_params_t p{};
  p.struct_size = sizeof(p);
  p.split = "all";
  p.batch_size = o.batch_size;
  p.threads = o.threads;
  p.reader_threads = o.reader_threads;
  return p;
}

}  // namespace

extern "C" {

E2E_DEFINE_DEFAULT_PARAMS(e2e_train_default_params, e2e_train_params_t, default_train_params())

E2E_API e2e_status_t e2e_train_run(const e2e_train_params_t* params, e2e_train_result_t* out) {
  return api_call("e2e_train_run", [&] {
    e2e::capi::clear_last_result();
    require_params(params, "params");
    require_params(out, "out");
    e2e_train_params_t p = default_train_params();
    std::memcpy(&p, params, params->struct_size);
    require_arg(p.set_dir, "params.set_dir");
    require_arg(p.out, "params.out");
    require_arg(p.model, "params.model");
    e2e::train::TrainConfig c;
    c.set_dir = p.set_dir;
    c.model = p.model;
    c.out_dir = p.out;
    c.epochs = p.epochs;
    c.batch_size = p.batch_size;
    c.seed = p.seed;
    c.threads = p.threads;
    c.reader_threads = p.reader_threads;
    c.resume = p.resume != 0;
    c.patience = p.patience;
    c.learning_rate = p.learning_rate;
    c.clip_norm = p.clip_norm;
    c.max_batches = p.max_batches;
    if (p.init_from) c.init_from = p.init_from;
    c.shared_frames = p.shared_frames != 0;
    c.pixel_cache = p.pixel_cache != 0;
    c.init_all = p.init_all != 0;
    c.freeze_features = p.freeze_features != 0;
    c.exact_validation = p.exact_validation != 0;
    const e2e::train::TrainResult r =
        e2e::train::train_model(c, e2e::capi::progress_bridge(p.progress, p.progress_user));
    e2e_train_result_t v{};
    // The caller's size stays: an older caller that reuses the struct must not be told
    // (and later written) the library's larger one.
    v.struct_size = out->struct_size;
    v.epochs_completed = r.epochs_completed;
    v.epochs_run = r.epochs_run;
    v.best_epoch = r.best_epoch;
    v.stopped_early = r.stopped_early;
    v.finished = r.finished;
    v.resumed = r.resumed;
    v.best_val_loss = r.best_val_loss;
    v.train_items = r.train_items;
    v.val_items = r.val_items;
    v.items_per_s = r.items_per_s;
    v.elapsed_s = r.elapsed_s;
    v.data_s = r.data_s;
    v.forward_s = r.forward_s;
    v.backward_s = r.backward_s;
    v.optimizer_s = r.optimizer_s;
    v.validation_s = r.validation_s;
    write_sized(v, out);
    e2e::capi::keep_job_result(e2e::train::train_result_json(r));
  });
}

E2E_DEFINE_DEFAULT_PARAMS(e2e_test_loss_default_params, e2e_test_loss_params_t,
                          default_test_loss_params())

E2E_API e2e_status_t e2e_test_loss_run(const char* checkpoint_path, const char* set_dir,
                                       const e2e_test_loss_params_t* params,
                                       e2e_test_loss_result_t* out) {
  return api_call("e2e_test_loss_run", [&] {
    e2e::capi::clear_last_result();
    require_arg(checkpoint_path, "checkpoint_path");
    require_arg(set_dir, "set_dir");
    require_params(out, "out");
    e2e_test_loss_params_t p = default_test_loss_params();
    if (params != nullptr) {
      require_params(params, "params");
      std::memcpy(&p, params, params->struct_size);
    }
    e2e::train::TestLossOptions o;
    o.split = p.split != nullptr ? p.split : "all";
    o.batch_size = p.batch_size;
    o.threads = p.threads;
    o.reader_threads = p.reader_threads;
    const e2e::train::TestLossResult r = e2e::train::test_loss(
        checkpoint_path, set_dir, o, e2e::capi::progress_bridge(p.progress, p.progress_user));
    if (r.per_output.size() > E2E_MAX_OUTPUTS)
      fail(ErrorCode::kInvalidArg, "the model has " + std::to_string(r.per_output.size()) +
                                       " outputs, a result holds " +
                                       std::to_string(E2E_MAX_OUTPUTS));
    e2e_test_loss_result_t v{};
    // The caller's size stays: an older caller that reuses the struct must not be told
    // (and later written) the library's larger one.
    v.struct_size = out->struct_size;
    v.loss = r.loss;
    v.outputs = static_cast<int32_t>(r.per_output.size());
    for (std::size_t i = 0; i < r.per_output.size(); ++i) {
      v.per_output[i] = r.per_output[i];
      if (r.outputs[i].size() >= E2E_OUTPUT_NAME_SIZE)
        fail(ErrorCode::kInvalidArg, "output name '" + r.outputs[i] + "' is longer than " +
                                         std::to_string(E2E_OUTPUT_NAME_SIZE - 1) + " bytes");
      std::memcpy(v.output_names[i], r.outputs[i].data(), r.outputs[i].size());
    }
    v.items = r.items;
    write_sized(v, out);
    e2e::capi::keep_job_result(e2e::train::test_loss_result_json(r));
  });
}

}  // extern "C"

// Checkpoints and .npz weights.
#include "capi/src/model_handle.hpp"
#include "core/nn/io/checkpoint.hpp"
#include "core/nn/io/npz_weights.hpp"
#include "e2e/e2e.h"

using e2e::capi::api_call;
using e2e::capi::model_of;
using e2e::capi::require_arg;

extern "C" {

E2E_API e2e_status_t e2e_model_save(const e2e_model_t* model, const char* path) {
  return api_call("e2e_model_save", [&] {
    const e2e::nn::Model& m = model_of(model);
    require_arg(path, "path");
    e2e::nn::save_checkpoint(m, path);
  });
}

E2E_API e2e_status_t e2e_model_load_weights(e2e_model_t* model, const char* path) {
  return api_call("e2e_model_load_weights", [&] {
    e2e::nn::Model& m = model_of(model);
    require_arg(path, "path");
    e2e::nn::load_checkpoint_into(m, path);
  });
}

E2E_API e2e_status_t e2e_model_export_npz(const e2e_model_t* model, const char* path) {
  return api_call("e2e_model_export_npz", [&] {
    const e2e::nn::Model& m = model_of(model);
    require_arg(path, "path");
    e2e::nn::export_npz(m, path);
  });
}

E2E_API e2e_status_t e2e_model_import_npz(e2e_model_t* model, const char* path) {
  return api_call("e2e_model_import_npz", [&] {
    e2e::nn::Model& m = model_of(model);
    require_arg(path, "path");
    e2e::nn::import_npz(m, path);
  });
}

}  // extern "C"

#pragma once
// The object behind e2e_model_t, and the checks shared by the model functions.
#include <memory>

#include "capi/src/api_guard.hpp"
#include "capi/src/handle_registry.hpp"
#include "core/nn/model/model.hpp"
#include "e2e/e2e_model.h"

struct e2e_model {
  std::unique_ptr<e2e::nn::Model> model;
};

namespace e2e::capi {

// The model of a handle argument (E2E_ERR_INVALID_ARG for NULL, and in check builds for a
// handle that is not live).
inline nn::Model& model_of(e2e_model_t* handle) {
  require_handle(handle, "model");
  return *handle->model;
}
inline const nn::Model& model_of(const e2e_model_t* handle) {
  require_handle(handle, "model");
  return *handle->model;
}

// Core options from a params struct (NULL: the defaults), checking each field.
nn::ModelOptions model_options(const e2e_model_params_t* params);

// A batch view over caller buffers, with the size_t counts checked against int limits.
nn::BatchView batch_view(size_t samples, const uint8_t* images, size_t image_bytes,
                         const float* features, size_t feature_count);

}  // namespace e2e::capi

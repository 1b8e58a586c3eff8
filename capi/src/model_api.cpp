// Creating, loading, describing and destroying models.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "capi/src/model_handle.hpp"
#include "core/nn/io/checkpoint.hpp"
#include "core/nn/kernels/cpu_isa.hpp"
#include "e2e/e2e.h"

namespace e2e::capi {
namespace {

e2e_model_params_t defaults() {
  e2e_model_params_t p{};
  p.struct_size = sizeof(p);
  p.threads = 0;
  p.seed = 1;
  const nn::AdamConfig adam;
  p.learning_rate = adam.learning_rate;
  p.beta1 = adam.beta1;
  p.beta2 = adam.beta2;
  p.epsilon = adam.epsilon;
  p.clip_norm = 0;
  return p;
}

void require_in(double v, double lo, double hi, bool hi_open, const char* name) {
  const bool ok = std::isfinite(v) && v >= lo && (hi_open ? v < hi : v <= hi);
  if (!ok)
    fail(ErrorCode::kInvalidArg, std::string("params.") + name + " = " + std::to_string(v) +
                                     " is outside [" + std::to_string(lo) + ", " +
                                     std::to_string(hi) + (hi_open ? ")" : "]"));
}

}  // namespace

nn::ModelOptions model_options(const e2e_model_params_t* params) {
  const e2e_model_params_t p = e2e::capi::read_optional_params(params, defaults(), "params");
  if (p.threads > 256) fail(ErrorCode::kInvalidArg, "params.threads must be at most 256");
  require_in(p.learning_rate, 0, 10, false, "learning_rate");
  require_in(p.beta1, 0, 1, true, "beta1");
  require_in(p.beta2, 0, 1, true, "beta2");
  require_in(p.epsilon, 0, 1, false, "epsilon");
  require_in(p.clip_norm, 0, std::numeric_limits<double>::max(), false, "clip_norm");
  nn::ModelOptions o;
  o.threads = static_cast<int>(p.threads);
  o.seed = p.seed;
  o.adam = nn::AdamConfig{p.learning_rate, p.beta1, p.beta2, p.epsilon};
  o.clip_norm = p.clip_norm;
  return o;
}

nn::BatchView batch_view(size_t samples, const uint8_t* images, size_t image_bytes,
                         const float* features, size_t feature_count) {
  if (samples > static_cast<size_t>(std::numeric_limits<int>::max() / 1024))
    fail(ErrorCode::kInvalidArg, "samples = " + std::to_string(samples) + " is too large");
  return nn::BatchView{static_cast<int>(samples), images, image_bytes, features, feature_count};
}

}  // namespace e2e::capi

using e2e::capi::api_call;
using e2e::capi::model_of;
using e2e::capi::require_arg;

extern "C" {

E2E_DEFINE_DEFAULT_PARAMS(e2e_model_default_params, e2e_model_params_t, e2e::capi::defaults())

E2E_API e2e_status_t e2e_model_create(const char* spec, const e2e_model_params_t* params,
                                      e2e_model_t** out) {
  return api_call("e2e_model_create", [&] {
    require_arg(spec, "spec");
    require_arg(out, "out");
    *out = nullptr;
    const e2e::nn::ModelOptions options = e2e::capi::model_options(params);
    auto handle = std::make_unique<e2e_model>();
    handle->model = std::make_unique<e2e::nn::Model>(e2e::nn::resolve_model_spec(spec), options);
    *out = e2e::capi::adopt_handle(std::move(handle));
  });
}

E2E_API e2e_status_t e2e_model_load(const char* path, const e2e_model_params_t* params,
                                    e2e_model_t** out) {
  return api_call("e2e_model_load", [&] {
    require_arg(path, "path");
    require_arg(out, "out");
    *out = nullptr;
    const e2e::nn::ModelOptions options = e2e::capi::model_options(params);
    auto handle = std::make_unique<e2e_model>();
    handle->model = e2e::nn::load_checkpoint(path, options);
    *out = e2e::capi::adopt_handle(std::move(handle));
  });
}

E2E_API e2e_status_t e2e_model_destroy(e2e_model_t* model) {
  return api_call("e2e_model_destroy", [&] { e2e::capi::destroy_handle(model, "model"); });
}

E2E_API const char* e2e_nn_isa_name(void) {  // the ABI 1 name
  return e2e_model_isa_name();
}

E2E_API const char* e2e_model_isa_name(void) {
  try {
    return e2e::nn::isa_name(e2e::nn::active_isa()).data();
  } catch (...) {
    return "unknown";
  }
}

E2E_API e2e_status_t e2e_model_get_info(const e2e_model_t* model, e2e_model_info_t* out) {
  return api_call("e2e_model_get_info", [&] {
    const e2e::nn::Model& m = model_of(model);
    e2e::capi::require_params(out, "out");
    e2e_model_info_t info{};
    info.struct_size = out->struct_size;
    const e2e::nn::ModelSpec& s = m.spec();
    info.sequence_length = static_cast<uint32_t>(s.sequence);
    info.image_height = static_cast<uint32_t>(s.image_h);
    info.image_width = static_cast<uint32_t>(s.image_w);
    info.image_channels = static_cast<uint32_t>(s.image_c);
    info.features_per_step = static_cast<uint32_t>(s.features_per_step());
    info.outputs = static_cast<uint32_t>(m.outputs());
    info.threads = static_cast<uint32_t>(m.threads());
    for (const auto& p : m.parameters().infos()) info.parameter_count += p.size;
    info.optimizer_steps = m.optimizer().steps();
    std::memcpy(static_cast<void*>(out), &info, out->struct_size);
  });
}

E2E_API e2e_status_t e2e_model_spec(const e2e_model_t* model, char* buf, size_t cap,
                                    size_t* needed) {
  return api_call("e2e_model_spec", [&] {
    e2e::capi::copy_string_out(e2e::nn::format_model_spec(model_of(model).spec()), buf, cap,
                               needed);
  });
}

E2E_API e2e_status_t e2e_model_input_sizes(const e2e_model_t* model, size_t samples,
                                           size_t* image_bytes, size_t* feature_count,
                                           size_t* output_count) {
  return api_call("e2e_model_input_sizes", [&] {
    const e2e::nn::Model& m = model_of(model);
    // A count whose product does not fit size_t would wrap to a small, wrong buffer size.
    const auto times = [&](std::size_t per, const char* what) {
      if (per != 0 && samples > std::numeric_limits<std::size_t>::max() / per)
        e2e::fail(e2e::ErrorCode::kInvalidArg, "samples = " + std::to_string(samples) + ": the " +
                                                   what + " count overflows size_t");
      return samples * per;
    };
    const std::size_t images = times(m.image_bytes_per_sample(), "image byte");
    const std::size_t features = times(m.features_per_sample(), "feature");
    const std::size_t outputs = times(static_cast<std::size_t>(m.outputs()), "output");
    if (image_bytes) *image_bytes = images;
    if (feature_count) *feature_count = features;
    if (output_count) *output_count = outputs;
  });
}

}  // extern "C"

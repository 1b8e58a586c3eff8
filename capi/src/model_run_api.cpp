// Predicting, training and evaluating on caller buffers.
#include <cstring>
#include <string>

#include "capi/src/model_handle.hpp"
#include "e2e/e2e.h"

using e2e::capi::api_call;
using e2e::capi::batch_view;
using e2e::capi::model_of;
using e2e::capi::require_arg;

extern "C" {

E2E_API e2e_status_t e2e_model_predict(e2e_model_t* model, size_t samples, const uint8_t* images,
                                       size_t image_bytes, const float* features,
                                       size_t feature_count, float* out, size_t out_count,
                                       size_t* out_needed) {
  return api_call("e2e_model_predict", [&] {
    e2e::nn::Model& m = model_of(model);
    const size_t need = samples * static_cast<size_t>(m.outputs());
    if (out_needed) *out_needed = need;
    if (out == nullptr) {
      if (out_needed == nullptr)
        e2e::fail(e2e::ErrorCode::kInvalidArg, "both out and out_needed are NULL");
      return;
    }
    m.predict(batch_view(samples, images, image_bytes, features, feature_count), out, out_count);
  });
}

E2E_API e2e_status_t e2e_model_train_step(e2e_model_t* model, size_t samples, const uint8_t* images,
                                          size_t image_bytes, const float* features,
                                          size_t feature_count, const float* targets,
                                          size_t target_count, float* loss) {
  return api_call("e2e_model_train_step", [&] {
    e2e::nn::Model& m = model_of(model);
    const double l = m.train_step(batch_view(samples, images, image_bytes, features, feature_count),
                                  targets, target_count);
    if (loss) *loss = static_cast<float>(l);
  });
}

E2E_API e2e_status_t e2e_model_train_step_shared(e2e_model_t* model, size_t samples, size_t frames,
                                                 const uint8_t* images, size_t image_bytes,
                                                 const float* features, size_t feature_count,
                                                 const int32_t* frame_of, size_t frame_of_count,
                                                 const float* targets, size_t target_count,
                                                 float* loss) {
  return api_call("e2e_model_train_step_shared", [&] {
    e2e::nn::Model& m = model_of(model);
    e2e::require(samples <= 65536 && frames <= 1u << 20,
                 "e2e_model_train_step_shared: samples or frames too large");
    e2e::nn::SharedBatchView v;
    v.samples = static_cast<int>(samples);
    v.frames = static_cast<int>(frames);
    v.images = images;
    v.image_bytes = image_bytes;
    v.features = features;
    v.feature_count = feature_count;
    v.frame_of = frame_of;
    v.frame_of_count = frame_of_count;
    const double l = m.train_step(v, targets, target_count);
    if (loss) *loss = static_cast<float>(l);
  });
}

E2E_API e2e_status_t e2e_model_evaluate_loss(e2e_model_t* model, size_t samples,
                                             const uint8_t* images, size_t image_bytes,
                                             const float* features, size_t feature_count,
                                             const float* targets, size_t target_count,
                                             float* loss) {
  return api_call("e2e_model_evaluate_loss", [&] {
    e2e::nn::Model& m = model_of(model);
    require_arg(loss, "loss");
    *loss = static_cast<float>(m.evaluate_loss(
        batch_view(samples, images, image_bytes, features, feature_count), targets, target_count));
  });
}

E2E_API e2e_status_t e2e_model_set_loss_weights(e2e_model_t* model, const float* weights,
                                                size_t count) {
  return api_call("e2e_model_set_loss_weights", [&] {
    e2e::nn::Model& m = model_of(model);
    require_arg(weights, "weights");
    m.set_loss_weights(weights, count);
  });
}

E2E_API e2e_status_t e2e_model_set_profiling(e2e_model_t* model, int on) {
  return api_call("e2e_model_set_profiling", [&] { model_of(model).set_profiling(on != 0); });
}

E2E_API e2e_status_t e2e_model_layer_profile(const e2e_model_t* model, e2e_layer_profile_t* out,
                                             size_t cap, size_t elem_size, size_t* count) {
  return api_call("e2e_model_layer_profile", [&] {
    const e2e::nn::Model& m = model_of(model);
    const auto& layers = m.layers();
    if (count != nullptr) *count = layers.size();
    if (out == nullptr) return;
    if (elem_size > sizeof(e2e_layer_profile_t))
      e2e::fail(e2e::ErrorCode::kAbiMismatch, "elem_size " + std::to_string(elem_size) +
                                                  " is larger than this library's " +
                                                  std::to_string(sizeof(e2e_layer_profile_t)));
    if (elem_size < sizeof(uint32_t))
      e2e::fail(e2e::ErrorCode::kInvalidArg,
                "elem_size " + std::to_string(elem_size) + " cannot hold struct_size");
    if (cap < layers.size())
      e2e::fail(e2e::ErrorCode::kBufferTooSmall, "the profile has " +
                                                     std::to_string(layers.size()) +
                                                     " layers, out holds " + std::to_string(cap));
    const auto& profile = m.layer_profile();
    auto* bytes = reinterpret_cast<unsigned char*>(out);
    for (std::size_t i = 0; i < layers.size(); ++i) {
      e2e_layer_profile_t e{};
      e.struct_size = static_cast<uint32_t>(elem_size);
      std::strncpy(e.name, layers[i]->name().c_str(), sizeof(e.name) - 1);
      if (i < profile.size()) {
        e.forward_s = profile[i].forward_s;
        e.backward_s = profile[i].backward_s;
        e.forward_flops = profile[i].forward_flops;
        e.backward_flops = profile[i].backward_flops;
      }
      std::memcpy(bytes + i * elem_size, &e, elem_size);
    }
  });
}

}  // extern "C"

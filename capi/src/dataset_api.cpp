// e2e_dataset_*: the training-set batch reader over the C ABI.
#include <algorithm>
#include <cstring>
#include <memory>
#include <string>

#include "capi/src/api_guard.hpp"
#include "capi/src/handle_registry.hpp"
#include "core/data/batch_reader.hpp"
#include "e2e/e2e.h"

using e2e::ErrorCode;
using e2e::fail;
using e2e::capi::api_call;
using e2e::capi::require_arg;
using e2e::capi::require_handle;
using e2e::capi::require_params;

struct e2e_dataset {
  std::shared_ptr<const e2e::data::TrainingSet> set;
  std::unique_ptr<e2e::data::BatchReader> reader;
  e2e::data::Batch batch;
};

namespace {

e2e_dataset_params_t default_dataset_params() {
  const e2e::data::BatchReaderOptions o;
  e2e_dataset_params_t p{};
  p.struct_size = sizeof(p);
  p.split = "train";
  p.sequences = o.sequences;
  p.batch_size = o.batch_size;
  p.shuffle = o.shuffle;
  p.seed = o.seed;
  p.threads = o.threads;
  p.prefetch = o.prefetch;
  p.skip_bad = o.skip_bad;
  return p;
}

void require_room(std::size_t have, std::size_t need, const char* what) {
  if (have < need)
    fail(ErrorCode::kBufferTooSmall, std::string(what) + " holds " + std::to_string(have) +
                                         ", a batch needs " + std::to_string(need));
}

}  // namespace

extern "C" {

E2E_DEFINE_DEFAULT_PARAMS(e2e_dataset_default_params, e2e_dataset_params_t,
                          default_dataset_params())

E2E_API e2e_status_t e2e_dataset_open(const char* set_dir, const e2e_dataset_params_t* params,
                                      e2e_dataset_t** out) {  // the ABI 1 name
  return e2e_dataset_create(set_dir, params, out);
}

E2E_API e2e_status_t e2e_dataset_create(const char* set_dir, const e2e_dataset_params_t* params,
                                        e2e_dataset_t** out) {
  return api_call("e2e_dataset_create", [&] {
    require_arg(set_dir, "set_dir");
    require_arg(out, "out");
    *out = nullptr;
    const e2e_dataset_params_t p =
        e2e::capi::read_optional_params(params, default_dataset_params(), "params");
    const std::string split = p.split != nullptr ? p.split : "train";
    e2e::require(split == "train" || split == "val",
                 "params.split must be \"train\" or \"val\", got \"" + split + "\"");
    e2e::data::BatchReaderOptions o;
    o.train = split == "train";
    o.sequences = p.sequences != 0;
    o.batch_size = p.batch_size;
    o.shuffle = p.shuffle != 0;
    o.seed = p.seed;
    o.threads = p.threads;
    o.prefetch = p.prefetch;
    o.skip_bad = p.skip_bad != 0;
    auto ds = std::make_unique<e2e_dataset>();
    ds->set = e2e::data::load_training_set(set_dir, o.skip_bad);
    ds->reader = std::make_unique<e2e::data::BatchReader>(ds->set, o);
    *out = e2e::capi::adopt_handle(std::move(ds));
  });
}

E2E_API e2e_status_t e2e_dataset_destroy(e2e_dataset_t* dataset) {
  return api_call("e2e_dataset_destroy", [&] { e2e::capi::destroy_handle(dataset, "dataset"); });
}

E2E_API e2e_status_t e2e_dataset_get_info(const e2e_dataset_t* dataset, e2e_dataset_info_t* out) {
  return api_call("e2e_dataset_get_info", [&] {
    require_handle(dataset, "dataset");
    require_params(out, "out");
    const e2e::data::BatchReader& r = *dataset->reader;
    e2e_dataset_info_t v{};
    // The caller's size stays: an older caller that reuses the struct must not be told
    // (and later written) the library's larger one.
    v.struct_size = out->struct_size;
    v.items = r.items();
    v.steps = r.steps();
    v.height = r.height();
    v.width = r.width();
    v.channels = 3;
    v.measurements = e2e::data::kMeasurementsPerStep;
    v.targets = e2e::data::kTargets;
    v.batch_size = r.batch_size();
    v.skipped_items = r.skipped_items();
    v.skipped_at_open = dataset->set->bad.total();
    e2e::capi::write_sized(v, out);
  });
}

E2E_API e2e_status_t e2e_dataset_next(e2e_dataset_t* dataset, uint8_t* images, size_t images_bytes,
                                      float* measurements, size_t measurements_count, int32_t* hlc,
                                      size_t hlc_count, float* targets, size_t targets_count,
                                      int32_t* count, int32_t* epoch) {
  return api_call("e2e_dataset_next", [&] {
    require_handle(dataset, "dataset");
    require_arg(images, "images");
    require_arg(measurements, "measurements");
    require_arg(hlc, "hlc");
    require_arg(targets, "targets");
    require_arg(count, "count");
    e2e::data::BatchReader& r = *dataset->reader;
    const std::size_t b = static_cast<std::size_t>(r.batch_size());
    const std::size_t steps = static_cast<std::size_t>(r.steps());
    require_room(images_bytes, b * steps * r.image_bytes(), "images (bytes)");
    require_room(measurements_count, b * steps * e2e::data::kMeasurementsPerStep, "measurements");
    require_room(hlc_count, b * steps, "hlc");
    require_room(targets_count, b * e2e::data::kTargets, "targets");
    e2e::data::Batch& batch = dataset->batch;
    r.next(batch);
    std::memcpy(images, batch.images.data(), batch.images.size());
    std::memcpy(measurements, batch.measurements.data(), batch.measurements.size() * sizeof(float));
    std::memcpy(hlc, batch.hlc.data(), batch.hlc.size() * sizeof(int32_t));
    std::memcpy(targets, batch.targets.data(), batch.targets.size() * sizeof(float));
    *count = batch.count;
    if (epoch != nullptr) *epoch = batch.epoch;
  });
}

}  // extern "C"

#pragma once
// The driving models' vector inputs for one time step, as in the paper's code: measurements
// [speed / 100, speed limit / 100, red light ? 1 : 0] then the HLC one-hot [follow lane, left,
// right, straight]. The trainer (from recorded rows) and the model driver (from the live world)
// both build them here, so what a model learns on is what it is given when it drives.
#include <cstdint>

namespace e2e::agents {

inline constexpr int kModelMeasurements = 3;
inline constexpr int kModelHlcs = 4;
inline constexpr int kModelFeatures = kModelMeasurements + kModelHlcs;
inline constexpr int kRecordedRedLight = 3;  // log.csv traffic_light value of a red light

// The three measurement inputs.
inline void model_measurements(double speed_kmh, double speed_limit_kmh, bool red_light,
                               float* out) {
  out[0] = static_cast<float>(speed_kmh / 100.0);
  out[1] = static_cast<float>(speed_limit_kmh / 100.0);
  out[2] = red_light ? 1.0f : 0.0f;
}

// The seven inputs of one step: the measurements, then the one-hot of hlc (0 follow lane,
// 1 left, 2 right, 3 straight; anything else counts as follow lane).
inline void model_features(const float* measurements, std::int32_t hlc, float* out) {
  for (int i = 0; i < kModelMeasurements; ++i) out[i] = measurements[i];
  for (int i = 0; i < kModelHlcs; ++i) out[kModelMeasurements + i] = 0.0f;
  out[kModelMeasurements + ((hlc >= 0 && hlc < kModelHlcs) ? hlc : 0)] = 1.0f;
}

}  // namespace e2e::agents

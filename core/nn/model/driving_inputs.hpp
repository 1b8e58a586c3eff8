#pragma once
// The driving models' vector inputs for one time step, as in the paper's code: measurements
// [speed / 100, speed limit / 100, red light ? 1 : 0] then the HLC one-hot [follow lane, left,
// right, straight]. The trainer (from recorded rows) and the model driver (from the live world)
// both build them here, so what a model learns on is what it is given when it drives.
#include <cstdint>
#include <string_view>

namespace e2e::nn {

inline constexpr int kModelMeasurements = 3;
inline constexpr int kModelHlcs = 4;
inline constexpr int kModelFeatures = kModelMeasurements + kModelHlcs;
inline constexpr int kRecordedYellowLight = 2;  // log.csv traffic_light value of a yellow light
inline constexpr int kRecordedRedLight = 3;     // log.csv traffic_light value of a red light

// The paper's code marked the nearest light facing the car within about 12 m (NOTES.md); the
// world reports the light that governs the route up to 60 m ahead with its distance. The input
// counts a red light only within horizon_m of its stop line when a horizon is given (> 0); an
// unknown distance (< 0) is outside every horizon. The training set stores its horizon and the
// checkpoint's spec carries it, so the model driver gives the input the model was trained on.
inline constexpr double kPaperRedLightHorizonM = 12.0;
// The driver applies the brake only when the model predicts more than this (the paper's code).
inline constexpr double kPaperBrakeThreshold = 0.4;
inline bool red_light_input(bool red, double distance_m, double horizon_m) {
  return red && (horizon_m <= 0 || (distance_m >= 0 && distance_m <= horizon_m));
}

// Which light states the input marks. The paper's is red only; the expert stops on a yellow it
// can stop for too, so with kRed a yellow light it brakes for gives the model an input of 0 and
// the red that follows comes when the car is already at the line. kNotGreen marks yellow as
// well (a prepare-time choice stored with the set and the checkpoint, as the horizon is).
enum class LightInput { kRed = 0, kNotGreen = 1 };
inline constexpr const char* light_input_name(LightInput l) {
  return l == LightInput::kNotGreen ? "not_green" : "red";
}
// The choice from its name ("red", "not_green"), as set.json and a model spec write it; false for
// another text.
inline bool parse_light_input(std::string_view name, LightInput& out) {
  if (name != "red" && name != "not_green") return false;
  out = name == "red" ? LightInput::kRed : LightInput::kNotGreen;
  return true;
}
// The light state as recorded (log.csv traffic_light: 0 none, 1 green, 2 yellow, 3 red) and the
// choice: whether the input counts it, before the horizon.
inline bool light_marked(int recorded_state, LightInput l) {
  return recorded_state == kRecordedRedLight ||
         (l == LightInput::kNotGreen && recorded_state == kRecordedYellowLight);
}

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

}  // namespace e2e::nn

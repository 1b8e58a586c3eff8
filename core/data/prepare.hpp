#pragma once
// Making a training set from a recording (paper section 4.2; ./e2e prepare):
// 1. frames under noise are left out (unless include_noisy): their label is clean, but the paper
//    keeps only the expert's response to the noise;
// 2. a centre-camera sample per frame, and left / right samples whose steering is shifted by
//    +side_steer_shift / -side_steer_shift (CARLA steering: + is right, so the left camera, which
//    sees the car too far left, learns to steer right);
// 3. stationary observations (|speed| < kStationaryKmh) are downsampled to stationary_keep;
// 4. steering balance on the expert's (centre) label: observations with |steer| < small_steer are
//    kept with probability small_steer_keep, those with |steer| > large_steer get
//    large_steer_copies duplicates; an observation's camera samples are kept or dropped together;
//    CNN-LSTM windows whose expert label changes from the window's previous step by more than
//    keyframe_change are kept whatever their speed and steering, with keyframe_copies duplicates
//    more (off by default); observations where the expert brakes past the driver's threshold
//    while moving are kept likewise, with brake_copies duplicates more (off by default);
// 5. junction HLC balance: left, right and straight observations are each downsampled to the
//    count of the rarest of them that occurs;
// 6. one augmented copy per sample with a transform drawn at random (id and seed in the index; the
//    reader applies it);
// 7. the episodes are split train_share / rest into train and validation, so that no episode
//    feeds both;
// 8. for the CNN-LSTM, sequences of sequence_length frames sequence_interval frames apart within
//    one episode, going through the same steps with the last frame as the one that decides.
// Every random choice is a hash of the seed and the sample, so the same recording and seed give
// the same set. The index goes to OUT/samples.csv and OUT/sequences.csv, the summary to
// OUT/set.json, each written atomically, set.json last.
#include <cstdint>
#include <string>

#include "core/data/recording.hpp"
#include "core/nn/model/driving_inputs.hpp"

namespace e2e::data {

// Steering here is in e2edrive's units: steer 1 turns the inner front wheel 35 degrees; in CARLA
// 0.8, whose numbers the paper gives, steer 1 was about 70 degrees. The defaults are the paper's
// numbers in our units (x 2): side cameras +/-0.2 (the paper's +/-0.1), small steer 0.1 (0.05),
// large steer 0.4 (0.2). docs/DATA.md has the geometry and the autopilot's own recovery behind it.
inline constexpr double kCarlaSteerToOurs = 70.0 / 35.0;

struct PrepareOptions {
  std::string out;
  bool side_cameras = true;
  double side_steer_shift = 0.1 * kCarlaSteerToOurs;
  bool augment = true;
  bool include_noisy = false;
  double small_steer = 0.05 * kCarlaSteerToOurs, small_steer_keep = 0.3;
  double large_steer = 0.2 * kCarlaSteerToOurs;
  int large_steer_copies = 1;
  bool balance_hlc = true;
  double stationary_keep = 0.2;
  double train_share = 0.7;
  int sequence_length = 5, sequence_interval = 3;
  std::uint64_t seed = 0;
  bool skip_bad = false;
  int threads = 0;
  // The red-light input counts a red light within this many metres of its stop line
  // (model_inputs.hpp; the paper's ~12 m); 0: anywhere on the route ahead (up to 60 m), as sets
  // made before. Stored in set.json; the trainer puts it into the model's spec.
  double red_light_horizon_m = nn::kPaperRedLightHorizonM;
  // Which lights the red-light input marks (the paper: red only); stored in set.json.
  nn::LightInput light_input = nn::LightInput::kRed;
  // Balance per camera sample on its shifted label (as sets made before) instead of per
  // observation on the expert's label.
  bool per_camera_balance = false;
  // CNN-LSTM windows from an episode's first frame on, older steps repeating that frame (what the
  // model driver sees after a reset); off: only whole windows, as sets made before.
  bool start_windows = true;
  // Keyframes (CNN-LSTM windows only): a window whose target label differs from the label of its
  // previous step (one sequence interval back) by more than keyframe_change in steer, throttle or
  // brake gets keyframe_copies extra copies. A model with a history can predict most labels by
  // repeating the action it sees in the history (the speed and the image change with the last
  // control): the "copycat" shortcut, which fails in closed loop, where the history is the
  // model's own driving (Wen et al., 2020; 2021 weight such change points up). 0: off.
  int keyframe_copies = 0;
  double keyframe_change = 0.1;
  // Braking at speed (CNN and CNN-LSTM): an observation whose expert brake is above
  // nn::kPaperBrakeThreshold (the model driver's 0.4) while it moves at kStationaryKmh or more is
  // kept whatever its steering and gets brake_copies extra copies. Such frames are about 1% of a
  // recording and mostly on straight roads, where the small-steer downsampling drops 70% of them;
  // a model that rarely sees them does not slow down for a lower limit or a light ahead. 0: off.
  int brake_copies = 0;
};

struct PrepareResult {
  std::int64_t train_samples = 0, val_samples = 0, train_sequences = 0, val_sequences = 0;
  int train_episodes = 0, val_episodes = 0;
  // Share of samples whose expert (centre) label has |steer| < small_steer (with
  // per_camera_balance: whose own label has) among the camera samples before balancing, and in
  // the final set.
  double small_steer_share_before = 0, small_steer_share_after = 0;
  // CNN-LSTM windows (observations, before copies) that count as keyframes.
  std::int64_t keyframe_windows = 0;
  // Observations (before copies) that brake_copies copied: the expert braking while moving.
  std::int64_t braking_observations = 0;
  BadDataReport bad;
};

// Error(kInvalidArg) naming a parameter out of range; bad data as load_recording (images checked).
PrepareResult prepare_training_set(const std::string& recording_dir, const PrepareOptions& options);
// The summary as set.json holds it: {"train_samples", "val_samples", "train_sequences",
// "val_sequences", "train_episodes", "val_episodes", "small_steer_share_before", ...}.
std::string prepare_result_json(const PrepareResult& result);

}  // namespace e2e::data

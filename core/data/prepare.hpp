#pragma once
// Making a training set from a recording (paper section 4.2; ./e2e prepare):
// 1. frames under noise are left out (unless include_noisy): their label is clean, but the paper
//    keeps only the expert's response to the noise;
// 2. a centre-camera sample per frame, and left / right samples whose steering is shifted by
//    +side_steer_shift / -side_steer_shift (CARLA steering: + is right, so the left camera, which
//    sees the car too far left, learns to steer right);
// 3. stationary samples (|speed| < kStationaryKmh) are downsampled to stationary_keep;
// 4. steering balance: samples with |steer| < small_steer are kept with probability
//    small_steer_keep, those with |steer| > large_steer get large_steer_copies duplicates;
// 5. junction HLC balance: left, right and straight are each downsampled to the count of the
//    rarest of them that occurs;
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

namespace e2e::data {

struct PrepareOptions {
  std::string out;
  bool side_cameras = true;
  double side_steer_shift = 0.1;
  bool augment = true;
  bool include_noisy = false;
  double small_steer = 0.05, small_steer_keep = 0.3;
  double large_steer = 0.2;
  int large_steer_copies = 1;
  bool balance_hlc = true;
  double stationary_keep = 0.2;
  double train_share = 0.7;
  int sequence_length = 5, sequence_interval = 3;
  std::uint64_t seed = 0;
  bool skip_bad = false;
  int threads = 0;
};

struct PrepareResult {
  std::int64_t train_samples = 0, val_samples = 0, train_sequences = 0, val_sequences = 0;
  int train_episodes = 0, val_episodes = 0;
  // Share of samples with |steer| < small_steer among the camera samples before balancing, and
  // in the final set.
  double small_steer_share_before = 0, small_steer_share_after = 0;
  BadDataReport bad;
};

// Error(kInvalidArg) naming a parameter out of range; bad data as load_recording (images checked).
PrepareResult prepare_training_set(const std::string& recording_dir, const PrepareOptions& options);
// The summary as set.json holds it: {"train_samples", "val_samples", "train_sequences",
// "val_sequences", "train_episodes", "val_episodes", "small_steer_share_before", ...}.
std::string prepare_result_json(const PrepareResult& result);

}  // namespace e2e::data

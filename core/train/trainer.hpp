#pragma once
// The training loop (docs/TRAIN.md): a model trained on a training set's train split for a number
// of epochs, its validation loss measured after each, a checkpoint kept per epoch, the best one
// (lowest validation loss, as the paper keeps) and the last one, with a history and a train.json
// that make an interrupted run resumable with nothing lost: a resumed run ends with the very
// bytes an uninterrupted one writes (for the same model thread count).
//
// Exactness comes from two rules: an epoch's shuffle is seeded by (seed, epoch) alone, and the
// state an epoch starts from is its predecessor's checkpoint, which holds the weights, Adam's
// moments and the step count (dropout masks are seeded by it).
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/progress.hpp"

namespace e2e::train {

struct TrainConfig {
  std::string set_dir;        // a prepared training set (core/data prepare)
  std::string model = "cnn";  // "cnn", "cnn_lstm" or a model spec text
  std::string out_dir;        // RUN/
  int epochs = 100;           // the paper's
  int batch_size = 32;        // the paper's
  std::uint64_t seed = 0;     // weights, dropout and every epoch's shuffle
  int threads = 0;            // the model's kernels; 0: all cores
  int reader_threads = 0;     // image decoders; 0: all cores (results do not depend on it)
  bool resume = false;        // continue RUN/ after its last completed epoch (or start it)
  int patience = 0;           // stop after this many epochs without a better val loss; 0: off
  double learning_rate = 1e-3;
  double clip_norm = 0;          // global L2 gradient clipping; 0: off
  std::int64_t max_batches = 0;  // per epoch and split, for quick runs; 0: all
  // A warm start: a new run's convolutional layers take the weights of this checkpoint's layers
  // of the same name and shape (the CNN-LSTM's extractor from a trained CNN); "": none.
  std::string init_from;
  // With init_from: every parameter of the same name and shape takes the checkpoint's weights,
  // not only the convolutional ones (a fine-tune of a whole trained model: DAgger's rounds).
  bool init_all = false;
  // Train the head only: the feature extractor (nn::Model::set_features_frozen: the layers before
  // the first concat, dense or lstm) keeps the weights it starts with (a warm start's, with
  // init_from), and no step runs its backward pass.
  bool freeze_features = false;
  // CNN-LSTM training on runs of neighbouring windows, each distinct frame through the
  // convolutional layers once (data/batch_reader.hpp), and validation on shared frames with
  // every window's own augmentation (the plain pass's loss). The default: on a 10-episode subset
  // of the medium set it reached a lower validation loss than plain sampling after 2 epochs
  // (0.0419 against 0.0434) in a third of the time (docs/TRAIN.md). No effect on a CNN.
  bool shared_frames = true;
  // With shared_frames: validate every augmented window with its own augmentation (the plain
  // pass's loss) instead of its run's (false, the default: augmented windows share frames too,
  // which takes about a third of a CNN-LSTM validation pass away; docs/TRAIN.md). Part of the run's
  // identity; a run begun before the choice existed keeps the exact validation it began with.
  bool exact_validation = false;
  // Decode the set's images once into SET/pixels.cache (data/pixel_cache.hpp) and read them from
  // there in every epoch: the same batches, less work for the cores the model shares. Not part
  // of the run's identity (it changes no result).
  bool pixel_cache = false;
};

struct TrainResult {
  int epochs_completed = 0;  // committed in RUN/, this call and earlier ones
  int epochs_run = 0;        // by this call
  int best_epoch = 0;
  double best_val_loss = 0;
  bool stopped_early = false, finished = false, resumed = false;
  std::int64_t train_items = 0, val_items = 0;  // in the splits (samples or sequences)
  double items_per_s = 0;                       // training items of this call per second
  double elapsed_s = 0;                         // of this call
  // Where this call's training time went, in seconds: waiting for the reader's batches, the
  // model's forward (with the loss), backward and optimiser, and the validation passes.
  double data_s = 0, forward_s = 0, backward_s = 0, optimizer_s = 0, validation_s = 0;
  std::vector<std::string> outputs;
};

// Progress: stage "train" after every batch (done/total in training and validation batches of
// the whole run, the message with the epoch, the running loss, the rate and the ETA), and stage
// "train_epoch" once an epoch is committed (done/total in epochs, the message its summary).
// Returning false cancels with Error(kBadState, "cancelled"); RUN/ then holds the last committed
// epoch. Errors: Error(kInvalidArg) for bad settings, a model that does not fit the set, a RUN/
// that already holds a run (without resume) or one made with other settings (naming the first
// difference); the set's and checkpoints' own errors otherwise.
TrainResult train_model(const TrainConfig& config, const ProgressFn& progress = {});

}  // namespace e2e::train

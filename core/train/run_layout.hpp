#pragma once
// The files of a training run folder RUN/ (docs/TRAIN.md):
//   RUN/train.json            the run's identity and progress; written last, the commit point
//   RUN/history.csv           one row per completed epoch
//   RUN/epochs/epoch_NNN.e2e  the checkpoint after each epoch (from 1)
//   RUN/last.e2e              the latest epoch's checkpoint
//   RUN/best.e2e              the epoch with the lowest validation loss
#include <string>

namespace e2e::train {

struct RunLayout {
  std::string dir;

  std::string train_json() const { return dir + "/train.json"; }
  std::string history() const { return dir + "/history.csv"; }
  std::string epochs_dir() const { return dir + "/epochs"; }
  std::string epoch_checkpoint(int epoch) const;
  std::string last() const { return dir + "/last.e2e"; }
  std::string best() const { return dir + "/best.e2e"; }
};

}  // namespace e2e::train

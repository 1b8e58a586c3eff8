#include "core/train/run_layout.hpp"

#include <cstdio>

namespace e2e::train {

std::string RunLayout::epoch_checkpoint(int epoch) const {
  char name[32];
  std::snprintf(name, sizeof name, "/epoch_%03d.e2e", epoch);
  return epochs_dir() + name;
}

}  // namespace e2e::train

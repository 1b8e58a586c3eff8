#pragma once
// A tiny prepared training set (a synthetic recording of flat-colour 40x24 frames, core/data's
// preparation) and tiny models that fit it, so a training run takes a fraction of a second.
// Header-only: the test build compiles only the *_test.cpp files.
#include <filesystem>
#include <string>

#include "core/base/file_read.hpp"
#include "core/data/prepare.hpp"
#include "core/data/training_set.hpp"
#include "tests/dataset/synthetic_recording.hpp"

namespace e2e::train::testing {

inline const std::string kSetCnn = R"(model set_cnn
image 24x40x3
input measurements 3
input hlc 4
crop top=4
normalise
conv 4 3x3 stride=2 relu
conv 6 3x3 stride=2 relu
flatten
concat measurements hlc
dense 8 relu
dropout 0.2
dense 3
output steer throttle brake
)";

inline const std::string kSetLstm = R"(model set_lstm
image 24x40x3
input measurements 3
input hlc 4
sequence 5
crop top=4
normalise
conv 4 3x3 stride=3 relu
flatten
concat measurements hlc
dense 8
lstm 4
dropout 0.2
dense 3
output steer throttle brake
)";

// Prepared once per test program: every test reads it, none writes it.
inline const std::string& tiny_set() {
  static const std::string dir = [] {
    data::testing::SyntheticOptions so;
    so.episodes = 5;
    so.frames = 40;
    const std::string root = std::filesystem::path(::testing::TempDir()) /
                             ("e2e_train_set_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(root + "/rec");
    data::testing::write_synthetic_recording(root + "/rec", so);
    data::PrepareOptions po;
    po.out = root + "/set";
    po.threads = 2;
    data::prepare_training_set(root + "/rec", po);
    return po.out;
  }();
  return dir;
}

inline std::string bytes_of(const std::string& path) {
  return read_file(path);
}

}  // namespace e2e::train::testing

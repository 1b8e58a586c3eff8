#pragma once
// Small models for the unit tests: the same layer kinds as the paper's, at sizes that train in
// milliseconds (and in seconds under the sanitizers).
#include <string>

namespace e2e::nn::testing {

inline const std::string kTinyCnn = R"(model tiny_cnn
image 12x16x3
input measurements 3
input hlc 4
crop top=2
normalise
conv 4 3x3 stride=2 relu
conv 6 3x3 relu
flatten
concat measurements hlc
dense 8 relu
dense 3
output steer throttle brake
)";

inline const std::string kTinyLstm = R"(model tiny_lstm
image 12x16x3
input measurements 3
input hlc 4
sequence 3
crop top=2
normalise
conv 4 3x3 stride=2 relu
flatten
concat measurements hlc
dense 8
lstm 5
dropout 0.2
dense 3
output steer throttle brake
)";

}  // namespace e2e::nn::testing

#pragma once
// Small model specs for the checkpoint and npz_weights fuzz targets and their seeds
// (write_nn_seeds.cpp): every kind of layer and tensor layout the readers handle (conv, dense,
// lstm with its zero bias_hh twin, crop, dropout, concat), with a few dozen weights each, so
// that a seed is a few hundred bytes and the fuzzer mutates structure rather than floats.
#include <string_view>

namespace e2e_fuzz {

// A CNN on a 5x6 RGB image with one vector input.
inline constexpr std::string_view kTinyCnn =
    "model tiny_cnn\n"
    "image 5x6x3\n"
    "input measurements 2\n"
    "crop top=1\n"
    "normalise\n"
    "conv 2 3x3 stride=1x2 relu\n"
    "flatten\n"
    "concat measurements\n"
    "dense 3 relu\n"
    "dropout 0.25\n"
    "dense 3\n"
    "output steer throttle brake\n";

// A CNN-LSTM over two steps of a 3x4 grey image; the npz_weights target reads into this one.
inline constexpr std::string_view kTinyLstm =
    "model tiny_lstm\n"
    "image 3x4x1\n"
    "input speed 1\n"
    "sequence 2\n"
    "red_light_horizon 12.5\n"
    "normalise\n"
    "conv 2 2x2 relu\n"
    "flatten\n"
    "concat speed\n"
    "lstm 2\n"
    "dense 3\n"
    "output steer throttle brake\n";

}  // namespace e2e_fuzz

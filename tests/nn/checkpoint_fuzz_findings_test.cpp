// Checkpoints and model specs that the checkpoint fuzz target (tests/fuzz/fuzz_checkpoint.cpp)
// and the reading of its code found to break the reader: a few bytes asking for gigabytes, sizes
// that overflow an int and wrap around. Each must now be a clean Error naming the problem.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/base/checksum.hpp"
#include "core/base/error.hpp"
#include "core/nn/io/byte_io.hpp"
#include "core/nn/io/checkpoint.hpp"
#include "core/nn/io/npz_weights.hpp"
#include "core/nn/model/model.hpp"
#include "tests/fuzz/nn_fuzz_models.hpp"

namespace e2e::nn {
namespace {

struct Tensor {
  std::string name;
  std::vector<std::uint32_t> shape;  // no data follows: only shapes whose product is 0 are whole
};

// A version 1 checkpoint of `spec` holding `tensors`, closed by its right CRC-32.
std::string checkpoint(const std::string& spec, const std::vector<Tensor>& tensors = {}) {
  ByteWriter w;
  w.bytes(std::string_view(kCheckpointMagic, 8));
  w.u32(kCheckpointVersion);
  w.str(spec);
  w.u64(1);  // seed
  w.u64(0);  // optimiser steps
  w.u32(static_cast<std::uint32_t>(tensors.size()));
  for (const Tensor& t : tensors) {
    w.str(t.name);
    w.u32(static_cast<std::uint32_t>(t.shape.size()));
    for (std::uint32_t d : t.shape) w.u32(d);
  }
  w.u32(crc32(w.data()));
  return std::move(w.data());
}

ModelOptions one_thread() {
  ModelOptions o;
  o.threads = 1;
  return o;
}

// The Error a spec's model gives when built (kFormat expected), as its message.
std::string build_error(const std::string& spec) {
  try {
    Model m(parse_model_spec(spec), one_thread());
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "the model was built:\n" << spec;
  return {};
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << text;
}

// A spec needing 17 million weights in a 100-byte file without tensors: the model was built and
// its weights, gradients and Adam moments allocated (275 MB here; two dense 65536 asked for
// 17 GB, past libFuzzer's limit) before the tensors were found missing.
TEST(CheckpointFuzzFindings, ASpecNeedingMoreWeightsThanTheFileHoldsIsRefusedFirst) {
  const std::string file = checkpoint("image 5x6x3\nnormalise\nflatten\ndense 4096\ndense 4096\n");
  try {
    decode_checkpoint(file, "small.e2e", one_thread());
    FAIL() << "read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    expect_contains(e.what(), "small.e2e: mismatched: the file holds 0 weights");
    expect_contains(e.what(), "need 17154048 weights");
  }
}

// An image of 65536 x 32768 values made flatten's int output negative (-2^31), and a dense after
// it asked for 2^64 - 2^33 floats (AddressSanitizer: allocation-size-too-big); 65536 x 65536
// wrapped to 0 and built a dense layer of no inputs.
TEST(CheckpointFuzzFindings, AnImagePastIntMaxValuesIsAFormatError) {
  expect_contains(build_error("image 65536x32768x1\nnormalise\nflatten\ndense 3\n"),
                  "model spec line 2: the image [65536 x 32768 x 1] has 2147483648 values");
  expect_contains(build_error("image 65536x65536x1\nnormalise\nflatten\ndense 3\n"),
                  "4294967296 values, more than 2147483647");
  // Through a checkpoint, the message names the file.
  try {
    decode_checkpoint(checkpoint("image 65536x65536x1\nnormalise\nflatten\ndense 3\n"), "wide.e2e",
                      one_thread());
    FAIL() << "read";
  } catch (const Error& e) {
    expect_contains(e.what(), "wide.e2e: model spec line 2: the image");
  }
}

// A layer's output past INT_MAX values: conv 2 2x2 on 46000 x 46000 x 1 gives 45999^2 x 2, which
// flatten made a negative int.
TEST(CheckpointFuzzFindings, ALayerOutputPastIntMaxValuesIsAFormatError) {
  expect_contains(build_error("image 46000x46000x1\nnormalise\nconv 2 2x2\nflatten\ndense 3\n"),
                  "model spec line 3: the layer gives [45999 x 45999 x 2]");
}

// concat added the vector inputs to a flattened image in an int: 46000^2 + 483 x 65536 values
// overflowed it (undefined behaviour) into a negative size.
TEST(CheckpointFuzzFindings, AConcatPastIntMaxValuesIsAFormatError) {
  std::string spec = "image 46000x46000x1\n", concat = "concat";
  for (int i = 0; i < 483; ++i) {
    spec += "input v" + std::to_string(i) + " 65536\n";
    concat += " v" + std::to_string(i);
  }
  spec += "normalise\nflatten\n" + concat + "\ndense 3\n";
  expect_contains(build_error(spec), "concat gives 2147653888 values, more than 2147483647");
}

// The inputs' values per step are summed in an int (ModelSpec::features_per_step).
TEST(CheckpointFuzzFindings, InputsPastIntMaxValuesPerStepAreAFormatError) {
  std::string spec = "image 4x4x1\n";
  for (int i = 0; i < 32768; ++i) spec += "input v" + std::to_string(i) + " 65536\n";
  spec += "normalise\nflatten\ndense 3\n";
  try {
    parse_model_spec(spec);
    FAIL() << "parsed";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    expect_contains(e.what(), "model spec line 32769");  // 32768 x 65536 = 2^31
    expect_contains(e.what(), "more than 2147483647 values per step");
  }
}

// A model that ends in a flattened 1000 x 1000 image has a million outputs, each with a loss
// weight; 40000 x 40000 allocated 6.4 GB of them from a file of no weights.
TEST(CheckpointFuzzFindings, MoreOutputsThanADenseLayerMayHaveAreAFormatError) {
  expect_contains(build_error("image 1000x1000x1\nnormalise\nflatten\n"),
                  "the model gives 1000000 outputs, more than 65536");
}

// Eight dimensions of 2^28 multiply to 2^224, which wrapped to 0 in 64 bits: the tensor read as
// empty, and the file as merely mismatched.
TEST(CheckpointFuzzFindings, ATensorWhoseElementCountWrapsAroundIsCorrupt) {
  const std::uint32_t d = 1u << 28;
  const std::string file = checkpoint("image 2x2x1\nnormalise\nflatten\ndense 1\n",
                                      {{"dense1.weight", {d, d, d, d, d, d, d, d}}});
  try {
    decode_checkpoint(file, "wrap.e2e", one_thread());
    FAIL() << "read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    expect_contains(e.what(), "wrap.e2e: tensor 'dense1.weight' of shape");
    expect_contains(e.what(), "has too many elements: the file is corrupt");
  }
}

// The seeds of fuzz_checkpoint and fuzz_npz_weights (tests/fuzz/corpus) are valid files in
// today's formats: a fuzzer seeded with files the readers refuse explores only the refusal.
// After a format change, rewrite them with write_nn_seeds (tests/fuzz/CMakeLists.txt).
TEST(CheckpointFuzzFindings, TheFuzzSeedsRead) {
  const std::filesystem::path corpus =
      std::filesystem::path(E2E_TEST_DATA_DIR) / ".." / "fuzz" / "corpus";
  int read = 0;
  for (const auto& e : std::filesystem::directory_iterator(corpus / "checkpoint")) {
    EXPECT_NO_THROW(load_checkpoint(e.path().string(), one_thread())) << e.path();
    ++read;
  }
  Model model(parse_model_spec(e2e_fuzz::kTinyLstm), one_thread());
  for (const auto& e : std::filesystem::directory_iterator(corpus / "npz_weights")) {
    if (e.path().extension() != ".npz") continue;  // the framed entries are the fuzzer's own form
    EXPECT_NO_THROW(import_npz(model, e.path().string())) << e.path();
    ++read;
  }
  EXPECT_EQ(read, 5);
}

}  // namespace
}  // namespace e2e::nn

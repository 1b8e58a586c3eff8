// The paper's two models ("Model Architectures"), written in the spec language.
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.hpp"
#include "core/nn/model/model_spec.hpp"

namespace e2e::nn {
namespace {

constexpr std::string_view kCnn =
    R"(# The paper's CNN: DAVE-2-like features from one camera image, then the driving inputs.
model cnn
image 180x300x3
input measurements 3   # speed / 100, speed limit / 100, red light (0 or 1)
input hlc 4            # high-level command one-hot: follow lane, left, right, straight
crop top=70
normalise
conv 24 5x5 stride=2 relu
conv 36 5x5 stride=2 relu
conv 48 5x5 stride=2 relu
conv 64 3x3 stride=2 relu
conv 64 3x3 relu
conv 64 3x3 relu
flatten
concat measurements hlc
dense 100 relu
dense 50 relu
dense 10 relu
dense 3
output steer throttle brake
)";

constexpr std::string_view kCnnLstm =
    R"(# The paper's CNN-LSTM: the CNN's feature extractor on each of 5 time steps (shared weights).
model cnn_lstm
image 180x300x3
input measurements 3
input hlc 4
sequence 5
crop top=70
normalise
conv 24 5x5 stride=2 relu
conv 36 5x5 stride=2 relu
conv 48 5x5 stride=2 relu
conv 64 3x3 stride=2 relu
conv 64 3x3 relu
conv 64 3x3 relu
flatten
concat measurements hlc
dense 100
lstm 10
dense 3
output steer throttle brake
)";

}  // namespace

std::optional<std::string_view> builtin_model_text(std::string_view name) {
  if (name == "cnn") return kCnn;
  if (name == "cnn_lstm") return kCnnLstm;
  return std::nullopt;
}

std::vector<std::string> builtin_model_names() {
  return {"cnn", "cnn_lstm"};
}

ModelSpec resolve_model_spec(std::string_view name_or_text) {
  if (auto text = builtin_model_text(name_or_text)) return parse_model_spec(*text);
  // One word is meant as a name; parsing it as a spec would give a confusing message.
  if (name_or_text.find_first_of(" \t\n") == std::string_view::npos) {
    std::string known;
    for (const std::string& n : builtin_model_names()) known += (known.empty() ? "" : ", ") + n;
    fail(ErrorCode::kInvalidArg, "unknown model '" + std::string(name_or_text) +
                                     "' (built in: " + known + "; or pass a model spec text)");
  }
  return parse_model_spec(name_or_text);
}

}  // namespace e2e::nn

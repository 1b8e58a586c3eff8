// libFuzzer target: a training run's state as a resume reads it back: RUN/train.json
// (parse_run_state) and, with the outputs it names, RUN/history.csv (parse_history). The input is
// train.json's bytes, then optionally the line "--history.csv--" and history.csv's bytes; without
// them the history is the header of the state's outputs and one row. The only acceptable failure
// is e2e::Error; anything else (another exception, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/error.hpp"
#include "core/train/history_csv.hpp"
#include "core/train/run_state.hpp"

namespace {

constexpr std::string_view kHistorySeparator = "\n--history.csv--\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = input.find(kHistorySeparator);
  const std::string_view state_text = input.substr(0, cut);
  try {
    const e2e::train::RunState s = e2e::train::parse_run_state(state_text, "train.json");
    std::string history;
    if (cut == std::string_view::npos) {  // one valid row: epoch 1, the losses, seconds, best
      history = e2e::train::history_header(s.outputs) + "\n1";
      for (std::size_t k = 0; k < 2 * s.outputs.size() + 3; ++k) history += ",0.5";
      history += ",1\n";
    } else {
      history = std::string(input.substr(cut + kHistorySeparator.size()));
    }
    const std::vector<e2e::train::EpochRow> rows =
        e2e::train::parse_history(history, "history.csv", s.outputs);
    // What a resume does with them: the identity compared, the history written again.
    (void)e2e::train::identity_difference(s.identity, s.identity);
    (void)e2e::train::history_csv(s.outputs, rows);
    (void)e2e::train::encode_run_state(s);
  } catch (const e2e::Error&) {
  }
  return 0;
}

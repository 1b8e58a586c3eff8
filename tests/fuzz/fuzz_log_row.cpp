// libFuzzer target: every line of a byte string through the log.csv row parser, as the recording
// reader feeds them, and every row that parses back through the writer. The only acceptable
// failure is e2e::Error on the input; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/base/error.hpp"
#include "core/data/log_row.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t pos = 0, line_number = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    ++line_number;
    e2e::data::LogRow row;
    bool parsed = false;
    try {
      row = e2e::data::parse_log_row(text.substr(pos, end - pos), "fuzz/log.csv", line_number);
      parsed = true;
    } catch (const e2e::Error&) {
    }
    // A row that parses must format back to a line that parses to the same row: the recorder
    // writes with format_log_row what the reader reads, so a gap here loses a recorded frame.
    if (parsed) {
      const e2e::data::LogRow again =
          e2e::data::parse_log_row(e2e::data::format_log_row(row), "fuzz/log.csv", line_number);
      if (e2e::data::format_log_row(again) != e2e::data::format_log_row(row)) __builtin_trap();
    }
    pos = end + 1;
  }
  return 0;
}

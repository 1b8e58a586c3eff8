// libFuzzer target: the recording reader (load_recording: meta.json, log.csv), which reads files,
// fed through a temporary recording folder. The input is meta.json's bytes, the separator line
// below, then log.csv's bytes (no separator: all of it is meta.json and log.csv is empty). Read
// strict and with skip_bad. The only acceptable failure is e2e::Error; anything else is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "core/base/error.hpp"
#include "core/data/recording.hpp"

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kSeparator = "\n--log.csv--\n";

void write(const fs::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// One folder per process (libFuzzer's -fork/-jobs run several), removed at exit.
struct Scratch {
  fs::path root = fs::temp_directory_path() / ("e2e-fuzz-dataset-" + std::to_string(getpid()));
  fs::path episode = root / "ep000";
  Scratch() { fs::create_directories(episode); }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Scratch scratch;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t at = input.find(kSeparator);
  write(scratch.episode / "meta.json", input.substr(0, at));
  write(scratch.episode / "log.csv",
        at == std::string_view::npos ? std::string_view() : input.substr(at + kSeparator.size()));
  for (bool skip_bad : {false, true}) {
    try {
      e2e::data::RecordingOptions options;
      options.skip_bad = skip_bad;
      e2e::data::BadDataReport report;
      e2e::data::load_recording(scratch.root.string(), options, report);
    } catch (const e2e::Error&) {
    }
  }
  return 0;
}

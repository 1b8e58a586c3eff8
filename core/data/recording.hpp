#pragma once
// Reading a recording back: every complete episode folder of DIR with its meta.json and log.csv,
// optionally checking that every image the log refers to is there and whole.
//
// Bad data is an error that names the file (and the log line): a missing meta.json (kIo), a
// malformed log row (kFormat "log.csv:LINE: ..."), a missing image (kIo) or a truncated one
// (kFormat). With skip_bad the reader goes on instead and counts what it left out: an episode
// without a readable meta.json or log header, a malformed row, a frame with a bad image.
#include <cstdint>
#include <string>
#include <vector>

#include "core/data/episode_meta.hpp"
#include "core/data/log_row.hpp"

namespace e2e::data {

struct EpisodeRecord {
  std::string name;  // folder name
  std::string dir;   // full path
  EpisodeMeta meta;
  std::vector<LogRow> rows;
  std::vector<std::size_t> lines;  // log.csv line of each row
};

struct RecordingOptions {
  bool skip_bad = false;
  bool check_images = false;
  int threads = 0;  // for the image checks; 0: all cores
};

struct BadDataReport {
  int skipped_episodes = 0;
  std::int64_t skipped_rows = 0;      // malformed log rows
  std::int64_t skipped_frames = 0;    // rows whose images are missing or truncated
  std::vector<std::string> problems;  // the first few messages, for people
  std::int64_t total() const { return skipped_episodes + skipped_rows + skipped_frames; }
};

// Episodes sorted by folder name; hidden folders (temporaries) are not episodes. Error(kIo) when
// DIR is missing, kInvalidArg when it holds no episode.
std::vector<EpisodeRecord> load_recording(const std::string& dir, const RecordingOptions& options,
                                          BadDataReport& report);

// Whether a file is a PNG that was written to the end (signature and final IEND chunk); the
// message says what is wrong, empty when it is fine.
std::string check_png_file(const std::string& path);

}  // namespace e2e::data

#include "core/data/recording.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/base/first_exception.hpp"
#include "core/data/recording_layout.hpp"

namespace e2e::data {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kProblemsKept = 20;

void note(BadDataReport& report, const std::string& message) {
  if (report.problems.size() < kProblemsKept) report.problems.push_back(message);
}

// Parses log.csv into the episode; a bad header is fatal for the episode, a bad row only for
// the row when skipping.
void read_log(EpisodeRecord& ep, const RecordingOptions& options, BadDataReport& report) {
  const std::string path = ep.dir + "/" + std::string(kLogFile);
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(ErrorCode::kIo, path + ": missing log.csv");
  const std::string text = read_file(path);
  std::size_t pos = 0, line_number = 0;
  bool header = true;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    const bool terminated = end != std::string::npos;
    if (!terminated) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (header) {
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (line != log_header() && line != log_header_before_light_distance())
        fail(ErrorCode::kFormat,
             path + ":1: the header is not log.csv's (" + std::string(log_header()) + ")");
      header = false;
      continue;
    }
    if (line.empty()) continue;
    try {
      if (!terminated)
        fail(ErrorCode::kFormat,
             path + ":" + std::to_string(line_number) + ": the last row is cut off (no newline)");
      ep.rows.push_back(parse_log_row(line, path, line_number));
      ep.lines.push_back(line_number);
    } catch (const Error& e) {
      if (!options.skip_bad) throw;
      ++report.skipped_rows;
      note(report, e.what());
    }
  }
  if (header) fail(ErrorCode::kFormat, path + ":1: empty log.csv (no header)");
}

void check_images(EpisodeRecord& ep, const RecordingOptions& options, BadDataReport& report) {
  const std::size_t n = ep.rows.size();
  std::vector<std::string> problem(n);
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  FirstException thrown;
#pragma omp parallel for schedule(dynamic, 16) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    thrown.run([&] {
      for (const render::CameraSpec& cam : ep.meta.cameras) {
        const std::string path = ep.dir + "/" + image_file(ep.rows[i].frame, cam.name);
        std::string why = check_png_file(path);
        if (!why.empty()) {
          problem[i] = why + " (frame " + std::to_string(ep.rows[i].frame) + ", " + ep.dir + "/" +
                       std::string(kLogFile) + ":" + std::to_string(ep.lines[i]) + ")";
          break;
        }
      }
    });
  }
  thrown.rethrow();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!problem[i].empty()) {
      if (!options.skip_bad) {
        const bool missing = problem[i].find("missing image") != std::string::npos;
        fail(missing ? ErrorCode::kIo : ErrorCode::kFormat, problem[i]);
      }
      ++report.skipped_frames;
      note(report, problem[i]);
      continue;
    }
    if (kept != i) {  // a self-move would empty the row's strings
      ep.rows[kept] = std::move(ep.rows[i]);
      ep.lines[kept] = ep.lines[i];
    }
    ++kept;
  }
  ep.rows.resize(kept);
  ep.lines.resize(kept);
}

}  // namespace

std::string check_png_file(const std::string& path) {
  static constexpr std::array<unsigned char, 8> kSignature{0x89, 'P',  'N',  'G',
                                                           '\r', '\n', 0x1A, '\n'};
  // The IEND chunk: zero length, type, CRC; every complete PNG ends with these 12 bytes.
  static constexpr std::array<unsigned char, 12> kEnd{0,   0,   0,    0,    'I',  'E',
                                                      'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return path + ": missing image";
  const std::streamoff size = in.tellg();
  if (size < static_cast<std::streamoff>(kSignature.size() + kEnd.size()))
    return path + ": truncated image (" + std::to_string(size) + " bytes)";
  std::array<unsigned char, 12> buf{};
  in.seekg(0);
  in.read(reinterpret_cast<char*>(buf.data()), kSignature.size());
  if (std::memcmp(buf.data(), kSignature.data(), kSignature.size()) != 0)
    return path + ": not a PNG file";
  in.seekg(size - static_cast<std::streamoff>(kEnd.size()));
  in.read(reinterpret_cast<char*>(buf.data()), kEnd.size());
  if (!in || std::memcmp(buf.data(), kEnd.data(), kEnd.size()) != 0)
    return path + ": truncated image (no PNG end chunk)";
  return {};
}

std::vector<EpisodeRecord> load_recording(const std::string& dir, const RecordingOptions& options,
                                          BadDataReport& report) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) fail(ErrorCode::kIo, dir + ": no such recording folder");
  // The error_code forms: a folder that cannot be read (permissions, an entry removed while it
  // is listed) is an Error naming it, not a std::filesystem_error past every e2e handler.
  std::vector<std::string> names;
  fs::directory_iterator it(dir, ec), end;
  if (ec) fail(ErrorCode::kIo, dir + ": cannot list the recording folder: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    std::error_code type_ec;
    if (it->is_directory(type_ec) && !name.starts_with(".")) names.push_back(name);
  }
  if (ec) fail(ErrorCode::kIo, dir + ": cannot list the recording folder: " + ec.message());
  std::sort(names.begin(), names.end());
  std::vector<EpisodeRecord> out;
  for (const std::string& name : names) {
    EpisodeRecord ep;
    ep.name = name;
    ep.dir = (fs::path(dir) / name).string();
    try {
      ep.meta = read_meta(ep.dir + "/" + std::string(kMetaFile));
      read_log(ep, options, report);
    } catch (const Error& e) {
      if (!options.skip_bad) throw;
      ++report.skipped_episodes;
      note(report, e.what());
      continue;
    }
    if (options.check_images) check_images(ep, options, report);
    out.push_back(std::move(ep));
  }
  if (out.empty())
    fail(ErrorCode::kInvalidArg,
         dir + ": no recorded episodes (folders with meta.json and log.csv)" +
             (report.total() > 0 ? ", " + std::to_string(report.total()) + " bad ones skipped"
                                 : std::string()));
  return out;
}

}  // namespace e2e::data

#include "core/data/episode_recorder.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/data/recording_layout.hpp"

namespace e2e::data {

namespace fs = std::filesystem;

EpisodeRecorder::EpisodeRecorder(const std::string& root, const std::string& name,
                                 const std::vector<render::CameraSpec>& cameras,
                                 PngWriteQueue& writer)
    : root_(root),
      name_(name),
      temp_((fs::path(root) / (std::string(kTempPrefix) + name)).string()),
      cameras_(cameras),
      writer_(writer),
      group_(writer.new_group()) {
  std::error_code ec;
  fs::remove_all(temp_, ec);
  fs::create_directories(fs::path(temp_) / kImagesDir, ec);
  if (ec) fail(ErrorCode::kIo, temp_ + ": cannot create the episode folder: " + ec.message());
  log_ = std::string(log_header()) + "\n";
}

EpisodeRecorder::~EpisodeRecorder() {
  if (committed_) return;
  try {
    writer_.wait(group_);
  } catch (const Error&) {
    // The folder is removed below either way; a write error of an abandoned episode is moot.
  }
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

void EpisodeRecorder::add_frame(const LogRow& row,
                                std::span<const std::span<std::uint8_t>> images) {
  require(images.size() == cameras_.size(), "recorder: expected one image per camera");
  for (std::size_t c = 0; c < cameras_.size(); ++c) {
    const render::CameraSpec& cam = cameras_[c];
    require(images[c].size() == static_cast<std::size_t>(cam.width) * cam.height * 3,
            "recorder: image of camera " + cam.name + " has the wrong size");
    writer_.submit(group_, temp_ + "/" + image_file(row.frame, cam.name), images[c], cam.width,
                   cam.height);
  }
  log_ += format_log_row(row);
  log_ += '\n';
  ++frames_;
}

std::string EpisodeRecorder::commit(EpisodeMeta meta) {
  require(!committed_, "recorder: episode " + name_ + " was already committed");
  writer_.wait(group_);
  meta.frames = frames_;
  write_file_atomic(temp_ + "/" + std::string(kLogFile), log_);
  write_file_atomic(temp_ + "/" + std::string(kMetaFile), meta_json(meta));
  const std::string final_dir = (fs::path(root_) / name_).string();
  std::error_code ec;
  if (fs::exists(final_dir, ec))
    fail(ErrorCode::kBadState, final_dir + ": the episode already exists");
  fs::rename(temp_, final_dir, ec);
  if (ec)
    fail(ErrorCode::kIo, final_dir + ": cannot rename the episode into place: " + ec.message());
  committed_ = true;
  return final_dir;
}

}  // namespace e2e::data

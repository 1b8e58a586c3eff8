#include "core/data/png_write_queue.hpp"

#include <exception>

#include "core/base/error.hpp"
#include "core/data/png_encoder.hpp"

namespace e2e::data {

struct PngWriteQueue::Group {
  std::size_t pending = 0;
  std::string first_error;
  std::exception_ptr thrown;  // what a write threw beyond a file error (rethrown by wait)
};

PngWriteQueue::PngWriteQueue(int threads, int compression, std::size_t max_pending)
    : compression_(compression), max_pending_(max_pending) {
  require(threads >= 1, "png writer: threads must be at least 1");
  require(compression >= 0 && compression <= 9, "png writer: compression must be 0..9");
  require(max_pending >= 1, "png writer: max_pending must be at least 1");
  try {
    for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { run(); });
  } catch (...) {  // no thread to start: those started must be joined before the error leaves
    stop_and_join();
    throw;
  }
}

void PngWriteQueue::stop_and_join() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  has_job_.notify_all();
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
}

PngWriteQueue::~PngWriteQueue() {
  stop_and_join();
}

std::shared_ptr<PngWriteQueue::Group> PngWriteQueue::new_group() {
  return std::make_shared<Group>();
}

void PngWriteQueue::submit(const std::shared_ptr<Group>& group, std::string path,
                           std::span<const std::uint8_t> rgb, int width, int height) {
  std::unique_lock lock(mutex_);
  has_room_.wait(lock, [&] { return jobs_.size() < max_pending_; });
  Job job{group, std::move(path), {}, width, height};
  if (!spare_buffers_.empty()) {
    job.rgb = std::move(spare_buffers_.back());
    spare_buffers_.pop_back();
  }
  job.rgb.assign(rgb.begin(), rgb.end());
  ++group->pending;
  jobs_.push_back(std::move(job));
  lock.unlock();
  has_job_.notify_one();
}

void PngWriteQueue::wait(const std::shared_ptr<Group>& group) {
  std::unique_lock lock(mutex_);
  job_done_.wait(lock, [&] { return group->pending == 0; });
  if (!group->first_error.empty()) fail(ErrorCode::kIo, group->first_error);
  if (group->thrown) std::rethrow_exception(group->thrown);
}

void PngWriteQueue::write(Job& job) {
  std::string error;
  try {
    write_png_rgb(job.path, job.rgb, job.width, job.height, compression_);
  } catch (const Error& e) {
    error = e.what();
  }
  if (!error.empty()) {
    std::lock_guard lock(mutex_);
    if (job.group->first_error.empty()) job.group->first_error = error;
  }
}

void PngWriteQueue::run() {
  while (true) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      has_job_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    has_room_.notify_one();
    // Whatever the write throws (an allocation, OpenCV) becomes the group's error: escaping, it
    // would end the process, and its job would never count as done.
    try {
      write(job);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!job.group->thrown) job.group->thrown = std::current_exception();
    }
    {
      std::lock_guard lock(mutex_);
      --job.group->pending;
      spare_buffers_.push_back(std::move(job.rgb));
    }
    job_done_.notify_all();
  }
}

}  // namespace e2e::data

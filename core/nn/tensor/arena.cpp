#include "core/nn/tensor/arena.hpp"

#include <cstring>
#include <string>

#include "core/base/error.hpp"

namespace e2e::nn {

void Arena::begin_measure() {
  measuring_ = true;
  used_ = 0;
}

void Arena::begin_allocate(std::size_t bytes) {
  if (bytes > block_.size()) {
    block_.reset(bytes);
  } else {
    std::memset(block_.data(), 0, block_.size());
  }
  measuring_ = false;
  used_ = 0;
}

void* Arena::take(std::size_t bytes) {
  const std::size_t rounded = (bytes + kAlignment - 1) / kAlignment * kAlignment;
  const std::size_t offset = used_;
  used_ += rounded;
  if (measuring_) return nullptr;
  if (used_ > block_.size())
    fail(ErrorCode::kInternal, "nn arena: layout took " + std::to_string(used_) +
                                   " bytes, more than the measured " +
                                   std::to_string(block_.size()));
  return block_.data() + offset;
}

}  // namespace e2e::nn

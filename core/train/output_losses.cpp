#include "core/train/output_losses.hpp"

namespace e2e::train {

void OutputLosses::add(const float* predictions, const float* targets, int items) {
  const std::size_t o = sums_.size();
  for (std::size_t i = 0; i < static_cast<std::size_t>(items); ++i)
    for (std::size_t k = 0; k < o; ++k) {
      const double d =
          static_cast<double>(predictions[i * o + k]) - static_cast<double>(targets[i * o + k]);
      sums_[k] += d * d;
    }
  items_ += items;
}

void OutputLosses::merge(const OutputLosses& other) {
  for (std::size_t k = 0; k < sums_.size() && k < other.sums_.size(); ++k)
    sums_[k] += other.sums_[k];
  items_ += other.items_;
}

std::vector<double> OutputLosses::per_output() const {
  std::vector<double> out(sums_.size(), 0.0);
  if (items_ == 0) return out;
  for (std::size_t k = 0; k < sums_.size(); ++k) out[k] = sums_[k] / static_cast<double>(items_);
  return out;
}

double OutputLosses::total() const {
  const std::vector<double> per = per_output();
  double sum = 0;
  for (double v : per) sum += v;
  return per.empty() ? 0.0 : sum / static_cast<double>(per.size());
}

}  // namespace e2e::train

#pragma once
// Mean squared error per output over many batches: the sums of squared errors are kept in double
// per output, so a split's loss does not depend on how it was cut into batches (up to rounding).
// The total is the mean over outputs, the MSE the paper reports (unweighted).
#include <cstdint>
#include <vector>

namespace e2e::train {

class OutputLosses {
 public:
  explicit OutputLosses(int outputs = 3) : sums_(static_cast<std::size_t>(outputs), 0.0) {}

  // Adds `items` rows of predictions and targets, items x outputs floats each.
  void add(const float* predictions, const float* targets, int items);
  // Adds another accumulator's sums (the same outputs).
  void merge(const OutputLosses& other);

  std::int64_t items() const noexcept { return items_; }
  int outputs() const noexcept { return static_cast<int>(sums_.size()); }
  // Per output, 0 when nothing was added.
  std::vector<double> per_output() const;
  double total() const;

 private:
  std::vector<double> sums_;
  std::int64_t items_ = 0;
};

}  // namespace e2e::train

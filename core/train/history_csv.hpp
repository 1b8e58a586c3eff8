#pragma once
// RUN/history.csv: one row per completed epoch,
//   epoch,train_loss,train_<output>...,val_loss,val_<output>...,seconds,best
// Losses are written as the shortest text that reads back exactly, so a resumed run that
// re-writes earlier rows reproduces them byte for byte; best is 1 on an epoch that set a new
// lowest validation loss.
#include <string>
#include <string_view>
#include <vector>

namespace e2e::train {

struct EpochRow {
  int epoch = 0;
  double train_loss = 0;
  std::vector<double> train_per_output;
  double val_loss = 0;
  std::vector<double> val_per_output;
  double seconds = 0;
  bool best = false;
};

std::string history_header(const std::vector<std::string>& outputs);
std::string history_csv(const std::vector<std::string>& outputs, const std::vector<EpochRow>& rows);
// Error(kFormat) "<source>:<line>: ..." for another header or a malformed row.
std::vector<EpochRow> parse_history(std::string_view text, const std::string& source,
                                    const std::vector<std::string>& outputs);

}  // namespace e2e::train

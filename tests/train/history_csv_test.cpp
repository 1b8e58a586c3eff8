#include "core/train/history_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/base/error.hpp"
#include "core/train/run_state.hpp"

namespace e2e::train {
namespace {

const std::vector<std::string> kOutputs = {"steer", "throttle", "brake"};

TEST(HistoryCsv, RowsReadBackToTheSameText) {
  EpochRow r;
  r.epoch = 1;
  r.train_loss = 0.1 + 0.2;  // not a short decimal
  r.train_per_output = {1.0 / 3, 2e-9, 0.5};
  r.val_loss = 0.0123456789012345;
  r.val_per_output = {0.25, 1e-3, 7.0};
  r.seconds = 12.3456;
  r.best = true;
  EpochRow r2 = r;
  r2.epoch = 2;
  r2.best = false;
  const std::string text = history_csv(kOutputs, {r, r2});
  const std::vector<EpochRow> back = parse_history(text, "h.csv", kOutputs);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].train_loss, r.train_loss);
  EXPECT_EQ(back[0].val_per_output, r.val_per_output);
  EXPECT_TRUE(back[0].best);
  EXPECT_FALSE(back[1].best);
  EXPECT_EQ(history_csv(kOutputs, back), text);
}

TEST(HistoryCsv, DivergedLossesReadBack) {
  EpochRow r;
  r.epoch = 1;
  r.train_loss = std::numeric_limits<double>::infinity();
  r.train_per_output = {std::numeric_limits<double>::quiet_NaN(), 1, 2};
  r.val_loss = std::numeric_limits<double>::quiet_NaN();
  r.val_per_output = {1, 2, 3};
  const std::string text = history_csv(kOutputs, {r});
  const std::vector<EpochRow> back = parse_history(text, "h.csv", kOutputs);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(std::isinf(back[0].train_loss));
  EXPECT_TRUE(std::isnan(back[0].val_loss));
  EXPECT_EQ(history_csv(kOutputs, back), text);
}

TEST(HistoryCsv, MalformedFilesAreErrorsNamingTheLine) {
  try {
    parse_history("epoch,loss\n", "h.csv", kOutputs);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    EXPECT_NE(std::string(e.what()).find("h.csv:1: the header"), std::string::npos);
  }
  try {
    parse_history(history_header(kOutputs) + "\n1,2,3\n", "h.csv", kOutputs);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("h.csv:2: 3 fields, expected 11"), std::string::npos);
  }
}

// A damaged history's epoch numbers and best flags are integers in range, not doubles cast to int
// (1e300 or nan there was undefined behaviour).
TEST(HistoryCsv, EpochAndBestAreIntegersInRange) {
  const std::string head = history_header(kOutputs) + "\n";
  const std::string losses = ",0.1,0.1,0.1,0.1,0.2,0.2,0.2,0.2,12.5,";
  EXPECT_EQ(parse_history(head + "3" + losses + "1\n", "h.csv", kOutputs).at(0).epoch, 3);
  for (const std::string& bad :
       {"1e300" + losses + "1", "nan" + losses + "0", "0" + losses + "1", "-2" + losses + "0",
        "2.5" + losses + "1", "4294967297" + losses + "1", "1" + losses + "nan", "1" + losses + "2",
        "1" + losses + "0.5"}) {
    try {
      parse_history(head + bad + "\n", "h.csv", kOutputs);
      FAIL() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kFormat);
      EXPECT_NE(std::string(e.what()).find("h.csv:2: "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("is not an integer"), std::string::npos) << e.what();
    }
  }
}

// Counts are read within an int's range: 2^32 + 1 epochs is not 1, nor are items negative.
TEST(RunState, CountsOutOfRangeAreFormatErrors) {
  RunState s;
  s.model_name = "cnn";
  s.outputs = kOutputs;
  s.epochs = 10;
  const std::string good = encode_run_state(s);
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"\"epochs\": 10", "\"epochs\": 4294967297"},
           {"\"epochs_done\": 0", "\"epochs_done\": -1"},
           {"\"best_epoch\": 0", "\"best_epoch\": 2147483648"},
           {"\"threads\": 0", "\"threads\": -4"},
           {"\"train_items\": 0", "\"train_items\": -5"}}) {
    std::string text = good;
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
    try {
      parse_run_state(text, "train.json");
      FAIL() << to;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kFormat);
      EXPECT_NE(std::string(e.what()).find("train.json"), std::string::npos) << e.what();
    }
  }
}

TEST(RunState, RoundTripsAndNamesTheFirstDifference) {
  RunState s;
  s.identity = {{"batch", "32"}, {"model", "model cnn\nimage 180x300x3\n"}};
  s.model_name = "cnn";
  s.outputs = kOutputs;
  s.epochs = 10;
  s.epochs_done = 4;
  s.best_epoch = 3;
  s.best_val_loss = 0.0123;
  s.train_items = 100;
  s.val_items = 40;
  s.threads = 2;
  const RunState back = parse_run_state(encode_run_state(s), "train.json");
  EXPECT_EQ(back.identity, s.identity);
  EXPECT_EQ(back.outputs, s.outputs);
  EXPECT_EQ(back.epochs_done, 4);
  EXPECT_EQ(back.best_val_loss, 0.0123);
  auto call = s.identity;
  EXPECT_EQ(identity_difference(s.identity, call), "");
  call["batch"] = "16";
  EXPECT_EQ(identity_difference(s.identity, call), "batch: the run has '32', this call '16'");
  call = s.identity;
  call["model"] = "model cnn_lstm\n";
  EXPECT_EQ(identity_difference(s.identity, call),
            "model: the run has 'model cnn ...', this call 'model cnn_lstm ...'");
}

}  // namespace
}  // namespace e2e::train

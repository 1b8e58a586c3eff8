#include "core/train/trainer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/data/json_text.hpp"
#include "core/data/prepare.hpp"
#include "core/data/training_set.hpp"
#include "core/nn/io/checkpoint.hpp"
#include "core/train/test_loss.hpp"
#include "tests/nn/tiny_models.hpp"
#include "tests/train/train_fixture.hpp"

namespace e2e::train {
namespace {

namespace fs = std::filesystem;
using data::testing::fresh_dir;
using testing::bytes_of;
using testing::kSetCnn;
using testing::kSetLstm;
using testing::tiny_set;

TrainConfig tiny_config(const std::string& out, const std::string& model = kSetCnn) {
  TrainConfig c;
  c.set_dir = tiny_set();
  c.model = model;
  c.out_dir = out;
  c.epochs = 3;
  c.batch_size = 16;
  c.seed = 7;
  c.threads = 2;
  c.reader_threads = 2;
  return c;
}

// history.csv without its seconds column (the one thing that differs between runs).
std::string history_without_seconds(const std::string& run) {
  std::istringstream in(bytes_of(run + "/history.csv"));
  std::string line, out;
  while (std::getline(in, line)) {
    const std::size_t last = line.rfind(',');
    const std::size_t before = line.rfind(',', last - 1);
    out += line.substr(0, before) + line.substr(last) + "\n";
  }
  return out;
}

int history_rows(const std::string& run) {
  std::istringstream in(bytes_of(run + "/history.csv"));
  std::string line;
  int n = -1;  // the header
  while (std::getline(in, line)) ++n;
  return n;
}

data::JsonValue train_json(const std::string& run) {
  return data::parse_json(bytes_of(run + "/train.json"), run);
}

void expect_same_runs(const std::string& a, const std::string& b, int epochs) {
  // EXPECT_TRUE on ==: a failure should not print two checkpoints.
  EXPECT_TRUE(bytes_of(a + "/best.e2e") == bytes_of(b + "/best.e2e"));
  EXPECT_TRUE(bytes_of(a + "/last.e2e") == bytes_of(b + "/last.e2e"));
  for (int e = 1; e <= epochs; ++e) {
    const std::string name = "/epochs/epoch_00" + std::to_string(e) + ".e2e";
    EXPECT_TRUE(bytes_of(a + name) == bytes_of(b + name)) << name;
  }
  EXPECT_EQ(history_without_seconds(a), history_without_seconds(b));
}

TEST(Trainer, WritesTheRunFolder) {
  const std::string run = fresh_dir("run");
  std::vector<Progress> reports;
  const TrainResult r = train_model(tiny_config(run), [&](const Progress& p) {
    reports.push_back(p);
    return true;
  });
  EXPECT_EQ(r.epochs_completed, 3);
  EXPECT_EQ(r.epochs_run, 3);
  EXPECT_TRUE(r.finished);
  EXPECT_FALSE(r.resumed);
  EXPECT_FALSE(r.stopped_early);
  EXPECT_GT(r.train_items, 16);
  EXPECT_GT(r.val_items, 0);
  EXPECT_GE(r.best_epoch, 1);
  EXPECT_LE(r.best_epoch, 3);
  EXPECT_GT(r.items_per_s, 0);
  for (const char* f : {"train.json", "history.csv", "best.e2e", "last.e2e", "epochs/epoch_001.e2e",
                        "epochs/epoch_002.e2e", "epochs/epoch_003.e2e"})
    EXPECT_TRUE(fs::exists(run + "/" + f)) << f;
  EXPECT_TRUE(bytes_of(run + "/last.e2e") == bytes_of(run + "/epochs/epoch_003.e2e"));
  EXPECT_TRUE(bytes_of(run + "/best.e2e") ==
              bytes_of(run + "/epochs/epoch_00" + std::to_string(r.best_epoch) + ".e2e"));
  const std::string history = bytes_of(run + "/history.csv");
  EXPECT_EQ(history.substr(0, history.find('\n')),
            "epoch,train_loss,train_steer,train_throttle,train_brake,val_loss,val_steer,"
            "val_throttle,val_brake,seconds,best");
  EXPECT_EQ(history_rows(run), 3);
  const data::JsonValue j = train_json(run);
  EXPECT_EQ(j.at("epochs_done", run).as_int(run), 3);
  EXPECT_EQ(j.at("best_epoch", run).as_int(run), r.best_epoch);
  EXPECT_TRUE(j.at("finished", run).boolean);
  EXPECT_EQ(j.at("train_items", run).as_int(run), r.train_items);
  EXPECT_EQ(j.at("identity", run).at("batch", run).as_string(run), "16");

  // Batches (training and validation) reported in order over the whole run, and one report per
  // committed epoch.
  const std::uint64_t per_epoch =
      static_cast<std::uint64_t>((r.train_items + 15) / 16 + (r.val_items + 15) / 16);
  std::uint64_t last_done = 0;
  int epoch_reports = 0;
  for (const Progress& p : reports) {
    if (p.stage == "train_epoch") {
      ++epoch_reports;
      EXPECT_EQ(p.done, static_cast<std::uint64_t>(epoch_reports));
      EXPECT_EQ(p.total, 3u);
      EXPECT_NE(p.message.find("val_loss"), std::string::npos);
      continue;
    }
    ASSERT_EQ(p.stage, "train");
    EXPECT_EQ(p.total, 3 * per_epoch);
    EXPECT_GE(p.done, last_done);
    last_done = p.done;
  }
  EXPECT_EQ(epoch_reports, 3);
  EXPECT_EQ(last_done, 3 * per_epoch);

  // The validation loss of the best epoch is the test loss of best.e2e on the val split.
  TestLossOptions o;
  o.split = "val";
  o.threads = 2;
  const TestLossResult val = test_loss(run + "/best.e2e", tiny_set(), o);
  EXPECT_EQ(val.items, r.val_items);
  EXPECT_NEAR(val.loss, r.best_val_loss, 1e-6 * r.best_val_loss);
}

TEST(Trainer, ResumeAfterCancelGivesTheBytesOfAnUninterruptedRun) {
  const std::string whole = fresh_dir("whole"), cut = fresh_dir("cut");
  const TrainResult w = train_model(tiny_config(whole));
  ASSERT_EQ(w.epochs_completed, 3);
  const std::uint64_t per_epoch =
      static_cast<std::uint64_t>((w.train_items + 15) / 16 + (w.val_items + 15) / 16);
  // Cancelled in the middle of epoch 2's training.
  try {
    train_model(tiny_config(cut), [&](const Progress& p) {
      return !(p.stage == "train" && p.done == per_epoch + 2);
    });
    FAIL() << "not cancelled";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kBadState);
    EXPECT_STREQ(e.what(), "cancelled");
  }
  EXPECT_EQ(train_json(cut).at("epochs_done", cut).as_int(cut), 1);
  // What a kill between the next epoch's writes and its commit would leave: they are dropped.
  write_file_atomic(cut + "/epochs/epoch_002.e2e", "half an epoch");
  write_file_atomic(cut + "/last.e2e", "not committed");
  write_file_atomic(cut + "/history.csv",
                    bytes_of(cut + "/history.csv") + "2,9,9,9,9,9,9,9,9,1,1\n");

  TrainConfig c = tiny_config(cut);
  c.resume = true;
  c.threads = 2;
  c.reader_threads = 1;  // the decoders do not change the result
  const TrainResult r = train_model(c);
  EXPECT_TRUE(r.resumed);
  EXPECT_EQ(r.epochs_run, 2);
  EXPECT_EQ(r.epochs_completed, 3);
  EXPECT_EQ(r.best_epoch, w.best_epoch);
  EXPECT_EQ(r.best_val_loss, w.best_val_loss);
  expect_same_runs(whole, cut, 3);

  // Resuming the finished run does nothing and says so.
  const TrainResult again = train_model(c);
  EXPECT_TRUE(again.finished);
  EXPECT_EQ(again.epochs_run, 0);
  expect_same_runs(whole, cut, 3);
}

TEST(Trainer, AnotherSeedGivesOtherWeights) {
  const std::string a = fresh_dir("a"), b = fresh_dir("b");
  TrainConfig c = tiny_config(a);
  c.epochs = 1;
  c.max_batches = 2;
  train_model(c);
  c.out_dir = b;
  c.seed = 8;
  train_model(c);
  EXPECT_FALSE(bytes_of(a + "/last.e2e") == bytes_of(b + "/last.e2e"));
}

TEST(Trainer, ResumeAfterAnEpochCommitAndExtendingTheEpochs) {
  const std::string whole = fresh_dir("whole"), cut = fresh_dir("cut");
  train_model(tiny_config(whole, kSetLstm));
  TrainConfig c = tiny_config(cut, kSetLstm);
  c.epochs = 2;  // a shorter run, then extended to 3
  const TrainResult first = train_model(c);
  EXPECT_TRUE(first.finished);
  c.epochs = 3;
  c.resume = true;
  const TrainResult r = train_model(c);
  EXPECT_EQ(r.epochs_run, 1);
  EXPECT_TRUE(r.finished);
  expect_same_runs(whole, cut, 3);
}

TEST(Trainer, ASetMovedWithItsRecordingStillResumes) {
  const std::string run = fresh_dir("run"), moved = fresh_dir("moved");
  TrainConfig c = tiny_config(run);
  c.epochs = 1;
  c.max_batches = 1;
  train_model(c);
  const fs::path root = fs::path(tiny_set()).parent_path();
  fs::copy(root, moved, fs::copy_options::recursive);
  c.set_dir = moved + "/set";
  c.epochs = 2;
  c.resume = true;
  const TrainResult r = train_model(c);
  EXPECT_EQ(r.epochs_run, 1);
  EXPECT_EQ(train_json(run).at("set_dir", run).as_string(run), c.set_dir);
}

TEST(Trainer, TrainsSequenceModelsOnSequences) {
  const std::string run = fresh_dir("run");
  TrainConfig c = tiny_config(run, kSetLstm);
  c.epochs = 1;
  c.max_batches = 2;
  const TrainResult r = train_model(c);
  const auto set = data::load_training_set(tiny_set());
  std::int64_t train_sequences = 0;
  for (const auto& it : set->sequences) train_sequences += it.train ? 1 : 0;
  EXPECT_EQ(r.train_items, train_sequences);
  EXPECT_EQ(history_rows(run), 1);
}

// The model learns the red-light input as the set defines it, and its checkpoint says so.
TEST(Trainer, TheCheckpointCarriesTheSetsRedLightHorizon) {
  const std::string run = fresh_dir("run");
  TrainConfig c = tiny_config(run);
  c.epochs = 1;
  c.max_batches = 1;
  train_model(c);
  EXPECT_EQ(data::load_training_set(tiny_set())->red_light_horizon_m, 12.0);
  nn::ModelOptions mo;
  EXPECT_EQ(nn::load_checkpoint(run + "/best.e2e", mo)->spec().red_light_horizon_m, 12.0);
  // A spec that says otherwise is refused, naming both.
  TrainConfig other = tiny_config(fresh_dir("other"));
  other.model =
      std::string(kSetCnn).insert(std::string(kSetCnn).find("crop"), "red_light_horizon 30\n");
  try {
    train_model(other);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
    EXPECT_NE(std::string(e.what()).find("red_light_horizon"), std::string::npos) << e.what();
  }
}

// The light input the same way: the set's choice goes into the checkpoint, a spec that names
// another is refused, and test_loss reads the set with the checkpoint's input.
TEST(Trainer, TheCheckpointCarriesTheSetsLightInput) {
  const std::string set = fresh_dir("set_ng");
  data::PrepareOptions po;
  po.out = set;
  po.light_input = nn::LightInput::kNotGreen;
  data::prepare_training_set(data::load_training_set(tiny_set())->source, po);
  const std::string run = fresh_dir("run");
  TrainConfig c = tiny_config(run);
  c.set_dir = set;
  c.epochs = 1;
  c.max_batches = 1;
  train_model(c);
  nn::ModelOptions mo;
  EXPECT_EQ(nn::load_checkpoint(run + "/best.e2e", mo)->spec().light_input,
            nn::LightInput::kNotGreen);
  TestLossOptions tl;
  EXPECT_NO_THROW(test_loss(run + "/best.e2e", tiny_set(), tl));
  TrainConfig other = tiny_config(fresh_dir("other"));
  other.model =
      std::string(kSetCnn).insert(std::string(kSetCnn).find("crop"), "light_input not_green\n");
  try {
    train_model(other);  // the tiny set is red-only
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
    EXPECT_NE(std::string(e.what()).find("light_input"), std::string::npos) << e.what();
  }
}

// --init-from: the CNN-LSTM's convolutional layers start from a trained CNN's.
TEST(Trainer, AWarmStartTakesTheConvolutionalWeightsOfTheCheckpoint) {
  const std::string cnn = fresh_dir("cnn"), lstm = fresh_dir("lstm"), cold = fresh_dir("cold");
  TrainConfig c = tiny_config(cnn);
  c.epochs = 1;
  train_model(c);
  TrainConfig w = tiny_config(lstm, kSetLstm);
  w.epochs = 1;
  w.max_batches = 1;
  w.learning_rate = 1e-12;  // one step that leaves the weights as they started
  w.init_from = cnn + "/best.e2e";
  train_model(w);
  nn::ModelOptions mo;
  const auto from = nn::load_checkpoint(cnn + "/best.e2e", mo);
  const auto warm = nn::load_checkpoint(lstm + "/best.e2e", mo);
  const int a = from->parameters().find("conv1.weight"),
            b = warm->parameters().find("conv1.weight");
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  const std::size_t n = from->parameters().infos()[static_cast<std::size_t>(a)].size;
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_NEAR(warm->parameters().value(b)[i], from->parameters().value(a)[i], 1e-6) << i;
  TrainConfig k = w;
  k.out_dir = cold;
  k.init_from.clear();
  train_model(k);
  const auto plain = nn::load_checkpoint(cold + "/best.e2e", mo);
  EXPECT_NE(plain->parameters().value(b)[0], warm->parameters().value(b)[0]);
  // A resume must name the same warm start; a checkpoint without a fitting layer is refused.
  TrainConfig again = w;
  again.resume = true;
  again.init_from.clear();
  EXPECT_THROW(train_model(again), Error);
  TrainConfig none = tiny_config(fresh_dir("none"));
  none.init_from = lstm + "/missing.e2e";
  EXPECT_THROW(train_model(none), Error);
}

// --init-from with --init-all: a fine-tune; every layer starts from the checkpoint, the dense
// ones too (a plain warm start leaves them freshly initialised).
TEST(Trainer, AFineTuneTakesEveryWeightOfTheCheckpoint) {
  const std::string base = fresh_dir("base"), tuned = fresh_dir("tuned"), warm = fresh_dir("warm");
  TrainConfig c = tiny_config(base);
  c.epochs = 1;
  train_model(c);
  TrainConfig f = tiny_config(tuned);
  f.epochs = 1;
  f.max_batches = 1;
  f.learning_rate = 1e-12;  // one step that leaves the weights as they started
  f.seed = 7;               // another initialisation than the base run's
  f.init_from = base + "/best.e2e";
  f.init_all = true;
  train_model(f);
  TrainConfig w = f;
  w.out_dir = warm;
  w.init_all = false;
  train_model(w);
  nn::ModelOptions mo;
  const auto from = nn::load_checkpoint(base + "/best.e2e", mo);
  const auto all = nn::load_checkpoint(tuned + "/best.e2e", mo);
  const auto conv_only = nn::load_checkpoint(warm + "/best.e2e", mo);
  int dense = 0;
  for (std::size_t p = 0; p < from->parameters().infos().size(); ++p) {
    const nn::ParameterInfo& info = from->parameters().infos()[p];
    const int i = static_cast<int>(p);
    ASSERT_EQ(all->parameters().find(info.name), i);
    for (std::size_t k = 0; k < info.size; ++k)
      ASSERT_NEAR(all->parameters().value(i)[k], from->parameters().value(i)[k], 1e-6)
          << info.name << " " << k;
    if (info.name.rfind("conv", 0) == 0 || info.size == 0) continue;
    ++dense;
    bool differs = false;
    for (std::size_t k = 0; k < info.size && !differs; ++k)
      differs = conv_only->parameters().value(i)[k] != from->parameters().value(i)[k];
    EXPECT_TRUE(differs) << info.name << " came from the checkpoint without init_all";
  }
  EXPECT_GT(dense, 0);
  // Part of the run's identity: a resume must name it again.
  TrainConfig again = f;
  again.resume = true;
  again.init_all = false;
  EXPECT_THROW(train_model(again), Error);
}

// --freeze-features: the head trains, the convolutional layers keep the warm start's weights,
// and a resume must say it again.
TEST(Trainer, FrozenFeaturesKeepTheWarmStartsConvolutions) {
  const std::string base = fresh_dir("base"), frozen = fresh_dir("frozen");
  TrainConfig c = tiny_config(base);
  c.epochs = 1;
  train_model(c);
  TrainConfig f = tiny_config(frozen);
  f.epochs = 1;
  f.seed = 3;
  f.init_from = base + "/best.e2e";
  f.freeze_features = true;
  train_model(f);
  nn::ModelOptions mo;
  const auto from = nn::load_checkpoint(base + "/best.e2e", mo);
  const auto tuned = nn::load_checkpoint(frozen + "/last.e2e", mo);
  int convs = 0, moved = 0;
  for (std::size_t p = 0; p < from->parameters().infos().size(); ++p) {
    const nn::ParameterInfo& info = from->parameters().infos()[p];
    const int i = static_cast<int>(p);
    const bool conv = info.name.rfind("conv", 0) == 0;
    bool same = true;
    for (std::size_t k = 0; k < info.size; ++k)
      same = same && tuned->parameters().value(i)[k] == from->parameters().value(i)[k];
    if (conv) {
      ++convs;
      EXPECT_TRUE(same) << info.name << " trained though frozen";
    } else if (!same) {
      ++moved;
    }
  }
  EXPECT_GT(convs, 0);
  EXPECT_GT(moved, 0) << "the head did not train";
  TrainConfig again = f;
  again.resume = true;
  again.epochs = 2;
  again.freeze_features = false;
  EXPECT_THROW(train_model(again), Error);
}

// A fine-tune cancelled before its first epoch was committed starts again from the checkpoint's
// weights when resumed (it started from fresh ones), so it ends as an uninterrupted one.
TEST(Trainer, AWarmStartCancelledInItsFirstEpochResumesFromTheCheckpoint) {
  const std::string base = fresh_dir("base"), whole = fresh_dir("whole"), cut = fresh_dir("cut");
  TrainConfig c = tiny_config(base);
  c.epochs = 1;
  train_model(c);
  TrainConfig f = tiny_config(whole);
  f.epochs = 2;
  f.seed = 9;
  f.init_from = base + "/best.e2e";
  f.init_all = true;
  train_model(f);
  TrainConfig k = f;
  k.out_dir = cut;
  try {
    train_model(k, [](const Progress& p) { return !(p.stage == "train" && p.done == 2); });
    FAIL() << "not cancelled";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "cancelled");
  }
  EXPECT_EQ(train_json(cut).at("epochs_done", cut).as_int(cut), 0);
  k.resume = true;
  train_model(k);
  expect_same_runs(whole, cut, 2);
}

TEST(Trainer, SharedFramesTrainTheSequenceModel) {
  const std::string run = fresh_dir("run");
  TrainConfig c = tiny_config(run, kSetLstm);
  c.epochs = 2;
  c.shared_frames = true;
  const TrainResult r = train_model(c);
  EXPECT_EQ(r.epochs_completed, 2);
  EXPECT_TRUE(std::isfinite(r.best_val_loss));
  // Part of the run's identity: a resume without it is refused.
  TrainConfig plain = c;
  plain.shared_frames = false;
  plain.resume = true;
  plain.epochs = 3;
  EXPECT_THROW(train_model(plain), Error);
}

// The shared validation is part of a run's identity, and a run begun with exact validation
// (as every shared-frame run before the choice existed) goes on validating exactly when resumed
// with the defaults: its history is that of a run validated exactly throughout.
TEST(Trainer, ARunKeepsTheValidationItBeganWith) {
  const std::string whole = fresh_dir("whole"), cut = fresh_dir("cut"), runs = fresh_dir("runs");
  TrainConfig exact = tiny_config(whole, kSetLstm);
  exact.epochs = 2;
  exact.exact_validation = true;
  train_model(exact);
  TrainConfig first = exact;
  first.out_dir = cut;
  first.epochs = 1;
  const double exact_loss = train_model(first).best_val_loss;
  EXPECT_THROW((void)train_json(cut).at("identity", cut).at("validation", cut), Error);
  TrainConfig later = tiny_config(cut, kSetLstm);  // exact_validation false: the default
  later.epochs = 2;
  later.resume = true;
  train_model(later);
  expect_same_runs(whole, cut, 2);

  TrainConfig shared = tiny_config(runs, kSetLstm);
  shared.epochs = 1;
  const double shared_loss = train_model(shared).best_val_loss;
  EXPECT_EQ(train_json(runs).at("identity", runs).at("validation", runs).as_string(runs),
            "augmented windows in runs of 8");
  // The same weights after epoch 1, validated over the same windows with other augmentations.
  EXPECT_NE(shared_loss, exact_loss);
  TrainConfig to_exact = shared;
  to_exact.resume = true;
  to_exact.epochs = 2;
  to_exact.exact_validation = true;
  EXPECT_THROW(train_model(to_exact), Error);
}

TEST(Trainer, ThePixelCacheTrainsTheSameWeights) {
  for (const std::string& spec : {kSetCnn, kSetLstm}) {
    const std::string plain = fresh_dir("plain"), cached = fresh_dir("cached");
    TrainConfig a = tiny_config(plain, spec);
    a.epochs = 2;
    TrainConfig b = a;
    b.out_dir = cached;
    b.pixel_cache = true;
    train_model(a);
    train_model(b);
    EXPECT_TRUE(std::filesystem::exists(a.set_dir + "/pixels.cache"));
    EXPECT_TRUE(bytes_of(plain + "/best.e2e") == bytes_of(cached + "/best.e2e")) << spec;
    EXPECT_EQ(history_without_seconds(plain), history_without_seconds(cached));
  }
}

TEST(Trainer, EarlyStoppingStopsAfterPatienceEpochsWithoutImprovement) {
  const std::string run = fresh_dir("run");
  TrainConfig c = tiny_config(run);
  c.epochs = 8;
  c.patience = 1;
  c.learning_rate = 0.05;  // noisy, so some epoch is likely not to improve
  c.max_batches = 3;
  const TrainResult r = train_model(c);
  EXPECT_TRUE(r.finished);
  if (r.stopped_early) {
    EXPECT_EQ(r.epochs_completed - r.best_epoch, 1);
    EXPECT_LT(r.epochs_completed, 8);
  } else {
    EXPECT_EQ(r.epochs_completed, 8);
    EXPECT_EQ(r.best_epoch, 8);  // patience 1: every epoch improved
  }
  EXPECT_EQ(history_rows(run), r.epochs_completed);
  EXPECT_EQ(train_json(run).at("stopped_early", run).boolean, r.stopped_early);
}

void expect_error(const TrainConfig& c, ErrorCode code, const std::string& part) {
  try {
    train_model(c);
    ADD_FAILURE() << "no error; expected one with '" << part << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(Trainer, RefusesToOverwriteOrToResumeWithOtherSettings) {
  const std::string run = fresh_dir("run");
  TrainConfig c = tiny_config(run);
  c.epochs = 1;
  c.max_batches = 1;
  train_model(c);
  expect_error(c, ErrorCode::kInvalidArg, "already holds a training run; resume it (--resume)");
  c.resume = true;
  TrainConfig other = c;
  other.batch_size = 8;
  expect_error(other, ErrorCode::kInvalidArg, "batch: the run has '16', this call '8'");
  other = c;
  other.seed = 8;
  expect_error(other, ErrorCode::kInvalidArg, "seed: the run has '7', this call '8'");
  other = c;
  other.model = kSetLstm;
  expect_error(other, ErrorCode::kInvalidArg, "model: the run has 'model set_cnn ...'");
  other = c;
  other.learning_rate = 1e-4;
  expect_error(other, ErrorCode::kInvalidArg, "learning_rate:");
}

TEST(Trainer, ModelsThatDoNotFitTheSetAreNamed) {
  const std::string run = fresh_dir("run");
  expect_error(tiny_config(run, nn::testing::kTinyCnn), ErrorCode::kInvalidArg,
               "takes images of 12x16x3, the images of");
  EXPECT_FALSE(fs::exists(run + "/train.json"));  // nothing written: a fixed rerun may start

  std::string three = kSetLstm;
  three.replace(three.find("sequence 5"), 10, "sequence 3");
  expect_error(tiny_config(fresh_dir("run"), three), ErrorCode::kInvalidArg,
               "takes sequences of 3 steps, the sequences of");
  std::string no_hlc = kSetCnn;
  no_hlc.replace(no_hlc.find("input hlc 4\n"), 12, "");
  no_hlc.replace(no_hlc.find("concat measurements hlc"), 23, "concat measurements");
  expect_error(tiny_config(fresh_dir("run"), no_hlc), ErrorCode::kInvalidArg,
               "takes 3 vector inputs per step; training feeds 7");
  expect_error(tiny_config(fresh_dir("run"), "nonsense 3"), ErrorCode::kFormat, "line 1");
}

TEST(Trainer, BadSettingsAndMissingSets) {
  TrainConfig c = tiny_config(fresh_dir("run"));
  c.epochs = 0;
  expect_error(c, ErrorCode::kInvalidArg, "epochs must be 1..100000");
  c = tiny_config(fresh_dir("run"));
  c.batch_size = 0;
  expect_error(c, ErrorCode::kInvalidArg, "batch size");
  c = tiny_config(fresh_dir("run"));
  c.learning_rate = -1;
  expect_error(c, ErrorCode::kInvalidArg, "learning rate");
  c = tiny_config(fresh_dir("run"));
  c.out_dir.clear();
  expect_error(c, ErrorCode::kInvalidArg, "run folder");
  c = tiny_config(fresh_dir("run"));
  c.set_dir = fresh_dir("empty");
  expect_error(c, ErrorCode::kIo, "set.json");
  c = tiny_config(fresh_dir("run") + "/a_file");
  write_file_atomic(c.out_dir, "not a folder");
  expect_error(c, ErrorCode::kIo, "cannot create the run folder");
}

TEST(Trainer, CorruptTrainJsonIsAnErrorNamingIt) {
  const std::string run = fresh_dir("run");
  TrainConfig c = tiny_config(run);
  c.epochs = 1;
  c.max_batches = 1;
  train_model(c);
  write_file_atomic(run + "/train.json", "{\"format\": 1");
  c.resume = true;
  expect_error(c, ErrorCode::kFormat, "train.json");
}

}  // namespace
}  // namespace e2e::train

#include "core/train/trainer.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/base/atomic_file.hpp"
#include "core/base/checksum.hpp"
#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/data/batch_reader.hpp"
#include "core/data/pixel_cache.hpp"
#include "core/data/training_index.hpp"
#include "core/data/training_set.hpp"
#include "core/nn/io/checkpoint.hpp"
#include "core/nn/model/model.hpp"
#include "core/nn/tensor/random.hpp"
#include "core/train/history_csv.hpp"
#include "core/train/model_batch.hpp"
#include "core/train/run_layout.hpp"
#include "core/train/run_state.hpp"
#include "core/train/split_pass.hpp"

namespace e2e::train {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void check_config(const TrainConfig& c) {
  require(!c.set_dir.empty(), "train: the training set folder is not given");
  require(!c.out_dir.empty(), "train: the run folder (out) is not given");
  require(c.epochs >= 1 && c.epochs <= 100000,
          "train: epochs must be 1..100000, got " + std::to_string(c.epochs));
  require(c.batch_size >= 1 && c.batch_size <= 65536,
          "train: batch size must be 1..65536, got " + std::to_string(c.batch_size));
  require(c.threads >= 0, "train: threads must be 0 (all cores) or more");
  require(c.reader_threads >= 0, "train: reader threads must be 0 (all cores) or more");
  require(c.patience >= 0, "train: patience must be 0 (off) or more");
  require(std::isfinite(c.learning_rate) && c.learning_rate > 0,
          "train: the learning rate must be a positive number");
  require(std::isfinite(c.clip_norm) && c.clip_norm >= 0,
          "train: clip norm must be 0 (off) or a positive number");
  require(c.max_batches >= 0, "train: max batches must be 0 (all) or more");
}

std::string number_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A warm start's checkpoint by its contents (so a moved file still resumes).
std::string init_identity(const std::string& path) {
  char crc[16];
  std::snprintf(crc, sizeof crc, "%08x", crc32(read_file(path)));
  return std::string("checkpoint crc32 ") + crc;
}

// Copies the checkpoint's convolutional weights (every weight with `all`) into `model`'s
// parameters of the same name and shape; Error(kInvalidArg) when none fits (another image size or
// extractor).
void warm_start(nn::Model& model, const std::string& path, bool all) {
  const std::unique_ptr<nn::Model> from = nn::load_checkpoint(path, nn::ModelOptions{});
  nn::ParameterSet& to = model.parameters();
  int copied = 0;
  for (std::size_t i = 0; i < to.infos().size(); ++i) {
    const nn::ParameterInfo& info = to.infos()[i];
    if (!all && info.name.rfind("conv", 0) != 0) continue;
    const int j = from->parameters().find(info.name);
    if (j < 0) continue;
    const nn::ParameterInfo& src = from->parameters().infos()[static_cast<std::size_t>(j)];
    if (src.shape != info.shape) continue;
    std::copy_n(from->parameters().value(j), info.size, to.value(static_cast<int>(i)));
    ++copied;
  }
  if (copied == 0)
    fail(ErrorCode::kInvalidArg, path + ": the checkpoint has no " +
                                     (all ? "parameter" : "convolutional layer") +
                                     " of the same name and shape as the model's (warm start)");
  to.mark_changed();
}

// The settings that decide a run's result; a resume must match them all. The set is known by
// the checksum of the index the model reads, not by its path, so a set moved with its recording
// still resumes. The thread counts are left out (they change only rounding) and so is the epoch
// count (a finished run can be extended).
std::map<std::string, std::string> run_identity(const TrainConfig& c, const nn::Model& model,
                                                const data::TrainingSet& set,
                                                bool exact_validation) {
  const std::string_view file =
      model.spec().sequence > 1 ? data::kSequencesFile : data::kSamplesFile;
  char crc[16];
  std::snprintf(crc, sizeof crc, "%08x", crc32(read_file(set.dir + "/" + std::string(file))));
  std::map<std::string, std::string> identity{{"set_index", std::string(file) + " crc32 " + crc},
                                              {"model", nn::format_model_spec(model.spec())},
                                              {"batch", std::to_string(c.batch_size)},
                                              {"seed", std::to_string(c.seed)},
                                              {"learning_rate", number_text(c.learning_rate)},
                                              {"clip_norm", number_text(c.clip_norm)},
                                              {"patience", std::to_string(c.patience)},
                                              {"max_batches", std::to_string(c.max_batches)}};
  // Only warm starts name it: the runs made before resume as they were.
  if (!c.init_from.empty()) identity["init_from"] = init_identity(c.init_from);
  if (!c.init_from.empty() && c.init_all) identity["init_all"] = "1";
  if (c.freeze_features) identity["freeze_features"] = "1";
  if (c.shared_frames && model.spec().sequence > 1) {
    identity["shared_frames"] = "runs of 8";
    // Only the shared validation names it: the runs made before it resume as they were.
    if (!exact_validation) identity["validation"] = "augmented windows in runs of 8";
  }
  return identity;
}

std::string duration_text(double s) {
  char buf[32];
  const long t = std::lround(s);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, t / 60 % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

std::string loss_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5f", v);
  return buf;
}

class Run {
 public:
  Run(const TrainConfig& config, const ProgressFn& progress)
      : c_(config), progress_(progress), layout_{config.out_dir}, start_(Clock::now()) {}

  TrainResult go();

 private:
  void open_or_resume();
  void restore_committed();
  void train_epoch(int epoch, OutputLosses& losses);
  OutputLosses validate(int epoch);
  void commit(int epoch, const OutputLosses& train, const OutputLosses& val, double seconds);
  void report(const std::string& stage, std::uint64_t done, std::uint64_t total,
              const std::string& message);
  TrainResult result() const;

  const TrainConfig& c_;
  const ProgressFn& progress_;
  RunLayout layout_;
  Clock::time_point start_;
  std::shared_ptr<const data::TrainingSet> set_;
  std::shared_ptr<const data::PixelCache> pixels_;
  std::unique_ptr<nn::Model> model_;
  RunState state_;
  std::vector<EpochRow> history_;
  bool resumed_ = false;
  int epochs_run_ = 0;
  TrainResult times_;  // only its *_s parts: where this call's time went
  // Progress in batches, training and validation: per epoch, done (of the run) and done when
  // this call began (for the rate and the ETA).
  std::int64_t train_batches_ = 0, val_batches_ = 0;
  std::int64_t batches_done_ = 0, batches_at_start_ = 0, items_trained_ = 0;
  std::uint64_t total_batches() const {
    return static_cast<std::uint64_t>(train_batches_ + val_batches_) * c_.epochs;
  }
  void batch_done(const std::string& what);
};

void Run::report(const std::string& stage, std::uint64_t done, std::uint64_t total,
                 const std::string& message) {
  if (!progress_) return;
  Progress p;
  p.stage = stage;
  p.done = done;
  p.total = total;
  p.elapsed_s = seconds_since(start_);
  p.message = message;
  if (!progress_(p)) fail(ErrorCode::kBadState, "cancelled");
}

void Run::open_or_resume() {
  nn::ModelSpec spec = nn::resolve_model_spec(c_.model);
  set_ = data::load_training_set(c_.set_dir);
  if (c_.pixel_cache) {
    pixels_ = data::PixelCache::open(*set_);
    if (!pixels_) {
      data::PixelCache::build(*set_, c_.reader_threads, progress_);
      pixels_ = data::PixelCache::open(*set_);
    }
  }
  // The model learns the red-light input as the set defines it; its spec carries the horizon to
  // the checkpoint, so that the model driver gives the same input.
  if (spec.red_light_horizon_m > 0 && spec.red_light_horizon_m != set_->red_light_horizon_m)
    fail(ErrorCode::kInvalidArg,
         "train: the model spec's red_light_horizon (" + std::to_string(spec.red_light_horizon_m) +
             " m) is not the set's (" + std::to_string(set_->red_light_horizon_m) + " m, " +
             c_.set_dir + "/set.json)");
  spec.red_light_horizon_m = set_->red_light_horizon_m;
  if (spec.light_input != nn::LightInput::kRed && spec.light_input != set_->light_input)
    fail(ErrorCode::kInvalidArg,
         std::string("train: the model spec's light_input (") +
             nn::light_input_name(spec.light_input) + ") is not the set's (" +
             nn::light_input_name(set_->light_input) + ", " + c_.set_dir + "/set.json)");
  spec.light_input = set_->light_input;
  nn::ModelOptions mo;
  mo.seed = c_.seed;
  mo.threads = c_.threads;
  mo.adam.learning_rate = c_.learning_rate;
  mo.clip_norm = c_.clip_norm;
  model_ = std::make_unique<nn::Model>(spec, mo);
  model_->set_features_frozen(c_.freeze_features);
  check_model_fits(*model_, *set_);
  const std::string kind = spec.sequence > 1 ? "sequences" : "samples";
  const std::int64_t train_items = split_items(*set_, *model_, true);
  const std::int64_t val_items = split_items(*set_, *model_, false);
  require(train_items > 0, c_.set_dir + ": the train split has no " + kind);
  require(val_items > 0,
          c_.set_dir + ": the val split has no " + kind + " (validation picks the best epoch)");
  const bool resuming = fs::exists(layout_.train_json());
  if (resuming) {
    if (!c_.resume)
      fail(ErrorCode::kInvalidArg, layout_.train_json() +
                                       ": the folder already holds a training run; resume it "
                                       "(--resume) or choose another output folder");
    state_ = parse_run_state(read_file(layout_.train_json()), layout_.train_json());
  }
  // A shared-frame run from before the shared validation validated exactly: it goes on so, so
  // that every epoch of its history (and its best epoch) is measured the same way.
  const bool began_exact = resuming && state_.identity.count("shared_frames") != 0 &&
                           state_.identity.count("validation") == 0;
  const auto identity = run_identity(c_, *model_, *set_, c_.exact_validation || began_exact);
  if (resuming) {
    const std::string diff = identity_difference(state_.identity, identity);
    if (!diff.empty())
      fail(ErrorCode::kInvalidArg,
           layout_.train_json() + ": cannot resume a run made with other settings: " + diff);
    resumed_ = true;
    history_ = parse_history(read_file(layout_.history()), layout_.history(), state_.outputs);
    if (history_.size() < static_cast<std::size_t>(state_.epochs_done))
      fail(ErrorCode::kFormat, layout_.history() + ": " + std::to_string(history_.size()) +
                                   " rows, but train.json has " +
                                   std::to_string(state_.epochs_done) + " epochs done");
    history_.resize(static_cast<std::size_t>(state_.epochs_done));
  } else {
    state_ = RunState{};
    state_.identity = identity;
    state_.model_name = spec.name;
    state_.outputs = output_names(*model_);
    if (!c_.init_from.empty()) warm_start(*model_, c_.init_from, c_.init_all);
    std::error_code ec;
    fs::create_directories(layout_.epochs_dir(), ec);
    if (ec)
      fail(ErrorCode::kIo,
           layout_.epochs_dir() + ": cannot create the run folder: " + ec.message());
    write_file_atomic(layout_.history(), history_csv(state_.outputs, {}));
  }
  state_.set_dir = fs::absolute(c_.set_dir).lexically_normal().string();
  state_.train_items = train_items;
  state_.val_items = val_items;
  state_.threads = model_->threads();
  train_batches_ = pass_batches(train_items, c_.batch_size, c_.max_batches);
  val_batches_ = pass_batches(val_items, c_.batch_size, c_.max_batches);
  batches_done_ = batches_at_start_ = (train_batches_ + val_batches_) * state_.epochs_done;
}

// Makes RUN/ exactly what train.json committed: a kill may have left the next epoch's checkpoint,
// last.e2e, best.e2e or history row behind it. The model continues from the committed epoch.
void Run::restore_committed() {
  const int done = state_.epochs_done;
  for (int e = done + 1; fs::exists(layout_.epoch_checkpoint(e)); ++e) {
    std::error_code ec;
    if (!fs::remove(layout_.epoch_checkpoint(e), ec) || ec)
      fail(ErrorCode::kIo, layout_.epoch_checkpoint(e) +
                               ": cannot remove the uncommitted "
                               "checkpoint: " +
                               ec.message());
  }
  write_file_atomic(layout_.history(), history_csv(state_.outputs, history_));
  // Before its first committed epoch a run starts again from where it began: a warm start's
  // weights too (a resume that skipped them trained from fresh weights).
  if (done == 0) {
    if (resumed_ && !c_.init_from.empty()) warm_start(*model_, c_.init_from, c_.init_all);
    return;
  }
  const std::string last = read_file(layout_.epoch_checkpoint(done));
  write_file_atomic(layout_.last(), last);
  write_file_atomic(layout_.best(), state_.best_epoch == done
                                        ? last
                                        : read_file(layout_.epoch_checkpoint(state_.best_epoch)));
  nn::load_checkpoint_into(*model_, layout_.epoch_checkpoint(done));
}

void Run::train_epoch(int epoch, OutputLosses& losses) {
  data::BatchReaderOptions ro;
  ro.train = true;
  ro.sequences = model_->spec().sequence > 1;
  ro.batch_size = c_.batch_size;
  ro.shuffle = true;
  ro.seed = nn::hash_pair(c_.seed, static_cast<std::uint64_t>(epoch));
  ro.threads = c_.reader_threads;
  ro.shared_frames = c_.shared_frames && ro.sequences;
  ro.pixel_cache = pixels_;
  data::BatchReader reader(set_, ro);
  data::Batch batch;
  std::vector<float> features;
  for (std::int64_t b = 0; b < train_batches_; ++b) {
    const Clock::time_point wait = Clock::now();
    reader.next(batch);
    times_.data_s += seconds_since(wait);
    if (batch.frames > 0)
      model_->train_step(model_shared_batch(batch, features), batch.targets.data(),
                         batch.targets.size());
    else
      model_->train_step(model_batch(batch, reader.steps(), features), batch.targets.data(),
                         batch.targets.size());
    const nn::StepTimes& t = model_->last_step_times();
    times_.forward_s += t.forward_s;
    times_.backward_s += t.backward_s;
    times_.optimizer_s += t.optimizer_s;
    losses.add(model_->last_outputs(), batch.targets.data(), batch.count);
    items_trained_ += batch.count;
    batch_done("epoch " + std::to_string(epoch) + "/" + std::to_string(c_.epochs) + " batch " +
               std::to_string(b + 1) + "/" + std::to_string(train_batches_) + " loss " +
               loss_text(losses.total()));
  }
}

// Counts a batch and reports it with the training rate and the ETA of the run.
void Run::batch_done(const std::string& what) {
  ++batches_done_;
  const double elapsed = seconds_since(start_);
  const double rate = elapsed > 0 ? static_cast<double>(items_trained_) / elapsed : 0.0;
  const double per_batch = elapsed / static_cast<double>(batches_done_ - batches_at_start_);
  const double eta =
      per_batch * static_cast<double>(total_batches() - static_cast<std::uint64_t>(batches_done_));
  report("train", static_cast<std::uint64_t>(batches_done_), total_batches(),
         what + " | " + std::to_string(std::lround(rate)) + " items/s ETA " + duration_text(eta));
}

OutputLosses Run::validate(int epoch) {
  SplitPassOptions vo;
  vo.train_split = false;
  vo.batch_size = c_.batch_size;
  vo.reader_threads = c_.reader_threads;
  vo.max_batches = c_.max_batches;
  vo.shared_frames = c_.shared_frames;
  // The run's identity names the shared validation (run_identity); without it, exact.
  vo.exact_augmentation = state_.identity.count("validation") == 0;
  vo.pixel_cache = pixels_;
  return evaluate_split(*model_, set_, vo, [&](std::int64_t done, std::int64_t batches) {
    batch_done("epoch " + std::to_string(epoch) + "/" + std::to_string(c_.epochs) + " validating " +
               std::to_string(done) + "/" + std::to_string(batches));
    return true;
  });
}

// Writes the epoch in an order that keeps RUN/ resumable at every instant: the checkpoints and
// the history first, train.json (the commit point) last.
void Run::commit(int epoch, const OutputLosses& train, const OutputLosses& val, double seconds) {
  // A loss that is not finite (a diverged model) never beats a finite one.
  const double v = val.total();
  const bool best =
      state_.best_epoch == 0 ||
      (std::isfinite(v) && !(std::isfinite(state_.best_val_loss) && v >= state_.best_val_loss));
  const std::string bytes = nn::encode_checkpoint(*model_);
  write_file_atomic(layout_.epoch_checkpoint(epoch), bytes);
  write_file_atomic(layout_.last(), bytes);
  if (best) write_file_atomic(layout_.best(), bytes);
  EpochRow row;
  row.epoch = epoch;
  row.train_loss = train.total();
  row.train_per_output = train.per_output();
  row.val_loss = val.total();
  row.val_per_output = val.per_output();
  row.seconds = seconds;
  row.best = best;
  history_.push_back(row);
  write_file_atomic(layout_.history(), history_csv(state_.outputs, history_));
  state_.epochs_done = epoch;
  if (best) {
    state_.best_epoch = epoch;
    state_.best_val_loss = val.total();
  }
  if (c_.patience > 0 && epoch - state_.best_epoch >= c_.patience) state_.stopped_early = true;
  state_.finished = state_.stopped_early || epoch >= c_.epochs;
  write_file_atomic(layout_.train_json(), encode_run_state(state_));
}

TrainResult Run::go() {
  open_or_resume();
  if (resumed_ && (state_.stopped_early || state_.epochs_done >= c_.epochs)) {
    state_.finished = true;
    return result();
  }
  state_.epochs = c_.epochs;
  state_.finished = false;
  restore_committed();
  write_file_atomic(layout_.train_json(), encode_run_state(state_));
  for (int epoch = state_.epochs_done + 1; epoch <= c_.epochs; ++epoch) {
    const Clock::time_point t0 = Clock::now();
    OutputLosses train(model_->outputs());
    train_epoch(epoch, train);
    const Clock::time_point v0 = Clock::now();
    const OutputLosses val = validate(epoch);
    times_.validation_s += seconds_since(v0);
    commit(epoch, train, val, seconds_since(t0));
    ++epochs_run_;
    const EpochRow& r = history_.back();
    report("train_epoch", static_cast<std::uint64_t>(epoch), static_cast<std::uint64_t>(c_.epochs),
           "epoch " + std::to_string(epoch) + "/" + std::to_string(c_.epochs) + " train_loss " +
               loss_text(r.train_loss) + " val_loss " + loss_text(r.val_loss) + " (" +
               duration_text(r.seconds) + ")" + (r.best ? " best" : "") +
               (state_.stopped_early ? " - stopping early" : ""));
    if (state_.finished) break;
  }
  return result();
}

TrainResult Run::result() const {
  TrainResult r;
  r.epochs_completed = state_.epochs_done;
  r.epochs_run = epochs_run_;
  r.best_epoch = state_.best_epoch;
  r.best_val_loss = state_.best_val_loss;
  r.stopped_early = state_.stopped_early;
  r.finished = state_.finished;
  r.resumed = resumed_;
  r.train_items = state_.train_items;
  r.val_items = state_.val_items;
  r.elapsed_s = seconds_since(start_);
  r.items_per_s = r.elapsed_s > 0 ? static_cast<double>(items_trained_) / r.elapsed_s : 0.0;
  r.outputs = state_.outputs;
  r.data_s = times_.data_s;
  r.forward_s = times_.forward_s;
  r.backward_s = times_.backward_s;
  r.optimizer_s = times_.optimizer_s;
  r.validation_s = times_.validation_s;
  return r;
}

}  // namespace

TrainResult train_model(const TrainConfig& config, const ProgressFn& progress) {
  check_config(config);
  Run run(config, progress);
  return run.go();
}

}  // namespace e2e::train

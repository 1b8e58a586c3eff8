#include "core/train/run_state.hpp"

#include <limits>

#include "core/base/error.hpp"
#include "core/data/json_text.hpp"

namespace e2e::train {
namespace {

constexpr int kFormatVersion = 1;

// A value for a message: long texts (a model spec) are cut to their first line.
std::string shown(const std::string& v) {
  const std::size_t eol = v.find('\n');
  std::string out = "'";
  out.append(v, 0, eol == std::string::npos ? v.size() : eol);
  out += eol == std::string::npos ? "'" : " ...'";
  return out;
}

}  // namespace

std::string encode_run_state(const RunState& s) {
  data::JsonObject identity;
  for (const auto& [k, v] : s.identity) identity.add(k, v);
  std::string outputs = "[";
  for (std::size_t i = 0; i < s.outputs.size(); ++i) {
    if (i) outputs += ',';
    outputs += data::json_quote(s.outputs[i]);
  }
  outputs += "]";
  data::JsonObject o;
  o.add("format", kFormatVersion)
      .add_raw("identity", identity.str())
      .add("set_dir", s.set_dir)
      .add("model_name", s.model_name)
      .add_raw("outputs", outputs)
      .add("epochs", s.epochs)
      .add("epochs_done", s.epochs_done)
      .add("best_epoch", s.best_epoch)
      .add("best_val_loss", s.best_val_loss)
      .add("finished", s.finished)
      .add("stopped_early", s.stopped_early)
      .add("train_items", s.train_items)
      .add("val_items", s.val_items)
      .add("threads", s.threads);
  return o.str() + "\n";
}

RunState parse_run_state(std::string_view text, const std::string& source) {
  const data::JsonValue j = data::parse_json(text, source);
  if (j.kind != data::JsonValue::Kind::kObject)
    fail(ErrorCode::kFormat, source + ": not a train.json (not a JSON object)");
  const std::int64_t format = j.at("format", source).as_int(source);
  if (format != kFormatVersion)
    fail(ErrorCode::kFormat, source + ": train.json format " + std::to_string(format) +
                                 " is not supported (this build reads " +
                                 std::to_string(kFormatVersion) + ")");
  RunState s;
  for (const auto& [k, v] : j.at("identity", source).members) s.identity[k] = v.as_string(source);
  s.set_dir = j.at("set_dir", source).as_string(source);
  s.model_name = j.at("model_name", source).as_string(source);
  for (const data::JsonValue& v : j.at("outputs", source).items)
    s.outputs.push_back(v.as_string(source));
  // Read into ints within their range: a cast would read 2^32 + 1 epochs as 1.
  constexpr int kMax = std::numeric_limits<int>::max();
  s.epochs = j.at("epochs", source).as_int_in(source + " epochs", 0, kMax);
  s.epochs_done = j.at("epochs_done", source).as_int_in(source + " epochs_done", 0, kMax);
  s.best_epoch = j.at("best_epoch", source).as_int_in(source + " best_epoch", 0, kMax);
  const data::JsonValue& best = j.at("best_val_loss", source);
  // null: not finite (a diverged first epoch); any finite loss is better.
  s.best_val_loss = best.kind == data::JsonValue::Kind::kNull
                        ? std::numeric_limits<double>::quiet_NaN()
                        : best.as_double(source);
  s.finished = j.at("finished", source).boolean;
  s.stopped_early = j.at("stopped_early", source).boolean;
  s.train_items = j.at("train_items", source).as_int(source);
  s.val_items = j.at("val_items", source).as_int(source);
  if (s.train_items < 0 || s.val_items < 0)
    fail(ErrorCode::kFormat, source + ": negative train_items or val_items");
  s.threads = j.at("threads", source).as_int_in(source + " threads", 0, kMax);
  if (s.epochs_done < 0 || s.best_epoch < 0 || s.best_epoch > s.epochs_done ||
      (s.epochs_done > 0 && s.best_epoch == 0))
    fail(ErrorCode::kFormat, source + ": inconsistent epochs_done " +
                                 std::to_string(s.epochs_done) + " / best_epoch " +
                                 std::to_string(s.best_epoch));
  return s;
}

std::string identity_difference(const std::map<std::string, std::string>& run,
                                const std::map<std::string, std::string>& call) {
  for (const auto& [k, v] : call) {
    const auto it = run.find(k);
    if (it == run.end()) return k + ": the run does not record it, this call has " + shown(v);
    if (it->second != v)
      return k + ": the run has " + shown(it->second) + ", this call " + shown(v);
  }
  for (const auto& [k, v] : run)
    if (call.find(k) == call.end()) return k + ": the run has " + shown(v) + ", this call none";
  return {};
}

}  // namespace e2e::train

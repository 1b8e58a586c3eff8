#include "core/train/history_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/base/error.hpp"
#include "core/data/json_text.hpp"

namespace e2e::train {
namespace {

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

double parse_number(std::string_view field, const std::string& where) {
  double v = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (ec != std::errc() || end != field.data() + field.size() || field.empty())
    fail(ErrorCode::kFormat, where + ": '" + std::string(field) + "' is not a number");
  return v;
}

// The writer's integers (std::to_string, %d): read as integers, not through a double, whose
// cast to int is undefined past INT_MAX (1e300, nan in a damaged file).
int parse_integer(std::string_view field, const std::string& where, const char* what, int lo,
                  int hi) {
  int v = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (ec != std::errc() || end != field.data() + field.size() || field.empty() || v < lo || v > hi)
    fail(ErrorCode::kFormat, where + ": " + what + " '" + std::string(field) +
                                 "' is not an integer in " + std::to_string(lo) + ".." +
                                 std::to_string(hi));
  return v;
}

}  // namespace

namespace {

// Appends ",<prefix><text>" (separate appends: GCC 12 warns falsely on "," + std::string).
void append_field(std::string& line, std::string_view prefix, std::string_view text) {
  line += ',';
  line += prefix;
  line += text;
}

// A loss as the shortest text that reads back exactly; a diverged one as nan or inf, which
// from_chars reads back too (JSON's null would not).
std::string loss_field(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return data::json_number(v);
}

}  // namespace

std::string history_header(const std::vector<std::string>& outputs) {
  std::string h = "epoch,train_loss";
  for (const std::string& o : outputs) append_field(h, "train_", o);
  h += ",val_loss";
  for (const std::string& o : outputs) append_field(h, "val_", o);
  return h + ",seconds,best";
}

std::string history_csv(const std::vector<std::string>& outputs,
                        const std::vector<EpochRow>& rows) {
  std::string text = history_header(outputs) + "\n";
  for (const EpochRow& r : rows) {
    text += std::to_string(r.epoch);
    append_field(text, "", loss_field(r.train_loss));
    for (double v : r.train_per_output) append_field(text, "", loss_field(v));
    append_field(text, "", loss_field(r.val_loss));
    for (double v : r.val_per_output) append_field(text, "", loss_field(v));
    char tail[64];
    std::snprintf(tail, sizeof tail, ",%.3f,%d\n", r.seconds, r.best ? 1 : 0);
    text += tail;
  }
  return text;
}

std::vector<EpochRow> parse_history(std::string_view text, const std::string& source,
                                    const std::vector<std::string>& outputs) {
  std::vector<EpochRow> rows;
  const std::size_t o = outputs.size();
  std::size_t line_number = 0, pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    const std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    const std::string where = source + ":" + std::to_string(line_number);
    if (line_number == 1) {
      if (line != history_header(outputs))
        fail(ErrorCode::kFormat,
             where + ": the header is not " + history_header(outputs) + " (another model?)");
      continue;
    }
    const std::vector<std::string_view> f = split_fields(line);
    if (f.size() != 2 * o + 5)
      fail(ErrorCode::kFormat, where + ": " + std::to_string(f.size()) + " fields, expected " +
                                   std::to_string(2 * o + 5));
    EpochRow r;
    r.epoch = parse_integer(f[0], where, "epoch", 1, std::numeric_limits<int>::max());
    r.train_loss = parse_number(f[1], where);
    for (std::size_t k = 0; k < o; ++k) r.train_per_output.push_back(parse_number(f[2 + k], where));
    r.val_loss = parse_number(f[2 + o], where);
    for (std::size_t k = 0; k < o; ++k)
      r.val_per_output.push_back(parse_number(f[3 + o + k], where));
    r.seconds = parse_number(f[3 + 2 * o], where);
    r.best = parse_integer(f[4 + 2 * o], where, "best", 0, 1) != 0;
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace e2e::train

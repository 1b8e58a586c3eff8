#include "core/data/log_row.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <vector>

#include "core/base/error.hpp"

namespace e2e::data {
namespace {

constexpr std::array<std::string_view, 19> kColumns{"frame",
                                                    "time_s",
                                                    "town",
                                                    "weather",
                                                    "steer",
                                                    "throttle",
                                                    "brake",
                                                    "speed_kmh",
                                                    "speed_limit_kmh",
                                                    "traffic_light",
                                                    "hlc",
                                                    "noise_active",
                                                    "recovery",
                                                    "x",
                                                    "y",
                                                    "yaw",
                                                    "lane_offset_m",
                                                    "route_progress",
                                                    "light_distance_m"};
// Logs recorded before light_distance_m was appended end at route_progress.
constexpr std::size_t kOldColumns = 18;

void append_double(std::string& out, double v) {
  if (v == 0) v = 0.0;  // no "-0" in the log
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), r.ptr);
}

class FieldParser {
 public:
  FieldParser(std::string_view line, const std::string& file, std::size_t line_number)
      : file_(file), line_number_(line_number) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      fields_.push_back(line.substr(
          start, comma == std::string_view::npos ? line.size() - start : comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (fields_.size() != kColumns.size() && fields_.size() != kOldColumns)
      bad("has " + std::to_string(fields_.size()) + " fields, log.csv has " +
          std::to_string(kColumns.size()) + " columns");
  }

  std::size_t count() const { return fields_.size(); }

  std::string text(std::size_t i) const {
    if (fields_[i].empty()) bad("column " + std::string(kColumns[i]) + " is empty");
    return std::string(fields_[i]);
  }
  double real(std::size_t i) const {
    double v = 0;
    const std::string_view f = fields_[i];
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v))
      bad("column " + std::string(kColumns[i]) + " is not a finite number: '" + std::string(f) +
          "'");
    return v;
  }
  std::int64_t integer(std::size_t i, std::int64_t lo, std::int64_t hi) const {
    std::int64_t v = 0;
    const std::string_view f = fields_[i];
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (r.ec != std::errc() || r.ptr != f.data() + f.size())
      bad("column " + std::string(kColumns[i]) + " is not an integer: '" + std::string(f) + "'");
    if (v < lo || v > hi)
      bad("column " + std::string(kColumns[i]) + " = " + std::to_string(v) + " is outside " +
          std::to_string(lo) + ".." + std::to_string(hi));
    return v;
  }
  double ranged(std::size_t i, double lo, double hi) const {
    const double v = real(i);
    if (v < lo || v > hi)
      bad("column " + std::string(kColumns[i]) + " = " + std::string(fields_[i]) + " is outside " +
          std::to_string(lo) + ".." + std::to_string(hi));
    return v;
  }

  [[noreturn]] void bad(const std::string& what) const {
    fail(ErrorCode::kFormat, file_ + ":" + std::to_string(line_number_) + ": " + what);
  }

 private:
  const std::string& file_;
  std::size_t line_number_;
  std::vector<std::string_view> fields_;
};

}  // namespace

std::string_view log_header() {
  static const std::string header = [] {
    std::string h;
    for (std::string_view c : kColumns) {
      if (!h.empty()) h += ',';
      h += c;
    }
    return h;
  }();
  return header;
}

std::string_view log_header_before_light_distance() {
  const std::string_view h = log_header();
  return h.substr(0, h.rfind(','));
}

std::string format_log_row(const LogRow& r) {
  std::string out;
  out.reserve(200);
  out += std::to_string(r.frame);
  out += ',';
  append_double(out, r.time_s);
  out += ',';
  out += r.town;
  out += ',';
  out += r.weather;
  for (double v : {r.steer, r.throttle, r.brake, r.speed_kmh, r.speed_limit_kmh}) {
    out += ',';
    append_double(out, v);
  }
  out += ',' + std::to_string(r.traffic_light) + ',' + std::to_string(r.hlc);
  out += r.noise_active ? ",1" : ",0";
  out += r.recovery ? ",1" : ",0";
  for (double v : {r.x, r.y, r.yaw, r.lane_offset_m, r.route_progress, r.light_distance_m}) {
    out += ',';
    append_double(out, v);
  }
  return out;
}

LogRow parse_log_row(std::string_view line, const std::string& file, std::size_t line_number) {
  const FieldParser p(line, file, line_number);
  LogRow r;
  r.frame = p.integer(0, 0, INT64_MAX);
  r.time_s = p.real(1);
  r.town = p.text(2);
  r.weather = p.text(3);
  r.steer = p.ranged(4, -1, 1);
  r.throttle = p.ranged(5, 0, 1);
  r.brake = p.ranged(6, 0, 1);
  r.speed_kmh = p.real(7);
  r.speed_limit_kmh = p.real(8);
  r.traffic_light = static_cast<int>(p.integer(9, 0, 3));
  r.hlc = static_cast<int>(p.integer(10, 0, 3));
  r.noise_active = p.integer(11, 0, 1) != 0;
  r.recovery = p.integer(12, 0, 1) != 0;
  r.x = p.real(13);
  r.y = p.real(14);
  r.yaw = p.real(15);
  r.lane_offset_m = p.real(16);
  r.route_progress = p.real(17);
  if (p.count() > kOldColumns) r.light_distance_m = p.ranged(18, -1, 1e6);
  return r;
}

}  // namespace e2e::data

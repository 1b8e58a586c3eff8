#pragma once
// One recorded frame of an episode: a row of the episode's log.csv. The columns and their order
// are a contract (issue 5): training tools and the readers of other projects parse them by name.
// steer/throttle/brake are the expert's clean command (the label), even on frames where noise was
// applied to the car; noise_active marks those frames.
#include <cstdint>
#include <string>
#include <string_view>

namespace e2e::data {

struct LogRow {
  std::int64_t frame = 0;  // the world step the frame was taken at
  double time_s = 0;
  std::string town, weather;
  double steer = 0, throttle = 0, brake = 0;
  double speed_kmh = 0, speed_limit_kmh = 0;
  int traffic_light = 0;  // 0 none, 1 green, 2 yellow, 3 red
  int hlc = 0;            // 0 follow lane, 1 left, 2 right, 3 straight
  bool noise_active = false;
  bool recovery = false;  // the car is still recovering from the episode's disturbed start
  double x = 0, y = 0, yaw = 0;
  double lane_offset_m = 0;
  double route_progress = 0;
  // From the ego's centre to the stop line of the light that governs the route (the recorded
  // traffic_light), metres; -1 with no light, or in a log recorded before the column existed.
  double light_distance_m = -1;
};

// The header line of log.csv, without the newline.
std::string_view log_header();
// The header of logs recorded before light_distance_m was appended (still read).
std::string_view log_header_before_light_distance();
// One line, without the newline; doubles round-trip exactly.
std::string format_log_row(const LogRow& row);
// Parses one line; a line of a log recorded before light_distance_m (18 columns) reads with -1
// there. Error(kFormat) "<file>:<line>: ..." naming the column for a wrong field count,
// a field that is not a number, or a value outside its range.
LogRow parse_log_row(std::string_view line, const std::string& file, std::size_t line_number);

}  // namespace e2e::data

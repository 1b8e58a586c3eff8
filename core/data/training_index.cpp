#include "core/data/training_index.hpp"

#include <array>
#include <charconv>
#include <map>
#include <unordered_map>

#include "core/base/error.hpp"
#include "core/data/augmentation.hpp"

namespace e2e::data {
namespace {

constexpr std::string_view kHeader =
    "split,episode,camera,augment,augment_seed,frames,steer,throttle,brake";

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = s.find(sep, start);
    out.push_back(s.substr(start, at == std::string_view::npos ? s.size() - start : at - start));
    if (at == std::string_view::npos) return out;
    start = at + 1;
  }
}

template <typename T>
T number(std::string_view f, const std::string& where, const char* column) {
  T v{};
  const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
  if (r.ec != std::errc() || r.ptr != f.data() + f.size())
    fail(ErrorCode::kFormat,
         where + ": column " + column + " is not a number: '" + std::string(f) + "'");
  return v;
}

// Lookups from the names in the file to indices.
struct Lookup {
  std::map<std::string, int, std::less<>> episode;
  std::vector<std::unordered_map<std::int64_t, std::size_t>> row_of_frame;
  explicit Lookup(const std::vector<EpisodeRecord>& episodes) {
    for (std::size_t e = 0; e < episodes.size(); ++e) {
      episode[episodes[e].name] = static_cast<int>(e);
      auto& m = row_of_frame.emplace_back();
      for (std::size_t r = 0; r < episodes[e].rows.size(); ++r) m[episodes[e].rows[r].frame] = r;
    }
  }
};

IndexItem parse_line(std::string_view line, const std::string& where, const Lookup& lookup,
                     const std::vector<EpisodeRecord>& episodes) {
  const std::vector<std::string_view> f = split(line, ',');
  if (f.size() != 9)
    fail(ErrorCode::kFormat, where + ": has " + std::to_string(f.size()) + " fields, expected 9");
  IndexItem item;
  if (f[0] != "train" && f[0] != "val")
    fail(ErrorCode::kFormat,
         where + ": split must be train or val, got '" + std::string(f[0]) + "'");
  item.train = f[0] == "train";
  const auto ep = lookup.episode.find(f[1]);
  if (ep == lookup.episode.end())
    fail(ErrorCode::kFormat, where + ": episode '" + std::string(f[1]) +
                                 "' is not in the recording (or was skipped as bad)");
  item.episode = ep->second;
  const EpisodeRecord& record = episodes[static_cast<std::size_t>(item.episode)];
  item.camera = -1;
  for (std::size_t c = 0; c < record.meta.cameras.size(); ++c)
    if (record.meta.cameras[c].name == f[2]) item.camera = static_cast<int>(c);
  if (item.camera < 0)
    fail(ErrorCode::kFormat,
         where + ": episode " + record.name + " has no camera '" + std::string(f[2]) + "'");
  item.augment = number<int>(f[3], where, "augment");
  augmentation_from_id(item.augment);
  item.augment_seed = number<std::uint64_t>(f[4], where, "augment_seed");
  for (std::string_view frame : split(f[5], ' ')) {
    const auto frame_number = number<std::int64_t>(frame, where, "frames");
    const auto& rows = lookup.row_of_frame[static_cast<std::size_t>(item.episode)];
    const auto row = rows.find(frame_number);
    if (row == rows.end())
      fail(ErrorCode::kFormat, where + ": episode " + record.name + " has no frame " +
                                   std::to_string(frame_number) + " in its log");
    item.rows.push_back(row->second);
  }
  item.steer = number<float>(f[6], where, "steer");
  item.throttle = number<float>(f[7], where, "throttle");
  item.brake = number<float>(f[8], where, "brake");
  return item;
}

}  // namespace

std::string index_csv(const std::vector<IndexItem>& items,
                      const std::vector<EpisodeRecord>& episodes) {
  std::string out(kHeader);
  out += '\n';
  for (const IndexItem& it : items) {
    const EpisodeRecord& ep = episodes[static_cast<std::size_t>(it.episode)];
    out += it.train ? "train," : "val,";
    out += ep.name + "," + ep.meta.cameras[static_cast<std::size_t>(it.camera)].name + ",";
    out += std::to_string(it.augment) + "," + std::to_string(it.augment_seed) + ",";
    for (std::size_t k = 0; k < it.rows.size(); ++k) {
      if (k) out += ' ';
      out += std::to_string(ep.rows[it.rows[k]].frame);
    }
    for (float v : {it.steer, it.throttle, it.brake}) {
      std::array<char, 24> buf{};
      const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
      out += ',';
      out.append(buf.data(), r.ptr);
    }
    out += '\n';
  }
  return out;
}

std::vector<IndexItem> parse_index_csv(std::string_view text, const std::string& path,
                                       const std::vector<EpisodeRecord>& episodes, bool skip_bad,
                                       BadDataReport& report) {
  const Lookup lookup(episodes);
  std::vector<IndexItem> items;
  std::size_t line_number = 0, pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string where = path + ":" + std::to_string(line_number);
    if (line_number == 1) {
      if (line != kHeader)
        fail(ErrorCode::kFormat,
             where + ": the header is not a training index's (" + std::string(kHeader) + ")");
      continue;
    }
    if (line.empty()) continue;
    try {
      items.push_back(parse_line(line, where, lookup, episodes));
    } catch (const Error& e) {
      if (!skip_bad) throw;
      ++report.skipped_rows;
      if (report.problems.size() < 20) report.problems.push_back(e.what());
    }
  }
  if (line_number == 0) fail(ErrorCode::kFormat, path + ":1: empty index (no header)");
  return items;
}

}  // namespace e2e::data

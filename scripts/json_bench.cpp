// scripts/json_bench.cpp, built and run by scripts/json-bench: the project's JSON reader and writer
// (core/data/json_text) against nlohmann-json on real files (docs/BENCHMARKS.md, "JSON: ours
// against nlohmann-json").
//
// Per file, in MB/s of the file's bytes (the median of --rounds rounds of at least --seconds each):
//   parse  ours        parse_json into JsonValue (what the callers use)
//          nl_dom      nlohmann::json::parse into its own tree
//          nl_sax      nlohmann's parser (sax_parse) building a JsonValue, i.e. nlohmann behind
//                      json_text.hpp's interface: the replacement the callers would see
//   write  ours        JsonObject / json_quote / json_number, nested values by add_raw (as callers
//   do)
//          nl_build    an nlohmann::ordered_json built from the same values, then dump()
//          nl_dump     dump() alone of an ordered_json built beforehand
// and checks that every reader gives the same values (64-bit integers exactly, doubles to the bit)
// and that both writers' texts read back to the same values in the same key order.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/data/json_text.hpp"

namespace {

using e2e::data::JsonObject;
using e2e::data::JsonValue;
using Clock = std::chrono::steady_clock;

// ---- nlohmann's parser building our JsonValue (the candidate implementation of parse_json) ----

class SaxToJsonValue {
 public:
  using json = nlohmann::json;
  SaxToJsonValue(std::string_view text, const std::string& source) : text_(text), source_(source) {}
  JsonValue root;

  bool null() { return leaf(JsonValue::Kind::kNull); }
  bool boolean(bool v) {
    leaf(JsonValue::Kind::kBool);
    last_->boolean = v;
    return true;
  }
  bool number_integer(json::number_integer_t v) { return number(std::to_string(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return number(std::to_string(v)); }
  bool number_float(json::number_float_t, const std::string& s) { return number(s); }
  bool string(std::string& s) {
    leaf(JsonValue::Kind::kString);
    last_->text = std::move(s);
    return true;
  }
  bool binary(json::binary_t&) { return false; }
  bool start_object(std::size_t) { return open(JsonValue::Kind::kObject); }
  bool key(std::string& k) {
    key_ = std::move(k);
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(JsonValue::Kind::kArray); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t byte, const std::string&, const nlohmann::detail::exception& ex) {
    // nlohmann's byte is 1-based: the character it stopped at.
    const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text_.size());
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(
                                     text_.begin(), text_.begin() + static_cast<long>(end), '\n'));
    std::string what = ex.what();  // "[json.exception.parse_error.101] parse error at line ..."
    const std::size_t cut = what.find("] ");
    if (cut != std::string::npos) what = what.substr(cut + 2);
    e2e::fail(e2e::ErrorCode::kFormat, source_ + ":" + std::to_string(line) + ": " + what);
  }

 private:
  JsonValue* slot() {
    if (stack_.empty()) return &root;
    JsonValue* top = stack_.back();
    if (top->kind == JsonValue::Kind::kArray) return &top->items.emplace_back();
    JsonValue& v = top->members[key_];
    v = JsonValue{};
    return &v;
  }
  bool leaf(JsonValue::Kind k) {
    last_ = slot();
    last_->kind = k;
    return true;
  }
  bool number(std::string text) {
    leaf(JsonValue::Kind::kNumber);
    last_->text = std::move(text);
    return true;
  }
  bool open(JsonValue::Kind k) {
    if (stack_.size() >= 64)
      e2e::fail(e2e::ErrorCode::kFormat, source_ + ": nested too deeply");  // ours: depth 64
    leaf(k);
    stack_.push_back(last_);
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
  std::string_view text_;
  const std::string& source_;
  std::vector<JsonValue*> stack_;
  JsonValue* last_ = nullptr;
  std::string key_;
};

JsonValue nl_parse_json(std::string_view text, const std::string& source) {
  SaxToJsonValue sax(text, source);
  nlohmann::json::sax_parse(text, &sax);
  return std::move(sax.root);
}

// ---- the values to write: a typed tree in the file's key order ----

struct Node {
  enum class K { kNull, kBool, kInt, kUint, kDouble, kString, kArray, kObject } k = K::kNull;
  bool b = false;
  std::int64_t i = 0;
  std::uint64_t u = 0;
  double d = 0;
  std::string s;
  std::vector<Node> items;
  std::vector<std::pair<std::string, Node>> members;
};

Node to_node(const nlohmann::ordered_json& j) {
  Node n;
  switch (j.type()) {
    case nlohmann::json::value_t::boolean:
      n.k = Node::K::kBool;
      n.b = j.get<bool>();
      break;
    case nlohmann::json::value_t::number_integer:
      n.k = Node::K::kInt;
      n.i = j.get<std::int64_t>();
      break;
    case nlohmann::json::value_t::number_unsigned:
      n.k = Node::K::kUint;
      n.u = j.get<std::uint64_t>();
      break;
    case nlohmann::json::value_t::number_float:
      n.k = Node::K::kDouble;
      n.d = j.get<double>();
      break;
    case nlohmann::json::value_t::string:
      n.k = Node::K::kString;
      n.s = j.get<std::string>();
      break;
    case nlohmann::json::value_t::array:
      n.k = Node::K::kArray;
      for (const auto& e : j) n.items.push_back(to_node(e));
      break;
    case nlohmann::json::value_t::object:
      n.k = Node::K::kObject;
      for (const auto& [key, e] : j.items()) n.members.emplace_back(key, to_node(e));
      break;
    default:
      break;
  }
  return n;
}

std::string ours_write(const Node& n);

std::string ours_scalar(const Node& n) {
  switch (n.k) {
    case Node::K::kBool:
      return n.b ? "true" : "false";
    case Node::K::kInt:
      return std::to_string(n.i);
    case Node::K::kUint:
      return std::to_string(n.u);
    case Node::K::kDouble:
      return e2e::data::json_number(n.d);
    case Node::K::kString:
      return e2e::data::json_quote(n.s);
    default:
      return "null";
  }
}

std::string ours_write(const Node& n) {
  if (n.k == Node::K::kArray) {  // as recording_stats.cpp and prepare.cpp build their lists
    std::string out = "[";
    for (const Node& e : n.items) {
      if (out.size() > 1) out += ", ";
      out += ours_write(e);
    }
    return out + "]";
  }
  if (n.k != Node::K::kObject) return ours_scalar(n);
  JsonObject o;
  for (const auto& [key, e] : n.members) {
    switch (e.k) {
      case Node::K::kBool:
        o.add(key, e.b);
        break;
      case Node::K::kInt:
        o.add(key, e.i);
        break;
      case Node::K::kUint:
        o.add(key, e.u);
        break;
      case Node::K::kDouble:
        o.add(key, e.d);
        break;
      case Node::K::kString:
        o.add(key, std::string_view(e.s));
        break;
      default:
        o.add_raw(key, ours_write(e));
    }
  }
  return o.str();
}

nlohmann::ordered_json nl_build(const Node& n) {
  switch (n.k) {
    case Node::K::kBool:
      return n.b;
    case Node::K::kInt:
      return n.i;
    case Node::K::kUint:
      return n.u;
    case Node::K::kDouble:
      return n.d;
    case Node::K::kString:
      return n.s;
    case Node::K::kArray: {
      nlohmann::ordered_json a = nlohmann::ordered_json::array();
      for (const Node& e : n.items) a.push_back(nl_build(e));
      return a;
    }
    case Node::K::kObject: {
      nlohmann::ordered_json o = nlohmann::ordered_json::object();
      for (const auto& [key, e] : n.members) o[key] = nl_build(e);
      return o;
    }
    default:
      return nullptr;
  }
}

// ---- checks ----

struct Check {
  long numbers = 0, big_ints = 0, mismatches = 0;
  std::string first;
  void bad(const std::string& what) {
    if (mismatches++ == 0) first = what;
  }
};

// `v` (either JsonValue reader) against nlohmann's own tree `j`.
void compare(const JsonValue& v, const nlohmann::json& j, Check& c, const std::string& at) {
  using K = JsonValue::Kind;
  const std::string src = "check";
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      if (v.kind != K::kNull) c.bad(at + ": not null");
      return;
    case nlohmann::json::value_t::boolean:
      if (v.kind != K::kBool || v.boolean != j.get<bool>()) c.bad(at + ": bool");
      return;
    case nlohmann::json::value_t::number_unsigned:
      ++c.numbers;
      if (j.get<std::uint64_t>() > (std::uint64_t{1} << 53)) ++c.big_ints;
      if (v.kind != K::kNumber || v.as_uint64(src) != j.get<std::uint64_t>())
        c.bad(at + ": unsigned " + v.text);
      return;
    case nlohmann::json::value_t::number_integer:
      ++c.numbers;
      if (v.kind != K::kNumber || v.as_int(src) != j.get<std::int64_t>())
        c.bad(at + ": integer " + v.text);
      return;
    case nlohmann::json::value_t::number_float: {
      ++c.numbers;
      const double a = v.kind == K::kNumber ? v.as_double(src) : std::nan("");
      const double b = j.get<double>();
      if (std::memcmp(&a, &b, sizeof a) != 0) c.bad(at + ": double " + v.text);
      return;
    }
    case nlohmann::json::value_t::string:
      if (v.kind != K::kString || v.text != j.get<std::string>()) c.bad(at + ": string");
      return;
    case nlohmann::json::value_t::array:
      if (v.kind != K::kArray || v.items.size() != j.size()) {
        c.bad(at + ": array");
        return;
      }
      for (std::size_t i = 0; i < j.size(); ++i)
        compare(v.items[i], j[i], c, at + "[" + std::to_string(i) + "]");
      return;
    case nlohmann::json::value_t::object:
      if (v.kind != K::kObject || v.members.size() != j.size()) {
        c.bad(at + ": object");
        return;
      }
      for (const auto& [key, e] : j.items()) {
        if (!v.has(key)) {
          c.bad(at + ": missing " + key);
          continue;
        }
        compare(v.members.find(key)->second, e, c, at + "." + key);
      }
      return;
    default:
      c.bad(at + ": unexpected type");
  }
}

// ---- timing ----

volatile std::size_t g_sink = 0;

template <class F>
double median_mb_per_s(std::size_t bytes, int rounds, double seconds, F&& fn) {
  std::size_t iters = 1;
  for (;;) {  // calibrate: enough calls for about a tenth of a round
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < iters; ++i) g_sink = g_sink + fn();
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (s > seconds / 10) {
      iters = std::max<std::size_t>(
          1, static_cast<std::size_t>(static_cast<double>(iters) * seconds / s));
      break;
    }
    iters *= 4;
  }
  std::vector<double> rates;
  for (int r = 0; r < rounds; ++r) {
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < iters; ++i) g_sink = g_sink + fn();
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    rates.push_back(static_cast<double>(bytes) * static_cast<double>(iters) / s / 1e6);
  }
  std::sort(rates.begin(), rates.end());
  return rates[rates.size() / 2];
}

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) e2e::fail(e2e::ErrorCode::kIo, path + ": cannot open");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// Seeds that do not fit a double, written and read by both.
bool seed_round_trip(std::string& report) {
  const std::uint64_t seeds[] = {16280876286096019821ull, 18446744073709551615ull,
                                 9007199254740993ull};
  bool ok = true;
  for (std::uint64_t s : seeds) {
    const std::string ours = JsonObject().add("seed", s).str();
    const std::string nl = nlohmann::ordered_json{{"seed", s}}.dump();
    const std::uint64_t a = e2e::data::parse_json(nl, "t").at("seed", "t").as_uint64("t");
    const std::uint64_t b = nl_parse_json(ours, "t").at("seed", "t").as_uint64("t");
    const std::uint64_t c = nlohmann::json::parse(ours)["seed"].get<std::uint64_t>();
    ok = ok && a == s && b == s && c == s;
    report += (report.empty() ? "" : ", ") + std::to_string(s) +
              (a == s && b == s && c == s ? " ok" : " LOST");
  }
  return ok;
}

// What each reader says of the text log_row_test's ErrorsNameTheSourceAndLine gives it.
std::string error_of(JsonValue (*parse)(std::string_view, const std::string&)) {
  try {
    parse("{\n\"a\": 1,\n\"b\": }", "dir/meta.json");
  } catch (const e2e::Error& e) {
    return e.what();
  }
  return "(no error)";
}

// A string that is not UTF-8 (a Latin-1 path, as set.json's source_absolute may hold): written by
// our writer, read back by each reader; and nlohmann's own writer on it.
std::string latin1_report() {
  const std::string path = "/data/caf\xe9";
  const std::string text = JsonObject().add("source_absolute", path).str();
  std::string r = "ours: ";
  try {
    r += e2e::data::parse_json(text, "set.json").at("source_absolute", "s").as_string("s") == path
             ? "reads it back"
             : "reads other bytes";
  } catch (const e2e::Error& e) {
    r += e.what();
  }
  r += "; nl_sax: ";
  try {
    nl_parse_json(text, "set.json");
    r += "reads it back";
  } catch (const e2e::Error& e) {
    r += e.what();
  }
  r += "; nlohmann dump(): ";
  try {
    r += nlohmann::ordered_json{{"source_absolute", path}}.dump();
  } catch (const nlohmann::json::exception& e) {
    r += e.what();
  }
  return r;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 9;
  double seconds = 0.2;
  std::vector<std::string> files;
  std::string
      dump_dir;  // --dump DIR: both writers' texts of each file, as DIR/N.ours.json, N.nl.json
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--rounds" && i + 1 < argc) {
      rounds = std::atoi(argv[++i]);
    } else if (a == "--seconds" && i + 1 < argc) {
      seconds = std::atof(argv[++i]);
    } else if (a == "--dump" && i + 1 < argc) {
      dump_dir = argv[++i];
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: json_bench [--rounds N] [--seconds S] FILE.json...\n");
    return 2;
  }
  std::string seeds;
  const bool seeds_ok = seed_round_trip(seeds);
  std::printf("64-bit seeds through both writers and all three readers: %s\n", seeds.c_str());
  std::printf("error, ours:   %s\nerror, nl_sax: %s\n", error_of(e2e::data::parse_json).c_str(),
              error_of(nl_parse_json).c_str());
  std::printf("not UTF-8: %s\n", latin1_report().c_str());
  bool all_ok = seeds_ok;
  std::printf("%-60s %9s | %8s %8s %8s | %8s %8s %8s | %s\n", "file", "bytes", "p.ours", "p.nl_dom",
              "p.nl_sax", "w.ours", "w.nl_bld", "w.nl_dmp", "checks");
  for (const std::string& path : files) {
    const std::string text = read_all(path);
    // Values: both readers against nlohmann's own tree.
    const nlohmann::json dom = nlohmann::json::parse(text);
    Check c_ours, c_sax;
    compare(e2e::data::parse_json(text, path), dom, c_ours, "$");
    compare(nl_parse_json(text, path), dom, c_sax, "$");
    // Writers: the same values in the file's key order.
    const Node node = to_node(nlohmann::ordered_json::parse(text));
    const std::string w_ours = ours_write(node);
    const nlohmann::ordered_json built = nl_build(node);
    const std::string w_nl = built.dump();
    const bool writers_same_values =
        nlohmann::ordered_json::parse(w_ours) == nlohmann::ordered_json::parse(w_nl) &&
        nlohmann::ordered_json::parse(w_ours) == nlohmann::ordered_json::parse(text);
    if (!dump_dir.empty()) {
      const std::string stem = dump_dir + "/" + std::to_string(&path - files.data());
      write_file(stem + ".ours.json", w_ours);
      write_file(stem + ".nl.json", w_nl);
    }
    const bool ok = c_ours.mismatches == 0 && c_sax.mismatches == 0 && writers_same_values;
    all_ok = all_ok && ok;

    const std::size_t n = text.size();
    const double p_ours = median_mb_per_s(
        n, rounds, seconds, [&] { return e2e::data::parse_json(text, path).members.size(); });
    const double p_dom =
        median_mb_per_s(n, rounds, seconds, [&] { return nlohmann::json::parse(text).size(); });
    const double p_sax = median_mb_per_s(n, rounds, seconds,
                                         [&] { return nl_parse_json(text, path).members.size(); });
    // Write rates in MB/s of our writer's text of the file's values (compact, ", " and ": "), the
    // same count for both writers.
    const std::size_t m = w_ours.size();
    const double w_o = median_mb_per_s(m, rounds, seconds, [&] { return ours_write(node).size(); });
    const double w_b =
        median_mb_per_s(m, rounds, seconds, [&] { return nl_build(node).dump().size(); });
    const double w_d = median_mb_per_s(m, rounds, seconds, [&] { return built.dump().size(); });
    std::string checks = std::to_string(c_ours.numbers) + " numbers (" +
                         std::to_string(c_ours.big_ints) + " above 2^53)";
    checks += ok ? ", same values" : ", MISMATCH " + c_ours.first + c_sax.first;
    checks += w_ours == w_nl ? ", same bytes"
                             : ", bytes differ (" + std::to_string(w_ours.size()) + " / " +
                                   std::to_string(w_nl.size()) + ")";
    std::printf("%-60s %9zu | %8s %8s %8s | %8s %8s %8s | %s\n", path.c_str(), n,
                fmt(p_ours).c_str(), fmt(p_dom).c_str(), fmt(p_sax).c_str(), fmt(w_o).c_str(),
                fmt(w_b).c_str(), fmt(w_d).c_str(), checks.c_str());
    std::fflush(stdout);
  }
  std::printf(
      "p = parse, MB/s of the file; w = write, MB/s of our writer's text of the same values;"
      " medians of %d rounds of %.2f s\n",
      rounds, seconds);
  return all_ok ? 0 : 1;
}
